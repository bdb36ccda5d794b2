// Forward vs core backend: the same lit GL 1.x scenes, compared per pixel away from coverage edges (issue 4).
#include <cstdio>
#include <ostream>
#include <string>

#include "core/core_helpers.hpp"
#include "core/lit_scenes.hpp"

namespace glshim::test {
namespace {

struct Scene {
    const char* name;
    void (*draw)();
};

void PrintTo(const Scene& s, std::ostream* os) { *os << s.name; }

const Scene kScenes[] = {
    {"smooth_separate_specular", sceneSmoothSeparateSpecular},
    {"flat_spot", sceneFlatSpot},
    {"two_sided_bowl", sceneTwoSidedBowl},
    {"cull_clockwise", sceneCullClockwise},
    {"points_lines", scenePointsLines},
    {"color_sum_unlit", sceneColorSumUnlit},
    {"depth_color_material", sceneDepthColorMaterial},
    {"textured_lit", sceneTexturedLit},
};

class ForwardVsCore : public ::testing::TestWithParam<Scene> {};

TEST_P(ForwardVsCore, SamePixelsAwayFromEdges) {
    const Scene& s = GetParam();
    const Image forward = renderWith(GLSHIM_BACKEND_FORWARD, s.draw);
    const Image core = renderWith(GLSHIM_BACKEND_CORE, s.draw);
    ASSERT_FALSE(forward.rgba.empty());
    ASSERT_FALSE(core.rgba.empty());
    const Comparison c = compareAwayFromEdges(forward, core, 1);
    std::printf("[ core vs forward ] %-26s compared %5d (covered %5d) masked %5d differing %3d (%.4f %%) max delta %d\n",
                s.name, c.compared, c.covered, c.masked, c.differing, 100.0 * c.fraction(), c.maxDelta);
    RecordProperty("differing_fraction", std::to_string(c.fraction()));
    // Something was drawn, and not only edges.
    EXPECT_GT(c.covered, 0);
    EXPECT_LE(c.fraction(), 0.001) << s.name;
    if (c.fraction() > 0.001 || c.covered == 0) writeDiffImages(std::string("core_compare_") + s.name, forward, core);
}

INSTANTIATE_TEST_SUITE_P(LitScenes, ForwardVsCore, ::testing::ValuesIn(kScenes),
                         [](const ::testing::TestParamInfo<Scene>& p) { return std::string(p.param.name); });

// The whole image, edges included, stays close too: a gross error (a missing draw, a wrong
// matrix) would show far beyond the edges.
TEST(ForwardVsCore, EdgesDifferOnlyLocally) {
    const Image forward = renderWith(GLSHIM_BACKEND_FORWARD, sceneSmoothSeparateSpecular);
    const Image core = renderWith(GLSHIM_BACKEND_CORE, sceneSmoothSeparateSpecular);
    ASSERT_EQ(forward.rgba.size(), core.rgba.size());
    int differing = 0;
    for (std::size_t i = 0; i < forward.rgba.size(); i += 4) {
        int delta = 0;
        for (std::size_t k = 0; k < 4; ++k) delta = std::max(delta, std::abs(int(forward.rgba[i + k]) - int(core.rgba[i + k])));
        if (delta > 1) ++differing;
    }
    const double fraction = static_cast<double>(differing) / static_cast<double>(kSize * kSize);
    std::printf("[ core vs forward ] whole image, edges included: %d differing pixels (%.4f %%)\n", differing,
                100.0 * fraction);
    EXPECT_LE(fraction, 0.01);
}

}  // namespace
}  // namespace glshim::test
