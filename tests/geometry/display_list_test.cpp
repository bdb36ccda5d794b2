// Display lists yield the same lit primitives and state as immediate mode: GL_COMPILE, GL_COMPILE_AND_EXECUTE, glCallLists, nested lists, lists inside and across Begin/End (GL 2.1 §5.4).
#include <GL/gl.h>
#include <GL/glext.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <functional>
#include <string>
#include <tuple>
#include <vector>

#include "geometry_helpers.hpp"

namespace glshim::test::geom {
namespace {

const GLenum kNoError = GL_NO_ERROR;

GLenum err() { return glGetError(); }

// Everything the geometry scripts and the recorded state commands can change, as glGet sees it.
std::vector<double> snapshot() {
    std::vector<double> s;
    auto addF = [&](GLenum pname, int n) {
        float v[16] = {};
        glGetFloatv(pname, v);
        for (int k = 0; k < n; ++k) s.push_back(v[k]);
    };
    addF(GL_CURRENT_COLOR, 4);
    addF(GL_CURRENT_SECONDARY_COLOR, 4);
    addF(GL_CURRENT_NORMAL, 3);
    addF(GL_CURRENT_TEXTURE_COORDS, 4);
    addF(GL_EDGE_FLAG, 1);
    addF(GL_MODELVIEW_MATRIX, 16);
    addF(GL_PROJECTION_MATRIX, 16);
    addF(GL_MODELVIEW_STACK_DEPTH, 1);
    addF(GL_MATRIX_MODE, 1);
    addF(GL_VIEWPORT, 4);
    addF(GL_DEPTH_RANGE, 2);
    addF(GL_LIGHT_MODEL_AMBIENT, 4);
    addF(GL_LIGHT_MODEL_TWO_SIDE, 1);
    addF(GL_LIGHT_MODEL_LOCAL_VIEWER, 1);
    addF(GL_LIGHT_MODEL_COLOR_CONTROL, 1);
    addF(GL_SHADE_MODEL, 1);
    addF(GL_FRONT_FACE, 1);
    addF(GL_COLOR_MATERIAL_FACE, 1);
    addF(GL_COLOR_MATERIAL_PARAMETER, 1);
    addF(GL_LIST_BASE, 1);
    addF(GL_ATTRIB_STACK_DEPTH, 1);
    for (GLenum cap :
         {GL_LIGHTING, GL_LIGHT0, GL_LIGHT1, GL_LIGHT2, GL_COLOR_MATERIAL, GL_NORMALIZE, GL_RESCALE_NORMAL})
        s.push_back(glIsEnabled(cap));
    for (GLenum face : {GL_FRONT, GL_BACK})
        for (GLenum pname : {GL_AMBIENT, GL_DIFFUSE, GL_SPECULAR, GL_EMISSION, GL_SHININESS}) {
            float v[4] = {};
            glGetMaterialfv(face, pname, v);
            for (int k = 0; k < (pname == GL_SHININESS ? 1 : 4); ++k) s.push_back(v[k]);
        }
    for (GLenum light : {GL_LIGHT0, GL_LIGHT1, GL_LIGHT2})
        for (GLenum pname : {GL_AMBIENT, GL_DIFFUSE, GL_SPECULAR, GL_POSITION, GL_SPOT_DIRECTION, GL_SPOT_EXPONENT,
                             GL_SPOT_CUTOFF, GL_CONSTANT_ATTENUATION, GL_LINEAR_ATTENUATION}) {
            float v[4] = {};
            glGetLightfv(light, pname, v);
            for (int k = 0; k < 4; ++k) s.push_back(v[k]);
        }
    EXPECT_EQ(glGetError(), kNoError) << "snapshot";
    return s;
}

// ---- The same geometry, every path ----------------------------------------------------------

Vec4 position(GLenum mode, int i) {
    if (mode == GL_TRIANGLE_STRIP || mode == GL_QUAD_STRIP) {
        const float x = -0.9f + 0.4f * static_cast<float>(i / 2) + (i % 2 ? 0.05f : 0.0f);
        return {x, i % 2 ? 0.5f : -0.5f - 0.02f * static_cast<float>(i), 0.1f * static_cast<float>(i % 3), 1.0f};
    }
    const double a = 0.5 * i + 0.2;
    return {static_cast<float>(0.8 * std::cos(a)), static_cast<float>(0.8 * std::sin(a)), 0.0f, 1.0f};
}

// Nine vertices with attributes, materials and colors (color material is on) changing between
// some vertices but not others.
Script richScript(GLenum mode) {
    Script s;
    for (int i = 0; i < 9; ++i) {
        const float f = static_cast<float>(i) + static_cast<float>(mode) * 0.01f;
        if (i % 2 == 0) s.push_back(color(0.9f - f / 12.0f, f / 11.0f, 0.4f, 0.5f + f / 40.0f));
        if (i % 3 != 2) s.push_back(normal(0.15f * f - 0.6f, 0.3f - 0.04f * f, 1.0f));
        if (i % 3 == 0) s.push_back(material(GL_FRONT, GL_SPECULAR, {f / 10.0f, 0.5f, 1.0f - f / 10.0f, 1.0f}));
        if (i % 4 == 1) s.push_back(material(GL_BACK, GL_AMBIENT_AND_DIFFUSE, {0.2f, f / 9.0f, 0.7f, 0.8f}));
        if (i % 5 == 2) s.push_back(material(GL_FRONT_AND_BACK, GL_SHININESS, {f * 9.0f, 0, 0, 0}));
        if (i % 2 == 1) s.push_back(secondary(f / 9.0f, 0.3f, 0.6f));
        if (i % 3 == 1) s.push_back(texCoord(f, -f, 2.0f * f, 1.0f));
        if (i % 4 == 3) s.push_back(edgeFlag(i % 8 == 3 ? false : true));
        const Vec4 p = position(mode, i);
        s.push_back(vertex(p[0], p[1], p[2], p[3]));
    }
    // Attributes after the last vertex still change the current values.
    s.push_back(color(0.3f, 0.2f, 0.1f, 1.0f));
    s.push_back(normal(0.0f, 1.0f, 0.0f));
    return s;
}

// The script split at its vertices: [0, a) and [a, end), a = the index of vertex k's first op.
std::pair<Script, Script> splitBeforeVertex(const Script& s, int k) {
    int seen = 0;
    std::size_t cut = s.size();
    std::size_t groupStart = 0;
    for (std::size_t i = 0; i < s.size(); ++i) {
        if (s[i].kind == OpKind::Vertex) {
            if (seen == k) {
                cut = groupStart;
                break;
            }
            ++seen;
            groupStart = i + 1;
        }
    }
    return {Script(s.begin(), s.begin() + static_cast<std::ptrdiff_t>(cut)),
            Script(s.begin() + static_cast<std::ptrdiff_t>(cut), s.end())};
}

void resetRichState(bool variant) {
    glDisable(GL_COLOR_MATERIAL);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glEnable(GL_LIGHT1);
    const float pos1[4] = {-1.0f, 1.0f, 2.0f, 1.0f};
    const float diff1[4] = {0.4f, 0.3f, 0.8f, 1.0f};
    const float spec1[4] = {1.0f, 0.9f, 0.6f, 1.0f};
    glLightfv(GL_LIGHT1, GL_POSITION, pos1);
    glLightfv(GL_LIGHT1, GL_DIFFUSE, diff1);
    glLightfv(GL_LIGHT1, GL_SPECULAR, spec1);
    glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_TRUE);
    glLightModeli(GL_LIGHT_MODEL_COLOR_CONTROL, GL_SEPARATE_SPECULAR_COLOR);
    glShadeModel(variant ? GL_FLAT : GL_SMOOTH);
    glFrontFace(variant ? GL_CW : GL_CCW);
    const float a[4] = {0.2f, 0.2f, 0.2f, 1.0f}, d[4] = {0.8f, 0.8f, 0.8f, 1.0f}, z[4] = {0.0f, 0.0f, 0.0f, 1.0f};
    const float sp[4] = {0.3f, 0.3f, 0.3f, 1.0f};
    glMaterialfv(GL_FRONT_AND_BACK, GL_AMBIENT, a);
    glMaterialfv(GL_FRONT_AND_BACK, GL_DIFFUSE, d);
    glMaterialfv(GL_FRONT_AND_BACK, GL_SPECULAR, sp);
    glMaterialfv(GL_FRONT_AND_BACK, GL_EMISSION, z);
    glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, 10.0f);
    glColor4f(1, 1, 1, 1);
    glSecondaryColor3f(0, 0, 0);
    glNormal3f(0, 0, 1);
    glTexCoord4f(0, 0, 0, 1);
    glEdgeFlag(GL_TRUE);
    glColorMaterial(GL_FRONT, GL_DIFFUSE);
    glEnable(GL_COLOR_MATERIAL);
    EXPECT_EQ(glGetError(), kNoError) << "reset";
}

enum class Path {
    Compile,
    CompileAndExecuteWhileCompiling,
    CompileAndExecuteReplayed,
    CallListsWithListBase,
    NestedLists,
    BodyListsInsideImmediateBeginEnd,
    BeginAndEndInSeparateLists,
    ListBlockCallingABodyList,
    ImmediateBlockCallingABodyList,
};

const char* pathName(Path p) {
    switch (p) {
        case Path::Compile: return "Compile";
        case Path::CompileAndExecuteWhileCompiling: return "CompileAndExecuteWhileCompiling";
        case Path::CompileAndExecuteReplayed: return "CompileAndExecuteReplayed";
        case Path::CallListsWithListBase: return "CallListsWithListBase";
        case Path::NestedLists: return "NestedLists";
        case Path::BodyListsInsideImmediateBeginEnd: return "BodyListsInsideImmediateBeginEnd";
        case Path::BeginAndEndInSeparateLists: return "BeginAndEndInSeparateLists";
        case Path::ListBlockCallingABodyList: return "ListBlockCallingABodyList";
        case Path::ImmediateBlockCallingABodyList: return "ImmediateBlockCallingABodyList";
    }
    return "?";
}

// One GL primitive as assembly hands it on, whatever triangles it was split into: its
// distinct lit vertices, and the directed edges whose edge flag is set.
struct Canonical {
    GLenum mode = GL_POINTS;
    std::vector<std::array<Vec4, 4>> vertices;
    std::vector<std::array<Vec4, 2>> flaggedEdges;
    bool operator==(const Canonical&) const = default;
};

std::vector<Canonical> canonicalGroups(const std::vector<Prim>& prims) {
    std::vector<Canonical> out;
    for (std::size_t i = 0; i < prims.size();) {
        const GLenum mode = prims[i].sourceMode;
        std::size_t n = 1;
        if (mode == GL_QUADS || mode == GL_QUAD_STRIP) n = 2;
        if (mode == GL_POLYGON)
            while (i + n < prims.size() && prims[i + n].sourceMode == GL_POLYGON) ++n;
        Canonical c;
        c.mode = mode;
        for (std::size_t k = i; k < i + n && k < prims.size(); ++k) {
            const Prim& p = prims[k];
            for (std::size_t e = 0; e < p.v.size(); ++e) {
                c.vertices.push_back({p.v[e].pos, p.v[e].color, p.v[e].secondary, p.v[e].tex});
                if (p.type == GL_TRIANGLES && p.v[e].edge) c.flaggedEdges.push_back({p.v[e].pos, p.v[(e + 1) % 3].pos});
            }
        }
        std::sort(c.vertices.begin(), c.vertices.end());
        c.vertices.erase(std::unique(c.vertices.begin(), c.vertices.end()), c.vertices.end());
        std::sort(c.flaggedEdges.begin(), c.flaggedEdges.end());
        out.push_back(std::move(c));
        i += n;
    }
    return out;
}

void PrintTo(Path p, std::ostream* os) { *os << pathName(p); }

class SameGeometryTest : public CaptureTest, public ::testing::WithParamInterface<std::tuple<Path, bool>> {
protected:
    void drawAllImmediate() {
        for (GLenum mode : kAllModes) drawScript(mode, richScript(mode));
    }
    std::vector<std::function<void()>> bodies_;
};

using RichScriptTest = CaptureTest;

// The result every path must reproduce: immediate mode, itself checked against the spec's
// assembly rules and the reference evaluator.
TEST_F(RichScriptTest, ImmediateModeMatchesTheReferenceEvaluator) {
    for (const bool variant : {false, true}) {
        for (GLenum mode : kAllModes) {
            onBoth([variant] { resetRichState(variant); });
            const Script s = richScript(mode);
            drawScript(mode, s);
            std::vector<LitRef> want;
            onRef([&] { want = evaluate(s); });
            AssemblyCheck check;
            check.mode = mode;
            check.flat = variant;
            check.frontFace = variant ? GL_CW : GL_CCW;
            EXPECT_TRUE(checkAssembly(prims(), want, check)) << (variant ? "flat, CW" : "smooth, CCW");
        }
    }
}

TEST_P(SameGeometryTest, YieldsTheSameLitPrimitivesAndStateAsImmediateMode) {
    const auto [path, variant] = GetParam();
    resetRichState(variant);
    const std::vector<double> initial = snapshot();
    drawAllImmediate();
    const std::vector<Prim> want = prims();
    const std::vector<double> wantState = snapshot();
    ASSERT_EQ(err(), kNoError);
    ASSERT_GT(want.size(), 50u);

    resetRichState(variant);
    const GLuint base = glGenLists(40);
    ASSERT_NE(base, 0u);
    switch (path) {
        case Path::Compile: {
            glNewList(base, GL_COMPILE);
            drawAllImmediate();
            glEndList();
            EXPECT_EQ(err(), kNoError);
            EXPECT_EQ(glshimCaptureCount(cap_), 0) << "GL_COMPILE executes nothing";
            EXPECT_EQ(snapshot(), initial) << "GL_COMPILE changes no state";
            resetRichState(variant);
            glCallList(base);
            break;
        }
        case Path::CompileAndExecuteWhileCompiling:
        case Path::CompileAndExecuteReplayed: {
            glNewList(base, GL_COMPILE_AND_EXECUTE);
            drawAllImmediate();
            glEndList();
            if (path == Path::CompileAndExecuteReplayed) {
                EXPECT_EQ(prims(), want) << "while compiling";
                EXPECT_EQ(snapshot(), wantState);
                resetRichState(variant);
                glCallList(base);
            }
            break;
        }
        case Path::CallListsWithListBase: {
            GLubyte offsets[10];
            for (std::size_t m = 0; m < kAllModes.size(); ++m) {
                glNewList(base + 20 + static_cast<GLuint>(m), GL_COMPILE);
                drawScript(kAllModes[m], richScript(kAllModes[m]));
                glEndList();
                offsets[m] = static_cast<GLubyte>(m);
            }
            resetRichState(variant);
            glListBase(base + 20);
            glCallLists(10, GL_UNSIGNED_BYTE, offsets);
            glListBase(0);
            break;
        }
        case Path::NestedLists: {
            // base+1..+10: one mode each; base+11: calls them; base: calls base+11 through base+12.
            for (std::size_t m = 0; m < kAllModes.size(); ++m) {
                glNewList(base + 1 + static_cast<GLuint>(m), GL_COMPILE);
                drawScript(kAllModes[m], richScript(kAllModes[m]));
                glEndList();
            }
            glNewList(base + 11, GL_COMPILE);
            for (GLuint m = 0; m < 10; ++m) glCallList(base + 1 + m);
            glEndList();
            glNewList(base + 12, GL_COMPILE);
            glCallList(base + 11);
            glEndList();
            glNewList(base, GL_COMPILE);
            glCallList(base + 12);
            glEndList();
            resetRichState(variant);
            glCallList(base);
            break;
        }
        case Path::BodyListsInsideImmediateBeginEnd: {
            for (std::size_t m = 0; m < kAllModes.size(); ++m) {
                glNewList(base + 1 + static_cast<GLuint>(m), GL_COMPILE);
                issue(richScript(kAllModes[m]));
                glEndList();
            }
            resetRichState(variant);
            for (std::size_t m = 0; m < kAllModes.size(); ++m) {
                glBegin(kAllModes[m]);
                glCallList(base + 1 + static_cast<GLuint>(m));
                glEnd();
            }
            break;
        }
        case Path::BeginAndEndInSeparateLists: {
            // A list may hold a glBegin whose glEnd comes later, from another list (GL 2.1 §5.4:
            // the commands execute in order as if called directly).
            for (std::size_t m = 0; m < kAllModes.size(); ++m) {
                const auto halves = splitBeforeVertex(richScript(kAllModes[m]), 4);
                glNewList(base + 1 + static_cast<GLuint>(2 * m), GL_COMPILE);
                glBegin(kAllModes[m]);
                issue(halves.first);
                glEndList();
                glNewList(base + 2 + static_cast<GLuint>(2 * m), GL_COMPILE);
                issue(halves.second);
                glEnd();
                glEndList();
            }
            resetRichState(variant);
            for (GLuint m = 0; m < 10; ++m) {
                glCallList(base + 1 + 2 * m);
                glCallList(base + 2 + 2 * m);
            }
            break;
        }
        case Path::ListBlockCallingABodyList:
        case Path::ImmediateBlockCallingABodyList: {
            // The middle vertices come from a called list; the outer block's own attribute
            // commands before and after the call keep their places in the command order.
            for (std::size_t m = 0; m < kAllModes.size(); ++m) {
                const Script s = richScript(kAllModes[m]);
                const auto [head, rest] = splitBeforeVertex(s, 3);
                const auto [middle, tail] = splitBeforeVertex(rest, 3);
                glNewList(base + 1 + static_cast<GLuint>(2 * m), GL_COMPILE);
                issue(middle);
                glEndList();
                auto outer = [&, head = head, tail = tail, m] {
                    glBegin(kAllModes[m]);
                    issue(head);
                    glCallList(base + 1 + static_cast<GLuint>(2 * m));
                    issue(tail);
                    glEnd();
                };
                if (path == Path::ListBlockCallingABodyList) {
                    glNewList(base + 2 + static_cast<GLuint>(2 * m), GL_COMPILE);
                    outer();
                    glEndList();
                } else {
                    const std::function<void()> f = outer;
                    bodies_.push_back(f);
                }
            }
            resetRichState(variant);
            if (path == Path::ListBlockCallingABodyList) {
                for (GLuint m = 0; m < 10; ++m) glCallList(base + 2 + 2 * m);
            } else {
                for (const auto& f : bodies_) f();
            }
            break;
        }
    }
    EXPECT_EQ(err(), kNoError);
    const std::vector<Prim> got = prims();
    // The same GL primitives with the same lit vertices, however a quad is split (the split
    // of a quad is the implementation's; glshim follows Mesa, which splits quads differently
    // in display lists).
    const auto gotGroups = canonicalGroups(got), wantGroups = canonicalGroups(want);
    EXPECT_EQ(gotGroups.size(), wantGroups.size()) << "GL primitives";
    for (std::size_t i = 0; i < gotGroups.size() && i < wantGroups.size(); ++i)
        if (!(gotGroups[i] == wantGroups[i])) {
            ADD_FAILURE() << pathName(path) << ": GL primitive " << i << " (from " << modeName(wantGroups[i].mode)
                          << ") differs from immediate mode";
            break;
        }
    // Every primitive that is not a split quad is exactly the immediate one.
    std::vector<Prim> gotRest, wantRest;
    for (const Prim& p : got)
        if (p.sourceMode != GL_QUADS) gotRest.push_back(p);
    for (const Prim& p : want)
        if (p.sourceMode != GL_QUADS) wantRest.push_back(p);
    if (gotRest != wantRest) {
        std::size_t i = 0;
        while (i < gotRest.size() && i < wantRest.size() && gotRest[i] == wantRest[i]) ++i;
        ADD_FAILURE() << pathName(path) << ": first difference at primitive " << i << "\n  got  "
                      << (i < gotRest.size() ? ::testing::PrintToString(gotRest[i]) : "<none>") << "\n  want "
                      << (i < wantRest.size() ? ::testing::PrintToString(wantRest[i]) : "<none>");
    }
    // And each mode's output is valid on its own: decomposition, colors, faces, edge flags.
    std::vector<std::vector<LitRef>> refs;
    onRef([&] {
        resetRichState(variant);
        for (GLenum mode : kAllModes) refs.push_back(evaluate(richScript(mode)));
    });
    for (std::size_t m = 0; m < kAllModes.size(); ++m) {
        std::vector<Prim> mine;
        for (const Prim& p : got)
            if (p.sourceMode == kAllModes[m]) mine.push_back(p);
        AssemblyCheck check;
        check.mode = kAllModes[m];
        check.flat = variant;
        check.frontFace = variant ? GL_CW : GL_CCW;
        EXPECT_TRUE(checkAssembly(mine, refs[m], check)) << pathName(path);
    }
    EXPECT_EQ(snapshot(), wantState) << "state after the " << pathName(path) << " path";
}

std::string sameName(const ::testing::TestParamInfo<std::tuple<Path, bool>>& info) {
    return std::string(pathName(std::get<0>(info.param))) + (std::get<1>(info.param) ? "_FlatCW" : "_SmoothCCW");
}

INSTANTIATE_TEST_SUITE_P(
    Paths, SameGeometryTest,
    ::testing::Combine(::testing::Values(Path::Compile, Path::CompileAndExecuteWhileCompiling,
                                         Path::CompileAndExecuteReplayed, Path::CallListsWithListBase,
                                         Path::NestedLists, Path::BodyListsInsideImmediateBeginEnd,
                                         Path::BeginAndEndInSeparateLists, Path::ListBlockCallingABodyList,
                                         Path::ImmediateBlockCallingABodyList),
                       ::testing::Bool()),
    sameName);

}  // namespace
}  // namespace glshim::test::geom
