// Issue 18.5, one answer per input: a vertex with a non-finite per-vertex input (a position,
// normal or color component of NaN, +Inf or -Inf) gets the scalar reference's colors on every
// path and in every precision (the lanes of the SIMD kernels made something else of it: 0.213
// where the reference gives 0); and which evaluator lights a draw does not depend on stored values the lighting does
// not read (material properties color material replaces, the back material under one-sided
// lighting, a directional light's attenuation, the spot exponent of a light that is no spot).
#include <GL/gl.h>
#include <gtest/gtest.h>

#include <array>
#include <cstring>
#include <limits>
#include <string>
#include <vector>

#include "stress/stress_harness.hpp"

namespace glshim::test::stress {
namespace {

constexpr float kNaN = std::numeric_limits<float>::quiet_NaN();
constexpr float kInf = std::numeric_limits<float>::infinity();

template <typename T>
bool sameBits(T a, T b) {
    return std::memcmp(&a, &b, sizeof a) == 0;
}

// Odd vertices get one non-finite input, chosen by the seed and the vertex: which stream, which
// component, which value. Even vertices stay as the scene made them. Returns the changed vertices.
std::vector<int> poison(scene::Scene& s, std::uint32_t seed) {
    static const float kValues[3] = {kNaN, kInf, -kInf};
    std::vector<int> changed;
    for (int v = 1; v < s.vertexCount(); v += 2) {
        const std::uint32_t pick = seed * 31u + static_cast<std::uint32_t>(v) * 7u;
        const float value = kValues[pick % 3];
        const std::size_t u = static_cast<std::size_t>(v);
        // A color only where the lighting reads it (color material on a lit face): a value the
        // lighting does not read changes no answer, so it has none of its own to compare.
        const bool front = s.colorMaterialFace != GL_BACK, back = s.colorMaterialFace != GL_FRONT;
        const bool colorRead = !s.colors.empty() && s.lighting && s.colorMaterial && (front || (back && s.twoSide));
        const std::uint32_t streams = colorRead ? 3u : 2u;
        switch ((pick / 3) % streams) {
            case 0: s.positions[u * 4 + (pick / 9) % 4] = value; break;
            case 1: s.normals[u * 3 + (pick / 9) % 3] = value; break;
            default: s.colors[u * 4 + (pick / 9) % 4] = value; break;
        }
        changed.push_back(v);
    }
    return changed;
}

TEST(OneAnswer, NonFinitePerVertexInputsGetTheReferenceColorsOnEveryPath) {
    constexpr std::uint32_t kScenes = 80;
    long poisoned = 0;
    for (std::uint32_t seed = 1; seed <= kScenes; ++seed) {
        scene::Options opt;
        opt.vertices = 8;
        scene::Scene s = scene::randomScene(seed, opt);
        const std::vector<int> changed = poison(s, seed);
        Outputs want;
        ASSERT_TRUE(lightScene(s, Path::LightVertices, "reference", want)) << "scene " << seed;
        for (Path p : kPaths)
            for (const char* precision : {"exact", "fast"}) {
                Outputs got;
                ASSERT_TRUE(lightScene(s, p, precision, got)) << "scene " << seed;
                const std::size_t outputs = got.backKnown ? 4 : 2;
                // Every vertex, poisoned or not, within the precision's bound of the reference
                // (a vertex the lanes lit from a non-finite input they read is the reference's own).
                for (int v = 0; v < s.vertexCount(); ++v) {
                    const std::size_t u = static_cast<std::size_t>(v);
                    for (std::size_t o = 0; o < outputs; ++o)
                        for (std::size_t k = 0; k < 4; ++k)
                            EXPECT_NEAR(got.colors[u][o][k], want.colors[u][o][k], boundFor(precision))
                                << "scene " << seed << ", " << pathName(p) << " (" << precision << "), vertex " << v
                                << (v % 2 ? " (poisoned)" : "") << " " << kOutputNames[o] << "[" << k << "]";
                }
            }
        poisoned += static_cast<long>(changed.size());
        if (HasFailure()) break;  // one scene's report is enough to debug
    }
    EXPECT_EQ(poisoned, static_cast<long>(kScenes) * 4);
}

// glshimLightVertices of a fixed lit state with per-vertex colors, in fast precision (where the
// kernels and the reference differ most), after `change` altered a stored value.
// `reference`: the scalar reference evaluator on the same state instead.
template <typename F>
std::vector<float> lightAfter(F&& change, bool reference = false) {
    const PrecisionScope ps("fast");
    GlshimContextDesc desc{GLSHIM_BACKEND_CAPTURE, 16, 16};
    GlshimContext* ctx = glshimCreateContext(&desc);
    EXPECT_NE(ctx, nullptr);
    if (!ctx) return {};
    glshimMakeCurrent(ctx);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glEnable(GL_NORMALIZE);  // the kernels' float lanes (without it fast takes double lanes)
    const GLfloat dir[4] = {0.3f, 0.4f, 0.8f, 0.0f}, spec[4] = {0.7f, 0.6f, 0.5f, 1.0f};
    glLightfv(GL_LIGHT0, GL_POSITION, dir);
    glMaterialfv(GL_FRONT_AND_BACK, GL_SPECULAR, spec);
    glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, 37.3f);
    glColorMaterial(GL_FRONT_AND_BACK, GL_AMBIENT_AND_DIFFUSE);
    glEnable(GL_COLOR_MATERIAL);
    change();
    constexpr int n = 16;
    std::vector<float> pos, nrm, col;
    for (int i = 0; i < n; ++i) {
        const float t = static_cast<float>(i);
        pos.insert(pos.end(), {0.1f * t - 0.8f, 0.05f * t, -0.3f * t, 1.0f});
        nrm.insert(nrm.end(), {0.2f * t - 1.0f, 0.7f, 0.4f});
        col.insert(col.end(), {0.05f * t, 0.9f - 0.03f * t, 0.6f, 1.0f});
    }
    std::vector<float> out(8 * n, -7.0f);
    auto* light = reference ? &lightWithReference : &glshimLightVertices;
    EXPECT_EQ(light(n, pos.data(), nrm.data(), col.data(), out.data(), out.data() + 4 * n, nullptr, nullptr), 0u);
    glshimMakeCurrent(nullptr);
    glshimDestroyContext(ctx);
    return out;
}

TEST(OneAnswer, StoredValuesTheLightingDoesNotReadDoNotChooseTheEvaluator) {
    const std::vector<float> plain = lightAfter([] {});
    // The state's own answer differs from the reference's (else this test could not tell).
    ASSERT_NE(lightAfter([] {}, true), plain);
    const GLfloat nan4[4] = {kNaN, kNaN, kNaN, kNaN};
    struct Change {
        const char* what;
        void (*apply)(const GLfloat*);
    };
    const Change changes[] = {
        {"the front ambient and diffuse color material replaces", [](const GLfloat* v) {
             glMaterialfv(GL_FRONT, GL_AMBIENT, v);
             glMaterialfv(GL_FRONT, GL_DIFFUSE, v);
         }},
        {"the back material under one-sided lighting", [](const GLfloat* v) {
             glMaterialfv(GL_BACK, GL_SPECULAR, v);
             glMaterialfv(GL_BACK, GL_EMISSION, v);
         }},
        {"a directional light's attenuation", [](const GLfloat* v) { glLightf(GL_LIGHT0, GL_LINEAR_ATTENUATION, v[0]); }},
        {"the spot exponent and direction of a light that is no spot", [](const GLfloat* v) {
             glLightf(GL_LIGHT0, GL_SPOT_EXPONENT, v[0]);
             glLightfv(GL_LIGHT0, GL_SPOT_DIRECTION, v);
         }},
        {"a disabled light", [](const GLfloat* v) { glLightfv(GL_LIGHT3, GL_DIFFUSE, v); }},
    };
    for (const Change& c : changes) {
        const std::vector<float> got = lightAfter([&] { c.apply(nan4); });
        ASSERT_EQ(got.size(), plain.size());
        for (std::size_t i = 0; i < got.size(); ++i)
            ASSERT_TRUE(sameBits(got[i], plain[i])) << c.what << ": output " << i << " is " << got[i] << ", not "
                                                    << plain[i];
    }
    // A stored value the lighting does read still takes the reference (and stays in range).
    const std::vector<float> used = lightAfter([&] { glMaterialfv(GL_FRONT, GL_EMISSION, nan4); });
    for (float v : used) EXPECT_TRUE(v >= 0.0f && v <= 1.0f) << v;
}

}  // namespace
}  // namespace glshim::test::stress
