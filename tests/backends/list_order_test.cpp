// Commands glshim does not own keep their place in a display list among the ones it does (issue 3):
// a forwarded glColorMask compiled between two lit quads takes effect between them when the list
// runs, and not while it is compiled. Also glshimWritePNG's output reads back as written.
#include <GL/gl.h>
#include <gtest/gtest.h>
#include <png.h>

#include <cstdio>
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

}  // namespace
