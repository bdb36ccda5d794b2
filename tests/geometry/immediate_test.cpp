// Immediate mode: every glVertex form, attributes and glMaterial between Begin and End applying from the next vertex on, bulk lighting (GL 2.1 §2.6–2.7, §2.14.2–2.14.3, §2.14.6).
#include <GL/gl.h>
#include <GL/glext.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <functional>
#include <string>
#include <vector>

#include "geometry_helpers.hpp"

namespace glshim::test::geom {
namespace {

using ImmediateTest = CaptureTest;

const GLenum kNoError = GL_NO_ERROR;

TEST_F(ImmediateTest, EveryVertexFormSpecifiesItsPosition) {
    const GLshort s2[2] = {3, -4}, s3[3] = {5, 6, -7}, s4[4] = {8, 9, 10, 2};
    const GLint i2[2] = {-11, 12}, i3[3] = {13, -14, 15}, i4[4] = {16, 17, -18, 3};
    const GLfloat f2[2] = {0.5f, -1.25f}, f3[3] = {2.5f, 3.75f, -4.5f}, f4[4] = {5.5f, 6.5f, 7.5f, 0.5f};
    const GLdouble d2[2] = {-0.125, 8.0}, d3[3] = {9.5, -10.25, 11.0}, d4[4] = {12.0, 13.5, -14.0, 4.0};
    struct Case {
        std::function<void()> call;
        Vec4 want;
    };
    const std::vector<Case> cases = {
        {[] { glVertex2s(1, 2); }, {1, 2, 0, 1}},
        {[] { glVertex3s(1, 2, 3); }, {1, 2, 3, 1}},
        {[] { glVertex4s(1, 2, 3, 4); }, {1, 2, 3, 4}},
        {[&] { glVertex2sv(s2); }, {3, -4, 0, 1}},
        {[&] { glVertex3sv(s3); }, {5, 6, -7, 1}},
        {[&] { glVertex4sv(s4); }, {8, 9, 10, 2}},
        {[] { glVertex2i(-1, 20); }, {-1, 20, 0, 1}},
        {[] { glVertex3i(4, 5, -6); }, {4, 5, -6, 1}},
        {[] { glVertex4i(7, 8, 9, -1); }, {7, 8, 9, -1}},
        {[&] { glVertex2iv(i2); }, {-11, 12, 0, 1}},
        {[&] { glVertex3iv(i3); }, {13, -14, 15, 1}},
        {[&] { glVertex4iv(i4); }, {16, 17, -18, 3}},
        {[] { glVertex2f(0.25f, -0.75f); }, {0.25f, -0.75f, 0, 1}},
        {[] { glVertex3f(1.5f, 2.5f, 3.5f); }, {1.5f, 2.5f, 3.5f, 1}},
        {[] { glVertex4f(-1.5f, -2.5f, -3.5f, 2.0f); }, {-1.5f, -2.5f, -3.5f, 2.0f}},
        {[&] { glVertex2fv(f2); }, {0.5f, -1.25f, 0, 1}},
        {[&] { glVertex3fv(f3); }, {2.5f, 3.75f, -4.5f, 1}},
        {[&] { glVertex4fv(f4); }, {5.5f, 6.5f, 7.5f, 0.5f}},
        {[] { glVertex2d(0.375, 0.625); }, {0.375f, 0.625f, 0, 1}},
        {[] { glVertex3d(-0.5, 1.0, 1.5); }, {-0.5f, 1.0f, 1.5f, 1}},
        {[] { glVertex4d(2.0, 3.0, 4.0, 5.0); }, {2, 3, 4, 5}},
        {[&] { glVertex2dv(d2); }, {-0.125f, 8.0f, 0, 1}},
        {[&] { glVertex3dv(d3); }, {9.5f, -10.25f, 11.0f, 1}},
        {[&] { glVertex4dv(d4); }, {12.0f, 13.5f, -14.0f, 4.0f}},
    };
    glBegin(GL_POINTS);
    for (const Case& c : cases) c.call();
    glEnd();
    EXPECT_EQ(glGetError(), kNoError);
    const auto got = prims();
    ASSERT_EQ(got.size(), cases.size());
    for (std::size_t i = 0; i < cases.size(); ++i) EXPECT_EQ(got[i].v[0].pos, cases[i].want) << "form " << i;
}

TEST_F(ImmediateTest, EveryTexCoordFormIsCarriedToItsVertex) {
    const GLshort s[4] = {1, 2, 3, 4};
    const GLint iv[4] = {-5, 6, -7, 8};
    const GLfloat f[4] = {0.5f, 0.25f, 0.125f, 2.0f};
    const GLdouble d[4] = {-1.5, 2.5, -3.5, 4.5};
    struct Case {
        std::function<void()> call;
        Vec4 want;
    };
    const std::vector<Case> cases = {
        {[] { glTexCoord1s(9); }, {9, 0, 0, 1}},
        {[] { glTexCoord2s(9, 8); }, {9, 8, 0, 1}},
        {[] { glTexCoord3s(9, 8, 7); }, {9, 8, 7, 1}},
        {[] { glTexCoord4s(9, 8, 7, 6); }, {9, 8, 7, 6}},
        {[&] { glTexCoord1sv(s); }, {1, 0, 0, 1}},
        {[&] { glTexCoord2sv(s); }, {1, 2, 0, 1}},
        {[&] { glTexCoord3sv(s); }, {1, 2, 3, 1}},
        {[&] { glTexCoord4sv(s); }, {1, 2, 3, 4}},
        {[] { glTexCoord1i(-3); }, {-3, 0, 0, 1}},
        {[] { glTexCoord2i(-3, 4); }, {-3, 4, 0, 1}},
        {[] { glTexCoord3i(-3, 4, 5); }, {-3, 4, 5, 1}},
        {[] { glTexCoord4i(-3, 4, 5, 6); }, {-3, 4, 5, 6}},
        {[&] { glTexCoord1iv(iv); }, {-5, 0, 0, 1}},
        {[&] { glTexCoord2iv(iv); }, {-5, 6, 0, 1}},
        {[&] { glTexCoord3iv(iv); }, {-5, 6, -7, 1}},
        {[&] { glTexCoord4iv(iv); }, {-5, 6, -7, 8}},
        {[] { glTexCoord1f(0.75f); }, {0.75f, 0, 0, 1}},
        {[] { glTexCoord2f(0.75f, 0.5f); }, {0.75f, 0.5f, 0, 1}},
        {[] { glTexCoord3f(0.75f, 0.5f, 0.25f); }, {0.75f, 0.5f, 0.25f, 1}},
        {[] { glTexCoord4f(0.75f, 0.5f, 0.25f, 3.0f); }, {0.75f, 0.5f, 0.25f, 3.0f}},
        {[&] { glTexCoord1fv(f); }, {0.5f, 0, 0, 1}},
        {[&] { glTexCoord2fv(f); }, {0.5f, 0.25f, 0, 1}},
        {[&] { glTexCoord3fv(f); }, {0.5f, 0.25f, 0.125f, 1}},
        {[&] { glTexCoord4fv(f); }, {0.5f, 0.25f, 0.125f, 2.0f}},
        {[] { glTexCoord1d(1.25); }, {1.25f, 0, 0, 1}},
        {[] { glTexCoord2d(1.25, -2.0); }, {1.25f, -2.0f, 0, 1}},
        {[] { glTexCoord3d(1.25, -2.0, 3.0); }, {1.25f, -2.0f, 3.0f, 1}},
        {[] { glTexCoord4d(1.25, -2.0, 3.0, -4.0); }, {1.25f, -2.0f, 3.0f, -4.0f}},
        {[&] { glTexCoord1dv(d); }, {-1.5f, 0, 0, 1}},
        {[&] { glTexCoord2dv(d); }, {-1.5f, 2.5f, 0, 1}},
        {[&] { glTexCoord3dv(d); }, {-1.5f, 2.5f, -3.5f, 1}},
        {[&] { glTexCoord4dv(d); }, {-1.5f, 2.5f, -3.5f, 4.5f}},
    };
    glBegin(GL_POINTS);
    for (std::size_t i = 0; i < cases.size(); ++i) {
        cases[i].call();
        glVertex2f(static_cast<float>(i), 0.0f);
    }
    glEnd();
    EXPECT_EQ(glGetError(), kNoError);
    const auto got = prims();
    ASSERT_EQ(got.size(), cases.size());
    for (std::size_t i = 0; i < cases.size(); ++i) EXPECT_EQ(got[i].v[0].tex, cases[i].want) << "form " << i;
    float cur[4];
    glGetFloatv(GL_CURRENT_TEXTURE_COORDS, cur);
    EXPECT_EQ((Vec4{cur[0], cur[1], cur[2], cur[3]}), cases.back().want);
}

TEST_F(ImmediateTest, EdgeFlagsAreCarriedToTheEdgesTheyStart) {
    const GLboolean no = GL_FALSE, yes = GL_TRUE;
    glBegin(GL_TRIANGLES);
    glEdgeFlag(GL_FALSE);
    glVertex2f(0, 0);
    glEdgeFlagv(&yes);
    glVertex2f(1, 0);
    glEdgeFlagv(&no);
    glVertex2f(0, 1);
    glEdgeFlag(GL_TRUE);
    glVertex2f(2, 0);
    glVertex2f(3, 0);
    glVertex2f(2, 1);
    glEnd();
    EXPECT_EQ(glGetError(), kNoError);
    const auto got = prims();
    ASSERT_EQ(got.size(), 2u);
    for (const Vtx& v : got[0].v) EXPECT_EQ(v.edge, v.pos[0] == 1.0f) << str(v.pos);
    for (const Vtx& v : got[1].v) EXPECT_TRUE(v.edge) << str(v.pos);
    GLboolean flag = GL_FALSE;
    glGetBooleanv(GL_EDGE_FLAG, &flag);
    EXPECT_EQ(flag, GL_TRUE);
}

void setupLights() {
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glEnable(GL_LIGHT1);
    const float pos1[4] = {1.0f, 2.0f, 3.0f, 1.0f};
    const float diff1[4] = {0.3f, 0.5f, 0.2f, 1.0f};
    const float spec1[4] = {0.9f, 0.8f, 0.7f, 1.0f};
    const float amb1[4] = {0.1f, 0.05f, 0.2f, 1.0f};
    glLightfv(GL_LIGHT1, GL_POSITION, pos1);
    glLightfv(GL_LIGHT1, GL_DIFFUSE, diff1);
    glLightfv(GL_LIGHT1, GL_SPECULAR, spec1);
    glLightfv(GL_LIGHT1, GL_AMBIENT, amb1);
    glLightf(GL_LIGHT1, GL_LINEAR_ATTENUATION, 0.2f);
    glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_TRUE);
    glLightModeli(GL_LIGHT_MODEL_COLOR_CONTROL, GL_SEPARATE_SPECULAR_COLOR);
    glLightModeli(GL_LIGHT_MODEL_LOCAL_VIEWER, GL_TRUE);
    const float spec[4] = {0.5f, 0.5f, 0.5f, 1.0f};
    glMaterialfv(GL_FRONT_AND_BACK, GL_SPECULAR, spec);
    glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, 12.0f);
}

// Triangles of both orientations; drawn once per glFrontFace mode, every vertex shows both
// of its sides.
Vec4 triangleCorner(int i) {
    const int t = i / 3, k = i % 3;
    const float x = -0.9f + 0.3f * static_cast<float>(t % 6), y = -0.8f + 0.5f * static_cast<float>(t / 6);
    const bool ccw = t % 2 == 0;
    if (k == 0) return {x, y, 0.1f * static_cast<float>(t), 1};
    if ((k == 1) == ccw) return {x + 0.25f, y, 0.0f, 1};
    return {x, y + 0.3f, -0.1f, 1};
}

// Draws scripts as independent smooth triangles under both glFrontFace modes and checks every
// vertex's lit colors against the reference evaluator fed the same commands.
class LitTrianglesTest : public CaptureTest {
protected:
    void expectPerVertexLighting(const Script& s, const std::function<void()>& resetState) {
        for (GLenum ff : {GL_CCW, GL_CW}) {
            onBoth([&] {
                resetState();
                glFrontFace(ff);
            });
            drawScript(GL_TRIANGLES, s);
            EXPECT_EQ(glGetError(), kNoError);
            std::vector<LitRef> want;
            onRef([&] { want = evaluate(s); });
            AssemblyCheck check;
            check.mode = GL_TRIANGLES;
            check.frontFace = ff;
            EXPECT_TRUE(checkAssembly(prims(), want, check)) << (ff == GL_CCW ? "CCW" : "CW");
        }
    }
};

struct MaterialCase {
    GLenum face;
    GLenum pname;
};

class MaterialPerVertexTest : public LitTrianglesTest, public ::testing::WithParamInterface<MaterialCase> {};

TEST_P(MaterialPerVertexTest, GlMaterialBetweenVerticesAppliesFromTheNextVertexOn) {
    const MaterialCase mc = GetParam();
    Script s;
    for (int i = 0; i < 18; ++i) {
        const float f = static_cast<float>(i);
        // Some vertices change nothing: they keep the value set for the vertex before.
        if (i % 4 != 3) {
            const Vec4 v = mc.pname == GL_SHININESS
                               ? Vec4{f * 7.0f, 0, 0, 0}
                               : Vec4{0.9f - f / 20.0f, f / 18.0f, static_cast<float>(i % 3) * 0.45f, 0.2f + f / 25.0f};
            s.push_back(material(mc.face, mc.pname, v));
        }
        s.push_back(normal(0.3f - 0.05f * f, 0.1f * static_cast<float>(i % 5) - 0.2f, 1.0f));
        const Vec4 p = triangleCorner(i);
        s.push_back(vertex(p[0], p[1], p[2], p[3]));
    }
    expectPerVertexLighting(s, [] {
        setupLights();
        const float d[4] = {0.8f, 0.8f, 0.8f, 1.0f};
        const float a[4] = {0.2f, 0.2f, 0.2f, 1.0f};
        const float z[4] = {0.0f, 0.0f, 0.0f, 1.0f};
        glMaterialfv(GL_FRONT_AND_BACK, GL_DIFFUSE, d);
        glMaterialfv(GL_FRONT_AND_BACK, GL_AMBIENT, a);
        glMaterialfv(GL_FRONT_AND_BACK, GL_EMISSION, z);
    });
    // Materials are lighting state: after glEnd they hold the last value set inside.
    if (mc.pname != GL_SHININESS) {
        float got[4], want[4];
        const GLenum query = mc.pname == GL_AMBIENT_AND_DIFFUSE ? GL_DIFFUSE : mc.pname;
        const GLenum qface = mc.face == GL_BACK ? GL_BACK : GL_FRONT;
        glGetMaterialfv(qface, query, got);
        onRef([&] { glGetMaterialfv(qface, query, want); });
        for (int k = 0; k < 4; ++k) EXPECT_EQ(got[k], want[k]);
    }
}

std::string materialName(const ::testing::TestParamInfo<MaterialCase>& info) {
    const auto f = info.param.face == GL_FRONT ? "Front" : info.param.face == GL_BACK ? "Back" : "FrontAndBack";
    const char* p = "";
    switch (info.param.pname) {
        case GL_AMBIENT: p = "Ambient"; break;
        case GL_DIFFUSE: p = "Diffuse"; break;
        case GL_SPECULAR: p = "Specular"; break;
        case GL_EMISSION: p = "Emission"; break;
        case GL_AMBIENT_AND_DIFFUSE: p = "AmbientAndDiffuse"; break;
        default: p = "Shininess"; break;
    }
    return std::string(f) + "_" + p;
}

std::vector<MaterialCase> materialCases() {
    std::vector<MaterialCase> v;
    for (GLenum face : {GL_FRONT, GL_BACK, GL_FRONT_AND_BACK})
        for (GLenum pname : {GL_AMBIENT, GL_DIFFUSE, GL_SPECULAR, GL_EMISSION, GL_AMBIENT_AND_DIFFUSE, GL_SHININESS})
            v.push_back({face, pname});
    return v;
}

INSTANTIATE_TEST_SUITE_P(FacesAndProperties, MaterialPerVertexTest, ::testing::ValuesIn(materialCases()), materialName);

// The scalar and integer glMaterial forms are legal between Begin and End too.
TEST_F(ImmediateTest, EveryGlMaterialFormAppliesPerVertex) {
    onBoth(setupLights);
    const GLint ambient[4] = {0x40000000, 0x10000000, 0x7fffffff, 0x7fffffff};
    const GLfloat diffuse[4] = {0.1f, 0.9f, 0.3f, 0.6f};
    const std::vector<std::function<void()>> changes = {
        [] { glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, 90.0f); },
        [] { glMateriali(GL_FRONT, GL_SHININESS, 3); },
        [&] { glMaterialiv(GL_FRONT_AND_BACK, GL_AMBIENT, ambient); },
        [&] { glMaterialfv(GL_FRONT, GL_DIFFUSE, diffuse); },
    };
    glBegin(GL_POINTS);
    for (std::size_t i = 0; i < changes.size(); ++i) {
        changes[i]();
        glNormal3f(0.2f, 0.3f, 1.0f);
        glVertex3f(static_cast<float>(i) * 0.2f, 0.1f, 0.0f);
    }
    glEnd();
    EXPECT_EQ(glGetError(), kNoError);
    const auto got = prims();
    ASSERT_EQ(got.size(), changes.size());
    onRef([&] {
        glNormal3f(0.2f, 0.3f, 1.0f);
        for (std::size_t i = 0; i < changes.size(); ++i) {
            changes[i]();
            const LitRef r = lightCurrent({static_cast<float>(i) * 0.2f, 0.1f, 0.0f, 1.0f});
            EXPECT_TRUE(near4(got[i].v[0].color, r.fp, 1e-5f))
                << i << ": " << str(got[i].v[0].color) << " vs " << str(r.fp);
            EXPECT_TRUE(near4(got[i].v[0].secondary, r.fs, 1e-5f)) << i;
        }
    });
    // The four results differ: each change reached its own vertex.
    for (std::size_t i = 1; i < got.size(); ++i)
        EXPECT_FALSE(near4(got[i].v[0].color, got[i - 1].v[0].color, 1e-4f) &&
                     near4(got[i].v[0].secondary, got[i - 1].v[0].secondary, 1e-4f))
            << i;
}

// Longer than any lighting batch: the evaluator's batching never merges material values.
TEST_F(ImmediateTest, PerVertexMaterialIsNeverCollapsedAcrossBatches) {
    onBoth([] {
        glEnable(GL_LIGHTING);
        glEnable(GL_LIGHT0);
    });
    constexpr int kN = 2600;
    Script s;
    for (int i = 0; i < kN; ++i) {
        const float f = static_cast<float>(i % 101) / 100.0f;
        s.push_back(material(GL_FRONT, GL_DIFFUSE, {f, 1.0f - f, 0.5f * f, 1.0f}));
        s.push_back(vertex(static_cast<float>(i % 50) / 50.0f, static_cast<float>(i / 50) / 60.0f));
    }
    glshimResetStats(cap_);
    drawScript(GL_POINTS, s);
    const auto got = prims();
    ASSERT_EQ(got.size(), static_cast<std::size_t>(kN));
    for (int i = 0; i < kN; ++i) {
        // Default light and material otherwise, normal (0,0,1): 0.04 + 0.8·d scene/diffuse terms
        // become 0.2·0.2 + d (light diffuse 1, n·L = 1).
        const float f = static_cast<float>(i % 101) / 100.0f;
        const Vec4 want = {std::min(1.0f, 0.04f + f), std::min(1.0f, 0.04f + (1.0f - f)), 0.04f + 0.5f * f, 1.0f};
        ASSERT_TRUE(near4(got[static_cast<std::size_t>(i)].v[0].color, want, 1e-5f))
            << "vertex " << i << ": " << str(got[static_cast<std::size_t>(i)].v[0].color) << " vs " << str(want);
    }
    EXPECT_EQ(stats(cap_).vertices_lit, static_cast<unsigned long long>(kN));
}

TEST_F(ImmediateTest, MaterialSetAfterTheLastVertexDoesNotReachEarlierVertices) {
    onBoth([] {
        glEnable(GL_LIGHTING);
        glEnable(GL_LIGHT0);
    });
    const float red[4] = {1.0f, 0.0f, 0.0f, 1.0f};
    glBegin(GL_TRIANGLES);
    glVertex2f(0, 0);
    glVertex2f(1, 0);
    glVertex2f(0, 1);
    glMaterialfv(GL_FRONT_AND_BACK, GL_DIFFUSE, red);
    glEnd();
    EXPECT_EQ(glGetError(), kNoError);
    const auto got = prims();
    ASSERT_EQ(got.size(), 1u);
    for (const Vtx& v : got[0].v) EXPECT_TRUE(near4(v.color, {0.84f, 0.84f, 0.84f, 1.0f}, 1e-6f)) << str(v.color);
    float d[4];
    glGetMaterialfv(GL_FRONT, GL_DIFFUSE, d);
    EXPECT_EQ((Vec4{d[0], d[1], d[2], d[3]}), (Vec4{1, 0, 0, 1}));
    // The next block sees it.
    glBegin(GL_POINTS);
    glVertex2f(0, 0);
    glEnd();
    const auto next = prims();
    ASSERT_EQ(next.size(), 1u);
    EXPECT_TRUE(near4(next[0].v[0].color, {1.0f, 0.04f, 0.04f, 1.0f}, 1e-6f)) << str(next[0].v[0].color);
}

struct ColorMaterialCase {
    GLenum face;
    GLenum mode;
};

class ColorMaterialPerVertexTest : public LitTrianglesTest, public ::testing::WithParamInterface<ColorMaterialCase> {};

TEST_P(ColorMaterialPerVertexTest, GlColorBetweenVerticesDrivesTheTrackedMaterialPerVertex) {
    const ColorMaterialCase cm = GetParam();
    Script s;
    for (int i = 0; i < 15; ++i) {
        const float f = static_cast<float>(i);
        if (i % 5 != 4)
            s.push_back(color(1.0f - f / 15.0f, f / 15.0f, 0.3f + static_cast<float>(i % 2) * 0.5f, 0.25f + f / 30.0f));
        // A glMaterial on the tracked property is ignored; on others it applies.
        if (i % 3 == 0) s.push_back(material(GL_FRONT_AND_BACK, cm.mode, {0.0f, 0.0f, 1.0f, 1.0f}));
        s.push_back(normal(0.1f * f - 0.6f, 0.2f, 1.0f));
        const Vec4 p = triangleCorner(i);
        s.push_back(vertex(p[0], p[1], p[2], p[3]));
    }
    expectPerVertexLighting(s, [cm] {
        setupLights();
        glColor4f(1, 1, 1, 1);
        glDisable(GL_COLOR_MATERIAL);
        const float d[4] = {0.8f, 0.8f, 0.8f, 1.0f};
        const float a[4] = {0.2f, 0.2f, 0.2f, 1.0f};
        const float e[4] = {0.0f, 0.1f, 0.0f, 1.0f};
        const float sp[4] = {0.5f, 0.5f, 0.5f, 1.0f};
        glMaterialfv(GL_FRONT_AND_BACK, GL_DIFFUSE, d);
        glMaterialfv(GL_FRONT_AND_BACK, GL_AMBIENT, a);
        glMaterialfv(GL_FRONT_AND_BACK, GL_EMISSION, e);
        glMaterialfv(GL_FRONT_AND_BACK, GL_SPECULAR, sp);
        glColorMaterial(cm.face, cm.mode);
        glEnable(GL_COLOR_MATERIAL);
    });
}

std::vector<ColorMaterialCase> colorMaterialCases() {
    std::vector<ColorMaterialCase> v;
    for (GLenum face : {GL_FRONT, GL_BACK, GL_FRONT_AND_BACK})
        for (GLenum mode : {GL_AMBIENT_AND_DIFFUSE, GL_AMBIENT, GL_DIFFUSE, GL_SPECULAR, GL_EMISSION})
            v.push_back({face, mode});
    return v;
}

std::string colorMaterialName(const ::testing::TestParamInfo<ColorMaterialCase>& info) {
    const auto f = info.param.face == GL_FRONT ? "Front" : info.param.face == GL_BACK ? "Back" : "FrontAndBack";
    const char* m = "";
    switch (info.param.mode) {
        case GL_AMBIENT: m = "Ambient"; break;
        case GL_DIFFUSE: m = "Diffuse"; break;
        case GL_SPECULAR: m = "Specular"; break;
        case GL_EMISSION: m = "Emission"; break;
        default: m = "AmbientAndDiffuse"; break;
    }
    return std::string(f) + "_" + m;
}

INSTANTIATE_TEST_SUITE_P(FacesAndModes, ColorMaterialPerVertexTest, ::testing::ValuesIn(colorMaterialCases()),
                         colorMaterialName);

// Hand-computed: LIGHT0 default (directional +z, diffuse 1), normal (0,0,1), color material
// AMBIENT_AND_DIFFUSE: c = a_cs·color + 1·color = 1.2·color; alpha = the color's alpha.
TEST_F(ImmediateTest, ColorMaterialPerVertexHandComputed) {
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glEnable(GL_COLOR_MATERIAL);
    glBegin(GL_POINTS);
    glColor4f(0.5f, 0.25f, 0.1f, 0.5f);
    glVertex2f(0, 0);
    glColor4f(0.0f, 0.75f, 0.5f, 1.0f);
    glVertex2f(1, 0);
    glEnd();
    const auto got = prims();
    ASSERT_EQ(got.size(), 2u);
    EXPECT_TRUE(near4(got[0].v[0].color, {0.6f, 0.3f, 0.12f, 0.5f}, 1e-6f)) << str(got[0].v[0].color);
    EXPECT_TRUE(near4(got[1].v[0].color, {0.0f, 0.9f, 0.6f, 1.0f}, 1e-6f)) << str(got[1].v[0].color);
}

// Without color material the current color does not enter the lighting equation.
TEST_F(ImmediateTest, GlColorWithoutColorMaterialLeavesLitColorsAlone) {
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glBegin(GL_TRIANGLE_STRIP);
    const float colors[4][3] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {0.5f, 0.5f, 0}};
    for (int i = 0; i < 4; ++i) {
        glColor3fv(colors[i]);
        glVertex2f(static_cast<float>(i / 2), static_cast<float>(i % 2));
    }
    glEnd();
    const auto got = prims();
    ASSERT_EQ(got.size(), 2u);
    for (const Prim& p : got)
        for (const Vtx& v : p.v) EXPECT_TRUE(near4(v.color, {0.84f, 0.84f, 0.84f, 1.0f}, 1e-6f)) << str(v.color);
}

// Hand-computed with the default LIGHT0 and material: 0.04 + 0.8·max(n·(0,0,1), 0).
TEST_F(ImmediateTest, GlNormalBetweenVerticesAppliesPerVertex) {
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glBegin(GL_POINTS);
    glNormal3f(0, 0, 1);
    glVertex2f(0, 0);
    glNormal3f(0, 0, -1);
    glVertex2f(1, 0);
    glVertex2f(2, 0);  // keeps the previous normal
    glNormal3f(0.0f, 0.6f, 0.8f);
    glVertex2f(3, 0);
    glNormal3f(1, 0, 0);
    glVertex2f(4, 0);
    glEnd();
    const auto got = prims();
    ASSERT_EQ(got.size(), 5u);
    const float want[5] = {0.84f, 0.04f, 0.04f, 0.04f + 0.8f * 0.8f, 0.04f};
    for (std::size_t i = 0; i < 5; ++i)
        EXPECT_TRUE(near4(got[i].v[0].color, {want[i], want[i], want[i], 1.0f}, 1e-6f))
            << i << ": " << str(got[i].v[0].color);
}

// Integer and other normal forms between vertices: each vertex is lit with the normal the
// call specified (conversions as the reference context makes them of the same call).
TEST_F(ImmediateTest, EveryGlNormalFormAppliesPerVertex) {
    onBoth(setupLights);
    const GLbyte b[3] = {-20, 100, 64};
    const GLshort s[3] = {3000, -12000, 20000};
    const GLint iv[3] = {1 << 28, 1 << 29, -(1 << 30)};
    const GLfloat f[3] = {0.3f, -0.2f, 0.9f};
    const GLdouble d[3] = {-0.4, 0.1, 0.8};
    const std::vector<std::function<void()>> forms = {
        [] { glNormal3b(10, -50, 120); },        [&] { glNormal3bv(b); },
        [] { glNormal3s(-100, 20000, 30000); },  [&] { glNormal3sv(s); },
        [] { glNormal3i(1 << 30, 0, 1 << 30); }, [&] { glNormal3iv(iv); },
        [] { glNormal3f(0.5f, 0.5f, 0.7f); },    [&] { glNormal3fv(f); },
        [] { glNormal3d(-0.7, -0.1, 0.7); },     [&] { glNormal3dv(d); },
    };
    glBegin(GL_POINTS);
    for (std::size_t i = 0; i < forms.size(); ++i) {
        forms[i]();
        glVertex3f(static_cast<float>(i) * 0.1f, 0.2f, -0.3f);
    }
    glEnd();
    EXPECT_EQ(glGetError(), kNoError);
    const auto got = prims();
    ASSERT_EQ(got.size(), forms.size());
    onRef([&] {
        for (std::size_t i = 0; i < forms.size(); ++i) {
            forms[i]();
            const LitRef r = lightCurrent({static_cast<float>(i) * 0.1f, 0.2f, -0.3f, 1.0f});
            EXPECT_TRUE(near4(got[i].v[0].color, r.fp, 1e-5f))
                << i << ": " << str(got[i].v[0].color) << " vs " << str(r.fp);
            EXPECT_TRUE(near4(got[i].v[0].secondary, r.fs, 1e-5f)) << i;
        }
    });
}

// Unlit, each vertex takes the current color and secondary color it was specified with,
// clamped to [0,1] (GL 2.1 §2.14.6); every glColor form converts as for GL_CURRENT_COLOR.
TEST_F(ImmediateTest, UnlitVerticesTakeTheirClampedCurrentColors) {
    const GLubyte ub[4] = {255, 128, 0, 64};
    const GLushort us[3] = {65535, 0, 32768};
    const GLbyte bv[4] = {127, -128, 0, 64};
    const GLuint ui[4] = {0xffffffffu, 0u, 0x80000000u, 0xffffffffu};
    const std::vector<std::function<void()>> forms = {
        [] { glColor4f(2.0f, -1.0f, 0.5f, 1.5f); },
        [] { glColor3d(-0.25, 0.75, 3.0); },
        [&] { glColor4ubv(ub); },
        [&] { glColor3usv(us); },
        [&] { glColor4bv(bv); },
        [&] { glColor4uiv(ui); },
        [] { glColor3s(-32768, 32767, 100); },
        [] { glColor4i(-1, 0x7fffffff, 0, 0x40000000); },
        [] { glSecondaryColor3f(1.5f, -0.5f, 0.25f); },
        [] { glSecondaryColor3ub(10, 20, 30); },
    };
    glBegin(GL_POINTS);
    for (std::size_t i = 0; i < forms.size(); ++i) {
        forms[i]();
        glVertex2f(static_cast<float>(i), 0.0f);
    }
    glEnd();
    EXPECT_EQ(glGetError(), kNoError);
    const auto got = prims();
    ASSERT_EQ(got.size(), forms.size());
    EXPECT_EQ(got[0].v[0].color, (Vec4{1.0f, 0.0f, 0.5f, 1.0f}));
    EXPECT_EQ(got[1].v[0].color, (Vec4{0.0f, 0.75f, 1.0f, 1.0f}));
    EXPECT_EQ(got[8].v[0].secondary, (Vec4{1.0f, 0.0f, 0.25f, 1.0f}));
    onRef([&] {
        for (std::size_t i = 0; i < forms.size(); ++i) {
            forms[i]();
            float c[4], sc[4];
            glGetFloatv(GL_CURRENT_COLOR, c);
            glGetFloatv(GL_CURRENT_SECONDARY_COLOR, sc);
            for (int k = 0; k < 4; ++k) {
                EXPECT_FLOAT_EQ(got[i].v[0].color[static_cast<std::size_t>(k)], std::min(1.0f, std::max(0.0f, c[k])))
                    << i;
                EXPECT_FLOAT_EQ(got[i].v[0].secondary[static_cast<std::size_t>(k)],
                                std::min(1.0f, std::max(0.0f, sc[k])))
                    << i;
            }
        }
    });
}

TEST_F(ImmediateTest, CurrentValuesAfterEndAreTheLastOnesSpecified) {
    glBegin(GL_LINES);
    glColor3f(0.1f, 0.2f, 0.3f);
    glNormal3f(1, 2, 3);
    glVertex2f(0, 0);
    glColor4f(0.4f, 0.5f, 0.6f, 0.7f);
    glSecondaryColor3f(0.9f, 0.8f, 0.7f);
    glNormal3f(-1, 0, 0);
    glTexCoord2f(5, 6);
    glVertex2f(1, 1);
    glEnd();
    float c[4], s[4], n[3], t[4];
    glGetFloatv(GL_CURRENT_COLOR, c);
    glGetFloatv(GL_CURRENT_SECONDARY_COLOR, s);
    glGetFloatv(GL_CURRENT_NORMAL, n);
    glGetFloatv(GL_CURRENT_TEXTURE_COORDS, t);
    EXPECT_EQ((Vec4{c[0], c[1], c[2], c[3]}), (Vec4{0.4f, 0.5f, 0.6f, 0.7f}));
    EXPECT_EQ((Vec4{s[0], s[1], s[2], s[3]}), (Vec4{0.9f, 0.8f, 0.7f, 1.0f}));
    EXPECT_EQ((Vec4{n[0], n[1], n[2], 0.0f}), (Vec4{-1, 0, 0, 0}));
    EXPECT_EQ((Vec4{t[0], t[1], t[2], t[3]}), (Vec4{5, 6, 0, 1}));
}

// Secondary colors: lit with SINGLE_COLOR they are 0 (alpha 1); with SEPARATE_SPECULAR_COLOR
// they carry each vertex's specular term.
TEST_F(ImmediateTest, LitSecondaryColorsFollowColorControlPerVertex) {
    for (GLenum control : {GL_SINGLE_COLOR, GL_SEPARATE_SPECULAR_COLOR}) {
        onBoth([control] {
            setupLights();
            glLightModeli(GL_LIGHT_MODEL_COLOR_CONTROL, static_cast<GLint>(control));
        });
        Script s;
        for (int i = 0; i < 6; ++i) {
            const float f = static_cast<float>(i);
            s.push_back(secondary(0.9f, 0.9f, 0.9f));  // not used while lit
            s.push_back(normal(0.2f * f - 0.5f, 0.1f, 1.0f));
            s.push_back(material(GL_FRONT, GL_SHININESS, {f * 3.0f, 0, 0, 0}));
            s.push_back(vertex(0.1f * f, -0.1f * f, 0.0f));
        }
        drawScript(GL_POINTS, s);
        std::vector<LitRef> want;
        onRef([&] { want = evaluate(s); });
        AssemblyCheck check;
        check.mode = GL_POINTS;
        const auto got = prims();
        EXPECT_TRUE(checkAssembly(got, want, check));
        float specular = 0.0f;
        for (const Prim& p : got) {
            if (control == GL_SINGLE_COLOR) {
                EXPECT_EQ(p.v[0].secondary, (Vec4{0, 0, 0, 1}));
            }
            specular += p.v[0].secondary[0] + p.v[0].secondary[1] + p.v[0].secondary[2];
        }
        if (control == GL_SEPARATE_SPECULAR_COLOR) {
            EXPECT_GT(specular, 0.0f);
        }
    }
}

TEST_F(ImmediateTest, VerticesOutsideBeginEndDrawNothing) {
    glVertex3f(1, 2, 3);
    glVertex2i(4, 5);
    EXPECT_EQ(glGetError(), kNoError);
    EXPECT_EQ(glshimCaptureCount(cap_), 0);
    EXPECT_EQ(stats(cap_).vertices_submitted, 0u);
}

TEST_F(ImmediateTest, BadBeginModeDrawsNothing) {
    glBegin(GL_POLYGON + 1);
    EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_INVALID_ENUM));
    glVertex2f(0, 0);
    glEnd();
    EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_INVALID_OPERATION));
    EXPECT_EQ(glshimCaptureCount(cap_), 0);
}

// Vertices are lit in bulk (SoA batches), not one evaluator call per vertex, and every
// vertex exactly once whatever the primitive type shares.
TEST_F(ImmediateTest, VerticesAreLitInBulkAndEachOnce) {
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    constexpr int kN = 8192;
    for (GLenum mode : kAllModes) {
        glshimResetStats(cap_);
        glBegin(mode);
        for (int i = 0; i < kN; ++i)
            glVertex2f(static_cast<float>(i % 64) / 64.0f, static_cast<float>(i / 64) / 128.0f);
        glEnd();
        glshimCaptureClear(cap_);
        const GlshimStats st = stats(cap_);
        EXPECT_EQ(st.vertices_lit, static_cast<unsigned long long>(kN)) << modeName(mode);
        EXPECT_EQ(st.vertices_submitted, static_cast<unsigned long long>(kN)) << modeName(mode);
        EXPECT_GE(st.lighting_batches, 1u) << modeName(mode);
        EXPECT_LE(st.lighting_batches, static_cast<unsigned long long>(kN / 64)) << modeName(mode);
        EXPECT_EQ(st.draws, 1u);
    }
}

}  // namespace
}  // namespace glshim::test::geom
