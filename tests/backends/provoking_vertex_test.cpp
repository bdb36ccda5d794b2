// glProvokingVertex (GL 3.2 §2.19, Table 2.15) in glshim's own assembly of lit, flat-shaded
// primitives: under GL_FIRST_VERTEX_CONVENTION each primitive takes its first vertex's colors
// (quads too where the driver says they follow the convention), under the default the last.
// The lit colors here are exactly the vertex colors (color material on the emission, every
// other term 0), so the frames can be compared pixel for pixel with Mesa's own flat shading of
// the same vertices, unlit, with the same convention.
#include <GL/gl.h>
#include <GL/glext.h>
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "common/gl_contexts.hpp"
#include "glshim/glshim.h"

namespace {

constexpr int kSize = 48;

struct Vtx {
    float x, y, r, g, b;
};

// Vertices for `mode`: distinct colors, primitives that do not overlap.
std::vector<Vtx> vertices(GLenum mode) {
    std::vector<Vtx> v;
    auto color = [](int i) {
        return Vtx{0, 0, static_cast<float>((i * 37) % 11) / 10.0f, static_cast<float>((i * 53) % 7) / 6.0f,
                   static_cast<float>((i * 19) % 5) / 4.0f};
    };
    auto add = [&](float x, float y) {
        Vtx c = color(static_cast<int>(v.size()));
        c.x = x;
        c.y = y;
        v.push_back(c);
    };
    switch (mode) {
        case GL_LINES:
        case GL_TRIANGLES:
        case GL_QUADS:
            for (int k = 0; k < 4; ++k) {
                const float x0 = -0.9f + 0.45f * static_cast<float>(k);
                if (mode == GL_LINES) {
                    add(x0, -0.8f);
                    add(x0 + 0.3f, 0.7f);
                } else if (mode == GL_TRIANGLES) {
                    add(x0, -0.8f);
                    add(x0 + 0.4f, -0.8f);
                    add(x0 + 0.2f, 0.8f);
                } else {
                    add(x0, -0.8f);
                    add(x0 + 0.4f, -0.8f);
                    add(x0 + 0.4f, 0.8f);
                    add(x0, 0.8f);
                }
            }
            break;
        case GL_LINE_STRIP:
        case GL_LINE_LOOP:
            for (int k = 0; k < 6; ++k) add(-0.8f + 0.3f * static_cast<float>(k), k % 2 ? 0.7f : -0.7f);
            break;
        case GL_TRIANGLE_STRIP:
        case GL_QUAD_STRIP:
            for (int k = 0; k < 8; ++k) add(-0.9f + 0.25f * static_cast<float>(k / 2), k % 2 ? 0.8f : -0.8f);
            break;
        case GL_TRIANGLE_FAN:
        case GL_POLYGON:
            add(0.0f, 0.0f);
            for (int k = 0; k < 7; ++k) {
                const double a = 0.3 + 0.8 * k;
                add(static_cast<float>(0.9 * std::cos(a)), static_cast<float>(0.9 * std::sin(a)));
            }
            if (mode == GL_POLYGON) v.erase(v.begin());  // convex: the points on the circle
            break;
        default: break;
    }
    return v;
}

struct Gl {
    void (*begin)(GLenum);
    void (*end)();
    void (*color3f)(GLfloat, GLfloat, GLfloat);
    void (*vertex2f)(GLfloat, GLfloat);
    void (*shadeModel)(GLenum);
    void (*provokingVertex)(GLenum);
    void (*clear)(GLbitfield);
    void (*readPixels)(GLint, GLint, GLsizei, GLsizei, GLenum, GLenum, void*);
};

std::vector<unsigned char> frame(const Gl& gl, GLenum mode, GLenum convention) {
    gl.shadeModel(GL_FLAT);
    gl.provokingVertex(convention);
    gl.clear(GL_COLOR_BUFFER_BIT);
    gl.begin(mode);
    for (const Vtx& v : vertices(mode)) {
        gl.color3f(v.r, v.g, v.b);
        gl.vertex2f(v.x, v.y);
    }
    gl.end();
    std::vector<unsigned char> p(4 * kSize * kSize);
    gl.readPixels(0, 0, kSize, kSize, GL_RGBA, GL_UNSIGNED_BYTE, p.data());
    return p;
}

using glshim::test::driverProc;

constexpr GLenum kModes[] = {GL_LINES,          GL_LINE_STRIP,   GL_LINE_LOOP, GL_TRIANGLES, GL_TRIANGLE_STRIP,
                             GL_TRIANGLE_FAN,   GL_QUADS,        GL_QUAD_STRIP, GL_POLYGON};
constexpr GLenum kConventions[] = {GL_FIRST_VERTEX_CONVENTION, GL_LAST_VERTEX_CONVENTION};

TEST(ProvokingVertex, GlshimsLitFlatPrimitivesTakeTheConventionsVertexAsMesaDoes) {
    // Mesa's frames: a plain OSMesa context, no glshim context current, lighting off.
    std::vector<std::vector<unsigned char>> mesa;
    {
        const glshim::test::MesaContext context(kSize, kSize);
        ASSERT_TRUE(context.ok());
        const Gl gl{driverProc<void (*)(GLenum)>("glBegin"),
                    driverProc<void (*)()>("glEnd"),
                    driverProc<void (*)(GLfloat, GLfloat, GLfloat)>("glColor3f"),
                    driverProc<void (*)(GLfloat, GLfloat)>("glVertex2f"),
                    driverProc<void (*)(GLenum)>("glShadeModel"),
                    driverProc<void (*)(GLenum)>("glProvokingVertex"),
                    driverProc<void (*)(GLbitfield)>("glClear"),
                    driverProc<void (*)(GLint, GLint, GLsizei, GLsizei, GLenum, GLenum, void*)>("glReadPixels")};
        ASSERT_TRUE(gl.begin && gl.provokingVertex && gl.readPixels);
        for (GLenum mode : kModes)
            for (GLenum convention : kConventions) mesa.push_back(frame(gl, mode, convention));
    }

    GlshimContextDesc desc{GLSHIM_BACKEND_FORWARD, kSize, kSize};
    GlshimContext* ctx = glshimCreateContext(&desc);
    ASSERT_NE(ctx, nullptr);
    glshimMakeCurrent(ctx);
    // Lit: color material on the emission, no ambient, no light: the lit color is the vertex color.
    const GLfloat zero[4] = {0, 0, 0, 1};
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, zero);
    glMaterialfv(GL_FRONT_AND_BACK, GL_AMBIENT, zero);
    glColorMaterial(GL_FRONT_AND_BACK, GL_EMISSION);
    glEnable(GL_COLOR_MATERIAL);
    glEnable(GL_LIGHTING);
    const Gl gl{&glBegin, &glEnd, &glColor3f, &glVertex2f, &glShadeModel, &glProvokingVertex, &glClear, &glReadPixels};
    std::size_t i = 0;
    for (GLenum mode : kModes)
        for (GLenum convention : kConventions) {
            const auto got = frame(gl, mode, convention);
            EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));
            std::size_t differ = 0, drawn = 0;
            for (std::size_t k = 0; k < got.size(); k += 4) {
                drawn += (mesa[i][k] | mesa[i][k + 1] | mesa[i][k + 2]) != 0;
                differ += got[k] != mesa[i][k] || got[k + 1] != mesa[i][k + 1] || got[k + 2] != mesa[i][k + 2];
            }
            EXPECT_GT(drawn, std::size_t{20}) << "mode 0x" << std::hex << mode;
            EXPECT_EQ(differ, 0u) << "mode 0x" << std::hex << mode << ", "
                                  << (convention == GL_FIRST_VERTEX_CONVENTION ? "first" : "last")
                                  << "-vertex convention: " << std::dec << differ << " of " << drawn << " pixels";
            ++i;
        }
    glshimMakeCurrent(nullptr);
    glshimDestroyContext(ctx);
}

}  // namespace
