// The capture backend: records lit primitive batches (issue: a backend interface tests can assert on).
#include "backends/capture.hpp"

namespace glshim::backends {

void CaptureBackend::drawPrimitives(const PrimitiveBatch& batch) {
    Draw d;
    d.batch = batch;
    d.batch.vertices.clear();
    d.vertices.reserve(batch.vertices.size());
    for (const OutVertex& v : batch.vertices) {
        GlshimCapturedVertex o{};
        for (int k = 0; k < 4; ++k) {
            o.position[k] = v.position[k];
            o.color[k] = v.color[k];
            o.secondary_color[k] = v.secondaryColor[k];
            o.tex_coord[k] = v.texCoord[k];
        }
        o.edge_flag = v.edgeFlag ? 1 : 0;
        d.vertices.push_back(o);
    }
    draws.push_back(std::move(d));
}

}  // namespace glshim::backends
