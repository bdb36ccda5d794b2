// Issue 7.4: hostile and careless use of the API: each case raises the error the spec names (GL 2.1 §2.5, §2.6.3, §2.9, §5.4, §6.1.15) and changes nothing else, reads nothing outside the arrays it is given, and never crashes.
#include <GL/gl.h>
#include <GL/glext.h>
#include <gtest/gtest.h>

#include <array>
#include <climits>
#include <cstdint>
#include <cstring>
#include <string>
#include <vector>

#include "api/state_snapshot.hpp"
#include "glshim/glshim.h"

namespace glshim::test {
namespace {

using snapshot::captureState;
using snapshot::errorName;
using snapshot::sameState;
using snapshot::StateSnapshot;

class HostileUse : public ::testing::Test {
protected:
    void SetUp() override {
        GlshimContextDesc desc{GLSHIM_BACKEND_CAPTURE, 64, 64};
        ctx_ = glshimCreateContext(&desc);
        ASSERT_NE(ctx_, nullptr);
        glshimMakeCurrent(ctx_);
        snapshot::applyDistinctState(1);  // "unchanged" must mean unchanged from non-initial values
        ASSERT_EQ(errorName(glGetError()), "GL_NO_ERROR");
    }
    void TearDown() override {
        glshimMakeCurrent(nullptr);
        glshimDestroyContext(ctx_);
    }

    // Vertices the capture backend received since the last call.
    int capturedVertices() {
        int n = 0;
        for (int i = 0; i < glshimCaptureCount(ctx_); ++i) {
            GlshimCapturedDraw d{};
            if (glshimCaptureGet(ctx_, i, &d)) n += d.vertex_count;
        }
        glshimCaptureClear(ctx_);
        return n;
    }

    // `expected` is the error; the state must equal `before` and nothing must have been drawn.
    void expectRejected(const StateSnapshot& before, GLenum expected, const std::string& what) {
        EXPECT_EQ(errorName(glGetError()), errorName(expected)) << what;
        EXPECT_EQ(errorName(glGetError()), "GL_NO_ERROR") << what << ": a second error was latched";
        EXPECT_TRUE(sameState(before, captureState())) << what;
        EXPECT_EQ(capturedVertices(), 0) << what;
    }

    GlshimContext* ctx_ = nullptr;
};

// ---- Begin/End (GL 2.1 §2.6.3) -----------------------------------------------------------

TEST_F(HostileUse, EndWithoutBeginIsInvalidOperationAndChangesNothing) {
    const StateSnapshot before = captureState();
    glEnd();
    expectRejected(before, GL_INVALID_OPERATION, "glEnd without glBegin");
    glBegin(GL_POINTS);
    glVertex3f(0, 0, 0);
    glEnd();
    EXPECT_EQ(capturedVertices(), 1);
    glEnd();  // a second glEnd after a complete primitive
    expectRejected(before, GL_INVALID_OPERATION, "second glEnd");
}

TEST_F(HostileUse, NestedBeginIsInvalidOperationAndTheOpenPrimitiveContinues) {
    const StateSnapshot before = captureState();
    glBegin(GL_POINTS);
    glVertex3f(0, 0, 0);
    glBegin(GL_TRIANGLES);  // ignored: the points go on
    glVertex3f(1, 0, 0);
    glBegin(0xFFFF);  // a bad mode inside Begin/End: INVALID_OPERATION comes first, and only one sticks
    glVertex3f(0, 1, 0);
    glEnd();
    EXPECT_EQ(errorName(glGetError()), "GL_INVALID_OPERATION");
    EXPECT_EQ(errorName(glGetError()), "GL_NO_ERROR");
    EXPECT_TRUE(sameState(before, captureState()));
    ASSERT_EQ(glshimCaptureCount(ctx_), 1);
    GlshimCapturedDraw d{};
    ASSERT_TRUE(glshimCaptureGet(ctx_, 0, &d));
    EXPECT_EQ(d.source_mode, static_cast<unsigned>(GL_POINTS));
    EXPECT_EQ(d.vertex_count, 3);
}

TEST_F(HostileUse, RectInsideBeginEndIsInvalidOperationAndThePrimitiveStaysOpen) {
    // GL 2.1 §2.6.3: glRect is not allowed between Begin and End; the failing command is ignored,
    // so its own glEnd must not close the open primitive.
    const StateSnapshot before = captureState();
    glBegin(GL_POINTS);
    glVertex3f(0, 0, 0);
    glRectf(0, 0, 1, 1);
    glVertex3f(1, 0, 0);
    glEnd();
    EXPECT_EQ(errorName(glGetError()), "GL_INVALID_OPERATION");
    EXPECT_EQ(errorName(glGetError()), "GL_NO_ERROR") << "the primitive was closed by glRect's glEnd";
    EXPECT_TRUE(sameState(before, captureState()));
    ASSERT_EQ(glshimCaptureCount(ctx_), 1);
    GlshimCapturedDraw d{};
    ASSERT_TRUE(glshimCaptureGet(ctx_, 0, &d));
    EXPECT_EQ(d.source_mode, static_cast<unsigned>(GL_POINTS));
    EXPECT_EQ(d.vertex_count, 2);
}

// ---- glCallLists: bad types, bad counts, huge counts (GL 2.1 §5.4) -------------------------

class HostileLists : public HostileUse {
protected:
    void SetUp() override {
        HostileUse::SetUp();
        glMatrixMode(GL_MODELVIEW);
        glLoadIdentity();
        // List kStep translates by (1,0,0): the modelview's x translation counts executions.
        glNewList(kStep, GL_COMPILE);
        glTranslatef(1.0f, 0.0f, 0.0f);
        glEndList();
        ASSERT_EQ(errorName(glGetError()), "GL_NO_ERROR");
    }
    static float executions() {
        GLfloat m[16];
        glGetFloatv(GL_MODELVIEW_MATRIX, m);
        return m[12];
    }
    static constexpr GLuint kStep = 5;
};

TEST_F(HostileLists, CallListsWithABadTypeIsInvalidEnumAndRunsNothing) {
    const GLubyte names[8] = {kStep, kStep, kStep, kStep, kStep, kStep, kStep, kStep};
    const StateSnapshot before = captureState();
    for (GLenum type : {GLenum{0}, GLenum{GL_DOUBLE}, GLenum{GL_4_BYTES + 1}, GLenum{GL_BYTE - 1}, GLenum{0xFFFFFFFFu},
                        GLenum{GL_HALF_FLOAT}}) {
        glCallLists(1, type, names);
        expectRejected(before, GL_INVALID_ENUM, "glCallLists type 0x" + std::to_string(type));
        glCallLists(0, type, nullptr);  // the type is checked before the empty-call shortcut
        expectRejected(before, GL_INVALID_ENUM, "empty glCallLists with a bad type");
    }
    glCallLists(-1, GL_UNSIGNED_BYTE, names);
    expectRejected(before, GL_INVALID_VALUE, "negative count");
    glCallLists(INT_MIN, GL_UNSIGNED_BYTE, names);
    expectRejected(before, GL_INVALID_VALUE, "INT_MIN count");
    glCallLists(8, GL_UNSIGNED_BYTE, nullptr);
    expectRejected(before, GL_INVALID_VALUE, "NULL names (a glshim guard)");
    // Compiled: the list records the call and raises the error each time it runs (GL 2.1 §5.4).
    glNewList(9, GL_COMPILE);
    glCallLists(1, GL_DOUBLE, names);
    glCallLists(-3, GL_UNSIGNED_BYTE, names);
    glEndList();
    EXPECT_EQ(errorName(glGetError()), "GL_NO_ERROR");
    const StateSnapshot compiled = captureState();
    glCallList(9);
    expectRejected(compiled, GL_INVALID_ENUM, "compiled bad glCallLists");
}

// The offset an element of a glCallLists array stands for (GL 2.1 §5.4): big-endian bytes for the
// GL_n_BYTES types, signed types sign-extended to the 32-bit name arithmetic.
std::uint32_t decode(GLenum type, const std::uint8_t* p) {
    switch (type) {
        case GL_UNSIGNED_INT: { std::uint32_t v; std::memcpy(&v, p, 4); return v; }
        case GL_SHORT: { std::int16_t v; std::memcpy(&v, p, 2); return static_cast<std::uint32_t>(static_cast<std::int32_t>(v)); }
        case GL_UNSIGNED_SHORT: { std::uint16_t v; std::memcpy(&v, p, 2); return v; }
        case GL_2_BYTES: return static_cast<std::uint32_t>(p[0]) << 8 | p[1];
        case GL_3_BYTES: return static_cast<std::uint32_t>(p[0]) << 16 | static_cast<std::uint32_t>(p[1]) << 8 | p[2];
        default: return static_cast<std::uint32_t>(p[0]) << 24 | static_cast<std::uint32_t>(p[1]) << 16 |
                        static_cast<std::uint32_t>(p[2]) << 8 | p[3];  // GL_4_BYTES
    }
}

TEST_F(HostileLists, CallListsWithHugeCountsReadsExactlyItsArrayAndRunsOnlyDefinedLists) {
    // 2^20 names of each width in exactly sized heap arrays (ASan sees a read one past the end),
    // through a list base that wraps: base + offset names kStep for offset 21 (mod 2^32), and
    // only then; every other name is undefined and does nothing.
    constexpr GLsizei kCount = 1 << 20;
    constexpr GLuint kCompiled = 0x7FFFFFFFu;
    const GLuint base = 0xFFFFFFF0u;
    glListBase(base);
    struct Width {
        GLenum type;
        size_t bytes;
    };
    for (const Width w : {Width{GL_UNSIGNED_INT, 4}, Width{GL_4_BYTES, 4}, Width{GL_3_BYTES, 3},
                          Width{GL_2_BYTES, 2}, Width{GL_UNSIGNED_SHORT, 2}, Width{GL_SHORT, 2}}) {
        std::vector<std::uint8_t> names(static_cast<size_t>(kCount) * w.bytes);
        std::uint32_t state = 12345u;
        for (std::uint8_t& b : names) {
            state = state * 1664525u + 1013904223u;
            b = static_cast<std::uint8_t>(state >> 24);
        }
        int hits = 0;
        for (GLsizei i = 0; i < kCount; ++i) {
            std::uint8_t* p = &names[static_cast<size_t>(i) * w.bytes];
            if (i % 997 == 0) {  // a hit: offset 21 in this width
                std::memset(p, 0, w.bytes);
                p[w.type == GL_UNSIGNED_INT || w.type == GL_SHORT || w.type == GL_UNSIGNED_SHORT ? 0 : w.bytes - 1] = 21;
            }
            if (base + decode(w.type, p) == kCompiled) p[0] ^= 1u;  // never the list that replays these
            if (base + decode(w.type, p) == kStep) ++hits;
        }
        ASSERT_GT(hits, 1000);
        glLoadIdentity();
        glCallLists(kCount, w.type, names.data());
        EXPECT_EQ(errorName(glGetError()), "GL_NO_ERROR") << "type 0x" << std::hex << w.type;
        EXPECT_EQ(executions(), static_cast<float>(hits)) << "type 0x" << std::hex << w.type;
        // Compiled: the names are copied now (exactly kCount of them) and replayed later.
        glNewList(kCompiled, GL_COMPILE);
        glCallLists(kCount, w.type, names.data());
        glEndList();
        names.assign(names.size(), 0xFF);  // the list must not read the caller's array again
        glLoadIdentity();
        glCallList(kCompiled);
        EXPECT_EQ(executions(), static_cast<float>(hits)) << "compiled glCallLists, type 0x" << std::hex << w.type;
        EXPECT_EQ(errorName(glGetError()), "GL_NO_ERROR");
    }
    glListBase(0);
}

TEST_F(HostileLists, NestingBeyondMaxListNestingStopsAtTheLimitAndChangesNothingElse) {
    GLint limit = 0;
    glGetIntegerv(GL_MAX_LIST_NESTING, &limit);
    ASSERT_GE(limit, 64);  // Table 6.35's minimum
    // A chain of limit + 20 lists, each translating and calling the next.
    const GLuint first = glGenLists(limit + 20);
    ASSERT_NE(first, 0u);
    for (GLint i = 0; i < limit + 20; ++i) {
        glNewList(first + static_cast<GLuint>(i), GL_COMPILE);
        glTranslatef(1.0f, 0.0f, 0.0f);
        glCallList(first + static_cast<GLuint>(i) + 1);
        glEndList();
    }
    // Self-calling, and mutually calling through glCallLists.
    const GLuint self = glGenLists(2);
    glNewList(self, GL_COMPILE);
    glTranslatef(1.0f, 0.0f, 0.0f);
    glCallList(self);
    glEndList();
    // Mutual recursion through glCallLists with a names array (a tree of calls would be bounded
    // by depth only: 2^64 executions, in glshim as in any GL).
    const GLuint back[1] = {self + 1};
    glNewList(self + 1, GL_COMPILE);
    glTranslatef(1.0f, 0.0f, 0.0f);
    glCallLists(1, GL_UNSIGNED_INT, back);
    glEndList();
    ASSERT_EQ(errorName(glGetError()), "GL_NO_ERROR");

    glLoadIdentity();
    StateSnapshot expected = captureState();
    glCallList(first);
    EXPECT_EQ(errorName(glGetError()), "GL_NO_ERROR");
    EXPECT_EQ(executions(), static_cast<float>(limit)) << "chain";
    StateSnapshot after = captureState();
    std::vector<double> m = expected.get("MODELVIEW_MATRIX");
    m[12] = limit;
    expected.set("MODELVIEW_MATRIX", m);
    EXPECT_TRUE(sameState(expected, after));

    glLoadIdentity();
    glCallList(self);
    EXPECT_EQ(executions(), static_cast<float>(limit)) << "self-calling list";
    glLoadIdentity();
    glCallList(self + 1);
    EXPECT_EQ(executions(), static_cast<float>(limit)) << "list calling itself through glCallLists";
    glLoadIdentity();
    glNewList(self + 2, GL_COMPILE_AND_EXECUTE);  // executing while compiling: the same limit
    glCallList(self);
    glEndList();
    EXPECT_EQ(executions(), static_cast<float>(limit)) << "self-calling list under COMPILE_AND_EXECUTE";
    EXPECT_EQ(errorName(glGetError()), "GL_NO_ERROR");
}

TEST_F(HostileLists, ListOperationsInTheWrongPlaceAreInvalidOperation) {
    const StateSnapshot before = captureState();
    glEndList();
    expectRejected(before, GL_INVALID_OPERATION, "glEndList without glNewList");
    glNewList(0, GL_COMPILE);
    expectRejected(before, GL_INVALID_VALUE, "glNewList(0)");
    glNewList(20, GL_RENDER);
    expectRejected(before, GL_INVALID_ENUM, "glNewList with a bad mode");
    glDeleteLists(1, -1);
    expectRejected(before, GL_INVALID_VALUE, "glDeleteLists with a negative range");
    glDeleteLists(0xFFFFFFF0u, 1000);  // wraps past the last name: deletes nothing that exists
    EXPECT_EQ(errorName(glGetError()), "GL_NO_ERROR");
    EXPECT_EQ(glIsList(kStep), GL_TRUE);
    glNewList(21, GL_COMPILE);
    glNewList(22, GL_COMPILE);  // nested glNewList
    EXPECT_EQ(errorName(glGetError()), "GL_INVALID_OPERATION");
    glBegin(GL_POINTS);
    glEndList();  // inside an (open, recorded) Begin: the list ends, the primitive stays open
    EXPECT_EQ(errorName(glGetError()), "GL_NO_ERROR");
    glCallList(21);
    glVertex3f(0, 0, 0);
    glEnd();
    EXPECT_EQ(errorName(glGetError()), "GL_NO_ERROR");
    EXPECT_EQ(capturedVertices(), 1);
}

// ---- Matrix and attribute stacks (GL 2.1 §2.11.2, §6.1.15) ---------------------------------

TEST_F(HostileUse, MatrixStackOverflowAndUnderflowChangeNothing) {
    struct Stack {
        GLenum mode, depthQuery, maxQuery;
    };
    for (const Stack s : {Stack{GL_MODELVIEW, GL_MODELVIEW_STACK_DEPTH, GL_MAX_MODELVIEW_STACK_DEPTH},
                          Stack{GL_PROJECTION, GL_PROJECTION_STACK_DEPTH, GL_MAX_PROJECTION_STACK_DEPTH},
                          Stack{GL_TEXTURE, GL_TEXTURE_STACK_DEPTH, GL_MAX_TEXTURE_STACK_DEPTH}}) {
        glMatrixMode(s.mode);
        GLint depth = 0, max = 0;
        glGetIntegerv(s.depthQuery, &depth);
        glGetIntegerv(s.maxQuery, &max);
        for (; depth < max; ++depth) {
            glPushMatrix();
            glTranslatef(0.5f, 0.0f, 0.0f);
        }
        ASSERT_EQ(errorName(glGetError()), "GL_NO_ERROR");
        StateSnapshot before = captureState();
        glPushMatrix();
        expectRejected(before, GL_STACK_OVERFLOW, "push at the maximum depth, mode 0x" + std::to_string(s.mode));
        // The same from a display list: the error comes when the list runs.
        glNewList(30, GL_COMPILE);
        glPushMatrix();
        glEndList();
        glCallList(30);
        expectRejected(before, GL_STACK_OVERFLOW, "compiled push at the maximum depth");
        for (; depth > 1; --depth) glPopMatrix();
        ASSERT_EQ(errorName(glGetError()), "GL_NO_ERROR");
        before = captureState();
        glPopMatrix();
        expectRejected(before, GL_STACK_UNDERFLOW, "pop at depth 1");
    }
}

TEST_F(HostileUse, AttributeStacksUnderflowWhenEmptyAndOverflowWhenFull) {
    StateSnapshot before = captureState();
    glPopAttrib();
    expectRejected(before, GL_STACK_UNDERFLOW, "glPopAttrib on an empty stack");
    GLint max = 0;
    glGetIntegerv(GL_MAX_ATTRIB_STACK_DEPTH, &max);
    for (GLint i = 0; i < max; ++i) glPushAttrib(GL_ALL_ATTRIB_BITS);
    ASSERT_EQ(errorName(glGetError()), "GL_NO_ERROR");
    before = captureState();
    glPushAttrib(GL_LIGHTING_BIT);
    expectRejected(before, GL_STACK_OVERFLOW, "glPushAttrib beyond the maximum depth");
    for (GLint i = 0; i < max; ++i) glPopAttrib();
    ASSERT_EQ(errorName(glGetError()), "GL_NO_ERROR");
    before = captureState();
    glPopAttrib();
    expectRejected(before, GL_STACK_UNDERFLOW, "glPopAttrib after popping everything");

    glPopClientAttrib();
    expectRejected(before, GL_STACK_UNDERFLOW, "glPopClientAttrib on an empty stack");
    GLint maxClient = 0;
    glGetIntegerv(GL_MAX_CLIENT_ATTRIB_STACK_DEPTH, &maxClient);
    for (GLint i = 0; i < maxClient; ++i) glPushClientAttrib(GL_CLIENT_ALL_ATTRIB_BITS);
    ASSERT_EQ(errorName(glGetError()), "GL_NO_ERROR");
    glPushClientAttrib(GL_CLIENT_VERTEX_ARRAY_BIT);
    expectRejected(before, GL_STACK_OVERFLOW, "glPushClientAttrib beyond the maximum depth");
}

// ---- Draws through buffer objects with indices out of range (GL 2.1 §2.9) ------------------

class HostileBuffers : public HostileUse {
protected:
    void SetUp() override {
        HostileUse::SetUp();
        glGenBuffers(2, buffers_);
        // Four vertices with a stride of 20 bytes in a buffer cut to 76 bytes: element 3 is the
        // last whose 16 bytes fit (60..75), element 4 would start outside.
        std::vector<float> data(19, 0.0f);
        for (int v = 0; v < 4; ++v) {
            data[static_cast<size_t>(v) * 5] = 0.25f * static_cast<float>(v);
            data[static_cast<size_t>(v) * 5 + 3] = 1.0f;
        }
        glBindBuffer(GL_ARRAY_BUFFER, buffers_[0]);
        glBufferData(GL_ARRAY_BUFFER, 76, data.data(), GL_STATIC_DRAW);
        glVertexPointer(4, GL_FLOAT, 20, nullptr);
        glEnableClientState(GL_VERTEX_ARRAY);
        glBindBuffer(GL_ARRAY_BUFFER, 0);
        glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, buffers_[1]);
        ASSERT_EQ(errorName(glGetError()), "GL_NO_ERROR");
    }
    void TearDown() override {
        glDeleteBuffers(2, buffers_);
        HostileUse::TearDown();
    }
    template <typename T>
    void indices(std::vector<T> v) {
        glBufferData(GL_ELEMENT_ARRAY_BUFFER, static_cast<GLsizeiptr>(v.size() * sizeof(T)), v.data(), GL_STATIC_DRAW);
    }
    GLuint buffers_[2] = {0, 0};
};

TEST_F(HostileBuffers, InRangeIndicesDrawEveryVertex) {
    indices<GLuint>({0, 1, 2, 3, 3, 0});
    glDrawElements(GL_POINTS, 6, GL_UNSIGNED_INT, nullptr);
    EXPECT_EQ(errorName(glGetError()), "GL_NO_ERROR");
    EXPECT_EQ(capturedVertices(), 6);
    glDrawArrays(GL_POINTS, 0, 4);
    EXPECT_EQ(capturedVertices(), 4);
}

TEST_F(HostileBuffers, IndicesPastTheVertexBufferAreInvalidOperationAndDrawNothing) {
    const StateSnapshot before = captureState();
    indices<GLuint>({0, 1, 4});  // one past the last whole element
    glDrawElements(GL_TRIANGLES, 3, GL_UNSIGNED_INT, nullptr);
    expectRejected(before, GL_INVALID_OPERATION, "index 4 of 4 vertices");
    indices<GLuint>({0, 0xFFFFFFFFu, 1});
    glDrawElements(GL_POINTS, 3, GL_UNSIGNED_INT, nullptr);
    expectRejected(before, GL_INVALID_OPERATION, "index 0xFFFFFFFF");
    indices<GLushort>({3, 0xFFFF});
    glDrawElements(GL_POINTS, 2, GL_UNSIGNED_SHORT, nullptr);
    expectRejected(before, GL_INVALID_OPERATION, "index 0xFFFF");
    indices<GLubyte>({2, 200, 1});
    glDrawElements(GL_LINES, 3, GL_UNSIGNED_BYTE, nullptr);
    expectRejected(before, GL_INVALID_OPERATION, "index 200");
    glDrawRangeElements(GL_POINTS, 0, 3, 3, GL_UNSIGNED_BYTE, nullptr);  // a range that lies
    expectRejected(before, GL_INVALID_OPERATION, "glDrawRangeElements with an index outside the buffer");
    glDrawArrays(GL_POINTS, 1, 4);
    expectRejected(before, GL_INVALID_OPERATION, "glDrawArrays past the end");
    glDrawArrays(GL_POINTS, INT_MAX, 1);
    expectRejected(before, GL_INVALID_OPERATION, "glDrawArrays first INT_MAX");
    glArrayElement(4);
    expectRejected(before, GL_INVALID_OPERATION, "glArrayElement(4)");
    const GLint firsts[2] = {0, 3};
    const GLsizei counts[2] = {4, 2};
    glMultiDrawArrays(GL_POINTS, firsts, counts, 2);  // the first draw fits, the second does not
    EXPECT_EQ(errorName(glGetError()), "GL_INVALID_OPERATION");
    EXPECT_EQ(capturedVertices(), 4);
}

TEST_F(HostileBuffers, IndexReadsPastTheElementBufferAreInvalidOperation) {
    const StateSnapshot before = captureState();
    indices<GLushort>({0, 1, 2});  // 6 bytes
    glDrawElements(GL_POINTS, 4, GL_UNSIGNED_SHORT, nullptr);
    expectRejected(before, GL_INVALID_OPERATION, "4 indices from a 3-index buffer");
    glDrawElements(GL_POINTS, 3, GL_UNSIGNED_SHORT, reinterpret_cast<const void*>(2));
    expectRejected(before, GL_INVALID_OPERATION, "3 indices at offset 2 of 6 bytes");
    glDrawElements(GL_POINTS, 1, GL_UNSIGNED_SHORT, reinterpret_cast<const void*>(~std::uintptr_t{0}));
    expectRejected(before, GL_INVALID_OPERATION, "an offset near SIZE_MAX");
    glDrawElements(GL_POINTS, INT_MAX, GL_UNSIGNED_INT, nullptr);
    expectRejected(before, GL_INVALID_OPERATION, "INT_MAX indices");
    // Unaligned but inside: offset 1 reads shorts (1,0 bytes...) from bytes 1..4 and is legal.
    glDrawElements(GL_POINTS, 1, GL_UNSIGNED_SHORT, reinterpret_cast<const void*>(1));
    const GLenum e = glGetError();
    EXPECT_TRUE(e == GL_NO_ERROR || e == GL_INVALID_OPERATION) << errorName(e);
    capturedVertices();
    // A mapped element buffer may not be read (GL 2.1 §2.9).
    indices<GLuint>({0, 1});
    ASSERT_NE(glMapBuffer(GL_ELEMENT_ARRAY_BUFFER, GL_READ_ONLY), nullptr);
    const StateSnapshot mapped = captureState();
    glDrawElements(GL_POINTS, 2, GL_UNSIGNED_INT, nullptr);
    expectRejected(mapped, GL_INVALID_OPERATION, "a mapped element array buffer");
    glUnmapBuffer(GL_ELEMENT_ARRAY_BUFFER);
}

TEST_F(HostileBuffers, CompiledOutOfRangeDrawRaisesItsErrorWhenTheListRuns) {
    indices<GLuint>({0, 7});
    glNewList(40, GL_COMPILE);
    glDrawElements(GL_POINTS, 2, GL_UNSIGNED_INT, nullptr);
    glEndList();
    EXPECT_EQ(errorName(glGetError()), "GL_NO_ERROR");
    const StateSnapshot before = captureState();
    glCallList(40);
    expectRejected(before, GL_INVALID_OPERATION, "compiled out-of-range glDrawElements");
}

// ---- No current context; a context destroyed while current -------------------------------

TEST(HostileContexts, CallsWithoutACurrentContextAreIgnoredAndTouchNothing) {
    GlshimContextDesc desc{GLSHIM_BACKEND_CAPTURE, 32, 32};
    GlshimContext* ctx = glshimCreateContext(&desc);
    ASSERT_NE(ctx, nullptr);
    glshimMakeCurrent(ctx);
    snapshot::applyDistinctState(1);
    const StateSnapshot before = captureState();
    glshimMakeCurrent(nullptr);
    ASSERT_EQ(glshimGetCurrentContext(), nullptr);

    const GLfloat v4[4] = {1, 2, 3, 4};
    GLfloat out[16];
    GLint iout[16];
    GLboolean bout[16];
    std::fill(std::begin(out), std::end(out), -3.0f);
    std::fill(std::begin(iout), std::end(iout), -3);
    std::fill(std::begin(bout), std::end(bout), GLboolean{7});
    glBegin(GL_TRIANGLES);
    glVertex3f(0, 0, 0);
    glColor4fv(v4);
    glNormal3fv(v4);
    glMaterialfv(GL_FRONT, GL_DIFFUSE, v4);
    glEnd();
    glEnd();
    glLightfv(GL_LIGHT0, GL_POSITION, v4);
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, v4);
    glEnable(GL_LIGHTING);
    glDisable(GL_LIGHT3);
    glMatrixMode(GL_PROJECTION);
    glLoadMatrixf(out);
    glRotatef(10, 1, 0, 0);
    glPushMatrix();
    glPopMatrix();
    glPushAttrib(GL_ALL_ATTRIB_BITS);
    glPopAttrib();
    glEnableClientState(GL_VERTEX_ARRAY);
    glVertexPointer(4, GL_FLOAT, 0, v4);
    glDrawArrays(GL_POINTS, 0, 1);
    const GLuint idx = 0;
    glDrawElements(GL_POINTS, 1, GL_UNSIGNED_INT, &idx);
    glArrayElement(0);
    EXPECT_EQ(glGenLists(3), 0u);
    glNewList(1, GL_COMPILE);
    glEndList();
    glCallList(1);
    glCallLists(1, GL_UNSIGNED_INT, &idx);
    glDeleteLists(1, 10);
    EXPECT_EQ(glIsList(1), GL_FALSE);
    GLuint buffer = 77;
    glGenBuffers(1, &buffer);
    EXPECT_EQ(buffer, 77u);
    glBindBuffer(GL_ARRAY_BUFFER, 1);
    glBufferData(GL_ARRAY_BUFFER, 16, v4, GL_STATIC_DRAW);
    EXPECT_EQ(glMapBuffer(GL_ARRAY_BUFFER, GL_READ_WRITE), nullptr);
    glGetFloatv(GL_MODELVIEW_MATRIX, out);
    glGetIntegerv(GL_VIEWPORT, iout);
    glGetBooleanv(GL_LIGHTING, bout);
    glGetLightfv(GL_LIGHT0, GL_DIFFUSE, out);
    glGetMaterialiv(GL_FRONT, GL_AMBIENT, iout);
    EXPECT_EQ(glIsEnabled(GL_DITHER), GL_FALSE);
    EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));
    for (GLfloat f : out) EXPECT_EQ(f, -3.0f);
    for (GLint i : iout) EXPECT_EQ(i, -3);
    for (GLboolean b : bout) EXPECT_EQ(b, GLboolean{7});
    float lit[4] = {-1, -1, -1, -1};
    EXPECT_EQ(glshimLightVertices(1, v4, v4, nullptr, lit, nullptr, nullptr, nullptr),
              static_cast<unsigned>(GL_INVALID_OPERATION));
    EXPECT_EQ(lit[0], -1.0f);
    GlshimStats stats{};
    EXPECT_EQ(glshimGetStats(nullptr, &stats), 0);

    glshimMakeCurrent(ctx);
    EXPECT_EQ(errorName(glGetError()), "GL_NO_ERROR");
    EXPECT_TRUE(sameState(before, captureState()));
    EXPECT_EQ(glshimCaptureCount(ctx), 0);
    glshimMakeCurrent(nullptr);
    glshimDestroyContext(ctx);
}

TEST(HostileContexts, ContextDestroyedWhileCurrentInMidCommandLeavesNoCurrentContext) {
    GlshimContextDesc desc{GLSHIM_BACKEND_CAPTURE, 32, 32};
    GlshimContext* other = glshimCreateContext(&desc);
    GlshimContext* ctx = glshimCreateContext(&desc);
    ASSERT_NE(ctx, nullptr);
    ASSERT_NE(other, nullptr);
    glshimMakeCurrent(other);
    glEnable(GL_LIGHT5);
    glshimMakeCurrent(ctx);
    // Everything open at once: a mapped buffer, pushed stacks, a list being compiled with an
    // open Begin in it, and an open Begin outside.
    GLuint buffer = 0;
    glGenBuffers(1, &buffer);
    glBindBuffer(GL_ARRAY_BUFFER, buffer);
    glBufferData(GL_ARRAY_BUFFER, 64, nullptr, GL_DYNAMIC_DRAW);
    ASSERT_NE(glMapBuffer(GL_ARRAY_BUFFER, GL_WRITE_ONLY), nullptr);
    glPushAttrib(GL_ALL_ATTRIB_BITS);
    glPushClientAttrib(GL_CLIENT_ALL_ATTRIB_BITS);
    glPushMatrix();
    glNewList(1, GL_COMPILE);
    glBegin(GL_TRIANGLES);
    glVertex3f(0, 0, 0);
    glEndList();
    glCallList(1);  // opens the primitive for real
    glVertex3f(1, 0, 0);
    ASSERT_EQ(glshimGetCurrentContext(), ctx);

    glshimDestroyContext(ctx);
    EXPECT_EQ(glshimGetCurrentContext(), nullptr);
    // Everything after it is ignored (and touches no freed memory: ASan).
    glVertex3f(0, 1, 0);
    glEnd();
    glEndList();
    glPopAttrib();
    glUnmapBuffer(GL_ARRAY_BUFFER);
    EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));
    EXPECT_EQ(glIsEnabled(GL_LIGHT5), GL_FALSE);
    // The other context is untouched.
    glshimMakeCurrent(other);
    EXPECT_EQ(glIsEnabled(GL_LIGHT5), GL_TRUE);
    EXPECT_EQ(errorName(glGetError()), "GL_NO_ERROR");
    glshimMakeCurrent(nullptr);
    glshimDestroyContext(other);
    glshimDestroyContext(nullptr);  // ignored
}

}  // namespace
}  // namespace glshim::test
