// Set/get round trips of lights, materials, the light model and current color/secondary color/normal, with the integer conversions and eye-space snapshots (spec notes §2.1, §2.2, §5.5, §5.6, §10).
#include <GL/gl.h>
#include <GL/glext.h>
#include <gtest/gtest.h>

#include <array>
#include <climits>
#include <cmath>
#include <cstddef>
#include <functional>
#include <limits>
#include <string>
#include <vector>

#include "common/context_fixture.hpp"
#include "query_helpers.hpp"

namespace glshim::test {
namespace {

// Integer color inputs for the (2c+1)/(2^32-1) map: the extremes, zero (which maps to ~2.3e-10,
// not 0) and values whose float image is not exact.
const std::array<std::array<GLint, 4>, 3> kIntColors = {{
    {INT_MAX, INT_MIN, 0, 1},
    {-1, 1 << 30, -(1 << 30), 123456789},
    {-987654321, 2, -2, INT_MAX - 1},
}};

// Checks a float color read back against the expected double and its integer form against the
// spec notes §5.6 color rule applied to the float the library returned.
void expectColorQueries(const std::vector<GLfloat>& gotF, const std::vector<GLint>& gotI,
                        const std::vector<double>& want) {
    ASSERT_EQ(gotF.size(), want.size());
    ASSERT_EQ(gotI.size(), want.size());
    for (std::size_t k = 0; k < want.size(); ++k) {
        EXPECT_TRUE(floatClose(gotF[k], want[k])) << "float component " << k;
        EXPECT_EQ(gotI[k], expectedColorInt(static_cast<double>(gotF[k]))) << "integer component " << k;
    }
}

void expectRoundedQueries(const std::vector<GLfloat>& gotF, const std::vector<GLint>& gotI,
                          const std::vector<double>& want) {
    ASSERT_EQ(gotF.size(), want.size());
    ASSERT_EQ(gotI.size(), want.size());
    for (std::size_t k = 0; k < want.size(); ++k) {
        EXPECT_TRUE(floatClose(gotF[k], want[k])) << "float component " << k;
        EXPECT_EQ(gotI[k], expectedRoundedInt(static_cast<double>(gotF[k]))) << "integer component " << k;
    }
}

std::vector<double> intColorsToDoubles(const std::array<GLint, 4>& c, std::size_t n = 4) {
    std::vector<double> r;
    for (std::size_t k = 0; k < n; ++k) r.push_back(intColorToDouble(c[k]));
    return r;
}

// ---------------------------------------------------------------------------------------------
// Lights (spec notes §8 command reference; every light, every pname, every setter and getter form).

class LightRoundTrip : public ContextTest, public ::testing::WithParamInterface<int> {
protected:
    GLenum light() const { return static_cast<GLenum>(GL_LIGHT0 + GetParam()); }
    GLenum otherLight() const { return static_cast<GLenum>(GL_LIGHT0 + (GetParam() + 1) % 8); }

    void expectLight(GLenum pname, std::size_t n, const std::vector<double>& want, IntRule rule) {
        const auto f = getLightfv(light(), pname, n);
        const auto i = getLightiv(light(), pname, n);
        if (rule == IntRule::kColor) {
            expectColorQueries(f, i, want);
        } else {
            expectRoundedQueries(f, i, want);
        }
        GLSHIM_EXPECT_NO_GL_ERROR();
    }
    void expectOtherLightUntouched(GLenum pname, std::size_t n) {
        const std::vector<double> want = initialLightValue((GetParam() + 1) % 8, pname);
        const auto f = getLightfv(otherLight(), pname, n);
        for (std::size_t k = 0; k < n; ++k) EXPECT_EQ(f[k], static_cast<float>(want[k])) << "other light, component " << k;
    }
};

struct ScalarLightCase {
    GLenum pname;
    const char* name;
    GLfloat fvalue;  // halves exercise round-half-up in the integer getter
    GLint ivalue;
};

const std::array<ScalarLightCase, 5> kScalarLightCases = {{
    {GL_SPOT_EXPONENT, "GL_SPOT_EXPONENT", 12.5f, 7},
    {GL_SPOT_CUTOFF, "GL_SPOT_CUTOFF", 45.5f, 30},
    {GL_CONSTANT_ATTENUATION, "GL_CONSTANT_ATTENUATION", 2.5f, 3},
    {GL_LINEAR_ATTENUATION, "GL_LINEAR_ATTENUATION", 0.25f, 4},
    {GL_QUADRATIC_ATTENUATION, "GL_QUADRATIC_ATTENUATION", 1.75f, 9},
}};

TEST_P(LightRoundTrip, ScalarPnamesThroughLightfLightiLightfvLightiv) {
    for (const ScalarLightCase& c : kScalarLightCases) {
        SCOPED_TRACE(c.name);
        const GLfloat fv[1] = {c.fvalue + 1.0f};
        const GLint iv[1] = {c.ivalue + 1};

        glLightf(light(), c.pname, c.fvalue);
        expectLight(c.pname, 1, {static_cast<double>(c.fvalue)}, IntRule::kRound);
        glLighti(light(), c.pname, c.ivalue);
        expectLight(c.pname, 1, {static_cast<double>(c.ivalue)}, IntRule::kRound);
        glLightfv(light(), c.pname, fv);
        expectLight(c.pname, 1, {static_cast<double>(fv[0])}, IntRule::kRound);
        glLightiv(light(), c.pname, iv);
        expectLight(c.pname, 1, {static_cast<double>(iv[0])}, IntRule::kRound);
        expectOtherLightUntouched(c.pname, 1);
    }
}

// 180 is the only cutoff outside [0, 90] that is accepted.
TEST_P(LightRoundTrip, SpotCutoffBackTo180AndBoundaryValues) {
    for (GLfloat v : {90.0f, 0.0f, 180.0f}) {
        glLightf(light(), GL_SPOT_CUTOFF, v);
        expectLight(GL_SPOT_CUTOFF, 1, {static_cast<double>(v)}, IntRule::kRound);
    }
    glLighti(light(), GL_SPOT_EXPONENT, 128);
    expectLight(GL_SPOT_EXPONENT, 1, {128.0}, IntRule::kRound);
}

TEST_P(LightRoundTrip, ColorPnamesThroughLightfvStoredUnclamped) {
    const std::array<std::pair<GLenum, const char*>, 3> pnames = {
        {{GL_AMBIENT, "GL_AMBIENT"}, {GL_DIFFUSE, "GL_DIFFUSE"}, {GL_SPECULAR, "GL_SPECULAR"}}};
    for (const auto& [pname, name] : pnames) {
        SCOPED_TRACE(name);
        // Colors are never range-checked or clamped on input (spec notes §5.5); the integer getter
        // clamps.
        const GLfloat v[4] = {0.25f, -0.5f, 1.5f, 0.75f};
        glLightfv(light(), pname, v);
        expectLight(pname, 4, {0.25, -0.5, 1.5, 0.75}, IntRule::kColor);
        const auto i = getLightiv(light(), pname, 4);
        EXPECT_EQ(i[2], INT_MAX) << "1.5 clamps to INT_MAX";
        expectOtherLightUntouched(pname, 4);
    }
}

TEST_P(LightRoundTrip, ColorPnamesThroughLightivUseSignedIntegerMap) {
    for (GLenum pname : {GLenum{GL_AMBIENT}, GLenum{GL_DIFFUSE}, GLenum{GL_SPECULAR}}) {
        for (const auto& c : kIntColors) {
            SCOPED_TRACE(::testing::Message() << "pname 0x" << std::hex << pname << " c0=" << std::dec << c[0]);
            glLightiv(light(), pname, c.data());
            expectLight(pname, 4, intColorsToDoubles(c), IntRule::kColor);
        }
    }
}

// The extremes of the integer map are exact both ways: INT_MAX <-> 1, INT_MIN <-> -1; 0 maps to
// 1/(2^32-1) and back to 0.
TEST_P(LightRoundTrip, IntegerColorExtremesRoundTripExactly) {
    const GLint c[4] = {INT_MAX, INT_MIN, 0, INT_MAX};
    glLightiv(light(), GL_DIFFUSE, c);
    const auto f = getLightfv(light(), GL_DIFFUSE, 4);
    EXPECT_EQ(f[0], 1.0f);
    EXPECT_EQ(f[1], -1.0f);
    EXPECT_GT(f[2], 0.0f) << "c = 0 maps to (2*0+1)/(2^32-1), not 0";
    EXPECT_TRUE(floatClose(f[2], 1.0 / kTwo32Minus1));
    EXPECT_EQ(getLightiv(light(), GL_DIFFUSE, 4), (std::vector<GLint>{INT_MAX, INT_MIN, 0, INT_MAX}));
}

TEST_P(LightRoundTrip, PositionAndSpotDirectionUnderIdentity) {
    const GLfloat pos[4] = {1.5f, -2.5f, 3.25f, 0.5f};
    glLightfv(light(), GL_POSITION, pos);
    expectLight(GL_POSITION, 4, {1.5, -2.5, 3.25, 0.5}, IntRule::kRound);
    // Round half up: 1.5 -> 2, -2.5 -> -2, 0.5 -> 1.
    EXPECT_EQ(getLightiv(light(), GL_POSITION, 4), (std::vector<GLint>{2, -2, 3, 1}));

    const GLint ipos[4] = {3, -4, 5, 0};
    glLightiv(light(), GL_POSITION, ipos);
    expectLight(GL_POSITION, 4, {3, -4, 5, 0}, IntRule::kRound);

    const GLfloat dir[3] = {0.5f, -1.5f, 2.5f};
    glLightfv(light(), GL_SPOT_DIRECTION, dir);
    expectLight(GL_SPOT_DIRECTION, 3, {0.5, -1.5, 2.5}, IntRule::kRound);
    EXPECT_EQ(getLightiv(light(), GL_SPOT_DIRECTION, 3), (std::vector<GLint>{1, -1, 3}));

    const GLint idir[3] = {1, 2, -3};
    glLightiv(light(), GL_SPOT_DIRECTION, idir);
    expectLight(GL_SPOT_DIRECTION, 3, {1, 2, -3}, IntRule::kRound);
    expectOtherLightUntouched(GL_POSITION, 4);
    expectOtherLightUntouched(GL_SPOT_DIRECTION, 3);
}

// spec notes §10: NaN passes the range checks and is stored as given; its integer form is 0. +Inf
// is a legal attenuation and reads back as INT_MAX.
TEST_P(LightRoundTrip, Rule10_NaNAndInfinityAreStoredAndConvertToIntegers) {
    const float nan = std::numeric_limits<float>::quiet_NaN();
    const float inf = std::numeric_limits<float>::infinity();
    glLightf(light(), GL_SPOT_EXPONENT, nan);
    glLightf(light(), GL_LINEAR_ATTENUATION, inf);
    GLSHIM_EXPECT_NO_GL_ERROR();
    EXPECT_TRUE(std::isnan(getLightfv(light(), GL_SPOT_EXPONENT, 1)[0]));
    EXPECT_EQ(getLightiv(light(), GL_SPOT_EXPONENT, 1)[0], 0);
    EXPECT_EQ(getLightfv(light(), GL_LINEAR_ATTENUATION, 1)[0], inf);
    EXPECT_EQ(getLightiv(light(), GL_LINEAR_ATTENUATION, 1)[0], INT_MAX);
}

INSTANTIATE_TEST_SUITE_P(AllLights, LightRoundTrip, ::testing::Range(0, 8),
                         [](const ::testing::TestParamInfo<int>& param) { return "Light" + std::to_string(param.param); });

// ---------------------------------------------------------------------------------------------
// Eye-space snapshots (spec notes §2.1, §2.2): POSITION = M*P (4 components, not divided),
// SPOT_DIRECTION = M_upper3x3 * d (unnormalized), both fixed at call time.

class EyeSpaceRoundTrip : public ContextTest {
protected:
    static void expectLightNear(GLenum light, GLenum pname, const std::vector<double>& want) {
        const auto f = getLightfv(light, pname, want.size());
        const auto i = getLightiv(light, pname, want.size());
        for (std::size_t k = 0; k < want.size(); ++k) {
            EXPECT_TRUE(relClose(f[k], want[k], 1e-5)) << "component " << k;
            EXPECT_EQ(i[k], expectedRoundedInt(static_cast<double>(f[k]))) << "integer component " << k;
        }
    }
    // translate + rotate about a skew axis + non-uniform scale with a mirror.
    static Mat4 affineModelview() {
        glMatrixMode(GL_MODELVIEW);
        glLoadIdentity();
        glTranslatef(1.0f, -2.0f, 3.0f);
        glRotatef(37.0f, 1.0f, 2.0f, 2.0f);
        glScalef(2.0f, 0.5f, -3.0f);
        return translationMatrix(1, -2, 3) * rotationMatrix(37, 1, 2, 2) * scaleMatrix(2, 0.5, -3);
    }
    // A projective matrix (bottom row not 0,0,0,1) with translation, loaded directly.
    static Mat4 projectiveModelview() {
        const GLfloat m[16] = {1.5f, 0.25f, -0.5f, 0.125f,   // column 0
                               -0.75f, 2.0f, 0.5f, -0.25f,   // column 1
                               0.5f, -1.0f, 1.25f, 0.375f,   // column 2
                               4.0f, -3.0f, 2.0f, 1.5f};     // column 3
        glMatrixMode(GL_MODELVIEW);
        glLoadMatrixf(m);
        return Mat4::fromColumnMajor(m);
    }
    static std::vector<double> toVec(const Vec4& v) { return {v[0], v[1], v[2], v[3]}; }
    static std::vector<double> toVec(const std::array<double, 3>& v) { return {v[0], v[1], v[2]}; }
};

TEST_F(EyeSpaceRoundTrip, PositionsUnderAffineModelviewAreMTimesPAndFixedAtCallTime) {
    const Mat4 m = affineModelview();
    const std::array<Vec4, 3> positions = {{{1.5, -0.5, 2.0, 1.0}, {0.3, 0.4, -1.0, 0.0}, {-2.0, 1.0, 0.5, 2.5}}};
    for (std::size_t i = 0; i < positions.size(); ++i) {
        const GLfloat p[4] = {static_cast<float>(positions[i][0]), static_cast<float>(positions[i][1]),
                              static_cast<float>(positions[i][2]), static_cast<float>(positions[i][3])};
        const Vec4 pd = {static_cast<double>(p[0]), static_cast<double>(p[1]), static_cast<double>(p[2]),
                         static_cast<double>(p[3])};
        glLightfv(static_cast<GLenum>(GL_LIGHT0 + i), GL_POSITION, p);
        SCOPED_TRACE(::testing::Message() << "light " << i);
        expectLightNear(static_cast<GLenum>(GL_LIGHT0 + i), GL_POSITION, toVec(m * pd));
    }
    GLSHIM_EXPECT_NO_GL_ERROR();

    // A later modelview change leaves the stored eye-space values alone.
    glLoadIdentity();
    glRotatef(90.0f, 0.0f, 0.0f, 1.0f);
    glTranslatef(5.0f, 5.0f, 5.0f);
    for (std::size_t i = 0; i < positions.size(); ++i) {
        SCOPED_TRACE(::testing::Message() << "after modelview change, light " << i);
        Vec4 pd{};
        for (std::size_t k = 0; k < 4; ++k) pd[k] = asStoredFloat(positions[i][k]);
        expectLightNear(static_cast<GLenum>(GL_LIGHT0 + i), GL_POSITION, toVec(m * pd));
    }
}

TEST_F(EyeSpaceRoundTrip, PositionThroughLightivIsTransformedToo) {
    const Mat4 m = affineModelview();
    const GLint p[4] = {3, -1, 2, 1};
    glLightiv(GL_LIGHT5, GL_POSITION, p);
    expectLightNear(GL_LIGHT5, GL_POSITION, toVec(m * Vec4{3, -1, 2, 1}));
    const GLint d[3] = {-2, 1, 4};
    glLightiv(GL_LIGHT5, GL_SPOT_DIRECTION, d);
    expectLightNear(GL_LIGHT5, GL_SPOT_DIRECTION, toVec(upper3x3Times(m, {-2, 1, 4})));
}

TEST_F(EyeSpaceRoundTrip, SpotDirectionUnderAffineModelviewIsUpper3x3TimesDUnnormalized) {
    const Mat4 m = affineModelview();
    const GLfloat d[3] = {0.25f, -1.0f, 0.5f};
    const std::array<double, 3> dd = {0.25, -1.0, 0.5};
    glLightfv(GL_LIGHT2, GL_SPOT_DIRECTION, d);
    const std::array<double, 3> want = upper3x3Times(m, dd);
    expectLightNear(GL_LIGHT2, GL_SPOT_DIRECTION, toVec(want));

    // The expectation must tell the stored value apart from the normalized one and from one that
    // took the translation: otherwise this test could not fail on those mistakes.
    const double len = std::sqrt(want[0] * want[0] + want[1] * want[1] + want[2] * want[2]);
    ASSERT_GT(std::fabs(len - 1.0), 0.1);
    const auto got = getLightfv(GL_LIGHT2, GL_SPOT_DIRECTION, 3);
    const double gotLen = std::sqrt(static_cast<double>(got[0] * got[0] + got[1] * got[1] + got[2] * got[2]));
    EXPECT_TRUE(relClose(gotLen, len, 1e-5)) << "stored direction must not be normalized";

    glLoadIdentity();
    glScalef(10.0f, 10.0f, 10.0f);
    expectLightNear(GL_LIGHT2, GL_SPOT_DIRECTION, toVec(want));
}

TEST_F(EyeSpaceRoundTrip, ProjectiveModelviewKeepsAllFourPositionComponentsUndivided) {
    const Mat4 m = projectiveModelview();
    const GLfloat p[4] = {1.0f, 2.0f, -3.0f, 1.0f};
    glLightfv(GL_LIGHT3, GL_POSITION, p);
    const Vec4 want = m * Vec4{1, 2, -3, 1};
    ASSERT_GT(std::fabs(want[3] - 1.0), 0.1) << "the matrix must change w for this test to mean anything";
    expectLightNear(GL_LIGHT3, GL_POSITION, toVec(want));

    const GLfloat dirLight[4] = {0.0f, 1.0f, 1.0f, 0.0f};
    glLightfv(GL_LIGHT4, GL_POSITION, dirLight);
    expectLightNear(GL_LIGHT4, GL_POSITION, toVec(m * Vec4{0, 1, 1, 0}));

    glLoadIdentity();
    expectLightNear(GL_LIGHT3, GL_POSITION, toVec(want));
}

TEST_F(EyeSpaceRoundTrip, SpotDirectionUnderProjectiveModelviewUsesOnlyUpper3x3) {
    const Mat4 m = projectiveModelview();
    const GLfloat d[3] = {1.0f, -2.0f, 0.5f};
    glLightfv(GL_LIGHT6, GL_SPOT_DIRECTION, d);
    const std::array<double, 3> want = upper3x3Times(m, {1, -2, 0.5});
    // With the translation column (4,-3,2) a full M*(d,1) would differ clearly.
    const Vec4 withTranslation = m * Vec4{1, -2, 0.5, 1};
    ASSERT_GT(std::fabs(withTranslation[0] - want[0]), 1.0);
    expectLightNear(GL_LIGHT6, GL_SPOT_DIRECTION, toVec(want));

    glLoadIdentity();
    glTranslatef(1.0f, 1.0f, 1.0f);
    expectLightNear(GL_LIGHT6, GL_SPOT_DIRECTION, toVec(want));
}

// ---------------------------------------------------------------------------------------------
// Materials: every pname, FRONT / BACK / FRONT_AND_BACK, float and integer setters and getters.

class MaterialRoundTrip : public ContextTest, public ::testing::WithParamInterface<GLenum> {
protected:
    GLenum face() const { return GetParam(); }
    bool sets(GLenum queried) const { return face() == GL_FRONT_AND_BACK || face() == queried; }

    // want for the face(s) the setter targeted, initial values for the other one.
    static void expectMaterial(GLenum queriedFace, GLenum pname, const std::vector<double>& want, IntRule rule) {
        const auto f = getMaterialfv(queriedFace, pname, want.size());
        const auto i = getMaterialiv(queriedFace, pname, want.size());
        if (rule == IntRule::kColor) {
            expectColorQueries(f, i, want);
        } else {
            expectRoundedQueries(f, i, want);
        }
        GLSHIM_EXPECT_NO_GL_ERROR();
    }
    void expectBothFaces(GLenum pname, const std::vector<double>& want, IntRule rule) const {
        for (GLenum q : {GLenum{GL_FRONT}, GLenum{GL_BACK}}) {
            SCOPED_TRACE(q == GL_FRONT ? "queried GL_FRONT" : "queried GL_BACK");
            expectMaterial(q, pname, sets(q) ? want : initialMaterialValue(pname), rule);
        }
    }
};

TEST_P(MaterialRoundTrip, ColorPnamesThroughMaterialfv) {
    const std::array<std::pair<GLenum, const char*>, 4> pnames = {
        {{GL_AMBIENT, "GL_AMBIENT"}, {GL_DIFFUSE, "GL_DIFFUSE"}, {GL_SPECULAR, "GL_SPECULAR"}, {GL_EMISSION, "GL_EMISSION"}}};
    for (const auto& [pname, name] : pnames) {
        SCOPED_TRACE(name);
        const GLfloat v[4] = {0.125f, -0.75f, 1.25f, 0.5f};
        glMaterialfv(face(), pname, v);
        expectBothFaces(pname, {0.125, -0.75, 1.25, 0.5}, IntRule::kColor);
    }
}

TEST_P(MaterialRoundTrip, ColorPnamesThroughMaterialivUseSignedIntegerMap) {
    for (GLenum pname : {GLenum{GL_AMBIENT}, GLenum{GL_DIFFUSE}, GLenum{GL_SPECULAR}, GLenum{GL_EMISSION}}) {
        for (const auto& c : kIntColors) {
            SCOPED_TRACE(::testing::Message() << "pname 0x" << std::hex << pname << " c0=" << std::dec << c[0]);
            glMaterialiv(face(), pname, c.data());
            expectBothFaces(pname, intColorsToDoubles(c), IntRule::kColor);
        }
    }
}

TEST_P(MaterialRoundTrip, AmbientAndDiffuseSetsBothAndNothingElse) {
    const GLfloat v[4] = {0.3f, 0.6f, 0.9f, 0.4f};
    glMaterialfv(face(), GL_AMBIENT_AND_DIFFUSE, v);
    const std::vector<double> want = {asStoredFloat(0.3), asStoredFloat(0.6), asStoredFloat(0.9), asStoredFloat(0.4)};
    expectBothFaces(GL_AMBIENT, want, IntRule::kColor);
    expectBothFaces(GL_DIFFUSE, want, IntRule::kColor);
    expectBothFaces(GL_SPECULAR, initialMaterialValue(GL_SPECULAR), IntRule::kColor);
    expectBothFaces(GL_EMISSION, initialMaterialValue(GL_EMISSION), IntRule::kColor);

    const GLint c[4] = {INT_MIN, 0, INT_MAX, 1 << 29};
    glMaterialiv(face(), GL_AMBIENT_AND_DIFFUSE, c);
    const std::vector<double> wantI = intColorsToDoubles({c[0], c[1], c[2], c[3]});
    expectBothFaces(GL_AMBIENT, wantI, IntRule::kColor);
    expectBothFaces(GL_DIFFUSE, wantI, IntRule::kColor);
}

TEST_P(MaterialRoundTrip, ShininessThroughAllFourSetterForms) {
    glMaterialf(face(), GL_SHININESS, 17.5f);
    expectBothFaces(GL_SHININESS, {17.5}, IntRule::kRound);
    glMateriali(face(), GL_SHININESS, 64);
    expectBothFaces(GL_SHININESS, {64}, IntRule::kRound);
    const GLfloat fv[1] = {127.25f};
    glMaterialfv(face(), GL_SHININESS, fv);
    expectBothFaces(GL_SHININESS, {127.25}, IntRule::kRound);
    const GLint iv[1] = {128};
    glMaterialiv(face(), GL_SHININESS, iv);
    expectBothFaces(GL_SHININESS, {128}, IntRule::kRound);
}

TEST_P(MaterialRoundTrip, ColorIndexesConvertDirectly) {
    const GLfloat fv[3] = {1.5f, 2.25f, 7.75f};
    glMaterialfv(face(), GL_COLOR_INDEXES, fv);
    expectBothFaces(GL_COLOR_INDEXES, {1.5, 2.25, 7.75}, IntRule::kRound);
    if (sets(GL_FRONT)) {
        EXPECT_EQ(getMaterialiv(GL_FRONT, GL_COLOR_INDEXES, 3), (std::vector<GLint>{2, 2, 8}));
    }
    const GLint iv[3] = {3, 5, 9};
    glMaterialiv(face(), GL_COLOR_INDEXES, iv);
    expectBothFaces(GL_COLOR_INDEXES, {3, 5, 9}, IntRule::kRound);
}

INSTANTIATE_TEST_SUITE_P(AllFaces, MaterialRoundTrip,
                         ::testing::Values(GLenum{GL_FRONT}, GLenum{GL_BACK}, GLenum{GL_FRONT_AND_BACK}),
                         [](const ::testing::TestParamInfo<GLenum>& param) {
                             return std::string(param.param == GL_FRONT ? "Front"
                                                : param.param == GL_BACK ? "Back"
                                                                        : "FrontAndBack");
                         });

// ---------------------------------------------------------------------------------------------
// Light model (spec notes §5.5: AMBIENT uses the color map, booleans are "non-zero is TRUE",
// COLOR_CONTROL compares the converted value with the enum).

using LightModelRoundTrip = ContextTest;

void expectLightModelScalar(GLenum pname, double want) {
    EXPECT_EQ(static_cast<int>(getBooleanv(pname, 1)[0]), static_cast<int>(expectedBool(want)));
    EXPECT_EQ(getIntegerv(pname, 1)[0], expectedRoundedInt(want));
    EXPECT_EQ(getFloatv(pname, 1)[0], static_cast<float>(want));
    EXPECT_EQ(getDoublev(pname, 1)[0], want);
    GLSHIM_EXPECT_NO_GL_ERROR();
}

TEST_F(LightModelRoundTrip, AmbientThroughLightModelfv) {
    const GLfloat v[4] = {0.0f, -0.25f, 1.75f, 0.5f};
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, v);
    const auto f = getFloatv(GL_LIGHT_MODEL_AMBIENT, 4);
    expectColorQueries(f, getIntegerv(GL_LIGHT_MODEL_AMBIENT, 4), {0.0, -0.25, 1.75, 0.5});
    const auto d = getDoublev(GL_LIGHT_MODEL_AMBIENT, 4);
    const auto b = getBooleanv(GL_LIGHT_MODEL_AMBIENT, 4);
    for (std::size_t k = 0; k < 4; ++k) {
        EXPECT_EQ(d[k], static_cast<double>(v[k]));
        EXPECT_EQ(static_cast<int>(b[k]), static_cast<int>(expectedBool(static_cast<double>(v[k]))));
    }
    GLSHIM_EXPECT_NO_GL_ERROR();
}

// spec notes §10 / §5.6: GetBooleanv is TRUE for any non-zero value, NaN included; colors are never
// clamped.
TEST_F(LightModelRoundTrip, Rule10_NaNAmbientIsStoredAndReadsTrueAsBoolean) {
    const float nan = std::numeric_limits<float>::quiet_NaN();
    const GLfloat v[4] = {nan, 0.0f, -0.0f, 1.0f};
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, v);
    GLSHIM_EXPECT_NO_GL_ERROR();
    EXPECT_TRUE(std::isnan(getFloatv(GL_LIGHT_MODEL_AMBIENT, 4)[0]));
    const auto b = getBooleanv(GL_LIGHT_MODEL_AMBIENT, 4);
    EXPECT_EQ(static_cast<int>(b[0]), GL_TRUE);
    EXPECT_EQ(static_cast<int>(b[1]), GL_FALSE);
    EXPECT_EQ(static_cast<int>(b[2]), GL_FALSE) << "-0 equals 0";
    EXPECT_EQ(static_cast<int>(b[3]), GL_TRUE);
}

TEST_F(LightModelRoundTrip, AmbientThroughLightModelivUsesSignedIntegerMap) {
    for (const auto& c : kIntColors) {
        SCOPED_TRACE(::testing::Message() << "c0=" << c[0]);
        glLightModeliv(GL_LIGHT_MODEL_AMBIENT, c.data());
        expectColorQueries(getFloatv(GL_LIGHT_MODEL_AMBIENT, 4), getIntegerv(GL_LIGHT_MODEL_AMBIENT, 4),
                           intColorsToDoubles(c));
        const auto d = getDoublev(GL_LIGHT_MODEL_AMBIENT, 4);
        for (std::size_t k = 0; k < 4; ++k) EXPECT_TRUE(floatClose(d[k], intColorToDouble(c[k])));
    }
}

TEST_F(LightModelRoundTrip, BooleansThroughAllFourSetterForms) {
    for (GLenum pname : {GLenum{GL_LIGHT_MODEL_LOCAL_VIEWER}, GLenum{GL_LIGHT_MODEL_TWO_SIDE}}) {
        SCOPED_TRACE(pname == GL_LIGHT_MODEL_LOCAL_VIEWER ? "LOCAL_VIEWER" : "TWO_SIDE");
        // Any non-zero value is TRUE, and reads back as 1.
        glLightModelf(pname, 0.5f);
        expectLightModelScalar(pname, 1.0);
        glLightModelf(pname, 0.0f);
        expectLightModelScalar(pname, 0.0);
        glLightModeli(pname, -3);
        expectLightModelScalar(pname, 1.0);
        glLightModeli(pname, 0);
        expectLightModelScalar(pname, 0.0);
        const GLfloat fv1[1] = {2.0f};
        const GLfloat fv0[1] = {0.0f};
        glLightModelfv(pname, fv1);
        expectLightModelScalar(pname, 1.0);
        glLightModelfv(pname, fv0);
        expectLightModelScalar(pname, 0.0);
        const GLint iv1[1] = {7};
        const GLint iv0[1] = {0};
        glLightModeliv(pname, iv1);
        expectLightModelScalar(pname, 1.0);
        glLightModeliv(pname, iv0);
        expectLightModelScalar(pname, 0.0);
    }
}

TEST_F(LightModelRoundTrip, ColorControlThroughAllFourSetterForms) {
    const double kSeparate = static_cast<double>(GL_SEPARATE_SPECULAR_COLOR);
    const double kSingle = static_cast<double>(GL_SINGLE_COLOR);
    glLightModelf(GL_LIGHT_MODEL_COLOR_CONTROL, static_cast<GLfloat>(GL_SEPARATE_SPECULAR_COLOR));
    expectLightModelScalar(GL_LIGHT_MODEL_COLOR_CONTROL, kSeparate);
    glLightModeli(GL_LIGHT_MODEL_COLOR_CONTROL, GL_SINGLE_COLOR);
    expectLightModelScalar(GL_LIGHT_MODEL_COLOR_CONTROL, kSingle);
    const GLfloat fv[1] = {static_cast<GLfloat>(GL_SEPARATE_SPECULAR_COLOR)};
    glLightModelfv(GL_LIGHT_MODEL_COLOR_CONTROL, fv);
    expectLightModelScalar(GL_LIGHT_MODEL_COLOR_CONTROL, kSeparate);
    EXPECT_EQ(getFloatv(GL_LIGHT_MODEL_COLOR_CONTROL, 1)[0], 33274.0f);
    const GLint iv[1] = {GL_SINGLE_COLOR};
    glLightModeliv(GL_LIGHT_MODEL_COLOR_CONTROL, iv);
    expectLightModelScalar(GL_LIGHT_MODEL_COLOR_CONTROL, kSingle);
}

// ---------------------------------------------------------------------------------------------
// Current color, secondary color and normal: every type variant (Table 2.9 conversions).

struct CurrentCase {
    std::string name;
    std::function<void()> call;
    std::vector<double> want;
};

constexpr GLbyte kB[4] = {-128, 127, 0, 5};
constexpr GLshort kS[4] = {-32768, 32767, 0, -2};
constexpr GLint kI[4] = {INT_MIN, INT_MAX, 0, 12345678};
constexpr GLfloat kF[4] = {0.25f, 0.5f, 0.75f, 0.125f};
constexpr GLdouble kD[4] = {0.1, 0.2, 0.3, 0.4};
constexpr GLubyte kUB[4] = {0, 255, 51, 128};
constexpr GLushort kUS[4] = {0, 65535, 1000, 32768};
constexpr GLuint kUI[4] = {0u, 4294967295u, 1u, 2147483648u};

template <typename T>
std::vector<double> signedWant(const T (&v)[4], int bits, std::size_t n) {
    std::vector<double> r;
    for (std::size_t k = 0; k < n; ++k) r.push_back(signedNormToDouble(static_cast<double>(v[k]), bits));
    return r;
}
template <typename T>
std::vector<double> unsignedWant(const T (&v)[4], int bits, std::size_t n) {
    std::vector<double> r;
    for (std::size_t k = 0; k < n; ++k) r.push_back(unsignedNormToDouble(static_cast<double>(v[k]), bits));
    return r;
}
template <typename T>
std::vector<double> exactWant(const T (&v)[4], std::size_t n) {
    std::vector<double> r;
    for (std::size_t k = 0; k < n; ++k) r.push_back(static_cast<double>(v[k]));
    return r;
}
std::vector<double> withAlphaOne(std::vector<double> v) {
    v.push_back(1.0);
    return v;
}

std::vector<CurrentCase> colorCases() {
    return {
        {"glColor3b", [] { glColor3b(kB[0], kB[1], kB[2]); }, withAlphaOne(signedWant(kB, 8, 3))},
        {"glColor3bv", [] { glColor3bv(kB); }, withAlphaOne(signedWant(kB, 8, 3))},
        {"glColor4b", [] { glColor4b(kB[0], kB[1], kB[2], kB[3]); }, signedWant(kB, 8, 4)},
        {"glColor4bv", [] { glColor4bv(kB); }, signedWant(kB, 8, 4)},
        {"glColor3s", [] { glColor3s(kS[0], kS[1], kS[2]); }, withAlphaOne(signedWant(kS, 16, 3))},
        {"glColor3sv", [] { glColor3sv(kS); }, withAlphaOne(signedWant(kS, 16, 3))},
        {"glColor4s", [] { glColor4s(kS[0], kS[1], kS[2], kS[3]); }, signedWant(kS, 16, 4)},
        {"glColor4sv", [] { glColor4sv(kS); }, signedWant(kS, 16, 4)},
        {"glColor3i", [] { glColor3i(kI[0], kI[1], kI[2]); }, withAlphaOne(signedWant(kI, 32, 3))},
        {"glColor3iv", [] { glColor3iv(kI); }, withAlphaOne(signedWant(kI, 32, 3))},
        {"glColor4i", [] { glColor4i(kI[0], kI[1], kI[2], kI[3]); }, signedWant(kI, 32, 4)},
        {"glColor4iv", [] { glColor4iv(kI); }, signedWant(kI, 32, 4)},
        {"glColor3f", [] { glColor3f(kF[0], kF[1], kF[2]); }, withAlphaOne(exactWant(kF, 3))},
        {"glColor3fv", [] { glColor3fv(kF); }, withAlphaOne(exactWant(kF, 3))},
        {"glColor4f", [] { glColor4f(kF[0], kF[1], kF[2], kF[3]); }, exactWant(kF, 4)},
        {"glColor4fv", [] { glColor4fv(kF); }, exactWant(kF, 4)},
        {"glColor3d", [] { glColor3d(kD[0], kD[1], kD[2]); }, withAlphaOne(exactWant(kD, 3))},
        {"glColor3dv", [] { glColor3dv(kD); }, withAlphaOne(exactWant(kD, 3))},
        {"glColor4d", [] { glColor4d(kD[0], kD[1], kD[2], kD[3]); }, exactWant(kD, 4)},
        {"glColor4dv", [] { glColor4dv(kD); }, exactWant(kD, 4)},
        {"glColor3ub", [] { glColor3ub(kUB[0], kUB[1], kUB[2]); }, withAlphaOne(unsignedWant(kUB, 8, 3))},
        {"glColor3ubv", [] { glColor3ubv(kUB); }, withAlphaOne(unsignedWant(kUB, 8, 3))},
        {"glColor4ub", [] { glColor4ub(kUB[0], kUB[1], kUB[2], kUB[3]); }, unsignedWant(kUB, 8, 4)},
        {"glColor4ubv", [] { glColor4ubv(kUB); }, unsignedWant(kUB, 8, 4)},
        {"glColor3us", [] { glColor3us(kUS[0], kUS[1], kUS[2]); }, withAlphaOne(unsignedWant(kUS, 16, 3))},
        {"glColor3usv", [] { glColor3usv(kUS); }, withAlphaOne(unsignedWant(kUS, 16, 3))},
        {"glColor4us", [] { glColor4us(kUS[0], kUS[1], kUS[2], kUS[3]); }, unsignedWant(kUS, 16, 4)},
        {"glColor4usv", [] { glColor4usv(kUS); }, unsignedWant(kUS, 16, 4)},
        {"glColor3ui", [] { glColor3ui(kUI[0], kUI[1], kUI[2]); }, withAlphaOne(unsignedWant(kUI, 32, 3))},
        {"glColor3uiv", [] { glColor3uiv(kUI); }, withAlphaOne(unsignedWant(kUI, 32, 3))},
        {"glColor4ui", [] { glColor4ui(kUI[0], kUI[1], kUI[2], kUI[3]); }, unsignedWant(kUI, 32, 4)},
        {"glColor4uiv", [] { glColor4uiv(kUI); }, unsignedWant(kUI, 32, 4)},
    };
}

std::vector<CurrentCase> secondaryColorCases() {
    return {
        {"glSecondaryColor3b", [] { glSecondaryColor3b(kB[0], kB[1], kB[2]); }, withAlphaOne(signedWant(kB, 8, 3))},
        {"glSecondaryColor3bv", [] { glSecondaryColor3bv(kB); }, withAlphaOne(signedWant(kB, 8, 3))},
        {"glSecondaryColor3s", [] { glSecondaryColor3s(kS[0], kS[1], kS[2]); }, withAlphaOne(signedWant(kS, 16, 3))},
        {"glSecondaryColor3sv", [] { glSecondaryColor3sv(kS); }, withAlphaOne(signedWant(kS, 16, 3))},
        {"glSecondaryColor3i", [] { glSecondaryColor3i(kI[0], kI[1], kI[2]); }, withAlphaOne(signedWant(kI, 32, 3))},
        {"glSecondaryColor3iv", [] { glSecondaryColor3iv(kI); }, withAlphaOne(signedWant(kI, 32, 3))},
        {"glSecondaryColor3f", [] { glSecondaryColor3f(kF[0], kF[1], kF[2]); }, withAlphaOne(exactWant(kF, 3))},
        {"glSecondaryColor3fv", [] { glSecondaryColor3fv(kF); }, withAlphaOne(exactWant(kF, 3))},
        {"glSecondaryColor3d", [] { glSecondaryColor3d(kD[0], kD[1], kD[2]); }, withAlphaOne(exactWant(kD, 3))},
        {"glSecondaryColor3dv", [] { glSecondaryColor3dv(kD); }, withAlphaOne(exactWant(kD, 3))},
        {"glSecondaryColor3ub", [] { glSecondaryColor3ub(kUB[0], kUB[1], kUB[2]); }, withAlphaOne(unsignedWant(kUB, 8, 3))},
        {"glSecondaryColor3ubv", [] { glSecondaryColor3ubv(kUB); }, withAlphaOne(unsignedWant(kUB, 8, 3))},
        {"glSecondaryColor3us", [] { glSecondaryColor3us(kUS[0], kUS[1], kUS[2]); }, withAlphaOne(unsignedWant(kUS, 16, 3))},
        {"glSecondaryColor3usv", [] { glSecondaryColor3usv(kUS); }, withAlphaOne(unsignedWant(kUS, 16, 3))},
        {"glSecondaryColor3ui", [] { glSecondaryColor3ui(kUI[0], kUI[1], kUI[2]); }, withAlphaOne(unsignedWant(kUI, 32, 3))},
        {"glSecondaryColor3uiv", [] { glSecondaryColor3uiv(kUI); }, withAlphaOne(unsignedWant(kUI, 32, 3))},
    };
}

std::vector<CurrentCase> normalCases() {
    return {
        {"glNormal3b", [] { glNormal3b(kB[0], kB[1], kB[2]); }, signedWant(kB, 8, 3)},
        {"glNormal3bv", [] { glNormal3bv(kB); }, signedWant(kB, 8, 3)},
        {"glNormal3s", [] { glNormal3s(kS[0], kS[1], kS[2]); }, signedWant(kS, 16, 3)},
        {"glNormal3sv", [] { glNormal3sv(kS); }, signedWant(kS, 16, 3)},
        {"glNormal3i", [] { glNormal3i(kI[0], kI[1], kI[2]); }, signedWant(kI, 32, 3)},
        {"glNormal3iv", [] { glNormal3iv(kI); }, signedWant(kI, 32, 3)},
        {"glNormal3f", [] { glNormal3f(kF[0], kF[1], kF[2]); }, exactWant(kF, 3)},
        {"glNormal3fv", [] { glNormal3fv(kF); }, exactWant(kF, 3)},
        {"glNormal3d", [] { glNormal3d(kD[0], kD[1], kD[2]); }, exactWant(kD, 3)},
        {"glNormal3dv", [] { glNormal3dv(kD); }, exactWant(kD, 3)},
    };
}

using CurrentRoundTrip = ContextTest;

// Before each case the current value is set to something distinct, so a 3-component form that
// forgot alpha (or a call that did nothing) is visible.
void runCurrentCases(const std::vector<CurrentCase>& cases, GLenum pname, const std::function<void()>& reset) {
    for (const CurrentCase& c : cases) {
        SCOPED_TRACE(c.name);
        reset();
        c.call();
        GLSHIM_EXPECT_NO_GL_ERROR();
        const auto f = getFloatv(pname, c.want.size());
        for (std::size_t k = 0; k < c.want.size(); ++k) EXPECT_TRUE(floatClose(f[k], c.want[k])) << "component " << k;
        const auto i = getIntegerv(pname, c.want.size());
        for (std::size_t k = 0; k < c.want.size(); ++k)
            EXPECT_EQ(i[k], expectedColorInt(static_cast<double>(f[k]))) << "integer component " << k;
    }
}

TEST_F(CurrentRoundTrip, EveryColorVariantConvertsPerTable2_9) {
    runCurrentCases(colorCases(), GL_CURRENT_COLOR, [] { glColor4f(0.3f, 0.3f, 0.3f, 0.3f); });
}

TEST_F(CurrentRoundTrip, EverySecondaryColorVariantConvertsAndKeepsAlphaOne) {
    runCurrentCases(secondaryColorCases(), GL_CURRENT_SECONDARY_COLOR, [] { glSecondaryColor3f(0.3f, 0.3f, 0.3f); });
}

TEST_F(CurrentRoundTrip, EveryNormalVariantConvertsAndIsStoredUnnormalized) {
    runCurrentCases(normalCases(), GL_CURRENT_NORMAL, [] { glNormal3f(0.3f, 0.3f, 0.3f); });
    // A non-unit normal is returned exactly as given (spec notes §2.3).
    glNormal3f(3.0f, -4.0f, 12.0f);
    EXPECT_EQ(getFloatv(GL_CURRENT_NORMAL, 3), (std::vector<GLfloat>{3.0f, -4.0f, 12.0f}));
    EXPECT_EQ(getDoublev(GL_CURRENT_NORMAL, 3), (std::vector<GLdouble>{3.0, -4.0, 12.0}));
}

TEST_F(CurrentRoundTrip, CurrentColorThroughDoubleAndBooleanGetters) {
    glColor4f(0.0f, 0.5f, -0.25f, 1.0f);
    EXPECT_EQ(getDoublev(GL_CURRENT_COLOR, 4), (std::vector<GLdouble>{0.0, 0.5, -0.25, 1.0}));
    const auto b = getBooleanv(GL_CURRENT_COLOR, 4);
    EXPECT_EQ(static_cast<int>(b[0]), GL_FALSE);
    EXPECT_EQ(static_cast<int>(b[1]), GL_TRUE);
    EXPECT_EQ(static_cast<int>(b[2]), GL_TRUE);
    EXPECT_EQ(getIntegerv(GL_CURRENT_COLOR, 4)[3], INT_MAX);
    glSecondaryColor3f(0.0f, 1.0f, -1.0f);
    EXPECT_EQ(getIntegerv(GL_CURRENT_SECONDARY_COLOR, 4), (std::vector<GLint>{0, INT_MAX, INT_MIN, INT_MAX}));
    glNormal3f(0.0f, -1.0f, 1.0f);
    EXPECT_EQ(getIntegerv(GL_CURRENT_NORMAL, 3), (std::vector<GLint>{0, INT_MIN, INT_MAX}));
}

}  // namespace
}  // namespace glshim::test
