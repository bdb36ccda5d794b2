// Issue 7.3: contexts on several threads (the TSan suite's target): concurrent lighting in separate contexts, context switches, a context handed between threads, and destruction while current elsewhere (GL 2.1 §2.1: state is per context; EGL/GLX: deletion deferred until not current).
#include <GL/gl.h>
#include <GL/glext.h>
#include <gtest/gtest.h>

#include <atomic>
#include <condition_variable>
#include <cstring>
#include <mutex>
#include <thread>
#include <vector>

#include "glshim/glshim.h"

namespace {

// A lighting state that differs per `variant`, set on the current context.
void setUpLighting(int variant) {
    const float k = 0.1f * static_cast<float>(variant + 1);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glEnable(GL_LIGHT1);
    glEnable(GL_NORMALIZE);
    const GLfloat diffuse[4] = {k, 0.5f, 1.0f - k, 1.0f};
    const GLfloat position[4] = {1.0f, 2.0f * k, 3.0f, 1.0f};
    const GLfloat specular[4] = {0.5f, 0.5f, 0.5f, 1.0f};
    glLightfv(GL_LIGHT1, GL_DIFFUSE, diffuse);
    glLightfv(GL_LIGHT1, GL_POSITION, position);
    glLightf(GL_LIGHT1, GL_LINEAR_ATTENUATION, k);
    glMaterialfv(GL_FRONT, GL_SPECULAR, specular);
    glMaterialf(GL_FRONT, GL_SHININESS, 10.0f * static_cast<float>(variant + 1));
    glLightModeli(GL_LIGHT_MODEL_LOCAL_VIEWER, variant % 2);
}

struct Vertices {
    std::vector<float> positions, normals;
};

Vertices makeVertices(std::size_t n) {
    Vertices v;
    for (std::size_t i = 0; i < n; ++i) {
        const float t = 0.001f * static_cast<float>(i);
        for (float c : {t, -0.5f * t, -2.0f, 1.0f}) v.positions.push_back(c);
        for (float c : {0.3f, 0.4f * static_cast<float>(i % 7), 1.0f}) v.normals.push_back(c);
    }
    return v;
}

std::vector<float> lightVertices(const Vertices& v) {
    const int n = static_cast<int>(v.positions.size() / 4);
    std::vector<float> out(static_cast<std::size_t>(n) * 4, -1.0f);
    glshimLightVertices(n, v.positions.data(), v.normals.data(), nullptr, out.data(), nullptr, nullptr, nullptr);
    return out;
}

// The front colors of a glDrawArrays(GL_POINTS) of v through the capture backend.
std::vector<float> drawArrays(GlshimContext* ctx, const Vertices& v) {
    glEnableClientState(GL_VERTEX_ARRAY);
    glEnableClientState(GL_NORMAL_ARRAY);
    glVertexPointer(4, GL_FLOAT, 0, v.positions.data());
    glNormalPointer(GL_FLOAT, 0, v.normals.data());
    glDrawArrays(GL_POINTS, 0, static_cast<GLsizei>(v.positions.size() / 4));
    std::vector<float> out;
    for (int i = 0; i < glshimCaptureCount(ctx); ++i) {
        GlshimCapturedDraw d{};
        if (!glshimCaptureGet(ctx, i, &d)) continue;
        for (int k = 0; k < d.vertex_count; ++k) out.insert(out.end(), d.vertices[k].color, d.vertices[k].color + 4);
    }
    glshimCaptureClear(ctx);
    return out;
}

GlshimContext* makeContext() {
    GlshimContextDesc desc{GLSHIM_BACKEND_CAPTURE, 16, 16};
    return glshimCreateContext(&desc);
}

// Reference results, computed on this thread before any other starts.
struct Expected {
    std::vector<float> lit, drawn, drawnLarge;
};
Expected expectedFor(int variant, const Vertices& small, const Vertices& large) {
    GlshimContext* ctx = makeContext();
    glshimMakeCurrent(ctx);
    setUpLighting(variant);
    Expected e{lightVertices(small), drawArrays(ctx, small), drawArrays(ctx, large)};
    glshimMakeCurrent(nullptr);
    glshimDestroyContext(ctx);
    return e;
}

bool same(const std::vector<float>& a, const std::vector<float>& b) {
    return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(float)) == 0;
}

TEST(Threads, TwoThreadsLightConcurrentlyEachInItsOwnContext) {
    // The large draw (≥ 64k vertices) goes through the kernels' worker pool, which both threads
    // share.
    const Vertices small = makeVertices(1500), large = makeVertices(70000);
    const Expected expected[2] = {expectedFor(0, small, large), expectedFor(1, small, large)};
    ASSERT_FALSE(same(expected[0].lit, expected[1].lit));
    std::atomic<int> failures{0};
    auto worker = [&](int variant) {
        GlshimContext* ctx = makeContext();
        if (!ctx) {
            ++failures;
            return;
        }
        glshimMakeCurrent(ctx);
        setUpLighting(variant);
        for (int i = 0; i < 30; ++i) {
            if (!same(lightVertices(small), expected[variant].lit)) ++failures;
            if (!same(drawArrays(ctx, small), expected[variant].drawn)) ++failures;
            if (i % 10 == 0 && !same(drawArrays(ctx, large), expected[variant].drawnLarge)) ++failures;
            GLfloat d[4] = {0, 0, 0, 0};
            glGetLightfv(GL_LIGHT1, GL_DIFFUSE, d);
            if (d[0] != 0.1f * static_cast<float>(variant + 1)) ++failures;
            if (glGetError() != GL_NO_ERROR) ++failures;
        }
        if (glshimGetCurrentContext() != ctx) ++failures;
        glshimMakeCurrent(nullptr);
        glshimDestroyContext(ctx);
    };
    std::thread a(worker, 0), b(worker, 1);
    a.join();
    b.join();
    EXPECT_EQ(failures.load(), 0);
}

TEST(Threads, EachThreadSwitchesBetweenItsOwnTwoContexts) {
    const Vertices small = makeVertices(700), large = makeVertices(10);
    const Expected expected[4] = {expectedFor(0, small, large), expectedFor(1, small, large),
                                  expectedFor(2, small, large), expectedFor(3, small, large)};
    std::atomic<int> failures{0};
    auto worker = [&](int first) {
        GlshimContext* ctx[2] = {makeContext(), makeContext()};
        for (int k = 0; k < 2; ++k) {
            glshimMakeCurrent(ctx[k]);
            setUpLighting(first + k);
        }
        for (int i = 0; i < 60; ++i) {
            const int k = i % 2;
            glshimMakeCurrent(ctx[k]);
            if (glshimGetCurrentContext() != ctx[k]) ++failures;
            if (!same(lightVertices(small), expected[first + k].lit)) ++failures;
            if (!same(drawArrays(ctx[k], small), expected[first + k].drawn)) ++failures;
        }
        glshimMakeCurrent(nullptr);
        for (GlshimContext* c : ctx) glshimDestroyContext(c);
    };
    std::thread a(worker, 0), b(worker, 2);
    a.join();
    b.join();
    EXPECT_EQ(failures.load(), 0);
}

TEST(Threads, OneContextHandedBackAndForthKeepsItsState) {
    GlshimContext* ctx = makeContext();
    ASSERT_NE(ctx, nullptr);
    std::mutex m;
    std::condition_variable cv;
    int turn = 0;  // whose turn: 0 or 1; the holder makes the context current, then releases it
    constexpr int kRounds = 200;
    std::atomic<int> failures{0};
    auto player = [&](int me) {
        for (int round = me; round < kRounds; round += 2) {
            std::unique_lock<std::mutex> lk(m);
            cv.wait(lk, [&] { return turn == me; });
            glshimMakeCurrent(ctx);
            GLfloat mv[16];
            glGetFloatv(GL_MODELVIEW_MATRIX, mv);
            if (mv[12] != static_cast<float>(round)) ++failures;  // every earlier round translated by 1
            glTranslatef(1.0f, 0.0f, 0.0f);
            glEnable(GL_LIGHTING);
            glBegin(GL_POINTS);
            glVertex3f(0, 0, 0);
            glEnd();
            glshimMakeCurrent(nullptr);
            turn = 1 - me;
            cv.notify_all();
        }
    };
    std::thread a(player, 0), b(player, 1);
    a.join();
    b.join();
    EXPECT_EQ(failures.load(), 0);
    EXPECT_EQ(glshimCaptureCount(ctx), kRounds);
    glshimDestroyContext(ctx);
}

// EGL 1.4 §3.7.1 / GLX: a context destroyed while current on another thread lives until that
// thread releases it; the thread keeps a working context meanwhile.
TEST(Threads, ContextDestroyedWhileCurrentOnAnotherThreadLivesUntilReleased) {
    GlshimContext* ctx = makeContext();
    ASSERT_NE(ctx, nullptr);
    std::mutex m;
    std::condition_variable cv;
    int step = 0;
    std::atomic<int> failures{0};
    std::thread user([&] {
        glshimMakeCurrent(ctx);
        glEnable(GL_LIGHT3);
        {
            std::unique_lock<std::mutex> lk(m);
            step = 1;
            cv.notify_all();
            cv.wait(lk, [&] { return step == 2; });  // the main thread destroys it now
        }
        if (glshimGetCurrentContext() != ctx) ++failures;
        if (glIsEnabled(GL_LIGHT3) != GL_TRUE) ++failures;
        glEnable(GL_LIGHTING);
        glBegin(GL_TRIANGLES);
        for (int i = 0; i < 3000; ++i) glVertex3f(static_cast<float>(i % 3), static_cast<float>(i % 2), 0.0f);
        glEnd();
        if (glGetError() != GL_NO_ERROR) ++failures;
        if (glshimCaptureCount(ctx) < 1) ++failures;
        glshimMakeCurrent(nullptr);  // the last release: the context goes now
    });
    {
        std::unique_lock<std::mutex> lk(m);
        cv.wait(lk, [&] { return step == 1; });
        glshimDestroyContext(ctx);
        step = 2;
        cv.notify_all();
    }
    user.join();
    EXPECT_EQ(failures.load(), 0);
}

TEST(Threads, ThreadExitReleasesItsCurrentContext) {
    // A thread that ends with a context current releases it: destroying it afterwards, or
    // having destroyed it before the thread ended, frees it (LSan) and touches nothing freed (ASan).
    GlshimContext* first = makeContext();
    GlshimContext* second = makeContext();
    ASSERT_NE(first, nullptr);
    ASSERT_NE(second, nullptr);
    std::thread([&] {
        glshimMakeCurrent(first);
        glEnable(GL_LIGHTING);
    }).join();
    glshimDestroyContext(first);

    std::mutex m;
    std::condition_variable cv;
    int step = 0;
    std::thread t([&] {
        glshimMakeCurrent(second);
        std::unique_lock<std::mutex> lk(m);
        step = 1;
        cv.notify_all();
        cv.wait(lk, [&] { return step == 2; });
        glEnable(GL_LIGHT2);  // still current here: destruction waits for the thread to let go
    });
    {
        std::unique_lock<std::mutex> lk(m);
        cv.wait(lk, [&] { return step == 1; });
        glshimDestroyContext(second);
        step = 2;
    }
    cv.notify_all();
    t.join();
    EXPECT_EQ(glshimGetCurrentContext(), nullptr);
}

}  // namespace
