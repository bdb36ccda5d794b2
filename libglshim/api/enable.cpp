// glEnable, glDisable, glIsEnabled, glFrontFace: GL 2.1 §2.14.1, §2.14.3, §2.11.3, §3.5.1, Table 6.x.
#include "api/common.hpp"
#include "api/lists.hpp"
#include "api/arrays.hpp"
#include "api/enables.hpp"

namespace glshim::api {

// GL 2.1 (and later compatibility) capabilities glshim records without interpreting, with their
// initial values. Anything not here and not owned below is GL_INVALID_ENUM.
bool otherCapInitial(GLenum cap, bool* initial) {
    switch (cap) {
        case GL_DITHER:
        case GL_MULTISAMPLE: *initial = true; return true;
        case GL_ALPHA_TEST: case GL_AUTO_NORMAL: case GL_BLEND: case GL_CLIP_PLANE0: case GL_CLIP_PLANE1:
        case GL_CLIP_PLANE2: case GL_CLIP_PLANE3: case GL_CLIP_PLANE4: case GL_CLIP_PLANE5:
        case GL_COLOR_LOGIC_OP: case GL_CULL_FACE: case GL_DEPTH_TEST: case GL_FOG: case GL_INDEX_LOGIC_OP:
        case GL_LINE_SMOOTH: case GL_LINE_STIPPLE: case GL_MAP1_COLOR_4: case GL_MAP1_INDEX:
        case GL_MAP1_NORMAL: case GL_MAP1_TEXTURE_COORD_1: case GL_MAP1_TEXTURE_COORD_2:
        case GL_MAP1_TEXTURE_COORD_3: case GL_MAP1_TEXTURE_COORD_4: case GL_MAP1_VERTEX_3:
        case GL_MAP1_VERTEX_4: case GL_MAP2_COLOR_4: case GL_MAP2_INDEX: case GL_MAP2_NORMAL:
        case GL_MAP2_TEXTURE_COORD_1: case GL_MAP2_TEXTURE_COORD_2: case GL_MAP2_TEXTURE_COORD_3:
        case GL_MAP2_TEXTURE_COORD_4: case GL_MAP2_VERTEX_3: case GL_MAP2_VERTEX_4: case GL_POINT_SMOOTH:
        case GL_POINT_SPRITE: case GL_POLYGON_OFFSET_FILL: case GL_POLYGON_OFFSET_LINE:
        case GL_POLYGON_OFFSET_POINT: case GL_POLYGON_SMOOTH: case GL_POLYGON_STIPPLE:
        case GL_SAMPLE_ALPHA_TO_COVERAGE: case GL_SAMPLE_ALPHA_TO_ONE: case GL_SAMPLE_COVERAGE:
        case GL_SCISSOR_TEST: case GL_STENCIL_TEST: case GL_TEXTURE_1D: case GL_TEXTURE_2D:
        case GL_TEXTURE_3D: case GL_TEXTURE_CUBE_MAP: case GL_TEXTURE_GEN_S: case GL_TEXTURE_GEN_T:
        case GL_TEXTURE_GEN_R: case GL_TEXTURE_GEN_Q: case GL_VERTEX_PROGRAM_POINT_SIZE:
        case GL_VERTEX_PROGRAM_TWO_SIDE: case GL_COLOR_TABLE: case GL_CONVOLUTION_1D:
        case GL_CONVOLUTION_2D: case GL_SEPARABLE_2D: case GL_HISTOGRAM: case GL_MINMAX:
        case GL_POST_CONVOLUTION_COLOR_TABLE: case GL_POST_COLOR_MATRIX_COLOR_TABLE:
        case GL_RASTERIZER_DISCARD: case GL_PRIMITIVE_RESTART: case GL_DEPTH_CLAMP:
        case GL_FRAMEBUFFER_SRGB: case GL_TEXTURE_CUBE_MAP_SEAMLESS: case GL_TEXTURE_RECTANGLE:
            *initial = false;
            return true;
        default: return false;
    }
}

namespace {

// The flag for cap in the lighting group g, or nullptr.
template <typename Group>
auto* lightingFlag(Group& g, GLenum cap) {
    if (cap >= GL_LIGHT0 && cap < GL_LIGHT0 + state::kMaxLights) return &g.lightEnabled[cap - GL_LIGHT0];
    if (cap == GL_LIGHTING) return &g.lightingEnabled;
    return cap == GL_COLOR_MATERIAL ? &g.colorMaterialEnabled : nullptr;
}

// The flag for cap in c's other groups, or nullptr.
template <typename Ctx>
auto* otherFlag(Ctx& c, GLenum cap) {
    if (cap == GL_NORMALIZE) return &c.transform.normalizeEnabled;
    if (cap == GL_RESCALE_NORMAL) return &c.transform.rescaleNormalEnabled;
    return cap == GL_COLOR_SUM ? &c.other.colorSumEnabled : nullptr;
}

}  // namespace

const bool* ownedEnable(const Context& c, GLenum cap) {
    if (const bool* f = lightingFlag(c.lighting(), cap)) return f;
    return otherFlag(c, cap);
}

bool* editOwnedEnable(Context& c, GLenum cap) {
    if (lightingFlag(c.lighting(), cap)) return lightingFlag(c.editLighting(), cap);
    return otherFlag(c, cap);
}

bool queryEnable(Context& c, GLenum cap, bool* value) {
    if (const bool* owned = ownedEnable(c, cap)) {
        *value = *owned;
        return true;
    }
    // NOTE: on the forward backend every other capability is the driver's (per texture unit
    // where GL says so): it answers.
    if (c.backend == GLSHIM_BACKEND_FORWARD && c.backendImpl) return false;
    bool initial = false;
    if (!otherCapInitial(cap, &initial)) return false;
    const auto it = c.other.caps.find(cap);
    *value = it == c.other.caps.end() ? initial : it->second;
    return true;
}

namespace {

void setEnable(GLenum cap, bool value) {
    Context* c = ctxOutsideBeginEnd();
    if (!c) return;
    if (const bool* owned = ownedEnable(*c, cap)) {
        const bool was = *owned;
        if (was == value) return;
        *editOwnedEnable(*c, cap) = value;
        // NOTE: enabling color material copies the current color at once (GL 2.1 §2.14.3).
        if (cap == GL_COLOR_MATERIAL && value && !was) applyColorMaterial(*c);
        return;
    }
    bool initial = false;
    const bool forwards = c->driver();
    if (cap == GL_VERTEX_PROGRAM_ARB) {
        c->shader.vertexProgramEnabled = value;  // the vertex stage is the program's
        c->shader.used = true;
    }
    if (value && cap >= GL_TEXTURE_GEN_S && cap <= GL_TEXTURE_GEN_Q) c->texgenUsed = true;
    if (cap == GL_PRIMITIVE_RESTART) c->primitiveRestartUsed |= state::kRestart;
    if (cap == GL_PRIMITIVE_RESTART_FIXED_INDEX) c->primitiveRestartUsed |= state::kRestartFixed;
    if (forwards && c->backend == GLSHIM_BACKEND_FORWARD) return c->driver()->enableCap(cap, value);
    if (!otherCapInitial(cap, &initial)) {
        // Unknown to glshim: the driver's to accept or reject.
        if (forwards) return c->driver()->enableCap(cap, value);
        return c->setError(GL_INVALID_ENUM);
    }
    c->other.caps[cap] = value;
    if (forwards) c->driver()->enableCap(cap, value);
}

}  // namespace
}  // namespace glshim::api

using namespace glshim::api;

GLSHIM_EXPORT void glEnable(GLenum cap) {
    GLSHIM_ENTRY(glEnable, cap);
    GLSHIM_COMPILE(glEnable(cap));
    setEnable(cap, true); }
GLSHIM_EXPORT void glDisable(GLenum cap) {
    GLSHIM_ENTRY(glDisable, cap);
    GLSHIM_COMPILE(glDisable(cap));
    setEnable(cap, false); }

GLSHIM_EXPORT GLboolean glIsEnabled(GLenum cap) {
    GLSHIM_ENTRY(glIsEnabled, cap);
    Context* c = ctxOutsideBeginEnd();
    if (!c) return GL_FALSE;
    bool v = false;
    if (!queryEnable(*c, cap, &v) && !queryClientEnable(*c, cap, &v)) {
        GLboolean driver = GL_FALSE;
        if (c->driver() && c->driver()->isEnabledCap(cap, &driver)) return driver;
        c->setError(GL_INVALID_ENUM);
        return GL_FALSE;
    }
    return v ? GL_TRUE : GL_FALSE;
}

GLSHIM_EXPORT void glFrontFace(GLenum mode) {
    GLSHIM_ENTRY(glFrontFace, mode);
    GLSHIM_COMPILE(glFrontFace(mode));
    Context* c = ctxOutsideBeginEnd();
    if (!c) return;
    if (mode != GL_CW && mode != GL_CCW) return c->setError(GL_INVALID_ENUM);
    c->polygon.frontFace = mode;
}
