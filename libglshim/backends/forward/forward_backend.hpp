// The forward backend: lit primitives drawn by the driver below glshim with its lighting off (issue: drop-in).
#pragma once

#include "backends/backend.hpp"

namespace glshim::backends {

class ForwardBackend final : public Backend {
public:
    ForwardBackend() : Backend(&driver_) {}

    void drawPrimitives(const PrimitiveBatch& batch) override;
    bool drawsDirect() const override;
    void drawDirect(const DirectDraw& draw) override;
    void sync(const DriverSync& s) override;
    void driverLightingChanged() override { lightingSynced_ = false; }
    void driverCurrentChanged() override { currentSynced_ = false; }

private:
    // The driver restored its copies of state glshim syncs (glPopAttrib: viewport, front face,
    // colors, lighting): they are given again before their next use.
    void noteRestores();
    void loadMatrices(const glm::mat4& modelview, const glm::mat4& projection);
    void syncLighting(const DriverLighting& l, std::uint64_t generation);
    DriverPassthrough driver_{DriverPassthrough::Profile::Compatibility};
    std::uint64_t restoresSeen_ = 0;
    bool synced_ = false;
    DriverSync last_;
    bool lightingSynced_ = false;
    bool currentSynced_ = false;  // last_'s current values are the driver's
    DriverLighting lastLighting_;
    // The generations of the state the driver's matrices and lighting were given from
    // (DriverSync; 0: not known, the values are compared).
    std::uint64_t modelviewGeneration_ = 0, projectionGeneration_ = 0, lightingGeneration_ = 0;
    std::array<std::uint64_t, DriverSync::kTextureUnits> textureGenerations_{};
};

}  // namespace glshim::backends
