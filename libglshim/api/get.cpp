// glGet{Boolean,Integer,Float,Double}v and glGetError: GL 2.1 §6.1.1–6.1.2, §2.5, state tables 6.5–6.14.
#include <type_traits>

#include "api/common.hpp"
#include "api/arrays.hpp"
#include "api/enables.hpp"

namespace glshim::api {
namespace {

// How a value converts between the get forms (GL 2.1 §6.1.2).
enum class Kind { Bool, Int, Enum, Float, Color };

struct Query {
    Kind kind = Kind::Float;
    GLenum error = GL_NO_ERROR;  // the query itself is an error (nothing is written)
    int count = 0;
    double v[16] = {};
};

void putMatrix(Query& q, const glm::mat4& m, bool transpose) {
    q.kind = Kind::Float;
    q.count = 16;
    for (int col = 0; col < 4; ++col)
        for (int row = 0; row < 4; ++row) q.v[transpose ? row * 4 + col : col * 4 + row] = m[col][row];
}

template <typename V>
void put(Query& q, Kind kind, const V& vec, int n) {
    q.kind = kind;
    q.count = n;
    for (int k = 0; k < n; ++k) q.v[k] = static_cast<double>(vec[k]);
}

// Integer state (counts, enums, names) as GLint. NOTE: names are unsigned (a list base or a
// buffer name may be ≥ 2^31): they come back as their 32-bit pattern, as a C cast would give,
// where converting the double directly would be undefined behaviour.
GLint integerBits(double v) {
    if (!(std::fabs(v) < 4294967296.0)) return clampToInt(v);
    return static_cast<GLint>(static_cast<std::uint32_t>(static_cast<std::int64_t>(v)));
}

void put1(Query& q, Kind kind, double v) {
    q.kind = kind;
    q.count = 1;
    q.v[0] = v;
}

bool query(Context& c, GLenum pname, Query& q) {
    switch (pname) {
        case GL_TEXTURE_MATRIX:
        case GL_TRANSPOSE_TEXTURE_MATRIX:
        case GL_TEXTURE_STACK_DEPTH:
        case GL_CURRENT_TEXTURE_COORDS:
            // NOTE: a texture unit without texture coordinates has no such state (GL 2.1 §6.1.2).
            if (c.activeTexture >= state::kMaxTextureCoords) {
                q.error = GL_INVALID_OPERATION;
                return true;
            }
            break;
        default: break;
    }
    bool enabled = false;
    if (queryEnable(c, pname, &enabled)) {
        put1(q, Kind::Bool, enabled ? 1.0 : 0.0);
        return true;
    }
    // Client arrays and buffer bindings are glshim's, never the driver's (the forward backend
    // changes the driver's own arrays while drawing).
    if (queryClientArrays(c, pname, q.v, &q.count)) {
        q.kind = Kind::Int;
        return true;
    }
    const state::LightingGroup& g = c.lighting();
    switch (pname) {
        case GL_LIGHT_MODEL_AMBIENT: put(q, Kind::Color, g.modelAmbient, 4); return true;
        case GL_LIGHT_MODEL_LOCAL_VIEWER: put1(q, Kind::Bool, g.localViewer); return true;
        case GL_LIGHT_MODEL_TWO_SIDE: put1(q, Kind::Bool, g.twoSide); return true;
        case GL_LIGHT_MODEL_COLOR_CONTROL: put1(q, Kind::Enum, g.colorControl); return true;
        case GL_COLOR_MATERIAL_FACE: put1(q, Kind::Enum, g.colorMaterialFace); return true;
        case GL_COLOR_MATERIAL_PARAMETER: put1(q, Kind::Enum, g.colorMaterialMode); return true;
        case GL_SHADE_MODEL: put1(q, Kind::Enum, g.shadeModel); return true;
        case GL_FRONT_FACE: put1(q, Kind::Enum, c.polygon.frontFace); return true;
        case GL_MATRIX_MODE: put1(q, Kind::Enum, c.transform.matrixMode); return true;
        case GL_MAX_LIGHTS: put1(q, Kind::Int, state::kMaxLights); return true;
        case GL_CURRENT_NORMAL: put(q, Kind::Color, c.current.normal, 3); return true;
        case GL_CURRENT_COLOR: put(q, Kind::Color, c.current.color, 4); return true;
        case GL_CURRENT_SECONDARY_COLOR: put(q, Kind::Color, c.current.secondaryColor, 4); return true;
        case GL_CURRENT_TEXTURE_COORDS: put(q, Kind::Float, c.current.texCoordOf(c.activeTexture), 4); return true;
        case GL_CURRENT_FOG_COORD: put1(q, Kind::Float, c.current.fogCoord); return true;
        case GL_EDGE_FLAG: put1(q, Kind::Bool, c.current.edgeFlag); return true;
        case GL_MODELVIEW_MATRIX: putMatrix(q, c.modelview.top(), false); return true;
        case GL_PROJECTION_MATRIX: putMatrix(q, c.projection.top(), false); return true;
        case GL_TEXTURE_MATRIX: putMatrix(q, c.texture().top(), false); return true;
        case GL_TRANSPOSE_MODELVIEW_MATRIX: putMatrix(q, c.modelview.top(), true); return true;
        case GL_TRANSPOSE_PROJECTION_MATRIX: putMatrix(q, c.projection.top(), true); return true;
        case GL_TRANSPOSE_TEXTURE_MATRIX: putMatrix(q, c.texture().top(), true); return true;
        case GL_MODELVIEW_STACK_DEPTH: put1(q, Kind::Int, c.modelview.depth()); return true;
        case GL_PROJECTION_STACK_DEPTH: put1(q, Kind::Int, c.projection.depth()); return true;
        case GL_TEXTURE_STACK_DEPTH: put1(q, Kind::Int, c.texture().depth()); return true;
        case GL_MAX_MODELVIEW_STACK_DEPTH: put1(q, Kind::Int, c.modelview.maxDepth); return true;
        case GL_MAX_PROJECTION_STACK_DEPTH: put1(q, Kind::Int, c.projection.maxDepth); return true;
        case GL_MAX_TEXTURE_STACK_DEPTH: put1(q, Kind::Int, c.textures[0].maxDepth); return true;
        case GL_ACTIVE_TEXTURE: put1(q, Kind::Enum, GL_TEXTURE0 + c.activeTexture); return true;
        case GL_ATTRIB_STACK_DEPTH: put1(q, Kind::Int, static_cast<double>(c.attribStack.size())); return true;
        case GL_MAX_ATTRIB_STACK_DEPTH: put1(q, Kind::Int, c.maxAttribStackDepth); return true;
        case GL_VIEWPORT: put(q, Kind::Int, c.viewport.viewport, 4); return true;
        case GL_MAX_VIEWPORT_DIMS: {
            const int dims[2] = {state::kMaxViewportDim, state::kMaxViewportDim};
            put(q, Kind::Int, dims, 2);
            return true;
        }
        case GL_DEPTH_RANGE: put(q, Kind::Color, c.viewport.depthRange, 2); return true;
        case GL_LIST_INDEX: put1(q, Kind::Int, c.lists.compiling ? c.lists.compilingName : 0); return true;
        case GL_LIST_MODE: put1(q, Kind::Enum, c.lists.compiling ? c.lists.compilingMode : 0); return true;
        case GL_LIST_BASE: put1(q, Kind::Int, c.lists.listBase); return true;
        case GL_MAX_LIST_NESTING: put1(q, Kind::Int, api::kMaxListNesting); return true;
        default: return false;
    }
}

template <typename T>
void get(GLenum pname, T* out) {
    const support::NonStopFloatingPoint nonStop;  // widening a stored signaling NaN raises invalid
    Context* c = ctxOutsideBeginEnd();
    if (!c) return;
    Query q;
    if (!query(*c, pname, q)) {
        // Not glshim's state: the driver's answer, if there is a driver.
        if (out && c->driver()) {
            bool answered = false;
            if constexpr (std::is_same_v<T, GLboolean>) answered = c->driver()->getBooleanv(pname, out);
            else if constexpr (std::is_same_v<T, GLint>) answered = c->driver()->getIntegerv(pname, out);
            else if constexpr (std::is_same_v<T, GLfloat>) answered = c->driver()->getFloatv(pname, out);
            else answered = c->driver()->getDoublev(pname, out);
            if (answered) return;
        }
        return c->setError(GL_INVALID_ENUM);
    }
    if (q.error != GL_NO_ERROR) return c->setError(q.error);
    if (!out) return c->setError(GL_INVALID_VALUE);
    for (int k = 0; k < q.count; ++k) {
        const double v = q.v[k];
        if constexpr (std::is_same_v<T, GLboolean>) {
            out[k] = v != 0.0 ? GL_TRUE : GL_FALSE;  // NaN != 0 too
        } else if constexpr (std::is_same_v<T, GLint>) {
            switch (q.kind) {
                case Kind::Color: out[k] = colorToInt(static_cast<float>(v)); break;
                case Kind::Float: out[k] = roundToInt(v); break;
                default: out[k] = integerBits(v); break;
            }
        } else {
            out[k] = static_cast<T>(v);
        }
    }
}

}  // namespace
}  // namespace glshim::api

using namespace glshim::api;

GLSHIM_EXPORT void glGetBooleanv(GLenum pname, GLboolean* data) {
    GLSHIM_ENTRY(glGetBooleanv, pname, data);
    get(pname, data);
}
GLSHIM_EXPORT void glGetIntegerv(GLenum pname, GLint* data) {
    GLSHIM_ENTRY(glGetIntegerv, pname, data);
    get(pname, data);
}
GLSHIM_EXPORT void glGetFloatv(GLenum pname, GLfloat* data) {
    GLSHIM_ENTRY(glGetFloatv, pname, data);
    get(pname, data);
}
GLSHIM_EXPORT void glGetDoublev(GLenum pname, GLdouble* data) {
    GLSHIM_ENTRY(glGetDoublev, pname, data);
    get(pname, data);
}

GLSHIM_EXPORT GLenum glGetError(void) {
    GLSHIM_ENTRY(glGetError);
    Context* c = ctx();
    if (!c) return GL_NO_ERROR;
    if (c->insideBeginEnd) {
        c->setError(GL_INVALID_OPERATION);
        return GL_NO_ERROR;
    }
    // glshim's pending error first, then the driver's (issue: queries merge cleanly).
    const GLenum e = c->error;
    c->error = GL_NO_ERROR;
    if (e != GL_NO_ERROR) return e;
    return c->driver() ? c->driver()->takeError() : GL_NO_ERROR;
}
