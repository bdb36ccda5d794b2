// The worked values of spec notes §1.8 (items 1-3 and the two-sided back color), lit through glshimLightVertices with the state set by GL calls.
#include <GL/gl.h>
#include <GL/glext.h>
#include <gtest/gtest.h>

#include <array>
#include <cstddef>
#include <vector>

#include "common/context_fixture.hpp"
#include "glshim/glshim.h"
#include "query_helpers.hpp"

namespace glshim::test {
namespace {

constexpr double kWorkedTol = 1e-5;  // the spec prints six decimals

struct LitVertices {
    std::vector<float> frontPrimary, frontSecondary, backPrimary, backSecondary;
};

// positions: xyzw per vertex; normals: xyz per vertex; colors NULL (the current color).
LitVertices light(const std::vector<float>& positions, const std::vector<float>& normals) {
    const std::size_t n = positions.size() / 4;
    EXPECT_EQ(normals.size(), 3 * n);
    LitVertices out;
    out.frontPrimary.assign(4 * n, -1.0f);
    out.frontSecondary.assign(4 * n, -1.0f);
    out.backPrimary.assign(4 * n, -1.0f);
    out.backSecondary.assign(4 * n, -1.0f);
    const unsigned rc = glshimLightVertices(static_cast<int>(n), positions.data(), normals.data(), nullptr,
                                            out.frontPrimary.data(), out.frontSecondary.data(),
                                            out.backPrimary.data(), out.backSecondary.data());
    EXPECT_EQ(rc, 0u);
    return out;
}

void expectRgba(const std::vector<float>& colors, std::size_t vertex, const std::array<double, 4>& want,
                const char* what) {
    for (std::size_t k = 0; k < 4; ++k) {
        EXPECT_NEAR(colors[vertex * 4 + k], want[k], kWorkedTol) << what << ", vertex " << vertex << ", component " << k;
    }
}

constexpr std::array<double, 4> kNoSecondary = {0.0, 0.0, 0.0, 1.0};

using WorkedValues = ContextTest;

// spec notes §1.8 item 1: default state plus LIGHT0, a directional white light along +z.
TEST_F(WorkedValues, Item1_DefaultLight0GivesPoint84FacingAndPoint04Away) {
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    GLSHIM_EXPECT_NO_GL_ERROR();
    // "any vertex": the light is directional and the viewer is not local.
    const std::vector<float> pos = {0, 0, 0, 1, 3, -2, -7, 1, 100, 50, -20, 1};
    const LitVertices up = light(pos, {0, 0, 1, 0, 0, 1, 0, 0, 1});
    const LitVertices down = light(pos, {0, 0, -1, 0, 0, -1, 0, 0, -1});
    for (std::size_t v = 0; v < 3; ++v) {
        expectRgba(up.frontPrimary, v, {0.84, 0.84, 0.84, 1.0}, "n=(0,0,1) front primary");
        expectRgba(down.frontPrimary, v, {0.04, 0.04, 0.04, 1.0}, "n=(0,0,-1) front primary");
        expectRgba(up.frontSecondary, v, kNoSecondary, "front secondary");
        // One-sided: the back outputs equal the front ones.
        expectRgba(up.backPrimary, v, {0.84, 0.84, 0.84, 1.0}, "one-sided back primary");
        expectRgba(down.backPrimary, v, {0.04, 0.04, 0.04, 1.0}, "one-sided back primary");
        expectRgba(down.backSecondary, v, kNoSecondary, "back secondary");
    }
}

// spec notes §1.8 item 1, two-sided: the back color uses -n and the back material (equal to the
// front here).
TEST_F(WorkedValues, Item1_TwoSidedBackColorOfAwayFacingVertexIsPoint84) {
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_TRUE);
    GLSHIM_EXPECT_NO_GL_ERROR();
    const LitVertices lit = light({0, 0, 0, 1, 2, 1, -3, 1}, {0, 0, -1, 0, 0, 1});
    expectRgba(lit.frontPrimary, 0, {0.04, 0.04, 0.04, 1.0}, "n=(0,0,-1) front");
    expectRgba(lit.backPrimary, 0, {0.84, 0.84, 0.84, 1.0}, "n=(0,0,-1) back");
    expectRgba(lit.frontPrimary, 1, {0.84, 0.84, 0.84, 1.0}, "n=(0,0,1) front");
    expectRgba(lit.backPrimary, 1, {0.04, 0.04, 0.04, 1.0}, "n=(0,0,1) back");
    expectRgba(lit.backSecondary, 0, kNoSecondary, "back secondary");
}

// spec notes §1.8 item 2: LIGHT1 alone, a positional spot with attenuation, under an identity
// modelview.
TEST_F(WorkedValues, Item2_SpotWithAttenuation) {
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT1);
    const GLfloat diffuse[4] = {1, 1, 1, 1};
    const GLfloat position[4] = {0, 0, 5, 1};
    const GLfloat direction[3] = {0, 0, -1};
    glLightfv(GL_LIGHT1, GL_DIFFUSE, diffuse);
    glLightfv(GL_LIGHT1, GL_POSITION, position);
    glLightfv(GL_LIGHT1, GL_SPOT_DIRECTION, direction);
    glLightf(GL_LIGHT1, GL_SPOT_CUTOFF, 45.0f);
    glLightf(GL_LIGHT1, GL_SPOT_EXPONENT, 2.0f);
    glLightf(GL_LIGHT1, GL_CONSTANT_ATTENUATION, 1.0f);
    glLightf(GL_LIGHT1, GL_LINEAR_ATTENUATION, 0.5f);
    glLightf(GL_LIGHT1, GL_QUADRATIC_ATTENUATION, 0.25f);
    GLSHIM_EXPECT_NO_GL_ERROR();

    const LitVertices lit = light({0, 0, 0, 1, 3, 0, 0, 1, 6, 0, 0, 1}, {0, 0, 1, 0, 0, 1, 0, 0, 1});
    const double inCone0 = 0.122051;  // 0.04 + 0.8 / 9.75
    const double inCone3 = 0.080627;  // 0.04 + 0.8 * att 0.080545 * spot 0.735294 * n.L 0.857493
    const double outside = 0.04;      // spot dot 0.640 < cos 45: scene ambient only
    expectRgba(lit.frontPrimary, 0, {inCone0, inCone0, inCone0, 1.0}, "V=(0,0,0)");
    expectRgba(lit.frontPrimary, 1, {inCone3, inCone3, inCone3, 1.0}, "V=(3,0,0)");
    expectRgba(lit.frontPrimary, 2, {outside, outside, outside, 1.0}, "V=(6,0,0)");
    for (std::size_t v = 0; v < 3; ++v) expectRgba(lit.frontSecondary, v, kNoSecondary, "secondary");
}

// spec notes §1.8 item 3: ANGLE's LightsTest lit mesh, recomputed with the spec equations.
class WorkedValuesItem3 : public ContextTest {
protected:
    void SetUp() override {
        ContextTest::SetUp();
        glEnable(GL_LIGHTING);
        glEnable(GL_LIGHT0);
        glMatrixMode(GL_MODELVIEW);
        glLoadIdentity();
        const GLfloat position[4] = {0, 0, -20, 1};
        const GLfloat diffuse[4] = {0.7f, 0.7f, 0.7f, 1.0f};
        const GLfloat specular[4] = {0.1f, 0.1f, 1.0f, 1.0f};
        glLightfv(GL_LIGHT0, GL_POSITION, position);
        glLightfv(GL_LIGHT0, GL_DIFFUSE, diffuse);
        glLightfv(GL_LIGHT0, GL_SPECULAR, specular);
        const GLfloat ambientAndDiffuse[4] = {1, 0, 0, 1};
        const GLfloat matSpecular[4] = {0, 0, 10, 1};
        glMaterialfv(GL_FRONT_AND_BACK, GL_AMBIENT_AND_DIFFUSE, ambientAndDiffuse);
        glMaterialfv(GL_FRONT_AND_BACK, GL_SPECULAR, matSpecular);
        glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, 2.0f);
        // The light was placed under the identity; the mesh is lit under T(0,0,-8) R_y(150).
        glTranslatef(0.0f, 0.0f, -8.0f);
        glRotatef(150.0f, 0.0f, 1.0f, 0.0f);
        GLSHIM_EXPECT_NO_GL_ERROR();
    }
    static const std::vector<float>& quad() {
        static const std::vector<float> q = {-1, -1, 0, 1, 1, -1, 0, 1, 1, 1, 0, 1, -1, 1, 0, 1};
        return q;
    }
    static const std::vector<float>& normals() {
        static const std::vector<float> n = {0, 0, 1, 0, 0, 1, 0, 0, 1, 0, 0, 1};
        return n;
    }
};

TEST_F(WorkedValuesItem3, LitQuadVertexColors) {
    const LitVertices lit = light(quad(), normals());
    const std::array<double, 4> left = {0.778737, 0.0, 0.0, 1.0};    // n.h < 0: no specular
    const std::array<double, 4> right = {0.828431, 0.0, 0.768536, 1.0};
    expectRgba(lit.frontPrimary, 0, left, "x=-1,y=-1");
    expectRgba(lit.frontPrimary, 1, right, "x=+1,y=-1");
    expectRgba(lit.frontPrimary, 2, right, "x=+1,y=+1");
    expectRgba(lit.frontPrimary, 3, left, "x=-1,y=+1");
    for (std::size_t v = 0; v < 4; ++v) expectRgba(lit.frontSecondary, v, kNoSecondary, "secondary");
}

// The same scene with SEPARATE_SPECULAR_COLOR: spec notes §1.3 moves the specular term (here the
// 0.768536 blue) into the secondary color and leaves the rest of the primary as it was.
TEST_F(WorkedValuesItem3, SeparateSpecularMovesSpecularIntoSecondary) {
    glLightModeli(GL_LIGHT_MODEL_COLOR_CONTROL, GL_SEPARATE_SPECULAR_COLOR);
    GLSHIM_EXPECT_NO_GL_ERROR();
    const LitVertices lit = light(quad(), normals());
    expectRgba(lit.frontPrimary, 0, {0.778737, 0.0, 0.0, 1.0}, "x=-1 primary");
    expectRgba(lit.frontSecondary, 0, {0.0, 0.0, 0.0, 1.0}, "x=-1 secondary");
    expectRgba(lit.frontPrimary, 1, {0.828431, 0.0, 0.0, 1.0}, "x=+1 primary");
    expectRgba(lit.frontSecondary, 1, {0.0, 0.0, 0.768536, 1.0}, "x=+1 secondary");
}

// glshimLightVertices reads the state but must not change it.
TEST_F(WorkedValuesItem3, LightingDoesNotChangeContextState) {
    const auto before = getFloatv(GL_MODELVIEW_MATRIX, 16);
    const auto colorBefore = getFloatv(GL_CURRENT_COLOR, 4);
    (void)light(quad(), normals());
    EXPECT_EQ(getFloatv(GL_MODELVIEW_MATRIX, 16), before);
    EXPECT_EQ(getFloatv(GL_CURRENT_COLOR, 4), colorBefore);
    EXPECT_EQ(getMaterialfv(GL_FRONT, GL_DIFFUSE, 4), (std::vector<GLfloat>{1, 0, 0, 1}));
    GLSHIM_EXPECT_NO_GL_ERROR();
}

}  // namespace
}  // namespace glshim::test
