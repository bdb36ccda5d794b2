// Buffer objects (GL 2.1 §2.9): the object API and its errors, buffer-sourced arrays and indices, and reads that would leave a buffer.
#include "array_fixture.hpp"

namespace glshim::test {
namespace {

class Buffers : public ArrayTest {
protected:
    GLenum err() { return glGetError(); }
    GLuint makeBuffer(GLenum target, const void* data, std::size_t bytes, GLenum usage = GL_STATIC_DRAW) {
        GLuint b = 0;
        glGenBuffers(1, &b);
        glBindBuffer(target, b);
        glBufferData(target, static_cast<GLsizeiptr>(bytes), data, usage);
        return b;
    }
    GLint param(GLenum target, GLenum pname) {
        GLint v = -12345;
        glGetBufferParameteriv(target, pname, &v);
        return v;
    }
};

constexpr GLenum kNoError = GL_NO_ERROR;

TEST_F(Buffers, GenIsBindDelete) {
    GLuint names[3] = {0, 0, 0};
    glGenBuffers(3, names);
    EXPECT_NE(names[0], 0u);
    EXPECT_NE(names[0], names[1]);
    EXPECT_NE(names[1], names[2]);
    EXPECT_NE(names[0], names[2]);
    // A generated name is a buffer object only once bound.
    EXPECT_FALSE(glIsBuffer(names[0]));
    glBindBuffer(GL_ARRAY_BUFFER, names[0]);
    EXPECT_TRUE(glIsBuffer(names[0]));
    GLint v = 0;
    glGetIntegerv(GL_ARRAY_BUFFER_BINDING, &v);
    EXPECT_EQ(static_cast<GLuint>(v), names[0]);
    // Initial state, Table 2.6.
    EXPECT_EQ(param(GL_ARRAY_BUFFER, GL_BUFFER_SIZE), 0);
    EXPECT_EQ(param(GL_ARRAY_BUFFER, GL_BUFFER_USAGE), GL_STATIC_DRAW);
    EXPECT_EQ(param(GL_ARRAY_BUFFER, GL_BUFFER_ACCESS), GL_READ_WRITE);
    EXPECT_EQ(param(GL_ARRAY_BUFFER, GL_BUFFER_MAPPED), GL_FALSE);
    // Names glGenBuffers did not return can be bound too (GL 2.1).
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, 777);
    EXPECT_TRUE(glIsBuffer(777));
    glGetIntegerv(GL_ELEMENT_ARRAY_BUFFER_BINDING, &v);
    EXPECT_EQ(v, 777);
    // Later names skip those in use.
    GLuint more[2];
    glGenBuffers(2, more);
    for (GLuint m : more) {
        EXPECT_NE(m, names[0]);
        EXPECT_NE(m, names[1]);
        EXPECT_NE(m, names[2]);
        EXPECT_NE(m, 777u);
    }
    // Deleting a bound buffer unbinds it; zero and unknown names are ignored.
    const GLuint del[4] = {0, names[0], 777, 123456};
    glDeleteBuffers(4, del);
    EXPECT_EQ(err(), kNoError);
    EXPECT_FALSE(glIsBuffer(names[0]));
    EXPECT_FALSE(glIsBuffer(777));
    glGetIntegerv(GL_ARRAY_BUFFER_BINDING, &v);
    EXPECT_EQ(v, 0);
    glGetIntegerv(GL_ELEMENT_ARRAY_BUFFER_BINDING, &v);
    EXPECT_EQ(v, 0);
    EXPECT_FALSE(glIsBuffer(0));
}

TEST_F(Buffers, DataSubDataAndReadBack) {
    const std::uint8_t bytes[8] = {1, 2, 3, 4, 5, 6, 7, 8};
    makeBuffer(GL_ARRAY_BUFFER, bytes, 8, GL_DYNAMIC_DRAW);
    EXPECT_EQ(err(), kNoError);
    EXPECT_EQ(param(GL_ARRAY_BUFFER, GL_BUFFER_SIZE), 8);
    EXPECT_EQ(param(GL_ARRAY_BUFFER, GL_BUFFER_USAGE), GL_DYNAMIC_DRAW);
    const std::uint8_t patch[3] = {90, 91, 92};
    glBufferSubData(GL_ARRAY_BUFFER, 5, 3, patch);
    std::uint8_t back[8] = {};
    glGetBufferSubData(GL_ARRAY_BUFFER, 0, 8, back);
    EXPECT_EQ(err(), kNoError);
    const std::uint8_t want[8] = {1, 2, 3, 4, 5, 90, 91, 92};
    for (int i = 0; i < 8; ++i) EXPECT_EQ(back[i], want[i]);
    // NULL data: a store of the size (glshim zeroes it).
    glBufferData(GL_ARRAY_BUFFER, 4, nullptr, GL_STREAM_READ);
    EXPECT_EQ(param(GL_ARRAY_BUFFER, GL_BUFFER_SIZE), 4);
    std::uint8_t four[4] = {9, 9, 9, 9};
    glGetBufferSubData(GL_ARRAY_BUFFER, 0, 4, four);
    for (std::uint8_t b : four) EXPECT_EQ(b, 0);
    // Every usage is accepted.
    for (GLenum u : {GL_STREAM_DRAW, GL_STREAM_READ, GL_STREAM_COPY, GL_STATIC_DRAW, GL_STATIC_READ, GL_STATIC_COPY,
                     GL_DYNAMIC_DRAW, GL_DYNAMIC_READ, GL_DYNAMIC_COPY}) {
        glBufferData(GL_ARRAY_BUFFER, 2, bytes, u);
        EXPECT_EQ(param(GL_ARRAY_BUFFER, GL_BUFFER_USAGE), static_cast<GLint>(u));
    }
    EXPECT_EQ(err(), kNoError);
}

TEST_F(Buffers, MapUnmap) {
    const float data[4] = {1, 2, 3, 4};
    makeBuffer(GL_ARRAY_BUFFER, data, sizeof data);
    void* p = glMapBuffer(GL_ARRAY_BUFFER, GL_WRITE_ONLY);
    ASSERT_NE(p, nullptr);
    EXPECT_EQ(param(GL_ARRAY_BUFFER, GL_BUFFER_MAPPED), GL_TRUE);
    EXPECT_EQ(param(GL_ARRAY_BUFFER, GL_BUFFER_ACCESS), GL_WRITE_ONLY);
    void* q = nullptr;
    glGetBufferPointerv(GL_ARRAY_BUFFER, GL_BUFFER_MAP_POINTER, &q);
    EXPECT_EQ(q, p);
    static_cast<float*>(p)[2] = 42.0f;
    // A mapped buffer: mapping again, sub-data and read-back fail.
    EXPECT_EQ(glMapBuffer(GL_ARRAY_BUFFER, GL_READ_ONLY), nullptr);
    EXPECT_EQ(err(), static_cast<GLenum>(GL_INVALID_OPERATION));
    glBufferSubData(GL_ARRAY_BUFFER, 0, 4, data);
    EXPECT_EQ(err(), static_cast<GLenum>(GL_INVALID_OPERATION));
    float back[4];
    glGetBufferSubData(GL_ARRAY_BUFFER, 0, 16, back);
    EXPECT_EQ(err(), static_cast<GLenum>(GL_INVALID_OPERATION));
    EXPECT_EQ(glUnmapBuffer(GL_ARRAY_BUFFER), GL_TRUE);
    EXPECT_EQ(param(GL_ARRAY_BUFFER, GL_BUFFER_MAPPED), GL_FALSE);
    glGetBufferPointerv(GL_ARRAY_BUFFER, GL_BUFFER_MAP_POINTER, &q);
    EXPECT_EQ(q, nullptr);
    glGetBufferSubData(GL_ARRAY_BUFFER, 0, 16, back);
    EXPECT_EQ(back[2], 42.0f);
    EXPECT_EQ(glUnmapBuffer(GL_ARRAY_BUFFER), GL_FALSE);
    EXPECT_EQ(err(), static_cast<GLenum>(GL_INVALID_OPERATION));
    // Respecifying a mapped buffer unmaps it.
    ASSERT_NE(glMapBuffer(GL_ARRAY_BUFFER, GL_READ_WRITE), nullptr);
    glBufferData(GL_ARRAY_BUFFER, 8, nullptr, GL_STATIC_DRAW);
    EXPECT_EQ(param(GL_ARRAY_BUFFER, GL_BUFFER_MAPPED), GL_FALSE);
    EXPECT_EQ(param(GL_ARRAY_BUFFER, GL_BUFFER_ACCESS), GL_READ_WRITE);
    // An empty buffer still maps to an address.
    glBufferData(GL_ARRAY_BUFFER, 0, nullptr, GL_STATIC_DRAW);
    EXPECT_NE(glMapBuffer(GL_ARRAY_BUFFER, GL_READ_ONLY), nullptr);
    EXPECT_EQ(glUnmapBuffer(GL_ARRAY_BUFFER), GL_TRUE);
    EXPECT_EQ(err(), kNoError);
}

TEST_F(Buffers, Errors) {
    GLuint b = 0;
    const std::uint8_t data[16] = {};
    GLint v = 0;
    // Bad target.
    glBindBuffer(GL_TEXTURE_2D, 1);
    EXPECT_EQ(err(), static_cast<GLenum>(GL_INVALID_ENUM));
    glBufferData(GL_TEXTURE_2D, 4, data, GL_STATIC_DRAW);
    EXPECT_EQ(err(), static_cast<GLenum>(GL_INVALID_ENUM));
    glBufferSubData(GL_TEXTURE_2D, 0, 4, data);
    EXPECT_EQ(err(), static_cast<GLenum>(GL_INVALID_ENUM));
    EXPECT_EQ(glMapBuffer(GL_TEXTURE_2D, GL_READ_ONLY), nullptr);
    EXPECT_EQ(err(), static_cast<GLenum>(GL_INVALID_ENUM));
    EXPECT_EQ(glUnmapBuffer(GL_TEXTURE_2D), GL_FALSE);
    EXPECT_EQ(err(), static_cast<GLenum>(GL_INVALID_ENUM));
    glGetBufferParameteriv(GL_TEXTURE_2D, GL_BUFFER_SIZE, &v);
    EXPECT_EQ(err(), static_cast<GLenum>(GL_INVALID_ENUM));
    // No buffer bound.
    glBufferData(GL_ARRAY_BUFFER, 4, data, GL_STATIC_DRAW);
    EXPECT_EQ(err(), static_cast<GLenum>(GL_INVALID_OPERATION));
    glBufferSubData(GL_ARRAY_BUFFER, 0, 4, data);
    EXPECT_EQ(err(), static_cast<GLenum>(GL_INVALID_OPERATION));
    EXPECT_EQ(glMapBuffer(GL_ARRAY_BUFFER, GL_READ_ONLY), nullptr);
    EXPECT_EQ(err(), static_cast<GLenum>(GL_INVALID_OPERATION));
    glGetBufferParameteriv(GL_ARRAY_BUFFER, GL_BUFFER_SIZE, &v);
    EXPECT_EQ(err(), static_cast<GLenum>(GL_INVALID_OPERATION));
    void* p = nullptr;
    glGetBufferPointerv(GL_ARRAY_BUFFER, GL_BUFFER_MAP_POINTER, &p);
    EXPECT_EQ(err(), static_cast<GLenum>(GL_INVALID_OPERATION));
    // Negative counts and sizes.
    glGenBuffers(-1, &b);
    EXPECT_EQ(err(), static_cast<GLenum>(GL_INVALID_VALUE));
    glDeleteBuffers(-1, &b);
    EXPECT_EQ(err(), static_cast<GLenum>(GL_INVALID_VALUE));
    b = makeBuffer(GL_ARRAY_BUFFER, data, 16);
    glBufferData(GL_ARRAY_BUFFER, -1, data, GL_STATIC_DRAW);
    EXPECT_EQ(err(), static_cast<GLenum>(GL_INVALID_VALUE));
    glBufferData(GL_ARRAY_BUFFER, 4, data, GL_RGBA);
    EXPECT_EQ(err(), static_cast<GLenum>(GL_INVALID_ENUM));
    EXPECT_EQ(param(GL_ARRAY_BUFFER, GL_BUFFER_SIZE), 16);  // unchanged
    // Sub-data ranges.
    glBufferSubData(GL_ARRAY_BUFFER, -1, 4, data);
    EXPECT_EQ(err(), static_cast<GLenum>(GL_INVALID_VALUE));
    glBufferSubData(GL_ARRAY_BUFFER, 0, -4, data);
    EXPECT_EQ(err(), static_cast<GLenum>(GL_INVALID_VALUE));
    glBufferSubData(GL_ARRAY_BUFFER, 13, 4, data);
    EXPECT_EQ(err(), static_cast<GLenum>(GL_INVALID_VALUE));
    glBufferSubData(GL_ARRAY_BUFFER, 16, 0, data);
    EXPECT_EQ(err(), kNoError);
    std::uint8_t back[16];
    glGetBufferSubData(GL_ARRAY_BUFFER, 10, 7, back);
    EXPECT_EQ(err(), static_cast<GLenum>(GL_INVALID_VALUE));
    // Bad enums.
    EXPECT_EQ(glMapBuffer(GL_ARRAY_BUFFER, GL_RGBA), nullptr);
    EXPECT_EQ(err(), static_cast<GLenum>(GL_INVALID_ENUM));
    glGetBufferParameteriv(GL_ARRAY_BUFFER, GL_RGBA, &v);
    EXPECT_EQ(err(), static_cast<GLenum>(GL_INVALID_ENUM));
    glGetBufferPointerv(GL_ARRAY_BUFFER, GL_BUFFER_SIZE, &p);
    EXPECT_EQ(err(), static_cast<GLenum>(GL_INVALID_ENUM));
    // Inside Begin/End.
    glBegin(GL_POINTS);
    glBindBuffer(GL_ARRAY_BUFFER, 0);
    glEnd();
    EXPECT_EQ(err(), static_cast<GLenum>(GL_INVALID_OPERATION));
    glGetIntegerv(GL_ARRAY_BUFFER_BINDING, &v);
    EXPECT_EQ(static_cast<GLuint>(v), b);
    // The other GL 2.1 targets are accepted and recorded.
    glBindBuffer(GL_PIXEL_PACK_BUFFER, b);
    glBindBuffer(GL_PIXEL_UNPACK_BUFFER, b);
    EXPECT_EQ(err(), kNoError);
    glGetIntegerv(GL_PIXEL_PACK_BUFFER_BINDING, &v);
    EXPECT_EQ(static_cast<GLuint>(v), b);
    glGetIntegerv(GL_PIXEL_UNPACK_BUFFER_BINDING, &v);
    EXPECT_EQ(static_cast<GLuint>(v), b);
}

TEST_F(Buffers, ArbAliases) {
    GLuint b = 0;
    glGenBuffersARB(1, &b);
    glBindBufferARB(GL_ARRAY_BUFFER_ARB, b);
    EXPECT_TRUE(glIsBufferARB(b));
    const float data[2] = {5, 6};
    glBufferDataARB(GL_ARRAY_BUFFER_ARB, 8, data, GL_STATIC_DRAW_ARB);
    glBufferSubDataARB(GL_ARRAY_BUFFER_ARB, 4, 4, data);
    float back[2];
    glGetBufferSubDataARB(GL_ARRAY_BUFFER_ARB, 0, 8, back);
    EXPECT_EQ(back[1], 5.0f);
    GLint size = 0;
    glGetBufferParameterivARB(GL_ARRAY_BUFFER_ARB, GL_BUFFER_SIZE_ARB, &size);
    EXPECT_EQ(size, 8);
    void* p = glMapBufferARB(GL_ARRAY_BUFFER_ARB, GL_READ_ONLY_ARB);
    void* q = nullptr;
    glGetBufferPointervARB(GL_ARRAY_BUFFER_ARB, GL_BUFFER_MAP_POINTER_ARB, &q);
    EXPECT_EQ(p, q);
    EXPECT_EQ(glUnmapBufferARB(GL_ARRAY_BUFFER_ARB), GL_TRUE);
    glDeleteBuffersARB(1, &b);
    EXPECT_FALSE(glIsBufferARB(b));
    EXPECT_EQ(err(), kNoError);
}

// Arrays sourced from buffer objects draw what client arrays with the same bytes draw.
TEST_F(Buffers, BufferSourcedArraysMatchClientArrays) {
    litScene();
    const std::vector<Vtx> vs = makeVertices(9);
    const Columns cols(vs);
    cols.bind(kNormal | kColor | kTex);
    glDrawArrays(GL_TRIANGLE_FAN, 1, 8);
    const std::vector<GLushort> idx = {0, 3, 6, 1, 4, 7, 2, 5, 8};
    glDrawElements(GL_TRIANGLES, 9, GL_UNSIGNED_SHORT, idx.data());
    const auto want = take();

    // One buffer holds positions, normals, colors, texture coordinates at offsets.
    std::vector<std::uint8_t> blob(64, 0);  // a leading gap, so the offsets are non-zero
    auto append = [&](const std::vector<float>& v) {
        const std::size_t at = blob.size();
        blob.resize(at + v.size() * sizeof(float));
        std::memcpy(blob.data() + at, v.data(), v.size() * sizeof(float));
        return at;
    };
    const std::size_t oPos = append(cols.pos), oNrm = append(cols.normal), oCol = append(cols.color),
                      oTex = append(cols.tex);
    const GLuint vbo = makeBuffer(GL_ARRAY_BUFFER, blob.data(), blob.size());
    const GLuint ebo = makeBuffer(GL_ELEMENT_ARRAY_BUFFER, nullptr, 4 + idx.size() * 2);
    glBufferSubData(GL_ELEMENT_ARRAY_BUFFER, 4, static_cast<GLsizeiptr>(idx.size() * 2), idx.data());
    auto off = [](std::size_t o) { return reinterpret_cast<const void*>(o); };
    glVertexPointer(4, GL_FLOAT, 0, off(oPos));
    glNormalPointer(GL_FLOAT, 0, off(oNrm));
    glColorPointer(4, GL_FLOAT, 0, off(oCol));
    glTexCoordPointer(4, GL_FLOAT, 0, off(oTex));
    // The binding that counts is the one at pointer time.
    glBindBuffer(GL_ARRAY_BUFFER, 0);
    GLint v = 0;
    glGetIntegerv(GL_VERTEX_ARRAY_BUFFER_BINDING, &v);
    EXPECT_EQ(static_cast<GLuint>(v), vbo);
    glGetIntegerv(GL_NORMAL_ARRAY_BUFFER_BINDING, &v);
    EXPECT_EQ(static_cast<GLuint>(v), vbo);
    glDrawArrays(GL_TRIANGLE_FAN, 1, 8);
    glDrawElements(GL_TRIANGLES, 9, GL_UNSIGNED_SHORT, off(4));
    EXPECT_EQ(glGetError(), kNoError);
    expectSameDraws(take(), want);
    glDeleteBuffers(1, &ebo);
}

// Client arrays with indices from a buffer object, and buffer arrays with client indices.
TEST_F(Buffers, MixedSources) {
    const std::vector<Vtx> vs = makeVertices(6);
    const Columns cols(vs);
    cols.bind(kColor);
    const std::vector<GLubyte> idx = {5, 4, 3, 2, 1, 0};
    glDrawElements(GL_TRIANGLES, 6, GL_UNSIGNED_BYTE, idx.data());
    const auto want = take();
    makeBuffer(GL_ELEMENT_ARRAY_BUFFER, idx.data(), idx.size());
    glDrawElements(GL_TRIANGLES, 6, GL_UNSIGNED_BYTE, nullptr);
    expectSameDraws(take(), want);
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, 0);
    makeBuffer(GL_ARRAY_BUFFER, cols.color.data(), cols.color.size() * sizeof(float));
    glColorPointer(4, GL_FLOAT, 0, nullptr);
    glBindBuffer(GL_ARRAY_BUFFER, 0);
    glDrawElements(GL_TRIANGLES, 6, GL_UNSIGNED_BYTE, idx.data());
    expectSameDraws(take(), want);
}

// Never read outside a buffer: GL_INVALID_OPERATION and nothing drawn.
TEST_F(Buffers, OutOfRangeReadsAreRefused) {
    const std::vector<float> pos = {0, 0, 1, 0, 0, 1, 1, 1};  // 4 vertices of 2 floats
    makeBuffer(GL_ARRAY_BUFFER, pos.data(), pos.size() * sizeof(float));
    glEnableClientState(GL_VERTEX_ARRAY);
    glVertexPointer(2, GL_FLOAT, 0, nullptr);
    glshimResetStats(ctx_);

    glDrawArrays(GL_POINTS, 0, 4);  // exactly fits
    EXPECT_EQ(glGetError(), kNoError);
    EXPECT_EQ(flatten(take()).size(), 4u);

    glDrawArrays(GL_POINTS, 1, 4);  // one past the end
    EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_INVALID_OPERATION));
    EXPECT_EQ(glshimCaptureCount(ctx_), 0);

    const GLuint bad[3] = {0, 1, 4};
    glDrawElements(GL_TRIANGLES, 3, GL_UNSIGNED_INT, bad);
    EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_INVALID_OPERATION));
    glDrawRangeElements(GL_TRIANGLES, 0, 3, 3, GL_UNSIGNED_INT, bad);
    EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_INVALID_OPERATION));
    const GLsizei counts[2] = {3, 3};
    const GLuint good[3] = {0, 1, 2};
    const void* const lists[2] = {good, bad};
    glMultiDrawElements(GL_TRIANGLES, counts, GL_UNSIGNED_INT, lists, 2);
    EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_INVALID_OPERATION));
    EXPECT_EQ(flatten(take()).size(), 3u);  // only the first of the two

    glBegin(GL_POINTS);
    glArrayElement(4);
    glEnd();
    EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_INVALID_OPERATION));
    EXPECT_EQ(glshimCaptureCount(ctx_), 0);

    // A stride that walks past the end, and an offset past the end.
    glVertexPointer(2, GL_FLOAT, 12, nullptr);  // elements at 0, 12, 24: the third needs bytes 24..31
    glDrawArrays(GL_POINTS, 0, 3);
    EXPECT_EQ(glGetError(), kNoError);
    glDrawArrays(GL_POINTS, 0, 4);
    EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_INVALID_OPERATION));
    glVertexPointer(2, GL_FLOAT, 0, reinterpret_cast<const void*>(std::uintptr_t{28}));
    glDrawArrays(GL_POINTS, 0, 1);
    EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_INVALID_OPERATION));
    glVertexPointer(2, GL_FLOAT, 0, reinterpret_cast<const void*>(~std::uintptr_t{0} - 3));
    glDrawArrays(GL_POINTS, 0, 1);
    EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_INVALID_OPERATION));
    take();

    // A second, shorter attribute array limits the draw too.
    glVertexPointer(2, GL_FLOAT, 0, nullptr);
    const std::vector<float> rgb(9, 0.5f);  // 3 colors for 4 positions
    const GLuint colors = makeBuffer(GL_ARRAY_BUFFER, rgb.data(), rgb.size() * sizeof(float));
    glEnableClientState(GL_COLOR_ARRAY);
    glColorPointer(3, GL_FLOAT, 0, nullptr);
    glDrawArrays(GL_POINTS, 0, 4);
    EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_INVALID_OPERATION));
    glDrawArrays(GL_POINTS, 0, 3);
    EXPECT_EQ(glGetError(), kNoError);
    EXPECT_EQ(flatten(take()).size(), 3u);
    glDeleteBuffers(1, &colors);
}

TEST_F(Buffers, IndicesPastTheElementBuffer) {
    const float pos[8] = {0, 0, 1, 0, 0, 1, 1, 1};
    glEnableClientState(GL_VERTEX_ARRAY);
    glVertexPointer(2, GL_FLOAT, 0, pos);
    const GLushort idx[3] = {0, 1, 2};
    makeBuffer(GL_ELEMENT_ARRAY_BUFFER, idx, sizeof idx);
    glDrawElements(GL_TRIANGLES, 3, GL_UNSIGNED_SHORT, nullptr);
    EXPECT_EQ(glGetError(), kNoError);
    glDrawElements(GL_TRIANGLES, 3, GL_UNSIGNED_SHORT, reinterpret_cast<const void*>(std::uintptr_t{2}));
    EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_INVALID_OPERATION));
    glDrawElements(GL_TRIANGLES, 3, GL_UNSIGNED_INT, nullptr);  // 12 bytes from a 6-byte buffer
    EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_INVALID_OPERATION));
    EXPECT_EQ(flatten(take()).size(), 3u);
}

TEST_F(Buffers, MappedBuffersCannotBeSourced) {
    const float pos[8] = {0, 0, 1, 0, 0, 1, 1, 1};
    makeBuffer(GL_ARRAY_BUFFER, pos, sizeof pos);
    glEnableClientState(GL_VERTEX_ARRAY);
    glVertexPointer(2, GL_FLOAT, 0, nullptr);
    ASSERT_NE(glMapBuffer(GL_ARRAY_BUFFER, GL_READ_ONLY), nullptr);
    glDrawArrays(GL_POINTS, 0, 4);
    EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_INVALID_OPERATION));
    glUnmapBuffer(GL_ARRAY_BUFFER);
    glBindBuffer(GL_ARRAY_BUFFER, 0);
    glVertexPointer(2, GL_FLOAT, 0, pos);
    const GLubyte idx[3] = {0, 1, 2};
    makeBuffer(GL_ELEMENT_ARRAY_BUFFER, idx, 3);
    ASSERT_NE(glMapBuffer(GL_ELEMENT_ARRAY_BUFFER, GL_READ_ONLY), nullptr);
    glDrawElements(GL_TRIANGLES, 3, GL_UNSIGNED_BYTE, nullptr);
    EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_INVALID_OPERATION));
    EXPECT_EQ(glshimCaptureCount(ctx_), 0);
}

// An array whose buffer was deleted reverts to binding 0; glshim then refuses to read its
// pointer (an offset, not an address) until it is specified again.
TEST_F(Buffers, DeletedBufferOrphansItsArrays) {
    const float pos[8] = {0, 0, 1, 0, 0, 1, 1, 1};
    GLuint b = makeBuffer(GL_ARRAY_BUFFER, pos, sizeof pos);
    glEnableClientState(GL_VERTEX_ARRAY);
    glVertexPointer(2, GL_FLOAT, 0, reinterpret_cast<const void*>(std::uintptr_t{8}));
    glPushClientAttrib(GL_CLIENT_VERTEX_ARRAY_BIT);
    glDeleteBuffers(1, &b);
    GLint v = -1;
    glGetIntegerv(GL_VERTEX_ARRAY_BUFFER_BINDING, &v);
    EXPECT_EQ(v, 0);
    void* p = nullptr;
    glGetPointerv(GL_VERTEX_ARRAY_POINTER, &p);
    EXPECT_EQ(p, reinterpret_cast<void*>(std::uintptr_t{8}));
    glDrawArrays(GL_POINTS, 0, 1);
    EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_INVALID_OPERATION));
    // The saved client state was scrubbed too.
    glPopClientAttrib();
    glGetIntegerv(GL_VERTEX_ARRAY_BUFFER_BINDING, &v);
    EXPECT_EQ(v, 0);
    glGetIntegerv(GL_ARRAY_BUFFER_BINDING, &v);
    EXPECT_EQ(v, 0);
    glDrawArrays(GL_POINTS, 0, 1);
    EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_INVALID_OPERATION));
    glVertexPointer(2, GL_FLOAT, 0, pos);
    glDrawArrays(GL_POINTS, 0, 4);
    EXPECT_EQ(glGetError(), kNoError);
    EXPECT_EQ(flatten(take()).size(), 4u);
}

TEST_F(Buffers, IndexedBufferDrawLightsUniqueVerticesOnce) {
    litScene();
    const std::vector<Vtx> vs = makeVertices(5);
    const Columns cols(vs);
    makeBuffer(GL_ARRAY_BUFFER, cols.pos.data(), cols.pos.size() * sizeof(float));
    glEnableClientState(GL_VERTEX_ARRAY);
    glVertexPointer(4, GL_FLOAT, 0, nullptr);
    const GLuint idx[9] = {0, 1, 2, 2, 1, 3, 3, 1, 0};
    makeBuffer(GL_ELEMENT_ARRAY_BUFFER, idx, sizeof idx);
    glshimResetStats(ctx_);
    glDrawElements(GL_TRIANGLES, 9, GL_UNSIGNED_INT, nullptr);
    EXPECT_EQ(stats().vertices_lit, 4u);
    EXPECT_EQ(stats().vertices_submitted, 9u);
}

}  // namespace
}  // namespace glshim::test
