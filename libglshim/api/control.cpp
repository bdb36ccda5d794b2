// The glshim control API of include/glshim/glshim.h: contexts and CPU lighting of vertex arrays.
#include "api/common.hpp"
#include "backends/capture.hpp"
#include "backends/headless.hpp"
#include "kernels/reference.hpp"
#include "kernels/simd.hpp"
#include "state/handle.hpp"

#include <new>


using namespace glshim::api;

GLSHIM_EXPORT GlshimContext* glshimCreateContext(const GlshimContextDesc* desc) {
    const GlshimContextDesc d = desc ? *desc : GlshimContextDesc{GLSHIM_BACKEND_NULL, 0, 0};
    if (d.width < 0 || d.height < 0) return nullptr;
    // Every allocation below turns its failure into nullptr; none may escape a C function.
    try {
        if (d.backend == GLSHIM_BACKEND_FORWARD || d.backend == GLSHIM_BACKEND_CORE)
            return glshim::backends::createHeadlessContext(d);
        GlshimContext* handle = glshim::state::newContext(d.backend);
        if (handle) handle->impl.viewport.viewport = {0, 0, d.width, d.height};
        return handle;
    } catch (const std::bad_alloc&) {
        return nullptr;
    }
}

GLSHIM_EXPORT int glshimMakeCurrent(GlshimContext* ctx) { return glshim::state::makeCurrentHandle(ctx, true) ? 1 : 0; }

GLSHIM_EXPORT GlshimContext* glshimGetCurrentContext(void) { return glshim::state::currentHandle(); }

GLSHIM_EXPORT void glshimDestroyContext(GlshimContext* ctx) { glshim::state::destroyHandle(ctx); }

GLSHIM_EXPORT unsigned int glshimLightVertices(int n, const float* positions, const float* normals,
                                               const float* colors, float* out_front_primary,
                                               float* out_front_secondary, float* out_back_primary,
                                               float* out_back_secondary) {
    const state::NonStopFloatingPoint nonStop;  // no FP trap inside glshim (state/fp_env.hpp)
    Context* c = ctx();
    if (!c) return GL_INVALID_OPERATION;
    if (n < 0 || (n > 0 && (!positions || !normals))) {
        c->setError(GL_INVALID_VALUE);
        return GL_INVALID_VALUE;
    }
    glshim::kernels::ReferenceInputs in;
    in.lighting = &c->lighting;
    in.normalizeEnabled = c->transform.normalizeEnabled;
    in.rescaleNormalEnabled = c->transform.rescaleNormalEnabled;
    in.modelview = c->modelview.top();
    in.currentColor = c->current.color;
    in.currentSecondaryColor = c->current.secondaryColor;
    const auto batch = glshim::kernels::VertexBatch::packed(static_cast<std::size_t>(n), positions, normals, colors);
    const auto out = glshim::kernels::LitColors::packed(out_front_primary, out_front_secondary, out_back_primary,
                                                        out_back_secondary);
    // The SIMD kernel under GLSHIM_PRECISION where the state allows it, else the reference.
    glshim::kernels::lightBatch(in, batch, out, glshim::kernels::precisionFromEnvironment());
    return 0;
}

namespace {
glshim::state::Context* resolve(GlshimContext* ctx) { return ctx ? &ctx->impl : glshim::state::current(); }
glshim::backends::CaptureBackend* capture(GlshimContext* ctx) {
    glshim::state::Context* c = resolve(ctx);
    if (!c || c->backend != GLSHIM_BACKEND_CAPTURE) return nullptr;
    return static_cast<glshim::backends::CaptureBackend*>(c->backendImpl.get());
}
}  // namespace

GLSHIM_EXPORT int glshimGetStats(GlshimContext* ctx, GlshimStats* out) {
    glshim::state::Context* c = resolve(ctx);
    if (!c || !out) return 0;
    const glshim::geometry::Stats& s = c->pipeline.stats;
    *out = GlshimStats{s.verticesLit, s.lightingBatches, s.verticesSubmitted, s.primitives, s.draws};
    return 1;
}

GLSHIM_EXPORT void glshimResetStats(GlshimContext* ctx) {
    if (glshim::state::Context* c = resolve(ctx)) c->pipeline.stats = {};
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
