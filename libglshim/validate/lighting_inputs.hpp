// What the lighting equation reads besides the per-vertex inputs: validate's input (GL 2.1 §2.14.1).
#pragma once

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
};

}  // namespace glshim::validate
