// Issue 6: a draw with no normal array under lights that ignore the vertex position is lit once
// per batch (the skip is counted by glshimGetStats), with the same primitives and colors as the
// per-vertex immediate-mode sequence; anything that makes vertices differ lights each one.
#include "array_fixture.hpp"

namespace glshim::test {
namespace {

// litScene with LIGHT0 made directional (position w = 0), a local viewer optional.
void directionalScene(bool localViewer) {
    litScene();
    const float dir[4] = {0.3f, 0.5f, 1.0f, 0.0f};
    glLightfv(GL_LIGHT0, GL_POSITION, dir);
    glLightModeli(GL_LIGHT_MODEL_LOCAL_VIEWER, localViewer ? GL_TRUE : GL_FALSE);
}

class ConstantNormal : public ArrayTest {
protected:
    // DrawArrays(POINTS) of vs with only the arrays in attrs, against immediate mode with the
    // same current normal (and color); returns vertices_lit of the draw.
    std::uint64_t drawAndCompare(std::vector<Vtx> vs, unsigned attrs) {
        const float normal[3] = {0.2f, -0.4f, 0.9f};
        const float color[4] = {0.6f, 0.3f, 0.9f, 0.7f};
        for (Vtx& v : vs)
            for (int k = 0; k < 3; ++k) v.normal[k] = normal[k];
        glNormal3fv(normal);
        glColor4fv(color);
        immediate(GL_POINTS, vs, attrs & ~kNormal);
        const auto want = take();
        const Columns cols(vs);
        cols.bind(attrs & ~kNormal);
        glshimResetStats(ctx_);
        glDrawArrays(GL_POINTS, 0, static_cast<GLsizei>(vs.size()));
        const GlshimStats s = stats();
        disableAllArrays();
        expectSameDraws(take(), want);
        EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));
        return s.vertices_lit;
    }
};

TEST_F(ConstantNormal, DirectionalLightsLightOneVertexPerBatch) {
    directionalScene(false);
    EXPECT_EQ(drawAndCompare(makeVertices(300), 0), 1u);
}

TEST_F(ConstantNormal, SharedColorUnderColorMaterialStillLightsOnce) {
    directionalScene(false);
    glEnable(GL_COLOR_MATERIAL);
    glColorMaterial(GL_FRONT_AND_BACK, GL_AMBIENT_AND_DIFFUSE);
    EXPECT_EQ(drawAndCompare(makeVertices(300), 0), 1u);
}

TEST_F(ConstantNormal, PerVertexColorUnderColorMaterialLightsEveryVertex) {
    directionalScene(false);
    glEnable(GL_COLOR_MATERIAL);
    glColorMaterial(GL_FRONT_AND_BACK, GL_AMBIENT_AND_DIFFUSE);
    EXPECT_EQ(drawAndCompare(makeVertices(300), kColor), 300u);
}

TEST_F(ConstantNormal, PositionalLightLightsEveryVertex) {
    litScene();  // LIGHT0 at (0.5, 1, 2, 1)
    EXPECT_EQ(drawAndCompare(makeVertices(300), 0), 300u);
}

TEST_F(ConstantNormal, LocalViewerLightsEveryVertex) {
    directionalScene(true);
    EXPECT_EQ(drawAndCompare(makeVertices(300), 0), 300u);
}

// spec notes §10: a vertex whose eye-space w is 0 gets the unlit result, so it is not like the
// others.
TEST_F(ConstantNormal, AVertexWithWZeroLightsEveryVertex) {
    directionalScene(false);
    std::vector<Vtx> vs = makeVertices(300);
    vs[137].pos[3] = 0.0f;
    EXPECT_EQ(drawAndCompare(vs, 0), 300u);
}

TEST_F(ConstantNormal, ProjectiveModelviewLightsEveryVertex) {
    directionalScene(false);
    const GLfloat m[16] = {1, 0, 0, 0.1f, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1};  // last row not (0,0,0,1)
    glMatrixMode(GL_MODELVIEW);
    glLoadMatrixf(m);
    EXPECT_EQ(drawAndCompare(makeVertices(300), 0), 300u);
}

}  // namespace
}  // namespace glshim::test
