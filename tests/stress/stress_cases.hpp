// The numerical stress cases of issue 7: legal but extreme lighting inputs (spec notes §1.2-§1.5, §2.3, §7) and non-finite ones (spec notes §10), as Scenes.
#pragma once

#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <string>
#include <vector>

#include "common/random_scene.hpp"
#include "stress/stress_harness.hpp"

namespace glshim::test::stress {

using scene::Scene;
using V3 = std::array<double, 3>;
using V4 = std::array<double, 4>;

inline constexpr double kInf = std::numeric_limits<double>::infinity();
inline constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
inline constexpr double kFltMax = static_cast<double>(std::numeric_limits<float>::max());
inline constexpr double kDenormMin = static_cast<double>(std::numeric_limits<float>::denorm_min());
inline constexpr double kPi = 3.14159265358979323846;

namespace build {

inline void set4(float* d, double a, double b, double c, double e) {
    d[0] = static_cast<float>(a);
    d[1] = static_cast<float>(b);
    d[2] = static_cast<float>(c);
    d[3] = static_cast<float>(e);
}
inline void set3(float* d, double a, double b, double c) {
    d[0] = static_cast<float>(a);
    d[1] = static_cast<float>(b);
    d[2] = static_cast<float>(c);
}
inline void vertex(Scene& s, V4 p, V3 n) {
    for (double v : p) s.positions.push_back(static_cast<float>(v));
    for (double v : n) s.normals.push_back(static_cast<float>(v));
}
inline void vertex(Scene& s, V4 p, V3 n, V4 color) {
    vertex(s, p, n);
    for (double v : color) s.colors.push_back(static_cast<float>(v));
}
inline V3 unit(V3 a) {
    const double l = std::sqrt(a[0] * a[0] + a[1] * a[1] + a[2] * a[2]);
    return {a[0] / l, a[1] / l, a[2] / l};
}
inline V3 scaled(V3 a, double k) { return {a[0] * k, a[1] * k, a[2] * k}; }
inline void identity(float* m) {
    for (int i = 0; i < 16; ++i) m[i] = (i % 5 == 0) ? 1.0f : 0.0f;
}
inline void diagonal(float* m, double x, double y, double z, double w) {
    for (int i = 0; i < 16; ++i) m[i] = 0.0f;
    m[0] = static_cast<float>(x);
    m[5] = static_cast<float>(y);
    m[10] = static_cast<float>(z);
    m[15] = static_cast<float>(w);
}
inline void blackLight(scene::Light& L) {
    set4(L.ambient, 0, 0, 0, 1);
    set4(L.diffuse, 0, 0, 0, 1);
    set4(L.specular, 0, 0, 0, 1);
}
inline ref::Rgba grey(double g, double a = 1.0) { return {g, g, g, a}; }

// Lighting on, LIGHT0 enabled, the rest GL's initial state (spec notes §4).
inline Scene lit() {
    Scene s = scene::defaultScene();
    s.lighting = true;
    s.lights[0].enabled = true;
    return s;
}

// Every feature at once, all colors non-negative so that sums are well conditioned: a
// directional light, an attenuated positional one, a spot, local viewer, two-sided, separate
// specular, distinct front and back materials.
inline Scene rich() {
    Scene s = lit();
    scene::Light& L1 = s.lights[1];
    L1.enabled = true;
    set4(L1.ambient, 0.1, 0.1, 0.1, 1);
    set4(L1.diffuse, 0.6, 0.5, 0.4, 1);
    set4(L1.specular, 0.3, 0.3, 0.3, 1);
    set4(L1.position, 2, 3, 4, 1);
    L1.constant = 1.0f;
    L1.linear = 0.05f;
    L1.quadratic = 0.01f;
    scene::Light& L2 = s.lights[2];
    L2.enabled = true;
    set4(L2.diffuse, 0.3, 0.6, 0.2, 1);
    set4(L2.specular, 0.2, 0.2, 0.2, 1);
    set4(L2.position, 0, 0, 5, 1);
    set3(L2.spotDirection, 0, 0, -1);
    L2.spotCutoff = 40.0f;
    L2.spotExponent = 8.0f;
    set4(s.front.ambient, 0.2, 0.25, 0.3, 1);
    set4(s.front.diffuse, 0.5, 0.6, 0.7, 0.9);
    set4(s.front.specular, 0.4, 0.4, 0.4, 1);
    set4(s.front.emission, 0.05, 0, 0.02, 1);
    s.front.shininess = 20.0f;
    set4(s.back.ambient, 0.3, 0.2, 0.1, 1);
    set4(s.back.diffuse, 0.7, 0.4, 0.3, 0.6);
    set4(s.back.specular, 0.2, 0.3, 0.4, 1);
    set4(s.back.emission, 0, 0.03, 0, 1);
    s.back.shininess = 5.0f;
    set4(s.modelAmbient, 0.1, 0.1, 0.1, 1);
    s.localViewer = true;
    s.twoSide = true;
    s.separateSpecular = true;
    return s;
}

inline void addNormalFan(Scene& s, V4 p) {
    for (V3 n : {V3{0, 0, 1}, V3{0, 0, -1}, V3{0.6, 0, 0.8}, V3{-0.48, 0.6, 0.64}, V3{0, 1, 0}})
        build::vertex(s, p, n);
}

}  // namespace build

// ---- Positions up to ±1e30 and down to denormals -------------------------------------------

inline void positionCases(std::vector<Case>& out) {
    using build::vertex;
    {
        Case c{"PositionsHuge1e30", build::rich(), {}, false, {}, false};
        for (V4 p : {V4{1e30, 0, 0, 1}, V4{-1e30, 1e30, -1e30, 1}, V4{0, 0, -1e30, 1}, V4{1e30, 1e30, 1e30, 1},
                     V4{3, -1e30, 2, 1}})
            build::addNormalFan(c.scene, p);
        out.push_back(c);
    }
    {
        // Eye coordinates up to 2·FLT_MAX (outside float, inside double).
        Case c{"PositionsNearFloatMax", build::rich(), {}, false, {}, true};
        build::diagonal(c.scene.modelview, 2, 2, 2, 1);
        for (V4 p : {V4{kFltMax, 0, 0, 1}, V4{-kFltMax, kFltMax, -kFltMax, 1}, V4{0, 0, -kFltMax, 1}})
            build::addNormalFan(c.scene, p);
        out.push_back(c);
    }
    {
        // Denormal coordinates: the positional light at the origin is at a denormal distance.
        Case c{"PositionsDenormal", build::rich(), {}, false, {}, false};
        build::set4(c.scene.lights[1].position, 0, 0, 0, 1);
        for (V4 p : {V4{1e-40, 0, 0, 1}, V4{kDenormMin, kDenormMin, -kDenormMin, 1}, V4{0, -3e-39, 1e-41, 1},
                     V4{1e-44, 1e-44, 1e-44, 1}})
            build::addNormalFan(c.scene, p);
        out.push_back(c);
    }
    {
        Case c{"PositionsMixedMagnitudes", build::rich(), {}, false, {}, false};
        for (V4 p : {V4{1e30, 1e-30, 1, 1}, V4{kDenormMin, -1e20, 1e-20, 1}, V4{-2.5, 1e25, kDenormMin, 1}})
            build::addNormalFan(c.scene, p);
        out.push_back(c);
    }
}

// ---- Zero, denormal and huge normals, with and without NORMALIZE / RESCALE_NORMAL ----------

inline void normalCases(std::vector<Case>& out) {
    struct Kind {
        const char* name;
        double length;
    };
    const Kind kinds[] = {{"Zero", 0.0}, {"Denormal", 1e-40}, {"Huge", 1e30}};
    struct Mode {
        const char* name;
        bool normalize, rescale;
    };
    const Mode modes[] = {{"", false, false}, {"Normalize", true, false}, {"Rescale", false, true},
                          {"NormalizeRescale", true, true}};
    for (double shininess : {0.0, 128.0})
        for (const Kind& kind : kinds)
            for (const Mode& mode : modes) {
                // LIGHT0 along +z; material specular (0, 0.5, 0): R and B have no specular term at
                // all, G has one; the modelview scales by 2 so eye normals are n/2 (RESCALE: n).
                Scene s = build::lit();
                build::set4(s.front.specular, 0, 0.5, 0, 1);
                s.front.shininess = static_cast<float>(shininess);
                s.back = s.front;
                s.normalize = mode.normalize;
                s.rescaleNormal = mode.rescale;
                build::diagonal(s.modelview, 2, 2, 2, 1);
                const V3 dirs[] = {{0, 0, 1}, {0, 0, -1}, {0.6, 0, 0.8}, {0, 0.8, -0.6}};
                for (const V3& d : dirs) build::vertex(s, {0.5, -0.25, 1, 1}, build::scaled(d, kind.length));
                Case c{std::string("Normal") + kind.name + (mode.name[0] ? "_" : "") + mode.name + "_Shininess" +
                           std::to_string(static_cast<int>(shininess)),
                       s, {}, false, {}, false};
                if (kind.length > 1.0 && !mode.normalize) {
                    // |n| ~ 1e30 facing the light: the diffuse term alone saturates every channel;
                    // (n·ĥ)^128 overflows double, but a zero material specular makes its term
                    // exactly 0 (x·0 = 0 for every finite x), so nothing turns into NaN
                    // (spec notes §1.3, §10).
                    c.expected.push_back({0, kFrontPrimary, build::grey(1.0)});
                    c.expected.push_back({2, kFrontPrimary, build::grey(1.0)});
                    // Facing away: f = 0, no diffuse, no specular: 0.2·0.2 (scene ambient).
                    c.expected.push_back({1, kFrontPrimary, build::grey(0.04)});
                }
                out.push_back(c);
            }
}

// ---- A light exactly at the vertex ---------------------------------------------------------

inline void lightAtVertexCases(std::vector<Case>& out) {
    struct Variant {
        const char* name;
        double k0, k1, k2, cutoff, exponent;
    };
    const Variant variants[] = {
        {"K0Is2", 2, 0, 0, 180, 0},        {"AllKZero", 0, 0, 0, 180, 0},   {"K0ZeroLinearQuadratic", 0, 1, 1, 180, 0},
        {"Spot90Exp0", 2, 0, 0, 90, 0},    {"Spot90Exp5", 2, 0, 0, 90, 5},  {"Spot45", 2, 0, 0, 45, 0},
        {"Spot0", 2, 0, 0, 0, 0},
    };
    for (const Variant& v : variants) {
        Scene s = build::lit();
        s.lights[0].enabled = false;
        scene::Light& L = s.lights[1];
        L.enabled = true;
        build::set4(L.ambient, 0.5, 0.25, 0, 1);
        build::set4(L.diffuse, 1, 1, 1, 1);
        build::set4(L.specular, 1, 1, 1, 1);
        build::set4(L.position, 1, 2, 3, 1);
        build::set3(L.spotDirection, 0, 0, -1);
        L.constant = static_cast<float>(v.k0);
        L.linear = static_cast<float>(v.k1);
        L.quadratic = static_cast<float>(v.k2);
        L.spotCutoff = static_cast<float>(v.cutoff);
        L.spotExponent = static_cast<float>(v.exponent);
        build::set4(s.front.specular, 0.3, 0.3, 0.3, 1);
        s.back = s.front;
        s.twoSide = true;
        s.separateSpecular = true;
        for (V3 n : {V3{0, 0, 1}, V3{0, 0, -1}, V3{1, 0, 0}, V3{0, 0, 0}}) build::vertex(s, {1, 2, 3, 1}, n);
        // Neighbours just off the light (the next floats), lit from a defined direction.
        build::vertex(s, {1, 2, std::nextafter(3.0f, 4.0f), 1}, {0, 0, -1});
        build::vertex(s, {1, 2, std::nextafter(3.0f, 2.0f), 1}, {0, 0, 1});
        Case c{std::string("LightAtVertex_") + v.name, s, {}, false, {}, false};
        out.push_back(c);
    }
}

// ---- w ≠ 1 and tiny w, for vertices and positional lights ----------------------------------

inline void homogeneousCases(std::vector<Case>& out) {
    {
        // Five spellings of the eye point (1,2,3): the same lit color each time (spec notes §1.2).
        Case c{"VertexWNotOne", build::rich(), {}, false, {}, false};
        for (V4 p : {V4{1, 2, 3, 1}, V4{2, 4, 6, 2}, V4{-1, -2, -3, -1}, V4{1e-30, 2e-30, 3e-30, 1e-30},
                     V4{0.5, 1, 1.5, 0.5}, V4{3e-44, 6e-44, 9e-44, 3e-44}})
            build::vertex(c.scene, p, {0.48, 0.6, 0.64});
        out.push_back(c);
    }
    {
        // Tiny w pushes the vertex towards infinity (up to 7e44 for a denormal w).
        Case c{"VertexTinyW", build::rich(), {}, false, {}, true};
        for (V4 p : {V4{1, 2, 3, 1e-30}, V4{1, -2, 3, -1e-30}, V4{1, 2, 3, kDenormMin}, V4{-1, 0, 0, -kDenormMin},
                     V4{1e30, 1e30, 1e30, kDenormMin}})
            build::addNormalFan(c.scene, p);
        out.push_back(c);
    }
    {
        // Positional lights with w ≠ 1: dehomogenized at use (spec notes §10), tiny and negative w
        // too.
        Case c{"LightWNotOneAndTiny", build::rich(), {}, false, {}, true};
        build::set4(c.scene.lights[1].position, 4, 6, 8, 2);
        build::set4(c.scene.lights[2].position, 0, 0, -5, -1);  // the same point as (0,0,5,1)
        scene::Light& L3 = c.scene.lights[3];
        L3.enabled = true;
        build::set4(L3.diffuse, 0.2, 0.1, 0.3, 1);
        build::set4(L3.position, 1, 2, 3, 1e-30);  // far away: (1e30, 2e30, 3e30)
        L3.quadratic = 1e-20f;
        scene::Light& L4 = c.scene.lights[4];
        L4.enabled = true;
        build::set4(L4.diffuse, 0.1, 0.3, 0.2, 1);
        build::set4(L4.position, -1, 2, -3, -kDenormMin);  // (7e44, -1.4e45, 2.1e45)
        L4.linear = 1e-30f;
        for (V4 p : {V4{0, 0, 0, 1}, V4{1, 1, 1, 1}, V4{-3, 2, 0.5, 1}}) build::addNormalFan(c.scene, p);
        out.push_back(c);
    }
    {
        // Eye w of 2e-90 and eye xyz of 9e76: |V| ~ 8e166, so the attenuation denominator
        // k0 + k1·d + k2·d² exceeds double; its true value makes att vanish (below 1e-300) and
        // the light adds nothing. The directional light still sees the (tiny) eye normal.
        Scene s = build::lit();
        build::diagonal(s.modelview, 3e38, 3e38, 3e38, kDenormMin);
        build::set4(s.front.emission, 0.1, 0.2, 0.3, 1);
        s.back = s.front;
        scene::Light& L = s.lights[1];
        L.enabled = true;
        build::set4(L.ambient, 1, 1, 1, 1);
        build::set4(L.diffuse, 1, 1, 1, 1);
        build::set4(L.position, 0, 0, 0, 1);
        L.quadratic = 1.0f;
        build::vertex(s, {3e38, 3e38, 3e38, kDenormMin}, {0, 0, 1});
        Case c{"VertexEyeDistanceBeyondDouble", s, {}, false, {}, true};
        // Emission + scene ambient; LIGHT0's diffuse sees n_eye = (0,0,1/3e38): 0.8·3.3e-39 ≈ 0.
        c.expected.push_back({0, kFrontPrimary, {0.14, 0.24, 0.34, 1.0}});
        out.push_back(c);
    }
}

// ---- Spots: exponent 0 and 128, vertex on the axis and at the cone edge, cutoff 0/45/90/180 ---

inline void spotCases(std::vector<Case>& out) {
    for (double cutoff : {0.0, 45.0, 90.0, 180.0})
        for (double exponent : {0.0, 128.0}) {
            Scene s = build::lit();
            s.lights[0].enabled = false;
            scene::Light& L = s.lights[1];
            L.enabled = true;
            build::set4(L.ambient, 0.2, 0.2, 0.2, 1);
            build::set4(L.diffuse, 1, 1, 1, 1);
            build::set4(L.position, 0, 0, 0, 1);
            build::set3(L.spotDirection, 0, 0, -1);
            L.spotCutoff = static_cast<float>(cutoff);
            L.spotExponent = static_cast<float>(exponent);
            Case c{"Spot_Cutoff" + std::to_string(static_cast<int>(cutoff)) + "_Exponent" +
                       std::to_string(static_cast<int>(exponent)),
                   s, {}, false, {}, false};
            // Each vertex faces the light (n = unit(−V)), so n·VP = 1.
            auto at = [&](double angleDeg, double r) {
                const double a = angleDeg * kPi / 180.0;
                // Multiples of 90° exactly, so the 0° and 90° edges are hit exactly.
                const double sn = angleDeg == 90.0 ? 1.0 : (angleDeg == 180.0 ? 0.0 : std::sin(a));
                const double cs = angleDeg == 90.0 ? 0.0 : (angleDeg == 180.0 ? -1.0 : std::cos(a));
                const V3 p{r * sn, 0, -r * cs};
                build::vertex(c.scene, {p[0], p[1], p[2], 1}, build::unit({-p[0], -p[1], -p[2]}));
            };
            at(0, 2);  // 0: on the axis
            at(1, 2);  // 1: 1° off the axis
            const double edge = cutoff == 180.0 ? 90.0 : cutoff;
            at(edge, 2);  // 2: at the edge (exact only for 0 and 90)
            if (edge > 0.0) at(edge - 0.5, 2);  // inside the edge
            at(edge + 0.5, 2);                  // outside the edge
            at(180, 2);                         // behind the light
            // 0° and 90° edges are exact in float: dot = 1 = cos 0, dot = 0 = cos 90
            // (spec notes §10 cos exact).
            c.thresholdVertices = {0, 2};
            // Hand values: 0.04 + spot·(0.2·0.2 + 0.8) in the cone, 0.04 outside.
            const double full = 0.04 + 0.04 + 0.8;
            c.expected.push_back({0, kFrontPrimary, build::grey(full)});
            if (cutoff == 90.0) c.expected.push_back({2, kFrontPrimary, build::grey(exponent == 0.0 ? full : 0.04)});
            if (cutoff == 0.0) c.expected.push_back({1, kFrontPrimary, build::grey(0.04)});
            out.push_back(c);
        }
}

// ---- Shininess 0 and 128 with n·h → 1 ------------------------------------------------------

inline void shininessCases(std::vector<Case>& out) {
    for (double shininess : {0.0, 128.0})
        for (bool normalize : {false, true})
            for (bool localViewer : {false, true}) {
                Scene s = build::lit();
                build::set4(s.front.specular, 0.5, 0.5, 0.5, 1);
                s.front.shininess = static_cast<float>(shininess);
                s.back = s.front;
                s.separateSpecular = true;
                s.normalize = normalize;
                s.localViewer = localViewer;
                Case c{std::string("Shininess") + std::to_string(static_cast<int>(shininess)) + "_NdotHToOne" +
                           (normalize ? "_Normalize" : "") + (localViewer ? "_LocalViewer" : ""),
                       s, {}, false, {}, false};
                // Directional light along +z and the eye on the z axis: ĥ = (0,0,1) exactly.
                const V4 p{0, 0, -5, 1};
                for (double theta : {0.0, 1e-4, 1e-3, 1e-2, 0.5})
                    build::vertex(c.scene, p, {std::sin(theta), 0, std::cos(theta)});
                build::vertex(c.scene, p, {0, 0, 1.0000001});  // n·h just above 1 without NORMALIZE
                build::vertex(c.scene, p, {0, 0, 0.9999999});
                // n = (0,0,1): n·ĥ = 1, so the specular (secondary) is 0.5 for any shininess.
                c.expected.push_back({0, kFrontSecondary, {0.5, 0.5, 0.5, 1}});
                out.push_back(c);
            }
}

// ---- Attenuation: denominators → 0, all coefficients 0 -------------------------------------

inline void attenuationCases(std::vector<Case>& out) {
    {
        Scene s = build::lit();
        s.lights[0].enabled = false;
        scene::Light& L = s.lights[1];
        L.enabled = true;
        build::set4(L.ambient, 0.5, 0, 0.25, 1);
        build::set4(L.diffuse, 1, 0.5, 0, 1);
        build::set4(L.position, 0, 0, 3, 1);
        L.constant = L.linear = L.quadratic = 0.0f;
        build::vertex(s, {0, 0, 0, 1}, {0, 0, 1});   // facing the light
        build::vertex(s, {0, 0, 0, 1}, {0, 0, -1});  // facing away
        build::vertex(s, {0, 0, 3, 1}, {0, 0, 1});   // at the light
        Case c{"AttenuationAllCoefficientsZero", s, {}, false, {}, false};
        // att = +∞: non-zero terms saturate, 0·∞ = 0 (spec notes §10).
        c.expected.push_back({0, kFrontPrimary, {1, 1, 1, 1}});
        c.expected.push_back({1, kFrontPrimary, {1, 0.04, 1, 1}});
        c.expected.push_back({2, kFrontPrimary, {1, 0.04, 1, 1}});
        out.push_back(c);
    }
    {
        // att = 1/d with d from 0.1 down to the smallest denormal; light colors tiny enough that
        // some products stay inside (0,1).
        Scene s = build::lit();
        s.lights[0].enabled = false;
        scene::Light& L = s.lights[1];
        L.enabled = true;
        build::set4(L.ambient, 1e-20, 1e-10, 1e-40, 1);
        build::set4(L.diffuse, 1e-30, 1e-38, 0, 1);
        build::set4(L.position, 0, 0, 0, 1);
        L.constant = 0.0f;
        L.linear = 1.0f;
        for (double d : {0.1, 1e-5, 1e-10, 1e-20, 1e-30, 1e-38, 1e-42, kDenormMin})
            build::vertex(s, {0, 0, -d, 1}, {0, 0, 1});
        out.push_back(Case{"AttenuationLinearDenominatorToZero", s, {}, false, {}, false});
    }
    {
        Scene s = build::lit();
        s.lights[0].enabled = false;
        scene::Light& L = s.lights[1];
        L.enabled = true;
        build::set4(L.ambient, 0.3, 0.2, 0.1, 1);
        build::set4(L.diffuse, 0.5, 0.5, 0.5, 1);
        build::set4(L.position, 1, 1, 1, 1);
        L.constant = static_cast<float>(kDenormMin);  // att up to 7e44
        L.linear = 0.0f;
        L.quadratic = 1e-30f;
        for (double d : {1.0, 1e-10, 1e-20})
            for (V3 n : {V3{0, 0, 1}, V3{0, 0, -1}}) build::vertex(s, {1, 1, 1 + d, 1}, n);
        build::vertex(s, {1, 1, 1, 1}, {0, 0, 1});
        out.push_back(Case{"AttenuationDenormalConstant", s, {}, false, {}, false});
    }
    {
        // k0 = 0 with the quadratic term only: zero at the light, tiny next to it.
        Scene s = build::lit();
        s.lights[0].enabled = false;
        scene::Light& L = s.lights[1];
        L.enabled = true;
        build::set4(L.ambient, 0.3, 0, 0.1, 1);
        build::set4(L.diffuse, 0.5, 0.5, 0, 1);
        build::set4(L.position, 0, 0, 1, 1);
        L.constant = 0.0f;
        L.quadratic = 1.0f;
        build::vertex(s, {0, 0, 1, 1}, {0, 0, 1});
        build::vertex(s, {0, 0, 1 - 1e-7, 1}, {0, 0, 1});
        build::vertex(s, {0, 0, -1e3, 1}, {0, 0, 1});
        build::vertex(s, {0, 0, -1e20, 1}, {0, 0, 1});
        out.push_back(Case{"AttenuationQuadraticOnly", s, {}, false, {}, false});
    }
}

// ---- Colors ±1e30 ---------------------------------------------------------------------------

inline void colorCases(std::vector<Case>& out) {
    {
        Scene s = build::rich();
        build::set4(s.front.emission, 1e30, 0, 0, 1);
        build::set4(s.front.ambient, 1e30, 1e30, 0, 1);
        build::set4(s.modelAmbient, 1e-30, 0, 1e30, 1);
        build::set4(s.lights[1].diffuse, 1e30, 0, 1e-30, 1);
        build::set4(s.lights[2].specular, 0, 1e30, 1e30, 1);
        build::set4(s.front.diffuse, 1e30, 1, 1e30, 1e30);
        build::set4(s.back.diffuse, 1e-30, 0, 0, 1e30);
        build::addNormalFan(s, {0.5, 0.25, -1, 1});
        build::addNormalFan(s, {0, 0, 4, 1});
        out.push_back(Case{"ColorsHugePositive", s, {}, false, {}, false});
    }
    {
        // Huge negative terms with small positive ones: the sign decides, 0.
        Scene s = build::rich();
        build::set4(s.front.emission, -1e30, 0, -1e30, -1e30);
        build::set4(s.front.diffuse, 0.5, -1e30, 0.7, -1e30);
        build::set4(s.back.emission, -1e30, -1e30, -1e30, 1);
        build::addNormalFan(s, {0.5, 0.25, -1, 1});
        Case c{"ColorsHugeNegative", s, {}, false, {}, false};
        for (int v = 0; v < 5; ++v) {
            c.expected.push_back({v, kBackPrimary, {0, 0, 0, 0.6}});
        }
        out.push_back(c);
    }
    {
        // +1e30 emission against −1e30 light terms: ill conditioned, range only.
        Scene s = build::rich();
        build::set4(s.front.emission, 1e30, -1e30, 1e30, 1);
        build::set4(s.lights[0].diffuse, -1e30, 1e30, -2e30, 1);
        build::set4(s.lights[1].ambient, 1e30, -1e30, -1e30, 1);
        build::set4(s.front.ambient, 1, 1, 1, 1);
        build::addNormalFan(s, {0.5, 0.25, -1, 1});
        out.push_back(Case{"ColorsHugeCancelling", s, {}, true, {}, false});
    }
    {
        // FLT_MAX colors: products near 1e77 (double only), all positive.
        Scene s = build::rich();
        build::set4(s.front.ambient, kFltMax, kFltMax, 0, 1);
        build::set4(s.lights[1].ambient, kFltMax, 0, kFltMax, 1);
        build::set4(s.lights[0].specular, kFltMax, kFltMax, kFltMax, 1);
        build::set4(s.front.specular, kFltMax, 0, kFltMax, 1);
        build::addNormalFan(s, {0.5, 0.25, -1, 1});
        out.push_back(Case{"ColorsFloatMax", s, {}, false, {}, true});
    }
    {
        // Per-vertex colors of ±1e30 through color material (AMBIENT_AND_DIFFUSE).
        Scene s = build::rich();
        s.colorMaterial = true;
        for (V4 col : {V4{1e30, 0, -1e30, 1e30}, V4{-1e30, 1e30, 0.5, -1e30}, V4{1e-30, 1e30, 1e30, 0.5}})
            for (V3 n : {V3{0, 0, 1}, V3{0, 0, -1}}) build::vertex(s, {0.5, 0.25, -1, 1}, n, col);
        out.push_back(Case{"ColorMaterialHugeVertexColors", s, {}, true, {}, false});
    }
}

// ---- Singular and nearly singular modelviews ------------------------------------------------

inline void matrixCases(std::vector<Case>& out) {
    auto withFan = [](Scene s) {
        build::addNormalFan(s, {0.5, 0.25, -1, 1});
        build::addNormalFan(s, {-1, 2, 0.5, 1});
        return s;
    };
    {
        Scene s = build::rich();
        build::diagonal(s.modelview, 2, 1, 0, 1);  // a zero axis: the identity inverse (spec notes §10)
        out.push_back(Case{"ModelviewSingularZeroAxis", withFan(s), {}, false, {}, false});
    }
    {
        Scene s = build::rich();
        for (float& m : s.modelview) m = 0.0f;  // eye w = 0 everywhere: emission + scene ambient
        Case c{"ModelviewAllZero", withFan(s), {}, false, {}, false};
        // Front: 0.05 + 0.2·0.1, 0 + 0.25·0.1, 0.02 + 0.3·0.1; alpha 0.9 (d_cm.a).
        c.expected.push_back({0, kFrontPrimary, {0.07, 0.025, 0.05, 0.9}});
        out.push_back(c);
    }
    for (bool normalize : {false, true}) {
        Scene s = build::rich();
        build::diagonal(s.modelview, 1, 1, 1e-30, 1);  // inverse transpose scales n.z by 1e30
        s.normalize = normalize;
        out.push_back(Case{std::string("ModelviewNearlySingularScale1em30") + (normalize ? "_Normalize" : ""),
                           withFan(s), {}, false, {}, false});
    }
    for (bool rescale : {false, true}) {
        Scene s = build::rich();
        build::diagonal(s.modelview, 1e-40, 1e-40, 1e-40, 1);  // inverse 1e40: beyond float
        s.rescaleNormal = rescale;
        s.normalize = false;
        out.push_back(Case{std::string("ModelviewDenormalScale") + (rescale ? "_Rescale" : ""), withFan(s), {}, false,
                           {}, true});
    }
    {
        // Two nearly parallel rows: condition number ~1e7.
        Scene s = build::rich();
        const float m[16] = {1, 1, 0, 0, 2, 2, 0, 0, 3, std::nextafter(3.0f, 4.0f), 1, 0, 0, 0, 0, 1};
        for (int i = 0; i < 16; ++i) s.modelview[i] = m[i];
        s.normalize = true;
        out.push_back(Case{"ModelviewIllConditioned", withFan(s), {}, false, {}, false});
    }
    {
        Scene s = build::rich();
        build::identity(s.modelview);
        s.modelview[3] = 0.25f;  // projective bottom row: eye w varies per vertex
        s.modelview[11] = -0.5f;
        s.normalize = true;
        out.push_back(Case{"ModelviewProjective", withFan(s), {}, false, {}, false});
    }
}

// ---- NaN and Inf in every parameter and attribute -------------------------------------------
// (spec notes §10: finite results, NaN → 0, +∞ → 1)

inline std::string valueName(double v) { return std::isnan(v) ? "NaN" : (v > 0 ? "PlusInf" : "MinusInf"); }

inline void nonFiniteCases(std::vector<Case>& out) {
    // The vertices every non-finite case is lit at: a few directions around the lights.
    auto withFan = [](Scene s) {
        build::addNormalFan(s, {0.5, 0.25, -1, 1});
        build::addNormalFan(s, {0, 0, 4, 1});
        return s;
    };
    const double values[] = {kNaN, kInf, -kInf};
    // Which non-finite values GL accepts for a parameter (spec notes §5.3 ranges; NaN passes every
    // check).
    enum Accepts { kAll, kNaNOnly, kNaNAndPlusInf };
    struct Param {
        const char* name;
        Accepts accepts;
        void (*apply)(Scene&, double);
    };
    const Param params[] = {
        {"LightAmbient", kAll, [](Scene& s, double v) { s.lights[1].ambient[0] = static_cast<float>(v); }},
        {"LightDiffuse", kAll, [](Scene& s, double v) { s.lights[0].diffuse[1] = static_cast<float>(v); }},
        {"LightSpecular", kAll, [](Scene& s, double v) { s.lights[2].specular[2] = static_cast<float>(v); }},
        {"LightDiffuseAlpha", kAll, [](Scene& s, double v) { s.lights[0].diffuse[3] = static_cast<float>(v); }},
        {"LightPositionX", kAll, [](Scene& s, double v) { s.lights[1].position[0] = static_cast<float>(v); }},
        {"LightPositionW", kAll, [](Scene& s, double v) { s.lights[1].position[3] = static_cast<float>(v); }},
        {"DirectionalLightX", kAll, [](Scene& s, double v) { s.lights[0].position[0] = static_cast<float>(v); }},
        {"SpotDirection", kAll, [](Scene& s, double v) { s.lights[2].spotDirection[1] = static_cast<float>(v); }},
        {"SpotExponent", kNaNOnly, [](Scene& s, double v) { s.lights[2].spotExponent = static_cast<float>(v); }},
        {"SpotCutoff", kNaNOnly, [](Scene& s, double v) { s.lights[2].spotCutoff = static_cast<float>(v); }},
        {"ConstantAttenuation", kNaNAndPlusInf, [](Scene& s, double v) { s.lights[1].constant = static_cast<float>(v); }},
        {"LinearAttenuation", kNaNAndPlusInf, [](Scene& s, double v) { s.lights[1].linear = static_cast<float>(v); }},
        {"QuadraticAttenuation", kNaNAndPlusInf, [](Scene& s, double v) { s.lights[1].quadratic = static_cast<float>(v); }},
        {"MaterialAmbient", kAll, [](Scene& s, double v) { s.front.ambient[0] = static_cast<float>(v); }},
        {"MaterialDiffuse", kAll, [](Scene& s, double v) { s.front.diffuse[1] = static_cast<float>(v); }},
        {"MaterialDiffuseAlpha", kAll, [](Scene& s, double v) { s.front.diffuse[3] = static_cast<float>(v); }},
        {"MaterialSpecular", kAll, [](Scene& s, double v) { s.front.specular[2] = static_cast<float>(v); }},
        {"MaterialEmission", kAll, [](Scene& s, double v) { s.front.emission[0] = static_cast<float>(v); }},
        {"BackMaterialEmission", kAll, [](Scene& s, double v) { s.back.emission[1] = static_cast<float>(v); }},
        {"Shininess", kNaNOnly, [](Scene& s, double v) { s.front.shininess = static_cast<float>(v); }},
        {"ModelAmbient", kAll, [](Scene& s, double v) { s.modelAmbient[2] = static_cast<float>(v); }},
        {"DisabledLightEverything", kAll,
         [](Scene& s, double v) {
             scene::Light& L = s.lights[5];
             L.enabled = false;
             for (float* p : {L.ambient, L.diffuse, L.specular, L.position})
                 for (int k = 0; k < 4; ++k) p[k] = static_cast<float>(v);
             for (int k = 0; k < 3; ++k) L.spotDirection[k] = static_cast<float>(v);
             if (!(v < 0.0)) L.constant = L.linear = L.quadratic = static_cast<float>(v);  // −∞ is rejected
         }},
        {"CurrentColorTracked", kAll,
         [](Scene& s, double v) {
             s.colorMaterial = true;
             s.currentColor[0] = static_cast<float>(v);
         }},
        {"CurrentColorUnlit", kAll,
         [](Scene& s, double v) {
             s.lighting = false;
             s.currentColor[1] = static_cast<float>(v);
         }},
        {"CurrentSecondaryUnlit", kAll,
         [](Scene& s, double v) {
             s.lighting = false;
             s.currentSecondary[0] = static_cast<float>(v);
         }},
        {"ModelviewScale", kAll, [](Scene& s, double v) { s.modelview[0] = static_cast<float>(v); }},
        {"ModelviewTranslation", kAll, [](Scene& s, double v) { s.modelview[12] = static_cast<float>(v); }},
        {"ModelviewW", kAll, [](Scene& s, double v) { s.modelview[15] = static_cast<float>(v); }},
        {"ModelviewRescale", kAll,
         [](Scene& s, double v) {
             s.modelview[10] = static_cast<float>(v);
             s.rescaleNormal = true;
         }},
        {"LightModelview", kAll, [](Scene& s, double v) { s.lightModelview[5] = static_cast<float>(v); }},
    };
    for (const Param& p : params)
        for (double v : values) {
            if (p.accepts == kNaNOnly && !std::isnan(v)) continue;
            if (p.accepts == kNaNAndPlusInf && v < 0.0) continue;
            Scene s = build::rich();
            p.apply(s, v);
            // NaN has no value to compare with: glshim lets 0·NaN be 0 (a light that does not
            // reach the vertex contributes nothing, whatever its colors), the transcription
            // propagates it. A NaN in a disabled light, though, must change nothing at all.
            const bool rangeOnly = std::isnan(v) && std::string(p.name) != "DisabledLightEverything";
            out.push_back(
                Case{std::string("NonFinite_") + p.name + "_" + valueName(v), withFan(s), {}, rangeOnly, {}, false});
        }

    // Per-vertex attributes: a non-finite component in one vertex of an otherwise normal batch.
    struct Attribute {
        const char* name;
        int stream;  // 0 position, 1 normal, 2 color
        int component;
    };
    const Attribute attributes[] = {{"PositionX", 0, 0}, {"PositionZ", 0, 2}, {"PositionW", 0, 3},
                                    {"NormalX", 1, 0},   {"NormalZ", 1, 2},   {"ColorRed", 2, 0},
                                    {"ColorAlpha", 2, 3}};
    for (const Attribute& a : attributes)
        for (double v : values)
            for (bool normalize : {false, true}) {
                Scene s = build::rich();
                s.colorMaterial = a.stream == 2;
                s.normalize = normalize;
                for (int i = 0; i < 6; ++i) {
                    const double t = 0.4 * i;
                    build::vertex(s, {std::cos(t), std::sin(t), -1, 1}, {0.6, 0, 0.8}, {0.3, 0.6, 0.9, 0.8});
                }
                const size_t bad = 3;
                float* stream = a.stream == 0 ? &s.positions[bad * 4] : a.stream == 1 ? &s.normals[bad * 3] : &s.colors[bad * 4];
                stream[a.component] = static_cast<float>(v);
                Case c{std::string("NonFinite_Vertex") + a.name + "_" + valueName(v) + (normalize ? "_Normalize" : ""),
                       s, {}, std::isnan(v), {}, false};
                out.push_back(c);
            }
}

inline std::vector<Case> allCases() {
    std::vector<Case> cases;
    positionCases(cases);
    normalCases(cases);
    lightAtVertexCases(cases);
    homogeneousCases(cases);
    spotCases(cases);
    shininessCases(cases);
    attenuationCases(cases);
    colorCases(cases);
    matrixCases(cases);
    nonFiniteCases(cases);
    return cases;
}

}  // namespace glshim::test::stress
