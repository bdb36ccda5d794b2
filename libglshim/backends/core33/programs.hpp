// Generated GLSL 3.30 programs of the core backend, one per ProgramKey, built on first use and cached (issue 4).
#pragma once

#include <GL/gl.h>

#include <cstdint>
#include <string>
#include <unordered_map>

#include <glm/glm.hpp>

namespace glshim::backends::core33 {

// Vertex attribute locations of every generated program (layout(location) in the vertex shader).
inline constexpr GLuint kPositionAttrib = 0, kColorAttrib = 1, kSecondaryColorAttrib = 2, kTexCoordAttrib = 3;
// The texture unit the emulated fixed-function texture is sampled from.
inline constexpr GLint kTextureUnit = 0;

// What selects a program: bools and enums only (architecture principle 1).
struct ProgramKey {
    GLenum primitive = GL_TRIANGLES;  // GL_POINTS, GL_LINES or GL_TRIANGLES
    bool flat = false;                // flat varyings (provoking vertex) instead of smooth
    bool colorSum = false;            // add the secondary color (separate specular or color sum, GL 2.1 §3.9)
    bool textured = false;            // GL_TEXTURE_2D on unit 0 with GL_MODULATE
    std::uint32_t packed() const;
};

struct ShaderSources {
    std::string vertex, fragment;
};
ShaderSources generateSources(const ProgramKey& key);

struct Program {
    GLuint id = 0;  // 0: the program failed to build (warned once), nothing is drawn with it
    GLint modelviewProjection = -1;
    GLint textureMatrix = -1;
    // The values last uploaded, so unchanged uniforms are not sent again.
    bool uploaded = false;
    glm::mat4 lastModelviewProjection{1.0f};
    glm::mat4 lastTextureMatrix{1.0f};
};

// Programs of one driver context (program objects may not be shared between contexts).
class ProgramCache {
public:
    // The program for key, built now if it is new; nullptr if it cannot be built.
    Program* get(const ProgramKey& key);
    std::size_t size() const { return programs_.size(); }

private:
    std::unordered_map<std::uint32_t, Program> programs_;
};

}  // namespace glshim::backends::core33
