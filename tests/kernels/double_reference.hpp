// Independent double-precision transcription of spec notes §1.2-1.6, §2.1-2.3 and §3 plus the spec notes §10 rules, evaluated on a Scene.
//
// Written from /work/shared/spec/lighting.md only, as a second oracle next to the library's own
// reference evaluator. It starts from the object-space values a Scene holds and redoes every
// call-time transform itself (GL_POSITION x light modelview, GL_SPOT_DIRECTION x its upper 3x3,
// the inverse of the vertex modelview), so a mistake in the library's state snapshotting shows up
// here too.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <utility>
#include <vector>

#include "common/random_scene.hpp"

namespace glshim::test::ref {

using Rgba = std::array<double, 4>;
using Vec3 = std::array<double, 3>;

struct VertexColors {
    Rgba frontPrimary{}, frontSecondary{}, backPrimary{}, backSecondary{};
    // A decision the equation makes with a discontinuity (f_i at n.VP = 0, the spot cone test)
    // was taken within kAmbiguity of its threshold: float rounding upstream may flip it.
    bool nearDiscontinuity = false;
};

// Counts of the spec notes §10 situations the evaluation actually went through (front side), so a
// test can show that random scenes exercised them.
struct Events {
    long vertices = 0, litVertices = 0, eyeWZero = 0, vertexWNotOne = 0;
    long lightTerms = 0, fZero = 0, fOne = 0;
    long lightAtVertex = 0, infiniteAttenuation = 0;
    long spotInside = 0, spotOutside = 0, spotBehindAt90 = 0, spotZeroPowZero = 0;
    long shininessZeroLit = 0, shininessZeroBackOfHalf = 0;  // s_rm = 0 with f = 1 (and n.h <= 0)
    long zeroNormal = 0, singularInverse = 0, directionalSpot = 0, nearDiscontinuity = 0;
    long clampedHigh = 0, clampedLow = 0;
};

inline constexpr double kAmbiguity = 1e-5;

namespace detail {

inline double dot(const Vec3& a, const Vec3& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
inline double length(const Vec3& a) { return std::sqrt(dot(a, a)); }
// unit(x) = x/|x|; the zero vector has no direction and stays zero (spec notes §10: VP = 0 at the
// light).
inline Vec3 unit(const Vec3& a) {
    const double l = length(a);
    if (l == 0.0) return {0.0, 0.0, 0.0};
    return {a[0] / l, a[1] / l, a[2] / l};
}
inline double dotPlus(const Vec3& a, const Vec3& b) { return std::max(dot(a, b), 0.0); }

// x^e with the GL 2.1 §2.1.1 identity 0^0 = 1 made explicit (x >= 0 here).
inline double powSpec(double x, double e) {
    if (e == 0.0) return 1.0;
    return std::pow(x, e);
}

// a*b where either factor being exactly 0 gives 0 even against +Inf (spec notes §10: 0 * Inf = 0).
inline double mulSat(double a, double b) {
    if (a == 0.0 || b == 0.0) return 0.0;
    return a * b;
}

// spec notes §1.5 / §10: clamp to [0,1], NaN -> 0 (+Inf -> 1 follows from the clamp).
inline double clampColor(double x, Events* ev) {
    if (std::isnan(x)) return 0.0;
    if (x > 1.0) {
        if (ev) ++ev->clampedHigh;
        return 1.0;
    }
    if (x < 0.0) {
        if (ev) ++ev->clampedLow;
        return 0.0;
    }
    return x;
}

struct Mat {
    double m[16];  // column-major
};
inline Mat fromFloat(const float* f) {
    Mat r{};
    for (int i = 0; i < 16; ++i) r.m[i] = f[i];
    return r;
}
inline std::array<double, 4> mulPoint(const Mat& a, const double v[4]) {
    std::array<double, 4> r{};
    for (int row = 0; row < 4; ++row) {
        double s = 0.0;
        for (int k = 0; k < 4; ++k) s += a.m[k * 4 + row] * v[k];
        r[static_cast<size_t>(row)] = s;
    }
    return r;
}

// 4x4 inverse by Gauss-Jordan elimination with partial pivoting (a different method from the
// scene generator's cofactors, on purpose). Returns false for an exactly singular matrix.
inline bool inverse(const Mat& in, Mat& out) {
    double a[4][8];
    for (int r = 0; r < 4; ++r)
        for (int c = 0; c < 4; ++c) {
            a[r][c] = in.m[c * 4 + r];
            a[r][c + 4] = r == c ? 1.0 : 0.0;
        }
    for (int c = 0; c < 4; ++c) {
        int p = c;
        for (int r = c + 1; r < 4; ++r)
            if (std::fabs(a[r][c]) > std::fabs(a[p][c])) p = r;
        if (a[p][c] == 0.0) return false;
        if (p != c)
            for (int k = 0; k < 8; ++k) std::swap(a[p][k], a[c][k]);
        const double piv = a[c][c];
        for (int k = 0; k < 8; ++k) a[c][k] /= piv;
        for (int r = 0; r < 4; ++r) {
            if (r == c || a[r][c] == 0.0) continue;
            const double f = a[r][c];
            for (int k = 0; k < 8; ++k) a[r][k] -= f * a[c][k];
        }
    }
    for (int r = 0; r < 4; ++r)
        for (int c = 0; c < 4; ++c) out.m[c * 4 + r] = a[r][c + 4];
    return true;
}

struct EyeLight {
    bool enabled;
    std::array<double, 4> position;  // eye space, not divided by w (spec notes §2.1)
    Vec3 spotUnit;                   // unit(M_u * d) (spec notes §2.2)
    double exponent, cutoff, k0, k1, k2;
    Rgba ambient, diffuse, specular;
};

struct Mtl {
    Rgba ambient, diffuse, specular, emission;
    double shininess;
};

inline Rgba rgba(const float* f) { return {f[0], f[1], f[2], f[3]}; }
inline Mtl material(const scene::Material& m) {
    return {rgba(m.ambient), rgba(m.diffuse), rgba(m.specular), rgba(m.emission), m.shininess};
}

// spec notes §3: the tracked property of the tracked face(s) is the vertex's current color.
inline void applyColorMaterial(Mtl& m, bool faceTracked, unsigned mode, const Rgba& c) {
    if (!faceTracked) return;
    switch (mode) {
        case GL_EMISSION: m.emission = c; break;
        case GL_AMBIENT: m.ambient = c; break;
        case GL_DIFFUSE: m.diffuse = c; break;
        case GL_SPECULAR: m.specular = c; break;
        case GL_AMBIENT_AND_DIFFUSE:
            m.ambient = c;
            m.diffuse = c;
            break;
        default: break;
    }
}

// spec notes §1.3 for one side: n is the side's normal (n or -n), V the dehomogenized eye vertex.
inline void lightSide(const std::vector<EyeLight>& lights, const Mtl& m, const scene::Scene& s, const Vec3& n,
                      const Vec3& V, Rgba& primary, Rgba& secondary, bool& ambiguous, Events* ev) {
    Vec3 pri{m.emission[0] + m.ambient[0] * s.modelAmbient[0], m.emission[1] + m.ambient[1] * s.modelAmbient[1],
             m.emission[2] + m.ambient[2] * s.modelAmbient[2]};
    Vec3 sec{0.0, 0.0, 0.0};
    const Vec3 vpe = unit({-V[0], -V[1], -V[2]});  // VP_e = dir(V -> (0,0,0,1))
    const double nLen = length(n);
    if (ev && nLen == 0.0) ++ev->zeroNormal;
    for (const EyeLight& L : lights) {
        if (!L.enabled) continue;
        const bool directional = L.position[3] == 0.0;
        Vec3 vp{};
        double dist = 0.0;
        if (directional) {
            vp = unit({L.position[0], L.position[1], L.position[2]});
        } else {
            const Vec3 p{L.position[0] / L.position[3], L.position[1] / L.position[3], L.position[2] / L.position[3]};
            const Vec3 d{p[0] - V[0], p[1] - V[1], p[2] - V[2]};
            dist = length(d);
            vp = unit(d);  // zero when the light is at the vertex (spec notes §10)
            if (ev && dist == 0.0) ++ev->lightAtVertex;
        }
        // eq. 2.4: directional lights are never attenuated; a zero denominator is +Inf
        // (spec notes §10).
        double att = 1.0;
        if (!directional) {
            const double denom = L.k0 + L.k1 * dist + L.k2 * dist * dist;
            att = denom == 0.0 ? std::numeric_limits<double>::infinity() : 1.0 / denom;
            if (ev && denom == 0.0) ++ev->infiniteAttenuation;
        }
        // eq. 2.5 with the spec notes §10 choices: unclamped dot against cos computed in double,
        // 90 -> 0, 0 -> 1, inclusive boundary, then the clamped dot raised to the exponent.
        double spot = 1.0;
        if (L.cutoff != 180.0) {
            if (ev && directional) ++ev->directionalSpot;
            const Vec3 pv{-vp[0], -vp[1], -vp[2]};  // PV = -VP in every defined case
            const double sd = dot(pv, L.spotUnit);
            const double cosCut =
                L.cutoff == 90.0 ? 0.0 : (L.cutoff == 0.0 ? 1.0 : std::cos(L.cutoff * 3.14159265358979323846 / 180.0));
            if (sd >= cosCut) {
                spot = powSpec(std::max(sd, 0.0), L.exponent);
                if (ev) {
                    ++ev->spotInside;
                    if (sd <= 0.0 && L.exponent == 0.0) ++ev->spotZeroPowZero;
                }
            } else {
                spot = 0.0;
                if (ev) {
                    ++ev->spotOutside;
                    if (L.cutoff == 90.0) ++ev->spotBehindAt90;
                }
            }
            const bool exactCase = !directional && dist == 0.0;  // dot is exactly 0 on both sides
            if (!exactCase && sd != cosCut && std::fabs(sd - cosCut) < kAmbiguity) ambiguous = true;
        }
        const double nvp = dot(n, vp);
        const double diffuse = std::max(nvp, 0.0);
        const double f = nvp > 0.0 ? 1.0 : 0.0;  // eq. 2.2
        if (nvp != 0.0 && std::fabs(nvp) < kAmbiguity * nLen) ambiguous = true;
        const Vec3 h = s.localViewer ? Vec3{vp[0] + vpe[0], vp[1] + vpe[1], vp[2] + vpe[2]}
                                     : Vec3{vp[0], vp[1], vp[2] + 1.0};  // eq. 2.3
        const double ndh = dotPlus(n, unit(h));
        const double specular = f * powSpec(ndh, m.shininess);
        if (ev) {
            ++ev->lightTerms;
            ++(f > 0.0 ? ev->fOne : ev->fZero);
            if (m.shininess == 0.0 && f > 0.0) {
                ++ev->shininessZeroLit;
                if (dot(n, unit(h)) <= 0.0) ++ev->shininessZeroBackOfHalf;
            }
        }
        const double scale = mulSat(att, spot);
        for (size_t c = 0; c < 3; ++c) {
            const double a = mulSat(scale, m.ambient[c] * L.ambient[c]);
            const double d = mulSat(scale, diffuse * (m.diffuse[c] * L.diffuse[c]));
            const double sp = mulSat(scale, specular * (m.specular[c] * L.specular[c]));
            pri[c] += a + d;
            if (s.separateSpecular)
                sec[c] += sp;
            else
                pri[c] += sp;
        }
    }
    primary = {clampColor(pri[0], ev), clampColor(pri[1], ev), clampColor(pri[2], ev), clampColor(m.diffuse[3], ev)};
    secondary = {clampColor(sec[0], ev), clampColor(sec[1], ev), clampColor(sec[2], ev), 1.0};
}

}  // namespace detail

// Lights every vertex of the scene (the counterpart of glshimLightVertices after applyScene).
inline std::vector<VertexColors> evaluate(const scene::Scene& s, Events* ev = nullptr) {
    using namespace detail;
    const int nv = s.vertexCount();
    std::vector<VertexColors> out(static_cast<size_t>(nv));

    // spec notes §2.1/§2.2: snapshot light position and spot direction through the light modelview.
    // GL keeps that state in single precision (it is what glGetLightfv returns), so round it.
    const Mat lmv = fromFloat(s.lightModelview);
    std::vector<EyeLight> lights;
    for (const scene::Light& L : s.lights) {
        EyeLight e{};
        e.enabled = L.enabled;
        const double p[4] = {L.position[0], L.position[1], L.position[2], L.position[3]};
        const auto pe = mulPoint(lmv, p);
        for (size_t i = 0; i < 4; ++i) e.position[i] = static_cast<float>(pe[i]);
        const double d[4] = {L.spotDirection[0], L.spotDirection[1], L.spotDirection[2], 0.0};
        const auto de = mulPoint(lmv, d);  // w = 0: only the upper 3x3 acts
        e.spotUnit = unit({static_cast<float>(de[0]), static_cast<float>(de[1]), static_cast<float>(de[2])});
        e.exponent = L.spotExponent;
        e.cutoff = L.spotCutoff;
        e.k0 = L.constant;
        e.k1 = L.linear;
        e.k2 = L.quadratic;
        e.ambient = rgba(L.ambient);
        e.diffuse = rgba(L.diffuse);
        e.specular = rgba(L.specular);
        lights.push_back(e);
    }

    // spec notes §2.3: n' = n * M_u^-1 (row vector); singular M -> identity inverse
    // (spec notes §10).
    const Mat mv = fromFloat(s.modelview);
    Mat inv{};
    const bool invertible = inverse(mv, inv);
    if (!invertible) {
        inv = Mat{};
        inv.m[0] = inv.m[5] = inv.m[10] = inv.m[15] = 1.0;
        if (ev) ++ev->singularInverse;
    }
    double rescale = 1.0;
    if (s.rescaleNormal) {
        const double q = inv.m[2] * inv.m[2] + inv.m[6] * inv.m[6] + inv.m[10] * inv.m[10];
        if (q != 0.0) rescale = 1.0 / std::sqrt(q);
    }

    const bool frontTracked = s.colorMaterial && s.colorMaterialFace != GL_BACK;
    const bool backTracked = s.colorMaterial && s.colorMaterialFace != GL_FRONT;

    for (int i = 0; i < nv; ++i) {
        const size_t iu = static_cast<size_t>(i);
        VertexColors& vc = out[iu];
        const Rgba color = s.colors.empty() ? rgba(s.currentColor) : rgba(&s.colors[iu * 4]);
        if (ev) ++ev->vertices;

        if (!s.lighting) {
            // spec notes §1: the current color and current secondary color, clamped.
            vc.frontPrimary = {clampColor(color[0], ev), clampColor(color[1], ev), clampColor(color[2], ev),
                               clampColor(color[3], ev)};
            vc.frontSecondary = {clampColor(s.currentSecondary[0], ev), clampColor(s.currentSecondary[1], ev),
                                 clampColor(s.currentSecondary[2], ev), clampColor(s.currentSecondary[3], ev)};
            vc.backPrimary = vc.frontPrimary;
            vc.backSecondary = vc.frontSecondary;
            continue;
        }
        if (ev) ++ev->litVertices;

        Mtl front = material(s.front);
        Mtl back = material(s.back);
        applyColorMaterial(front, frontTracked, s.colorMaterialMode, color);
        applyColorMaterial(back, backTracked, s.colorMaterialMode, color);

        const double pv[4] = {s.positions[iu * 4], s.positions[iu * 4 + 1], s.positions[iu * 4 + 2],
                              s.positions[iu * 4 + 3]};
        const auto ve = mulPoint(mv, pv);
        if (ev && pv[3] != 1.0) ++ev->vertexWNotOne;

        auto sideOf = [&](const Mtl& m, bool isBack, Rgba& pri, Rgba& sec) {
            if (ve[3] == 0.0) {
                // spec notes §10: eye w == 0 is undefined; give emission + scene ambient, alpha
                // d_cm.a.
                pri = {clampColor(m.emission[0] + m.ambient[0] * s.modelAmbient[0], ev),
                       clampColor(m.emission[1] + m.ambient[1] * s.modelAmbient[1], ev),
                       clampColor(m.emission[2] + m.ambient[2] * s.modelAmbient[2], ev), clampColor(m.diffuse[3], ev)};
                sec = {0.0, 0.0, 0.0, 1.0};
                return;
            }
            const Vec3 V{ve[0] / ve[3], ve[1] / ve[3], ve[2] / ve[3]};
            const float* nn = &s.normals[iu * 3];
            Vec3 n{};
            for (size_t j = 0; j < 3; ++j)
                n[j] = nn[0] * inv.m[j * 4 + 0] + nn[1] * inv.m[j * 4 + 1] + nn[2] * inv.m[j * 4 + 2];
            n = {n[0] * rescale, n[1] * rescale, n[2] * rescale};
            if (s.normalize) n = unit(n);  // a zero normal stays zero (spec notes §10)
            if (isBack) n = {-n[0], -n[1], -n[2]};
            lightSide(lights, m, s, n, V, pri, sec, vc.nearDiscontinuity, isBack ? nullptr : ev);
        };
        if (ev && ve[3] == 0.0) ++ev->eyeWZero;
        sideOf(front, false, vc.frontPrimary, vc.frontSecondary);
        if (s.twoSide) {
            sideOf(back, true, vc.backPrimary, vc.backSecondary);
        } else {
            vc.backPrimary = vc.frontPrimary;
            vc.backSecondary = vc.frontSecondary;
        }
        if (ev && vc.nearDiscontinuity) ++ev->nearDiscontinuity;
    }
    return out;
}

}  // namespace glshim::test::ref
