// glInterleavedArrays: all 14 formats of GL 2.1 Table 2.5, with and without a stride, and the enables it sets (GL 2.1 §2.8).
#include "array_fixture.hpp"

namespace glshim::test {
namespace {

// Table 2.5, transcribed independently of the library.
struct Format {
    GLenum format;
    const char* name;
    bool et, ec, en;
    int st, sc, sv;
    GLenum tc;
    int pc, pn, pv, s;
};

constexpr int f = 4;  // sizeof(float)
constexpr int c = 4;  // 4 unsigned bytes, rounded up to a multiple of f
const Format kFormats[] = {
    {GL_V2F, "V2F", false, false, false, 0, 0, 2, 0, 0, 0, 0, 2 * f},
    {GL_V3F, "V3F", false, false, false, 0, 0, 3, 0, 0, 0, 0, 3 * f},
    {GL_C4UB_V2F, "C4UB_V2F", false, true, false, 0, 4, 2, GL_UNSIGNED_BYTE, 0, 0, c, c + 2 * f},
    {GL_C4UB_V3F, "C4UB_V3F", false, true, false, 0, 4, 3, GL_UNSIGNED_BYTE, 0, 0, c, c + 3 * f},
    {GL_C3F_V3F, "C3F_V3F", false, true, false, 0, 3, 3, GL_FLOAT, 0, 0, 3 * f, 6 * f},
    {GL_N3F_V3F, "N3F_V3F", false, false, true, 0, 0, 3, 0, 0, 0, 3 * f, 6 * f},
    {GL_C4F_N3F_V3F, "C4F_N3F_V3F", false, true, true, 0, 4, 3, GL_FLOAT, 0, 4 * f, 7 * f, 10 * f},
    {GL_T2F_V3F, "T2F_V3F", true, false, false, 2, 0, 3, 0, 0, 0, 2 * f, 5 * f},
    {GL_T4F_V4F, "T4F_V4F", true, false, false, 4, 0, 4, 0, 0, 0, 4 * f, 8 * f},
    {GL_T2F_C4UB_V3F, "T2F_C4UB_V3F", true, true, false, 2, 4, 3, GL_UNSIGNED_BYTE, 2 * f, 0, c + 2 * f, c + 5 * f},
    {GL_T2F_C3F_V3F, "T2F_C3F_V3F", true, true, false, 2, 3, 3, GL_FLOAT, 2 * f, 0, 5 * f, 8 * f},
    {GL_T2F_N3F_V3F, "T2F_N3F_V3F", true, false, true, 2, 0, 3, 0, 0, 2 * f, 5 * f, 8 * f},
    {GL_T2F_C4F_N3F_V3F, "T2F_C4F_N3F_V3F", true, true, true, 2, 4, 3, GL_FLOAT, 2 * f, 6 * f, 9 * f, 12 * f},
    {GL_T4F_C4F_N3F_V4F, "T4F_C4F_N3F_V4F", true, true, true, 4, 4, 4, GL_FLOAT, 4 * f, 8 * f, 11 * f, 15 * f},
};

struct Expected {
    float t[4], c[4], n[3], v[4];
};

Expected element(int i) {
    const float x = static_cast<float>(i);
    Expected e{};
    for (int k = 0; k < 4; ++k) {
        e.t[k] = 0.5f * x + 0.125f * static_cast<float>(k);
        e.v[k] = -0.25f * x + 0.0625f * static_cast<float>(k + 1);
    }
    e.c[0] = static_cast<float>(10 + 20 * i) / 255.0f;  // representable as unsigned bytes too
    e.c[1] = static_cast<float>(250 - 30 * i) / 255.0f;
    e.c[2] = static_cast<float>(100 + 7 * i) / 255.0f;
    e.c[3] = static_cast<float>(200 - 9 * i) / 255.0f;
    e.n[0] = 0.1f * x;
    e.n[1] = -0.2f * x;
    e.n[2] = 1.0f - 0.05f * x;
    return e;
}

std::vector<std::uint8_t> build(const Format& fm, int stride, int n) {
    const int str = stride ? stride : fm.s;
    std::vector<std::uint8_t> bytes(static_cast<std::size_t>(str * n + 16), 0xEE);
    for (int i = 0; i < n; ++i) {
        std::uint8_t* p = bytes.data() + i * str;
        const Expected e = element(i);
        if (fm.et) std::memcpy(p, e.t, sizeof(float) * static_cast<std::size_t>(fm.st));
        if (fm.ec) {
            if (fm.tc == GL_UNSIGNED_BYTE) {
                for (int k = 0; k < 4; ++k) p[fm.pc + k] = static_cast<std::uint8_t>(std::lround(e.c[k] * 255.0f));
            } else {
                std::memcpy(p + fm.pc, e.c, sizeof(float) * static_cast<std::size_t>(fm.sc));
            }
        }
        if (fm.en) std::memcpy(p + fm.pn, e.n, sizeof(float) * 3);
        std::memcpy(p + fm.pv, e.v, sizeof(float) * static_cast<std::size_t>(fm.sv));
    }
    return bytes;
}

class Interleaved : public ArrayTest {};

TEST_F(Interleaved, AllFormatsWithAndWithoutStride) {
    constexpr int n = 5;
    for (const Format& fm : kFormats) {
        for (int extra : {0, 12}) {
            const int stride = extra ? fm.s + extra : 0;
            SCOPED_TRACE(testing::Message() << fm.name << " stride " << stride);
            const std::vector<std::uint8_t> bytes = build(fm, stride, n);
            // Arrays InterleavedArrays must disable.
            glEnableClientState(GL_EDGE_FLAG_ARRAY);
            glEnableClientState(GL_INDEX_ARRAY);
            glEnableClientState(GL_SECONDARY_COLOR_ARRAY);
            glEnableClientState(GL_FOG_COORD_ARRAY);
            glEnableClientState(GL_COLOR_ARRAY);
            glEnableClientState(GL_NORMAL_ARRAY);
            glEnableClientState(GL_TEXTURE_COORD_ARRAY);
            glColor4f(0.3f, 0.6f, 0.9f, 0.45f);
            glTexCoord4f(9, 8, 7, 6);
            glInterleavedArrays(fm.format, stride, bytes.data());
            ASSERT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));

            EXPECT_FALSE(glIsEnabled(GL_EDGE_FLAG_ARRAY));
            EXPECT_FALSE(glIsEnabled(GL_INDEX_ARRAY));
            EXPECT_FALSE(glIsEnabled(GL_SECONDARY_COLOR_ARRAY));
            EXPECT_FALSE(glIsEnabled(GL_FOG_COORD_ARRAY));
            EXPECT_EQ(glIsEnabled(GL_TEXTURE_COORD_ARRAY), fm.et ? GL_TRUE : GL_FALSE);
            EXPECT_EQ(glIsEnabled(GL_COLOR_ARRAY), fm.ec ? GL_TRUE : GL_FALSE);
            EXPECT_EQ(glIsEnabled(GL_NORMAL_ARRAY), fm.en ? GL_TRUE : GL_FALSE);
            EXPECT_TRUE(glIsEnabled(GL_VERTEX_ARRAY));

            const int str = stride ? stride : fm.s;
            GLint v = 0;
            glGetIntegerv(GL_VERTEX_ARRAY_SIZE, &v);
            EXPECT_EQ(v, fm.sv);
            glGetIntegerv(GL_VERTEX_ARRAY_STRIDE, &v);
            EXPECT_EQ(v, str);
            void* ptr = nullptr;
            glGetPointerv(GL_VERTEX_ARRAY_POINTER, &ptr);
            EXPECT_EQ(ptr, static_cast<const void*>(bytes.data() + fm.pv));
            if (fm.ec) {
                glGetPointerv(GL_COLOR_ARRAY_POINTER, &ptr);
                EXPECT_EQ(ptr, static_cast<const void*>(bytes.data() + fm.pc));
                glGetIntegerv(GL_COLOR_ARRAY_TYPE, &v);
                EXPECT_EQ(static_cast<GLenum>(v), fm.tc);
                glGetIntegerv(GL_COLOR_ARRAY_SIZE, &v);
                EXPECT_EQ(v, fm.sc);
            }
            if (fm.en) {
                glGetPointerv(GL_NORMAL_ARRAY_POINTER, &ptr);
                EXPECT_EQ(ptr, static_cast<const void*>(bytes.data() + fm.pn));
            }
            if (fm.et) {
                glGetIntegerv(GL_TEXTURE_COORD_ARRAY_SIZE, &v);
                EXPECT_EQ(v, fm.st);
            }

            glDrawArrays(GL_POINTS, 0, n);
            const auto vs = flatten(take());
            ASSERT_EQ(vs.size(), static_cast<std::size_t>(n));
            for (int i = 0; i < n; ++i) {
                SCOPED_TRACE(i);
                const Expected e = element(i);
                const auto& got = vs[static_cast<std::size_t>(i)];
                for (int k = 0; k < 4; ++k) {
                    const float pos = k < fm.sv ? e.v[k] : (k == 3 ? 1.0f : 0.0f);
                    EXPECT_EQ(got.position[k], pos);
                    const float tex = fm.et ? (k < fm.st ? e.t[k] : (k == 3 ? 1.0f : 0.0f))
                                            : (k == 0 ? 9.0f : k == 1 ? 8.0f : k == 2 ? 7.0f : 6.0f);
                    EXPECT_EQ(got.tex_coord[k], tex);
                    const float current[4] = {0.3f, 0.6f, 0.9f, 0.45f};
                    const float col = fm.ec ? (k < fm.sc ? e.c[k] : 1.0f) : current[k];
                    EXPECT_FLOAT_EQ(got.color[k], col);
                }
                if (fm.en) {
                    glArrayElement(i);
                    float cur[3];
                    glGetFloatv(GL_CURRENT_NORMAL, cur);
                    for (int k = 0; k < 3; ++k) EXPECT_EQ(cur[k], e.n[k]);
                }
            }
        }
    }
}

TEST_F(Interleaved, Errors) {
    const float data[8] = {};
    glInterleavedArrays(GL_V3F, -1, data);
    EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_INVALID_VALUE));
    glInterleavedArrays(GL_FLOAT, 0, data);
    EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_INVALID_ENUM));
    EXPECT_FALSE(glIsEnabled(GL_VERTEX_ARRAY));  // nothing changed
    glBegin(GL_POINTS);
    glInterleavedArrays(GL_V3F, 0, data);
    glEnd();
    EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_INVALID_OPERATION));
    EXPECT_FALSE(glIsEnabled(GL_VERTEX_ARRAY));
}

// With a buffer bound to ARRAY_BUFFER the pointer is an offset, and every array records the binding.
TEST_F(Interleaved, FromBufferObject) {
    const Format& fm = kFormats[12];  // T2F_C4F_N3F_V3F
    constexpr int n = 4;
    const std::vector<std::uint8_t> bytes = build(fm, 0, n);
    GLuint buf = 0;
    glGenBuffers(1, &buf);
    glBindBuffer(GL_ARRAY_BUFFER, buf);
    glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(bytes.size()), bytes.data(), GL_STATIC_DRAW);
    glInterleavedArrays(fm.format, 0, nullptr);
    glBindBuffer(GL_ARRAY_BUFFER, 0);
    GLint b = 0;
    glGetIntegerv(GL_VERTEX_ARRAY_BUFFER_BINDING, &b);
    EXPECT_EQ(static_cast<GLuint>(b), buf);
    glGetIntegerv(GL_COLOR_ARRAY_BUFFER_BINDING, &b);
    EXPECT_EQ(static_cast<GLuint>(b), buf);
    glGetIntegerv(GL_TEXTURE_COORD_ARRAY_BUFFER_BINDING, &b);
    EXPECT_EQ(static_cast<GLuint>(b), buf);
    glDrawArrays(GL_POINTS, 0, n);
    EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));
    const auto vs = flatten(take());
    ASSERT_EQ(vs.size(), static_cast<std::size_t>(n));
    for (int i = 0; i < n; ++i) {
        const Expected e = element(i);
        EXPECT_EQ(vs[static_cast<std::size_t>(i)].position[2], e.v[2]);
        EXPECT_EQ(vs[static_cast<std::size_t>(i)].tex_coord[1], e.t[1]);
        EXPECT_FLOAT_EQ(vs[static_cast<std::size_t>(i)].color[3], e.c[3]);
    }
}

}  // namespace
}  // namespace glshim::test
