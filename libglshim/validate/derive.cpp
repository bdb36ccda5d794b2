// Derived lighting for the batch kernels: computed once per draw from the API state (GL 2.1 §2.14.1, spec notes §10).
#include <cmath>

#include "validate/derived_lighting.hpp"
#include "validate/lighting_math.hpp"

namespace glshim::validate {

namespace {

using glm::dvec3;
using glm::dvec4;

bool finite4(const glm::vec4& v) {
    return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z) && std::isfinite(v.w);
}
// Only the stored values lighting reads decide the path (a non-finite one takes the reference):
// not the material properties color material replaces per vertex (`tracked`), not a directional
// light's attenuation, not the spot parameters of a light that is no spot.
bool finiteMaterial(const state::Material& m, unsigned tracked) {
    return ((tracked & state::kMatAmbient) || finite4(m.ambient)) &&
           ((tracked & state::kMatDiffuse) || finite4(m.diffuse)) &&
           ((tracked & state::kMatSpecular) || finite4(m.specular)) &&
           ((tracked & state::kMatEmission) || finite4(m.emission)) && std::isfinite(m.shininess);
}
bool finiteLight(const state::Light& l) {
    bool ok = finite4(l.ambient) && finite4(l.diffuse) && finite4(l.specular) && finite4(l.position);
    if (ok && l.position.w != 0.0f)
        ok = std::isfinite(l.constantAttenuation) && std::isfinite(l.linearAttenuation) &&
             std::isfinite(l.quadraticAttenuation);
    if (ok && l.spotCutoff != 180.0f)
        ok = std::isfinite(l.spotDirection.x) && std::isfinite(l.spotDirection.y) && std::isfinite(l.spotDirection.z) &&
             std::isfinite(l.spotExponent) && std::isfinite(l.spotCutoff);
    return ok;
}

ColorMaterialMode modeOf(unsigned bits) {
    using state::MaterialBit;
    switch (bits) {
        case state::kMatEmission: return ColorMaterialMode::Emission;
        case state::kMatAmbient: return ColorMaterialMode::Ambient;
        case state::kMatDiffuse: return ColorMaterialMode::Diffuse;
        case state::kMatSpecular: return ColorMaterialMode::Specular;
        case state::kMatAmbient | state::kMatDiffuse: return ColorMaterialMode::AmbientAndDiffuse;
        default: return ColorMaterialMode::None;
    }
}

void set3(double* o, const dvec3& v) {
    o[0] = v.x;
    o[1] = v.y;
    o[2] = v.z;
}
dvec3 rgb(const glm::vec4& c) { return {c.r, c.g, c.b}; }

}  // namespace

bool deriveLighting(const LightingInputs& in, bool hasColor, bool fast, DerivedLighting& out) {
    const state::LightingGroup& g = *in.lighting;
    if (!g.lightingEnabled) return false;
    out = DerivedLighting{};
    LightingKey& key = out.key;
    key.fast = fast;

    // Modelview and the normal matrix exactly as the reference builds them (GL 2.1 §2.11.3,
    // spec notes §10).
    const glm::dmat4 M(in.modelview);
    for (int c = 0; c < 4; ++c)
        for (int r = 0; r < 4; ++r) {
            if (!std::isfinite(M[c][r])) return false;
            out.modelview[c * 4 + r] = M[c][r];
        }
    key.affineModelview = M[0][3] == 0.0 && M[1][3] == 0.0 && M[2][3] == 0.0 && M[3][3] == 1.0;
    const NormalTransform nt = normalTransform(M, in.rescaleNormalEnabled);
    const glm::dmat4& inv = nt.inverse;
    const double rescale = nt.rescale;
    // n_eye[r] = dot(n_obj, inv[r].xyz) · rescale
    for (int r = 0; r < 3; ++r)
        for (int c = 0; c < 3; ++c) out.normalMatrix[r * 3 + c] = inv[r][c] * rescale;
    key.normalMode = static_cast<std::uint8_t>(in.normalizeEnabled       ? NormalMode::Normalize
                                               : in.rescaleNormalEnabled ? NormalMode::Rescale
                                                                         : NormalMode::Transform);

    // Materials: color material with no per-vertex colors is the current color, folded now.
    const state::ColorMaterialMasks cm = state::colorMaterialMasks(g);
    state::Material mat[2] = {g.material[0], g.material[1]};
    unsigned track[2] = {cm.face[0], cm.face[1]};
    const int usedSides = g.twoSide ? 2 : 1;  // one-sided lighting reads the front material only
    for (int s = 0; s < 2; ++s) {
        if (track[s] && !hasColor) {
            if (s < usedSides && !finite4(in.currentColor)) return false;
            state::applyMaterialColor(mat[s], track[s], in.currentColor);
            track[s] = 0;
        }
        if (s < usedSides && !finiteMaterial(mat[s], track[s])) return false;
        key.colorMaterial[s] = static_cast<std::uint8_t>(modeOf(track[s]));
    }
    if (!finite4(g.modelAmbient)) return false;
    const bool cmActive = track[0] != 0 || track[1] != 0;
    key.twoSided = g.twoSide;
    key.separateSpecular = g.colorControl == GL_SEPARATE_SPECULAR_COLOR;
    const int sides = g.twoSide ? 2 : 1;

    const dvec3 acs = rgb(g.modelAmbient);
    set3(out.sceneAmbient, acs);
    dvec3 base[2];
    for (int s = 0; s < 2; ++s) {
        base[s] = rgb(mat[s].emission) + rgb(mat[s].ambient) * acs;
        set3(out.unlitBase[s], base[s]);
        set3(out.emission[s], rgb(mat[s].emission));
        set3(out.ambient[s], rgb(mat[s].ambient));
        set3(out.diffuse[s], rgb(mat[s].diffuse));
        set3(out.specular[s], rgb(mat[s].specular));
        out.alpha[s] = mat[s].diffuse.a;
        out.shininess[s] = mat[s].shininess;
    }

    bool anySpecular = false;
    for (int i = 0; i < state::kMaxLights; ++i) {
        if (!g.lightEnabled[static_cast<std::size_t>(i)]) continue;
        const state::Light& L = g.lights[static_cast<std::size_t>(i)];
        if (!finiteLight(L)) return false;
        DerivedLightT<double> dl;
        LightKey lk;
        const dvec4 P(L.position);
        double factor = 1.0;  // a directional spot's constant spot factor
        if (P.w == 0.0) {
            lk.kind = static_cast<std::uint8_t>(LightKind::Directional);
            lk.attenuationTrivial = true;
            const dvec3 VP = unit(dvec3(P));
            set3(dl.direction, VP);
            set3(dl.halfVector, unit(VP + dvec3(0.0, 0.0, 1.0)));
            if (L.spotCutoff != 180.0f) {
                const double d = glm::dot(-VP, unit(dvec3(L.spotDirection)));
                factor = d >= cosCutoff(L.spotCutoff) ? powSpec(std::fmax(d, 0.0), L.spotExponent) : 0.0;
            }
            if (factor == 0.0) continue;  // a dark light costs nothing
        } else {
            set3(dl.position, dvec3(P) / P.w);
            if (!std::isfinite(dl.position[0]) || !std::isfinite(dl.position[1]) || !std::isfinite(dl.position[2]))
                return false;
            dl.k0 = L.constantAttenuation;
            dl.k1 = L.linearAttenuation;
            dl.k2 = L.quadraticAttenuation;
            lk.attenuationTrivial = dl.k0 == 1.0 && dl.k1 == 0.0 && dl.k2 == 0.0;
            // float lanes turn 1/denormal into ∞ where double does not: use the spec notes §10
            // rules then too.
            lk.attenuationMayBeInfinite = fast ? dl.k0 < 1e-30 : dl.k0 == 0.0;
            if (L.spotCutoff != 180.0f) {
                lk.kind = static_cast<std::uint8_t>(LightKind::Spot);
                set3(dl.spotDirection, unit(dvec3(L.spotDirection)));
                dl.cosCutoff = cosCutoff(L.spotCutoff);
                dl.spotExponent = L.spotExponent;
                lk.spotExponentZero = L.spotExponent == 0.0f;
            } else {
                lk.kind = static_cast<std::uint8_t>(LightKind::Point);
            }
        }
        bool any = false, spec = false;
        for (int s = 0; s < sides; ++s) {
            // With tracking, a tracked property's factor comes per vertex: keep the light color.
            const unsigned t = track[s];
            const dvec3 a = factor * rgb(L.ambient) * (t & state::kMatAmbient ? dvec3(1.0) : rgb(mat[s].ambient));
            const dvec3 d = factor * rgb(L.diffuse) * (t & state::kMatDiffuse ? dvec3(1.0) : rgb(mat[s].diffuse));
            const dvec3 p = factor * rgb(L.specular) * (t & state::kMatSpecular ? dvec3(1.0) : rgb(mat[s].specular));
            set3(dl.ambient[s], a);
            set3(dl.diffuse[s], d);
            set3(dl.specular[s], p);
            const dvec3 z(0.0);
            any = any || a != z || d != z || p != z;
            spec = spec || p != z;
        }
        if (!any) continue;
        lk.specularActive = spec;
        anySpecular = anySpecular || spec;
        const bool unattenuated = lk.kind != static_cast<std::uint8_t>(LightKind::Spot) && lk.attenuationTrivial;
        if (unattenuated && !cmActive) {
            dl.ambientFolded = true;
            for (int s = 0; s < sides; ++s)
                for (int k = 0; k < 3; ++k) base[s][k] += dl.ambient[s][k];
        }
        if (lk.kind != static_cast<std::uint8_t>(LightKind::Directional)) key.needEyePosition = true;
        out.lights[key.lightCount] = dl;
        key.lights[key.lightCount] = lk;
        ++key.lightCount;
    }
    // The viewer's position enters only the half vector (GL 2.1 §2.14.1): without a specular term
    // the key is that of the infinite viewer, and no vertex pays for a direction to the eye.
    key.localViewer = g.localViewer && anySpecular;
    if (key.localViewer) key.needEyePosition = true;
    for (int s = 0; s < 2; ++s) set3(out.base[s], base[s]);
    return true;
}

namespace {
template <std::size_t N>
void cast(float (&o)[N], const double (&i)[N]) {
    for (std::size_t k = 0; k < N; ++k) o[k] = static_cast<float>(i[k]);
}
template <std::size_t A, std::size_t B>
void cast(float (&o)[A][B], const double (&i)[A][B]) {
    for (std::size_t a = 0; a < A; ++a) cast(o[a], i[a]);
}
}  // namespace

DerivedLightingT<float> toFloat(const DerivedLighting& d) {
    DerivedLightingT<float> f;
    f.key = d.key;
    cast(f.modelview, d.modelview);
    cast(f.normalMatrix, d.normalMatrix);
    for (int i = 0; i < 8; ++i) {
        const DerivedLightT<double>& a = d.lights[i];
        DerivedLightT<float>& b = f.lights[i];
        cast(b.position, a.position);
        cast(b.direction, a.direction);
        cast(b.halfVector, a.halfVector);
        b.k0 = static_cast<float>(a.k0);
        b.k1 = static_cast<float>(a.k1);
        b.k2 = static_cast<float>(a.k2);
        cast(b.spotDirection, a.spotDirection);
        b.cosCutoff = static_cast<float>(a.cosCutoff);
        b.spotExponent = static_cast<float>(a.spotExponent);
        cast(b.ambient, a.ambient);
        cast(b.diffuse, a.diffuse);
        cast(b.specular, a.specular);
        b.ambientFolded = a.ambientFolded;
    }
    cast(f.base, d.base);
    cast(f.unlitBase, d.unlitBase);
    cast(f.emission, d.emission);
    cast(f.ambient, d.ambient);
    cast(f.diffuse, d.diffuse);
    cast(f.specular, d.specular);
    cast(f.sceneAmbient, d.sceneAmbient);
    cast(f.alpha, d.alpha);
    cast(f.shininess, d.shininess);
    return f;
}

}  // namespace glshim::validate
