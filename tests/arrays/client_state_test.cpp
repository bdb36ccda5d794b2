// Client state: enables, pointer queries, initial values (Tables 6.6–6.9), the client attribute stack, and every error of the array commands.
#include <algorithm>
#include <functional>

#include "array_fixture.hpp"

namespace glshim::test {
namespace {

constexpr GLenum kNoError = GL_NO_ERROR;
constexpr GLenum kCaps[] = {GL_VERTEX_ARRAY, GL_NORMAL_ARRAY,         GL_COLOR_ARRAY,     GL_SECONDARY_COLOR_ARRAY,
                            GL_INDEX_ARRAY,  GL_TEXTURE_COORD_ARRAY, GL_FOG_COORD_ARRAY, GL_EDGE_FLAG_ARRAY};

class ClientState : public ArrayTest {
protected:
    GLint geti(GLenum pname) {
        GLint v = -12345;
        glGetIntegerv(pname, &v);
        return v;
    }
};

TEST_F(ClientState, InitialValues) {
    for (GLenum cap : kCaps) {
        EXPECT_FALSE(glIsEnabled(cap)) << cap;
        GLboolean b = GL_TRUE;
        glGetBooleanv(cap, &b);
        EXPECT_EQ(b, GL_FALSE) << cap;
    }
    struct {
        GLenum pname;
        GLint value;
    } const initial[] = {
        {GL_VERTEX_ARRAY_SIZE, 4},
        {GL_VERTEX_ARRAY_TYPE, GL_FLOAT},
        {GL_VERTEX_ARRAY_STRIDE, 0},
        {GL_NORMAL_ARRAY_TYPE, GL_FLOAT},
        {GL_NORMAL_ARRAY_STRIDE, 0},
        {GL_COLOR_ARRAY_SIZE, 4},
        {GL_COLOR_ARRAY_TYPE, GL_FLOAT},
        {GL_COLOR_ARRAY_STRIDE, 0},
        {GL_SECONDARY_COLOR_ARRAY_SIZE, 3},
        {GL_SECONDARY_COLOR_ARRAY_TYPE, GL_FLOAT},
        {GL_SECONDARY_COLOR_ARRAY_STRIDE, 0},
        {GL_INDEX_ARRAY_TYPE, GL_FLOAT},
        {GL_INDEX_ARRAY_STRIDE, 0},
        {GL_TEXTURE_COORD_ARRAY_SIZE, 4},
        {GL_TEXTURE_COORD_ARRAY_TYPE, GL_FLOAT},
        {GL_TEXTURE_COORD_ARRAY_STRIDE, 0},
        {GL_FOG_COORD_ARRAY_TYPE, GL_FLOAT},
        {GL_FOG_COORD_ARRAY_STRIDE, 0},
        {GL_EDGE_FLAG_ARRAY_STRIDE, 0},
        {GL_VERTEX_ARRAY_BUFFER_BINDING, 0},
        {GL_NORMAL_ARRAY_BUFFER_BINDING, 0},
        {GL_COLOR_ARRAY_BUFFER_BINDING, 0},
        {GL_SECONDARY_COLOR_ARRAY_BUFFER_BINDING, 0},
        {GL_INDEX_ARRAY_BUFFER_BINDING, 0},
        {GL_TEXTURE_COORD_ARRAY_BUFFER_BINDING, 0},
        {GL_FOG_COORD_ARRAY_BUFFER_BINDING, 0},
        {GL_EDGE_FLAG_ARRAY_BUFFER_BINDING, 0},
        {GL_ARRAY_BUFFER_BINDING, 0},
        {GL_ELEMENT_ARRAY_BUFFER_BINDING, 0},
        {GL_PIXEL_PACK_BUFFER_BINDING, 0},
        {GL_PIXEL_UNPACK_BUFFER_BINDING, 0},
        {GL_CLIENT_ATTRIB_STACK_DEPTH, 0},
        {GL_MAX_CLIENT_ATTRIB_STACK_DEPTH, 16},
    };
    for (const auto& q : initial) {
        EXPECT_EQ(geti(q.pname), q.value) << "pname 0x" << std::hex << q.pname;
        float f = -1.0f;
        glGetFloatv(q.pname, &f);
        EXPECT_EQ(f, static_cast<float>(q.value)) << "pname 0x" << std::hex << q.pname;
    }
    EXPECT_GT(geti(GL_MAX_ELEMENTS_VERTICES), 0);
    EXPECT_GT(geti(GL_MAX_ELEMENTS_INDICES), 0);
    const GLenum pointers[] = {GL_VERTEX_ARRAY_POINTER,         GL_NORMAL_ARRAY_POINTER, GL_COLOR_ARRAY_POINTER,
                               GL_SECONDARY_COLOR_ARRAY_POINTER, GL_INDEX_ARRAY_POINTER,  GL_TEXTURE_COORD_ARRAY_POINTER,
                               GL_FOG_COORD_ARRAY_POINTER,       GL_EDGE_FLAG_ARRAY_POINTER};
    for (GLenum p : pointers) {
        void* v = reinterpret_cast<void*>(1);
        glGetPointerv(p, &v);
        EXPECT_EQ(v, nullptr) << p;
    }
    EXPECT_EQ(glGetError(), kNoError);
}

TEST_F(ClientState, EnableDisableEveryCap) {
    for (GLenum cap : kCaps) {
        glEnableClientState(cap);
        EXPECT_TRUE(glIsEnabled(cap)) << cap;
        GLint v = 0;
        glGetIntegerv(cap, &v);
        EXPECT_EQ(v, 1);
        glDisableClientState(cap);
        EXPECT_FALSE(glIsEnabled(cap)) << cap;
    }
    EXPECT_EQ(glGetError(), kNoError);
    // Server caps are not client caps, and the other way round.
    glEnableClientState(GL_LIGHTING);
    EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_INVALID_ENUM));
    glDisableClientState(GL_TEXTURE_2D);
    EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_INVALID_ENUM));
    glEnable(GL_VERTEX_ARRAY);
    EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_INVALID_ENUM));
    glBegin(GL_POINTS);
    glEnableClientState(GL_VERTEX_ARRAY);
    glEnd();
    EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_INVALID_OPERATION));
    EXPECT_FALSE(glIsEnabled(GL_VERTEX_ARRAY));
}

TEST_F(ClientState, PointerQueriesRoundTrip) {
    const std::uint8_t mem[64] = {};
    glVertexPointer(3, GL_SHORT, 10, mem + 1);
    glNormalPointer(GL_BYTE, 6, mem + 2);
    glColorPointer(3, GL_UNSIGNED_INT, 20, mem + 3);
    glSecondaryColorPointer(3, GL_UNSIGNED_SHORT, 8, mem + 4);
    glIndexPointer(GL_SHORT, 2, mem + 5);
    glTexCoordPointer(1, GL_DOUBLE, 16, mem + 6);
    glFogCoordPointer(GL_DOUBLE, 24, mem + 7);
    glEdgeFlagPointer(3, mem + 8);
    EXPECT_EQ(glGetError(), kNoError);
    EXPECT_EQ(geti(GL_VERTEX_ARRAY_SIZE), 3);
    EXPECT_EQ(geti(GL_VERTEX_ARRAY_TYPE), GL_SHORT);
    EXPECT_EQ(geti(GL_VERTEX_ARRAY_STRIDE), 10);
    EXPECT_EQ(geti(GL_NORMAL_ARRAY_TYPE), GL_BYTE);
    EXPECT_EQ(geti(GL_NORMAL_ARRAY_STRIDE), 6);
    EXPECT_EQ(geti(GL_COLOR_ARRAY_SIZE), 3);
    EXPECT_EQ(geti(GL_COLOR_ARRAY_TYPE), GL_UNSIGNED_INT);
    EXPECT_EQ(geti(GL_COLOR_ARRAY_STRIDE), 20);
    EXPECT_EQ(geti(GL_SECONDARY_COLOR_ARRAY_TYPE), GL_UNSIGNED_SHORT);
    EXPECT_EQ(geti(GL_SECONDARY_COLOR_ARRAY_STRIDE), 8);
    EXPECT_EQ(geti(GL_INDEX_ARRAY_TYPE), GL_SHORT);
    EXPECT_EQ(geti(GL_TEXTURE_COORD_ARRAY_SIZE), 1);
    EXPECT_EQ(geti(GL_TEXTURE_COORD_ARRAY_TYPE), GL_DOUBLE);
    EXPECT_EQ(geti(GL_FOG_COORD_ARRAY_STRIDE), 24);
    EXPECT_EQ(geti(GL_EDGE_FLAG_ARRAY_STRIDE), 3);
    const struct {
        GLenum pname;
        const void* want;
    } ptrs[] = {{GL_VERTEX_ARRAY_POINTER, mem + 1},         {GL_NORMAL_ARRAY_POINTER, mem + 2},
                {GL_COLOR_ARRAY_POINTER, mem + 3},          {GL_SECONDARY_COLOR_ARRAY_POINTER, mem + 4},
                {GL_INDEX_ARRAY_POINTER, mem + 5},          {GL_TEXTURE_COORD_ARRAY_POINTER, mem + 6},
                {GL_FOG_COORD_ARRAY_POINTER, mem + 7},      {GL_EDGE_FLAG_ARRAY_POINTER, mem + 8}};
    for (const auto& p : ptrs) {
        void* v = nullptr;
        glGetPointerv(p.pname, &v);
        EXPECT_EQ(v, p.want) << p.pname;
        v = nullptr;
        glGetPointervEXT(p.pname, &v);
        EXPECT_EQ(v, p.want) << p.pname;
    }
    void* v = nullptr;
    glGetPointerv(GL_VERTEX_ARRAY_SIZE, &v);
    EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_INVALID_ENUM));
    glGetPointerv(GL_VERTEX_ARRAY_POINTER, nullptr);
    EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_INVALID_VALUE));
    glBegin(GL_POINTS);
    glGetPointerv(GL_VERTEX_ARRAY_POINTER, &v);
    glEnd();
    EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_INVALID_OPERATION));
    // The EXT_vertex_array pointer forms ignore their count.
    glVertexPointerEXT(2, GL_INT, 0, 99, mem + 9);
    glGetPointerv(GL_VERTEX_ARRAY_POINTER, &v);
    EXPECT_EQ(v, static_cast<const void*>(mem + 9));
    EXPECT_EQ(geti(GL_VERTEX_ARRAY_TYPE), GL_INT);
}

// Table 2.4: every illegal size and type, and negative strides; the array is left unchanged.
TEST_F(ClientState, PointerErrors) {
    const std::uint8_t mem[4] = {};
    const GLenum allTypes[] = {GL_BYTE, GL_UNSIGNED_BYTE, GL_SHORT, GL_UNSIGNED_SHORT, GL_INT,
                               GL_UNSIGNED_INT, GL_FLOAT, GL_DOUBLE, GL_HALF_FLOAT, GL_BGRA, GL_2_BYTES};
    auto legal = [](std::initializer_list<GLenum> l, GLenum t) { return std::find(l.begin(), l.end(), t) != l.end(); };
    for (GLenum t : allTypes) {
        SCOPED_TRACE(testing::Message() << "type 0x" << std::hex << t);
        const bool vt = legal({GL_SHORT, GL_INT, GL_FLOAT, GL_DOUBLE}, t);
        const bool nt = legal({GL_BYTE, GL_SHORT, GL_INT, GL_FLOAT, GL_DOUBLE}, t);
        const bool ct = legal({GL_BYTE, GL_UNSIGNED_BYTE, GL_SHORT, GL_UNSIGNED_SHORT, GL_INT, GL_UNSIGNED_INT,
                               GL_FLOAT, GL_DOUBLE},
                              t);
        const bool it = legal({GL_UNSIGNED_BYTE, GL_SHORT, GL_INT, GL_FLOAT, GL_DOUBLE}, t);
        const bool ft = legal({GL_FLOAT, GL_DOUBLE}, t);
        const GLenum bad = GL_INVALID_ENUM;
        glVertexPointer(3, t, 0, mem);
        EXPECT_EQ(glGetError(), vt ? kNoError : bad);
        glTexCoordPointer(2, t, 0, mem);
        EXPECT_EQ(glGetError(), vt ? kNoError : bad);
        glNormalPointer(t, 0, mem);
        EXPECT_EQ(glGetError(), nt ? kNoError : bad);
        glColorPointer(4, t, 0, mem);
        EXPECT_EQ(glGetError(), ct ? kNoError : bad);
        glSecondaryColorPointer(3, t, 0, mem);
        EXPECT_EQ(glGetError(), ct ? kNoError : bad);
        glIndexPointer(t, 0, mem);
        EXPECT_EQ(glGetError(), it ? kNoError : bad);
        glFogCoordPointer(t, 0, mem);
        EXPECT_EQ(glGetError(), ft ? kNoError : bad);
    }
    for (GLint size = -1; size <= 5; ++size) {
        SCOPED_TRACE(size);
        const GLenum bad = GL_INVALID_VALUE;
        glVertexPointer(size, GL_FLOAT, 0, mem);
        EXPECT_EQ(glGetError(), size >= 2 && size <= 4 ? kNoError : bad);
        glTexCoordPointer(size, GL_FLOAT, 0, mem);
        EXPECT_EQ(glGetError(), size >= 1 && size <= 4 ? kNoError : bad);
        glColorPointer(size, GL_FLOAT, 0, mem);
        EXPECT_EQ(glGetError(), size == 3 || size == 4 ? kNoError : bad);
        glSecondaryColorPointer(size, GL_FLOAT, 0, mem);
        EXPECT_EQ(glGetError(), size == 3 ? kNoError : bad);
    }
    glVertexPointer(3, GL_FLOAT, -1, mem);
    EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_INVALID_VALUE));
    glNormalPointer(GL_FLOAT, -4, mem);
    EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_INVALID_VALUE));
    glColorPointer(4, GL_FLOAT, -4, mem);
    EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_INVALID_VALUE));
    glSecondaryColorPointer(3, GL_FLOAT, -4, mem);
    EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_INVALID_VALUE));
    glIndexPointer(GL_FLOAT, -4, mem);
    EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_INVALID_VALUE));
    glTexCoordPointer(4, GL_FLOAT, -4, mem);
    EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_INVALID_VALUE));
    glFogCoordPointer(GL_FLOAT, -4, mem);
    EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_INVALID_VALUE));
    glEdgeFlagPointer(-1, mem);
    EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_INVALID_VALUE));
    // Order of the checks (Mesa's): stride, then type, then size.
    glVertexPointer(7, GL_UNSIGNED_BYTE, -1, mem);
    EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_INVALID_VALUE));
    glVertexPointer(7, GL_UNSIGNED_BYTE, 0, mem);
    EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_INVALID_ENUM));
    // Failed calls changed nothing: the last good vertex pointer was (4, GL_FLOAT, 0, mem).
    EXPECT_EQ(geti(GL_VERTEX_ARRAY_SIZE), 4);
    EXPECT_EQ(geti(GL_VERTEX_ARRAY_TYPE), GL_FLOAT);
    EXPECT_EQ(geti(GL_VERTEX_ARRAY_STRIDE), 0);
    glBegin(GL_POINTS);
    glVertexPointer(2, GL_SHORT, 0, mem);
    glEnd();
    EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_INVALID_OPERATION));
    EXPECT_EQ(geti(GL_VERTEX_ARRAY_SIZE), 4);
}

TEST_F(ClientState, DrawErrors) {
    const float pos[6] = {0, 0, 1, 0, 0, 1};
    const GLuint idx[3] = {0, 1, 2};
    glEnableClientState(GL_VERTEX_ARRAY);
    glVertexPointer(2, GL_FLOAT, 0, pos);
    const GLint first[1] = {0};
    const GLsizei count[1] = {3}, negCount[1] = {-1};
    const void* const lists[1] = {idx};
    struct Case {
        const char* what;
        GLenum want;
        std::function<void()> call;
    };
    const Case cases[] = {
        {"DrawArrays mode", GL_INVALID_ENUM, [] { glDrawArrays(GL_POLYGON + 1, 0, 3); }},
        {"DrawArrays count", GL_INVALID_VALUE, [] { glDrawArrays(GL_TRIANGLES, 0, -1); }},
        {"DrawArrays first", GL_INVALID_VALUE, [] { glDrawArrays(GL_TRIANGLES, -1, 3); }},
        {"DrawElements mode", GL_INVALID_ENUM, [&] { glDrawElements(0x1234, 3, GL_UNSIGNED_INT, idx); }},
        {"DrawElements count", GL_INVALID_VALUE, [&] { glDrawElements(GL_TRIANGLES, -3, GL_UNSIGNED_INT, idx); }},
        {"DrawElements type", GL_INVALID_ENUM, [&] { glDrawElements(GL_TRIANGLES, 3, GL_INT, idx); }},
        {"DrawElements float type", GL_INVALID_ENUM, [&] { glDrawElements(GL_TRIANGLES, 3, GL_FLOAT, idx); }},
        {"DrawElements NULL indices", GL_INVALID_VALUE,
         [] { glDrawElements(GL_TRIANGLES, 3, GL_UNSIGNED_INT, nullptr); }},
        {"DrawRangeElements end < start", GL_INVALID_VALUE,
         [&] { glDrawRangeElements(GL_TRIANGLES, 2, 1, 3, GL_UNSIGNED_INT, idx); }},
        {"DrawRangeElements count", GL_INVALID_VALUE,
         [&] { glDrawRangeElements(GL_TRIANGLES, 0, 2, -1, GL_UNSIGNED_INT, idx); }},
        {"DrawRangeElements type", GL_INVALID_ENUM, [&] { glDrawRangeElements(GL_TRIANGLES, 0, 2, 3, GL_BYTE, idx); }},
        {"DrawRangeElements mode", GL_INVALID_ENUM, [&] { glDrawRangeElements(99, 0, 2, 3, GL_UNSIGNED_INT, idx); }},
        {"MultiDrawArrays drawcount", GL_INVALID_VALUE, [&] { glMultiDrawArrays(GL_TRIANGLES, first, count, -1); }},
        {"MultiDrawArrays count", GL_INVALID_VALUE, [&] { glMultiDrawArrays(GL_TRIANGLES, first, negCount, 1); }},
        {"MultiDrawArrays mode", GL_INVALID_ENUM, [&] { glMultiDrawArrays(GL_POLYGON + 1, first, count, 1); }},
        {"MultiDrawArrays NULL", GL_INVALID_VALUE, [&] { glMultiDrawArrays(GL_TRIANGLES, nullptr, count, 1); }},
        {"MultiDrawElements drawcount", GL_INVALID_VALUE,
         [&] { glMultiDrawElements(GL_TRIANGLES, count, GL_UNSIGNED_INT, lists, -1); }},
        {"MultiDrawElements count", GL_INVALID_VALUE,
         [&] { glMultiDrawElements(GL_TRIANGLES, negCount, GL_UNSIGNED_INT, lists, 1); }},
        {"MultiDrawElements type", GL_INVALID_ENUM,
         [&] { glMultiDrawElements(GL_TRIANGLES, count, GL_SHORT, lists, 1); }},
        {"MultiDrawElements mode", GL_INVALID_ENUM,
         [&] { glMultiDrawElements(GL_POLYGON + 1, count, GL_UNSIGNED_INT, lists, 1); }},
        {"MultiDrawElements NULL", GL_INVALID_VALUE,
         [&] { glMultiDrawElements(GL_TRIANGLES, count, GL_UNSIGNED_INT, nullptr, 1); }},
        {"ArrayElement negative", GL_INVALID_VALUE, [] { glArrayElement(-1); }},
    };
    for (const Case& k : cases) {
        SCOPED_TRACE(k.what);
        k.call();
        EXPECT_EQ(glGetError(), k.want);
        EXPECT_EQ(glshimCaptureCount(ctx_), 0);
    }
    // Inside Begin/End every draw call is INVALID_OPERATION (glArrayElement is allowed).
    const std::pair<const char*, std::function<void()>> inside[] = {
        {"DrawArrays", [] { glDrawArrays(GL_TRIANGLES, 0, 3); }},
        {"DrawElements", [&] { glDrawElements(GL_TRIANGLES, 3, GL_UNSIGNED_INT, idx); }},
        {"DrawRangeElements", [&] { glDrawRangeElements(GL_TRIANGLES, 0, 2, 3, GL_UNSIGNED_INT, idx); }},
        {"MultiDrawArrays", [&] { glMultiDrawArrays(GL_TRIANGLES, first, count, 1); }},
        {"MultiDrawElements", [&] { glMultiDrawElements(GL_TRIANGLES, count, GL_UNSIGNED_INT, lists, 1); }},
        {"PushClientAttrib", [] { glPushClientAttrib(GL_CLIENT_ALL_ATTRIB_BITS); }},
        {"PopClientAttrib", [] { glPopClientAttrib(); }},
    };
    for (const auto& [what, call] : inside) {
        SCOPED_TRACE(what);
        glBegin(GL_POINTS);
        call();
        glEnd();
        EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_INVALID_OPERATION));
        EXPECT_EQ(glshimCaptureCount(ctx_), 0);
    }
    EXPECT_EQ(geti(GL_CLIENT_ATTRIB_STACK_DEPTH), 0);
    // An enabled client array with a NULL pointer is refused (a glshim guard), not dereferenced.
    glEnableClientState(GL_COLOR_ARRAY);
    glColorPointer(4, GL_FLOAT, 0, nullptr);
    glDrawArrays(GL_TRIANGLES, 0, 3);
    EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_INVALID_OPERATION));
    EXPECT_EQ(glshimCaptureCount(ctx_), 0);
}

TEST_F(ClientState, PushPopClientAttrib) {
    const std::uint8_t mem[16] = {};
    GLuint bufs[2];
    glGenBuffers(2, bufs);
    glBindBuffer(GL_ARRAY_BUFFER, bufs[0]);
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, bufs[1]);
    glBindBuffer(GL_PIXEL_UNPACK_BUFFER, bufs[1]);
    glEnableClientState(GL_NORMAL_ARRAY);
    glColorPointer(3, GL_UNSIGNED_BYTE, 4, mem);
    glPushClientAttrib(GL_CLIENT_ALL_ATTRIB_BITS);
    EXPECT_EQ(geti(GL_CLIENT_ATTRIB_STACK_DEPTH), 1);
    glDisableClientState(GL_NORMAL_ARRAY);
    glEnableClientState(GL_VERTEX_ARRAY);
    glColorPointer(4, GL_FLOAT, 0, mem + 4);
    glBindBuffer(GL_ARRAY_BUFFER, 0);
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, 0);
    glBindBuffer(GL_PIXEL_UNPACK_BUFFER, 0);
    glPopClientAttrib();
    EXPECT_EQ(glGetError(), kNoError);
    EXPECT_TRUE(glIsEnabled(GL_NORMAL_ARRAY));
    EXPECT_FALSE(glIsEnabled(GL_VERTEX_ARRAY));
    EXPECT_EQ(geti(GL_COLOR_ARRAY_SIZE), 3);
    EXPECT_EQ(geti(GL_COLOR_ARRAY_TYPE), GL_UNSIGNED_BYTE);
    EXPECT_EQ(geti(GL_COLOR_ARRAY_STRIDE), 4);
    EXPECT_EQ(geti(GL_COLOR_ARRAY_BUFFER_BINDING), static_cast<GLint>(bufs[0]));
    void* p = nullptr;
    glGetPointerv(GL_COLOR_ARRAY_POINTER, &p);
    EXPECT_EQ(p, static_cast<const void*>(mem));
    EXPECT_EQ(geti(GL_ARRAY_BUFFER_BINDING), static_cast<GLint>(bufs[0]));
    EXPECT_EQ(geti(GL_ELEMENT_ARRAY_BUFFER_BINDING), static_cast<GLint>(bufs[1]));
    EXPECT_EQ(geti(GL_PIXEL_UNPACK_BUFFER_BINDING), static_cast<GLint>(bufs[1]));
    EXPECT_EQ(geti(GL_CLIENT_ATTRIB_STACK_DEPTH), 0);

    // Only the groups in the mask are restored.
    glPushClientAttrib(GL_CLIENT_PIXEL_STORE_BIT);
    glEnableClientState(GL_VERTEX_ARRAY);
    glBindBuffer(GL_PIXEL_UNPACK_BUFFER, 0);
    glPopClientAttrib();
    EXPECT_TRUE(glIsEnabled(GL_VERTEX_ARRAY));
    EXPECT_EQ(geti(GL_PIXEL_UNPACK_BUFFER_BINDING), static_cast<GLint>(bufs[1]));
    glPushClientAttrib(GL_CLIENT_VERTEX_ARRAY_BIT);
    glDisableClientState(GL_VERTEX_ARRAY);
    glBindBuffer(GL_PIXEL_UNPACK_BUFFER, 0);
    glPopClientAttrib();
    EXPECT_TRUE(glIsEnabled(GL_VERTEX_ARRAY));
    EXPECT_EQ(geti(GL_PIXEL_UNPACK_BUFFER_BINDING), 0);
    // Server attributes are not client attributes.
    glPushAttrib(GL_ALL_ATTRIB_BITS);
    glDisableClientState(GL_VERTEX_ARRAY);
    glPopAttrib();
    EXPECT_FALSE(glIsEnabled(GL_VERTEX_ARRAY));
    EXPECT_EQ(glGetError(), kNoError);
}

TEST_F(ClientState, ClientAttribStackLimits) {
    for (int i = 0; i < 16; ++i) glPushClientAttrib(GL_CLIENT_VERTEX_ARRAY_BIT);
    EXPECT_EQ(glGetError(), kNoError);
    EXPECT_EQ(geti(GL_CLIENT_ATTRIB_STACK_DEPTH), 16);
    glPushClientAttrib(GL_CLIENT_VERTEX_ARRAY_BIT);
    EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_STACK_OVERFLOW));
    EXPECT_EQ(geti(GL_CLIENT_ATTRIB_STACK_DEPTH), 16);
    for (int i = 0; i < 16; ++i) glPopClientAttrib();
    EXPECT_EQ(glGetError(), kNoError);
    glPopClientAttrib();
    EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_STACK_UNDERFLOW));
    EXPECT_EQ(geti(GL_CLIENT_ATTRIB_STACK_DEPTH), 0);
}

}  // namespace
}  // namespace glshim::test
