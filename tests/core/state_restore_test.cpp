// The core backend leaves the application's core-profile state as it was: program, VAO, array buffer, provoking vertex, active texture.
#include <string>
#include <utility>

#include "core/core_helpers.hpp"
#include "core/lit_scenes.hpp"

namespace glshim::test {
namespace {

// The application's own GL 3.3 core rendering, straight to the driver (glshim never sees it).
struct AppGl {
    void (*genVertexArrays)(GLsizei, GLuint*) = driverProc<void (*)(GLsizei, GLuint*)>("glGenVertexArrays");
    void (*bindVertexArray)(GLuint) = driverProc<void (*)(GLuint)>("glBindVertexArray");
    void (*genBuffers)(GLsizei, GLuint*) = driverProc<void (*)(GLsizei, GLuint*)>("glGenBuffers");
    void (*bindBuffer)(GLenum, GLuint) = driverProc<void (*)(GLenum, GLuint)>("glBindBuffer");
    void (*bufferData)(GLenum, GLsizeiptr, const void*, GLenum) =
        driverProc<void (*)(GLenum, GLsizeiptr, const void*, GLenum)>("glBufferData");
    void (*vertexAttribPointer)(GLuint, GLint, GLenum, GLboolean, GLsizei, const void*) =
        driverProc<void (*)(GLuint, GLint, GLenum, GLboolean, GLsizei, const void*)>("glVertexAttribPointer");
    void (*enableVertexAttribArray)(GLuint) = driverProc<void (*)(GLuint)>("glEnableVertexAttribArray");
    GLuint (*createShader)(GLenum) = driverProc<GLuint (*)(GLenum)>("glCreateShader");
    void (*shaderSource)(GLuint, GLsizei, const GLchar* const*, const GLint*) =
        driverProc<void (*)(GLuint, GLsizei, const GLchar* const*, const GLint*)>("glShaderSource");
    void (*compileShader)(GLuint) = driverProc<void (*)(GLuint)>("glCompileShader");
    GLuint (*createProgram)() = driverProc<GLuint (*)()>("glCreateProgram");
    void (*attachShader)(GLuint, GLuint) = driverProc<void (*)(GLuint, GLuint)>("glAttachShader");
    void (*linkProgram)(GLuint) = driverProc<void (*)(GLuint)>("glLinkProgram");
    void (*getProgramiv)(GLuint, GLenum, GLint*) = driverProc<void (*)(GLuint, GLenum, GLint*)>("glGetProgramiv");
    void (*useProgram)(GLuint) = driverProc<void (*)(GLuint)>("glUseProgram");
    void (*provokingVertex)(GLenum) = driverProc<void (*)(GLenum)>("glProvokingVertex");
    void (*activeTexture)(GLenum) = driverProc<void (*)(GLenum)>("glActiveTexture");
    void (*drawArrays)(GLenum, GLint, GLsizei) = driverProc<void (*)(GLenum, GLint, GLsizei)>("glDrawArrays");
    GLenum (*getError)() = driverProc<GLenum (*)()>("glGetError");

    GLuint program() {
        const char* vs = "#version 330 core\nlayout(location = 0) in vec2 p;\nvoid main() { gl_Position = vec4(p, 0.0, 1.0); }\n";
        const char* fs = "#version 330 core\nout vec4 c;\nvoid main() { c = vec4(0.0, 1.0, 0.0, 1.0); }\n";
        const GLuint prog = createProgram();
        for (auto [type, src] : {std::pair{GL_VERTEX_SHADER, vs}, std::pair{GL_FRAGMENT_SHADER, fs}}) {
            const GLuint s = createShader(static_cast<GLenum>(type));
            shaderSource(s, 1, &src, nullptr);
            compileShader(s);
            attachShader(prog, s);
        }
        linkProgram(prog);
        GLint ok = 0;
        getProgramiv(prog, GL_LINK_STATUS, &ok);
        EXPECT_EQ(ok, GL_TRUE);
        return prog;
    }
};

class CoreStateRestore : public ::testing::Test {
protected:
    void SetUp() override {
        GlshimContextDesc desc{GLSHIM_BACKEND_CORE, kSize, kSize};
        ctx_ = glshimCreateContext(&desc);
        ASSERT_NE(ctx_, nullptr);
        glshimMakeCurrent(ctx_);
        ASSERT_NE(app_.genVertexArrays, nullptr);
    }
    void TearDown() override {
        glshimMakeCurrent(nullptr);
        glshimDestroyContext(ctx_);
    }
    GlshimContext* ctx_ = nullptr;
    AppGl app_;
};

TEST_F(CoreStateRestore, BindingsSurviveLitDrawsAndTheAppKeepsRendering) {
    // The application's objects: a program, a VAO whose buffer holds a triangle in the top-right
    // corner, and a second buffer left bound to GL_ARRAY_BUFFER.
    const GLuint prog = app_.program();
    GLuint vao = 0, vbo[2] = {0, 0};
    app_.genVertexArrays(1, &vao);
    app_.genBuffers(2, vbo);
    app_.bindVertexArray(vao);
    app_.bindBuffer(GL_ARRAY_BUFFER, vbo[0]);
    const float tri[] = {0.7f, 0.7f, 0.98f, 0.7f, 0.98f, 0.98f};
    app_.bufferData(GL_ARRAY_BUFFER, sizeof tri, tri, GL_STATIC_DRAW);
    app_.vertexAttribPointer(0, 2, GL_FLOAT, GL_FALSE, 0, nullptr);
    app_.enableVertexAttribArray(0);
    app_.bindBuffer(GL_ARRAY_BUFFER, vbo[1]);
    app_.useProgram(prog);
    app_.provokingVertex(GL_FIRST_VERTEX_CONVENTION);
    app_.activeTexture(GL_TEXTURE3);
    ASSERT_EQ(app_.getError(), static_cast<GLenum>(GL_NO_ERROR));

    // glshim draws: smooth, flat (provoking vertex) and textured (unit 0 looked at) batches.
    sceneSmoothSeparateSpecular();
    glShadeModel(GL_FLAT);
    sphere(0.5f, 8, 6);
    glShadeModel(GL_SMOOTH);
    app_.activeTexture(GL_TEXTURE0);
    GLuint tex = 0;
    glGenTextures(1, &tex);
    glBindTexture(GL_TEXTURE_2D, tex);
    const unsigned char texel[4] = {255, 255, 255, 255};
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, 1, 1, 0, GL_RGBA, GL_UNSIGNED_BYTE, texel);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glEnable(GL_TEXTURE_2D);
    app_.activeTexture(GL_TEXTURE3);
    glBegin(GL_TRIANGLES);
    glTexCoord2f(0.0f, 0.0f);
    glVertex3f(-1.9f, -1.9f, 1.0f);
    glVertex3f(-1.5f, -1.9f, 1.0f);
    glVertex3f(-1.7f, -1.5f, 1.0f);
    glEnd();
    glDisable(GL_TEXTURE_2D);

    EXPECT_EQ(driverInt(GL_CURRENT_PROGRAM), static_cast<GLint>(prog));
    EXPECT_EQ(driverInt(GL_VERTEX_ARRAY_BINDING), static_cast<GLint>(vao));
    EXPECT_EQ(driverInt(GL_ARRAY_BUFFER_BINDING), static_cast<GLint>(vbo[1]));
    EXPECT_EQ(driverInt(GL_PROVOKING_VERTEX), GL_FIRST_VERTEX_CONVENTION);
    EXPECT_EQ(driverInt(GL_ACTIVE_TEXTURE), GL_TEXTURE3);
    EXPECT_EQ(app_.getError(), static_cast<GLenum>(GL_NO_ERROR));

    // The application's own draw still works with its state.
    app_.drawArrays(GL_TRIANGLES, 0, 3);
    EXPECT_EQ(app_.getError(), static_cast<GLenum>(GL_NO_ERROR));
    const Image img = readBack();
    const unsigned char* green = img.at(120, 112);  // NDC (0.875, 0.75): inside the triangle
    EXPECT_EQ(green[0], 0);
    EXPECT_EQ(green[1], 255);
    EXPECT_EQ(green[2], 0);
    const unsigned char* lit = img.at(kSize / 2, kSize / 2);
    EXPECT_GT(int(lit[0]) + int(lit[1]) + int(lit[2]), 60) << "the lit sphere is missing";
}

TEST_F(CoreStateRestore, NothingBoundStaysNothingBound) {
    sceneFlatSpot();
    EXPECT_EQ(driverInt(GL_CURRENT_PROGRAM), 0);
    EXPECT_EQ(driverInt(GL_VERTEX_ARRAY_BINDING), 0);
    EXPECT_EQ(driverInt(GL_ARRAY_BUFFER_BINDING), 0);
    EXPECT_EQ(driverInt(GL_PROVOKING_VERTEX), GL_LAST_VERTEX_CONVENTION);
    EXPECT_EQ(app_.getError(), static_cast<GLenum>(GL_NO_ERROR));
}

// Many batches: the streamed buffer wraps (orphaning) and grows for a batch larger than it.
TEST_F(CoreStateRestore, StreamedBufferWrapsAndGrows) {
    setCamera();
    glEnable(GL_DEPTH_TEST);
    twoLights(false);
    material(GL_FRONT_AND_BACK, 0.6f, 0.6f, 0.6f, 1.0f, 10.0f);
    for (int i = 0; i < 40; ++i) sphere(1.0f + 0.01f * static_cast<float>(i), 64, 32);  // ~3 MB of vertices
    glBegin(GL_TRIANGLES);  // one batch of 60k vertices (~4 MB)
    for (int i = 0; i < 20000; ++i) {
        const float x = -1.9f + 3.8f * static_cast<float>(i % 200) / 200.0f;
        const float y = -1.9f + 3.8f * static_cast<float>(i / 200) / 100.0f;
        glNormal3f(0.0f, 0.0f, 1.0f);
        glVertex3f(x, y, 1.5f);
        glVertex3f(x + 0.01f, y, 1.5f);
        glVertex3f(x, y + 0.01f, 1.5f);
    }
    glEnd();
    EXPECT_EQ(app_.getError(), static_cast<GLenum>(GL_NO_ERROR));
    const Image img = readBack();
    const unsigned char* c = img.at(kSize / 2, kSize / 2);
    EXPECT_GT(c[3], 0);
}

}  // namespace
}  // namespace glshim::test
