// The program's own vertex stage (GL 2.1 §2.15 shaders, GL 4.1 §7.4 program pipelines,
// ARB_vertex_program) and the draws glshim passes through: whatever is not a fixed-function draw
// glshim lights reaches the driver as issued.
#include <GL/gl.h>
#include <GL/glext.h>

#include <vector>

#include "api/common.hpp"
#include "api/passthrough.hpp"
#include "api/forwarding.hpp"
#include "backends/forward/passthrough.hpp"

namespace glshim::api {
namespace {

using forward::Proc;

struct ShaderDriver {
    Proc<void (*)(GLenum, GLint*)> getIntegerv{"glGetIntegerv"};
    Proc<void (*)(GLuint, GLenum, GLint*)> getProgramiv{"glGetProgramiv"}, getShaderiv{"glGetShaderiv"},
        getProgramPipelineiv{"glGetProgramPipelineiv"};
    Proc<void (*)(GLuint, GLsizei, GLsizei*, GLuint*)> getAttachedShaders{"glGetAttachedShaders"};
    Proc<GLboolean (*)(GLuint)> isProgram{"glIsProgram"};
};

ShaderDriver& driver() {
    static ShaderDriver d;
    return d;
}

bool preFragment(GLint type) {
    return type == GL_VERTEX_SHADER || type == GL_GEOMETRY_SHADER || type == GL_TESS_CONTROL_SHADER ||
           type == GL_TESS_EVALUATION_SHADER;
}

// Whether linked program p has a stage before the fragment stage: its attached shaders (a
// program of glCreateShaderProgramv has none left and is recorded when it is made).
bool programHasVertexStage(Context& c, GLuint p) {
    auto& cache = c.shader.hasVertexStage;
    if (const auto it = cache.find(p); it != cache.end()) return it->second;
    ShaderDriver& d = driver();
    bool has = false;
    if (d.isProgram.get() && d.isProgram.get()(p) && d.getProgramiv.get() && d.getAttachedShaders.get() &&
        d.getShaderiv.get()) {
        GLint n = 0;
        d.getProgramiv.get()(p, GL_ATTACHED_SHADERS, &n);
        std::vector<GLuint> shaders(static_cast<std::size_t>(n > 0 ? n : 0));
        GLsizei got = 0;
        if (n > 0) d.getAttachedShaders.get()(p, n, &got, shaders.data());
        for (GLsizei i = 0; i < got && !has; ++i) {
            GLint type = 0;
            d.getShaderiv.get()(shaders[static_cast<std::size_t>(i)], GL_SHADER_TYPE, &type);
            has = preFragment(type);
        }
    }
    cache[p] = has;
    return has;
}

// The driver's program bindings, asked again.
void refresh(Context& c) {
    state::ShaderState& s = c.shader;
    s.stale = false;
    ShaderDriver& d = driver();
    if (!d.getIntegerv.get()) return;
    GLint program = 0;
    d.getIntegerv.get()(GL_CURRENT_PROGRAM, &program);
    s.program = static_cast<GLuint>(program);
    s.programHasVertexStage = s.program != 0 && programHasVertexStage(c, s.program);
    s.pipeline = 0;
    s.pipelineHasVertexStage = false;
    if (s.program == 0 && s.pipelineUsed && d.getProgramPipelineiv.get()) {
        GLint pipeline = 0;
        d.getIntegerv.get()(GL_PROGRAM_PIPELINE_BINDING, &pipeline);
        s.pipeline = static_cast<GLuint>(pipeline);
        if (s.pipeline != 0) {
            for (GLenum stage : {GL_VERTEX_SHADER, GL_GEOMETRY_SHADER}) {
                GLint p = 0;
                d.getProgramPipelineiv.get()(s.pipeline, stage, &p);
                s.pipelineHasVertexStage = s.pipelineHasVertexStage || p != 0;
            }
        }
    }
}

bool overDriver(const Context& c) { return c.driver(); }

// A shader command: the driver's bindings are asked again at the next draw.
void shaderCommand(Context* c, bool pipeline = false) {
    if (!c) return;
    c->shader.used = true;
    c->shader.pipelineUsed = c->shader.pipelineUsed || pipeline;
    c->shader.stale = true;
}

}  // namespace

bool vertexStageIsProgram(Context& c) {
    if (!overDriver(c)) return false;
    state::ShaderState& s = c.shader;
    if (s.vertexProgramEnabled) return true;
    if (!s.used) return false;
    if (s.stale) refresh(c);
    return s.program != 0 ? s.programHasVertexStage : s.pipelineHasVertexStage;
}

bool passThrough(Context& c) {
    if (!overDriver(c)) return false;
    if (vertexStageIsProgram(c)) return true;
    return c.backend == GLSHIM_BACKEND_FORWARD && !c.lighting().lightingEnabled;
}

void syncForPassThrough(Context& c) {
    const support::NonStopFloatingPoint nonStop;
    backends::DriverSync s = geometry::driverSync(c);
    backends::DriverLighting lighting;
    if (vertexStageIsProgram(c)) {
        lighting = geometry::driverLighting(c);
        s.lighting = &lighting;
    }
    c.backendImpl->sync(s);
}

}  // namespace glshim::api

using namespace glshim::api;
namespace fw = glshim::forward;

// ---- Program bindings (forwarded; glshim asks the driver at the next draw) ----------------------

#define GLSHIM_SHADER_COMMAND(ret, name, params, args, pipeline, after)                             \
    GLSHIM_EXPORT ret name params {                                                                 \
        GLSHIM_ENTRY(name, GLSHIM_UNPAREN args);                                                    \
        Context* c = ctx();                                                                         \
        if (!glshim::api::beforeCall(glshim::api::kCoreProfile, #name)) return decltype(::name args)(); \
        shaderCommand(c, pipeline);                                                                 \
        after;                                                                                      \
        GLSHIM_CALL_DRIVER(name, GLSHIM_UNPAREN args);                                              \
    }
#define GLSHIM_UNPAREN(...) __VA_ARGS__

GLSHIM_SHADER_COMMAND(void, glUseProgram, (GLuint program), (program), false, (void)0)
GLSHIM_SHADER_COMMAND(void, glUseProgramObjectARB, (GLhandleARB program), (program), false, (void)0)
GLSHIM_SHADER_COMMAND(void, glLinkProgram, (GLuint program), (program), false,
                      if (c) c->shader.hasVertexStage.erase(program))
GLSHIM_SHADER_COMMAND(void, glLinkProgramARB, (GLhandleARB program), (program), false,
                      if (c) c->shader.hasVertexStage.erase(program))
GLSHIM_SHADER_COMMAND(void, glDeleteProgram, (GLuint program), (program), false, (void)0)
GLSHIM_SHADER_COMMAND(void, glDeleteObjectARB, (GLhandleARB object), (object), false, (void)0)
GLSHIM_SHADER_COMMAND(void, glBindProgramPipeline, (GLuint pipeline), (pipeline), true, (void)0)
GLSHIM_SHADER_COMMAND(void, glUseProgramStages, (GLuint pipeline, GLbitfield stages, GLuint program),
                      (pipeline, stages, program), true, (void)0)

// NOTE: the program glCreateShaderProgramv makes keeps no attached shader: its stage is known here.
GLSHIM_EXPORT GLuint glCreateShaderProgramv(GLenum type, GLsizei count, const GLchar* const* strings) {
    GLSHIM_ENTRY(glCreateShaderProgramv, type, count, strings);
    Context* c = ctx();
    if (!glshim::api::beforeCall(glshim::api::kCoreProfile, "glCreateShaderProgramv")) return 0;
    shaderCommand(c);
    static constinit fw::Proc<decltype(&::glCreateShaderProgramv)> driverFn("glCreateShaderProgramv");
    auto* f = driverFn.get();
    const GLuint program = f ? f(type, count, strings) : 0;
    if (c && program != 0) c->shader.hasVertexStage[program] = type != GL_FRAGMENT_SHADER;
    return program;
}
