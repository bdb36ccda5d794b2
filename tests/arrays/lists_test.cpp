// Arrays and display lists (GL 2.1 §5.4): draws dereference the arrays at compile time; client-state commands are never compiled.
#include "array_fixture.hpp"

namespace glshim::test {
namespace {

class ArrayLists : public ArrayTest {
protected:
    void SetUp() override {
        ArrayTest::SetUp();
        litScene();
    }
};

TEST_F(ArrayLists, DrawArraysIsDereferencedAtCompileTime) {
    std::vector<Vtx> vs = makeVertices(6);
    Columns cols(vs);
    cols.bind(kNormal | kColor);
    immediate(GL_TRIANGLES, vs, kNormal | kColor);
    const auto want = take();

    const GLuint list = glGenLists(1);
    glNewList(list, GL_COMPILE);
    glDrawArrays(GL_TRIANGLES, 0, 6);
    glEndList();
    EXPECT_EQ(glshimCaptureCount(ctx_), 0);  // GL_COMPILE draws nothing now
    // Changing the arrays afterwards does not change the list.
    std::fill(cols.pos.begin(), cols.pos.end(), 0.0f);
    disableAllArrays();
    glCallList(list);
    EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));
    expectSameDraws(take(), want);
}

TEST_F(ArrayLists, CompileAndExecuteDrawsNowAndLater) {
    const std::vector<Vtx> vs = makeVertices(7);
    const Columns cols(vs);
    cols.bind(kAllAttribs);
    immediate(GL_TRIANGLE_STRIP, vs, kAllAttribs);
    const auto want = take();
    const GLuint list = glGenLists(1);
    glNewList(list, GL_COMPILE_AND_EXECUTE);
    glDrawArrays(GL_TRIANGLE_STRIP, 0, 7);
    glEndList();
    expectSameDraws(take(), want);
    glCallList(list);
    expectSameDraws(take(), want);
}

// Attributes whose arrays were disabled at compile time take the current values at execution.
TEST_F(ArrayLists, DisabledArraysInheritCurrentValuesAtExecution) {
    const std::vector<Vtx> vs = makeVertices(6);
    const Columns cols(vs);
    cols.bind(kNormal);
    const GLuint list = glGenLists(1);
    glNewList(list, GL_COMPILE);
    glDrawArrays(GL_TRIANGLES, 0, 6);
    glEndList();
    glColor4f(0.2f, 0.9f, 0.1f, 1.0f);
    glCallList(list);
    const auto got = take();
    glColor4f(0.2f, 0.9f, 0.1f, 1.0f);
    immediate(GL_TRIANGLES, vs, kNormal);
    expectSameDraws(got, take());
}

TEST_F(ArrayLists, DrawElementsRecordsTheExpandedSequence) {
    const std::vector<Vtx> vs = makeVertices(6);
    const Columns cols(vs);
    cols.bind(kNormal | kColor | kTex);
    const GLubyte idx[9] = {0, 1, 2, 2, 1, 3, 5, 4, 0};
    std::vector<Vtx> expanded;
    for (GLubyte i : idx) expanded.push_back(vs[i]);
    immediate(GL_TRIANGLES, expanded, kNormal | kColor | kTex);
    const auto want = take();
    const GLuint list = glGenLists(1);
    glNewList(list, GL_COMPILE);
    glDrawElements(GL_TRIANGLES, 9, GL_UNSIGNED_BYTE, idx);
    glDrawRangeElements(GL_TRIANGLES, 0, 5, 9, GL_UNSIGNED_BYTE, idx);
    glEndList();
    EXPECT_EQ(glshimCaptureCount(ctx_), 0);
    disableAllArrays();
    glCallList(list);
    const auto got = take();
    ASSERT_EQ(got.size(), 2 * want.size());
    expectSameDraws(std::vector<Draw>(got.begin(), got.begin() + static_cast<long>(want.size())), want);
    expectSameDraws(std::vector<Draw>(got.begin() + static_cast<long>(want.size()), got.end()), want);
}

TEST_F(ArrayLists, ArrayElementInsideACompiledBeginEnd) {
    const std::vector<Vtx> vs = makeVertices(5);
    const Columns cols(vs);
    cols.bind(kNormal | kColor);
    const GLuint list = glGenLists(1);
    glNewList(list, GL_COMPILE);
    glBegin(GL_TRIANGLE_FAN);
    for (int i : {4, 0, 1, 2, 3}) glArrayElement(i);
    glEnd();
    glEndList();
    EXPECT_EQ(glshimCaptureCount(ctx_), 0);
    disableAllArrays();
    glCallList(list);
    const auto got = take();
    immediate(GL_TRIANGLE_FAN, {vs[4], vs[0], vs[1], vs[2], vs[3]}, kNormal | kColor);
    expectSameDraws(got, take());
    // The list's attributes became current, as the commands it stands for would make them.
    float cur[4];
    glGetFloatv(GL_CURRENT_COLOR, cur);
    for (int k = 0; k < 4; ++k) EXPECT_EQ(cur[k], vs[3].color[k]);
}

TEST_F(ArrayLists, ArrayElementOutsideBeginEndSetsCurrentValues) {
    const float colors[8] = {0.1f, 0.2f, 0.3f, 0.4f, 0.5f, 0.6f, 0.7f, 0.8f};
    glEnableClientState(GL_COLOR_ARRAY);
    glColorPointer(4, GL_FLOAT, 0, colors);
    const GLuint list = glGenLists(1);
    glNewList(list, GL_COMPILE);
    glArrayElement(1);
    glEndList();
    float cur[4];
    glGetFloatv(GL_CURRENT_COLOR, cur);
    EXPECT_EQ(cur[0], 1.0f);  // not executed yet
    glDisableClientState(GL_COLOR_ARRAY);
    glCallList(list);
    glGetFloatv(GL_CURRENT_COLOR, cur);
    EXPECT_EQ(cur[0], 0.5f);
    EXPECT_EQ(cur[3], 0.8f);
}

// Client-state commands execute immediately and are not compiled (GL 2.1 §5.4).
TEST_F(ArrayLists, ClientStateCommandsAreNotCompiled) {
    const float pos[6] = {0, 0, 1, 0, 0, 1};
    const GLuint list = glGenLists(1);
    GLuint buf = 0;
    glNewList(list, GL_COMPILE);
    glEnableClientState(GL_VERTEX_ARRAY);
    glVertexPointer(2, GL_FLOAT, 0, pos);
    glPushClientAttrib(GL_CLIENT_VERTEX_ARRAY_BIT);
    glInterleavedArrays(GL_V2F, 0, pos);
    glGenBuffers(1, &buf);
    glBindBuffer(GL_ARRAY_BUFFER, buf);
    glEndList();
    EXPECT_TRUE(glIsEnabled(GL_VERTEX_ARRAY));
    GLint depth = 0;
    glGetIntegerv(GL_CLIENT_ATTRIB_STACK_DEPTH, &depth);
    EXPECT_EQ(depth, 1);
    EXPECT_NE(buf, 0u);
    EXPECT_TRUE(glIsBuffer(buf));
    glPopClientAttrib();
    glDisableClientState(GL_VERTEX_ARRAY);
    glBindBuffer(GL_ARRAY_BUFFER, 0);
    glCallList(list);  // empty: replays nothing
    EXPECT_FALSE(glIsEnabled(GL_VERTEX_ARRAY));
    glGetIntegerv(GL_CLIENT_ATTRIB_STACK_DEPTH, &depth);
    EXPECT_EQ(depth, 0);
    EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));
}

// Errors of a compiled draw are raised when the list executes, not when it is compiled.
TEST_F(ArrayLists, ErrorsAreRaisedAtExecution) {
    const float pos[6] = {0, 0, 1, 0, 0, 1};
    glEnableClientState(GL_VERTEX_ARRAY);
    glVertexPointer(2, GL_FLOAT, 0, pos);
    const GLuint list = glGenLists(1);
    glNewList(list, GL_COMPILE);
    glDrawArrays(GL_TRIANGLES, 0, -1);
    glEndList();
    EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));
    glCallList(list);
    EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_INVALID_VALUE));
    // A draw compiled between Begin and End fails when the list runs.
    const GLuint list2 = glGenLists(1);
    glNewList(list2, GL_COMPILE);
    glBegin(GL_POINTS);
    glDrawArrays(GL_TRIANGLES, 0, 3);
    glEnd();
    glEndList();
    EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));
    glCallList(list2);
    EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_INVALID_OPERATION));
    // Reads out of a buffer are refused at compile time and reported at execution.
    GLuint buf = 0;
    glGenBuffers(1, &buf);
    glBindBuffer(GL_ARRAY_BUFFER, buf);
    glBufferData(GL_ARRAY_BUFFER, sizeof pos, pos, GL_STATIC_DRAW);
    glVertexPointer(2, GL_FLOAT, 0, nullptr);
    const GLuint list3 = glGenLists(1);
    glNewList(list3, GL_COMPILE);
    glDrawArrays(GL_TRIANGLES, 0, 4);
    glEndList();
    EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));
    glCallList(list3);
    EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_INVALID_OPERATION));
    EXPECT_EQ(glshimCaptureCount(ctx_), 0);
}

}  // namespace
}  // namespace glshim::test
