// Two-sided face selection from window-space orientation: glFrontFace, mirrored and perspective projections, split polygons, points and lines (GL 2.1 §2.14.1, §3.5.1; spec notes §2.5).
#include <GL/gl.h>
#include <GL/glext.h>
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <string>
#include <tuple>
#include <vector>

#include <glm/glm.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/type_ptr.hpp>

#include "geometry_helpers.hpp"

namespace glshim::test::geom {
namespace {

using Shape = std::vector<Vec4>;

Vec4 p2(float x, float y) { return {x, y, 0, 1}; }

std::vector<Shape> reversedToo(std::vector<Shape> shapes) {
    const std::size_t n = shapes.size();
    for (std::size_t i = 0; i < n; ++i) shapes.push_back(Shape(shapes[i].rbegin(), shapes[i].rend()));
    return shapes;
}

// Begin/End blocks of each mode, in both orientations (a reversed strip or fan flips every
// triangle; a reversed quad strip's pairs swap order, which flips every quad).
std::vector<Shape> shapesFor(GLenum mode) {
    switch (mode) {
        case GL_TRIANGLES:
            return reversedToo({{p2(-0.8f, -0.6f), p2(0.1f, -0.7f), p2(-0.3f, 0.2f), p2(0.2f, 0.1f), p2(0.7f, 0.7f),
                                 p2(0.75f, -0.1f)}});
        case GL_TRIANGLE_STRIP:
        case GL_QUAD_STRIP:
            return reversedToo({{p2(-0.8f, -0.5f), p2(-0.7f, 0.5f), p2(-0.2f, -0.6f), p2(-0.1f, 0.6f), p2(0.4f, -0.5f),
                                 p2(0.5f, 0.55f), p2(0.8f, -0.45f), p2(0.85f, 0.5f)}});
        case GL_TRIANGLE_FAN:
            return reversedToo({{p2(0.0f, -0.8f), p2(0.8f, -0.1f), p2(0.5f, 0.5f), p2(0.0f, 0.7f), p2(-0.6f, 0.4f),
                                 p2(-0.8f, -0.2f)}});
        case GL_QUADS:
            return reversedToo({{p2(-0.9f, -0.8f), p2(-0.1f, -0.7f), p2(-0.2f, 0.0f), p2(-0.8f, 0.1f), p2(0.1f, 0.1f),
                                 p2(0.9f, 0.2f), p2(0.8f, 0.9f), p2(0.2f, 0.8f)}});
        case GL_POLYGON:
            return reversedToo({{p2(0.7f, 0.0f), p2(0.3f, 0.6f), p2(-0.4f, 0.5f), p2(-0.7f, -0.1f), p2(-0.2f, -0.7f),
                                 p2(0.5f, -0.5f)}});
        default: return {{p2(-0.5f, -0.5f), p2(0.5f, -0.4f), p2(0.3f, 0.6f), p2(-0.4f, 0.3f)}};
    }
}

// Front and back materials far apart, so a captured color names its side.
void setupTwoSidedScene(bool twoSided, bool flat) {
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, twoSided ? GL_TRUE : GL_FALSE);
    glShadeModel(flat ? GL_FLAT : GL_SMOOTH);
    const float zero[4] = {0, 0, 0, 1};
    const float frontDiffuse[4] = {0.8f, 0.2f, 0.1f, 1.0f};
    const float frontEmission[4] = {0.15f, 0.0f, 0.0f, 1.0f};
    const float backDiffuse[4] = {0.1f, 0.3f, 0.9f, 0.5f};
    const float backEmission[4] = {0.0f, 0.0f, 0.15f, 1.0f};
    glMaterialfv(GL_FRONT_AND_BACK, GL_AMBIENT, zero);
    glMaterialfv(GL_FRONT, GL_DIFFUSE, frontDiffuse);
    glMaterialfv(GL_FRONT, GL_EMISSION, frontEmission);
    glMaterialfv(GL_BACK, GL_DIFFUSE, backDiffuse);
    glMaterialfv(GL_BACK, GL_EMISSION, backEmission);
}

// Normals vary per vertex so smooth and flat results differ.
Script shapeScript(const Shape& shape) {
    Script s;
    for (std::size_t i = 0; i < shape.size(); ++i) {
        const float f = static_cast<float>(i);
        s.push_back(normal(0.2f * f - 0.5f, 0.1f * f, 1.0f));
        s.push_back(vertex(shape[i][0], shape[i][1], shape[i][2], shape[i][3]));
    }
    return s;
}

struct Scenario {
    std::string name;
    glm::mat4 modelview{1.0f};
    glm::mat4 projection{1.0f};
    std::array<int, 4> viewport{0, 0, 64, 64};
    // The GL calls that establish the matrices (checked against modelview/projection above).
    std::function<void()> apply;
};

glm::mat4 eyeTilt(float yDegrees) {
    glm::mat4 m = glm::translate(glm::mat4(1.0f), glm::vec3(0.0f, 0.0f, -3.0f));
    m = glm::rotate(m, glm::radians(25.0f), glm::vec3(1, 0, 0));
    return glm::rotate(m, glm::radians(yDegrees), glm::vec3(0, 1, 0));
}

std::vector<Scenario> scenarios() {
    std::vector<Scenario> v;
    v.push_back({"Identity", glm::mat4(1.0f), glm::mat4(1.0f), {0, 0, 64, 64}, [] {}});
    v.push_back({"ViewportOffset", glm::mat4(1.0f), glm::mat4(1.0f), {7, 3, 40, 20}, [] { glViewport(7, 3, 40, 20); }});
    v.push_back(
        {"OrthoMirroredX", glm::mat4(1.0f), glm::ortho(1.0f, -1.0f, -1.0f, 1.0f, -1.0f, 1.0f), {0, 0, 64, 64}, [] {
             glMatrixMode(GL_PROJECTION);
             glOrtho(1, -1, -1, 1, -1, 1);
             glMatrixMode(GL_MODELVIEW);
         }});
    v.push_back(
        {"OrthoMirroredY", glm::mat4(1.0f), glm::ortho(-1.0f, 1.0f, 1.0f, -1.0f, -1.0f, 1.0f), {0, 0, 64, 64}, [] {
             glMatrixMode(GL_PROJECTION);
             glOrtho(-1, 1, 1, -1, -1, 1);
             glMatrixMode(GL_MODELVIEW);
         }});
    v.push_back(
        {"ModelviewMirror", glm::scale(glm::mat4(1.0f), glm::vec3(-1, 1, 1)), glm::mat4(1.0f), {0, 0, 64, 64}, [] {
             glScalef(-1, 1, 1);
         }});
    const glm::mat4 persp = glm::frustum(-1.0f, 1.0f, -1.0f, 1.0f, 1.0f, 10.0f);
    const glm::mat4 mirroredPersp = glm::frustum(1.0f, -1.0f, -1.0f, 1.0f, 1.0f, 10.0f);
    for (const float yaw : {0.0f, 150.0f}) {
        const glm::mat4 mv = eyeTilt(yaw);
        v.push_back({yaw == 0.0f ? "Perspective" : "PerspectiveSeenFromBehind", mv, persp, {0, 0, 64, 64}, [mv] {
                         glMatrixMode(GL_PROJECTION);
                         glFrustum(-1, 1, -1, 1, 1, 10);
                         glMatrixMode(GL_MODELVIEW);
                         glLoadMatrixf(glm::value_ptr(mv));
                     }});
    }
    const glm::mat4 mv0 = eyeTilt(0.0f);
    v.push_back({"PerspectiveMirrored", mv0, mirroredPersp, {0, 0, 64, 64}, [mv0] {
                     glMatrixMode(GL_PROJECTION);
                     glFrustum(1, -1, -1, 1, 1, 10);
                     glMatrixMode(GL_MODELVIEW);
                     glLoadMatrixf(glm::value_ptr(mv0));
                 }});
    return v;
}

// scenario index, front face, two-sided, flat
using Param = std::tuple<int, GLenum, bool, bool>;

class FacingTest : public CaptureTest, public ::testing::WithParamInterface<Param> {};

TEST_P(FacingTest, EachPolygonTakesTheSideItsWindowOrientationSelects) {
    const auto [index, frontFace, twoSided, flat] = GetParam();
    const Scenario sc = scenarios()[static_cast<std::size_t>(index)];
    onBoth([&, frontFace = frontFace, twoSided = twoSided, flat = flat] {
        setupTwoSidedScene(twoSided, flat);
        glFrontFace(frontFace);
        sc.apply();
    });
    // The scenario's matrices are what the test believes GL uses.
    float mv[16], pr[16];
    glGetFloatv(GL_MODELVIEW_MATRIX, mv);
    glGetFloatv(GL_PROJECTION_MATRIX, pr);
    for (int k = 0; k < 16; ++k) {
        ASSERT_NEAR(mv[k], glm::value_ptr(sc.modelview)[k], 1e-6f);
        ASSERT_NEAR(pr[k], glm::value_ptr(sc.projection)[k], 1e-6f);
    }
    AssemblyCheck check;
    check.flat = flat;
    check.frontFace = frontFace;
    check.mvp = glm::dmat4(sc.projection) * glm::dmat4(sc.modelview);
    check.viewport = {static_cast<double>(sc.viewport[0]), static_cast<double>(sc.viewport[1]),
                      static_cast<double>(sc.viewport[2]), static_cast<double>(sc.viewport[3])};
    int backs = 0, fronts = 0;
    for (GLenum mode : kAllModes) {
        check.mode = mode;
        for (const Shape& shape : shapesFor(mode)) {
            const Script s = shapeScript(shape);
            drawScript(mode, s);
            std::vector<LitRef> want;
            onRef([&] { want = evaluate(s); });
            EXPECT_TRUE(checkAssembly(prims(), want, check)) << sc.name;
            for (const GlPrim& gp : glPrimitives(mode, static_cast<int>(shape.size()))) {
                if (gp.idx.size() < 3) continue;
                std::vector<glm::dvec2> w;
                for (int i : gp.idx)
                    w.push_back(toWindow(check.mvp, check.viewport, shape[static_cast<std::size_t>(i)]));
                const double a = signedArea(w);
                ((frontFace == GL_CCW ? a > 0 : a < 0) ? fronts : backs)++;
            }
        }
    }
    EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));
    // The shapes exercise both sides in every scenario.
    EXPECT_GT(fronts, 0);
    EXPECT_GT(backs, 0);
}

std::string facingName(const ::testing::TestParamInfo<Param>& info) {
    return scenarios()[static_cast<std::size_t>(std::get<0>(info.param))].name +
           (std::get<1>(info.param) == GL_CCW ? "_CCW" : "_CW") +
           (std::get<2>(info.param) ? "_TwoSided" : "_OneSided") + (std::get<3>(info.param) ? "_Flat" : "_Smooth");
}

INSTANTIATE_TEST_SUITE_P(Scenarios, FacingTest,
                         ::testing::Combine(::testing::Range(0, static_cast<int>(scenarios().size())),
                                            ::testing::Values(static_cast<GLenum>(GL_CCW), static_cast<GLenum>(GL_CW)),
                                            ::testing::Bool(), ::testing::Bool()),
                         facingName);

class FaceSelectionTest : public CaptureTest {
protected:
    void SetUp() override {
        CaptureTest::SetUp();
        onBoth([] { setupTwoSidedScene(true, false); });
    }
    // Front or back for every vertex of every captured primitive, judged against the
    // reference's two colors of that vertex (same normal everywhere: (0,0,1)).
    void sides(std::vector<int>* out) {
        LitRef ref;
        onRef([&] {
            glNormal3f(0, 0, 1);
            ref = lightCurrent({0, 0, 0, 1});
        });
        ASSERT_FALSE(near4(ref.fp, ref.bp, 1e-3f)) << "front and back colors must differ";
        for (const Prim& p : prims())
            for (const Vtx& v : p.v)
                out->push_back(near4(v.color, ref.fp, 1e-5f) ? 1 : near4(v.color, ref.bp, 1e-5f) ? 0 : -1);
    }
};

// A zero-area polygon is back-facing under both glFrontFace modes (a > 0 is front under CCW,
// a < 0 under CW).
TEST_F(FaceSelectionTest, ZeroAreaPolygonsAreBackFacingInBothModes) {
    for (GLenum ff : {GL_CCW, GL_CW}) {
        glFrontFace(ff);
        glNormal3f(0, 0, 1);
        glBegin(GL_TRIANGLES);
        glVertex2f(-0.5f, 0.0f);
        glVertex2f(0.0f, 0.0f);
        glVertex2f(0.5f, 0.0f);
        glEnd();
        glBegin(GL_POLYGON);
        glVertex2f(-0.5f, 0.25f);
        glVertex2f(0.0f, 0.25f);
        glVertex2f(0.5f, 0.25f);
        glVertex2f(0.75f, 0.25f);
        glEnd();
        std::vector<int> s;
        sides(&s);
        ASSERT_EQ(s.size(), 9u);
        for (int side : s) EXPECT_EQ(side, 0) << (ff == GL_CCW ? "CCW" : "CW");
    }
}

TEST_F(FaceSelectionTest, PointsAndLinesAlwaysTakeTheFrontColor) {
    glFrontFace(GL_CW);
    glNormal3f(0, 0, 1);
    for (GLenum mode : {GL_POINTS, GL_LINES, GL_LINE_STRIP, GL_LINE_LOOP}) {
        glBegin(mode);
        glVertex2f(-0.5f, -0.5f);
        glVertex2f(0.5f, -0.5f);
        glVertex2f(0.0f, 0.5f);
        glVertex2f(-0.7f, 0.2f);
        glEnd();
    }
    std::vector<int> s;
    sides(&s);
    ASSERT_EQ(s.size(), 4u + 4u + 6u + 8u);
    for (int side : s) EXPECT_EQ(side, 1);
}

// Quads and polygons are split into triangles, but the face is the polygon's: a triangle of
// the split that has no area of its own still shows the polygon's side (its edges are drawn
// in line mode).
TEST_F(FaceSelectionTest, SplitPolygonsKeepThePolygonsFaceOnEveryTriangle) {
    for (GLenum ff : {GL_CCW, GL_CW}) {
        glFrontFace(ff);
        glNormal3f(0, 0, 1);
        // Counter-clockwise, with a vertex on an edge: some split triangles are degenerate.
        glBegin(GL_QUADS);
        glVertex2f(-0.5f, -0.5f);
        glVertex2f(0.5f, -0.5f);
        glVertex2f(0.5f, 0.25f);
        glVertex2f(0.5f, 0.75f);
        // The same with the first vertex on an edge.
        glVertex2f(0.0f, -0.5f);
        glVertex2f(0.5f, -0.5f);
        glVertex2f(0.0f, 0.5f);
        glVertex2f(-0.5f, -0.5f);
        glEnd();
        glBegin(GL_POLYGON);
        glVertex2f(-0.5f, -0.5f);
        glVertex2f(0.0f, -0.5f);
        glVertex2f(0.5f, -0.5f);
        glVertex2f(0.0f, 0.5f);
        glEnd();
        std::vector<int> s;
        sides(&s);
        ASSERT_EQ(s.size(), 18u);
        for (int side : s) EXPECT_EQ(side, ff == GL_CCW ? 1 : 0) << (ff == GL_CCW ? "CCW" : "CW");
    }
}

// Orientation (> 0: counter-clockwise on screen) of a planar polygon seen from the eye at the
// origin of eye space, through a projection that does not mirror: the sign of (E − P)·N with
// N the polygon's Newell normal. This is the orientation of whatever part of it is visible,
// including polygons that reach behind the eye.
double eyeOrientation(const std::vector<Vec4>& poly) {
    glm::dvec3 nrm(0.0);
    const std::size_t n = poly.size();
    for (std::size_t i = 0; i < n; ++i) {
        const glm::dvec3 a(poly[i][0], poly[i][1], poly[i][2]);
        const glm::dvec3 b(poly[(i + 1) % n][0], poly[(i + 1) % n][1], poly[(i + 1) % n][2]);
        nrm += glm::dvec3((a.y - b.y) * (a.z + b.z), (a.z - b.z) * (a.x + b.x), (a.x - b.x) * (a.y + b.y));
    }
    const glm::dvec3 p0(poly[0][0], poly[0][1], poly[0][2]);
    return -glm::dot(nrm, p0);
}

// A long convex polygon takes its face from the whole polygon on every triangle, also when its
// first vertices lie on one line (the first triangles of its fan have no area) or when it
// starts with triangles that are entirely off the near plane's visible side. glshim streams
// such a polygon once the fan so far has an area (its sign is the polygon's, GL 2.1 §2.6.1:
// polygons are convex); this checks the face each triangle gets against the whole polygon's.
TEST_F(FaceSelectionTest, LongPolygonsTakeTheWholePolygonsFaceOnEveryTriangle) {
    // Half a disc: 200 vertices along its straight edge, then 2000 around its arc, CCW.
    Shape halfDisc;
    for (int i = 0; i < 200; ++i) halfDisc.push_back(p2(-0.8f + 1.6f * static_cast<float>(i) / 200.0f, -0.1f));
    for (int i = 0; i < 2000; ++i) {
        const double a = 3.141592653589793 * i / 2000.0;
        halfDisc.push_back(p2(static_cast<float>(0.8 * std::cos(a)), static_cast<float>(-0.1 + 0.8 * std::sin(a))));
    }
    for (GLenum ff : {GL_CCW, GL_CW}) {
        glFrontFace(ff);
        for (const Shape& shape : reversedToo({halfDisc})) {
            const bool ccw = shape.front() == halfDisc.front();
            glNormal3f(0, 0, 1);
            glBegin(GL_POLYGON);
            for (const Vec4& v : shape) glVertex4fv(v.data());
            glEnd();
            std::vector<int> s;
            sides(&s);
            ASSERT_EQ(s.size(), 3 * (shape.size() - 2));
            const int want = (ff == GL_CCW) == ccw ? 1 : 0;
            std::size_t wrong = 0;
            for (int side : s) wrong += side != want;
            EXPECT_EQ(wrong, 0u) << (ff == GL_CCW ? "CCW" : "CW") << (ccw ? " counter-clockwise" : " clockwise");
        }
    }
}

// The same through a perspective, the polygon a floor reaching behind the eye whose first fan
// triangles lie wholly behind it.
TEST_F(FaceSelectionTest, LongPolygonsReachingBehindTheEyeTakeTheVisiblePartsFace) {
    glMatrixMode(GL_PROJECTION);
    glFrustum(-1, 1, -1, 1, 1, 10);
    glMatrixMode(GL_MODELVIEW);
    // A disc in the plane y = −1, centred behind the eye; vertex 0 and its neighbours are behind.
    Shape floorDisc;
    for (int i = 0; i < 1000; ++i) {
        const double a = 3.141592653589793 * (1.5 + 2.0 * i / 1000.0);
        floorDisc.push_back({static_cast<float>(6.0 * std::cos(a)), -1.0f, static_cast<float>(3.0 - 6.0 * std::sin(a)), 1.0f});
    }
    for (GLenum ff : {GL_CCW, GL_CW}) {
        glFrontFace(ff);
        for (const Shape& shape : reversedToo({floorDisc})) {
            glNormal3f(0, 0, 1);
            glBegin(GL_POLYGON);
            for (const Vec4& v : shape) glVertex4fv(v.data());
            glEnd();
            std::vector<int> s;
            sides(&s);
            ASSERT_EQ(s.size(), 3 * (shape.size() - 2));
            const double o = eyeOrientation(shape);
            ASSERT_NE(o, 0.0);
            const int want = (ff == GL_CCW) == (o > 0) ? 1 : 0;
            std::size_t wrong = 0;
            for (int side : s) wrong += side != want;
            EXPECT_EQ(wrong, 0u) << (ff == GL_CCW ? "CCW" : "CW") << (o > 0 ? " counter-clockwise" : " clockwise");
        }
    }
}

// A floor polygon that reaches behind the eye: projecting its vertices without clipping
// reverses the one behind the eye and with it the orientation; the rasterizer faces the
// visible (clipped) part.
TEST_F(FaceSelectionTest, PolygonsReachingBehindTheEyeAreFacedByTheirVisiblePart) {
    onBoth([] {
        glMatrixMode(GL_PROJECTION);
        glFrustum(-1, 1, -1, 1, 1, 10);
        glMatrixMode(GL_MODELVIEW);
    });
    const std::vector<Shape> shapes = reversedToo({
        {{-1.0f, -1.0f, -2.0f, 1.0f}, {1.0f, -1.0f, -2.0f, 1.0f}, {0.0f, -1.0f, 3.0f, 1.0f}},
        {{-1.0f, -1.0f, -4.0f, 1.0f},
         {1.5f, -1.0f, -4.0f, 1.0f},
         {1.0f, -1.0f, 2.0f, 1.0f},
         {-1.0f, -1.0f, 0.5f, 1.0f}},
    });
    for (GLenum ff : {GL_CCW, GL_CW}) {
        onBoth([ff] { glFrontFace(ff); });
        for (GLenum mode : {GL_TRIANGLES, GL_POLYGON}) {
            for (const Shape& shape : shapes) {
                if (mode == GL_TRIANGLES && shape.size() != 3) continue;
                const Script s = shapeScript(shape);
                drawScript(mode, s);
                std::vector<LitRef> want;
                onRef([&] { want = evaluate(s); });
                // Only facing is judged here; areas behind the eye have no window-space meaning.
                const auto got = prims();
                ASSERT_EQ(got.size(), shape.size() - 2);
                const bool front = ff == GL_CCW ? eyeOrientation(shape) > 0 : eyeOrientation(shape) < 0;
                for (const Prim& p : got)
                    for (const Vtx& v : p.v) {
                        std::size_t i = 0;
                        while (i < shape.size() && shape[i] != v.pos) ++i;
                        ASSERT_LT(i, shape.size());
                        EXPECT_TRUE(near4(v.color, front ? want[i].fp : want[i].bp, 1e-5f))
                            << modeName(mode) << (ff == GL_CCW ? " CCW" : " CW") << " expected "
                            << (front ? "front " : "back ") << str(front ? want[i].fp : want[i].bp) << ", got "
                            << str(v.color);
                    }
            }
        }
    }
}

}  // namespace
}  // namespace glshim::test::geom
