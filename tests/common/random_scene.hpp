// Deterministic random GL 1.x lighting scenes and a GL-agnostic loader for them
// (spec notes §1-§3, §10).
//
// Header-only, C++20, no glshim includes: the same scenes drive the kernel tests (glshim against a
// double transcription) and the Mesa comparison (glshim against OSMesa). Everything a scene holds
// is plain GL 1.x state; applyScene() issues only GL 1.x calls (plus glSecondaryColor3fv), so it
// works against any GL. The PRNG is our own splitmix64 and no std:: distribution is used, so a
// seed gives the same scene on every platform and standard library.
//
// Interface stability: other tests include this file. Change it only additively.
#pragma once

#include <GL/gl.h>
#include <GL/glext.h>

#include <array>
#include <cmath>
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#ifndef GL_GLEXT_PROTOTYPES
#error "random_scene.hpp calls glSecondaryColor3fv: define GL_GLEXT_PROTOTYPES before including GL headers"
#endif

namespace glshim::test::scene {

struct Light {
    bool enabled;
    float ambient[4], diffuse[4], specular[4];
    float position[4];  // object space; applyScene sets it while lightModelview is loaded
    float spotDirection[3];  // object space, likewise
    float spotExponent, spotCutoff, constant, linear, quadratic;
};

struct Material {
    float ambient[4], diffuse[4], specular[4], emission[4], shininess;
};

struct Scene {
    uint32_t seed = 0;
    Light lights[8]{};
    Material front{}, back{};
    float modelAmbient[4]{};
    bool localViewer = false, twoSide = false, separateSpecular = false, lighting = false;
    bool colorMaterial = false;
    unsigned colorMaterialFace = GL_FRONT_AND_BACK;      // GL enum
    unsigned colorMaterialMode = GL_AMBIENT_AND_DIFFUSE;  // GL enum
    bool normalize = false, rescaleNormal = false;
    float lightModelview[16]{};  // column-major; in effect while light positions/directions are set
    float modelview[16]{};       // column-major; the vertices are lit under it
    float currentColor[4]{};
    float currentSecondary[4]{};  // alpha is always 1 (glSecondaryColor3fv leaves it at 1)
    std::vector<float> positions;  // 4 per vertex, object space
    std::vector<float> normals;    // 3 per vertex, object space
    std::vector<float> colors;     // 4 per vertex, or empty (then the current color is used)

    // Feature tags, computed from the generated data so a consumer can classify or exclude scenes.
    // Light tags look at ENABLED lights only, whether or not `lighting` is on (combine with
    // `lighting` to know whether a feature influenced the result).
    bool hasVertexW = false;          // some vertex w != 1 (w == 0 included)
    bool hasVertexWNegative = false;  // some vertex w < 0
    bool hasVertexWZero = false;      // some vertex w == 0 (eye w == 0: the spec notes §10 unlit rule)
    bool hasZeroNormal = false;       // some normal is exactly (0,0,0)
    bool hasLightAtVertex = false;    // an enabled positional light is exactly at a vertex (eye space)
    bool hasZeroAttenuationDenominator = false;  // enabled positional light with k0=k1=k2=0, or k0=0 at a vertex
    bool hasSingularModelview = false;  // modelview has an exactly zero scale axis
    bool hasShininessZero = false;      // front or back (the used ones) shininess == 0
    bool hasShininess128 = false;
    bool hasSpot = false;               // enabled light with cutoff != 180
    bool hasSpot90 = false;             // enabled light with cutoff == 90
    bool hasSpotCutoff0 = false;        // enabled light with cutoff == 0
    bool hasSpotExponent0 = false;      // enabled spot (cutoff != 180) with exponent 0
    bool hasSpotExponent128 = false;    // enabled spot with exponent 128
    bool hasDirectionalSpot = false;    // enabled directional light with cutoff != 180
    bool hasDirectionalLight = false;   // enabled light with eye w == 0
    bool hasPositionalLight = false;    // enabled light with eye w != 0
    bool hasLightWNotOne = false;       // enabled positional light whose eye w != 1
    bool hasLightWNegative = false;     // enabled positional light whose eye w < 0
    bool hasNonTrivialAttenuation = false;  // enabled positional light with (k0,k1,k2) != (1,0,0)
    bool hasNonUniformScale = false;    // modelview's upper 3x3 is not a scaled rotation
    bool hasDistinctLightModelview = false;  // lightModelview != modelview
    bool hasColorsOutOfRange = false;   // some color (light, material, model, current, vertex) outside [0,1]
    bool hasNegativeColors = false;     // some such color < 0
    bool hasNormalAlongHalfVector = false;  // some eye normal was aimed at a light's half vector (n.h -> 1)
    bool hasExactArithmetic = false;    // dyadic matrices/positions: eye-space products are exact in float
    int enabledLightCount = 0;

    int vertexCount() const { return static_cast<int>(positions.size() / 4); }
};

struct Options {
    int vertices = 16;
    // When false: only w = 1 vertices, no zero normals, no light at a vertex, no zero attenuation
    // denominators, no singular modelview, eye-space vertices inside [-8,8]^3 (in fact [-6,6]^3).
    bool allowEdgeCases = true;
    // When true: the exponents drawn from [0, 128] become the integers 0..42 instead (the same
    // draws, so the rest of the scene is unchanged), around the kernels' integer-power path and
    // their float-lane limit of 32. The fixed exponents 0 and 128 stay.
    bool integerExponents = false;
};

namespace detail {

// splitmix64 (Steele, Lea, Flood 2014): tiny, full period, and identical everywhere.
class Rng {
public:
    explicit Rng(uint32_t seed)
        : state_(0x243F6A8885A308D3ull ^ (static_cast<uint64_t>(seed) * 0x9E3779B97F4A7C15ull)) {}
    uint64_t next() {
        uint64_t z = (state_ += 0x9E3779B97F4A7C15ull);
        z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
        z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
        return z ^ (z >> 31);
    }
    double unit() { return static_cast<double>(next() >> 11) * 0x1.0p-53; }  // [0,1)
    double range(double a, double b) { return a + (b - a) * unit(); }
    int below(int n) { return static_cast<int>(next() % static_cast<uint64_t>(n)); }
    bool chance(double p) { return unit() < p; }
    // A multiple of `step` in [lo, hi]; with dyadic step/lo the value is exact in float.
    double grid(double lo, double hi, double step) {
        const int n = static_cast<int>(std::floor((hi - lo) / step));
        return lo + step * below(n + 1);
    }

private:
    uint64_t state_;
};

using V3 = std::array<double, 3>;
using V4 = std::array<double, 4>;
struct Mat4 {
    std::array<double, 16> m{};  // column-major: m[col*4 + row]
};

inline V3 add(V3 a, V3 b) { return {a[0] + b[0], a[1] + b[1], a[2] + b[2]}; }
inline V3 sub(V3 a, V3 b) { return {a[0] - b[0], a[1] - b[1], a[2] - b[2]}; }
inline V3 mul(V3 a, double k) { return {a[0] * k, a[1] * k, a[2] * k}; }
inline double dot(V3 a, V3 b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
inline double len(V3 a) { return std::sqrt(dot(a, a)); }
inline V3 unitOr(V3 a, V3 fallback) {
    const double l = len(a);
    return l > 0.0 ? mul(a, 1.0 / l) : fallback;
}

inline Mat4 identity() {
    Mat4 r;
    r.m[0] = r.m[5] = r.m[10] = r.m[15] = 1.0;
    return r;
}
inline Mat4 mul(const Mat4& a, const Mat4& b) {
    Mat4 r;
    for (int c = 0; c < 4; ++c)
        for (int row = 0; row < 4; ++row) {
            double s = 0.0;
            for (int k = 0; k < 4; ++k) s += a.m[k * 4 + row] * b.m[c * 4 + k];
            r.m[c * 4 + row] = s;
        }
    return r;
}
inline V4 apply(const Mat4& a, V4 v) {
    V4 r{};
    for (int row = 0; row < 4; ++row)
        r[row] = a.m[row] * v[0] + a.m[4 + row] * v[1] + a.m[8 + row] * v[2] + a.m[12 + row] * v[3];
    return r;
}
inline V3 apply3(const Mat4& a, V3 v) {
    V3 r{};
    for (int row = 0; row < 3; ++row) r[row] = a.m[row] * v[0] + a.m[4 + row] * v[1] + a.m[8 + row] * v[2];
    return r;
}
// Transposed upper 3x3 times v.
inline V3 apply3T(const Mat4& a, V3 v) {
    V3 r{};
    for (int c = 0; c < 3; ++c) r[c] = a.m[c * 4] * v[0] + a.m[c * 4 + 1] * v[1] + a.m[c * 4 + 2] * v[2];
    return r;
}
// Cofactor inverse; false if the determinant is exactly 0. Exact for the dyadic matrices below.
inline bool invert(const Mat4& in, Mat4& out) {
    const auto& m = in.m;
    std::array<double, 16> inv{};
    inv[0] = m[5] * m[10] * m[15] - m[5] * m[11] * m[14] - m[9] * m[6] * m[15] + m[9] * m[7] * m[14] +
             m[13] * m[6] * m[11] - m[13] * m[7] * m[10];
    inv[4] = -m[4] * m[10] * m[15] + m[4] * m[11] * m[14] + m[8] * m[6] * m[15] - m[8] * m[7] * m[14] -
             m[12] * m[6] * m[11] + m[12] * m[7] * m[10];
    inv[8] = m[4] * m[9] * m[15] - m[4] * m[11] * m[13] - m[8] * m[5] * m[15] + m[8] * m[7] * m[13] +
             m[12] * m[5] * m[11] - m[12] * m[7] * m[9];
    inv[12] = -m[4] * m[9] * m[14] + m[4] * m[10] * m[13] + m[8] * m[5] * m[14] - m[8] * m[6] * m[13] -
              m[12] * m[5] * m[10] + m[12] * m[6] * m[9];
    inv[1] = -m[1] * m[10] * m[15] + m[1] * m[11] * m[14] + m[9] * m[2] * m[15] - m[9] * m[3] * m[14] -
             m[13] * m[2] * m[11] + m[13] * m[3] * m[10];
    inv[5] = m[0] * m[10] * m[15] - m[0] * m[11] * m[14] - m[8] * m[2] * m[15] + m[8] * m[3] * m[14] +
             m[12] * m[2] * m[11] - m[12] * m[3] * m[10];
    inv[9] = -m[0] * m[9] * m[15] + m[0] * m[11] * m[13] + m[8] * m[1] * m[15] - m[8] * m[3] * m[13] -
             m[12] * m[1] * m[11] + m[12] * m[3] * m[9];
    inv[13] = m[0] * m[9] * m[14] - m[0] * m[10] * m[13] - m[8] * m[1] * m[14] + m[8] * m[2] * m[13] +
              m[12] * m[1] * m[10] - m[12] * m[2] * m[9];
    inv[2] = m[1] * m[6] * m[15] - m[1] * m[7] * m[14] - m[5] * m[2] * m[15] + m[5] * m[3] * m[14] +
             m[13] * m[2] * m[7] - m[13] * m[3] * m[6];
    inv[6] = -m[0] * m[6] * m[15] + m[0] * m[7] * m[14] + m[4] * m[2] * m[15] - m[4] * m[3] * m[14] -
             m[12] * m[2] * m[7] + m[12] * m[3] * m[6];
    inv[10] = m[0] * m[5] * m[15] - m[0] * m[7] * m[13] - m[4] * m[1] * m[15] + m[4] * m[3] * m[13] +
              m[12] * m[1] * m[7] - m[12] * m[3] * m[5];
    inv[14] = -m[0] * m[5] * m[14] + m[0] * m[6] * m[13] + m[4] * m[1] * m[14] - m[4] * m[2] * m[13] -
              m[12] * m[1] * m[6] + m[12] * m[2] * m[5];
    inv[3] = -m[1] * m[6] * m[11] + m[1] * m[7] * m[10] + m[5] * m[2] * m[11] - m[5] * m[3] * m[10] -
             m[9] * m[2] * m[7] + m[9] * m[3] * m[6];
    inv[7] = m[0] * m[6] * m[11] - m[0] * m[7] * m[10] - m[4] * m[2] * m[11] + m[4] * m[3] * m[10] +
             m[8] * m[2] * m[7] - m[8] * m[3] * m[6];
    inv[11] = -m[0] * m[5] * m[11] + m[0] * m[7] * m[9] + m[4] * m[1] * m[11] - m[4] * m[3] * m[9] -
              m[8] * m[1] * m[7] + m[8] * m[3] * m[5];
    inv[15] = m[0] * m[5] * m[10] - m[0] * m[6] * m[9] - m[4] * m[1] * m[10] + m[4] * m[2] * m[9] +
              m[8] * m[1] * m[6] - m[8] * m[2] * m[5];
    const double det = m[0] * inv[0] + m[1] * inv[4] + m[2] * inv[8] + m[3] * inv[12];
    if (det == 0.0) return false;
    for (int i = 0; i < 16; ++i) out.m[i] = inv[i] / det;
    return true;
}
inline Mat4 translation(double x, double y, double z) {
    Mat4 r = identity();
    r.m[12] = x;
    r.m[13] = y;
    r.m[14] = z;
    return r;
}
inline Mat4 scaling(double x, double y, double z) {
    Mat4 r = identity();
    r.m[0] = x;
    r.m[5] = y;
    r.m[10] = z;
    return r;
}
inline Mat4 rotation(double angle, V3 axis) {
    const V3 a = unitOr(axis, {0.0, 0.0, 1.0});
    const double c = std::cos(angle), s = std::sin(angle), t = 1.0 - c;
    Mat4 r = identity();
    r.m[0] = t * a[0] * a[0] + c;
    r.m[1] = t * a[0] * a[1] + s * a[2];
    r.m[2] = t * a[0] * a[2] - s * a[1];
    r.m[4] = t * a[0] * a[1] - s * a[2];
    r.m[5] = t * a[1] * a[1] + c;
    r.m[6] = t * a[1] * a[2] + s * a[0];
    r.m[8] = t * a[0] * a[2] + s * a[1];
    r.m[9] = t * a[1] * a[2] - s * a[0];
    r.m[10] = t * a[2] * a[2] + c;
    return r;
}
// Round to float and back, so the generator steers with exactly what GL will receive.
inline Mat4 roundToFloat(const Mat4& a, float out[16]) {
    Mat4 r;
    for (int i = 0; i < 16; ++i) {
        out[i] = static_cast<float>(a.m[i]);
        r.m[i] = out[i];
    }
    return r;
}

inline V3 randomUnit(Rng& r) {
    for (;;) {
        const V3 v{r.range(-1, 1), r.range(-1, 1), r.range(-1, 1)};
        const double l = len(v);
        if (l > 0.1 && l <= 1.0) return mul(v, 1.0 / l);
    }
}

struct ColorStyle {
    bool outOfRange;   // components may leave [0,1]
    bool nonNegative;  // but never below 0 (zero attenuation denominators: avoid +Inf - Inf)
};

inline void randomColor(Rng& r, float out[4], double hi, const ColorStyle& st, bool variedAlpha) {
    for (int i = 0; i < 3; ++i) {
        double v = r.range(0.0, hi);
        if (st.outOfRange && r.chance(0.25)) v = r.range(st.nonNegative ? 0.0 : -0.8, 1.8);
        out[i] = static_cast<float>(v);
    }
    double a = 1.0;
    if (variedAlpha) {
        const int k = r.below(10);
        if (k < 6)
            a = r.range(0.0, 1.0);
        else if (k < 8)
            a = 1.0;
        else if (st.outOfRange)
            a = r.chance(0.5) && !st.nonNegative ? r.range(-0.5, 0.0) : r.range(1.0, 1.6);
        else
            a = r.range(0.0, 1.0);
    } else if (r.chance(0.3)) {
        a = r.range(0.0, 1.0);  // ignored alphas (ambient, specular, emission) vary too
    }
    out[3] = static_cast<float>(a);
}

// Affine matrix T * R1 * S * R2, or (exact) T * signed permutation * S with dyadic entries.
// singular: one scale axis exactly 0 (and no R2, so a whole column is exactly zero in float).
inline Mat4 randomMatrix(Rng& r, bool exact, bool singular, bool& nonUniform) {
    nonUniform = false;
    V3 sc{1.0, 1.0, 1.0};
    const int kind = r.below(10);
    if (exact) {
        static constexpr double kScales[3] = {0.5, 1.0, 2.0};
        if (kind < 4) {
            const double u = kScales[r.below(3)];
            sc = {u, u, u};
        } else if (kind < 8) {
            sc = {kScales[r.below(3)], kScales[r.below(3)], kScales[r.below(3)]};
        }
    } else {
        if (kind < 4) {
            const double u = r.range(0.4, 2.5);
            sc = {u, u, u};
        } else if (kind < 8) {
            sc = {r.range(0.3, 2.5), r.range(0.3, 2.5), r.range(0.3, 2.5)};
        }
    }
    if (singular) sc[static_cast<size_t>(r.below(3))] = 0.0;
    nonUniform = !(sc[0] == sc[1] && sc[1] == sc[2]);
    const Mat4 s = scaling(sc[0], sc[1], sc[2]);
    if (exact) {
        static constexpr int kPerms[6][3] = {{0, 1, 2}, {0, 2, 1}, {1, 0, 2}, {1, 2, 0}, {2, 0, 1}, {2, 1, 0}};
        const int* p = kPerms[r.below(6)];
        Mat4 perm;  // zero
        for (int c = 0; c < 3; ++c) perm.m[c * 4 + p[c]] = r.chance(0.5) ? 1.0 : -1.0;
        perm.m[15] = 1.0;
        const Mat4 t = translation(r.grid(-3, 3, 0.25), r.grid(-3, 3, 0.25), r.grid(-3, 3, 0.25));
        return mul(t, mul(perm, s));
    }
    const Mat4 t = r.chance(0.8) ? translation(r.range(-3, 3), r.range(-3, 3), r.range(-3, 3)) : identity();
    const Mat4 r1 = r.chance(0.85) ? rotation(r.range(-3.2, 3.2), randomUnit(r)) : identity();
    const Mat4 r2 = (!singular && nonUniform && r.chance(0.6)) ? rotation(r.range(-3.2, 3.2), randomUnit(r)) : identity();
    return mul(t, mul(r1, mul(s, r2)));
}

inline void set4(float out[4], double a, double b, double c, double d) {
    out[0] = static_cast<float>(a);
    out[1] = static_cast<float>(b);
    out[2] = static_cast<float>(c);
    out[3] = static_cast<float>(d);
}

inline void scanColor(const float* c, int n, bool& outOfRange, bool& negative) {
    for (int i = 0; i < n; ++i) {
        if (c[i] < 0.0f) negative = true;
        if (c[i] < 0.0f || c[i] > 1.0f) outOfRange = true;
    }
}

}  // namespace detail

inline Scene randomScene(uint32_t seed, const Options& opt = {}) {
    using namespace detail;
    Rng r(seed);
    Scene s;
    s.seed = seed;
    const bool edge = opt.allowEdgeCases;
    const int nv = opt.vertices > 0 ? opt.vertices : 0;
    auto drawnExponent = [&opt](double x) {
        return opt.integerExponents ? static_cast<float>(std::floor(x / 3.0)) : static_cast<float>(x);
    };

    // Scene-level decisions first, so the rest can honour them.
    const bool exact = edge && r.chance(0.3);
    const bool singular = edge && r.chance(0.07);
    const bool atVertex = exact && nv > 0 && r.chance(0.5);
    const bool atVertexK0Zero = atVertex && r.chance(0.4);
    const bool zeroDenomAll = edge && r.chance(0.07);
    const bool vertexW = edge && r.chance(0.25);
    const bool zeroNormals = edge && r.chance(0.15);
    ColorStyle cs{};
    cs.nonNegative = atVertexK0Zero || zeroDenomAll;
    cs.outOfRange = r.chance(0.25);

    s.lighting = r.chance(0.9);
    s.localViewer = r.chance(0.4);
    s.twoSide = r.chance(0.4);
    s.separateSpecular = r.chance(0.4);
    s.normalize = r.chance(0.5);
    s.rescaleNormal = r.chance(0.4);
    s.colorMaterial = r.chance(0.35);
    static constexpr unsigned kFaces[3] = {GL_FRONT, GL_BACK, GL_FRONT_AND_BACK};
    static constexpr unsigned kModes[5] = {GL_EMISSION, GL_AMBIENT, GL_DIFFUSE, GL_SPECULAR, GL_AMBIENT_AND_DIFFUSE};
    s.colorMaterialFace = kFaces[r.below(3)];
    s.colorMaterialMode = kModes[r.below(5)];

    // Matrices.
    bool nonUniform = false;
    const Mat4 mv = roundToFloat(randomMatrix(r, exact, singular, nonUniform), s.modelview);
    s.hasNonUniformScale = nonUniform;
    Mat4 mvInv = identity();
    const bool mvInvertible = invert(mv, mvInv);
    Mat4 lmv;
    const int lk = r.below(10);
    if (lk < 3 && mvInvertible) {
        lmv = mv;
        for (int i = 0; i < 16; ++i) s.lightModelview[i] = s.modelview[i];
    } else if (lk < 5) {
        lmv = roundToFloat(identity(), s.lightModelview);
    } else {
        bool dummy = false;
        lmv = roundToFloat(randomMatrix(r, exact, false, dummy), s.lightModelview);
    }
    Mat4 lmvInv = identity();
    invert(lmv, lmvInv);

    // Vertices: pick the dehomogenized eye position E, then solve for the object position.
    std::vector<V3> eye(static_cast<size_t>(nv));
    std::vector<double> vw(static_cast<size_t>(nv), 1.0);
    s.positions.assign(static_cast<size_t>(nv) * 4, 0.0f);
    auto eyeTarget = [&]() -> V3 {
        for (;;) {
            const V3 e = exact ? V3{r.grid(-6, 6, 0.125), r.grid(-6, 6, 0.125), r.grid(-6, 6, 0.125)}
                               : V3{r.range(-6, 6), r.range(-6, 6), r.range(-6, 6)};
            if (len(e) >= 0.5) return e;  // keep away from the eye: VP_e must exist
        }
    };
    auto placeVertex = [&](size_t i, V3 e) {
        const double w = vw[i];
        float* p = &s.positions[i * 4];
        if (w == 0.0) {
            const V3 d = randomUnit(r);
            set4(p, 2.0 * d[0], 2.0 * d[1], 2.0 * d[2], 0.0);
        } else if (mvInvertible) {
            const V4 o = apply(mvInv, {e[0], e[1], e[2], 1.0});
            set4(p, o[0] * w, o[1] * w, o[2] * w, w);
        } else {
            // Singular: choose the object point; the eye point is whatever M makes of it.
            const V3 o = exact ? V3{r.grid(-3, 3, 0.125), r.grid(-3, 3, 0.125), r.grid(-3, 3, 0.125)}
                               : V3{r.range(-3, 3), r.range(-3, 3), r.range(-3, 3)};
            set4(p, o[0] * w, o[1] * w, o[2] * w, w);
        }
        const V4 ev = apply(mv, {p[0], p[1], p[2], p[3]});
        eye[i] = ev[3] != 0.0 ? V3{ev[0] / ev[3], ev[1] / ev[3], ev[2] / ev[3]} : V3{ev[0], ev[1], ev[2]};
    };
    for (size_t i = 0; i < static_cast<size_t>(nv); ++i) {
        if (vertexW && r.chance(0.5)) {
            if (r.chance(0.08)) {
                vw[i] = 0.0;
            } else if (exact) {
                static constexpr double kW[6] = {2.0, -2.0, 0.5, -1.0, 4.0, -0.5};
                vw[i] = kW[r.below(6)];
            } else {
                vw[i] = (r.chance(0.5) ? 1.0 : -1.0) * r.range(0.25, 4.0);
            }
        }
        placeVertex(i, eyeTarget());
    }

    // Lights.
    std::vector<int> order{0, 1, 2, 3, 4, 5, 6, 7};
    for (int i = 7; i > 0; --i) std::swap(order[static_cast<size_t>(i)], order[static_cast<size_t>(r.below(i + 1))]);
    const int enabledCount = 1 + r.below(8);
    for (int i = 0; i < 8; ++i) s.lights[order[static_cast<size_t>(i)]].enabled = i < enabledCount;

    std::array<V3, 8> lightEye{};  // dehomogenized eye position, or eye direction (directional)
    std::array<double, 8> lightW{};
    auto placeLight = [&](int li) {
        Light& L = s.lights[li];
        const V3 e = lightEye[static_cast<size_t>(li)];
        const double w = lightW[static_cast<size_t>(li)];
        const V4 o = apply(lmvInv, {e[0] * (w == 0.0 ? 1.0 : w), e[1] * (w == 0.0 ? 1.0 : w),
                                    e[2] * (w == 0.0 ? 1.0 : w), w});
        set4(L.position, o[0], o[1], o[2], o[3]);
    };
    for (int li = 0; li < 8; ++li) {
        Light& L = s.lights[li];
        randomColor(r, L.ambient, 0.3, cs, false);
        randomColor(r, L.diffuse, 0.8, cs, false);
        randomColor(r, L.specular, 0.8, cs, false);
        const int kind = r.below(10);
        if (kind < 3) {
            lightW[static_cast<size_t>(li)] = 0.0;
            lightEye[static_cast<size_t>(li)] = mul(randomUnit(r), r.range(0.5, 2.0));
        } else {
            double w = 1.0;
            if (kind >= 7) {
                if (exact) {
                    static constexpr double kW[5] = {2.0, -2.0, 0.5, -1.0, 4.0};
                    w = kW[r.below(5)];
                } else {
                    w = (r.chance(0.5) ? 1.0 : -1.0) * r.range(0.25, 4.0);
                }
            }
            lightW[static_cast<size_t>(li)] = w;
            // Exact lights sit on the 1/8 grid shifted by 1/16, so they never share a coordinate
            // with a vertex by accident.
            lightEye[static_cast<size_t>(li)] =
                exact ? V3{r.grid(-10, 10, 0.125) + 0.0625, r.grid(-10, 10, 0.125) + 0.0625, r.grid(-10, 10, 0.125) + 0.0625}
                      : V3{r.range(-10, 10), r.range(-10, 10), r.range(-10, 10)};
        }
        placeLight(li);

        const int ck = r.below(20);
        if (ck < 11) {
            L.spotCutoff = 180.0f;
        } else if (ck < 12) {
            L.spotCutoff = 0.0f;
        } else if (ck < 17) {
            L.spotCutoff = static_cast<float>(r.range(1.0, 89.0));
        } else {
            L.spotCutoff = 90.0f;
        }
        const int ek = r.below(10);
        L.spotExponent = ek < 3 ? 0.0f : (ek < 8 ? drawnExponent(r.range(0.0, 128.0)) : 128.0f);

        if (lightW[static_cast<size_t>(li)] == 0.0 || r.chance(0.4)) {
            if (lightW[static_cast<size_t>(li)] == 0.0 && r.chance(0.5)) {
                // Directional lights are never attenuated: give them attenuation that would show.
                L.constant = static_cast<float>(r.range(0.0, 2.0));
                L.linear = static_cast<float>(r.range(0.0, 1.0));
                L.quadratic = static_cast<float>(r.range(0.0, 0.5));
            } else {
                L.constant = 1.0f;
                L.linear = 0.0f;
                L.quadratic = 0.0f;
            }
        } else {
            L.constant = r.chance(0.15) ? 0.0f : static_cast<float>(r.range(0.2, 2.0));
            L.linear = static_cast<float>(r.range(0.0, 0.5));
            L.quadratic = static_cast<float>(r.range(0.0, 0.2));
            if (L.constant == 0.0f && L.linear == 0.0f && L.quadratic == 0.0f) L.constant = 1.0f;
        }
    }
    auto pickEnabled = [&]() { return order[static_cast<size_t>(r.below(enabledCount))]; };
    auto makePositional = [&](int li) {
        if (lightW[static_cast<size_t>(li)] == 0.0) {
            lightW[static_cast<size_t>(li)] = 1.0;
            Light& L = s.lights[li];
            L.constant = 1.0f;
            L.linear = static_cast<float>(r.range(0.0, 0.5));
            L.quadratic = static_cast<float>(r.range(0.0, 0.2));
        }
    };
    if (zeroDenomAll) {
        const int li = pickEnabled();
        makePositional(li);
        lightEye[static_cast<size_t>(li)] = exact ? V3{0.0625, -1.9375, 3.0625} : V3{r.range(-10, 10), r.range(-10, 10), r.range(-10, 10)};
        Light& L = s.lights[li];
        L.constant = L.linear = L.quadratic = 0.0f;
        placeLight(li);
    }
    int atVertexLight = -1;
    size_t atVertexIndex = 0;
    if (atVertex) {
        // Pick a vertex with w != 0 and put an enabled positional light exactly on it (exact arithmetic).
        for (int tries = 0; tries < 4 * nv; ++tries) {
            const size_t vi = static_cast<size_t>(r.below(nv));
            if (vw[vi] != 0.0) {
                atVertexIndex = vi;
                atVertexLight = pickEnabled();
                break;
            }
        }
        if (atVertexLight >= 0) {
            makePositional(atVertexLight);
            static constexpr double kW[4] = {1.0, 2.0, -2.0, 0.5};
            lightW[static_cast<size_t>(atVertexLight)] = kW[r.below(4)];
            lightEye[static_cast<size_t>(atVertexLight)] = eye[atVertexIndex];
            Light& L = s.lights[atVertexLight];
            if (atVertexK0Zero) {
                L.constant = 0.0f;
                if (L.linear == 0.0f && L.quadratic == 0.0f) L.linear = 0.25f;
            } else if (L.constant == 0.0f) {
                L.constant = 0.5f;
            }
            placeLight(atVertexLight);
        }
    }

    // The direction from vertex i to light li in eye space (for steering normals and spots).
    auto vpDir = [&](size_t i, int li) -> V3 {
        const V3 e = lightEye[static_cast<size_t>(li)];
        if (lightW[static_cast<size_t>(li)] == 0.0) return unitOr(e, {0, 0, 1});
        return unitOr(sub(e, eye[i]), {0, 0, 0});
    };
    auto halfVector = [&](size_t i, int li) -> V3 {
        const V3 vp = vpDir(i, li);
        const V3 ve = s.localViewer ? unitOr(mul(eye[i], -1.0), {0, 0, 0}) : V3{0, 0, 1};
        return add(vp, ve);
    };

    // Normals: some face a light, some face away, some along a half vector, some random.
    s.normals.assign(static_cast<size_t>(nv) * 3, 0.0f);
    for (size_t i = 0; i < static_cast<size_t>(nv); ++i) {
        float* n = &s.normals[i * 3];
        if (zeroNormals && (r.chance(0.3) || i == 0)) continue;  // exactly (0,0,0)
        const int li = pickEnabled();
        V3 ne{};
        const int mode = r.below(20);
        if (mode < 7) {
            ne = unitOr(add(vpDir(i, li), mul(randomUnit(r), r.range(0.0, 0.6))), randomUnit(r));
        } else if (mode < 12) {
            ne = unitOr(add(mul(vpDir(i, li), -1.0), mul(randomUnit(r), r.range(0.0, 0.6))), randomUnit(r));
        } else if (mode < 14) {
            ne = unitOr(halfVector(i, li), randomUnit(r));
            s.hasNormalAlongHalfVector = true;
        } else {
            ne = randomUnit(r);
        }
        if (r.chance(0.4)) ne = mul(ne, r.range(0.3, 2.5));  // non-unit eye normals
        // n_eye = n_obj * M^-1 (row vector), so n_obj = M_u^T n_eye; a singular M uses identity.
        const V3 no = mvInvertible ? apply3T(mv, ne) : ne;
        n[0] = static_cast<float>(no[0]);
        n[1] = static_cast<float>(no[1]);
        n[2] = static_cast<float>(no[2]);
    }

    // Spot directions: aim positional spots at a vertex (so cones cover some), others random.
    for (int li = 0; li < 8; ++li) {
        Light& L = s.lights[li];
        V3 d = randomUnit(r);
        if (lightW[static_cast<size_t>(li)] != 0.0 && nv > 0 && r.chance(0.8)) {
            const size_t vi = static_cast<size_t>(r.below(nv));
            const V3 to = sub(eye[vi], lightEye[static_cast<size_t>(li)]);
            if (len(to) > 0.0 && vw[vi] != 0.0)
                d = unitOr(add(unitOr(to, d), mul(randomUnit(r), r.range(0.0, 0.4))), d);
        }
        d = mul(d, r.range(0.5, 2.0));
        const V3 o = apply3(lmvInv, d);
        L.spotDirection[0] = static_cast<float>(o[0]);
        L.spotDirection[1] = static_cast<float>(o[1]);
        L.spotDirection[2] = static_cast<float>(o[2]);
    }

    // Remove accidental degeneracies the spec leaves undefined: a half vector of (almost) zero
    // length (the light straight behind the vertex as seen from the viewer).
    for (int pass = 0; pass < 20; ++pass) {
        bool changed = false;
        for (size_t i = 0; i < static_cast<size_t>(nv); ++i) {
            if (vw[i] == 0.0) continue;
            for (int li = 0; li < 8; ++li) {
                if (!s.lights[li].enabled) continue;
                const bool directional = lightW[static_cast<size_t>(li)] == 0.0;
                if (!directional && len(sub(lightEye[static_cast<size_t>(li)], eye[i])) == 0.0) continue;
                if (len(halfVector(i, li)) >= 1e-3) continue;
                changed = true;
                if (directional || (atVertexLight >= 0 && i == atVertexIndex)) {
                    lightEye[static_cast<size_t>(li)] = add(lightEye[static_cast<size_t>(li)], {0.125, 0.0, 0.0});
                    placeLight(li);
                } else {
                    V3 e = eye[i];
                    e[0] += 0.125;
                    placeVertex(i, e);
                }
            }
        }
        if (!changed) break;
    }

    // Materials.
    auto randomMaterial = [&](Material& m) {
        randomColor(r, m.ambient, 0.6, cs, false);
        randomColor(r, m.diffuse, 0.9, cs, true);
        randomColor(r, m.specular, 0.9, cs, false);
        randomColor(r, m.emission, r.chance(0.6) ? 0.05 : 0.3, cs, false);
        const int k = r.below(20);
        m.shininess = k < 4 ? 0.0f : (k < 7 ? 128.0f : drawnExponent(r.range(0.0, 128.0)));
    };
    randomMaterial(s.front);
    if (s.twoSide && r.chance(0.9)) {
        randomMaterial(s.back);
    } else {
        s.back = s.front;
    }
    randomColor(r, s.modelAmbient, 0.3, cs, false);
    randomColor(r, s.currentColor, 1.0, cs, true);
    randomColor(r, s.currentSecondary, 1.0, cs, false);
    s.currentSecondary[3] = 1.0f;
    if (nv > 0 && r.chance(s.colorMaterial ? 0.85 : 0.3)) {
        s.colors.assign(static_cast<size_t>(nv) * 4, 0.0f);
        for (size_t i = 0; i < static_cast<size_t>(nv); ++i) randomColor(r, &s.colors[i * 4], 1.0, cs, true);
    }

    // Tags, from the data as generated.
    s.hasExactArithmetic = exact;
    s.hasSingularModelview = !mvInvertible;
    for (int i = 0; i < 16; ++i)
        if (s.lightModelview[i] != s.modelview[i]) s.hasDistinctLightModelview = true;
    for (size_t i = 0; i < static_cast<size_t>(nv); ++i) {
        const float w = s.positions[i * 4 + 3];
        if (w != 1.0f) s.hasVertexW = true;
        if (w < 0.0f) s.hasVertexWNegative = true;
        if (w == 0.0f) s.hasVertexWZero = true;
        const float* n = &s.normals[i * 3];
        if (n[0] == 0.0f && n[1] == 0.0f && n[2] == 0.0f) s.hasZeroNormal = true;
    }
    for (int li = 0; li < 8; ++li) {
        const Light& L = s.lights[li];
        if (!L.enabled) continue;
        ++s.enabledLightCount;
        const V4 pe = apply(lmv, {L.position[0], L.position[1], L.position[2], L.position[3]});
        const bool directional = pe[3] == 0.0;
        const bool spot = L.spotCutoff != 180.0f;
        (directional ? s.hasDirectionalLight : s.hasPositionalLight) = true;
        if (spot) {
            s.hasSpot = true;
            if (L.spotCutoff == 90.0f) s.hasSpot90 = true;
            if (L.spotCutoff == 0.0f) s.hasSpotCutoff0 = true;
            if (L.spotExponent == 0.0f) s.hasSpotExponent0 = true;
            if (L.spotExponent == 128.0f) s.hasSpotExponent128 = true;
            if (directional) s.hasDirectionalSpot = true;
        }
        if (directional) continue;
        if (pe[3] != 1.0) s.hasLightWNotOne = true;
        if (pe[3] < 0.0) s.hasLightWNegative = true;
        if (!(L.constant == 1.0f && L.linear == 0.0f && L.quadratic == 0.0f)) s.hasNonTrivialAttenuation = true;
        if (L.constant == 0.0f && L.linear == 0.0f && L.quadratic == 0.0f) s.hasZeroAttenuationDenominator = true;
        const V3 lp{pe[0] / pe[3], pe[1] / pe[3], pe[2] / pe[3]};
        for (size_t i = 0; i < static_cast<size_t>(nv); ++i) {
            const float* p = &s.positions[i * 4];
            const V4 ev = apply(mv, {p[0], p[1], p[2], p[3]});
            if (ev[3] == 0.0) continue;
            if (ev[0] / ev[3] == lp[0] && ev[1] / ev[3] == lp[1] && ev[2] / ev[3] == lp[2]) {
                s.hasLightAtVertex = true;
                if (L.constant == 0.0f) s.hasZeroAttenuationDenominator = true;
            }
        }
    }
    s.hasShininessZero = s.front.shininess == 0.0f || (s.twoSide && s.back.shininess == 0.0f);
    s.hasShininess128 = s.front.shininess == 128.0f || (s.twoSide && s.back.shininess == 128.0f);
    bool neg = false, out = false;
    for (int li = 0; li < 8; ++li) {
        const Light& L = s.lights[li];
        if (!L.enabled) continue;
        for (const float* c : {L.ambient, L.diffuse, L.specular}) scanColor(c, 4, out, neg);
    }
    for (const Material* m : {&s.front, &s.back})
        for (const float* c : {m->ambient, m->diffuse, m->specular, m->emission}) scanColor(c, 4, out, neg);
    for (const float* c : {s.modelAmbient, s.currentColor, s.currentSecondary}) scanColor(c, 4, out, neg);
    if (!s.colors.empty()) scanColor(s.colors.data(), static_cast<int>(s.colors.size()), out, neg);
    s.hasColorsOutOfRange = out;
    s.hasNegativeColors = neg;
    return s;
}

// GL's initial lighting state (spec notes §4) as a Scene with no vertices: LIGHT0 white
// diffuse/specular, all lights disabled, identity matrices, current color white. A base for
// hand-built scenes.
inline Scene defaultScene() {
    Scene s;
    for (int i = 0; i < 8; ++i) {
        Light& L = s.lights[i];
        L.enabled = false;
        detail::set4(L.ambient, 0, 0, 0, 1);
        const double d = i == 0 ? 1.0 : 0.0;
        detail::set4(L.diffuse, d, d, d, 1);
        detail::set4(L.specular, d, d, d, 1);
        detail::set4(L.position, 0, 0, 1, 0);
        L.spotDirection[0] = 0.0f;
        L.spotDirection[1] = 0.0f;
        L.spotDirection[2] = -1.0f;
        L.spotExponent = 0.0f;
        L.spotCutoff = 180.0f;
        L.constant = 1.0f;
        L.linear = 0.0f;
        L.quadratic = 0.0f;
    }
    for (Material* m : {&s.front, &s.back}) {
        detail::set4(m->ambient, 0.2, 0.2, 0.2, 1);
        detail::set4(m->diffuse, 0.8, 0.8, 0.8, 1);
        detail::set4(m->specular, 0, 0, 0, 1);
        detail::set4(m->emission, 0, 0, 0, 1);
        m->shininess = 0.0f;
    }
    detail::set4(s.modelAmbient, 0.2, 0.2, 0.2, 1);
    for (int i = 0; i < 16; ++i) s.modelview[i] = s.lightModelview[i] = (i % 5 == 0) ? 1.0f : 0.0f;
    detail::set4(s.currentColor, 1, 1, 1, 1);
    detail::set4(s.currentSecondary, 0, 0, 0, 1);
    return s;
}

// Loads the scene into the current GL context (any GL 1.2+ implementation with
// glSecondaryColor3fv). Afterwards the matrix mode is MODELVIEW and the modelview is s.modelview.
inline void applyScene(const Scene& s) {
    glMatrixMode(GL_MODELVIEW);
    // Tracking off while materials are set: glMaterial on a tracked property would be ignored.
    glDisable(GL_COLOR_MATERIAL);
    glLoadMatrixf(s.lightModelview);
    for (int i = 0; i < 8; ++i) {
        const Light& L = s.lights[i];
        const GLenum id = static_cast<GLenum>(GL_LIGHT0 + i);
        glLightfv(id, GL_AMBIENT, L.ambient);
        glLightfv(id, GL_DIFFUSE, L.diffuse);
        glLightfv(id, GL_SPECULAR, L.specular);
        glLightfv(id, GL_POSITION, L.position);
        glLightfv(id, GL_SPOT_DIRECTION, L.spotDirection);
        glLightf(id, GL_SPOT_EXPONENT, L.spotExponent);
        glLightf(id, GL_SPOT_CUTOFF, L.spotCutoff);
        glLightf(id, GL_CONSTANT_ATTENUATION, L.constant);
        glLightf(id, GL_LINEAR_ATTENUATION, L.linear);
        glLightf(id, GL_QUADRATIC_ATTENUATION, L.quadratic);
        if (L.enabled)
            glEnable(id);
        else
            glDisable(id);
    }
    glLoadMatrixf(s.modelview);
    const std::pair<GLenum, const Material*> faces[2] = {{GL_FRONT, &s.front}, {GL_BACK, &s.back}};
    for (const auto& [face, m] : faces) {
        glMaterialfv(face, GL_AMBIENT, m->ambient);
        glMaterialfv(face, GL_DIFFUSE, m->diffuse);
        glMaterialfv(face, GL_SPECULAR, m->specular);
        glMaterialfv(face, GL_EMISSION, m->emission);
        glMaterialf(face, GL_SHININESS, m->shininess);
    }
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, s.modelAmbient);
    glLightModeli(GL_LIGHT_MODEL_LOCAL_VIEWER, s.localViewer ? 1 : 0);
    glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, s.twoSide ? 1 : 0);
    glLightModeli(GL_LIGHT_MODEL_COLOR_CONTROL,
                  s.separateSpecular ? GL_SEPARATE_SPECULAR_COLOR : GL_SINGLE_COLOR);
    glColor4fv(s.currentColor);
    glSecondaryColor3fv(s.currentSecondary);
    glColorMaterial(static_cast<GLenum>(s.colorMaterialFace), static_cast<GLenum>(s.colorMaterialMode));
    // Enabling copies the current color into the tracked properties (spec notes §3).
    if (s.colorMaterial)
        glEnable(GL_COLOR_MATERIAL);
    else
        glDisable(GL_COLOR_MATERIAL);
    if (s.normalize)
        glEnable(GL_NORMALIZE);
    else
        glDisable(GL_NORMALIZE);
    if (s.rescaleNormal)
        glEnable(GL_RESCALE_NORMAL);
    else
        glDisable(GL_RESCALE_NORMAL);
    if (s.lighting)
        glEnable(GL_LIGHTING);
    else
        glDisable(GL_LIGHTING);
}

// The tags as (name, value) pairs, for coverage counts and failure messages.
struct Feature {
    const char* name;
    bool on;
};
inline std::vector<Feature> features(const Scene& s) {
    return {
        {"lighting", s.lighting},
        {"localViewer", s.localViewer},
        {"twoSide", s.twoSide},
        {"separateSpecular", s.separateSpecular},
        {"colorMaterial", s.colorMaterial},
        {"perVertexColors", !s.colors.empty()},
        {"normalize", s.normalize},
        {"rescaleNormal", s.rescaleNormal},
        {"vertexW", s.hasVertexW},
        {"vertexWNegative", s.hasVertexWNegative},
        {"vertexWZero", s.hasVertexWZero},
        {"zeroNormal", s.hasZeroNormal},
        {"lightAtVertex", s.hasLightAtVertex},
        {"zeroAttenuationDenominator", s.hasZeroAttenuationDenominator},
        {"singularModelview", s.hasSingularModelview},
        {"shininessZero", s.hasShininessZero},
        {"shininess128", s.hasShininess128},
        {"spot", s.hasSpot},
        {"spot90", s.hasSpot90},
        {"spotCutoff0", s.hasSpotCutoff0},
        {"spotExponent0", s.hasSpotExponent0},
        {"spotExponent128", s.hasSpotExponent128},
        {"directionalSpot", s.hasDirectionalSpot},
        {"directionalLight", s.hasDirectionalLight},
        {"positionalLight", s.hasPositionalLight},
        {"lightWNotOne", s.hasLightWNotOne},
        {"lightWNegative", s.hasLightWNegative},
        {"nonTrivialAttenuation", s.hasNonTrivialAttenuation},
        {"nonUniformScale", s.hasNonUniformScale},
        {"distinctLightModelview", s.hasDistinctLightModelview},
        {"colorsOutOfRange", s.hasColorsOutOfRange},
        {"negativeColors", s.hasNegativeColors},
        {"normalAlongHalfVector", s.hasNormalAlongHalfVector},
        {"exactArithmetic", s.hasExactArithmetic},
    };
}

inline std::string describe(const Scene& s) {
    std::string out = "seed " + std::to_string(s.seed) + ", " + std::to_string(s.enabledLightCount) + " lights [";
    bool first = true;
    for (const Feature& f : features(s)) {
        if (!f.on) continue;
        if (!first) out += ' ';
        out += f.name;
        first = false;
    }
    return out + "]";
}

}  // namespace glshim::test::scene
