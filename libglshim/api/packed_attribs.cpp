// Packed current values and vertices (ARB_vertex_type_2_10_10_10_rev, GL 3.3 §2.7; the
// 10F_11F_11F form of ARB_vertex_type_10f_11f_11f_rev): glVertexP*, glTexCoordP*,
// glMultiTexCoordP*, glNormalP3ui, glColorP*, glSecondaryColorP3ui. glshim owns the current
// values these write, so it unpacks the word and takes the float command's path (recorded in lists,
// sampled by glshim's vertices, passed to the driver with the vertices it passes through).
#include "api/array_fetch.hpp"
#include "api/common.hpp"
#include "api/lists.hpp"

namespace glshim::api {
namespace {

// The word's components, or false (GL_INVALID_ENUM set, or recorded in the list being compiled)
// for a type the packed commands do not take. Colors, secondary colors and normals are normalized
// (GL 3.3 §2.7); positions and texture coordinates are not.
bool unpack(GLenum type, GLuint word, bool normalized, float v[4]) {
    v[3] = 1.0f;
    if (type == GL_INT_2_10_10_10_REV || type == GL_UNSIGNED_INT_2_10_10_10_REV) {
        for (int k = 0; k < 4; ++k) v[k] = packedComponent(word, k, type == GL_INT_2_10_10_10_REV, normalized);
        return true;
    }
    if (type == GL_UNSIGNED_INT_10F_11F_11F_REV) {
        unpack10f11f11f(word, v);
        return true;
    }
    if (Context* c = ctx()) {
        if (recordCommand(*c, [](Context& cc) { cc.setError(GL_INVALID_ENUM); })) return false;
        c->setError(GL_INVALID_ENUM);
    }
    return false;
}

// The pointer forms read one word; a null pointer is the program's error, not a crash.
bool word(const GLuint* p, GLuint* out) {
    if (p) {
        *out = *p;
        return true;
    }
    if (Context* c = ctx()) nullArgument(*c);
    return false;
}

void vertexP(int n, GLenum type, GLuint w) {
    const support::NonStopFloatingPoint nonStop;
    float v[4];
    if (!unpack(type, w, false, v)) return;
    glVertex4f(v[0], v[1], n > 2 ? v[2] : 0.0f, n > 3 ? v[3] : 1.0f);
}
void texCoordP(int n, GLenum type, GLuint w) {
    const support::NonStopFloatingPoint nonStop;
    float v[4];
    if (!unpack(type, w, false, v)) return;
    glTexCoord4f(v[0], n > 1 ? v[1] : 0.0f, n > 2 ? v[2] : 0.0f, n > 3 ? v[3] : 1.0f);
}
void multiTexCoordP(GLenum unit, int n, GLenum type, GLuint w) {
    const support::NonStopFloatingPoint nonStop;
    float v[4];
    if (!unpack(type, w, false, v)) return;
    glMultiTexCoord4f(unit, v[0], n > 1 ? v[1] : 0.0f, n > 2 ? v[2] : 0.0f, n > 3 ? v[3] : 1.0f);
}
void normalP(GLenum type, GLuint w) {
    const support::NonStopFloatingPoint nonStop;
    float v[4];
    if (!unpack(type, w, true, v)) return;
    glNormal3f(v[0], v[1], v[2]);
}
void colorP(int n, GLenum type, GLuint w) {
    const support::NonStopFloatingPoint nonStop;
    float v[4];
    if (!unpack(type, w, true, v)) return;
    glColor4f(v[0], v[1], v[2], n > 3 ? v[3] : 1.0f);
}
void secondaryColorP(GLenum type, GLuint w) {
    const support::NonStopFloatingPoint nonStop;
    float v[4];
    if (!unpack(type, w, true, v)) return;
    glSecondaryColor3f(v[0], v[1], v[2]);
}

}  // namespace
}  // namespace glshim::api

using namespace glshim::api;

#define GLSHIM_PACKED_N(name, n, call)                                                              \
    GLSHIM_EXPORT void gl##name##P##n##ui(GLenum type, GLuint value) {                              \
        GLSHIM_ENTRY_ATTRIB(gl##name##P##n##ui, type, value);                                              \
        call(n, type, value);                                                                       \
    }                                                                                               \
    GLSHIM_EXPORT void gl##name##P##n##uiv(GLenum type, const GLuint* value) {                      \
        GLSHIM_ENTRY_ATTRIB(gl##name##P##n##uiv, type, value);                                             \
        GLuint w;                                                                                   \
        if (word(value, &w)) call(n, type, w);                                                      \
    }

GLSHIM_PACKED_N(Vertex, 2, vertexP)
GLSHIM_PACKED_N(Vertex, 3, vertexP)
GLSHIM_PACKED_N(Vertex, 4, vertexP)
GLSHIM_PACKED_N(TexCoord, 1, texCoordP)
GLSHIM_PACKED_N(TexCoord, 2, texCoordP)
GLSHIM_PACKED_N(TexCoord, 3, texCoordP)
GLSHIM_PACKED_N(TexCoord, 4, texCoordP)
GLSHIM_PACKED_N(Color, 3, colorP)
GLSHIM_PACKED_N(Color, 4, colorP)

#define GLSHIM_PACKED_MULTI(n)                                                                      \
    GLSHIM_EXPORT void glMultiTexCoordP##n##ui(GLenum texture, GLenum type, GLuint value) {         \
        GLSHIM_ENTRY_ATTRIB(glMultiTexCoordP##n##ui, texture, type, value);                                \
        multiTexCoordP(texture, n, type, value);                                                    \
    }                                                                                               \
    GLSHIM_EXPORT void glMultiTexCoordP##n##uiv(GLenum texture, GLenum type, const GLuint* value) { \
        GLSHIM_ENTRY_ATTRIB(glMultiTexCoordP##n##uiv, texture, type, value);                               \
        GLuint w;                                                                                   \
        if (word(value, &w)) multiTexCoordP(texture, n, type, w);                                   \
    }

GLSHIM_PACKED_MULTI(1)
GLSHIM_PACKED_MULTI(2)
GLSHIM_PACKED_MULTI(3)
GLSHIM_PACKED_MULTI(4)

GLSHIM_EXPORT void glNormalP3ui(GLenum type, GLuint value) {
    GLSHIM_ENTRY_ATTRIB(glNormalP3ui, type, value);
    normalP(type, value);
}
GLSHIM_EXPORT void glNormalP3uiv(GLenum type, const GLuint* value) {
    GLSHIM_ENTRY_ATTRIB(glNormalP3uiv, type, value);
    GLuint w;
    if (word(value, &w)) normalP(type, w);
}
GLSHIM_EXPORT void glSecondaryColorP3ui(GLenum type, GLuint value) {
    GLSHIM_ENTRY_ATTRIB(glSecondaryColorP3ui, type, value);
    secondaryColorP(type, value);
}
GLSHIM_EXPORT void glSecondaryColorP3uiv(GLenum type, const GLuint* value) {
    GLSHIM_ENTRY_ATTRIB(glSecondaryColorP3uiv, type, value);
    GLuint w;
    if (word(value, &w)) secondaryColorP(type, w);
}
