// The current values of GL_CURRENT_BIT glshim owns (GL 2.1 §2.7, Table 6.5).
#pragma once

#include <GL/gl.h>

#include <array>

#include <glm/glm.hpp>

#include "state/client_arrays.hpp"

namespace glshim::state {

// GL_CURRENT_BIT (the parts glshim owns): Table 6.5.
// NOTE: written only through Context::write* (or api::setCurrentColor), which note the write for
// the pipeline: an open immediate-mode batch keeps one shared value of an attribute until then.
struct CurrentGroup {
    glm::vec4 color{1.0f, 1.0f, 1.0f, 1.0f};
    glm::vec4 secondaryColor{0.0f, 0.0f, 0.0f, 1.0f};
    glm::vec3 normal{0.0f, 0.0f, 1.0f};
    glm::vec4 texCoord{0.0f, 0.0f, 0.0f, 1.0f};  // texture unit 0
    bool edgeFlag = true;
    // Texture units 1 … (glMultiTexCoord), and the fog coordinate (glFogCoord): carried for the
    // driver, never read by lighting.
    std::array<glm::vec4, kMaxTextureCoords - 1> unitTexCoords = initialTexCoords();
    float fogCoord = 0.0f;
    bool operator==(const CurrentGroup&) const = default;

    static std::array<glm::vec4, kMaxTextureCoords - 1> initialTexCoords() {
        std::array<glm::vec4, kMaxTextureCoords - 1> t{};
        t.fill(glm::vec4(0.0f, 0.0f, 0.0f, 1.0f));
        return t;
    }
    glm::vec4& texCoordOf(GLuint unit) { return unit == 0 ? texCoord : unitTexCoords[unit - 1]; }
    const glm::vec4& texCoordOf(GLuint unit) const { return unit == 0 ? texCoord : unitTexCoords[unit - 1]; }
};

}  // namespace glshim::state
