// An indexed draw compiled into a display list keeps its indexed form: every replay lights each
// distinct vertex once, not once per index (issue 3), with the same primitives as immediate mode.
#include "array_fixture.hpp"

namespace glshim::test {
namespace {

TEST_F(ArrayTest, ListedDrawElementsLightsEachDistinctVertexOncePerReplay) {
    litScene();
    const std::vector<Vtx> vs = makeVertices(6);
    const Columns cols(vs);
    cols.bind(kNormal | kColor);
    const GLushort idx[12] = {0, 1, 2, 2, 1, 3, 3, 1, 4, 4, 5, 3};  // 12 indices, 6 distinct vertices
    std::vector<Vtx> expanded;
    for (GLushort i : idx) expanded.push_back(vs[i]);
    immediate(GL_TRIANGLES, expanded, kNormal | kColor);
    const auto want = take();

    const GLuint list = glGenLists(1);
    glNewList(list, GL_COMPILE);
    glDrawElements(GL_TRIANGLES, 12, GL_UNSIGNED_SHORT, idx);
    glEndList();
    disableAllArrays();
    for (int replay = 0; replay < 3; ++replay) {
        glshimResetStats(ctx_);
        glCallList(list);
        const GlshimStats s = stats();
        EXPECT_EQ(s.vertices_lit, 6u) << "replay " << replay;
        EXPECT_EQ(s.vertices_submitted, 12u);
        expectSameDraws(take(), want);
    }
    // The last element's color is the current color after the list, as after the array elements.
    GLfloat c[4];
    glGetFloatv(GL_CURRENT_COLOR, c);
    EXPECT_EQ(c[0], vs[3].color[0]);
    EXPECT_EQ(c[1], vs[3].color[1]);
    EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));
}

}  // namespace
}  // namespace glshim::test
