// The glshim control API of include/glshim/glshim.h: contexts and CPU lighting of vertex arrays.
#include "api/common.hpp"
#include "backends/capture.hpp"
#include "backends/forward/proc.hpp"
#include "backends/headless.hpp"
#include "kernels/reference.hpp"
#include "kernels/simd.hpp"
#include "api/handle.hpp"

#include <GL/gl.h>
#include <png.h>

#include <cstdio>
#include <new>
#include <optional>
#include <utility>


using namespace glshim::api;

GLSHIM_EXPORT GlshimContext* glshimCreateContext(const GlshimContextDesc* desc) {
    const GlshimContextDesc d = desc ? *desc : GlshimContextDesc{GLSHIM_BACKEND_NULL, 0, 0};
    if (d.width < 0 || d.height < 0) return nullptr;
    // Every allocation below turns its failure into nullptr; none may escape a C function.
    try {
        if (d.backend == GLSHIM_BACKEND_FORWARD || d.backend == GLSHIM_BACKEND_CORE) {
            // A headless OSMesa drawable of the backend's profile: compatibility for forward (the
            // driver's fixed-function pipeline draws), 3.3 core for core.
            const bool core = d.backend == GLSHIM_BACKEND_CORE;
            std::optional<glshim::backends::HeadlessDrawable> drawable =
                glshim::backends::createHeadlessDrawable(core, d.width, d.height);
            if (!drawable) return nullptr;
            GlshimContext* handle = glshim::api::newContext(d.backend);
            if (!handle) return nullptr;  // the drawable goes with `drawable`
            handle->onMakeCurrent = std::move(drawable->bind);
            handle->onRelease = std::move(drawable->release);
            handle->onDestroy = std::move(drawable->destroy);
            handle->impl.viewport.viewport = {0, 0, drawable->width, drawable->height};
            return handle;
        }
        GlshimContext* handle = glshim::api::newContext(d.backend);
        if (handle) handle->impl.viewport.viewport = {0, 0, d.width, d.height};
        return handle;
    } catch (const std::bad_alloc&) {
        return nullptr;
    }
}

GLSHIM_EXPORT int glshimMakeCurrent(GlshimContext* ctx) { return glshim::api::makeCurrentHandle(ctx, true) ? 1 : 0; }

GLSHIM_EXPORT GlshimContext* glshimGetCurrentContext(void) { return glshim::api::currentHandle(); }

GLSHIM_EXPORT void glshimDestroyContext(GlshimContext* ctx) { glshim::api::destroyHandle(ctx); }

GLSHIM_EXPORT unsigned int glshimLightVertices(int n, const float* positions, const float* normals,
                                               const float* colors, float* out_front_primary,
                                               float* out_front_secondary, float* out_back_primary,
                                               float* out_back_secondary) {
    const support::NonStopFloatingPoint nonStop;  // no FP trap inside glshim (support/fp_env.hpp)
    Context* c = ctx();
    if (!c) return GL_INVALID_OPERATION;
    if (n < 0 || (n > 0 && (!positions || !normals))) {
        c->setError(GL_INVALID_VALUE);
        return GL_INVALID_VALUE;
    }
    const glshim::kernels::ReferenceInputs in = glshim::geometry::lightingInputs(*c);
    const auto batch = glshim::kernels::VertexBatch::packed(static_cast<std::size_t>(n), positions, normals, colors);
    const auto out = glshim::kernels::LitColors::packed(out_front_primary, out_front_secondary, out_back_primary,
                                                        out_back_secondary);
    // The SIMD kernel under GLSHIM_PRECISION where the state allows it, else the reference.
    glshim::kernels::lightBatch(in, batch, out, glshim::kernels::precisionFromEnvironment());
    return 0;
}

namespace {
glshim::api::Context* resolve(GlshimContext* ctx) { return ctx ? &ctx->impl : glshim::api::current(); }
glshim::backends::CaptureBackend* capture(GlshimContext* ctx) {
    glshim::api::Context* c = resolve(ctx);
    if (!c || c->backend != GLSHIM_BACKEND_CAPTURE) return nullptr;
    return static_cast<glshim::backends::CaptureBackend*>(c->backendImpl.get());
}
}  // namespace

GLSHIM_EXPORT int glshimGetStats(GlshimContext* ctx, GlshimStats* out) {
    glshim::api::Context* c = resolve(ctx);
    if (!c || !out) return 0;
    const glshim::geometry::Stats& s = c->pipeline.stats;
    *out = GlshimStats{s.verticesLit, s.lightingBatches, s.verticesSubmitted, s.primitives, s.draws};
    return 1;
}

GLSHIM_EXPORT void glshimResetStats(GlshimContext* ctx) {
    if (glshim::api::Context* c = resolve(ctx)) c->pipeline.stats = {};
}

GLSHIM_EXPORT int glshimCaptureCount(GlshimContext* ctx) {
    glshim::backends::CaptureBackend* b = capture(ctx);
    return b ? static_cast<int>(b->draws.size()) : 0;
}

GLSHIM_EXPORT int glshimCaptureGet(GlshimContext* ctx, int index, GlshimCapturedDraw* out) {
    glshim::backends::CaptureBackend* b = capture(ctx);
    if (!b || !out || index < 0 || index >= static_cast<int>(b->draws.size())) return 0;
    const auto& d = b->draws[static_cast<std::size_t>(index)];
    out->primitive = d.batch.primitive;
    out->source_mode = d.batch.sourceMode;
    out->flat = d.batch.flat ? 1 : 0;
    out->separate_specular = d.batch.separateSpecular ? 1 : 0;
    for (int col = 0; col < 4; ++col)
        for (int row = 0; row < 4; ++row) {
            out->modelview[col * 4 + row] = d.batch.modelview[col][row];
            out->projection[col * 4 + row] = d.batch.projection[col][row];
        }
    out->vertex_count = static_cast<int>(d.vertices.size());
    out->vertices = d.vertices.data();
    return 1;
}

GLSHIM_EXPORT void glshimCaptureClear(GlshimContext* ctx) {
    if (glshim::backends::CaptureBackend* b = capture(ctx)) b->draws.clear();
}

GLSHIM_EXPORT const char* glshimVersion(void) { return "0.1.0"; }

GLSHIM_EXPORT int glshimReadPixels(int x, int y, int width, int height, unsigned char* rgba) {
    static constinit glshim::forward::Proc<void (*)(GLint, GLint, GLsizei, GLsizei, GLenum, GLenum, void*)> readPixels(
        "glReadPixels");
    static constinit glshim::forward::Proc<void (*)(GLenum, GLint)> pixelStorei("glPixelStorei");
    static constinit glshim::forward::Proc<void (*)()> finish("glFinish");
    if (!rgba || width <= 0 || height <= 0 || !readPixels.get() || !pixelStorei.get()) return 0;
    if (auto* f = finish.get()) f();
    pixelStorei.get()(GL_PACK_ALIGNMENT, 1);
    readPixels.get()(x, y, width, height, GL_RGBA, GL_UNSIGNED_BYTE, rgba);
    return 1;
}

GLSHIM_EXPORT int glshimWritePNG(const char* path, int width, int height, const unsigned char* rgba) {
    if (!path || !rgba || width <= 0 || height <= 0) return 0;
    FILE* f = std::fopen(path, "wb");
    if (!f) return 0;
    png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
    png_infop info = png ? png_create_info_struct(png) : nullptr;
    if (!png || !info || setjmp(png_jmpbuf(png))) {
        png_destroy_write_struct(&png, &info);
        std::fclose(f);
        return 0;
    }
    png_init_io(png, f);
    png_set_IHDR(png, info, static_cast<png_uint_32>(width), static_cast<png_uint_32>(height), 8,
                 PNG_COLOR_TYPE_RGBA, PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
    png_write_info(png, info);
    // GL rows run bottom-up; PNG rows top-down.
    for (int row = height - 1; row >= 0; --row)
        png_write_row(png, rgba + static_cast<std::size_t>(row) * static_cast<std::size_t>(width) * 4);
    png_write_end(png, nullptr);
    png_destroy_write_struct(&png, &info);
    return std::fclose(f) == 0;
}
