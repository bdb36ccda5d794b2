// SIMD lighting kernels: per-draw preparation, runtime ISA dispatch, precision modes (GL 2.1 §2.14.1).
#pragma once

#include <cstdint>
#include <memory>

#include "kernels/reference.hpp"
#include "kernels/soa_io.hpp"
#include "validate/derived_lighting.hpp"

namespace glshim::kernels {

enum class Precision { Exact, Fast };

// GLSHIM_PRECISION: "exact" (default) or "fast". Read on every call (cheap; tests switch it).
Precision precisionFromEnvironment();
// GLSHIM_THREADS: worker count for batches of ≥ kParallelVertices (default: the core count).
unsigned threadsFromEnvironment();
inline constexpr std::size_t kParallelVertices = 65536;

// The Highway target the kernels dispatch to here (e.g. "AVX3", "AVX2", "SSE4", "EMU128").
const char* activeTargetName();
// Every target compiled in and supported by this CPU, as Highway bits (for tests).
std::int64_t compiledTargets();
// Restricts dispatch to the given Highway target bits (tests); 0 restores the default.
void forceTargets(std::int64_t targets);

// Derived lighting for one draw, cached across batches with the same inputs.
class PreparedLighting {
public:
    // Derives (or reuses) the kernel inputs. False: the state needs the scalar reference.
    bool prepare(const ReferenceInputs& in, bool hasColor, Precision p);
    // Lights with the prepared kernel; any strides (unit strides are read in place).
    void light(const VertexBatch& batch, const LitColors& out, unsigned threads = 1) const;
    std::uint64_t keyHash() const { return keyHash_; }
    const validate::LightingKey& key() const { return exact_.key; }
    const validate::DerivedLighting& derived() const { return exact_; }
    bool valid() const { return valid_; }
    Precision effectivePrecision() const { return effective_; }
    // Exact mode in float lanes (twice the lanes of double): keys whose worst error float
    // arithmetic keeps within the exact bound (dispatch.cpp says which).
    bool floatLanes() const { return floatLanes_; }
    // The compiled code the key takes (one light has its own path).
    KernelShape shape() const { return shape_; }

private:
    // The reference evaluator's colors for the vertices of [b, e) with a non-finite input.
    bool colorRead(const VertexBatch& batch) const;
    void relightNonFinite(const VertexBatch& batch, const LitColors& out, std::size_t b, std::size_t e) const;

    bool valid_ = false;
    bool cached_ = false;
    Precision precision_ = Precision::Exact;   // asked for
    Precision effective_ = Precision::Exact;   // used (fast falls back to exact for some keys)
    bool hasColor_ = false;
    state::LightingGroup lighting_{};
    bool normalize_ = false, rescale_ = false;
    glm::mat4 modelview_{1.0f};
    glm::vec4 currentColor_{1.0f};
    validate::DerivedLighting exact_{};
    validate::DerivedLightingT<float> fast_{};
    bool floatLanes_ = false;
    KernelShape shape_ = KernelShape::OneSidedLights;
    std::uint64_t keyHash_ = 0;
};

KernelShape kernelShape(const validate::LightingKey& key);

// One-shot: lights with the SIMD kernel when the state allows it, else with the reference.
// Returns the key hash of the kernel used (0 for the reference).
std::uint64_t lightBatch(const ReferenceInputs& in, const VertexBatch& batch, const LitColors& out, Precision p,
                         unsigned threads = 1);

}  // namespace glshim::kernels
