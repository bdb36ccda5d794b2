// The scalar reference evaluator (the oracle, spec notes §1-§3, §10) on the current context's state, for stress cases whose state the SIMD kernels would otherwise take.
#include <GL/gl.h>

#include "glshim/glshim.h"
#include "kernels/reference.hpp"
#include "api/handle.hpp"
#include "stress/reference_path.hpp"

namespace glshim::test::stress {

unsigned lightWithReference(int n, const float* positions, const float* normals, const float* colors, float* fp,
                            float* fs, float* bp, float* bs) {
    GlshimContext* h = glshimGetCurrentContext();
    if (!h || n < 0) return GL_INVALID_OPERATION;
    const state::Context& c = h->impl;
    // The inputs glshimLightVertices hands its kernel (api/control.cpp).
    kernels::ReferenceInputs in;
    in.lighting = &c.lighting();
    in.normalizeEnabled = c.transform.normalizeEnabled;
    in.rescaleNormalEnabled = c.transform.rescaleNormalEnabled;
    in.modelview = c.modelview.top();
    in.currentColor = c.current.color;
    in.currentSecondaryColor = c.current.secondaryColor;
    kernels::lightReference(in, kernels::VertexBatch::packed(static_cast<std::size_t>(n), positions, normals, colors),
                            kernels::LitColors::packed(fp, fs, bp, bs));
    return 0;
}

}  // namespace glshim::test::stress
