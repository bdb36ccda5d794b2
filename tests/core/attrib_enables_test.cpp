// Under the core backend (no driver attribute stack), glPopAttrib re-issues the recorded enables it
// changes, so the driver ends with the program's enables (GL 2.1 §6.1.15); the forward driver pops its own.
#include "core/core_helpers.hpp"

namespace glshim::test {
namespace {

class AttribEnables : public ::testing::TestWithParam<GlshimBackend> {};

TEST_P(AttribEnables, PopAttribLeavesTheDriverWithTheProgramsEnables) {
    GlshimContextDesc desc{GetParam(), kSize, kSize};
    GlshimContext* ctx = glshimCreateContext(&desc);
    ASSERT_NE(ctx, nullptr);
    glshimMakeCurrent(ctx);
    auto isEnabled = driverProc<GLboolean (*)(GLenum)>("glIsEnabled");
    glEnable(GL_DEPTH_TEST);
    glDisable(GL_BLEND);
    glPushAttrib(GL_ENABLE_BIT);
    glDisable(GL_DEPTH_TEST);
    glEnable(GL_BLEND);
    glEnable(GL_CULL_FACE);
    ASSERT_EQ(isEnabled(GL_DEPTH_TEST), GL_FALSE);
    ASSERT_EQ(isEnabled(GL_BLEND), GL_TRUE);
    glPopAttrib();
    EXPECT_EQ(glIsEnabled(GL_DEPTH_TEST), GL_TRUE);
    EXPECT_EQ(isEnabled(GL_DEPTH_TEST), GL_TRUE) << "the driver's depth test after the pop";
    EXPECT_EQ(isEnabled(GL_BLEND), GL_FALSE);
    EXPECT_EQ(isEnabled(GL_CULL_FACE), GL_FALSE);
    EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));
    glshimMakeCurrent(nullptr);
    glshimDestroyContext(ctx);
}

INSTANTIATE_TEST_SUITE_P(Backends, AttribEnables, ::testing::Values(GLSHIM_BACKEND_FORWARD, GLSHIM_BACKEND_CORE),
                         [](const ::testing::TestParamInfo<GlshimBackend>& p) {
                             return p.param == GLSHIM_BACKEND_CORE ? std::string("Core") : std::string("Forward");
                         });

}  // namespace
}  // namespace glshim::test
