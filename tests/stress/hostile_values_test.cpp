// Issue 7.1/7.4: non-finite and out-of-float-range arguments to the matrix, current-value, light, material and query commands: stored as IEEE gives them (spec notes §10), errors where spec notes §5.3 says, never a trap, and lighting afterwards finite in [0,1].
#include <GL/gl.h>
#include <GL/glext.h>
#include <gtest/gtest.h>

#include <array>
#include <climits>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <vector>

#include "glshim/glshim.h"
#include "stress/stress_harness.hpp"

namespace glshim::test::stress {
namespace {

constexpr float kInfF = std::numeric_limits<float>::infinity();
constexpr float kNaNF = std::numeric_limits<float>::quiet_NaN();
constexpr double kHuge = 1e300;  // beyond float: converts to ±∞

class HostileValues : public ::testing::Test {
protected:
    void SetUp() override {
        GlshimContextDesc desc{GLSHIM_BACKEND_CAPTURE, 64, 64};
        ctx_ = glshimCreateContext(&desc);
        ASSERT_NE(ctx_, nullptr);
        glshimMakeCurrent(ctx_);
    }
    void TearDown() override {
        if (abandoned_) return;  // a trap left the context mid-call: never touch it again
        glshimMakeCurrent(nullptr);
        glshimDestroyContext(ctx_);
    }

    // Runs library calls; a trap fails the test and abandons the context.
    template <typename F>
    bool call(const char* what, F&& body) {
        const auto r = libraryCall(what, std::forward<F>(body));
        if (!r) {
            ADD_FAILURE() << r.message();
            abandoned_ = true;
        }
        return static_cast<bool>(r);
    }

    GLenum error() {
        GLenum e = GL_NO_ERROR;
        call("glGetError", [&] { e = glGetError(); });
        return e;
    }

    std::array<GLfloat, 16> floats(GLenum pname) {
        std::array<GLfloat, 16> v{};
        v.fill(-12345.0f);
        call("glGetFloatv", [&] { glGetFloatv(pname, v.data()); });
        return v;
    }
    std::array<GLint, 16> ints(GLenum pname) {
        std::array<GLint, 16> v{};
        v.fill(-12345);
        call("glGetIntegerv", [&] { glGetIntegerv(pname, v.data()); });
        return v;
    }

    // Lights a few points with whatever state the test left and checks every captured color.
    void expectLitPointsFiniteInUnitRange(const char* after) {
        std::vector<GlshimCapturedVertex> got;
        const bool ok = call(after, [&] {
            glEnable(GL_LIGHTING);
            glEnable(GL_LIGHT0);
            glBegin(GL_POINTS);
            const float normals[3][3] = {{0, 0, 1}, {0.6f, 0, 0.8f}, {0, 0, -1}};
            for (int i = 0; i < 3; ++i) {
                glNormal3fv(normals[i]);
                glVertex3f(0.5f * static_cast<float>(i), 0.25f, -1.0f);
            }
            glEnd();
            const int n = glshimCaptureCount(ctx_);
            for (int i = 0; i < n; ++i) {
                GlshimCapturedDraw d{};
                if (glshimCaptureGet(ctx_, i, &d)) got.insert(got.end(), d.vertices, d.vertices + d.vertex_count);
            }
            glshimCaptureClear(ctx_);
        });
        if (!ok) return;
        EXPECT_EQ(got.size(), 3u) << after;
        for (const GlshimCapturedVertex& v : got)
            for (int k = 0; k < 4; ++k) {
                EXPECT_TRUE(std::isfinite(v.color[k]) && v.color[k] >= 0.0f && v.color[k] <= 1.0f)
                    << after << ": color[" << k << "] = " << v.color[k];
                EXPECT_TRUE(std::isfinite(v.secondary_color[k]) && v.secondary_color[k] >= 0.0f &&
                            v.secondary_color[k] <= 1.0f)
                    << after << ": secondary[" << k << "] = " << v.secondary_color[k];
            }
    }

    GlshimContext* ctx_ = nullptr;
    bool abandoned_ = false;
};

TEST_F(HostileValues, RotationAboutHugeOrTinyAxisKeepsItsDirection) {
    // GL 2.1 §2.11.2: only the axis direction matters; (0,0,1e300) and (0,0,1e-45) are the z axis.
    std::array<GLfloat, 16> expected{}, huge{}, tiny{};
    call("glRotated", [&] {
        glLoadIdentity();
        glRotated(90.0, 0.0, 0.0, 1.0);
    });
    expected = floats(GL_MODELVIEW_MATRIX);
    call("glRotated huge axis", [&] {
        glLoadIdentity();
        glRotated(90.0, 0.0, 0.0, kHuge);
    });
    huge = floats(GL_MODELVIEW_MATRIX);
    call("glRotatef denormal axis", [&] {
        glLoadIdentity();
        glRotatef(90.0f, 0.0f, 0.0f, std::numeric_limits<float>::denorm_min());
    });
    tiny = floats(GL_MODELVIEW_MATRIX);
    for (int i = 0; i < 16; ++i) {
        EXPECT_EQ(huge[i], expected[i]) << "huge axis, element " << i;
        EXPECT_EQ(tiny[i], expected[i]) << "denormal axis, element " << i;
    }
    EXPECT_NEAR(expected[1], 1.0f, 1e-7f);  // a real 90° rotation: x goes to y
    EXPECT_EQ(error(), static_cast<GLenum>(GL_NO_ERROR));
}

TEST_F(HostileValues, RotationWithNonFiniteAngleOrAxisNeverTraps) {
    call("glRotatef(inf)", [] { glRotatef(kInfF, 0.0f, 0.0f, 1.0f); });
    call("glRotatef(NaN axis)", [] { glRotatef(30.0f, kNaNF, 1.0f, 0.0f); });
    call("glRotated(inf axis)", [] { glRotated(30.0, 0.0, -HUGE_VAL, 0.0); });
    EXPECT_EQ(error(), static_cast<GLenum>(GL_NO_ERROR));
    expectLitPointsFiniteInUnitRange("after rotations by non-finite angles");
}

TEST_F(HostileValues, MatricesBeyondFloatBecomeInfinitiesAndQueriesClamp) {
    call("glScaled", [] {
        glLoadIdentity();
        glScaled(kHuge, -kHuge, 1e-320);  // ±∞ and 0 once stored as float
    });
    const auto f = floats(GL_MODELVIEW_MATRIX);
    EXPECT_EQ(f[0], kInfF);
    EXPECT_EQ(f[5], -kInfF);
    EXPECT_EQ(f[10], 0.0f);
    const auto i = ints(GL_MODELVIEW_MATRIX);
    EXPECT_EQ(i[0], INT_MAX);  // too large: the nearest representable value (spec notes §5.6)
    EXPECT_EQ(i[5], INT_MIN);
    EXPECT_EQ(error(), static_cast<GLenum>(GL_NO_ERROR));
    expectLitPointsFiniteInUnitRange("after glScaled(1e300)");

    call("glTranslated and glMultMatrixd", [] {
        glLoadIdentity();
        glTranslated(kHuge, std::nan(""), -kHuge);
        const GLdouble m[16] = {kHuge, 0, 0, 0, 0, -kHuge, 0, 0, 0, 0, std::nan(""), 0, 1e308, 1e308, 0, 1};
        glMultMatrixd(m);
        glMultTransposeMatrixd(m);
    });
    const auto g = ints(GL_MODELVIEW_MATRIX);  // NaN entries read as 0 through glGetIntegerv
    for (int k = 0; k < 16; ++k) EXPECT_NE(g[k], -12345) << "element " << k << " not written";
    EXPECT_EQ(error(), static_cast<GLenum>(GL_NO_ERROR));
    expectLitPointsFiniteInUnitRange("after glTranslated/glMultMatrixd beyond float");
}

TEST_F(HostileValues, FrustumAndOrthoWithExtremeBoundsNeverTrap) {
    call("glFrustum", [] {
        glMatrixMode(GL_PROJECTION);
        glLoadIdentity();
        glFrustum(-1e308, 1e308, -1e-308, 1e-308, 1e-300, 1e300);
        glLoadIdentity();
        glFrustum(std::nan(""), 1, -1, 1, 1, 10);
    });
    EXPECT_EQ(error(), static_cast<GLenum>(GL_NO_ERROR));
    call("glFrustum(near = NaN)", [] { glFrustum(-1, 1, -1, 1, std::nan(""), 10); });
    call("glOrtho", [] {
        glLoadIdentity();
        glOrtho(-1e308, 1e308, -HUGE_VAL, HUGE_VAL, std::nan(""), 1);
        glMatrixMode(GL_MODELVIEW);
    });
    error();
    // GL 2.1 §2.11.2: the errors of glFrustum still come first for the finite cases.
    call("glFrustum(near = 0)", [] { glFrustum(-1, 1, -1, 1, 0.0, 10); });
    EXPECT_EQ(error(), static_cast<GLenum>(GL_INVALID_VALUE));
    expectLitPointsFiniteInUnitRange("after extreme projections");
}

TEST_F(HostileValues, DepthRangeClampsNaNToZeroAndInfinityToOne) {
    call("glDepthRange", [] { glDepthRange(std::nan(""), HUGE_VAL); });
    const auto d = floats(GL_DEPTH_RANGE);
    EXPECT_EQ(d[0], 0.0f);
    EXPECT_EQ(d[1], 1.0f);
    call("glDepthRange", [] { glDepthRange(-HUGE_VAL, 1e-320); });
    const auto e = floats(GL_DEPTH_RANGE);
    EXPECT_EQ(e[0], 0.0f);
    EXPECT_GE(e[1], 0.0f);
    EXPECT_LE(e[1], 1e-30f);
    EXPECT_EQ(error(), static_cast<GLenum>(GL_NO_ERROR));
}

TEST_F(HostileValues, DoubleCurrentValuesBeyondFloatAreStoredAsInfinities) {
    call("glColor4d, glNormal3d, glTexCoord4d, glSecondaryColor3d", [] {
        glColor4d(kHuge, -kHuge, std::nan(""), 1e-320);
        glNormal3d(kHuge, 0.0, -kHuge);
        glTexCoord4d(kHuge, -kHuge, 1e-320, std::nan(""));
        glSecondaryColor3d(-kHuge, kHuge, 0.5);
    });
    const auto color = floats(GL_CURRENT_COLOR);
    EXPECT_EQ(color[0], kInfF);
    EXPECT_EQ(color[1], -kInfF);
    EXPECT_TRUE(std::isnan(color[2]));
    EXPECT_EQ(color[3], 0.0f);
    // Colors to integers (GL 2.1 §6.1.2): ±∞ clamp to the integer range, NaN gives 0.
    const auto icolor = ints(GL_CURRENT_COLOR);
    EXPECT_EQ(icolor[0], INT_MAX);
    EXPECT_EQ(icolor[1], INT_MIN);
    EXPECT_EQ(icolor[2], 0);
    const auto normal = floats(GL_CURRENT_NORMAL);
    EXPECT_EQ(normal[0], kInfF);
    EXPECT_EQ(normal[2], -kInfF);
    const auto tex = floats(GL_CURRENT_TEXTURE_COORDS);
    EXPECT_EQ(tex[0], kInfF);
    EXPECT_EQ(tex[1], -kInfF);
    EXPECT_TRUE(std::isnan(tex[3]));
    const auto sec = floats(GL_CURRENT_SECONDARY_COLOR);
    EXPECT_EQ(sec[0], -kInfF);
    EXPECT_EQ(sec[1], kInfF);
    EXPECT_EQ(error(), static_cast<GLenum>(GL_NO_ERROR));

    // Lit with an infinite normal and color material tracking the infinite current color.
    call("color material", [] {
        glEnable(GL_COLOR_MATERIAL);
        glEnable(GL_NORMALIZE);
    });
    std::vector<GlshimCapturedVertex> got;
    call("glVertex4d beyond float", [&] {
        glEnable(GL_LIGHTING);
        glEnable(GL_LIGHT0);
        glBegin(GL_POINTS);
        glVertex4d(kHuge, -kHuge, 1e-320, 1.0);
        glVertex4d(1.0, 2.0, 3.0, 1e-320);  // w underflows to 0 in float: eye w = 0 (spec notes §10)
        glVertex3d(std::nan(""), 0.0, 0.0);
        glEnd();
        glRectd(-kHuge, -kHuge, kHuge, std::nan(""));
        const int n = glshimCaptureCount(ctx_);
        for (int i = 0; i < n; ++i) {
            GlshimCapturedDraw dr{};
            if (glshimCaptureGet(ctx_, i, &dr)) got.insert(got.end(), dr.vertices, dr.vertices + dr.vertex_count);
        }
    });
    EXPECT_GE(got.size(), 3u);
    for (const GlshimCapturedVertex& v : got)
        for (int k = 0; k < 4; ++k)
            EXPECT_TRUE(std::isfinite(v.color[k]) && v.color[k] >= 0.0f && v.color[k] <= 1.0f) << v.color[k];
    EXPECT_EQ(error(), static_cast<GLenum>(GL_NO_ERROR));
}

TEST_F(HostileValues, LightPositionBeyondFloatAfterTransformIsStoredAsInfinity) {
    call("glLightfv(POSITION) under a 1e30 scale", [] {
        glMatrixMode(GL_MODELVIEW);
        glLoadIdentity();
        glScalef(1e30f, 1e30f, 1e30f);
        const GLfloat p[4] = {1e30f, -1e30f, 1.0f, 1.0f};
        glLightfv(GL_LIGHT1, GL_POSITION, p);
        const GLfloat d[3] = {1e30f, 0.0f, -1.0f};
        glLightfv(GL_LIGHT1, GL_SPOT_DIRECTION, d);
        const GLfloat n[3] = {0.0f, kNaNF, 1.0f};  // 0·NaN is NaN: every row of M_u·d
        glLightfv(GL_LIGHT2, GL_SPOT_DIRECTION, n);
        glLoadIdentity();
    });
    GLfloat p[4] = {0, 0, 0, 0}, d[3] = {0, 0, 0}, n[3] = {0, 0, 0};
    GLint ip[4] = {0, 0, 0, 0};
    call("glGetLight", [&] {
        glGetLightfv(GL_LIGHT1, GL_POSITION, p);
        glGetLightfv(GL_LIGHT1, GL_SPOT_DIRECTION, d);
        glGetLightfv(GL_LIGHT2, GL_SPOT_DIRECTION, n);
        glGetLightiv(GL_LIGHT1, GL_POSITION, ip);
    });
    EXPECT_EQ(p[0], kInfF);  // 1e60 is beyond float
    EXPECT_EQ(p[1], -kInfF);
    EXPECT_EQ(p[2], 1e30f);
    EXPECT_EQ(p[3], 1.0f);
    EXPECT_EQ(d[0], kInfF);
    EXPECT_EQ(d[1], 0.0f);
    EXPECT_EQ(d[2], -1e30f);
    for (float c : n) EXPECT_TRUE(std::isnan(c)) << c;
    EXPECT_EQ(ip[0], INT_MAX);
    EXPECT_EQ(ip[1], INT_MIN);
    EXPECT_EQ(ip[2], INT_MAX);
    EXPECT_EQ(error(), static_cast<GLenum>(GL_NO_ERROR));
    call("enable the light", [] {
        glEnable(GL_LIGHT1);
        const GLfloat white[4] = {1, 1, 1, 1};
        glLightfv(GL_LIGHT1, GL_DIFFUSE, white);
        glLightfv(GL_LIGHT1, GL_AMBIENT, white);
    });
    expectLitPointsFiniteInUnitRange("with an infinitely far positional light");
}

TEST_F(HostileValues, NaNPassesRangeChecksInfinityDoesNot) {
    // spec notes §5.3 and §10: NaN is stored as given; ±∞ fails the exponent, cutoff and shininess
    // ranges; +∞ attenuation is accepted, −∞ is not.
    GLenum e1 = 0, e2 = 0, e3 = 0, e4 = 0, e5 = 0, e6 = 0, e7 = 0;
    call("glLightf / glMaterialf", [&] {
        glLightf(GL_LIGHT2, GL_SPOT_CUTOFF, kNaNF);
        e1 = glGetError();
        glLightf(GL_LIGHT2, GL_SPOT_EXPONENT, kInfF);
        e2 = glGetError();
        glLightf(GL_LIGHT2, GL_QUADRATIC_ATTENUATION, kInfF);
        e3 = glGetError();
        glLightf(GL_LIGHT2, GL_LINEAR_ATTENUATION, -kInfF);
        e4 = glGetError();
        glMaterialf(GL_FRONT, GL_SHININESS, kNaNF);
        e5 = glGetError();
        glMaterialf(GL_BACK, GL_SHININESS, -kInfF);
        e6 = glGetError();
        glLightModelf(GL_LIGHT_MODEL_COLOR_CONTROL, kNaNF);
        e7 = glGetError();
        glLightModelf(GL_LIGHT_MODEL_LOCAL_VIEWER, kNaNF);
    });
    EXPECT_EQ(e1, static_cast<GLenum>(GL_NO_ERROR));
    EXPECT_EQ(e2, static_cast<GLenum>(GL_INVALID_VALUE));
    EXPECT_EQ(e3, static_cast<GLenum>(GL_NO_ERROR));
    EXPECT_EQ(e4, static_cast<GLenum>(GL_INVALID_VALUE));
    EXPECT_EQ(e5, static_cast<GLenum>(GL_NO_ERROR));
    EXPECT_EQ(e6, static_cast<GLenum>(GL_INVALID_VALUE));
    EXPECT_EQ(e7, static_cast<GLenum>(GL_INVALID_ENUM));  // not SINGLE_COLOR or SEPARATE_SPECULAR_COLOR
    GLfloat cutoff = 0, exponent = -1, quadratic = 0, linear = -1, shininess = 0, backShininess = -1;
    GLint icutoff = -1;
    GLboolean localViewer = GL_FALSE;
    GLint colorControl = 0;
    call("queries", [&] {
        glGetLightfv(GL_LIGHT2, GL_SPOT_CUTOFF, &cutoff);
        glGetLightiv(GL_LIGHT2, GL_SPOT_CUTOFF, &icutoff);
        glGetLightfv(GL_LIGHT2, GL_SPOT_EXPONENT, &exponent);
        glGetLightfv(GL_LIGHT2, GL_QUADRATIC_ATTENUATION, &quadratic);
        glGetLightfv(GL_LIGHT2, GL_LINEAR_ATTENUATION, &linear);
        glGetMaterialfv(GL_FRONT, GL_SHININESS, &shininess);
        glGetMaterialfv(GL_BACK, GL_SHININESS, &backShininess);
        glGetBooleanv(GL_LIGHT_MODEL_LOCAL_VIEWER, &localViewer);
        glGetIntegerv(GL_LIGHT_MODEL_COLOR_CONTROL, &colorControl);
    });
    EXPECT_TRUE(std::isnan(cutoff));
    EXPECT_EQ(icutoff, 0);  // NaN → 0 as an integer
    EXPECT_EQ(exponent, 0.0f);
    EXPECT_EQ(quadratic, kInfF);
    EXPECT_EQ(linear, 0.0f);
    EXPECT_TRUE(std::isnan(shininess));
    EXPECT_EQ(backShininess, 0.0f);
    EXPECT_EQ(localViewer, GL_TRUE);  // any non-zero value, NaN included, is TRUE (spec notes §5.5)
    EXPECT_EQ(colorControl, GL_SINGLE_COLOR);
    call("enable the spot", [] {
        glEnable(GL_LIGHT2);
        const GLfloat white[4] = {1, 1, 1, 1};
        glLightfv(GL_LIGHT2, GL_DIFFUSE, white);
        glMaterialfv(GL_FRONT, GL_SPECULAR, white);
    });
    expectLitPointsFiniteInUnitRange("with NaN cutoff and shininess, +inf attenuation");
}

// Found by the fuzzer (tests/fuzz/regressions/get_integer_of_list_*_above_int_max.bin): names are
// unsigned, and glGetIntegerv converted ones ≥ 2^31 from double to GLint directly (undefined
// behaviour; an invalid-operation trap with traps unmasked). They read back as their bit pattern.
TEST_F(HostileValues, IntegerQueriesOfNamesAboveIntMaxReturnTheirBitPattern) {
    GLint base = 0, index = 0, binding = 0, element = 0;
    GLfloat fbase = 0;
    call("names ≥ 2^31", [&] {
        glListBase(0xFFFFFFF8u);
        glBindBuffer(GL_ARRAY_BUFFER, 0xFFFFFFFFu);
        glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, 0x80000000u);
        glNewList(0x80000001u, GL_COMPILE);
        glGetIntegerv(GL_LIST_INDEX, &index);
        glEndList();
        glGetIntegerv(GL_LIST_BASE, &base);
        glGetFloatv(GL_LIST_BASE, &fbase);
        glGetIntegerv(GL_ARRAY_BUFFER_BINDING, &binding);
        glGetIntegerv(GL_ELEMENT_ARRAY_BUFFER_BINDING, &element);
    });
    EXPECT_EQ(base, -8);
    EXPECT_EQ(fbase, 4294967288.0f);
    EXPECT_EQ(index, static_cast<GLint>(0x80000001u));
    EXPECT_EQ(binding, -1);
    EXPECT_EQ(element, INT_MIN);
    EXPECT_EQ(error(), static_cast<GLenum>(GL_NO_ERROR));
}

// Found by the fuzzer (tests/fuzz/regressions/get_float_of_signaling_nan_color.bin): a signaling
// NaN is stored as given (spec notes §10), and widening it to double in glGet raised invalid (a
// trap with traps unmasked). Every query and draw of such state runs in non-stop mode now.
TEST_F(HostileValues, SignalingNaNsAreStoredAndQueriedWithoutATrap) {
    const std::uint32_t bits = 0x7FA00001u;  // a signaling NaN (quiet bit clear)
    float snan;
    std::memcpy(&snan, &bits, sizeof snan);
    const GLfloat v[4] = {snan, 0.5f, snan, 1.0f};
    GLfloat color[4] = {0, 0, 0, 0}, light[4] = {0, 0, 0, 0};
    GLint icolor[4] = {1, 1, 1, 1}, ilight[4] = {1, 1, 1, 1}, imaterial[4] = {1, 1, 1, 1};
    GLboolean local = GL_FALSE;
    call("signaling NaNs", [&] {
        glColor4fv(v);
        glLightfv(GL_LIGHT0, GL_DIFFUSE, v);
        glMaterialfv(GL_FRONT, GL_EMISSION, v);
        glLightModelfv(GL_LIGHT_MODEL_AMBIENT, v);
        glLightModelf(GL_LIGHT_MODEL_LOCAL_VIEWER, snan);
        glLightModelf(GL_LIGHT_MODEL_COLOR_CONTROL, snan);  // INVALID_ENUM
        glGetFloatv(GL_CURRENT_COLOR, color);
        glGetIntegerv(GL_CURRENT_COLOR, icolor);
        glGetLightfv(GL_LIGHT0, GL_DIFFUSE, light);
        glGetLightiv(GL_LIGHT0, GL_DIFFUSE, ilight);
        glGetMaterialiv(GL_FRONT, GL_EMISSION, imaterial);
        glGetBooleanv(GL_LIGHT_MODEL_LOCAL_VIEWER, &local);
    });
    EXPECT_TRUE(std::isnan(color[0]) && std::isnan(light[2]));
    EXPECT_EQ(color[1], 0.5f);
    EXPECT_EQ(icolor[0], 0);  // NaN → 0 as an integer
    EXPECT_EQ(ilight[0], 0);
    EXPECT_EQ(imaterial[2], 0);
    EXPECT_EQ(local, GL_TRUE);
    EXPECT_EQ(error(), static_cast<GLenum>(GL_INVALID_ENUM));
    expectLitPointsFiniteInUnitRange("with signaling NaNs in the colors");
}

// glCallLists(GL_FLOAT) names are integers: NaN and floats outside the GLint range must not be
// converted directly (undefined behaviour); they saturate, NaN names 0 (which is no list).
TEST_F(HostileValues, CallListsWithNonFiniteFloatNamesRunsTheSaturatedNames) {
    GLfloat m[16] = {};
    call("glCallLists(GL_FLOAT)", [&] {
        glMatrixMode(GL_MODELVIEW);
        glLoadIdentity();
        glNewList(0x7FFFFFFFu, GL_COMPILE);  // what 1e30 and +inf saturate to
        glTranslatef(1.0f, 0.0f, 0.0f);
        glEndList();
        glNewList(1, GL_COMPILE);
        glTranslatef(0.0f, 1.0f, 0.0f);
        glEndList();
        const GLfloat names[] = {kNaNF, kInfF, -kInfF, 1e30f, -1e30f, 2147483648.0f, 1.9f, -0.5f};
        glCallLists(8, GL_FLOAT, names);
        glGetFloatv(GL_MODELVIEW_MATRIX, m);
    });
    EXPECT_EQ(m[12], 3.0f);  // +inf, 1e30, 2^31 → 0x7FFFFFFF
    EXPECT_EQ(m[13], 1.0f);  // 1.9 → 1; NaN and −0.5 → 0, −inf and −1e30 → INT_MIN: no lists
    EXPECT_EQ(error(), static_cast<GLenum>(GL_NO_ERROR));
}

// glDeleteLists over the whole name space costs what exists, and glGenLists refuses ranges it
// cannot hold instead of exhausting memory (GL 2.1 §2.5: OUT_OF_MEMORY, state unchanged).
TEST_F(HostileValues, HugeListRangesAreBounded) {
    GLuint first = 0, second = 0, huge = 7;
    GLboolean exists = GL_TRUE, kept = GL_FALSE;
    GLenum e1 = 0, e2 = 0;
    call("glGenLists / glDeleteLists", [&] {
        first = glGenLists(3);
        glDeleteLists(0, INT_MAX);
        glDeleteLists(0x80000000u, INT_MAX);
        e1 = glGetError();
        exists = glIsList(first);
        second = glGenLists(2);
        huge = glGenLists(INT_MAX);
        e2 = glGetError();
        kept = glIsList(second + 1);
        glDeleteLists(second, 1);
    });
    EXPECT_NE(first, 0u);
    EXPECT_EQ(e1, static_cast<GLenum>(GL_NO_ERROR));
    EXPECT_EQ(exists, GL_FALSE);
    EXPECT_EQ(huge, 0u);
    EXPECT_EQ(e2, static_cast<GLenum>(GL_OUT_OF_MEMORY));
    EXPECT_EQ(kept, GL_TRUE);
}

TEST_F(HostileValues, LightVerticesWithNonFiniteAttributesStaysFinite) {
    const float pos[] = {kNaNF, 0, 0, 1, kInfF, -kInfF, 0, 1, 0, 0, 0, kNaNF, 1, 1, 1, 0};
    const float nrm[] = {0, 0, 1, kNaNF, 0, 0, kInfF, kInfF, 0, 0, 0, 0};
    const float col[] = {kNaNF, kInfF, -kInfF, 1, 1, 1, 1, kNaNF, 0.5f, 0.5f, 0.5f, 0.5f, 0, 0, 0, 0};
    std::vector<float> out[4];
    for (auto& o : out) o.assign(16, -7.0f);
    for (const char* precision : {"exact", "fast"}) {
        const PrecisionScope ps(precision);
        unsigned rc = 1;
        call("glshimLightVertices", [&] {
            glEnable(GL_LIGHTING);
            glEnable(GL_LIGHT0);
            glEnable(GL_COLOR_MATERIAL);
            glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, 1);
            glLightModeli(GL_LIGHT_MODEL_LOCAL_VIEWER, 1);
            rc = glshimLightVertices(4, pos, nrm, col, out[0].data(), out[1].data(), out[2].data(), out[3].data());
        });
        EXPECT_EQ(rc, 0u);
        for (const auto& o : out)
            for (float v : o) EXPECT_TRUE(std::isfinite(v) && v >= 0.0f && v <= 1.0f) << precision << ": " << v;
    }
}

}  // namespace
}  // namespace glshim::test::stress
