// Captures all queryable glshim state through the public GL getters, for "nothing changed" checks (spec notes §4, §5.1).
#pragma once

#include <GL/gl.h>
#include <GL/glext.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <cstdint>
#include <iomanip>
#include <ostream>
#include <sstream>
#include <string>
#include <string_view>
#include <vector>

namespace glshim::test::snapshot {

// A parameter name with the number of values its getter writes.
struct PnameInfo {
    GLenum pname;
    const char* name;
    int count;
};

// The 10 light parameters of GL 2.1 §2.14.2 / spec notes §8, vector ones first.
inline constexpr std::array<PnameInfo, 10> kLightPnames{{
    {GL_AMBIENT, "AMBIENT", 4},
    {GL_DIFFUSE, "DIFFUSE", 4},
    {GL_SPECULAR, "SPECULAR", 4},
    {GL_POSITION, "POSITION", 4},
    {GL_SPOT_DIRECTION, "SPOT_DIRECTION", 3},
    {GL_SPOT_EXPONENT, "SPOT_EXPONENT", 1},
    {GL_SPOT_CUTOFF, "SPOT_CUTOFF", 1},
    {GL_CONSTANT_ATTENUATION, "CONSTANT_ATTENUATION", 1},
    {GL_LINEAR_ATTENUATION, "LINEAR_ATTENUATION", 1},
    {GL_QUADRATIC_ATTENUATION, "QUADRATIC_ATTENUATION", 1},
}};

// The material parameters glGetMaterial accepts (AMBIENT_AND_DIFFUSE is set-only).
inline constexpr std::array<PnameInfo, 6> kMaterialQueryPnames{{
    {GL_AMBIENT, "AMBIENT", 4},
    {GL_DIFFUSE, "DIFFUSE", 4},
    {GL_SPECULAR, "SPECULAR", 4},
    {GL_EMISSION, "EMISSION", 4},
    {GL_SHININESS, "SHININESS", 1},
    {GL_COLOR_INDEXES, "COLOR_INDEXES", 3},
}};

// The material parameters glMaterial accepts.
inline constexpr std::array<PnameInfo, 7> kMaterialSetPnames{{
    {GL_AMBIENT, "AMBIENT", 4},
    {GL_DIFFUSE, "DIFFUSE", 4},
    {GL_SPECULAR, "SPECULAR", 4},
    {GL_EMISSION, "EMISSION", 4},
    {GL_SHININESS, "SHININESS", 1},
    {GL_AMBIENT_AND_DIFFUSE, "AMBIENT_AND_DIFFUSE", 4},
    {GL_COLOR_INDEXES, "COLOR_INDEXES", 3},
}};

inline constexpr std::array<PnameInfo, 4> kLightModelPnames{{
    {GL_LIGHT_MODEL_AMBIENT, "LIGHT_MODEL_AMBIENT", 4},
    {GL_LIGHT_MODEL_LOCAL_VIEWER, "LIGHT_MODEL_LOCAL_VIEWER", 1},
    {GL_LIGHT_MODEL_TWO_SIDE, "LIGHT_MODEL_TWO_SIDE", 1},
    {GL_LIGHT_MODEL_COLOR_CONTROL, "LIGHT_MODEL_COLOR_CONTROL", 1},
}};

inline constexpr int kMaxLights = 8;

// A cap for glIsEnabled with the attribute groups that save it (Tables 6.10-6.14, 6.33).
struct CapInfo {
    GLenum cap;
    const char* name;
    GLbitfield groups;
};

// The lighting enables, the normal enables, COLOR_SUM and a few caps glshim only records.
inline std::vector<CapInfo> enableCaps() {
    std::vector<CapInfo> caps{
        {GL_LIGHTING, "LIGHTING", GL_LIGHTING_BIT | GL_ENABLE_BIT},
        {GL_COLOR_MATERIAL, "COLOR_MATERIAL", GL_LIGHTING_BIT | GL_ENABLE_BIT},
        {GL_NORMALIZE, "NORMALIZE", GL_TRANSFORM_BIT | GL_ENABLE_BIT},
        {GL_RESCALE_NORMAL, "RESCALE_NORMAL", GL_TRANSFORM_BIT | GL_ENABLE_BIT},
        {GL_COLOR_SUM, "COLOR_SUM", GL_FOG_BIT | GL_ENABLE_BIT},
        {GL_DEPTH_TEST, "DEPTH_TEST", GL_DEPTH_BUFFER_BIT | GL_ENABLE_BIT},
        {GL_CULL_FACE, "CULL_FACE", GL_POLYGON_BIT | GL_ENABLE_BIT},
        {GL_BLEND, "BLEND", GL_COLOR_BUFFER_BIT | GL_ENABLE_BIT},
        {GL_DITHER, "DITHER", GL_COLOR_BUFFER_BIT | GL_ENABLE_BIT},
        {GL_FOG, "FOG", GL_FOG_BIT | GL_ENABLE_BIT},
        {GL_TEXTURE_2D, "TEXTURE_2D", GL_TEXTURE_BIT | GL_ENABLE_BIT},
    };
    for (int i = 0; i < kMaxLights; ++i) {
        static constexpr std::array<const char*, kMaxLights> kNames{
            "LIGHT0", "LIGHT1", "LIGHT2", "LIGHT3", "LIGHT4", "LIGHT5", "LIGHT6", "LIGHT7"};
        caps.push_back({static_cast<GLenum>(GL_LIGHT0 + i), kNames[i], GL_LIGHTING_BIT | GL_ENABLE_BIT});
    }
    return caps;
}

// One queried variable: a readable name, the attribute groups whose push saves it, its values
// (floats and integers both widen exactly to double).
struct Field {
    std::string name;
    GLbitfield groups = 0;
    std::vector<double> values;
};

// Bitwise equality, except that every NaN equals every NaN (so -0 != +0 is a change).
inline bool sameValue(double a, double b) {
    if (std::isnan(a) && std::isnan(b)) return true;
    return std::bit_cast<std::uint64_t>(a) == std::bit_cast<std::uint64_t>(b);
}

inline bool sameValues(const std::vector<double>& a, const std::vector<double>& b) {
    if (a.size() != b.size()) return false;
    for (size_t i = 0; i < a.size(); ++i)
        if (!sameValue(a[i], b[i])) return false;
    return true;
}

inline std::string formatValues(const std::vector<double>& v) {
    std::ostringstream os;
    os << std::setprecision(9) << '(';
    for (size_t i = 0; i < v.size(); ++i) os << (i ? ", " : "") << v[i];
    os << ')';
    return os.str();
}

struct StateSnapshot {
    std::vector<Field> fields;

    const Field* find(std::string_view name) const {
        for (const Field& f : fields)
            if (f.name == name) return &f;
        return nullptr;
    }
    // The values of a field; fails the test if there is no such field.
    std::vector<double> get(std::string_view name) const {
        if (const Field* f = find(name)) return f->values;
        ADD_FAILURE() << "snapshot has no field " << name;
        return {};
    }
    // Overwrites a field, to build an expected snapshot from an observed one.
    void set(std::string_view name, std::vector<double> values) {
        for (Field& f : fields)
            if (f.name == name) {
                f.values = std::move(values);
                return;
            }
        ADD_FAILURE() << "snapshot has no field " << name;
    }

    friend bool operator==(const StateSnapshot& a, const StateSnapshot& b) {
        if (a.fields.size() != b.fields.size()) return false;
        for (size_t i = 0; i < a.fields.size(); ++i)
            if (a.fields[i].name != b.fields[i].name || !sameValues(a.fields[i].values, b.fields[i].values))
                return false;
        return true;
    }
};

// Keeps gtest from dumping hundreds of values when a snapshot appears in an assertion.
inline void PrintTo(const StateSnapshot& s, std::ostream* os) { *os << "StateSnapshot{" << s.fields.size() << " fields}"; }

// "name: expected -> actual" for every field that differs.
inline std::string describeDifferences(const StateSnapshot& expected, const StateSnapshot& actual) {
    std::ostringstream os;
    if (expected.fields.size() != actual.fields.size())
        os << "  field count " << expected.fields.size() << " -> " << actual.fields.size() << '\n';
    const size_t n = std::min(expected.fields.size(), actual.fields.size());
    for (size_t i = 0; i < n; ++i) {
        const Field& e = expected.fields[i];
        const Field& a = actual.fields[i];
        if (e.name != a.name) {
            os << "  field order differs at " << e.name << " / " << a.name << '\n';
            break;
        }
        if (!sameValues(e.values, a.values))
            os << "  " << e.name << ": " << formatValues(e.values) << " -> " << formatValues(a.values) << '\n';
    }
    return os.str();
}

// EXPECT_TRUE(sameState(before, after)) prints which variables changed.
inline ::testing::AssertionResult sameState(const StateSnapshot& expected, const StateSnapshot& actual) {
    if (expected == actual) return ::testing::AssertionSuccess();
    return ::testing::AssertionFailure() << "state differs (expected -> actual):\n"
                                         << describeDifferences(expected, actual);
}

// A value no getter produces for this suite's state, to detect writes to output arrays.
inline constexpr GLfloat kSentinelF = -98765.4375f;
inline constexpr GLint kSentinelI = -98765;
inline constexpr GLdouble kSentinelD = -98765.4375;
inline constexpr GLboolean kSentinelB = 0x5A;
inline constexpr int kBufferSize = 20;

namespace detail {

template <typename T, typename Query>
std::vector<double> query(const std::string& name, int count, T sentinel, Query&& q) {
    std::array<T, kBufferSize> buf;
    buf.fill(sentinel);
    q(buf.data());
    for (int i = count; i < kBufferSize; ++i)
        if (buf[i] != sentinel) {
            ADD_FAILURE() << name << ": getter wrote beyond its " << count << " values (index " << i << ")";
            break;
        }
    std::vector<double> out;
    for (int i = 0; i < count; ++i) out.push_back(static_cast<double>(buf[i]));
    return out;
}

}  // namespace detail

// Queries every variable. Only getters are called and glGetError is not, so a pending error
// stays pending; the queries themselves must raise none (check with glGetError afterwards).
// Must be called outside glBegin/glEnd.
inline StateSnapshot captureState() {
    StateSnapshot s;
    auto addF = [&](std::string name, GLbitfield groups, GLenum pname, int count) {
        auto v = detail::query<GLfloat>(name, count, kSentinelF, [&](GLfloat* p) { glGetFloatv(pname, p); });
        s.fields.push_back({std::move(name), groups, std::move(v)});
    };
    auto addI = [&](std::string name, GLbitfield groups, GLenum pname, int count) {
        auto v = detail::query<GLint>(name, count, kSentinelI, [&](GLint* p) { glGetIntegerv(pname, p); });
        s.fields.push_back({std::move(name), groups, std::move(v)});
    };

    for (int i = 0; i < kMaxLights; ++i) {
        const GLenum light = static_cast<GLenum>(GL_LIGHT0 + i);
        for (const PnameInfo& p : kLightPnames) {
            std::string name = "light[" + std::to_string(i) + "]." + p.name;
            auto v = detail::query<GLfloat>(name, p.count, kSentinelF,
                                            [&](GLfloat* out) { glGetLightfv(light, p.pname, out); });
            s.fields.push_back({std::move(name), GL_LIGHTING_BIT, std::move(v)});
        }
    }
    for (GLenum face : {GLenum{GL_FRONT}, GLenum{GL_BACK}}) {
        for (const PnameInfo& p : kMaterialQueryPnames) {
            std::string name = std::string("material.") + (face == GL_FRONT ? "FRONT." : "BACK.") + p.name;
            auto v = detail::query<GLfloat>(name, p.count, kSentinelF,
                                            [&](GLfloat* out) { glGetMaterialfv(face, p.pname, out); });
            s.fields.push_back({std::move(name), GL_LIGHTING_BIT, std::move(v)});
        }
    }
    addF("LIGHT_MODEL_AMBIENT", GL_LIGHTING_BIT, GL_LIGHT_MODEL_AMBIENT, 4);
    addI("LIGHT_MODEL_LOCAL_VIEWER", GL_LIGHTING_BIT, GL_LIGHT_MODEL_LOCAL_VIEWER, 1);
    addI("LIGHT_MODEL_TWO_SIDE", GL_LIGHTING_BIT, GL_LIGHT_MODEL_TWO_SIDE, 1);
    addI("LIGHT_MODEL_COLOR_CONTROL", GL_LIGHTING_BIT, GL_LIGHT_MODEL_COLOR_CONTROL, 1);
    addI("COLOR_MATERIAL_FACE", GL_LIGHTING_BIT, GL_COLOR_MATERIAL_FACE, 1);
    addI("COLOR_MATERIAL_PARAMETER", GL_LIGHTING_BIT, GL_COLOR_MATERIAL_PARAMETER, 1);
    addI("SHADE_MODEL", GL_LIGHTING_BIT, GL_SHADE_MODEL, 1);

    for (const CapInfo& c : enableCaps())
        s.fields.push_back({std::string("enabled.") + c.name, c.groups, {static_cast<double>(glIsEnabled(c.cap))}});

    addI("FRONT_FACE", GL_POLYGON_BIT, GL_FRONT_FACE, 1);
    addF("CURRENT_COLOR", GL_CURRENT_BIT, GL_CURRENT_COLOR, 4);
    addF("CURRENT_SECONDARY_COLOR", GL_CURRENT_BIT, GL_CURRENT_SECONDARY_COLOR, 4);
    addF("CURRENT_NORMAL", GL_CURRENT_BIT, GL_CURRENT_NORMAL, 3);
    addF("CURRENT_TEXTURE_COORDS", GL_CURRENT_BIT, GL_CURRENT_TEXTURE_COORDS, 4);
    addI("EDGE_FLAG", GL_CURRENT_BIT, GL_EDGE_FLAG, 1);  // Table 6.5: current group
    addI("MATRIX_MODE", GL_TRANSFORM_BIT, GL_MATRIX_MODE, 1);
    addF("MODELVIEW_MATRIX", 0, GL_MODELVIEW_MATRIX, 16);
    addF("PROJECTION_MATRIX", 0, GL_PROJECTION_MATRIX, 16);
    addF("TEXTURE_MATRIX", 0, GL_TEXTURE_MATRIX, 16);
    addI("MODELVIEW_STACK_DEPTH", 0, GL_MODELVIEW_STACK_DEPTH, 1);
    addI("PROJECTION_STACK_DEPTH", 0, GL_PROJECTION_STACK_DEPTH, 1);
    addI("TEXTURE_STACK_DEPTH", 0, GL_TEXTURE_STACK_DEPTH, 1);
    addI("VIEWPORT", GL_VIEWPORT_BIT, GL_VIEWPORT, 4);
    addF("DEPTH_RANGE", GL_VIEWPORT_BIT, GL_DEPTH_RANGE, 2);
    addI("ATTRIB_STACK_DEPTH", 0, GL_ATTRIB_STACK_DEPTH, 1);
    return s;
}

// "GL_INVALID_ENUM" etc., for readable error assertions.
inline std::string errorName(GLenum e) {
    switch (e) {
        case GL_NO_ERROR: return "GL_NO_ERROR";
        case GL_INVALID_ENUM: return "GL_INVALID_ENUM";
        case GL_INVALID_VALUE: return "GL_INVALID_VALUE";
        case GL_INVALID_OPERATION: return "GL_INVALID_OPERATION";
        case GL_STACK_OVERFLOW: return "GL_STACK_OVERFLOW";
        case GL_STACK_UNDERFLOW: return "GL_STACK_UNDERFLOW";
        case GL_OUT_OF_MEMORY: return "GL_OUT_OF_MEMORY";
        default: {
            std::ostringstream os;
            os << "0x" << std::hex << e;
            return os.str();
        }
    }
}

// --- A distinctive state, for tests that must see "changed nothing" against non-default values.

inline void loadMatrix(GLenum mode, const std::array<GLfloat, 16>& m) {
    glMatrixMode(mode);
    glLoadMatrixf(m.data());
}

// Sets every variable the snapshot covers to a value that depends on variant (1 or 2); the two
// variants differ from each other in every field, and variant 1 differs from the initial state
// almost everywhere. Variant 2 pushes each matrix stack once (so call it at most once per
// context) and enables COLOR_MATERIAL on (BACK, EMISSION); variant 1 leaves tracking disabled.
// Raises no error when called outside glBegin/glEnd.
inline void applyDistinctState(int variant) {
    const float k = static_cast<float>(variant);
    const bool second = variant % 2 == 0;

    const std::array<GLfloat, 16> projection{1.5f * k, 0, 0, 0, 0, 2.0f * k, 0, 0, 0.1f * k, 0.2f, -1.2f, -1, 0, 0, -2.0f * k, 0};
    const std::array<GLfloat, 16> texture{1, 0.25f * k, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0.5f * k, 0.125f, 0, 1};
    // A rotation about z by 90° (first variant) or a scale (second), plus a translation.
    const std::array<GLfloat, 16> modelview =
        second ? std::array<GLfloat, 16>{2, 0, 0, 0, 0, 3, 0, 0, 0, 0, 0.5f, 0, -1, 4, -6, 1}
               : std::array<GLfloat, 16>{0, 1, 0, 0, -1, 0, 0, 0, 0, 0, 1, 0, 1, 2, 3, 1};
    for (GLenum mode : {GLenum{GL_PROJECTION}, GLenum{GL_TEXTURE}, GLenum{GL_MODELVIEW}}) {
        glMatrixMode(mode);
        if (second) glPushMatrix();
    }
    loadMatrix(GL_PROJECTION, projection);
    loadMatrix(GL_TEXTURE, texture);
    loadMatrix(GL_MODELVIEW, modelview);

    for (int i = 0; i < kMaxLights; ++i) {
        const GLenum light = static_cast<GLenum>(GL_LIGHT0 + i);
        const float f = static_cast<float>(i) + 1.0f;
        const GLfloat ambient[4] = {0.01f * f * k, 0.02f * k, 0.03f, 0.5f + 0.1f * k};
        const GLfloat diffuse[4] = {0.1f * k, 0.05f * f, 0.2f * k, 0.25f * k};
        const GLfloat specular[4] = {0.3f * k, 0.01f * f * k, 0.7f, 0.125f * k};
        const GLfloat position[4] = {f, -k, 2.0f * k, second ? 1.0f : 0.0f};
        const GLfloat direction[3] = {0.5f * k, -f, -1.0f - k};
        glLightfv(light, GL_AMBIENT, ambient);
        glLightfv(light, GL_DIFFUSE, diffuse);
        glLightfv(light, GL_SPECULAR, specular);
        glLightfv(light, GL_POSITION, position);
        glLightfv(light, GL_SPOT_DIRECTION, direction);
        glLightf(light, GL_SPOT_EXPONENT, 3.0f * k + f);
        glLightf(light, GL_SPOT_CUTOFF, 10.0f * k + f);
        glLightf(light, GL_CONSTANT_ATTENUATION, 1.0f + 0.5f * k);
        glLightf(light, GL_LINEAR_ATTENUATION, 0.1f * k * f);
        glLightf(light, GL_QUADRATIC_ATTENUATION, 0.01f * k + 0.001f * f);
        if ((i % 2 == 0) != second)
            glEnable(light);
        else
            glDisable(light);
    }
    for (GLenum face : {GLenum{GL_FRONT}, GLenum{GL_BACK}}) {
        const float b = face == GL_BACK ? 0.5f : 0.0f;
        const GLfloat ambient[4] = {0.11f * k, 0.12f + b, 0.13f * k, 0.9f - 0.1f * k};
        const GLfloat diffuse[4] = {0.21f * k, 0.22f, 0.23f + b, 0.6f + 0.1f * k};
        const GLfloat specular[4] = {0.31f + b, 0.32f * k, 0.33f, 0.4f * k};
        const GLfloat emission[4] = {0.041f * k, 0.042f + b, 0.043f * k, 0.3f * k};
        const GLfloat indexes[3] = {1.0f * k, 2.0f * k + b, 3.0f * k};
        glMaterialfv(face, GL_AMBIENT, ambient);
        glMaterialfv(face, GL_DIFFUSE, diffuse);
        glMaterialfv(face, GL_SPECULAR, specular);
        glMaterialfv(face, GL_EMISSION, emission);
        glMaterialf(face, GL_SHININESS, 20.0f * k + b);
        glMaterialfv(face, GL_COLOR_INDEXES, indexes);
    }
    const GLfloat modelAmbient[4] = {0.05f * k, 0.06f, 0.07f * k, 0.8f + 0.05f * k};
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, modelAmbient);
    glLightModeli(GL_LIGHT_MODEL_LOCAL_VIEWER, second ? GL_FALSE : GL_TRUE);
    glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, second ? GL_FALSE : GL_TRUE);
    glLightModeli(GL_LIGHT_MODEL_COLOR_CONTROL, second ? GL_SINGLE_COLOR : GL_SEPARATE_SPECULAR_COLOR);
    glShadeModel(second ? GL_SMOOTH : GL_FLAT);
    glFrontFace(second ? GL_CCW : GL_CW);

    auto setCap = [](GLenum cap, bool on) { on ? glEnable(cap) : glDisable(cap); };
    setCap(GL_LIGHTING, !second);
    setCap(GL_NORMALIZE, !second);
    setCap(GL_RESCALE_NORMAL, second);
    setCap(GL_COLOR_SUM, !second);
    setCap(GL_DEPTH_TEST, !second);
    setCap(GL_CULL_FACE, second);
    setCap(GL_BLEND, !second);
    setCap(GL_DITHER, second);
    setCap(GL_FOG, !second);
    setCap(GL_TEXTURE_2D, second);

    glViewport(variant, 2 * variant, 30 + variant, 40 - variant);
    glDepthRange(0.125 * variant, 1.0 - 0.125 * variant);

    glColor4f(0.6f / k, 0.1f * k, 0.35f * k, 0.75f / k);
    glSecondaryColor3f(0.2f * k, 0.3f / k, 0.05f * k);
    glNormal3f(0.25f * k, -0.5f, 2.0f / k);
    glTexCoord4f(0.5f * k, 0.25f / k, 2.0f * k, 1.0f / k);
    glEdgeFlag(second ? GL_TRUE : GL_FALSE);

    glColorMaterial(second ? GL_BACK : GL_FRONT, second ? GL_EMISSION : GL_SPECULAR);
    setCap(GL_COLOR_MATERIAL, second);

    glMatrixMode(second ? GL_PROJECTION : GL_TEXTURE);
}

}  // namespace glshim::test::snapshot
