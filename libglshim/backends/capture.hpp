// The capture backend: records every lit primitive batch so tests can inspect them without GL.
#pragma once

#include <vector>

#include "backends/backend.hpp"
#include "glshim/glshim.h"

namespace glshim::backends {

class CaptureBackend final : public Backend {
public:
    void drawPrimitives(const PrimitiveBatch& batch) override;

    struct Draw {
        PrimitiveBatch batch;
        std::vector<GlshimCapturedVertex> vertices;
    };
    std::vector<Draw> draws;
};

}  // namespace glshim::backends
