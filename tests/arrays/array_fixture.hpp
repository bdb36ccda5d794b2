// GoogleTest fixture for the client-array tests: a capture-backend context and helpers to compare lit primitives.
#pragma once

#include <GL/gl.h>
#include <GL/glext.h>
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <vector>

#include "glshim/glshim.h"

namespace glshim::test {

// One vertex as a test specifies it, before conversion (the immediate-mode reference uses it).
struct Vtx {
    float pos[4] = {0, 0, 0, 1};
    float normal[3] = {0, 0, 1};
    float color[4] = {1, 1, 1, 1};
    float secondary[3] = {0, 0, 0};
    float tex[4] = {0, 0, 0, 1};
    bool edge = true;
};

// A captured draw, copied out of the context.
struct Draw {
    unsigned primitive = 0;
    unsigned sourceMode = 0;
    int flat = 0;
    int separateSpecular = 0;
    std::vector<GlshimCapturedVertex> vertices;
};

// The draws a capture context recorded, copied out of it.
inline std::vector<Draw> capturedDraws(GlshimContext* ctx) {
    std::vector<Draw> out;
    const int n = glshimCaptureCount(ctx);
    for (int i = 0; i < n; ++i) {
        GlshimCapturedDraw d{};
        if (!glshimCaptureGet(ctx, i, &d)) continue;
        Draw o;
        o.primitive = d.primitive;
        o.sourceMode = d.source_mode;
        o.flat = d.flat;
        o.separateSpecular = d.separate_specular;
        o.vertices.assign(d.vertices, d.vertices + d.vertex_count);
        out.push_back(std::move(o));
    }
    return out;
}

// Which attributes a test feeds from arrays (the others stay current values).
enum Attr : unsigned { kNormal = 1, kColor = 2, kSecondary = 4, kTex = 8, kEdge = 16 };
constexpr unsigned kAllAttribs = kNormal | kColor | kSecondary | kTex | kEdge;

class ArrayTest : public ::testing::Test {
protected:
    void SetUp() override {
        GlshimContextDesc desc{GLSHIM_BACKEND_CAPTURE, 64, 64};
        ctx_ = glshimCreateContext(&desc);
        ASSERT_NE(ctx_, nullptr);
        ASSERT_EQ(glshimMakeCurrent(ctx_), 1);
    }
    void TearDown() override {
        glshimMakeCurrent(nullptr);
        glshimDestroyContext(ctx_);
    }

    std::vector<Draw> captured() const { return capturedDraws(ctx_); }
    // All captured vertices of all draws, in order; then clears the record.
    std::vector<Draw> take() {
        std::vector<Draw> d = captured();
        glshimCaptureClear(ctx_);
        return d;
    }
    static std::vector<GlshimCapturedVertex> flatten(const std::vector<Draw>& draws) {
        std::vector<GlshimCapturedVertex> v;
        for (const Draw& d : draws) v.insert(v.end(), d.vertices.begin(), d.vertices.end());
        return v;
    }
    GlshimStats stats() const {
        GlshimStats s{};
        glshimGetStats(ctx_, &s);
        return s;
    }

    // The immediate-mode sequence a draw stands for: the attributes in `attrs` set per vertex.
    static void immediate(GLenum mode, const std::vector<Vtx>& vs, unsigned attrs) {
        glBegin(mode);
        for (const Vtx& v : vs) {
            if (attrs & kNormal) glNormal3fv(v.normal);
            if (attrs & kColor) glColor4fv(v.color);
            if (attrs & kSecondary) glSecondaryColor3fv(v.secondary);
            if (attrs & kTex) glTexCoord4fv(v.tex);
            if (attrs & kEdge) glEdgeFlag(v.edge ? GL_TRUE : GL_FALSE);
            glVertex4fv(v.pos);
        }
        glEnd();
    }

    GlshimContext* ctx_ = nullptr;
};

inline void expectSameVertex(const GlshimCapturedVertex& a, const GlshimCapturedVertex& b) {
    for (int k = 0; k < 4; ++k) {
        EXPECT_EQ(a.position[k], b.position[k]) << "position " << k;
        EXPECT_EQ(a.color[k], b.color[k]) << "color " << k;
        EXPECT_EQ(a.secondary_color[k], b.secondary_color[k]) << "secondary " << k;
        EXPECT_EQ(a.tex_coord[k], b.tex_coord[k]) << "tex " << k;
    }
    EXPECT_EQ(a.edge_flag, b.edge_flag);
}

// The same lit primitive stream, draw by draw and vertex by vertex, bit for bit.
inline void expectSameDraws(const std::vector<Draw>& a, const std::vector<Draw>& b) {
    ASSERT_EQ(a.size(), b.size());
    for (std::size_t i = 0; i < a.size(); ++i) {
        SCOPED_TRACE(testing::Message() << "draw " << i);
        EXPECT_EQ(a[i].primitive, b[i].primitive);
        EXPECT_EQ(a[i].sourceMode, b[i].sourceMode);
        EXPECT_EQ(a[i].flat, b[i].flat);
        EXPECT_EQ(a[i].separateSpecular, b[i].separateSpecular);
        ASSERT_EQ(a[i].vertices.size(), b[i].vertices.size());
        for (std::size_t j = 0; j < a[i].vertices.size(); ++j) {
            SCOPED_TRACE(testing::Message() << "vertex " << j);
            expectSameVertex(a[i].vertices[j], b[i].vertices[j]);
        }
    }
}

// Writes element i of `values` (each `comps` components of T) at i * stride.
template <typename T>
std::vector<std::uint8_t> packArray(const std::vector<T>& values, int comps, int stride) {
    const std::size_t count = values.size() / static_cast<std::size_t>(comps);
    const std::size_t s = stride ? static_cast<std::size_t>(stride) : sizeof(T) * static_cast<std::size_t>(comps);
    std::vector<std::uint8_t> out(count == 0 ? 0 : s * (count - 1) + sizeof(T) * static_cast<std::size_t>(comps), 0xCD);
    for (std::size_t i = 0; i < count; ++i)
        std::memcpy(out.data() + i * s, values.data() + i * static_cast<std::size_t>(comps),
                    sizeof(T) * static_cast<std::size_t>(comps));
    return out;
}

// A lighting setup whose result depends on every attribute: one positional light, two-sided,
// separate specular, and a material with all terms.
inline void litScene() {
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    const float pos[4] = {0.5f, 1.0f, 2.0f, 1.0f};
    const float amb[4] = {0.1f, 0.05f, 0.02f, 1.0f};
    const float dif[4] = {0.8f, 0.7f, 0.6f, 1.0f};
    const float spe[4] = {0.5f, 0.5f, 0.5f, 1.0f};
    glLightfv(GL_LIGHT0, GL_POSITION, pos);
    glLightfv(GL_LIGHT0, GL_AMBIENT, amb);
    glLightfv(GL_LIGHT0, GL_DIFFUSE, dif);
    glLightfv(GL_LIGHT0, GL_SPECULAR, spe);
    glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_TRUE);
    glLightModeli(GL_LIGHT_MODEL_COLOR_CONTROL, GL_SEPARATE_SPECULAR_COLOR);
    const float ms[4] = {0.9f, 0.9f, 0.9f, 1.0f};
    glMaterialfv(GL_FRONT_AND_BACK, GL_SPECULAR, ms);
    glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, 12.0f);
}

// n vertices with distinct positions (a fan-friendly ring inside the view), normals, colors,
// secondary colors, texture coordinates and alternating edge flags.
inline std::vector<Vtx> makeVertices(int n, float seed = 0.0f) {
    std::vector<Vtx> vs(static_cast<std::size_t>(n));
    for (int i = 0; i < n; ++i) {
        Vtx& v = vs[static_cast<std::size_t>(i)];
        const float t = static_cast<float>(i) + seed;
        v.pos[0] = 0.8f * static_cast<float>(((i * 7) % 13) - 6) / 6.0f;
        v.pos[1] = 0.8f * static_cast<float>(((i * 5) % 11) - 5) / 5.0f;
        v.pos[2] = -0.1f * static_cast<float>(i % 3);
        v.pos[3] = 1.0f;
        v.normal[0] = 0.3f * static_cast<float>((i % 5) - 2);
        v.normal[1] = 0.2f * static_cast<float>((i % 3) - 1);
        v.normal[2] = 1.0f - 0.05f * static_cast<float>(i % 7);
        v.color[0] = 0.1f + 0.07f * static_cast<float>(i % 9);
        v.color[1] = 0.9f - 0.05f * static_cast<float>(i % 11);
        v.color[2] = 0.5f + 0.03f * t - 0.3f * static_cast<float>(i % 2);
        v.color[3] = 0.25f + 0.05f * static_cast<float>(i % 4);
        v.secondary[0] = 0.05f * static_cast<float>(i % 6);
        v.secondary[1] = 0.3f;
        v.secondary[2] = 0.02f * t;
        v.tex[0] = 0.1f * t;
        v.tex[1] = -0.2f * t;
        v.tex[2] = 0.5f;
        v.tex[3] = 1.0f + 0.01f * t;
        v.edge = (i % 3) != 1;
    }
    return vs;
}

// Separate float arrays of makeVertices' attributes, for pointers.
struct Columns {
    std::vector<float> pos, normal, color, secondary, tex;
    std::vector<GLboolean> edge;
    explicit Columns(const std::vector<Vtx>& vs) {
        for (const Vtx& v : vs) {
            pos.insert(pos.end(), v.pos, v.pos + 4);
            normal.insert(normal.end(), v.normal, v.normal + 3);
            color.insert(color.end(), v.color, v.color + 4);
            secondary.insert(secondary.end(), v.secondary, v.secondary + 3);
            tex.insert(tex.end(), v.tex, v.tex + 4);
            edge.push_back(v.edge ? GL_TRUE : GL_FALSE);
        }
    }
    // Points the arrays of `attrs` (and the vertex array) at these columns and enables them.
    void bind(unsigned attrs) const {
        glEnableClientState(GL_VERTEX_ARRAY);
        glVertexPointer(4, GL_FLOAT, 0, pos.data());
        if (attrs & kNormal) {
            glEnableClientState(GL_NORMAL_ARRAY);
            glNormalPointer(GL_FLOAT, 0, normal.data());
        }
        if (attrs & kColor) {
            glEnableClientState(GL_COLOR_ARRAY);
            glColorPointer(4, GL_FLOAT, 0, color.data());
        }
        if (attrs & kSecondary) {
            glEnableClientState(GL_SECONDARY_COLOR_ARRAY);
            glSecondaryColorPointer(3, GL_FLOAT, 0, secondary.data());
        }
        if (attrs & kTex) {
            glEnableClientState(GL_TEXTURE_COORD_ARRAY);
            glTexCoordPointer(4, GL_FLOAT, 0, tex.data());
        }
        if (attrs & kEdge) {
            glEnableClientState(GL_EDGE_FLAG_ARRAY);
            glEdgeFlagPointer(0, edge.data());
        }
    }
};

inline void disableAllArrays() {
    for (GLenum cap : {GL_VERTEX_ARRAY, GL_NORMAL_ARRAY, GL_COLOR_ARRAY, GL_SECONDARY_COLOR_ARRAY, GL_TEXTURE_COORD_ARRAY,
                       GL_EDGE_FLAG_ARRAY, GL_INDEX_ARRAY, GL_FOG_COORD_ARRAY})
        glDisableClientState(cap);
}

// Table 2.9 conversions, computed independently of the library.
inline float normSigned(double c, int bits) { return static_cast<float>((2.0 * c + 1.0) / (std::ldexp(1.0, bits) - 1.0)); }
inline float normUnsigned(double c, int bits) { return static_cast<float>(c / (std::ldexp(1.0, bits) - 1.0)); }

}  // namespace glshim::test
