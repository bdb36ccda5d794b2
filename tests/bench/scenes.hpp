// The benchmark scenes S1–S5 (issue 6), as plain data plus GL 1.x calls to set them (spec notes §1, §2.1).
// Lights are given in eye space (set under an identity modelview); vertices are lit under `modelview`.
#pragma once

#include <GL/gl.h>

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace glshim::bench {

struct BenchLight {
    float ambient[4], diffuse[4], specular[4], position[4], spotDirection[3];
    float spotExponent, spotCutoff, k0, k1, k2;
};

struct BenchScene {
    const char* name;
    const char* description;
    std::vector<BenchLight> lights;
    float matAmbient[4], matDiffuse[4], matSpecular[4], matEmission[4], shininess;
    float modelAmbient[4];
    bool localViewer, twoSide;
};

inline std::vector<BenchScene> benchScenes() {
    const BenchLight dir{{0, 0, 0, 1}, {1, 1, 1, 1}, {1, 1, 1, 1}, {0.3f, 0.5f, 1, 0}, {0, 0, -1}, 0, 180, 1, 0, 0};
    std::vector<BenchScene> s;
    BenchScene s1{"S1", "one directional, diffuse only", {dir}, {0.2f, 0.2f, 0.2f, 1}, {0.8f, 0.6f, 0.4f, 1},
                  {0, 0, 0, 1}, {0, 0, 0, 1}, 0, {0.2f, 0.2f, 0.2f, 1}, false, false};
    s.push_back(s1);
    BenchScene s2 = s1;
    s2.name = "S2";
    s2.description = "one directional with specular";
    s2.matSpecular[0] = s2.matSpecular[1] = s2.matSpecular[2] = 0.7f;
    s2.shininess = 32;
    s.push_back(s2);
    BenchScene s3 = s2;
    s3.name = "S3";
    s3.description = "one positional attenuated, specular";
    s3.lights = {{{0.1f, 0.1f, 0.1f, 1}, {1, 0.9f, 0.8f, 1}, {1, 1, 1, 1}, {1, 2, 1, 1}, {0, 0, -1}, 0, 180, 1, 0.1f, 0.02f}};
    s.push_back(s3);
    BenchScene s4 = s3;
    s4.name = "S4";
    s4.description = "eight spots, local viewer, two-sided";
    s4.lights.clear();
    for (int i = 0; i < 8; ++i) {
        const float a = static_cast<float>(i) * 0.785398f;
        s4.lights.push_back({{0.02f, 0.02f, 0.02f, 1}, {0.5f, 0.4f + 0.05f * static_cast<float>(i), 0.3f, 1}, {0.6f, 0.6f, 0.6f, 1},
                             {3 * std::cos(a), 3 * std::sin(a), 1, 1}, {-std::cos(a), -std::sin(a), -0.8f}, 8, 50, 1, 0.05f, 0.01f});
    }
    s4.localViewer = true;
    s4.twoSide = true;
    s.push_back(s4);
    BenchScene s5{"S5", "tutorial 14 (materials)",
                  {{{0, 0, 0, 1}, {1, 1, 1, 1}, {1, 1, 1, 1}, {0, 3, 2, 0}, {0, 0, -1}, 0, 180, 1, 0, 0}},
                  {0.7f, 0.7f, 0.7f, 1}, {0.1f, 0.5f, 0.8f, 1}, {1, 1, 1, 1}, {0.3f, 0.2f, 0.2f, 0}, 5,
                  {0.4f, 0.4f, 0.4f, 1}, false, false};
    s.push_back(s5);
    return s;
}

// The vertex modelview of every scene: a translation into view.
inline void benchModelview(float m[16]) {
    for (int i = 0; i < 16; ++i) m[i] = (i % 5 == 0) ? 1.0f : 0.0f;
    m[14] = -4.0f;
}

// n vertices in [-1,1]^3 (w = 1) with unit-ish normals (GL_NORMALIZE is on in every scene).
inline void benchVertices(std::size_t n, std::vector<float>& pos4, std::vector<float>& nrm3) {
    pos4.resize(n * 4);
    nrm3.resize(n * 3);
    std::uint64_t x = 0x9E3779B97F4A7C15ull;
    auto next = [&x] {
        x ^= x << 13;
        x ^= x >> 7;
        x ^= x << 17;
        return static_cast<float>(static_cast<double>(x >> 11) * 0x1.0p-53 * 2.0 - 1.0);
    };
    for (std::size_t i = 0; i < n; ++i) {
        for (int k = 0; k < 3; ++k) pos4[i * 4 + static_cast<std::size_t>(k)] = next();
        pos4[i * 4 + 3] = 1.0f;
        for (int k = 0; k < 3; ++k) nrm3[i * 3 + static_cast<std::size_t>(k)] = next();
        nrm3[i * 3 + 2] += 1.2f;  // mostly facing the viewer
    }
}

// Sets scene s with GL 1.x calls on the current context (any GL: Mesa or glshim).
inline void applyBenchScene(const BenchScene& s) {
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    for (int i = 0; i < 8; ++i) glDisable(static_cast<GLenum>(GL_LIGHT0 + i));
    for (std::size_t i = 0; i < s.lights.size(); ++i) {
        const GLenum l = static_cast<GLenum>(GL_LIGHT0 + i);
        const BenchLight& L = s.lights[i];
        glLightfv(l, GL_AMBIENT, L.ambient);
        glLightfv(l, GL_DIFFUSE, L.diffuse);
        glLightfv(l, GL_SPECULAR, L.specular);
        glLightfv(l, GL_POSITION, L.position);
        glLightfv(l, GL_SPOT_DIRECTION, L.spotDirection);
        glLightf(l, GL_SPOT_EXPONENT, L.spotExponent);
        glLightf(l, GL_SPOT_CUTOFF, L.spotCutoff);
        glLightf(l, GL_CONSTANT_ATTENUATION, L.k0);
        glLightf(l, GL_LINEAR_ATTENUATION, L.k1);
        glLightf(l, GL_QUADRATIC_ATTENUATION, L.k2);
        glEnable(l);
    }
    glMaterialfv(GL_FRONT_AND_BACK, GL_AMBIENT, s.matAmbient);
    glMaterialfv(GL_FRONT_AND_BACK, GL_DIFFUSE, s.matDiffuse);
    glMaterialfv(GL_FRONT_AND_BACK, GL_SPECULAR, s.matSpecular);
    glMaterialfv(GL_FRONT_AND_BACK, GL_EMISSION, s.matEmission);
    glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, s.shininess);
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, s.modelAmbient);
    glLightModeli(GL_LIGHT_MODEL_LOCAL_VIEWER, s.localViewer ? GL_TRUE : GL_FALSE);
    glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, s.twoSide ? GL_TRUE : GL_FALSE);
    glEnable(GL_NORMALIZE);
    glEnable(GL_LIGHTING);
    float m[16];
    benchModelview(m);
    glLoadMatrixf(m);
}

}  // namespace glshim::bench
