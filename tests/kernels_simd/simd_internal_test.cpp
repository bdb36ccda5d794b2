// The SIMD kernels called directly: LightingKey derivation, kernel vs the scalar reference (the oracle), threads identical to one thread.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <vector>

#include "hwy/targets.h"
#include "kernels/reference.hpp"
#include "kernels/simd.hpp"
#include "validate/derived_lighting.hpp"

namespace glshim::test {
namespace {

using kernels::Precision;

state::LightingGroup fourLights() {
    state::LightingGroup g;
    g.lightingEnabled = true;
    g.lightEnabled[0] = true;  // directional, default
    g.lightEnabled[2] = true;
    g.lights[2].diffuse = {0.5f, 0.4f, 0.3f, 1.0f};
    g.lights[2].specular = {1.0f, 1.0f, 1.0f, 1.0f};
    g.lights[2].position = {1.0f, 2.0f, 3.0f, 1.0f};
    g.lights[2].linearAttenuation = 0.25f;
    g.lightEnabled[5] = true;  // spot
    g.lights[5].diffuse = {0.2f, 0.9f, 0.3f, 1.0f};
    g.lights[5].ambient = {0.1f, 0.1f, 0.1f, 1.0f};
    g.lights[5].position = {-1.0f, 0.5f, 2.0f, 1.0f};
    g.lights[5].spotDirection = {0.3f, -0.2f, -1.0f};
    g.lights[5].spotCutoff = 40.0f;
    g.lights[5].spotExponent = 12.0f;
    g.lightEnabled[7] = true;  // enabled but dark: every color 0
    g.lights[7].specular = {0.0f, 0.0f, 0.0f, 1.0f};
    g.material[0].specular = {0.6f, 0.6f, 0.6f, 1.0f};
    g.material[0].shininess = 30.0f;
    g.material[1] = g.material[0];
    g.material[1].diffuse = {0.1f, 0.7f, 0.2f, 0.5f};
    g.twoSide = true;
    g.localViewer = true;
    g.colorControl = GL_SEPARATE_SPECULAR_COLOR;
    return g;
}

struct Data {
    std::vector<float> pos, nrm, col;
    explicit Data(std::size_t n) : pos(n * 4), nrm(n * 3), col(n * 4) {
        for (std::size_t i = 0; i < n; ++i) {
            const double t = static_cast<double>(i);
            pos[i * 4 + 0] = static_cast<float>(std::sin(t * 0.37) * 3.0);
            pos[i * 4 + 1] = static_cast<float>(std::cos(t * 0.11) * 2.0);
            pos[i * 4 + 2] = static_cast<float>(-2.0 - std::sin(t * 0.07));
            pos[i * 4 + 3] = 1.0f;
            nrm[i * 3 + 0] = static_cast<float>(std::sin(t * 0.5));
            nrm[i * 3 + 1] = static_cast<float>(std::cos(t * 0.3));
            nrm[i * 3 + 2] = static_cast<float>(0.5 + std::sin(t * 0.2));
            for (int k = 0; k < 4; ++k) col[i * 4 + static_cast<std::size_t>(k)] = static_cast<float>(0.5 + 0.5 * std::sin(t + k));
        }
    }
};

kernels::ReferenceInputs inputs(const state::LightingGroup& g) {
    kernels::ReferenceInputs in;
    in.lighting = &g;
    in.normalizeEnabled = true;
    in.modelview = glm::mat4(1.0f);
    in.modelview[3] = glm::vec4(0.5f, -0.25f, -1.0f, 1.0f);
    return in;
}

TEST(LightingKey, DarkAndDisabledLightsAreDropped) {
    const state::LightingGroup g = fourLights();
    validate::DerivedLighting d;
    ASSERT_TRUE(validate::deriveLighting(inputs(g), false, false, d));
    EXPECT_EQ(d.key.lightCount, 3);  // lights 0, 2, 5; 7 is dark, the rest disabled
    EXPECT_EQ(d.key.lights[0].kind, static_cast<std::uint8_t>(validate::LightKind::Directional));
    EXPECT_EQ(d.key.lights[1].kind, static_cast<std::uint8_t>(validate::LightKind::Point));
    EXPECT_FALSE(d.key.lights[1].attenuationTrivial);
    EXPECT_EQ(d.key.lights[2].kind, static_cast<std::uint8_t>(validate::LightKind::Spot));
    EXPECT_TRUE(d.key.twoSided && d.key.localViewer && d.key.separateSpecular && d.key.needEyePosition);
    EXPECT_TRUE(d.lights[0].ambientFolded);
    // LIGHT0's specular product with the material specular is non-zero: specular active.
    EXPECT_TRUE(d.key.lights[0].specularActive);
}

TEST(LightingKey, ZeroSpecularProductSkipsThePower) {
    state::LightingGroup g = fourLights();
    g.material[0].specular = g.material[1].specular = {0, 0, 0, 1};
    validate::DerivedLighting d;
    ASSERT_TRUE(validate::deriveLighting(inputs(g), false, false, d));
    for (int l = 0; l < d.key.lightCount; ++l) EXPECT_FALSE(d.key.lights[l].specularActive);
}

TEST(LightingKey, NonFiniteParametersGoToTheReference) {
    state::LightingGroup g = fourLights();
    g.lights[2].diffuse.x = NAN;
    validate::DerivedLighting d;
    EXPECT_FALSE(validate::deriveLighting(inputs(g), false, false, d));
    g = fourLights();
    g.lightingEnabled = false;
    EXPECT_FALSE(validate::deriveLighting(inputs(g), false, false, d));
}

void lightBoth(const state::LightingGroup& g, bool colorMaterial, std::size_t n, Precision p, unsigned threads,
               std::vector<float> (&kout)[4], std::vector<float> (&rout)[4]) {
    Data data(n);
    state::LightingGroup gg = g;
    gg.colorMaterialEnabled = colorMaterial;
    const kernels::ReferenceInputs in = inputs(gg);
    const auto batch = kernels::VertexBatch::packed(n, data.pos.data(), data.nrm.data(), data.col.data());
    for (auto& o : kout) o.assign(n * 4, -1.0f);
    for (auto& o : rout) o.assign(n * 4, -1.0f);
    kernels::PreparedLighting prep;
    ASSERT_TRUE(prep.prepare(in, true, p));
    prep.light(batch, kernels::LitColors::packed(kout[0].data(), kout[1].data(), kout[2].data(), kout[3].data()), threads);
    kernels::lightReference(in, batch, kernels::LitColors::packed(rout[0].data(), rout[1].data(), rout[2].data(), rout[3].data()));
}

double worst(const std::vector<float>& a, const std::vector<float>& b) {
    double w = 0.0;
    for (std::size_t i = 0; i < a.size(); ++i) w = std::fmax(w, std::fabs(double(a[i]) - double(b[i])));
    return w;
}

double worst(const std::vector<float> (&a)[4], const std::vector<float> (&b)[4]) {
    double w = 0.0;
    for (int o = 0; o < 4; ++o) w = std::fmax(w, worst(a[o], b[o]));
    return w;
}

// The viewer's position enters only the half vector: without a specular term a local viewer
// keys as the infinite one, so no vertex computes its direction to the eye.
TEST(LightingKey, LocalViewerWithoutSpecularIsTheInfiniteViewer) {
    state::LightingGroup g = fourLights();
    g.material[0].specular = g.material[1].specular = {0, 0, 0, 1};
    validate::DerivedLighting d;
    ASSERT_TRUE(validate::deriveLighting(inputs(g), false, false, d));
    EXPECT_FALSE(d.key.localViewer);
    EXPECT_TRUE(d.key.needEyePosition);  // for the point and the spot light
    g.lightEnabled[2] = g.lightEnabled[5] = false;  // only the directional light left
    ASSERT_TRUE(validate::deriveLighting(inputs(g), false, false, d));
    EXPECT_FALSE(d.key.localViewer);
    EXPECT_FALSE(d.key.needEyePosition);
    g.material[0].specular = {0.5f, 0.5f, 0.5f, 1};  // a specular term: the local viewer counts
    ASSERT_TRUE(validate::deriveLighting(inputs(g), false, false, d));
    EXPECT_TRUE(d.key.localViewer && d.key.needEyePosition);
    for (Precision p : {Precision::Exact, Precision::Fast}) {
        g = fourLights();
        g.material[0].specular = g.material[1].specular = {0, 0, 0, 1};
        std::vector<float> k[4], r[4];
        lightBoth(g, false, 1001, p, 1, k, r);
        EXPECT_LE(worst(k, r), p == Precision::Exact ? 1e-5 : 1e-3);
    }
}

TEST(SimdKernel, MatchesTheReferenceWithAndWithoutColorMaterial) {
    for (bool cm : {false, true})
        for (Precision p : {Precision::Exact, Precision::Fast}) {
            std::vector<float> k[4], r[4];
            lightBoth(fourLights(), cm, 3001, p, 1, k, r);
            EXPECT_LE(worst(k, r), p == Precision::Exact ? 1e-5 : 1e-3) << "color material " << cm;
        }
}

state::LightingGroup oneLight(bool positional, bool spot, bool twoSided) {
    state::LightingGroup g;
    g.lightingEnabled = true;
    g.lightEnabled[3] = true;
    g.lights[3].diffuse = {0.7f, 0.6f, 0.5f, 1.0f};
    g.lights[3].ambient = {0.1f, 0.1f, 0.1f, 1.0f};
    g.lights[3].specular = {1.0f, 0.9f, 0.8f, 1.0f};
    g.lights[3].position = positional ? glm::vec4(0.5f, 1.0f, 1.5f, 1.0f) : glm::vec4(0.3f, 0.5f, 1.0f, 0.0f);
    if (positional) g.lights[3].quadraticAttenuation = 0.05f;
    if (spot) {
        g.lights[3].spotDirection = {-0.2f, -0.3f, -1.0f};
        g.lights[3].spotCutoff = 60.0f;
        g.lights[3].spotExponent = 5.0f;
    }
    g.material[0].specular = {0.6f, 0.6f, 0.6f, 1.0f};
    g.material[0].shininess = 20.0f;
    g.material[1] = g.material[0];
    g.twoSide = twoSided;
    return g;
}

// Each kind of key takes its own compiled code: one-sided keys with one light have a path per
// kind, with no loop over lights; the others loop, with the sides fixed at compile time.
TEST(KernelShape, OneLightHasItsOwnPath) {
    using kernels::KernelShape;
    struct Want {
        state::LightingGroup g;
        KernelShape shape;
    };
    state::LightingGroup dark = oneLight(false, false, false);
    dark.lights[3].ambient = dark.lights[3].diffuse = dark.lights[3].specular = {0, 0, 0, 1};
    const Want cases[] = {{oneLight(false, false, false), KernelShape::OneDirectional},
                          {oneLight(true, false, false), KernelShape::OnePositional},
                          {oneLight(true, true, false), KernelShape::OnePositional},
                          {oneLight(true, true, true), KernelShape::TwoSidedLights},
                          {fourLights(), KernelShape::TwoSidedLights},
                          {dark, KernelShape::OneSidedLights}};
    for (const Want& w : cases) {
        kernels::PreparedLighting prep;
        ASSERT_TRUE(prep.prepare(inputs(w.g), false, Precision::Exact));
        EXPECT_EQ(prep.shape(), w.shape) << "lights " << int(prep.key().lightCount);
    }
    state::LightingGroup two = fourLights();
    two.twoSide = false;
    kernels::PreparedLighting prep;
    ASSERT_TRUE(prep.prepare(inputs(two), false, Precision::Exact));
    EXPECT_EQ(prep.shape(), KernelShape::OneSidedLights);
}

// Every shape, with and without color material, at integer exponents (repeated squaring, up to
// and past the float-lane limit of 32) and at non-integer ones, against the scalar reference. Two
// sides with one shininess share one power per vertex; with two shininesses each side has its own.
TEST(SimdKernel, EveryShapeAndExponentMatchesTheReference) {
    const float exponents[] = {1.0f, 2.0f, 3.0f, 7.0f, 16.0f, 31.0f, 32.0f, 33.0f, 64.0f, 127.0f, 128.0f, 0.5f, 12.25f};
    for (int kind = 0; kind < 4; ++kind)
        for (float e : exponents)
            for (bool cm : {false, true})
                for (Precision p : {Precision::Exact, Precision::Fast}) {
                    state::LightingGroup g = kind < 3 ? oneLight(kind >= 1, kind == 2, false) : fourLights();
                    for (auto& m : g.material) m.shininess = e;
                    for (auto& L : g.lights)
                        if (L.spotCutoff != 180.0f) L.spotExponent = e;
                    for (bool twoSided : {false, true}) {
                        g.twoSide = twoSided;
                        for (bool sameShininess : {true, false}) {
                            if (!sameShininess && !twoSided) continue;
                            g.material[1].shininess = sameShininess ? e : std::fmin(128.0f, e * 2.0f + 1.0f);
                            std::vector<float> k[4], r[4];
                            lightBoth(g, cm, 1001, p, 1, k, r);
                            EXPECT_LE(worst(k, r), p == Precision::Exact ? 1e-5 : 1e-3)
                                << "kind " << kind << " exponent " << e << " color material " << cm << " two-sided "
                                << twoSided << " same shininess " << sameShininess;
                        }
                    }
                }
}

// Two-sided lights whose products are the same on both sides (GL_FRONT_AND_BACK materials) take
// one diffuse and specular factor per vertex, masked per side; where a light's specular or
// ambient product is gray (equal in r, g and b) it goes to one sum for the three channels. Gray
// and colored lights in one draw, normals facing both sides, on every target.
TEST(SimdKernel, GrayAndColoredProductsOfTwoSidedLightsMatchTheReference) {
    state::LightingGroup g;
    g.lightingEnabled = true;
    for (int l = 0; l < 6; ++l) {
        const float a = static_cast<float>(l) * 1.1f;
        state::Light& L = g.lights[l];
        g.lightEnabled[l] = true;
        L.position = {2.0f * std::cos(a), 2.0f * std::sin(a), -1.5f, 1.0f};
        L.diffuse = {0.5f, 0.3f + 0.1f * static_cast<float>(l), 0.2f, 1.0f};
        const bool gray = l % 3 != 2;  // lights 2 and 5 colored, the rest gray
        L.specular = gray ? glm::vec4(0.7f, 0.7f, 0.7f, 1.0f) : glm::vec4(0.9f, 0.5f, 0.2f, 1.0f);
        L.ambient = gray ? glm::vec4(0.15f, 0.15f, 0.15f, 1.0f) : glm::vec4(0.2f, 0.1f, 0.05f, 1.0f);
        L.linearAttenuation = 0.1f;
        if (l % 2 == 0) {  // spots, and attenuated points between them
            L.spotDirection = {-std::cos(a), -std::sin(a), -0.5f};
            L.spotCutoff = 70.0f;
            L.spotExponent = 4.0f;
        }
    }
    g.material[0].ambient = {0.3f, 0.3f, 0.3f, 1.0f};
    g.material[0].specular = {0.8f, 0.8f, 0.8f, 1.0f};
    g.material[1] = g.material[0];
    g.twoSide = true;
    for (bool localViewer : {true, false})
        for (float shininess : {16.0f, 17.0f})  // the squared cosine, and n·ĥ itself
            for (int grayLights : {0, 1, 2}) {  // every light as above, then all gray, then only colored
                state::LightingGroup gg = g;
                gg.localViewer = localViewer;
                for (auto& m : gg.material) m.shininess = shininess;
                for (int l = 0; l < 6; ++l)
                    if ((grayLights == 1 && l % 3 == 2) || (grayLights == 2 && l % 3 != 2)) gg.lightEnabled[l] = false;
                for (std::int64_t tg = kernels::compiledTargets(); tg; tg &= tg - 1) {
                    kernels::forceTargets(tg & -tg);
                    for (Precision p : {Precision::Exact, Precision::Fast}) {
                        std::vector<float> k[4], r[4];
                        lightBoth(gg, false, 1001, p, 1, k, r);
                        // Both sides lit somewhere: the back colors differ from the front ones.
                        std::size_t differ = 0;
                        for (std::size_t i = 0; i < r[0].size(); ++i) differ += r[0][i] != r[2][i] ? 1u : 0u;
                        EXPECT_GT(differ, r[0].size() / 4);
                        EXPECT_LE(worst(k, r), p == Precision::Exact ? 1e-5 : 1e-3)
                            << hwy::TargetName(tg & -tg) << " local viewer " << localViewer << " shininess " << shininess
                            << " lights " << grayLights << " precision " << static_cast<int>(p);
                    }
                }
                kernels::forceTargets(0);
            }
}

// A half vector so short that |h|² is subnormal in float (the light almost straight behind the
// vertex as the viewer sees it, the normal across): ĥ still has a direction, and n·ĥ = 1 here.
// The estimates of 1/x and 1/√x overflow there: the odd-shininess path (n·h/|h|) and the
// even one ((n·h)²/|h|²) must both fall back to exact arithmetic. The case needs the kernel's VP
// to be exactly (t, 0, −1): a target whose 1/√16 is one ulp off (the 12-bit estimate and one
// Newton step of AVX2 and SSE4) makes h 6e-8 long and n·ĥ ≈ 0, an ill-conditioned case the spec
// leaves open. So the test first lights the same vertex with a diffuse term only, and checks the
// half vector on the targets whose n·VP comes out as exactly 1.
TEST(SimdKernel, SubnormalHalfVectorKeepsItsDirection) {
    const float t = std::ldexp(1.0f, -66);  // VP = (t, 0, −1), h = (t, 0, 0), |h|² = 2^-132
    const std::size_t n = 37;               // whole vectors and a tail
    std::vector<float> pos, across, facing;
    for (std::size_t i = 0; i < n; ++i) {
        pos.insert(pos.end(), {0.0f, 0.0f, -2.0f, 1.0f});
        across.insert(across.end(), {1.0f, 0.0f, 0.0f});
        facing.insert(facing.end(), {0.0f, 0.0f, -1.0f});
    }
    state::LightingGroup g;
    g.lightingEnabled = true;
    g.lightEnabled[1] = true;
    g.lights[1].position = {4.0f * t, 0.0f, -6.0f, 1.0f};  // L − V = (4t, 0, −4): exact in float
    kernels::ReferenceInputs in;
    in.lighting = &g;
    in.normalizeEnabled = true;
    in.modelview = glm::mat4(1.0f);
    // The front primary colors of the kernel (k) and of the reference (r).
    auto light = [&](const std::vector<float>& normals, Precision p, std::vector<float>& k, std::vector<float>& r) {
        const auto batch = kernels::VertexBatch::packed(n, pos.data(), normals.data(), nullptr);
        std::vector<float> out[8];
        for (auto& o : out) o.assign(n * 4, -1.0f);
        kernels::PreparedLighting prep;
        EXPECT_TRUE(prep.prepare(in, false, p));
        prep.light(batch, kernels::LitColors::packed(out[0].data(), out[1].data(), out[2].data(), out[3].data()), 1);
        kernels::lightReference(in, batch, kernels::LitColors::packed(out[4].data(), out[5].data(), out[6].data(), out[7].data()));
        k = out[0];
        r = out[4];
    };
    int reachable = 0;
    for (std::int64_t tg = kernels::compiledTargets(); tg; tg &= tg - 1) {
        kernels::forceTargets(tg & -tg);
        for (Precision p : {Precision::Exact, Precision::Fast}) {
            // Diffuse only, the normal toward the light: 0.5 · n·VP is exactly 0.5 where VP is exact.
            g.modelAmbient = {0, 0, 0, 1};
            g.lights[1].diffuse = {0.5f, 0.5f, 0.5f, 1};
            g.lights[1].specular = {0, 0, 0, 1};
            g.material[0] = state::Material{};
            g.material[0].ambient = {0, 0, 0, 1};
            g.material[0].diffuse = {1, 1, 1, 1};
            g.material[1] = g.material[0];
            g.twoSide = false;
            std::vector<float> k, r;
            light(facing, p, k, r);
            ASSERT_EQ(r[0], 0.5f);
            if (k[0] != 0.5f) continue;
            ++reachable;
            // The highlight alone: specular 0.6, n·ĥ = 1 (scene ambient 0.2 × 0.2 beside it).
            g.modelAmbient = {0.2f, 0.2f, 0.2f, 1};
            g.lights[1].diffuse = {0, 0, 0, 1};
            g.lights[1].specular = {1, 1, 1, 1};
            g.material[0] = state::Material{};
            g.material[0].specular = {0.6f, 0.6f, 0.6f, 1};
            g.material[1] = g.material[0];
            for (float shininess : {20.0f, 21.0f})
                for (bool twoSided : {false, true}) {
                    g.material[0].shininess = g.material[1].shininess = shininess;
                    g.twoSide = twoSided;
                    light(across, p, k, r);
                    ASSERT_NEAR(r[0], 0.64f, 1e-6f);
                    EXPECT_LE(worst(k, r), p == Precision::Exact ? 1e-5 : 1e-3)
                        << hwy::TargetName(tg & -tg) << " shininess " << shininess << " two-sided " << twoSided
                        << " precision " << static_cast<int>(p);
                }
        }
    }
    kernels::forceTargets(0);
    EXPECT_GE(reachable, 2) << "no target reaches the case: the test checks nothing";
}

// Unit-stride (SoA) batches of ≥ 64k vertices split across the pool; each vertex goes through
// the same vector code, so the output is bitwise that of one thread.
TEST(SimdKernel, ThreadsGiveIdenticalResults) {
    const std::size_t n = 200003;
    Data data(n);
    const state::LightingGroup g = fourLights();
    const kernels::ReferenceInputs in = inputs(g);
    std::vector<float> soa[11];
    for (int k = 0; k < 4; ++k) soa[k].resize(n);
    for (int k = 0; k < 3; ++k) soa[4 + k].resize(n);
    for (std::size_t i = 0; i < n; ++i) {
        for (std::size_t k = 0; k < 4; ++k) soa[k][i] = data.pos[i * 4 + k];
        for (std::size_t k = 0; k < 3; ++k) soa[4 + k][i] = data.nrm[i * 3 + k];
    }
    kernels::VertexBatch b;
    b.count = n;
    for (std::size_t k = 0; k < 4; ++k) b.position[k] = {soa[k].data(), 1};
    for (std::size_t k = 0; k < 3; ++k) b.normal[k] = {soa[4 + k].data(), 1};
    for (Precision p : {Precision::Exact, Precision::Fast}) {
        std::vector<float> one(16 * n, -1.0f), many(16 * n, -2.0f);
        auto colors = [n](std::vector<float>& buf) {
            kernels::LitColors c;
            for (std::size_t k = 0; k < 4; ++k) {
                c.frontPrimary[k] = {buf.data() + k * n, 1};
                c.frontSecondary[k] = {buf.data() + (4 + k) * n, 1};
                c.backPrimary[k] = {buf.data() + (8 + k) * n, 1};
                c.backSecondary[k] = {buf.data() + (12 + k) * n, 1};
            }
            return c;
        };
        kernels::PreparedLighting prep;
        ASSERT_TRUE(prep.prepare(in, false, p));
        prep.light(b, colors(one), 1);
        prep.light(b, colors(many), 3);
        EXPECT_TRUE(one == many) << (p == Precision::Exact ? "exact" : "fast");
    }
}

// The kernels read positions, normals and colors either as columns or as a program's packed
// arrays, and write each color either as columns or as packed RGBA: on every target, in both
// precisions, float and double lanes, with a tail, the layouts give the same bits.
TEST(SimdKernel, PackedAndColumnLayoutsAgreeBitwise) {
    const std::size_t n = 1003;
    const Data data(n);
    std::vector<float> soa[11];
    for (auto& col : soa) col.resize(n);
    for (std::size_t i = 0; i < n; ++i) {
        for (std::size_t k = 0; k < 4; ++k) soa[k][i] = data.pos[i * 4 + k];
        for (std::size_t k = 0; k < 3; ++k) soa[4 + k][i] = data.nrm[i * 3 + k];
        for (std::size_t k = 0; k < 4; ++k) soa[7 + k][i] = data.col[i * 4 + k];
    }
    struct Scene {
        state::LightingGroup lighting;
        bool colorMaterial, normalize;
    };
    state::LightingGroup tracked = fourLights();
    tracked.colorMaterialEnabled = true;
    tracked.colorMaterialMode = GL_AMBIENT_AND_DIFFUSE;
    const Scene scenes[] = {{fourLights(), false, true},
                            {tracked, true, true},
                            {oneLight(false, false, false), false, true},
                            {oneLight(true, true, false), true, true},
                            {fourLights(), false, false}};  // no GL_NORMALIZE: double lanes
    int targets = 0;
    for (std::int64_t t = kernels::compiledTargets(); t; t &= t - 1) {
        kernels::forceTargets(t & -t);
        ++targets;
        for (const Scene& sc : scenes)
            for (Precision p : {Precision::Exact, Precision::Fast}) {
                kernels::ReferenceInputs in = inputs(sc.lighting);
                in.normalizeEnabled = sc.normalize;
                kernels::PreparedLighting prep;
                ASSERT_TRUE(prep.prepare(in, sc.colorMaterial, p));
                // Columns in and out.
                kernels::VertexBatch columns;
                columns.count = n;
                for (std::size_t k = 0; k < 4; ++k) columns.position[k] = {soa[k].data(), 1};
                for (std::size_t k = 0; k < 3; ++k) columns.normal[k] = {soa[4 + k].data(), 1};
                for (std::size_t k = 0; k < 4; ++k) columns.color[k] = {soa[7 + k].data(), 1};
                columns.hasColor = sc.colorMaterial;
                std::vector<float> soaOut(16 * n, -1.0f);
                kernels::LitColors soaColors;
                kernels::OutStream* groups[4] = {soaColors.frontPrimary, soaColors.frontSecondary, soaColors.backPrimary,
                                                 soaColors.backSecondary};
                for (std::size_t g = 0; g < 4; ++g)
                    for (std::size_t k = 0; k < 4; ++k) groups[g][k] = {soaOut.data() + (4 * g + k) * n, 1};
                prep.light(columns, soaColors, 1);
                // Packed in and out.
                kernels::VertexBatch packed = kernels::VertexBatch::packed(
                    n, data.pos.data(), data.nrm.data(), sc.colorMaterial ? data.col.data() : nullptr);
                std::vector<float> aos[4];
                for (auto& a : aos) a.assign(4 * n, -2.0f);
                prep.light(packed, kernels::LitColors::packed(aos[0].data(), aos[1].data(), aos[2].data(), aos[3].data()), 1);
                // Packed normals alone, columns out.
                kernels::VertexBatch mixed = columns;
                for (std::size_t k = 0; k < 3; ++k) mixed.normal[k] = {data.nrm.data() + k, 3};
                std::vector<float> mixedOut(16 * n, -3.0f);
                kernels::LitColors mixedColors = soaColors;
                kernels::OutStream* mixedGroups[4] = {mixedColors.frontPrimary, mixedColors.frontSecondary,
                                                      mixedColors.backPrimary, mixedColors.backSecondary};
                for (std::size_t g = 0; g < 4; ++g)
                    for (std::size_t k = 0; k < 4; ++k) mixedGroups[g][k].data = mixedOut.data() + (4 * g + k) * n;
                prep.light(mixed, mixedColors, 1);
                int differing = 0;
                for (std::size_t g = 0; g < 4; ++g)
                    for (std::size_t i = 0; i < n; ++i)
                        for (std::size_t k = 0; k < 4; ++k) {
                            const float want = soaOut[(4 * g + k) * n + i];
                            differing += aos[g][4 * i + k] != want;
                            differing += mixedOut[(4 * g + k) * n + i] != want;
                        }
                EXPECT_EQ(differing, 0) << hwy::TargetName(t & -t) << " precision " << static_cast<int>(p)
                                        << " color material " << sc.colorMaterial << " normalize " << sc.normalize;
            }
    }
    kernels::forceTargets(0);
    EXPECT_GE(targets, 2) << "expected at least a SIMD target and the scalar fallback";
}

}  // namespace
}  // namespace glshim::test
