// Display-list semantics: compile-time copies, execution-time state, immediate commands, errors, names, nesting, glCallLists types (GL 2.1 §5.4; glNewList/glCallList(s)/glGenLists man pages).
#include <GL/gl.h>
#include <GL/glext.h>
#include <gtest/gtest.h>

#include <array>
#include <cstring>
#include <functional>
#include <string>
#include <vector>

#include "geometry_helpers.hpp"

namespace glshim::test::geom {
namespace {

const GLenum kNoError = GL_NO_ERROR;
const GLenum kInvalidEnum = GL_INVALID_ENUM;
const GLenum kInvalidValue = GL_INVALID_VALUE;
const GLenum kInvalidOperation = GL_INVALID_OPERATION;

using ListTest = CaptureTest;

// A list that draws one unlit point whose red channel names it.
void definePointList(GLuint name, float red) {
    glNewList(name, GL_COMPILE);
    glBegin(GL_POINTS);
    glColor3f(red, 0.0f, 0.0f);
    glVertex2f(red, 0.0f);
    glEnd();
    glEndList();
}

// The red channels of the captured points, in order.
std::vector<float> pointReds(GlshimContext* ctx) {
    std::vector<float> r;
    for (const Prim& p : takePrims(ctx)) {
        EXPECT_EQ(p.type, static_cast<GLenum>(GL_POINTS));
        r.push_back(p.v[0].color[0]);
    }
    return r;
}

Vec4 currentColor() {
    float c[4];
    glGetFloatv(GL_CURRENT_COLOR, c);
    return {c[0], c[1], c[2], c[3]};
}

// ---- Compile-time and execution-time values --------------------------------------------------

TEST_F(ListTest, VFormArgumentsAreCopiedWhenCompiled) {
    float col[4] = {0.25f, 0.5f, 0.75f, 1.0f};
    float pos[3] = {1.0f, 2.0f, 3.0f};
    float diffuse[4] = {0.1f, 0.2f, 0.3f, 0.4f};
    float lightPos[4] = {4.0f, 5.0f, 6.0f, 1.0f};
    float m[16] = {2, 0, 0, 0, 0, 3, 0, 0, 0, 0, 4, 0, 1, 2, 3, 1};
    GLubyte names[2] = {1, 2};
    definePointList(10, 0.1f);
    definePointList(11, 0.2f);
    definePointList(12, 0.3f);
    glNewList(5, GL_COMPILE);
    glColor4fv(col);
    glBegin(GL_POINTS);
    glVertex3fv(pos);
    glEnd();
    glMaterialfv(GL_FRONT, GL_DIFFUSE, diffuse);
    glLightfv(GL_LIGHT2, GL_POSITION, lightPos);
    glLoadMatrixf(m);
    glListBase(9);
    glCallLists(2, GL_UNSIGNED_BYTE, names);
    glEndList();
    ASSERT_EQ(glGetError(), kNoError);
    col[0] = pos[0] = diffuse[0] = lightPos[0] = m[0] = 9.0f;
    names[0] = names[1] = 3;
    glCallList(5);
    ASSERT_EQ(glGetError(), kNoError);
    const auto got = prims();
    ASSERT_EQ(got.size(), 3u);
    EXPECT_EQ(got[0].v[0].pos, (Vec4{1, 2, 3, 1}));
    EXPECT_EQ(got[0].v[0].color, (Vec4{0.25f, 0.5f, 0.75f, 1.0f}));
    EXPECT_FLOAT_EQ(got[1].v[0].color[0], 0.1f);  // lists 9+1 and 9+2
    EXPECT_FLOAT_EQ(got[2].v[0].color[0], 0.2f);
    float v[4];
    glGetMaterialfv(GL_FRONT, GL_DIFFUSE, v);
    EXPECT_EQ((Vec4{v[0], v[1], v[2], v[3]}), (Vec4{0.1f, 0.2f, 0.3f, 0.4f}));
    glGetLightfv(GL_LIGHT2, GL_POSITION, v);  // transformed by the identity current when the list ran
    EXPECT_EQ((Vec4{v[0], v[1], v[2], v[3]}), (Vec4{4, 5, 6, 1}));
    float mv[16];
    const float wantMv[16] = {2, 0, 0, 0, 0, 3, 0, 0, 0, 0, 4, 0, 1, 2, 3, 1};
    glGetFloatv(GL_MODELVIEW_MATRIX, mv);
    EXPECT_EQ(std::memcmp(mv, wantMv, sizeof mv), 0);
}

// A list records the commands, not the state: what it does not specify comes from the
// current values when it runs, and what it specifies stays current afterwards.
TEST_F(ListTest, UnspecifiedAttributesComeFromTheCurrentValuesAtExecution) {
    glColor3f(1, 0, 0);
    glNewList(1, GL_COMPILE);
    glBegin(GL_TRIANGLES);
    glVertex2f(0, 0);
    glColor3f(0, 0, 1);
    glVertex2f(1, 0);
    glVertex2f(0, 1);
    glEnd();
    glEndList();
    EXPECT_EQ(currentColor(), (Vec4{1, 0, 0, 1})) << "GL_COMPILE does not execute glColor";
    glColor3f(0, 1, 0);
    glCallList(1);
    const auto got = prims();
    ASSERT_EQ(got.size(), 1u);
    for (const Vtx& v : got[0].v) {
        const Vec4 want = v.pos[0] == 0.0f && v.pos[1] == 0.0f ? Vec4{0, 1, 0, 1} : Vec4{0, 0, 1, 1};
        EXPECT_EQ(v.color, want) << str(v.pos);
    }
    EXPECT_EQ(currentColor(), (Vec4{0, 0, 1, 1}));
}

// glLight(GL_POSITION) in a list is transformed by the modelview current when it executes.
TEST_F(ListTest, LightPositionInAListUsesTheModelviewAtExecution) {
    glNewList(1, GL_COMPILE);
    const float p[4] = {1, 2, 3, 1};
    glLightfv(GL_LIGHT0, GL_POSITION, p);
    glEndList();
    glTranslatef(10, 0, 0);
    glCallList(1);
    float v[4];
    glGetLightfv(GL_LIGHT0, GL_POSITION, v);
    EXPECT_EQ((Vec4{v[0], v[1], v[2], v[3]}), (Vec4{11, 2, 3, 1}));
}

// Every state command glshim owns, recorded in order, leaves the state the same sequence
// leaves when called directly.
TEST_F(ListTest, StateCommandsReplayInOrder) {
    const float lpos[4] = {1, 2, 3, 1}, ldir[3] = {0, -1, -1}, amb[4] = {0.3f, 0.1f, 0.2f, 1.0f};
    const float diff[4] = {0.5f, 0.6f, 0.7f, 0.8f}, mm[16] = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0.5f, 0, 0, 1};
    const GLint lamb[4] = {0x10000000, 0x20000000, 0x30000000, 0x7fffffff};
    const double dm[16] = {1, 0, 0, 0, 0, 2, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1};
    auto commands = [&] {
        glMatrixMode(GL_PROJECTION);
        glLoadIdentity();
        glFrustum(-1, 1, -1, 1, 1, 20);
        glMatrixMode(GL_MODELVIEW);
        glLoadIdentity();
        glTranslatef(0, 0, -5);
        glRotatef(30, 0, 1, 0);
        glPushMatrix();
        glScalef(2, 2, 2);
        glLightfv(GL_LIGHT2, GL_POSITION, lpos);
        glPopMatrix();
        glLightfv(GL_LIGHT2, GL_SPOT_DIRECTION, ldir);
        glLightf(GL_LIGHT2, GL_SPOT_CUTOFF, 40);
        glLighti(GL_LIGHT2, GL_SPOT_EXPONENT, 3);
        glLightiv(GL_LIGHT1, GL_AMBIENT, lamb);
        glEnable(GL_LIGHTING);
        glEnable(GL_LIGHT2);
        glLightModelfv(GL_LIGHT_MODEL_AMBIENT, amb);
        glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_TRUE);
        glLightModelf(GL_LIGHT_MODEL_LOCAL_VIEWER, 1.0f);
        glMaterialfv(GL_BACK, GL_DIFFUSE, diff);
        glMateriali(GL_FRONT, GL_SHININESS, 17);
        glColorMaterial(GL_FRONT, GL_EMISSION);
        glEnable(GL_COLOR_MATERIAL);
        glColor3f(0.2f, 0.4f, 0.6f);
        glPushAttrib(GL_LIGHTING_BIT);
        glDisable(GL_LIGHT2);
        glShadeModel(GL_FLAT);
        glColor3f(0.9f, 0.9f, 0.9f);
        glPopAttrib();
        glFrontFace(GL_CW);
        glViewport(1, 2, 30, 40);
        glDepthRange(0.25, 0.75);
        glNormal3f(0, 1, 0);
        glSecondaryColor3f(0.1f, 0.2f, 0.3f);
        glTexCoord2f(3, 4);
        glEdgeFlag(GL_FALSE);
        glMultMatrixf(mm);
        glMultTransposeMatrixd(dm);
        glEnable(GL_NORMALIZE);
        glEnable(GL_RESCALE_NORMAL);
        glDisable(GL_RESCALE_NORMAL);
        glListBase(7);
        glPushMatrix();
        glLoadTransposeMatrixd(dm);
        glOrtho(-2, 2, -2, 2, -2, 2);
        glPopMatrix();
        glLoadMatrixd(dm);
        glMultMatrixd(dm);
        glLoadTransposeMatrixf(mm);
        glMultTransposeMatrixf(mm);
        glTranslated(1, 2, 3);
        glScaled(1, 2, 1);
        glRotated(45, 1, 0, 0);
        glLightModeliv(GL_LIGHT_MODEL_AMBIENT, lamb);
        glMaterialiv(GL_FRONT, GL_AMBIENT, lamb);
        glLightfv(GL_LIGHT1, GL_POSITION, lpos);  // under the modelview built above
        glColor4ub(10, 20, 30, 40);
        glDisable(GL_COLOR_MATERIAL);
        glColor3f(0.5f, 0.5f, 0.5f);
    };
    for (GLenum mode : {GL_COMPILE, GL_COMPILE_AND_EXECUTE}) {
        SCOPED_TRACE(mode == GL_COMPILE ? "GL_COMPILE" : "GL_COMPILE_AND_EXECUTE");
        glshimDestroyContext(ref_);
        GlshimContextDesc d{GLSHIM_BACKEND_NULL, 64, 64};
        ref_ = glshimCreateContext(&d);
        onRef(commands);
        glshimDestroyContext(cap_);
        GlshimContextDesc c{GLSHIM_BACKEND_CAPTURE, 64, 64};
        cap_ = glshimCreateContext(&c);
        glshimMakeCurrent(cap_);
        glNewList(3, mode);
        commands();
        glEndList();
        ASSERT_EQ(glGetError(), kNoError);
        if (mode == GL_COMPILE) {
            // Nothing ran yet.
            GLint depth = -1;
            glGetIntegerv(GL_MODELVIEW_STACK_DEPTH, &depth);
            EXPECT_EQ(depth, 1);
            EXPECT_FALSE(glIsEnabled(GL_LIGHTING));
            glCallList(3);
        }
        ASSERT_EQ(glGetError(), kNoError);
        // Compare every queried value between the list's context and the direct one.
        auto query = [](std::vector<float>* out) {
            for (GLenum pname : {GL_MODELVIEW_MATRIX, GL_PROJECTION_MATRIX}) {
                float v[16];
                glGetFloatv(pname, v);
                out->insert(out->end(), v, v + 16);
            }
            for (GLenum pname : {GL_CURRENT_COLOR, GL_CURRENT_SECONDARY_COLOR, GL_CURRENT_TEXTURE_COORDS,
                                 GL_LIGHT_MODEL_AMBIENT, GL_VIEWPORT}) {
                float v[4];
                glGetFloatv(pname, v);
                out->insert(out->end(), v, v + 4);
            }
            for (GLenum pname : {GL_CURRENT_NORMAL}) {
                float v[3];
                glGetFloatv(pname, v);
                out->insert(out->end(), v, v + 3);
            }
            for (GLenum pname : {GL_DEPTH_RANGE}) {
                float v[2];
                glGetFloatv(pname, v);
                out->insert(out->end(), v, v + 2);
            }
            for (GLenum pname : {GL_EDGE_FLAG, GL_MODELVIEW_STACK_DEPTH, GL_MATRIX_MODE, GL_LIGHT_MODEL_TWO_SIDE,
                                 GL_LIGHT_MODEL_LOCAL_VIEWER, GL_SHADE_MODEL, GL_FRONT_FACE, GL_COLOR_MATERIAL_FACE,
                                 GL_COLOR_MATERIAL_PARAMETER, GL_LIST_BASE, GL_ATTRIB_STACK_DEPTH}) {
                float v = -1;
                glGetFloatv(pname, &v);
                out->push_back(v);
            }
            for (GLenum cap : {GL_LIGHTING, GL_LIGHT1, GL_LIGHT2, GL_COLOR_MATERIAL, GL_NORMALIZE, GL_RESCALE_NORMAL})
                out->push_back(glIsEnabled(cap));
            for (GLenum face : {GL_FRONT, GL_BACK})
                for (GLenum pname : {GL_AMBIENT, GL_DIFFUSE, GL_SPECULAR, GL_EMISSION, GL_SHININESS}) {
                    float v[4] = {};
                    glGetMaterialfv(face, pname, v);
                    out->insert(out->end(), v, v + 4);
                }
            for (GLenum light : {GL_LIGHT1, GL_LIGHT2})
                for (GLenum pname : {GL_AMBIENT, GL_POSITION, GL_SPOT_DIRECTION, GL_SPOT_EXPONENT, GL_SPOT_CUTOFF}) {
                    float v[4] = {};
                    glGetLightfv(light, pname, v);
                    out->insert(out->end(), v, v + 4);
                }
            EXPECT_EQ(glGetError(), kNoError);
        };
        std::vector<float> got, direct;
        query(&got);
        onRef([&] { query(&direct); });
        ASSERT_EQ(got.size(), direct.size());
        for (std::size_t i = 0; i < got.size(); ++i) EXPECT_EQ(got[i], direct[i]) << "value " << i;
    }
}

// Every vertex, attribute and material entry point inside a Begin/End, recorded, replays to
// the same lit primitives and current values as issued directly.
TEST_F(ListTest, EveryGeometryEntryPointRecordsLikeImmediateMode) {
    const GLshort sv[4] = {1, -2, 3, 2};
    const GLint iv[4] = {-4, 5, -6, 3};
    const GLfloat fv[4] = {0.5f, -0.25f, 0.75f, 1.5f};
    const GLdouble dv[4] = {-0.125, 0.375, -0.625, 2.0};
    const GLbyte bv[4] = {10, -20, 30, 127};
    const GLubyte ubv[4] = {200, 100, 50, 255};
    const GLushort usv[4] = {60000, 30000, 1000, 65535};
    const GLuint uiv[4] = {0x80000000u, 0x40000000u, 0xffffffffu, 0xffffffffu};
    const GLint matColor[4] = {0x7fffffff, 0x20000000, 0x10000000, 0x7fffffff};
    const GLfloat matSpec[4] = {0.6f, 0.5f, 0.4f, 1.0f};
    const GLboolean no = GL_FALSE;
    // clang-format off
    auto block = [&] {
        glBegin(GL_TRIANGLES);
        glColor3b(10, 20, 30);        glNormal3b(1, 2, 100);       glTexCoord1s(1);      glVertex2s(1, 2);
        glColor3bv(bv);               glNormal3bv(bv);             glTexCoord1sv(sv);    glVertex2sv(sv);
        glColor3d(0.1, 0.2, 0.3);     glNormal3d(0.1, 0.2, 0.9);   glTexCoord1i(2);      glVertex2i(3, 4);
        glColor3dv(dv);               glNormal3dv(dv);             glTexCoord1iv(iv);    glVertex2iv(iv);
        glColor3f(0.4f, 0.5f, 0.6f);  glNormal3f(0.3f, 0.1f, 0.8f); glTexCoord1f(0.5f);  glVertex2f(0.5f, 0.25f);
        glColor3fv(fv);               glNormal3fv(fv);             glTexCoord1fv(fv);    glVertex2fv(fv);
        glColor3i(1 << 29, 1 << 30, 7); glNormal3i(1 << 28, 0, 1 << 30); glTexCoord1d(0.25); glVertex2d(0.125, 0.5);
        glColor3iv(iv);               glNormal3iv(iv);             glTexCoord1dv(dv);    glVertex2dv(dv);
        glColor3s(100, 200, 300);     glNormal3s(100, -200, 3000); glTexCoord2s(1, 2);   glVertex3s(1, 2, 3);
        glColor3sv(sv);               glNormal3sv(sv);             glTexCoord2sv(sv);    glVertex3sv(sv);
        glColor3ub(1, 2, 3);          glTexCoord2i(3, 4);          glVertex3i(5, 6, 7);
        glColor3ubv(ubv);             glTexCoord2iv(iv);           glVertex3iv(iv);
        glColor3ui(1u << 31, 3u, 1u << 30); glTexCoord2f(0.5f, 0.25f); glVertex3f(0.5f, 0.25f, 0.125f);
        glColor3uiv(uiv);             glTexCoord2fv(fv);           glVertex3fv(fv);
        glColor3us(1000, 2000, 3000); glTexCoord2d(1.5, 2.5);      glVertex3d(1.5, 2.5, 3.5);
        glColor3usv(usv);             glTexCoord2dv(dv);           glVertex3dv(dv);
        glColor4b(1, 2, 3, 4);        glTexCoord3s(1, 2, 3);       glVertex4s(1, 2, 3, 4);
        glColor4bv(bv);               glTexCoord3sv(sv);           glVertex4sv(sv);
        glColor4d(0.1, 0.2, 0.3, 0.4); glTexCoord3i(1, 2, 3);      glVertex4i(1, 2, 3, 5);
        glColor4dv(dv);               glTexCoord3iv(iv);           glVertex4iv(iv);
        glColor4f(0.9f, 0.8f, 0.7f, 0.6f); glTexCoord3f(0.1f, 0.2f, 0.3f); glVertex4f(0.1f, 0.2f, 0.3f, 2.0f);
        glColor4fv(fv);               glTexCoord3fv(fv);           glVertex4fv(fv);
        glColor4i(1, 2, 3, 4);        glTexCoord3d(0.1, 0.2, 0.3); glVertex4d(0.1, 0.2, 0.3, 3.0);
        glColor4iv(iv);               glTexCoord3dv(dv);           glVertex4dv(dv);
        glColor4s(10, 20, 30, 40); glTexCoord4s(1, 2, 3, 4); glSecondaryColor3b(1, 2, 3); glVertex2f(0.1f, 0.9f);
        glColor4sv(sv); glTexCoord4sv(sv); glSecondaryColor3bv(bv); glVertex2f(0.2f, 0.9f);
        glColor4ub(1, 2, 3, 4); glTexCoord4i(1, 2, 3, 4); glSecondaryColor3d(0.1, 0.2, 0.3); glVertex2f(0.3f, 0.9f);
        glColor4ubv(ubv); glTexCoord4iv(iv); glSecondaryColor3dv(dv); glVertex2f(0.4f, 0.9f);
        glColor4ui(1, 2, 3, 4); glTexCoord4f(1, 2, 3, 4); glSecondaryColor3f(0.4f, 0.5f, 0.6f); glVertex2f(0.5f, 0.9f);
        glColor4uiv(uiv); glTexCoord4fv(fv); glSecondaryColor3fv(fv); glVertex2f(0.6f, 0.9f);
        glColor4us(1, 2, 3, 4); glTexCoord4d(1, 2, 3, 4); glSecondaryColor3i(1, 2, 3); glVertex2f(0.7f, 0.9f);
        glColor4usv(usv); glTexCoord4dv(dv); glSecondaryColor3iv(iv); glVertex2f(0.8f, 0.9f);
        glEdgeFlag(0); glSecondaryColor3s(1, 2, 3); glMaterialf(GL_FRONT, GL_SHININESS, 30); glVertex2f(0.9f, 0.9f);
        glEdgeFlagv(&no); glSecondaryColor3sv(sv); glMateriali(GL_BACK, GL_SHININESS, 60); glVertex2f(0.9f, 0.8f);
        glSecondaryColor3ub(1, 2, 3); glMaterialfv(GL_FRONT_AND_BACK, GL_SPECULAR, matSpec); glVertex2f(0.9f, 0.7f);
        glSecondaryColor3ubv(ubv); glMaterialiv(GL_BACK, GL_EMISSION, matColor); glVertex2f(0.9f, 0.6f);
        glSecondaryColor3ui(1, 2, 3); glEdgeFlag(GL_TRUE); glVertex2f(0.9f, 0.5f);
        glSecondaryColor3uiv(uiv);    glVertex2f(0.9f, 0.4f);
        glSecondaryColor3us(1, 2, 3); glVertex2f(0.9f, 0.3f);
        glSecondaryColor3usv(usv);    glVertex2f(0.9f, 0.2f);
        glEnd();
    };
    // clang-format on
    auto reset = [] {
        glEnable(GL_LIGHTING);
        glEnable(GL_LIGHT0);
        glEnable(GL_COLOR_MATERIAL);
        glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_TRUE);
        glLightModeli(GL_LIGHT_MODEL_COLOR_CONTROL, GL_SEPARATE_SPECULAR_COLOR);
        const float zero[4] = {0, 0, 0, 1}, spec[4] = {0.2f, 0.2f, 0.2f, 1};
        glMaterialfv(GL_FRONT_AND_BACK, GL_SPECULAR, spec);
        glMaterialfv(GL_FRONT_AND_BACK, GL_EMISSION, zero);
        glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, 5.0f);
        glColor4f(1, 1, 1, 1);
        glNormal3f(0, 0, 1);
        glTexCoord4f(0, 0, 0, 1);
        glSecondaryColor3f(0, 0, 0);
        glEdgeFlag(GL_TRUE);
    };
    auto current = [] {
        std::vector<float> v(15 + 20);
        glGetFloatv(GL_CURRENT_COLOR, &v[0]);
        glGetFloatv(GL_CURRENT_SECONDARY_COLOR, &v[4]);
        glGetFloatv(GL_CURRENT_NORMAL, &v[8]);
        glGetFloatv(GL_CURRENT_TEXTURE_COORDS, &v[11]);
        glGetFloatv(GL_EDGE_FLAG, &v[15]);
        glGetMaterialfv(GL_FRONT, GL_SHININESS, &v[16]);
        glGetMaterialfv(GL_BACK, GL_SHININESS, &v[17]);
        glGetMaterialfv(GL_BACK, GL_EMISSION, &v[18]);
        glGetMaterialfv(GL_FRONT, GL_SPECULAR, &v[22]);
        glGetMaterialfv(GL_FRONT, GL_DIFFUSE, &v[26]);
        return v;
    };
    reset();
    block();
    ASSERT_EQ(glGetError(), kNoError);
    const std::vector<Prim> want = prims();
    const std::vector<float> wantCurrent = current();
    ASSERT_EQ(want.size(), 13u);  // 40 vertices
    for (GLenum mode : {GL_COMPILE, GL_COMPILE_AND_EXECUTE}) {
        SCOPED_TRACE(mode == GL_COMPILE ? "GL_COMPILE" : "GL_COMPILE_AND_EXECUTE");
        reset();
        glNewList(1, mode);
        block();
        glEndList();
        ASSERT_EQ(glGetError(), kNoError);
        if (mode == GL_COMPILE_AND_EXECUTE) {
            EXPECT_EQ(prims(), want);
            EXPECT_EQ(current(), wantCurrent);
        }
        reset();
        glCallList(1);
        ASSERT_EQ(glGetError(), kNoError);
        EXPECT_EQ(prims(), want);
        EXPECT_EQ(current(), wantCurrent);
    }
}

TEST_F(ListTest, CompileAndExecuteRecordsACallNotTheCalledCommands) {
    definePointList(1, 0.1f);
    glNewList(2, GL_COMPILE_AND_EXECUTE);
    glCallList(1);
    glEndList();
    EXPECT_EQ(pointReds(cap_), (std::vector<float>{0.1f}));
    definePointList(1, 0.3f);
    glCallList(2);
    EXPECT_EQ(pointReds(cap_), (std::vector<float>{0.3f}));
    EXPECT_EQ(glGetError(), kNoError);
}

// ---- Commands that execute immediately while compiling -------------------------------------

TEST_F(ListTest, QueriesAndListManagementExecuteImmediatelyWhileCompiling) {
    const GLuint list = glGenLists(1);  // in use, so glGenLists below cannot hand it out again
    glShadeModel(0x1234);               // an error pending from before
    definePointList(20, 0.2f);
    glColor3f(0.5f, 0.5f, 0.5f);
    glNewList(list, GL_COMPILE);
    EXPECT_EQ(glGetError(), kInvalidEnum) << "glGetError runs now";
    EXPECT_EQ(glGetError(), kNoError);
    glEnable(GL_LIGHTING);
    EXPECT_FALSE(glIsEnabled(GL_LIGHTING)) << "glIsEnabled runs now, glEnable was only compiled";
    glColor3f(1, 0, 0);
    EXPECT_EQ(currentColor(), (Vec4{0.5f, 0.5f, 0.5f, 1.0f}));
    float amb[4] = {};
    glGetMaterialfv(GL_FRONT, GL_AMBIENT, amb);
    EXPECT_FLOAT_EQ(amb[0], 0.2f);
    glGetLightfv(GL_LIGHT0, GL_DIFFUSE, amb);
    EXPECT_FLOAT_EQ(amb[0], 1.0f);
    GLint index = -1, listMode = -1;
    glGetIntegerv(GL_LIST_INDEX, &index);
    glGetIntegerv(GL_LIST_MODE, &listMode);
    EXPECT_EQ(index, static_cast<GLint>(list));
    EXPECT_EQ(listMode, GL_COMPILE);
    const GLuint fresh = glGenLists(2);
    EXPECT_NE(fresh, 0u);
    EXPECT_TRUE(glIsList(fresh)) << "glGenLists ran now";
    EXPECT_TRUE(glIsList(20));
    glDeleteLists(20, 1);
    EXPECT_FALSE(glIsList(20)) << "glDeleteLists ran now";
    glEndList();
    EXPECT_EQ(glGetError(), kNoError);
    EXPECT_EQ(glshimCaptureCount(cap_), 0);

    // Replaying the list repeats none of them.
    definePointList(20, 0.2f);
    glDeleteLists(fresh, 2);
    glCallList(list);
    EXPECT_EQ(glGetError(), kNoError);
    EXPECT_TRUE(glIsList(20));
    EXPECT_FALSE(glIsList(fresh));
    EXPECT_TRUE(glIsEnabled(GL_LIGHTING));
    EXPECT_EQ(currentColor(), (Vec4{1, 0, 0, 1}));
}

TEST_F(ListTest, ListIndexAndListModeQueries) {
    GLint v[2] = {-1, -1};
    glGetIntegerv(GL_LIST_INDEX, &v[0]);
    glGetIntegerv(GL_LIST_MODE, &v[1]);
    EXPECT_EQ(v[0], 0);
    EXPECT_EQ(v[1], 0);
    for (GLenum mode : {GL_COMPILE, GL_COMPILE_AND_EXECUTE}) {
        glNewList(77, mode);
        glGetIntegerv(GL_LIST_INDEX, &v[0]);
        glGetIntegerv(GL_LIST_MODE, &v[1]);
        float f[2] = {};
        glGetFloatv(GL_LIST_INDEX, &f[0]);
        glGetFloatv(GL_LIST_MODE, &f[1]);
        glEndList();
        EXPECT_EQ(v[0], 77);
        EXPECT_EQ(v[1], static_cast<GLint>(mode));
        EXPECT_EQ(f[0], 77.0f);
        EXPECT_EQ(f[1], static_cast<float>(mode));
        glGetIntegerv(GL_LIST_INDEX, &v[0]);
        glGetIntegerv(GL_LIST_MODE, &v[1]);
        EXPECT_EQ(v[0], 0);
        EXPECT_EQ(v[1], 0);
    }
    GLint maxNesting = 0;
    glGetIntegerv(GL_MAX_LIST_NESTING, &maxNesting);
    EXPECT_GE(maxNesting, 64);
}

// ---- Errors --------------------------------------------------------------------------------

TEST_F(ListTest, NewListAndEndListErrors) {
    glNewList(0, GL_COMPILE);
    EXPECT_EQ(glGetError(), kInvalidValue);
    glNewList(1, GL_COMPILE + 7);
    EXPECT_EQ(glGetError(), kInvalidEnum);
    GLint index = -1;
    glGetIntegerv(GL_LIST_INDEX, &index);
    EXPECT_EQ(index, 0) << "failed glNewList starts nothing";
    glEndList();
    EXPECT_EQ(glGetError(), kInvalidOperation) << "glEndList without glNewList";

    // glNewList while compiling: the error is immediate, the open list keeps compiling.
    glNewList(1, GL_COMPILE);
    glBegin(GL_POINTS);
    glVertex2f(0.5f, 0.5f);
    glEnd();
    glNewList(2, GL_COMPILE);
    EXPECT_EQ(glGetError(), kInvalidOperation);
    glGetIntegerv(GL_LIST_INDEX, &index);
    EXPECT_EQ(index, 1);
    glBegin(GL_POINTS);
    glVertex2f(0.25f, 0.25f);
    glEnd();
    glEndList();
    EXPECT_EQ(glGetError(), kNoError);
    EXPECT_FALSE(glIsList(2));
    glCallList(1);
    EXPECT_EQ(glGetError(), kNoError) << "the failed glNewList was not recorded";
    EXPECT_EQ(prims().size(), 2u);

    // Between Begin and End.
    glBegin(GL_POINTS);
    glNewList(3, GL_COMPILE);
    glEnd();
    EXPECT_EQ(glGetError(), kInvalidOperation);
    EXPECT_FALSE(glIsList(3));
    glNewList(3, GL_COMPILE_AND_EXECUTE);
    glBegin(GL_POINTS);
    glEndList();  // the executed glBegin is open
    glEnd();
    EXPECT_EQ(glGetError(), kInvalidOperation);
    glGetIntegerv(GL_LIST_INDEX, &index);
    EXPECT_EQ(index, 3) << "the failed glEndList left list 3 open";
    glEndList();
    EXPECT_EQ(glGetError(), kNoError);
    EXPECT_TRUE(glIsList(3));
}

TEST_F(ListTest, GenListsDeleteListsAndIsList) {
    EXPECT_EQ(glGenLists(0), 0u);
    EXPECT_EQ(glGetError(), kNoError);
    EXPECT_EQ(glGenLists(-1), 0u);
    EXPECT_EQ(glGetError(), kInvalidValue);
    EXPECT_FALSE(glIsList(0));
    EXPECT_FALSE(glIsList(12345));

    const GLuint a = glGenLists(3);
    ASSERT_NE(a, 0u);
    // glGenLists creates empty lists: the names are in use.
    for (GLuint k = 0; k < 3; ++k) EXPECT_TRUE(glIsList(a + k));
    glCallList(a + 1);  // empty: draws nothing, no error
    EXPECT_EQ(glGetError(), kNoError);
    const GLuint b = glGenLists(4);
    ASSERT_NE(b, 0u);
    EXPECT_TRUE(b + 3 < a || b > a + 2) << "new names overlap names in use";
    glNewList(a + 1, GL_COMPILE);
    glEndList();
    EXPECT_TRUE(glIsList(a + 1));
    // A name need not come from glGenLists.
    definePointList(5000, 0.5f);
    EXPECT_TRUE(glIsList(5000));
    const GLuint c = glGenLists(1);
    EXPECT_NE(c, 5000u);

    glDeleteLists(a, -1);
    EXPECT_EQ(glGetError(), kInvalidValue);
    EXPECT_TRUE(glIsList(a));
    glDeleteLists(a, 0);
    EXPECT_EQ(glGetError(), kNoError);
    EXPECT_TRUE(glIsList(a));
    glDeleteLists(a, 3);
    glDeleteLists(4990, 20);  // unused names in the range are ignored
    EXPECT_EQ(glGetError(), kNoError);
    for (GLuint k = 0; k < 3; ++k) EXPECT_FALSE(glIsList(a + k));
    EXPECT_FALSE(glIsList(5000));
    glCallList(5000);
    EXPECT_EQ(glGetError(), kNoError) << "calling a deleted list is ignored";
    EXPECT_TRUE(prims().empty());

    // None of them between Begin and End.
    glBegin(GL_POINTS);
    EXPECT_EQ(glGenLists(1), 0u);
    glEnd();
    EXPECT_EQ(glGetError(), kInvalidOperation);
    glBegin(GL_POINTS);
    glDeleteLists(b, 1);
    glEnd();
    EXPECT_EQ(glGetError(), kInvalidOperation);
    EXPECT_TRUE(glIsList(b));
    glBegin(GL_POINTS);
    EXPECT_FALSE(glIsList(b));
    glEnd();
    EXPECT_EQ(glGetError(), kInvalidOperation);
}

// "Errors generated by commands in a display list are generated when the list is executed. If
// the list is created in GL_COMPILE mode, errors are not generated until the list is executed."
TEST_F(ListTest, ErrorsOfCompiledCommandsAriseWhenTheListExecutes) {
    static const float kWhite[4] = {1, 1, 1, 1};
    static const GLubyte kBytes[8] = {};
    const std::vector<std::pair<std::function<void()>, GLenum>> bad = {
        {[] { glLightf(GL_LIGHT0, GL_SPOT_EXPONENT, 200.0f); }, kInvalidValue},
        {[] { glMaterialf(GL_FRONT, GL_SHININESS, -1.0f); }, kInvalidValue},
        {[] { glShadeModel(GL_LINE); }, kInvalidEnum},
        {[] { glColor3fv(nullptr); }, kInvalidValue},
        {[] { glLightfv(GL_LIGHT0 + 9, GL_DIFFUSE, kWhite); }, kInvalidEnum},
        {[] { glMatrixMode(GL_COLOR); }, kInvalidEnum},
        {[] { glPopMatrix(); }, static_cast<GLenum>(GL_STACK_UNDERFLOW)},
        {[] { glEnd(); }, kInvalidOperation},
        {[] { glBegin(GL_POLYGON + 1); }, kInvalidEnum},
        {[] { glCallLists(-1, GL_UNSIGNED_BYTE, nullptr); }, kInvalidValue},
        {[] { glCallLists(1, GL_DOUBLE, kBytes); }, kInvalidEnum},
    };
    for (std::size_t i = 0; i < bad.size(); ++i) {
        SCOPED_TRACE("command " + std::to_string(i));
        glNewList(1, GL_COMPILE);
        bad[i].first();
        glEndList();
        EXPECT_EQ(glGetError(), kNoError) << "no error while compiling";
        glCallList(1);
        EXPECT_EQ(glGetError(), bad[i].second);
        glCallList(1);
        EXPECT_EQ(glGetError(), bad[i].second) << "again on every execution";
        glNewList(2, GL_COMPILE_AND_EXECUTE);
        bad[i].first();
        EXPECT_EQ(glGetError(), bad[i].second) << "GL_COMPILE_AND_EXECUTE executes it now";
        glEndList();
        EXPECT_EQ(glGetError(), kNoError);
    }
    // The failing commands changed nothing.
    float v[4];
    glGetLightfv(GL_LIGHT0, GL_SPOT_EXPONENT, v);
    EXPECT_EQ(v[0], 0.0f);
    glGetMaterialfv(GL_FRONT, GL_SHININESS, v);
    EXPECT_EQ(v[0], 0.0f);
    GLint shade = 0;
    glGetIntegerv(GL_SHADE_MODEL, &shade);
    EXPECT_EQ(shade, GL_SMOOTH);
    EXPECT_EQ(currentColor(), (Vec4{1, 1, 1, 1}));
}

// Commands illegal between Begin and End fail when the list runs them there; the vertices
// around them are still drawn.
TEST_F(ListTest, IllegalCommandsInARecordedBeginEndFailAtExecution) {
    glNewList(1, GL_COMPILE);
    glBegin(GL_POINTS);
    glVertex2f(0, 0);
    glEnable(GL_LIGHTING);
    glShadeModel(GL_FLAT);
    glVertex2f(1, 0);
    glEnd();
    glEndList();
    EXPECT_EQ(glGetError(), kNoError);
    glCallList(1);
    EXPECT_EQ(glGetError(), kInvalidOperation);
    EXPECT_FALSE(glIsEnabled(GL_LIGHTING));
    GLint shade = 0;
    glGetIntegerv(GL_SHADE_MODEL, &shade);
    EXPECT_EQ(shade, GL_SMOOTH);
    EXPECT_EQ(prims().size(), 2u);
}

// ---- Names, nesting, calls by name ---------------------------------------------------------

// Lists are called by name when they run: redefining or deleting a called list changes what
// a list calling it does.
TEST_F(ListTest, ListsCallListsByNameAtExecution) {
    definePointList(2, 0.2f);
    glNewList(1, GL_COMPILE);
    glCallList(2);
    glCallList(3);  // not defined yet
    glEndList();
    glCallList(1);
    EXPECT_EQ(pointReds(cap_), (std::vector<float>{0.2f}));
    definePointList(3, 0.3f);
    glCallList(1);
    EXPECT_EQ(pointReds(cap_), (std::vector<float>{0.2f, 0.3f}));
    definePointList(2, 0.4f);
    glCallList(1);
    EXPECT_EQ(pointReds(cap_), (std::vector<float>{0.4f, 0.3f}));
    glDeleteLists(2, 1);
    glCallList(1);
    EXPECT_EQ(pointReds(cap_), (std::vector<float>{0.3f}));
    EXPECT_EQ(glGetError(), kNoError);
    definePointList(2, 0.5f);
    glCallList(1);
    EXPECT_EQ(pointReds(cap_), (std::vector<float>{0.5f, 0.3f}));
}

// Deleting a list that a list under construction calls, or the list under construction
// itself: the call is by name, and glEndList defines the new list.
TEST_F(ListTest, DeletingAReferencedListWhileCompiling) {
    definePointList(2, 0.2f);
    glNewList(1, GL_COMPILE);
    glCallList(2);
    glDeleteLists(2, 1);  // executes now
    glCallList(2);
    glDeleteLists(1, 1);
    glEndList();
    EXPECT_EQ(glGetError(), kNoError);
    EXPECT_TRUE(glIsList(1));
    glCallList(1);
    EXPECT_TRUE(pointReds(cap_).empty());
    definePointList(2, 0.6f);
    glCallList(1);
    EXPECT_EQ(pointReds(cap_), (std::vector<float>{0.6f, 0.6f}));
}

// "If a display list with name list already exists, it is replaced only when glEndList is
// called": while list 1 is being redefined under GL_COMPILE_AND_EXECUTE, calling it runs the
// old definition. The new definition calls itself, which the nesting limit ends.
TEST_F(ListTest, ListIsReplacedOnlyAtEndList) {
    definePointList(1, 0.1f);
    glNewList(1, GL_COMPILE_AND_EXECUTE);
    glCallList(1);
    EXPECT_EQ(pointReds(cap_), (std::vector<float>{0.1f})) << "the old list 1 ran";
    glEndList();
    glCallList(1);
    EXPECT_EQ(glGetError(), kNoError);
    EXPECT_TRUE(pointReds(cap_).empty());
}

// A chain longer than GL_MAX_LIST_NESTING: each list draws a point, then calls the next.
// Execution stops at the nesting limit, silently.
TEST_F(ListTest, NestingStopsAtMaxListNesting) {
    GLint maxNesting = 0;
    glGetIntegerv(GL_MAX_LIST_NESTING, &maxNesting);
    ASSERT_EQ(maxNesting, 64);
    constexpr GLuint kChain = 70;
    const GLuint base = glGenLists(static_cast<GLsizei>(kChain));
    for (GLuint k = 0; k < kChain; ++k) {
        glNewList(base + k, GL_COMPILE);
        glBegin(GL_POINTS);
        glVertex2f(static_cast<float>(k), 0.0f);
        glEnd();
        glCallList(base + k + 1);
        glEndList();
    }
    glCallList(base);
    EXPECT_EQ(glGetError(), kNoError);
    auto got = prims();
    ASSERT_EQ(got.size(), static_cast<std::size_t>(maxNesting));
    for (std::size_t k = 0; k < got.size(); ++k) EXPECT_EQ(got[k].v[0].pos[0], static_cast<float>(k));
    // Entered further down, the chain ends (at an undefined name) before the limit.
    glCallList(base + 10);
    EXPECT_EQ(prims().size(), static_cast<std::size_t>(kChain - 10));
}

TEST_F(ListTest, SelfCallingListRunsToTheNestingLimit) {
    glNewList(9, GL_COMPILE);
    glBegin(GL_POINTS);
    glVertex2f(0, 0);
    glEnd();
    glCallList(9);
    glEndList();
    glCallList(9);
    EXPECT_EQ(glGetError(), kNoError);
    EXPECT_EQ(prims().size(), 64u);
    // Through glCallLists too.
    glNewList(9, GL_COMPILE);
    glBegin(GL_POINTS);
    glVertex2f(0, 0);
    glEnd();
    const GLuint self = 9;
    glCallLists(1, GL_UNSIGNED_INT, &self);
    glEndList();
    glCallList(9);
    EXPECT_EQ(glGetError(), kNoError);
    EXPECT_EQ(prims().size(), 64u);
}

// ---- glCallLists ---------------------------------------------------------------------------

// Each type's offsets, added to the list base (the names called are base + offset, mod 2^32).
TEST_F(ListTest, CallListsInterpretsEveryTypeWithTheListBase) {
    // Names that make the multi-byte types use every byte.
    const GLuint n0 = 0x010203u, n1 = 0x010280u, n2 = 0x0a0b0cu;
    definePointList(n0, 0.1f);
    definePointList(n1, 0.2f);
    definePointList(n2, 0.3f);
    const std::vector<float> all = {0.3f, 0.1f, 0.2f};   // n2, n0, n1
    const std::vector<float> near = {0.1f, 0.2f, 0.1f};  // n0, n1, n0
    auto run = [&](GLenum type, const void* data, GLuint base) {
        glListBase(base);
        glCallLists(3, type, data);
        EXPECT_EQ(glGetError(), kNoError);
        return pointReds(cap_);
    };
    const GLubyte ub[3] = {125, 0, 200};  // n0 + 200 is no list: ignored
    EXPECT_EQ(run(GL_UNSIGNED_BYTE, ub, n0), (std::vector<float>{0.2f, 0.1f})) << "GL_UNSIGNED_BYTE";
    const GLbyte sb[3] = {-125, 0, -125};
    EXPECT_EQ(run(GL_BYTE, sb, n1), near) << "GL_BYTE (signed offsets)";
    const GLushort us[3] = {10, 135, 10};
    EXPECT_EQ(run(GL_UNSIGNED_SHORT, us, n0 - 10), near) << "GL_UNSIGNED_SHORT";
    const GLshort ss[3] = {-1000, -875, -1000};
    EXPECT_EQ(run(GL_SHORT, ss, n0 + 1000), near) << "GL_SHORT";
    const GLuint ui[3] = {n2, n0, n1};
    EXPECT_EQ(run(GL_UNSIGNED_INT, ui, 0), all) << "GL_UNSIGNED_INT";
    const GLint si[3] = {-5, static_cast<GLint>(n0) - static_cast<GLint>(n2 + 5),
                         static_cast<GLint>(n1) - static_cast<GLint>(n2 + 5)};
    EXPECT_EQ(run(GL_INT, si, n2 + 5), all) << "GL_INT";
    const GLfloat fl[3] = {static_cast<float>(n2 - (n0 - 10)), 10.0f, 135.0f};
    EXPECT_EQ(run(GL_FLOAT, fl, n0 - 10), all) << "GL_FLOAT";
    // Byte groups are big-endian: the first byte is the most significant.
    const GLubyte two[6] = {0x02, 0x03, 0x02, 0x80, 0x02, 0x03};
    EXPECT_EQ(run(GL_2_BYTES, two, 0x010000u), near) << "GL_2_BYTES";
    const GLubyte three[9] = {0x0a, 0x0b, 0x0c, 0x01, 0x02, 0x03, 0x01, 0x02, 0x80};
    EXPECT_EQ(run(GL_3_BYTES, three, 0), all) << "GL_3_BYTES";
    const GLubyte four[12] = {0x00, 0x0a, 0x0b, 0x0c, 0x00, 0x01, 0x02, 0x03, 0x00, 0x01, 0x02, 0x80};
    EXPECT_EQ(run(GL_4_BYTES, four, 0), all) << "GL_4_BYTES";
    const GLubyte wrap[12] = {0x00, 0x01, 0x02, 0x04, 0x00, 0x01, 0x02, 0x81, 0x00, 0x01, 0x02, 0x04};
    EXPECT_EQ(run(GL_4_BYTES, wrap, 0xffffffffu), near) << "base + offset wraps modulo 2^32";
    glListBase(0);
}

TEST_F(ListTest, CallListsErrorsAndEmptyCalls) {
    definePointList(1, 0.1f);
    const GLubyte one[1] = {1};
    glCallLists(-1, GL_UNSIGNED_BYTE, one);
    EXPECT_EQ(glGetError(), kInvalidValue);
    glCallLists(1, GL_DOUBLE, one);
    EXPECT_EQ(glGetError(), kInvalidEnum);
    glCallLists(1, GL_UNSIGNED_BYTE + 100, one);
    EXPECT_EQ(glGetError(), kInvalidEnum);
    glCallLists(0, GL_UNSIGNED_BYTE, nullptr);
    EXPECT_EQ(glGetError(), kNoError);
    EXPECT_TRUE(prims().empty());
    const GLubyte missing[3] = {200, 1, 201};
    glCallLists(3, GL_UNSIGNED_BYTE, missing);
    EXPECT_EQ(glGetError(), kNoError) << "undefined names are ignored";
    EXPECT_EQ(pointReds(cap_), (std::vector<float>{0.1f}));
}

// glListBase is itself compiled; glCallLists in a list uses the base current when it runs.
TEST_F(ListTest, ListBaseIsRecordedAndReadAtExecution) {
    definePointList(11, 0.1f);
    definePointList(21, 0.2f);
    const GLubyte one[1] = {1};
    glNewList(1, GL_COMPILE);
    glCallLists(1, GL_UNSIGNED_BYTE, one);
    glEndList();
    glNewList(2, GL_COMPILE);
    glListBase(20);
    glEndList();
    GLint base = -1;
    glGetIntegerv(GL_LIST_BASE, &base);
    EXPECT_EQ(base, 0);
    glListBase(10);
    glCallList(1);
    EXPECT_EQ(pointReds(cap_), (std::vector<float>{0.1f}));
    glCallList(2);
    glGetIntegerv(GL_LIST_BASE, &base);
    EXPECT_EQ(base, 20);
    glCallList(1);
    EXPECT_EQ(pointReds(cap_), (std::vector<float>{0.2f}));
    glBegin(GL_POINTS);
    glListBase(0);
    glEnd();
    EXPECT_EQ(glGetError(), kInvalidOperation) << "glListBase between Begin and End";
    glGetIntegerv(GL_LIST_BASE, &base);
    EXPECT_EQ(base, 20);
}

// ---- Lists and Begin/End -------------------------------------------------------------------

// glCallList and glCallLists are legal between Begin and End; the called lists' attribute
// and vertex commands join the open primitive.
TEST_F(ListTest, ListsCalledBetweenBeginAndEndJoinThePrimitive) {
    glNewList(1, GL_COMPILE);
    glColor3f(0, 1, 0);
    glVertex2f(1, 0);
    glEndList();
    glNewList(2, GL_COMPILE);
    glColor3f(0, 0, 1);
    glVertex2f(0, 1);
    glEndList();
    glShadeModel(GL_SMOOTH);
    glBegin(GL_TRIANGLES);
    glColor3f(1, 0, 0);
    glVertex2f(0, 0);
    glCallList(1);
    const GLubyte two[1] = {2};
    glCallLists(1, GL_UNSIGNED_BYTE, two);
    glEnd();
    EXPECT_EQ(glGetError(), kNoError);
    const auto got = prims();
    ASSERT_EQ(got.size(), 1u);
    for (const Vtx& v : got[0].v) {
        const Vec4 want = v.pos[0] == 1.0f ? Vec4{0, 1, 0, 1} : v.pos[1] == 1.0f ? Vec4{0, 0, 1, 1} : Vec4{1, 0, 0, 1};
        EXPECT_EQ(v.color, want) << str(v.pos);
    }
}

// A recorded Begin/End that calls a list: the called list's glColor comes after the outer
// list's own glColor in command order, so it wins for the vertices that follow.
TEST_F(ListTest, AttributesSetByAListCalledInsideARecordedBeginEndApplyInCommandOrder) {
    glNewList(2, GL_COMPILE);
    glColor3f(0, 1, 0);
    glNormal3f(1, 0, 0);
    glTexCoord2f(7, 8);
    glEndList();
    glNewList(1, GL_COMPILE);
    glBegin(GL_POINTS);
    glColor3f(1, 0, 0);
    glNormal3f(0, 1, 0);
    glTexCoord2f(1, 2);
    glVertex2f(0, 0);
    glCallList(2);
    glVertex2f(1, 0);
    glEnd();
    glEndList();
    glCallList(1);
    EXPECT_EQ(glGetError(), kNoError);
    const auto got = prims();
    ASSERT_EQ(got.size(), 2u);
    EXPECT_EQ(got[0].v[0].color, (Vec4{1, 0, 0, 1}));
    EXPECT_EQ(got[1].v[0].color, (Vec4{0, 1, 0, 1})) << "second vertex follows the called list's glColor";
    EXPECT_EQ(got[1].v[0].tex, (Vec4{7, 8, 0, 1})) << "second vertex follows the called list's glTexCoord";
    EXPECT_EQ(currentColor(), (Vec4{0, 1, 0, 1}));
    float n[3];
    glGetFloatv(GL_CURRENT_NORMAL, n);
    EXPECT_EQ(n[0], 1.0f);
    EXPECT_EQ(n[1], 0.0f);
}

// A list may end with an open glBegin: the primitive continues with the commands after the
// call (GL 2.1 §5.4: the commands run as if issued directly).
TEST_F(ListTest, AListEndingInsideBeginEndLeavesThePrimitiveOpen) {
    glNewList(1, GL_COMPILE);
    glBegin(GL_TRIANGLES);
    glVertex2f(0, 0);
    glVertex2f(1, 0);
    glEndList();
    EXPECT_EQ(glGetError(), kNoError);
    glCallList(1);
    glVertex2f(0, 1);
    glEnd();
    EXPECT_EQ(glGetError(), kNoError);
    const auto got = prims();
    ASSERT_EQ(got.size(), 1u);
    EXPECT_EQ(got[0].type, static_cast<GLenum>(GL_TRIANGLES));
}

// A list holding only glEnd closes a primitive opened outside it.
TEST_F(ListTest, AListHoldingGlEndClosesTheOpenPrimitive) {
    glNewList(1, GL_COMPILE);
    glVertex2f(0, 1);
    glEnd();
    glEndList();
    glBegin(GL_TRIANGLES);
    glVertex2f(0, 0);
    glVertex2f(1, 0);
    glCallList(1);
    EXPECT_EQ(glGetError(), kNoError);
    EXPECT_EQ(prims().size(), 1u);
    GLint shade = 0;
    glGetIntegerv(GL_SHADE_MODEL, &shade);  // legal again: the list's glEnd closed the primitive
    EXPECT_EQ(glGetError(), kNoError);
}

// A list's Begin/End called while a primitive is open: its glBegin fails, its vertices join
// the open primitive, its glEnd closes it.
TEST_F(ListTest, ARecordedBeginInsideAnOpenPrimitiveFails) {
    glNewList(1, GL_COMPILE);
    glBegin(GL_POINTS);
    glVertex2f(0, 1);
    glEnd();
    glEndList();
    glBegin(GL_TRIANGLES);
    glVertex2f(0, 0);
    glVertex2f(1, 0);
    glCallList(1);
    EXPECT_EQ(glGetError(), kInvalidOperation);
    const auto got = prims();
    ASSERT_EQ(got.size(), 1u);
    EXPECT_EQ(got[0].type, static_cast<GLenum>(GL_TRIANGLES));
    glEnd();
    EXPECT_EQ(glGetError(), kInvalidOperation) << "the list's glEnd already closed it";
}

// Replaying a list lights each vertex once, like immediate mode.
TEST_F(ListTest, ReplayLightsEachVertexOnce) {
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glNewList(1, GL_COMPILE);
    for (GLenum mode : kAllModes) {
        glBegin(mode);
        for (int i = 0; i < 12; ++i) {
            // Per-vertex normals: with one shared normal the block would be lit once (issue 6).
            glNormal3f(static_cast<float>(i) * 0.05f, 0.0f, 1.0f);
            glVertex2f(static_cast<float>(i) * 0.1f, static_cast<float>(i % 2));
        }
        glEnd();
    }
    glEndList();
    glshimResetStats(cap_);
    glCallList(1);
    glshimCaptureClear(cap_);
    const GlshimStats st = stats(cap_);
    EXPECT_EQ(st.vertices_lit, 120u);
    EXPECT_EQ(st.vertices_submitted, 120u);
    EXPECT_EQ(st.draws, 10u);
}

}  // namespace
}  // namespace glshim::test::geom
