// Issue 18.1: running out of memory on any path is GL_OUT_OF_MEMORY, never an abort, and the
// context stays usable. Each case runs in a child process (fork) whose address space is capped
// (setrlimit(RLIMIT_AS), soft limit only) a little above what it uses once its data is set up;
// the child then lifts the cap and checks that the context still draws. A child killed by a
// signal (std::terminate's abort, a crash) fails the test. Under a sanitizer, whose shadow
// memory reserves terabytes of address space, the cap cannot be set, and the tests skip.
#include <GL/gl.h>
#include <gtest/gtest.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <climits>
#include <cstddef>
#include <cstdio>
#include <functional>
#include <vector>

#include "common/process_memory.hpp"
#include "glshim/glshim.h"

namespace glshim::test {
namespace {

// The child's checks: each failure prints and makes the exit status non-zero.
struct Child {
    int failures = 0;
    void expect(bool ok, const char* what) {
        if (ok) return;
        std::fprintf(stderr, "child: FAILED: %s\n", what);
        ++failures;
    }
    // From now on at most `extra` more bytes of address space.
    static bool cap(std::size_t extra) {
        rlimit r{};
        if (getrlimit(RLIMIT_AS, &r) != 0) return false;
        r.rlim_cur = addressSpaceBytes() + extra;
        return setrlimit(RLIMIT_AS, &r) == 0;
    }
    static void uncap() {
        rlimit r{};
        getrlimit(RLIMIT_AS, &r);
        r.rlim_cur = r.rlim_max;
        setrlimit(RLIMIT_AS, &r);
    }
};

// Runs `body` in a child with a fresh capture context current; returns how the child ended.
::testing::AssertionResult inChild(const std::function<void(Child&, GlshimContext*)>& body) {
    std::fflush(nullptr);
    const pid_t pid = fork();
    if (pid < 0) return ::testing::AssertionFailure() << "fork failed";
    if (pid == 0) {
        Child child;
        GlshimContextDesc desc{GLSHIM_BACKEND_CAPTURE, 32, 32};
        GlshimContext* ctx = glshimCreateContext(&desc);
        if (!ctx || glshimMakeCurrent(ctx) != 1) _exit(90);
        glEnable(GL_LIGHTING);
        glEnable(GL_LIGHT0);
        body(child, ctx);
        Child::uncap();
        // The context still works: a lit triangle is drawn, with no error.
        glshimCaptureClear(ctx);
        glBegin(GL_TRIANGLES);
        glNormal3f(0.0f, 0.0f, 1.0f);
        glVertex3f(0.0f, 0.0f, 0.0f);
        glVertex3f(1.0f, 0.0f, 0.0f);
        glVertex3f(0.0f, 1.0f, 0.0f);
        glEnd();
        child.expect(glGetError() == GL_NO_ERROR, "a triangle after the cap draws without error");
        child.expect(glshimCaptureCount(ctx) == 1, "the triangle after the cap reaches the backend");
        glshimMakeCurrent(nullptr);
        glshimDestroyContext(ctx);
        std::fflush(nullptr);
        _exit(child.failures == 0 ? 0 : 1);
    }
    int status = 0;
    if (waitpid(pid, &status, 0) != pid) return ::testing::AssertionFailure() << "waitpid failed";
    if (WIFSIGNALED(status)) return ::testing::AssertionFailure() << "the child died of signal " << WTERMSIG(status);
    if (WEXITSTATUS(status) == 90) return ::testing::AssertionFailure() << "no context in the child";
    if (WEXITSTATUS(status) != 0) return ::testing::AssertionFailure() << "the child's checks failed (see its output)";
    return ::testing::AssertionSuccess();
}

class OutOfMemory : public ::testing::Test {
protected:
    void SetUp() override {
#ifdef GLSHIM_TEST_UNDER_SANITIZER
        GTEST_SKIP() << "an address-space cap cannot be set under a sanitizer";
#endif
    }
};

TEST_F(OutOfMemory, RecordingAListPastTheCapIsGlOutOfMemory) {
    EXPECT_TRUE(inChild([](Child& t, GlshimContext*) {
        glNewList(1, GL_COMPILE);
        glBegin(GL_TRIANGLES);
        t.expect(Child::cap(32 * kMiB), "setrlimit");
        for (int i = 0; i < (4 << 20); ++i) {
            glNormal3f(0.0f, 0.0f, 1.0f);
            glVertex3f(static_cast<float>(i % 3), static_cast<float>(i % 5), 0.0f);
        }
        glEnd();
        glEndList();
        t.expect(glGetError() == GL_OUT_OF_MEMORY, "4M vertices (112 MB kept) under a 32 MiB cap: GL_OUT_OF_MEMORY");
        Child::uncap();
        glCallList(1);  // whatever the list kept runs
        t.expect(glGetError() == GL_NO_ERROR, "the list runs without error");
    }));
}

TEST_F(OutOfMemory, CompilingCallListsOfIntMaxNamesIsGlOutOfMemory) {
    EXPECT_TRUE(inChild([](Child& t, GlshimContext*) {
        const GLuint names[4] = {2, 3, 4, 5};
        glNewList(1, GL_COMPILE);
        t.expect(Child::cap(256 * kMiB), "setrlimit");
        // The copy of 2^31 - 1 names (8 GiB) cannot be made: nothing is read past the names either.
        glCallLists(INT_MAX, GL_UNSIGNED_INT, names);
        glEndList();
        t.expect(glGetError() == GL_OUT_OF_MEMORY, "glCallLists(INT_MAX) compiled: GL_OUT_OF_MEMORY");
        t.expect(glIsList(1) == GL_TRUE, "the list is defined all the same");
    }));
}

// glGenBuffers of more names than glshim can reserve (its own buffer objects: the capture
// backend): GL_OUT_OF_MEMORY, and none of the call's names stays reserved.
TEST_F(OutOfMemory, GenBuffersPastTheCapIsGlOutOfMemoryAndReservesNothing) {
    EXPECT_TRUE(inChild([](Child& t, GlshimContext*) {
        constexpr GLsizei kNames = 1 << 24;  // 64 MiB of names; their reservations need far more
        std::vector<GLuint> names(static_cast<std::size_t>(kNames));
        t.expect(Child::cap(192 * kMiB), "setrlimit");
        glGenBuffers(kNames, names.data());
        t.expect(glGetError() == GL_OUT_OF_MEMORY, "glGenBuffers(2^24) under a 192 MiB cap: GL_OUT_OF_MEMORY");
        Child::uncap();
        GLuint one = 0;
        glGenBuffers(1, &one);
        t.expect(one == names[0], "the next name is the first the failed call had handed out");
    }));
}

TEST_F(OutOfMemory, ReplayingALargeListPastTheCapKeepsTheContextWhole) {
    EXPECT_TRUE(inChild([](Child& t, GlshimContext*) {
        glNewList(1, GL_COMPILE);
        glBegin(GL_TRIANGLES);
        for (int i = 0; i < (1 << 20); ++i) {
            glNormal3f(0.0f, static_cast<float>(i % 7) * 0.1f, 1.0f);
            glVertex3f(static_cast<float>(i % 3), static_cast<float>(i % 5), 0.0f);
        }
        glEnd();
        glEndList();
        t.expect(glGetError() == GL_NO_ERROR, "the list compiles");
        t.expect(Child::cap(16 * kMiB), "setrlimit");
        glCallList(1);
        const GLenum e = glGetError();
        t.expect(e == GL_NO_ERROR || e == GL_OUT_OF_MEMORY, "a replay under the cap draws or is GL_OUT_OF_MEMORY");
        std::fprintf(stderr, "child: the replay under the cap: %s\n", e == GL_NO_ERROR ? "drawn" : "GL_OUT_OF_MEMORY");
    }));
}

TEST_F(OutOfMemory, AnImmediatePolygonPastTheCapIsGlOutOfMemory) {
    EXPECT_TRUE(inChild([](Child& t, GlshimContext*) {
        // Two-sided, on one line: the polygon has no area, its face is not known before glEnd,
        // so glshim keeps its vertices until then (with an area it streams, and only the
        // capture backend's record would grow).
        glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_TRUE);
        t.expect(Child::cap(64 * kMiB), "setrlimit");
        glBegin(GL_POLYGON);
        for (int i = 0; i < (4 << 20); ++i) glVertex2f(static_cast<float>(i % 3), static_cast<float>(2 * (i % 3)));
        glEnd();
        t.expect(glGetError() == GL_OUT_OF_MEMORY, "a 4M-vertex polygon under a 64 MiB cap: GL_OUT_OF_MEMORY");
    }));
}

TEST_F(OutOfMemory, ALargeIndexedDrawPastTheCapKeepsTheContextWhole) {
    EXPECT_TRUE(inChild([](Child& t, GlshimContext*) {
        constexpr int kVertices = 1 << 20;
        std::vector<float> positions(3 * kVertices), normals(3 * kVertices);
        std::vector<GLuint> indices(kVertices);
        for (int i = 0; i < kVertices; ++i) {
            positions[3 * static_cast<std::size_t>(i)] = static_cast<float>(i % 3);
            normals[3 * static_cast<std::size_t>(i) + 2] = 1.0f;
            indices[static_cast<std::size_t>(i)] = static_cast<GLuint>(kVertices - 1 - i);
        }
        glEnableClientState(GL_VERTEX_ARRAY);
        glEnableClientState(GL_NORMAL_ARRAY);
        glVertexPointer(3, GL_FLOAT, 0, positions.data());
        glNormalPointer(GL_FLOAT, 0, normals.data());
        t.expect(Child::cap(8 * kMiB), "setrlimit");
        glDrawElements(GL_TRIANGLES, kVertices - 1, GL_UNSIGNED_INT, indices.data());
        const GLenum e = glGetError();
        t.expect(e == GL_NO_ERROR || e == GL_OUT_OF_MEMORY, "an indexed draw under the cap draws or is GL_OUT_OF_MEMORY");
        std::fprintf(stderr, "child: the indexed draw under the cap: %s\n", e == GL_NO_ERROR ? "drawn" : "GL_OUT_OF_MEMORY");
        Child::uncap();
        glDisableClientState(GL_VERTEX_ARRAY);
        glDisableClientState(GL_NORMAL_ARRAY);
    }));
}

}  // namespace
}  // namespace glshim::test
