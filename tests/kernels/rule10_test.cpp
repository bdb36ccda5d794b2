// Hand-built scenes for each spec notes §10 rule and the spec notes §1.3-1.8/§2.3/§3 features: library vs transcription vs a value derived by hand from the spec.
#include <GL/gl.h>
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <limits>
#include <numbers>
#include <string>
#include <vector>

#include "common/context_fixture.hpp"
#include "common/random_scene.hpp"
#include "double_reference.hpp"
#include "glshim/glshim.h"

namespace glshim::test {
namespace {

using ref::Rgba;
using scene::Scene;

constexpr double kTol = 1e-6;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
enum Output { kFrontPrimary = 0, kFrontSecondary = 1, kBackPrimary = 2, kBackSecondary = 3 };
constexpr const char* kOutputNames[4] = {"front primary", "front secondary", "back primary", "back secondary"};

void set4(float* d, double a, double b, double c, double e) {
    d[0] = static_cast<float>(a);
    d[1] = static_cast<float>(b);
    d[2] = static_cast<float>(c);
    d[3] = static_cast<float>(e);
}
void set3(float* d, double a, double b, double c) {
    d[0] = static_cast<float>(a);
    d[1] = static_cast<float>(b);
    d[2] = static_cast<float>(c);
}

void addVertex(Scene& s, double x, double y, double z, double w, double nx, double ny, double nz) {
    for (double v : {x, y, z, w}) s.positions.push_back(static_cast<float>(v));
    for (double v : {nx, ny, nz}) s.normals.push_back(static_cast<float>(v));
}

// Lighting on, LIGHT0 enabled, nothing else changed from GL's initial state.
Scene litDefault() {
    Scene s = scene::defaultScene();
    s.lighting = true;
    s.lights[0].enabled = true;
    return s;
}

// A light that contributes nothing unless a test gives it colors.
void blackMaterial(scene::Material& m) {
    set4(m.ambient, 0, 0, 0, 1);
    set4(m.diffuse, 0, 0, 0, 1);
    set4(m.specular, 0, 0, 0, 1);
    set4(m.emission, 0, 0, 0, 1);
    m.shininess = 0.0f;
}

void setMatrix(float* m, std::array<double, 16> v) {
    for (size_t i = 0; i < 16; ++i) m[i] = static_cast<float>(v[i]);
}
std::array<double, 16> scaleMatrix(double x, double y, double z) {
    return {x, 0, 0, 0, 0, y, 0, 0, 0, 0, z, 0, 0, 0, 0, 1};
}

class KernelRules : public ContextTest {
protected:
    // The library's four outputs for every vertex of the scene.
    std::vector<std::array<Rgba, 4>> library(const Scene& s) {
        scene::applyScene(s);
        EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR)) << "applyScene raised an error";
        const int n = s.vertexCount();
        std::vector<float> out[4];
        for (auto& o : out) o.assign(static_cast<size_t>(n) * 4, -7.0f);
        const unsigned rc = glshimLightVertices(n, s.positions.data(), s.normals.data(),
                                                s.colors.empty() ? nullptr : s.colors.data(), out[0].data(),
                                                out[1].data(), out[2].data(), out[3].data());
        EXPECT_EQ(rc, 0u);
        std::vector<std::array<Rgba, 4>> r(static_cast<size_t>(n));
        for (size_t v = 0; v < r.size(); ++v)
            for (size_t o = 0; o < 4; ++o)
                for (size_t c = 0; c < 4; ++c) r[v][o][c] = out[o][v * 4 + c];
        return r;
    }

    // Library and transcription must both give the hand-derived value.
    void expectColor(const Scene& s, int vertex, Output o, Rgba expected, const std::string& what) {
        const auto lib = library(s);
        const auto tr = ref::evaluate(s);
        const Rgba* got[2] = {&lib[static_cast<size_t>(vertex)][o], nullptr};
        const ref::VertexColors& t = tr[static_cast<size_t>(vertex)];
        const Rgba* trOut[4] = {&t.frontPrimary, &t.frontSecondary, &t.backPrimary, &t.backSecondary};
        got[1] = trOut[o];
        const char* who[2] = {"library", "transcription"};
        for (int k = 0; k < 2; ++k)
            for (size_t c = 0; c < 4; ++c) {
                const double g = (*got[k])[c];
                EXPECT_TRUE(std::isfinite(g)) << what << ": " << who[k] << " " << kOutputNames[o] << "[" << c << "]";
                EXPECT_NEAR(g, expected[c], kTol)
                    << what << ": " << who[k] << " " << kOutputNames[o] << "[" << c << "] of vertex " << vertex;
            }
    }

    // The library's outputs of two vertices of one scene must agree (dehomogenization tests).
    void expectSameColors(const Scene& s, int a, int b, const std::string& what) {
        const auto lib = library(s);
        const auto tr = ref::evaluate(s);
        for (size_t o = 0; o < 4; ++o)
            for (size_t c = 0; c < 4; ++c)
                EXPECT_NEAR(lib[static_cast<size_t>(a)][o][c], lib[static_cast<size_t>(b)][o][c], kTol)
                    << what << ": " << kOutputNames[o] << "[" << c << "]";
        for (int v : {a, b}) {
            const ref::VertexColors& t = tr[static_cast<size_t>(v)];
            const Rgba* trOut[4] = {&t.frontPrimary, &t.frontSecondary, &t.backPrimary, &t.backSecondary};
            for (size_t o = 0; o < 4; ++o)
                for (size_t c = 0; c < 4; ++c)
                    EXPECT_NEAR(lib[static_cast<size_t>(v)][o][c], (*trOut[o])[c], kTol)
                        << what << ": library vs transcription, vertex " << v << " " << kOutputNames[o] << "[" << c
                        << "]";
        }
    }
};

Rgba grey(double g, double a = 1.0) { return {g, g, g, a}; }
const Rgba kNoSecondary{0, 0, 0, 1};

// spec notes §1.8 worked value 1: default LIGHT0, 0.2*0.2 + 0.8 = 0.84; facing away 0.04; two-sided
// back 0.84.
TEST_F(KernelRules, WorkedValueDefaultLight0) {
    Scene s = litDefault();
    addVertex(s, 0, 0, 0, 1, 0, 0, 1);
    addVertex(s, 0, 0, 0, 1, 0, 0, -1);
    expectColor(s, 0, kFrontPrimary, grey(0.84), "n=(0,0,1)");
    expectColor(s, 1, kFrontPrimary, grey(0.04), "n=(0,0,-1)");
    expectColor(s, 1, kBackPrimary, grey(0.04), "one-sided: back equals front");
    expectColor(s, 0, kFrontSecondary, kNoSecondary, "single color: secondary 0");
    s.twoSide = true;
    expectColor(s, 1, kFrontPrimary, grey(0.04), "two-sided front");
    expectColor(s, 1, kBackPrimary, grey(0.84), "two-sided back uses -n");
    expectColor(s, 0, kBackPrimary, grey(0.04), "two-sided back of a front-lit vertex");
}

// spec notes §1.8 worked value 2: spot with attenuation.
TEST_F(KernelRules, WorkedValueSpotWithAttenuation) {
    Scene s = litDefault();
    s.lights[0].enabled = false;
    scene::Light& L = s.lights[1];
    L.enabled = true;
    set4(L.diffuse, 1, 1, 1, 1);
    set4(L.position, 0, 0, 5, 1);
    set3(L.spotDirection, 0, 0, -1);
    L.spotCutoff = 45.0f;
    L.spotExponent = 2.0f;
    L.constant = 1.0f;
    L.linear = 0.5f;
    L.quadratic = 0.25f;
    addVertex(s, 0, 0, 0, 1, 0, 0, 1);
    addVertex(s, 3, 0, 0, 1, 0, 0, 1);
    addVertex(s, 6, 0, 0, 1, 0, 0, 1);
    const double c0 = 0.04 + 0.8 / (1 + 0.5 * 5 + 0.25 * 25);
    EXPECT_NEAR(c0, 0.122051, 5e-7);
    const double d1 = std::sqrt(34.0), dot1 = 5.0 / d1;
    const double c1 = 0.04 + (1.0 / (1 + 0.5 * d1 + 0.25 * 34)) * dot1 * dot1 * 0.8 * dot1;
    EXPECT_NEAR(c1, 0.080627, 5e-7);
    expectColor(s, 0, kFrontPrimary, grey(c0), "V=(0,0,0)");
    expectColor(s, 1, kFrontPrimary, grey(c1), "V=(3,0,0)");
    expectColor(s, 2, kFrontPrimary, grey(0.04), "V=(6,0,0) outside the cone");
}

// A positional spot at the origin pointing down -z, with a visible ambient term.
Scene spotAtOrigin(double cutoff, double exponent) {
    Scene s = litDefault();
    scene::Light& L = s.lights[0];
    set4(L.position, 0, 0, 0, 1);
    set4(L.ambient, 0.5, 0.5, 0.5, 1);
    set3(L.spotDirection, 0, 0, -1);
    L.spotCutoff = static_cast<float>(cutoff);
    L.spotExponent = static_cast<float>(exponent);
    return s;
}
// In the cone with spot factor 1 and n.VP = 1: 0.2*0.2 + 0.2*0.5 + 0.8*1 (material specular is 0).
constexpr double kSpotFull = 0.04 + 0.1 + 0.8;

TEST_F(KernelRules, Rule10_SpotCutoff90VertexBehindLightGetsZero) {
    Scene s = spotAtOrigin(90, 0);
    addVertex(s, 0, 0, -2, 1, 0, 0, 1);   // in front, facing the light
    addVertex(s, 0, 0, 2, 1, 0, 0, -1);   // behind, facing the light: unclamped dot -1 < cos 90 = 0
    addVertex(s, 1, 0, 0.5, 1, -1, 0, 0);  // behind and to the side
    expectColor(s, 0, kFrontPrimary, grey(kSpotFull), "in front");
    // The literal clamped test would give 0^0 = 1 here; spec notes §10 compares the unclamped dot:
    // spot 0, so even the light's ambient term is gone.
    expectColor(s, 1, kFrontPrimary, grey(0.04), "behind the light");
    expectColor(s, 2, kFrontPrimary, grey(0.04), "behind and to the side");
}

TEST_F(KernelRules, Rule10_ConeBoundaryInclusiveAtCutoff90AndZeroPowZeroIsOne) {
    // PV = (1,0,0) is exactly perpendicular to the spot axis: dot 0 >= cos 90 = 0 (inclusive),
    // spot = 0^0 = 1 (GL 2.1 §2.1.1).
    Scene s = spotAtOrigin(90, 0);
    addVertex(s, 2, 0, 0, 1, -1, 0, 0);
    expectColor(s, 0, kFrontPrimary, grey(kSpotFull), "exponent 0");
    s = spotAtOrigin(90, 3);
    addVertex(s, 2, 0, 0, 1, -1, 0, 0);
    expectColor(s, 0, kFrontPrimary, grey(0.04), "exponent 3: 0^3 = 0");
}

TEST_F(KernelRules, Rule10_ConeBoundaryInclusiveAtCutoff0) {
    Scene s = spotAtOrigin(0, 5);
    addVertex(s, 0, 0, -3, 1, 0, 0, 1);     // dot exactly 1 >= cos 0 = 1
    addVertex(s, 0.01, 0, -3, 1, 0, 0, 1);  // dot < 1
    expectColor(s, 0, kFrontPrimary, grey(0.04 + 0.1 + 0.8 * 1.0), "on the axis");
    expectColor(s, 1, kFrontPrimary, grey(0.04), "just off the axis");
}

TEST_F(KernelRules, SpotConeBoundaryAndExponent) {
    // cutoff 60 (cos = 0.5): a vertex at 45 degrees off-axis is inside with spot = cos45^2 = 0.5.
    Scene s = spotAtOrigin(60, 2);
    addVertex(s, 3, 0, -3, 1, -1, 0, 1);  // n = unit(-1,0,1) faces the light: n.VP = 1 after NORMALIZE
    addVertex(s, 3, 0, -1, 1, -1, 0, 1);  // atan(3) = 71.6 degrees off-axis: outside
    s.normalize = true;
    expectColor(s, 0, kFrontPrimary, grey(0.04 + 0.5 * (0.1 + 0.8)), "inside at 45 degrees");
    expectColor(s, 1, kFrontPrimary, grey(0.04), "outside at 71.6 degrees");
}

TEST_F(KernelRules, SpotAppliesToDirectionalLights) {
    Scene s = litDefault();  // LIGHT0 directional along +z: PV = (0,0,-1)
    addVertex(s, 0, 0, 0, 1, 0, 0, 1);
    scene::Light& L = s.lights[0];
    L.spotCutoff = 30.0f;
    L.spotExponent = 2.0f;
    set3(L.spotDirection, 0, 0, -1);
    expectColor(s, 0, kFrontPrimary, grey(0.84), "axis: spot 1");
    set3(L.spotDirection, 1, 0, -1);  // 45 degrees > 30
    expectColor(s, 0, kFrontPrimary, grey(0.04), "outside: spot 0");
    set3(L.spotDirection, 0.5, 0, -1);  // dot 2/sqrt5 = 0.894 >= cos 30: spot 0.8
    expectColor(s, 0, kFrontPrimary, grey(0.04 + 0.8 * 0.8), "inside: spot 0.8");
}

TEST_F(KernelRules, DirectionalLightsAreNotAttenuated) {
    Scene s = litDefault();
    s.lights[0].constant = 4.0f;
    s.lights[0].linear = 3.0f;
    s.lights[0].quadratic = 2.0f;
    addVertex(s, 5, 5, -5, 1, 0, 0, 1);
    expectColor(s, 0, kFrontPrimary, grey(0.84), "k=(4,3,2) on a directional light");
}

// Shininess 0 with n.VP > 0 but n.h < 0: the spec's f_i * 0^0 = full specular.
TEST_F(KernelRules, Rule10_ShininessZeroGivesFullSpecularWhereLit) {
    Scene s = litDefault();
    blackMaterial(s.front);
    set4(s.front.specular, 0.5, 0.25, 1.0, 1);
    set4(s.front.diffuse, 0, 0, 0, 0.75);
    set4(s.modelAmbient, 0, 0, 0, 1);
    s.separateSpecular = true;
    s.normalize = true;
    scene::Light& L = s.lights[0];
    set4(L.diffuse, 0, 0, 0, 1);
    set4(L.position, 0.5, 0, -std::sqrt(0.75), 0);  // VP = (0.5, 0, -0.866): h = (0.5, 0, 0.134)
    addVertex(s, 0, 0, 0, 1, -0.2, 0, -1);  // n.VP = 0.766/|n| > 0, n.h = -0.234/|n| < 0
    addVertex(s, 0, 0, 0, 1, 1, 0, 0);      // n.VP = 0.5, n.h > 0
    addVertex(s, 0, 0, 0, 1, 0, 0, 1);      // n.VP < 0: f = 0
    const Rgba full{0.5, 0.25, 1.0, 1.0};
    expectColor(s, 0, kFrontSecondary, full, "n.h < 0");
    expectColor(s, 1, kFrontSecondary, full, "n.h > 0");
    expectColor(s, 2, kFrontSecondary, kNoSecondary, "n.VP < 0");
    expectColor(s, 0, kFrontPrimary, {0, 0, 0, 0.75}, "separate specular keeps primary free of it");
    s.separateSpecular = false;
    expectColor(s, 0, kFrontPrimary, {0.5, 0.25, 1.0, 0.75}, "single color adds it to primary");
    expectColor(s, 0, kFrontSecondary, kNoSecondary, "single color: secondary 0");
}

TEST_F(KernelRules, ShininessAndSpotExponent128AtDotOneGiveFullFactor) {
    // n = (0,0,1), VP = (0,0,1), infinite viewer: h = (0,0,2), n.h = 1 exactly, 1^128 = 1; and a
    // spot with exponent 128 seen exactly on its axis gives 1 too.
    Scene s = litDefault();
    blackMaterial(s.front);
    set4(s.front.specular, 0.25, 0.5, 0.75, 1);
    s.front.shininess = 128.0f;
    set4(s.modelAmbient, 0, 0, 0, 1);
    s.separateSpecular = true;
    scene::Light& L = s.lights[0];
    set4(L.position, 0, 0, 2, 1);
    set3(L.spotDirection, 0, 0, -1);
    L.spotCutoff = 10.0f;
    L.spotExponent = 128.0f;
    addVertex(s, 0, 0, -2, 1, 0, 0, 1);
    expectColor(s, 0, kFrontSecondary, {0.25, 0.5, 0.75, 1}, "n.h = 1, spot dot = 1");
    addVertex(s, 0, 0, -2, 1, 0.05, 0, 1);  // n tilted by 2.9 degrees: n.h^128 = cos^128
    s.normalize = true;
    const double nh = 1.0 / std::sqrt(1.0 + 0.05 * 0.05);
    const double k = std::pow(nh, 128.0);
    expectColor(s, 1, kFrontSecondary, {0.25 * k, 0.5 * k, 0.75 * k, 1}, "n.h < 1");
}

TEST_F(KernelRules, LocalViewerHalfVector) {
    Scene s = litDefault();
    blackMaterial(s.front);
    set4(s.front.specular, 1, 1, 1, 1);
    s.front.shininess = 1.0f;
    set4(s.modelAmbient, 0, 0, 0, 1);
    set4(s.lights[0].diffuse, 0, 0, 0, 1);
    s.separateSpecular = true;
    addVertex(s, 3, 0, -3, 1, 0, 0, 1);
    expectColor(s, 0, kFrontSecondary, grey(1.0), "viewer at +z infinity: h = (0,0,2)");
    s.localViewer = true;  // VP_e = unit(-3,0,3): h at 22.5 degrees from n
    expectColor(s, 0, kFrontSecondary, grey(std::cos(std::numbers::pi / 8)), "local viewer");
}

TEST_F(KernelRules, Rule10_ZeroNormalWithNormalizeStaysZero) {
    Scene s = litDefault();
    set4(s.front.specular, 1, 1, 1, 1);  // shininess 0: any f = 1 would show full specular
    set4(s.front.emission, 0.05, 0, 0, 1);
    set4(s.lights[0].ambient, 0.1, 0.2, 0.3, 1);
    s.separateSpecular = true;
    addVertex(s, 1, 2, -3, 1, 0, 0, 0);
    // Only emission, scene ambient and the light's ambient survive; f = 0.
    const Rgba want{0.05 + 0.04 + 0.02, 0.04 + 0.04, 0.04 + 0.06, 1};
    for (bool normalize : {true, false})
        for (bool rescale : {true, false}) {
            s.normalize = normalize;
            s.rescaleNormal = rescale;
            setMatrix(s.modelview, scaleMatrix(2, 3, 0.5));
            const std::string what = std::string("normalize ") + (normalize ? "on" : "off") + ", rescale " +
                                     (rescale ? "on" : "off");
            expectColor(s, 0, kFrontPrimary, want, what);
            expectColor(s, 0, kFrontSecondary, kNoSecondary, what);
        }
}

Scene lightAtVertexScene() {
    Scene s = litDefault();
    scene::Light& L = s.lights[0];
    set4(L.position, 1, 2, -3, 1);
    set4(L.ambient, 0.4, 0.4, 0.4, 1);
    L.constant = 2.0f;
    L.linear = 1.0f;
    L.quadratic = 1.0f;
    set4(s.front.specular, 1, 1, 1, 1);  // shininess 0: f would show
    s.separateSpecular = true;
    return s;
}

TEST_F(KernelRules, Rule10_LightAtVertexGivesOnlyAttenuatedAmbient) {
    Scene s = lightAtVertexScene();
    addVertex(s, 1, 2, -3, 1, 0, 0, 1);
    addVertex(s, 0.5, 1, -1.5, 0.5, 0, 0, 1);  // the same point with w = 0.5
    const Rgba want = grey(0.04 + 0.5 * 0.2 * 0.4);  // att = 1/k0 = 1/2, no diffuse, f = 0
    for (bool local : {false, true}) {
        s.localViewer = local;
        expectColor(s, 0, kFrontPrimary, want, local ? "local viewer" : "infinite viewer");
        expectColor(s, 0, kFrontSecondary, kNoSecondary, "no specular: f = 0");
        expectColor(s, 1, kFrontPrimary, want, "vertex w = 0.5");
    }
    s.twoSide = true;
    expectColor(s, 0, kBackPrimary, want, "back side: -VP is still 0");
    // Light w = 2: the same point after dehomogenization.
    set4(s.lights[0].position, 2, 4, -6, 2);
    expectColor(s, 0, kFrontPrimary, want, "light w = 2");
}

TEST_F(KernelRules, Rule10_LightAtVertexSpotUsesDotZero) {
    Scene s = lightAtVertexScene();
    addVertex(s, 1, 2, -3, 1, 0, 0, 1);
    set3(s.lights[0].spotDirection, 0, 1, 0);
    s.lights[0].spotCutoff = 90.0f;
    s.lights[0].spotExponent = 0.0f;
    expectColor(s, 0, kFrontPrimary, grey(0.04 + 0.5 * 0.2 * 0.4), "cutoff 90, exponent 0: 0 >= 0, 0^0 = 1");
    s.lights[0].spotExponent = 4.0f;
    expectColor(s, 0, kFrontPrimary, grey(0.04), "cutoff 90, exponent 4: 0^4 = 0");
    s.lights[0].spotExponent = 0.0f;
    s.lights[0].spotCutoff = 45.0f;
    expectColor(s, 0, kFrontPrimary, grey(0.04), "cutoff 45: 0 < cos 45");
}

TEST_F(KernelRules, Rule10_ZeroAttenuationDenominatorSaturatesWithoutNaN) {
    Scene s = litDefault();
    scene::Light& L = s.lights[0];
    set4(L.position, 0, 0, 5, 1);
    set4(L.ambient, 0.3, 0, 0.3, 1);
    set4(L.diffuse, 0, 0, 0, 1);
    set4(L.specular, 0, 0, 0, 1);
    L.constant = L.linear = L.quadratic = 0.0f;
    set4(s.front.ambient, 1, 1, 0, 1);
    addVertex(s, 0, 0, 0, 1, 0, 0, 1);
    // R: a_cm*a_cl = 0.3 times +Inf saturates; G, B: the products are 0 and 0*Inf = 0, so G keeps
    // a_cm*a_cs = 0.2 and B stays 0. No NaN anywhere (diffuse 0 * Inf, specular 0 * Inf).
    expectColor(s, 0, kFrontPrimary, {1.0, 0.2, 0.0, 1.0}, "k0=k1=k2=0");
    expectColor(s, 0, kFrontSecondary, kNoSecondary, "k0=k1=k2=0 secondary");
    set4(L.diffuse, 0, 0.5, 0, 1);  // a diffuse term that also saturates
    expectColor(s, 0, kFrontPrimary, {1.0, 1.0, 0.0, 1.0}, "k0=k1=k2=0, positive diffuse");
}

TEST_F(KernelRules, Rule10_ZeroConstantAttenuationAtTheVertexSaturates) {
    Scene s = lightAtVertexScene();
    s.lights[0].constant = 0.0f;  // d = 0: k0 + k1*0 + k2*0 = 0
    set4(s.lights[0].ambient, 0.4, 0, 0.4, 1);
    set4(s.front.ambient, 0.2, 0.2, 0, 1);
    addVertex(s, 1, 2, -3, 1, 0, 0, 1);
    // R: 0.08 * Inf -> 1; G: 0 * Inf = 0 -> 0.04; B: a_cm = 0 -> 0. Diffuse: VP = 0 -> 0 * Inf = 0.
    expectColor(s, 0, kFrontPrimary, {1.0, 0.04, 0.0, 1.0}, "k0 = 0 at d = 0");
    expectColor(s, 0, kFrontSecondary, kNoSecondary, "k0 = 0 at d = 0, secondary");
}

TEST_F(KernelRules, Rule10_SingularModelviewUsesIdentityInverse) {
    Scene s = litDefault();
    setMatrix(s.modelview, scaleMatrix(1, 1, 0));
    addVertex(s, 0.5, 0.5, 7, 1, 0, 0, 1);  // identity inverse: eye normal (0,0,1)
    addVertex(s, 0.5, 0.5, 7, 1, 0, 2, 0);  // eye normal (0,2,0): n.VP = 0
    for (bool rescale : {false, true}) {
        s.rescaleNormal = rescale;  // the identity's third row gives factor 1
        expectColor(s, 0, kFrontPrimary, grey(0.84), rescale ? "rescale on" : "rescale off");
        expectColor(s, 1, kFrontPrimary, grey(0.04), "perpendicular normal");
    }
}

TEST_F(KernelRules, Rule10_EyeWZeroGivesEmissionAndSceneAmbientOnly) {
    Scene s = litDefault();
    set4(s.front.emission, 0.1, 0.2, 0.3, 0.9);
    set4(s.front.ambient, 0.5, 0.5, 0.5, 0.9);
    set4(s.front.diffuse, 0.8, 0.8, 0.8, 0.25);
    set4(s.front.specular, 1, 1, 1, 1);
    set4(s.back.emission, 0.3, 0, 0, 1);
    set4(s.back.ambient, 1, 1, 1, 1);
    set4(s.back.diffuse, 0, 0, 0, 0.5);
    set4(s.lights[0].ambient, 1, 1, 1, 1);
    s.separateSpecular = true;
    s.twoSide = true;
    addVertex(s, 1, 1, 1, 0, 0, 0, 1);
    expectColor(s, 0, kFrontPrimary, {0.2, 0.3, 0.4, 0.25}, "front");
    expectColor(s, 0, kFrontSecondary, kNoSecondary, "front secondary");
    expectColor(s, 0, kBackPrimary, {0.5, 0.2, 0.2, 0.5}, "back");
    expectColor(s, 0, kBackSecondary, kNoSecondary, "back secondary");
}

TEST_F(KernelRules, Rule10_VertexWIsDehomogenized) {
    Scene s = litDefault();
    scene::Light& L = s.lights[0];
    set4(L.position, 1, 1, 1, 1);
    L.linear = 0.3f;
    set4(s.front.specular, 0.7, 0.7, 0.7, 1);
    s.front.shininess = 10.0f;
    s.localViewer = true;
    s.separateSpecular = true;
    addVertex(s, 0.5, -1, -2, 1, 0.2, 0.3, 0.9);
    addVertex(s, 1, -2, -4, 2, 0.2, 0.3, 0.9);
    addVertex(s, -1, 2, 4, -2, 0.2, 0.3, 0.9);
    expectSameColors(s, 0, 1, "w = 2");
    expectSameColors(s, 0, 2, "w = -2");
}

TEST_F(KernelRules, Rule10_PositionalLightWIsDehomogenized) {
    Scene s = litDefault();
    set4(s.front.specular, 0.7, 0.7, 0.7, 1);
    s.front.shininess = 5.0f;
    s.lights[0].linear = 0.2f;
    s.lights[0].spotCutoff = 60.0f;
    set3(s.lights[0].spotDirection, 0, -1, -4);
    s.normalize = true;
    addVertex(s, 0.5, 0, 0, 1, 0.1, 0.4, 1);
    std::vector<std::array<Rgba, 4>> first;
    for (const std::array<double, 4>& p :
         {std::array<double, 4>{0, 1, 4, 1}, {0, -2, -8, -2}, {0, 0.5, 2, 0.5}}) {
        set4(s.lights[0].position, p[0], p[1], p[2], p[3]);
        const auto lib = library(s);
        const auto tr = ref::evaluate(s);
        if (first.empty()) first = lib;
        for (size_t o = 0; o < 4; ++o)
            for (size_t c = 0; c < 4; ++c) {
                EXPECT_NEAR(lib[0][o][c], first[0][o][c], kTol) << "light w = " << p[3];
                const ref::VertexColors& t = tr[0];
                const Rgba* trOut[4] = {&t.frontPrimary, &t.frontSecondary, &t.backPrimary, &t.backSecondary};
                EXPECT_NEAR(lib[0][o][c], (*trOut[o])[c], kTol) << "library vs transcription, light w = " << p[3];
            }
    }
    EXPECT_GT(first[0][kFrontPrimary][0], 0.04 + 1e-3) << "the light must reach the vertex for this test to mean anything";
}

TEST_F(KernelRules, LightPositionUsesTheModelviewAtCallTime) {
    // LIGHT0 at (0,0,1,0) under a 90-degree rotation about y becomes (1,0,0,0) in eye space; the
    // vertex modelview (identity) must not move it again.
    Scene s = litDefault();
    setMatrix(s.lightModelview, {0, 0, -1, 0, 0, 1, 0, 0, 1, 0, 0, 0, 0, 0, 0, 1});
    addVertex(s, 0, 0, 0, 1, 1, 0, 0);
    addVertex(s, 0, 0, 0, 1, 0, 0, 1);
    expectColor(s, 0, kFrontPrimary, grey(0.84), "normal along the rotated light");
    expectColor(s, 1, kFrontPrimary, grey(0.04), "normal along the unrotated light");
}

TEST_F(KernelRules, RescaleNormalUsesThirdRowOfInverse) {
    Scene s = litDefault();
    set4(s.lights[0].position, 0.6, 0, 0.8, 0);
    addVertex(s, 0, 0, 0, 1, 0, 0, 1);
    addVertex(s, 0, 0, 0, 1, 0.1, 0, 0);
    setMatrix(s.modelview, scaleMatrix(2, 2, 2));  // eye normal = n / 2
    expectColor(s, 0, kFrontPrimary, grey(0.04 + 0.8 * 0.4), "uniform scale 2, no rescale");
    s.rescaleNormal = true;
    expectColor(s, 0, kFrontPrimary, grey(0.04 + 0.8 * 0.8), "uniform scale 2, rescale");
    setMatrix(s.modelview, scaleMatrix(1, 1, 4));  // M^-1 third row (0,0,1/4): factor 4
    expectColor(s, 0, kFrontPrimary, grey(0.04 + 0.8 * 0.8), "z scale 4: (0,0,1/4) * 4");
    expectColor(s, 1, kFrontPrimary, grey(0.04 + 0.8 * 0.24), "z scale 4: (0.1,0,0) * 4 = (0.4,0,0)");
    s.normalize = true;  // normalize after rescale
    expectColor(s, 1, kFrontPrimary, grey(0.04 + 0.8 * 0.6), "rescale then normalize");
    s.rescaleNormal = false;
    s.normalize = false;
    expectColor(s, 1, kFrontPrimary, grey(0.04 + 0.8 * 0.06), "non-unit normal used as is");
}

TEST_F(KernelRules, NormalsUseInverseTransposeUnderNonUniformScale) {
    // Plane x + y = 0 has object normal (1,1,0)/sqrt2. Under scale(2,1,1) the plane becomes
    // x/2 + y = 0, whose normal is (1,2,0)/sqrt5 (inverse transpose), not (2,1,0)/sqrt5.
    Scene s = litDefault();
    set4(s.lights[0].position, 1, 2, 0, 0);
    setMatrix(s.modelview, scaleMatrix(2, 1, 1));
    s.normalize = true;
    addVertex(s, 0, 0, 0, 1, 1, 1, 0);
    expectColor(s, 0, kFrontPrimary, grey(0.84), "n parallel to VP");
}

TEST_F(KernelRules, ColorMaterialEveryModeAndFaceTracksPerVertexColor) {
    const unsigned faces[3] = {GL_FRONT, GL_BACK, GL_FRONT_AND_BACK};
    const unsigned modes[5] = {GL_EMISSION, GL_AMBIENT, GL_DIFFUSE, GL_SPECULAR, GL_AMBIENT_AND_DIFFUSE};
    for (unsigned face : faces)
        for (unsigned mode : modes) {
            Scene s = litDefault();
            s.twoSide = true;
            s.colorMaterial = true;
            s.colorMaterialFace = face;
            s.colorMaterialMode = mode;
            scene::Light& L = s.lights[0];
            set4(L.ambient, 0.2, 0.2, 0.2, 1);
            set4(L.diffuse, 0.5, 0.5, 0.5, 1);
            set4(L.specular, 1, 1, 1, 1);
            set4(s.front.specular, 0.1, 0.1, 0.1, 1);
            set4(s.back.ambient, 0.1, 0.1, 0.1, 1);
            set4(s.back.diffuse, 0.4, 0.4, 0.4, 0.7);
            set4(s.back.emission, 0.05, 0.05, 0.05, 1);
            addVertex(s, 0, 0, 0, 1, 0, 0, 1);   // front lit (f = 1), back unlit
            addVertex(s, 0, 0, 0, 1, 0, 0, -1);  // back lit, front unlit
            s.colors = {0.3f, 0.6f, 0.9f, 0.5f, 0.9f, 0.1f, 0.2f, 0.4f};
            for (int v = 0; v < 2; ++v)
                for (int side = 0; side < 2; ++side) {
                    const scene::Material& base = side == 0 ? s.front : s.back;
                    const bool tracked = side == 0 ? face != GL_BACK : face != GL_FRONT;
                    const float* col = &s.colors[static_cast<size_t>(v) * 4];
                    Rgba em{}, am{}, di{}, sp{};
                    for (size_t c = 0; c < 4; ++c) {
                        em[c] = base.emission[c];
                        am[c] = base.ambient[c];
                        di[c] = base.diffuse[c];
                        sp[c] = base.specular[c];
                    }
                    if (tracked) {
                        const Rgba cc{col[0], col[1], col[2], col[3]};
                        if (mode == GL_EMISSION) em = cc;
                        if (mode == GL_AMBIENT || mode == GL_AMBIENT_AND_DIFFUSE) am = cc;
                        if (mode == GL_DIFFUSE || mode == GL_AMBIENT_AND_DIFFUSE) di = cc;
                        if (mode == GL_SPECULAR) sp = cc;
                    }
                    const bool lit = (v == 0) == (side == 0);  // this side's normal faces +z
                    Rgba want{};
                    for (size_t c = 0; c < 3; ++c) {
                        double x = em[c] + am[c] * 0.2 + am[c] * 0.2;
                        if (lit) x += di[c] * 0.5 + sp[c] * 1.0;  // shininess 0: f * s_cm * s_cl
                        want[c] = std::min(std::max(x, 0.0), 1.0);
                    }
                    want[3] = std::min(std::max(di[3], 0.0), 1.0);
                    expectColor(s, v, side == 0 ? kFrontPrimary : kBackPrimary, want,
                                "face " + std::to_string(face) + " mode " + std::to_string(mode) + " vertex " +
                                    std::to_string(v));
                }
        }
}

TEST_F(KernelRules, ColorMaterialWithoutColorsUsesCurrentColor) {
    Scene s = litDefault();
    s.colorMaterial = true;
    set4(s.currentColor, 0.25, 0.5, 1.0, 0.6);
    addVertex(s, 0, 0, 0, 1, 0, 0, 1);
    // AMBIENT_AND_DIFFUSE on FRONT_AND_BACK: c*a_cs + c*d_cl*(n.VP) = 0.2c + c = 1.2c, clamped;
    // alpha from the tracked diffuse.
    expectColor(s, 0, kFrontPrimary, {0.3, 0.6, 1.0, 0.6}, "current color tracked");
}

TEST_F(KernelRules, PerVertexColorsDoNotAffectLightingWithoutColorMaterial) {
    Scene s = litDefault();
    addVertex(s, 0, 0, 0, 1, 0, 0, 1);
    s.colors = {0.1f, 0.9f, 0.3f, 0.2f};
    expectColor(s, 0, kFrontPrimary, grey(0.84), "colors ignored by lighting");
}

TEST_F(KernelRules, LightingOffGivesClampedCurrentColors) {
    Scene s = scene::defaultScene();
    set4(s.currentColor, 1.5, -0.5, 0.25, 2.0);
    set4(s.currentSecondary, 0.25, 1.25, -1, 1);
    addVertex(s, 0, 0, 0, 1, 0, 0, 1);
    addVertex(s, 0, 0, 0, 1, 0, 0, 1);
    expectColor(s, 0, kFrontPrimary, {1, 0, 0.25, 1}, "current color clamped");
    expectColor(s, 0, kFrontSecondary, {0.25, 1, 0, 1}, "secondary clamped");
    expectColor(s, 0, kBackPrimary, {1, 0, 0.25, 1}, "back equals front");
    s.colors = {0.5f, 0.5f, 0.5f, 0.5f, -1.0f, 3.0f, 0.75f, -0.25f};
    expectColor(s, 0, kFrontPrimary, {0.5, 0.5, 0.5, 0.5}, "vertex color");
    expectColor(s, 1, kFrontPrimary, {0, 1, 0.75, 0}, "vertex color clamped");
    expectColor(s, 1, kFrontSecondary, {0.25, 1, 0, 1}, "secondary stays the current one");
}

TEST_F(KernelRules, AlphaIsTheSidesDiffuseAlphaClamped) {
    Scene s = litDefault();
    s.twoSide = true;
    set4(s.front.diffuse, 0.8, 0.8, 0.8, 1.5);
    set4(s.back.diffuse, 0.8, 0.8, 0.8, -0.5);
    set4(s.front.ambient, 0.2, 0.2, 0.2, 0.1);
    set4(s.front.emission, 0, 0, 0, 0.3);
    addVertex(s, 0, 0, 0, 1, 0, 0, 1);
    expectColor(s, 0, kFrontPrimary, grey(0.84, 1.0), "front alpha 1.5 -> 1");
    expectColor(s, 0, kBackPrimary, grey(0.04, 0.0), "back alpha -0.5 -> 0");
    s.separateSpecular = true;
    expectColor(s, 0, kFrontSecondary, kNoSecondary, "secondary alpha 1");
}

TEST_F(KernelRules, NegativeColorsSubtractBeforeTheFinalClamp) {
    Scene s = litDefault();
    set4(s.front.emission, -0.5, 0.5, 0, 1);
    set4(s.lights[0].diffuse, 1, -1, 0.5, 1);
    addVertex(s, 0, 0, 0, 1, 0, 0, 1);
    // The clamp applies to the sums (spec notes §1.5): 0.04 - 0.5 + 0.8 = 0.34;
    // 0.5 + 0.04 - 0.8 < 0 -> 0.
    expectColor(s, 0, kFrontPrimary, {0.34, 0.0, 0.04 + 0.4, 1}, "signed terms");
}

TEST_F(KernelRules, Rule10_NaNAndInfParametersGiveFiniteColors) {
    Scene s = litDefault();
    set4(s.lights[0].ambient, kNaN, std::numeric_limits<double>::infinity(), 0, 1);
    set4(s.front.ambient, 1, 1, 1, 1);
    addVertex(s, 0, 0, 0, 1, 0, 0, 1);
    // R: the sum is NaN -> 0; G: +Inf -> 1; B: 1*0.2 + 0 + 0.8 = 1.
    expectColor(s, 0, kFrontPrimary, {0, 1, 1, 1}, "NaN and +Inf light ambient");
    set4(s.front.ambient, 0.2, 0.2, 0.2, 1);
    set4(s.lights[0].ambient, 0, 0, 0, 1);
    set4(s.front.diffuse, 0.8, 0.8, 0.8, kNaN);
    expectColor(s, 0, kFrontPrimary, {0.84, 0.84, 0.84, 0}, "NaN diffuse alpha -> 0");
}

TEST_F(KernelRules, DisabledLightsContributeNothing) {
    Scene s = litDefault();
    s.lights[0].enabled = false;
    for (int i = 1; i < 8; ++i) {
        set4(s.lights[i].ambient, 0.25, 0.25, 0.25, 1);
        set4(s.lights[i].diffuse, 1, 1, 1, 1);
    }
    addVertex(s, 0, 0, 0, 1, 0, 0, 1);
    expectColor(s, 0, kFrontPrimary, grey(0.04), "all lights disabled");
    s.lights[7].enabled = true;
    expectColor(s, 0, kFrontPrimary, grey(0.04 + 0.05 + 0.8), "LIGHT7 enabled");
}

}  // namespace
}  // namespace glshim::test
