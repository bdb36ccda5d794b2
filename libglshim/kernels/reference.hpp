// The scalar reference evaluator: a literal transcription of GL 2.1 §2.14.1 in double (the oracle).
#pragma once

#include <cstddef>

#include <glm/glm.hpp>

#include "state/lighting_state.hpp"

namespace glshim::kernels {

// Everything the lighting equation reads besides the per-vertex inputs.
struct ReferenceInputs {
    const state::LightingGroup* lighting = nullptr;
    bool normalizeEnabled = false;
    bool rescaleNormalEnabled = false;
    glm::mat4 modelview{1.0f};
    glm::vec4 currentColor{1.0f};              // used when a batch has no colors
    glm::vec4 currentSecondaryColor{0, 0, 0, 1};  // the unlit secondary color
};

// A batch of object-space vertices in SoA-friendly packed arrays.
struct VertexBatch {
    std::size_t count = 0;
    const float* position = nullptr;  // 4 per vertex
    const float* normal = nullptr;    // 3 per vertex
    const float* color = nullptr;     // 4 per vertex, or nullptr for the current color
};

// RGBA outputs, 4 floats per vertex; any may be nullptr.
struct LitColors {
    float* frontPrimary = nullptr;
    float* frontSecondary = nullptr;
    float* backPrimary = nullptr;
    float* backSecondary = nullptr;
};

void lightReference(const ReferenceInputs& in, const VertexBatch& batch, const LitColors& out);

}  // namespace glshim::kernels
