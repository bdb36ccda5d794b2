// Scalar reference evaluator: GL 2.1 §2.14.1 (Table 2.10), §2.11.3 normals, §2.14.6 clamping,
// with this project's rules where the spec leaves a choice (spec notes §10).
#include "kernels/reference.hpp"

#include <cmath>

#include "validate/lighting_math.hpp"

namespace glshim::kernels {

namespace {

using glm::dmat4;
using glm::dvec3;
using glm::dvec4;

using validate::cosCutoff;
using validate::powSpec;
using validate::unit;

double length(const dvec3& v) {
    const double m = std::fmax(std::fabs(v.x), std::fmax(std::fabs(v.y), std::fabs(v.z)));
    if (!(m > 0.0) || !std::isfinite(m)) return m;
    const dvec3 s = v / m;
    return m * std::sqrt(glm::dot(s, s));
}

double dotPlus(const dvec3& a, const dvec3& b) { return std::fmax(glm::dot(a, b), 0.0); }

// a·x with 0·∞ = 0: the attenuation-saturation rule of spec notes §10, used for every product of
// the equation that may meet an infinity (att, an overflowed power, an infinite color).
double mul0(double a, double x) { return (a == 0.0 || x == 0.0) ? 0.0 : a * x; }
dvec3 mul0(double a, const dvec3& x) { return {mul0(a, x.x), mul0(a, x.y), mul0(a, x.z)}; }
dvec3 mul0(const dvec3& a, const dvec3& x) { return {mul0(a.x, x.x), mul0(a.y, x.y), mul0(a.z, x.z)}; }

// Clamp to [0,1] with NaN → 0 (GL 2.1 §2.14.6, spec notes §10).
float clamp01(double v) {
    if (!(v > 0.0)) return 0.0f;  // also NaN
    if (v >= 1.0) return 1.0f;
    return static_cast<float>(v);
}

dvec3 rgb(const glm::vec4& c) { return {c.r, c.g, c.b}; }

void store(const OutStream* out, std::size_t i, const dvec3& c, double alpha) {
    out[0].set(i, clamp01(c.x));
    out[1].set(i, clamp01(c.y));
    out[2].set(i, clamp01(c.z));
    out[3].set(i, clamp01(alpha));
}

struct Side {
    dvec3 primary{0.0};
    dvec3 secondary{0.0};
    double alpha = 1.0;
};

// Lights one side (front: n, front material; back: −n, back material).
Side lightSide(const state::LightingGroup& g, const state::Material& m, const dvec3& V, const dvec3& n) {
    Side out;
    const dvec3 ecm = rgb(m.emission), acm = rgb(m.ambient), dcm = rgb(m.diffuse), scm = rgb(m.specular);
    const double srm = m.shininess;
    dvec3 pri = ecm + mul0(acm, rgb(g.modelAmbient));
    dvec3 sec(0.0);
    const bool separate = g.colorControl == GL_SEPARATE_SPECULAR_COLOR;

    for (int i = 0; i < state::kMaxLights; ++i) {
        if (!g.lightEnabled[static_cast<std::size_t>(i)]) continue;
        const state::Light& L = g.lights[static_cast<std::size_t>(i)];
        const dvec4 P(L.position);

        // VP_i = dir(V → P_pli) (spec notes §1.2); V is already dehomogenized.
        dvec3 VP;
        double dist = 0.0;
        if (P.w != 0.0) {
            const dvec3 d = dvec3(P) / P.w - V;
            dist = length(d);
            VP = unit(d);  // a light exactly at the vertex gives VP = 0 (spec notes §10)
        } else {
            VP = unit(dvec3(P));
        }

        // att_i (eq. 2.4): directional lights are never attenuated.
        double att = 1.0;
        if (P.w != 0.0) {
            const double denom = L.constantAttenuation + L.linearAttenuation * dist +
                                 L.quadraticAttenuation * dist * dist;
            att = denom == 0.0 ? HUGE_VAL : 1.0 / denom;  // 0 → saturate (spec notes §10)
        }

        // spot_i (eq. 2.5), unclamped cone test, inclusive, cos exact at 90 (spec notes §10).
        double spot = 1.0;
        if (L.spotCutoff != 180.0f) {
            const dvec3 PV = -VP;
            const double d = glm::dot(PV, unit(dvec3(L.spotDirection)));
            if (d >= cosCutoff(L.spotCutoff))
                spot = powSpec(std::fmax(d, 0.0), L.spotExponent);
            else
                spot = 0.0;
        }
        const double attSpot = mul0(att, spot);
        if (attSpot == 0.0) continue;

        const double nDotVP = dotPlus(n, VP);
        const double f = glm::dot(n, VP) > 0.0 ? 1.0 : 0.0;  // eq. 2.2

        dvec3 h = g.localViewer ? VP + unit(-V) : VP + dvec3(0.0, 0.0, 1.0);  // eq. 2.3
        const dvec3 hHat = unit(h);
        const double spec = f == 0.0 ? 0.0 : powSpec(dotPlus(n, hHat), srm);

        // NOTE: without NORMALIZE, (n·ĥ)^s overflows double once n·ĥ > ~250 at s = 128: the
        // term of a zero specular component is still exactly 0 (x·0 = 0 for the finite real
        // power), not ∞·0 = NaN, which would blacken the whole channel.
        const dvec3 ambient = mul0(acm, rgb(L.ambient));
        const dvec3 diffuse = mul0(nDotVP, mul0(dcm, rgb(L.diffuse)));
        const dvec3 specular = mul0(spec, mul0(scm, rgb(L.specular)));

        if (separate) {
            pri += mul0(attSpot, ambient + diffuse);
            sec += mul0(attSpot, specular);
        } else {
            pri += mul0(attSpot, ambient + diffuse + specular);
        }
    }
    out.primary = pri;
    out.secondary = sec;
    out.alpha = m.diffuse.a;  // spec notes §1.5: alpha of d_cm only
    return out;
}

}  // namespace

VertexBatch VertexBatch::packed(std::size_t n, const float* pos4, const float* nrm3, const float* col4) {
    VertexBatch b;
    b.count = n;
    for (std::size_t k = 0; k < 4; ++k) b.position[k] = {pos4 + k, 4};
    for (std::size_t k = 0; k < 3; ++k) b.normal[k] = {nrm3 + k, 3};
    b.hasColor = col4 != nullptr;
    if (col4)
        for (std::size_t k = 0; k < 4; ++k) b.color[k] = {col4 + k, 4};
    return b;
}

LitColors LitColors::packed(float* fp, float* fs, float* bp, float* bs) {
    LitColors c;
    for (std::size_t k = 0; k < 4; ++k) {
        c.frontPrimary[k] = {fp ? fp + k : nullptr, 4};
        c.frontSecondary[k] = {fs ? fs + k : nullptr, 4};
        c.backPrimary[k] = {bp ? bp + k : nullptr, 4};
        c.backSecondary[k] = {bs ? bs + k : nullptr, 4};
    }
    return c;
}

void lightReference(const ReferenceInputs& in, const VertexBatch& batch, const LitColors& out) {
    const state::LightingGroup& g = *in.lighting;
    const dmat4 M(in.modelview);

    // Normals go through the inverse transpose (GL 2.1 §2.11.3); a singular M uses the identity
    // (spec notes §10).
    const validate::NormalTransform nt = validate::normalTransform(M, in.rescaleNormalEnabled);
    const dmat4& inv = nt.inverse;
    const double rescale = nt.rescale;

    const state::ColorMaterialMasks cm = state::colorMaterialMasks(g);

    for (std::size_t i = 0; i < batch.count; ++i) {
        const glm::vec4 color = batch.hasColor ? glm::vec4(batch.color[0][i], batch.color[1][i], batch.color[2][i],
                                                           batch.color[3][i])
                                               : in.currentColor;

        if (!g.lightingEnabled) {
            // Lighting off: the current colors, clamped (GL 2.1 §2.14.6).
            const dvec3 p = rgb(color), s = rgb(in.currentSecondaryColor);
            store(out.frontPrimary, i, p, color.a);
            store(out.backPrimary, i, p, color.a);
            store(out.frontSecondary, i, s, in.currentSecondaryColor.a);
            store(out.backSecondary, i, s, in.currentSecondaryColor.a);
            continue;
        }

        state::Material mat[2] = {g.material[0], g.material[1]};
        state::applyMaterialColor(mat[0], cm.face[0], color);
        state::applyMaterialColor(mat[1], cm.face[1], color);

        const dvec4 Ve = M * dvec4(batch.position[0][i], batch.position[1][i], batch.position[2][i], batch.position[3][i]);
        const dvec3 nObj(batch.normal[0][i], batch.normal[1][i], batch.normal[2][i]);
        // n' = n · M_u⁻¹ (row vector), i.e. the transpose of the inverse times n.
        dvec3 n(glm::dot(nObj, dvec3(inv[0])), glm::dot(nObj, dvec3(inv[1])), glm::dot(nObj, dvec3(inv[2])));
        n *= rescale;
        if (in.normalizeEnabled) n = unit(n);  // a zero normal stays zero (spec notes §10)

        Side front, back;
        if (Ve.w == 0.0) {
            // Undefined in the spec; spec notes §10: the unlit result, emission + scene ambient.
            for (int s = 0; s < 2; ++s) {
                Side& side = s == 0 ? front : back;
                side.primary = rgb(mat[s].emission) + mul0(rgb(mat[s].ambient), rgb(g.modelAmbient));
                side.alpha = mat[s].diffuse.a;
            }
        } else {
            const dvec3 V = dvec3(Ve) / Ve.w;
            front = lightSide(g, mat[0], V, n);
            back = g.twoSide ? lightSide(g, mat[1], V, -n) : front;
        }
        if (!g.twoSide) back = front;
        store(out.frontPrimary, i, front.primary, front.alpha);
        store(out.frontSecondary, i, front.secondary, 1.0);
        store(out.backPrimary, i, back.primary, back.alpha);
        store(out.backSecondary, i, back.secondary, 1.0);
    }
}

}  // namespace glshim::kernels
