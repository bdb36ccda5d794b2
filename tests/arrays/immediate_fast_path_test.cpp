// Issue 6: immediate mode's fast path (an attribute gets a per-vertex column only once it changes inside a batch; float calls skip the FP guard) lights exactly as a draw of full arrays does, keeps every error, and never lets an FP trap out (GL 2.1 §2.7, §2.6.3; spec notes §10).
#include <algorithm>
#include <cfenv>
#include <csetjmp>
#include <csignal>
#include <initializer_list>
#include <limits>

#include "array_fixture.hpp"

namespace glshim::test {
namespace {

// Vertices whose attributes are piecewise constant: each attribute changes only at the given
// vertices (batch boundaries are at multiples of 1024), the normal at every vertex.
std::vector<Vtx> piecewiseVertices(int n) {
    const std::vector<Vtx> base = makeVertices(n);
    std::vector<Vtx> vs = base;
    auto from = [&](int i, std::initializer_list<int> at) -> const Vtx& {
        int last = 0;
        for (int a : at)
            if (a <= i) last = a;
        return base[static_cast<std::size_t>(last)];
    };
    for (int i = 0; i < n; ++i) {
        Vtx& v = vs[static_cast<std::size_t>(i)];
        const Vtx& c = from(i, {0, 700, 1023, 1024, 1500, 2100});
        std::copy(c.color, c.color + 4, v.color);
        const Vtx& s = from(i, {0, 1100});
        std::copy(s.secondary, s.secondary + 3, v.secondary);
        const Vtx& t = from(i, {0, 5, 2048});
        std::copy(t.tex, t.tex + 4, v.tex);
        int e = 0;
        for (int a : {1023, 1025, 2047})
            if (a <= i) ++e;
        v.edge = (e % 2) == 0;
    }
    return vs;
}

bool sameColor(const float* a, const float* b, int n) { return std::memcmp(a, b, sizeof(float) * static_cast<std::size_t>(n)) == 0; }

// glBegin … glEnd that sets an attribute only where it differs from the previous vertex's (all of
// them at the first vertex, after current values unlike any vertex's).
void sparseImmediate(GLenum mode, const std::vector<Vtx>& vs) {
    glColor4f(0.9f, 0.1f, 0.2f, 0.3f);
    glSecondaryColor3f(0.4f, 0.4f, 0.1f);
    glTexCoord4f(9, 8, 7, 6);
    glEdgeFlag(GL_FALSE);
    glBegin(mode);
    for (std::size_t i = 0; i < vs.size(); ++i) {
        const Vtx& v = vs[i];
        const Vtx* p = i ? &vs[i - 1] : nullptr;
        glNormal3fv(v.normal);
        if (!p || !sameColor(v.color, p->color, 4)) glColor4fv(v.color);
        if (!p || !sameColor(v.secondary, p->secondary, 3)) glSecondaryColor3fv(v.secondary);
        if (!p || !sameColor(v.tex, p->tex, 4)) glTexCoord4fv(v.tex);
        if (!p || v.edge != p->edge) glEdgeFlag(v.edge ? GL_TRUE : GL_FALSE);
        glVertex4fv(v.pos);
    }
    glEnd();
}

class ImmediateFastPath : public ArrayTest {};

// Lit colors, positions and carried attributes bit for bit as glDrawArrays of full arrays gives
// them, in every mode, with color material so that the color is a lighting input too.
TEST_F(ImmediateFastPath, AttributesChangedInsideBatchesMatchFullArrays) {
    litScene();
    glEnable(GL_COLOR_MATERIAL);
    glColorMaterial(GL_FRONT_AND_BACK, GL_AMBIENT_AND_DIFFUSE);
    const std::vector<Vtx> vs = piecewiseVertices(2600);
    const Columns cols(vs);
    for (GLenum mode : {GL_POINTS, GL_LINES, GL_LINE_STRIP, GL_TRIANGLES, GL_TRIANGLE_STRIP, GL_QUADS, GL_POLYGON}) {
        SCOPED_TRACE(testing::Message() << "mode " << mode);
        sparseImmediate(mode, vs);
        EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));
        const auto got = take();
        cols.bind(kAllAttribs);
        glDrawArrays(mode, 0, static_cast<GLsizei>(vs.size()));
        disableAllArrays();
        expectSameDraws(got, take());
    }
}

// The same with lighting off (colors clamped, not lit) and with lighting on, no color material.
TEST_F(ImmediateFastPath, AttributesChangedInsideBatchesMatchFullArraysUnlitAndUntracked) {
    const std::vector<Vtx> vs = piecewiseVertices(2600);
    const Columns cols(vs);
    for (bool lit : {false, true}) {
        if (lit) litScene();
        sparseImmediate(GL_TRIANGLES, vs);
        const auto got = take();
        cols.bind(kAllAttribs);
        glDrawArrays(GL_TRIANGLES, 0, static_cast<GLsizei>(vs.size()));
        disableAllArrays();
        expectSameDraws(got, take());
    }
}

// Current values set by glArrayElement and by a display list called between Begin and End reach
// the vertices that follow, and only those.
TEST_F(ImmediateFastPath, ArrayElementAndCallListInsideBeginEndSetCurrentValues) {
    litScene();
    glEnable(GL_COLOR_MATERIAL);
    std::vector<Vtx> vs = makeVertices(2200);
    const Columns arrays(vs);  // the color array glArrayElement reads
    const float listColor[4] = {0.2f, 0.8f, 0.4f, 1.0f};
    const float listTex[4] = {0.5f, 0.25f, 0.125f, 2.0f};
    const GLuint list = glGenLists(1);
    glNewList(list, GL_COMPILE);
    glColor4fv(listColor);
    glTexCoord4fv(listTex);
    glEndList();
    const float start[4] = {0.3f, 0.3f, 0.3f, 1.0f};
    // The expected values vertex by vertex.
    float color[4] = {start[0], start[1], start[2], start[3]};
    float tex[4] = {0, 0, 0, 1};
    for (std::size_t i = 0; i < vs.size(); ++i) {
        if (i % 500 == 3) std::copy(vs[i].color, vs[i].color + 4, color);
        if (i == 1300) {
            std::copy(listColor, listColor + 4, color);
            std::copy(listTex, listTex + 4, tex);
        }
        std::copy(color, color + 4, vs[i].color);
        std::copy(tex, tex + 4, vs[i].tex);
    }
    glColor4fv(start);
    glTexCoord4f(0, 0, 0, 1);
    glEnableClientState(GL_VERTEX_ARRAY);
    glVertexPointer(4, GL_FLOAT, 0, arrays.pos.data());
    glEnableClientState(GL_COLOR_ARRAY);
    glColorPointer(4, GL_FLOAT, 0, arrays.color.data());
    glBegin(GL_TRIANGLES);
    for (std::size_t i = 0; i < vs.size(); ++i) {
        glNormal3fv(vs[i].normal);
        if (i == 1300) glCallList(list);
        if (i % 500 == 3) glArrayElement(static_cast<GLint>(i));
        else glVertex4fv(vs[i].pos);
    }
    glEnd();
    disableAllArrays();
    EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));
    const auto got = take();
    const Columns cols(vs);
    cols.bind(kNormal | kColor | kTex);
    glDrawArrays(GL_TRIANGLES, 0, static_cast<GLsizei>(vs.size()));
    disableAllArrays();
    expectSameDraws(got, take());
    glDeleteLists(list, 1);
}

// glMaterial between Begin and End lights what came before with the old material, also when an
// attribute already has its own column in that batch.
TEST_F(ImmediateFastPath, MaterialBetweenBeginEndAfterAColumnStarted) {
    litScene();
    const float tex0[4] = {1, 0, 0, 1}, tex1[4] = {0, 0, 1, 1};
    const float dif0[4] = {0.8f, 0.8f, 0.8f, 1}, dif1[4] = {0.2f, 0.9f, 0.1f, 1};
    const std::vector<Vtx> vs = makeVertices(9);
    auto run = [&](bool sparse, bool change) {
        glMaterialfv(GL_FRONT_AND_BACK, GL_DIFFUSE, dif0);
        glTexCoord4fv(tex0);
        glBegin(GL_POINTS);
        for (std::size_t i = 0; i < vs.size(); ++i) {
            if (i == 4 && change) glMaterialfv(GL_FRONT_AND_BACK, GL_DIFFUSE, dif1);
            glNormal3fv(vs[i].normal);
            if (!sparse || i == 2 || i == 6) glTexCoord4fv(i >= 2 && i < 6 ? tex1 : tex0);
            glVertex4fv(vs[i].pos);
        }
        glEnd();
        return take();
    };
    const auto sparse = run(true, true);
    const auto dense = run(false, true);  // every vertex sets its texture coordinates
    expectSameDraws(sparse, dense);
    const auto before = flatten(run(true, false));
    const auto after = flatten(sparse);
    ASSERT_EQ(after.size(), vs.size());
    ASSERT_EQ(before.size(), vs.size());
    for (std::size_t i = 0; i < vs.size(); ++i) {
        SCOPED_TRACE(testing::Message() << "vertex " << i);
        EXPECT_EQ(after[i].tex_coord[0], i >= 2 && i < 6 ? 0.0f : 1.0f);
        if (i < 4) EXPECT_EQ(std::memcmp(after[i].color, before[i].color, sizeof after[i].color), 0);
        else EXPECT_NE(after[i].color[1], before[i].color[1]);  // the new diffuse from vertex 4 on
    }
}

// The fast path keeps the errors and no-ops of the general one: NULL is INVALID_VALUE (spec notes
// §10) and changes nothing, a vertex outside Begin/End draws nothing, and under GL_COMPILE the calls
// are recorded, not executed.
TEST_F(ImmediateFastPath, NullPointersOutsideBeginEndAndCompileKeepTheirEffects) {
    const float n0[3] = {0.0f, 0.6f, 0.8f};
    glNormal3fv(n0);
    glNormal3fv(nullptr);
    EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_INVALID_VALUE));
    glColor4fv(nullptr);
    EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_INVALID_VALUE));
    glTexCoord2fv(nullptr);
    EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_INVALID_VALUE));
    glSecondaryColor3fv(nullptr);
    EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_INVALID_VALUE));
    float got[4] = {};
    glGetFloatv(GL_CURRENT_NORMAL, got);
    EXPECT_EQ(got[0], n0[0]);
    EXPECT_EQ(got[1], n0[1]);
    EXPECT_EQ(got[2], n0[2]);
    glBegin(GL_POINTS);
    glVertex3fv(nullptr);
    glEnd();
    EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_INVALID_VALUE));
    EXPECT_TRUE(captured().empty());
    const float p[3] = {0.1f, 0.2f, 0.3f};
    glVertex3fv(p);  // outside Begin/End: no effect, no error
    EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));
    EXPECT_TRUE(captured().empty());

    // GL_COMPILE: nothing executes now (the current normal stays), the list draws the point later.
    const float n1[3] = {1.0f, 0.0f, 0.0f}, c1[4] = {0.25f, 0.5f, 0.75f, 1.0f};
    const GLuint list = glGenLists(1);
    glNewList(list, GL_COMPILE);
    glNormal3fv(n1);
    glColor4fv(c1);
    glBegin(GL_POINTS);
    glVertex3fv(p);
    glEnd();
    glEndList();
    glGetFloatv(GL_CURRENT_NORMAL, got);
    EXPECT_EQ(got[0], n0[0]);
    EXPECT_TRUE(captured().empty());
    glCallList(list);
    glGetFloatv(GL_CURRENT_NORMAL, got);
    EXPECT_EQ(got[0], n1[0]);
    glGetFloatv(GL_CURRENT_COLOR, got);
    EXPECT_EQ(got[2], c1[2]);
    const auto draws = take();
    ASSERT_EQ(flatten(draws).size(), 1u);
    EXPECT_EQ(flatten(draws)[0].color[2], c1[2]);
    EXPECT_EQ(flatten(draws)[0].position[1], p[1]);

    // GL_COMPILE_AND_EXECUTE: recorded and executed.
    glNewList(list, GL_COMPILE_AND_EXECUTE);
    glNormal3fv(n0);
    glBegin(GL_POINTS);
    glVertex3fv(p);
    glEnd();
    glEndList();
    glGetFloatv(GL_CURRENT_NORMAL, got);
    EXPECT_EQ(got[1], n0[1]);
    EXPECT_EQ(flatten(take()).size(), 1u);
    glCallList(list);
    EXPECT_EQ(flatten(take()).size(), 1u);
    EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));
    glDeleteLists(list, 1);
}

sigjmp_buf gTrapJump;
void onTrap(int) { siglongjmp(gTrapJump, 1); }

// A float glVertex takes no FP guard itself; the batch it fills is lit inside it. With the caller's
// traps unmasked and hostile values (overflowing distances, NaN normals) nothing traps, and the
// caller's flags and masks are exactly as they were.
TEST_F(ImmediateFastPath, FullBatchesLitInsideGlVertexNeverTrapAndRestoreTheEnvironment) {
    litScene();
    glLightf(GL_LIGHT0, GL_QUADRATIC_ATTENUATION, 1.0f);
    const float qnan = std::numeric_limits<float>::quiet_NaN();
    std::vector<Vtx> vs = makeVertices(3 * 1024 + 5);
    for (std::size_t i = 0; i < vs.size(); ++i) {
        if (i % 3 == 0) vs[i].pos[0] = 3e38f;
        if (i % 7 == 0) vs[i].normal[1] = qnan;
        if (i % 11 == 0) vs[i].pos[3] = 1e-30f;
    }
    struct sigaction sa{}, old{};
    sa.sa_handler = onTrap;
    sigemptyset(&sa.sa_mask);
    ASSERT_EQ(sigaction(SIGFPE, &sa, &old), 0);
    constexpr int kTraps = FE_INVALID | FE_DIVBYZERO | FE_OVERFLOW;
    volatile bool trapped = false;
    int flagsAfter = 0, trapsAfter = 0;
    if (sigsetjmp(gTrapJump, 1) == 0) {
        std::feclearexcept(FE_ALL_EXCEPT);
        std::feraiseexcept(FE_UNDERFLOW);  // a flag of the caller's, to be kept
        feenableexcept(kTraps);
        glBegin(GL_POINTS);
        for (const Vtx& v : vs) {
            glNormal3fv(v.normal);
            glVertex4fv(v.pos);
        }
        glEnd();
        flagsAfter = std::fetestexcept(FE_ALL_EXCEPT);
        trapsAfter = fegetexcept();
        fedisableexcept(FE_ALL_EXCEPT);
    } else {
        trapped = true;
        fedisableexcept(FE_ALL_EXCEPT);
    }
    std::feclearexcept(FE_ALL_EXCEPT);
    sigaction(SIGFPE, &old, nullptr);
    ASSERT_FALSE(trapped) << "SIGFPE inside glshim";
    EXPECT_EQ(flagsAfter, FE_UNDERFLOW);
    EXPECT_EQ(trapsAfter, kTraps);
    const auto got = flatten(take());
    ASSERT_EQ(got.size(), vs.size());
    for (const GlshimCapturedVertex& v : got)
        for (int k = 0; k < 4; ++k) {
            EXPECT_GE(v.color[k], 0.0f);
            EXPECT_LE(v.color[k], 1.0f);
        }
}

}  // namespace
}  // namespace glshim::test
