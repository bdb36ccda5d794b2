// Begin/End bookkeeping: illegal commands inside raise INVALID_OPERATION and change nothing, legal ones work (spec notes §5.4).
#include <GL/gl.h>
#include <GL/glext.h>
#include <gtest/gtest.h>

#include <array>
#include <cstdio>
#include <functional>
#include <set>
#include <string>
#include <vector>

#include "common/context_fixture.hpp"
#include "state_snapshot.hpp"

namespace glshim::test {
namespace {

using snapshot::applyDistinctState;
using snapshot::captureState;
using snapshot::errorName;
using snapshot::kBufferSize;
using snapshot::kSentinelB;
using snapshot::kSentinelD;
using snapshot::kSentinelF;
using snapshot::kSentinelI;
using snapshot::sameState;
using snapshot::StateSnapshot;

using Outputs = ::testing::AssertionResult;

struct IllegalCase {
    IllegalCase(std::string n, std::function<Outputs()> c, std::function<void()> s = nullptr)
        : name(std::move(n)), call(std::move(c)), setup(std::move(s)) {}
    std::string name;
    std::function<Outputs()> call;  // issued between glBegin and glEnd, with arguments that would change state
    std::function<void()> setup;    // runs outside, before the "before" snapshot
};

void PrintTo(const IllegalCase& c, std::ostream* os) { *os << c.name; }

template <typename T>
Outputs untouched(const std::array<T, kBufferSize>& buf, T sentinel) {
    for (int i = 0; i < kBufferSize; ++i)
        if (!(buf[i] == sentinel)) return ::testing::AssertionFailure() << "output element " << i << " written";
    return ::testing::AssertionSuccess();
}

template <typename T>
std::function<Outputs()> getter(T sentinel, std::function<void(T*)> get) {
    return [=] {
        std::array<T, kBufferSize> buf;
        buf.fill(sentinel);
        get(buf.data());
        return untouched(buf, sentinel);
    };
}

std::function<Outputs()> setter(std::function<void()> f) {
    return [f] {
        f();
        return ::testing::AssertionSuccess();
    };
}

const GLfloat kMatrixF[16] = {2, 0, 0, 0, 0, 2, 0, 0, 0, 0, 2, 0, 1, 1, 1, 1};
const GLdouble kMatrixD[16] = {3, 0, 0, 0, 0, 3, 0, 0, 0, 0, 3, 0, 1, 1, 1, 1};

std::vector<IllegalCase> illegalCases() {
    std::vector<IllegalCase> c;
    const std::array<GLfloat, 4> fv{0.9f, 0.8f, 0.7f, 1.0f};
    const std::array<GLint, 4> iv{1, 2, 3, 1};
    // Lighting state (the fixture's state 1 differs from every value used here).
    c.push_back({"glLightf", setter([] { glLightf(GL_LIGHT0, GL_SPOT_EXPONENT, 100.0f); })});
    c.push_back({"glLighti", setter([] { glLighti(GL_LIGHT1, GL_SPOT_CUTOFF, 77); })});
    c.push_back({"glLightfv", setter([fv] { glLightfv(GL_LIGHT2, GL_DIFFUSE, fv.data()); })});
    c.push_back({"glLightiv", setter([iv] { glLightiv(GL_LIGHT3, GL_POSITION, iv.data()); })});
    c.push_back({"glLightModelf", setter([] { glLightModelf(GL_LIGHT_MODEL_TWO_SIDE, 0.0f); })});
    c.push_back({"glLightModeli", setter([] { glLightModeli(GL_LIGHT_MODEL_LOCAL_VIEWER, 0); })});
    c.push_back({"glLightModelfv", setter([fv] { glLightModelfv(GL_LIGHT_MODEL_AMBIENT, fv.data()); })});
    c.push_back({"glLightModeliv", setter([] {
                     const GLint single = GL_SINGLE_COLOR;
                     glLightModeliv(GL_LIGHT_MODEL_COLOR_CONTROL, &single);
                 })});
    c.push_back({"glColorMaterial", setter([] { glColorMaterial(GL_BACK, GL_EMISSION); })});
    c.push_back({"glShadeModel", setter([] { glShadeModel(GL_SMOOTH); })});
    c.push_back({"glFrontFace", setter([] { glFrontFace(GL_CCW); })});
    for (auto [cap, name] : std::vector<std::pair<GLenum, const char*>>{{GL_LIGHT1, "LIGHT1"},
                                                                        {GL_COLOR_MATERIAL, "COLOR_MATERIAL"},
                                                                        {GL_RESCALE_NORMAL, "RESCALE_NORMAL"},
                                                                        {GL_CULL_FACE, "CULL_FACE"}})
        c.push_back({std::string("glEnable_") + name, setter([cap = cap] { glEnable(cap); })});
    for (auto [cap, name] : std::vector<std::pair<GLenum, const char*>>{{GL_LIGHTING, "LIGHTING"},
                                                                        {GL_LIGHT0, "LIGHT0"},
                                                                        {GL_NORMALIZE, "NORMALIZE"},
                                                                        {GL_COLOR_SUM, "COLOR_SUM"},
                                                                        {GL_DEPTH_TEST, "DEPTH_TEST"}})
        c.push_back({std::string("glDisable_") + name, setter([cap = cap] { glDisable(cap); })});
    // Queries: INVALID_OPERATION, outputs untouched, glIsEnabled answers FALSE.
    for (auto [cap, name] : std::vector<std::pair<GLenum, const char*>>{{GL_LIGHTING, "LIGHTING"}, {GL_DITHER, "DITHER"},
                                                                        {GL_LIGHT0, "LIGHT0"}, {GL_LIGHT0 + 8, "LIGHT8"}})
        c.push_back({std::string("glIsEnabled_") + name, [cap = cap]() -> Outputs {
                         if (glIsEnabled(cap) != GL_FALSE) return ::testing::AssertionFailure() << "returned TRUE";
                         return ::testing::AssertionSuccess();
                     }});
    c.push_back({"glGetBooleanv", getter<GLboolean>(kSentinelB, [](GLboolean* p) { glGetBooleanv(GL_LIGHTING, p); })});
    c.push_back({"glGetIntegerv", getter<GLint>(kSentinelI, [](GLint* p) { glGetIntegerv(GL_VIEWPORT, p); })});
    c.push_back({"glGetFloatv", getter<GLfloat>(kSentinelF, [](GLfloat* p) { glGetFloatv(GL_CURRENT_COLOR, p); })});
    c.push_back({"glGetDoublev", getter<GLdouble>(kSentinelD, [](GLdouble* p) { glGetDoublev(GL_MODELVIEW_MATRIX, p); })});
    c.push_back({"glGetLightfv", getter<GLfloat>(kSentinelF, [](GLfloat* p) { glGetLightfv(GL_LIGHT0, GL_AMBIENT, p); })});
    c.push_back({"glGetLightiv", getter<GLint>(kSentinelI, [](GLint* p) { glGetLightiv(GL_LIGHT1, GL_SPOT_CUTOFF, p); })});
    c.push_back({"glGetMaterialfv", getter<GLfloat>(kSentinelF, [](GLfloat* p) { glGetMaterialfv(GL_FRONT, GL_DIFFUSE, p); })});
    c.push_back({"glGetMaterialiv", getter<GLint>(kSentinelI, [](GLint* p) { glGetMaterialiv(GL_BACK, GL_SHININESS, p); })});
    // The attribute stack.
    c.push_back({"glPushAttrib", setter([] { glPushAttrib(GL_ALL_ATTRIB_BITS); })});
    c.push_back({"glPopAttrib", setter([] { glPopAttrib(); }), [] {
                     glPushAttrib(GL_LIGHTING_BIT);
                     glShadeModel(GL_SMOOTH);  // a pop would restore FLAT
                 }});
    // Matrices.
    c.push_back({"glMatrixMode", setter([] { glMatrixMode(GL_MODELVIEW); })});
    c.push_back({"glLoadIdentity", setter([] { glLoadIdentity(); })});
    c.push_back({"glLoadMatrixf", setter([] { glLoadMatrixf(kMatrixF); })});
    c.push_back({"glLoadMatrixd", setter([] { glLoadMatrixd(kMatrixD); })});
    c.push_back({"glMultMatrixf", setter([] { glMultMatrixf(kMatrixF); })});
    c.push_back({"glMultMatrixd", setter([] { glMultMatrixd(kMatrixD); })});
    c.push_back({"glPushMatrix", setter([] { glPushMatrix(); })});
    c.push_back({"glPopMatrix", setter([] { glPopMatrix(); }), [] {
                     glMatrixMode(GL_MODELVIEW);
                     glPushMatrix();
                     glLoadIdentity();
                 }});
    c.push_back({"glTranslatef", setter([] { glTranslatef(1, 2, 3); })});
    c.push_back({"glTranslated", setter([] { glTranslated(1, 2, 3); })});
    c.push_back({"glRotatef", setter([] { glRotatef(30, 0, 0, 1); })});
    c.push_back({"glRotated", setter([] { glRotated(30, 1, 0, 0); })});
    c.push_back({"glScalef", setter([] { glScalef(2, 3, 4); })});
    c.push_back({"glScaled", setter([] { glScaled(2, 3, 4); })});
    c.push_back({"glFrustum", setter([] { glFrustum(-1, 1, -1, 1, 1, 10); })});
    c.push_back({"glOrtho", setter([] { glOrtho(-1, 1, -1, 1, -1, 1); })});
    c.push_back({"glViewport", setter([] { glViewport(4, 5, 6, 7); })});
    c.push_back({"glDepthRange", setter([] { glDepthRange(0.3, 0.6); })});
    // glBegin inside glBegin, valid and invalid mode: the Begin/End check comes first.
    c.push_back({"glBegin_POINTS", setter([] { glBegin(GL_POINTS); })});
    c.push_back({"glBegin_BadMode", setter([] { glBegin(0x7777); })});
    return c;
}

class BeginEndTest : public ContextTest {
protected:
    void SetUp() override {
        ContextTest::SetUp();
        applyDistinctState(1);
        ASSERT_EQ(errorName(glGetError()), errorName(GL_NO_ERROR));
    }
};

class IllegalInsideBeginEndTest : public BeginEndTest, public ::testing::WithParamInterface<IllegalCase> {};

TEST_P(IllegalInsideBeginEndTest, RaisesInvalidOperationAndChangesNothing) {
    const IllegalCase& c = GetParam();
    if (c.setup) c.setup();
    ASSERT_EQ(errorName(glGetError()), errorName(GL_NO_ERROR)) << "setup";
    const StateSnapshot before = captureState();
    ASSERT_EQ(errorName(glGetError()), errorName(GL_NO_ERROR)) << "snapshot";

    glBegin(GL_TRIANGLES);
    const Outputs outputs = c.call();
    glEnd();
    EXPECT_EQ(errorName(glGetError()), errorName(GL_INVALID_OPERATION));
    EXPECT_EQ(errorName(glGetError()), errorName(GL_NO_ERROR));
    EXPECT_TRUE(outputs);
    EXPECT_TRUE(sameState(before, captureState()));
    EXPECT_EQ(errorName(glGetError()), errorName(GL_NO_ERROR)) << "glEnd did not close the primitive";
}

INSTANTIATE_TEST_SUITE_P(Commands, IllegalInsideBeginEndTest, ::testing::ValuesIn(illegalCases()),
                         [](const ::testing::TestParamInfo<IllegalCase>& p) { return p.param.name; });

TEST(BeginEndTables, EveryIllegalCommandGroupIsCovered) {
    std::set<std::string> names;
    for (const IllegalCase& c : illegalCases()) EXPECT_TRUE(names.insert(c.name).second) << c.name;
    for (const char* n : {"glLightf", "glLighti", "glLightfv", "glLightiv", "glLightModelf", "glLightModeli",
                          "glLightModelfv", "glLightModeliv", "glColorMaterial", "glShadeModel", "glFrontFace",
                          "glGetBooleanv", "glGetIntegerv", "glGetFloatv", "glGetDoublev", "glGetLightfv", "glGetLightiv",
                          "glGetMaterialfv", "glGetMaterialiv", "glPushAttrib", "glPopAttrib", "glMatrixMode",
                          "glLoadIdentity", "glPushMatrix", "glPopMatrix", "glViewport", "glDepthRange", "glBegin_POINTS"})
        EXPECT_EQ(names.count(n), 1u) << n;
    // + glGetError inside, glEnd outside, bad glBegin modes: the TEST_Fs below.
    std::printf("[ error conditions ] %zu illegal-inside-Begin/End cases in begin_end_test.cpp\n", names.size());
}

// glGetError inside Begin/End records INVALID_OPERATION and returns GL_NO_ERROR.
TEST_F(BeginEndTest, GetErrorInsideRecordsInvalidOperationAndReturnsNoError) {
    glBegin(GL_LINES);
    EXPECT_EQ(errorName(glGetError()), errorName(GL_NO_ERROR));
    glEnd();
    EXPECT_EQ(errorName(glGetError()), errorName(GL_INVALID_OPERATION));
    EXPECT_EQ(errorName(glGetError()), errorName(GL_NO_ERROR));
}

TEST_F(BeginEndTest, GetErrorInsideDoesNotClearAPendingError) {
    glShadeModel(0);  // INVALID_ENUM, pending
    glBegin(GL_QUADS);
    EXPECT_EQ(errorName(glGetError()), errorName(GL_NO_ERROR));
    glEnd();
    EXPECT_EQ(errorName(glGetError()), errorName(GL_INVALID_ENUM)) << "the first error sticks";
    EXPECT_EQ(errorName(glGetError()), errorName(GL_NO_ERROR));
}

TEST_F(BeginEndTest, EndWithoutBeginIsInvalidOperationAndChangesNothing) {
    const StateSnapshot before = captureState();
    glEnd();
    EXPECT_EQ(errorName(glGetError()), errorName(GL_INVALID_OPERATION));
    EXPECT_TRUE(sameState(before, captureState()));
    glBegin(GL_POINTS);
    glEnd();
    glEnd();  // the second one has no glBegin
    EXPECT_EQ(errorName(glGetError()), errorName(GL_INVALID_OPERATION));
    EXPECT_TRUE(sameState(before, captureState()));
}

TEST_F(BeginEndTest, BeginInsideBeginKeepsTheFirstPrimitiveOpen) {
    glBegin(GL_TRIANGLES);
    glBegin(GL_POINTS);  // INVALID_OPERATION, ignored: the triangles stay open
    glShadeModel(GL_SMOOTH);  // still inside: ignored
    glEnd();             // closes the triangles
    EXPECT_EQ(errorName(glGetError()), errorName(GL_INVALID_OPERATION));
    GLint shade = 0;
    glGetIntegerv(GL_SHADE_MODEL, &shade);
    EXPECT_EQ(shade, GL_FLAT);
    glEnd();  // nothing open any more
    EXPECT_EQ(errorName(glGetError()), errorName(GL_INVALID_OPERATION));
    EXPECT_EQ(errorName(glGetError()), errorName(GL_NO_ERROR));
}

class BadBeginModeTest : public BeginEndTest, public ::testing::WithParamInterface<GLenum> {};

TEST_P(BadBeginModeTest, InvalidEnumAndNoPrimitiveOpened) {
    const StateSnapshot before = captureState();
    glBegin(GetParam());
    EXPECT_EQ(errorName(glGetError()), errorName(GL_INVALID_ENUM));
    // Nothing is open: an illegal-inside command works, glEnd is an error.
    glShadeModel(GL_SMOOTH);
    EXPECT_EQ(errorName(glGetError()), errorName(GL_NO_ERROR));
    GLint shade = 0;
    glGetIntegerv(GL_SHADE_MODEL, &shade);
    EXPECT_EQ(shade, GL_SMOOTH);
    glShadeModel(GL_FLAT);
    EXPECT_TRUE(sameState(before, captureState()));
    glEnd();
    EXPECT_EQ(errorName(glGetError()), errorName(GL_INVALID_OPERATION));
}

INSTANTIATE_TEST_SUITE_P(Modes, BadBeginModeTest,
                         ::testing::Values(GLenum{GL_LINES_ADJACENCY}, GLenum{GL_TRIANGLE_STRIP_ADJACENCY}, GLenum{GL_PATCHES},
                                           GLenum{0x0010}, GLenum{GL_FRONT}, GLenum{0xFFFF}, GLenum{0xFFFFFFFFu}));

class ValidBeginModeTest : public BeginEndTest, public ::testing::WithParamInterface<GLenum> {};

TEST_P(ValidBeginModeTest, AcceptedAndClosedByEnd) {
    const StateSnapshot before = captureState();
    glBegin(GetParam());
    glEnd();
    EXPECT_EQ(errorName(glGetError()), errorName(GL_NO_ERROR));
    EXPECT_TRUE(sameState(before, captureState()));
    // Inside: an illegal command is rejected, proving glBegin opened a primitive.
    glBegin(GetParam());
    glShadeModel(GL_SMOOTH);
    glEnd();
    EXPECT_EQ(errorName(glGetError()), errorName(GL_INVALID_OPERATION));
    EXPECT_EQ(errorName(glGetError()), errorName(GL_NO_ERROR));
}

INSTANTIATE_TEST_SUITE_P(Modes, ValidBeginModeTest,
                         ::testing::Values(GLenum{GL_POINTS}, GLenum{GL_LINES}, GLenum{GL_LINE_LOOP}, GLenum{GL_LINE_STRIP},
                                           GLenum{GL_TRIANGLES}, GLenum{GL_TRIANGLE_STRIP}, GLenum{GL_TRIANGLE_FAN},
                                           GLenum{GL_QUADS}, GLenum{GL_QUAD_STRIP}, GLenum{GL_POLYGON}));

std::vector<GLfloat> getFloats(GLenum pname, int n) {
    std::vector<GLfloat> v(static_cast<size_t>(n), kSentinelF);
    glGetFloatv(pname, v.data());
    return v;
}

std::vector<GLfloat> getMaterial(GLenum face, GLenum pname, int n) {
    std::vector<GLfloat> v(static_cast<size_t>(n), kSentinelF);
    glGetMaterialfv(face, pname, v.data());
    return v;
}

// The current-value commands are legal inside and their effect is visible after glEnd.
TEST_F(BeginEndTest, LegalCurrentValueCommandsAcceptedAndTakeEffect) {
    glBegin(GL_TRIANGLES);
    glColor4f(0.25f, 0.5f, 0.75f, 0.125f);
    glNormal3f(1.0f, 2.0f, 3.0f);
    glSecondaryColor3f(0.5f, 0.25f, 0.0f);
    glTexCoord2f(0.5f, 0.75f);
    glEdgeFlag(GL_FALSE);
    glEnd();
    EXPECT_EQ(errorName(glGetError()), errorName(GL_NO_ERROR));
    EXPECT_EQ(getFloats(GL_CURRENT_COLOR, 4), (std::vector<GLfloat>{0.25f, 0.5f, 0.75f, 0.125f}));
    EXPECT_EQ(getFloats(GL_CURRENT_NORMAL, 3), (std::vector<GLfloat>{1.0f, 2.0f, 3.0f}));
    EXPECT_EQ(getFloats(GL_CURRENT_SECONDARY_COLOR, 4), (std::vector<GLfloat>{0.5f, 0.25f, 0.0f, 1.0f}));
}

TEST_F(BeginEndTest, LegalCommandsOfEveryFormRaiseNoError) {
    const GLfloat f4[4] = {0.1f, 0.2f, 0.3f, 0.4f};
    const GLdouble d4[4] = {0.1, 0.2, 0.3, 0.4};
    const GLubyte ub4[4] = {10, 20, 30, 40};
    const GLint i4[4] = {1, 2, 3, 4};
    glBegin(GL_POLYGON);
    glColor3f(0.1f, 0.2f, 0.3f);
    glColor4fv(f4);
    glColor3dv(d4);
    glColor4ub(1, 2, 3, 4);
    glColor3ubv(ub4);
    glColor4iv(i4);
    glSecondaryColor3fv(f4);
    glSecondaryColor3ub(5, 6, 7);
    glNormal3d(0.0, 1.0, 0.0);
    glNormal3fv(f4);
    glNormal3b(1, 2, 3);
    glTexCoord4f(1, 2, 3, 4);
    glTexCoord2fv(f4);
    glEdgeFlag(GL_TRUE);
    glMaterialf(GL_FRONT, GL_SHININESS, 5.0f);
    glMateriali(GL_BACK, GL_SHININESS, 6);
    glMaterialfv(GL_FRONT_AND_BACK, GL_AMBIENT_AND_DIFFUSE, f4);
    glMaterialiv(GL_FRONT, GL_COLOR_INDEXES, i4);
    glVertex2f(0.0f, 0.0f);
    glVertex3f(1.0f, 0.0f, 0.0f);
    glVertex4f(0.0f, 1.0f, 0.0f, 1.0f);
    glVertex3fv(f4);
    glEnd();
    EXPECT_EQ(errorName(glGetError()), errorName(GL_NO_ERROR));
}

TEST_F(BeginEndTest, CurrentTextureCoordinatesAndEdgeFlagSetInside) {
    glBegin(GL_LINES);
    glTexCoord4f(0.5f, 0.25f, 2.0f, 4.0f);
    glEdgeFlag(GL_FALSE);
    glEnd();
    EXPECT_EQ(getFloats(GL_CURRENT_TEXTURE_COORDS, 4), (std::vector<GLfloat>{0.5f, 0.25f, 2.0f, 4.0f}));
    GLboolean edge = GL_TRUE;
    glGetBooleanv(GL_EDGE_FLAG, &edge);
    EXPECT_EQ(edge, GL_FALSE);
    EXPECT_EQ(errorName(glGetError()), errorName(GL_NO_ERROR));
}

// spec notes §4: materials set inside Begin/End are lighting state; the last value set is what a
// query sees.
TEST_F(BeginEndTest, MaterialInsideChangesMaterialAndLastValueWins) {
    StateSnapshot expected = captureState();
    const GLfloat first[4] = {0.1f, 0.2f, 0.3f, 0.4f};
    const GLfloat last[4] = {0.5f, 0.6f, 0.7f, 0.8f};
    glBegin(GL_TRIANGLE_STRIP);
    glMaterialfv(GL_BACK, GL_DIFFUSE, first);
    glVertex3f(0, 0, 0);
    glMaterialfv(GL_BACK, GL_DIFFUSE, last);
    glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, 12.0f);
    glVertex3f(1, 0, 0);
    glMaterialf(GL_FRONT, GL_SHININESS, 99.0f);
    glEnd();
    EXPECT_EQ(errorName(glGetError()), errorName(GL_NO_ERROR));
    EXPECT_EQ(getMaterial(GL_BACK, GL_DIFFUSE, 4), (std::vector<GLfloat>{0.5f, 0.6f, 0.7f, 0.8f}));
    EXPECT_EQ(getMaterial(GL_FRONT, GL_SHININESS, 1), (std::vector<GLfloat>{99.0f}));
    EXPECT_EQ(getMaterial(GL_BACK, GL_SHININESS, 1), (std::vector<GLfloat>{12.0f}));
    expected.set("material.BACK.DIFFUSE", {0.5f, 0.6f, 0.7f, 0.8f});
    expected.set("material.FRONT.SHININESS", {99.0f});
    expected.set("material.BACK.SHININESS", {12.0f});
    EXPECT_TRUE(sameState(expected, captureState())) << "only the materials may change";
}

// After glEnd the illegal commands work again.
TEST_F(BeginEndTest, CommandsWorkAgainAfterEnd) {
    glBegin(GL_POINTS);
    glVertex3f(0, 0, 0);
    glEnd();
    glShadeModel(GL_SMOOTH);
    glLightf(GL_LIGHT5, GL_SPOT_CUTOFF, 60.0f);
    EXPECT_EQ(errorName(glGetError()), errorName(GL_NO_ERROR));
    GLint shade = 0;
    glGetIntegerv(GL_SHADE_MODEL, &shade);
    EXPECT_EQ(shade, GL_SMOOTH);
    GLfloat cutoff = 0;
    glGetLightfv(GL_LIGHT5, GL_SPOT_CUTOFF, &cutoff);
    EXPECT_EQ(cutoff, 60.0f);
}

}  // namespace
}  // namespace glshim::test
