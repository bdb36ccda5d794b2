// Context construction and the thread-local current context (GL 2.1 §2.5, Table 6.x initial values).
#include "state/context.hpp"

namespace glshim::state {

namespace {
thread_local Context* tCurrent = nullptr;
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

Context* current() { return tCurrent; }
void setCurrent(Context* ctx) { tCurrent = ctx; }

}  // namespace glshim::state
