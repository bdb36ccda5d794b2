// Color material tracking: what enable, glColorMaterial, glColor and glMaterial do, and the lit result per mode (spec notes §3, §1.3).
#include <GL/gl.h>
#include <GL/glext.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "common/context_fixture.hpp"
#include "glshim/glshim.h"
#include "state_snapshot.hpp"

namespace glshim::test {
namespace {

using snapshot::captureState;
using snapshot::errorName;
using snapshot::sameState;
using snapshot::StateSnapshot;

using Color = std::array<GLfloat, 4>;

constexpr std::array<GLenum, 3> kFaces{GL_FRONT, GL_BACK, GL_FRONT_AND_BACK};
constexpr std::array<GLenum, 5> kModes{GL_EMISSION, GL_AMBIENT, GL_DIFFUSE, GL_SPECULAR, GL_AMBIENT_AND_DIFFUSE};
constexpr std::array<GLenum, 4> kColorProps{GL_AMBIENT, GL_DIFFUSE, GL_SPECULAR, GL_EMISSION};

const char* faceName(GLenum f) { return f == GL_FRONT ? "FRONT" : f == GL_BACK ? "BACK" : "FRONT_AND_BACK"; }
const char* propName(GLenum p) {
    switch (p) {
        case GL_AMBIENT: return "AMBIENT";
        case GL_DIFFUSE: return "DIFFUSE";
        case GL_SPECULAR: return "SPECULAR";
        case GL_EMISSION: return "EMISSION";
        case GL_AMBIENT_AND_DIFFUSE: return "AMBIENT_AND_DIFFUSE";
        default: return "?";
    }
}
std::string fieldName(GLenum side, GLenum prop) {
    return std::string("material.") + (side == GL_FRONT ? "FRONT." : "BACK.") + propName(prop);
}
std::vector<double> toValues(const Color& c) { return {c[0], c[1], c[2], c[3]}; }

// Whether (face, mode) tracks property prop of side (GL_FRONT or GL_BACK) (spec notes §3).
bool tracks(GLenum face, GLenum mode, GLenum side, GLenum prop) {
    const bool faceHit = face == GL_FRONT_AND_BACK || face == side;
    const bool modeHit = mode == prop || (mode == GL_AMBIENT_AND_DIFFUSE && (prop == GL_AMBIENT || prop == GL_DIFFUSE));
    return faceHit && modeHit;
}

struct Target {
    GLenum face;
    GLenum mode;
};

void PrintTo(const Target& t, std::ostream* os) { *os << faceName(t.face) << "/" << propName(t.mode); }

std::vector<Target> allTargets() {
    std::vector<Target> t;
    for (GLenum mode : kModes)
        for (GLenum face : kFaces) t.push_back({face, mode});
    return t;
}

std::string targetName(const ::testing::TestParamInfo<Target>& p) {
    return std::string(faceName(p.param.face)) + "_" + propName(p.param.mode);
}

// Distinct material per side and property, so a copy to the wrong place shows.
Color initialMaterial(GLenum side, GLenum prop) {
    const float s = side == GL_FRONT ? 0.0f : 0.05f;
    switch (prop) {
        case GL_AMBIENT: return {0.30f + s, 0.20f, 0.10f, 0.91f};
        case GL_DIFFUSE: return {0.40f, 0.50f + s, 0.60f, 0.70f};
        case GL_SPECULAR: return {0.30f, 0.31f, 0.32f + s, 0.93f};
        default: return {0.05f + s, 0.10f, 0.15f, 0.94f};  // emission
    }
}

constexpr Color kC0{0.9f, 0.1f, 0.5f, 0.25f};
constexpr Color kC1{0.2f, 0.7f, 0.3f, 0.6f};
constexpr Color kC2{0.45f, 0.35f, 0.85f, 1.0f};

class ColorMaterialTrackingTest : public ContextTest {
protected:
    void SetUp() override {
        ContextTest::SetUp();
        for (GLenum side : {GLenum{GL_FRONT}, GLenum{GL_BACK}}) {
            for (GLenum prop : kColorProps) glMaterialfv(side, prop, initialMaterial(side, prop).data());
            glMaterialf(side, GL_SHININESS, side == GL_FRONT ? 10.0f : 5.0f);
        }
        glColor4fv(kC0.data());
        ASSERT_EQ(errorName(glGetError()), errorName(GL_NO_ERROR));
    }
    Color material(GLenum side, GLenum prop) {
        Color c{-1, -1, -1, -1};
        glGetMaterialfv(side, prop, c.data());
        return c;
    }
    // Sets, in an expected snapshot, every property (face, mode) tracks to color.
    static void setTracked(StateSnapshot& s, GLenum face, GLenum mode, const Color& color) {
        for (GLenum side : {GLenum{GL_FRONT}, GLenum{GL_BACK}})
            for (GLenum prop : kColorProps)
                if (tracks(face, mode, side, prop)) s.set(fieldName(side, prop), toValues(color));
    }
    void expectNoError(const char* where) { EXPECT_EQ(errorName(glGetError()), errorName(GL_NO_ERROR)) << where; }
};

class ColorMaterialTargetTest : public ColorMaterialTrackingTest, public ::testing::WithParamInterface<Target> {};

TEST_P(ColorMaterialTargetTest, EnableCopiesCurrentColorIntoExactlySelectedProperties) {
    const Target t = GetParam();
    StateSnapshot expected = captureState();
    glColorMaterial(t.face, t.mode);
    expectNoError("glColorMaterial");
    expected.set("COLOR_MATERIAL_FACE", {static_cast<double>(t.face)});
    expected.set("COLOR_MATERIAL_PARAMETER", {static_cast<double>(t.mode)});
    EXPECT_TRUE(sameState(expected, captureState())) << "while disabled glColorMaterial copies nothing";

    glEnable(GL_COLOR_MATERIAL);
    expectNoError("enable");
    expected.set("enabled.COLOR_MATERIAL", {1.0});
    setTracked(expected, t.face, t.mode, kC0);
    EXPECT_TRUE(sameState(expected, captureState()));
}

TEST_P(ColorMaterialTargetTest, ColorWhileEnabledUpdatesOnlyTrackedProperties) {
    const Target t = GetParam();
    glColorMaterial(t.face, t.mode);
    glEnable(GL_COLOR_MATERIAL);
    StateSnapshot expected = captureState();

    glColor4fv(kC1.data());
    expectNoError("glColor4fv");
    expected.set("CURRENT_COLOR", toValues(kC1));
    setTracked(expected, t.face, t.mode, kC1);
    EXPECT_TRUE(sameState(expected, captureState()));

    glColor3f(0.25f, 0.5f, 0.75f);  // alpha becomes 1
    expected.set("CURRENT_COLOR", {0.25f, 0.5f, 0.75f, 1.0f});
    setTracked(expected, t.face, t.mode, {0.25f, 0.5f, 0.75f, 1.0f});
    EXPECT_TRUE(sameState(expected, captureState()));

    glColor4ub(255, 0, 51, 255);  // ub: c/255
    const Color ub{1.0f, 0.0f, static_cast<GLfloat>(51.0 / 255.0), 1.0f};
    expected.set("CURRENT_COLOR", toValues(ub));
    setTracked(expected, t.face, t.mode, ub);
    EXPECT_TRUE(sameState(expected, captureState()));
}

TEST_P(ColorMaterialTargetTest, ColorMaterialWhileEnabledRetargetsAndCopies) {
    const Target t = GetParam();
    const Target first = (t.face == GL_FRONT && t.mode == GL_EMISSION) ? Target{GL_BACK, GL_SPECULAR} : Target{GL_FRONT, GL_EMISSION};
    glColorMaterial(first.face, first.mode);
    glEnable(GL_COLOR_MATERIAL);
    glColor4fv(kC1.data());  // first target now holds C1
    StateSnapshot expected = captureState();
    ASSERT_EQ(material(first.face == GL_BACK ? GL_BACK : GL_FRONT, first.mode), kC1);

    glColorMaterial(t.face, t.mode);
    expectNoError("retarget");
    expected.set("COLOR_MATERIAL_FACE", {static_cast<double>(t.face)});
    expected.set("COLOR_MATERIAL_PARAMETER", {static_cast<double>(t.mode)});
    setTracked(expected, t.face, t.mode, kC1);  // copied at once; the old target keeps C1 (permanent)
    EXPECT_TRUE(sameState(expected, captureState()));

    glColor4fv(kC2.data());
    expected.set("CURRENT_COLOR", toValues(kC2));
    setTracked(expected, t.face, t.mode, kC2);  // only the new target follows
    EXPECT_TRUE(sameState(expected, captureState()));
}

TEST_P(ColorMaterialTargetTest, DisableKeepsTrackedValueAndMaterialWorksAgain) {
    const Target t = GetParam();
    glColorMaterial(t.face, t.mode);
    glEnable(GL_COLOR_MATERIAL);
    glColor4fv(kC1.data());
    glDisable(GL_COLOR_MATERIAL);
    StateSnapshot expected = captureState();
    for (GLenum side : {GLenum{GL_FRONT}, GLenum{GL_BACK}})
        for (GLenum prop : kColorProps)
            EXPECT_EQ(material(side, prop), tracks(t.face, t.mode, side, prop) ? kC1 : initialMaterial(side, prop))
                << faceName(side) << " " << propName(prop) << ": disabling must not restore the pre-tracking material";

    glColor4fv(kC2.data());  // no longer tracked
    expected.set("CURRENT_COLOR", toValues(kC2));
    EXPECT_TRUE(sameState(expected, captureState()));

    const Color v{0.11f, 0.22f, 0.33f, 0.44f};
    glMaterialfv(GL_FRONT_AND_BACK, t.mode, v.data());
    expectNoError("glMaterialfv");
    setTracked(expected, GL_FRONT_AND_BACK, t.mode, v);
    EXPECT_TRUE(sameState(expected, captureState())) << "untracked again, glMaterial sets the property";
}

TEST_P(ColorMaterialTargetTest, MaterialOnTrackedPropertyIgnoredOthersSet) {
    const Target t = GetParam();
    glColorMaterial(t.face, t.mode);
    glEnable(GL_COLOR_MATERIAL);
    glColor4fv(kC1.data());
    StateSnapshot expected = captureState();

    // Every setter face: tracked (side, property) pairs keep C1, the rest take the new value.
    for (GLenum setFace : kFaces) {
        const float k = setFace == GL_FRONT ? 0.01f : setFace == GL_BACK ? 0.02f : 0.03f;
        for (GLenum prop : kColorProps) {
            const Color v{0.1f + k, 0.2f + k, 0.3f + k, 0.4f + k};
            glMaterialfv(setFace, prop, v.data());
            for (GLenum side : {GLenum{GL_FRONT}, GLenum{GL_BACK}})
                if ((setFace == GL_FRONT_AND_BACK || setFace == side) && !tracks(t.face, t.mode, side, prop))
                    expected.set(fieldName(side, prop), toValues(v));
        }
        glMaterialf(setFace, GL_SHININESS, 40.0f + 100.0f * k);  // never tracked
        if (setFace != GL_BACK) expected.set("material.FRONT.SHININESS", {static_cast<GLfloat>(40.0f + 100.0f * k)});
        if (setFace != GL_FRONT) expected.set("material.BACK.SHININESS", {static_cast<GLfloat>(40.0f + 100.0f * k)});
        expectNoError(faceName(setFace));
        EXPECT_TRUE(sameState(expected, captureState())) << "after glMaterial on " << faceName(setFace);
    }
    // AMBIENT_AND_DIFFUSE sets whichever of the two is not tracked.
    const Color ad{0.6f, 0.61f, 0.62f, 0.63f};
    glMaterialfv(GL_FRONT_AND_BACK, GL_AMBIENT_AND_DIFFUSE, ad.data());
    expectNoError("AMBIENT_AND_DIFFUSE");
    for (GLenum side : {GLenum{GL_FRONT}, GLenum{GL_BACK}})
        for (GLenum prop : {GLenum{GL_AMBIENT}, GLenum{GL_DIFFUSE}})
            if (!tracks(t.face, t.mode, side, prop)) expected.set(fieldName(side, prop), toValues(ad));
    EXPECT_TRUE(sameState(expected, captureState()));
}

TEST_P(ColorMaterialTargetTest, GetMaterialReturnsTrackedValueInBothForms) {
    const Target t = GetParam();
    glColorMaterial(t.face, t.mode);
    glEnable(GL_COLOR_MATERIAL);
    glColor4f(1.0f, 0.0f, 1.0f, 0.0f);
    for (GLenum side : {GLenum{GL_FRONT}, GLenum{GL_BACK}})
        for (GLenum prop : kColorProps) {
            if (!tracks(t.face, t.mode, side, prop)) continue;
            EXPECT_EQ(material(side, prop), (Color{1.0f, 0.0f, 1.0f, 0.0f})) << faceName(side) << " " << propName(prop);
            std::array<GLint, 4> iv{7, 7, 7, 7};
            glGetMaterialiv(side, prop, iv.data());
            const GLint kMax = std::numeric_limits<GLint>::max();
            EXPECT_EQ(iv, (std::array<GLint, 4>{kMax, 0, kMax, 0})) << "colors map 1.0 -> INT_MAX, 0.0 -> 0";
        }
    expectNoError("queries");
}

INSTANTIATE_TEST_SUITE_P(AllFacesAndModes, ColorMaterialTargetTest, ::testing::ValuesIn(allTargets()), targetName);

TEST_F(ColorMaterialTrackingTest, ShininessAndColorIndexesAreNeverTracked) {
    glColorMaterial(GL_FRONT_AND_BACK, GL_AMBIENT_AND_DIFFUSE);
    glEnable(GL_COLOR_MATERIAL);
    glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, 77.0f);
    const GLfloat idx[3] = {4, 5, 6};
    glMaterialfv(GL_FRONT_AND_BACK, GL_COLOR_INDEXES, idx);
    glColor4f(0.3f, 0.3f, 0.3f, 0.3f);
    GLfloat shin = 0;
    glGetMaterialfv(GL_BACK, GL_SHININESS, &shin);
    EXPECT_EQ(shin, 77.0f);
    std::array<GLfloat, 3> out{};
    glGetMaterialfv(GL_FRONT, GL_COLOR_INDEXES, out.data());
    EXPECT_EQ(out, (std::array<GLfloat, 3>{4, 5, 6}));
    expectNoError("untracked");
}

// spec notes §3: a glColor between Begin and End changes the tracked material per vertex; the last
// one stays.
TEST_F(ColorMaterialTrackingTest, ColorInsideBeginEndTracksAndMaterialOnTrackedIgnored) {
    glColorMaterial(GL_FRONT, GL_DIFFUSE);
    glEnable(GL_COLOR_MATERIAL);
    const Color ignored{0.0f, 0.0f, 0.0f, 0.0f};
    glBegin(GL_TRIANGLES);
    glColor4fv(kC1.data());
    glVertex3f(0, 0, 0);
    glMaterialfv(GL_FRONT, GL_DIFFUSE, ignored.data());
    glColor4fv(kC2.data());
    glVertex3f(1, 0, 0);
    glVertex3f(0, 1, 0);
    glEnd();
    expectNoError("begin/end");
    EXPECT_EQ(material(GL_FRONT, GL_DIFFUSE), kC2);
    EXPECT_EQ(material(GL_BACK, GL_DIFFUSE), initialMaterial(GL_BACK, GL_DIFFUSE));
}

TEST_F(ColorMaterialTrackingTest, InitialFaceAndModeAreFrontAndBackAmbientAndDiffuse) {
    glEnable(GL_COLOR_MATERIAL);
    for (GLenum side : {GLenum{GL_FRONT}, GLenum{GL_BACK}}) {
        EXPECT_EQ(material(side, GL_AMBIENT), kC0);
        EXPECT_EQ(material(side, GL_DIFFUSE), kC0);
        EXPECT_EQ(material(side, GL_SPECULAR), initialMaterial(side, GL_SPECULAR));
        EXPECT_EQ(material(side, GL_EMISSION), initialMaterial(side, GL_EMISSION));
    }
}

// --- Lit colors with per-vertex colors (glshimLightVertices), checked by an independent formula.

struct Material {
    Color emission, ambient, diffuse, specular;
    float shininess;
};

const Color kSceneAmbient{0.1f, 0.15f, 0.2f, 1.0f};
const Color kLightAmbient{0.1f, 0.05f, 0.02f, 1.0f};
const Color kLightDiffuse{0.5f, 0.4f, 0.3f, 1.0f};
const Color kLightSpecular{0.2f, 0.3f, 0.1f, 1.0f};

Material sceneMaterial(GLenum side) {
    Material m{initialMaterial(side, GL_EMISSION), initialMaterial(side, GL_AMBIENT), initialMaterial(side, GL_DIFFUSE),
               initialMaterial(side, GL_SPECULAR), side == GL_FRONT ? 10.0f : 5.0f};
    return m;
}

// spec notes §1.3 for one directional light along +z (VP = (0,0,1)), non-local viewer
// (h = VP + (0,0,1)), single color, n already the side's normal. Clamped to [0,1]; alpha from the
// diffuse material.
Color litColor(const Material& m, const std::array<double, 3>& n) {
    const std::array<double, 3> vp{0, 0, 1};
    std::array<double, 3> h{vp[0], vp[1], vp[2] + 1.0};
    const double hl = std::sqrt(h[0] * h[0] + h[1] * h[1] + h[2] * h[2]);
    for (double& x : h) x /= hl;
    const double ndotl = n[0] * vp[0] + n[1] * vp[1] + n[2] * vp[2];
    const double ndoth = n[0] * h[0] + n[1] * h[1] + n[2] * h[2];
    Color out{};
    for (int c = 0; c < 3; ++c) {
        double v = m.emission[c] + static_cast<double>(m.ambient[c]) * kSceneAmbient[c] +
                   static_cast<double>(m.ambient[c]) * kLightAmbient[c];
        if (ndotl > 0) {
            v += ndotl * m.diffuse[c] * kLightDiffuse[c];
            v += std::pow(std::max(ndoth, 0.0), static_cast<double>(m.shininess)) * m.specular[c] * kLightSpecular[c];
        }
        out[c] = static_cast<GLfloat>(std::clamp(v, 0.0, 1.0));
    }
    out[3] = static_cast<GLfloat>(std::clamp(static_cast<double>(m.diffuse[3]), 0.0, 1.0));
    return out;
}

// The material a vertex with color vc sees on side, with (face, mode) tracking on.
Material vertexMaterial(GLenum side, GLenum face, GLenum mode, const Color& vc) {
    Material m = sceneMaterial(side);
    if (tracks(face, mode, side, GL_EMISSION)) m.emission = vc;
    if (tracks(face, mode, side, GL_AMBIENT)) m.ambient = vc;
    if (tracks(face, mode, side, GL_DIFFUSE)) m.diffuse = vc;
    if (tracks(face, mode, side, GL_SPECULAR)) m.specular = vc;
    return m;
}

class ColorMaterialLitTest : public ColorMaterialTrackingTest, public ::testing::WithParamInterface<Target> {
protected:
    void SetUp() override {
        ColorMaterialTrackingTest::SetUp();
        glLightfv(GL_LIGHT0, GL_AMBIENT, kLightAmbient.data());
        glLightfv(GL_LIGHT0, GL_DIFFUSE, kLightDiffuse.data());
        glLightfv(GL_LIGHT0, GL_SPECULAR, kLightSpecular.data());
        glLightModelfv(GL_LIGHT_MODEL_AMBIENT, kSceneAmbient.data());
        glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_TRUE);
        glEnable(GL_LIGHTING);
        glEnable(GL_LIGHT0);
        ASSERT_EQ(errorName(glGetError()), errorName(GL_NO_ERROR));
    }
};

constexpr int kVertices = 3;
const std::array<GLfloat, 4 * kVertices> kPositions{0, 0, 0, 1, 1, 2, -3, 1, -1, 0.5f, -2, 1};
const std::array<GLfloat, 3 * kVertices> kNormals{0, 0, 1, 0, 0, -1, 0, 0, 1};
const std::array<Color, kVertices> kVertexColors{kC1, kC2, Color{0.8f, 0.9f, 0.05f, 0.5f}};

void expectColorNear(const GLfloat* got, const Color& want, const std::string& what) {
    for (int c = 0; c < 4; ++c) EXPECT_NEAR(got[c], want[c], 1e-5) << what << " component " << c;
}

TEST_P(ColorMaterialLitTest, PerVertexColorsDriveTrackedPropertiesOfEachSide) {
    const Target t = GetParam();
    glColorMaterial(t.face, t.mode);
    glEnable(GL_COLOR_MATERIAL);
    ASSERT_EQ(errorName(glGetError()), errorName(GL_NO_ERROR));
    const StateSnapshot before = captureState();

    std::array<GLfloat, 4 * kVertices> colors{};
    for (int v = 0; v < kVertices; ++v) std::copy(kVertexColors[v].begin(), kVertexColors[v].end(), colors.begin() + 4 * v);
    std::array<GLfloat, 4 * kVertices> fp{}, fs{}, bp{}, bs{};
    ASSERT_EQ(glshimLightVertices(kVertices, kPositions.data(), kNormals.data(), colors.data(), fp.data(), fs.data(),
                                  bp.data(), bs.data()),
              0u);
    EXPECT_EQ(errorName(glGetError()), errorName(GL_NO_ERROR));

    for (int v = 0; v < kVertices; ++v) {
        const std::array<double, 3> n{kNormals[3 * v], kNormals[3 * v + 1], kNormals[3 * v + 2]};
        const std::array<double, 3> minusN{-n[0], -n[1], -n[2]};
        const std::string at = "vertex " + std::to_string(v);
        expectColorNear(&fp[4 * v], litColor(vertexMaterial(GL_FRONT, t.face, t.mode, kVertexColors[v]), n), at + " front");
        expectColorNear(&bp[4 * v], litColor(vertexMaterial(GL_BACK, t.face, t.mode, kVertexColors[v]), minusN), at + " back");
        expectColorNear(&fs[4 * v], Color{0, 0, 0, 1}, at + " front secondary");
        expectColorNear(&bs[4 * v], Color{0, 0, 0, 1}, at + " back secondary");
    }
    EXPECT_TRUE(sameState(before, captureState())) << "per-vertex colors must not change the context's material";
}

// Tracking off: the same call ignores the vertex colors entirely when lit.
TEST_P(ColorMaterialLitTest, WithoutTrackingVertexColorsDoNotAffectLitColor) {
    const Target t = GetParam();
    glColorMaterial(t.face, t.mode);  // configured but not enabled
    std::array<GLfloat, 4 * kVertices> colors{};
    for (int v = 0; v < kVertices; ++v) std::copy(kVertexColors[v].begin(), kVertexColors[v].end(), colors.begin() + 4 * v);
    std::array<GLfloat, 4 * kVertices> fp{}, bp{};
    ASSERT_EQ(glshimLightVertices(kVertices, kPositions.data(), kNormals.data(), colors.data(), fp.data(), nullptr, bp.data(),
                                  nullptr),
              0u);
    for (int v = 0; v < kVertices; ++v) {
        const std::array<double, 3> n{kNormals[3 * v], kNormals[3 * v + 1], kNormals[3 * v + 2]};
        expectColorNear(&fp[4 * v], litColor(sceneMaterial(GL_FRONT), n), "front");
        expectColorNear(&bp[4 * v], litColor(sceneMaterial(GL_BACK), {-n[0], -n[1], -n[2]}), "back");
    }
}

INSTANTIATE_TEST_SUITE_P(AllFacesAndModes, ColorMaterialLitTest, ::testing::ValuesIn(allTargets()), targetName);

// colors == NULL: the current color is what tracking uses.
TEST_F(ColorMaterialTrackingTest, LitWithNullColorsUsesCurrentColorForTracking) {
    const Color la{0, 0, 0, 1};
    glLightfv(GL_LIGHT0, GL_AMBIENT, la.data());
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, la.data());
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);  // diffuse (1,1,1,1), specular (1,1,1,1), along +z
    glColorMaterial(GL_FRONT, GL_DIFFUSE);
    glEnable(GL_COLOR_MATERIAL);
    glColor4f(0.25f, 0.5f, 0.125f, 0.75f);
    const GLfloat pos[4] = {0, 0, 0, 1};
    const GLfloat nrm[3] = {0, 0, 1};
    GLfloat out[4] = {};
    ASSERT_EQ(glshimLightVertices(1, pos, nrm, nullptr, out, nullptr, nullptr, nullptr), 0u);
    // emission + diffuse + full specular (n.h = 1): e + c*1 + s*1, alpha = c.a.
    const Color e = initialMaterial(GL_FRONT, GL_EMISSION);
    const Color s = initialMaterial(GL_FRONT, GL_SPECULAR);
    const Color want{std::min(1.0f, e[0] + 0.25f + s[0]), std::min(1.0f, e[1] + 0.5f + s[1]),
                     std::min(1.0f, e[2] + 0.125f + s[2]), 0.75f};
    expectColorNear(out, want, "front");
}

// Lighting off: both colors are the clamped vertex color and the current secondary color.
TEST_F(ColorMaterialTrackingTest, UnlitVertexColorsAreClampedAndPassThrough) {
    glColorMaterial(GL_FRONT_AND_BACK, GL_DIFFUSE);
    glEnable(GL_COLOR_MATERIAL);
    glSecondaryColor3f(0.5f, 0.25f, 2.0f);
    const GLfloat pos[8] = {0, 0, 0, 1, 1, 1, 1, 1};
    const GLfloat nrm[6] = {0, 0, 1, 0, 1, 0};
    const GLfloat colors[8] = {1.5f, -0.5f, 0.5f, 2.0f, 0.1f, 0.2f, 0.3f, 0.4f};
    std::array<GLfloat, 8> fp{}, fs{}, bp{}, bs{};
    ASSERT_EQ(glshimLightVertices(2, pos, nrm, colors, fp.data(), fs.data(), bp.data(), bs.data()), 0u);
    expectColorNear(&fp[0], Color{1.0f, 0.0f, 0.5f, 1.0f}, "v0 front");
    expectColorNear(&bp[0], Color{1.0f, 0.0f, 0.5f, 1.0f}, "v0 back");
    expectColorNear(&fp[4], Color{0.1f, 0.2f, 0.3f, 0.4f}, "v1 front");
    expectColorNear(&fs[0], Color{0.5f, 0.25f, 1.0f, 1.0f}, "v0 secondary");
    expectColorNear(&bs[4], Color{0.5f, 0.25f, 1.0f, 1.0f}, "v1 back secondary");
}

}  // namespace
}  // namespace glshim::test
