// Instanced, base-vertex and indirect draws (GL 3.1–4.3 in the compatibility profile) with
// fixed-function lighting on: glshim lights them, with the driver's semantics. Fixed-function
// vertex processing reads no instance, so an instanced draw must give the pixels of its draw
// repeated once per instance (added up here with additive blending, so a lost or an extra instance
// shows); a base vertex those of the indices shifted by it; an indirect draw those of its direct
// form with the parameters it reads from the draw-indirect buffer or client memory. Before glshim
// owned these commands they reached the driver unlit, so every comparison is also made against
// the unlit picture. Errors: the ones the extensions and GL 4.3 §10.4 fix, and glshim's guards.
#include <GL/gl.h>
#include <GL/glext.h>
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <memory>
#include <vector>

#include "common/gl_contexts.hpp"
#include "glshim/glshim.h"

namespace {

constexpr int kSize = 40;

using glshim::test::CurrentContext;
using glshim::test::driverProc;

// 3·kTriangles vertices: triangles over the viewport whose normals differ from vertex to vertex,
// followed by kPad vertices no index below reaches without a base vertex.
constexpr int kTriangles = 12;
constexpr int kPad = 5;

struct Mesh {
    std::vector<GLfloat> positions, normals;
};

Mesh mesh() {
    Mesh m;
    const int n = 3 * kTriangles + kPad;
    for (int i = 0; i < n; ++i) {
        const double t = i;
        m.positions.insert(m.positions.end(), {static_cast<GLfloat>(std::sin(t * 1.7) * 0.9),
                                               static_cast<GLfloat>(std::cos(t * 2.3) * 0.9),
                                               static_cast<GLfloat>(std::sin(t) * 0.5)});
        m.normals.insert(m.normals.end(), {static_cast<GLfloat>(std::sin(t * 0.7)),
                                           static_cast<GLfloat>(std::cos(t * 1.1)), 1.0f});
    }
    return m;
}

// A dim lit scene (so three instances added up stay below saturation), additive blending.
void setUp(const Mesh& m, bool lighting) {
    glViewport(0, 0, kSize, kSize);
    glClearColor(0, 0, 0, 0);
    glClear(GL_COLOR_BUFFER_BIT);
    glEnable(GL_BLEND);
    glBlendFunc(GL_ONE, GL_ONE);
    const GLfloat ambient[4] = {0.02f, 0.02f, 0.02f, 1.0f};
    const GLfloat dir[4] = {0.3f, 0.5f, 1.0f, 0.0f}, point[4] = {-0.5f, 0.2f, 1.5f, 1.0f};
    const GLfloat diffuse0[4] = {0.25f, 0.2f, 0.1f, 1.0f}, diffuse1[4] = {0.05f, 0.2f, 0.25f, 1.0f};
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, ambient);
    glLightfv(GL_LIGHT0, GL_POSITION, dir);
    glLightfv(GL_LIGHT0, GL_DIFFUSE, diffuse0);
    glLightfv(GL_LIGHT1, GL_POSITION, point);
    glLightfv(GL_LIGHT1, GL_DIFFUSE, diffuse1);
    glEnable(GL_LIGHT0);
    glEnable(GL_LIGHT1);
    glEnable(GL_NORMALIZE);
    glColor4f(0.3f, 0.3f, 0.3f, 1.0f);  // what an unlit draw shows
    if (lighting)
        glEnable(GL_LIGHTING);
    else
        glDisable(GL_LIGHTING);
    glEnableClientState(GL_VERTEX_ARRAY);
    glEnableClientState(GL_NORMAL_ARRAY);
    glVertexPointer(3, GL_FLOAT, 0, m.positions.data());
    glNormalPointer(GL_FLOAT, 0, m.normals.data());
}

std::vector<unsigned char> pixels() {
    std::vector<unsigned char> p(4 * kSize * kSize);
    glReadPixels(0, 0, kSize, kSize, GL_RGBA, GL_UNSIGNED_BYTE, p.data());
    return p;
}

std::size_t lit(const std::vector<unsigned char>& p) {
    std::size_t n = 0;
    for (std::size_t i = 0; i < p.size(); i += 4) n += (p[i] | p[i + 1] | p[i + 2]) != 0;
    return n;
}

// Indices of every triangle, in order.
std::vector<GLuint> indices() {
    std::vector<GLuint> idx;
    for (GLuint i = 0; i < 3 * kTriangles; ++i) idx.push_back(i);
    return idx;
}

class InstancedDraws : public ::testing::TestWithParam<GlshimBackend> {
protected:
    void SetUp() override {
        ctx_ = std::make_unique<CurrentContext>(GetParam(), kSize, kSize);
        ASSERT_NE(ctx_->c, nullptr);
        m_ = mesh();
    }
    void TearDown() override { ctx_.reset(); }

    // The picture of `draw` issued in the scene, lit or not.
    template <typename F>
    std::vector<unsigned char> picture(bool lighting, F&& draw) {
        setUp(m_, lighting);
        draw();
        EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));
        return pixels();
    }
    // Three glDrawArrays of every triangle, lit: what three instances must give.
    std::vector<unsigned char> threeDraws(bool lighting = true) {
        return picture(lighting, [] {
            for (int k = 0; k < 3; ++k) glDrawArrays(GL_TRIANGLES, 0, 3 * kTriangles);
        });
    }
    void expectLitLike(const std::vector<unsigned char>& got, const std::vector<unsigned char>& want) {
        ASSERT_GT(lit(want), std::size_t{50});
        EXPECT_EQ(got, want);
        EXPECT_NE(got, threeDraws(false)) << "the draw reached the driver unlit";
    }

    std::unique_ptr<CurrentContext> ctx_;
    Mesh m_;
};

TEST_P(InstancedDraws, DrawArraysInstancedIsTheDrawOncePerInstance) {
    const auto want = threeDraws();
    expectLitLike(picture(true, [] { glDrawArraysInstanced(GL_TRIANGLES, 0, 3 * kTriangles, 3); }), want);
    expectLitLike(picture(true, [] { glDrawArraysInstancedARB(GL_TRIANGLES, 0, 3 * kTriangles, 3); }), want);
    // The base instance offsets instanced attributes only: fixed function reads none.
    expectLitLike(picture(true, [] { glDrawArraysInstancedBaseInstance(GL_TRIANGLES, 0, 3 * kTriangles, 3, 7); }),
                  want);
    // One instance is the draw itself; none draws nothing.
    const auto once = picture(true, [] { glDrawArrays(GL_TRIANGLES, 0, 3 * kTriangles); });
    EXPECT_EQ(picture(true, [] { glDrawArraysInstanced(GL_TRIANGLES, 0, 3 * kTriangles, 1); }), once);
    EXPECT_EQ(lit(picture(true, [] { glDrawArraysInstanced(GL_TRIANGLES, 0, 3 * kTriangles, 0); })), 0u);
}

TEST_P(InstancedDraws, DrawElementsInstancedAndBaseVertexFormsAreLit) {
    const auto want = threeDraws();
    const std::vector<GLuint> idx = indices();
    expectLitLike(picture(true, [&] { glDrawElementsInstanced(GL_TRIANGLES, 3 * kTriangles, GL_UNSIGNED_INT, idx.data(), 3); }),
                  want);
    expectLitLike(picture(true, [&] {
                      glDrawElementsInstancedBaseInstance(GL_TRIANGLES, 3 * kTriangles, GL_UNSIGNED_INT, idx.data(), 3, 2);
                  }),
                  want);
    // Indices 0 … and a base vertex of kPad name the vertices kPad … (the padding the plain
    // indices never reach among them).
    const GLsizei nPad = 3 * kTriangles;
    std::vector<GLuint> fromPad, direct;
    for (GLsizei i = 0; i < nPad; ++i) {
        fromPad.push_back(static_cast<GLuint>(i));
        direct.push_back(static_cast<GLuint>(i + kPad));
    }
    const auto wantShifted = picture(true, [&] {
        for (int k = 0; k < 3; ++k) glDrawElements(GL_TRIANGLES, nPad, GL_UNSIGNED_INT, direct.data());
    });
    ASSERT_GT(lit(wantShifted), std::size_t{50});
    EXPECT_EQ(picture(true, [&] {
                  for (int k = 0; k < 3; ++k) glDrawElementsBaseVertex(GL_TRIANGLES, nPad, GL_UNSIGNED_INT, fromPad.data(), kPad);
              }),
              wantShifted);
    EXPECT_EQ(picture(true, [&] {
                  glDrawElementsInstancedBaseVertex(GL_TRIANGLES, nPad, GL_UNSIGNED_INT, fromPad.data(), 3, kPad);
              }),
              wantShifted);
    EXPECT_EQ(picture(true, [&] {
                  glDrawElementsInstancedBaseVertexBaseInstance(GL_TRIANGLES, nPad, GL_UNSIGNED_INT, fromPad.data(), 3,
                                                                kPad, 1);
              }),
              wantShifted);
    EXPECT_EQ(picture(true, [&] {
                  for (int k = 0; k < 3; ++k)
                      glDrawRangeElementsBaseVertex(GL_TRIANGLES, 0, 3 * kTriangles, nPad, GL_UNSIGNED_INT, fromPad.data(),
                                                    kPad);
              }),
              wantShifted);
    const GLsizei counts[3] = {nPad, nPad, nPad};
    const void* const lists[3] = {fromPad.data(), fromPad.data(), fromPad.data()};
    const GLint bases[3] = {kPad, kPad, kPad};
    EXPECT_EQ(picture(true, [&] { glMultiDrawElementsBaseVertex(GL_TRIANGLES, counts, GL_UNSIGNED_INT, lists, 3, bases); }),
              wantShifted);
    EXPECT_NE(wantShifted, picture(false, [&] {
                  for (int k = 0; k < 3; ++k) glDrawElements(GL_TRIANGLES, nPad, GL_UNSIGNED_INT, direct.data());
              }));
}

TEST_P(InstancedDraws, IndirectDrawsReadTheirParametersFromTheBufferOrClientMemory) {
    const auto want = threeDraws();
    // DrawArraysIndirectCommand {count, instanceCount, first, baseInstance} at offset 16.
    const GLuint arraysCmd[8] = {0, 0, 0, 0, 3 * kTriangles, 3, 0, 0};
    GLuint buffer = 0;
    glGenBuffers(1, &buffer);
    glBindBuffer(GL_DRAW_INDIRECT_BUFFER, buffer);
    glBufferData(GL_DRAW_INDIRECT_BUFFER, sizeof arraysCmd, arraysCmd, GL_STATIC_DRAW);
    expectLitLike(picture(true, [] { glDrawArraysIndirect(GL_TRIANGLES, reinterpret_cast<const void*>(16)); }), want);
    // Three commands of one instance each, 16 bytes apart (stride 0: tightly packed).
    const GLuint three[12] = {3 * kTriangles, 1, 0, 0, 3 * kTriangles, 1, 0, 0, 3 * kTriangles, 1, 0, 0};
    glBufferData(GL_DRAW_INDIRECT_BUFFER, sizeof three, three, GL_STATIC_DRAW);
    expectLitLike(picture(true, [] { glMultiDrawArraysIndirect(GL_TRIANGLES, nullptr, 3, 0); }), want);
    glBindBuffer(GL_DRAW_INDIRECT_BUFFER, buffer);

    // DrawElementsIndirectCommand {count, instanceCount, firstIndex, baseVertex, baseInstance}:
    // the indices from the element array buffer.
    const std::vector<GLuint> idx = indices();
    GLuint elements = 0;
    glGenBuffers(1, &elements);
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, elements);
    std::vector<GLuint> withLead(4, 0);  // four leading indices firstIndex skips
    withLead.insert(withLead.end(), idx.begin(), idx.end());
    glBufferData(GL_ELEMENT_ARRAY_BUFFER, static_cast<GLsizeiptr>(withLead.size() * sizeof(GLuint)), withLead.data(),
                 GL_STATIC_DRAW);
    const GLuint elementsCmd[5] = {3 * kTriangles, 3, 4, 0, 0};
    glBindBuffer(GL_DRAW_INDIRECT_BUFFER, buffer);
    glBufferData(GL_DRAW_INDIRECT_BUFFER, sizeof elementsCmd, elementsCmd, GL_STATIC_DRAW);
    expectLitLike(picture(true, [] { glDrawElementsIndirect(GL_TRIANGLES, GL_UNSIGNED_INT, nullptr); }), want);

    // The compatibility profile reads the parameters from client memory with no buffer bound.
    glBindBuffer(GL_DRAW_INDIRECT_BUFFER, 0);
    const GLuint clientCmd[4] = {3 * kTriangles, 3, 0, 0};
    expectLitLike(picture(true, [&] { glDrawArraysIndirect(GL_TRIANGLES, clientCmd); }), want);
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, 0);
    glDeleteBuffers(1, &elements);
    glDeleteBuffers(1, &buffer);
}

TEST_P(InstancedDraws, ErrorsOfTheExtensionsAndGlshimsGuards) {
    setUp(m_, true);
    const std::vector<GLuint> idx = indices();
    glDrawArraysInstanced(GL_TRIANGLES, 0, 3, -1);
    EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_INVALID_VALUE));
    glDrawElementsInstanced(GL_TRIANGLES, 3, GL_FLOAT, idx.data(), 2);
    EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_INVALID_ENUM));
    // A base vertex that takes an index below 0 names no vertex (glshim guard).
    glDrawElementsBaseVertex(GL_TRIANGLES, 3, GL_UNSIGNED_INT, idx.data(), -1);
    EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_INVALID_OPERATION));
    // Past the arrays' end with the base vertex: as any index past a buffer's end (a buffer-backed array).
    GLuint vbo = 0;
    glGenBuffers(1, &vbo);
    glBindBuffer(GL_ARRAY_BUFFER, vbo);
    glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(m_.positions.size() * sizeof(GLfloat)), m_.positions.data(),
                 GL_STATIC_DRAW);
    glVertexPointer(3, GL_FLOAT, 0, nullptr);
    glBindBuffer(GL_ARRAY_BUFFER, 0);
    glDrawElementsBaseVertex(GL_TRIANGLES, 3, GL_UNSIGNED_INT, idx.data(), 3 * kTriangles + kPad - 2);
    EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_INVALID_OPERATION));
    glVertexPointer(3, GL_FLOAT, 0, m_.positions.data());
    glDeleteBuffers(1, &vbo);

    // Indirect: a misaligned offset, parameters past the buffer's end, no element array buffer.
    GLuint buffer = 0;
    glGenBuffers(1, &buffer);
    glBindBuffer(GL_DRAW_INDIRECT_BUFFER, buffer);
    const GLuint cmd[5] = {3, 1, 0, 0, 0};
    glBufferData(GL_DRAW_INDIRECT_BUFFER, sizeof cmd, cmd, GL_STATIC_DRAW);
    glDrawArraysIndirect(GL_TRIANGLES, reinterpret_cast<const void*>(2));
    EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_INVALID_VALUE));
    glDrawArraysIndirect(GL_TRIANGLES, reinterpret_cast<const void*>(8));
    EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_INVALID_OPERATION));
    glDrawElementsIndirect(GL_TRIANGLES, GL_UNSIGNED_INT, nullptr);
    EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_INVALID_OPERATION));
    glMultiDrawArraysIndirect(GL_TRIANGLES, nullptr, 1, 6);
    EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_INVALID_VALUE));
    // The first of two commands fits in the 20 bytes, the second does not: the call is an error
    // and draws nothing (all the commands are read before any is drawn).
    glMultiDrawArraysIndirect(GL_TRIANGLES, nullptr, 2, 0);
    EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_INVALID_OPERATION));
    glBindBuffer(GL_DRAW_INDIRECT_BUFFER, 0);
    glDeleteBuffers(1, &buffer);
    EXPECT_EQ(lit(pixels()), 0u) << "a failing draw drew";

    // Between glBegin and glEnd: GL_INVALID_OPERATION, nothing drawn.
    glBegin(GL_TRIANGLES);
    glDrawArraysInstanced(GL_TRIANGLES, 0, 3, 1);
    glEnd();
    EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_INVALID_OPERATION));
}

TEST_P(InstancedDraws, InstancedAndIndirectDrawsAreRefusedWhileCompilingBaseVertexIsCompiled) {
    setUp(m_, true);
    const std::vector<GLuint> idx = indices();
    const GLuint list = glGenLists(1);
    glNewList(list, GL_COMPILE_AND_EXECUTE);
    // ARB_draw_instanced, ARB_draw_indirect: INVALID_OPERATION during display-list compilation;
    // nothing compiled, nothing executed.
    glDrawArraysInstanced(GL_TRIANGLES, 0, 3 * kTriangles, 1);
    EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_INVALID_OPERATION));
    glDrawElementsInstancedBaseVertex(GL_TRIANGLES, 3 * kTriangles, GL_UNSIGNED_INT, idx.data(), 1, 0);
    EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_INVALID_OPERATION));
    const GLuint clientCmd[4] = {3 * kTriangles, 1, 0, 0};
    glDrawArraysIndirect(GL_TRIANGLES, clientCmd);
    EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_INVALID_OPERATION));
    glEndList();
    EXPECT_EQ(lit(pixels()), 0u);
    glCallList(list);
    EXPECT_EQ(lit(pixels()), 0u) << "the list kept a refused draw";

    // A base-vertex draw is compiled as glDrawElements is: the vertices it names at compilation.
    const auto want = picture(true, [&] { glDrawElements(GL_TRIANGLES, 3 * kTriangles - 3, GL_UNSIGNED_INT, idx.data() + 3); });
    std::vector<GLuint> zeroBased(idx.begin(), idx.end() - 3);
    setUp(m_, true);
    glNewList(list, GL_COMPILE);
    glDrawElementsBaseVertex(GL_TRIANGLES, 3 * kTriangles - 3, GL_UNSIGNED_INT, zeroBased.data(), 3);
    glEndList();
    EXPECT_EQ(lit(pixels()), 0u) << "GL_COMPILE executed the draw";
    glDisableClientState(GL_VERTEX_ARRAY);  // the list holds the vertices themselves
    glCallList(list);
    EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));
    EXPECT_EQ(pixels(), want);
    glDeleteLists(list, 1);
}

// Adjacency modes without a geometry shader draw their main vertices only (GL 3.2 compatibility
// §2.6.1: "the adjacent vertices are ignored"): each mode against its base mode of the spec's
// main vertices, written out for these counts (incomplete trailing pieces dropped).
struct Adjacency {
    GLenum mode, base;
    GLsizei n;
    std::vector<GLuint> main;
};
const std::vector<Adjacency>& adjacencyCases() {
    static const std::vector<Adjacency> cases = {
        {GL_LINES_ADJACENCY, GL_LINES, 10, {1, 2, 5, 6}},
        {GL_LINE_STRIP_ADJACENCY, GL_LINE_STRIP, 10, {1, 2, 3, 4, 5, 6, 7, 8}},
        {GL_TRIANGLES_ADJACENCY, GL_TRIANGLES, 13, {0, 2, 4, 6, 8, 10}},
        {GL_TRIANGLE_STRIP_ADJACENCY, GL_TRIANGLE_STRIP, 11, {0, 2, 4, 6, 8}},
    };
    return cases;
}

TEST_P(InstancedDraws, AdjacencyModesDrawTheirMainVerticesLit) {
    for (const Adjacency& a : adjacencyCases()) {
        SCOPED_TRACE(a.mode);
        const auto want = picture(true, [&] {
            glDrawElements(a.base, static_cast<GLsizei>(a.main.size()), GL_UNSIGNED_INT, a.main.data());
        });
        ASSERT_GT(lit(want), std::size_t{10});
        EXPECT_EQ(picture(true, [&] { glDrawArrays(a.mode, 0, a.n); }), want);
        std::vector<GLuint> all;
        for (GLuint i = 0; i < static_cast<GLuint>(a.n); ++i) all.push_back(i);
        EXPECT_EQ(picture(true, [&] { glDrawElements(a.mode, a.n, GL_UNSIGNED_INT, all.data()); }), want);
        EXPECT_EQ(picture(true, [&] { glDrawArraysInstanced(a.mode, 0, a.n, 1); }), want);
        EXPECT_NE(want, picture(false, [&] {
                      glDrawElements(a.base, static_cast<GLsizei>(a.main.size()), GL_UNSIGNED_INT, a.main.data());
                  }));
        // Too few vertices for one primitive: nothing, and no error.
        EXPECT_EQ(lit(picture(true, [&] { glDrawArrays(a.mode, 0, a.base == GL_TRIANGLES ? 5 : 3); })), 0u);
    }
}

// The same in immediate mode, between glBegin and glEnd and from a display list, smooth and
// flat under both provoking-vertex conventions (the main vertices' provoking vertex is the base
// mode's, GL 3.2 Table 2.15).
TEST_P(InstancedDraws, ImmediateAdjacencyModesDrawTheirMainVerticesLit) {
    auto immediate = [this](GLenum mode, GLsizei n, const GLuint* only) {
        glBegin(mode);
        for (GLsizei k = 0; k < n; ++k) {
            const GLuint i = only ? only[k] : static_cast<GLuint>(k);
            glNormal3fv(&m_.normals[3 * i]);
            glVertex3fv(&m_.positions[3 * i]);
        }
        glEnd();
    };
    for (const bool flat : {false, true})
        for (const GLenum convention : {GL_LAST_VERTEX_CONVENTION, GL_FIRST_VERTEX_CONVENTION}) {
            if (!flat && convention == GL_FIRST_VERTEX_CONVENTION) continue;
            glShadeModel(flat ? GL_FLAT : GL_SMOOTH);
            glProvokingVertex(convention);
            ASSERT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));
            for (const Adjacency& a : adjacencyCases()) {
                SCOPED_TRACE(::testing::Message() << a.mode << (flat ? " flat" : " smooth") << " convention " << convention);
                const auto want = picture(true, [&] { immediate(a.base, static_cast<GLsizei>(a.main.size()), a.main.data()); });
                ASSERT_GT(lit(want), std::size_t{10});
                EXPECT_EQ(picture(true, [&] { immediate(a.mode, a.n, nullptr); }), want);
                EXPECT_EQ(picture(true, [&] { glDrawArrays(a.mode, 0, a.n); }), want);
                const GLuint list = glGenLists(1);
                glNewList(list, GL_COMPILE);
                immediate(a.mode, a.n, nullptr);
                glEndList();
                EXPECT_EQ(picture(true, [&] { glCallList(list); }), want);
                glDeleteLists(list, 1);
                EXPECT_NE(want, picture(false, [&] { immediate(a.base, static_cast<GLsizei>(a.main.size()), a.main.data()); }));
                // Too few vertices for one primitive: nothing, and no error.
                EXPECT_EQ(lit(picture(true, [&] { immediate(a.mode, a.base == GL_TRIANGLES ? 5 : 3, nullptr); })), 0u);
            }
        }
    glShadeModel(GL_SMOOTH);
    glProvokingVertex(GL_LAST_VERTEX_CONVENTION);
}

// glDrawTransformFeedback* with lighting on: the vertices of the last capture, drawn lit as
// glDrawArrays(mode, 0, captured) of the arrays bound (GL 4.0 §2.17.3), on the forward backend
// over Mesa's compatibility profile. The capture is the driver's (a pass-through program writes
// the mesh's positions into a buffer), then the buffer is the vertex array of the lit draw.
class TransformFeedbackDraws : public ::testing::Test {
protected:
    void SetUp() override {
        ctx_ = std::make_unique<CurrentContext>(GLSHIM_BACKEND_FORWARD, kSize, kSize);
        ASSERT_NE(ctx_->c, nullptr);
        m_ = mesh();
        const GLuint vs = glCreateShader(GL_VERTEX_SHADER);
        const char* src = "#version 120\nvoid main() { gl_Position = gl_Vertex; }\n";
        glShaderSource(vs, 1, &src, nullptr);
        glCompileShader(vs);
        program_ = glCreateProgram();
        glAttachShader(program_, vs);
        const char* varying = "gl_Position";
        glTransformFeedbackVaryings(program_, 1, &varying, GL_INTERLEAVED_ATTRIBS);
        glLinkProgram(program_);
        glDeleteShader(vs);
        GLint linked = 0;
        glGetProgramiv(program_, GL_LINK_STATUS, &linked);
        ASSERT_EQ(linked, GL_TRUE);
        glGenBuffers(1, &buffer_);
        glBindBuffer(GL_TRANSFORM_FEEDBACK_BUFFER, buffer_);
        // Every mesh vertex to begin with, so that vertices past a capture draw something too.
        std::vector<GLfloat> all;
        for (std::size_t i = 0; i < m_.positions.size(); i += 3)
            all.insert(all.end(), {m_.positions[i], m_.positions[i + 1], m_.positions[i + 2], 1.0f});
        glBufferData(GL_TRANSFORM_FEEDBACK_BUFFER, static_cast<GLsizeiptr>(all.size() * sizeof(GLfloat)), all.data(),
                     GL_STATIC_DRAW);
        glGenTransformFeedbacks(1, &feedback_);
        ASSERT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));
    }
    void TearDown() override {
        glDeleteTransformFeedbacks(1, &feedback_);
        glDeleteBuffers(1, &buffer_);
        glDeleteProgram(program_);
        ctx_.reset();
    }
    // The first `vertices` of the mesh, captured into buffer_ through feedback_.
    void capture(GLsizei vertices) {
        setUp(m_, false);
        glUseProgram(program_);
        glBindTransformFeedback(GL_TRANSFORM_FEEDBACK, feedback_);
        glBindBufferBase(GL_TRANSFORM_FEEDBACK_BUFFER, 0, buffer_);
        glEnable(GL_RASTERIZER_DISCARD);
        glBeginTransformFeedback(GL_POINTS);
        glDrawArrays(GL_POINTS, 0, vertices);
        glEndTransformFeedback();
        glDisable(GL_RASTERIZER_DISCARD);
        glBindTransformFeedback(GL_TRANSFORM_FEEDBACK, 0);
        glUseProgram(0);
        ASSERT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));
    }
    // `draw` in the lit (or unlit) scene with buffer_ as the vertex array (4 floats a vertex).
    template <typename F>
    std::vector<unsigned char> picture(bool lighting, F&& draw) {
        setUp(m_, lighting);
        glBindBuffer(GL_ARRAY_BUFFER, buffer_);
        glVertexPointer(4, GL_FLOAT, 0, nullptr);
        glBindBuffer(GL_ARRAY_BUFFER, 0);
        draw();
        EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));
        return pixels();
    }

    std::unique_ptr<CurrentContext> ctx_;
    Mesh m_;
    GLuint program_ = 0, buffer_ = 0, feedback_ = 0;
};

TEST_F(TransformFeedbackDraws, DrawTheCapturedVerticesLit) {
    // 30 of the mesh's vertices captured: ten triangles, the last two of the twelve not.
    constexpr GLsizei kCaptured = 30;
    capture(kCaptured);
    const auto want = picture(true, [] { glDrawArrays(GL_TRIANGLES, 0, kCaptured); });
    ASSERT_GT(lit(want), std::size_t{50});
    EXPECT_NE(want, picture(true, [] { glDrawArrays(GL_TRIANGLES, 0, 3 * kTriangles); })) << "the count must matter";
    EXPECT_NE(want, picture(false, [] { glDrawArrays(GL_TRIANGLES, 0, kCaptured); }));
    EXPECT_EQ(picture(true, [this] { glDrawTransformFeedback(GL_TRIANGLES, feedback_); }), want);
    EXPECT_EQ(picture(true, [this] { glDrawTransformFeedbackStream(GL_TRIANGLES, feedback_, 0); }), want);
    const auto three = picture(true, [] {
        for (int k = 0; k < 3; ++k) glDrawArrays(GL_TRIANGLES, 0, kCaptured);
    });
    EXPECT_EQ(picture(true, [this] { glDrawTransformFeedbackInstanced(GL_TRIANGLES, feedback_, 3); }), three);
    EXPECT_EQ(picture(true, [this] { glDrawTransformFeedbackStreamInstanced(GL_TRIANGLES, feedback_, 0, 3); }), three);
    // The same count in another mode: the strip of those vertices.
    EXPECT_EQ(picture(true, [this] { glDrawTransformFeedback(GL_TRIANGLE_STRIP, feedback_); }),
              picture(true, [] { glDrawArrays(GL_TRIANGLE_STRIP, 0, kCaptured); }));
    // Under the program's own GL_PRIMITIVES_GENERATED query glshim cannot count (the driver
    // draws, unlit, as issued); the query counts the draw's ten triangles, nothing of glshim's.
    GLuint query = 0;
    glGenQueries(1, &query);
    picture(true, [&] {
        glBeginQuery(GL_PRIMITIVES_GENERATED, query);
        glDrawTransformFeedback(GL_TRIANGLES, feedback_);
        glEndQuery(GL_PRIMITIVES_GENERATED);
    });
    GLuint primitives = 0;
    glGetQueryObjectuiv(query, GL_QUERY_RESULT, &primitives);
    EXPECT_EQ(primitives, static_cast<GLuint>(kCaptured / 3));
    glDeleteQueries(1, &query);
}

TEST_F(TransformFeedbackDraws, ErrorsAreTheDrivers) {
    capture(30);
    // A name that is no transform feedback object: GL_INVALID_VALUE, nothing drawn.
    setUp(m_, true);
    glDrawTransformFeedback(GL_TRIANGLES, feedback_ + 100);
    EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_INVALID_VALUE));
    EXPECT_EQ(lit(pixels()), 0u);
    // A bad mode: GL_INVALID_ENUM.
    glDrawTransformFeedback(GL_QUAD_STRIP + 100, feedback_);
    EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_INVALID_ENUM));
    // A negative instance count: GL_INVALID_VALUE.
    glDrawTransformFeedbackInstanced(GL_TRIANGLES, feedback_, -1);
    EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_INVALID_VALUE));
    EXPECT_EQ(lit(pixels()), 0u);
    // An object that never captured (never ended a capture): GL_INVALID_OPERATION.
    GLuint fresh = 0;
    glGenTransformFeedbacks(1, &fresh);
    glBindTransformFeedback(GL_TRANSFORM_FEEDBACK, fresh);
    glBindTransformFeedback(GL_TRANSFORM_FEEDBACK, 0);
    glDrawTransformFeedback(GL_TRIANGLES, fresh);
    EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_INVALID_OPERATION));
    glDeleteTransformFeedbacks(1, &fresh);
}

// The driver these tests run on (Mesa, unlit and without glshim) draws adjacency modes the same way:
// the semantics glshim's lit draws follow.
TEST(AdjacencyOnTheDriver, MesaDrawsTheMainVerticesOfEachMode) {
    const glshim::test::MesaContext mesa(kSize, kSize);
    ASSERT_TRUE(mesa.ok());
    auto clear = driverProc<void (*)(GLbitfield)>("glClear");
    auto enableClientState = driverProc<void (*)(GLenum)>("glEnableClientState");
    auto vertexPointer = driverProc<void (*)(GLint, GLenum, GLsizei, const void*)>("glVertexPointer");
    auto drawArrays = driverProc<void (*)(GLenum, GLint, GLsizei)>("glDrawArrays");
    auto drawElements = driverProc<void (*)(GLenum, GLsizei, GLenum, const void*)>("glDrawElements");
    auto readPixels = driverProc<void (*)(GLint, GLint, GLsizei, GLsizei, GLenum, GLenum, void*)>("glReadPixels");
    auto getError = driverProc<GLenum (*)()>("glGetError");
    ASSERT_TRUE(clear && enableClientState && vertexPointer && drawArrays && drawElements && readPixels && getError);
    const Mesh mesh_ = mesh();
    enableClientState(GL_VERTEX_ARRAY);
    vertexPointer(3, GL_FLOAT, 0, mesh_.positions.data());
    auto frame = [&](auto&& draw) {
        clear(GL_COLOR_BUFFER_BIT);
        draw();
        std::vector<unsigned char> p(4 * kSize * kSize);
        readPixels(0, 0, kSize, kSize, GL_RGBA, GL_UNSIGNED_BYTE, p.data());
        return p;
    };
    for (const Adjacency& a : adjacencyCases()) {
        SCOPED_TRACE(a.mode);
        const auto want = frame([&] { drawElements(a.base, static_cast<GLsizei>(a.main.size()), GL_UNSIGNED_INT, a.main.data()); });
        EXPECT_GT(lit(want), std::size_t{10});
        EXPECT_EQ(frame([&] { drawArrays(a.mode, 0, a.n); }), want);
        EXPECT_EQ(getError(), static_cast<GLenum>(GL_NO_ERROR));
    }
}

INSTANTIATE_TEST_SUITE_P(Backends, InstancedDraws, ::testing::Values(GLSHIM_BACKEND_FORWARD, GLSHIM_BACKEND_CORE),
                         [](const ::testing::TestParamInfo<GlshimBackend>& p) {
                             return p.param == GLSHIM_BACKEND_FORWARD ? "Forward" : "Core";
                         });

}  // namespace
