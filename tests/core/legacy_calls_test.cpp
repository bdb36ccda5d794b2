// Under the core backend, GL 1.x commands and capabilities without a core-profile equivalent are dropped with one warning per feature.
#include <string>

#include "core/core_helpers.hpp"
#include "core/lit_scenes.hpp"

namespace glshim::test {
namespace {

int occurrences(const std::string& haystack, const std::string& needle) {
    int n = 0;
    for (std::size_t at = haystack.find(needle); at != std::string::npos; at = haystack.find(needle, at + 1)) ++n;
    return n;
}

GLenum driverError() {
    static auto getError = driverProc<GLenum (*)()>("glGetError");
    return getError();
}

class CoreLegacy : public ::testing::Test {
protected:
    void SetUp() override {
        GlshimContextDesc desc{backend(), kSize, kSize};
        ctx_ = glshimCreateContext(&desc);
        ASSERT_NE(ctx_, nullptr);
        glshimMakeCurrent(ctx_);
    }
    void TearDown() override {
        glshimMakeCurrent(nullptr);
        glshimDestroyContext(ctx_);
    }
    virtual GlshimBackend backend() const { return GLSHIM_BACKEND_CORE; }
    GlshimContext* ctx_ = nullptr;
};

// NOTE: warnings are once per process and feature, so each feature is exercised by one test only.

TEST_F(CoreLegacy, FogWarnsOnceAndNeverReachesTheDriver) {
    ::testing::internal::CaptureStderr();
    glFogf(GL_FOG_MODE, GL_LINEAR);
    glFogf(GL_FOG_START, 1.0f);
    const GLfloat color[] = {0.5f, 0.5f, 0.5f, 1.0f};
    glFogfv(GL_FOG_COLOR, color);
    glFogi(GL_FOG_MODE, GL_EXP);
    glEnable(GL_FOG);
    const std::string err = ::testing::internal::GetCapturedStderr();
    EXPECT_EQ(occurrences(err, "fog has no core-profile equivalent"), 1) << err;
    EXPECT_EQ(occurrences(err, "glFogf: fog has no core-profile equivalent; ignored"), 1) << err;
    // A core driver would have raised GL_INVALID_OPERATION (glFog*) and GL_INVALID_ENUM (GL_FOG).
    EXPECT_EQ(driverError(), static_cast<GLenum>(GL_NO_ERROR));
    EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));
    EXPECT_EQ(glIsEnabled(GL_FOG), GL_TRUE);  // glshim's record of the program's state
    EXPECT_EQ(driverProc<GLboolean (*)(GLenum)>("glIsEnabled")(GL_FOG), GL_FALSE);
    EXPECT_EQ(driverError(), static_cast<GLenum>(GL_INVALID_ENUM));  // the core driver knows no GL_FOG
    // The scene still draws.
    sceneSmoothSeparateSpecular();
    EXPECT_EQ(driverError(), static_cast<GLenum>(GL_NO_ERROR));
    const Image img = readBack();
    EXPECT_GT(img.at(kSize / 2, kSize / 2)[3], 0);
}

TEST_F(CoreLegacy, LegacyCapsDroppedCoreCapsForwarded) {
    ::testing::internal::CaptureStderr();
    glEnable(GL_ALPHA_TEST);
    glAlphaFunc(GL_GREATER, 0.5f);
    glEnable(GL_ALPHA_TEST);
    glDisable(GL_ALPHA_TEST);
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_BLEND);
    glEnable(GL_CULL_FACE);
    glEnable(GL_POLYGON_OFFSET_FILL);
    glDisable(GL_BLEND);
    const std::string err = ::testing::internal::GetCapturedStderr();
    EXPECT_EQ(occurrences(err, "the alpha test has no core-profile equivalent"), 1) << err;
    EXPECT_EQ(occurrences(err, "glEnable(GL_ALPHA_TEST): the alpha test"), 1) << err;
    EXPECT_EQ(occurrences(err, "warning"), 1) << err;
    EXPECT_EQ(driverError(), static_cast<GLenum>(GL_NO_ERROR));
    auto isEnabled = driverProc<GLboolean (*)(GLenum)>("glIsEnabled");
    EXPECT_EQ(isEnabled(GL_DEPTH_TEST), GL_TRUE);
    EXPECT_EQ(isEnabled(GL_CULL_FACE), GL_TRUE);
    EXPECT_EQ(isEnabled(GL_POLYGON_OFFSET_FILL), GL_TRUE);
    EXPECT_EQ(isEnabled(GL_BLEND), GL_FALSE);
    EXPECT_EQ(driverError(), static_cast<GLenum>(GL_NO_ERROR));
}

TEST_F(CoreLegacy, DisplayListedLegacyCallsDroppedWhenExecuted) {
    const GLuint list = glGenLists(1);
    glNewList(list, GL_COMPILE);
    glLineStipple(2, 0xF0F0);
    glEnable(GL_LINE_STIPPLE);
    glEndList();
    ::testing::internal::CaptureStderr();
    glCallList(list);
    glCallList(list);
    const std::string err = ::testing::internal::GetCapturedStderr();
    EXPECT_EQ(occurrences(err, "line stipple has no core-profile equivalent"), 1) << err;
    EXPECT_EQ(driverError(), static_cast<GLenum>(GL_NO_ERROR));
    EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));
    glDeleteLists(list, 1);
}

TEST_F(CoreLegacy, RasterPositionAndTexEnvNamed) {
    ::testing::internal::CaptureStderr();
    glRasterPos2f(0.0f, 0.0f);
    glWindowPos2i(1, 1);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
    glActiveTexture(GL_TEXTURE1);
    glEnable(GL_TEXTURE_2D);
    glActiveTexture(GL_TEXTURE0);
    const std::string err = ::testing::internal::GetCapturedStderr();
    EXPECT_EQ(occurrences(err, "glRasterPos2f: the raster position has no core-profile equivalent"), 1) << err;
    EXPECT_EQ(occurrences(err, "the raster position"), 1) << err;
    EXPECT_EQ(occurrences(err, "glTexEnvi: the texture environment has no core-profile equivalent"), 1) << err;
    EXPECT_EQ(occurrences(err, "fixed-function multitexturing is not emulated"), 1) << err;
    EXPECT_EQ(driverError(), static_cast<GLenum>(GL_NO_ERROR));
}

// The forward backend is unchanged: the same legacy commands reach a compatibility driver.
class ForwardLegacy : public CoreLegacy {
    GlshimBackend backend() const override { return GLSHIM_BACKEND_FORWARD; }
};

TEST_F(ForwardLegacy, LegacyCommandsStillReachTheDriver) {
    ::testing::internal::CaptureStderr();
    glPolygonStipple(std::vector<GLubyte>(128, 0xAA).data());
    glClipPlane(GL_CLIP_PLANE0, std::vector<GLdouble>{1.0, 0.0, 0.0, 0.5}.data());
    glEnable(GL_POLYGON_STIPPLE);
    const std::string err = ::testing::internal::GetCapturedStderr();
    EXPECT_EQ(occurrences(err, "no core-profile equivalent"), 0) << err;
    EXPECT_EQ(driverError(), static_cast<GLenum>(GL_NO_ERROR));
    EXPECT_EQ(driverProc<GLboolean (*)(GLenum)>("glIsEnabled")(GL_POLYGON_STIPPLE), GL_TRUE);
    GLdouble plane[4] = {0, 0, 0, 0};
    driverProc<void (*)(GLenum, GLdouble*)>("glGetClipPlane")(GL_CLIP_PLANE0, plane);
    EXPECT_DOUBLE_EQ(plane[3], 0.5);  // modelview is the identity
}

}  // namespace
}  // namespace glshim::test
