// A 10^7-vertex glBegin/glEnd block runs in bounded memory: vertices are lit and handed on in batches, never all kept (issue 3; GL 2.1 §2.6).
#include <GL/gl.h>
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>
#include <string>

#include "glshim/glshim.h"

namespace glshim::test {
namespace {

constexpr long kVertices = 10'000'000;
// ~100 bytes per stored vertex would be ~1 GB; batching keeps the growth to a few batches.
constexpr long kMaxGrowthKb = 64 * 1024;

// A field of /proc/self/status in kB (VmRSS, VmHWM), or -1.
long statusKb(const std::string& key) {
    std::ifstream f("/proc/self/status");
    std::string line;
    while (std::getline(f, line)) {
        if (line.rfind(key + ":", 0) == 0) {
            std::istringstream is(line.substr(key.size() + 1));
            long kb = -1;
            is >> kb;
            return kb;
        }
    }
    return -1;
}

// Resets the peak RSS (VmHWM) to the current RSS (Linux ≥ 4.0); false if unsupported.
bool resetPeak() {
    std::ofstream f("/proc/self/clear_refs");
    f << "5";
    f.flush();
    return f.good();
}

class BoundedMemoryTest : public ::testing::TestWithParam<GLenum> {
protected:
    void SetUp() override {
        GlshimContextDesc desc{GLSHIM_BACKEND_NULL, 64, 64};
        ctx_ = glshimCreateContext(&desc);
        ASSERT_NE(ctx_, nullptr);
        ASSERT_EQ(glshimMakeCurrent(ctx_), 1);
    }
    void TearDown() override {
        glshimMakeCurrent(nullptr);
        glshimDestroyContext(ctx_);
    }
    GlshimContext* ctx_ = nullptr;
};

TEST_P(BoundedMemoryTest, TenMillionVerticesInOneBeginEndRunInBoundedMemory) {
    const GLenum mode = GetParam();
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_TRUE);  // strips: every triangle's face is decided
    glshimResetStats(ctx_);
    // Warm up: one short block, so one-time allocations are not counted as growth.
    glBegin(mode);
    for (int i = 0; i < 5000; ++i) glVertex2f(static_cast<float>(i % 2), static_cast<float>(i / 2) * 1e-3f);
    glEnd();
    glshimResetStats(ctx_);

    const bool peakReset = resetPeak();
    const long rssBefore = statusKb("VmRSS");
    ASSERT_GT(rssBefore, 0);
    glBegin(mode);
    for (long i = 0; i < kVertices; ++i) {
        const float x = static_cast<float>(i & 1);
        const float y = static_cast<float>((i >> 1) & 1023) * (1.0f / 1024.0f);
        glVertex2f(x, y);
    }
    glEnd();
    ASSERT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));
    const long peak = statusKb("VmHWM");
    ASSERT_GT(peak, 0);

    GlshimStats st{};
    ASSERT_EQ(glshimGetStats(ctx_, &st), 1);
    EXPECT_EQ(st.vertices_submitted, static_cast<unsigned long long>(kVertices));
    EXPECT_EQ(st.vertices_lit, static_cast<unsigned long long>(kVertices));
    EXPECT_EQ(st.primitives, static_cast<unsigned long long>(mode == GL_POINTS ? kVertices : kVertices - 2));
    // With the peak reset this is the growth during the block; without, an upper bound of it.
    const long growth = peak - rssBefore;
    EXPECT_LT(growth, kMaxGrowthKb) << "peak RSS grew by " << growth << " kB during the block"
                                    << (peakReset ? "" : " (peak could not be reset)");
}

INSTANTIATE_TEST_SUITE_P(Modes, BoundedMemoryTest,
                         ::testing::Values(static_cast<GLenum>(GL_POINTS), static_cast<GLenum>(GL_TRIANGLE_STRIP)),
                         [](const ::testing::TestParamInfo<GLenum>& p) {
                             return std::string(p.param == GL_POINTS ? "Points" : "TriangleStrip");
                         });

}  // namespace
}  // namespace glshim::test
