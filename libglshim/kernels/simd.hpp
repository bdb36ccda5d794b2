// SIMD lighting kernels: per-draw preparation, runtime ISA dispatch, precision modes (GL 2.1 §2.14.1).
#pragma once

#include <cstdint>
#include <memory>

#include "kernels/reference.hpp"
#include "kernels/soa_io.hpp"
#include "validate/derived_lighting.hpp"
#include "validate/lighting_cache.hpp"

namespace glshim::kernels {

using Precision = validate::Precision;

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

// Derived lighting for one draw (validate's cache) and the kernel code its key takes.
class PreparedLighting {
public:
    // Derives (or reuses) the kernel inputs. False: the state needs the scalar reference.
    bool prepare(const ReferenceInputs& in, bool hasColor, Precision p);
    // Lights with the prepared kernel; any strides (unit strides are read in place).
    void light(const VertexBatch& batch, const LitColors& out, unsigned threads = 1) const;
    std::uint64_t keyHash() const { return cache_.keyHash(); }
    const validate::LightingKey& key() const { return cache_.key(); }
    const validate::DerivedLighting& derived() const { return cache_.derived(); }
    bool valid() const { return cache_.valid(); }
    std::uint64_t derivations() const { return cache_.derivations(); }
    Precision effectivePrecision() const { return cache_.effectivePrecision(); }
    bool floatLanes() const { return cache_.floatLanes(); }
    // The compiled code the key takes (one light has its own path).
    KernelShape shape() const { return shape_; }

private:
    // The reference evaluator's colors for the vertices of [b, e) with a non-finite input.
    bool colorRead(const VertexBatch& batch) const;
    void relightNonFinite(const VertexBatch& batch, const LitColors& out, std::size_t b, std::size_t e) const;

    validate::LightingCache cache_;
    KernelShape shape_ = KernelShape::OneSidedLights;
};

KernelShape kernelShape(const validate::LightingKey& key);

// One-shot: lights with the SIMD kernel when the state allows it, else with the reference.
// Returns the key hash of the kernel used (0 for the reference).
std::uint64_t lightBatch(const ReferenceInputs& in, const VertexBatch& batch, const LitColors& out, Precision p,
                         unsigned threads = 1);

}  // namespace glshim::kernels
