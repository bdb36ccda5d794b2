// Context construction (GL 2.1 §2.5, Table 6.x initial values).
#include "state/context.hpp"

namespace glshim::state {

Context::Context(GlshimBackend b) : backend(b) {
    modelview.maxDepth = kMaxModelviewStackDepth;
    projection.maxDepth = kMaxProjectionStackDepth;
    for (MatrixStack& t : textures) t.maxDepth = kMaxTextureStackDepth;
}

MatrixStack* Context::currentStack() {
    switch (transform.matrixMode) {
        case GL_PROJECTION: return &projection;
        case GL_TEXTURE: return activeTexture < kMaxTextureCoords ? &textures[activeTexture] : nullptr;
        default: return &modelview;
    }
}

void Context::adoptDriverLimits(int modelviewDepth, int projectionDepth, int textureDepth, int attrib, int clientAttrib) {
    // NOTE: GL's minimums (Table 6.50) bound what a driver may answer; a nonsense answer keeps glshim's.
    if (modelviewDepth >= 16) modelview.maxDepth = modelviewDepth;
    if (projectionDepth >= 2) projection.maxDepth = projectionDepth;
    if (textureDepth >= 2)
        for (MatrixStack& t : textures) t.maxDepth = textureDepth;
    if (attrib >= 16) maxAttribStackDepth = attrib;
    if (clientAttrib >= 16) maxClientAttribStackDepth = clientAttrib;
}

}  // namespace glshim::state
