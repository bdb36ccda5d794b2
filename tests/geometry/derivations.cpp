// Dirty tracking of the lighting inputs: lighting is derived once for draws with unchanged state,
// again after each kind of change, and not after a setter stores the value it already holds.
// Reads the context's derivation count (geometry::Pipeline::lightingDerivations), so it is built
// against the library's headers.
#include <GL/gl.h>
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <functional>
#include <string>

#include "api/handle.hpp"
#include "glshim/glshim.h"

namespace {

// A change of state, and what it is called in a failure.
struct Case {
    const char* what;
    std::function<void()> change;
};

class Derivations : public ::testing::Test {
protected:
    void SetUp() override {
        const GlshimContextDesc desc{GLSHIM_BACKEND_CAPTURE, 64, 64};
        ctx_ = glshimCreateContext(&desc);
        ASSERT_NE(ctx_, nullptr);
        ASSERT_EQ(glshimMakeCurrent(ctx_), 1);
        glEnable(GL_LIGHTING);
        glEnable(GL_LIGHT0);
        const GLfloat pos[4] = {1.0f, 2.0f, 3.0f, 1.0f};
        glLightfv(GL_LIGHT0, GL_POSITION, pos);
        glEnableClientState(GL_VERTEX_ARRAY);
        glEnableClientState(GL_NORMAL_ARRAY);
        glVertexPointer(3, GL_FLOAT, 0, positions_);
        glNormalPointer(GL_FLOAT, 0, normals_);
    }
    void TearDown() override {
        glshimMakeCurrent(nullptr);
        glshimDestroyContext(ctx_);
    }

    std::uint64_t derivations() const { return ctx_->impl.pipeline.lightingDerivations(); }
    // A lit draw of four triangles (distinct normals: no vertex shares another's color).
    void draw() {
        glDrawArrays(GL_TRIANGLES, 0, 12);
        glshimCaptureClear(ctx_);
        ASSERT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));
    }
    // How many derivations `change` followed by two draws adds.
    std::uint64_t derivedAfter(const std::function<void()>& change) {
        draw();
        const std::uint64_t before = derivations();
        change();
        EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));
        draw();
        draw();
        return derivations() - before;
    }

    GlshimContext* ctx_ = nullptr;
    GLfloat positions_[36] = {0, 0, 0, 1, 0, 0, 0, 1, 0,  1, 1, 0, 2, 1, 0, 1, 2, 0,
                              0, 0, 1, 1, 0, 1, 0, 1, 1,  2, 2, 1, 3, 2, 1, 2, 3, 1};
    GLfloat normals_[36] = {0, 0, 1, 0, 1, 1, 1, 0, 1,  1, 1, 1, 0, 1, 0, 1, 0, 0,
                            0, 0, -1, 1, 1, 0, 0, 1, 2, 2, 1, 0, 1, 2, 3, 3, 2, 1};
};

TEST_F(Derivations, ManyDrawsWithUnchangedStateDeriveOnce) {
    const std::uint64_t before = derivations();
    for (int i = 0; i < 100; ++i) draw();
    EXPECT_EQ(derivations() - before, 1u);
}

TEST_F(Derivations, EachKindOfChangeDerivesAgainOnce) {
    const GLfloat red[4] = {1.0f, 0.0f, 0.0f, 1.0f};
    const GLfloat pos[4] = {-1.0f, 0.5f, 2.0f, 0.0f};
    const GLfloat dir[3] = {0.0f, 1.0f, -1.0f};
    const Case cases[] = {
        {"glLightfv GL_DIFFUSE", [&] { glLightfv(GL_LIGHT0, GL_DIFFUSE, red); }},
        {"glLightfv GL_POSITION", [&] { glLightfv(GL_LIGHT0, GL_POSITION, pos); }},
        {"glLightfv GL_SPOT_DIRECTION", [&] { glLightfv(GL_LIGHT0, GL_SPOT_DIRECTION, dir); }},
        {"glLightf GL_SPOT_CUTOFF", [] { glLightf(GL_LIGHT0, GL_SPOT_CUTOFF, 45.0f); }},
        {"glLightf GL_LINEAR_ATTENUATION", [] { glLightf(GL_LIGHT0, GL_LINEAR_ATTENUATION, 0.25f); }},
        {"glMaterialfv GL_SPECULAR", [&] { glMaterialfv(GL_FRONT, GL_SPECULAR, red); }},
        {"glMaterialf GL_SHININESS", [] { glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, 12.8f); }},
        {"glLightModelfv GL_LIGHT_MODEL_AMBIENT", [&] { glLightModelfv(GL_LIGHT_MODEL_AMBIENT, red); }},
        {"glLightModeli GL_LIGHT_MODEL_LOCAL_VIEWER", [] { glLightModeli(GL_LIGHT_MODEL_LOCAL_VIEWER, 1); }},
        {"glLightModeli GL_LIGHT_MODEL_TWO_SIDE", [] { glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, 1); }},
        {"glLightModeli GL_LIGHT_MODEL_COLOR_CONTROL",
         [] { glLightModeli(GL_LIGHT_MODEL_COLOR_CONTROL, GL_SEPARATE_SPECULAR_COLOR); }},
        {"glEnable GL_LIGHT3", [] { glEnable(GL_LIGHT3); }},
        {"glDisable GL_LIGHT3", [] { glDisable(GL_LIGHT3); }},
        {"glEnable GL_NORMALIZE", [] { glEnable(GL_NORMALIZE); }},
        {"glEnable GL_RESCALE_NORMAL", [] { glEnable(GL_RESCALE_NORMAL); }},
        {"glRotatef", [] { glRotatef(30.0f, 0.0f, 1.0f, 0.0f); }},
        {"glTranslatef", [] { glTranslatef(0.5f, 0.0f, 0.0f); }},
        {"glLoadIdentity", [] { glLoadIdentity(); }},
        {"glPushMatrix, glScalef", [] { glPushMatrix(); glScalef(2.0f, 2.0f, 2.0f); }},
        {"glPopMatrix", [] { glPopMatrix(); }},
        {"glColorMaterial GL_SPECULAR", [] { glColorMaterial(GL_FRONT, GL_SPECULAR); }},
        {"glEnable GL_COLOR_MATERIAL", [] { glEnable(GL_COLOR_MATERIAL); }},
        {"glColor4f under color material", [] { glColor4f(0.25f, 0.5f, 0.75f, 1.0f); }},
        {"glDisable GL_COLOR_MATERIAL", [] { glDisable(GL_COLOR_MATERIAL); }},
        {"glPushAttrib, glLightf", [] { glPushAttrib(GL_LIGHTING_BIT); glLightf(GL_LIGHT0, GL_SPOT_EXPONENT, 3.0f); }},
        {"glPopAttrib", [] { glPopAttrib(); }},
        {"glCallList of a glLightfv", [&] {
             const GLuint list = glGenLists(1);
             glNewList(list, GL_COMPILE);
             glLightfv(GL_LIGHT0, GL_AMBIENT, red);
             glEndList();
             glCallList(list);
             glDeleteLists(list, 1);
         }},
        {"glShadeModel GL_FLAT", [] { glShadeModel(GL_FLAT); }},
        {"glDisable GL_LIGHTING, then glEnable", [] { glDisable(GL_LIGHTING); glEnable(GL_LIGHTING); }},
    };
    for (const Case& c : cases) EXPECT_EQ(derivedAfter(c.change), 1u) << c.what;
}

TEST_F(Derivations, StoringTheValueHeldAlreadyDerivesNothing) {
    const GLfloat white[4] = {1.0f, 1.0f, 1.0f, 1.0f};
    const GLfloat ambient[4] = {0.2f, 0.2f, 0.2f, 1.0f};
    const GLfloat specular[4] = {0.0f, 0.0f, 0.0f, 1.0f};
    const GLfloat pos[4] = {1.0f, 2.0f, 3.0f, 1.0f};
    const GLfloat identity[16] = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1};
    const Case cases[] = {
        {"glLightfv GL_DIFFUSE of its value", [&] { glLightfv(GL_LIGHT0, GL_DIFFUSE, white); }},
        {"glLightfv GL_POSITION of its value", [&] { glLightfv(GL_LIGHT0, GL_POSITION, pos); }},
        {"glLightf GL_SPOT_CUTOFF 180", [] { glLightf(GL_LIGHT0, GL_SPOT_CUTOFF, 180.0f); }},
        {"glMaterialfv GL_SPECULAR of its value", [&] { glMaterialfv(GL_FRONT_AND_BACK, GL_SPECULAR, specular); }},
        {"glMaterialf GL_SHININESS 0", [] { glMaterialf(GL_FRONT, GL_SHININESS, 0.0f); }},
        {"glLightModelfv GL_LIGHT_MODEL_AMBIENT of its value", [&] { glLightModelfv(GL_LIGHT_MODEL_AMBIENT, ambient); }},
        {"glLightModeli GL_LIGHT_MODEL_TWO_SIDE 0", [] { glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, 0); }},
        {"glEnable GL_LIGHT0 again", [] { glEnable(GL_LIGHT0); }},
        {"glDisable GL_NORMALIZE again", [] { glDisable(GL_NORMALIZE); }},
        {"glShadeModel GL_SMOOTH again", [] { glShadeModel(GL_SMOOTH); }},
        {"glColorMaterial of its value", [] { glColorMaterial(GL_FRONT_AND_BACK, GL_AMBIENT_AND_DIFFUSE); }},
        {"glLoadMatrixf of the identity", [&] { glLoadMatrixf(identity); }},
        {"glPushMatrix, glPopMatrix", [] { glPushMatrix(); glPopMatrix(); }},
        {"glPushMatrix, glRotatef 0, glPopMatrix", [] { glPushMatrix(); glRotatef(0.0f, 0, 0, 1); glPopMatrix(); }},
        {"glPushAttrib, glPopAttrib", [] { glPushAttrib(GL_LIGHTING_BIT | GL_ENABLE_BIT); glPopAttrib(); }},
        {"the projection matrix", [] {
             glMatrixMode(GL_PROJECTION);
             glLoadIdentity();
             glOrtho(-1, 1, -1, 1, -1, 1);
             glMatrixMode(GL_MODELVIEW);
         }},
        {"glColor4f without color material", [] { glColor4f(0.5f, 0.25f, 0.125f, 1.0f); }},
        {"an invalid glLightf", [] {
             glLightf(GL_LIGHT0, GL_SPOT_EXPONENT, 200.0f);
             EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_INVALID_VALUE));
         }},
    };
    for (const Case& c : cases) EXPECT_EQ(derivedAfter(c.change), 0u) << c.what;
}

// Equal is bit for bit: a −0 where +0 was is a change (it is stored, reads back as −0, and the
// derivation sees it).
TEST_F(Derivations, NegativeZeroIsAChangeOfItsOwn) {
    const GLfloat minus[4] = {-0.0f, 0.0f, 0.0f, 1.0f};  // GL_AMBIENT of GL_LIGHT0 is (0, 0, 0, 1)
    EXPECT_EQ(derivedAfter([&] { glLightfv(GL_LIGHT0, GL_AMBIENT, minus); }), 1u);
    GLfloat back[4] = {1, 1, 1, 1};
    glGetLightfv(GL_LIGHT0, GL_AMBIENT, back);
    EXPECT_TRUE(back[0] == 0.0f && std::signbit(back[0]));
    EXPECT_EQ(derivedAfter([&] { glLightfv(GL_LIGHT0, GL_AMBIENT, minus); }), 0u);
    const GLfloat m[16] = {-0.0f, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1};
    const GLfloat p[16] = {0.0f, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1};
    glLoadMatrixf(p);
    EXPECT_EQ(derivedAfter([&] { glLoadMatrixf(m); }), 1u);
    GLfloat mv[16];
    glGetFloatv(GL_MODELVIEW_MATRIX, mv);
    EXPECT_TRUE(std::signbit(mv[0]));
}

// Two contexts keep their own derivations: a change in one does not make the other derive, nor
// hide a change from it.
TEST_F(Derivations, EachContextTracksItsOwnState) {
    draw();
    const GlshimContextDesc desc{GLSHIM_BACKEND_CAPTURE, 64, 64};
    GlshimContext* other = glshimCreateContext(&desc);
    ASSERT_NE(other, nullptr);
    const std::uint64_t before = derivations();
    ASSERT_EQ(glshimMakeCurrent(other), 1);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glRotatef(10.0f, 1.0f, 0.0f, 0.0f);
    ASSERT_EQ(glshimMakeCurrent(ctx_), 1);
    draw();
    EXPECT_EQ(derivations(), before);
    glshimDestroyContext(other);
}

}  // namespace
