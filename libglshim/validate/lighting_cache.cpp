// The derivation cache and the choice of lanes for a key (GL 2.1 §2.14.1; the error bounds of spec notes §10).
#include "validate/lighting_cache.hpp"

namespace glshim::validate {

namespace {

// Exact mode in float lanes (true sqrt and division, Highway's float log/exp): which keys.
// A power x^e carries the float error δ ≈ 1e-7 of its base as e·δ: up to kMaxFloatExponent the
// worst stays well inside the exact bound (1e-5); higher powers take double lanes.
constexpr double kMaxFloatExponent = 32.0;
bool floatExactKey(const DerivedLighting& g) {
    const LightingKey& key = g.key;
    bool specular = false;
    for (int l = 0; l < key.lightCount; ++l) {
        const LightKey& lk = key.lights[l];
        specular = specular || lk.specularActive;
        // Float turns 1/denormal into ∞ where double does not (the fast criterion of derive.cpp).
        if (!lk.attenuationTrivial && !(g.lights[l].k0 >= 1e-30)) return false;
        if (lk.kind == static_cast<std::uint8_t>(LightKind::Spot) && !lk.spotExponentZero &&
            !(g.lights[l].spotExponent <= kMaxFloatExponent))
            return false;
    }
    const int sides = key.twoSided ? 2 : 1;
    for (int s = 0; s < sides; ++s)
        if (specular && !(g.shininess[s] <= kMaxFloatExponent)) return false;
    return true;
}

}  // namespace

bool LightingCache::prepare(const LightingInputs& in, bool hasColor, Precision p) {
    const bool usesColor = in.lighting->colorMaterialEnabled && !hasColor;
    if (cached_ && in.lightingGeneration != 0 && in.lightingGeneration == lightingGeneration_ &&
        in.modelviewGeneration != 0 && in.modelviewGeneration == modelviewGeneration_ && p == precision_ &&
        hasColor == hasColor_ && in.normalizeEnabled == normalize_ && in.rescaleNormalEnabled == rescale_ &&
        (!usesColor || state::sameBits(in.currentColor, currentColor_)))
        return valid_;
    cached_ = true;
    ++derivations_;
    lightingGeneration_ = in.lightingGeneration;
    modelviewGeneration_ = in.modelviewGeneration;
    precision_ = p;
    hasColor_ = hasColor;
    lighting_ = *in.lighting;
    normalize_ = in.normalizeEnabled;
    rescale_ = in.rescaleNormalEnabled;
    modelview_ = in.modelview;
    currentColor_ = in.currentColor;
    valid_ = deriveLighting(in, hasColor, p == Precision::Fast, exact_);
    floatLanes_ = false;
    effective_ = Precision::Exact;
    if (valid_) {
        // An infinite attenuation turns float underflow (x^e → 0 where double keeps a tiny value)
        // into a saturated color: those keys take double lanes in either mode.
        // Without GL_NORMALIZE a normal of any length can push the terms far outside [0,1],
        // where float cancellation between large terms breaks the bounds: double lanes as well.
        bool saturating = exact_.key.normalMode != static_cast<std::uint8_t>(NormalMode::Normalize);
        for (int l = 0; l < exact_.key.lightCount; ++l) saturating = saturating || exact_.key.lights[l].attenuationMayBeInfinite;
        if (saturating) {
            if (p == Precision::Fast) valid_ = deriveLighting(in, hasColor, false, exact_);
        } else {
            fast_ = toFloat(exact_);
            effective_ = p;
            floatLanes_ = p == Precision::Exact && floatExactKey(exact_);
        }
    }
    keyHash_ = valid_ ? (exact_.key.hash() | 1u) : 0;
    return valid_;
}

LightingInputs LightingCache::inputs() const {
    LightingInputs in;
    in.lighting = &lighting_;
    in.normalizeEnabled = normalize_;
    in.rescaleNormalEnabled = rescale_;
    in.modelview = modelview_;
    in.currentColor = currentColor_;
    return in;
}

}  // namespace glshim::validate
