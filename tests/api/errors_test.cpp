// Every GL error of spec notes §5.2-5.4 and the spec notes §10 error rules: exact code, no state change, outputs untouched (GL 2.1 §2.5).
#include <GL/gl.h>
#include <GL/glext.h>
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <functional>
#include <limits>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "common/context_fixture.hpp"
#include "state_snapshot.hpp"

namespace glshim::test {
namespace {

using snapshot::captureState;
using snapshot::errorName;
using snapshot::kBufferSize;
using snapshot::kLightModelPnames;
using snapshot::kLightPnames;
using snapshot::kMaterialQueryPnames;
using snapshot::kMaterialSetPnames;
using snapshot::kSentinelB;
using snapshot::kSentinelD;
using snapshot::kSentinelF;
using snapshot::kSentinelI;
using snapshot::PnameInfo;
using snapshot::sameState;
using snapshot::StateSnapshot;

constexpr float kInf = std::numeric_limits<float>::infinity();
constexpr float kNaN = std::numeric_limits<float>::quiet_NaN();
constexpr float kDenorm = std::numeric_limits<float>::denorm_min();
constexpr double kIntMin = static_cast<double>(std::numeric_limits<GLint>::min());
constexpr double kIntMax = static_cast<double>(std::numeric_limits<GLint>::max());

using Outputs = ::testing::AssertionResult;
using Call = std::function<Outputs()>;

struct ErrorCase {
    ErrorCase(std::string n, GLenum e, Call c, std::function<void()> s = nullptr, bool inside = false)
        : name(std::move(n)), expected(e), call(std::move(c)), setup(std::move(s)), insideBeginEnd(inside) {}
    std::string name;
    GLenum expected = GL_NO_ERROR;
    Call call;
    std::function<void()> setup;  // runs before the "before" snapshot
    bool insideBeginEnd = false;  // the call is issued between glBegin(GL_TRIANGLES) and glEnd
};

void PrintTo(const ErrorCase& c, std::ostream* os) { *os << c.name; }

// A named enum value used as a bad (or good) argument.
struct Named {
    GLenum value;
    const char* name;
};

// The four parameter forms of glLight, glLightModel and glMaterial.
enum class Form { kF, kI, kFv, kIv };
constexpr std::array<Form, 4> kAllForms{Form::kF, Form::kI, Form::kFv, Form::kIv};
constexpr std::array<Form, 2> kVectorForms{Form::kFv, Form::kIv};
constexpr std::array<Form, 2> kScalarForms{Form::kF, Form::kI};
constexpr std::array<Form, 2> kFloatForms{Form::kF, Form::kFv};
constexpr std::array<Form, 2> kIntForms{Form::kI, Form::kIv};

const char* formName(Form f) {
    switch (f) {
        case Form::kF: return "f";
        case Form::kI: return "i";
        case Form::kFv: return "fv";
        case Form::kIv: return "iv";
    }
    return "?";
}

// A value as an identifier fragment: -1 -> Minus1, 90.0001 -> 90p0001, inf -> PlusInf.
std::string valueName(double v) {
    if (std::isnan(v)) return "NaN";
    if (std::isinf(v)) return v > 0 ? "PlusInf" : "MinusInf";
    if (v == kIntMin) return "IntMin";
    if (v == kIntMax) return "IntMax";
    if (v != 0 && std::fabs(v) < 1e-30) return v < 0 ? "MinusDenorm" : "Denorm";
    std::ostringstream os;
    os.precision(9);
    os << v;
    std::string out;
    for (char c : os.str()) {
        if (c == '-')
            out += "Minus";
        else if (c == '.')
            out += 'p';
        else if (c == '+')
            out += "";
        else
            out += c;
    }
    if (std::signbit(v) && v == 0) out = "MinusZero";
    return out;
}

Outputs noOutputs() { return ::testing::AssertionSuccess(); }

template <typename T>
Outputs untouched(const std::array<T, kBufferSize>& buf, T sentinel) {
    for (int i = 0; i < kBufferSize; ++i)
        if (!(buf[i] == sentinel))
            return ::testing::AssertionFailure() << "output array element " << i << " was written by a failing getter";
    return ::testing::AssertionSuccess();
}

// x as a GLint for the integer forms (callers only pass representable values there).
GLint toInt(double x) { return x >= kIntMin && x <= kIntMax ? static_cast<GLint>(x) : 0; }

// Calls glLight{f,i,fv,iv}(light, pname, x); vector forms pass 4 copies of x. ptrNull passes NULL.
void callLight(Form form, GLenum light, GLenum pname, double x, bool ptrNull = false) {
    const GLfloat fv[4] = {static_cast<GLfloat>(x), static_cast<GLfloat>(x), static_cast<GLfloat>(x),
                           static_cast<GLfloat>(x)};
    const GLint i = toInt(x);
    const GLint iv[4] = {i, i, i, i};
    switch (form) {
        case Form::kF: glLightf(light, pname, fv[0]); break;
        case Form::kI: glLighti(light, pname, i); break;
        case Form::kFv: glLightfv(light, pname, ptrNull ? nullptr : fv); break;
        case Form::kIv: glLightiv(light, pname, ptrNull ? nullptr : iv); break;
    }
}

void callMaterial(Form form, GLenum face, GLenum pname, double x, bool ptrNull = false) {
    const GLfloat fv[4] = {static_cast<GLfloat>(x), static_cast<GLfloat>(x), static_cast<GLfloat>(x),
                           static_cast<GLfloat>(x)};
    const GLint i = toInt(x);
    const GLint iv[4] = {i, i, i, i};
    switch (form) {
        case Form::kF: glMaterialf(face, pname, fv[0]); break;
        case Form::kI: glMateriali(face, pname, i); break;
        case Form::kFv: glMaterialfv(face, pname, ptrNull ? nullptr : fv); break;
        case Form::kIv: glMaterialiv(face, pname, ptrNull ? nullptr : iv); break;
    }
}

void callLightModel(Form form, GLenum pname, double x, bool ptrNull = false) {
    const GLfloat fv[4] = {static_cast<GLfloat>(x), static_cast<GLfloat>(x), static_cast<GLfloat>(x),
                           static_cast<GLfloat>(x)};
    const GLint i = toInt(x);
    const GLint iv[4] = {i, i, i, i};
    switch (form) {
        case Form::kF: glLightModelf(pname, fv[0]); break;
        case Form::kI: glLightModeli(pname, i); break;
        case Form::kFv: glLightModelfv(pname, ptrNull ? nullptr : fv); break;
        case Form::kIv: glLightModeliv(pname, ptrNull ? nullptr : iv); break;
    }
}

bool isVectorLightPname(GLenum p) { return p == GL_AMBIENT || p == GL_DIFFUSE || p == GL_SPECULAR || p == GL_POSITION || p == GL_SPOT_DIRECTION; }

const char* lightName(GLenum light) {
    static const std::array<const char*, 8> kNames{"LIGHT0", "LIGHT1", "LIGHT2", "LIGHT3",
                                                   "LIGHT4", "LIGHT5", "LIGHT6", "LIGHT7"};
    return kNames[light - GL_LIGHT0];
}

const char* faceName(GLenum f) { return f == GL_FRONT ? "FRONT" : f == GL_BACK ? "BACK" : "FRONT_AND_BACK"; }

constexpr std::array<GLenum, 3> kSetFaces{GL_FRONT, GL_BACK, GL_FRONT_AND_BACK};

// Values outside a parameter's range (spec notes §5.3), and the forms that can express them.
struct BadValue {
    double value;
    bool floatForms;
    bool intForms;
};

const std::vector<BadValue>& badExponentValues() {  // SPOT_EXPONENT and SHININESS: [0, 128]
    static const std::vector<BadValue> v{
        {-1.0, true, true},       {-0.5, true, false},  {-kDenorm, true, false},
        {std::nextafter(128.0f, kInf), true, false},    {128.5, true, false},
        {129.0, true, true},      {1e30, true, false},  {kInf, true, false},
        {-kInf, true, false},     {kIntMin, false, true}, {kIntMax, false, true},
    };
    return v;
}

const std::vector<BadValue>& badCutoffValues() {  // SPOT_CUTOFF: [0, 90] or exactly 180
    static const std::vector<BadValue> v{
        {-1.0, true, true},         {-0.5, true, false},
        {-kDenorm, true, false},    {std::nextafter(90.0f, kInf), true, false},
        {90.0001, true, false},     {91.0, true, true},
        {179.0, true, true},        {std::nextafter(180.0f, 0.0f), true, false},
        {std::nextafter(180.0f, kInf), true, false},  {181.0, true, true},
        {kInf, true, false},        {-kInf, true, false},
        {kIntMin, false, true},     {kIntMax, false, true},
    };
    return v;
}

const std::vector<BadValue>& badAttenuationValues() {  // attenuations: >= 0
    static const std::vector<BadValue> v{
        {-1.0, true, true},     {-kDenorm, true, false},
        {-kInf, true, false},   {-std::numeric_limits<float>::max(), true, false},
        {kIntMin, false, true},
    };
    return v;
}

const std::vector<BadValue>& badValuesFor(GLenum pname) {
    if (pname == GL_SPOT_EXPONENT || pname == GL_SHININESS) return badExponentValues();
    if (pname == GL_SPOT_CUTOFF) return badCutoffValues();
    return badAttenuationValues();
}

// --- The tables ---------------------------------------------------------------------------

std::vector<ErrorCase> lightCases() {
    std::vector<ErrorCase> cases;
    const std::vector<Named> badLights{{GL_LIGHT0 + 8, "LIGHT8"},
                                       {GL_LIGHT0 + 31, "LIGHT31"},
                                       {GL_LIGHT0 - 1, "LIGHT0Minus1"},
                                       {0, "Zero"},
                                       {GL_FRONT, "FRONT"}};
    // spec notes §5.2: light not LIGHT0..LIGHT7 (value 1 is legal for every pname).
    for (const Named& l : badLights)
        for (const PnameInfo& p : kLightPnames)
            for (Form f : kAllForms) {
                if (isVectorLightPname(p.pname) && (f == Form::kF || f == Form::kI)) continue;
                cases.push_back({std::string("glLight") + formName(f) + "_" + l.name + "_" + p.name, GL_INVALID_ENUM,
                                 [=] {
                                     callLight(f, l.value, p.pname, 1.0);
                                     return noOutputs();
                                 }});
            }
    // spec notes §5.2: pname not one of the 10 light parameters.
    const std::vector<Named> badPnames{{GL_SHININESS, "SHININESS"},
                                       {GL_EMISSION, "EMISSION"},
                                       {GL_AMBIENT_AND_DIFFUSE, "AMBIENT_AND_DIFFUSE"},
                                       {GL_COLOR_INDEXES, "COLOR_INDEXES"},
                                       {0, "Zero"},
                                       {GL_QUADRATIC_ATTENUATION + 1, "QUADRATIC_ATTENUATIONPlus1"},
                                       {GL_AMBIENT - 1, "AMBIENTMinus1"},
                                       {GL_LIGHT_MODEL_AMBIENT, "LIGHT_MODEL_AMBIENT"}};
    for (const Named& p : badPnames)
        for (Form f : kAllForms)
            cases.push_back({std::string("glLight") + formName(f) + "_LIGHT1_" + p.name, GL_INVALID_ENUM, [=] {
                                 callLight(f, GL_LIGHT1, p.value, 1.0);
                                 return noOutputs();
                             }});
    // spec notes §5.2 / §10: the scalar forms with a multi-valued pname.
    for (GLenum light : {GLenum{GL_LIGHT0}, GLenum{GL_LIGHT7}})
        for (const PnameInfo& p : kLightPnames) {
            if (!isVectorLightPname(p.pname)) continue;
            for (Form f : kScalarForms)
                cases.push_back({std::string("Rule10_ScalarFormVectorPname_glLight") + formName(f) + "_" +
                                     lightName(light) + "_" + p.name,
                                 GL_INVALID_ENUM, [=] {
                                     callLight(f, light, p.pname, 0.5);
                                     return noOutputs();
                                 }});
        }
    // spec notes §10: NULL to a v-form.
    for (GLenum light : {GLenum{GL_LIGHT0}, GLenum{GL_LIGHT5}})
        for (const PnameInfo& p : kLightPnames)
            for (Form f : kVectorForms)
                cases.push_back({std::string("Rule10_Null_glLight") + formName(f) + "_" + lightName(light) + "_" + p.name,
                                 GL_INVALID_VALUE, [=] {
                                     callLight(f, light, p.pname, 0.0, true);
                                     return noOutputs();
                                 }});
    // spec notes §5.3: out-of-range values of the ranged parameters.
    for (const PnameInfo& p : kLightPnames) {
        if (isVectorLightPname(p.pname)) continue;
        for (const BadValue& b : badValuesFor(p.pname))
            for (Form f : kAllForms) {
                const bool isFloat = f == Form::kF || f == Form::kFv;
                if (isFloat ? !b.floatForms : !b.intForms) continue;
                cases.push_back({std::string("glLight") + formName(f) + "_LIGHT2_" + p.name + "_" + valueName(b.value),
                                 GL_INVALID_VALUE, [=] {
                                     callLight(f, GL_LIGHT2, p.pname, b.value);
                                     return noOutputs();
                                 }});
            }
    }
    return cases;
}

std::vector<ErrorCase> lightModelCases() {
    std::vector<ErrorCase> cases;
    const std::vector<Named> badPnames{{GL_AMBIENT, "AMBIENT"},       {0, "Zero"},
                                       {GL_LIGHTING, "LIGHTING"},     {GL_SHADE_MODEL, "SHADE_MODEL"},
                                       {GL_LIGHT_MODEL_COLOR_CONTROL - 1, "COLOR_CONTROLMinus1"},
                                       {GL_SINGLE_COLOR, "SINGLE_COLOR"}};
    for (const Named& p : badPnames)
        for (Form f : kAllForms)
            cases.push_back({std::string("glLightModel") + formName(f) + "_" + p.name, GL_INVALID_ENUM, [=] {
                                 callLightModel(f, p.value, 0.0);
                                 return noOutputs();
                             }});
    for (Form f : kScalarForms)
        cases.push_back({std::string("Rule10_ScalarFormVectorPname_glLightModel") + formName(f) + "_LIGHT_MODEL_AMBIENT",
                         GL_INVALID_ENUM, [=] {
                             callLightModel(f, GL_LIGHT_MODEL_AMBIENT, 0.5);
                             return noOutputs();
                         }});
    struct BadControl {
        double value;
        const char* name;
        bool intForms;
    };
    const std::vector<BadControl> badControls{
        {0.0, "Zero", true},
        {GL_FLAT, "FLAT", true},
        {GL_SMOOTH, "SMOOTH", true},
        {GL_LIGHT_MODEL_COLOR_CONTROL, "COLOR_CONTROL", true},
        {GL_SEPARATE_SPECULAR_COLOR + 1, "SEPARATE_SPECULAR_COLORPlus1", true},
        {-1.0, "Minus1", true},
        {GL_SEPARATE_SPECULAR_COLOR + 0.5, "SEPARATE_SPECULAR_COLORPlusHalf", false},
        {GL_SINGLE_COLOR - 0.5, "SINGLE_COLORMinusHalf", false},
        {kNaN, "NaN", false},
    };
    for (const BadControl& b : badControls)
        for (Form f : kAllForms) {
            const bool isFloat = f == Form::kF || f == Form::kFv;
            if (!isFloat && !b.intForms) continue;
            cases.push_back({std::string("glLightModel") + formName(f) + "_COLOR_CONTROL_" + b.name, GL_INVALID_ENUM, [=] {
                                 callLightModel(f, GL_LIGHT_MODEL_COLOR_CONTROL, b.value);
                                 return noOutputs();
                             }});
        }
    for (const PnameInfo& p : kLightModelPnames)
        for (Form f : kVectorForms)
            cases.push_back({std::string("Rule10_Null_glLightModel") + formName(f) + "_" + p.name, GL_INVALID_VALUE, [=] {
                                 callLightModel(f, p.pname, 0.0, true);
                                 return noOutputs();
                             }});
    return cases;
}

std::vector<ErrorCase> materialCases() {
    std::vector<ErrorCase> cases;
    const std::vector<Named> badFaces{{GL_FRONT_LEFT, "FRONT_LEFT"}, {GL_LEFT, "LEFT"}, {0, "Zero"}, {GL_LIGHT0, "LIGHT0"}};
    for (const Named& face : badFaces)
        for (const PnameInfo& p : kMaterialSetPnames)
            for (Form f : kAllForms) {
                if (p.pname != GL_SHININESS && (f == Form::kF || f == Form::kI)) continue;
                cases.push_back({std::string("glMaterial") + formName(f) + "_" + face.name + "_" + p.name, GL_INVALID_ENUM,
                                 [=] {
                                     callMaterial(f, face.value, p.pname, 1.0);
                                     return noOutputs();
                                 }});
            }
    const std::vector<Named> badPnames{{GL_POSITION, "POSITION"},
                                       {GL_SPOT_EXPONENT, "SPOT_EXPONENT"},
                                       {0, "Zero"},
                                       {GL_COLOR_INDEXES + 1, "COLOR_INDEXESPlus1"},
                                       {GL_EMISSION - 1, "EMISSIONMinus1"},
                                       {GL_LIGHT_MODEL_AMBIENT, "LIGHT_MODEL_AMBIENT"}};
    for (const Named& p : badPnames)
        for (Form f : kAllForms)
            cases.push_back({std::string("glMaterial") + formName(f) + "_FRONT_AND_BACK_" + p.name, GL_INVALID_ENUM, [=] {
                                 callMaterial(f, GL_FRONT_AND_BACK, p.value, 1.0);
                                 return noOutputs();
                             }});
    for (GLenum face : kSetFaces)
        for (const PnameInfo& p : kMaterialSetPnames) {
            if (p.pname == GL_SHININESS) continue;
            for (Form f : kScalarForms)
                cases.push_back({std::string("Rule10_ScalarFormVectorPname_glMaterial") + formName(f) + "_" + faceName(face) +
                                     "_" + p.name,
                                 GL_INVALID_ENUM, [=] {
                                     callMaterial(f, face, p.pname, 0.5);
                                     return noOutputs();
                                 }});
        }
    for (GLenum face : kSetFaces)
        for (const PnameInfo& p : kMaterialSetPnames)
            for (Form f : kVectorForms)
                cases.push_back({std::string("Rule10_Null_glMaterial") + formName(f) + "_" + faceName(face) + "_" + p.name,
                                 GL_INVALID_VALUE, [=] {
                                     callMaterial(f, face, p.pname, 0.0, true);
                                     return noOutputs();
                                 }});
    for (GLenum face : kSetFaces)
        for (const BadValue& b : badValuesFor(GL_SHININESS))
            for (Form f : kAllForms) {
                const bool isFloat = f == Form::kF || f == Form::kFv;
                if (isFloat ? !b.floatForms : !b.intForms) continue;
                cases.push_back({std::string("glMaterial") + formName(f) + "_" + faceName(face) + "_SHININESS_" +
                                     valueName(b.value),
                                 GL_INVALID_VALUE, [=] {
                                     callMaterial(f, face, GL_SHININESS, b.value);
                                     return noOutputs();
                                 }});
            }
    // glMaterial is legal between Begin and End (spec notes §5.4), so its own errors are still
    // reported there.
    auto inside = [&](std::string name, GLenum expected, Call call) {
        cases.push_back({"InsideBeginEnd_" + name, expected, std::move(call), nullptr, true});
    };
    inside("glMaterialfv_FRONT_AMBIENT_Null", GL_INVALID_VALUE, [] {
        callMaterial(Form::kFv, GL_FRONT, GL_AMBIENT, 0.0, true);
        return noOutputs();
    });
    inside("glMaterialf_BACK_SHININESS_Minus1", GL_INVALID_VALUE, [] {
        callMaterial(Form::kF, GL_BACK, GL_SHININESS, -1.0);
        return noOutputs();
    });
    inside("glMaterialiv_FRONT_AND_BACK_SHININESS_129", GL_INVALID_VALUE, [] {
        callMaterial(Form::kIv, GL_FRONT_AND_BACK, GL_SHININESS, 129.0);
        return noOutputs();
    });
    inside("glMaterialfv_FRONT_LEFT_DIFFUSE", GL_INVALID_ENUM, [] {
        callMaterial(Form::kFv, GL_FRONT_LEFT, GL_DIFFUSE, 0.5);
        return noOutputs();
    });
    inside("glMaterialf_FRONT_AMBIENT", GL_INVALID_ENUM, [] {
        callMaterial(Form::kF, GL_FRONT, GL_AMBIENT, 0.5);
        return noOutputs();
    });
    inside("glMaterialfv_FRONT_POSITION", GL_INVALID_ENUM, [] {
        callMaterial(Form::kFv, GL_FRONT, GL_POSITION, 0.5);
        return noOutputs();
    });
    return cases;
}

std::vector<ErrorCase> colorMaterialCases() {
    std::vector<ErrorCase> cases;
    const std::vector<Named> badFaces{{GL_FRONT_LEFT, "FRONT_LEFT"}, {GL_LEFT, "LEFT"}, {0, "Zero"}, {GL_AMBIENT, "AMBIENT"}};
    const std::vector<Named> badModes{{GL_SHININESS, "SHININESS"},   {GL_COLOR_INDEXES, "COLOR_INDEXES"},
                                      {GL_POSITION, "POSITION"},     {0, "Zero"},
                                      {GL_FRONT, "FRONT"},           {GL_COLOR_INDEXES + 1, "COLOR_INDEXESPlus1"}};
    // Tracking disabled (the fixture's state) and enabled: a failing call must not retarget or copy.
    for (bool tracking : {false, true}) {
        const std::string prefix = tracking ? "glColorMaterial_Tracking_" : "glColorMaterial_";
        std::function<void()> setup = tracking ? std::function<void()>([] { glEnable(GL_COLOR_MATERIAL); }) : nullptr;
        for (const Named& face : badFaces)
            cases.push_back({prefix + face.name + "_DIFFUSE", GL_INVALID_ENUM,
                             [=] {
                                 glColorMaterial(face.value, GL_DIFFUSE);
                                 return noOutputs();
                             },
                             setup});
        for (GLenum face : kSetFaces)
            for (const Named& mode : badModes)
                cases.push_back({prefix + faceName(face) + "_" + mode.name, GL_INVALID_ENUM,
                                 [=] {
                                     glColorMaterial(face, mode.value);
                                     return noOutputs();
                                 },
                                 setup});
        cases.push_back({prefix + "FRONT_LEFT_SHININESS", GL_INVALID_ENUM,
                         [] {
                             glColorMaterial(GL_FRONT_LEFT, GL_SHININESS);
                             return noOutputs();
                         },
                         setup});
    }
    return cases;
}

// glGetLight{f,i}v / glGetMaterial{f,i}v into a sentinel-filled buffer (or NULL).
template <typename T>
Outputs getInto(T sentinel, const std::function<void(T*)>& get, bool ptrNull) {
    if (ptrNull) {
        get(nullptr);
        return noOutputs();
    }
    std::array<T, kBufferSize> buf;
    buf.fill(sentinel);
    get(buf.data());
    return untouched(buf, sentinel);
}

Call getLightCall(bool isFloat, GLenum light, GLenum pname, bool ptrNull = false) {
    if (isFloat)
        return [=] { return getInto<GLfloat>(kSentinelF, [=](GLfloat* p) { glGetLightfv(light, pname, p); }, ptrNull); };
    return [=] { return getInto<GLint>(kSentinelI, [=](GLint* p) { glGetLightiv(light, pname, p); }, ptrNull); };
}

Call getMaterialCall(bool isFloat, GLenum face, GLenum pname, bool ptrNull = false) {
    if (isFloat)
        return [=] { return getInto<GLfloat>(kSentinelF, [=](GLfloat* p) { glGetMaterialfv(face, pname, p); }, ptrNull); };
    return [=] { return getInto<GLint>(kSentinelI, [=](GLint* p) { glGetMaterialiv(face, pname, p); }, ptrNull); };
}

std::vector<ErrorCase> getterCases() {
    std::vector<ErrorCase> cases;
    const std::vector<Named> badLights{{GL_LIGHT0 + 8, "LIGHT8"}, {GL_LIGHT0 - 1, "LIGHT0Minus1"}, {0, "Zero"}};
    for (bool isFloat : {true, false}) {
        const std::string getLight = isFloat ? "glGetLightfv_" : "glGetLightiv_";
        const std::string getMaterial = isFloat ? "glGetMaterialfv_" : "glGetMaterialiv_";
        for (const Named& l : badLights)
            for (const PnameInfo& p : kLightPnames)
                cases.push_back({getLight + l.name + "_" + p.name, GL_INVALID_ENUM, getLightCall(isFloat, l.value, p.pname)});
        for (const Named& p : std::vector<Named>{{GL_SHININESS, "SHININESS"},
                                                 {GL_EMISSION, "EMISSION"},
                                                 {0, "Zero"},
                                                 {GL_QUADRATIC_ATTENUATION + 1, "QUADRATIC_ATTENUATIONPlus1"},
                                                 {GL_AMBIENT_AND_DIFFUSE, "AMBIENT_AND_DIFFUSE"}})
            cases.push_back({getLight + "LIGHT3_" + p.name, GL_INVALID_ENUM, getLightCall(isFloat, GL_LIGHT3, p.value)});
        for (const PnameInfo& p : kLightPnames)
            cases.push_back({"Rule10_Null_" + getLight + "LIGHT0_" + p.name, GL_INVALID_VALUE,
                             getLightCall(isFloat, GL_LIGHT0, p.pname, true)});

        for (const Named& face : std::vector<Named>{
                 {GL_FRONT_AND_BACK, "FRONT_AND_BACK"}, {0, "Zero"}, {GL_FRONT_LEFT, "FRONT_LEFT"}, {GL_LIGHT0, "LIGHT0"}})
            for (const PnameInfo& p : kMaterialQueryPnames)
                cases.push_back(
                    {getMaterial + face.name + "_" + p.name, GL_INVALID_ENUM, getMaterialCall(isFloat, face.value, p.pname)});
        for (GLenum face : {GLenum{GL_FRONT}, GLenum{GL_BACK}}) {
            for (const Named& p : std::vector<Named>{{GL_AMBIENT_AND_DIFFUSE, "AMBIENT_AND_DIFFUSE"},
                                                     {GL_POSITION, "POSITION"},
                                                     {0, "Zero"},
                                                     {GL_COLOR_INDEXES + 1, "COLOR_INDEXESPlus1"},
                                                     {GL_SPOT_EXPONENT, "SPOT_EXPONENT"}})
                cases.push_back({getMaterial + faceName(face) + "_" + p.name, GL_INVALID_ENUM,
                                 getMaterialCall(isFloat, face, p.value)});
            for (const PnameInfo& p : kMaterialQueryPnames)
                cases.push_back({"Rule10_Null_" + getMaterial + faceName(face) + "_" + p.name, GL_INVALID_VALUE,
                                 getMaterialCall(isFloat, face, p.pname, true)});
        }
    }
    // The general getters: NULL -> INVALID_VALUE, a pname that is no state -> INVALID_ENUM.
    const std::vector<Named> goodPnames{{GL_CURRENT_COLOR, "CURRENT_COLOR"},
                                        {GL_LIGHT_MODEL_AMBIENT, "LIGHT_MODEL_AMBIENT"},
                                        {GL_MODELVIEW_MATRIX, "MODELVIEW_MATRIX"}};
    const std::vector<Named> badPnames{{GL_AMBIENT, "AMBIENT"}, {GL_SPOT_EXPONENT, "SPOT_EXPONENT"}, {GL_EMISSION, "EMISSION"}};
    for (int which = 0; which < 4; ++which) {
        static const std::array<const char*, 4> kNames{"glGetBooleanv_", "glGetIntegerv_", "glGetFloatv_", "glGetDoublev_"};
        auto call = [which](GLenum pname, bool ptrNull) -> Call {
            switch (which) {
                case 0:
                    return [=] { return getInto<GLboolean>(kSentinelB, [=](GLboolean* p) { glGetBooleanv(pname, p); }, ptrNull); };
                case 1: return [=] { return getInto<GLint>(kSentinelI, [=](GLint* p) { glGetIntegerv(pname, p); }, ptrNull); };
                case 2: return [=] { return getInto<GLfloat>(kSentinelF, [=](GLfloat* p) { glGetFloatv(pname, p); }, ptrNull); };
                default:
                    return [=] { return getInto<GLdouble>(kSentinelD, [=](GLdouble* p) { glGetDoublev(pname, p); }, ptrNull); };
            }
        };
        for (const Named& p : goodPnames)
            cases.push_back({std::string("Rule10_Null_") + kNames[which] + p.name, GL_INVALID_VALUE, call(p.value, true)});
        for (const Named& p : badPnames)
            cases.push_back({std::string(kNames[which]) + p.name, GL_INVALID_ENUM, call(p.value, false)});
    }
    return cases;
}

std::vector<ErrorCase> enumCommandCases() {
    std::vector<ErrorCase> cases;
    for (const Named& m : std::vector<Named>{{0, "Zero"},
                                             {GL_FLAT - 1, "FLATMinus1"},
                                             {GL_SMOOTH + 1, "SMOOTHPlus1"},
                                             {GL_CCW, "CCW"},
                                             {GL_FRONT, "FRONT"}})
        cases.push_back({std::string("glShadeModel_") + m.name, GL_INVALID_ENUM, [=] {
                             glShadeModel(m.value);
                             return noOutputs();
                         }});
    for (const Named& m : std::vector<Named>{
             {0, "Zero"}, {GL_CW - 1, "CWMinus1"}, {GL_CCW + 1, "CCWPlus1"}, {GL_FRONT, "FRONT"}, {GL_SMOOTH, "SMOOTH"}})
        cases.push_back({std::string("glFrontFace_") + m.name, GL_INVALID_ENUM, [=] {
                             glFrontFace(m.value);
                             return noOutputs();
                         }});
    const std::vector<Named> badCaps{{GL_LIGHT0 + 8, "LIGHT8"},
                                     {GL_LIGHT0 + 15, "LIGHT15"},
                                     {0, "Zero"},
                                     {GL_AMBIENT, "AMBIENT"},
                                     {GL_FRONT, "FRONT"},
                                     {GL_COLOR_MATERIAL_FACE, "COLOR_MATERIAL_FACE"},
                                     {GL_SHADE_MODEL, "SHADE_MODEL"},
                                     {GL_LIGHT_MODEL_TWO_SIDE, "LIGHT_MODEL_TWO_SIDE"}};
    for (const Named& c : badCaps) {
        cases.push_back({std::string("glEnable_") + c.name, GL_INVALID_ENUM, [=] {
                             glEnable(c.value);
                             return noOutputs();
                         }});
        cases.push_back({std::string("glDisable_") + c.name, GL_INVALID_ENUM, [=] {
                             glDisable(c.value);
                             return noOutputs();
                         }});
        cases.push_back({std::string("glIsEnabled_") + c.name, GL_INVALID_ENUM, [=]() -> Outputs {
                             if (glIsEnabled(c.value) != GL_FALSE)
                                 return ::testing::AssertionFailure() << "glIsEnabled returned non-FALSE";
                             return noOutputs();
                         }});
    }
    return cases;
}

// NULL to the v-form setters of the current values and matrices (spec notes §10).
std::vector<ErrorCase> nullSetterCases() {
    std::vector<ErrorCase> cases;
    auto add = [&](const char* name, std::function<void()> f, bool inside = false) {
        cases.push_back({std::string(inside ? "InsideBeginEnd_Rule10_Null_" : "Rule10_Null_") + name, GL_INVALID_VALUE,
                         [f] {
                             f();
                             return noOutputs();
                         },
                         nullptr, inside});
    };
    add("glColor3bv", [] { glColor3bv(nullptr); });
    add("glColor3sv", [] { glColor3sv(nullptr); });
    add("glColor3iv", [] { glColor3iv(nullptr); });
    add("glColor3fv", [] { glColor3fv(nullptr); });
    add("glColor3dv", [] { glColor3dv(nullptr); });
    add("glColor3ubv", [] { glColor3ubv(nullptr); });
    add("glColor3usv", [] { glColor3usv(nullptr); });
    add("glColor3uiv", [] { glColor3uiv(nullptr); });
    add("glColor4bv", [] { glColor4bv(nullptr); });
    add("glColor4sv", [] { glColor4sv(nullptr); });
    add("glColor4iv", [] { glColor4iv(nullptr); });
    add("glColor4fv", [] { glColor4fv(nullptr); });
    add("glColor4dv", [] { glColor4dv(nullptr); });
    add("glColor4ubv", [] { glColor4ubv(nullptr); });
    add("glColor4usv", [] { glColor4usv(nullptr); });
    add("glColor4uiv", [] { glColor4uiv(nullptr); });
    add("glSecondaryColor3bv", [] { glSecondaryColor3bv(nullptr); });
    add("glSecondaryColor3sv", [] { glSecondaryColor3sv(nullptr); });
    add("glSecondaryColor3iv", [] { glSecondaryColor3iv(nullptr); });
    add("glSecondaryColor3fv", [] { glSecondaryColor3fv(nullptr); });
    add("glSecondaryColor3dv", [] { glSecondaryColor3dv(nullptr); });
    add("glSecondaryColor3ubv", [] { glSecondaryColor3ubv(nullptr); });
    add("glSecondaryColor3usv", [] { glSecondaryColor3usv(nullptr); });
    add("glSecondaryColor3uiv", [] { glSecondaryColor3uiv(nullptr); });
    add("glNormal3bv", [] { glNormal3bv(nullptr); });
    add("glNormal3sv", [] { glNormal3sv(nullptr); });
    add("glNormal3iv", [] { glNormal3iv(nullptr); });
    add("glNormal3fv", [] { glNormal3fv(nullptr); });
    add("glNormal3dv", [] { glNormal3dv(nullptr); });
    add("glTexCoord2fv", [] { glTexCoord2fv(nullptr); });
    add("glTexCoord4fv", [] { glTexCoord4fv(nullptr); });
    add("glLoadMatrixf", [] { glLoadMatrixf(nullptr); });
    add("glLoadMatrixd", [] { glLoadMatrixd(nullptr); });
    add("glMultMatrixf", [] { glMultMatrixf(nullptr); });
    add("glMultMatrixd", [] { glMultMatrixd(nullptr); });
    // The current-value setters are legal between Begin and End, so NULL is still INVALID_VALUE there.
    add("glColor4fv", [] { glColor4fv(nullptr); }, true);
    add("glColor3ubv", [] { glColor3ubv(nullptr); }, true);
    add("glNormal3fv", [] { glNormal3fv(nullptr); }, true);
    add("glSecondaryColor3fv", [] { glSecondaryColor3fv(nullptr); }, true);
    add("glTexCoord2fv", [] { glTexCoord2fv(nullptr); }, true);
    return cases;
}

// Matrix stacks, projections and the viewport (the brief's decided semantics).
std::vector<ErrorCase> matrixCases() {
    std::vector<ErrorCase> cases;
    auto add = [&](std::string name, GLenum expected, std::function<void()> f, std::function<void()> setup = nullptr) {
        cases.push_back({std::move(name), expected,
                         [f] {
                             f();
                             return noOutputs();
                         },
                         std::move(setup)});
    };
    for (const Named& m : std::vector<Named>{{GL_COLOR, "COLOR"}, {0, "Zero"}, {GL_MODELVIEW - 1, "MODELVIEWMinus1"}, {GL_LIGHT0, "LIGHT0"}})
        add(std::string("glMatrixMode_") + m.name, GL_INVALID_ENUM, [=] { glMatrixMode(m.value); });
    struct StackInfo {
        GLenum mode;
        const char* name;
        int maxDepth;
    };
    for (const StackInfo& s : std::vector<StackInfo>{{GL_MODELVIEW, "MODELVIEW", 32}, {GL_PROJECTION, "PROJECTION", 32}, {GL_TEXTURE, "TEXTURE", 10}}) {
        add(std::string("glPushMatrix_") + s.name + "_AtMaxDepth", GL_STACK_OVERFLOW, [] { glPushMatrix(); }, [=] {
            glMatrixMode(s.mode);
            for (int i = 1; i < s.maxDepth; ++i) glPushMatrix();
        });
        add(std::string("glPopMatrix_") + s.name + "_AtDepth1", GL_STACK_UNDERFLOW, [] { glPopMatrix(); },
            [=] { glMatrixMode(s.mode); });
    }
    add("glFrustum_NearZero", GL_INVALID_VALUE, [] { glFrustum(-1, 1, -1, 1, 0, 10); });
    add("glFrustum_NearNegative", GL_INVALID_VALUE, [] { glFrustum(-1, 1, -1, 1, -1, 10); });
    add("glFrustum_FarZero", GL_INVALID_VALUE, [] { glFrustum(-1, 1, -1, 1, 1, 0); });
    add("glFrustum_FarNegative", GL_INVALID_VALUE, [] { glFrustum(-1, 1, -1, 1, 1, -10); });
    add("glFrustum_NearEqualsFar", GL_INVALID_VALUE, [] { glFrustum(-1, 1, -1, 1, 2, 2); });
    add("glFrustum_LeftEqualsRight", GL_INVALID_VALUE, [] { glFrustum(1, 1, -1, 1, 1, 10); });
    add("glFrustum_BottomEqualsTop", GL_INVALID_VALUE, [] { glFrustum(-1, 1, 2, 2, 1, 10); });
    add("glOrtho_LeftEqualsRight", GL_INVALID_VALUE, [] { glOrtho(3, 3, -1, 1, -1, 1); });
    add("glOrtho_BottomEqualsTop", GL_INVALID_VALUE, [] { glOrtho(-1, 1, 0, 0, -1, 1); });
    add("glOrtho_NearEqualsFar", GL_INVALID_VALUE, [] { glOrtho(-1, 1, -1, 1, 5, 5); });
    add("glViewport_NegativeWidth", GL_INVALID_VALUE, [] { glViewport(0, 0, -1, 10); });
    add("glViewport_NegativeHeight", GL_INVALID_VALUE, [] { glViewport(0, 0, 10, -1); });
    add("glViewport_NegativeBoth", GL_INVALID_VALUE, [] { glViewport(3, 4, -5, -6); });
    return cases;
}

// Several problems at once: Begin/End first, then enums (light, pname, scalar/vector), then
// NULL, then range (the brief's check order).
std::vector<ErrorCase> orderCases() {
    std::vector<ErrorCase> cases;
    auto add = [&](std::string name, GLenum expected, Call call, bool inside = false) {
        cases.push_back({"Order_" + std::move(name), expected, std::move(call), nullptr, inside});
    };
    auto setter = [](std::function<void()> f) -> Call {
        return [f] {
            f();
            return noOutputs();
        };
    };
    add("InsideBeginEnd_BadLightBadPname", GL_INVALID_OPERATION, setter([] { callLight(Form::kFv, GL_LIGHT0 + 8, GL_SHININESS, 1.0); }), true);
    add("InsideBeginEnd_BadLightNull", GL_INVALID_OPERATION, setter([] { callLight(Form::kFv, GL_LIGHT0 + 8, GL_AMBIENT, 0, true); }), true);
    add("InsideBeginEnd_LightNull", GL_INVALID_OPERATION, setter([] { callLight(Form::kFv, GL_LIGHT0, GL_AMBIENT, 0, true); }), true);
    add("InsideBeginEnd_LightRange", GL_INVALID_OPERATION, setter([] { callLight(Form::kF, GL_LIGHT0, GL_SPOT_EXPONENT, -1); }), true);
    add("InsideBeginEnd_LightScalarVectorPname", GL_INVALID_OPERATION, setter([] { callLight(Form::kF, GL_LIGHT0, GL_POSITION, 1); }), true);
    add("InsideBeginEnd_LightModelBadControl", GL_INVALID_OPERATION, setter([] { glLightModeli(GL_LIGHT_MODEL_COLOR_CONTROL, 0); }), true);
    add("InsideBeginEnd_LightModelNull", GL_INVALID_OPERATION, setter([] { glLightModelfv(GL_LIGHT_MODEL_AMBIENT, nullptr); }), true);
    add("InsideBeginEnd_ColorMaterialBadMode", GL_INVALID_OPERATION, setter([] { glColorMaterial(GL_FRONT, GL_SHININESS); }), true);
    add("InsideBeginEnd_EnableLight8", GL_INVALID_OPERATION, setter([] { glEnable(GL_LIGHT0 + 8); }), true);
    add("InsideBeginEnd_ShadeModelBad", GL_INVALID_OPERATION, setter([] { glShadeModel(0); }), true);
    add("InsideBeginEnd_FrontFaceBad", GL_INVALID_OPERATION, setter([] { glFrontFace(0); }), true);
    add("InsideBeginEnd_MatrixModeBad", GL_INVALID_OPERATION, setter([] { glMatrixMode(GL_COLOR); }), true);
    add("InsideBeginEnd_FrustumBad", GL_INVALID_OPERATION, setter([] { glFrustum(1, 1, 1, 1, 0, 0); }), true);
    add("InsideBeginEnd_ViewportNegative", GL_INVALID_OPERATION, setter([] { glViewport(0, 0, -1, -1); }), true);
    add("InsideBeginEnd_GetLightBadLight", GL_INVALID_OPERATION, getLightCall(true, GL_LIGHT0 + 8, GL_AMBIENT), true);
    add("InsideBeginEnd_GetLightNull", GL_INVALID_OPERATION, getLightCall(true, GL_LIGHT0, GL_AMBIENT, true), true);
    add("InsideBeginEnd_GetMaterialFrontAndBack", GL_INVALID_OPERATION, getMaterialCall(false, GL_FRONT_AND_BACK, GL_AMBIENT), true);
    add("InsideBeginEnd_GetMaterialNull", GL_INVALID_OPERATION, getMaterialCall(true, GL_FRONT, GL_AMBIENT, true), true);
    add("BadLightBeforeBadPname", GL_INVALID_ENUM, setter([] { callLight(Form::kF, GL_LIGHT0 + 8, GL_SHININESS, 1.0); }));
    add("BadLightBeforeNull", GL_INVALID_ENUM, setter([] { callLight(Form::kFv, GL_LIGHT0 + 8, GL_DIFFUSE, 0, true); }));
    add("BadLightBeforeRange", GL_INVALID_ENUM, setter([] { callLight(Form::kF, GL_LIGHT0 + 8, GL_SPOT_CUTOFF, 91); }));
    add("BadPnameBeforeNull", GL_INVALID_ENUM, setter([] { callLight(Form::kIv, GL_LIGHT0, GL_SHININESS, 0, true); }));
    add("BadPnameBeforeRange", GL_INVALID_ENUM, setter([] { callLight(Form::kF, GL_LIGHT0, GL_SHININESS, -1); }));
    add("ScalarVectorPnameBeforeValue", GL_INVALID_ENUM, setter([] { callLight(Form::kF, GL_LIGHT0, GL_AMBIENT, -1); }));
    add("MaterialBadFaceBeforeNull", GL_INVALID_ENUM, setter([] { callMaterial(Form::kFv, GL_FRONT_LEFT, GL_AMBIENT, 0, true); }));
    add("MaterialBadPnameBeforeNull", GL_INVALID_ENUM, setter([] { callMaterial(Form::kIv, GL_FRONT, GL_POSITION, 0, true); }));
    add("MaterialBadFaceBeforeRange", GL_INVALID_ENUM, setter([] { callMaterial(Form::kF, GL_FRONT_LEFT, GL_SHININESS, 200); }));
    add("MaterialScalarVectorPnameBeforeValue", GL_INVALID_ENUM, setter([] { callMaterial(Form::kI, GL_BACK, GL_DIFFUSE, -5); }));
    add("InsideBeginEnd_MaterialBadFaceBeforeNull", GL_INVALID_ENUM,
        setter([] { callMaterial(Form::kFv, GL_FRONT_LEFT, GL_AMBIENT, 0, true); }), true);
    add("InsideBeginEnd_MaterialNullIsValueError", GL_INVALID_VALUE,
        setter([] { callMaterial(Form::kFv, GL_FRONT, GL_SHININESS, 0, true); }), true);
    add("LightModelBadPnameBeforeNull", GL_INVALID_ENUM, setter([] { glLightModelfv(GL_AMBIENT, nullptr); }));
    add("LightModelScalarAmbientBeforeValue", GL_INVALID_ENUM, setter([] { glLightModelf(GL_LIGHT_MODEL_AMBIENT, -1.0f); }));
    add("GetLightBadLightBeforeNull", GL_INVALID_ENUM, getLightCall(true, GL_LIGHT0 + 8, GL_AMBIENT, true));
    add("GetLightBadPnameBeforeNull", GL_INVALID_ENUM, getLightCall(false, GL_LIGHT0, GL_EMISSION, true));
    add("GetMaterialFrontAndBackBeforeNull", GL_INVALID_ENUM, getMaterialCall(true, GL_FRONT_AND_BACK, GL_AMBIENT, true));
    add("GetMaterialAmbientAndDiffuseBeforeNull", GL_INVALID_ENUM, getMaterialCall(false, GL_FRONT, GL_AMBIENT_AND_DIFFUSE, true));
    add("ColorMaterialBadFaceAndMode", GL_INVALID_ENUM, setter([] { glColorMaterial(0, 0); }));
    return cases;
}

// --- The parameterised check ------------------------------------------------------------------

class ErrorsTest : public ContextTest {
protected:
    void SetUp() override {
        ContextTest::SetUp();
        snapshot::applyDistinctState(1);
        ASSERT_EQ(errorName(glGetError()), errorName(GL_NO_ERROR)) << "fixture state setup raised an error";
    }
};

class ErrorConditionTest : public ErrorsTest, public ::testing::WithParamInterface<ErrorCase> {};

TEST_P(ErrorConditionTest, RaisesExactErrorChangesNothingLeavesOutputs) {
    const ErrorCase& c = GetParam();
    if (c.setup) c.setup();
    ASSERT_EQ(errorName(glGetError()), errorName(GL_NO_ERROR)) << "case setup raised an error";
    const StateSnapshot before = captureState();
    ASSERT_EQ(errorName(glGetError()), errorName(GL_NO_ERROR)) << "snapshot queries raised an error";

    if (c.insideBeginEnd) glBegin(GL_TRIANGLES);
    const Outputs outputs = c.call();
    if (c.insideBeginEnd) glEnd();

    EXPECT_EQ(errorName(glGetError()), errorName(c.expected));
    EXPECT_EQ(errorName(glGetError()), errorName(GL_NO_ERROR)) << "the error was not cleared by reading it";
    EXPECT_TRUE(outputs);
    const StateSnapshot after = captureState();
    EXPECT_EQ(errorName(glGetError()), errorName(GL_NO_ERROR)) << "snapshot queries raised an error";
    EXPECT_TRUE(sameState(before, after));
}

std::string caseName(const ::testing::TestParamInfo<ErrorCase>& info) { return info.param.name; }

INSTANTIATE_TEST_SUITE_P(Light, ErrorConditionTest, ::testing::ValuesIn(lightCases()), caseName);
INSTANTIATE_TEST_SUITE_P(LightModel, ErrorConditionTest, ::testing::ValuesIn(lightModelCases()), caseName);
INSTANTIATE_TEST_SUITE_P(Material, ErrorConditionTest, ::testing::ValuesIn(materialCases()), caseName);
INSTANTIATE_TEST_SUITE_P(ColorMaterial, ErrorConditionTest, ::testing::ValuesIn(colorMaterialCases()), caseName);
INSTANTIATE_TEST_SUITE_P(Getters, ErrorConditionTest, ::testing::ValuesIn(getterCases()), caseName);
INSTANTIATE_TEST_SUITE_P(EnumCommands, ErrorConditionTest, ::testing::ValuesIn(enumCommandCases()), caseName);
INSTANTIATE_TEST_SUITE_P(NullSetters, ErrorConditionTest, ::testing::ValuesIn(nullSetterCases()), caseName);
INSTANTIATE_TEST_SUITE_P(Matrix, ErrorConditionTest, ::testing::ValuesIn(matrixCases()), caseName);
INSTANTIATE_TEST_SUITE_P(Order, ErrorConditionTest, ::testing::ValuesIn(orderCases()), caseName);

std::vector<ErrorCase> allCases() {
    std::vector<ErrorCase> all;
    for (auto table : {lightCases, lightModelCases, materialCases, colorMaterialCases, getterCases, enumCommandCases,
                       nullSetterCases, matrixCases, orderCases}) {
        auto t = table();
        all.insert(all.end(), t.begin(), t.end());
    }
    return all;
}

// Guards the tables themselves: every pname x every form of every spec notes §5 rule is present.
TEST(ErrorTables, CoverEveryPnameAndFormAndPrintCount) {
    const std::vector<ErrorCase> all = allCases();
    std::set<std::string> names;
    std::map<std::string, int> byExpected;
    for (const ErrorCase& c : all) {
        EXPECT_TRUE(names.insert(c.name).second) << "duplicate case " << c.name;
        ++byExpected[errorName(c.expected)];
    }
    auto has = [&](const std::string& n) { return names.count(n) == 1; };
    for (const PnameInfo& p : kLightPnames) {
        for (const char* f : {"fv", "iv"}) {
            EXPECT_TRUE(has(std::string("Rule10_Null_glLight") + f + "_LIGHT0_" + p.name)) << p.name << f;
            EXPECT_TRUE(has(std::string("glLight") + f + "_LIGHT8_" + p.name)) << p.name << f;
        }
        for (const char* g : {"glGetLightfv_", "glGetLightiv_"}) {
            EXPECT_TRUE(has(std::string("Rule10_Null_") + g + "LIGHT0_" + p.name));
            EXPECT_TRUE(has(std::string(g) + "LIGHT8_" + p.name));
        }
        if (isVectorLightPname(p.pname))
            for (const char* f : {"f", "i"})
                EXPECT_TRUE(has(std::string("Rule10_ScalarFormVectorPname_glLight") + f + "_LIGHT0_" + p.name));
        else
            for (const char* f : {"f", "i", "fv", "iv"}) {
                EXPECT_TRUE(has(std::string("glLight") + f + "_LIGHT8_" + p.name));
                EXPECT_TRUE(has(std::string("glLight") + f + "_LIGHT2_" + p.name + "_Minus1")) << p.name << f;
            }
    }
    for (const PnameInfo& p : kMaterialSetPnames)
        for (const char* face : {"FRONT", "BACK", "FRONT_AND_BACK"})
            for (const char* f : {"fv", "iv"}) EXPECT_TRUE(has(std::string("Rule10_Null_glMaterial") + f + "_" + face + "_" + p.name));
    for (const char* f : {"f", "i", "fv", "iv"}) {
        EXPECT_TRUE(has(std::string("glMaterial") + f + "_FRONT_SHININESS_Minus1"));
        EXPECT_TRUE(has(std::string("glLightModel") + f + "_COLOR_CONTROL_Zero"));
        EXPECT_TRUE(has(std::string("glLightModel") + f + "_AMBIENT"));
    }
    for (const PnameInfo& p : kLightModelPnames)
        for (const char* f : {"fv", "iv"}) EXPECT_TRUE(has(std::string("Rule10_Null_glLightModel") + f + "_" + p.name));

    std::printf("[ error conditions ] %zu error cases covered by errors_test.cpp:", all.size());
    for (const auto& [code, n] : byExpected) std::printf(" %s=%d", code.c_str(), n);
    std::printf("\n");
    RecordProperty("error_conditions", static_cast<int>(all.size()));
    EXPECT_GT(all.size(), 600u);
}

// --- Accepted boundary values -------------------------------------------------------------------
// (spec notes §5.3, §10: NaN stored as given, Inf only for attenuations)

struct AcceptCase {
    std::string name;
    bool isLight;   // glLight on LIGHT4, else glMaterial
    GLenum target;  // face for glMaterial
    GLenum pname;
    Form form;
    double value;
};

void PrintTo(const AcceptCase& c, std::ostream* os) { *os << c.name; }

std::vector<AcceptCase> acceptCases() {
    std::vector<AcceptCase> cases;
    struct Good {
        double value;
        bool intForms;
    };
    auto add = [&](bool isLight, GLenum target, GLenum pname, const char* pn, const std::vector<Good>& goods) {
        for (const Good& g : goods)
            for (Form f : kAllForms) {
                const bool isFloat = f == Form::kF || f == Form::kFv;
                if (!isFloat && !g.intForms) continue;
                const std::string who = isLight ? std::string("glLight") + formName(f) + "_LIGHT4_"
                                                : std::string("glMaterial") + formName(f) + "_" + faceName(target) + "_";
                const std::string prefix = std::isnan(g.value) ? "Rule10_NaNAccepted_" : "";
                cases.push_back({prefix + who + pn + "_" + valueName(g.value), isLight, target, pname, f, g.value});
            }
    };
    add(true, GL_LIGHT4, GL_SPOT_EXPONENT, "SPOT_EXPONENT",
        {{0, true}, {128, true}, {-0.0, false}, {kDenorm, false}, {127.5, false}, {kNaN, false}});
    add(true, GL_LIGHT4, GL_SPOT_CUTOFF, "SPOT_CUTOFF",
        {{0, true}, {90, true}, {180, true}, {-0.0, false}, {45.5, false}, {std::nextafter(90.0f, 0.0f), false}, {kNaN, false}});
    for (const PnameInfo& p : kLightPnames) {
        if (p.pname < GL_CONSTANT_ATTENUATION) continue;
        add(true, GL_LIGHT4, p.pname, p.name,
            {{0, true}, {-0.0, false}, {kInf, false}, {kNaN, false}, {1e30, false}, {kIntMax, true}});
    }
    for (GLenum face : kSetFaces)
        add(false, face, GL_SHININESS, "SHININESS", {{0, true}, {128, true}, {-0.0, false}, {64.25, false}, {kNaN, false}});
    return cases;
}

std::string acceptName(const ::testing::TestParamInfo<AcceptCase>& p) { return p.param.name; }

class AcceptedValueTest : public ErrorsTest, public ::testing::WithParamInterface<AcceptCase> {};

TEST_P(AcceptedValueTest, NoErrorAndStoredAsGiven) {
    const AcceptCase& c = GetParam();
    StateSnapshot expected = captureState();
    const bool isFloat = c.form == Form::kF || c.form == Form::kFv;
    const double stored = isFloat ? static_cast<double>(static_cast<float>(c.value))
                                  : static_cast<double>(static_cast<float>(static_cast<GLint>(c.value)));
    if (c.isLight) {
        callLight(c.form, c.target, c.pname, c.value);
        for (const PnameInfo& p : kLightPnames)
            if (p.pname == c.pname) expected.set(std::string("light[4].") + p.name, {stored});
    } else {
        callMaterial(c.form, c.target, c.pname, c.value);
        if (c.target != GL_BACK) expected.set("material.FRONT.SHININESS", {stored});
        if (c.target != GL_FRONT) expected.set("material.BACK.SHININESS", {stored});
    }
    EXPECT_EQ(errorName(glGetError()), errorName(GL_NO_ERROR));
    EXPECT_TRUE(sameState(expected, captureState()));
    EXPECT_EQ(errorName(glGetError()), errorName(GL_NO_ERROR));
}

INSTANTIATE_TEST_SUITE_P(Boundaries, AcceptedValueTest, ::testing::ValuesIn(acceptCases()),
                         acceptName);

// --- First error sticks (spec notes §5.1) ------------------------------------------------------

TEST_F(ErrorsTest, FirstErrorSticksThenCleared) {
    glLightf(GL_LIGHT0, GL_SPOT_EXPONENT, -1.0f);  // INVALID_VALUE
    glEnable(GL_LIGHT0 + 8);                       // INVALID_ENUM, dropped
    EXPECT_EQ(errorName(glGetError()), errorName(GL_INVALID_VALUE));
    EXPECT_EQ(errorName(glGetError()), errorName(GL_NO_ERROR));
    EXPECT_EQ(errorName(glGetError()), errorName(GL_NO_ERROR));
}

TEST_F(ErrorsTest, FirstOfThreeDifferentErrorsIsReported) {
    glEnd();                   // INVALID_OPERATION
    glShadeModel(0);           // INVALID_ENUM
    glMatrixMode(GL_MODELVIEW);
    glPopMatrix();             // STACK_UNDERFLOW
    EXPECT_EQ(errorName(glGetError()), errorName(GL_INVALID_OPERATION));
    EXPECT_EQ(errorName(glGetError()), errorName(GL_NO_ERROR));
}

TEST_F(ErrorsTest, StackErrorSticksOverLaterValueError) {
    glMatrixMode(GL_PROJECTION);
    glPopMatrix();                         // STACK_UNDERFLOW
    glMaterialf(GL_FRONT, GL_SHININESS, 500.0f);  // INVALID_VALUE, dropped
    EXPECT_EQ(errorName(glGetError()), errorName(GL_STACK_UNDERFLOW));
    EXPECT_EQ(errorName(glGetError()), errorName(GL_NO_ERROR));
}

TEST_F(ErrorsTest, LaterErrorsStillChangeNothingWhileOneIsPending) {
    const StateSnapshot before = captureState();
    ASSERT_EQ(errorName(glGetError()), errorName(GL_NO_ERROR));
    glLightf(GL_LIGHT1, GL_SPOT_CUTOFF, 95.0f);  // recorded
    glLightf(GL_LIGHT1, GL_SPOT_CUTOFF, 96.0f);  // dropped, but still ignored
    glMaterialfv(GL_FRONT_AND_BACK, GL_EMISSION, nullptr);
    glColorMaterial(GL_FRONT, GL_SHININESS);
    EXPECT_TRUE(sameState(before, captureState()));
    EXPECT_EQ(errorName(glGetError()), errorName(GL_INVALID_VALUE));
    EXPECT_EQ(errorName(glGetError()), errorName(GL_NO_ERROR));
}

TEST_F(ErrorsTest, ValidCommandTakesEffectWhileAnErrorIsPending) {
    glShadeModel(0x1234);  // INVALID_ENUM stays pending
    glLightf(GL_LIGHT3, GL_SPOT_CUTOFF, 33.0f);
    GLfloat cutoff = 0.0f;
    glGetLightfv(GL_LIGHT3, GL_SPOT_CUTOFF, &cutoff);
    EXPECT_EQ(cutoff, 33.0f);
    EXPECT_EQ(errorName(glGetError()), errorName(GL_INVALID_ENUM));
    EXPECT_EQ(errorName(glGetError()), errorName(GL_NO_ERROR));
}

TEST_F(ErrorsTest, NoErrorInitiallyAndAfterValidCommands) {
    EXPECT_EQ(errorName(glGetError()), errorName(GL_NO_ERROR));
    glLightf(GL_LIGHT0, GL_SPOT_CUTOFF, 180.0f);
    glMaterialf(GL_FRONT, GL_SHININESS, 128.0f);
    EXPECT_EQ(errorName(glGetError()), errorName(GL_NO_ERROR));
}

// --- NaN and Inf (spec notes §10): what the getters return for accepted non-finite values ----

TEST_F(ErrorsTest, Rule10_NaNSpotExponentReadsBackNaNAndIntegerZero) {
    glLightf(GL_LIGHT2, GL_SPOT_EXPONENT, kNaN);
    ASSERT_EQ(errorName(glGetError()), errorName(GL_NO_ERROR));
    GLfloat f = 0.0f;
    glGetLightfv(GL_LIGHT2, GL_SPOT_EXPONENT, &f);
    EXPECT_TRUE(std::isnan(f)) << f;
    GLint i = 77;
    glGetLightiv(GL_LIGHT2, GL_SPOT_EXPONENT, &i);
    EXPECT_EQ(i, 0) << "NaN converts to integer 0";
    EXPECT_EQ(errorName(glGetError()), errorName(GL_NO_ERROR));
}

TEST_F(ErrorsTest, Rule10_NaNShininessReadsBackNaNOnBothFaces) {
    const GLfloat v = kNaN;
    glMaterialfv(GL_FRONT_AND_BACK, GL_SHININESS, &v);
    ASSERT_EQ(errorName(glGetError()), errorName(GL_NO_ERROR));
    for (GLenum face : {GLenum{GL_FRONT}, GLenum{GL_BACK}}) {
        GLfloat f = 0.0f;
        glGetMaterialfv(face, GL_SHININESS, &f);
        EXPECT_TRUE(std::isnan(f)) << faceName(face);
    }
}

TEST_F(ErrorsTest, Rule10_InfAttenuationAcceptedInfExponentCutoffShininessRejected) {
    glLightf(GL_LIGHT6, GL_QUADRATIC_ATTENUATION, kInf);
    EXPECT_EQ(errorName(glGetError()), errorName(GL_NO_ERROR));
    GLfloat f = 0.0f;
    glGetLightfv(GL_LIGHT6, GL_QUADRATIC_ATTENUATION, &f);
    EXPECT_EQ(f, kInf);
    GLint i = 0;
    glGetLightiv(GL_LIGHT6, GL_QUADRATIC_ATTENUATION, &i);
    EXPECT_EQ(i, std::numeric_limits<GLint>::max()) << "+Inf clamps to INT_MAX";

    glLightf(GL_LIGHT6, GL_SPOT_EXPONENT, kInf);
    EXPECT_EQ(errorName(glGetError()), errorName(GL_INVALID_VALUE));
    glLightf(GL_LIGHT6, GL_SPOT_CUTOFF, kInf);
    EXPECT_EQ(errorName(glGetError()), errorName(GL_INVALID_VALUE));
    glMaterialf(GL_BACK, GL_SHININESS, kInf);
    EXPECT_EQ(errorName(glGetError()), errorName(GL_INVALID_VALUE));
}

// COLOR_CONTROL compares the converted value with the enum (spec notes §5.5), in every form.
TEST_F(ErrorsTest, ColorControlAcceptsBothEnumsThroughEveryForm) {
    for (Form f : kAllForms)
        for (GLenum value : {GLenum{GL_SEPARATE_SPECULAR_COLOR}, GLenum{GL_SINGLE_COLOR}}) {
            callLightModel(f, GL_LIGHT_MODEL_COLOR_CONTROL, static_cast<double>(value));
            EXPECT_EQ(errorName(glGetError()), errorName(GL_NO_ERROR)) << formName(f);
            GLint got = 0;
            glGetIntegerv(GL_LIGHT_MODEL_COLOR_CONTROL, &got);
            EXPECT_EQ(got, static_cast<GLint>(value)) << formName(f);
        }
}

TEST_F(ErrorsTest, CutoffExactly180AcceptedAnd90p0001Rejected) {
    glLightf(GL_LIGHT1, GL_SPOT_CUTOFF, 90.0001f);
    EXPECT_EQ(errorName(glGetError()), errorName(GL_INVALID_VALUE));
    glLightf(GL_LIGHT1, GL_SPOT_CUTOFF, 180.0f);
    EXPECT_EQ(errorName(glGetError()), errorName(GL_NO_ERROR));
    GLfloat f = 0.0f;
    glGetLightfv(GL_LIGHT1, GL_SPOT_CUTOFF, &f);
    EXPECT_EQ(f, 180.0f);
    glLightf(GL_LIGHT1, GL_SPOT_CUTOFF, 90.0f);
    EXPECT_EQ(errorName(glGetError()), errorName(GL_NO_ERROR));
    glGetLightfv(GL_LIGHT1, GL_SPOT_CUTOFF, &f);
    EXPECT_EQ(f, 90.0f);
}

}  // namespace
}  // namespace glshim::test
