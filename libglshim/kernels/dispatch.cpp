// Runtime dispatch of the SIMD lighting kernels over Highway targets, batch preparation and threads (GL 2.1 §2.14.1).
#undef HWY_TARGET_INCLUDE
#define HWY_TARGET_INCLUDE "kernels/dispatch.cpp"
// SSSE3 adds compile time and nothing over SSE4 on the machines we run on.
#ifndef HWY_DISABLED_TARGETS
#define HWY_DISABLED_TARGETS HWY_SSSE3
#endif
#include "hwy/foreach_target.h"  // IWYU pragma: keep
#include "hwy/highway.h"
#include "kernels/light_batch-inl.hpp"

#if HWY_ONCE
#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <thread>
#include <vector>

#include "kernels/simd.hpp"
#include "kernels/thread_pool.hpp"

namespace glshim::kernels {

HWY_EXPORT(LightSoa);

Precision precisionFromEnvironment() {
    const char* v = std::getenv("GLSHIM_PRECISION");
    return (v && std::strcmp(v, "fast") == 0) ? Precision::Fast : Precision::Exact;
}

unsigned threadsFromEnvironment() {
    const char* v = std::getenv("GLSHIM_THREADS");
    if (v && *v) {
        const long n = std::strtol(v, nullptr, 10);
        if (n >= 1) return static_cast<unsigned>(std::min(n, 64L));
    }
    const unsigned hc = std::thread::hardware_concurrency();
    return hc ? hc : 1;
}

const char* activeTargetName() {
    const std::int64_t t = hwy::SupportedTargets() & HWY_TARGETS;
    return hwy::TargetName(t & -t);
}

std::int64_t compiledTargets() { return hwy::SupportedTargets() & HWY_TARGETS; }

void forceTargets(std::int64_t targets) { hwy::SetSupportedTargetsForTest(targets); }

KernelShape kernelShape(const validate::LightingKey& key) {
    if (key.twoSided) return KernelShape::TwoSidedLights;
    if (key.lightCount != 1) return KernelShape::OneSidedLights;
    return key.lights[0].kind == static_cast<std::uint8_t>(validate::LightKind::Directional) ? KernelShape::OneDirectional
                                                                                            : KernelShape::OnePositional;
}

bool PreparedLighting::prepare(const ReferenceInputs& in, bool hasColor, Precision p) {
    const bool ok = cache_.prepare(in, hasColor, p);
    shape_ = kernelShape(cache_.key());
    return ok;
}

namespace {

// A group of C streams as the kernels read it: unit-stride columns (null streams allowed), or
// one packed array (stream k at data + k, stride C). False: another layout.
template <typename Stream>
bool groupLayout(const Stream* g, std::size_t c, bool& packed) {
    packed = g[0].data != nullptr && g[0].stride == c;
    for (std::size_t k = 0; k < c; ++k) {
        if (packed && (g[k].data != g[0].data + k || g[k].stride != c)) packed = false;
    }
    if (packed) return true;
    for (std::size_t k = 0; k < c; ++k)
        if (g[k].data && g[k].stride != 1) return false;
    return true;
}

// The kernels' view of the batch, read and written in place; false if some stream has another
// layout (it is then gathered into columns block by block).
bool ioOf(const VertexBatch& b, const LitColors& out, SoaIo& io) {
    if (!groupLayout(b.position, 4, io.packedPosition) || !groupLayout(b.normal, 3, io.packedNormal)) return false;
    if (b.hasColor && !groupLayout(b.color, 4, io.packedColor)) return false;
    const OutStream* groups[4] = {out.frontPrimary, out.frontSecondary, out.backPrimary, out.backSecondary};
    for (int g = 0; g < 4; ++g)
        if (!groupLayout(groups[g], 4, io.packedOut[g])) return false;
    for (int k = 0; k < 4; ++k) io.in[kPx + k] = b.position[k].data;
    for (int k = 0; k < 3; ++k) io.in[kNx + k] = b.normal[k].data;
    if (b.hasColor)
        for (int k = 0; k < 4; ++k) io.in[kCr + k] = b.color[k].data;
    for (int g = 0; g < 4; ++g)
        for (int k = 0; k < 4; ++k) io.out[g * 4 + k] = groups[g][k].data;
    return true;
}

// Whether the inputs of vertex i the kernels read are finite (x, y, z only if `xyz`: a key that
// needs neither the eye position nor a projective modelview reads w alone; colors if `color`).
bool vertexFinite(const VertexBatch& v, std::size_t i, bool xyz, bool color) {
    for (int k = xyz ? 0 : 3; k < 4; ++k)
        if (v.position[k].data && !std::isfinite(v.position[k][i])) return false;
    for (int k = 0; k < 3; ++k)
        if (v.normal[k].data && !std::isfinite(v.normal[k][i])) return false;
    if (color)
        for (int k = 0; k < 4; ++k)
            if (v.color[k].data && !std::isfinite(v.color[k][i])) return false;
    return true;
}

// Vertex i alone, as a batch of one (its streams and outputs offset to it).
VertexBatch oneVertex(const VertexBatch& v, std::size_t i) {
    VertexBatch one = v;
    one.count = 1;
    auto at = [i](FloatStream& s) {
        if (s.data) s.data += i * s.stride;
    };
    for (FloatStream& s : one.position) at(s);
    for (FloatStream& s : one.normal) at(s);
    for (FloatStream& s : one.color) at(s);
    // Colors the lighting does not read may be left out of a batch (null streams): the
    // reference then takes the current color, which it does not read either.
    for (const FloatStream& s : one.color) one.hasColor = one.hasColor && s.data != nullptr;
    return one;
}
LitColors oneOutput(const LitColors& o, std::size_t i) {
    LitColors one = o;
    for (OutStream* g : {one.frontPrimary, one.frontSecondary, one.backPrimary, one.backSecondary})
        for (int k = 0; k < 4; ++k)
            if (g[k].data) g[k].data += i * g[k].stride;
    return one;
}

}  // namespace

// Whether the lighting reads the batch's per-vertex colors: color material on a face it lights.
// (A color it does not read decides nothing, finite or not.)
bool PreparedLighting::colorRead(const VertexBatch& batch) const {
    if (!batch.hasColor) return false;
    const validate::LightingKey& key = cache_.key();
    const int sides = key.twoSided ? 2 : 1;
    for (int s = 0; s < sides; ++s)
        if (key.colorMaterial[s] != static_cast<std::uint8_t>(validate::ColorMaterialMode::None)) return true;
    return false;
}

// NOTE: a per-vertex input the kernel read that is not finite (a position or normal component,
// a color-material color) takes the reference evaluator for that vertex, so every path gives the
// one answer the spec notes §10 rules give (NaN clamps to 0, +Inf to 1), whatever the lanes would
// have made of it. Inputs the key does not read decide nothing.
void PreparedLighting::relightNonFinite(const VertexBatch& batch, const LitColors& out, std::size_t b,
                                        std::size_t e) const {
    const ReferenceInputs in = cache_.inputs();
    const bool color = colorRead(batch);
    const validate::LightingKey& key = cache_.key();
    const bool xyz = key.needEyePosition || !key.affineModelview;
    for (std::size_t i = b; i < e; ++i)
        if (!vertexFinite(batch, i, xyz, color)) lightReference(in, oneVertex(batch, i), oneOutput(out, i));
}

void PreparedLighting::light(const VertexBatch& batch, const LitColors& out, unsigned threads) const {
    const auto fn = HWY_DYNAMIC_DISPATCH(LightSoa);
    const bool approximate = cache_.effectivePrecision() == Precision::Fast;
    const bool inFloat = approximate || cache_.floatLanes();
    const validate::DerivedLighting* ex = inFloat ? nullptr : &cache_.derived();
    const validate::DerivedLightingT<float>* fa = inFloat ? &cache_.derivedFloat() : nullptr;
    const std::size_t n = batch.count;
    if (SoaIo io; ioOf(batch, out, io)) {
        // The kernels say whether a range read a non-finite input: only then is it looked at.
        auto run = [&](std::size_t b, std::size_t e) {
            if (fn(ex, fa, approximate, shape_, &io, b, e)) relightNonFinite(batch, out, b, e);
        };
        if (threads > 1 && n >= kParallelVertices) {
            // Split on multiples of 64 so every vertex goes through the same vector code as on
            // one thread: the results are identical.
            ThreadPool::instance().parallelFor(n, threads, 64, [&](std::size_t b, std::size_t e) { run(b, e); });
        } else {
            run(0, n);
        }
        return;
    }
    // Other layouts (strides neither 1 nor packed): gather blocks into unit-stride scratch, light, scatter.
    constexpr std::size_t kBlock = 256;
    std::vector<float> scratch((kInStreams + kOutStreams) * kBlock);
    for (std::size_t base = 0; base < n; base += kBlock) {
        const std::size_t m = std::min(kBlock, n - base);
        SoaIo io;
        for (int s = 0; s < kInStreams; ++s) {
            float* dst = scratch.data() + static_cast<std::size_t>(s) * kBlock;
            const FloatStream* src = s < kNx ? &batch.position[s] : s < kCr ? &batch.normal[s - kNx] : &batch.color[s - kCr];
            if ((s >= kCr && !batch.hasColor) || !src->data) continue;  // a stream the kernels do not read
            for (std::size_t k = 0; k < m; ++k) dst[k] = (*src)[base + k];
            io.in[s] = dst;
        }
        const OutStream* groups[4] = {out.frontPrimary, out.frontSecondary, out.backPrimary, out.backSecondary};
        for (int s = 0; s < kOutStreams; ++s)
            io.out[s] = groups[s / 4][s % 4].data ? scratch.data() + static_cast<std::size_t>(kInStreams + s) * kBlock : nullptr;
        const bool look = fn(ex, fa, approximate, shape_, &io, 0, m);
        for (int s = 0; s < kOutStreams; ++s) {
            if (!io.out[s]) continue;
            const OutStream& o = groups[s / 4][s % 4];
            for (std::size_t k = 0; k < m; ++k) o.set(base + k, io.out[s][k]);
        }
        if (look) relightNonFinite(batch, out, base, base + m);
    }
}

std::uint64_t lightBatch(const ReferenceInputs& in, const VertexBatch& batch, const LitColors& out, Precision p,
                         unsigned threads) {
    PreparedLighting prep;
    if (!prep.prepare(in, batch.hasColor, p)) {
        lightReference(in, batch, out);
        return 0;
    }
    prep.light(batch, out, threads);
    return prep.keyHash();
}

}  // namespace glshim::kernels
#endif  // HWY_ONCE
