/* glshim public control API: contexts, backend choice and CPU lighting (GL 2.1 §2.14). */
#ifndef GLSHIM_GLSHIM_H
#define GLSHIM_GLSHIM_H

#include <stddef.h>

#if defined(__GNUC__)
#define GLSHIM_API __attribute__((visibility("default")))
#else
#define GLSHIM_API
#endif

#ifdef __cplusplus
extern "C" {
#endif

#define GLSHIM_VERSION_MAJOR 0
#define GLSHIM_VERSION_MINOR 1
#define GLSHIM_VERSION_PATCH 0

/* Which renderer receives the lit primitives. */
typedef enum GlshimBackend {
    GLSHIM_BACKEND_NULL = 0, /* no GL at all: state, queries and glshimLightVertices only */
    GLSHIM_BACKEND_FORWARD = 1,
    GLSHIM_BACKEND_CORE = 2,
    GLSHIM_BACKEND_CAPTURE = 3 /* no GL: records the lit primitives for inspection (tests) */
} GlshimBackend;

typedef struct GlshimContextDesc {
    GlshimBackend backend;
    int width;  /* drawable size, used by backends that create a surface */
    int height;
} GlshimContextDesc;

typedef struct GlshimContext GlshimContext;

/* Creates a context. desc may be NULL (null backend). GLSHIM_BACKEND_FORWARD creates a headless
 * OSMesa compatibility context of width x height that glshim draws into, GLSHIM_BACKEND_CORE an
 * OSMesa 3.3 core-profile one drawn by the core backend (glshimMakeCurrent makes both current).
 * Returns NULL if the backend is not available or memory for the context (its pixels: width x
 * height x 4 bytes) cannot be had. The new context is not made current. */
GLSHIM_API GlshimContext* glshimCreateContext(const GlshimContextDesc* desc);

/* Makes ctx current on the calling thread (NULL releases), and for a FORWARD or CORE context its
 * OSMesa context too; a release, or a switch to a context without one, leaves the thread without
 * that OSMesa context. Returns 1 on success. Returns 0 and changes nothing (the calling thread
 * keeps its context, the other thread its own) if ctx is current on another thread (as EGL's
 * EGL_BAD_ACCESS), or if the driver cannot make its OSMesa context current (a drawable larger
 * than the driver's GL_MAX_VIEWPORT_DIMS). */
GLSHIM_API int glshimMakeCurrent(GlshimContext* ctx);

/* The calling thread's current context, or NULL. */
GLSHIM_API GlshimContext* glshimGetCurrentContext(void);

/* Destroys ctx. If it is current on the calling thread, the thread is left without a
 * current context. If it is current on another thread, that thread keeps using it and it is
 * destroyed when that thread releases it (makes another context or none current, or ends). */
GLSHIM_API void glshimDestroyContext(GlshimContext* ctx);

/* Lights n object-space vertices with the current context's lighting state and its current
 * modelview matrix, as GL 2.1 §2.14 defines (see the spec notes in the README).
 *   positions: 4n floats (x, y, z, w)      normals: 3n floats (object space)
 *   colors:    4n floats (RGBA, the per-vertex current color that color material tracks
 *              and that is used unlit when lighting is disabled), or NULL for the current
 *              color
 * Each output takes 4n floats (RGBA, clamped to [0,1]); any output may be NULL.
 * The back outputs equal the front ones unless two-sided lighting is enabled. The context's
 * state is not changed (a tracked color-material property is evaluated per vertex, as for a
 * color array). Returns 0 on success, or the GL error it raised into the context
 * (GL_INVALID_VALUE for n < 0 or a NULL input with n > 0; GL_INVALID_OPERATION with no
 * current context is returned without being recorded). */
GLSHIM_API unsigned int glshimLightVertices(int n, const float* positions, const float* normals,
                                            const float* colors, float* out_front_primary,
                                            float* out_front_secondary, float* out_back_primary,
                                            float* out_back_secondary);

/* Lighting work done by a context since its creation (or the last reset). */
typedef struct GlshimStats {
    unsigned long long vertices_lit;       /* vertices that went through the lighting evaluator */
    unsigned long long lighting_batches;   /* evaluator invocations */
    unsigned long long vertices_submitted; /* vertices that reached primitive assembly */
    unsigned long long primitives;         /* points, lines and triangles emitted */
    unsigned long long draws;              /* Begin/End blocks and draw calls */
} GlshimStats;

/* Fills *out for ctx (NULL: the current context). Returns 0 if there is no such context. */
GLSHIM_API int glshimGetStats(GlshimContext* ctx, GlshimStats* out);
GLSHIM_API void glshimResetStats(GlshimContext* ctx);

/* One vertex of a captured lit primitive: object-space position, the chosen colors. */
typedef struct GlshimCapturedVertex {
    float position[4];
    float color[4];
    float secondary_color[4];
    float tex_coord[4];
    int edge_flag;
} GlshimCapturedVertex;

/* One batch of independent primitives handed to the backend. */
typedef struct GlshimCapturedDraw {
    unsigned int primitive;   /* GL_POINTS, GL_LINES or GL_TRIANGLES */
    unsigned int source_mode; /* the glBegin / draw mode it came from */
    int flat;                 /* flat shading: each primitive carries its provoking vertex's colors */
    int separate_specular;    /* secondary colors are to be added (separate specular or color sum) */
    float modelview[16];
    float projection[16];
    int vertex_count;
    const GlshimCapturedVertex* vertices; /* valid until glshimCaptureClear or context destruction */
} GlshimCapturedDraw;

/* The capture backend's record (GLSHIM_BACKEND_CAPTURE contexts only; others report 0). */
GLSHIM_API int glshimCaptureCount(GlshimContext* ctx);
GLSHIM_API int glshimCaptureGet(GlshimContext* ctx, int index, GlshimCapturedDraw* out);
GLSHIM_API void glshimCaptureClear(GlshimContext* ctx);

/* Reads RGBA8 pixels of the current context's framebuffer (rows bottom-up, as glReadPixels).
 * Returns 1 on success. */
GLSHIM_API int glshimReadPixels(int x, int y, int width, int height, unsigned char* rgba);

/* Writes RGBA8 pixels (rows bottom-up, as glshimReadPixels gives them) to a PNG file.
 * Returns 1 on success. */
GLSHIM_API int glshimWritePNG(const char* path, int width, int height, const unsigned char* rgba);

/* The driver's own definition of a GL, GLX, EGL or OSMesa function, bypassing glshim, or NULL:
 * for tests and diagnostics that must see the driver's state as it is (a dlopen of a GL library
 * answers glshim's own handle, whose functions are glshim's). */
GLSHIM_API void* glshimDriverProcAddress(const char* name);

/* "MAJOR.MINOR.PATCH". */
GLSHIM_API const char* glshimVersion(void);

#ifdef __cplusplus
}
#endif

#endif /* GLSHIM_GLSHIM_H */
