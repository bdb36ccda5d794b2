// Immediate mode: glBegin / glEnd and glVertex*, GL 2.1 §2.6 (Begin/End), §2.7 (vertex specification).
#include "api/common.hpp"
#include "api/arrays.hpp"
#include "api/lists.hpp"
#include "api/array_fetch.hpp"
#include "api/passthrough.hpp"
#include "backends/forward/passthrough.hpp"
#include "geometry/pipeline_vertex.hpp"

#include <type_traits>

namespace glshim::api {

// The vertex that a glVertex call specifies now: current values sampled (GL 2.1 §2.7).
void submitVertex(Context& c, const glm::vec4& position) {
    if (c.passthroughBegin) return passthroughVertex(c, position);
    c.pipeline.vertex(c, position);
}

void beginPassthrough(Context& c, GLenum mode) {
    // glshim's copy of the driver's arrays is read now: between glBegin and glEnd the driver
    // answers no query, and no array can change there.
    if (c.client.staleArrays && c.backend == GLSHIM_BACKEND_FORWARD) refreshArrays(c);
    c.insideBeginEnd = true;
    c.beginMode = mode;
    c.passthroughBegin = true;
    c.passthroughMaterialDirty = false;
    syncForPassThrough(c);  // the current values, the matrices and what shaders read
    c.currentWritten = 0;
    forward::driverBegin(mode);
}

void flushPassthroughAttributes(Context& c) {
    if (const unsigned bits = c.currentWritten) {
        const state::CurrentGroup& cur = c.current;
        if (bits & kAttrNormal) forward::driverNormal(cur.normal);
        if (bits & kAttrColor) forward::driverColor(cur.color);
        if (bits & kAttrSecondaryColor) forward::driverSecondaryColor(cur.secondaryColor);
        if (bits & kAttrTexCoord) forward::driverTexCoord(cur.texCoord);
        if (bits & kAttrEdgeFlag) forward::driverEdgeFlag(cur.edgeFlag);
        if (bits & kAttrFogCoord) forward::driverFogCoord(cur.fogCoord);
        for (GLuint u = 1; u < state::kMaxTextureCoords; ++u)
            if (bits & unitTexCoordBit(u)) forward::driverMultiTexCoord(u, cur.unitTexCoords[u - 1]);
        c.currentWritten = 0;
    }
    if (c.passthroughMaterialDirty) {
        // NOTE: glMaterial is legal between glBegin and glEnd; a shader reads it per vertex.
        c.passthroughMaterialDirty = false;
        if (c.backendImpl) c.backendImpl->driverLightingChanged();
        for (int f = 0; f < 2; ++f) {
            const state::Material& m = c.lighting().material[static_cast<std::size_t>(f)];
            const GLenum face = f == 0 ? GL_FRONT : GL_BACK;
            forward::driverMaterial(face, GL_AMBIENT, &m.ambient[0]);
            forward::driverMaterial(face, GL_DIFFUSE, &m.diffuse[0]);
            forward::driverMaterial(face, GL_SPECULAR, &m.specular[0]);
            forward::driverMaterial(face, GL_EMISSION, &m.emission[0]);
            forward::driverMaterial(face, GL_SHININESS, &m.shininess);
        }
    }
}

void passthroughVertex(Context& c, const glm::vec4& position) {
    flushPassthroughAttributes(c);
    forward::driverVertex(position);
}

void flushDriverVertices(Context& c) {
    c.driverVerticesPending = false;
    if (c.driver()) c.driver()->flushVertices(c.passthroughMode);
}

void restartPrimitive(Context& c) {
    if (!c.insideBeginEnd) return;
    if (c.passthroughBegin) {
        flushPassthroughAttributes(c);
        forward::driverEnd();
        forward::driverBegin(c.beginMode);
        return;
    }
    c.pipeline.end(c);
    c.pipeline.beginImmediate(c, c.beginMode, false, c.texgenUsed);
}

void endPassthrough(Context& c) {
    flushPassthroughAttributes(c);
    forward::driverEnd();
    c.passthroughBegin = false;
    c.insideBeginEnd = false;
    c.driverVerticesPending = true;
    c.passthroughMode = c.beginMode;
    if (c.backendImpl) c.backendImpl->driverCurrentChanged();  // the vertices left theirs
    if (c.passthroughCurrentFromDriver) {
        // The driver's glArrayElement left the current values of the last element: glshim's are
        // read back (GL 2.1 §2.8: the array element's values become current).
        c.passthroughCurrentFromDriver = false;
        forward::DriverCurrent d;
        forward::readDriverCurrent(d);
        c.current.color = d.color;
        c.current.secondaryColor = d.secondaryColor;
        c.current.normal = d.normal;
        if (c.activeTexture < state::kMaxTextureCoords) c.current.texCoordOf(c.activeTexture) = d.texCoord;
        c.current.fogCoord = d.fogCoord;
        c.current.edgeFlag = d.edgeFlag;
        if (c.lighting().colorMaterialEnabled) applyColorMaterial(c);
    }
}

namespace {

// While it lives, the commands issued execute without being recorded (as those of a called list).
struct NotCompiling {
    explicit NotCompiling(Context& c) : c_(c) { ++c_.lists.callDepth; }
    ~NotCompiling() { --c_.lists.callDepth; }
    NotCompiling(const NotCompiling&) = delete;
    NotCompiling& operator=(const NotCompiling&) = delete;
    Context& c_;
};

template <int N, typename T>
[[gnu::noinline]] void vertexvConverted(const T* v) {
    Context* c = ctx();
    if (!c) return;
    const support::NonStopFloatingPoint nonStop;  // no FP trap inside glshim (support/fp_env.hpp)
    if (!v) return nullArgument(*c);
    glm::vec4 p(0.0f, 0.0f, 0.0f, 1.0f);
    for (int k = 0; k < N; ++k) p[k] = static_cast<float>(v[k]);  // positions convert directly
    if (recordVertex(*c, p, [p](Context&) { glVertex4fv(&p[0]); })) return;
    // NOTE: outside Begin/End a vertex has no effect on GL state (GL 2.1 §2.6.3 leaves it
    // undefined).
    if (!c->insideBeginEnd) return;
    withoutThrowing(*c, [&] { submitVertex(*c, p); });  // out of memory: the vertex is lost
}

template <int N, typename T>
void vertexv(const T* v) {
    if constexpr (std::is_same_v<T, GLfloat>) {
        // NOTE: a float vertex outside a list being compiled is only copied: no FP arithmetic,
        // so no FP guard (the pipeline takes it when the batch fills). The other types convert,
        // and lists record, under the guard in vertexvConverted (out of line, so that the copy
        // needs no stack frame).
        Context* c = ctx();
        if (c && v && !compiling(*c)) {
            if (!c->insideBeginEnd) return;  // as in vertexvConverted
            glm::vec4 p(0.0f, 0.0f, 0.0f, 1.0f);
            for (int k = 0; k < N; ++k) p[k] = v[k];
            if (c->passthroughBegin) return passthroughVertex(*c, p);
            // Out of memory (a full batch's lighting): that batch is lost, the primitive goes on.
            withoutThrowing(*c, [&] { c->pipeline.vertex(*c, p); });
            return;
        }
    }
    vertexvConverted<N, T>(v);
}

}  // namespace
}  // namespace glshim::api

using namespace glshim::api;

GLSHIM_EXPORT void glBegin(GLenum mode) {
    GLSHIM_ENTRY_ATTRIB(glBegin, mode);
    const support::NonStopFloatingPoint nonStop;
    if (Context* rc = ctx(); rc && recordBegin(*rc, mode)) return;
    Context* c = ctxOutsideBeginEnd();
    if (!c) return;
    // NOTE: where glshim does not light, the driver's own immediate mode takes the primitive
    // (GL 3.2's adjacency modes too, which the driver accepts or rejects).
    const bool adjacency = mode >= GL_LINES_ADJACENCY && mode <= GL_TRIANGLE_STRIP_ADJACENCY;
    if (mode > GL_POLYGON && !adjacency) return c->setError(GL_INVALID_ENUM);
    if (passThrough(*c)) return beginPassthrough(*c, mode);
    // Lit, an adjacency mode draws its main vertices in the base mode (Assembler).
    if (adjacency && !adjacencyAllowed(*c)) return c->setError(GL_INVALID_ENUM);
    c->insideBeginEnd = true;
    c->beginMode = mode;
    if (!withoutThrowing(*c, [&] { c->pipeline.beginImmediate(*c, mode, false, c->texgenUsed); })) {
        c->pipeline.abandon();
        c->insideBeginEnd = false;  // GL_OUT_OF_MEMORY: no primitive begins
    }
}

GLSHIM_EXPORT void glEnd(void) {
    GLSHIM_ENTRY_ATTRIB(glEnd);
    Context* c = ctx();
    if (!c) return;
    const support::NonStopFloatingPoint nonStop;
    if (recordEnd(*c)) return;
    if (!c->insideBeginEnd) return c->setError(GL_INVALID_OPERATION);
    if (c->passthroughBegin) return endPassthrough(*c);
    if (!withoutThrowing(*c, [&] { c->pipeline.end(*c); })) c->pipeline.abandon();
    c->insideBeginEnd = false;
}

#define GLSHIM_VERTEX_ENTRY_POINTS(suffix, T)                                                       \
    GLSHIM_EXPORT void glVertex2##suffix(T x, T y) {                                                \
        GLSHIM_ENTRY_ATTRIB(glVertex2##suffix, x, y);                                                      \
        const T v[2] = {x, y};                                                                      \
        vertexv<2>(v);                                                                              \
    }                                                                                               \
    GLSHIM_EXPORT void glVertex3##suffix(T x, T y, T z) {                                           \
        GLSHIM_ENTRY_ATTRIB(glVertex3##suffix, x, y, z);                                                   \
        const T v[3] = {x, y, z};                                                                   \
        vertexv<3>(v);                                                                              \
    }                                                                                               \
    GLSHIM_EXPORT void glVertex4##suffix(T x, T y, T z, T w) {                                      \
        GLSHIM_ENTRY_ATTRIB(glVertex4##suffix, x, y, z, w);                                                \
        const T v[4] = {x, y, z, w};                                                                \
        vertexv<4>(v);                                                                              \
    }                                                                                               \
    GLSHIM_EXPORT void glVertex2##suffix##v(const T* v) {                                           \
        GLSHIM_ENTRY_ATTRIB(glVertex2##suffix##v, v);                                                      \
        vertexv<2>(v);                                                                              \
    }                                                                                               \
    GLSHIM_EXPORT void glVertex3##suffix##v(const T* v) {                                           \
        GLSHIM_ENTRY_ATTRIB(glVertex3##suffix##v, v);                                                      \
        vertexv<3>(v);                                                                              \
    }                                                                                               \
    GLSHIM_EXPORT void glVertex4##suffix##v(const T* v) {                                           \
        GLSHIM_ENTRY_ATTRIB(glVertex4##suffix##v, v);                                                      \
        vertexv<4>(v);                                                                              \
    }

GLSHIM_VERTEX_ENTRY_POINTS(s, GLshort)
GLSHIM_VERTEX_ENTRY_POINTS(i, GLint)
GLSHIM_VERTEX_ENTRY_POINTS(f, GLfloat)
GLSHIM_VERTEX_ENTRY_POINTS(d, GLdouble)

// glRect is exactly Begin(POLYGON), four vertices, End (GL 2.1 §2.10), so it is lit like them.
// NOTE: it is not among the commands allowed between Begin and End (GL 2.1 §2.6.3): there it is an
// INVALID_OPERATION and ignored, rather than its glEnd closing the open primitive.
#define GLSHIM_RECT_ENTRY_POINTS(suffix, T)                                                         \
    GLSHIM_EXPORT void glRect##suffix(T x1, T y1, T x2, T y2) {                                     \
        GLSHIM_ENTRY(glRect##suffix, x1, y1, x2, y2);                                               \
        Context* c = ctx();                                                                         \
        if (!c) return;                                                                             \
        /* NOTE: a list keeps the glRect itself, which fails if it runs between glBegin and glEnd. */ \
        if (recordCommand(*c, [=](Context&) { glRect##suffix(x1, y1, x2, y2); })) return;           \
        if (c->insideBeginEnd) return c->setError(GL_INVALID_OPERATION);                            \
        const NotCompiling executing(*c);  /* GL_COMPILE_AND_EXECUTE: recorded once, above */       \
        glBegin(GL_POLYGON);                                                                        \
        glVertex2##suffix(x1, y1);                                                                  \
        glVertex2##suffix(x2, y1);                                                                  \
        glVertex2##suffix(x2, y2);                                                                  \
        glVertex2##suffix(x1, y2);                                                                  \
        glEnd();                                                                                    \
    }                                                                                               \
    GLSHIM_EXPORT void glRect##suffix##v(const T* v1, const T* v2) {                                \
        GLSHIM_ENTRY(glRect##suffix##v, v1, v2);                                                    \
        Context* c = ctx();                                                                         \
        if (!c) return;                                                                             \
        if (!v1 || !v2) return nullArgument(*c);                                                    \
        glRect##suffix(v1[0], v1[1], v2[0], v2[1]);                                                 \
    }

GLSHIM_RECT_ENTRY_POINTS(s, GLshort)
GLSHIM_RECT_ENTRY_POINTS(i, GLint)
GLSHIM_RECT_ENTRY_POINTS(f, GLfloat)
GLSHIM_RECT_ENTRY_POINTS(d, GLdouble)
