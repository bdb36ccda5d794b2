// glPushAttrib/glPopAttrib: each group restores exactly its state, stack limits, spec notes §10 color-material rule (spec notes §4, §10).
#include <GL/gl.h>
#include <GL/glext.h>
#include <gtest/gtest.h>

#include <array>
#include <string>
#include <vector>

#include "common/context_fixture.hpp"
#include "state_snapshot.hpp"

namespace glshim::test {
namespace {

using snapshot::applyDistinctState;
using snapshot::captureState;
using snapshot::errorName;
using snapshot::Field;
using snapshot::formatValues;
using snapshot::sameState;
using snapshot::sameValues;
using snapshot::StateSnapshot;

constexpr int kMaxAttribDepth = 16;

class AttribStackTest : public ContextTest {
protected:
    void expectNoError(const char* where) { EXPECT_EQ(errorName(glGetError()), errorName(GL_NO_ERROR)) << where; }
    std::array<GLfloat, 4> material(GLenum face, GLenum pname) {
        std::array<GLfloat, 4> v{-1, -1, -1, -1};
        glGetMaterialfv(face, pname, v.data());
        return v;
    }
    std::array<GLfloat, 4> light(GLenum l, GLenum pname) {
        std::array<GLfloat, 4> v{-1, -1, -1, -1};
        glGetLightfv(l, pname, v.data());
        return v;
    }
};

struct GroupCase {
    GLbitfield bit;
    const char* name;
};

void PrintTo(const GroupCase& c, std::ostream* os) { *os << c.name; }

class AttribGroupTest : public AttribStackTest, public ::testing::WithParamInterface<GroupCase> {};

// Whether a field's post-pop value is left open by the spec for this group, so neither
// "restored" nor "kept" is asserted.
bool unspecifiedAfterPop(const Field& f, GLbitfield bit) {
    // glshim's POLYGON_BIT saves only FRONT_FACE of the polygon group (brief), while GL's
    // Table 6.14 also puts CULL_FACE there: do not insist either way.
    if ((bit & GL_POLYGON_BIT) && !(bit & GL_ENABLE_BIT) && f.name == "enabled.CULL_FACE") return true;
    // Popping CURRENT_BIT restores the current color while variant 2 tracks it into the back
    // emission; whether a restored current color re-drives tracking is not fixed
    // (spec notes §3, §10 only settles LIGHTING_BIT).
    if ((bit & GL_CURRENT_BIT) && !(bit & GL_LIGHTING_BIT) && f.name == "material.BACK.EMISSION") return true;
    return false;
}

// Change every variable after the push; pop; the group's variables are back exactly, all the
// others keep their changed value.
TEST_P(AttribGroupTest, PopRestoresExactlyTheGroupAndKeepsEverythingElse) {
    const GroupCase& g = GetParam();
    applyDistinctState(1);
    expectNoError("state 1");
    const StateSnapshot saved = captureState();
    expectNoError("snapshot");

    glPushAttrib(g.bit);
    expectNoError("push");
    applyDistinctState(2);
    expectNoError("state 2");
    const StateSnapshot changed = captureState();
    expectNoError("snapshot");

    glPopAttrib();
    expectNoError("pop");
    const StateSnapshot popped = captureState();
    expectNoError("snapshot");

    ASSERT_EQ(popped.fields.size(), saved.fields.size());
    int restored = 0;
    int kept = 0;
    for (size_t i = 0; i < popped.fields.size(); ++i) {
        const Field& p = popped.fields[i];
        if (unspecifiedAfterPop(p, g.bit)) continue;
        if (p.name == "ATTRIB_STACK_DEPTH") {
            EXPECT_TRUE(sameValues(p.values, saved.fields[i].values)) << "depth " << formatValues(p.values);
            continue;
        }
        if (p.groups & g.bit) {
            ++restored;
            EXPECT_TRUE(sameValues(p.values, saved.fields[i].values))
                << p.name << " (in the group) not restored: saved " << formatValues(saved.fields[i].values)
                << ", changed " << formatValues(changed.fields[i].values) << ", after pop " << formatValues(p.values);
        } else {
            ++kept;
            EXPECT_TRUE(sameValues(p.values, changed.fields[i].values))
                << p.name << " (outside the group) was changed by the pop: saved "
                << formatValues(saved.fields[i].values) << ", changed " << formatValues(changed.fields[i].values)
                << ", after pop " << formatValues(p.values);
        }
    }
    if (g.bit == 0)
        EXPECT_EQ(restored, 0);
    else
        EXPECT_GT(restored, 0);
    if (g.bit != GL_ALL_ATTRIB_BITS) {
        EXPECT_GT(kept, 0);
    }
}

INSTANTIATE_TEST_SUITE_P(Groups, AttribGroupTest,
                         ::testing::Values(GroupCase{GL_LIGHTING_BIT, "LIGHTING_BIT"}, GroupCase{GL_ENABLE_BIT, "ENABLE_BIT"},
                                           GroupCase{GL_TRANSFORM_BIT, "TRANSFORM_BIT"},
                                           GroupCase{GL_CURRENT_BIT, "CURRENT_BIT"},
                                           GroupCase{GL_VIEWPORT_BIT, "VIEWPORT_BIT"},
                                           GroupCase{GL_POLYGON_BIT, "POLYGON_BIT"},
                                           GroupCase{GL_ALL_ATTRIB_BITS, "ALL_ATTRIB_BITS"},
                                           GroupCase{GL_LIGHTING_BIT | GL_CURRENT_BIT, "LIGHTING_AND_CURRENT_BITS"},
                                           GroupCase{GL_TRANSFORM_BIT | GL_VIEWPORT_BIT | GL_POLYGON_BIT,
                                                     "TRANSFORM_VIEWPORT_POLYGON_BITS"},
                                           GroupCase{0, "NoBits"}),
                         [](const ::testing::TestParamInfo<GroupCase>& p) { return std::string(p.param.name); });

// The generic test above is only meaningful if the two states differ in every field.
TEST_F(AttribStackTest, DistinctStatesDifferInEveryField) {
    applyDistinctState(1);
    const StateSnapshot one = captureState();
    applyDistinctState(2);
    const StateSnapshot two = captureState();
    expectNoError("states");
    const StateSnapshot initial = [] {
        GlshimContextDesc desc{GLSHIM_BACKEND_NULL, 64, 64};
        GlshimContext* fresh = glshimCreateContext(&desc);
        GlshimContext* previous = glshimGetCurrentContext();
        glshimMakeCurrent(fresh);
        StateSnapshot s = captureState();
        glshimMakeCurrent(previous);
        glshimDestroyContext(fresh);
        return s;
    }();
    ASSERT_EQ(one.fields.size(), two.fields.size());
    int sameAsInitial = 0;
    for (size_t i = 0; i < one.fields.size(); ++i) {
        if (one.fields[i].name == "ATTRIB_STACK_DEPTH") continue;
        EXPECT_FALSE(sameValues(one.fields[i].values, two.fields[i].values)) << one.fields[i].name << " equal in both states";
        if (sameValues(one.fields[i].values, initial.fields[i].values)) ++sameAsInitial;
    }
    // Variant 1 leaves only a handful at their initial value (depths, COLOR_MATERIAL off, ...).
    EXPECT_LT(sameAsInitial, 12);
}

TEST_F(AttribStackTest, EyeSpacePositionsRestoredAsSavedNotRetransformed) {
    // Under T(1,2,3): a point at the origin is stored as (1,2,3,1), a direction stays as is.
    glMatrixMode(GL_MODELVIEW);
    const GLfloat translate[16] = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 1, 2, 3, 1};
    glLoadMatrixf(translate);
    const GLfloat origin[4] = {0, 0, 0, 1};
    const GLfloat dir[3] = {0, 1, 0};
    glLightfv(GL_LIGHT2, GL_POSITION, origin);
    glLightfv(GL_LIGHT2, GL_SPOT_DIRECTION, dir);
    const std::array<GLfloat, 4> savedPos = light(GL_LIGHT2, GL_POSITION);
    ASSERT_EQ(savedPos, (std::array<GLfloat, 4>{1, 2, 3, 1}));

    glPushAttrib(GL_LIGHTING_BIT);
    const GLfloat scale[16] = {2, 0, 0, 0, 0, 4, 0, 0, 0, 0, 8, 0, 0, 0, 0, 1};
    glLoadMatrixf(scale);
    const GLfloat other[4] = {5, 5, 5, 1};
    glLightfv(GL_LIGHT2, GL_POSITION, other);
    glLightfv(GL_LIGHT2, GL_SPOT_DIRECTION, other);
    glPopAttrib();  // modelview is still the scale: re-transforming would give (2,4,6,1) / (0,4,0)
    expectNoError("push/pop");

    EXPECT_EQ(light(GL_LIGHT2, GL_POSITION), (std::array<GLfloat, 4>{1, 2, 3, 1}));
    std::array<GLfloat, 4> d{-7, -7, -7, -7};
    glGetLightfv(GL_LIGHT2, GL_SPOT_DIRECTION, d.data());
    EXPECT_EQ(d, (std::array<GLfloat, 4>{0, 1, 0, -7}));
}

TEST_F(AttribStackTest, MaxDepthIs16AndDepthIsReported) {
    GLint maxDepth = 0;
    glGetIntegerv(GL_MAX_ATTRIB_STACK_DEPTH, &maxDepth);
    EXPECT_EQ(maxDepth, kMaxAttribDepth);
    GLint depth = -1;
    glGetIntegerv(GL_ATTRIB_STACK_DEPTH, &depth);
    EXPECT_EQ(depth, 0);
    for (int i = 1; i <= kMaxAttribDepth; ++i) {
        glPushAttrib(i % 2 ? GL_LIGHTING_BIT : GL_CURRENT_BIT);
        glGetIntegerv(GL_ATTRIB_STACK_DEPTH, &depth);
        EXPECT_EQ(depth, i);
    }
    expectNoError("16 pushes");
    for (int i = kMaxAttribDepth - 1; i >= 0; --i) {
        glPopAttrib();
        glGetIntegerv(GL_ATTRIB_STACK_DEPTH, &depth);
        EXPECT_EQ(depth, i);
    }
    expectNoError("16 pops");
}

TEST_F(AttribStackTest, SeventeenthPushOverflowsAndChangesNothing) {
    applyDistinctState(1);
    for (int i = 0; i < kMaxAttribDepth; ++i) glPushAttrib(GL_ALL_ATTRIB_BITS);
    expectNoError("16 pushes");
    // The state the 16th entry saved differs from the state at the failing push.
    const GLfloat red[4] = {1, 0, 0, 1};
    glMaterialfv(GL_FRONT, GL_EMISSION, red);
    glShadeModel(GL_SMOOTH);
    const StateSnapshot before = captureState();
    expectNoError("snapshot");

    glPushAttrib(GL_ALL_ATTRIB_BITS);
    EXPECT_EQ(errorName(glGetError()), errorName(GL_STACK_OVERFLOW));
    EXPECT_TRUE(sameState(before, captureState()));
    GLint depth = -1;
    glGetIntegerv(GL_ATTRIB_STACK_DEPTH, &depth);
    EXPECT_EQ(depth, kMaxAttribDepth);

    // The next pop restores what the 16th push saved, not the state of the failed push.
    glPopAttrib();
    expectNoError("pop");
    EXPECT_EQ(material(GL_FRONT, GL_EMISSION), (std::array<GLfloat, 4>{0.041f, 0.042f, 0.043f, 0.3f}));
    GLint shade = 0;
    glGetIntegerv(GL_SHADE_MODEL, &shade);
    EXPECT_EQ(shade, GL_FLAT);
}

TEST_F(AttribStackTest, PopOfEmptyStackUnderflowsAndChangesNothing) {
    applyDistinctState(1);
    const StateSnapshot before = captureState();
    expectNoError("snapshot");
    glPopAttrib();
    EXPECT_EQ(errorName(glGetError()), errorName(GL_STACK_UNDERFLOW));
    EXPECT_TRUE(sameState(before, captureState()));

    glPushAttrib(GL_LIGHTING_BIT);
    glPopAttrib();
    expectNoError("push/pop");
    glPopAttrib();
    EXPECT_EQ(errorName(glGetError()), errorName(GL_STACK_UNDERFLOW));
    EXPECT_TRUE(sameState(before, captureState()));
}

TEST_F(AttribStackTest, NestedPushesPopInLastInFirstOutOrder) {
    glShadeModel(GL_FLAT);
    glColor4f(0.1f, 0.2f, 0.3f, 0.4f);
    glPushAttrib(GL_LIGHTING_BIT);  // saves FLAT
    glShadeModel(GL_SMOOTH);
    glPushAttrib(GL_CURRENT_BIT);  // saves the color
    glColor4f(0.9f, 0.8f, 0.7f, 0.6f);
    glShadeModel(GL_FLAT);

    glPopAttrib();  // current only: color back, shade model stays FLAT (set after the inner push)
    GLfloat color[4] = {};
    glGetFloatv(GL_CURRENT_COLOR, color);
    EXPECT_EQ(std::vector<GLfloat>(color, color + 4), (std::vector<GLfloat>{0.1f, 0.2f, 0.3f, 0.4f}));
    GLint shade = 0;
    glGetIntegerv(GL_SHADE_MODEL, &shade);
    EXPECT_EQ(shade, GL_FLAT);

    glShadeModel(GL_SMOOTH);
    glPopAttrib();  // lighting: FLAT as saved by the outer push
    glGetIntegerv(GL_SHADE_MODEL, &shade);
    EXPECT_EQ(shade, GL_FLAT);
    expectNoError("nested");
}

TEST_F(AttribStackTest, LightingBitRestoresColorControlAndLightModel) {
    // The glPushAttrib man page omits COLOR_CONTROL; the state table and this project include it
    // (spec notes §4).
    glLightModeli(GL_LIGHT_MODEL_COLOR_CONTROL, GL_SEPARATE_SPECULAR_COLOR);
    glPushAttrib(GL_LIGHTING_BIT);
    glLightModeli(GL_LIGHT_MODEL_COLOR_CONTROL, GL_SINGLE_COLOR);
    glPopAttrib();
    GLint control = 0;
    glGetIntegerv(GL_LIGHT_MODEL_COLOR_CONTROL, &control);
    EXPECT_EQ(control, GL_SEPARATE_SPECULAR_COLOR);
    expectNoError("color control");
}

TEST_F(AttribStackTest, CurrentBitRestoresTextureCoordinates) {
    glTexCoord4f(0.5f, 0.25f, 2.0f, 4.0f);
    glPushAttrib(GL_CURRENT_BIT);
    glTexCoord4f(9, 8, 7, 6);
    glPopAttrib();
    GLfloat tc[4] = {};
    glGetFloatv(GL_CURRENT_TEXTURE_COORDS, tc);
    EXPECT_EQ(std::vector<GLfloat>(tc, tc + 4), (std::vector<GLfloat>{0.5f, 0.25f, 2.0f, 4.0f}));
    expectNoError("texcoord");
}

// spec notes §10: with tracking on, the popped material wins over the current color until the next
// glColor.
TEST_F(AttribStackTest, Rule10_PopLightingWithColorMaterialTrackingPoppedMaterialWinsUntilNextColor) {
    const std::array<GLfloat, 4> c1{0.1f, 0.2f, 0.3f, 0.4f};
    const std::array<GLfloat, 4> c2{0.5f, 0.6f, 0.7f, 0.8f};
    const std::array<GLfloat, 4> c3{0.9f, 0.15f, 0.25f, 0.35f};
    const std::array<GLfloat, 4> e1{0.01f, 0.02f, 0.03f, 1.0f};
    const std::array<GLfloat, 4> e2{0.04f, 0.05f, 0.06f, 1.0f};
    glColorMaterial(GL_FRONT_AND_BACK, GL_DIFFUSE);
    glColor4fv(c1.data());
    glEnable(GL_COLOR_MATERIAL);
    glMaterialfv(GL_FRONT, GL_EMISSION, e1.data());
    ASSERT_EQ(material(GL_FRONT, GL_DIFFUSE), c1);

    glPushAttrib(GL_LIGHTING_BIT);
    glColor4fv(c2.data());  // tracked diffuse follows
    glMaterialfv(GL_FRONT, GL_EMISSION, e2.data());
    ASSERT_EQ(material(GL_BACK, GL_DIFFUSE), c2);
    glPopAttrib();
    expectNoError("push/pop");

    EXPECT_TRUE(glIsEnabled(GL_COLOR_MATERIAL));
    EXPECT_EQ(material(GL_FRONT, GL_DIFFUSE), c1) << "the popped material must win over the current color";
    EXPECT_EQ(material(GL_BACK, GL_DIFFUSE), c1);
    EXPECT_EQ(material(GL_FRONT, GL_EMISSION), e1);
    GLfloat current[4] = {};
    glGetFloatv(GL_CURRENT_COLOR, current);
    EXPECT_EQ(std::vector<GLfloat>(current, current + 4), std::vector<GLfloat>(c2.begin(), c2.end()))
        << "the current color is not in the lighting group";

    glColor4fv(c3.data());
    EXPECT_EQ(material(GL_FRONT, GL_DIFFUSE), c3) << "the next glColor updates the tracked property";
    EXPECT_EQ(material(GL_BACK, GL_DIFFUSE), c3);
    EXPECT_EQ(material(GL_FRONT, GL_EMISSION), e1) << "untracked properties are not touched by glColor";
    expectNoError("after");
}

// The same spec notes §10 rule through ALL_ATTRIB_BITS, where the current color is restored as
// well.
TEST_F(AttribStackTest, Rule10_PopAllBitsWithTrackingRestoresMaterialAndColor) {
    const std::array<GLfloat, 4> c1{0.1f, 0.2f, 0.3f, 0.4f};
    const std::array<GLfloat, 4> c2{0.5f, 0.6f, 0.7f, 0.8f};
    glColorMaterial(GL_BACK, GL_AMBIENT);
    glColor4fv(c1.data());
    glEnable(GL_COLOR_MATERIAL);
    glPushAttrib(GL_ALL_ATTRIB_BITS);
    glColor4fv(c2.data());
    ASSERT_EQ(material(GL_BACK, GL_AMBIENT), c2);
    glPopAttrib();
    expectNoError("push/pop");
    EXPECT_EQ(material(GL_BACK, GL_AMBIENT), c1);
    EXPECT_EQ(material(GL_FRONT, GL_AMBIENT), (std::array<GLfloat, 4>{0.2f, 0.2f, 0.2f, 1.0f}));
}

// Spec notes §10 lists as a Mesa deviation: glPopAttrib(GL_LIGHTING_BIT) does not restore the
// material when a light parameter was also changed after the push. glshim restores both.
TEST_F(AttribStackTest, MesaDeviation_PopLightingRestoresMaterialEvenWhenLightAlsoChanged) {
    const std::array<GLfloat, 4> savedEmission{0.1f, 0.2f, 0.3f, 1.0f};
    const std::array<GLfloat, 4> savedDiffuse{0.4f, 0.5f, 0.6f, 1.0f};
    glMaterialfv(GL_FRONT, GL_EMISSION, savedEmission.data());
    glLightfv(GL_LIGHT3, GL_DIFFUSE, savedDiffuse.data());
    glPushAttrib(GL_LIGHTING_BIT);
    const GLfloat newDiffuse[4] = {0.9f, 0.9f, 0.9f, 1.0f};
    const GLfloat newEmission[4] = {0.7f, 0.7f, 0.7f, 1.0f};
    glLightfv(GL_LIGHT3, GL_DIFFUSE, newDiffuse);
    glMaterialfv(GL_FRONT, GL_EMISSION, newEmission);
    glPopAttrib();
    expectNoError("push/pop");
    EXPECT_EQ(material(GL_FRONT, GL_EMISSION), savedEmission) << "Mesa keeps the newer emission here; glshim must not";
    EXPECT_EQ(light(GL_LIGHT3, GL_DIFFUSE), savedDiffuse);
}

TEST_F(AttribStackTest, PushDoesNotChangeState) {
    applyDistinctState(1);
    StateSnapshot expected = captureState();
    glPushAttrib(GL_ALL_ATTRIB_BITS);
    expected.set("ATTRIB_STACK_DEPTH", {1.0});
    EXPECT_TRUE(sameState(expected, captureState()));
    expectNoError("push");
}

TEST_F(AttribStackTest, EnableBitRestoresRecordedCapsAndLights) {
    glEnable(GL_LIGHT7);
    glEnable(GL_BLEND);
    glPushAttrib(GL_ENABLE_BIT);
    glDisable(GL_LIGHT7);
    glDisable(GL_BLEND);
    glEnable(GL_LIGHT6);
    glEnable(GL_DEPTH_TEST);
    glPopAttrib();
    EXPECT_EQ(glIsEnabled(GL_LIGHT7), GL_TRUE);
    EXPECT_EQ(glIsEnabled(GL_BLEND), GL_TRUE);
    EXPECT_EQ(glIsEnabled(GL_LIGHT6), GL_FALSE);
    EXPECT_EQ(glIsEnabled(GL_DEPTH_TEST), GL_FALSE);
    expectNoError("enable bit");
}

}  // namespace
}  // namespace glshim::test
