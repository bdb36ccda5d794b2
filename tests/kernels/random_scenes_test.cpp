// Random lighting scenes through glshimLightVertices against the double transcription of spec notes §1-§3 and §10, with coverage counts.
#include <GL/gl.h>
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <map>
#include <string>
#include <vector>

#include "common/random_scene.hpp"
#include "double_reference.hpp"
#include "glshim/glshim.h"

namespace glshim::test {
namespace {

// The library's reference evaluator computes in double and rounds to float: expect ~1e-7.
constexpr double kTolerance = 1e-5;
constexpr uint32_t kDefaultEdgeScenes = 10000;
constexpr uint32_t kDefaultPlainScenes = 2500;
constexpr const char* kOutputNames[4] = {"front primary", "front secondary", "back primary", "back secondary"};

uint32_t sceneCount(uint32_t fallback) {
    // GLSHIM_KERNEL_SCENES lets a developer run a longer sweep locally; CI uses the default.
    if (const char* env = std::getenv("GLSHIM_KERNEL_SCENES")) {
        const long v = std::strtol(env, nullptr, 10);
        if (v > 0) return static_cast<uint32_t>(v);
    }
    return fallback;
}

struct LibraryColors {
    std::vector<float> out[4];
    unsigned rc = 0;
    GLenum applyError = GL_NO_ERROR;
    bool repeatable = true;
};

LibraryColors lightWithLibrary(const scene::Scene& s, bool checkRepeat) {
    LibraryColors r;
    GlshimContextDesc desc{GLSHIM_BACKEND_NULL, 64, 64};
    GlshimContext* ctx = glshimCreateContext(&desc);
    if (ctx == nullptr || glshimMakeCurrent(ctx) != 1) {
        r.rc = ~0u;
        return r;
    }
    scene::applyScene(s);
    r.applyError = glGetError();
    const int n = s.vertexCount();
    for (auto& o : r.out) o.assign(static_cast<size_t>(n) * 4, -7.0f);  // sentinel: untouched shows
    const float* colors = s.colors.empty() ? nullptr : s.colors.data();
    r.rc = glshimLightVertices(n, s.positions.data(), s.normals.data(), colors, r.out[0].data(), r.out[1].data(),
                               r.out[2].data(), r.out[3].data());
    if (checkRepeat) {
        // Lighting must not change the context's state: a second call gives the same colors.
        std::vector<float> again[4];
        for (auto& o : again) o.assign(static_cast<size_t>(n) * 4, -7.0f);
        glshimLightVertices(n, s.positions.data(), s.normals.data(), colors, again[0].data(), again[1].data(),
                            again[2].data(), again[3].data());
        for (int k = 0; k < 4; ++k)
            if (again[k] != r.out[k]) r.repeatable = false;
    }
    glshimMakeCurrent(nullptr);
    glshimDestroyContext(ctx);
    return r;
}

struct Worst {
    double err = -1.0;
    uint32_t seed = 0;
    int vertex = -1, output = -1, component = -1;
    double lib = 0.0, ref = 0.0;
    void offer(double e, uint32_t sd, int v, int o, int c, double l, double rf) {
        if (e > err || (std::isnan(e) && !std::isnan(err))) *this = {e, sd, v, o, c, l, rf};
    }
    std::string text() const {
        if (vertex < 0) return "no comparisons";
        char buf[256];
        std::snprintf(buf, sizeof buf, "%.3g at seed %u vertex %d %s[%d]: library %.9g, transcription %.9g", err, seed,
                      vertex, kOutputNames[output], component, lib, ref);
        return buf;
    }
};

struct FeatureStat {
    long scenes = 0, litScenes = 0, failingScenes = 0;
    Worst worst;
};

struct RunStats {
    Worst worst;
    double sumErr = 0.0;
    long comparisons = 0, excludedComponents = 0, ambiguousDisagreements = 0, ambiguousVertices = 0, vertices = 0, scenes = 0;
    long badOutputs = 0, failingScenes = 0, apiErrors = 0, unrepeatable = 0;
    std::vector<std::string> failures;  // first few, with the scene's feature tags
    std::map<std::string, FeatureStat> features;
    std::vector<std::string> featureOrder;
    long colorMaterialCombos[3][5] = {};
    long enabledLights[9] = {};
    ref::Events events;
};

int faceIndex(unsigned f) { return f == GL_FRONT ? 0 : (f == GL_BACK ? 1 : 2); }
int modeIndex(unsigned m) {
    switch (m) {
        case GL_EMISSION: return 0;
        case GL_AMBIENT: return 1;
        case GL_DIFFUSE: return 2;
        case GL_SPECULAR: return 3;
        default: return 4;
    }
}

void runScene(const scene::Scene& s, RunStats& st) {
    const bool checkRepeat = s.seed % 16 == 0;
    const LibraryColors lib = lightWithLibrary(s, checkRepeat);
    const std::vector<ref::VertexColors> want = ref::evaluate(s, &st.events);
    ++st.scenes;
    Worst sceneWorst;
    bool sceneFailed = false;
    std::string why;
    if (lib.rc != 0 || lib.applyError != GL_NO_ERROR) {
        ++st.apiErrors;
        sceneFailed = true;
        why = "glshimLightVertices returned " + std::to_string(lib.rc) + ", applyScene raised GL error " +
              std::to_string(lib.applyError);
    }
    if (!lib.repeatable) {
        ++st.unrepeatable;
        sceneFailed = true;
        why += " second glshimLightVertices call gave different colors;";
    }
    for (int v = 0; v < s.vertexCount(); ++v) {
        const ref::VertexColors& w = want[static_cast<size_t>(v)];
        const ref::Rgba* outs[4] = {&w.frontPrimary, &w.frontSecondary, &w.backPrimary, &w.backSecondary};
        ++st.vertices;
        if (w.nearDiscontinuity) ++st.ambiguousVertices;
        for (int o = 0; o < 4; ++o)
            for (int c = 0; c < 4; ++c) {
                const double l = lib.out[o][static_cast<size_t>(v) * 4 + static_cast<size_t>(c)];
                const double r = (*outs[o])[static_cast<size_t>(c)];
                if (!(l >= 0.0 && l <= 1.0)) {  // NaN fails this too
                    ++st.badOutputs;
                    sceneWorst.offer(std::numeric_limits<double>::infinity(), s.seed, v, o, c, l, r);
                    sceneFailed = true;
                    continue;
                }
                // Near a discontinuity (f_i or the cone edge) float rounding may legitimately flip
                // the decision: check range only, for RGB (alpha never depends on it).
                if (w.nearDiscontinuity && c < 3) {
                    ++st.excludedComponents;
                    if (std::fabs(l - r) > kTolerance) ++st.ambiguousDisagreements;
                    continue;
                }
                const double e = std::fabs(l - r);
                st.sumErr += e;
                ++st.comparisons;
                sceneWorst.offer(e, s.seed, v, o, c, l, r);
            }
    }
    if (sceneWorst.err > kTolerance) sceneFailed = true;
    if (sceneWorst.vertex >= 0) st.worst.offer(sceneWorst.err, sceneWorst.seed, sceneWorst.vertex, sceneWorst.output,
                                               sceneWorst.component, sceneWorst.lib, sceneWorst.ref);
    if (sceneFailed) {
        ++st.failingScenes;
        if (st.failures.size() < 12) st.failures.push_back(scene::describe(s) + ": " + why + " worst " + sceneWorst.text());
    }
    for (const scene::Feature& f : scene::features(s)) {
        if (st.features.find(f.name) == st.features.end()) st.featureOrder.push_back(f.name);
        FeatureStat& fs = st.features[f.name];
        if (!f.on) continue;
        ++fs.scenes;
        if (s.lighting) ++fs.litScenes;
        if (sceneFailed) ++fs.failingScenes;
        if (sceneWorst.vertex >= 0)
            fs.worst.offer(sceneWorst.err, sceneWorst.seed, sceneWorst.vertex, sceneWorst.output, sceneWorst.component,
                           sceneWorst.lib, sceneWorst.ref);
    }
    if (s.lighting && s.colorMaterial) ++st.colorMaterialCombos[faceIndex(s.colorMaterialFace)][modeIndex(s.colorMaterialMode)];
    if (s.lighting) ++st.enabledLights[s.enabledLightCount];
}

void printStats(const char* title, const RunStats& st) {
    std::printf("\n=== %s ===\n", title);
    std::printf("scenes %ld, vertices %ld, compared components %ld\n", st.scenes, st.vertices, st.comparisons);
    std::printf("worst abs error %s\n", st.worst.text().c_str());
    std::printf("mean abs error %.3g\n", st.comparisons ? st.sumErr / static_cast<double>(st.comparisons) : 0.0);
    std::printf("vertices near a discontinuity (RGB range-checked only): %ld (%ld components, %ld of them differ)\n",
                st.ambiguousVertices, st.excludedComponents, st.ambiguousDisagreements);
    std::printf("failing scenes %ld (api errors %ld, out-of-range/NaN outputs %ld, unrepeatable %ld)\n",
                st.failingScenes, st.apiErrors, st.badOutputs, st.unrepeatable);
    std::printf("%-28s %8s %8s %8s  %s\n", "feature", "scenes", "lit", "failing", "worst abs error");
    for (const std::string& name : st.featureOrder) {
        const FeatureStat& f = st.features.at(name);
        std::printf("%-28s %8ld %8ld %8ld  %.3g\n", name.c_str(), f.scenes, f.litScenes, f.failingScenes,
                    f.worst.err < 0 ? 0.0 : f.worst.err);
    }
    std::printf("lit scenes by enabled light count:");
    for (int k = 1; k <= 8; ++k) std::printf(" %d:%ld", k, st.enabledLights[k]);
    std::printf("\nlit color-material scenes (face x mode EMISSION AMBIENT DIFFUSE SPECULAR AMBIENT_AND_DIFFUSE):\n");
    const char* faces[3] = {"FRONT", "BACK", "FRONT_AND_BACK"};
    for (int f = 0; f < 3; ++f) {
        std::printf("  %-15s", faces[f]);
        for (int m = 0; m < 5; ++m) std::printf(" %6ld", st.colorMaterialCombos[f][m]);
        std::printf("\n");
    }
    const ref::Events& e = st.events;
    std::printf("evaluation events (front side): lit vertices %ld, eye w==0 %ld, vertex w!=1 %ld, light terms %ld,\n"
                "  f=0 %ld, f=1 %ld, light at vertex %ld, infinite attenuation %ld, spot inside %ld, outside %ld,\n"
                "  behind a 90-degree spot %ld, spot 0^0 %ld, directional spot terms %ld, shininess 0 lit %ld\n"
                "  (with n.h<=0: %ld), zero normal %ld, singular inverse scenes %ld, clamped high %ld, low %ld\n",
                e.litVertices, e.eyeWZero, e.vertexWNotOne, e.lightTerms, e.fZero, e.fOne, e.lightAtVertex,
                e.infiniteAttenuation, e.spotInside, e.spotOutside, e.spotBehindAt90, e.spotZeroPowZero,
                e.directionalSpot, e.shininessZeroLit, e.shininessZeroBackOfHalf, e.zeroNormal, e.singularInverse,
                e.clampedHigh, e.clampedLow);
    for (const std::string& f : st.failures) std::printf("FAIL %s\n", f.c_str());
    std::fflush(stdout);
}

void expectWithinTolerance(const RunStats& st) {
    EXPECT_EQ(st.apiErrors, 0) << "applyScene must be valid GL and glshimLightVertices must return 0";
    EXPECT_EQ(st.badOutputs, 0) << "every output component must be finite and inside [0,1] (spec notes §1.5, §10)";
    EXPECT_EQ(st.unrepeatable, 0) << "glshimLightVertices must not change the context's state";
    EXPECT_LE(st.worst.err, kTolerance) << "overall: " << st.worst.text();
    for (const std::string& name : st.featureOrder) {
        const FeatureStat& f = st.features.at(name);
        EXPECT_EQ(f.failingScenes, 0) << "feature " << name << ": " << f.failingScenes << " of " << f.scenes
                                      << " scenes fail; worst " << f.worst.text();
    }
    for (const std::string& msg : st.failures) ADD_FAILURE() << msg;
}

TEST(RandomScenes, EdgeCaseScenesMatchDoubleTranscription) {
    RunStats st;
    const uint32_t n = sceneCount(kDefaultEdgeScenes);
    for (uint32_t seed = 1; seed <= n; ++seed) {
        scene::Options opt;
        opt.vertices = 1 + static_cast<int>(seed % 40);  // batch tails of every length 1..40
        opt.allowEdgeCases = true;
        runScene(scene::randomScene(seed, opt), st);
    }
    printStats("random scenes with spec notes §10 edge cases", st);
    expectWithinTolerance(st);

    // Coverage: the generator must actually have produced every feature, and the evaluation
    // must actually have gone through every spec notes §10 situation. The thresholds assume the
    // default sweep; a shorter local run (GLSHIM_KERNEL_SCENES) only checks the colors.
    if (n < kDefaultEdgeScenes) return;
    for (const std::string& name : st.featureOrder)
        EXPECT_GE(st.features.at(name).litScenes, 20) << "feature " << name << " is barely covered";
    for (int f = 0; f < 3; ++f)
        for (int m = 0; m < 5; ++m)
            EXPECT_GE(st.colorMaterialCombos[f][m], 10) << "color material face " << f << " mode " << m;
    for (int k = 1; k <= 8; ++k) EXPECT_GE(st.enabledLights[k], 100) << k << " enabled lights";
    const ref::Events& e = st.events;
    EXPECT_GT(e.eyeWZero, 0);
    EXPECT_GT(e.vertexWNotOne, 0);
    EXPECT_GT(e.lightAtVertex, 0);
    EXPECT_GT(e.infiniteAttenuation, 0);
    EXPECT_GT(e.spotBehindAt90, 0);
    EXPECT_GT(e.spotZeroPowZero, 0);
    EXPECT_GT(e.directionalSpot, 0);
    EXPECT_GT(e.shininessZeroBackOfHalf, 0);
    EXPECT_GT(e.zeroNormal, 0);
    EXPECT_GT(e.singularInverse, 0);
    EXPECT_GT(e.fZero, e.lightTerms / 10);
    EXPECT_GT(e.fOne, e.lightTerms / 10);
    EXPECT_GT(e.spotInside, 0);
    EXPECT_GT(e.spotOutside, 0);
    EXPECT_GT(e.clampedHigh, 0);
    EXPECT_GT(e.clampedLow, 0);
    EXPECT_LT(st.ambiguousVertices, st.vertices / 1000) << "too many vertices sit on a discontinuity";
}

TEST(RandomScenes, PlainScenesMatchDoubleTranscription) {
    RunStats st;
    const uint32_t n = sceneCount(kDefaultPlainScenes);
    for (uint32_t seed = 1; seed <= n; ++seed) {
        scene::Options opt;
        opt.vertices = 1 + static_cast<int>((seed * 7) % 40);
        opt.allowEdgeCases = false;
        runScene(scene::randomScene(seed, opt), st);
    }
    printStats("random scenes without edge cases (the Mesa-comparable subset)", st);
    expectWithinTolerance(st);
}

// The Mesa comparison relies on these promises of Options{allowEdgeCases = false}.
TEST(RandomScenes, PlainScenesHaveNoEdgeCasesAndStayInsideTheBox) {
    for (uint32_t seed = 1; seed <= 3000; ++seed) {
        const scene::Scene s = scene::randomScene(seed, scene::Options{16, false});
        ASSERT_FALSE(s.hasVertexW || s.hasZeroNormal || s.hasLightAtVertex || s.hasZeroAttenuationDenominator ||
                     s.hasSingularModelview)
            << scene::describe(s);
        ASSERT_EQ(s.vertexCount(), 16);
        for (int v = 0; v < 16; ++v) {
            const float* p = &s.positions[static_cast<size_t>(v) * 4];
            for (int row = 0; row < 3; ++row) {
                double e = 0.0;
                for (int k = 0; k < 4; ++k) e += static_cast<double>(s.modelview[k * 4 + row]) * p[k];
                ASSERT_LE(std::fabs(e), 8.0) << scene::describe(s) << " vertex " << v;
            }
        }
    }
}

TEST(RandomScenes, GeneratorIsDeterministic) {
    for (uint32_t seed : {1u, 2u, 77u, 123456u, 4000000000u}) {
        const scene::Scene a = scene::randomScene(seed);
        const scene::Scene b = scene::randomScene(seed);
        EXPECT_EQ(a.positions, b.positions);
        EXPECT_EQ(a.normals, b.normals);
        EXPECT_EQ(a.colors, b.colors);
        EXPECT_EQ(scene::describe(a), scene::describe(b));
        for (int i = 0; i < 16; ++i) EXPECT_EQ(a.modelview[i], b.modelview[i]);
        for (int l = 0; l < 8; ++l)
            for (int k = 0; k < 4; ++k) EXPECT_EQ(a.lights[l].position[k], b.lights[l].position[k]);
    }
    EXPECT_NE(scene::randomScene(1).positions, scene::randomScene(2).positions);
}

}  // namespace
}  // namespace glshim::test
