// GLSL 3.30 programs for lit primitives: MVP transform, flat or smooth colors, GL_MODULATE texturing and the color sum (GL 2.1 §3.8.13, §3.9).
#include "backends/core33/programs.hpp"

#include <vector>

#include "backends/core33/core_driver.hpp"
#include "support/log.hpp"

namespace glshim::backends::core33 {

std::uint32_t ProgramKey::packed() const {
    const std::uint32_t prim = primitive == GL_POINTS ? 0u : primitive == GL_LINES ? 1u : 2u;
    return prim | (flat ? 4u : 0u) | (colorSum ? 8u : 0u) | (textured ? 16u : 0u);
}

ShaderSources generateSources(const ProgramKey& key) {
    // NOTE: glshim hands colors already lit, chosen (front/back) and clamped; with flat shading
    // every vertex of a primitive carries its provoking vertex's colors, and `flat` varyings
    // make sure no interpolation can ever mix them.
    const std::string q = key.flat ? "flat " : "";
    const std::string loc = "layout(location = ";
    ShaderSources s;
    s.vertex = "#version 330 core\n";
    s.vertex += loc + std::to_string(kPositionAttrib) + ") in vec4 aPosition;\n";
    s.vertex += loc + std::to_string(kColorAttrib) + ") in vec4 aColor;\n";
    if (key.colorSum) s.vertex += loc + std::to_string(kSecondaryColorAttrib) + ") in vec4 aSecondaryColor;\n";
    if (key.textured) s.vertex += loc + std::to_string(kTexCoordAttrib) + ") in vec4 aTexCoord;\n";
    s.vertex += "uniform mat4 uModelviewProjection;\n";
    if (key.textured) s.vertex += "uniform mat4 uTextureMatrix;\n";
    s.vertex += q + "out vec4 vColor;\n";
    if (key.colorSum) s.vertex += q + "out vec3 vSecondaryColor;\n";
    if (key.textured) s.vertex += "out vec4 vTexCoord;\n";
    s.vertex += "void main() {\n";
    s.vertex += "    gl_Position = uModelviewProjection * aPosition;\n";
    s.vertex += "    vColor = aColor;\n";
    if (key.colorSum) s.vertex += "    vSecondaryColor = aSecondaryColor.rgb;\n";
    if (key.textured) s.vertex += "    vTexCoord = uTextureMatrix * aTexCoord;\n";
    s.vertex += "}\n";

    s.fragment = "#version 330 core\n";
    s.fragment += q + "in vec4 vColor;\n";
    if (key.colorSum) s.fragment += q + "in vec3 vSecondaryColor;\n";
    if (key.textured) s.fragment += "in vec4 vTexCoord;\nuniform sampler2D uTexture;\n";
    s.fragment += "layout(location = 0) out vec4 fragColor;\n";
    s.fragment += "void main() {\n";
    s.fragment += "    vec4 c = vColor;\n";
    // GL_MODULATE (GL 2.1 §3.8.13, Table 3.22): Cv = Cf Ct, Av = Af At; s/q, t/q (GL 2.1 §3.8.8).
    if (key.textured) s.fragment += "    c *= textureProj(uTexture, vTexCoord);\n";
    // The color sum follows texturing (GL 2.1 §3.9); the secondary alpha is not added.
    if (key.colorSum) s.fragment += "    c.rgb += vSecondaryColor;\n";
    s.fragment += "    fragColor = clamp(c, 0.0, 1.0);\n";
    s.fragment += "}\n";
    return s;
}

namespace {

std::string infoLog(GLuint object, bool program) {
    CoreDriver& d = coreDriver();
    GLint length = 0;
    (program ? d.getProgramiv.get() : d.getShaderiv.get())(object, GL_INFO_LOG_LENGTH, &length);
    if (length <= 1) return "(no log)";
    std::vector<GLchar> log(static_cast<std::size_t>(length));
    (program ? d.getProgramInfoLog.get() : d.getShaderInfoLog.get())(object, length, nullptr, log.data());
    return std::string(log.data());
}

GLuint compile(GLenum type, const std::string& source) {
    CoreDriver& d = coreDriver();
    const GLuint shader = d.createShader.get()(type);
    if (!shader) return 0;
    const GLchar* text = source.c_str();
    d.shaderSource.get()(shader, 1, &text, nullptr);
    d.compileShader.get()(shader);
    GLint ok = GL_FALSE;
    d.getShaderiv.get()(shader, GL_COMPILE_STATUS, &ok);
    if (!ok) {
        support::warnOnce(std::string("core backend: a generated ") + (type == GL_VERTEX_SHADER ? "vertex" : "fragment") +
                        " shader does not compile: " + infoLog(shader, false));
        d.deleteShader.get()(shader);
        return 0;
    }
    return shader;
}

Program build(const ProgramKey& key) {
    CoreDriver& d = coreDriver();
    Program p;
    const ShaderSources src = generateSources(key);
    const GLuint vs = compile(GL_VERTEX_SHADER, src.vertex);
    const GLuint fs = vs ? compile(GL_FRAGMENT_SHADER, src.fragment) : 0;
    if (!vs || !fs) {
        if (vs) d.deleteShader.get()(vs);
        return p;
    }
    const GLuint prog = d.createProgram.get()();
    d.attachShader.get()(prog, vs);
    d.attachShader.get()(prog, fs);
    d.linkProgram.get()(prog);
    // Flagged for deletion, the shaders go away with the program.
    d.deleteShader.get()(vs);
    d.deleteShader.get()(fs);
    GLint ok = GL_FALSE;
    d.getProgramiv.get()(prog, GL_LINK_STATUS, &ok);
    if (!ok) {
        support::warnOnce("core backend: a generated program does not link: " + infoLog(prog, true));
        d.deleteProgram.get()(prog);
        return p;
    }
    p.id = prog;
    p.modelviewProjection = d.getUniformLocation.get()(prog, "uModelviewProjection");
    p.textureMatrix = d.getUniformLocation.get()(prog, "uTextureMatrix");
    if (key.textured) {
        // The sampler never changes: set it once, with the program bound (the caller restores
        // the program binding around every use of the cache).
        d.useProgram.get()(prog);
        d.uniform1i.get()(d.getUniformLocation.get()(prog, "uTexture"), kTextureUnit);
    }
    support::logDebug("core backend: built program " + std::to_string(prog) + " for key " +
                    std::to_string(key.packed()));
    return p;
}

}  // namespace

Program* ProgramCache::get(const ProgramKey& key) {
    const std::uint32_t k = key.packed();
    auto it = programs_.find(k);
    if (it == programs_.end()) it = programs_.emplace(k, build(key)).first;
    return it->second.id ? &it->second : nullptr;
}

}  // namespace glshim::backends::core33
