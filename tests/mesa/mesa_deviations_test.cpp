// One pinned test per known Mesa deviation: Mesa shows it, glshim gives the spec value
// (spec notes §10).
//
// Each test runs `glshim_mesa_oracle --deviation <Name>` (an OSMesa-only process) and asserts
// that Mesa deviates, and that its control case (where there is one) agrees with the spec, so a
// future Mesa that fixes the deviation makes the test fail and the exclusion can be dropped. It
// then sets up the same state in glshim and asserts the spec value.
#include <GL/gl.h>
#include <GL/glext.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <climits>
#include <cmath>
#include <map>
#include <set>
#include <string>
#include <vector>

#include "common/context_fixture.hpp"
#include "glshim/glshim.h"
#include "mesa_deviations.hpp"
#include "oracle_client.hpp"

namespace {

namespace mesa = glshim::test::mesa;
using Probe = std::map<std::string, std::vector<double>>;

constexpr double kTol = 2e-3;

// The probe's line `key`, checked to have at least n values.
std::vector<double> line(const Probe& p, const std::string& key, std::size_t n) {
    const auto it = p.find(key);
    EXPECT_NE(it, p.end()) << "the probe printed no line " << key;
    if (it == p.end() || it->second.size() < n) {
        ADD_FAILURE() << "probe line " << key << " has too few values";
        return std::vector<double>(n, NAN);
    }
    return it->second;
}

void expectRgbNear(const std::vector<double>& got, std::array<double, 3> want, double tol,
                   const std::string& what) {
    ASSERT_GE(got.size(), 3u) << what;
    for (int c = 0; c < 3; ++c) {
        EXPECT_NEAR(got[static_cast<std::size_t>(c)], want[static_cast<std::size_t>(c)], tol)
            << what << " channel " << c;
    }
}

void expectRgbNear(const float* got, std::array<double, 3> want, double tol, const std::string& what) {
    for (int c = 0; c < 3; ++c) {
        EXPECT_NEAR(got[c], want[static_cast<std::size_t>(c)], tol) << what << " channel " << c;
    }
}

class MesaDeviationTest : public glshim::test::ContextTest {
protected:
    // One vertex at the eye-space origin under the identity modelview.
    struct Lit {
        float frontPrimary[4], frontSecondary[4], backPrimary[4], backSecondary[4];
    };
    Lit lightOne(const float normal[3], const float* color) {
        const float pos[4] = {0.0f, 0.0f, 0.0f, 1.0f};
        Lit lit{};
        EXPECT_EQ(glshimLightVertices(1, pos, normal, color, lit.frontPrimary, lit.frontSecondary,
                                      lit.backPrimary, lit.backSecondary),
                  0u);
        return lit;
    }
};

// spec notes §10 list; spec notes §3: the back diffuse tracks the per-vertex color.
TEST_F(MesaDeviationTest, MesaDeviation_ColorMaterialBackOnlyTwoSide) {
    const Probe p = mesa::runProbe("ColorMaterialBackOnlyTwoSide");
    ASSERT_FALSE(p.empty()) << "probe failed";
    // Mesa: G and B saturate, in rendering and in feedback; the spec's statement is in 8-bit
    // terms: (138,255,255).
    const auto ff = line(p, "fixed_function_back_primary", 3);
    EXPECT_EQ(std::lround(ff[0] * 255.0), 138);
    EXPECT_EQ(std::lround(ff[1] * 255.0), 255);
    EXPECT_EQ(std::lround(ff[2] * 255.0), 255);
    for (const char* key : {"render_back_primary", "feedback_back_primary"}) {
        const auto v = line(p, key, 3);
        EXPECT_NEAR(v[0], 0.54, kTol) << key;
        EXPECT_GT(std::fabs(v[1] - 0.64), 0.1) << key << ": Mesa no longer deviates";
        EXPECT_GT(std::fabs(v[2] - 0.74), 0.1) << key << ": Mesa no longer deviates";
    }
    // Tracking both faces is right in Mesa.
    expectRgbNear(line(p, "control_render_back_primary", 3), {0.54, 0.64, 0.74}, kTol, "control");
    expectRgbNear(line(p, "control_feedback_back_primary", 3), {0.54, 0.64, 0.74}, kTol, "control");

    // glshim: 0.2*0.2 scene ambient + diffuse (the color) * 1 for the back normal -n = (0,0,-1)
    // facing the light at -z.
    const float behind[4] = {0.0f, 0.0f, -1.0f, 0.0f};
    const float normal[3] = {0.0f, 0.0f, 1.0f};
    const float color[4] = {0.5f, 0.6f, 0.7f, 1.0f};
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glLightfv(GL_LIGHT0, GL_POSITION, behind);
    glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_TRUE);
    glColorMaterial(GL_BACK, GL_DIFFUSE);
    glEnable(GL_COLOR_MATERIAL);
    glColor4fv(color);
    ASSERT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));
    const Lit perVertex = lightOne(normal, color);
    expectRgbNear(perVertex.backPrimary, {0.54, 0.64, 0.74}, 1e-5, "glshim back, per-vertex color");
    EXPECT_EQ(std::lround(perVertex.backPrimary[0] * 255.0f), 138);
    EXPECT_EQ(std::lround(perVertex.backPrimary[1] * 255.0f), 163);
    EXPECT_EQ(std::lround(perVertex.backPrimary[2] * 255.0f), 189);
    // The front material is untracked: default diffuse 0.8, and the front normal faces away.
    expectRgbNear(perVertex.frontPrimary, {0.04, 0.04, 0.04}, 1e-5, "glshim front");
    const Lit current = lightOne(normal, nullptr);
    expectRgbNear(current.backPrimary, {0.54, 0.64, 0.74}, 1e-5, "glshim back, current color");
}

// spec notes §3 / GL 2.1 §2.14.3: enabling color material copies the current color into the tracked
// property.
TEST_F(MesaDeviationTest, MesaDeviation_ColorMaterialEnableAfterMaterial) {
    const Probe p = mesa::runProbe("ColorMaterialEnableAfterMaterial");
    ASSERT_FALSE(p.empty()) << "probe failed";
    // Mesa keeps the glMaterial diffuse (0.25) that was still pending when tracking started.
    expectRgbNear(line(p, "material_diffuse", 3), {0.25, 0.25, 0.25}, 1e-6, "Mesa glGetMaterial");
    expectRgbNear(line(p, "front_primary", 3), {0.29, 0.29, 0.29}, kTol, "Mesa lit");
    // With a flush (glGet) between glMaterial and glEnable Mesa is right.
    expectRgbNear(line(p, "control_material_diffuse", 3), {0.5, 0.6, 0.7}, 1e-6, "Mesa control");
    expectRgbNear(line(p, "control_front_primary", 3), {0.54, 0.64, 0.74}, kTol, "Mesa control lit");

    const float materialDiffuse[4] = {0.25f, 0.25f, 0.25f, 1.0f};
    const float color[4] = {0.5f, 0.6f, 0.7f, 1.0f};
    const float normal[3] = {0.0f, 0.0f, 1.0f};
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glColorMaterial(GL_FRONT_AND_BACK, GL_DIFFUSE);
    glMaterialfv(GL_FRONT_AND_BACK, GL_DIFFUSE, materialDiffuse);
    glColor4fv(color);
    glEnable(GL_COLOR_MATERIAL);
    float v[4] = {};
    glGetMaterialfv(GL_FRONT, GL_DIFFUSE, v);
    EXPECT_EQ(v[0], 0.5f);
    EXPECT_EQ(v[1], 0.6f);
    EXPECT_EQ(v[2], 0.7f);
    EXPECT_EQ(v[3], 1.0f);
    const Lit lit = lightOne(normal, nullptr);
    expectRgbNear(lit.frontPrimary, {0.54, 0.64, 0.74}, 1e-5, "glshim lit");
    EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));
}

// spec notes §10 "Shininess 0 with several lights of different kinds", §1.7: 0^0 = 1, so the
// specular is att * spot * f_i * s_cm * s_cli for every kind of light.
TEST_F(MesaDeviationTest, MesaDeviation_ShininessZeroAttenuatedLight) {
    const Probe p = mesa::runProbe("ShininessZeroAttenuatedLight");
    ASSERT_FALSE(p.empty()) << "probe failed";
    const double dd = std::pow(0.6, 0.6);  // Mesa: (n.VP)^(n.VP) with n.VP = 0.6
    expectRgbNear(line(p, "directional_spot_front_secondary", 3), {dd, dd, dd}, kTol, "Mesa spot");
    expectRgbNear(line(p, "positional_spot_front_secondary", 3), {dd, dd, dd}, kTol, "Mesa spot");
    expectRgbNear(line(p, "positional_attenuated_front_secondary", 3), {0.5 * dd, 0.5 * dd, 0.5 * dd},
                  kTol, "Mesa attenuated");
    // Lights that need neither attenuation nor spot take Mesa's degenerate-LIT path: right.
    expectRgbNear(line(p, "directional_front_secondary", 3), {1.0, 1.0, 1.0}, kTol, "Mesa control");
    expectRgbNear(line(p, "positional_front_secondary", 3), {1.0, 1.0, 1.0}, kTol, "Mesa control");

    struct Case {
        const char* name;
        float position[4];
        float spotDirection[3];
        float cutoff;
        float constant;
        double expected;  // att * spot * f_i, with s_cm * s_cli = 1
    };
    const Case cases[] = {
        {"directional", {0.0f, 0.8f, 0.6f, 0.0f}, {0.0f, 0.0f, -1.0f}, 180.0f, 1.0f, 1.0},
        {"directional_spot", {0.0f, 0.8f, 0.6f, 0.0f}, {0.0f, -0.8f, -0.6f}, 90.0f, 1.0f, 1.0},
        {"positional", {0.0f, 4.0f, 3.0f, 1.0f}, {0.0f, 0.0f, -1.0f}, 180.0f, 1.0f, 1.0},
        {"positional_attenuated", {0.0f, 4.0f, 3.0f, 1.0f}, {0.0f, 0.0f, -1.0f}, 180.0f, 2.0f, 0.5},
        {"positional_spot", {0.0f, 4.0f, 3.0f, 1.0f}, {0.0f, -0.8f, -0.6f}, 60.0f, 1.0f, 1.0},
    };
    const float zero[4] = {0.0f, 0.0f, 0.0f, 1.0f};
    const float one[4] = {1.0f, 1.0f, 1.0f, 1.0f};
    const float normal[3] = {0.0f, 0.0f, 1.0f};
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glLightfv(GL_LIGHT0, GL_AMBIENT, zero);
    glLightfv(GL_LIGHT0, GL_DIFFUSE, zero);
    glLightfv(GL_LIGHT0, GL_SPECULAR, one);
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, zero);
    glLightModeli(GL_LIGHT_MODEL_COLOR_CONTROL, GL_SEPARATE_SPECULAR_COLOR);
    glMaterialfv(GL_FRONT_AND_BACK, GL_AMBIENT, zero);
    glMaterialfv(GL_FRONT_AND_BACK, GL_DIFFUSE, zero);
    glMaterialfv(GL_FRONT_AND_BACK, GL_SPECULAR, one);
    glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, 0.0f);
    for (const Case& c : cases) {
        glLightfv(GL_LIGHT0, GL_POSITION, c.position);
        glLightfv(GL_LIGHT0, GL_SPOT_DIRECTION, c.spotDirection);
        glLightf(GL_LIGHT0, GL_SPOT_CUTOFF, c.cutoff);
        glLightf(GL_LIGHT0, GL_CONSTANT_ATTENUATION, c.constant);
        const Lit lit = lightOne(normal, nullptr);
        expectRgbNear(lit.frontSecondary, {c.expected, c.expected, c.expected}, 1e-5,
                      std::string("glshim ") + c.name);
        expectRgbNear(lit.frontPrimary, {0.0, 0.0, 0.0}, 1e-6, std::string("glshim primary ") + c.name);
    }
    EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));
}

// spec notes §1.7: 0^0 = 1 also on the zero-shininess face of a two-sided model whose other face is
// not 0.
TEST_F(MesaDeviationTest, MesaDeviation_ShininessZeroOneSideTwoSide) {
    const Probe p = mesa::runProbe("ShininessZeroOneSideTwoSide");
    ASSERT_FALSE(p.empty()) << "probe failed";
    expectRgbNear(line(p, "front_secondary", 3), {0.0, 0.0, 0.0}, kTol, "Mesa, n.h < 0");
    expectRgbNear(line(p, "control_one_sided_front_secondary", 3), {1.0, 1.0, 1.0}, kTol,
                  "Mesa control, one-sided");
    expectRgbNear(line(p, "control_positive_n_dot_h_front_secondary", 3), {1.0, 1.0, 1.0}, kTol,
                  "Mesa control, n.h > 0");

    const float zero[4] = {0.0f, 0.0f, 0.0f, 1.0f};
    const float one[4] = {1.0f, 1.0f, 1.0f, 1.0f};
    const float light[4] = {0.0f, 1.0f, 0.0f, 0.0f};
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glLightfv(GL_LIGHT0, GL_POSITION, light);
    glLightfv(GL_LIGHT0, GL_DIFFUSE, zero);
    glLightfv(GL_LIGHT0, GL_SPECULAR, one);
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, zero);
    glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_TRUE);
    glLightModeli(GL_LIGHT_MODEL_COLOR_CONTROL, GL_SEPARATE_SPECULAR_COLOR);
    glMaterialfv(GL_FRONT_AND_BACK, GL_AMBIENT, zero);
    glMaterialfv(GL_FRONT_AND_BACK, GL_DIFFUSE, zero);
    glMaterialfv(GL_FRONT_AND_BACK, GL_SPECULAR, one);
    glMaterialf(GL_FRONT, GL_SHININESS, 0.0f);
    glMaterialf(GL_BACK, GL_SHININESS, 10.0f);
    const float normal[3] = {0.0f, 0.6f, -0.8f};  // n.VP = 0.6 > 0, n.h = -0.2/sqrt(2) < 0
    const Lit lit = lightOne(normal, nullptr);
    expectRgbNear(lit.frontSecondary, {1.0, 1.0, 1.0}, 1e-6, "glshim front (shininess 0)");
    // The back face sees -n: n.VP = -0.6, so f_i = 0 there.
    expectRgbNear(lit.backSecondary, {0.0, 0.0, 0.0}, 1e-6, "glshim back");
    EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));
}

// eq. 2.5: outside the spot cone spot = 0 and the light's whole term is 0, however large
// (n.h)^shininess is for a long unnormalized normal.
TEST_F(MesaDeviationTest, MesaDeviation_SpecularPowerOverflow) {
    const Probe p = mesa::runProbe("SpecularPowerOverflow");
    ASSERT_FALSE(p.empty()) << "probe failed";
    expectRgbNear(line(p, "front_primary", 3), {1.0, 1.0, 1.0}, kTol, "Mesa, 3^128 overflows");
    expectRgbNear(line(p, "control_front_primary", 3), {0.04, 0.04, 0.04}, kTol, "Mesa control");

    const float position[4] = {0.0f, 0.0f, 5.0f, 1.0f};
    const float awayFromVertex[3] = {0.0f, 0.0f, 1.0f};
    const float one[4] = {1.0f, 1.0f, 1.0f, 1.0f};
    const float normal[3] = {0.0f, 0.0f, 3.0f};
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glLightfv(GL_LIGHT0, GL_POSITION, position);
    glLightfv(GL_LIGHT0, GL_SPOT_DIRECTION, awayFromVertex);
    glLightf(GL_LIGHT0, GL_SPOT_CUTOFF, 45.0f);
    glMaterialfv(GL_FRONT_AND_BACK, GL_SPECULAR, one);
    for (float shininess : {128.0f, 60.0f}) {
        glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, shininess);
        const Lit lit = lightOne(normal, nullptr);
        expectRgbNear(lit.frontPrimary, {0.04, 0.04, 0.04}, 1e-6,
                      "glshim, shininess " + std::to_string(shininess));
    }
    EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));
}

// spec notes §5.2 / §5.7: a scalar setter given a vector pname raises INVALID_ENUM and sets
// nothing.
TEST_F(MesaDeviationTest, MesaDeviation_ScalarSetterVectorPname) {
    const Probe p = mesa::runProbe("ScalarSetterVectorPname");
    ASSERT_FALSE(p.empty()) << "probe failed";
    for (const char* what : {"light_ambient", "light_position", "light_spot_direction",
                             "light_model_ambient", "material_emission"}) {
        EXPECT_EQ(line(p, std::string(what) + "_error", 1)[0], 0.0) << what << ": Mesa raised an error";
    }
    // Mesa stored {x, 0, 0, 0}-style vectors.
    const auto ambient = line(p, "light_ambient", 4);
    EXPECT_EQ(ambient[0], 0.5);
    EXPECT_EQ(ambient[3], 0.0);
    EXPECT_EQ(line(p, "light_position", 4)[0], 2.0);
    EXPECT_EQ(line(p, "light_spot_direction", 3)[0], 3.0);
    EXPECT_EQ(line(p, "light_model_ambient", 4)[0], 0.5);
    EXPECT_EQ(line(p, "material_emission", 4)[0], 0.5);

    float v[4] = {};
    glLightf(GL_LIGHT1, GL_AMBIENT, 0.5f);
    EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_INVALID_ENUM));
    glGetLightfv(GL_LIGHT1, GL_AMBIENT, v);
    EXPECT_EQ(v[0], 0.0f);
    EXPECT_EQ(v[3], 1.0f);

    glLightf(GL_LIGHT1, GL_POSITION, 2.0f);
    EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_INVALID_ENUM));
    glGetLightfv(GL_LIGHT1, GL_POSITION, v);
    EXPECT_EQ(v[0], 0.0f);
    EXPECT_EQ(v[2], 1.0f);
    EXPECT_EQ(v[3], 0.0f);

    glLighti(GL_LIGHT1, GL_SPOT_DIRECTION, 3);
    EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_INVALID_ENUM));
    glGetLightfv(GL_LIGHT1, GL_SPOT_DIRECTION, v);
    EXPECT_EQ(v[0], 0.0f);
    EXPECT_EQ(v[2], -1.0f);

    glLightModelf(GL_LIGHT_MODEL_AMBIENT, 0.5f);
    EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_INVALID_ENUM));
    glGetFloatv(GL_LIGHT_MODEL_AMBIENT, v);
    EXPECT_EQ(v[0], 0.2f);
    EXPECT_EQ(v[3], 1.0f);

    glMaterialf(GL_FRONT, GL_EMISSION, 0.5f);
    EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_INVALID_ENUM));
    glGetMaterialfv(GL_FRONT, GL_EMISSION, v);
    EXPECT_EQ(v[0], 0.0f);
    EXPECT_EQ(v[3], 1.0f);
}

// spec notes §4 / GL 2.1 §6.1.15: glPopAttrib(GL_LIGHTING_BIT) restores the material whatever else
// changed.
TEST_F(MesaDeviationTest, MesaDeviation_PopAttribMaterialWithLightChange) {
    const Probe p = mesa::runProbe("PopAttribMaterialWithLightChange");
    ASSERT_FALSE(p.empty()) << "probe failed";
    expectRgbNear(line(p, "with_light_change_emission", 3), {0.6, 0.5, 0.4}, 1e-6,
                  "Mesa keeps the newer emission");
    expectRgbNear(line(p, "material_only_emission", 3), {0.1, 0.2, 0.3}, 1e-6,
                  "Mesa control: only the material changed");
    expectRgbNear(line(p, "with_light_change_light3_diffuse", 3), {0.0, 0.0, 0.0}, 1e-6,
                  "Mesa restores the light");

    const float saved[4] = {0.1f, 0.2f, 0.3f, 1.0f};
    const float newer[4] = {0.6f, 0.5f, 0.4f, 1.0f};
    const float lightDiffuse[4] = {0.9f, 0.8f, 0.7f, 1.0f};
    for (bool changeLight : {true, false}) {
        glMaterialfv(GL_FRONT, GL_EMISSION, saved);
        glPushAttrib(GL_LIGHTING_BIT);
        if (changeLight) glLightfv(GL_LIGHT3, GL_DIFFUSE, lightDiffuse);
        glMaterialfv(GL_FRONT, GL_EMISSION, newer);
        glPopAttrib();
        float v[4] = {};
        glGetMaterialfv(GL_FRONT, GL_EMISSION, v);
        for (int c = 0; c < 4; ++c) {
            EXPECT_EQ(v[c], saved[c]) << (changeLight ? "with" : "without") << " a light change, channel " << c;
        }
        glGetLightfv(GL_LIGHT3, GL_DIFFUSE, v);
        EXPECT_EQ(v[0], 0.0f);
        EXPECT_EQ(v[3], 1.0f);
    }
    EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));
}

// spec notes §5.6: integer queries of non-color float state round to the nearest integer (glshim:
// half up).
TEST_F(MesaDeviationTest, MesaDeviation_GetLightivTruncates) {
    const Probe p = mesa::runProbe("GetLightivTruncates");
    ASSERT_FALSE(p.empty()) << "probe failed";
    const std::vector<double> mesaPosition = {1, -1, 2, 0};
    const std::vector<double> mesaDirection = {0, 2, -2};
    EXPECT_EQ(line(p, "position", 4), mesaPosition);
    EXPECT_EQ(line(p, "spot_direction", 3), mesaDirection);
    EXPECT_EQ(line(p, "spot_exponent", 1)[0], 10.0);
    EXPECT_EQ(line(p, "spot_cutoff", 1)[0], 45.0);
    EXPECT_EQ(line(p, "constant_attenuation", 1)[0], 1.0);
    EXPECT_EQ(line(p, "linear_attenuation", 1)[0], 0.0);
    EXPECT_EQ(line(p, "quadratic_attenuation", 1)[0], 2.0);

    const float position[4] = {1.7f, -1.7f, 2.5f, 0.6f};
    const float direction[3] = {-0.6f, 2.7f, -2.5f};
    glLightfv(GL_LIGHT0, GL_POSITION, position);
    glLightfv(GL_LIGHT0, GL_SPOT_DIRECTION, direction);
    glLightf(GL_LIGHT0, GL_SPOT_EXPONENT, 10.6f);
    glLightf(GL_LIGHT0, GL_SPOT_CUTOFF, 45.7f);
    glLightf(GL_LIGHT0, GL_CONSTANT_ATTENUATION, 1.6f);
    glLightf(GL_LIGHT0, GL_LINEAR_ATTENUATION, 0.5f);
    glLightf(GL_LIGHT0, GL_QUADRATIC_ATTENUATION, 2.5f);
    GLint v[4] = {};
    glGetLightiv(GL_LIGHT0, GL_POSITION, v);
    EXPECT_EQ(v[0], 2);
    EXPECT_EQ(v[1], -2);
    EXPECT_EQ(v[2], 3);
    EXPECT_EQ(v[3], 1);
    glGetLightiv(GL_LIGHT0, GL_SPOT_DIRECTION, v);
    EXPECT_EQ(v[0], -1);
    EXPECT_EQ(v[1], 3);
    EXPECT_EQ(v[2], -2);
    glGetLightiv(GL_LIGHT0, GL_SPOT_EXPONENT, v);
    EXPECT_EQ(v[0], 11);
    glGetLightiv(GL_LIGHT0, GL_SPOT_CUTOFF, v);
    EXPECT_EQ(v[0], 46);
    glGetLightiv(GL_LIGHT0, GL_CONSTANT_ATTENUATION, v);
    EXPECT_EQ(v[0], 2);
    glGetLightiv(GL_LIGHT0, GL_LINEAR_ATTENUATION, v);
    EXPECT_EQ(v[0], 1);
    glGetLightiv(GL_LIGHT0, GL_QUADRATIC_ATTENUATION, v);
    EXPECT_EQ(v[0], 3);
    EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));
}

// Every deviation the comparison excludes, and every API deviation, has a probe (and so a
// pinned test above); the oracle has no probe nobody tests.
TEST(MesaDeviations, EveryDeviationHasAProbeAndAPinnedTest) {
    std::set<std::string> names(mesa::sceneDeviationNames().begin(), mesa::sceneDeviationNames().end());
    names.insert(mesa::apiDeviationNames().begin(), mesa::apiDeviationNames().end());
    const std::vector<std::string> probes = mesa::listProbes();
    const std::set<std::string> probeSet(probes.begin(), probes.end());
    EXPECT_EQ(probeSet, names);
    const ::testing::UnitTest* ut = ::testing::UnitTest::GetInstance();
    std::set<std::string> pinned;
    for (int i = 0; i < ut->total_test_suite_count(); ++i) {
        const ::testing::TestSuite* suite = ut->GetTestSuite(i);
        for (int j = 0; j < suite->total_test_count(); ++j) {
            const std::string test = suite->GetTestInfo(j)->name();
            const std::string prefix = "MesaDeviation_";
            if (test.rfind(prefix, 0) == 0) pinned.insert(test.substr(prefix.size()));
        }
    }
    EXPECT_EQ(pinned, names);
}

}  // namespace
