// Texture units and the attributes glshim carries but never lights: glActiveTexture (per-unit
// texture matrices), glMultiTexCoord, glFogCoord (GL 2.1 §2.7, §2.11.2, §3.8.17).
#include <type_traits>

#include "api/common.hpp"
#include "api/lists.hpp"
#include "api/forwarding.hpp"

namespace glshim::api {
namespace {

namespace fw = glshim::forward;

// Writes texture coordinates of `unit` (0: what glTexCoord writes) or the fog coordinate
// (unit < 0), as current values, or into the list being compiled.
void carried(Context& c, int unit, const glm::vec4& v) {
    geometry::VertexIn none;  // the extra attributes travel beside a VertexIn (lists.cpp)
    const unsigned bit = unit < 0    ? geometry::kAttrFogCoord
                         : unit == 0 ? geometry::kAttrTexCoord
                                     : geometry::unitTexCoordBit(static_cast<unsigned>(unit));
    if (unit == 0) {
        none.texCoord = v;
        if (recordAttrib(c, bit, none, [v](Context&) { glTexCoord4fv(&v[0]); })) return;
        return c.writeTexCoord(v);
    }
    // NOTE: between glBegin and glEnd of a list the write keeps its place among the vertices (a
    // command before the next one), so each vertex of the replay takes its own value.
    if (recordCommand(c, [unit, v](Context&) {
            if (unit < 0) glFogCoordf(v.x);
            else glMultiTexCoord4fv(GL_TEXTURE0 + static_cast<GLenum>(unit), &v[0]);
        }))
        return;
    if (unit < 0) c.current.fogCoord = v.x;
    else c.current.unitTexCoords[static_cast<std::size_t>(unit - 1)] = v;
    c.currentWritten |= bit;
}

template <int N, typename T>
void multiTexCoord(GLenum target, const T* v) {
    const support::NonStopFloatingPoint nonStop;
    Context* c = ctx();  // legal between Begin and End
    if (!c) return;
    if (!v) return nullArgument(*c);
    // NOTE: a unit without texture coordinates is GL_INVALID_ENUM (GL 2.1 §2.7).
    if (target < GL_TEXTURE0 || target >= GL_TEXTURE0 + state::kMaxTextureCoords) {
        if (recordCommand(*c, [](Context& cc) { cc.setError(GL_INVALID_ENUM); })) return;
        return c->setError(GL_INVALID_ENUM);
    }
    glm::vec4 t(0.0f, 0.0f, 0.0f, 1.0f);
    for (int k = 0; k < N; ++k) t[k] = static_cast<float>(v[k]);  // texture coordinates convert directly
    carried(*c, static_cast<int>(target - GL_TEXTURE0), t);
}

template <typename T>
void fogCoord(const T* v) {
    const support::NonStopFloatingPoint nonStop;
    Context* c = ctx();
    if (!c) return;
    if (!v) return nullArgument(*c);
    carried(*c, -1, glm::vec4(static_cast<float>(v[0]), 0.0f, 0.0f, 1.0f));
}

// glActiveTexture: the unit glshim's texture matrix commands and glGet name; the driver keeps its
// own selection (textures, environments, enables) in step.
void activeTexture(GLenum texture) {
    if (Context* rc = ctx(); rc && recordCommand(*rc, [texture](Context&) { glActiveTexture(texture); })) return;
    Context* c = ctxOutsideBeginEnd();
    if (!c) return;
    if (c->driver()) {
        if (!glshim::api::beforeCall(glshim::api::kCoreProfile, "glActiveTexture")) return;
        static constinit fw::Proc<void (*)(GLenum)> driverFn("glActiveTexture");
        if (auto* f = driverFn.get()) f(texture);
        // The driver's range of units (its combined image units) decides what is accepted.
        GLint unit = GL_TEXTURE0;
        c->driver()->getIntegerv(GL_ACTIVE_TEXTURE, &unit);
        c->activeTexture = static_cast<GLuint>(unit - GL_TEXTURE0);
        return;
    }
    if (texture < GL_TEXTURE0 || texture >= GL_TEXTURE0 + state::kMaxTextureCoords) return c->setError(GL_INVALID_ENUM);
    c->activeTexture = texture - GL_TEXTURE0;
}

}  // namespace
}  // namespace glshim::api

using namespace glshim::api;

GLSHIM_EXPORT void glActiveTexture(GLenum texture) {
    GLSHIM_ENTRY(glActiveTexture, texture);
    activeTexture(texture);
}
GLSHIM_EXPORT void glActiveTextureARB(GLenum texture) {
    GLSHIM_ENTRY(glActiveTextureARB, texture);
    activeTexture(texture);
}

#define GLSHIM_MULTITEXCOORD_ENTRY_POINTS(S, suffix, T)                                             \
    GLSHIM_EXPORT void glMultiTexCoord1##suffix##S(GLenum target, T s) {                            \
        GLSHIM_ENTRY_ATTRIB(glMultiTexCoord1##suffix##S, target, s);                                       \
        multiTexCoord<1>(target, &s);                                                               \
    }                                                                                               \
    GLSHIM_EXPORT void glMultiTexCoord2##suffix##S(GLenum target, T s, T t) {                       \
        GLSHIM_ENTRY_ATTRIB(glMultiTexCoord2##suffix##S, target, s, t);                                    \
        const T v[2] = {s, t};                                                                      \
        multiTexCoord<2>(target, v);                                                                \
    }                                                                                               \
    GLSHIM_EXPORT void glMultiTexCoord3##suffix##S(GLenum target, T s, T t, T r) {                  \
        GLSHIM_ENTRY_ATTRIB(glMultiTexCoord3##suffix##S, target, s, t, r);                                 \
        const T v[3] = {s, t, r};                                                                   \
        multiTexCoord<3>(target, v);                                                                \
    }                                                                                               \
    GLSHIM_EXPORT void glMultiTexCoord4##suffix##S(GLenum target, T s, T t, T r, T q) {             \
        GLSHIM_ENTRY_ATTRIB(glMultiTexCoord4##suffix##S, target, s, t, r, q);                              \
        const T v[4] = {s, t, r, q};                                                                \
        multiTexCoord<4>(target, v);                                                                \
    }                                                                                               \
    GLSHIM_EXPORT void glMultiTexCoord1##suffix##v##S(GLenum target, const T* v) {                  \
        GLSHIM_ENTRY_ATTRIB(glMultiTexCoord1##suffix##v##S, target, v);                                    \
        multiTexCoord<1>(target, v);                                                                \
    }                                                                                               \
    GLSHIM_EXPORT void glMultiTexCoord2##suffix##v##S(GLenum target, const T* v) {                  \
        GLSHIM_ENTRY_ATTRIB(glMultiTexCoord2##suffix##v##S, target, v);                                    \
        multiTexCoord<2>(target, v);                                                                \
    }                                                                                               \
    GLSHIM_EXPORT void glMultiTexCoord3##suffix##v##S(GLenum target, const T* v) {                  \
        GLSHIM_ENTRY_ATTRIB(glMultiTexCoord3##suffix##v##S, target, v);                                    \
        multiTexCoord<3>(target, v);                                                                \
    }                                                                                               \
    GLSHIM_EXPORT void glMultiTexCoord4##suffix##v##S(GLenum target, const T* v) {                  \
        GLSHIM_ENTRY_ATTRIB(glMultiTexCoord4##suffix##v##S, target, v);                                    \
        multiTexCoord<4>(target, v);                                                                \
    }

GLSHIM_MULTITEXCOORD_ENTRY_POINTS(, s, GLshort)
GLSHIM_MULTITEXCOORD_ENTRY_POINTS(, i, GLint)
GLSHIM_MULTITEXCOORD_ENTRY_POINTS(, f, GLfloat)
GLSHIM_MULTITEXCOORD_ENTRY_POINTS(, d, GLdouble)
GLSHIM_MULTITEXCOORD_ENTRY_POINTS(ARB, s, GLshort)
GLSHIM_MULTITEXCOORD_ENTRY_POINTS(ARB, i, GLint)
GLSHIM_MULTITEXCOORD_ENTRY_POINTS(ARB, f, GLfloat)
GLSHIM_MULTITEXCOORD_ENTRY_POINTS(ARB, d, GLdouble)

#define GLSHIM_FOGCOORD_ENTRY_POINTS(S)                                                             \
    GLSHIM_EXPORT void glFogCoordf##S(GLfloat coord) {                                              \
        GLSHIM_ENTRY_ATTRIB(glFogCoordf##S, coord);                                                        \
        fogCoord(&coord);                                                                           \
    }                                                                                               \
    GLSHIM_EXPORT void glFogCoordd##S(GLdouble coord) {                                             \
        GLSHIM_ENTRY_ATTRIB(glFogCoordd##S, coord);                                                        \
        fogCoord(&coord);                                                                           \
    }                                                                                               \
    GLSHIM_EXPORT void glFogCoordfv##S(const GLfloat* coord) {                                      \
        GLSHIM_ENTRY_ATTRIB(glFogCoordfv##S, coord);                                                       \
        fogCoord(coord);                                                                            \
    }                                                                                               \
    GLSHIM_EXPORT void glFogCoorddv##S(const GLdouble* coord) {                                     \
        GLSHIM_ENTRY_ATTRIB(glFogCoorddv##S, coord);                                                       \
        fogCoord(coord);                                                                            \
    }

GLSHIM_FOGCOORD_ENTRY_POINTS()
GLSHIM_FOGCOORD_ENTRY_POINTS(EXT)
