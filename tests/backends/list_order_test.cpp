// Commands glshim does not own keep their place in a display list among the ones it does (issue 3):
// a forwarded glColorMask compiled between two lit quads takes effect between them when the list
// runs, and not while it is compiled. Also glshimWritePNG's output reads back as written.
#include <GL/gl.h>
#include <GL/glext.h>
#include <gtest/gtest.h>
#include <png.h>

#include <cstdio>
#include <set>
#include <string>
#include <vector>

#include "glshim/glshim.h"

namespace {

constexpr int kSize = 32;

void quad(float x0, float x1) {
    glBegin(GL_QUADS);
    glNormal3f(0, 0, 1);
    glVertex2f(x0, -1);
    glVertex2f(x1, -1);
    glVertex2f(x1, 1);
    glVertex2f(x0, 1);
    glEnd();
}

std::vector<unsigned char> readAll() {
    std::vector<unsigned char> px(4 * kSize * kSize);
    EXPECT_EQ(glshimReadPixels(0, 0, kSize, kSize, px.data()), 1);
    return px;
}

int red(const std::vector<unsigned char>& px, int x, int y) { return px[4 * (y * kSize + x)]; }

TEST(ForwardLists, ForwardedCommandLandsBetweenTheCommandsAroundIt) {
    GlshimContextDesc desc{GLSHIM_BACKEND_FORWARD, kSize, kSize};
    GlshimContext* c = glshimCreateContext(&desc);
    ASSERT_NE(c, nullptr);
    glshimMakeCurrent(c);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glClearColor(0, 0, 0, 1);

    const GLuint list = glGenLists(1);
    glNewList(list, GL_COMPILE);
    quad(-1.0f, 0.0f);                                   // left half: lit (0.84)
    glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE);  // forwarded: masks what follows
    quad(0.0f, 1.0f);                                    // right half: masked away
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    glEndList();

    // Compiling executed nothing: the clear and a draw still reach the framebuffer.
    glClear(GL_COLOR_BUFFER_BIT);
    quad(-1.0f, 1.0f);
    std::vector<unsigned char> px = readAll();
    EXPECT_NEAR(red(px, kSize / 4, kSize / 2), 214, 1);
    EXPECT_NEAR(red(px, 3 * kSize / 4, kSize / 2), 214, 1);

    glClear(GL_COLOR_BUFFER_BIT);
    glCallList(list);
    px = readAll();
    EXPECT_NEAR(red(px, kSize / 4, kSize / 2), 214, 1) << "the quad before the mask is drawn";
    EXPECT_EQ(red(px, 3 * kSize / 4, kSize / 2), 0) << "the quad after the mask is not";
    EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));

    // The mask came back on inside the list, so a later draw shows again.
    quad(0.0f, 1.0f);
    px = readAll();
    EXPECT_NEAR(red(px, 3 * kSize / 4, kSize / 2), 214, 1);
    glshimMakeCurrent(nullptr);
    glshimDestroyContext(c);
}

TEST(Headless, WritePngRoundTripsTheReadPixels) {
    GlshimContextDesc desc{GLSHIM_BACKEND_FORWARD, kSize, kSize};
    GlshimContext* c = glshimCreateContext(&desc);
    ASSERT_NE(c, nullptr);
    glshimMakeCurrent(c);
    glClearColor(0.0f, 0.0f, 1.0f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    glColor3f(1.0f, 0.0f, 0.0f);
    quad(-1.0f, 0.0f);  // unlit red on the left
    const std::vector<unsigned char> px = readAll();
    const std::string path = testing::TempDir() + "glshim_png_roundtrip.png";
    ASSERT_EQ(glshimWritePNG(path.c_str(), kSize, kSize, px.data()), 1);

    png_image img{};
    img.version = PNG_IMAGE_VERSION;
    ASSERT_TRUE(png_image_begin_read_from_file(&img, path.c_str()));
    img.format = PNG_FORMAT_RGBA;
    ASSERT_EQ(img.width, static_cast<png_uint_32>(kSize));
    std::vector<unsigned char> back(PNG_IMAGE_SIZE(img));
    ASSERT_TRUE(png_image_finish_read(&img, nullptr, back.data(), 0, nullptr));
    // PNG rows are top-down, GL rows bottom-up.
    for (int y = 0; y < kSize; ++y)
        for (int x = 0; x < kSize; ++x)
            for (int k = 0; k < 4; ++k)
                ASSERT_EQ(back[4 * ((kSize - 1 - y) * kSize + x) + k], px[4 * (y * kSize + x) + k]);
    EXPECT_EQ(px[0], 255);  // bottom-left: red quad
    EXPECT_EQ(px[4 * (kSize * kSize - 1) + 2], 255);  // top-right: blue clear
    std::remove(path.c_str());
    glshimMakeCurrent(nullptr);
    glshimDestroyContext(c);
}

// What a list keeps of a draw call beyond what glshim lights: the per-vertex normals the
// driver's texture coordinate generation reads and the texture coordinates of unit 1. The list's
// replay (GL_COMPILE, then GL_COMPILE_AND_EXECUTE) and its indexed form draw what the draw call
// draws outside a list, lit by glshim or (lighting off) passed to the driver.
class CompiledDraws : public ::testing::TestWithParam<bool> {};

TEST_P(CompiledDraws, KeepTheAttributesTheDriverReads) {
    GlshimContextDesc desc{GLSHIM_BACKEND_FORWARD, kSize, kSize};
    GlshimContext* c = glshimCreateContext(&desc);
    ASSERT_NE(c, nullptr);
    glshimMakeCurrent(c);
    if (GetParam()) {
        glEnable(GL_LIGHTING);
        glEnable(GL_LIGHT0);
    }
    // A 4x4 texture of distinct texels, sampled as it is (GL_REPLACE, nearest).
    std::vector<unsigned char> texels(4 * 16);
    for (int i = 0; i < 16; ++i) {
        texels[4 * i] = static_cast<unsigned char>(16 * i);
        texels[4 * i + 1] = static_cast<unsigned char>(255 - 16 * i);
        texels[4 * i + 2] = static_cast<unsigned char>(i % 4 * 64);
        texels[4 * i + 3] = 255;
    }
    GLuint tex[2];
    glGenTextures(2, tex);
    for (int u = 0; u < 2; ++u) {
        glActiveTexture(GL_TEXTURE0 + static_cast<GLenum>(u));
        glBindTexture(GL_TEXTURE_2D, tex[u]);
        glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 4, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, texels.data());
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
        glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
    }
    static const GLfloat positions[] = {-1, -1, 0, 1, -1, 0, 1, 1, 0, -1, 1, 0};
    static const GLfloat normals[] = {-0.8f, -0.6f, 0.1f, 0.7f, -0.5f, 0.5f, 0.6f, 0.6f, 0.5f, -0.5f, 0.8f, 0.3f};
    static const GLfloat unit1[] = {0.1f, 0.1f, 0.9f, 0.1f, 0.9f, 0.9f, 0.1f, 0.9f};
    static const GLubyte indices[] = {0, 1, 2, 0, 2, 3};
    glEnableClientState(GL_VERTEX_ARRAY);
    glVertexPointer(3, GL_FLOAT, 0, positions);
    glEnableClientState(GL_NORMAL_ARRAY);
    glNormalPointer(GL_FLOAT, 0, normals);
    glClientActiveTexture(GL_TEXTURE1);
    glEnableClientState(GL_TEXTURE_COORD_ARRAY);
    glTexCoordPointer(2, GL_FLOAT, 0, unit1);
    glClientActiveTexture(GL_TEXTURE0);

    struct Setup {
        const char* what;
        int unit;  // the one texture unit enabled
    };
    for (const Setup setup : {Setup{"sphere-mapped unit 0", 0}, Setup{"unit 1's array", 1}}) {
        SCOPED_TRACE(setup.what);
        for (int u = 0; u < 2; ++u) {
            glActiveTexture(GL_TEXTURE0 + static_cast<GLenum>(u));
            if (u == setup.unit) glEnable(GL_TEXTURE_2D);
            else glDisable(GL_TEXTURE_2D);
        }
        glActiveTexture(GL_TEXTURE0);
        if (setup.unit == 0) {
            glTexGeni(GL_S, GL_TEXTURE_GEN_MODE, GL_SPHERE_MAP);
            glTexGeni(GL_T, GL_TEXTURE_GEN_MODE, GL_SPHERE_MAP);
            glEnable(GL_TEXTURE_GEN_S);
            glEnable(GL_TEXTURE_GEN_T);
        } else {
            glDisable(GL_TEXTURE_GEN_S);
            glDisable(GL_TEXTURE_GEN_T);
        }
        glClear(GL_COLOR_BUFFER_BIT);
        glDrawArrays(GL_TRIANGLE_FAN, 0, 4);
        const std::vector<unsigned char> drawn = readAll();
        std::set<int> colors;
        for (int i = 0; i < kSize * kSize; ++i) colors.insert(drawn[4 * i] << 8 | drawn[4 * i + 1]);
        EXPECT_GE(colors.size(), 4u) << "the per-vertex values spread the texture over the quad";

        const GLuint list = glGenLists(3);
        glNewList(list, GL_COMPILE);
        glDrawArrays(GL_TRIANGLE_FAN, 0, 4);
        glEndList();
        glNewList(list + 1, GL_COMPILE);
        glDrawElements(GL_TRIANGLES, 6, GL_UNSIGNED_BYTE, indices);
        glEndList();
        glClear(GL_COLOR_BUFFER_BIT);
        glCallList(list);
        EXPECT_TRUE(readAll() == drawn) << "glDrawArrays replayed from a list";
        glClear(GL_COLOR_BUFFER_BIT);
        glDrawElements(GL_TRIANGLES, 6, GL_UNSIGNED_BYTE, indices);
        const std::vector<unsigned char> indexed = readAll();
        glClear(GL_COLOR_BUFFER_BIT);
        glCallList(list + 1);
        EXPECT_TRUE(readAll() == indexed) << "glDrawElements replayed from a list";
        glClear(GL_COLOR_BUFFER_BIT);
        glNewList(list + 2, GL_COMPILE_AND_EXECUTE);
        glDrawArrays(GL_TRIANGLE_FAN, 0, 4);
        glEndList();
        EXPECT_TRUE(readAll() == drawn) << "glDrawArrays under GL_COMPILE_AND_EXECUTE";
        glDeleteLists(list, 3);
    }
    EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));
    glDeleteTextures(2, tex);
    glshimMakeCurrent(nullptr);
    glshimDestroyContext(c);
}

INSTANTIATE_TEST_SUITE_P(LitAndUnlit, CompiledDraws, ::testing::Bool(),
                         [](const auto& p) { return p.param ? "Lit" : "PassedThrough"; });

}  // namespace
