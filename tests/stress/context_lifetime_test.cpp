// Issue 18.4: context lifetime under misuse (EGL 1.4 §3.7.1, §3.7.3; GLX 1.4 §3.3.7): a release unbinds the driver's context, a context current on another thread cannot be made current, a driver context destroyed while current elsewhere lives until released, and contexts too large to make fail cleanly.
#include <GL/gl.h>
#include <GL/osmesa.h>
#include <gtest/gtest.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <condition_variable>
#include <mutex>
#include <thread>
#include <vector>

#include "glshim/glshim.h"

namespace {

// Steps two threads take in turn: one advances to a step, the other awaits it.
class Steps {
  public:
    void advance(int to) {
        std::lock_guard<std::mutex> lock(m_);
        step_ = to;
        cv_.notify_all();
    }
    void await(int step) {
        std::unique_lock<std::mutex> lock(m_);
        cv_.wait(lock, [&] { return step_ >= step; });
    }

  private:
    std::mutex m_;
    std::condition_variable cv_;
    int step_ = 0;
};

// The OSMesa context the driver has current on the calling thread, asked of the driver itself.
void* driverCurrentOSMesa() {
    using GetCurrent = void* (*)();
    auto f = reinterpret_cast<GetCurrent>(glshimDriverProcAddress("OSMesaGetCurrentContext"));
    return f ? f() : nullptr;
}

GlshimContext* headless(int width, int height) {
    const GlshimContextDesc desc{GLSHIM_BACKEND_FORWARD, width, height};
    return glshimCreateContext(&desc);
}

GlshimContext* capture() {
    const GlshimContextDesc desc{GLSHIM_BACKEND_CAPTURE, 16, 16};
    return glshimCreateContext(&desc);
}

// GL calls a thread makes with no context: each is ignored, none reaches a driver context.
void expectNoContextCallsAreHarmless() {
    EXPECT_EQ(glshimGetCurrentContext(), nullptr);
    EXPECT_EQ(driverCurrentOSMesa(), nullptr);
    glClearColor(1.0f, 0.0f, 0.0f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    glEnable(GL_LIGHTING);
    glBegin(GL_TRIANGLES);
    glVertex3f(0.0f, 0.0f, 0.0f);
    glVertex3f(1.0f, 0.0f, 0.0f);
    glVertex3f(0.0f, 1.0f, 0.0f);
    glEnd();
    glFinish();
    EXPECT_EQ(glIsEnabled(GL_LIGHTING), GL_FALSE);
    EXPECT_EQ(glGetString(GL_VERSION), nullptr);
    EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));
    EXPECT_EQ(glshimGetCurrentContext(), nullptr);
    EXPECT_EQ(driverCurrentOSMesa(), nullptr);
}

// The first pixel of the current context's framebuffer after a clear to (r, g, b).
std::vector<unsigned char> clearAndRead(float r, float g, float b) {
    glClearColor(r, g, b, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    std::vector<unsigned char> px(4, 7);
    glshimReadPixels(0, 0, 1, 1, px.data());
    return px;
}

const std::vector<unsigned char> kRed = {255, 0, 0, 255}, kGreen = {0, 255, 0, 255}, kBlue = {0, 0, 255, 255};

TEST(ContextLifetime, ReleaseUnbindsTheHeadlessDriverContextOfTheThread) {
    GlshimContext* ctx = headless(16, 16);
    if (!ctx) GTEST_SKIP() << "no OSMesa: no headless context";
    Steps steps;
    std::thread user([&] {
        EXPECT_EQ(glshimMakeCurrent(ctx), 1);
        EXPECT_NE(driverCurrentOSMesa(), nullptr);
        EXPECT_EQ(clearAndRead(0, 0, 1), kBlue);
        EXPECT_EQ(glshimMakeCurrent(nullptr), 1);
        EXPECT_EQ(driverCurrentOSMesa(), nullptr);  // the driver's context went with glshim's
        steps.advance(1);
        steps.await(2);  // the main thread has destroyed the released context
        expectNoContextCallsAreHarmless();
    });
    steps.await(1);
    glshimDestroyContext(ctx);
    steps.advance(2);
    user.join();
}

TEST(ContextLifetime, SwitchingFromAHeadlessToAGlshimOnlyContextUnbindsTheDriverContext) {
    GlshimContext* ctx = headless(16, 16);
    if (!ctx) GTEST_SKIP() << "no OSMesa: no headless context";
    GlshimContext* other = capture();
    ASSERT_NE(other, nullptr);
    ASSERT_EQ(glshimMakeCurrent(ctx), 1);
    EXPECT_NE(driverCurrentOSMesa(), nullptr);
    ASSERT_EQ(glshimMakeCurrent(other), 1);
    EXPECT_EQ(driverCurrentOSMesa(), nullptr);
    glshimDestroyContext(ctx);
    glEnable(GL_LIGHTING);
    EXPECT_EQ(glIsEnabled(GL_LIGHTING), GL_TRUE);
    EXPECT_EQ(glshimMakeCurrent(nullptr), 1);
    glshimDestroyContext(other);
    expectNoContextCallsAreHarmless();
}

// glshimMakeCurrent of a context another thread has current returns 0; both threads keep what
// they had (EGL_BAD_ACCESS semantics).
void expectMakeCurrentElsewhereFails(GlshimContext* mine, GlshimContext* theirs) {
    Steps steps;
    void* theirDriver = nullptr;
    std::thread holder([&] {
        ASSERT_EQ(glshimMakeCurrent(theirs), 1);
        theirDriver = driverCurrentOSMesa();
        glEnable(GL_LIGHT5);
        steps.advance(1);
        steps.await(2);  // the main thread tried to take it
        EXPECT_EQ(glshimGetCurrentContext(), theirs);
        EXPECT_EQ(driverCurrentOSMesa(), theirDriver);
        EXPECT_EQ(glIsEnabled(GL_LIGHT5), GL_TRUE);
        EXPECT_EQ(glIsEnabled(GL_LIGHT6), GL_FALSE);
        EXPECT_EQ(glshimMakeCurrent(nullptr), 1);
        steps.advance(3);
    });
    ASSERT_EQ(glshimMakeCurrent(mine), 1);
    glEnable(GL_LIGHT6);
    void* const myDriver = driverCurrentOSMesa();
    steps.await(1);
    EXPECT_EQ(glshimMakeCurrent(theirs), 0);
    EXPECT_EQ(glshimGetCurrentContext(), mine);
    EXPECT_EQ(driverCurrentOSMesa(), myDriver);
    EXPECT_EQ(glIsEnabled(GL_LIGHT6), GL_TRUE);
    EXPECT_EQ(glIsEnabled(GL_LIGHT5), GL_FALSE);
    EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));
    steps.advance(2);
    steps.await(3);
    // Released there: now it can be made current here, with its state.
    EXPECT_EQ(glshimMakeCurrent(theirs), 1);
    EXPECT_EQ(glIsEnabled(GL_LIGHT5), GL_TRUE);
    EXPECT_EQ(glshimMakeCurrent(nullptr), 1);
    holder.join();
}

TEST(ContextLifetime, MakeCurrentOfAContextCurrentOnAnotherThreadFailsAndChangesNothing) {
    GlshimContext* mine = capture();
    GlshimContext* theirs = capture();
    ASSERT_NE(mine, nullptr);
    ASSERT_NE(theirs, nullptr);
    expectMakeCurrentElsewhereFails(mine, theirs);
    glshimDestroyContext(mine);
    glshimDestroyContext(theirs);
}

TEST(ContextLifetime, MakeCurrentOfAHeadlessContextCurrentOnAnotherThreadFailsAndChangesNothing) {
    GlshimContext* mine = headless(16, 16);
    GlshimContext* theirs = headless(16, 16);
    if (!mine || !theirs) GTEST_SKIP() << "no OSMesa: no headless context";
    expectMakeCurrentElsewhereFails(mine, theirs);
    glshimDestroyContext(mine);
    glshimDestroyContext(theirs);
}

// OSMesa itself lets a context be current on two threads; glshim's state for it is bound on the
// first only (the second thread's calls reach the driver as issued).
TEST(ContextLifetime, InterposedMakeCurrentOfAContextCurrentElsewhereDoesNotShareGlshimState) {
    OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 0, nullptr);
    if (!ctx) GTEST_SKIP() << "no OSMesa";
    std::vector<unsigned char> theirBuffer(16 * 16 * 4), myBuffer(16 * 16 * 4);
    Steps steps;
    GlshimContext* handle = nullptr;
    std::thread holder([&] {
        ASSERT_EQ(OSMesaMakeCurrent(ctx, theirBuffer.data(), GL_UNSIGNED_BYTE, 16, 16), GL_TRUE);
        handle = glshimGetCurrentContext();
        EXPECT_NE(handle, nullptr);
        glEnable(GL_LIGHT4);
        steps.advance(1);
        steps.await(2);
        EXPECT_EQ(glshimGetCurrentContext(), handle);
        EXPECT_EQ(glIsEnabled(GL_LIGHT4), GL_TRUE);
        OSMesaMakeCurrent(nullptr, nullptr, GL_UNSIGNED_BYTE, 0, 0);
        EXPECT_EQ(glshimGetCurrentContext(), nullptr);
        steps.advance(3);
    });
    steps.await(1);
    OSMesaMakeCurrent(ctx, myBuffer.data(), GL_UNSIGNED_BYTE, 16, 16);  // the driver's answer stands
    EXPECT_EQ(glshimGetCurrentContext(), nullptr);
    OSMesaMakeCurrent(nullptr, nullptr, GL_UNSIGNED_BYTE, 0, 0);
    steps.advance(2);
    steps.await(3);
    ASSERT_EQ(OSMesaMakeCurrent(ctx, myBuffer.data(), GL_UNSIGNED_BYTE, 16, 16), GL_TRUE);
    EXPECT_EQ(glshimGetCurrentContext(), handle);
    EXPECT_EQ(glIsEnabled(GL_LIGHT4), GL_TRUE);
    OSMesaMakeCurrent(nullptr, nullptr, GL_UNSIGNED_BYTE, 0, 0);
    holder.join();
    OSMesaDestroyContext(ctx);
}

// The thread that has the driver context current keeps drawing into it after another thread
// destroyed it; `release` is how the thread lets go (then the destruction happens).
void expectOSMesaDestroyWaitsForRelease(void (*release)()) {
    OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 0, nullptr);
    if (!ctx) GTEST_SKIP() << "no OSMesa";
    std::vector<unsigned char> buffer(16 * 16 * 4);
    Steps steps;
    std::thread user([&] {
        ASSERT_EQ(OSMesaMakeCurrent(ctx, buffer.data(), GL_UNSIGNED_BYTE, 16, 16), GL_TRUE);
        ASSERT_NE(glshimGetCurrentContext(), nullptr);
        glEnable(GL_LIGHT0);
        EXPECT_EQ(clearAndRead(0, 0, 1), kBlue);
        steps.advance(1);
        steps.await(2);  // the main thread has destroyed it
        EXPECT_EQ(driverCurrentOSMesa(), static_cast<void*>(ctx));
        EXPECT_EQ(glIsEnabled(GL_LIGHT0), GL_TRUE);
        glEnable(GL_LIGHTING);
        glBegin(GL_TRIANGLES);
        glNormal3f(0.0f, 0.0f, 1.0f);
        glVertex3f(0.5f, 0.5f, 0.0f);
        glVertex3f(0.9f, 0.5f, 0.0f);
        glVertex3f(0.5f, 0.9f, 0.0f);
        glEnd();
        EXPECT_EQ(clearAndRead(0, 1, 0), kGreen);
        EXPECT_EQ(buffer[0], 0);
        EXPECT_EQ(buffer[1], 255);
        EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));
        release();
    });
    steps.await(1);
    OSMesaDestroyContext(ctx);
    steps.advance(2);
    user.join();
}

TEST(ContextLifetime, OSMesaDestroyOfAContextCurrentOnAnotherThreadWaitsForItsRelease) {
    expectOSMesaDestroyWaitsForRelease([] {
        EXPECT_EQ(OSMesaMakeCurrent(nullptr, nullptr, GL_UNSIGNED_BYTE, 0, 0), GL_TRUE);
        expectNoContextCallsAreHarmless();
    });
}

TEST(ContextLifetime, OSMesaDestroyOfAContextCurrentOnAnotherThreadWaitsForThatThreadToEnd) {
    expectOSMesaDestroyWaitsForRelease([] {});
}

TEST(ContextLifetime, OSMesaDestroyOfAContextMadeCurrentAgainOnItsThreadWaitsForItsRelease) {
    // The holder makes the destroyed context current again (its driver context still lives):
    // it keeps glshim's state for it, and the destruction still waits for the release.
    expectOSMesaDestroyWaitsForRelease([] {
        GlshimContext* before = glshimGetCurrentContext();
        void* driver = driverCurrentOSMesa();
        std::vector<unsigned char> other(16 * 16 * 4);
        ASSERT_EQ(OSMesaMakeCurrent(static_cast<OSMesaContext>(driver), other.data(), GL_UNSIGNED_BYTE, 16, 16),
                  GL_TRUE);
        EXPECT_EQ(glshimGetCurrentContext(), before);
        EXPECT_EQ(glIsEnabled(GL_LIGHT0), GL_TRUE);
        EXPECT_EQ(clearAndRead(1, 0, 0), kRed);
        EXPECT_EQ(OSMesaMakeCurrent(nullptr, nullptr, GL_UNSIGNED_BYTE, 0, 0), GL_TRUE);
        expectNoContextCallsAreHarmless();
    });
}

// A drawable the driver cannot make (wider than llvmpipe's 16384) makes glshimMakeCurrent fail
// with the previous binding, glshim's and the driver's, left as it was.
TEST(ContextLifetime, MakeCurrentThatTheDriverRefusesReturnsZeroAndKeepsThePreviousContext) {
    GlshimContext* before = headless(16, 16);
    if (!before) GTEST_SKIP() << "no OSMesa: no headless context";
    ASSERT_EQ(glshimMakeCurrent(before), 1);
    glEnable(GL_LIGHT7);
    EXPECT_EQ(clearAndRead(1, 0, 0), kRed);
    void* const driverBefore = driverCurrentOSMesa();
    GlshimContext* big = headless(20000, 20000);
    if (!big) GTEST_SKIP() << "a 20000x20000 buffer could not be allocated";
    for (int attempt = 0; attempt < 2; ++attempt) {  // the second knows the answer already
        EXPECT_EQ(glshimMakeCurrent(big), 0);
        EXPECT_EQ(glshimGetCurrentContext(), before);
        EXPECT_EQ(driverCurrentOSMesa(), driverBefore);
        EXPECT_EQ(glIsEnabled(GL_LIGHT7), GL_TRUE);
        EXPECT_EQ(clearAndRead(0, 1, 0), kGreen);
        EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));
    }
    glshimDestroyContext(big);
    EXPECT_EQ(glshimGetCurrentContext(), before);
    EXPECT_EQ(glshimMakeCurrent(nullptr), 1);
    glshimDestroyContext(before);
    expectNoContextCallsAreHarmless();
}

#ifndef GLSHIM_TEST_UNDER_SANITIZER
// In the child: 0 if the contexts too large for the bounded address space are NULL and a small
// one still works. noexcept: an exception that escapes glshim is an abort, a failure.
int makeTooLargeContexts() noexcept {
    const rlim_t limit = rlim_t{2} << 30;
    const rlimit lim{limit, limit};
    if (setrlimit(RLIMIT_AS, &lim) != 0) return 3;
    for (GlshimBackend backend : {GLSHIM_BACKEND_FORWARD, GLSHIM_BACKEND_CORE}) {
        const GlshimContextDesc desc{backend, 100000, 100000};
        if (glshimCreateContext(&desc) != nullptr) return 1;
    }
    GlshimContext* small = headless(16, 16);
    if (!small || glshimMakeCurrent(small) != 1) return 2;
    glshimMakeCurrent(nullptr);
    glshimDestroyContext(small);
    return 0;
}
#endif

// glshimCreateContext whose buffer cannot be allocated returns NULL (no std::bad_alloc escapes),
// in a child process whose address space is bounded so that the failure is certain.
TEST(ContextLifetime, ContextTooLargeToAllocateIsNull) {
#ifdef GLSHIM_TEST_UNDER_SANITIZER
    GTEST_SKIP() << "sanitizers reserve address space: RLIMIT_AS cannot bound an allocation";
#else
    GlshimContext* probe = headless(16, 16);
    if (!probe) GTEST_SKIP() << "no OSMesa: no headless context";
    glshimDestroyContext(probe);
    const pid_t pid = fork();
    ASSERT_GE(pid, 0);
    if (pid == 0) _exit(makeTooLargeContexts());
    int status = 0;
    ASSERT_EQ(waitpid(pid, &status, 0), pid);
    ASSERT_TRUE(WIFEXITED(status)) << "the child died of signal " << (WIFSIGNALED(status) ? WTERMSIG(status) : 0);
    EXPECT_EQ(WEXITSTATUS(status), 0) << "1: a context was made; 2: a small context failed; 3: no rlimit";
#endif
}

}  // namespace
