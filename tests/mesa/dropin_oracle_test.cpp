// Drop-in use on a real legacy program (issue 4): glshim_mesa_oracle, a GL 1.x OSMesa program
// that lights random scenes and reads them back through pixels and feedback, built twice, plain
// (Mesa lights it) and relinked with glshim ahead of OSMesa, and run a third time plain under
// LD_PRELOAD. glshim's output matches the spec reference (glshimLightVertices) within 2e-3 and
// Mesa's except at Mesa's named deviations; the preloaded run is byte-identical to the relinked one.
#include <GL/gl.h>
#include <GL/glext.h>
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <iterator>
#include <map>
#include <string>
#include <vector>

#include "common/random_scene.hpp"
#include "glshim/glshim.h"
#include "mesa_deviations.hpp"
#include "oracle_client.hpp"

#ifndef GLSHIM_MESA_ORACLE_RELINKED
#error "GLSHIM_MESA_ORACLE_RELINKED must name the oracle relinked with glshim"
#endif
#ifndef GLSHIM_LIBRARY
#error "GLSHIM_LIBRARY must name libglshim.so"
#endif

namespace {

namespace scene = glshim::test::scene;
namespace mesa = glshim::test::mesa;

constexpr double kTolerance = 2e-3;
constexpr int kVertices = 16;
constexpr std::uint32_t kScenes = 400;

int run(const std::vector<std::string>& argv) {
    std::vector<std::string> all = argv;
    std::vector<char*> args;
    for (std::string& a : all) args.push_back(a.data());
    args.push_back(nullptr);
    pid_t pid = -1;
    if (posix_spawn(&pid, args[0], nullptr, nullptr, args.data(), environ) != 0) return -1;
    return mesa::waitOracle(pid);
}

std::vector<std::string> oracleArgs(const std::string& exe, const std::string& out, bool feedback,
                                    std::uint32_t first, std::uint32_t count) {
    std::vector<std::string> a{exe, "--first", std::to_string(first), "--count", std::to_string(count),
                               "--vertices", std::to_string(kVertices), "--out", out};
    if (feedback) a.push_back("--feedback");
    return a;
}

std::string slurp(const std::string& path) {
    std::ifstream f(path, std::ios::binary);
    return {std::istreambuf_iterator<char>(f), std::istreambuf_iterator<char>()};
}

bool reference(const scene::Scene& s, std::vector<float> out[4]) {
    GlshimContextDesc desc{GLSHIM_BACKEND_NULL, 64, 64};
    GlshimContext* ctx = glshimCreateContext(&desc);
    if (!ctx) return false;
    glshimMakeCurrent(ctx);
    scene::applyScene(s);
    const int n = s.vertexCount();
    for (int k = 0; k < 4; ++k) out[k].assign(static_cast<std::size_t>(n) * 4, -1.0f);
    const unsigned err = glshimLightVertices(n, s.positions.data(), s.normals.data(),
                                             s.colors.empty() ? nullptr : s.colors.data(), out[0].data(),
                                             out[1].data(), out[2].data(), out[3].data());
    glshimMakeCurrent(nullptr);
    glshimDestroyContext(ctx);
    return err == 0;
}

// Largest difference between two runs' channels (or against the reference when `ref` is set),
// NaN (no value) channels skipped; secondary alpha is not observable with SINGLE_COLOR lighting.
double worstDifference(const scene::Scene& s, const mesa::SceneResult& a, const mesa::SceneResult* b,
                       const std::vector<float>* ref, long* compared) {
    constexpr int kOffsets[4] = {mesa::kFrontPrimary, mesa::kFrontSecondary, mesa::kBackPrimary,
                                 mesa::kBackSecondary};
    double worst = 0.0;
    for (int v = 0; v < a.vertexCount(); ++v)
        for (int k = 0; k < 4; ++k)
            for (int c = 0; c < 4; ++c) {
                if ((k == 1 || k == 3) && c == 3 && s.lighting && !s.separateSpecular) continue;
                const std::size_t i = static_cast<std::size_t>(v * mesa::kFloatsPerVertex + kOffsets[k] + c);
                const double x = a.values[i];
                const double y = b ? b->values[i] : ref[k][static_cast<std::size_t>(v * 4 + c)];
                if (std::isnan(x) || std::isnan(y)) continue;
                ++*compared;
                worst = std::max(worst, std::fabs(x - y));
            }
    return worst;
}

class DropInOracle : public ::testing::TestWithParam<bool> {};

TEST_P(DropInOracle, RelinkedMatchesReferenceAndMesaAndPreloadIsIdentical) {
    const bool feedback = GetParam();
    const std::uint32_t first = feedback ? 2000000 : 3000000, count = feedback ? 40 : kScenes;
    mesa::ScratchDir dir;
    ASSERT_TRUE(dir.ok());
    const std::string plain = dir.file("plain.bin"), relinked = dir.file("relinked.bin"),
                      preloaded = dir.file("preloaded.bin");
    ASSERT_EQ(run(oracleArgs(mesa::oraclePath(), plain, feedback, first, count)), 0);
    ASSERT_EQ(run(oracleArgs(GLSHIM_MESA_ORACLE_RELINKED, relinked, feedback, first, count)), 0);
    std::vector<std::string> pre{"/usr/bin/env", std::string("LD_PRELOAD=") + GLSHIM_LIBRARY};
    for (const std::string& a : oracleArgs(mesa::oraclePath(), preloaded, feedback, first, count)) pre.push_back(a);
    ASSERT_EQ(run(pre), 0);

    const std::string relinkedBytes = slurp(relinked);
    ASSERT_FALSE(relinkedBytes.empty());
    EXPECT_TRUE(relinkedBytes == slurp(preloaded)) << "LD_PRELOAD output differs from the relinked build";
    EXPECT_FALSE(relinkedBytes == slurp(plain)) << "glshim and Mesa gave byte-identical output: glshim did not light";

    std::string err;
    const mesa::Results m = mesa::readResults(plain, err);
    ASSERT_TRUE(err.empty()) << err;
    const mesa::Results g = mesa::readResults(relinked, err);
    ASSERT_TRUE(err.empty()) << err;
    ASSERT_EQ(m.scenes.size(), g.scenes.size());
    double worstRef = 0.0, worstMesa = 0.0;
    long channelsRef = 0, channelsMesa = 0;
    int comparedMesa = 0;
    std::map<std::string, int> excluded;
    for (std::size_t i = 0; i < g.scenes.size(); ++i) {
        const scene::Scene s = scene::randomScene(g.scenes[i].seed, scene::Options{kVertices, false});
        std::vector<float> ref[4];
        ASSERT_TRUE(reference(s, ref));
        const double dRef = worstDifference(s, g.scenes[i], nullptr, ref, &channelsRef);
        EXPECT_LE(dRef, kTolerance) << "glshim in the relinked program vs the spec reference, seed " << s.seed;
        worstRef = std::max(worstRef, dRef);
        if (const auto dev = mesa::mesaDeviation(s)) {
            ++excluded[*dev];
            continue;
        }
        ++comparedMesa;
        const double dMesa = worstDifference(s, g.scenes[i], &m.scenes[i], nullptr, &channelsMesa);
        EXPECT_LE(dMesa, kTolerance) << "glshim vs Mesa, seed " << s.seed;
        worstMesa = std::max(worstMesa, dMesa);
    }
    std::printf("drop-in oracle (%s): %zu scenes; vs reference: %ld channels, worst %.3g; vs Mesa: %d scenes, "
                "%ld channels, worst %.3g; excluded as Mesa deviations:",
                feedback ? "feedback" : "pixels", g.scenes.size(), channelsRef, worstRef, comparedMesa, channelsMesa,
                worstMesa);
    for (const auto& [name, n] : excluded) std::printf(" %s=%d", name.c_str(), n);
    std::printf("\n");
    EXPECT_GT(comparedMesa, static_cast<int>(count) / 3);
}

INSTANTIATE_TEST_SUITE_P(Readback, DropInOracle, ::testing::Values(false, true),
                         [](const ::testing::TestParamInfo<bool>& p) { return p.param ? std::string("Feedback") : std::string("Pixels"); });

}  // namespace
