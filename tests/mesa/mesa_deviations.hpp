// Mesa 22.3 llvmpipe lighting deviations by name, and the scene classifier that excludes them (spec notes §10).
#pragma once

#include <GL/gl.h>

#include <array>
#include <cmath>
#include <optional>
#include <string>
#include <vector>

#include "common/random_scene.hpp"

namespace glshim::test::mesa {

// Every name mesaDeviation() can return. Each has a probe in the oracle (--deviation NAME) and
// a pinned test MesaDeviation_<Name> in mesa_deviations_test.cpp that shows Mesa deviating and
// glshim giving the spec value. Where the spec decides, the spec is right (spec notes §10).
//
// ShininessZeroAttenuatedLight (spec notes §10 "Shininess 0 with several lights of different
//   kinds"; root cause found in ffvertex_prog.c): when the shininess of every lit face is 0,
//   Mesa's fixed-function vertex program replicates n.VP into all four channels of the LIT
//   source, which is harmless on its "degenerate LIT" path. A light that needs attenuation (spot
//   cutoff != 180, or a positional light with attenuation != (1,0,0)) goes through the real LIT,
//   whose exponent is then n.VP: its specular becomes (n.VP)^(n.VP) instead of f_i (0^0 = 1,
//   spec notes §1.7).
// ShininessZeroOneSideTwoSide (new): two-sided lighting with exactly one face's shininess 0.
//   The program is then built for non-zero shininess and the zero side evaluates pow(n.h, 0)
//   as exp2(0 * log2(n.h)); llvmpipe gives 0 for n.h <= 0, so that side loses the specular the
//   spec gives wherever n.VP > 0 (spec notes §1.7: 0^0 = 1).
// SpecularPowerOverflow (new): without NORMALIZE an eye normal longer than 1 makes n.h > 1,
//   and (n.h)^shininess overflows float to +Inf; Mesa multiplies it by a zero factor (spot 0
//   outside the cone, or a zero light x material specular channel), gets NaN, and llvmpipe's
//   clamp turns NaN into 1. The spec's term is 0 there (eq. 2.5: spot = 0).
// ColorMaterialEnableAfterMaterial (new): glEnable(GL_COLOR_MATERIAL) must copy the current
//   color into the tracked properties (spec notes §3, GL 2.1 §2.14.3). Mesa keeps a glMaterial
//   value of a tracked property that is still pending in its vertex-buffer module (nothing has
//   flushed it, e.g. no glGet since): the stale material is used for lighting and returned by
//   glGetMaterial until the next glColor. applyScene() sets every material and then enables
//   tracking, so a scene without per-vertex colors always hits this.
// ColorMaterialBackOnlyTwoSide (spec notes §10): glColorMaterial(GL_BACK, ...) with two-sided
//   lighting and a glColor per vertex: Mesa's back color saturates G and B
//   (spec (138,163,189), Mesa (138,255,255) for color (0.5,0.6,0.7) and one light).
//
// Not scene-level (API deviations, pinned too): ScalarSetterVectorPname, PopAttribMaterial-
// WithLightChange, GetLightivTruncates.
inline const std::vector<std::string>& sceneDeviationNames() {
    static const std::vector<std::string> kNames = {
        "ShininessZeroAttenuatedLight", "ShininessZeroOneSideTwoSide", "SpecularPowerOverflow",
        "ColorMaterialEnableAfterMaterial", "ColorMaterialBackOnlyTwoSide",
    };
    return kNames;
}

inline const std::vector<std::string>& apiDeviationNames() {
    static const std::vector<std::string> kNames = {
        "ScalarSetterVectorPname", "PopAttribMaterialWithLightChange", "GetLightivTruncates",
    };
    return kNames;
}

namespace detail {

// Eye w of an enabled light's position (lightModelview is in effect when it is set).
inline double lightEyeW(const scene::Scene& s, const scene::Light& l) {
    double w = 0.0;
    for (int c = 0; c < 4; ++c) w += static_cast<double>(s.lightModelview[c * 4 + 3]) * l.position[c];
    return w;
}

// The longest eye-space normal the scene lights with, after the modelview's inverse transpose
// and RESCALE_NORMAL (spec notes §2.3); NORMALIZE makes every normal unit length.
inline double longestEyeNormal(const scene::Scene& s) {
    if (s.normalize) return 1.0;
    scene::detail::Mat4 m;
    for (int i = 0; i < 16; ++i) m.m[static_cast<std::size_t>(i)] = s.modelview[i];
    scene::detail::Mat4 inv;
    if (!scene::detail::invert(m, inv)) inv = scene::detail::identity();
    double rescale = 1.0;
    if (s.rescaleNormal) {
        const double q = inv.m[2] * inv.m[2] + inv.m[6] * inv.m[6] + inv.m[10] * inv.m[10];
        if (q > 0.0) rescale = 1.0 / std::sqrt(q);
    }
    double longest = 0.0;
    for (int i = 0; i < s.vertexCount(); ++i) {
        const float* n = &s.normals[static_cast<std::size_t>(i) * 3];
        double len2 = 0.0;
        for (int c = 0; c < 3; ++c) {
            // Row vector times M^-1: column c of the inverse.
            const double e = n[0] * inv.m[static_cast<std::size_t>(c * 4)] +
                             n[1] * inv.m[static_cast<std::size_t>(c * 4 + 1)] +
                             n[2] * inv.m[static_cast<std::size_t>(c * 4 + 2)];
            len2 += e * e * rescale * rescale;
        }
        longest = std::fmax(longest, std::sqrt(len2));
    }
    return longest;
}

}  // namespace detail

// The name of the Mesa deviation that can make Mesa's colors for this scene differ from the
// spec's, or nullopt if Mesa is expected to agree within the comparison tolerance. Scenes are
// classified from their state only (not from Mesa's output), so an exclusion never hides a
// glshim error outside the deviation's conditions.
inline std::optional<std::string> mesaDeviation(const scene::Scene& s) {
    if (!s.lighting) return std::nullopt;

    bool attenuatedLight = false;
    for (const scene::Light& l : s.lights) {
        if (!l.enabled) continue;
        const bool positional = detail::lightEyeW(s, l) != 0.0;
        const bool trivialAttenuation = l.constant == 1.0f && l.linear == 0.0f && l.quadratic == 0.0f;
        if (l.spotCutoff != 180.0f || (positional && !trivialAttenuation)) attenuatedLight = true;
    }
    const bool frontZero = s.front.shininess == 0.0f;
    const bool backZero = s.back.shininess == 0.0f;
    if (frontZero && (!s.twoSide || backZero) && attenuatedLight) return "ShininessZeroAttenuatedLight";
    if (s.twoSide && frontZero != backZero) return "ShininessZeroOneSideTwoSide";

    const double shininess = std::fmax(s.front.shininess, s.twoSide ? s.back.shininess : 0.0f);
    const double longest = detail::longestEyeNormal(s);
    // 2^126 leaves a margin below FLT_MAX (2^128) for n.h computed in float.
    if (longest > 1.0 && shininess * std::log2(longest) >= 126.0) return "SpecularPowerOverflow";

    if (s.colorMaterial && s.colors.empty()) return "ColorMaterialEnableAfterMaterial";
    if (s.colorMaterial && s.twoSide && s.colorMaterialFace == GL_BACK && !s.colors.empty()) {
        return "ColorMaterialBackOnlyTwoSide";
    }
    return std::nullopt;
}

}  // namespace glshim::test::mesa
