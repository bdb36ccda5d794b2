// The SIMD kernels through glshimLightVertices on random scenes (spec notes §1-§3, §10 edge cases), per Highway target and precision mode.
#include <GL/gl.h>
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "common/random_scene.hpp"
#include "glshim/glshim.h"
#include "hwy/targets.h"
#include "kernels/double_reference.hpp"
#include "kernels/simd.hpp"

namespace glshim::test {
namespace {

constexpr double kExactBound = 1e-5;  // issue 6: GLSHIM_PRECISION=exact
constexpr double kFastBound = 1e-3;   // GLSHIM_PRECISION=fast

struct Errors {
    double worst = 0.0, sum = 0.0;
    long count = 0, scenes = 0;
    std::string where;
};

// Lights scene s through glshim with the given precision and accumulates the error against the
// independent double transcription. Components of vertices whose result hinges on a decision
// within rounding of its threshold (ref::VertexColors::nearDiscontinuity) are skipped.
void runScene(const scene::Scene& s, const char* precision, Errors& e) {
    setenv("GLSHIM_PRECISION", precision, 1);
    GlshimContextDesc desc{GLSHIM_BACKEND_NULL, 64, 64};
    GlshimContext* ctx = glshimCreateContext(&desc);
    ASSERT_NE(ctx, nullptr);
    glshimMakeCurrent(ctx);
    scene::applyScene(s);
    const int n = s.vertexCount();
    std::vector<float> out[4];
    for (auto& o : out) o.assign(static_cast<std::size_t>(n) * 4, -7.0f);
    ASSERT_EQ(glshimLightVertices(n, s.positions.data(), s.normals.data(), s.colors.empty() ? nullptr : s.colors.data(),
                                  out[0].data(), out[1].data(), out[2].data(), out[3].data()),
              0u);
    glshimMakeCurrent(nullptr);
    glshimDestroyContext(ctx);
    const std::vector<ref::VertexColors> want = ref::evaluate(s);
    ++e.scenes;
    for (int v = 0; v < n; ++v) {
        const ref::VertexColors& w = want[static_cast<std::size_t>(v)];
        if (w.nearDiscontinuity) continue;
        const ref::Rgba* wo[4] = {&w.frontPrimary, &w.frontSecondary, &w.backPrimary, &w.backSecondary};
        for (int o = 0; o < 4; ++o)
            for (int c = 0; c < 4; ++c) {
                const double got = out[o][static_cast<std::size_t>(v) * 4 + static_cast<std::size_t>(c)];
                const double err = std::fabs(got - (*wo[o])[static_cast<std::size_t>(c)]);
                e.sum += err;
                ++e.count;
                if (!(err <= e.worst)) {
                    e.worst = err;
                    e.where = "seed " + std::to_string(s.seed) + " vertex " + std::to_string(v) + " output " +
                              std::to_string(o) + " component " + std::to_string(c) + " (" + scene::describe(s) + ")";
                }
            }
    }
}

struct Case {
    const char* precision;
    double bound;
};

class SimdAccuracy : public ::testing::TestWithParam<Case> {
protected:
    void TearDown() override {
        unsetenv("GLSHIM_PRECISION");
        kernels::forceTargets(0);
    }
};

// Every compiled target in turn: edge-case scenes with seeds [1, edgeScenes] and plain ones from
// plainSeed on (1000 of them), each within the precision's bound.
void everyTargetWithinBound(const Case& c, bool integerExponents, uint32_t edgeScenes, uint32_t plainSeed) {
    int tested = 0;
    for (std::int64_t t = kernels::compiledTargets(); t; t &= t - 1) {
        const std::int64_t bit = t & -t;
        kernels::forceTargets(bit);
        Errors edge, plain;
        scene::Options edgeOptions{24, true}, plainOptions{24, false};
        edgeOptions.integerExponents = plainOptions.integerExponents = integerExponents;
        for (uint32_t seed = 1; seed <= edgeScenes; ++seed) runScene(scene::randomScene(seed, edgeOptions), c.precision, edge);
        for (uint32_t seed = plainSeed; seed < plainSeed + 1000; ++seed)
            runScene(scene::randomScene(seed, plainOptions), c.precision, plain);
        std::printf("%-8s %-6s %sedge-case scenes %ld: worst %.3g mean %.3g | plain scenes %ld: worst %.3g mean %.3g\n",
                    hwy::TargetName(bit), c.precision, integerExponents ? "integer exponents, " : "", edge.scenes, edge.worst,
                    edge.sum / double(edge.count), plain.scenes, plain.worst, plain.sum / double(plain.count));
        EXPECT_LE(edge.worst, c.bound) << hwy::TargetName(bit) << " at " << edge.where;
        EXPECT_LE(plain.worst, c.bound) << hwy::TargetName(bit) << " at " << plain.where;
        ++tested;
    }
    EXPECT_GE(tested, 2) << "expected at least a SIMD target and the scalar fallback";
}

TEST_P(SimdAccuracy, EveryTargetWithinBoundOnRandomScenes) { everyTargetWithinBound(GetParam(), false, 3000, 50001); }

// The same with integer exponents 0..42 (and the fixed 0 and 128): the kernels raise integers by
// repeated squaring, and keep float lanes in exact mode up to 32.
TEST_P(SimdAccuracy, EveryTargetWithinBoundWithIntegerExponents) { everyTargetWithinBound(GetParam(), true, 1500, 60001); }

INSTANTIATE_TEST_SUITE_P(Precision, SimdAccuracy,
                         ::testing::Values(Case{"exact", kExactBound}, Case{"fast", kFastBound}),
                         [](const ::testing::TestParamInfo<Case>& i) { return std::string(i.param.precision); });

// Every batch length lights each vertex exactly as a long batch does (tails reuse the kernel).
TEST(SimdTails, EveryLengthMatchesTheLongBatchBitwise) {
    for (const char* precision : {"exact", "fast"}) {
        setenv("GLSHIM_PRECISION", precision, 1);
        const scene::Scene s = scene::randomScene(77, {70, false});
        GlshimContextDesc desc{GLSHIM_BACKEND_NULL, 64, 64};
        GlshimContext* ctx = glshimCreateContext(&desc);
        glshimMakeCurrent(ctx);
        scene::applyScene(s);
        const int n = s.vertexCount();
        const float* colors = s.colors.empty() ? nullptr : s.colors.data();
        std::vector<float> all(static_cast<std::size_t>(n) * 4), part(static_cast<std::size_t>(n) * 4);
        ASSERT_EQ(glshimLightVertices(n, s.positions.data(), s.normals.data(), colors, all.data(), nullptr, nullptr, nullptr), 0u);
        for (int len = 1; len <= n; ++len) {
            for (int start = 0; start + len <= n; start += len) {
                const std::size_t st = static_cast<std::size_t>(start);
                ASSERT_EQ(glshimLightVertices(len, s.positions.data() + st * 4, s.normals.data() + st * 3,
                                              colors ? colors + st * 4 : nullptr, part.data() + st * 4, nullptr, nullptr, nullptr),
                          0u);
                for (std::size_t k = st * 4; k < (st + static_cast<std::size_t>(len)) * 4; ++k)
                    ASSERT_EQ(part[k], all[k]) << precision << " length " << len << " start " << start;
            }
        }
        glshimMakeCurrent(nullptr);
        glshimDestroyContext(ctx);
    }
    unsetenv("GLSHIM_PRECISION");
}

}  // namespace
}  // namespace glshim::test
