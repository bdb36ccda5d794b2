// Matrix commands against the GL 2.1 §2.11.2 formulas, read back through every matrix query form; stack depths; viewport and depth range values and clamping (GL 2.1 §2.11.1, §2.11.2, §6.1.2).
#include <GL/gl.h>
#include <GL/glext.h>
#include <gtest/gtest.h>

#include <array>
#include <climits>
#include <cmath>
#include <cstddef>
#include <limits>
#include <string>
#include <vector>

#include "common/context_fixture.hpp"
#include "query_helpers.hpp"

namespace glshim::test {
namespace {

struct StackQuery {
    GLenum mode;
    GLenum matrix;
    GLenum transposeMatrix;
    GLenum depth;
    GLenum maxDepth;
    GLint expectedMaxDepth;
    const char* name;
};

const std::array<StackQuery, 3> kStacks = {{
    {GL_MODELVIEW, GL_MODELVIEW_MATRIX, GL_TRANSPOSE_MODELVIEW_MATRIX, GL_MODELVIEW_STACK_DEPTH,
     GL_MAX_MODELVIEW_STACK_DEPTH, 32, "modelview"},
    {GL_PROJECTION, GL_PROJECTION_MATRIX, GL_TRANSPOSE_PROJECTION_MATRIX, GL_PROJECTION_STACK_DEPTH,
     GL_MAX_PROJECTION_STACK_DEPTH, 32, "projection"},
    {GL_TEXTURE, GL_TEXTURE_MATRIX, GL_TRANSPOSE_TEXTURE_MATRIX, GL_TEXTURE_STACK_DEPTH, GL_MAX_TEXTURE_STACK_DEPTH, 10,
     "texture"},
}};

constexpr double kTol = 2e-6;  // relative, for float-stored matrices built by one or two products

// Reads the matrix of `s` through GetFloatv, GetDoublev, GetIntegerv and GetBooleanv, plain and
// transposed, and compares each against `want`.
void expectMatrix(const StackQuery& s, const Mat4& want) {
    SCOPED_TRACE(s.name);
    const auto f = getFloatv(s.matrix, 16);
    const auto d = getDoublev(s.matrix, 16);
    const auto i = getIntegerv(s.matrix, 16);
    const auto b = getBooleanv(s.matrix, 16);
    const auto tf = getFloatv(s.transposeMatrix, 16);
    const auto td = getDoublev(s.transposeMatrix, 16);
    const auto ti = getIntegerv(s.transposeMatrix, 16);
    const Mat4 wantT = want.transposed();
    for (std::size_t k = 0; k < 16; ++k) {
        SCOPED_TRACE(::testing::Message() << "element " << k << " (row " << k % 4 << ", col " << k / 4 << ")");
        EXPECT_TRUE(relClose(f[k], want.m[k], kTol)) << "GetFloatv";
        EXPECT_TRUE(relClose(d[k], want.m[k], kTol)) << "GetDoublev";
        EXPECT_EQ(i[k], expectedRoundedInt(static_cast<double>(f[k]))) << "GetIntegerv";
        EXPECT_EQ(static_cast<int>(b[k]), static_cast<int>(expectedBool(static_cast<double>(f[k])))) << "GetBooleanv";
        EXPECT_TRUE(relClose(tf[k], wantT.m[k], kTol)) << "GetFloatv transpose";
        EXPECT_TRUE(relClose(td[k], wantT.m[k], kTol)) << "GetDoublev transpose";
        EXPECT_EQ(ti[k], expectedRoundedInt(static_cast<double>(tf[k]))) << "GetIntegerv transpose";
    }
    GLSHIM_EXPECT_NO_GL_ERROR();
}

const StackQuery& stack(GLenum mode) {
    for (const StackQuery& s : kStacks)
        if (s.mode == mode) return s;
    return kStacks[0];
}

// Matrices with entries that are neither simple nor symmetric, so a transposed or reordered
// product shows up.
constexpr GLfloat kArbitraryF[16] = {1.5f, -0.25f, 0.75f, 0.0f,  2.0f, 0.5f, -1.0f, 0.0f,
                                     -0.5f, 1.25f, 3.0f,  0.0f,  4.0f, -2.0f, 0.25f, 1.0f};
constexpr GLdouble kArbitraryD[16] = {0.5, 1.0, -2.0, 0.125, -1.5, 0.25, 0.75, -0.5,
                                      2.5, -0.75, 1.0, 0.0,   -3.0, 1.5, 2.0, 0.875};

class MatrixQuery : public ContextTest, public ::testing::WithParamInterface<GLenum> {
protected:
    void SetUp() override {
        ContextTest::SetUp();
        glMatrixMode(GetParam());
    }
    const StackQuery& current() const { return stack(GetParam()); }
};

TEST_P(MatrixQuery, TranslatefAndTranslated) {
    glTranslatef(1.5f, -2.0f, 3.25f);
    expectMatrix(current(), translationMatrix(1.5, -2.0, 3.25));
    glTranslated(-0.5, 4.0, 0.125);
    expectMatrix(current(), translationMatrix(1.5, -2.0, 3.25) * translationMatrix(-0.5, 4.0, 0.125));
}

TEST_P(MatrixQuery, RotatefAndRotatedNormalizeTheAxis) {
    glRotatef(33.0f, 1.0f, 2.0f, 3.0f);
    const Mat4 r1 = rotationMatrix(33.0, 1.0, 2.0, 3.0);
    expectMatrix(current(), r1);
    glLoadIdentity();
    glRotated(120.0, -1.0, 0.5, 0.0);
    expectMatrix(current(), rotationMatrix(120.0, -1.0, 0.5, 0.0));
    glRotated(-45.0, 0.0, 0.0, 7.0);
    expectMatrix(current(), rotationMatrix(120.0, -1.0, 0.5, 0.0) * rotationMatrix(-45.0, 0.0, 0.0, 1.0));
}

// Right-handed rotations about the coordinate axes: +90 about z takes x to y.
TEST_P(MatrixQuery, RotationsAboutCoordinateAxesHaveSpecSigns) {
    glRotatef(90.0f, 0.0f, 0.0f, 1.0f);
    Mat4 want;
    want(0, 1) = -1.0;
    want(1, 0) = 1.0;
    want(2, 2) = 1.0;
    want(3, 3) = 1.0;
    expectMatrix(current(), want);
    glLoadIdentity();
    glRotatef(90.0f, 1.0f, 0.0f, 0.0f);  // y -> z
    Mat4 wantX;
    wantX(0, 0) = 1.0;
    wantX(1, 2) = -1.0;
    wantX(2, 1) = 1.0;
    wantX(3, 3) = 1.0;
    expectMatrix(current(), wantX);
    glLoadIdentity();
    glRotatef(90.0f, 0.0f, 1.0f, 0.0f);  // z -> x
    Mat4 wantY;
    wantY(0, 2) = 1.0;
    wantY(1, 1) = 1.0;
    wantY(2, 0) = -1.0;
    wantY(3, 3) = 1.0;
    expectMatrix(current(), wantY);
}

TEST_P(MatrixQuery, ScalefAndScaled) {
    glScalef(2.0f, -0.5f, 3.0f);
    expectMatrix(current(), scaleMatrix(2.0, -0.5, 3.0));
    glScaled(0.25, 4.0, -1.0);
    expectMatrix(current(), scaleMatrix(0.5, -2.0, -3.0));
}

// Each command post-multiplies the current matrix: C = C * M.
TEST_P(MatrixQuery, CommandsComposeByPostMultiplication) {
    glTranslatef(1.0f, 2.0f, 3.0f);
    glRotatef(30.0f, 0.0f, 1.0f, 1.0f);
    glScalef(2.0f, 3.0f, 4.0f);
    expectMatrix(current(), translationMatrix(1, 2, 3) * rotationMatrix(30, 0, 1, 1) * scaleMatrix(2, 3, 4));
}

TEST_P(MatrixQuery, FrustumMatchesSpecFormula) {
    glFrustum(-1.0, 2.0, -0.5, 1.5, 1.0, 10.0);
    const Mat4 fr = frustumMatrix(-1.0, 2.0, -0.5, 1.5, 1.0, 10.0);
    expectMatrix(current(), fr);
    glTranslatef(0.0f, 0.0f, -5.0f);
    expectMatrix(current(), fr * translationMatrix(0, 0, -5));
    glLoadIdentity();
    glTranslatef(1.0f, 0.0f, 0.0f);
    glFrustum(-2.0, 2.0, -1.0, 1.0, 0.5, 100.0);
    expectMatrix(current(), translationMatrix(1, 0, 0) * frustumMatrix(-2.0, 2.0, -1.0, 1.0, 0.5, 100.0));
}

TEST_P(MatrixQuery, OrthoMatchesSpecFormula) {
    glOrtho(-2.0, 3.0, -1.0, 4.0, 0.5, 20.0);
    expectMatrix(current(), orthoMatrix(-2.0, 3.0, -1.0, 4.0, 0.5, 20.0));
    // near > far and negative near are legal for glOrtho.
    glLoadIdentity();
    glScalef(2.0f, 2.0f, 2.0f);
    glOrtho(0.0, 64.0, 64.0, 0.0, 1.0, -1.0);
    expectMatrix(current(), scaleMatrix(2, 2, 2) * orthoMatrix(0.0, 64.0, 64.0, 0.0, 1.0, -1.0));
}

TEST_P(MatrixQuery, LoadMatrixfAndLoadMatrixd) {
    glLoadMatrixf(kArbitraryF);
    expectMatrix(current(), Mat4::fromColumnMajor(kArbitraryF));
    glLoadMatrixd(kArbitraryD);
    expectMatrix(current(), Mat4::fromColumnMajor(kArbitraryD));
    glLoadIdentity();
    expectMatrix(current(), Mat4::identity());
}

TEST_P(MatrixQuery, MultMatrixfAndMultMatrixd) {
    glLoadMatrixf(kArbitraryF);
    glMultMatrixd(kArbitraryD);
    const Mat4 a = Mat4::fromColumnMajor(kArbitraryF);
    const Mat4 b = Mat4::fromColumnMajor(kArbitraryD);
    expectMatrix(current(), a * b);
    glMultMatrixf(kArbitraryF);
    expectMatrix(current(), a * b * a);
}

// The transpose forms take the matrix row-major (GL 1.3): LoadTranspose(m) == Load(m^T).
TEST_P(MatrixQuery, LoadAndMultTransposeMatrixfAndd) {
    const Mat4 a = Mat4::fromColumnMajor(kArbitraryF);
    const Mat4 b = Mat4::fromColumnMajor(kArbitraryD);
    glLoadTransposeMatrixf(kArbitraryF);
    expectMatrix(current(), a.transposed());
    glLoadTransposeMatrixd(kArbitraryD);
    expectMatrix(current(), b.transposed());
    glMultTransposeMatrixf(kArbitraryF);
    expectMatrix(current(), b.transposed() * a.transposed());
    glLoadIdentity();
    glTranslatef(1.0f, -1.0f, 2.0f);
    glMultTransposeMatrixd(kArbitraryD);
    expectMatrix(current(), translationMatrix(1, -1, 2) * b.transposed());
}

// Push copies the top; pop discards changes made since; the depth query follows.
TEST_P(MatrixQuery, PushCopiesTopAndPopRestores) {
    const StackQuery& s = current();
    glLoadMatrixf(kArbitraryF);
    const Mat4 a = Mat4::fromColumnMajor(kArbitraryF);
    EXPECT_EQ(getIntegerv(s.depth, 1)[0], 1);
    glPushMatrix();
    EXPECT_EQ(getIntegerv(s.depth, 1)[0], 2);
    EXPECT_EQ(getFloatv(s.depth, 1)[0], 2.0f);
    expectMatrix(s, a);
    glScalef(3.0f, 3.0f, 3.0f);
    expectMatrix(s, a * scaleMatrix(3, 3, 3));
    glPopMatrix();
    EXPECT_EQ(getIntegerv(s.depth, 1)[0], 1);
    expectMatrix(s, a);
    GLSHIM_EXPECT_NO_GL_ERROR();
}

TEST_P(MatrixQuery, StackFillsToMaxDepthThenOverflowsAndUnderflowsWithoutChange) {
    const StackQuery& s = current();
    EXPECT_EQ(getIntegerv(s.maxDepth, 1)[0], s.expectedMaxDepth);
    for (GLint depth = 1; depth < s.expectedMaxDepth; ++depth) {
        glTranslatef(1.0f, 0.0f, 0.0f);
        glPushMatrix();
        EXPECT_EQ(getIntegerv(s.depth, 1)[0], depth + 1);
    }
    GLSHIM_EXPECT_NO_GL_ERROR();
    const Mat4 top = translationMatrix(static_cast<double>(s.expectedMaxDepth - 1), 0, 0);
    expectMatrix(s, top);
    glPushMatrix();
    GLSHIM_EXPECT_GL_ERROR(GL_STACK_OVERFLOW);
    EXPECT_EQ(getIntegerv(s.depth, 1)[0], s.expectedMaxDepth);
    expectMatrix(s, top);
    for (GLint depth = s.expectedMaxDepth; depth > 1; --depth) {
        glPopMatrix();
        EXPECT_EQ(getIntegerv(s.depth, 1)[0], depth - 1);
    }
    GLSHIM_EXPECT_NO_GL_ERROR();
    // Level 1 was translated once before the first push.
    expectMatrix(s, translationMatrix(1, 0, 0));
    glPopMatrix();
    GLSHIM_EXPECT_GL_ERROR(GL_STACK_UNDERFLOW);
    EXPECT_EQ(getIntegerv(s.depth, 1)[0], 1);
    expectMatrix(s, translationMatrix(1, 0, 0));
}

INSTANTIATE_TEST_SUITE_P(AllStacks, MatrixQuery,
                         ::testing::Values(GLenum{GL_MODELVIEW}, GLenum{GL_PROJECTION}, GLenum{GL_TEXTURE}),
                         [](const ::testing::TestParamInfo<GLenum>& param) {
                             return std::string(param.param == GL_MODELVIEW    ? "Modelview"
                                                : param.param == GL_PROJECTION ? "Projection"
                                                                              : "Texture");
                         });

// ---------------------------------------------------------------------------------------------

using MatrixModeQuery = ContextTest;

TEST_F(MatrixModeQuery, MatrixModeSelectsWhichStackCommandsAffect) {
    glMatrixMode(GL_PROJECTION);
    EXPECT_EQ(getIntegerv(GL_MATRIX_MODE, 1)[0], GL_PROJECTION);
    EXPECT_EQ(getFloatv(GL_MATRIX_MODE, 1)[0], static_cast<float>(GL_PROJECTION));
    glOrtho(-1.0, 1.0, -1.0, 1.0, -1.0, 1.0);
    glPushMatrix();
    glMatrixMode(GL_TEXTURE);
    EXPECT_EQ(getIntegerv(GL_MATRIX_MODE, 1)[0], GL_TEXTURE);
    glScalef(2.0f, 2.0f, 1.0f);
    glMatrixMode(GL_MODELVIEW);
    EXPECT_EQ(getIntegerv(GL_MATRIX_MODE, 1)[0], GL_MODELVIEW);
    glTranslatef(0.0f, 0.0f, -5.0f);
    glPushMatrix();
    glPushMatrix();
    GLSHIM_EXPECT_NO_GL_ERROR();

    // Every query reads its own stack regardless of the current mode.
    expectMatrix(stack(GL_MODELVIEW), translationMatrix(0, 0, -5));
    expectMatrix(stack(GL_PROJECTION), orthoMatrix(-1.0, 1.0, -1.0, 1.0, -1.0, 1.0));
    expectMatrix(stack(GL_TEXTURE), scaleMatrix(2, 2, 1));
    EXPECT_EQ(getIntegerv(GL_MODELVIEW_STACK_DEPTH, 1)[0], 3);
    EXPECT_EQ(getIntegerv(GL_PROJECTION_STACK_DEPTH, 1)[0], 2);
    EXPECT_EQ(getIntegerv(GL_TEXTURE_STACK_DEPTH, 1)[0], 1);

    // Pop acts on the current mode's stack only.
    glMatrixMode(GL_PROJECTION);
    glPopMatrix();
    EXPECT_EQ(getIntegerv(GL_PROJECTION_STACK_DEPTH, 1)[0], 1);
    EXPECT_EQ(getIntegerv(GL_MODELVIEW_STACK_DEPTH, 1)[0], 3);
    GLSHIM_EXPECT_NO_GL_ERROR();
}

TEST_F(MatrixModeQuery, Rule10_GetIntegervRoundsMatrixEntriesHalfUpAndClamps) {
    const GLfloat m[16] = {2.5f,  -2.5f, -0.5f, 0.49f, 1.5f,  -1.5f,  0.5f,  -0.49f,
                           1e10f, -1e10f, 100.6f, -100.6f, 3.0f, -7.0f, 0.0f, 1.0f};
    glLoadMatrixf(m);
    const std::vector<GLint> want = {3, -2, 0, 0, 2, -1, 1, 0, INT_MAX, INT_MIN, 101, -101, 3, -7, 0, 1};
    // The expectations above are the documented rule, computed by hand; check them against the
    // helper too so the two cannot drift apart.
    for (std::size_t k = 0; k < 16; ++k) ASSERT_EQ(want[k], expectedRoundedInt(static_cast<double>(m[k])));
    EXPECT_EQ(getIntegerv(GL_MODELVIEW_MATRIX, 16), want);
    const auto ti = getIntegerv(GL_TRANSPOSE_MODELVIEW_MATRIX, 16);
    for (std::size_t r = 0; r < 4; ++r)
        for (std::size_t c = 0; c < 4; ++c) EXPECT_EQ(ti[r * 4 + c], want[c * 4 + r]);
}

// spec notes §10: NaN reads as integer 0 and boolean TRUE; infinities clamp to INT_MAX / INT_MIN.
TEST_F(MatrixModeQuery, Rule10_NaNAndInfinityMatrixEntriesConvert) {
    const float nan = std::numeric_limits<float>::quiet_NaN();
    const float inf = std::numeric_limits<float>::infinity();
    GLfloat m[16] = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1};
    m[12] = nan;
    m[13] = inf;
    m[14] = -inf;
    glLoadMatrixf(m);
    GLSHIM_EXPECT_NO_GL_ERROR();
    const auto f = getFloatv(GL_MODELVIEW_MATRIX, 16);
    EXPECT_TRUE(std::isnan(f[12]));
    EXPECT_EQ(f[13], inf);
    EXPECT_EQ(f[14], -inf);
    const auto i = getIntegerv(GL_MODELVIEW_MATRIX, 16);
    EXPECT_EQ(i[12], 0);
    EXPECT_EQ(i[13], INT_MAX);
    EXPECT_EQ(i[14], INT_MIN);
    const auto b = getBooleanv(GL_MODELVIEW_MATRIX, 16);
    EXPECT_EQ(static_cast<int>(b[12]), GL_TRUE);
    EXPECT_EQ(static_cast<int>(b[13]), GL_TRUE);
    EXPECT_EQ(static_cast<int>(b[1]), GL_FALSE);
    EXPECT_TRUE(std::isnan(getDoublev(GL_TRANSPOSE_MODELVIEW_MATRIX, 16)[3]));
}

// ---------------------------------------------------------------------------------------------
// Viewport (GL 2.1 §2.11.1): any x, y; width and height clamped to MAX_VIEWPORT_DIMS; negative size
// is INVALID_VALUE. Depth range: both values clamped to [0, 1]; near > far is legal.

using ViewportQuery = ContextTest;

void expectViewport(const std::vector<GLint>& want) {
    EXPECT_EQ(getIntegerv(GL_VIEWPORT, 4), want);
    const auto f = getFloatv(GL_VIEWPORT, 4);
    const auto d = getDoublev(GL_VIEWPORT, 4);
    const auto b = getBooleanv(GL_VIEWPORT, 4);
    for (std::size_t k = 0; k < 4; ++k) {
        EXPECT_EQ(f[k], static_cast<float>(want[k]));
        EXPECT_EQ(d[k], static_cast<double>(want[k]));
        EXPECT_EQ(static_cast<int>(b[k]), want[k] != 0 ? GL_TRUE : GL_FALSE);
    }
}

TEST_F(ViewportQuery, ViewportValuesAreStoredAsGiven) {
    glViewport(10, 20, 300, 400);
    GLSHIM_EXPECT_NO_GL_ERROR();
    expectViewport({10, 20, 300, 400});
    glViewport(-5, -7, 30, 40);
    GLSHIM_EXPECT_NO_GL_ERROR();
    expectViewport({-5, -7, 30, 40});
    glViewport(3, 4, 0, 0);
    GLSHIM_EXPECT_NO_GL_ERROR();
    expectViewport({3, 4, 0, 0});
}

TEST_F(ViewportQuery, ViewportSizeClampsToMaxViewportDims) {
    const auto maxDims = getIntegerv(GL_MAX_VIEWPORT_DIMS, 2);
    ASSERT_EQ(maxDims, (std::vector<GLint>{16384, 16384}));
    glViewport(1, 2, 20000, 99999);
    GLSHIM_EXPECT_NO_GL_ERROR();
    expectViewport({1, 2, 16384, 16384});
    glViewport(0, 0, INT_MAX, 16384);
    expectViewport({0, 0, 16384, 16384});
    glViewport(0, 0, 16383, 16385);
    expectViewport({0, 0, 16383, 16384});
}

TEST_F(ViewportQuery, NegativeViewportSizeIsInvalidValueAndChangesNothing) {
    glViewport(1, 2, 30, 40);
    glViewport(0, 0, -1, 10);
    GLSHIM_EXPECT_GL_ERROR(GL_INVALID_VALUE);
    expectViewport({1, 2, 30, 40});
    glViewport(0, 0, 10, -1);
    GLSHIM_EXPECT_GL_ERROR(GL_INVALID_VALUE);
    expectViewport({1, 2, 30, 40});
}

void expectDepthRange(double n, double f) {
    const auto gf = getFloatv(GL_DEPTH_RANGE, 2);
    const auto gd = getDoublev(GL_DEPTH_RANGE, 2);
    const auto gi = getIntegerv(GL_DEPTH_RANGE, 2);
    const auto gb = getBooleanv(GL_DEPTH_RANGE, 2);
    const double want[2] = {n, f};
    for (std::size_t k = 0; k < 2; ++k) {
        EXPECT_TRUE(floatClose(gf[k], want[k])) << "GetFloatv " << k;
        EXPECT_TRUE(floatClose(gd[k], want[k])) << "GetDoublev " << k;
        // The depth range is returned through the color map (GL 2.1 §6.1.2): 1 -> INT_MAX.
        EXPECT_EQ(gi[k], expectedColorInt(static_cast<double>(gf[k]))) << "GetIntegerv " << k;
        EXPECT_EQ(static_cast<int>(gb[k]), static_cast<int>(expectedBool(want[k]))) << "GetBooleanv " << k;
    }
    GLSHIM_EXPECT_NO_GL_ERROR();
}

TEST_F(ViewportQuery, DepthRangeValuesAndIntegerMap) {
    glDepthRange(0.25, 0.75);
    expectDepthRange(0.25, 0.75);
    EXPECT_EQ(getIntegerv(GL_DEPTH_RANGE, 2)[0], expectedColorInt(0.25));
    glDepthRange(0.9, 0.1);  // reversed is legal
    expectDepthRange(0.9, 0.1);
    glDepthRange(0.0, 1.0);
    EXPECT_EQ(getIntegerv(GL_DEPTH_RANGE, 2), (std::vector<GLint>{0, INT_MAX}));
}

TEST_F(ViewportQuery, DepthRangeClampsBothValuesToUnitInterval) {
    glDepthRange(-0.5, 1.5);
    expectDepthRange(0.0, 1.0);
    glDepthRange(2.0, -3.0);
    expectDepthRange(1.0, 0.0);
    glDepthRange(0.5, 7.0);
    expectDepthRange(0.5, 1.0);
}

}  // namespace
}  // namespace glshim::test
