// The SIMD batch lighting kernel, compiled once per Highway target (GL 2.1 §2.14.1 on SoA batches, spec notes §10).
//
// One vector of vertices at a time, every light of the LightingKey in turn, compiled per shape of
// the key (KernelShape). Lane type double (GLSHIM_PRECISION=exact, keys float cannot keep within
// 1e-5) or float (exact keys it can, dispatch.cpp; and fast). Integer powers by repeated squaring,
// others as exp(e·log x); float lanes use the hardware estimates of 1/√x and 1/x with a Newton step
// (fast: 1/x without the step).
// NOTE: no include guard on purpose: foreach_target.h re-includes this file per target.
#if defined(GLSHIM_KERNELS_LIGHT_BATCH_INL_H_) == defined(HWY_TARGET_TOGGLE)
#ifdef GLSHIM_KERNELS_LIGHT_BATCH_INL_H_
#undef GLSHIM_KERNELS_LIGHT_BATCH_INL_H_
#else
#define GLSHIM_KERNELS_LIGHT_BATCH_INL_H_
#endif

#include <cstddef>
#include <limits>
#include <type_traits>

#include "hwy/cache_control.h"
#include "hwy/contrib/math/math-inl.h"
#include "hwy/highway.h"
#include "kernels/soa_io.hpp"
#include "validate/derived_lighting.hpp"

HWY_BEFORE_NAMESPACE();
namespace glshim::kernels::HWY_NAMESPACE {
namespace hn = hwy::HWY_NAMESPACE;

template <class D>
HWY_INLINE hn::Vec<D> LoadStream(D d, const float* p) {
    if constexpr (std::is_same_v<hn::TFromD<D>, float>) {
        return hn::LoadU(d, p);
    } else {
        const hn::Rebind<float, D> df;
        return hn::PromoteTo(d, hn::LoadU(df, p));
    }
}

template <class D>
HWY_INLINE void StoreStream(D d, hn::Vec<D> v, float* p) {
    if (!p) return;
    if constexpr (std::is_same_v<hn::TFromD<D>, float>) {
        hn::StoreU(v, d, p);
    } else {
        const hn::Rebind<float, D> df;
        hn::StoreU(hn::DemoteTo(df, v), df, p);
    }
}

// Interleaved groups (SoaIo's packed groups) of the vertices at p: float lanes read and write
// them in place, double lanes through float vectors of the same lane count.
template <class D>
HWY_INLINE void LoadPacked3(D d, const float* p, hn::Vec<D>& a, hn::Vec<D>& b, hn::Vec<D>& c) {
    if constexpr (std::is_same_v<hn::TFromD<D>, float>) {
        hn::LoadInterleaved3(d, p, a, b, c);
    } else {
        const hn::Rebind<float, D> df;
        hn::Vec<decltype(df)> fa, fb, fc;
        hn::LoadInterleaved3(df, p, fa, fb, fc);
        a = hn::PromoteTo(d, fa);
        b = hn::PromoteTo(d, fb);
        c = hn::PromoteTo(d, fc);
    }
}

template <class D>
HWY_INLINE void LoadPacked4(D d, const float* p, hn::Vec<D>& a, hn::Vec<D>& b, hn::Vec<D>& c, hn::Vec<D>& e) {
    if constexpr (std::is_same_v<hn::TFromD<D>, float>) {
        hn::LoadInterleaved4(d, p, a, b, c, e);
    } else {
        const hn::Rebind<float, D> df;
        hn::Vec<decltype(df)> fa, fb, fc, fe;
        hn::LoadInterleaved4(df, p, fa, fb, fc, fe);
        a = hn::PromoteTo(d, fa);
        b = hn::PromoteTo(d, fb);
        c = hn::PromoteTo(d, fc);
        e = hn::PromoteTo(d, fe);
    }
}

template <class D>
HWY_INLINE void StorePacked4(D d, hn::Vec<D> a, hn::Vec<D> b, hn::Vec<D> c, hn::Vec<D> e, float* p) {
    if constexpr (std::is_same_v<hn::TFromD<D>, float>) {
        hn::StoreInterleaved4(a, b, c, e, d, p);
    } else {
        const hn::Rebind<float, D> df;
        hn::StoreInterleaved4(hn::DemoteTo(df, a), hn::DemoteTo(df, b), hn::DemoteTo(df, c), hn::DemoteTo(df, e), df, p);
    }
}

// Float lanes on x86 targets, whose estimates of 1/x and 1/√x carry at least 12 bits (one Newton
// step then gives float precision). The scalar targets' bit trick and NEON's 8-bit estimates are
// too coarse: those divide.
template <class D>
inline constexpr bool kEstimates = std::is_same_v<hn::TFromD<D>, float> && HWY_ARCH_X86 && HWY_TARGET != HWY_SCALAR &&
                                   HWY_TARGET != HWY_EMU128;

// Where x is at least the smallest normal float (the lower end of the estimates' domain).
template <class D>
HWY_INLINE hn::Mask<D> AtLeastFloatMin(D d, hn::Vec<D> x) {
    using T = hn::TFromD<D>;
    return hn::Ge(x, hn::Set(d, T(std::numeric_limits<float>::min())));
}

// Where x is a normal float (the estimates' domain).
template <class D>
HWY_INLINE hn::Mask<D> NormalFloat(D d, hn::Vec<D> x) {
    using T = hn::TFromD<D>;
    return hn::And(AtLeastFloatMin(d, x), hn::Le(x, hn::Set(d, T(1.7e38f))));
}

// 1/√x for x > 0; 0 for x ≤ 0, NaN (so unit(0) = 0, spec notes §10) and +∞. Float lanes: the
// hardware estimate and one Newton step (within a few ulp) where x is a normal float; other lanes,
// and double lanes, divide by the square root. Each lane's result depends on that lane alone.
// The estimate of 1/√x refined by one Newton step, for normal floats x (kEstimates targets).
template <class D>
HWY_INLINE hn::Vec<D> RsqrtRefined(D d, hn::Vec<D> x) {
    using T = hn::TFromD<D>;
    const auto e = hn::ApproximateReciprocalSqrt(x);
    return hn::Mul(e, hn::NegMulAdd(hn::Mul(hn::Set(d, T(0.5)), x), hn::Mul(e, e), hn::Set(d, T(1.5))));
}

// small: x is known to be NaN or at most 4 (+ a few ulp), e.g. the squared length of a sum of
// two vectors of length ≤ 1: only the lower end of the estimate's domain needs a check.
template <class D>
HWY_INLINE hn::Vec<D> RsqrtOrZero(D d, hn::Vec<D> x, bool small = false) {
    using T = hn::TFromD<D>;
    const auto exact = [d, x] { return hn::IfThenElseZero(hn::Gt(x, hn::Zero(d)), hn::Div(hn::Set(d, T(1)), hn::Sqrt(x))); };
    if constexpr (kEstimates<D>) {
        auto r = RsqrtRefined(d, x);
        const auto normal = small ? AtLeastFloatMin(d, x) : NormalFloat(d, x);
        if (HWY_UNLIKELY(!hn::AllTrue(d, normal))) r = hn::IfThenElse(normal, r, exact());
        return r;
    } else {
        return exact();
    }
}

// 1/x for an attenuation denominator x ≥ 0 (0 → +∞, the spec notes §10 saturation; NaN stays NaN).
// Float lanes: the hardware estimate where x is a normal float, refined by one Newton step, except
// in fast mode (the estimate alone: within 2^-11 relative, inside fast mode's 1e-3 bound, see
// GLSHIM_PRECISION in the README); other lanes and double lanes divide. normal: every lane of x is
// known to be a normal float (no check).
template <class D>
HWY_INLINE hn::Vec<D> Reciprocal(D d, hn::Vec<D> x, bool approximate, bool normal = false) {
    using T = hn::TFromD<D>;
    const auto one = hn::Set(d, T(1));
    if constexpr (kEstimates<D>) {
        auto r = hn::ApproximateReciprocal(x);
        if (!approximate) r = hn::Mul(r, hn::NegMulAdd(x, r, hn::Set(d, T(2))));
        if (normal) return r;
        const auto inDomain = NormalFloat(d, x);
        if (HWY_UNLIKELY(!hn::AllTrue(d, inDomain))) r = hn::IfThenElse(inDomain, r, hn::Div(one, x));
        return r;
    } else {
        return hn::Div(one, x);
    }
}

// x^e for x ≥ 0 and e > 0 (the caller handles e = 0 → 1, GL 2.1 §2.1.1): exp(e·ln x), 0 at x = 0.
template <class D>
HWY_INLINE hn::Vec<D> PowPositive(D d, hn::Vec<D> x, hn::TFromD<D> e) {
    using T = hn::TFromD<D>;
    constexpr T kTiny = std::numeric_limits<T>::min();
    const auto lg = hn::Log(d, hn::Max(x, hn::Set(d, kTiny)));
    // NOTE: no floor on the argument: Highway's Exp returns subnormals down to its bound and 0
    // below, like std::pow, which matters when an infinite attenuation multiplies the result.
    // Highway's Exp is valid up to 104 (float) / 706 (double): cap at the overflow point.
    constexpr T kCap = sizeof(T) == 4 ? T(88.72) : T(709.7);
    auto r = hn::Exp(d, hn::Min(hn::Mul(hn::Set(d, e), lg), hn::Set(d, kCap)));
    // Float lanes: an unnormalized normal can overflow x^e where double does not; the largest
    // float still saturates the color, without the NaN that ∞ · 0 would give.
    if constexpr (sizeof(T) == 4) r = hn::Min(r, hn::Set(d, T(3.4028234663852886e38)));
    return hn::IfThenElseZero(hn::Gt(x, hn::Zero(d)), r);
}

// x^e for an integer e in [1, 128] by repeated squaring: at most 14 products.
template <class D>
HWY_INLINE hn::Vec<D> Squarings(hn::Vec<D> x, unsigned e) {
    auto b = x;
    if ((e & (e - 1u)) == 0u) {
        // A power of two (the common 2, 8, 32, 64, 128): the same squarings, one jump in.
        switch (e) {
            case 128u: b = hn::Mul(b, b); [[fallthrough]];
            case 64u: b = hn::Mul(b, b); [[fallthrough]];
            case 32u: b = hn::Mul(b, b); [[fallthrough]];
            case 16u: b = hn::Mul(b, b); [[fallthrough]];
            case 8u: b = hn::Mul(b, b); [[fallthrough]];
            case 4u: b = hn::Mul(b, b); [[fallthrough]];
            case 2u: b = hn::Mul(b, b); [[fallthrough]];
            default: break;
        }
        return b;
    }
    while (!(e & 1u)) {
        b = hn::Mul(b, b);
        e >>= 1;
    }
    auto r = b;
    while (e >>= 1) {
        b = hn::Mul(b, b);
        if (e & 1u) r = hn::Mul(r, b);
    }
    return r;
}

// The largest finite value where x^e overflowed (so that an infinite attenuation times it is
// not NaN); bounded: x^e cannot overflow, nothing to do.
template <class D>
HWY_INLINE hn::Vec<D> SaturatePower(D d, hn::Vec<D> p, bool bounded) {
    return bounded ? p : hn::Min(p, hn::Set(d, hwy::HighestValue<hn::TFromD<D>>()));
}

// x^e for an integer e in [1, 128] (the usual shininess and spot exponents), taken of x's
// positive part: repeated squaring instead of a log and an exp, and no less accurate (error ≤
// (e−1)·ε relative). Same edge behaviour as PowPositive: 0 at x ≤ 0 or NaN, saturating at the
// largest finite value instead of ∞. bounded: x ≤ 1 + a few ulp (a cosine of unit vectors), whose
// power cannot overflow, so the saturation is skipped (the result is the same).
template <class D>
HWY_INLINE hn::Vec<D> PowInteger(D d, hn::Vec<D> x, unsigned e, bool bounded) {
    return SaturatePower(d, Squarings<D>(hn::IfThenElseZero(hn::Gt(x, hn::Zero(d)), x), e), bounded);  // 0^e = 0 for e ≥ 1
}

// e as an integer in [1, 128] for PowInteger, or 0 (GL's exponents lie in [0, 128]).
template <typename T>
inline unsigned IntegerExponent(T e) {
    const unsigned ie = e >= T(1) && e <= T(128) ? static_cast<unsigned>(e) : 0u;
    return static_cast<T>(ie) == e ? ie : 0u;
}

// x^e of x's positive part (0 at x ≤ 0 or NaN) for e > 0; ie = IntegerExponent(e); bounded as
// for PowInteger.
template <class D>
HWY_INLINE hn::Vec<D> Pow(D d, hn::Vec<D> x, hn::TFromD<D> e, unsigned ie, bool bounded) {
    return ie ? PowInteger(d, x, ie, bounded) : PowPositive(d, x, e);
}

// c^k for c = cos², the power 2k of a cosine (lights' squaredCosine); bounded as for PowInteger.
template <class D>
HWY_INLINE hn::Vec<D> SquaredPower(D d, hn::Vec<D> c, unsigned k, bool bounded) {
    return SaturatePower(d, Squarings<D>(c, k), bounded);
}

template <class D>
HWY_INLINE hn::Vec<D> Clamp01(D d, hn::Vec<D> v) {
    using T = hn::TFromD<D>;
    return hn::IfThenElseZero(hn::Gt(v, hn::Zero(d)), hn::Min(v, hn::Set(d, T(1))));  // NaN → 0
}

template <class D>
HWY_INLINE hn::Vec<D> Dot3(hn::Vec<D> ax, hn::Vec<D> ay, hn::Vec<D> az, hn::Vec<D> bx, hn::Vec<D> by, hn::Vec<D> bz) {
    return hn::MulAdd(az, bz, hn::MulAdd(ay, by, hn::Mul(ax, bx)));
}

// Scales (x, y, z) to unit length (0 stays 0, spec notes §10). Float lanes: a squared length
// outside float's normal range (|v| below ~1e-18 or above ~1e18, e.g. a denormal normal or a 1e30
// light distance) would underflow or overflow; those lanes are first divided by their largest
// component (spec notes §7). Returns the length of the vector as given, for callers that need
// the distance; *rangeOut (if given) tells whether every lane's squared length was in
// [1e-36, 1e36] and took the estimate (so that length lies in about [1e-18, 1e18]).
template <class D>
HWY_INLINE hn::Vec<D> NormalizeInPlace(D d, hn::Vec<D>& x, hn::Vec<D>& y, hn::Vec<D>& z, bool* rangeOut = nullptr) {
    if (rangeOut) *rangeOut = false;
    using T = hn::TFromD<D>;
    const auto len2 = Dot3<D>(x, y, z, x, y, z);
    auto n2 = len2;
    auto scale = hn::Set(d, T(1));
    if constexpr (sizeof(T) == 4) {
        const auto inRange = hn::And(hn::Ge(len2, hn::Set(d, T(1e-36f))), hn::Le(len2, hn::Set(d, T(1e36f))));
        if constexpr (kEstimates<D>) {
            // The common case: every lane's squared length is a normal float, so the estimate
            // needs no edge checks (the same value RsqrtOrZero gives such a lane).
            if (HWY_LIKELY(hn::AllTrue(d, inRange))) {
                if (rangeOut) *rangeOut = true;
                const auto inv = RsqrtRefined(d, len2);
                x = hn::Mul(x, inv);
                y = hn::Mul(y, inv);
                z = hn::Mul(z, inv);
                return hn::Mul(len2, inv);
            }
        }
        if (HWY_UNLIKELY(!hn::AllTrue(d, inRange))) {
            const auto m = hn::Max(hn::Abs(x), hn::Max(hn::Abs(y), hn::Abs(z)));
            // A NaN or an infinite component has no direction to save; 0 stays 0.
            const auto rescue = hn::AndNot(inRange, hn::And(hn::Gt(m, hn::Zero(d)), hn::Lt(m, hn::Inf(d))));
            scale = hn::IfThenElse(rescue, m, scale);
            x = hn::Div(x, scale);
            y = hn::Div(y, scale);
            z = hn::Div(z, scale);
            n2 = Dot3<D>(x, y, z, x, y, z);
        }
    }
    const auto inv = RsqrtOrZero(d, n2);
    x = hn::Mul(x, inv);
    y = hn::Mul(y, inv);
    z = hn::Mul(z, inv);
    if constexpr (kEstimates<D>) {
        // √n2 = n2 · (1/√n2), without a second trip through the divider; +∞ stays +∞.
        return hn::Mul(hn::IfThenElse(hn::Eq(n2, hn::Inf(d)), n2, hn::Mul(n2, inv)), scale);
    } else {
        return hn::Mul(hn::Sqrt(n2), scale);
    }
}

// a·x with 0·∞ = 0 (spec notes §10), for lights whose attenuation may be infinite.
template <class D>
HWY_INLINE hn::Vec<D> MulSat(D d, hn::Vec<D> a, hn::Vec<D> x) {
    return hn::IfThenZeroElse(hn::Eq(x, hn::Zero(d)), hn::Mul(a, x));
}

// The compile-time shape of a key (architecture: principle 1), beside kCM: the number
// of lit sides, and whether the key has exactly one light (its own path, no loop) and of which
// kind. The rest of the key stays run-time branches that are the same for every vector.
enum class Single { Any = 0, Directional = 1, Positional = 2 };

// What each light of a key needs, decided once per call instead of once per vector: which sides
// have a specular term, whether two sides share one power, and the exponents as integers.
struct LightPlan {
    bool spec[2] = {false, false};
    bool sharedPower = false;  // two sides with specular and one shininess
    bool mirrored = false;     // two sides with the same products and power (see LightVector)
    // Mirrored lights whose specular (ambient) product is gray, the same in r, g and b (white
    // lights and gray materials, as most programs set them): one sum for the three channels.
    bool graySpecular = false, grayAmbient = false;
    unsigned spotInt = 0;      // IntegerExponent of the spot exponent
    // The attenuation denominator k0 + k1·d + k2·d² is a normal float for every distance d in
    // [0, 1e18]: float lanes whose distances are that small need no domain check of 1/x.
    bool denominatorNormal = false;
    // Every side with a specular term has an even integer shininess 2k, and n·ĥ comes from a
    // per-vertex h: (n·ĥ)^2k is taken as ((n·h)²/|h|²)^k, a 1/x instead of a 1/√x and one
    // squaring less.
    bool squaredCosine = false;
};
struct KernelPlan {
    unsigned shininessInt[2] = {0, 0};
    unsigned halfShininess[2] = {0, 0};  // k where the shininess is an even integer 2k, else 0
    bool anyGraySpecular = false, anyGrayAmbient = false;
    LightPlan lights[8];
};

template <typename T, bool kCM>
KernelPlan PlanKernel(const validate::DerivedLightingT<T>& g) {
    KernelPlan p;
    for (int s = 0; s < 2; ++s) {
        p.shininessInt[s] = IntegerExponent(g.shininess[s]);
        p.halfShininess[s] = p.shininessInt[s] % 2u == 0u ? p.shininessInt[s] / 2u : 0u;
    }
    for (int l = 0; l < g.key.lightCount; ++l) {
        const validate::LightKey& lk = g.key.lights[l];
        const validate::DerivedLightT<T>& L = g.lights[l];
        LightPlan& lp = p.lights[l];
        for (int s = 0; s < 2; ++s)
            lp.spec[s] = lk.specularActive &&
                         (kCM || L.specular[s][0] != T(0) || L.specular[s][1] != T(0) || L.specular[s][2] != T(0));
        lp.sharedPower = g.key.twoSided && lp.spec[0] && lp.spec[1] && g.shininess[0] == g.shininess[1];
        lp.spotInt = IntegerExponent(L.spotExponent);
        {
            const double k0 = static_cast<double>(L.k0), k1 = static_cast<double>(L.k1), k2 = static_cast<double>(L.k2);
            // Terms ≥ 0, so the denominator is ≥ k0; the margins cover float rounding. NaN fails.
            lp.denominatorNormal = k0 >= 1e-37 && k1 >= 0 && k2 >= 0 && k0 + k1 * 1e18 + k2 * 1e36 <= 1e38;
        }
        bool same = true;
        for (int k = 0; k < 3; ++k)
            same = same && L.ambient[0][k] == L.ambient[1][k] && L.diffuse[0][k] == L.diffuse[1][k] &&
                   L.specular[0][k] == L.specular[1][k];
        lp.mirrored = g.key.twoSided && !kCM && !lk.attenuationMayBeInfinite && !g.key.separateSpecular && same &&
                      lp.spec[0] == lp.spec[1] && (!lp.spec[0] || lp.sharedPower);
        auto gray = [](const T* c) { return c[0] == c[1] && c[1] == c[2]; };
        lp.graySpecular = lp.mirrored && lp.spec[0] && gray(L.specular[0]);
        lp.grayAmbient = lp.mirrored && !L.ambientFolded && gray(L.ambient[0]);
        p.anyGraySpecular = p.anyGraySpecular || lp.graySpecular;
        p.anyGrayAmbient = p.anyGrayAmbient || lp.grayAmbient;
        const bool perVertexHalf = lk.kind != static_cast<std::uint8_t>(validate::LightKind::Directional) || g.key.localViewer;
        lp.squaredCosine = lk.specularActive && perVertexHalf && (lp.spec[0] || lp.spec[1]);
        for (int s = 0; s < (g.key.twoSided ? 2 : 1); ++s)
            lp.squaredCosine = lp.squaredCosine && (!lp.spec[s] || p.halfShininess[s] != 0u);
    }
    return p;
}

// LightVector's stages (GL 2.1 §2.14.1 for one vector of vertices), each inlined into it: the
// vertices' eye-space inputs (VertexInputs), each side's colors before the lights (SideColors),
// each light's factors (LightFactors) and terms (SideColors again), the gray sums, the stores.
// The stages take the same operations in the same order as one function would.

// Whether side s of the key tracks material property a or b with the vertex color (GL 2.1
// §2.14.3).
HWY_INLINE bool Tracks(const validate::LightingKey& key, int s, validate::ColorMaterialMode a, validate::ColorMaterialMode b) {
    const auto mode = static_cast<validate::ColorMaterialMode>(key.colorMaterial[s]);
    return mode == a || mode == b;
}

// One vector of vertices' inputs to the lighting equation, in eye space, and the probe of the
// inputs read (LightVector's).
// NOTE: GCC keeps the members in registers only while no address of the struct outlives the
// inlining (see Cosines): a member kept by address would put the whole struct on the stack.
template <class D, bool kCM>
struct VertexInputs {
    using T = hn::TFromD<D>;
    using V = hn::Vec<D>;
    V nx, ny, nz;       // n
    V vx, vy, vz;       // the eye-space vertex, dehomogenized (needEyePosition, else 0)
    V ex, ey, ez;       // VP_e (local viewer, else 0)
    V ne;               // n·VP_e
    hn::Mask<D> wZero;  // eye w = 0
    V cr, cg, cb, ca;   // the vertex color (kCM, else (0, 0, 0, 1))
    V probe;

    // n, the eye-space normal (GL 2.1 §2.11.3): rescale is folded into the matrix. Unit (or 0)
    // when unitNormals.
    HWY_INLINE void LoadNormal(D d, const validate::DerivedLightingT<T>& g, const SoaIo& io, std::size_t i, bool unitNormals) {
        auto bc = [d](T x) { return hn::Set(d, x); };
        V nox, noy, noz;
        if (io.packedNormal) {
            LoadPacked3(d, io.in[kNx] + 3 * i, nox, noy, noz);
        } else {
            nox = LoadStream(d, io.in[kNx] + i);
            noy = LoadStream(d, io.in[kNy] + i);
            noz = LoadStream(d, io.in[kNz] + i);
        }
        const T* nm = g.normalMatrix;
        nx = hn::MulAdd(bc(nm[2]), noz, hn::MulAdd(bc(nm[1]), noy, hn::Mul(bc(nm[0]), nox)));
        ny = hn::MulAdd(bc(nm[5]), noz, hn::MulAdd(bc(nm[4]), noy, hn::Mul(bc(nm[3]), nox)));
        nz = hn::MulAdd(bc(nm[8]), noz, hn::MulAdd(bc(nm[7]), noy, hn::Mul(bc(nm[6]), nox)));
        // The probe of the inputs: a non-finite component of a vector makes every sum of products
        // of it non-finite (±∞·c is ±∞ or, for c = 0, NaN), so one such sum stands for the vector.
        probe = nx;
        if (unitNormals) {
            NormalizeInPlace(d, nx, ny, nz);  // zero stays zero (spec notes §10)
        }
    }

    // V, the eye-space vertex (GL 2.1 §2.11), VP_e and n·VP_e (GL 2.1 §2.14.1, eq. 2.3).
    HWY_INLINE void LoadPosition(D d, const validate::DerivedLightingT<T>& g, const SoaIo& io, std::size_t i) {
        const validate::LightingKey& key = g.key;
        const V zero = hn::Zero(d), one = hn::Set(d, T(1));
        auto bc = [d](T x) { return hn::Set(d, x); };
        // Eye-space vertex: eye w = 0 gives the unlit result (spec notes §10).
        const T* m = g.modelview;
        const bool xyz = key.needEyePosition || !key.affineModelview;
        V ox = zero, oy = zero, oz = zero, ow;
        if (io.packedPosition) {
            V px, py, pz;
            LoadPacked4(d, io.in[kPx] + 4 * i, px, py, pz, ow);
            if (xyz) {
                ox = px;
                oy = py;
                oz = pz;
            }
        } else {
            if (xyz) {
                ox = LoadStream(d, io.in[kPx] + i);
                oy = LoadStream(d, io.in[kPy] + i);
                oz = LoadStream(d, io.in[kPz] + i);
            }
            ow = LoadStream(d, io.in[kPw] + i);
        }
        V ew = key.affineModelview
                   ? ow
                   : hn::MulAdd(bc(m[15]), ow, hn::MulAdd(bc(m[11]), oz, hn::MulAdd(bc(m[7]), oy, hn::Mul(bc(m[3]), ox))));
        wZero = hn::Eq(ew, zero);
        if (!key.needEyePosition) probe = hn::Add(probe, ew);  // every position component read
        vx = zero;
        vy = zero;
        vz = zero;
        ex = zero;
        ey = zero;
        ez = zero;
        if (key.needEyePosition) {
            vx = hn::MulAdd(bc(m[12]), ow, hn::MulAdd(bc(m[8]), oz, hn::MulAdd(bc(m[4]), oy, hn::Mul(bc(m[0]), ox))));
            vy = hn::MulAdd(bc(m[13]), ow, hn::MulAdd(bc(m[9]), oz, hn::MulAdd(bc(m[5]), oy, hn::Mul(bc(m[1]), ox))));
            vz = hn::MulAdd(bc(m[14]), ow, hn::MulAdd(bc(m[10]), oz, hn::MulAdd(bc(m[6]), oy, hn::Mul(bc(m[2]), ox))));
            probe = hn::Add(probe, hn::Add(vx, ew));  // x, y, z and w
            // Dehomogenize (x·(1/w)); where every eye w is 1 (the usual glVertex3), 1/w is exactly 1
            // and the product changes nothing, so the divider is skipped.
            if (HWY_UNLIKELY(!hn::AllTrue(d, hn::Eq(ew, one)))) {
                const V invW = hn::Div(one, hn::IfThenElse(wZero, one, ew));
                vx = hn::Mul(vx, invW);
                vy = hn::Mul(vy, invW);
                vz = hn::Mul(vz, invW);
            }
            if (key.localViewer) {  // VP_e = unit(−V)
                ex = hn::Neg(vx);
                ey = hn::Neg(vy);
                ez = hn::Neg(vz);
                NormalizeInPlace(d, ex, ey, ez);
            }
        }
        // n·VP_e, the viewer's share of every n·h: VP_e is (0, 0, 1) for the infinite viewer.
        ne = key.localViewer ? Dot3<D>(nx, ny, nz, ex, ey, ez) : nz;
    }

    // The vertex color, the tracked material properties under color material (GL 2.1 §2.14.3);
    // ends the probe.
    HWY_INLINE void LoadColor(D d, const SoaIo& io, std::size_t i) {
        const V zero = hn::Zero(d), one = hn::Set(d, T(1));
        // Per-side material: constants, or the vertex color for the tracked properties.
        cr = zero;
        cg = zero;
        cb = zero;
        ca = one;
        if constexpr (kCM) {
            if (io.packedColor) {
                LoadPacked4(d, io.in[kCr] + 4 * i, cr, cg, cb, ca);
            } else {
                cr = LoadStream(d, io.in[kCr] + i);
                cg = LoadStream(d, io.in[kCg] + i);
                cb = LoadStream(d, io.in[kCb] + i);
                ca = LoadStream(d, io.in[kCa] + i);
            }
        }
        if constexpr (kCM) probe = hn::Add(probe, hn::Add(hn::Add(cr, cg), hn::Add(cb, ca)));
        probe = hn::Mul(probe, zero);
    }
};

// One light's per-vertex factors for one vector of vertices (GL 2.1 §2.14.1): VP, att·spot, n·VP,
// n·ĥ (or its square), which side each vertex lights and the specular powers.
template <class D, bool kCM, int kSides>
struct LightFactors {
    using T = hn::TFromD<D>;
    using V = hn::Vec<D>;
    V px, py, pz;  // VP
    V attSpot;     // att_i · spot_i, where scaled (else 1)
    bool scaled;   // attSpot is not known to be 1
    V nl;          // n·VP
    V nh;
    V cos2;  // lp.squaredCosine: (n·ĥ)² where n·ĥ has the sign of n·VP, else 0
    hn::Mask<D> facing[2];
    V spec[2];
    V power;  // the shared power, unmasked

    // VP and att_i · spot_i (GL 2.1 §2.14.1, eq. 2.4 and 2.5).
    HWY_INLINE void AttenuationAndSpot(D d, const validate::LightKey& lk, const validate::DerivedLightT<T>& L, const LightPlan& lp,
                                       validate::LightKind kind, bool approximate, const VertexInputs<D, kCM>& v) {
        const V one = hn::Set(d, T(1));
        auto bc = [d](T x) { return hn::Set(d, x); };
        attSpot = one;
        scaled = false;
        if (kind == validate::LightKind::Directional) {
            px = bc(L.direction[0]);
            py = bc(L.direction[1]);
            pz = bc(L.direction[2]);
        } else {
            const V dx = hn::Sub(bc(L.position[0]), v.vx), dy = hn::Sub(bc(L.position[1]), v.vy),
                    dz = hn::Sub(bc(L.position[2]), v.vz);
            px = dx;
            py = dy;
            pz = dz;
            bool near = false;  // every distance ≤ ~1e18
            const V dist = NormalizeInPlace(d, px, py, pz, &near);  // light at the vertex: VP = 0 (spec notes §10)
            if (!lk.attenuationTrivial) {
                const V denom = hn::MulAdd(hn::MulAdd(bc(L.k2), dist, bc(L.k1)), dist, bc(L.k0));
                // denominator 0 → +∞ (spec notes §10 saturation)
                attSpot = Reciprocal(d, denom, approximate, near && lp.denominatorNormal);
                scaled = true;
            }
            if (kind == validate::LightKind::Spot) {
                // −(VP·ŝ) as VP·(−ŝ): the same value, one negation less.
                const V sd = Dot3<D>(px, py, pz, bc(-L.spotDirection[0]), bc(-L.spotDirection[1]), bc(-L.spotDirection[2]));
                const auto inside = hn::Ge(sd, bc(L.cosCutoff));  // unclamped, inclusive (spec notes §10)
                // NOTE: no skip when no vertex of the vector is in the cone: on mixed data the
                // branch mispredicts and costs more than the power (S4: 49 against 44 M/s).
                // sd is a cosine of unit vectors (the spot direction is normalized once per draw).
                // A cutoff lies in [0, 90] (GL 2.1 §2.14.1), so inside the cone
                // sd ≥ cos(cutoff) ≥ 0: an integer power needs no mask of its own there (0^e = 0),
                // and the lanes outside (NaN included) are zeroed below.
                const V sp = lk.spotExponentZero ? one
                             : lp.spotInt        ? Squarings<D>(sd, lp.spotInt)
                                                 : Pow(d, sd, L.spotExponent, 0u, true);
                const V spot = hn::IfThenElseZero(inside, sp);
                attSpot = scaled ? (lk.attenuationMayBeInfinite ? MulSat(d, attSpot, spot) : hn::Mul(attSpot, spot)) : spot;
                scaled = true;
            }
        }
    }

    // n·VP and n·ĥ, or (n·ĥ)² for lp.squaredCosine (GL 2.1 §2.14.1, eq. 2.3).
    HWY_INLINE void Cosines(D d, const validate::LightingKey& key, const validate::LightKey& lk, const validate::DerivedLightT<T>& L,
                            const LightPlan& lp, validate::LightKind kind, const VertexInputs<D, kCM>& v) {
        const V zero = hn::Zero(d), one = hn::Set(d, T(1));
        auto bc = [d](T x) { return hn::Set(d, x); };
        nl = Dot3<D>(v.nx, v.ny, v.nz, px, py, pz);
        nh = zero;
        cos2 = zero;
        if (lk.specularActive) {
            if (kind == validate::LightKind::Directional && !key.localViewer) {
                nh = Dot3<D>(v.nx, v.ny, v.nz, bc(L.halfVector[0]), bc(L.halfVector[1]), bc(L.halfVector[2]));
            } else {
                // h = VP + VP_e, and n·h = n·VP + n·VP_e: the second term is the vertex's.
                const V hx = key.localViewer ? hn::Add(px, v.ex) : px;
                const V hy = key.localViewer ? hn::Add(py, v.ey) : py;
                // NOTE: a choice of the addend, not `key.localViewer ? v.ez : one`: a conditional
                // of two lvalues is taken by address, which would keep all of v in memory.
                const V hz = key.localViewer ? hn::Add(pz, v.ez) : hn::Add(pz, one);
                // VP and VP_e are unit, zero or NaN (NormalizeInPlace): |h|² ≤ 4 or NaN.
                const V h2 = Dot3<D>(hx, hy, hz, hx, hy, hz);
                const V r = hn::Add(nl, v.ne);
                if (lp.squaredCosine) {
                    // (n·h)²/|h|², where |h|² ≥ 1e-30 (a normal float for 1/x; (n·h)² underflows
                    // only where n·ĥ < 1e-4, whose powers are 0 in float); other lanes square
                    // n·h/|h| as below, so their powers are the ones that path gives. The
                    // lanes where n·h and n·VP differ in sign (or either is 0 or NaN) get 0.
                    const auto ok = hn::Ge(h2, bc(T(1e-30)));
                    cos2 = hn::Mul(hn::Mul(r, r), Reciprocal(d, h2, false, true));
                    if (HWY_UNLIKELY(!hn::AllTrue(d, ok))) {
                        const V c = hn::Mul(r, RsqrtOrZero(d, h2, true));
                        cos2 = hn::IfThenElse(ok, cos2, hn::Mul(c, c));
                    }
                    cos2 = hn::IfThenElseZero(hn::Gt(hn::Mul(r, nl), zero), cos2);
                } else {
                    nh = hn::Mul(r, RsqrtOrZero(d, h2, true));
                }
            }
        }
    }

    // f_i per side and the specular powers (n·ĥ)^s_rm (GL 2.1 §2.14.1, eq. 2.2; spec notes §1.6).
    HWY_INLINE void SpecularPowers(D d, const validate::DerivedLightingT<T>& g, const KernelPlan& plan, const LightPlan& lp,
                                   bool unitNormals) {
        const V zero = hn::Zero(d), one = hn::Set(d, T(1));
        constexpr int sides = kSides;
        // Which side each vertex lights (eq. 2.2; the back side uses −n, spec notes §1.6), and the
        // specular powers: a vertex has n·VP > 0 for the front or < 0 for the back, never both, so
        // with one shininess a single power per vertex serves both sides. A side that no vertex of
        // the vector faces needs no power of its own (its specular is 0 whatever the power).
        const bool* sideSpec = lp.spec;
        spec[0] = zero;
        spec[1] = zero;
        power = zero;
        _Pragma("GCC unroll 2")
        for (int s = 0; s < sides; ++s) {
            facing[s] = s == 0 ? hn::Gt(nl, zero) : hn::Lt(nl, zero);  // −n·VP > 0 as n·VP < 0
        }
        if (sides == 2 && lp.sharedPower) {
            // NOTE: no skip for vectors facing neither side: only n·VP = 0 or NaN does that, so
            // the test would cost every vector and spare almost none.
            const T srm = g.shininess[0];
            V p = one;  // 0^0 = 1
            if (srm != T(0))
                p = lp.squaredCosine ? SquaredPower(d, cos2, plan.halfShininess[0], unitNormals)
                                     : Pow(d, hn::IfThenElse(facing[0], nh, hn::Neg(nh)), srm, plan.shininessInt[0], unitNormals);
            power = p;
            spec[0] = hn::IfThenElseZero(facing[0], p);
            spec[1] = hn::IfThenElseZero(facing[1], p);
        } else {
            _Pragma("GCC unroll 2")
            for (int s = 0; s < sides; ++s) {
                if (!sideSpec[s] || hn::AllFalse(d, facing[s])) continue;
                const T srm = g.shininess[s];
                V p = one;  // 0^0 = 1
                if (srm != T(0))
                    p = lp.squaredCosine ? SquaredPower(d, cos2, plan.halfShininess[s], unitNormals)
                                         : Pow(d, s == 0 ? nh : hn::Neg(nh), srm, plan.shininessInt[s], unitNormals);
                spec[s] = hn::IfThenElseZero(facing[s], p);
            }
        }
    }
};

// Each side's color sums for one vector of vertices (GL 2.1 §2.14.1): primary, secondary and
// alpha, and the mirrored lights' gray sums, from the scene's share to the stores.
template <class D, bool kCM, int kSides>
struct SideColors {
    using T = hn::TFromD<D>;
    using V = hn::Vec<D>;
    V pri[2][3], sec[2][3], alpha[2];
    // Mirrored lights' gray terms: the ambient, the same on both sides, and each side's specular.
    V grayCommon, grayFront, grayBack;

    // e_cm + a_cm·a_cs per side, c_sec = 0, and alpha, d_cm's (GL 2.1 §2.14.1): before the lights.
    HWY_INLINE void Init(D d, const validate::DerivedLightingT<T>& g, const VertexInputs<D, kCM>& v) {
        const V zero = hn::Zero(d);
        auto bc = [d](T x) { return hn::Set(d, x); };
        constexpr int sides = kSides;
        using validate::ColorMaterialMode;
        _Pragma("GCC unroll 2")
        for (int s = 0; s < sides; ++s) {
            const int su = static_cast<int>(s);
            if constexpr (kCM) {
                const bool tE = Tracks(g.key, s, ColorMaterialMode::Emission, ColorMaterialMode::Emission);
                const bool tA = Tracks(g.key, s, ColorMaterialMode::Ambient, ColorMaterialMode::AmbientAndDiffuse);
                const bool tD = Tracks(g.key, s, ColorMaterialMode::Diffuse, ColorMaterialMode::AmbientAndDiffuse);
                const V c[3] = {v.cr, v.cg, v.cb};
                _Pragma("GCC unroll 3")
                for (int k = 0; k < 3; ++k) {
                    const V e = tE ? c[k] : bc(g.emission[su][k]);
                    const V a = tA ? c[k] : bc(g.ambient[su][k]);
                    pri[s][k] = hn::MulAdd(a, bc(g.sceneAmbient[k]), e);
                }
                alpha[s] = tD ? v.ca : bc(g.alpha[su]);
            } else {
                _Pragma("GCC unroll 3")
                for (int k = 0; k < 3; ++k) pri[s][k] = bc(g.base[su][k]);
                alpha[s] = bc(g.alpha[su]);
            }
            _Pragma("GCC unroll 3")
            for (int k = 0; k < 3; ++k) sec[s][k] = zero;
        }
        grayCommon = zero;
        grayFront = zero;
        grayBack = zero;
    }

    // A mirrored light's att·spot·(a_cm·a_cli + f·(n·VP)·d_cm·d_cli + f·(n·ĥ)^s_rm·s_cm·s_cli) on
    // both sides (GL 2.1 §2.14.1; the back with −n, spec notes §1.6).
    HWY_INLINE void AddMirrored(D d, const validate::DerivedLightT<T>& L, const LightPlan& lp, const LightFactors<D, kCM, kSides>& f) {
        const V zero = hn::Zero(d);
        auto bc = [d](T x) { return hn::Set(d, x); };
        const bool* sideSpec = lp.spec;
        const bool scaled = f.scaled;
        const V attSpot = f.attSpot;
        // Both sides have the same light × material products (GL_FRONT_AND_BACK materials)
        // and one power, and a vertex faces at most one side: the attenuated diffuse and
        // specular factors are formed once and masked per side (the back's n·VP is negative
        // and is subtracted). Gray products go to sums for the three channels that the
        // sides take at the end: the ambient one, the same on both sides, and the specular.
        const V t = scaled ? hn::Mul(attSpot, f.nl) : f.nl;
        const V dF = hn::IfThenElseZero(f.facing[0], t), dB = hn::IfThenElseZero(f.facing[1], t);
        V sF = zero, sB = zero;
        if (sideSpec[0]) {
            const V sA = scaled ? hn::Mul(attSpot, f.power) : f.power;
            sF = hn::IfThenElseZero(f.facing[0], sA);
            sB = hn::IfThenElseZero(f.facing[1], sA);
            if (lp.graySpecular) {
                grayFront = hn::MulAdd(sF, bc(L.specular[0][0]), grayFront);
                grayBack = hn::MulAdd(sB, bc(L.specular[0][0]), grayBack);
            }
        }
        if (lp.grayAmbient)
            grayCommon = scaled ? hn::MulAdd(attSpot, bc(L.ambient[0][0]), grayCommon) : hn::Add(grayCommon, bc(L.ambient[0][0]));
        _Pragma("GCC unroll 3")
        for (int k = 0; k < 3; ++k) {
            pri[0][k] = hn::MulAdd(dF, bc(L.diffuse[0][k]), pri[0][k]);
            pri[1][k] = hn::NegMulAdd(dB, bc(L.diffuse[0][k]), pri[1][k]);
            if (sideSpec[0] && !lp.graySpecular) {
                pri[0][k] = hn::MulAdd(sF, bc(L.specular[0][k]), pri[0][k]);
                pri[1][k] = hn::MulAdd(sB, bc(L.specular[0][k]), pri[1][k]);
            }
            if (!L.ambientFolded && !lp.grayAmbient) {
                const V a = scaled ? hn::Mul(attSpot, bc(L.ambient[0][k])) : bc(L.ambient[0][k]);
                pri[0][k] = hn::Add(pri[0][k], a);
                pri[1][k] = hn::Add(pri[1][k], a);
            }
        }
    }

    // A light's att·spot·(a_cm·a_cli + f·(n·VP)·d_cm·d_cli) per side to c_pri, and its
    // att·spot·f·(n·ĥ)^s_rm·s_cm·s_cli to c_pri or c_sec (GL 2.1 §2.14.1; spec notes §1.6).
    HWY_INLINE void AddLight(D d, const validate::LightingKey& key, const validate::LightKey& lk, const validate::DerivedLightT<T>& L,
                             const LightPlan& lp, const LightFactors<D, kCM, kSides>& f, const VertexInputs<D, kCM>& v) {
        const V zero = hn::Zero(d);
        auto bc = [d](T x) { return hn::Set(d, x); };
        constexpr int sides = kSides;
        using validate::ColorMaterialMode;
        const bool* sideSpec = lp.spec;
        const bool scaled = f.scaled;
        const V attSpot = f.attSpot;
        _Pragma("GCC unroll 2")
        for (int s = 0; s < sides; ++s) {
            const int su = s;
            const V diff = hn::IfThenElseZero(f.facing[s], s == 0 ? f.nl : hn::Neg(f.nl));
            const bool hasSpec = sideSpec[s];
            // Without infinite attenuation, the attenuation and spot factor scale the per-vertex
            // diffuse and specular factors once, not each channel's sum.
            const bool saturating = lk.attenuationMayBeInfinite;
            const V dA = scaled && !saturating ? hn::Mul(attSpot, diff) : diff;
            const V sA = scaled && !saturating ? hn::Mul(attSpot, f.spec[s]) : f.spec[s];
            V cols[3] = {v.cr, v.cg, v.cb};
            _Pragma("GCC unroll 3")
            for (int k = 0; k < 3; ++k) {
                V amb = L.ambientFolded ? zero : bc(L.ambient[su][k]);
                V dif = bc(L.diffuse[su][k]);
                V spc = bc(L.specular[su][k]);
                if constexpr (kCM) {
                    if (!L.ambientFolded && Tracks(key, s, ColorMaterialMode::Ambient, ColorMaterialMode::AmbientAndDiffuse))
                        amb = hn::Mul(amb, cols[k]);
                    if (Tracks(key, s, ColorMaterialMode::Diffuse, ColorMaterialMode::AmbientAndDiffuse))
                        dif = hn::Mul(dif, cols[k]);
                    if (Tracks(key, s, ColorMaterialMode::Specular, ColorMaterialMode::Specular)) spc = hn::Mul(spc, cols[k]);
                }
                if (saturating) {
                    // 0·∞ = 0 (spec notes §10): the factor multiplies each term's sum, saturating.
                    const V ad = hn::MulAdd(diff, dif, amb);
                    const V sp = hasSpec ? hn::Mul(f.spec[s], spc) : zero;
                    if (key.separateSpecular) {
                        pri[s][k] = hn::Add(pri[s][k], scaled ? MulSat(d, attSpot, ad) : ad);
                        if (hasSpec) sec[s][k] = hn::Add(sec[s][k], scaled ? MulSat(d, attSpot, sp) : sp);
                    } else {
                        const V t = hasSpec ? hn::Add(ad, sp) : ad;
                        pri[s][k] = hn::Add(pri[s][k], scaled ? MulSat(d, attSpot, t) : t);
                    }
                    continue;
                }
                V acc = pri[s][k];
                if (!L.ambientFolded) acc = scaled ? hn::MulAdd(attSpot, amb, acc) : hn::Add(acc, amb);
                acc = hn::MulAdd(dA, dif, acc);
                if (hasSpec) {
                    if (key.separateSpecular)
                        sec[s][k] = hn::MulAdd(sA, spc, sec[s][k]);
                    else
                        acc = hn::MulAdd(sA, spc, acc);
                }
                pri[s][k] = acc;
            }
        }
    }

    // The mirrored lights' gray sums, the three channels' share of the Σ_i of GL 2.1 §2.14.1.
    HWY_INLINE void AddGray(const KernelPlan& plan) {
        constexpr int sides = kSides;
        if (sides == 2 && (plan.anyGrayAmbient || plan.anyGraySpecular)) {
            const V front = hn::Add(grayCommon, grayFront), back = hn::Add(grayCommon, grayBack);
            _Pragma("GCC unroll 3")
            for (int k = 0; k < 3; ++k) {
                pri[0][k] = hn::Add(pri[0][k], front);
                pri[1][k] = hn::Add(pri[1][k], back);
            }
        }
    }

    // The unlit color (eye w = 0, spec notes §10): emission + ambient material × scene ambient.
    HWY_INLINE V Unlit(D d, const validate::DerivedLightingT<T>& g, const VertexInputs<D, kCM>& v, int s, int k) const {
        auto bc = [d](T x) { return hn::Set(d, x); };
        using validate::ColorMaterialMode;
        if constexpr (kCM) {
            const V c[3] = {v.cr, v.cg, v.cb};
            const V e = Tracks(g.key, s, ColorMaterialMode::Emission, ColorMaterialMode::Emission) ? c[k] : bc(g.emission[s][k]);
            const V a = Tracks(g.key, s, ColorMaterialMode::Ambient, ColorMaterialMode::AmbientAndDiffuse) ? c[k] : bc(g.ambient[s][k]);
            return hn::MulAdd(a, bc(g.sceneAmbient[k]), e);
        } else {
            return bc(g.unlitBase[s][k]);
        }
    }

    // Both sides' colors clamped to [0, 1] (GL 2.1 §2.14.6) and stored.
    HWY_INLINE void Store(D d, const validate::DerivedLightingT<T>& g, const VertexInputs<D, kCM>& v, const SoaIo& io,
                          std::size_t i) const {
        const V one = hn::Set(d, T(1));
        // Clamp (NaN → 0) and store; one-sided lighting stores the front colors as the back ones.
        _Pragma("GCC unroll 2")
        for (int o = 0; o < 2; ++o) {
            const int s = g.key.twoSided ? o : 0;
            const int gp = o == 0 ? kFrontPrimary : kBackPrimary, gs = o == 0 ? kFrontSecondary : kBackSecondary;
            float* const* prim = io.out + gp;
            float* const* secd = io.out + gs;
            auto primary = [&](int k) { return Clamp01(d, hn::IfThenElse(v.wZero, Unlit(d, g, v, s, k), pri[s][k])); };
            auto secondary = [&](int k) { return Clamp01(d, hn::IfThenZeroElse(v.wZero, sec[s][k])); };
            if (io.packedOut[gp / 4]) {
                StorePacked4(d, primary(0), primary(1), primary(2), Clamp01(d, alpha[s]), prim[0] + 4 * i);
            } else {
                // NOTE: each channel stored as soon as it is clamped (fewer live registers).
                _Pragma("GCC unroll 3")
                for (int k = 0; k < 3; ++k)
                    if (prim[k]) StoreStream(d, primary(k), prim[k] + i);
                if (prim[3]) StoreStream(d, Clamp01(d, alpha[s]), prim[3] + i);
            }
            if (io.packedOut[gs / 4]) {
                StorePacked4(d, secondary(0), secondary(1), secondary(2), one, secd[0] + 4 * i);
            } else {
                _Pragma("GCC unroll 3")
                for (int k = 0; k < 3; ++k)
                    if (secd[k]) StoreStream(d, secondary(k), secd[k] + i);
                if (secd[3]) StoreStream(d, one, secd[3] + i);
            }
        }
    }
};

// Lights the N vertices at offset i of io.
// approximate: GLSHIM_PRECISION=fast in float lanes (a run-time flag: it changes one product).
// Returns a probe of the inputs it read: NaN in a lane iff one of them may be non-finite there (0·x
// is NaN exactly for x = ±∞ or NaN; a sum that overflows to ∞ only asks for a closer look).
template <class D, bool kCM, int kSides, Single kSingle>
HWY_INLINE hn::Vec<D> LightVector(D d, const validate::DerivedLightingT<hn::TFromD<D>>& g, const KernelPlan& plan,
                                  bool approximate, const SoaIo& io, std::size_t i) {
    using T = hn::TFromD<D>;
    const validate::LightingKey& key = g.key;
    constexpr int sides = kSides;

    // Unit normals (or 0) make n·h a cosine of unit vectors: its powers cannot overflow.
    const bool unitNormals = key.normalMode == static_cast<std::uint8_t>(validate::NormalMode::Normalize);
    VertexInputs<D, kCM> v;
    v.LoadNormal(d, g, io, i, unitNormals);
    v.LoadPosition(d, g, io, i);
    v.LoadColor(d, io, i);

    SideColors<D, kCM, kSides> c;
    c.Init(d, g, v);
    const int count = kSingle == Single::Any ? key.lightCount : 1;
    for (int l = 0; l < count; ++l) {
        const validate::LightKey lk = key.lights[l];
        const validate::DerivedLightT<T>& L = g.lights[l];
        const LightPlan& lp = plan.lights[l];
        const auto kind = kSingle == Single::Directional ? validate::LightKind::Directional : static_cast<validate::LightKind>(lk.kind);
        LightFactors<D, kCM, kSides> f;
        f.AttenuationAndSpot(d, lk, L, lp, kind, approximate, v);
        f.Cosines(d, key, lk, L, lp, kind, v);
        f.SpecularPowers(d, g, plan, lp, unitNormals);
        if (sides == 2 && lp.mirrored)
            c.AddMirrored(d, L, lp, f);
        else
            c.AddLight(d, key, lk, L, lp, f, v);
    }
    c.AddGray(plan);
    c.Store(d, g, v, io, i);
    return v.probe;
}

// True if some input it read may be non-finite (LightVector's probe).
template <class D, bool kCM, int kSides, Single kSingle>
HWY_NOINLINE bool LightRange(D d, const validate::DerivedLightingT<hn::TFromD<D>>& g, bool approximate, const SoaIo& io,
                             std::size_t begin, std::size_t end) {
    const std::size_t N = hn::Lanes(d);
    const KernelPlan plan = PlanKernel<hn::TFromD<D>, kCM>(g);
    // A program's interleaved arrays, read in place, come from memory, once and in order: they
    // are prefetched kAhead vertices ahead, one request per cache line. (glshim's own columns
    // are in the cache or streamed well by the hardware alone: prefetching them measured slower.)
    constexpr std::size_t kAhead = 256;
    const char* streams[3];
    std::size_t bytesPerVertex[3];
    int nStreams = 0;
    auto addPacked = [&](bool packed, int first, std::size_t floats) {
        if (packed && io.in[first]) {
            streams[nStreams] = reinterpret_cast<const char*>(io.in[first]);
            bytesPerVertex[nStreams++] = sizeof(float) * floats;
        }
    };
    addPacked(io.packedPosition, kPx, 4);
    addPacked(io.packedNormal, kNx, 3);
    if constexpr (kCM) addPacked(io.packedColor, kCr, 4);
    std::size_t i = begin;
    hn::Vec<D> probe = hn::Zero(d);
    for (; i + N <= end; i += N) {
        if (i + kAhead + N <= end) {
            for (int k = 0; k < nStreams; ++k) {
                const char* p = streams[k] + (i + kAhead) * bytesPerVertex[k];
                for (std::size_t o = 0; o < N * bytesPerVertex[k]; o += 64) hwy::Prefetch(p + o);
            }
        }
        probe = hn::Add(probe, LightVector<D, kCM, kSides, kSingle>(d, g, plan, approximate, io, i));
    }
    if (i == end) return !hn::AllFalse(d, hn::IsNaN(probe));
    // The tail goes through the same code on a padded copy (architecture: principle 5).
    constexpr std::size_t kMax = 64;
    HWY_ALIGN float inBuf[kInStreams][kMax];
    HWY_ALIGN float outBuf[kOutStreams][kMax];
    const std::size_t n = end - i;
    SoaIo tail;  // columns only
    // Stream s of vertex j of io: its column, or its component of a packed group.
    auto input = [&io](int s, std::size_t j) -> const float* {
        auto packed = [&](int first, int comps) { return io.in[first] + comps * j + (s - first); };
        if (io.packedPosition && s < kNx) return packed(kPx, 4);
        if (io.packedNormal && s >= kNx && s < kCr) return packed(kNx, 3);
        if (io.packedColor && s >= kCr) return packed(kCr, 4);
        return io.in[s] ? io.in[s] + j : nullptr;
    };
    auto output = [&io](int s, std::size_t j) -> float* {
        const int first = s - s % 4;
        if (io.packedOut[s / 4]) return io.out[first] + 4 * j + (s - first);
        return io.out[s] ? io.out[s] + j : nullptr;
    };
    for (int s = 0; s < kInStreams; ++s) {
        const float pad = (s == kPw || s == kNz || s == kCa) ? 1.0f : 0.0f;
        for (std::size_t k = 0; k < N; ++k) {
            const float* src = k < n ? input(s, i + k) : nullptr;
            inBuf[s][k] = src ? *src : pad;
        }
        tail.in[s] = inBuf[s];
    }
    for (int s = 0; s < kOutStreams; ++s) tail.out[s] = output(s, i) ? outBuf[s] : nullptr;
    probe = hn::Add(probe, LightVector<D, kCM, kSides, kSingle>(d, g, plan, approximate, tail, 0));
    for (int s = 0; s < kOutStreams; ++s)
        if (tail.out[s])
            for (std::size_t k = 0; k < n; ++k) *output(s, i + k) = outBuf[s][k];
    return !hn::AllFalse(d, hn::IsNaN(probe));
}

// Double lanes (the rarer keys float cannot keep within the exact bound) take the loop over
// lights for one light too: half the code to compile, for the same results.
template <class D, bool kCM>
HWY_INLINE bool LightRangeForShape(D d, const validate::DerivedLightingT<hn::TFromD<D>>& g, KernelShape shape, bool approximate,
                                   const SoaIo& io, std::size_t begin, std::size_t end) {
    if constexpr (sizeof(hn::TFromD<D>) == 4) {
        if (shape == KernelShape::OneDirectional)
            return LightRange<D, kCM, 1, Single::Directional>(d, g, approximate, io, begin, end);
        if (shape == KernelShape::OnePositional)
            return LightRange<D, kCM, 1, Single::Positional>(d, g, approximate, io, begin, end);
    }
    if (shape == KernelShape::TwoSidedLights) return LightRange<D, kCM, 2, Single::Any>(d, g, approximate, io, begin, end);
    return LightRange<D, kCM, 1, Single::Any>(d, g, approximate, io, begin, end);
}

// The exported per-target entry: double lanes (exact), or float lanes, exact arithmetic or
// (approximate) the fast approximations.
// Returns true if some input it read in [begin, end) may be non-finite (see LightVector).
HWY_NOINLINE bool LightSoa(const validate::DerivedLighting* exact, const validate::DerivedLightingT<float>* fast,
                           bool approximate, KernelShape shape, const SoaIo* io, std::size_t begin, std::size_t end) {
    if (exact) {
        const hn::ScalableTag<double> d;
        const bool cm = exact->key.colorMaterial[0] != 0 || exact->key.colorMaterial[1] != 0;
        if (cm) return LightRangeForShape<decltype(d), true>(d, *exact, shape, false, *io, begin, end);
        return LightRangeForShape<decltype(d), false>(d, *exact, shape, false, *io, begin, end);
    }
    const hn::ScalableTag<float> d;
    const bool cm = fast->key.colorMaterial[0] != 0 || fast->key.colorMaterial[1] != 0;
    if (cm) return LightRangeForShape<decltype(d), true>(d, *fast, shape, approximate, *io, begin, end);
    return LightRangeForShape<decltype(d), false>(d, *fast, shape, approximate, *io, begin, end);
}

}  // namespace glshim::kernels::HWY_NAMESPACE
HWY_AFTER_NAMESPACE();

#endif  // include guard toggle
