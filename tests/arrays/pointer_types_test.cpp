// Every legal size, type and stride of the array pointer commands (GL 2.1 Table 2.4), values converted as GL 2.1 §2.8 / Table 2.9 say.
#include <climits>
#include <type_traits>

#include "array_fixture.hpp"

namespace glshim::test {
namespace {

template <typename T>
constexpr GLenum glType() {
    if constexpr (std::is_same_v<T, GLbyte>) return GL_BYTE;
    if constexpr (std::is_same_v<T, GLubyte>) return GL_UNSIGNED_BYTE;
    if constexpr (std::is_same_v<T, GLshort>) return GL_SHORT;
    if constexpr (std::is_same_v<T, GLushort>) return GL_UNSIGNED_SHORT;
    if constexpr (std::is_same_v<T, GLint>) return GL_INT;
    if constexpr (std::is_same_v<T, GLuint>) return GL_UNSIGNED_INT;
    if constexpr (std::is_same_v<T, GLfloat>) return GL_FLOAT;
    if constexpr (std::is_same_v<T, GLdouble>) return GL_DOUBLE;
    return 0;
}

// Table 2.9 for colors and normals.
template <typename T>
float normalized(T v) {
    if constexpr (std::is_floating_point_v<T>)
        return static_cast<float>(v);
    else if constexpr (std::is_signed_v<T>)
        return normSigned(static_cast<double>(v), 8 * static_cast<int>(sizeof(T)));
    else
        return normUnsigned(static_cast<double>(v), 8 * static_cast<int>(sizeof(T)));
}

// Sample components of each type, extremes included.
template <typename T>
std::vector<T> samples() {
    if constexpr (std::is_same_v<T, GLbyte>) return {-128, -1, 0, 1, 64, 127, -77, 5, 100, -3, 33, 12};
    if constexpr (std::is_same_v<T, GLubyte>) return {0, 1, 128, 255, 17, 200, 99, 3, 254, 64, 7, 180};
    if constexpr (std::is_same_v<T, GLshort>) return {SHRT_MIN, -1, 0, 1, SHRT_MAX, 1234, -4321, 7, 300, -2, 16000, 9};
    if constexpr (std::is_same_v<T, GLushort>) return {0, 1, 32768, USHRT_MAX, 1000, 5, 60000, 77, 2, 40000, 9, 12345};
    if constexpr (std::is_same_v<T, GLint>)
        return {INT_MIN, -1, 0, 1, INT_MAX, 123456789, -987654321, 3, 50000, -7, 1 << 30, 11};
    if constexpr (std::is_same_v<T, GLuint>)
        return {0u, 1u, 0x80000000u, UINT_MAX, 4000000000u, 5u, 123456u, 77u, 2u, 3000000000u, 9u, 65536u};
    if constexpr (std::is_floating_point_v<T>)
        return {T(-0.5), T(0.25), T(1.5), T(0), T(0.75), T(-2), T(0.125), T(1), T(0.3), T(-0.01), T(0.9), T(0.6)};
    return {};
}

// Positions and texture coordinates: small values of every accepted type, converted directly.
template <typename T>
std::vector<T> coordSamples() {
    if constexpr (std::is_floating_point_v<T>)
        return {T(0.5), T(-0.25), T(0.75), T(2), T(-0.125), T(0.0625), T(1.5), T(-3), T(0.3), T(0.1), T(-0.7), T(4)};
    else
        return {T(1), T(-2), T(3), T(-4), T(5), T(0), T(-7), T(8), T(100), T(-100), T(32000), T(-32000)};
}

constexpr int kPads[] = {0, 8, 3};  // tightly packed, padded and aligned, padded and unaligned

int strideFor(std::size_t elementBytes, int pad) { return pad == 0 ? 0 : static_cast<int>(elementBytes) + pad; }

class PointerTypes : public ArrayTest {
protected:
    template <typename T>
    void vertexType() {
        const std::vector<T> values = coordSamples<T>();
        for (int size = 2; size <= 4; ++size)
            for (int pad : kPads) {
                SCOPED_TRACE(testing::Message() << "type " << glType<T>() << " size " << size << " pad " << pad);
                const int stride = strideFor(sizeof(T) * static_cast<std::size_t>(size), pad);
                const int n = static_cast<int>(values.size()) / size;
                const std::vector<T> used(values.begin(), values.begin() + n * size);
                const std::vector<std::uint8_t> bytes = packArray(used, size, stride);
                disableAllArrays();
                glEnableClientState(GL_VERTEX_ARRAY);
                glVertexPointer(size, glType<T>(), stride, bytes.data());
                glDrawArrays(GL_POINTS, 0, n);
                ASSERT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));
                const auto vs = flatten(take());
                ASSERT_EQ(vs.size(), static_cast<std::size_t>(n));
                for (int i = 0; i < n; ++i) {
                    const float defaults[4] = {0, 0, 0, 1};
                    for (int k = 0; k < 4; ++k) {
                        const float want = k < size ? static_cast<float>(used[static_cast<std::size_t>(i * size + k)])
                                                    : defaults[k];
                        EXPECT_EQ(vs[static_cast<std::size_t>(i)].position[k], want) << "vertex " << i << " comp " << k;
                    }
                }
            }
    }

    template <typename T>
    void texCoordType() {
        const std::vector<T> values = coordSamples<T>();
        for (int size = 1; size <= 4; ++size)
            for (int pad : kPads) {
                SCOPED_TRACE(testing::Message() << "type " << glType<T>() << " size " << size << " pad " << pad);
                const int stride = strideFor(sizeof(T) * static_cast<std::size_t>(size), pad);
                const int n = static_cast<int>(values.size()) / size;
                const std::vector<T> used(values.begin(), values.begin() + n * size);
                const std::vector<std::uint8_t> bytes = packArray(used, size, stride);
                const std::vector<float> pos(static_cast<std::size_t>(n) * 2, 0.0f);
                disableAllArrays();
                glEnableClientState(GL_VERTEX_ARRAY);
                glVertexPointer(2, GL_FLOAT, 0, pos.data());
                glEnableClientState(GL_TEXTURE_COORD_ARRAY);
                glTexCoordPointer(size, glType<T>(), stride, bytes.data());
                glDrawArrays(GL_POINTS, 0, n);
                ASSERT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));
                const auto vs = flatten(take());
                ASSERT_EQ(vs.size(), static_cast<std::size_t>(n));
                for (int i = 0; i < n; ++i) {
                    const float defaults[4] = {0, 0, 0, 1};
                    float want[4];
                    for (int k = 0; k < 4; ++k) {
                        want[k] = k < size ? static_cast<float>(used[static_cast<std::size_t>(i * size + k)]) : defaults[k];
                        EXPECT_EQ(vs[static_cast<std::size_t>(i)].tex_coord[k], want[k]) << "vertex " << i;
                    }
                    // glArrayElement sets the current texture coordinates to the same values.
                    glArrayElement(i);
                    float cur[4] = {};
                    glGetFloatv(GL_CURRENT_TEXTURE_COORDS, cur);
                    for (int k = 0; k < 4; ++k) EXPECT_EQ(cur[k], want[k]);
                }
            }
    }

    // Colors (size 3 or 4) and secondary colors (size 3): exact through glArrayElement and the
    // current value, clamped through a drawn point with lighting off.
    template <typename T>
    void colorType(bool secondary) {
        const std::vector<T> values = samples<T>();
        const int sizes[2] = {3, 4};
        for (int size : sizes) {
            if (secondary && size == 4) continue;
            for (int pad : kPads) {
                SCOPED_TRACE(testing::Message() << (secondary ? "secondary" : "color") << " type " << glType<T>()
                                                << " size " << size << " pad " << pad);
                const int stride = strideFor(sizeof(T) * static_cast<std::size_t>(size), pad);
                const int n = static_cast<int>(values.size()) / size;
                const std::vector<T> used(values.begin(), values.begin() + n * size);
                const std::vector<std::uint8_t> bytes = packArray(used, size, stride);
                const std::vector<float> pos(static_cast<std::size_t>(n) * 2, 0.0f);
                disableAllArrays();
                glEnableClientState(GL_VERTEX_ARRAY);
                glVertexPointer(2, GL_FLOAT, 0, pos.data());
                if (secondary) {
                    glEnableClientState(GL_SECONDARY_COLOR_ARRAY);
                    glSecondaryColorPointer(size, glType<T>(), stride, bytes.data());
                } else {
                    glEnableClientState(GL_COLOR_ARRAY);
                    glColorPointer(size, glType<T>(), stride, bytes.data());
                }
                glDrawArrays(GL_POINTS, 0, n);
                ASSERT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));
                const auto vs = flatten(take());
                ASSERT_EQ(vs.size(), static_cast<std::size_t>(n));
                for (int i = 0; i < n; ++i) {
                    float want[4] = {0, 0, 0, 1};
                    for (int k = 0; k < size; ++k) want[k] = normalized(used[static_cast<std::size_t>(i * size + k)]);
                    glArrayElement(i);
                    float cur[4] = {};
                    glGetFloatv(secondary ? GL_CURRENT_SECONDARY_COLOR : GL_CURRENT_COLOR, cur);
                    for (int k = 0; k < 4; ++k) {
                        EXPECT_FLOAT_EQ(cur[k], want[k]) << "element " << i << " comp " << k;
                        const float clamped = want[k] < 0.0f ? 0.0f : (want[k] > 1.0f ? 1.0f : want[k]);
                        const float got = secondary ? vs[static_cast<std::size_t>(i)].secondary_color[k]
                                                    : vs[static_cast<std::size_t>(i)].color[k];
                        if (!secondary || k < 3) {
                            EXPECT_FLOAT_EQ(got, clamped) << "drawn " << i << " comp " << k;
                        }
                    }
                }
            }
        }
    }

    template <typename T>
    void normalType() {
        const std::vector<T> values = samples<T>();
        for (int pad : kPads) {
            SCOPED_TRACE(testing::Message() << "normal type " << glType<T>() << " pad " << pad);
            const int stride = strideFor(sizeof(T) * 3, pad);
            const int n = static_cast<int>(values.size()) / 3;
            const std::vector<std::uint8_t> bytes = packArray(values, 3, stride);
            disableAllArrays();
            glEnableClientState(GL_NORMAL_ARRAY);
            glNormalPointer(glType<T>(), stride, bytes.data());
            for (int i = 0; i < n; ++i) {
                glArrayElement(i);
                float cur[3] = {};
                glGetFloatv(GL_CURRENT_NORMAL, cur);
                for (int k = 0; k < 3; ++k)
                    EXPECT_FLOAT_EQ(cur[k], normalized(values[static_cast<std::size_t>(i * 3 + k)]))
                        << "element " << i << " comp " << k;
            }
            ASSERT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));
        }
    }
};

TEST_F(PointerTypes, VertexEverySizeTypeStride) {
    vertexType<GLshort>();
    vertexType<GLint>();
    vertexType<GLfloat>();
    vertexType<GLdouble>();
}

TEST_F(PointerTypes, TexCoordEverySizeTypeStride) {
    texCoordType<GLshort>();
    texCoordType<GLint>();
    texCoordType<GLfloat>();
    texCoordType<GLdouble>();
}

TEST_F(PointerTypes, ColorEverySizeTypeStride) {
    colorType<GLbyte>(false);
    colorType<GLubyte>(false);
    colorType<GLshort>(false);
    colorType<GLushort>(false);
    colorType<GLint>(false);
    colorType<GLuint>(false);
    colorType<GLfloat>(false);
    colorType<GLdouble>(false);
}

TEST_F(PointerTypes, SecondaryColorEveryTypeStride) {
    colorType<GLbyte>(true);
    colorType<GLubyte>(true);
    colorType<GLshort>(true);
    colorType<GLushort>(true);
    colorType<GLint>(true);
    colorType<GLuint>(true);
    colorType<GLfloat>(true);
    colorType<GLdouble>(true);
}

TEST_F(PointerTypes, NormalEveryTypeStride) {
    normalType<GLbyte>();
    normalType<GLshort>();
    normalType<GLint>();
    normalType<GLfloat>();
    normalType<GLdouble>();
}

// The spec's signed rule: 0 does not map to 0 (Table 2.9), as glColor3b(0,0,0) does not.
TEST_F(PointerTypes, SignedZeroIsNotZero) {
    const GLbyte c[3] = {0, 0, 0};
    glEnableClientState(GL_COLOR_ARRAY);
    glColorPointer(3, GL_BYTE, 0, c);
    glArrayElement(0);
    float cur[4] = {};
    glGetFloatv(GL_CURRENT_COLOR, cur);
    EXPECT_FLOAT_EQ(cur[0], 1.0f / 255.0f);
    glColor3bv(c);
    float imm[4] = {};
    glGetFloatv(GL_CURRENT_COLOR, imm);
    EXPECT_EQ(cur[0], imm[0]);
}

// Array conversion is the immediate-mode conversion: glNormal3bv / glColor4usv give the same bits.
TEST_F(PointerTypes, SameAsImmediateConversion) {
    const GLbyte nb[3] = {-100, 37, 127};
    const GLushort cu[4] = {1, 30000, 65535, 12};
    glEnableClientState(GL_NORMAL_ARRAY);
    glNormalPointer(GL_BYTE, 0, nb);
    glEnableClientState(GL_COLOR_ARRAY);
    glColorPointer(4, GL_UNSIGNED_SHORT, 0, cu);
    glArrayElement(0);
    float n1[3], c1[4], n2[3], c2[4];
    glGetFloatv(GL_CURRENT_NORMAL, n1);
    glGetFloatv(GL_CURRENT_COLOR, c1);
    glNormal3f(0, 0, 0);
    glColor4f(0, 0, 0, 0);
    glNormal3bv(nb);
    glColor4usv(cu);
    glGetFloatv(GL_CURRENT_NORMAL, n2);
    glGetFloatv(GL_CURRENT_COLOR, c2);
    for (int k = 0; k < 3; ++k) EXPECT_EQ(n1[k], n2[k]);
    for (int k = 0; k < 4; ++k) EXPECT_EQ(c1[k], c2[k]);
}

TEST_F(PointerTypes, EdgeFlagStrides) {
    for (int pad : kPads) {
        SCOPED_TRACE(pad);
        const std::vector<GLboolean> flags = {GL_TRUE, GL_FALSE, 7, GL_FALSE, GL_TRUE, GL_TRUE};
        const int stride = pad == 0 ? 0 : 1 + pad;
        const std::vector<std::uint8_t> bytes = packArray(flags, 1, stride);
        const std::vector<float> pos(flags.size() * 2, 0.0f);
        disableAllArrays();
        glEnableClientState(GL_VERTEX_ARRAY);
        glVertexPointer(2, GL_FLOAT, 0, pos.data());
        glEnableClientState(GL_EDGE_FLAG_ARRAY);
        glEdgeFlagPointer(stride, bytes.data());
        glDrawArrays(GL_POINTS, 0, static_cast<GLsizei>(flags.size()));
        const auto vs = flatten(take());
        ASSERT_EQ(vs.size(), flags.size());
        for (std::size_t i = 0; i < flags.size(); ++i) {
            EXPECT_EQ(vs[i].edge_flag, flags[i] ? 1 : 0) << i;
            glArrayElement(static_cast<GLint>(i));
            GLboolean cur = 2;
            glGetBooleanv(GL_EDGE_FLAG, &cur);
            EXPECT_EQ(cur, flags[i] ? GL_TRUE : GL_FALSE) << i;
        }
    }
}

// Index and fog coordinate arrays are recorded (every legal type) though nothing consumes them.
TEST_F(PointerTypes, IndexAndFogCoordTypesRecorded) {
    const GLenum indexTypes[] = {GL_UNSIGNED_BYTE, GL_SHORT, GL_INT, GL_FLOAT, GL_DOUBLE};
    for (GLenum t : indexTypes) {
        glIndexPointer(t, 4, nullptr);
        EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));
        GLint v = 0;
        glGetIntegerv(GL_INDEX_ARRAY_TYPE, &v);
        EXPECT_EQ(static_cast<GLenum>(v), t);
    }
    const GLenum fogTypes[] = {GL_FLOAT, GL_DOUBLE};
    for (GLenum t : fogTypes) {
        glFogCoordPointer(t, 12, nullptr);
        EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));
        GLint v = 0;
        glGetIntegerv(GL_FOG_COORD_ARRAY_TYPE, &v);
        EXPECT_EQ(static_cast<GLenum>(v), t);
        glGetIntegerv(GL_FOG_COORD_ARRAY_STRIDE, &v);
        EXPECT_EQ(v, 12);
    }
}

// Attributes whose arrays are disabled take the current values.
TEST_F(PointerTypes, DisabledArraysTakeCurrentValues) {
    const float pos[4] = {0.1f, 0.2f, 0.3f, 0.4f};
    glEnableClientState(GL_VERTEX_ARRAY);
    glVertexPointer(2, GL_FLOAT, 0, pos);
    glColor4f(0.25f, 0.5f, 0.75f, 0.125f);
    glSecondaryColor3f(0.5f, 0.25f, 0.0f);
    glTexCoord4f(1, 2, 3, 4);
    glEdgeFlag(GL_FALSE);
    glDrawArrays(GL_POINTS, 0, 2);
    const auto vs = flatten(take());
    ASSERT_EQ(vs.size(), 2u);
    for (const auto& v : vs) {
        EXPECT_EQ(v.color[0], 0.25f);
        EXPECT_EQ(v.color[3], 0.125f);
        EXPECT_EQ(v.tex_coord[3], 4.0f);
        EXPECT_EQ(v.edge_flag, 0);
    }
    EXPECT_EQ(vs[1].position[0], 0.3f);
    EXPECT_EQ(vs[1].position[1], 0.4f);
}

}  // namespace
}  // namespace glshim::test
