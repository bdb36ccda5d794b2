// Issue 6: a draw of at least 64k vertices is lit across GLSHIM_THREADS workers, with the same
// primitives and colors, bit for bit, as one thread.
#include <cstdlib>

#include "array_fixture.hpp"

namespace glshim::test {
namespace {

std::vector<Draw> drawWithThreads(const char* threads, const Columns& cols, GLsizei n) {
    setenv("GLSHIM_THREADS", threads, 1);
    GlshimContextDesc desc{GLSHIM_BACKEND_CAPTURE, 64, 64};
    GlshimContext* ctx = glshimCreateContext(&desc);
    EXPECT_NE(ctx, nullptr);
    EXPECT_EQ(glshimMakeCurrent(ctx), 1);
    litScene();
    glEnable(GL_COLOR_MATERIAL);  // per-vertex colors too
    cols.bind(kNormal | kColor);
    glDrawArrays(GL_TRIANGLES, 0, n);
    std::vector<Draw> out = capturedDraws(ctx);
    EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));
    glshimMakeCurrent(nullptr);
    glshimDestroyContext(ctx);
    unsetenv("GLSHIM_THREADS");
    return out;
}

TEST(ThreadedDraw, LargeDrawArraysIsIdenticalOnOneAndTwoThreads) {
    constexpr int kVertices = 3 * 40000;  // ≥ 64k: the threaded path; not a multiple of its chunks
    std::vector<Vtx> vs = makeVertices(kVertices);
    for (int i = 0; i < kVertices; ++i) {  // distinct normals, so every lane differs
        Vtx& v = vs[static_cast<std::size_t>(i)];
        const float t = 0.001f * static_cast<float>(i);
        v.normal[0] = std::sin(t);
        v.normal[1] = std::cos(3.0f * t);
        v.normal[2] = 0.5f;
    }
    const Columns cols(vs);
    const auto one = drawWithThreads("1", cols, kVertices);
    const auto two = drawWithThreads("2", cols, kVertices);
    std::size_t vertices = 0;
    for (const Draw& d : one) vertices += d.vertices.size();
    EXPECT_EQ(vertices, static_cast<std::size_t>(kVertices));
    expectSameDraws(one, two);
}

}  // namespace
}  // namespace glshim::test
