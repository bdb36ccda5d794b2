// Per-context state through the forward backend: two headless contexts with different lighting,
// interleaved on one thread and used from two threads at once (issue 4 tests).
#include <GL/gl.h>
#include <gtest/gtest.h>

#include <atomic>
#include <thread>
#include <vector>

#include "glshim/glshim.h"

namespace {

constexpr int kSize = 32;

// Light 0 with diffuse d lights a facing quad to 0.2·0.2 + 0.8·d (spec notes §1.8 item 1 scaled).
int expectedByte(float d) { return static_cast<int>(255.0 * (0.04 + 0.8 * d) + 0.5); }

void setUpLighting(float diffuse) {
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    const GLfloat c[4] = {diffuse, diffuse, diffuse, 1.0f};
    glLightfv(GL_LIGHT0, GL_DIFFUSE, c);
}

int drawAndRead() {
    glClearColor(0, 0, 0, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    glBegin(GL_QUADS);
    glNormal3f(0, 0, 1);
    glVertex2f(-1, -1);
    glVertex2f(1, -1);
    glVertex2f(1, 1);
    glVertex2f(-1, 1);
    glEnd();
    std::vector<unsigned char> px(4 * kSize * kSize);
    if (!glshimReadPixels(0, 0, kSize, kSize, px.data())) return -1;
    return px[4 * (kSize * kSize / 2 + kSize / 2)];
}

GlshimContext* makeForward() {
    GlshimContextDesc d{GLSHIM_BACKEND_FORWARD, kSize, kSize};
    return glshimCreateContext(&d);
}

TEST(Contexts, TwoContextsInterleavedOnOneThreadKeepTheirOwnLighting) {
    GlshimContext* a = makeForward();
    GlshimContext* b = makeForward();
    ASSERT_NE(a, nullptr);
    ASSERT_NE(b, nullptr);
    glshimMakeCurrent(a);
    setUpLighting(1.0f);
    glshimMakeCurrent(b);
    setUpLighting(0.5f);
    for (int round = 0; round < 3; ++round) {
        glshimMakeCurrent(a);
        EXPECT_NEAR(drawAndRead(), expectedByte(1.0f), 1) << "round " << round;
        GLfloat d[4];
        glGetLightfv(GL_LIGHT0, GL_DIFFUSE, d);
        EXPECT_EQ(d[0], 1.0f);
        glshimMakeCurrent(b);
        EXPECT_NEAR(drawAndRead(), expectedByte(0.5f), 1) << "round " << round;
        glGetLightfv(GL_LIGHT0, GL_DIFFUSE, d);
        EXPECT_EQ(d[0], 0.5f);
    }
    glshimMakeCurrent(nullptr);
    glshimDestroyContext(a);
    glshimDestroyContext(b);
}

TEST(Contexts, TwoThreadsLightConcurrentlyEachInItsOwnContext) {
    std::atomic<int> failures{0};
    auto worker = [&failures](float diffuse) {
        GlshimContext* c = makeForward();
        if (!c) {
            ++failures;
            return;
        }
        glshimMakeCurrent(c);
        setUpLighting(diffuse);
        for (int i = 0; i < 20; ++i)
            if (std::abs(drawAndRead() - expectedByte(diffuse)) > 1) ++failures;
        if (glshimGetCurrentContext() != c) ++failures;
        glshimMakeCurrent(nullptr);
        glshimDestroyContext(c);
    };
    std::thread t1(worker, 1.0f), t2(worker, 0.25f);
    t1.join();
    t2.join();
    EXPECT_EQ(failures.load(), 0);
}

TEST(Contexts, CallsWithoutACurrentContextAreIgnored) {
    glshimMakeCurrent(nullptr);
    glEnable(GL_LIGHTING);
    glLightf(GL_LIGHT0, GL_SPOT_EXPONENT, 3.0f);
    EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));
    EXPECT_EQ(glIsEnabled(GL_LIGHTING), GL_FALSE);
}

}  // namespace
