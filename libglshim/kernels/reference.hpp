// The scalar reference evaluator: a literal transcription of GL 2.1 §2.14.1 in double (the oracle).
#pragma once

#include <cstddef>

#include <glm/glm.hpp>

#include "validate/lighting_inputs.hpp"

namespace glshim::kernels {

// The reference reads what validate derives from (validate/lighting_inputs.hpp).
using ReferenceInputs = validate::LightingInputs;

// One float component of a vertex stream: element i is data[i * stride].
struct FloatStream {
    const float* data = nullptr;
    std::size_t stride = 0;
    float operator[](std::size_t i) const { return data[i * stride]; }
};
struct OutStream {
    float* data = nullptr;
    std::size_t stride = 0;
    void set(std::size_t i, float v) const {
        if (data) data[i * stride] = v;
    }
};

// A batch of object-space vertices, one stream per component (SoA when every stride is 1,
// packed AoS when the strides are the vector sizes).
struct VertexBatch {
    std::size_t count = 0;
    FloatStream position[4];
    FloatStream normal[3];
    FloatStream color[4];  // the per-vertex current color (color material, unlit color)
    bool hasColor = false;  // false: every vertex takes ReferenceInputs::currentColor

    // Packed arrays: 4 floats per position, 3 per normal, 4 per color (or nullptr).
    static VertexBatch packed(std::size_t n, const float* pos4, const float* nrm3, const float* col4);
};

// RGBA outputs, one stream per component; a null data pointer skips that component.
struct LitColors {
    OutStream frontPrimary[4], frontSecondary[4], backPrimary[4], backSecondary[4];
    static LitColors packed(float* fp, float* fs, float* bp, float* bs);
};

void lightReference(const ReferenceInputs& in, const VertexBatch& batch, const LitColors& out);

}  // namespace glshim::kernels
