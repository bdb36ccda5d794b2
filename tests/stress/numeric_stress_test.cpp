// Issue 7.1: legal but extreme inputs and NaN/Inf through every lighting path and precision: finite, in [0,1], within the kernels' bounds of the double transcription (spec notes §1-§3, §7, §10).
#include <GL/gl.h>
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <string>

#include "stress/stress_cases.hpp"

namespace glshim::test::stress {
namespace {

class NumericStress : public ::testing::TestWithParam<Case> {};

TEST_P(NumericStress, FiniteInUnitRangeAndWithinBoundsOnEveryPath) {
    const Case& c = GetParam();
    const Reference reference = evaluateReference(c.scene);
    for (Path p : kPaths)
        for (const char* precision : kPrecisions) {
            if (!pathTakes(precision, p)) continue;
            Outputs out;
            if (const auto r = lightScene(c.scene, p, precision, out); !r) {
                ADD_FAILURE() << c.name << ": " << r.message();
                continue;
            }
            checkOutputs(c, p, precision, out, reference);
        }
}

INSTANTIATE_TEST_SUITE_P(Issue7, NumericStress, ::testing::ValuesIn(allCases()),
                         [](const ::testing::TestParamInfo<Case>& p) { return p.param.name; });

// ---- Random scenes pushed to extreme magnitudes, some with a non-finite value ---------------

using scene::detail::Rng;

double powerOfTen(Rng& r, int lo, int hi) { return std::pow(10.0, lo + r.below(hi - lo + 1)); }

void scale(float* p, size_t n, size_t stride, double k) {
    for (size_t i = 0; i < n; ++i) p[i * stride] = static_cast<float>(p[i * stride] * k);
}

bool anyNegative(const float* p, size_t n) {
    for (size_t i = 0; i < n; ++i)
        if (p[i] < 0.0f) return true;
    return false;
}

// True if a color anywhere is negative: then ±∞ terms may cancel and only the range is checked.
bool hasNegativeColor(const Scene& s) {
    for (const scene::Light& L : s.lights)
        if (L.enabled && (anyNegative(L.ambient, 4) || anyNegative(L.diffuse, 4) || anyNegative(L.specular, 4)))
            return true;
    for (const scene::Material* m : {&s.front, &s.back})
        if (anyNegative(m->ambient, 4) || anyNegative(m->diffuse, 4) || anyNegative(m->specular, 4) ||
            anyNegative(m->emission, 4))
            return true;
    return anyNegative(s.modelAmbient, 4) || anyNegative(s.currentColor, 4) ||
           anyNegative(s.colors.data(), s.colors.size());
}

// Rescales parts of a random scene by powers of ten (denormal to 1e30) and, sometimes, puts one
// non-finite value GL accepts into it. Returns true if it did the latter.
bool extremize(Scene& s, Rng& r) {
    const size_t nv = static_cast<size_t>(s.vertexCount());
    if (r.chance(0.5)) {
        const double k = powerOfTen(r, -45, 30);
        for (size_t c = 0; c < 3; ++c) scale(&s.positions[c], nv, 4, k);
    }
    if (r.chance(0.3)) scale(&s.positions[3 + 4 * static_cast<size_t>(r.below(static_cast<int>(nv)))], 1, 1,
                             powerOfTen(r, -44, 0));
    if (r.chance(0.4)) scale(s.normals.data(), s.normals.size(), 1, powerOfTen(r, -40, 30));
    if (r.chance(0.3)) scale(s.lights[r.below(8)].position, 3, 1, powerOfTen(r, -30, 30));
    if (r.chance(0.2)) s.lights[r.below(8)].position[3] = static_cast<float>(powerOfTen(r, -40, -10));
    if (r.chance(0.3)) {
        scene::Light& L = s.lights[r.below(8)];
        float* colors[3] = {L.ambient, L.diffuse, L.specular};
        scale(colors[r.below(3)], 4, 1, powerOfTen(r, -30, 30));
    }
    if (r.chance(0.3)) {
        scene::Material& m = r.chance(0.5) ? s.front : s.back;
        float* colors[4] = {m.ambient, m.diffuse, m.specular, m.emission};
        scale(colors[r.below(4)], 4, 1, powerOfTen(r, -30, 30));
    }
    if (r.chance(0.2)) {
        const double k = powerOfTen(r, -20, 20);
        for (size_t col = 0; col < 3; ++col) scale(&s.modelview[col * 4], 3, 1, k);
    }
    if (r.chance(0.2)) {
        scene::Light& L = s.lights[r.below(8)];
        L.constant = static_cast<float>(L.constant * powerOfTen(r, -45, 0));
        L.linear = static_cast<float>(L.linear * powerOfTen(r, -30, 10));
    }
    if (!r.chance(0.25)) return false;
    const double specials[3] = {kNaN, kInf, -kInf};
    const double v = specials[r.below(3)];
    const auto f = static_cast<float>(v);
    scene::Light& L = s.lights[r.below(8)];
    const size_t vi = static_cast<size_t>(r.below(static_cast<int>(nv)));
    switch (r.below(12)) {
        case 0: L.ambient[r.below(4)] = f; break;
        case 1: L.diffuse[r.below(4)] = f; break;
        case 2: L.position[r.below(4)] = f; break;
        case 3: L.spotDirection[r.below(3)] = f; break;
        case 4:
            if (std::isnan(v)) L.spotCutoff = f;
            else L.quadratic = std::fabs(f);
            break;
        case 5: s.front.specular[r.below(4)] = f; break;
        case 6: s.back.emission[r.below(4)] = f; break;
        case 7: s.modelAmbient[r.below(4)] = f; break;
        case 8: s.positions[vi * 4 + static_cast<size_t>(r.below(4))] = f; break;
        case 9: s.normals[vi * 3 + static_cast<size_t>(r.below(3))] = f; break;
        case 10: s.modelview[r.below(16)] = f; break;
        default:
            if (std::isnan(v)) s.front.shininess = f;
            else s.currentColor[r.below(4)] = f;
            break;
    }
    return true;
}

TEST(NumericStressRandom, ExtremeScenesStayFiniteInUnitRangeAndMatchWhereWellDefined) {
    constexpr uint32_t kScenes = 300;
    long compared = 0;
    for (uint32_t seed = 1; seed <= kScenes; ++seed) {
        Rng r(seed * 7919u + 17u);
        scene::Options opt;
        opt.vertices = 8;
        Case c{"random scene " + std::to_string(seed), scene::randomScene(seed, opt), {}, false, {}, true};
        const bool nonFinite = extremize(c.scene, r);
        c.rangeOnly = nonFinite || hasNegativeColor(c.scene);
        const Reference reference = evaluateReference(c.scene);
        if (reference.wellDefined && !c.rangeOnly) ++compared;
        for (Path p : {Path::LightVertices, Path::Immediate})
            for (const char* precision : kPrecisions) {
                if (!pathTakes(precision, p)) continue;
                Outputs out;
                ASSERT_TRUE(lightScene(c.scene, p, precision, out)) << c.name;
                checkOutputs(c, p, precision, out, reference);
            }
        if (HasFailure()) break;  // one scene's report is enough to debug
    }
    // The comparison must not quietly degrade into range checks only.
    EXPECT_GT(compared, static_cast<long>(kScenes / 4));
}

}  // namespace
}  // namespace glshim::test::stress
