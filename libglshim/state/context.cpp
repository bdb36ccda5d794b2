// Context construction and the thread-local current context (GL 2.1 §2.5, Table 6.x initial values).
#include "state/context.hpp"

namespace glshim::state {

namespace detail {
__thread Context* tCurrentContext __attribute__((tls_model("initial-exec"))) = nullptr;
__thread bool tForeignCurrent __attribute__((tls_model("initial-exec"))) = false;
}

Context::Context(GlshimBackend b) : backend(b) {
    modelview.maxDepth = kMaxModelviewStackDepth;
    projection.maxDepth = kMaxProjectionStackDepth;
    texture.maxDepth = kMaxTextureStackDepth;
}

MatrixStack& Context::currentStack() {
    switch (transform.matrixMode) {
        case GL_PROJECTION: return projection;
        case GL_TEXTURE: return texture;
        default: return modelview;
    }
}

void setCurrent(Context* ctx) { detail::tCurrentContext = ctx; }

}  // namespace glshim::state
