// Packed current values (ARB_vertex_type_2_10_10_10_rev, GL 3.3 §2.7): glColorP*, glNormalP3ui,
// glTexCoordP*, glMultiTexCoordP*, glSecondaryColorP3ui and glVertexP* write the values glshim
// keeps, unpacked as GL says (colors and normals normalized, the rest not), in lists as outside.
#include <GL/gl.h>
#include <GL/glext.h>
#include <gtest/gtest.h>

#include <array>

#include "common/context_fixture.hpp"

namespace glshim::test {
namespace {

using Vec4 = std::array<GLfloat, 4>;

// x, y, z in bits 0-9, 10-19, 20-29 and w in bits 30-31 (the REV order of GL 3.3 Table 2.5).
constexpr GLuint pack(unsigned x, unsigned y, unsigned z, unsigned w) {
    return (x & 1023u) | (y & 1023u) << 10 | (z & 1023u) << 20 | (w & 3u) << 30;
}

Vec4 get(GLenum pname) {
    Vec4 v{-9, -9, -9, -9};
    glGetFloatv(pname, v.data());
    return v;
}

using PackedAttribs = ContextTest;

TEST_F(PackedAttribs, UnsignedColorsAreNormalized) {
    glColorP4ui(GL_UNSIGNED_INT_2_10_10_10_REV, pack(1023, 0, 341, 1));
    const Vec4 c = get(GL_CURRENT_COLOR);
    EXPECT_FLOAT_EQ(c[0], 1.0f);
    EXPECT_FLOAT_EQ(c[1], 0.0f);
    EXPECT_FLOAT_EQ(c[2], 341.0f / 1023.0f);
    EXPECT_FLOAT_EQ(c[3], 1.0f / 3.0f);
    glColorP3ui(GL_UNSIGNED_INT_2_10_10_10_REV, pack(0, 1023, 0, 0));
    EXPECT_EQ(get(GL_CURRENT_COLOR), (Vec4{0, 1, 0, 1})) << "three components: alpha 1";
    EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));
}

TEST_F(PackedAttribs, SignedNormalsAreNormalizedAndClamped) {
    // 511 is the largest 10-bit signed value; -512 maps below -1 and is clamped (the GL 4.2 rule).
    glNormalP3ui(GL_INT_2_10_10_10_REV, pack(511, 1024 - 512, 1024 - 511, 0));
    const Vec4 n = get(GL_CURRENT_NORMAL);
    EXPECT_FLOAT_EQ(n[0], 1.0f);
    EXPECT_FLOAT_EQ(n[1], -1.0f);
    EXPECT_FLOAT_EQ(n[2], -1.0f);
    EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));
}

TEST_F(PackedAttribs, TextureCoordinatesAreNotNormalized) {
    glTexCoordP2ui(GL_UNSIGNED_INT_2_10_10_10_REV, pack(5, 1000, 7, 2));
    EXPECT_EQ(get(GL_CURRENT_TEXTURE_COORDS), (Vec4{5, 1000, 0, 1})) << "two components: r 0, q 1";
    glTexCoordP4ui(GL_INT_2_10_10_10_REV, pack(1024 - 3, 12, 0, 3));
    EXPECT_EQ(get(GL_CURRENT_TEXTURE_COORDS), (Vec4{-3, 12, 0, -1})) << "signed, sign-extended";
    const GLuint w = pack(1, 2, 3, 1);
    glMultiTexCoordP4uiv(GL_TEXTURE1, GL_UNSIGNED_INT_2_10_10_10_REV, &w);
    glActiveTexture(GL_TEXTURE1);
    EXPECT_EQ(get(GL_CURRENT_TEXTURE_COORDS), (Vec4{1, 2, 3, 1}));
    glActiveTexture(GL_TEXTURE0);
    EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));
}

TEST_F(PackedAttribs, TheSmallFloatFormIsUnpacked) {
    // 1.0 as an 11-bit float (exponent 15, mantissa 0) in x and y, 0.5 as a 10-bit float in z.
    const GLuint w = (15u << 6) | (15u << 6) << 11 | (14u << 5) << 22;
    glSecondaryColorP3ui(GL_UNSIGNED_INT_10F_11F_11F_REV, w);
    const Vec4 s = get(GL_CURRENT_SECONDARY_COLOR);
    EXPECT_FLOAT_EQ(s[0], 1.0f);
    EXPECT_FLOAT_EQ(s[1], 1.0f);
    EXPECT_FLOAT_EQ(s[2], 0.5f);
    EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));
}

TEST_F(PackedAttribs, OtherTypesAreInvalidEnumsAndChangeNothing) {
    glColor4f(0.25f, 0.5f, 0.75f, 1.0f);
    glColorP4ui(GL_FLOAT, pack(1023, 1023, 1023, 3));
    EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_INVALID_ENUM));
    EXPECT_EQ(get(GL_CURRENT_COLOR), (Vec4{0.25f, 0.5f, 0.75f, 1.0f}));
    glNormalP3uiv(GL_INT_2_10_10_10_REV, nullptr);
    EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_INVALID_VALUE)) << "a null pointer is an error, not a read";
}

TEST_F(PackedAttribs, ListsKeepThemAndReplayThem) {
    glColor4f(0, 0, 0, 1);
    const GLuint list = glGenLists(1);
    glNewList(list, GL_COMPILE);
    glColorP3ui(GL_UNSIGNED_INT_2_10_10_10_REV, pack(1023, 0, 1023, 0));
    glColorP3ui(GL_FLOAT, 0);  // the error is the list's, at execution (GL 2.1 §5.4)
    glEndList();
    EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));
    EXPECT_EQ(get(GL_CURRENT_COLOR), (Vec4{0, 0, 0, 1})) << "GL_COMPILE does not execute";
    glCallList(list);
    EXPECT_EQ(get(GL_CURRENT_COLOR), (Vec4{1, 0, 1, 1}));
    EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_INVALID_ENUM));
    glDeleteLists(list, 1);
}

}  // namespace
}  // namespace glshim::test
