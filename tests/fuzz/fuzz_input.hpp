// Decoding fuzzer bytes into GL arguments: integers, "interesting" floats (spec notes §7, §10 edge values) and enums drawn from valid-and-invalid tables.
#pragma once

#include <GL/gl.h>
#include <GL/glext.h>

#include <cstddef>
#include <cstdint>
#include <cstring>
#include <limits>

namespace glshim::fuzz {

// Values the lighting equation and the range checks treat specially.
inline constexpr float kInterestingFloats[] = {
    0.0f, 1.0f, -1.0f, 0.5f, 2.0f, 0.25f, 3.0f, -2.0f, 10.0f, 128.0f, 127.9f, 90.0f, 180.0f, 45.0f,
    89.999f, 1e30f, -1e30f, 1e-30f, 1e-38f, std::numeric_limits<float>::denorm_min(),
    std::numeric_limits<float>::max(), -std::numeric_limits<float>::max(), std::numeric_limits<float>::quiet_NaN(),
    std::numeric_limits<float>::infinity(), -std::numeric_limits<float>::infinity(), 0.8f, 0.2f, 0.1f, 1000.0f,
    -0.0f, 129.0f, 90.0001f, 4.0f, 5.0f, 0.7071068f, -0.5f, 1e-7f, 0.999999f, 1.000001f, 64.0f};
inline constexpr std::size_t kInterestingCount = sizeof(kInterestingFloats) / sizeof(float);

// Reads the input front to back; past its end every read gives zeros.
class Input {
public:
    Input(const std::uint8_t* data, std::size_t size) : p_(data), end_(data + size) {}
    bool empty() const { return p_ >= end_; }
    std::size_t remaining() const { return empty() ? 0 : static_cast<std::size_t>(end_ - p_); }

    std::uint8_t u8() { return empty() ? 0 : *p_++; }
    std::uint8_t peek() const { return empty() ? 0 : *p_; }
    std::uint16_t u16() { return static_cast<std::uint16_t>(u8() | u8() << 8); }
    std::uint32_t u32() { return static_cast<std::uint32_t>(u16()) | static_cast<std::uint32_t>(u16()) << 16; }
    std::int32_t i32() {
        const std::uint32_t v = u32();
        std::int32_t r;
        std::memcpy(&r, &v, sizeof r);
        return r;
    }
    // A small integer most of the time, sometimes any 32-bit value.
    std::int32_t smallInt() {
        const std::uint8_t k = u8();
        if (k < 200) return static_cast<std::int32_t>(k % 40) - 8;
        if (k < 230) return i32();
        return k & 1 ? std::numeric_limits<std::int32_t>::max() : std::numeric_limits<std::int32_t>::min();
    }
    // Mostly an interesting value, sometimes raw bits (any NaN payload, any denormal).
    float f() {
        const std::uint8_t k = u8();
        if (k < 224) return kInterestingFloats[k % kInterestingCount];
        const std::uint32_t bits = u32();
        float v;
        std::memcpy(&v, &bits, sizeof v);
        return v;
    }
    double d() {
        const std::uint8_t k = u8();
        if (k < 240) return static_cast<double>(kInterestingFloats[k % kInterestingCount]);
        const double table[] = {1e300, -1e300, 1e-320, 1e308};
        return table[k % 4];
    }
    template <std::size_t N>
    GLenum pick(const GLenum (&table)[N]) {
        return table[u8() % N];
    }

private:
    const std::uint8_t* p_;
    const std::uint8_t* end_;
};

// Enum tables: the valid values of each parameter, plus a few that GL rejects.
inline constexpr GLenum kLights[] = {GL_LIGHT0, GL_LIGHT1, GL_LIGHT2, GL_LIGHT3, GL_LIGHT4,     GL_LIGHT5,
                                     GL_LIGHT6, GL_LIGHT7, GL_LIGHT0, GL_LIGHT1, GL_LIGHT0 + 8, GL_LIGHTING};
inline constexpr GLenum kLightPnames[] = {GL_AMBIENT,        GL_DIFFUSE,          GL_SPECULAR,
                                          GL_POSITION,       GL_SPOT_DIRECTION,   GL_SPOT_EXPONENT,
                                          GL_SPOT_CUTOFF,    GL_CONSTANT_ATTENUATION, GL_LINEAR_ATTENUATION,
                                          GL_QUADRATIC_ATTENUATION, GL_EMISSION,  GL_POSITION};
inline constexpr GLenum kFaces[] = {GL_FRONT, GL_BACK, GL_FRONT_AND_BACK, GL_FRONT_AND_BACK, GL_LEFT};
inline constexpr GLenum kMaterialPnames[] = {GL_AMBIENT,  GL_DIFFUSE,          GL_SPECULAR,      GL_EMISSION,
                                             GL_SHININESS, GL_AMBIENT_AND_DIFFUSE, GL_COLOR_INDEXES, GL_POSITION};
inline constexpr GLenum kLightModelPnames[] = {GL_LIGHT_MODEL_AMBIENT, GL_LIGHT_MODEL_LOCAL_VIEWER,
                                               GL_LIGHT_MODEL_TWO_SIDE, GL_LIGHT_MODEL_COLOR_CONTROL, 0};
// Caps glshim owns, caps it records, and ones no glEnable takes.
inline constexpr GLenum kCaps[] = {GL_LIGHTING,   GL_LIGHT0,         GL_LIGHT1,      GL_LIGHT2,        GL_LIGHT3,
                                   GL_LIGHT4,     GL_LIGHT5,         GL_LIGHT6,      GL_LIGHT7,        GL_COLOR_MATERIAL,
                                   GL_NORMALIZE,  GL_RESCALE_NORMAL, GL_COLOR_SUM,   GL_DEPTH_TEST,    GL_BLEND,
                                   GL_CULL_FACE,  GL_DITHER,         GL_TEXTURE_2D,  GL_FOG,           GL_POLYGON_OFFSET_FILL,
                                   GL_LIGHTING,   GL_LIGHT0,         GL_LIGHT0 + 8,  GL_VERTEX_ARRAY,  0x1234};
inline constexpr GLenum kColorMaterialModes[] = {GL_EMISSION, GL_AMBIENT, GL_DIFFUSE, GL_SPECULAR,
                                                 GL_AMBIENT_AND_DIFFUSE, GL_SHININESS, 0};
inline constexpr GLenum kMatrixModes[] = {GL_MODELVIEW, GL_PROJECTION, GL_TEXTURE, GL_MODELVIEW, GL_COLOR};
inline constexpr GLenum kPrimitiveModes[] = {GL_POINTS,    GL_LINES,     GL_LINE_LOOP,      GL_LINE_STRIP,
                                             GL_TRIANGLES, GL_TRIANGLE_STRIP, GL_TRIANGLE_FAN, GL_QUADS,
                                             GL_QUAD_STRIP, GL_POLYGON,  GL_TRIANGLES,     GL_POLYGON + 1};
inline constexpr GLenum kArrayTypes[] = {GL_FLOAT, GL_FLOAT, GL_FLOAT,          GL_DOUBLE, GL_SHORT, GL_INT,
                                         GL_BYTE,  GL_UNSIGNED_BYTE, GL_UNSIGNED_SHORT, GL_UNSIGNED_INT, GL_HALF_FLOAT};
inline constexpr GLenum kIndexTypes[] = {GL_UNSIGNED_BYTE, GL_UNSIGNED_SHORT, GL_UNSIGNED_INT, GL_UNSIGNED_INT, GL_INT};
inline constexpr GLenum kCallListsTypes[] = {GL_BYTE,  GL_UNSIGNED_BYTE, GL_SHORT,   GL_UNSIGNED_SHORT, GL_INT,
                                             GL_UNSIGNED_INT, GL_FLOAT,  GL_2_BYTES, GL_3_BYTES,         GL_4_BYTES,
                                             GL_DOUBLE};
inline constexpr GLenum kBufferTargets[] = {GL_ARRAY_BUFFER, GL_ELEMENT_ARRAY_BUFFER, GL_ARRAY_BUFFER,
                                            GL_PIXEL_PACK_BUFFER, GL_PIXEL_UNPACK_BUFFER, GL_TEXTURE_2D};
inline constexpr GLenum kUsages[] = {GL_STATIC_DRAW, GL_DYNAMIC_DRAW, GL_STREAM_READ, GL_STATIC_COPY, GL_FLOAT};
inline constexpr GLenum kAccess[] = {GL_READ_ONLY, GL_WRITE_ONLY, GL_READ_WRITE, GL_STATIC_DRAW};
inline constexpr GLenum kListModes[] = {GL_COMPILE, GL_COMPILE_AND_EXECUTE, GL_COMPILE, GL_RENDER};

}  // namespace glshim::fuzz
