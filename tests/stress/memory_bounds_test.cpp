// Issue 18.2: memory glshim holds for a program's lists is bounded by what the program keeps,
// and comes back when the lists go. Each test measures the process's resident set (/proc/self/statm)
// around a pattern of 10^5 or more calls and asserts a fixed budget derived from the data the
// program keeps alive, never a timing. Under a sanitizer (its shadow memory and quarantine are
// resident too) the bounds mean nothing, and the tests skip.
#include <GL/gl.h>
#include <gtest/gtest.h>

#include <cmath>
#include <cstddef>
#include <cstdio>
#include <set>
#include <vector>

#include "common/process_memory.hpp"
#include "glshim/glshim.h"

namespace glshim::test {
namespace {

class MemoryBounds : public ::testing::Test {
protected:
    void SetUp() override {
#ifdef GLSHIM_TEST_UNDER_SANITIZER
        GTEST_SKIP() << "resident-set bounds are not meaningful under a sanitizer";
#endif
        ASSERT_NE(residentBytes(), 0u) << "/proc/self/statm unreadable";
        // The capture backend, its record cleared as the test goes: what is measured is what glshim
        // holds, not what a driver keeps of 10^5 draws it has not flushed.
        GlshimContextDesc desc{backend(), 32, 32};
        ctx_ = glshimCreateContext(&desc);
        ASSERT_NE(ctx_, nullptr);
        ASSERT_EQ(glshimMakeCurrent(ctx_), 1);
        glEnable(GL_LIGHTING);
        glEnable(GL_LIGHT0);
        const float pos[4] = {0.3f, 0.5f, 1.0f, 0.0f};
        glLightfv(GL_LIGHT0, GL_POSITION, pos);
    }
    virtual GlshimBackend backend() const { return GLSHIM_BACKEND_CAPTURE; }
    void TearDown() override {
        if (!ctx_) return;
        glshimMakeCurrent(nullptr);
        glshimDestroyContext(ctx_);
    }
    static void triangle(float t) {
        glBegin(GL_TRIANGLES);
        glNormal3f(0.0f, 0.0f, 1.0f);
        glVertex3f(-0.5f, -0.5f, t);
        glVertex3f(0.5f, -0.5f, t);
        glVertex3f(0.0f, 0.5f, t);
        glEnd();
    }
    GlshimContext* ctx_ = nullptr;
};

// The pattern a program that rebuilds a small list every frame makes: the replaced list's lit
// colors go with it. (Before: +188 MB over 10^5 iterations, 1.9 KB each.)
TEST_F(MemoryBounds, RedefiningAndCallingAListEveryFrameHoldsNothingMore) {
    const GLuint list = glGenLists(1);
    ASSERT_NE(list, 0u);
    auto frame = [&](int i) {
        glNewList(list, GL_COMPILE);
        triangle(static_cast<float>(i % 7) * 0.01f);
        glEndList();
        glRotatef(1.0f, 0.0f, 0.0f, 1.0f);  // a new modelview: each replay lights again
        glCallList(list);
        glshimCaptureClear(ctx_);
    };
    for (int i = 0; i < 2000; ++i) frame(i);  // warm-up: the allocator's pools settle
    const std::size_t before = residentBytes();
    for (int i = 0; i < 100000; ++i) frame(i);
    EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));
    const std::size_t after = residentBytes();
    // One 3-vertex list is alive: a few KiB. 8 MiB leaves room for the allocator's slack only.
    EXPECT_LT(after, before + 8 * kMiB) << "grew by " << (after - before) / 1024 << " KiB";
}

// 2·10^5 one-triangle lists, each called (lit colors kept for each), then deleted: what glshim
// held for them comes back. (Before: 670 MB held, not released by glDeleteLists.)
TEST_F(MemoryBounds, DeletedListsGiveTheirMemoryBack) {
    constexpr GLsizei kLists = 200000;
    const std::size_t before = residentBytes();
    const GLuint base = glGenLists(kLists);
    ASSERT_NE(base, 0u);
    for (GLsizei i = 0; i < kLists; ++i) {
        glNewList(base + static_cast<GLuint>(i), GL_COMPILE);
        triangle(0.0f);
        glEndList();
    }
    for (GLsizei i = 0; i < kLists; ++i) {
        glCallList(base + static_cast<GLuint>(i));
        glshimCaptureClear(ctx_);
    }
    ASSERT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));
    const std::size_t full = residentBytes();
    glDeleteLists(base, kLists);
    ASSERT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));
    const std::size_t after = residentBytes();
    std::printf("resident: before %zu MiB, with the lists %zu MiB, after glDeleteLists %zu MiB\n",
                before / kMiB, full / kMiB, after / kMiB);
    // The data is 200000 x 3 vertices of 7 floats (position, normal): 17 MB. The lists alive may
    // take the data, 1 KiB of bookkeeping each (block, command, name), and the lit-color cache's
    // budget (64 MiB, geometry/lit_cache.hpp). (Before: 670 MB for one-point lists.)
    const std::size_t data = std::size_t{kLists} * 3 * 7 * sizeof(float);
    EXPECT_LT(full, before + data + std::size_t{kLists} * 1024 + 64 * kMiB);
    EXPECT_LT(after, before + 32 * kMiB) << "not given back after glDeleteLists";
}

// glGenLists(1) in a loop costs one lookup per call, and the names are new each time.
TEST_F(MemoryBounds, GenListsOneAtATimeHandsOutNewNames) {
    std::set<GLuint> names;
    for (int i = 0; i < 100000; ++i) {
        const GLuint n = glGenLists(1);
        ASSERT_NE(n, 0u);
        ASSERT_TRUE(names.insert(n).second) << "name " << n << " handed out twice";
    }
    for (const GLuint n : names) EXPECT_TRUE(glIsList(n));
}

// When the names above the largest in use run out, the gaps below are searched.
TEST_F(MemoryBounds, GenListsFindsAGapWhenTheTopNameIsTaken) {
    glNewList(0xFFFFFFFFu, GL_COMPILE);
    glEndList();
    glNewList(2, GL_COMPILE);
    glEndList();
    ASSERT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));
    EXPECT_EQ(glGenLists(1), 1u);
    EXPECT_EQ(glGenLists(3), 3u);  // 1 and 2 are taken now
    EXPECT_EQ(glGenLists(1), 6u);
    EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));
}

// The forward backend (the driver draws what glshim lit): large lists and draws.
class LargeDraws : public MemoryBounds {
protected:
    GlshimBackend backend() const override { return GLSHIM_BACKEND_FORWARD; }
};

// A list of 10^7 vertices: compiled in compact parts, replayed in bounded parts, given back when
// deleted. (Before: 2.87 GB peak on its first replay, 2.18 GB kept after glDeleteLists; Mesa
// 0.42 GB.)
TEST_F(LargeDraws, ATenMillionVertexListPeaksNearItsDataAndGoesWithIt) {
    constexpr int kVertices = 10000000;
    const std::size_t before = residentBytes();
    glNewList(1, GL_COMPILE);
    glBegin(GL_TRIANGLES);
    for (int i = 0; i < kVertices; ++i) {
        glNormal3f(0.0f, 0.0f, 1.0f);
        glVertex3f(static_cast<float>(i % 3), static_cast<float>(i % 5), 0.0f);
    }
    glEnd();
    glEndList();
    glCallList(1);
    glFinish();
    ASSERT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));
    const std::size_t peak = peakResidentBytes();
    glDeleteLists(1, 1);
    const std::size_t after = residentBytes();
    std::printf("resident: before %zu MiB, peak %zu MiB, after glDeleteLists %zu MiB\n", before / kMiB,
                peak / kMiB, after / kMiB);
    // The data: 7 floats (position, normal) and one attribute byte per vertex, 290 MB. Beside
    // it: one part being recorded, the replay's parts and the driver's own buffers, 256 MiB.
    const std::size_t data = std::size_t{kVertices} * (7 * sizeof(float) + 1);
    EXPECT_LT(peak, before + data + 256 * kMiB);
    EXPECT_LT(after, before + 160 * kMiB) << "not given back after glDeleteLists";
}

// glDrawElements of 10^7 indices, each vertex once in reverse order, from client arrays of
// positions and normals (and, with `unit1`, texture coordinates of unit 1, which glshim carries
// beside the lit colors): the peak resident set during the draw, over what it was before.
std::size_t tenMillionIndicesPeak(bool unit1) {
    constexpr std::size_t kVertices = 10000000;
    std::vector<float> positions(3 * kVertices), normals(3 * kVertices), texCoords(unit1 ? 2 * kVertices : 0);
    std::vector<GLuint> indices(kVertices);
    for (std::size_t i = 0; i < kVertices; ++i) {
        positions[3 * i] = static_cast<float>(i % 3);
        positions[3 * i + 1] = static_cast<float>(i % 5);
        normals[3 * i + 2] = 1.0f;
        if (unit1) texCoords[2 * i] = static_cast<float>(i % 7);
        indices[i] = static_cast<GLuint>(kVertices - 1 - i);
    }
    glEnableClientState(GL_VERTEX_ARRAY);
    glEnableClientState(GL_NORMAL_ARRAY);
    glVertexPointer(3, GL_FLOAT, 0, positions.data());
    glNormalPointer(GL_FLOAT, 0, normals.data());
    if (unit1) {
        glClientActiveTexture(GL_TEXTURE1);
        glEnableClientState(GL_TEXTURE_COORD_ARRAY);
        glTexCoordPointer(2, GL_FLOAT, 0, texCoords.data());
        glClientActiveTexture(GL_TEXTURE0);
    }
    const std::size_t before = residentBytes();
    glDrawElements(GL_TRIANGLES, static_cast<GLsizei>(kVertices / 3 * 3), GL_UNSIGNED_INT, indices.data());
    glFinish();
    EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));
    const std::size_t peak = peakResidentBytes();
    std::printf("resident: before the draw %zu MiB, peak %zu MiB\n", before / kMiB, peak / kMiB);
    return peak > before ? peak - before : 0;
}
constexpr std::size_t kTenMillion = 10000000;

// glDrawElements of 10^7 indices goes in bounded parts. (Before: +958 MB; Mesa +87 MB.)
TEST_F(LargeDraws, TenMillionIndicesDrawInBoundedParts) {
    // glshim's copy of the indices (4 bytes each) and 192 MiB for the parts and the driver.
    EXPECT_LT(tenMillionIndicesPeak(false), kTenMillion * sizeof(GLuint) + 192 * kMiB);
}

// The same with texture coordinates of unit 1: still in parts, the carried coordinates fetched
// per part by serial. (Before: +1310 MiB.)
TEST_F(LargeDraws, TenMillionIndicesWithCarriedAttributesDrawInBoundedParts) {
    // glshim's copy of the indices and the parts' serials (4 bytes each), and 192 MiB for the
    // parts and the driver.
    EXPECT_LT(tenMillionIndicesPeak(true), 2 * kTenMillion * sizeof(GLuint) + 192 * kMiB);
}

// A draw of 10^7 vertices from client arrays compiled into a list (its vertices dereferenced
// then, GL 2.1 §5.4), replayed and deleted: recording holds a part beside the list's compact copy,
// the replay goes in parts, and the memory comes back. Indexed: glDrawElements of 10^7 indices,
// each vertex once, in reverse order (before: peak +1279 MiB, +942 MiB kept after glDeleteLists,
// the whole vertex set gathered in 19 columns while recording and lit at once on replay, into
// scratch kept afterwards); otherwise glDrawArrays (before: peak +1011 MiB, gathered whole).
void compiledDrawBounds(bool indexed) {
    std::vector<float> positions(3 * kTenMillion), normals(3 * kTenMillion);
    std::vector<GLuint> indices(indexed ? kTenMillion : 0);
    for (std::size_t i = 0; i < kTenMillion; ++i) {
        positions[3 * i] = static_cast<float>(i % 3);
        positions[3 * i + 1] = static_cast<float>(i % 5);
        normals[3 * i + 2] = 1.0f;
        if (indexed) indices[i] = static_cast<GLuint>(kTenMillion - 1 - i);
    }
    glEnableClientState(GL_VERTEX_ARRAY);
    glEnableClientState(GL_NORMAL_ARRAY);
    glVertexPointer(3, GL_FLOAT, 0, positions.data());
    glNormalPointer(GL_FLOAT, 0, normals.data());
    const std::size_t before = residentBytes();
    const GLsizei count = static_cast<GLsizei>(kTenMillion / 3 * 3);
    glNewList(1, GL_COMPILE);
    if (indexed)
        glDrawElements(GL_TRIANGLES, count, GL_UNSIGNED_INT, indices.data());
    else
        glDrawArrays(GL_TRIANGLES, 0, count);
    glEndList();
    const std::size_t compiled = residentBytes();
    glCallList(1);
    glFinish();
    ASSERT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));
    const std::size_t peak = peakResidentBytes();
    glDeleteLists(1, 1);
    const std::size_t after = residentBytes();
    std::printf("resident: before %zu MiB, compiled %zu MiB, peak %zu MiB, after glDeleteLists %zu MiB\n",
                before / kMiB, compiled / kMiB, peak / kMiB, after / kMiB);
    // The data: a position and a normal (7 floats as the list keeps them) per vertex, and an
    // index each when indexed: 280 or 320 MB. Beside it: a part being gathered or replayed and
    // the driver's own buffers, 256 MiB.
    const std::size_t data = kTenMillion * (7 * sizeof(float) + (indexed ? sizeof(GLuint) : 0));
    EXPECT_LT(peak, before + data + 256 * kMiB);
    EXPECT_LT(after, before + 160 * kMiB) << "not given back after glDeleteLists";
}

TEST_F(LargeDraws, ACompiledTenMillionIndexDrawPeaksNearItsDataAndGoesWithIt) { compiledDrawBounds(true); }
TEST_F(LargeDraws, ACompiledTenMillionVertexDrawPeaksNearItsDataAndGoesWithIt) { compiledDrawBounds(false); }

// An immediate-mode GL_POLYGON of 4·10^6 vertices streams as its fan: what it holds does not
// grow with the polygon. One-sided (before: +483 MB and 2.65 s, every lit vertex kept until
// glEnd; Mesa +81 MB, 0.58 s; now +77 MB, 0.58 s) and two-sided, where the face that picks the
// colors is known after the first triangles (before: every lit vertex kept until glEnd).
std::size_t polygonPeak(bool twoSided) {
    constexpr int kVertices = 4000000;
    glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, twoSided ? GL_TRUE : GL_FALSE);
    const std::size_t before = residentBytes();
    glBegin(GL_POLYGON);
    for (int i = 0; i < kVertices; ++i) {
        const double a = 6.283185307179586 * i / kVertices;
        glNormal3f(0.0f, 0.0f, 1.0f);
        glVertex2f(static_cast<float>(0.9 * std::cos(a)), static_cast<float>(0.9 * std::sin(a)));
    }
    glEnd();
    glFinish();
    EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));
    const std::size_t peak = peakResidentBytes();
    std::printf("resident: before %zu MiB, peak %zu MiB\n", before / kMiB, peak / kMiB);
    return peak > before ? peak - before : 0;
}

// One batch being lit and assembled, the driver's own vertex buffers: 128 MiB whatever the
// count (the polygon's lit vertices alone would be 700 MB).
TEST_F(LargeDraws, AnImmediatePolygonStreamsUnderOneSidedLighting) { EXPECT_LT(polygonPeak(false), 128 * kMiB); }
TEST_F(LargeDraws, AnImmediatePolygonStreamsUnderTwoSidedLighting) { EXPECT_LT(polygonPeak(true), 128 * kMiB); }

}  // namespace
}  // namespace glshim::test
