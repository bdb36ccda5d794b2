// What the lighting equation reads besides the per-vertex inputs: validate's input (GL 2.1 §2.14.1).
#pragma once

#include <cstdint>

#include <glm/glm.hpp>

#include "state/lighting_state.hpp"

namespace glshim::validate {

// The API state groups lighting reads, as pointers and copies (no GL enums beyond the groups').
struct LightingInputs {
    const state::LightingGroup* lighting = nullptr;
    bool normalizeEnabled = false;
    bool rescaleNormalEnabled = false;
    glm::mat4 modelview{1.0f};
    glm::vec4 currentColor{1.0f};              // used when a batch has no colors
    glm::vec4 currentSecondaryColor{0, 0, 0, 1};  // the unlit secondary color
    // The generations of the lighting group and the modelview matrix when they are a context's
    // (state::Context::lightingGeneration, MatrixStack::generation): a cache re-derives only when
    // one moved. 0: not known, so a cache derives again.
    std::uint64_t lightingGeneration = 0;
    std::uint64_t modelviewGeneration = 0;
};

}  // namespace glshim::validate
