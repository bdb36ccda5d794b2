// glDrawArrays, glDrawElements, glDrawRangeElements, glMultiDraw*, glArrayElement: the same lit primitives as immediate mode (GL 2.1 §2.8).
#include "array_fixture.hpp"

namespace glshim::test {
namespace {

constexpr GLenum kModes[] = {GL_POINTS,         GL_LINES,        GL_LINE_LOOP, GL_LINE_STRIP, GL_TRIANGLES,
                             GL_TRIANGLE_STRIP, GL_TRIANGLE_FAN, GL_QUADS,     GL_QUAD_STRIP, GL_POLYGON};
constexpr unsigned kAll = kNormal | kColor | kSecondary | kTex | kEdge;

class Draws : public ArrayTest {
protected:
    void SetUp() override {
        ArrayTest::SetUp();
        litScene();
        // Current values for the attributes a test leaves to them.
        glNormal3f(0.2f, 0.3f, 0.9f);
        glColor4f(0.7f, 0.2f, 0.4f, 0.8f);
        glSecondaryColor3f(0.1f, 0.2f, 0.3f);
        glTexCoord4f(0.5f, 0.25f, 0.0f, 1.0f);
    }
    // Index order → vertices, for the immediate-mode reference.
    static std::vector<Vtx> pick(const std::vector<Vtx>& vs, const std::vector<GLuint>& idx) {
        std::vector<Vtx> out;
        for (GLuint i : idx) out.push_back(vs[i]);
        return out;
    }
};

TEST_F(Draws, DrawArraysMatchesImmediateEveryModeAndAttributeSet) {
    const std::vector<Vtx> vs = makeVertices(13);
    const Columns cols(vs);
    const unsigned sets[] = {0u, kNormal, kColor, kNormal | kColor, kAll, kSecondary | kTex | kEdge};
    for (unsigned attrs : sets)
        for (GLenum mode : kModes) {
            SCOPED_TRACE(testing::Message() << "mode " << mode << " attrs " << attrs);
            const std::vector<Vtx> used(vs.begin() + 2, vs.end());
            immediate(mode, used, attrs);
            const auto want = take();
            disableAllArrays();
            cols.bind(attrs);
            glDrawArrays(mode, 2, 11);
            ASSERT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));
            expectSameDraws(take(), want);
        }
}

TEST_F(Draws, ColorMaterialAndFlatShading) {
    glEnable(GL_COLOR_MATERIAL);
    glColorMaterial(GL_FRONT_AND_BACK, GL_AMBIENT_AND_DIFFUSE);
    glShadeModel(GL_FLAT);
    const std::vector<Vtx> vs = makeVertices(12);
    const Columns cols(vs);
    for (GLenum mode : {GL_TRIANGLES, GL_QUAD_STRIP, GL_POLYGON}) {
        SCOPED_TRACE(mode);
        glColor4f(0.7f, 0.2f, 0.4f, 0.8f);
        immediate(mode, vs, kNormal | kColor);
        const auto want = take();
        glColor4f(0.7f, 0.2f, 0.4f, 0.8f);
        cols.bind(kNormal | kColor);
        glDrawArrays(mode, 0, 12);
        expectSameDraws(take(), want);
    }
}

template <typename T>
std::vector<T> asType(const std::vector<GLuint>& idx) {
    return std::vector<T>(idx.begin(), idx.end());
}

TEST_F(Draws, DrawElementsEveryIndexTypeMatchesImmediate) {
    const std::vector<Vtx> vs = makeVertices(10);
    const Columns cols(vs);
    const std::vector<GLuint> idx = {0, 1, 2, 2, 1, 3, 4, 5, 6, 6, 5, 7, 9, 8, 0, 3, 3, 9};
    cols.bind(kAll);
    const auto ub = asType<GLubyte>(idx);
    const auto us = asType<GLushort>(idx);
    for (GLenum mode : kModes) {
        SCOPED_TRACE(mode);
        immediate(mode, pick(vs, idx), kAll);
        const auto want = take();
        const GLsizei n = static_cast<GLsizei>(idx.size());
        glDrawElements(mode, n, GL_UNSIGNED_BYTE, ub.data());
        expectSameDraws(take(), want);
        glDrawElements(mode, n, GL_UNSIGNED_SHORT, us.data());
        expectSameDraws(take(), want);
        glDrawElements(mode, n, GL_UNSIGNED_INT, idx.data());
        expectSameDraws(take(), want);
        ASSERT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));
    }
}

// The requirement: each referenced vertex is lit once, not once per index.
TEST_F(Draws, IndexedDrawLightsEachUniqueVertexOnce) {
    const std::vector<Vtx> vs = makeVertices(64);
    const Columns cols(vs);
    cols.bind(kNormal | kColor);
    std::vector<GLuint> idx;
    for (int q = 0; q < 7; ++q)  // a strip of quads as triangles: 16 distinct vertices, 42 indices
        for (GLuint k : {0u, 1u, 2u, 2u, 1u, 3u}) idx.push_back(static_cast<GLuint>(2 * q) + k);
    glshimResetStats(ctx_);
    glDrawElements(GL_TRIANGLES, static_cast<GLsizei>(idx.size()), GL_UNSIGNED_INT, idx.data());
    GlshimStats s = stats();
    EXPECT_EQ(s.vertices_lit, 16u);
    EXPECT_EQ(s.vertices_submitted, 42u);
    EXPECT_EQ(s.primitives, 14u);
    EXPECT_EQ(s.draws, 1u);
    // Sparse indices (far apart) take the sorting path: still one lighting per distinct vertex.
    const std::vector<GLuint> sparse = {63, 0, 31, 63, 0, 31, 63, 5, 0};
    glshimResetStats(ctx_);
    glDrawElements(GL_TRIANGLES, 9, GL_UNSIGNED_INT, sparse.data());
    s = stats();
    EXPECT_EQ(s.vertices_lit, 4u);
    take();
    immediate(GL_TRIANGLES, pick(vs, sparse), kNormal | kColor);
    const auto want = take();
    glDrawElements(GL_TRIANGLES, 9, GL_UNSIGNED_INT, sparse.data());
    expectSameDraws(take(), want);
}

TEST_F(Draws, SparseIndicesFarApart) {
    // Indices spread over a large client array: the compaction must not depend on their range.
    const int n = 200000;
    std::vector<float> pos(static_cast<std::size_t>(n) * 3);
    for (int i = 0; i < n; ++i) {
        pos[static_cast<std::size_t>(3 * i)] = static_cast<float>(i % 100) / 100.0f;
        pos[static_cast<std::size_t>(3 * i + 1)] = static_cast<float>(i / 100) / 2000.0f;
        pos[static_cast<std::size_t>(3 * i + 2)] = 0.0f;
    }
    glEnableClientState(GL_VERTEX_ARRAY);
    glVertexPointer(3, GL_FLOAT, 0, pos.data());
    const std::vector<GLuint> idx = {199999, 0, 100000, 7, 199999, 150000};
    glshimResetStats(ctx_);
    glDrawElements(GL_TRIANGLES, 6, GL_UNSIGNED_INT, idx.data());
    EXPECT_EQ(stats().vertices_lit, 5u);
    const auto got = flatten(take());
    ASSERT_EQ(got.size(), 6u);
    for (std::size_t i = 0; i < 6; ++i) {
        EXPECT_EQ(got[i].position[0], pos[3 * idx[i]]);
        EXPECT_EQ(got[i].position[1], pos[3 * idx[i] + 1]);
    }
}

TEST_F(Draws, DrawRangeElementsIndicesOutsideRangeStillDrawn) {
    const std::vector<Vtx> vs = makeVertices(10);
    const Columns cols(vs);
    cols.bind(kAll);
    const std::vector<GLushort> idx = {2, 3, 4, 9, 0, 3};  // 9 and 0 lie outside [2, 4]
    immediate(GL_TRIANGLES, pick(vs, {2, 3, 4, 9, 0, 3}), kAll);
    const auto want = take();
    glDrawRangeElements(GL_TRIANGLES, 2, 4, 6, GL_UNSIGNED_SHORT, idx.data());
    EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));
    expectSameDraws(take(), want);
    glDrawRangeElements(GL_TRIANGLES, 0, 9, 6, GL_UNSIGNED_SHORT, idx.data());
    expectSameDraws(take(), want);
}

TEST_F(Draws, MultiDrawArraysIsASequenceOfDrawArrays) {
    const std::vector<Vtx> vs = makeVertices(20);
    const Columns cols(vs);
    cols.bind(kNormal | kColor | kTex);
    const GLint first[3] = {0, 5, 12};
    const GLsizei count[3] = {5, 0, 8};
    for (GLenum mode : kModes) {
        SCOPED_TRACE(mode);
        immediate(mode, std::vector<Vtx>(vs.begin(), vs.begin() + 5), kNormal | kColor | kTex);
        immediate(mode, std::vector<Vtx>(vs.begin() + 12, vs.begin() + 20), kNormal | kColor | kTex);
        const auto want = take();
        glMultiDrawArrays(mode, first, count, 3);
        EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));
        expectSameDraws(take(), want);
        glMultiDrawArraysEXT(mode, first, count, 3);
        expectSameDraws(take(), want);
    }
}

TEST_F(Draws, MultiDrawElementsIsASequenceOfDrawElements) {
    const std::vector<Vtx> vs = makeVertices(12);
    const Columns cols(vs);
    cols.bind(kAll);
    const std::vector<GLuint> a = {0, 1, 2, 3, 4, 5}, b = {11, 10, 9, 8}, e = {};
    const GLsizei count[3] = {6, 4, 0};
    const void* const indices[3] = {a.data(), b.data(), e.data()};
    for (GLenum mode : {GL_TRIANGLES, GL_LINE_LOOP, GL_TRIANGLE_FAN}) {
        SCOPED_TRACE(mode);
        immediate(mode, pick(vs, a), kAll);
        immediate(mode, pick(vs, b), kAll);
        const auto want = take();
        glMultiDrawElements(mode, count, GL_UNSIGNED_INT, indices, 3);
        EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));
        expectSameDraws(take(), want);
        glMultiDrawElementsEXT(mode, count, GL_UNSIGNED_INT, indices, 3);
        expectSameDraws(take(), want);
    }
}

TEST_F(Draws, ArrayElementInsideBeginEnd) {
    const std::vector<Vtx> vs = makeVertices(8);
    const Columns cols(vs);
    cols.bind(kAll);
    const std::vector<GLuint> order = {3, 1, 4, 1, 5, 7, 2, 6};
    immediate(GL_TRIANGLE_STRIP, pick(vs, order), kAll);
    const auto want = take();
    glBegin(GL_TRIANGLE_STRIP);
    for (GLuint i : order) glArrayElement(static_cast<GLint>(i));
    glEnd();
    EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));
    expectSameDraws(take(), want);
    // ArrayElement sets the current values (here element 6's).
    float cur[4];
    glGetFloatv(GL_CURRENT_COLOR, cur);
    for (int k = 0; k < 4; ++k) EXPECT_EQ(cur[k], vs[6].color[k]);
    glGetFloatv(GL_CURRENT_NORMAL, cur);
    for (int k = 0; k < 3; ++k) EXPECT_EQ(cur[k], vs[6].normal[k]);
}

TEST_F(Draws, ArrayElementMixedWithImmediateCommands) {
    const std::vector<Vtx> vs = makeVertices(4);
    const Columns cols(vs);
    cols.bind(kColor);  // normals from glNormal, colors from the array
    glBegin(GL_TRIANGLES);
    glNormal3f(0, 0, 1);
    glArrayElement(0);
    glNormal3f(0, 1, 0);
    glArrayElement(1);
    glVertex3f(0.5f, 0.5f, 0.0f);  // takes element 1's color
    glEnd();
    const auto got = take();
    glBegin(GL_TRIANGLES);
    glNormal3f(0, 0, 1);
    glColor4fv(vs[0].color);
    glVertex4fv(vs[0].pos);
    glNormal3f(0, 1, 0);
    glColor4fv(vs[1].color);
    glVertex4fv(vs[1].pos);
    glVertex3f(0.5f, 0.5f, 0.0f);
    glEnd();
    expectSameDraws(got, take());
}

TEST_F(Draws, ArrayElementWithoutVertexArraySetsCurrentOnly) {
    const float colors[8] = {0.1f, 0.2f, 0.3f, 0.4f, 0.5f, 0.6f, 0.7f, 0.8f};
    glEnableClientState(GL_COLOR_ARRAY);
    glColorPointer(4, GL_FLOAT, 0, colors);
    glBegin(GL_POINTS);
    glArrayElement(1);
    glEnd();
    EXPECT_EQ(glshimCaptureCount(ctx_), 0);
    float cur[4];
    glGetFloatv(GL_CURRENT_COLOR, cur);
    EXPECT_EQ(cur[0], 0.5f);
    EXPECT_EQ(cur[3], 0.8f);
}

TEST_F(Draws, NoVertexArrayDrawsNothing) {
    const std::vector<Vtx> vs = makeVertices(6);
    const Columns cols(vs);
    cols.bind(kColor);
    glDisableClientState(GL_VERTEX_ARRAY);
    const GLuint idx[3] = {0, 1, 2};
    glDrawArrays(GL_TRIANGLES, 0, 6);
    glDrawElements(GL_TRIANGLES, 3, GL_UNSIGNED_INT, idx);
    EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));
    EXPECT_EQ(glshimCaptureCount(ctx_), 0);
    EXPECT_EQ(stats().draws, 0u);
}

TEST_F(Draws, CurrentValuesUnchangedByDraws) {
    const std::vector<Vtx> vs = makeVertices(6);
    const Columns cols(vs);
    cols.bind(kAll);
    glDrawArrays(GL_TRIANGLES, 0, 6);
    float cur[4];
    glGetFloatv(GL_CURRENT_COLOR, cur);
    EXPECT_EQ(cur[0], 0.7f);
    EXPECT_EQ(cur[3], 0.8f);
}

// A DrawArrays longer than one streaming chunk is still one primitive sequence.
TEST_F(Draws, LongDrawArraysStreamsButMatchesImmediate) {
    const int n = 40003;
    const std::vector<Vtx> vs = makeVertices(n);
    const Columns cols(vs);
    for (GLenum mode : {GL_TRIANGLE_STRIP, GL_LINE_LOOP, GL_POLYGON}) {
        SCOPED_TRACE(mode);
        glshimResetStats(ctx_);
        immediate(mode, vs, kNormal | kColor | kEdge);
        const GlshimStats before = stats();
        const auto want = take();
        cols.bind(kNormal | kColor | kEdge);
        glshimResetStats(ctx_);
        glDrawArrays(mode, 0, n);
        const GlshimStats after = stats();
        expectSameDraws(take(), want);
        EXPECT_EQ(after.vertices_lit, before.vertices_lit);
        EXPECT_EQ(after.primitives, before.primitives);
        EXPECT_EQ(after.draws, 1u);
        disableAllArrays();
    }
}

TEST_F(Draws, CountZeroDrawsNothing) {
    const std::vector<Vtx> vs = makeVertices(3);
    const Columns cols(vs);
    cols.bind(0);
    const GLuint idx[1] = {0};
    glDrawArrays(GL_TRIANGLES, 0, 0);
    glDrawElements(GL_TRIANGLES, 0, GL_UNSIGNED_INT, idx);
    EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));
    EXPECT_EQ(glshimCaptureCount(ctx_), 0);
}

}  // namespace
}  // namespace glshim::test
