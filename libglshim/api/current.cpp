// Current normal, color and secondary color: GL 2.1 §2.7 (current values), Table 2.9 conversions, §2.14.3.
#include "api/common.hpp"
#include "api/convert.hpp"
#include "api/lists.hpp"

#include <type_traits>

namespace glshim::api {

void setCurrentColor(Context& c, const glm::vec4& v) {
    c.writeColor(v);
    // NOTE: while tracking, the selected material properties follow the current color
    // (GL 2.1 §2.14.3).
    if (c.lighting().colorMaterialEnabled) applyColorMaterial(c);
}

namespace {

// Component conversion of Table 2.9: conv() of api/convert.hpp.

// NOTE: a float attribute outside a list being compiled is only copied: no arithmetic, so no FP
// exception can arise and the FP guard is not needed. The other types convert, and lists record,
// under the guard, in *Converted (out of line, so the copy needs no stack frame).
template <typename T>
constexpr bool kCopiedAsIs = std::is_same_v<T, GLfloat>;

template <int N, typename T>
[[gnu::noinline]] void colorvConverted(const T* v) {
    const support::NonStopFloatingPoint nonStop;  // no FP trap inside glshim (support/fp_env.hpp)
    Context* c = ctx();
    if (!c) return;
    if (!v) return nullArgument(*c);
    geometry::VertexIn a;
    a.color = glm::vec4(conv(v[0]), conv(v[1]), conv(v[2]), N == 4 ? conv(v[N - 1]) : 1.0f);
    if (recordAttrib(*c, kAttrColor, a, [a](Context& cc) { glColor4fv(&a.color[0]); (void)cc; })) return;
    setCurrentColor(*c, a.color);
}

template <int N, typename T>
void colorv(const T* v) {
    if constexpr (kCopiedAsIs<T>) {
        Context* c = ctx();
        if (c && v && !compiling(*c))
            return setCurrentColor(*c, glm::vec4(v[0], v[1], v[2], N == 4 ? v[N - 1] : 1.0f));
    }
    colorvConverted<N, T>(v);
}

template <typename T>
[[gnu::noinline]] void secondaryColorvConverted(const T* v) {
    const support::NonStopFloatingPoint nonStop;
    Context* c = ctx();
    if (!c) return;
    if (!v) return nullArgument(*c);
    geometry::VertexIn a;
    a.secondaryColor = glm::vec4(conv(v[0]), conv(v[1]), conv(v[2]), 1.0f);
    if (recordAttrib(*c, kAttrSecondaryColor, a, [a](Context&) { glSecondaryColor3fv(&a.secondaryColor[0]); }))
        return;
    c->writeSecondaryColor(a.secondaryColor);
}

template <typename T>
void secondaryColorv(const T* v) {
    if constexpr (kCopiedAsIs<T>) {
        Context* c = ctx();
        if (c && v && !compiling(*c)) return c->writeSecondaryColor(glm::vec4(v[0], v[1], v[2], 1.0f));
    }
    secondaryColorvConverted<T>(v);
}

template <typename T>
[[gnu::noinline]] void normalvConverted(const T* v) {
    const support::NonStopFloatingPoint nonStop;
    Context* c = ctx();
    if (!c) return;
    if (!v) return nullArgument(*c);
    geometry::VertexIn a;
    a.normal = glm::vec3(conv(v[0]), conv(v[1]), conv(v[2]));
    if (recordAttrib(*c, kAttrNormal, a, [a](Context&) { glNormal3fv(&a.normal[0]); })) return;
    c->writeNormal(a.normal);
}

template <typename T>
void normalv(const T* v) {
    if constexpr (kCopiedAsIs<T>) {
        Context* c = ctx();
        if (c && v && !compiling(*c)) return c->writeNormal(glm::vec3(v[0], v[1], v[2]));
    }
    normalvConverted<T>(v);
}

}  // namespace
}  // namespace glshim::api

using namespace glshim::api;

#define GLSHIM_COLOR_ENTRY_POINTS(suffix, T)                                                        \
    GLSHIM_EXPORT void glColor3##suffix(T r, T g, T b) {                                            \
        GLSHIM_ENTRY_ATTRIB(glColor3##suffix, r, g, b);                                                    \
        const T v[3] = {r, g, b};                                                                   \
        colorv<3>(v);                                                                               \
    }                                                                                               \
    GLSHIM_EXPORT void glColor4##suffix(T r, T g, T b, T a) {                                       \
        GLSHIM_ENTRY_ATTRIB(glColor4##suffix, r, g, b, a);                                                 \
        const T v[4] = {r, g, b, a};                                                                \
        colorv<4>(v);                                                                               \
    }                                                                                               \
    GLSHIM_EXPORT void glColor3##suffix##v(const T* v) {                                            \
        GLSHIM_ENTRY_ATTRIB(glColor3##suffix##v, v);                                                       \
        colorv<3>(v);                                                                               \
    }                                                                                               \
    GLSHIM_EXPORT void glColor4##suffix##v(const T* v) {                                            \
        GLSHIM_ENTRY_ATTRIB(glColor4##suffix##v, v);                                                       \
        colorv<4>(v);                                                                               \
    }                                                                                               \
    GLSHIM_EXPORT void glSecondaryColor3##suffix(T r, T g, T b) {                                   \
        GLSHIM_ENTRY_ATTRIB(glSecondaryColor3##suffix, r, g, b);                                           \
        const T v[3] = {r, g, b};                                                                   \
        secondaryColorv(v);                                                                         \
    }                                                                                               \
    GLSHIM_EXPORT void glSecondaryColor3##suffix##v(const T* v) {                                   \
        GLSHIM_ENTRY_ATTRIB(glSecondaryColor3##suffix##v, v);                                              \
        secondaryColorv(v);                                                                         \
    }

GLSHIM_COLOR_ENTRY_POINTS(b, GLbyte)
GLSHIM_COLOR_ENTRY_POINTS(s, GLshort)
GLSHIM_COLOR_ENTRY_POINTS(i, GLint)
GLSHIM_COLOR_ENTRY_POINTS(f, GLfloat)
GLSHIM_COLOR_ENTRY_POINTS(d, GLdouble)
GLSHIM_COLOR_ENTRY_POINTS(ub, GLubyte)
GLSHIM_COLOR_ENTRY_POINTS(us, GLushort)
GLSHIM_COLOR_ENTRY_POINTS(ui, GLuint)

#define GLSHIM_NORMAL_ENTRY_POINTS(suffix, T)                                                       \
    GLSHIM_EXPORT void glNormal3##suffix(T x, T y, T z) {                                           \
        GLSHIM_ENTRY_ATTRIB(glNormal3##suffix, x, y, z);                                                   \
        const T v[3] = {x, y, z};                                                                   \
        normalv(v);                                                                                 \
    }                                                                                               \
    GLSHIM_EXPORT void glNormal3##suffix##v(const T* v) {                                           \
        GLSHIM_ENTRY_ATTRIB(glNormal3##suffix##v, v);                                                      \
        normalv(v);                                                                                 \
    }

GLSHIM_NORMAL_ENTRY_POINTS(b, GLbyte)
GLSHIM_NORMAL_ENTRY_POINTS(s, GLshort)
GLSHIM_NORMAL_ENTRY_POINTS(i, GLint)
GLSHIM_NORMAL_ENTRY_POINTS(f, GLfloat)
GLSHIM_NORMAL_ENTRY_POINTS(d, GLdouble)

// Texture coordinates and the edge flag are carried, not interpreted (GL 2.1 §2.7).
namespace glshim::api {
namespace {
template <int N, typename T>
[[gnu::noinline]] void texCoordvConverted(const T* v) {
    const support::NonStopFloatingPoint nonStop;
    Context* c = ctx();
    if (!c) return;
    if (!v) return nullArgument(*c);
    glm::vec4 t(0.0f, 0.0f, 0.0f, 1.0f);
    for (int k = 0; k < N; ++k) t[k] = static_cast<float>(v[k]);  // texture coordinates convert directly
    geometry::VertexIn a;
    a.texCoord = t;
    if (recordAttrib(*c, kAttrTexCoord, a, [a](Context&) { glTexCoord4fv(&a.texCoord[0]); })) return;
    c->writeTexCoord(t);
}

template <int N, typename T>
void texCoordv(const T* v) {
    if constexpr (std::is_same_v<T, GLfloat>) {  // copied as is, as in colorv
        Context* c = ctx();
        if (c && v && !compiling(*c)) {
            glm::vec4 t(0.0f, 0.0f, 0.0f, 1.0f);
            for (int k = 0; k < N; ++k) t[k] = v[k];
            return c->writeTexCoord(t);
        }
    }
    texCoordvConverted<N, T>(v);
}
}  // namespace
}  // namespace glshim::api

#define GLSHIM_TEXCOORD_ENTRY_POINTS(suffix, T)                                                     \
    GLSHIM_EXPORT void glTexCoord1##suffix(T s) {                                                   \
        GLSHIM_ENTRY_ATTRIB(glTexCoord1##suffix, s);                                                       \
        texCoordv<1>(&s);                                                                           \
    }                                                                                               \
    GLSHIM_EXPORT void glTexCoord2##suffix(T s, T t) {                                              \
        GLSHIM_ENTRY_ATTRIB(glTexCoord2##suffix, s, t);                                                    \
        const T v[2] = {s, t};                                                                      \
        texCoordv<2>(v);                                                                            \
    }                                                                                               \
    GLSHIM_EXPORT void glTexCoord3##suffix(T s, T t, T r) {                                         \
        GLSHIM_ENTRY_ATTRIB(glTexCoord3##suffix, s, t, r);                                                 \
        const T v[3] = {s, t, r};                                                                   \
        texCoordv<3>(v);                                                                            \
    }                                                                                               \
    GLSHIM_EXPORT void glTexCoord4##suffix(T s, T t, T r, T q) {                                    \
        GLSHIM_ENTRY_ATTRIB(glTexCoord4##suffix, s, t, r, q);                                              \
        const T v[4] = {s, t, r, q};                                                                \
        texCoordv<4>(v);                                                                            \
    }                                                                                               \
    GLSHIM_EXPORT void glTexCoord1##suffix##v(const T* v) {                                         \
        GLSHIM_ENTRY_ATTRIB(glTexCoord1##suffix##v, v);                                                    \
        texCoordv<1>(v);                                                                            \
    }                                                                                               \
    GLSHIM_EXPORT void glTexCoord2##suffix##v(const T* v) {                                         \
        GLSHIM_ENTRY_ATTRIB(glTexCoord2##suffix##v, v);                                                    \
        texCoordv<2>(v);                                                                            \
    }                                                                                               \
    GLSHIM_EXPORT void glTexCoord3##suffix##v(const T* v) {                                         \
        GLSHIM_ENTRY_ATTRIB(glTexCoord3##suffix##v, v);                                                    \
        texCoordv<3>(v);                                                                            \
    }                                                                                               \
    GLSHIM_EXPORT void glTexCoord4##suffix##v(const T* v) {                                         \
        GLSHIM_ENTRY_ATTRIB(glTexCoord4##suffix##v, v);                                                    \
        texCoordv<4>(v);                                                                            \
    }

GLSHIM_TEXCOORD_ENTRY_POINTS(s, GLshort)
GLSHIM_TEXCOORD_ENTRY_POINTS(i, GLint)
GLSHIM_TEXCOORD_ENTRY_POINTS(f, GLfloat)
GLSHIM_TEXCOORD_ENTRY_POINTS(d, GLdouble)

namespace glshim::api {
namespace {
void edgeFlag(Context& c, bool flag) {
    geometry::VertexIn a;
    a.edgeFlag = flag;
    if (recordAttrib(c, kAttrEdgeFlag, a, [flag](Context&) { glEdgeFlag(flag ? GL_TRUE : GL_FALSE); })) return;
    c.writeEdgeFlag(flag);
}
}  // namespace
}  // namespace glshim::api

GLSHIM_EXPORT void glEdgeFlag(GLboolean flag) {
    GLSHIM_ENTRY_ATTRIB(glEdgeFlag, flag);
    if (Context* c = ctx()) edgeFlag(*c, flag != GL_FALSE);
}
GLSHIM_EXPORT void glEdgeFlagv(const GLboolean* flag) {
    GLSHIM_ENTRY_ATTRIB(glEdgeFlagv, flag);
    Context* c = ctx();
    if (!c) return;
    if (!flag) return nullArgument(*c);
    edgeFlag(*c, *flag != GL_FALSE);
}
