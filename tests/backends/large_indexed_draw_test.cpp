// A lit glDrawElements larger than one part (2^18 indices: api/arrays.cpp drawElementRun) with
// attributes glshim carries to the driver beside the lit colors (texture coordinates of unit 1):
// drawn in bounded parts, each vertex must still get its own unit-1 coordinates. The picture must
// be that of the same indices drawn in calls small enough to go whole.
#include <GL/gl.h>
#include <GL/glext.h>
#include <gtest/gtest.h>

#include <cstdint>
#include <vector>

#include "common/gl_contexts.hpp"
#include "glshim/glshim.h"

namespace {

constexpr int kSize = 64;

TEST(LargeIndexedDraw, PartsKeepEachVertexsCarriedTextureCoordinates) {
    const glshim::test::CurrentContext ctx(GLSHIM_BACKEND_FORWARD, kSize, kSize);
    ASSERT_NE(ctx.c, nullptr);
    // One point per pixel centre; unit 1 samples a 2×1 texture (red | blue) at s = 0.25 or 0.75,
    // chosen per vertex, replacing the lit color.
    constexpr int kVertices = kSize * kSize;
    std::vector<float> positions, normals, unit1;
    for (int y = 0; y < kSize; ++y)
        for (int x = 0; x < kSize; ++x) {
            positions.insert(positions.end(), {(2.0f * static_cast<float>(x) + 1.0f) / kSize - 1.0f,
                                               (2.0f * static_cast<float>(y) + 1.0f) / kSize - 1.0f, 0.0f});
            normals.insert(normals.end(), {0.0f, 0.0f, 1.0f});
            unit1.push_back(((x * 7 + y * 3) % 5) < 2 ? 0.25f : 0.75f);
        }
    // 3·10^5 indices (more than one part), every vertex many times in a scattered order: the
    // first 2·10^5 name the lower half of the vertices, the rest the upper half, so the parts
    // hold different vertices (a part taking another's coordinates shows).
    std::vector<GLuint> indices;
    constexpr std::uint64_t kHalf = kVertices / 2;
    for (std::uint64_t k = 0; k < 300000; ++k)
        indices.push_back(static_cast<GLuint>((k < 200000 ? 0 : kHalf) + (k * 2654435761u) % kHalf));

    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glActiveTexture(GL_TEXTURE1);
    GLuint tex = 0;
    glGenTextures(1, &tex);
    glBindTexture(GL_TEXTURE_1D, tex);
    const GLubyte texels[8] = {255, 0, 0, 255, 0, 0, 255, 255};
    glTexImage1D(GL_TEXTURE_1D, 0, GL_RGBA, 2, 0, GL_RGBA, GL_UNSIGNED_BYTE, texels);
    glTexParameteri(GL_TEXTURE_1D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_1D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
    glEnable(GL_TEXTURE_1D);
    glActiveTexture(GL_TEXTURE0);

    glEnableClientState(GL_VERTEX_ARRAY);
    glEnableClientState(GL_NORMAL_ARRAY);
    glVertexPointer(3, GL_FLOAT, 0, positions.data());
    glNormalPointer(GL_FLOAT, 0, normals.data());
    glClientActiveTexture(GL_TEXTURE1);
    glEnableClientState(GL_TEXTURE_COORD_ARRAY);
    glTexCoordPointer(1, GL_FLOAT, 0, unit1.data());
    glClientActiveTexture(GL_TEXTURE0);

    auto frame = [&](auto&& draw) {
        glClear(GL_COLOR_BUFFER_BIT);
        draw();
        EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));
        std::vector<unsigned char> p(4 * kVertices);
        glReadPixels(0, 0, kSize, kSize, GL_RGBA, GL_UNSIGNED_BYTE, p.data());
        return p;
    };
    const auto whole = frame([&] {
        glDrawElements(GL_POINTS, static_cast<GLsizei>(indices.size()), GL_UNSIGNED_INT, indices.data());
    });
    const auto pieces = frame([&] {
        constexpr std::size_t kPiece = 1 << 16;
        for (std::size_t at = 0; at < indices.size(); at += kPiece) {
            const std::size_t n = std::min(kPiece, indices.size() - at);
            glDrawElements(GL_POINTS, static_cast<GLsizei>(n), GL_UNSIGNED_INT, indices.data() + at);
        }
    });
    // Each pixel is red or blue as its vertex's coordinate says.
    int red = 0, blue = 0;
    for (int v = 0; v < kVertices; ++v) {
        const unsigned char* px = &pieces[4 * static_cast<std::size_t>(v)];
        const bool wantRed = unit1[static_cast<std::size_t>(v)] < 0.5f;
        EXPECT_EQ(px[0], wantRed ? 255 : 0) << "pixel " << v;
        EXPECT_EQ(px[2], wantRed ? 0 : 255) << "pixel " << v;
        red += wantRed;
        blue += !wantRed;
        if (HasFailure()) break;
    }
    EXPECT_GT(red, 100);
    EXPECT_GT(blue, 100);
    EXPECT_EQ(whole, pieces);
    glDeleteTextures(1, &tex);
}

}  // namespace
