// Backend choice for tracked driver contexts: core profile → core backend, GLSHIM_BACKEND=core → OSMesa 3.3 core creation.
#include <GL/osmesa.h>

#include <cstdlib>
#include <string>
#include <vector>

#include "core/core_helpers.hpp"
#include "core/lit_scenes.hpp"

namespace glshim::test {
namespace {

bool coreProfile() { return (driverInt(GL_CONTEXT_PROFILE_MASK) & GL_CONTEXT_CORE_PROFILE_BIT) != 0; }

// A scene drawn into an application-created OSMesa context (through glshim's interposed entry
// points, as a relinked or preloaded program would).
Image renderInto(OSMesaContext ctx, void (*scene)(), bool* wasCore) {
    std::vector<unsigned char> buffer(static_cast<std::size_t>(kSize) * kSize * 4);
    EXPECT_EQ(OSMesaMakeCurrent(ctx, buffer.data(), GL_UNSIGNED_BYTE, kSize, kSize), GL_TRUE);
    *wasCore = coreProfile();
    scene();
    EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));
    Image img = readBack();
    OSMesaMakeCurrent(nullptr, nullptr, GL_UNSIGNED_BYTE, 0, 0);
    OSMesaDestroyContext(ctx);
    return img;
}

void expectSameAsForward(const Image& img, void (*scene)(), const char* what) {
    const Image forward = renderWith(GLSHIM_BACKEND_FORWARD, scene);
    const Comparison c = compareAwayFromEdges(forward, img, 1);
    std::printf("[ %s vs forward ] compared %d (covered %d) differing %d (%.4f %%) max delta %d\n", what, c.compared,
                c.covered, c.differing, 100.0 * c.fraction(), c.maxDelta);
    EXPECT_GT(c.covered, 0);
    EXPECT_LE(c.fraction(), 0.001);
}

class Selection : public ::testing::Test {
protected:
    void SetUp() override {
        ASSERT_NE(osmesaLibrary(), nullptr);
        unsetenv("GLSHIM_BACKEND");
    }
    void TearDown() override { unsetenv("GLSHIM_BACKEND"); }
};

// A core-profile context the program asked for is a modern program's: glshim passes every call
// through, whatever GLSHIM_BACKEND says, and the driver answers as it would without glshim.
TEST_F(Selection, AppCoreContextIsPassedThrough) {
    for (const char* env : {"", "core", "forward"}) {
        SCOPED_TRACE(env);
        if (*env) setenv("GLSHIM_BACKEND", env, 1);
        const int attribs[] = {OSMESA_FORMAT, OSMESA_RGBA, OSMESA_DEPTH_BITS, 24, OSMESA_PROFILE, OSMESA_CORE_PROFILE,
                               OSMESA_CONTEXT_MAJOR_VERSION, 3, OSMESA_CONTEXT_MINOR_VERSION, 3, 0};
        OSMesaContext ctx = OSMesaCreateContextAttribs(attribs, nullptr);
        ASSERT_NE(ctx, nullptr);
        std::vector<unsigned char> buffer(static_cast<std::size_t>(kSize) * kSize * 4);
        ASSERT_EQ(OSMesaMakeCurrent(ctx, buffer.data(), GL_UNSIGNED_BYTE, kSize, kSize), GL_TRUE);
        EXPECT_TRUE(coreProfile());
        EXPECT_EQ(glshimGetCurrentContext(), nullptr) << "glshim tracks no state for it";
        // A core driver rejects fixed function: the program sees the driver's own answers.
        glEnable(GL_LIGHTING);
        EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_INVALID_ENUM));
        glBegin(GL_TRIANGLES);
        EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_INVALID_OPERATION));
        EXPECT_EQ(std::string(reinterpret_cast<const char*>(glGetString(GL_VERSION))).find("Core Profile") != std::string::npos,
                  true);
        OSMesaMakeCurrent(nullptr, nullptr, GL_UNSIGNED_BYTE, 0, 0);
        OSMesaDestroyContext(ctx);
        unsetenv("GLSHIM_BACKEND");
    }
}

TEST_F(Selection, EnvironmentCoreTurnsCompatibilityCreationIntoCore) {
    setenv("GLSHIM_BACKEND", "core", 1);
    OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 0, nullptr);
    ASSERT_NE(ctx, nullptr);
    bool core = false;
    const Image img = renderInto(ctx, sceneFlatSpot, &core);
    EXPECT_TRUE(core);
    expectSameAsForward(img, sceneFlatSpot, "GLSHIM_BACKEND=core");

    OSMesaContext plain = OSMesaCreateContext(OSMESA_RGBA, nullptr);
    ASSERT_NE(plain, nullptr);
    const Image img2 = renderInto(plain, sceneDepthColorMaterial, &core);
    EXPECT_TRUE(core);
    expectSameAsForward(img2, sceneDepthColorMaterial, "GLSHIM_BACKEND=core, OSMesaCreateContext");
}

TEST_F(Selection, DefaultCompatibilityContextGetsTheForwardBackend) {
    OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 0, nullptr);
    ASSERT_NE(ctx, nullptr);
    std::vector<unsigned char> buffer(static_cast<std::size_t>(kSize) * kSize * 4);
    ASSERT_EQ(OSMesaMakeCurrent(ctx, buffer.data(), GL_UNSIGNED_BYTE, kSize, kSize), GL_TRUE);
    EXPECT_FALSE(coreProfile());
    glFogf(GL_FOG_START, 3.0f);  // forwarded: the forward backend passes legacy commands on
    GLfloat start = 0.0f;
    driverProc<void (*)(GLenum, GLfloat*)>("glGetFloatv")(GL_FOG_START, &start);
    EXPECT_EQ(start, 3.0f);
    OSMesaMakeCurrent(nullptr, nullptr, GL_UNSIGNED_BYTE, 0, 0);
    OSMesaDestroyContext(ctx);
}

TEST_F(Selection, EnvironmentCoreOnACompatibilityContextGlshimDidNotCreate) {
    // Created behind glshim's back (the driver's own entry point): only make-current is seen.
    auto create = driverProc<OSMesaContext (*)(GLenum, GLint, GLint, GLint, OSMesaContext)>("OSMesaCreateContextExt");
    OSMesaContext ctx = create(OSMESA_RGBA, 24, 8, 0, nullptr);
    ASSERT_NE(ctx, nullptr);
    setenv("GLSHIM_BACKEND", "core", 1);
    std::vector<unsigned char> buffer(static_cast<std::size_t>(kSize) * kSize * 4);
    ASSERT_EQ(OSMesaMakeCurrent(ctx, buffer.data(), GL_UNSIGNED_BYTE, kSize, kSize), GL_TRUE);
    EXPECT_FALSE(coreProfile());
    int major = 0, minor = 0;
    std::sscanf(reinterpret_cast<const char*>(glGetString(GL_VERSION)), "%d.%d", &major, &minor);
    glFogf(GL_FOG_START, 3.0f);
    GLfloat start = 0.0f;
    driverProc<void (*)(GLenum, GLfloat*)>("glGetFloatv")(GL_FOG_START, &start);
    if (major > 3 || (major == 3 && minor >= 3)) {
        EXPECT_EQ(start, 0.0f) << "the core backend drops glFog even on a compatibility context";
        sceneCullClockwise();
        const Image img = readBack();
        expectSameAsForward(img, sceneCullClockwise, "GLSHIM_BACKEND=core on a compatibility context");
    } else {
        EXPECT_EQ(start, 3.0f) << "below GL 3.3 the forward backend is kept";
    }
    OSMesaMakeCurrent(nullptr, nullptr, GL_UNSIGNED_BYTE, 0, 0);
    OSMesaDestroyContext(ctx);
}

}  // namespace
}  // namespace glshim::test
