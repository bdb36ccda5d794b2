// glshim's lit colors against Mesa's on the same random scenes, within 2e-3
// (spec notes §10, §1, §2.5).
//
// glshim_mesa_oracle (OSMesa only, never glshim) lights randomScene(seed, {16, no edge cases})
// and writes Mesa's front/back primary/secondary colors; this test regenerates each scene,
// lights it through glshimLightVertices and compares every channel. Scenes that fall under a
// known Mesa deviation are excluded by name (mesa_deviations.hpp), each pinned by its own test in
// mesa_deviations_test.cpp. Edge cases stay out: Mesa ignores vertex w, turns zero normals into
// NaN and so on (spec notes §7), none of which the spec decides the way Mesa does.
#include <GL/gl.h>
#include <GL/glext.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "common/random_scene.hpp"
#include "glshim/glshim.h"
#include "mesa_deviations.hpp"
#include "oracle_client.hpp"

namespace {

using glshim::test::mesa::kFloatsPerVertex;
using glshim::test::mesa::Results;
using glshim::test::mesa::SceneResult;
namespace scene = glshim::test::scene;
namespace mesa = glshim::test::mesa;

constexpr double kTolerance = 2e-3;
constexpr int kVertices = 16;
// Rendered readback: oracle processes of 125 scenes, two at a time (one per core). The suite
// compares 1000 scenes; GLSHIM_MESA_SCENES asks for more (`./run mesa` takes 5000).
// NOTE: the time is Mesa's, compiling each scene's own fixed-function shaders with LLVM: about
// 0.2 s of CPU a scene while Mesa's shader cache (~/.cache/mesa_shader_cache) is cold, as on a
// fresh machine, and 0.015 s once it holds them.
constexpr std::uint32_t kRenderFirstSeed = 0;
constexpr std::uint32_t kRenderScenesPerJob = 125;
constexpr int kDefaultRenderScenes = 1000;
constexpr std::size_t kRenderProcesses = 2;
int renderJobs() {
    const char* v = std::getenv("GLSHIM_MESA_SCENES");
    const long scenes = v != nullptr && *v != '\0' ? std::strtol(v, nullptr, 10) : kDefaultRenderScenes;
    const long per = kRenderScenesPerJob;
    return static_cast<int>(std::clamp((scenes + per - 1) / per, 1L, 100000L / per));
}
// Feedback readback is about 10x slower per new lighting state in Mesa: a smaller, separate set.
constexpr std::uint32_t kFeedbackFirstSeed = 1000000;
constexpr std::uint32_t kFeedbackScenes = 60;
// A run that compares fewer than half its scenes proves too little (a classifier gone wild).
constexpr int kMinComparedFeedbackScenes = 25;

struct Part {
    const char* name;
    int offset;
    bool secondary;
};
constexpr Part kParts[4] = {
    {"front primary", mesa::kFrontPrimary, false},
    {"front secondary", mesa::kFrontSecondary, true},
    {"back primary", mesa::kBackPrimary, false},
    {"back secondary", mesa::kBackSecondary, true},
};

struct Stats {
    int scenesRun = 0;
    int scenesCompared = 0;
    std::map<std::string, int> excluded;
    std::map<std::string, int> excludedDiffering;  // excluded scenes where Mesa did differ
    long channelsCompared = 0;
    long secondaryAlphaSkipped = 0;
    long missing = 0;
    long failingChannels = 0;
    double worst = 0.0;
    std::string worstWhere;
    std::vector<std::string> failures;  // the first few, for the failure message
};

std::string location(const scene::Scene& s, int vertex, const Part& part, int channel) {
    char buf[160];
    std::snprintf(buf, sizeof buf, "seed %u vertex %d %s channel %d", s.seed, vertex, part.name,
                  channel);
    return buf;
}

// Lights the scene through glshim in a fresh context (nothing carries over between scenes).
bool lightWithGlshim(const scene::Scene& s, std::vector<float> out[4]) {
    GlshimContextDesc desc{GLSHIM_BACKEND_NULL, 64, 64};
    GlshimContext* ctx = glshimCreateContext(&desc);
    if (ctx == nullptr || glshimMakeCurrent(ctx) != 1) return false;
    scene::applyScene(s);
    const int n = s.vertexCount();
    for (int k = 0; k < 4; ++k) out[k].assign(static_cast<std::size_t>(n) * 4, -1.0f);
    const unsigned err = glshimLightVertices(n, s.positions.data(), s.normals.data(),
                                             s.colors.empty() ? nullptr : s.colors.data(),
                                             out[0].data(), out[1].data(), out[2].data(),
                                             out[3].data());
    const GLenum glErr = glGetError();
    glshimMakeCurrent(nullptr);
    glshimDestroyContext(ctx);
    return err == 0 && glErr == GL_NO_ERROR;
}

// Compares every channel of one scene; returns the number of channels beyond the tolerance.
// With `record` false only counts (for excluded scenes).
long compareChannels(const scene::Scene& s, const SceneResult& r, const std::vector<float> glshim[4],
                     bool record, Stats& st) {
    long failing = 0;
    // glshim's outputs are in kParts order.
    for (int v = 0; v < r.vertexCount(); ++v) {
        for (int k = 0; k < 4; ++k) {
            const Part& part = kParts[k];
            for (int c = 0; c < 4; ++c) {
                // Secondary alpha is not observable in GL 2.1 (color sum adds RGB only,
                // GL 2.1 §3.9), and Mesa leaves the secondary color unwritten when lighting with
                // SINGLE_COLOR.
                if (part.secondary && c == 3 && s.lighting && !s.separateSpecular) {
                    if (record) ++st.secondaryAlphaSkipped;
                    continue;
                }
                const float m = r.values[static_cast<std::size_t>(v * kFloatsPerVertex + part.offset + c)];
                const float g = glshim[k][static_cast<std::size_t>(v * 4 + c)];
                const double d = std::fabs(static_cast<double>(m) - static_cast<double>(g));
                const bool bad = !(d <= kTolerance);
                failing += bad ? 1 : 0;
                if (!record) continue;
                ++st.channelsCompared;
                if (std::isnan(m)) {
                    ++st.missing;
                    if (st.failures.size() < 20) {
                        st.failures.push_back(location(s, v, part, c) + ": Mesa gave no value");
                    }
                } else if (bad && st.failures.size() < 20) {
                    char buf[512];
                    std::snprintf(buf, sizeof buf, "%s: glshim %.6f, Mesa %.6f (%s)",
                                  location(s, v, part, c).c_str(), static_cast<double>(g),
                                  static_cast<double>(m), scene::describe(s).c_str());
                    st.failures.push_back(buf);
                }
                if (d > st.worst || std::isnan(d)) {
                    st.worst = std::isnan(d) ? INFINITY : d;
                    st.worstWhere = location(s, v, part, c);
                }
            }
        }
    }
    return failing;
}

void compareScene(const scene::Scene& s, const SceneResult& r, Stats& st) {
    ++st.scenesRun;
    const std::optional<std::string> dev = mesa::mesaDeviation(s);
    std::vector<float> glshim[4];
    const bool lit = lightWithGlshim(s, glshim);
    if (dev) {
        ++st.excluded[*dev];
        if (lit && compareChannels(s, r, glshim, false, st) > 0) ++st.excludedDiffering[*dev];
        return;
    }
    ++st.scenesCompared;
    if (!lit) {
        ++st.failingChannels;
        if (st.failures.size() < 20) {
            st.failures.push_back("seed " + std::to_string(s.seed) +
                                  ": glshimLightVertices or applyScene raised a GL error");
        }
        return;
    }
    st.failingChannels += compareChannels(s, r, glshim, true, st);
}

void report(const char* title, const Stats& st) {
    std::printf("[mesa] %s: %d scenes run, %d compared, %d excluded; %ld channels compared "
                "(%ld secondary alphas not compared), worst difference %.3g at %s (tolerance %g)\n",
                title, st.scenesRun, st.scenesCompared, st.scenesRun - st.scenesCompared,
                st.channelsCompared, st.secondaryAlphaSkipped, st.worst,
                st.worstWhere.empty() ? "-" : st.worstWhere.c_str(), kTolerance);
    for (const std::string& name : mesa::sceneDeviationNames()) {
        const auto it = st.excluded.find(name);
        const auto differing = st.excludedDiffering.find(name);
        std::printf("[mesa]   excluded %-34s %5d (Mesa beyond tolerance in %d of them)\n", name.c_str(),
                    it == st.excluded.end() ? 0 : it->second,
                    differing == st.excludedDiffering.end() ? 0 : differing->second);
    }
    std::fflush(stdout);
}

std::string failureText(const Stats& st) {
    std::string text;
    for (const std::string& f : st.failures) text += "\n  " + f;
    if (st.failingChannels > static_cast<long>(st.failures.size())) {
        text += "\n  ... " + std::to_string(st.failingChannels - static_cast<long>(st.failures.size())) +
                " more";
    }
    return text;
}

// Reads one results file and compares all its scenes.
void compareFile(const std::string& path, int status, bool feedback, Stats& st) {
    ASSERT_EQ(status, 0) << "glshim_mesa_oracle failed for " << path;
    std::string error;
    const Results results = mesa::readResults(path, error);
    ASSERT_TRUE(error.empty()) << error;
    ASSERT_EQ(results.header.feedback, feedback ? 1u : 0u);
    ASSERT_EQ(results.header.allowEdgeCases, 0u);
    ASSERT_EQ(results.scenes.size(), results.header.sceneCount);
    const scene::Options opt{static_cast<int>(results.header.vertices), false};
    for (const SceneResult& r : results.scenes) {
        const scene::Scene s = scene::randomScene(r.seed, opt);
        ASSERT_EQ(r.vertexCount(), s.vertexCount()) << "seed " << r.seed;
        compareScene(s, r, st);
    }
}

std::vector<std::string> oracleArgs(std::uint32_t first, std::uint32_t count, bool feedback,
                                    const std::string& out) {
    std::vector<std::string> args = {"--first", std::to_string(first), "--count",
                                     std::to_string(count), "--vertices", std::to_string(kVertices),
                                     "--out", out};
    if (feedback) args.push_back("--feedback");
    return args;
}

// The oracle must be Mesa alone: linking glshim would make it compare glshim with itself.
TEST(MesaCompare, OracleDoesNotLinkGlshim) {
    const std::string cmd = std::string("ldd '") + mesa::oraclePath() + "'";
    std::FILE* p = popen(cmd.c_str(), "r");
    ASSERT_NE(p, nullptr);
    std::string libs;
    char buf[512];
    while (std::fgets(buf, sizeof buf, p) != nullptr) libs += buf;
    ASSERT_EQ(pclose(p), 0) << cmd;
    EXPECT_NE(libs.find("libOSMesa"), std::string::npos) << libs;
    EXPECT_EQ(libs.find("glshim"), std::string::npos) << libs;
    EXPECT_EQ(libs.find("libGL.so"), std::string::npos) << libs;
}

// Primary and secondary colors both read back by rendering into a float framebuffer; the
// scenes are split over parallel oracle processes.
TEST(MesaCompare, RandomScenesMatchMesaRendered) {
    mesa::ScratchDir scratch;
    ASSERT_TRUE(scratch.ok());
    std::vector<std::string> files;
    std::vector<std::vector<std::string>> jobs;
    const int renderJobCount = renderJobs();
    for (int j = 0; j < renderJobCount; ++j) {
        files.push_back(scratch.file("render" + std::to_string(j) + ".bin"));
        jobs.push_back(oracleArgs(kRenderFirstSeed + static_cast<std::uint32_t>(j) * kRenderScenesPerJob,
                                  kRenderScenesPerJob, false, files.back()));
    }
    const std::vector<int> statuses = mesa::runOracles(jobs, kRenderProcesses);
    Stats st;
    for (std::size_t j = 0; j < files.size(); ++j) {
        compareFile(files[j], statuses[j], false, st);
        if (::testing::Test::HasFatalFailure()) return;
    }
    report("rendered readback", st);
    EXPECT_EQ(st.missing, 0);
    EXPECT_EQ(st.failingChannels, 0) << st.failingChannels << " channels differ by more than "
                                     << kTolerance << ":" << failureText(st);
    EXPECT_GE(st.scenesCompared, renderJobCount * static_cast<int>(kRenderScenesPerJob) / 2);
}

// Primary colors from feedback mode (spec notes §10 "How to ask Mesa"), secondary from rendering.
TEST(MesaCompare, RandomScenesMatchMesaFeedback) {
    mesa::ScratchDir scratch;
    ASSERT_TRUE(scratch.ok());
    const std::string file = scratch.file("feedback.bin");
    const std::vector<int> statuses =
        mesa::runOraclesInParallel({oracleArgs(kFeedbackFirstSeed, kFeedbackScenes, true, file)});
    Stats st;
    compareFile(file, statuses[0], true, st);
    if (::testing::Test::HasFatalFailure()) return;
    report("feedback readback", st);
    EXPECT_EQ(st.missing, 0);
    EXPECT_EQ(st.failingChannels, 0) << st.failingChannels << " channels differ by more than "
                                     << kTolerance << ":" << failureText(st);
    EXPECT_GE(st.scenesCompared, kMinComparedFeedbackScenes);
}

}  // namespace
