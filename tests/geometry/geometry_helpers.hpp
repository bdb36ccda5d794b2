// Geometry test helpers: a capture context with a reference twin, vertex command scripts, and the spec's primitive tables (GL 2.1 §2.6.1, §2.14.1, §2.14.7 Table 2.12).
#pragma once

#include <GL/gl.h>
#include <GL/glext.h>
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstddef>
#include <functional>
#include <sstream>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "glshim/glshim.h"

namespace glshim::test::geom {

using Vec4 = std::array<float, 4>;

// One captured vertex, copied out of the capture record.
struct Vtx {
    Vec4 pos{};
    Vec4 color{};
    Vec4 secondary{};
    Vec4 tex{};
    bool edge = true;
    bool operator==(const Vtx&) const = default;
};

// One independent primitive handed to the backend.
struct Prim {
    GLenum type = GL_POINTS;
    GLenum sourceMode = GL_POINTS;
    bool flat = false;
    std::vector<Vtx> v;
    bool operator==(const Prim&) const = default;
};

inline std::string str(const Vec4& v) {
    std::ostringstream os;
    os.precision(9);
    os << "(" << v[0] << ", " << v[1] << ", " << v[2] << ", " << v[3] << ")";
    return os.str();
}

inline void PrintTo(const Prim& p, std::ostream* os) {
    *os << "prim type 0x" << std::hex << p.type << " from 0x" << p.sourceMode << std::dec << (p.flat ? " flat" : "")
        << " [";
    for (const Vtx& v : p.v)
        *os << " {pos" << str(v.pos) << " col" << str(v.color) << " sec" << str(v.secondary) << " tex" << str(v.tex)
            << " edge " << v.edge << "}";
    *os << " ]";
}

// Every primitive recorded by a capture context, in order; the record is cleared.
inline std::vector<Prim> takePrims(GlshimContext* ctx) {
    std::vector<Prim> out;
    const int n = glshimCaptureCount(ctx);
    for (int d = 0; d < n; ++d) {
        GlshimCapturedDraw draw{};
        if (!glshimCaptureGet(ctx, d, &draw)) {
            ADD_FAILURE() << "glshimCaptureGet failed for draw " << d;
            continue;
        }
        const int per = draw.primitive == GL_POINTS ? 1 : draw.primitive == GL_LINES ? 2 : 3;
        EXPECT_TRUE(draw.primitive == GL_POINTS || draw.primitive == GL_LINES || draw.primitive == GL_TRIANGLES)
            << "captured primitive 0x" << std::hex << draw.primitive;
        EXPECT_EQ(draw.vertex_count % per, 0) << "a draw holds a partial primitive";
        for (int i = 0; i + per <= draw.vertex_count; i += per) {
            Prim p;
            p.type = draw.primitive;
            p.sourceMode = draw.source_mode;
            p.flat = draw.flat != 0;
            for (int k = 0; k < per; ++k) {
                const GlshimCapturedVertex& c = draw.vertices[i + k];
                Vtx v;
                for (std::size_t j = 0; j < 4; ++j) {
                    v.pos[j] = c.position[j];
                    v.color[j] = c.color[j];
                    v.secondary[j] = c.secondary_color[j];
                    v.tex[j] = c.tex_coord[j];
                }
                v.edge = c.edge_flag != 0;
                p.v.push_back(v);
            }
            out.push_back(std::move(p));
        }
    }
    glshimCaptureClear(ctx);
    return out;
}

inline GlshimStats stats(GlshimContext* ctx) {
    GlshimStats s{};
    EXPECT_EQ(glshimGetStats(ctx, &s), 1);
    return s;
}

// A capture context (current during the test) and a null reference context with which the
// expected lit colors are computed by glshimLightVertices after the same state calls.
class CaptureTest : public ::testing::Test {
protected:
    void SetUp() override {
        GlshimContextDesc capDesc{GLSHIM_BACKEND_CAPTURE, 64, 64};
        GlshimContextDesc refDesc{GLSHIM_BACKEND_NULL, 64, 64};
        cap_ = glshimCreateContext(&capDesc);
        ref_ = glshimCreateContext(&refDesc);
        ASSERT_NE(cap_, nullptr);
        ASSERT_NE(ref_, nullptr);
        ASSERT_EQ(glshimMakeCurrent(cap_), 1);
    }
    void TearDown() override {
        glshimMakeCurrent(nullptr);
        glshimDestroyContext(cap_);
        glshimDestroyContext(ref_);
    }
    // Runs f with the reference context current.
    void onRef(const std::function<void()>& f) {
        glshimMakeCurrent(ref_);
        f();
        glshimMakeCurrent(cap_);
    }
    // Runs f on the capture context, then on the reference context.
    void onBoth(const std::function<void()>& f) {
        f();
        onRef(f);
    }
    std::vector<Prim> prims() { return takePrims(cap_); }

    GlshimContext* cap_ = nullptr;
    GlshimContext* ref_ = nullptr;
};

// ---- Scripts: the per-vertex commands between glBegin and glEnd ----------------------------

enum class OpKind { Color, Normal, Secondary, TexCoord, EdgeFlag, Material, Vertex };

struct Op {
    OpKind kind = OpKind::Vertex;
    Vec4 v{0, 0, 0, 1};
    GLenum face = 0;
    GLenum pname = 0;
};
using Script = std::vector<Op>;

inline Op color(float r, float g, float b, float a = 1.0f) { return {OpKind::Color, {r, g, b, a}}; }
inline Op normal(float x, float y, float z) { return {OpKind::Normal, {x, y, z, 0}}; }
inline Op secondary(float r, float g, float b) { return {OpKind::Secondary, {r, g, b, 1}}; }
inline Op texCoord(float s, float t, float r = 0.0f, float q = 1.0f) { return {OpKind::TexCoord, {s, t, r, q}}; }
inline Op edgeFlag(bool e) { return {OpKind::EdgeFlag, {e ? 1.0f : 0.0f, 0, 0, 0}}; }
inline Op material(GLenum face, GLenum pname, Vec4 v) { return {OpKind::Material, v, face, pname}; }
inline Op vertex(float x, float y, float z = 0.0f, float w = 1.0f) { return {OpKind::Vertex, {x, y, z, w}}; }

// Issues the script's GL calls on the current context.
inline void issue(const Script& s) {
    for (const Op& op : s) {
        switch (op.kind) {
            case OpKind::Color: glColor4fv(op.v.data()); break;
            case OpKind::Normal: glNormal3fv(op.v.data()); break;
            case OpKind::Secondary: glSecondaryColor3fv(op.v.data()); break;
            case OpKind::TexCoord: glTexCoord4fv(op.v.data()); break;
            case OpKind::EdgeFlag: glEdgeFlag(op.v[0] != 0.0f ? GL_TRUE : GL_FALSE); break;
            case OpKind::Material: glMaterialfv(op.face, op.pname, op.v.data()); break;
            case OpKind::Vertex: glVertex4fv(op.v.data()); break;
        }
    }
}

inline void drawScript(GLenum mode, const Script& s) {
    glBegin(mode);
    issue(s);
    glEnd();
}

// A vertex as the reference evaluator lights it: both sides' colors.
struct LitRef {
    Vec4 pos{}, fp{}, fs{}, bp{}, bs{}, tex{};
    bool edge = true;
};

// Lights a vertex with the current context's state and current values (glshimLightVertices,
// the reference evaluator), taking the normal, texture coordinate and edge flag from the
// current values.
inline LitRef lightCurrent(const Vec4& pos) {
    LitRef r;
    r.pos = pos;
    float n[3] = {0, 0, 0};
    glGetFloatv(GL_CURRENT_NORMAL, n);
    glGetFloatv(GL_CURRENT_TEXTURE_COORDS, r.tex.data());
    GLboolean e = GL_TRUE;
    glGetBooleanv(GL_EDGE_FLAG, &e);
    r.edge = e != GL_FALSE;
    EXPECT_EQ(glshimLightVertices(1, pos.data(), n, nullptr, r.fp.data(), r.fs.data(), r.bp.data(), r.bs.data()), 0u);
    return r;
}

// Evaluates a script on the current (reference) context: its attribute and material commands
// are applied in order outside Begin/End, and each vertex is lit when it is specified.
inline std::vector<LitRef> evaluate(const Script& s) {
    std::vector<LitRef> out;
    for (const Op& op : s) {
        if (op.kind == OpKind::Vertex) {
            out.push_back(lightCurrent(op.v));
        } else {
            issue({op});
        }
    }
    EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));
    return out;
}

// ---- The spec's primitive tables ------------------------------------------------------------

// One primitive GL forms from a Begin/End sequence: its vertices in boundary order (the order
// that fixes its orientation) and its provoking vertex (Table 2.12, last-vertex convention).
struct GlPrim {
    std::vector<int> idx;
    int provoking = 0;
};

inline std::vector<GlPrim> glPrimitives(GLenum mode, int n) {
    std::vector<GlPrim> p;
    switch (mode) {
        case GL_POINTS:
            for (int i = 0; i < n; ++i) p.push_back({{i}, i});
            break;
        case GL_LINES:
            for (int i = 0; 2 * i + 1 < n; ++i) p.push_back({{2 * i, 2 * i + 1}, 2 * i + 1});
            break;
        case GL_LINE_STRIP:
        case GL_LINE_LOOP:
            for (int i = 0; i + 1 < n; ++i) p.push_back({{i, i + 1}, i + 1});
            if (mode == GL_LINE_LOOP && n >= 2) p.push_back({{n - 1, 0}, 0});  // closing segment: vertex 1
            break;
        case GL_TRIANGLES:
            for (int i = 0; 3 * i + 2 < n; ++i) p.push_back({{3 * i, 3 * i + 1, 3 * i + 2}, 3 * i + 2});
            break;
        case GL_TRIANGLE_STRIP:
            // Odd triangles are oriented (i+1, i, i+2) so a strip keeps one orientation.
            for (int i = 0; i + 2 < n; ++i)
                p.push_back(
                    {(i % 2 == 0) ? std::vector<int>{i, i + 1, i + 2} : std::vector<int>{i + 1, i, i + 2}, i + 2});
            break;
        case GL_TRIANGLE_FAN:
            for (int i = 0; i + 2 < n; ++i) p.push_back({{0, i + 1, i + 2}, i + 2});
            break;
        case GL_QUADS:
            for (int i = 0; 4 * i + 3 < n; ++i) p.push_back({{4 * i, 4 * i + 1, 4 * i + 2, 4 * i + 3}, 4 * i + 3});
            break;
        case GL_QUAD_STRIP:
            // Quad i is the polygon 2i, 2i+1, 2i+3, 2i+2 (Figure 2.4); provoking vertex 2i+2 (1-based).
            for (int i = 0; 2 * i + 3 < n; ++i) p.push_back({{2 * i, 2 * i + 1, 2 * i + 3, 2 * i + 2}, 2 * i + 3});
            break;
        case GL_POLYGON:
            if (n >= 3) {
                GlPrim poly;
                for (int i = 0; i < n; ++i) poly.idx.push_back(i);
                poly.provoking = 0;
                p.push_back(poly);
            }
            break;
        default: break;
    }
    return p;
}

inline const std::array<GLenum, 10> kAllModes = {GL_POINTS,     GL_LINES,          GL_LINE_STRIP,   GL_LINE_LOOP,
                                                 GL_TRIANGLES,  GL_TRIANGLE_STRIP, GL_TRIANGLE_FAN, GL_QUADS,
                                                 GL_QUAD_STRIP, GL_POLYGON};

inline const char* modeName(GLenum m) {
    switch (m) {
        case GL_POINTS: return "POINTS";
        case GL_LINES: return "LINES";
        case GL_LINE_STRIP: return "LINE_STRIP";
        case GL_LINE_LOOP: return "LINE_LOOP";
        case GL_TRIANGLES: return "TRIANGLES";
        case GL_TRIANGLE_STRIP: return "TRIANGLE_STRIP";
        case GL_TRIANGLE_FAN: return "TRIANGLE_FAN";
        case GL_QUADS: return "QUADS";
        case GL_QUAD_STRIP: return "QUAD_STRIP";
        case GL_POLYGON: return "POLYGON";
        default: return "?";
    }
}

// ---- Checking assembled output against the spec ---------------------------------------------

// Window coordinates of an object-space point (GL 2.1 §2.11, §2.12), in double.
inline glm::dvec2 toWindow(const glm::dmat4& mvp, const std::array<double, 4>& vp, const Vec4& p) {
    const glm::dvec4 c = mvp * glm::dvec4(p[0], p[1], p[2], p[3]);
    return {(c.x / c.w + 1.0) * 0.5 * vp[2] + vp[0], (c.y / c.w + 1.0) * 0.5 * vp[3] + vp[1]};
}

inline double signedArea(const std::vector<glm::dvec2>& w) {
    double a = 0.0;
    for (std::size_t i = 0; i < w.size(); ++i) {
        const glm::dvec2& p = w[i];
        const glm::dvec2& q = w[(i + 1) % w.size()];
        a += p.x * q.y - q.x * p.y;
    }
    return 0.5 * a;
}

struct AssemblyCheck {
    GLenum mode = GL_POINTS;
    bool flat = false;
    GLenum frontFace = GL_CCW;
    glm::dmat4 mvp{1.0};
    std::array<double, 4> viewport{0, 0, 64, 64};
    // Optional: the orientation (> 0: counter-clockwise on screen) of a polygon given by its
    // object-space vertices, for polygons the plain window-space formula cannot judge (w ≤ 0).
    std::function<double(const std::vector<Vec4>&)> orientation;
    float colorTolerance = 1e-5f;
};

inline bool near4(const Vec4& a, const Vec4& b, float tol) {
    for (std::size_t k = 0; k < 4; ++k)
        if (!(std::fabs(a[k] - b[k]) <= tol)) return false;
    return true;
}

// Checks `got` against what GL makes of the vertices `in` under mode: the primitives of the
// spec's table in order; polygons of k vertices as k − 2 triangles made of their own vertices,
// covering the same window area with the same orientation, every boundary edge once; colors of
// the provoking vertex (flat) or of each vertex (smooth), of the side the polygon's facing
// selects (points and lines: front); texture coordinates per vertex; edge flags of boundary
// edges from their first vertex (independent triangles, quads, polygons), true for strips and
// fans, false on diagonals.
inline ::testing::AssertionResult checkAssembly(const std::vector<Prim>& got, const std::vector<LitRef>& in,
                                                const AssemblyCheck& c) {
    const auto gl = glPrimitives(c.mode, static_cast<int>(in.size()));
    std::size_t o = 0;
    for (std::size_t j = 0; j < gl.size(); ++j) {
        const GlPrim& gp = gl[j];
        const std::size_t k = gp.idx.size();
        const GLenum type = k == 1 ? GL_POINTS : k == 2 ? GL_LINES : GL_TRIANGLES;
        const std::size_t count = k >= 3 ? k - 2 : 1;
        std::vector<glm::dvec2> win;
        std::vector<Vec4> obj;
        for (int i : gp.idx) {
            win.push_back(toWindow(c.mvp, c.viewport, in[static_cast<std::size_t>(i)].pos));
            obj.push_back(in[static_cast<std::size_t>(i)].pos);
        }
        const double area = k >= 3 ? signedArea(win) : 0.0;
        const double orient = k >= 3 ? (c.orientation ? c.orientation(obj) : area) : 0.0;
        const bool front = k < 3 || (c.frontFace == GL_CCW ? orient > 0.0 : orient < 0.0);
        double sumAbs = 0.0;
        std::vector<int> boundaryUse(k, 0);
        auto next = [&](int local) { return static_cast<int>((static_cast<std::size_t>(local) + 1) % k); };
        for (std::size_t t = 0; t < count; ++t, ++o) {
            auto fail = [&]() {
                return ::testing::AssertionFailure()
                       << modeName(c.mode) << " n=" << in.size() << " GL primitive " << j << " output " << t << ": ";
            };
            if (o >= got.size()) return fail() << "missing (only " << got.size() << " primitives)";
            const Prim& p = got[o];
            if (p.type != type) return fail() << "type 0x" << std::hex << p.type << ", expected 0x" << type;
            if (p.sourceMode != c.mode) return fail() << "source mode 0x" << std::hex << p.sourceMode;
            if (p.flat != c.flat) return fail() << "flat flag " << p.flat;
            std::vector<int> local(p.v.size(), -1);
            for (std::size_t q = 0; q < p.v.size(); ++q) {
                for (std::size_t l = 0; l < k; ++l)
                    if (in[static_cast<std::size_t>(gp.idx[l])].pos == p.v[q].pos) local[q] = static_cast<int>(l);
                if (local[q] < 0)
                    return fail() << "vertex " << q << " at " << str(p.v[q].pos) << " is not one of its vertices";
                const LitRef& own = in[static_cast<std::size_t>(gp.idx[static_cast<std::size_t>(local[q])])];
                const LitRef& src = c.flat ? in[static_cast<std::size_t>(gp.provoking)] : own;
                const Vec4& col = front ? src.fp : src.bp;
                const Vec4& sec = front ? src.fs : src.bs;
                if (!near4(p.v[q].color, col, c.colorTolerance))
                    return fail() << "vertex " << q << " color " << str(p.v[q].color) << ", expected " << str(col)
                                  << (front ? " (front" : " (back") << (c.flat ? ", provoking vertex)" : ")");
                if (!near4(p.v[q].secondary, sec, c.colorTolerance))
                    return fail() << "vertex " << q << " secondary " << str(p.v[q].secondary) << ", expected "
                                  << str(sec);
                if (p.v[q].tex != own.tex)
                    return fail() << "vertex " << q << " texcoord " << str(p.v[q].tex) << ", expected " << str(own.tex);
            }
            if (k < 3) {
                if (k == 2 && local[0] == local[1]) return fail() << "a line from one vertex twice";
                if (k == 2 && !(local[0] == 0 && local[1] == 1) && !(local[0] == 1 && local[1] == 0))
                    return fail() << "wrong endpoints";
                continue;
            }
            if (local[0] == local[1] || local[1] == local[2] || local[0] == local[2])
                return fail() << "a triangle uses one vertex twice";
            std::vector<glm::dvec2> tw;
            for (const Vtx& v : p.v) tw.push_back(toWindow(c.mvp, c.viewport, v.pos));
            const double ta = signedArea(tw);
            sumAbs += std::fabs(ta);
            const double eps = 1e-9 * (1.0 + std::fabs(area));
            if (std::fabs(area) > eps && std::fabs(ta) > eps && (ta > 0.0) != (area > 0.0))
                return fail() << "orientation flipped (area " << ta << " in a polygon of area " << area << ")";
            for (std::size_t e = 0; e < 3; ++e) {
                const int a = local[e];
                const int b = local[(e + 1) % 3];
                const bool forward = b == next(a);
                const bool backward = a == next(b);
                if (forward) ++boundaryUse[static_cast<std::size_t>(a)];
                if (backward) ++boundaryUse[static_cast<std::size_t>(b)];
                bool want = true;
                switch (c.mode) {
                    case GL_TRIANGLES:
                    case GL_QUADS:
                    case GL_POLYGON:
                        want = forward
                                   ? in[static_cast<std::size_t>(gp.idx[static_cast<std::size_t>(a)])].edge
                                   : (backward ? in[static_cast<std::size_t>(gp.idx[static_cast<std::size_t>(b)])].edge
                                               : false);
                        break;
                    case GL_QUAD_STRIP: want = forward || backward; break;
                    default: want = true; break;  // strips and fans: every edge is a boundary edge
                }
                if (p.v[e].edge != want)
                    return fail() << "edge flag of edge " << e << " (local " << a << "->" << b << ") is " << p.v[e].edge
                                  << ", expected " << want;
            }
        }
        if (k >= 3) {
            if (std::fabs(sumAbs - std::fabs(area)) > 1e-7 * (1.0 + std::fabs(area)))
                return ::testing::AssertionFailure()
                       << modeName(c.mode) << " GL primitive " << j << ": triangles cover " << sumAbs
                       << ", polygon area " << std::fabs(area);
            if (std::fabs(area) > 1e-9)
                for (std::size_t l = 0; l < k; ++l)
                    if (boundaryUse[l] != 1)
                        return ::testing::AssertionFailure()
                               << modeName(c.mode) << " GL primitive " << j << ": boundary edge " << l << " used "
                               << boundaryUse[l] << " times";
        }
    }
    if (o != got.size())
        return ::testing::AssertionFailure()
               << modeName(c.mode) << " n=" << in.size() << ": " << got.size() - o << " extra primitives";
    return ::testing::AssertionSuccess();
}

}  // namespace glshim::test::geom
