// Issue 6: a display list replayed with unchanged lighting state, modelview and inputs reuses the
// lit colors of its previous replay (glshimGetStats counts no lighting); any change that can
// alter a color lights again, and every replay draws what immediate mode draws in that state.
#include "array_fixture.hpp"

namespace glshim::test {
namespace {

constexpr int kVertices = 2500;  // three lighting batches, the last one partial

class ListReuse : public ArrayTest {
protected:
    void SetUp() override {
        ArrayTest::SetUp();
        litScene();
        glEnable(GL_LIGHT1);
        const float pos1[4] = {-1.0f, 0.5f, 1.0f, 0.0f};
        glLightfv(GL_LIGHT1, GL_POSITION, pos1);
        vs_ = makeVertices(kVertices);
    }
    // Compiles vs_ as one Begin/End, with per-vertex normals if `normals`.
    GLuint compile(bool normals, bool materialInside = false) {
        const GLuint list = glGenLists(1);
        glNewList(list, GL_COMPILE);
        glBegin(GL_TRIANGLES);
        for (std::size_t i = 0; i < vs_.size(); ++i) {
            if (materialInside && i == 1200) {
                const float red[4] = {0.9f, 0.1f, 0.1f, 1.0f};
                glMaterialfv(GL_FRONT_AND_BACK, GL_DIFFUSE, red);
            }
            if (normals) glNormal3fv(vs_[i].normal);
            glColor4fv(vs_[i].color);
            glVertex4fv(vs_[i].pos);
        }
        glEnd();
        glEndList();
        EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));
        return list;
    }
    // Calls the list; returns vertices_lit and checks the draws against immediate mode now.
    std::uint64_t callAndCheck(GLuint list, bool normals) {
        glshimResetStats(ctx_);
        glCallList(list);
        const std::uint64_t lit = stats().vertices_lit;
        compareWithImmediate(take(), normals);
        return lit;
    }
    void compareWithImmediate(const std::vector<Draw>& got, bool normals) {
        // Same state, same vertices, immediate mode: what the list must draw.
        glBegin(GL_TRIANGLES);
        for (const Vtx& v : vs_) {
            if (normals) glNormal3fv(v.normal);
            glColor4fv(v.color);
            glVertex4fv(v.pos);
        }
        glEnd();
        const auto want = take();
        // Immediate mode splits nothing differently for triangles: compare vertex by vertex.
        expectSameDraws(got, want);
    }
    std::vector<Vtx> vs_;
};

TEST_F(ListReuse, UnchangedStateReusesTheLitColors) {
    const GLuint list = compile(true);
    EXPECT_EQ(callAndCheck(list, true), static_cast<std::uint64_t>(kVertices));
    EXPECT_EQ(callAndCheck(list, true), 0u);
    EXPECT_EQ(callAndCheck(list, true), 0u);
}

TEST_F(ListReuse, EveryLightingInputChangeLightsAgain) {
    const GLuint list = compile(true);
    EXPECT_EQ(callAndCheck(list, true), static_cast<std::uint64_t>(kVertices));
    const float dif[4] = {0.3f, 0.9f, 0.2f, 1.0f};
    glLightfv(GL_LIGHT1, GL_DIFFUSE, dif);
    EXPECT_EQ(callAndCheck(list, true), static_cast<std::uint64_t>(kVertices)) << "light diffuse";
    EXPECT_EQ(callAndCheck(list, true), 0u);
    glMatrixMode(GL_MODELVIEW);
    glRotatef(30.0f, 0.0f, 1.0f, 0.0f);
    EXPECT_EQ(callAndCheck(list, true), static_cast<std::uint64_t>(kVertices)) << "modelview";
    glEnable(GL_NORMALIZE);
    EXPECT_EQ(callAndCheck(list, true), static_cast<std::uint64_t>(kVertices)) << "GL_NORMALIZE";
    glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_FALSE);
    EXPECT_EQ(callAndCheck(list, true), static_cast<std::uint64_t>(kVertices)) << "two-sided";
    glDisable(GL_LIGHT1);
    EXPECT_EQ(callAndCheck(list, true), static_cast<std::uint64_t>(kVertices)) << "light disabled";
    const float shininess = 40.0f;
    glMaterialfv(GL_FRONT, GL_SHININESS, &shininess);
    EXPECT_EQ(callAndCheck(list, true), static_cast<std::uint64_t>(kVertices)) << "material";
    // A change to a value of the same magnitude and opposite zero sign is a change too.
    glLightf(GL_LIGHT0, GL_LINEAR_ATTENUATION, -0.0f);
    EXPECT_EQ(callAndCheck(list, true), static_cast<std::uint64_t>(kVertices)) << "-0 attenuation";
    EXPECT_EQ(callAndCheck(list, true), 0u);
}

TEST_F(ListReuse, AnInheritedNormalIsPartOfTheInputs) {
    const GLuint list = compile(false);  // every vertex takes the current normal at the call
    glNormal3f(0.0f, 0.0f, 1.0f);
    EXPECT_EQ(callAndCheck(list, false), static_cast<std::uint64_t>(kVertices));
    glNormal3f(0.0f, 0.0f, 1.0f);
    EXPECT_EQ(callAndCheck(list, false), 0u);
    glNormal3f(0.6f, 0.0f, 0.8f);
    EXPECT_EQ(callAndCheck(list, false), static_cast<std::uint64_t>(kVertices));
}

TEST_F(ListReuse, UnderColorMaterialTheInheritedColorIsPartOfTheInputs) {
    glEnable(GL_COLOR_MATERIAL);
    const GLuint list = glGenLists(1);
    glNewList(list, GL_COMPILE);
    glBegin(GL_TRIANGLES);  // normals per vertex, the color inherited
    for (const Vtx& v : vs_) {
        glNormal3fv(v.normal);
        glVertex4fv(v.pos);
    }
    glEnd();
    glEndList();
    auto call = [&](const float* color) {
        glColor4fv(color);
        glshimResetStats(ctx_);
        glCallList(list);
        const std::uint64_t lit = stats().vertices_lit;
        const auto got = take();
        glColor4fv(color);
        glBegin(GL_TRIANGLES);
        for (const Vtx& v : vs_) {
            glNormal3fv(v.normal);
            glVertex4fv(v.pos);
        }
        glEnd();
        expectSameDraws(got, take());
        return lit;
    };
    const float a[4] = {0.9f, 0.5f, 0.1f, 1.0f}, b[4] = {0.1f, 0.5f, 0.9f, 1.0f};
    EXPECT_EQ(call(a), static_cast<std::uint64_t>(kVertices));
    EXPECT_EQ(call(a), 0u);
    EXPECT_EQ(call(b), static_cast<std::uint64_t>(kVertices));
}

TEST_F(ListReuse, AMaterialChangeInsideTheBlockAlwaysLightsAgain) {
    const GLuint list = compile(true, true);
    for (int replay = 0; replay < 2; ++replay) {
        glshimResetStats(ctx_);
        glCallList(list);
        EXPECT_EQ(stats().vertices_lit, static_cast<std::uint64_t>(kVertices)) << "replay " << replay;
        take();
        const float white[4] = {0.8f, 0.8f, 0.8f, 1.0f};  // the block's glMaterial stays: undo it
        glMaterialfv(GL_FRONT_AND_BACK, GL_DIFFUSE, white);
    }
}

TEST_F(ListReuse, ARedefinedListIsNeverServedTheOldColors) {
    GLuint list = compile(true);
    EXPECT_EQ(callAndCheck(list, true), static_cast<std::uint64_t>(kVertices));
    glDeleteLists(list, 1);
    for (Vtx& v : vs_) {
        v.normal[0] = -v.normal[0];
        v.normal[2] = 0.5f;
    }
    list = compile(true);
    EXPECT_EQ(callAndCheck(list, true), static_cast<std::uint64_t>(kVertices));
    EXPECT_EQ(callAndCheck(list, true), 0u);
}

}  // namespace
}  // namespace glshim::test
