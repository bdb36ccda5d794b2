// DrawArrays the forward backend hands the driver in the program's own mode, from the program's
// own position, texture coordinate and edge flag arrays (backends::DirectDraw): the pixels, the
// counts and the driver state must be those of glshim's own assembly of the same vertices.
#include <GL/gl.h>
#include <GL/glext.h>
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

#include "common/gl_contexts.hpp"
#include "glshim/glshim.h"

namespace {

constexpr int kSize = 48;

struct Scene {
    int positionSize = 3;
    std::vector<GLfloat> positions;  // positionSize floats per vertex
    std::vector<GLfloat> normals;
    std::vector<GLfloat> texCoords;  // 2 floats per vertex
    std::vector<GLfloat> colors;     // 4 floats per vertex
    std::vector<GLboolean> edges;
    std::size_t count() const { return positions.size() / static_cast<std::size_t>(positionSize); }
};

// n vertices spread over the viewport with normals and colors that differ from vertex to
// vertex, so each primitive's colors vary across it. With 4-component positions, w varies
// (the same points in clip space, lit from another eye-space position).
Scene scene(std::size_t n, int positionSize = 3) {
    Scene s;
    s.positionSize = positionSize;
    for (std::size_t i = 0; i < n; ++i) {
        const double t = static_cast<double>(i);
        const auto x = static_cast<GLfloat>(std::sin(t * 1.7) * 0.9), y = static_cast<GLfloat>(std::cos(t * 2.3) * 0.9);
        const auto z = static_cast<GLfloat>(std::sin(t) * 0.5);
        if (positionSize == 4) {
            const GLfloat w = (i % 3 == 0) ? 1.0f : (i % 3 == 1) ? 0.5f : 2.0f;
            s.positions.insert(s.positions.end(), {x * w, y * w, z * w, w});
        } else {
            s.positions.insert(s.positions.end(), {x, y, z});
        }
        const auto nx = static_cast<GLfloat>(std::sin(t * 0.7)), ny = static_cast<GLfloat>(std::cos(t * 1.1));
        s.normals.insert(s.normals.end(), {nx, ny, 1.0f});
        s.texCoords.insert(s.texCoords.end(), {x, y});
        s.colors.insert(s.colors.end(), {0.5f + 0.5f * nx, 0.5f + 0.5f * ny, 0.8f, 1.0f});
        s.edges.push_back((i % 3) != 1 ? GL_TRUE : GL_FALSE);
    }
    return s;
}

// What the arrays carry besides positions, and how they are lit.
struct Inputs {
    bool normals = true;       // a normal array (else the current normal)
    bool colors = false;       // a color array
    bool lighting = true;      // else the colors are only clamped
    bool colorMaterial = false;
    const char* name = "";
};

void lightScene() {
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glEnable(GL_LIGHT1);
    glEnable(GL_NORMALIZE);
    const GLfloat dir[4] = {0.3f, 0.5f, 1.0f, 0.0f}, point[4] = {-0.5f, 0.2f, 1.5f, 1.0f};
    const GLfloat red[4] = {1.0f, 0.3f, 0.2f, 1.0f}, spec[4] = {0.9f, 0.9f, 0.7f, 1.0f};
    glLightfv(GL_LIGHT0, GL_POSITION, dir);
    glLightfv(GL_LIGHT1, GL_POSITION, point);
    glLightfv(GL_LIGHT1, GL_DIFFUSE, red);
    glLightf(GL_LIGHT1, GL_LINEAR_ATTENUATION, 0.4f);
    glMaterialfv(GL_FRONT_AND_BACK, GL_SPECULAR, spec);
    glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, 12.0f);
}

// A current glshim context of kSize × kSize.
struct Context : glshim::test::CurrentContext {
    explicit Context(GlshimBackend backend) : CurrentContext(backend, kSize, kSize) {}
};

void setArrays(const Scene& s, bool texCoords, bool edges, const Inputs& in = {}) {
    glEnableClientState(GL_VERTEX_ARRAY);
    glVertexPointer(s.positionSize, GL_FLOAT, 0, s.positions.data());
    if (in.normals) {
        glEnableClientState(GL_NORMAL_ARRAY);
        glNormalPointer(GL_FLOAT, 0, s.normals.data());
    }
    if (in.colors) {
        glEnableClientState(GL_COLOR_ARRAY);
        glColorPointer(4, GL_FLOAT, 0, s.colors.data());
    }
    if (texCoords) {
        glEnableClientState(GL_TEXTURE_COORD_ARRAY);
        glTexCoordPointer(2, GL_FLOAT, 0, s.texCoords.data());
    }
    if (edges) {
        glEnableClientState(GL_EDGE_FLAG_ARRAY);
        glEdgeFlagPointer(0, s.edges.data());
    }
}

// The same vertices one by one: glshim's own assembly, whatever the backend.
void drawImmediate(GLenum mode, const Scene& s, bool texCoords, bool edges, const Inputs& in = {}) {
    glBegin(mode);
    for (std::size_t i = 0; i < s.count(); ++i) {
        if (in.normals) glNormal3fv(&s.normals[3 * i]);
        if (in.colors) glColor4fv(&s.colors[4 * i]);
        if (texCoords) glTexCoord2fv(&s.texCoords[2 * i]);
        if (edges) glEdgeFlag(s.edges[i]);
        if (s.positionSize == 4)
            glVertex4fv(&s.positions[4 * i]);
        else
            glVertex3fv(&s.positions[3 * i]);
    }
    glEnd();
    if (edges) glEdgeFlag(GL_TRUE);
}

// All of s's vertices in one mode, as glDrawArrays of the arrays (arrays: a direct draw) or
// through glshim's own assembly (glBegin/glEnd).
void drawAll(bool arrays, GLenum mode, const Scene& s, bool edges, const Inputs& in = {}) {
    if (arrays) {
        setArrays(s, false, edges, in);
        glDrawArrays(mode, 0, static_cast<GLsizei>(s.count()));
    } else {
        drawImmediate(mode, s, false, edges, in);
    }
}

std::vector<unsigned char> pixels() {
    std::vector<unsigned char> rgba(4 * kSize * kSize);
    EXPECT_EQ(glshimReadPixels(0, 0, kSize, kSize, rgba.data()), 1);
    return rgba;
}

// Pixels that differ, and the largest difference of one channel.
struct Difference {
    int pixels = 0, largest = 0;
};
Difference compare(const std::vector<unsigned char>& a, const std::vector<unsigned char>& b) {
    Difference d;
    for (std::size_t i = 0; i < a.size(); i += 4) {
        int worst = 0;
        for (std::size_t k = 0; k < 4; ++k) worst = std::max(worst, std::abs(int{a[i + k]} - int{b[i + k]}));
        d.pixels += worst != 0;
        d.largest = std::max(d.largest, worst);
    }
    return d;
}

int litPixels(const std::vector<unsigned char>& rgba) {
    int n = 0;
    for (std::size_t i = 0; i < rgba.size(); i += 4) n += (rgba[i] | rgba[i + 1] | rgba[i + 2]) != 0;
    return n;
}

// Draws once with glDrawArrays (draw(true): a direct draw) and once through glshim's assembly
// (draw(false)), each in a fresh forward context after setup(), and expects the same pixels,
// something drawn, and no error.
template <typename Setup, typename Draw>
void expectSamePixels(Setup setup, Draw draw) {
    std::vector<unsigned char> out[2];  // [0]: assembled, [1]: direct
    for (const bool arrays : {true, false}) {
        Context ctx(GLSHIM_BACKEND_FORWARD);
        ASSERT_NE(ctx.c, nullptr);
        setup();
        glClear(GL_COLOR_BUFFER_BIT);
        draw(arrays);
        EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));
        out[arrays ? 1 : 0] = pixels();
    }
    EXPECT_GT(litPixels(out[0]), 0) << "the scene draws something";
    const Difference d = compare(out[1], out[0]);
    EXPECT_EQ(d.pixels, 0) << "largest channel difference " << d.largest;
}

struct ModeCase {
    GLenum mode;
    const char* name;
};
const ModeCase kModes[] = {{GL_POINTS, "points"},
                           {GL_LINES, "lines"},
                           {GL_LINE_STRIP, "line_strip"},
                           {GL_LINE_LOOP, "line_loop"},
                           {GL_TRIANGLES, "triangles"},
                           {GL_TRIANGLE_STRIP, "triangle_strip"},
                           {GL_TRIANGLE_FAN, "triangle_fan"},
                           {GL_QUADS, "quads"},
                           {GL_QUAD_STRIP, "quad_strip"},
                           {GL_POLYGON, "polygon"}};

// Every mode, smooth and one-sided (a direct draw), as separate draws and as polygons of
// outlines, lit from each kind of input the evaluators read in place or gather (3- and
// 4-component positions, a normal array or the current normal, color material from a color
// array) and unlit: glDrawArrays gives the pixels glBegin/glEnd of the same vertices gives.
TEST(DirectDraw, EveryModeDrawsWhatAssemblyDraws) {
    const Inputs inputs[] = {{true, false, true, false, "lit, normal array"},
                             {false, false, true, false, "lit, current normal"},
                             {true, true, true, true, "lit, color material"},
                             {true, true, false, false, "unlit color array"}};
    for (const int positionSize : {3, 4})
    for (const Inputs& in : inputs)
    for (const bool outline : {false, true}) {
        const Scene s = scene(24, positionSize);
        for (const ModeCase& m : kModes) {
            SCOPED_TRACE(std::string(m.name) + (outline ? " as outlines, " : ", ") + in.name + ", positions of " +
                         std::to_string(positionSize));
            expectSamePixels(
                [&] {
                    lightScene();
                    if (!in.lighting) glDisable(GL_LIGHTING);
                    if (in.colorMaterial) glEnable(GL_COLOR_MATERIAL);
                    glNormal3f(0.3f, -0.2f, 1.0f);
                    glLightModeli(GL_LIGHT_MODEL_COLOR_CONTROL, GL_SEPARATE_SPECULAR_COLOR);
                    if (outline) glPolygonMode(GL_FRONT_AND_BACK, GL_LINE);
                },
                [&](bool arrays) { drawAll(arrays, m.mode, s, outline, in); });
        }
    }
}

// Unlit colors out of [0, 1], NaN and −0 among them, reach the driver clamped as glshim's own
// assembly clamps them (NaN → 0).
TEST(DirectDraw, UnlitColorsAreClampedAsAssemblyClampsThem) {
    Scene s = scene(40, 4);
    const float odd[] = {std::nanf(""), -0.0f, -0.5f, 2.0f, 1.0f, 0.25f, -INFINITY, INFINITY};
    for (std::size_t i = 0; i < s.colors.size(); ++i) s.colors[i] = odd[(i * 3 + i / 4) % 8];
    const Inputs unlit{true, true, false, false, "unlit"};
    for (const GLenum mode : {GL_POINTS, GL_TRIANGLES}) {
        SCOPED_TRACE(mode);
        expectSamePixels([] { glPointSize(3.0f); }, [&](bool arrays) { drawAll(arrays, mode, s, false, unlit); });
    }
}

// Strips and fans ignore edge flags (GL 2.1 §2.6.2), the current one included: every edge of their
// outlines is drawn, as glshim's assembly draws them.
TEST(DirectDraw, StripOutlinesIgnoreTheCurrentEdgeFlag) {
    const Scene s = scene(12);
    for (const GLenum mode : {GL_TRIANGLE_STRIP, GL_TRIANGLE_FAN}) {
        SCOPED_TRACE(mode);
        expectSamePixels(
            [] {
                lightScene();
                glPolygonMode(GL_FRONT_AND_BACK, GL_LINE);
                glEdgeFlag(GL_FALSE);
            },
            [&](bool arrays) {
                drawAll(arrays, mode, s, false);
                GLboolean edge = GL_TRUE;
                glGetBooleanv(GL_EDGE_FLAG, &edge);
                EXPECT_EQ(edge, GL_FALSE) << "the program's edge flag is kept";
            });
    }
}

// The counts a program reads with glshimGetStats are those of glshim's own assembly (a capture
// context, which never draws directly), for every mode and for counts that leave a partial
// primitive, and for draws longer than one chunk of the direct path.
TEST(DirectDraw, CountsAreThoseOfAssembly) {
    for (const std::size_t n : {std::size_t{1}, std::size_t{2}, std::size_t{3}, std::size_t{5}, std::size_t{7},
                                std::size_t{200003}}) {
        const Scene s = scene(n);
        for (const ModeCase& m : kModes) {
            SCOPED_TRACE(std::string(m.name) + " of " + std::to_string(n));
            GlshimStats stats[2] = {};
            const GlshimBackend backends[2] = {GLSHIM_BACKEND_FORWARD, GLSHIM_BACKEND_CAPTURE};
            for (int b = 0; b < 2; ++b) {
                Context ctx(backends[b]);
                ASSERT_NE(ctx.c, nullptr);
                lightScene();
                setArrays(s, true, false);
                glshimResetStats(ctx.c);
                glDrawArrays(m.mode, 0, static_cast<GLsizei>(n));
                ASSERT_EQ(glshimGetStats(ctx.c, &stats[b]), 1);
            }
            EXPECT_EQ(stats[0].primitives, stats[1].primitives);
            EXPECT_EQ(stats[0].vertices_submitted, stats[1].vertices_submitted);
            EXPECT_EQ(stats[0].vertices_lit, stats[1].vertices_lit);
            EXPECT_EQ(stats[0].draws, stats[1].draws);
        }
    }
}

// A draw longer than one chunk, with a texture coordinate array and an offset first vertex:
// each chunk starts at its own vertex of every array.
// One point per pixel, each lit differently: a draw of more vertices than one batch whose inputs
// are all read in place (packed xyzw positions and normals, with and without a color array under
// color material) is lit in one call; every vertex's color must reach its own pixel, as
// glBegin/glEnd of the same points gives it.
TEST(DirectDraw, PointsReadInPlaceKeepEveryVertexsColor) {
    Scene s;
    s.positionSize = 4;
    for (int y = 0; y < kSize; ++y)
        for (int x = 0; x < kSize; ++x) {
            const double t = static_cast<double>(y * kSize + x);
            const auto px = static_cast<GLfloat>((x + 0.5) / kSize * 2.0 - 1.0), py = static_cast<GLfloat>((y + 0.5) / kSize * 2.0 - 1.0);
            s.positions.insert(s.positions.end(), {px, py, 0.0f, 1.0f});
            const auto nx = static_cast<GLfloat>(std::sin(t * 0.37)), ny = static_cast<GLfloat>(std::cos(t * 0.53));
            s.normals.insert(s.normals.end(), {nx, ny, 0.6f});
            s.colors.insert(s.colors.end(), {0.5f + 0.5f * ny, 0.3f, 0.5f + 0.5f * nx, 1.0f});
        }
    ASSERT_GT(s.count(), 2u * 1024u);  // more than two batches
    for (const bool colorMaterial : {false, true}) {
        SCOPED_TRACE(colorMaterial ? "color material" : "material");
        Inputs in;
        in.colors = colorMaterial;
        expectSamePixels(
            [&] {
                lightScene();
                if (colorMaterial) glEnable(GL_COLOR_MATERIAL);
            },
            [&](bool arrays) { drawAll(arrays, GL_POINTS, s, false, in); });
    }
}

// The driver reads texture coordinates and edge flags from the program's arrays itself: glshim
// copies neither, so a draw with them, whose other inputs are read in place, is lit in one
// evaluator call per chunk like one without them (not one per 1024-vertex batch of copies).
TEST(DirectDraw, TexCoordAndEdgeFlagArraysAreLeftToTheDriver) {
    const Scene s = scene(3 * 1500, 4);  // packed xyzw positions and xyz normals
    for (const GLenum mode : {GL_POINTS, GL_TRIANGLES}) {
        SCOPED_TRACE(mode);
        for (const bool withArrays : {false, true}) {
            SCOPED_TRACE(withArrays ? "texture coordinate and edge flag arrays" : "neither");
            Context ctx(GLSHIM_BACKEND_FORWARD);
            ASSERT_NE(ctx.c, nullptr);
            lightScene();
            setArrays(s, withArrays, withArrays);
            glshimResetStats(ctx.c);
            glDrawArrays(mode, 0, static_cast<GLsizei>(s.count()));
            GlshimStats st{};
            ASSERT_EQ(glshimGetStats(ctx.c, &st), 1);
            EXPECT_EQ(st.vertices_lit, s.count());
            EXPECT_EQ(st.lighting_batches, 1u);
            EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));
        }
    }
}

TEST(DirectDraw, LongDrawsWithAnOffsetMatchAssembly) {
    const std::size_t n = 3 * 70001;
    const Scene s = scene(n + 9, 4);  // packed xyzw: read in place from the offset
    for (const GLenum mode : {GL_POINTS, GL_TRIANGLES, GL_TRIANGLE_STRIP}) {
        SCOPED_TRACE(mode);
        expectSamePixels(
            [] {
                lightScene();
                // Texture coordinates reach the driver: a texture shows them in the pixels.
                GLuint tex = 0;
                glGenTextures(1, &tex);
                glBindTexture(GL_TEXTURE_2D, tex);
                std::vector<unsigned char> checker(4 * 8 * 8);
                for (int i = 0; i < 64; ++i)
                    for (int k = 0; k < 4; ++k) checker[4 * i + k] = ((i / 8 + i % 8) % 2) ? 255 : 60;
                glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 8, 8, 0, GL_RGBA, GL_UNSIGNED_BYTE, checker.data());
                glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
                glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
                glEnable(GL_TEXTURE_2D);
            },
            [&](bool arrays) {
                if (arrays) {
                    setArrays(s, true, false);
                    glDrawArrays(mode, 9, static_cast<GLsizei>(n));
                } else {
                    Scene tail;
                    tail.positionSize = 4;
                    tail.positions.assign(s.positions.begin() + 36, s.positions.end());
                    tail.normals.assign(s.normals.begin() + 27, s.normals.end());
                    tail.texCoords.assign(s.texCoords.begin() + 18, s.texCoords.end());
                    drawImmediate(mode, tail, true, false);
                }
            });
    }
}

}  // namespace
