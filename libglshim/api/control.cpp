// The glshim control API of include/glshim/glshim.h: contexts and CPU lighting of vertex arrays.
#include "api/common.hpp"
#include "kernels/reference.hpp"

struct GlshimContext {
    explicit GlshimContext(GlshimBackend b) : impl(b) {}
    glshim::state::Context impl;
};

namespace {
thread_local GlshimContext* tCurrentHandle = nullptr;
}

using namespace glshim::api;

GLSHIM_EXPORT GlshimContext* glshimCreateContext(const GlshimContextDesc* desc) {
    const GlshimContextDesc d = desc ? *desc : GlshimContextDesc{GLSHIM_BACKEND_NULL, 0, 0};
    if (d.backend != GLSHIM_BACKEND_NULL || d.width < 0 || d.height < 0) return nullptr;
    auto* handle = new GlshimContext(d.backend);
    handle->impl.viewport.viewport = {0, 0, d.width, d.height};
    return handle;
}

GLSHIM_EXPORT int glshimMakeCurrent(GlshimContext* ctx) {
    tCurrentHandle = ctx;
    glshim::state::setCurrent(ctx ? &ctx->impl : nullptr);
    return 1;
}

GLSHIM_EXPORT GlshimContext* glshimGetCurrentContext(void) { return tCurrentHandle; }

GLSHIM_EXPORT void glshimDestroyContext(GlshimContext* ctx) {
    if (!ctx) return;
    if (tCurrentHandle == ctx) glshimMakeCurrent(nullptr);
    delete ctx;
}

GLSHIM_EXPORT unsigned int glshimLightVertices(int n, const float* positions, const float* normals,
                                               const float* colors, float* out_front_primary,
                                               float* out_front_secondary, float* out_back_primary,
                                               float* out_back_secondary) {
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
    glshim::kernels::VertexBatch batch;
    batch.count = static_cast<std::size_t>(n);
    batch.position = positions;
    batch.normal = normals;
    batch.color = colors;
    glshim::kernels::LitColors out{out_front_primary, out_front_secondary, out_back_primary, out_back_secondary};
    glshim::kernels::lightReference(in, batch, out);
    return 0;
}

GLSHIM_EXPORT const char* glshimVersion(void) { return "0.1.0"; }
