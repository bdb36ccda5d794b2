// Primitive assembly of every glBegin mode: decomposition, provoking vertex, edge flags, carried attributes (GL 2.1 §2.6.1–2.6.2, §2.14.7 Table 2.12).
#include <GL/gl.h>
#include <GL/glext.h>
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <tuple>

#include "geometry_helpers.hpp"

namespace glshim::test::geom {
namespace {

constexpr int kMaxVertices = 10;

// Positions that make every primitive GL forms from the first n vertices convex and
// non-degenerate, with both orientations among independent triangles and quads, and every
// vertex at a distinct place (so an output vertex names its source).
Vec4 layout(GLenum mode, int i) {
    const float fi = static_cast<float>(i);
    switch (mode) {
        case GL_TRIANGLES: {
            const int t = i / 3, k = i % 3;
            const float cx = -0.9f + 0.45f * static_cast<float>(t), cy = -0.5f + 0.1f * static_cast<float>(t);
            const bool ccw = t % 2 == 0;
            if (k == 0) return {cx, cy, 0, 1};
            if ((k == 1) == ccw) return {cx + 0.4f, cy, 0, 1};
            return {cx + 0.05f, cy + 0.4f, 0, 1};
        }
        case GL_QUADS: {
            const int q = i / 4, k = i % 4;
            const float cx = -0.9f + 0.6f * static_cast<float>(q), cy = -0.4f;
            // A trapezoid, counter-clockwise for even quads and clockwise for odd ones.
            const float xs[4] = {0.0f, 0.5f, 0.4f, 0.1f};
            const float ys[4] = {0.0f, 0.0f, 0.45f, 0.35f};
            const int kk = q % 2 == 0 ? k : (4 - k) % 4;
            return {cx + xs[kk], cy + ys[kk], 0, 1};
        }
        case GL_TRIANGLE_STRIP:
        case GL_QUAD_STRIP: {
            const int j = i / 2;
            const float x = -0.9f + 0.35f * static_cast<float>(j) + (i % 2 ? 0.05f : 0.0f);
            const float y = i % 2 ? 0.5f + 0.03f * static_cast<float>(j) : -0.5f - 0.04f * static_cast<float>(j);
            return {x, y, 0, 1};
        }
        case GL_TRIANGLE_FAN: {
            if (i == 0) return {0.0f, -0.9f, 0, 1};
            const double a = (170.0 - 18.0 * (i - 1)) * 3.14159265358979 / 180.0;
            return {static_cast<float>(std::cos(a)), static_cast<float>(-0.9 + 1.5 * std::sin(a)), 0, 1};
        }
        case GL_POLYGON: {
            const double a = i * 2.0 * 3.14159265358979 / 11.0;
            return {static_cast<float>(0.8 * std::cos(a)), static_cast<float>(0.8 * std::sin(a)), 0, 1};
        }
        default:
            return {static_cast<float>(0.7 * std::cos(0.6 * fi)), static_cast<float>(0.7 * std::sin(0.6 * fi)), 0, 1};
    }
}

// Distinct per-vertex attributes: color, secondary color, normal, texture coordinate, edge flag.
Script distinctScript(GLenum mode, int n) {
    Script s;
    for (int i = 0; i < n; ++i) {
        const float f = static_cast<float>(i);
        s.push_back(
            color(0.05f + f / 12.0f, 0.95f - f / 14.0f, static_cast<float>(i % 3) * 0.4f + 0.1f, 0.3f + f / 20.0f));
        s.push_back(secondary(f / 10.0f, 0.5f, 1.0f - f / 11.0f));
        s.push_back(normal(0.1f * f - 0.4f, 0.3f - 0.05f * f, 1.0f));
        s.push_back(texCoord(f, 2.0f * f, 0.5f * f, 1.0f + f));
        s.push_back(edgeFlag(i % 3 != 1));
        const Vec4 p = layout(mode, i);
        s.push_back(vertex(p[0], p[1], p[2], p[3]));
    }
    return s;
}

// mode, flat shading, lighting (two-sided, color material) on.
using Param = std::tuple<GLenum, bool, bool>;

class AssemblyTest : public CaptureTest, public ::testing::WithParamInterface<Param> {};

TEST_P(AssemblyTest, DecompositionProvokingVertexAndFacesFollowTheSpec) {
    const auto [mode, flat, lit] = GetParam();
    onBoth([flat = flat, lit = lit] {
        glShadeModel(flat ? GL_FLAT : GL_SMOOTH);
        if (lit) {
            glEnable(GL_LIGHTING);
            glEnable(GL_LIGHT0);
            glEnable(GL_COLOR_MATERIAL);
            glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_TRUE);
            glLightModeli(GL_LIGHT_MODEL_COLOR_CONTROL, GL_SEPARATE_SPECULAR_COLOR);
            const float spec[4] = {0.6f, 0.5f, 0.4f, 1.0f};
            glMaterialfv(GL_FRONT_AND_BACK, GL_SPECULAR, spec);
            glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, 5.0f);
            const float backEmission[4] = {0.0f, 0.0f, 0.3f, 1.0f};
            glMaterialfv(GL_BACK, GL_EMISSION, backEmission);
        }
    });
    for (int n = 0; n <= kMaxVertices; ++n) {
        SCOPED_TRACE("n = " + std::to_string(n));
        const Script s = distinctScript(mode, n);
        glshimResetStats(cap_);
        drawScript(mode, s);
        EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));
        const std::vector<Prim> got = prims();
        std::vector<LitRef> want;
        onRef([&] { want = evaluate(s); });
        AssemblyCheck check;
        check.mode = mode;
        check.flat = flat;
        EXPECT_TRUE(checkAssembly(got, want, check));

        std::size_t expectedPrims = 0;
        for (const GlPrim& gp : glPrimitives(mode, n)) expectedPrims += gp.idx.size() >= 3 ? gp.idx.size() - 2 : 1;
        const GlshimStats st = stats(cap_);
        EXPECT_EQ(st.primitives, expectedPrims);
        EXPECT_EQ(st.vertices_submitted, static_cast<unsigned long long>(n));
        EXPECT_EQ(st.draws, 1u);
        // Each vertex goes through the evaluator once, however many primitives share it.
        if (lit) {
            EXPECT_EQ(st.vertices_lit, static_cast<unsigned long long>(n));
        }
    }
}

std::string paramName(const ::testing::TestParamInfo<Param>& info) {
    return std::string(modeName(std::get<0>(info.param))) + (std::get<1>(info.param) ? "_Flat" : "_Smooth") +
           (std::get<2>(info.param) ? "_LitTwoSided" : "_Unlit");
}

INSTANTIATE_TEST_SUITE_P(AllModes, AssemblyTest,
                         ::testing::Combine(::testing::ValuesIn(kAllModes), ::testing::Bool(), ::testing::Bool()),
                         paramName);

// Hand-derived spot checks of Table 2.12 with unlit colors (vertex k has red = k/10).
class ProvokingVertexTest : public CaptureTest {
protected:
    void draw(GLenum mode, int n) {
        glShadeModel(GL_FLAT);
        glBegin(mode);
        for (int i = 0; i < n; ++i) {
            glColor3f(static_cast<float>(i) / 10.0f, 0.0f, 0.0f);
            const Vec4 p = layout(mode, i);
            glVertex2f(p[0], p[1]);
        }
        glEnd();
    }
    static float red(int k) { return static_cast<float>(k) / 10.0f; }
};

TEST_F(ProvokingVertexTest, PolygonTakesItsFirstVertex) {
    draw(GL_POLYGON, 6);
    const auto got = prims();
    ASSERT_EQ(got.size(), 4u);
    for (const Prim& p : got)
        for (const Vtx& v : p.v) EXPECT_FLOAT_EQ(v.color[0], red(0));
}

TEST_F(ProvokingVertexTest, LineLoopClosingSegmentTakesTheFirstVertex) {
    draw(GL_LINE_LOOP, 4);
    const auto got = prims();
    ASSERT_EQ(got.size(), 4u);
    const float want[4] = {red(1), red(2), red(3), red(0)};
    for (std::size_t s = 0; s < 4; ++s)
        for (const Vtx& v : got[s].v) EXPECT_FLOAT_EQ(v.color[0], want[s]) << "segment " << s;
}

TEST_F(ProvokingVertexTest, QuadsTakeTheFourthVertexAndQuadStripsVertex2iPlus2) {
    draw(GL_QUADS, 8);
    auto got = prims();
    ASSERT_EQ(got.size(), 4u);
    for (std::size_t t = 0; t < 4; ++t)
        for (const Vtx& v : got[t].v) EXPECT_FLOAT_EQ(v.color[0], red(t < 2 ? 3 : 7));
    draw(GL_QUAD_STRIP, 6);
    got = prims();
    ASSERT_EQ(got.size(), 4u);
    for (std::size_t t = 0; t < 4; ++t)
        for (const Vtx& v : got[t].v) EXPECT_FLOAT_EQ(v.color[0], red(t < 2 ? 3 : 5));
}

TEST_F(ProvokingVertexTest, StripsAndFansTakeVertexIPlus2LinesTheSecondEndpoint) {
    draw(GL_TRIANGLE_STRIP, 5);
    auto got = prims();
    ASSERT_EQ(got.size(), 3u);
    for (std::size_t t = 0; t < 3; ++t)
        for (const Vtx& v : got[t].v) EXPECT_FLOAT_EQ(v.color[0], red(static_cast<int>(t) + 2));
    draw(GL_TRIANGLE_FAN, 5);
    got = prims();
    ASSERT_EQ(got.size(), 3u);
    for (std::size_t t = 0; t < 3; ++t)
        for (const Vtx& v : got[t].v) EXPECT_FLOAT_EQ(v.color[0], red(static_cast<int>(t) + 2));
    draw(GL_LINES, 5);  // the fifth vertex is left over
    got = prims();
    ASSERT_EQ(got.size(), 2u);
    for (const Vtx& v : got[0].v) EXPECT_FLOAT_EQ(v.color[0], red(1));
    for (const Vtx& v : got[1].v) EXPECT_FLOAT_EQ(v.color[0], red(3));
}

TEST_F(ProvokingVertexTest, SmoothShadingKeepsEachVertexColor) {
    glShadeModel(GL_SMOOTH);
    glBegin(GL_TRIANGLES);
    glColor3f(1, 0, 0);
    glVertex2f(0, 0);
    glColor3f(0, 1, 0);
    glVertex2f(1, 0);
    glColor3f(0, 0, 1);
    glVertex2f(0, 1);
    glEnd();
    const auto got = prims();
    ASSERT_EQ(got.size(), 1u);
    for (const Vtx& v : got[0].v) {
        const Vec4 want = v.pos[0] == 1.0f ? Vec4{0, 1, 0, 1} : v.pos[1] == 1.0f ? Vec4{0, 0, 1, 1} : Vec4{1, 0, 0, 1};
        EXPECT_EQ(v.color, want) << str(v.pos);
    }
}

TEST_F(ProvokingVertexTest, FlatShadingCarriesTheProvokingSecondaryColorToo) {
    glShadeModel(GL_FLAT);
    glBegin(GL_TRIANGLES);
    glSecondaryColor3f(0.1f, 0.2f, 0.3f);
    glVertex2f(0, 0);
    glSecondaryColor3f(0.4f, 0.5f, 0.6f);
    glVertex2f(1, 0);
    glSecondaryColor3f(0.7f, 0.8f, 0.9f);
    glVertex2f(0, 1);
    glEnd();
    const auto got = prims();
    ASSERT_EQ(got.size(), 1u);
    for (const Vtx& v : got[0].v) EXPECT_EQ(v.secondary, (Vec4{0.7f, 0.8f, 0.9f, 1.0f}));
}

TEST_F(ProvokingVertexTest, EmptyAndIncompleteBlocksEmitNothingAndRaiseNoError) {
    for (GLenum mode : kAllModes) {
        const int tooFew = mode == GL_POINTS                                                     ? 0
                           : (mode == GL_LINES || mode == GL_LINE_STRIP || mode == GL_LINE_LOOP) ? 1
                           : (mode == GL_QUADS || mode == GL_QUAD_STRIP)                         ? 3
                                                                                                 : 2;
        draw(mode, tooFew);
        EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR)) << modeName(mode);
        EXPECT_TRUE(prims().empty()) << modeName(mode);
    }
}

}  // namespace
}  // namespace glshim::test::geom
