// Initial value of every lighting, transform, viewport and current state variable through every glGet form that applies (spec notes §4, §5.6; GL 2.1 Tables 6.5-6.14).
#include <GL/gl.h>
#include <GL/glext.h>
#include <gtest/gtest.h>

#include <cstddef>
#include <iostream>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "common/context_fixture.hpp"
#include "query_helpers.hpp"

namespace glshim::test {
namespace {

// One state variable read with glGetBooleanv/Integerv/Floatv/Doublev.
struct GetEntry {
    std::string name;
    GLenum pname;
    std::vector<double> values;  // the spec's initial value, as the stored float
    IntRule intRule;
};

std::vector<double> identity16() {
    std::vector<double> v(16, 0.0);
    for (std::size_t i = 0; i < 4; ++i) v[i * 5] = 1.0;
    return v;
}

double enumValue(GLenum e) { return static_cast<double>(e); }

const std::vector<GetEntry>& getTable() {
    static const std::vector<GetEntry> table = [] {
        const double p2 = asStoredFloat(0.2);
        std::vector<GetEntry> t = {
            // Enables are also plain Get state (glGet man page: GL_LIGHTING, GL_LIGHTi, ...).
            {"GL_LIGHTING", GL_LIGHTING, {0}, IntRule::kRound},
            {"GL_COLOR_MATERIAL", GL_COLOR_MATERIAL, {0}, IntRule::kRound},
            {"GL_NORMALIZE", GL_NORMALIZE, {0}, IntRule::kRound},
            {"GL_RESCALE_NORMAL", GL_RESCALE_NORMAL, {0}, IntRule::kRound},
            {"GL_COLOR_SUM", GL_COLOR_SUM, {0}, IntRule::kRound},
            {"GL_COLOR_MATERIAL_PARAMETER", GL_COLOR_MATERIAL_PARAMETER, {enumValue(GL_AMBIENT_AND_DIFFUSE)},
             IntRule::kRound},
            {"GL_COLOR_MATERIAL_FACE", GL_COLOR_MATERIAL_FACE, {enumValue(GL_FRONT_AND_BACK)}, IntRule::kRound},
            {"GL_LIGHT_MODEL_AMBIENT", GL_LIGHT_MODEL_AMBIENT, {p2, p2, p2, 1}, IntRule::kColor},
            {"GL_LIGHT_MODEL_LOCAL_VIEWER", GL_LIGHT_MODEL_LOCAL_VIEWER, {0}, IntRule::kRound},
            {"GL_LIGHT_MODEL_TWO_SIDE", GL_LIGHT_MODEL_TWO_SIDE, {0}, IntRule::kRound},
            {"GL_LIGHT_MODEL_COLOR_CONTROL", GL_LIGHT_MODEL_COLOR_CONTROL, {enumValue(GL_SINGLE_COLOR)},
             IntRule::kRound},
            {"GL_SHADE_MODEL", GL_SHADE_MODEL, {enumValue(GL_SMOOTH)}, IntRule::kRound},
            {"GL_FRONT_FACE", GL_FRONT_FACE, {enumValue(GL_CCW)}, IntRule::kRound},
            {"GL_CURRENT_COLOR", GL_CURRENT_COLOR, {1, 1, 1, 1}, IntRule::kColor},
            {"GL_CURRENT_SECONDARY_COLOR", GL_CURRENT_SECONDARY_COLOR, {0, 0, 0, 1}, IntRule::kColor},
            {"GL_CURRENT_NORMAL", GL_CURRENT_NORMAL, {0, 0, 1}, IntRule::kColor},
            {"GL_CURRENT_TEXTURE_COORDS", GL_CURRENT_TEXTURE_COORDS, {0, 0, 0, 1}, IntRule::kRound},
            {"GL_MAX_LIGHTS", GL_MAX_LIGHTS, {8}, IntRule::kRound},
            {"GL_MATRIX_MODE", GL_MATRIX_MODE, {enumValue(GL_MODELVIEW)}, IntRule::kRound},
            {"GL_MODELVIEW_MATRIX", GL_MODELVIEW_MATRIX, identity16(), IntRule::kRound},
            {"GL_PROJECTION_MATRIX", GL_PROJECTION_MATRIX, identity16(), IntRule::kRound},
            {"GL_TEXTURE_MATRIX", GL_TEXTURE_MATRIX, identity16(), IntRule::kRound},
            {"GL_TRANSPOSE_MODELVIEW_MATRIX", GL_TRANSPOSE_MODELVIEW_MATRIX, identity16(), IntRule::kRound},
            {"GL_TRANSPOSE_PROJECTION_MATRIX", GL_TRANSPOSE_PROJECTION_MATRIX, identity16(), IntRule::kRound},
            {"GL_TRANSPOSE_TEXTURE_MATRIX", GL_TRANSPOSE_TEXTURE_MATRIX, identity16(), IntRule::kRound},
            {"GL_MODELVIEW_STACK_DEPTH", GL_MODELVIEW_STACK_DEPTH, {1}, IntRule::kRound},
            {"GL_PROJECTION_STACK_DEPTH", GL_PROJECTION_STACK_DEPTH, {1}, IntRule::kRound},
            {"GL_TEXTURE_STACK_DEPTH", GL_TEXTURE_STACK_DEPTH, {1}, IntRule::kRound},
            {"GL_MAX_MODELVIEW_STACK_DEPTH", GL_MAX_MODELVIEW_STACK_DEPTH, {32}, IntRule::kRound},
            {"GL_MAX_PROJECTION_STACK_DEPTH", GL_MAX_PROJECTION_STACK_DEPTH, {32}, IntRule::kRound},
            {"GL_MAX_TEXTURE_STACK_DEPTH", GL_MAX_TEXTURE_STACK_DEPTH, {10}, IntRule::kRound},
            // The fixture's drawable is 64x64.
            {"GL_VIEWPORT", GL_VIEWPORT, {0, 0, 64, 64}, IntRule::kRound},
            {"GL_DEPTH_RANGE", GL_DEPTH_RANGE, {0, 1}, IntRule::kColor},
            {"GL_MAX_VIEWPORT_DIMS", GL_MAX_VIEWPORT_DIMS, {16384, 16384}, IntRule::kRound},
            {"GL_MAX_ATTRIB_STACK_DEPTH", GL_MAX_ATTRIB_STACK_DEPTH, {16}, IntRule::kRound},
            {"GL_ATTRIB_STACK_DEPTH", GL_ATTRIB_STACK_DEPTH, {0}, IntRule::kRound},
        };
        for (int i = 0; i < 8; ++i) {
            t.push_back({"GL_LIGHT" + std::to_string(i), static_cast<GLenum>(GL_LIGHT0 + i), {0}, IntRule::kRound});
        }
        return t;
    }();
    return table;
}

// Caps answered by glIsEnabled: the lighting enables plus the recorded-only caps.
const std::vector<std::pair<std::string, std::pair<GLenum, GLboolean>>>& isEnabledTable() {
    static const std::vector<std::pair<std::string, std::pair<GLenum, GLboolean>>> table = [] {
        std::vector<std::pair<std::string, std::pair<GLenum, GLboolean>>> t = {
            {"GL_LIGHTING", {GL_LIGHTING, GL_FALSE}},
            {"GL_COLOR_MATERIAL", {GL_COLOR_MATERIAL, GL_FALSE}},
            {"GL_NORMALIZE", {GL_NORMALIZE, GL_FALSE}},
            {"GL_RESCALE_NORMAL", {GL_RESCALE_NORMAL, GL_FALSE}},
            {"GL_COLOR_SUM", {GL_COLOR_SUM, GL_FALSE}},
            {"GL_DEPTH_TEST", {GL_DEPTH_TEST, GL_FALSE}},
            {"GL_BLEND", {GL_BLEND, GL_FALSE}},
            {"GL_CULL_FACE", {GL_CULL_FACE, GL_FALSE}},
            {"GL_TEXTURE_2D", {GL_TEXTURE_2D, GL_FALSE}},
            {"GL_FOG", {GL_FOG, GL_FALSE}},
            {"GL_DITHER", {GL_DITHER, GL_TRUE}},
            {"GL_MULTISAMPLE", {GL_MULTISAMPLE, GL_TRUE}},
        };
        for (int i = 0; i < 8; ++i) {
            t.push_back({"GL_LIGHT" + std::to_string(i), {static_cast<GLenum>(GL_LIGHT0 + i), GL_FALSE}});
        }
        return t;
    }();
    return table;
}

using InitialState = ContextTest;

TEST_F(InitialState, GetBooleanvMatchesSpecTable) {
    for (const GetEntry& e : getTable()) {
        SCOPED_TRACE(e.name);
        const auto got = getBooleanv(e.pname, e.values.size());
        for (std::size_t k = 0; k < e.values.size(); ++k) {
            EXPECT_EQ(static_cast<int>(got[k]), static_cast<int>(expectedBool(e.values[k]))) << "component " << k;
        }
        GLSHIM_EXPECT_NO_GL_ERROR();
    }
}

// spec notes §10: integer output of float state rounds to nearest; colors, the normal and the depth
// range use the linear [-1,1] -> integer map.
TEST_F(InitialState, Rule10_GetIntegervMatchesSpecTableWithConversions) {
    for (const GetEntry& e : getTable()) {
        SCOPED_TRACE(e.name);
        const auto got = getIntegerv(e.pname, e.values.size());
        for (std::size_t k = 0; k < e.values.size(); ++k) {
            EXPECT_EQ(got[k], expectedInt(e.values[k], e.intRule)) << "component " << k;
        }
        GLSHIM_EXPECT_NO_GL_ERROR();
    }
}

TEST_F(InitialState, GetFloatvMatchesSpecTable) {
    for (const GetEntry& e : getTable()) {
        SCOPED_TRACE(e.name);
        const auto got = getFloatv(e.pname, e.values.size());
        for (std::size_t k = 0; k < e.values.size(); ++k) {
            EXPECT_FLOAT_EQ(got[k], static_cast<float>(e.values[k])) << "component " << k;
        }
        GLSHIM_EXPECT_NO_GL_ERROR();
    }
}

TEST_F(InitialState, GetDoublevMatchesSpecTable) {
    for (const GetEntry& e : getTable()) {
        SCOPED_TRACE(e.name);
        const auto got = getDoublev(e.pname, e.values.size());
        for (std::size_t k = 0; k < e.values.size(); ++k) {
            EXPECT_TRUE(floatClose(got[k], e.values[k])) << "component " << k;
        }
        GLSHIM_EXPECT_NO_GL_ERROR();
    }
}

// Enums read through GetFloatv are their numeric value (spec notes §5.6), e.g.
// SINGLE_COLOR -> 33273.0.
TEST_F(InitialState, EnumStateReadsAsNumericValueThroughGetFloatv) {
    EXPECT_EQ(getFloatv(GL_LIGHT_MODEL_COLOR_CONTROL, 1)[0], 33273.0f);
    EXPECT_EQ(getFloatv(GL_SHADE_MODEL, 1)[0], static_cast<float>(0x1D01));
    EXPECT_EQ(getDoublev(GL_FRONT_FACE, 1)[0], static_cast<double>(0x0901));
    GLSHIM_EXPECT_NO_GL_ERROR();
}

TEST_F(InitialState, IsEnabledForEveryCap) {
    for (const auto& [name, cap] : isEnabledTable()) {
        SCOPED_TRACE(name);
        EXPECT_EQ(static_cast<int>(glIsEnabled(cap.first)), static_cast<int>(cap.second));
        GLSHIM_EXPECT_NO_GL_ERROR();
    }
}

// ---------------------------------------------------------------------------------------------
// Lights: all 10 pnames of all 8 lights through glGetLightfv and glGetLightiv.

class InitialLightState : public ContextTest, public ::testing::WithParamInterface<int> {
protected:
    GLenum light() const { return static_cast<GLenum>(GL_LIGHT0 + GetParam()); }
};

TEST_P(InitialLightState, GetLightfvMatchesSpecTable) {
    for (const ParamSpec& p : lightParams()) {
        SCOPED_TRACE(p.name);
        const std::vector<double> want = initialLightValue(GetParam(), p.pname);
        const auto got = getLightfv(light(), p.pname, p.count);
        for (std::size_t k = 0; k < p.count; ++k) EXPECT_EQ(got[k], static_cast<float>(want[k])) << "component " << k;
        GLSHIM_EXPECT_NO_GL_ERROR();
    }
}

TEST_P(InitialLightState, Rule10_GetLightivMatchesSpecTableWithConversions) {
    for (const ParamSpec& p : lightParams()) {
        SCOPED_TRACE(p.name);
        const std::vector<double> want = initialLightValue(GetParam(), p.pname);
        const auto got = getLightiv(light(), p.pname, p.count);
        for (std::size_t k = 0; k < p.count; ++k) EXPECT_EQ(got[k], expectedInt(want[k], p.intRule)) << "component " << k;
        GLSHIM_EXPECT_NO_GL_ERROR();
    }
}

INSTANTIATE_TEST_SUITE_P(AllLights, InitialLightState, ::testing::Range(0, 8),
                         [](const ::testing::TestParamInfo<int>& param) { return "Light" + std::to_string(param.param); });

// ---------------------------------------------------------------------------------------------
// Materials: FRONT and BACK, all 6 queryable pnames, through glGetMaterialfv and glGetMaterialiv.

class InitialMaterialState : public ContextTest, public ::testing::WithParamInterface<GLenum> {};

TEST_P(InitialMaterialState, GetMaterialfvMatchesSpecTable) {
    for (const ParamSpec& p : materialParams()) {
        SCOPED_TRACE(p.name);
        const std::vector<double> want = initialMaterialValue(p.pname);
        const auto got = getMaterialfv(GetParam(), p.pname, p.count);
        for (std::size_t k = 0; k < p.count; ++k) EXPECT_EQ(got[k], static_cast<float>(want[k])) << "component " << k;
        GLSHIM_EXPECT_NO_GL_ERROR();
    }
}

TEST_P(InitialMaterialState, Rule10_GetMaterialivMatchesSpecTableWithConversions) {
    for (const ParamSpec& p : materialParams()) {
        SCOPED_TRACE(p.name);
        const std::vector<double> want = initialMaterialValue(p.pname);
        const auto got = getMaterialiv(GetParam(), p.pname, p.count);
        for (std::size_t k = 0; k < p.count; ++k) EXPECT_EQ(got[k], expectedInt(want[k], p.intRule)) << "component " << k;
        GLSHIM_EXPECT_NO_GL_ERROR();
    }
}

INSTANTIATE_TEST_SUITE_P(BothFaces, InitialMaterialState, ::testing::Values(GLenum{GL_FRONT}, GLenum{GL_BACK}),
                         [](const ::testing::TestParamInfo<GLenum>& param) {
                             return std::string(param.param == GL_FRONT ? "Front" : "Back");
                         });

// ---------------------------------------------------------------------------------------------
// Context-level properties of the initial state.

TEST_F(InitialState, ViewportFollowsDrawableSizeOfEachContext) {
    GlshimContextDesc desc{GLSHIM_BACKEND_NULL, 100, 50};
    GlshimContext* other = glshimCreateContext(&desc);
    ASSERT_NE(other, nullptr);
    ASSERT_EQ(glshimMakeCurrent(other), 1);
    const auto vp = getIntegerv(GL_VIEWPORT, 4);
    EXPECT_EQ(vp, (std::vector<GLint>{0, 0, 100, 50}));
    ASSERT_EQ(glshimMakeCurrent(ctx_), 1);
    EXPECT_EQ(getIntegerv(GL_VIEWPORT, 4), (std::vector<GLint>{0, 0, 64, 64}));
    glshimDestroyContext(other);
    EXPECT_EQ(glshimGetCurrentContext(), ctx_);
}

// Each context owns its state: a change in one is invisible in a freshly created one.
TEST_F(InitialState, NewContextStartsFromSpecValuesAfterAnotherWasChanged) {
    const GLfloat amb[4] = {0.5f, 0.25f, 0.125f, 1.0f};
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, amb);
    glEnable(GL_LIGHTING);
    glShadeModel(GL_FLAT);
    GLSHIM_EXPECT_NO_GL_ERROR();

    GlshimContextDesc desc{GLSHIM_BACKEND_NULL, 64, 64};
    GlshimContext* other = glshimCreateContext(&desc);
    ASSERT_NE(other, nullptr);
    ASSERT_EQ(glshimMakeCurrent(other), 1);
    const float p2 = 0.2f;
    EXPECT_EQ(getFloatv(GL_LIGHT_MODEL_AMBIENT, 4), (std::vector<GLfloat>{p2, p2, p2, 1.0f}));
    EXPECT_EQ(glIsEnabled(GL_LIGHTING), GL_FALSE);
    EXPECT_EQ(getIntegerv(GL_SHADE_MODEL, 1)[0], GL_SMOOTH);
    ASSERT_EQ(glshimMakeCurrent(ctx_), 1);
    glshimDestroyContext(other);
    EXPECT_EQ(getFloatv(GL_LIGHT_MODEL_AMBIENT, 4)[1], 0.25f);
}

// Reports how many distinct state variables the initial-value tests above cover. The check that
// no variable is listed twice keeps the count honest.
TEST(InitialStateCoverage, CountsDistinctStateVariables) {
    std::set<std::string> names;
    for (const GetEntry& e : getTable()) {
        EXPECT_TRUE(names.insert(e.name).second) << "listed twice: " << e.name;
    }
    for (const auto& [name, cap] : isEnabledTable()) names.insert(name);  // overlaps the Get table
    const std::size_t lightVars = 8 * lightParams().size();
    const std::size_t materialVars = 2 * materialParams().size();
    for (int i = 0; i < 8; ++i)
        for (const ParamSpec& p : lightParams()) names.insert("light" + std::to_string(i) + "." + p.name);
    for (const char* face : {"front", "back"})
        for (const ParamSpec& p : materialParams()) names.insert(std::string("material.") + face + "." + p.name);
    const std::size_t total = names.size();
    EXPECT_GE(total, getTable().size() + lightVars + materialVars);
    std::cout << "[glshim] initial-value coverage: " << total << " distinct state variables ("
              << getTable().size() << " glGet pnames, " << lightVars << " light parameters, " << materialVars
              << " material parameters, " << (total - getTable().size() - lightVars - materialVars)
              << " IsEnabled-only caps)\n";
    ::testing::Test::RecordProperty("state_variables_covered", static_cast<int>(total));
}

}  // namespace
}  // namespace glshim::test
