// Shared helpers of the API query tests: the binding glGet conversions (spec notes §5.5, §5.6, §10), spec notes §4 initial values, a double 4x4 matrix (GL 2.1 §2.11.2) and guarded glGet wrappers.
#pragma once

#include <GL/gl.h>
#include <GL/glext.h>
#include <gtest/gtest.h>

#include <array>
#include <cfloat>
#include <climits>
#include <cmath>
#include <cstddef>
#include <numbers>
#include <string>
#include <vector>

namespace glshim::test {

// ---------------------------------------------------------------------------------------------
// Conversions, written from the spec text (spec notes §5.5, §5.6) and the binding rules of the
// common brief.

inline constexpr double kTwo32Minus1 = 4294967295.0;

// Table 2.9 signed rule: f = (2c + 1) / (2^bits - 1).
inline double signedNormToDouble(double c, int bits) {
    return (2.0 * c + 1.0) / (std::ldexp(1.0, bits) - 1.0);
}
// Table 2.9 unsigned rule: f = c / (2^bits - 1).
inline double unsignedNormToDouble(double c, int bits) { return c / (std::ldexp(1.0, bits) - 1.0); }
inline double intColorToDouble(GLint c) { return signedNormToDouble(static_cast<double>(c), 32); }

// The value a float-stored state variable holds, seen as a double.
inline double asStoredFloat(double x) { return static_cast<double>(static_cast<float>(x)); }

inline GLint clampToGLint(double v) {
    if (std::isnan(v)) return 0;
    if (v >= 2147483647.0) return INT_MAX;
    if (v <= -2147483648.0) return INT_MIN;
    return static_cast<GLint>(v);
}

// Integer output of a color (and of CURRENT_NORMAL, DEPTH_RANGE): c = floor(((2^32-1) f - 1)/2 + 0.5).
inline GLint expectedColorInt(double f) {
    return clampToGLint(std::floor((kTwo32Minus1 * f - 1.0) / 2.0 + 0.5));
}
// Integer output of any other float state: round half up, clamped, NaN -> 0.
inline GLint expectedRoundedInt(double f) { return clampToGLint(std::floor(f + 0.5)); }
// GetBooleanv: TRUE iff the value is not 0 (NaN compares unequal, so it is TRUE).
inline GLboolean expectedBool(double f) { return f != 0.0 ? GL_TRUE : GL_FALSE; }

enum class IntRule { kRound, kColor };
inline GLint expectedInt(double f, IntRule rule) {
    return rule == IntRule::kColor ? expectedColorInt(f) : expectedRoundedInt(f);
}

// got is within `ulps` float epsilons of want, relative to want: the room a float-stored
// value has, and no more (want == 0 demands exactly 0).
inline ::testing::AssertionResult floatClose(double got, double want, double ulps = 4.0) {
    const double tol = ulps * static_cast<double>(FLT_EPSILON) * std::fabs(want);
    if (std::fabs(got - want) <= tol) return ::testing::AssertionSuccess();
    return ::testing::AssertionFailure() << "got " << got << ", want " << want << " (tolerance " << tol
                                         << ")";
}

// |got - want| <= tol * max(1, |want|).
inline ::testing::AssertionResult relClose(double got, double want, double tol) {
    const double bound = tol * std::fmax(1.0, std::fabs(want));
    if (std::fabs(got - want) <= bound) return ::testing::AssertionSuccess();
    return ::testing::AssertionFailure() << "got " << got << ", want " << want << " (tolerance " << bound
                                         << ")";
}

// ---------------------------------------------------------------------------------------------
// glGet wrappers: the output buffer carries a sentinel beyond the n expected values, so a query
// that writes too many values, or none, is caught.

template <typename T>
struct Sentinel;
template <>
struct Sentinel<GLfloat> {
    static constexpr GLfloat kValue = -98765.5f;
};
template <>
struct Sentinel<GLdouble> {
    static constexpr GLdouble kValue = -98765.25;
};
template <>
struct Sentinel<GLint> {
    static constexpr GLint kValue = 0x5A5A5A5A;
};
template <>
struct Sentinel<GLboolean> {
    static constexpr GLboolean kValue = 0xA5;
};

inline constexpr std::size_t kGuardValues = 4;

template <typename T, typename Fn>
std::vector<T> fetchGuarded(std::size_t n, Fn&& fn) {
    std::vector<T> buf(n + kGuardValues, Sentinel<T>::kValue);
    fn(buf.data());
    for (std::size_t i = n; i < buf.size(); ++i) {
        EXPECT_TRUE(buf[i] == Sentinel<T>::kValue) << "query wrote past its " << n << " values (index " << i << ")";
    }
    buf.resize(n);
    return buf;
}

inline std::vector<GLfloat> getFloatv(GLenum pname, std::size_t n) {
    return fetchGuarded<GLfloat>(n, [&](GLfloat* p) { glGetFloatv(pname, p); });
}
inline std::vector<GLdouble> getDoublev(GLenum pname, std::size_t n) {
    return fetchGuarded<GLdouble>(n, [&](GLdouble* p) { glGetDoublev(pname, p); });
}
inline std::vector<GLint> getIntegerv(GLenum pname, std::size_t n) {
    return fetchGuarded<GLint>(n, [&](GLint* p) { glGetIntegerv(pname, p); });
}
inline std::vector<GLboolean> getBooleanv(GLenum pname, std::size_t n) {
    return fetchGuarded<GLboolean>(n, [&](GLboolean* p) { glGetBooleanv(pname, p); });
}
inline std::vector<GLfloat> getLightfv(GLenum light, GLenum pname, std::size_t n) {
    return fetchGuarded<GLfloat>(n, [&](GLfloat* p) { glGetLightfv(light, pname, p); });
}
inline std::vector<GLint> getLightiv(GLenum light, GLenum pname, std::size_t n) {
    return fetchGuarded<GLint>(n, [&](GLint* p) { glGetLightiv(light, pname, p); });
}
inline std::vector<GLfloat> getMaterialfv(GLenum face, GLenum pname, std::size_t n) {
    return fetchGuarded<GLfloat>(n, [&](GLfloat* p) { glGetMaterialfv(face, pname, p); });
}
inline std::vector<GLint> getMaterialiv(GLenum face, GLenum pname, std::size_t n) {
    return fetchGuarded<GLint>(n, [&](GLint* p) { glGetMaterialiv(face, pname, p); });
}

inline std::string glErrorName(GLenum e) {
    switch (e) {
        case GL_NO_ERROR: return "GL_NO_ERROR";
        case GL_INVALID_ENUM: return "GL_INVALID_ENUM";
        case GL_INVALID_VALUE: return "GL_INVALID_VALUE";
        case GL_INVALID_OPERATION: return "GL_INVALID_OPERATION";
        case GL_STACK_OVERFLOW: return "GL_STACK_OVERFLOW";
        case GL_STACK_UNDERFLOW: return "GL_STACK_UNDERFLOW";
        default: return "0x" + std::to_string(e);
    }
}
#define GLSHIM_EXPECT_GL_ERROR(expected) \
    EXPECT_EQ(::glshim::test::glErrorName(glGetError()), ::glshim::test::glErrorName(expected))
#define GLSHIM_EXPECT_NO_GL_ERROR() GLSHIM_EXPECT_GL_ERROR(GL_NO_ERROR)

// ---------------------------------------------------------------------------------------------
// Spec notes §4 initial values of per-light and per-face state.

struct ParamSpec {
    GLenum pname;
    const char* name;
    std::size_t count;
    IntRule intRule;
};

inline const std::array<ParamSpec, 10>& lightParams() {
    static const std::array<ParamSpec, 10> k = {{
        {GL_AMBIENT, "GL_AMBIENT", 4, IntRule::kColor},
        {GL_DIFFUSE, "GL_DIFFUSE", 4, IntRule::kColor},
        {GL_SPECULAR, "GL_SPECULAR", 4, IntRule::kColor},
        {GL_POSITION, "GL_POSITION", 4, IntRule::kRound},
        {GL_SPOT_DIRECTION, "GL_SPOT_DIRECTION", 3, IntRule::kRound},
        {GL_SPOT_EXPONENT, "GL_SPOT_EXPONENT", 1, IntRule::kRound},
        {GL_SPOT_CUTOFF, "GL_SPOT_CUTOFF", 1, IntRule::kRound},
        {GL_CONSTANT_ATTENUATION, "GL_CONSTANT_ATTENUATION", 1, IntRule::kRound},
        {GL_LINEAR_ATTENUATION, "GL_LINEAR_ATTENUATION", 1, IntRule::kRound},
        {GL_QUADRATIC_ATTENUATION, "GL_QUADRATIC_ATTENUATION", 1, IntRule::kRound},
    }};
    return k;
}

inline const std::array<ParamSpec, 6>& materialParams() {
    static const std::array<ParamSpec, 6> k = {{
        {GL_AMBIENT, "GL_AMBIENT", 4, IntRule::kColor},
        {GL_DIFFUSE, "GL_DIFFUSE", 4, IntRule::kColor},
        {GL_SPECULAR, "GL_SPECULAR", 4, IntRule::kColor},
        {GL_EMISSION, "GL_EMISSION", 4, IntRule::kColor},
        {GL_SHININESS, "GL_SHININESS", 1, IntRule::kRound},
        {GL_COLOR_INDEXES, "GL_COLOR_INDEXES", 3, IntRule::kRound},
    }};
    return k;
}

// Light i's initial value of pname (Table 2.10; LIGHT0 alone has white diffuse and specular).
inline std::vector<double> initialLightValue(int light, GLenum pname) {
    const double one = (light == 0) ? 1.0 : 0.0;
    switch (pname) {
        case GL_AMBIENT: return {0, 0, 0, 1};
        case GL_DIFFUSE:
        case GL_SPECULAR: return {one, one, one, 1};
        case GL_POSITION: return {0, 0, 1, 0};
        case GL_SPOT_DIRECTION: return {0, 0, -1};
        case GL_SPOT_EXPONENT: return {0};
        case GL_SPOT_CUTOFF: return {180};
        case GL_CONSTANT_ATTENUATION: return {1};
        case GL_LINEAR_ATTENUATION: return {0};
        case GL_QUADRATIC_ATTENUATION: return {0};
        default: ADD_FAILURE() << "not a light pname"; return {};
    }
}

// Either face's initial material value of pname.
inline std::vector<double> initialMaterialValue(GLenum pname) {
    const double p2 = asStoredFloat(0.2);
    const double p8 = asStoredFloat(0.8);
    switch (pname) {
        case GL_AMBIENT: return {p2, p2, p2, 1};
        case GL_DIFFUSE: return {p8, p8, p8, 1};
        case GL_SPECULAR:
        case GL_EMISSION: return {0, 0, 0, 1};
        case GL_SHININESS: return {0};
        case GL_COLOR_INDEXES: return {0, 1, 1};
        default: ADD_FAILURE() << "not a material pname"; return {};
    }
}

inline std::size_t materialCount(GLenum pname) {
    for (const ParamSpec& p : materialParams()) {
        if (p.pname == pname) return p.count;
    }
    return 4;
}

// ---------------------------------------------------------------------------------------------
// A 4x4 matrix in double, column-major like glLoadMatrix: element (row r, col c) is m[c*4 + r].
// Independent of the library; the formulas are GL 2.1 §2.11.2.

using Vec4 = std::array<double, 4>;

struct Mat4 {
    std::array<double, 16> m{};

    static Mat4 identity() {
        Mat4 r;
        for (int i = 0; i < 4; ++i) r(i, i) = 1.0;
        return r;
    }
    static Mat4 fromColumnMajor(const float* p) {
        Mat4 r;
        for (std::size_t i = 0; i < 16; ++i) r.m[i] = static_cast<double>(p[i]);
        return r;
    }
    static Mat4 fromColumnMajor(const double* p) {
        Mat4 r;
        for (std::size_t i = 0; i < 16; ++i) r.m[i] = p[i];
        return r;
    }
    double& operator()(int row, int col) { return m[static_cast<std::size_t>(col * 4 + row)]; }
    double operator()(int row, int col) const { return m[static_cast<std::size_t>(col * 4 + row)]; }

    Mat4 transposed() const {
        Mat4 r;
        for (int i = 0; i < 4; ++i)
            for (int j = 0; j < 4; ++j) r(i, j) = (*this)(j, i);
        return r;
    }
    std::array<float, 16> toFloats() const {
        std::array<float, 16> r{};
        for (std::size_t i = 0; i < 16; ++i) r[i] = static_cast<float>(m[i]);
        return r;
    }
};

inline Mat4 operator*(const Mat4& a, const Mat4& b) {
    Mat4 r;
    for (int i = 0; i < 4; ++i)
        for (int j = 0; j < 4; ++j) {
            double s = 0.0;
            for (int k = 0; k < 4; ++k) s += a(i, k) * b(k, j);
            r(i, j) = s;
        }
    return r;
}

inline Vec4 operator*(const Mat4& a, const Vec4& v) {
    Vec4 r{};
    for (int i = 0; i < 4; ++i) {
        double s = 0.0;
        for (int k = 0; k < 4; ++k) s += a(i, k) * v[static_cast<std::size_t>(k)];
        r[static_cast<std::size_t>(i)] = s;
    }
    return r;
}

// The upper-left 3x3 of a applied to d (how spot directions are transformed, GL 2.1 §2.14.2).
inline std::array<double, 3> upper3x3Times(const Mat4& a, const std::array<double, 3>& d) {
    std::array<double, 3> r{};
    for (int i = 0; i < 3; ++i) {
        double s = 0.0;
        for (int k = 0; k < 3; ++k) s += a(i, k) * d[static_cast<std::size_t>(k)];
        r[static_cast<std::size_t>(i)] = s;
    }
    return r;
}

inline Mat4 translationMatrix(double x, double y, double z) {
    Mat4 r = Mat4::identity();
    r(0, 3) = x;
    r(1, 3) = y;
    r(2, 3) = z;
    return r;
}

inline Mat4 scaleMatrix(double x, double y, double z) {
    Mat4 r = Mat4::identity();
    r(0, 0) = x;
    r(1, 1) = y;
    r(2, 2) = z;
    return r;
}

// GL 2.1 §2.11.2: R = u u^T + cos(theta) (I - u u^T) + sin(theta) S, u = (x,y,z)/|(x,y,z)|.
inline Mat4 rotationMatrix(double angleDegrees, double x, double y, double z) {
    const double len = std::sqrt(x * x + y * y + z * z);
    const double u[3] = {x / len, y / len, z / len};
    const double theta = angleDegrees * std::numbers::pi / 180.0;
    const double c = std::cos(theta);
    const double s = std::sin(theta);
    const double sk[3][3] = {{0.0, -u[2], u[1]}, {u[2], 0.0, -u[0]}, {-u[1], u[0], 0.0}};
    Mat4 r = Mat4::identity();
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) {
            const double uu = u[i] * u[j];
            const double id = (i == j) ? 1.0 : 0.0;
            r(i, j) = uu + c * (id - uu) + s * sk[i][j];
        }
    return r;
}

inline Mat4 frustumMatrix(double l, double r, double b, double t, double n, double f) {
    Mat4 m;
    m(0, 0) = 2.0 * n / (r - l);
    m(0, 2) = (r + l) / (r - l);
    m(1, 1) = 2.0 * n / (t - b);
    m(1, 2) = (t + b) / (t - b);
    m(2, 2) = -(f + n) / (f - n);
    m(2, 3) = -2.0 * f * n / (f - n);
    m(3, 2) = -1.0;
    return m;
}

inline Mat4 orthoMatrix(double l, double r, double b, double t, double n, double f) {
    Mat4 m = Mat4::identity();
    m(0, 0) = 2.0 / (r - l);
    m(0, 3) = -(r + l) / (r - l);
    m(1, 1) = 2.0 / (t - b);
    m(1, 3) = -(t + b) / (t - b);
    m(2, 2) = -2.0 / (f - n);
    m(2, 3) = -(f + n) / (f - n);
    return m;
}

}  // namespace glshim::test
