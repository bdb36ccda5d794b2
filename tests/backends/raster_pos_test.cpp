// The raster position (GL 2.1 §2.13) on the forward backend: glRasterPos lights its own eye-space
// position like a vertex (front color, the secondary color apart under separate specular, color
// material), glWindowPos takes the current colors unlit, an outside position is invalid; every
// GL_CURRENT_RASTER_* value against the spec computed here and against Mesa's own lighting of
// the same state (a plain OSMesa context reached through glshimDriverProcAddress).
#include <GL/gl.h>
#include <GL/glext.h>
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <vector>

#include "common/gl_contexts.hpp"
#include "glshim/glshim.h"

namespace {

using Vec4 = std::array<float, 4>;

// One raster position under one positional light (light 0, no ambient anywhere: the diffuse and
// specular terms alone), the light placed in eye coordinates, the position in object coordinates
// under a modelview translation.
struct Scene {
    Vec4 light{0, 0, 1, 1};                // eye coordinates
    float constant = 1, linear = 0;        // attenuation
    Vec4 raster{0, 0, 0, 1};               // object coordinates, as given to glRasterPos4f
    std::array<float, 3> translate{0, 0, 0};
    std::array<float, 3> normal{0, 0, 1};
    Vec4 diffuse{0.8f, 0.8f, 0.8f, 1};     // the material's
    float specular = 0;                    // material specular (gray) and shininess 1
    bool separateSpecular = false;
    bool colorMaterial = false;            // GL_AMBIENT_AND_DIFFUSE from the current color
    Vec4 color{1, 1, 1, 1};
};

// The spec's value (GL 2.1 §2.14.1), written out for this scene: the front primary and secondary
// colors lit at the eye-space raster position, clamped to [0, 1].
struct Expected {
    Vec4 primary, secondary;
};
Expected specColors(const Scene& s) {
    const double e[3] = {s.raster[0] / s.raster[3] + s.translate[0], s.raster[1] / s.raster[3] + s.translate[1],
                         s.raster[2] / s.raster[3] + s.translate[2]};
    double vp[3] = {s.light[0] - e[0], s.light[1] - e[1], s.light[2] - e[2]};
    const double d = std::sqrt(vp[0] * vp[0] + vp[1] * vp[1] + vp[2] * vp[2]);
    for (double& x : vp) x /= d;
    const double att = 1.0 / (s.constant + s.linear * d);
    const double ndl = std::max(0.0, s.normal[0] * vp[0] + s.normal[1] * vp[1] + s.normal[2] * vp[2]);
    // Non-local viewer: h = VP + (0, 0, 1).
    double h[3] = {vp[0], vp[1], vp[2] + 1};
    const double hl = std::sqrt(h[0] * h[0] + h[1] * h[1] + h[2] * h[2]);
    const double ndh = std::max(0.0, (s.normal[0] * h[0] + s.normal[1] * h[1] + s.normal[2] * h[2]) / hl);
    const double spec = ndl > 0 ? att * ndh * s.specular : 0.0;
    const Vec4 dm = s.colorMaterial ? s.color : s.diffuse;
    Expected x{};
    for (int k = 0; k < 3; ++k) {
        const double diffuse = att * ndl * dm[static_cast<std::size_t>(k)];
        const double pri = diffuse + (s.separateSpecular ? 0.0 : spec);
        x.primary[static_cast<std::size_t>(k)] = static_cast<float>(std::clamp(pri, 0.0, 1.0));
        x.secondary[static_cast<std::size_t>(k)] =
            s.separateSpecular ? static_cast<float>(std::clamp(spec, 0.0, 1.0)) : 0.0f;
    }
    x.primary[3] = dm[3];  // the material's diffuse alpha
    x.secondary[3] = 0.0f;
    return x;
}

// The GL commands a scene needs: glshim's entry points or the driver's own.
struct Gl {
    void (*enable)(GLenum);
    void (*matrixMode)(GLenum);
    void (*loadIdentity)();
    void (*translatef)(GLfloat, GLfloat, GLfloat);
    void (*lightfv)(GLenum, GLenum, const GLfloat*);
    void (*lightf)(GLenum, GLenum, GLfloat);
    void (*lightModelfv)(GLenum, const GLfloat*);
    void (*lightModeli)(GLenum, GLint);
    void (*materialfv)(GLenum, GLenum, const GLfloat*);
    void (*materialf)(GLenum, GLenum, GLfloat);
    void (*color4fv)(const GLfloat*);
    void (*normal3f)(GLfloat, GLfloat, GLfloat);
    void (*rasterPos4f)(GLfloat, GLfloat, GLfloat, GLfloat);
    void (*getFloatv)(GLenum, GLfloat*);
};

Gl glshimGl() {
    return {&glEnable,       &glMatrixMode, &glLoadIdentity, &glTranslatef, &glLightfv,  &glLightf,      &glLightModelfv,
            &glLightModeli,  &glMaterialfv, &glMaterialf,    &glColor4fv,   &glNormal3f, &glRasterPos4f, &glGetFloatv};
}

using glshim::test::driverProc;

Gl mesaGl() {
    return {driverProc<void (*)(GLenum)>("glEnable"),
            driverProc<void (*)(GLenum)>("glMatrixMode"),
            driverProc<void (*)()>("glLoadIdentity"),
            driverProc<void (*)(GLfloat, GLfloat, GLfloat)>("glTranslatef"),
            driverProc<void (*)(GLenum, GLenum, const GLfloat*)>("glLightfv"),
            driverProc<void (*)(GLenum, GLenum, GLfloat)>("glLightf"),
            driverProc<void (*)(GLenum, const GLfloat*)>("glLightModelfv"),
            driverProc<void (*)(GLenum, GLint)>("glLightModeli"),
            driverProc<void (*)(GLenum, GLenum, const GLfloat*)>("glMaterialfv"),
            driverProc<void (*)(GLenum, GLenum, GLfloat)>("glMaterialf"),
            driverProc<void (*)(const GLfloat*)>("glColor4fv"),
            driverProc<void (*)(GLfloat, GLfloat, GLfloat)>("glNormal3f"),
            driverProc<void (*)(GLfloat, GLfloat, GLfloat, GLfloat)>("glRasterPos4f"),
            driverProc<void (*)(GLenum, GLfloat*)>("glGetFloatv")};
}

// Sets the scene's state up through gl (identity projection, viewport the whole surface) and
// issues its glRasterPos.
void apply(const Gl& gl, const Scene& s) {
    static const Vec4 zero{0, 0, 0, 1};
    gl.matrixMode(GL_PROJECTION);
    gl.loadIdentity();
    gl.matrixMode(GL_MODELVIEW);
    gl.loadIdentity();
    gl.lightModelfv(GL_LIGHT_MODEL_AMBIENT, zero.data());
    gl.lightModeli(GL_LIGHT_MODEL_COLOR_CONTROL, s.separateSpecular ? GL_SEPARATE_SPECULAR_COLOR : GL_SINGLE_COLOR);
    gl.lightfv(GL_LIGHT0, GL_POSITION, s.light.data());  // under the identity: eye coordinates
    gl.lightf(GL_LIGHT0, GL_CONSTANT_ATTENUATION, s.constant);
    gl.lightf(GL_LIGHT0, GL_LINEAR_ATTENUATION, s.linear);
    const Vec4 spec{s.specular, s.specular, s.specular, 1};
    gl.materialfv(GL_FRONT_AND_BACK, GL_AMBIENT, zero.data());
    gl.materialfv(GL_FRONT_AND_BACK, GL_DIFFUSE, s.diffuse.data());
    gl.materialfv(GL_FRONT_AND_BACK, GL_SPECULAR, spec.data());
    gl.materialf(GL_FRONT_AND_BACK, GL_SHININESS, 1.0f);
    if (s.colorMaterial) gl.enable(GL_COLOR_MATERIAL);
    gl.color4fv(s.color.data());
    gl.normal3f(s.normal[0], s.normal[1], s.normal[2]);
    gl.enable(GL_LIGHT0);
    gl.enable(GL_LIGHTING);
    gl.translatef(s.translate[0], s.translate[1], s.translate[2]);
    gl.rasterPos4f(s.raster[0], s.raster[1], s.raster[2], s.raster[3]);
}

struct Raster {
    Vec4 color{}, secondary{}, position{}, texCoords{};
    float valid = 0, distance = 0;
};

Raster readRaster(const Gl& gl) {
    Raster r;
    gl.getFloatv(GL_CURRENT_RASTER_COLOR, r.color.data());
    gl.getFloatv(GL_CURRENT_RASTER_SECONDARY_COLOR, r.secondary.data());
    gl.getFloatv(GL_CURRENT_RASTER_POSITION, r.position.data());
    gl.getFloatv(GL_CURRENT_RASTER_TEXTURE_COORDS, r.texCoords.data());
    gl.getFloatv(GL_CURRENT_RASTER_POSITION_VALID, &r.valid);
    gl.getFloatv(GL_CURRENT_RASTER_DISTANCE, &r.distance);
    return r;
}

constexpr int kSize = 32;

// A current forward context of kSize × kSize.
struct ForwardContext : glshim::test::CurrentContext {
    ForwardContext() : CurrentContext(GLSHIM_BACKEND_FORWARD, kSize, kSize) {}
};

// The scene lit by Mesa itself: a plain OSMesa context glshim does not serve, every call the
// driver's own (no glshim context is current meanwhile).
Raster mesaRaster(const Scene& s) {
    const glshim::test::MesaContext mesa(kSize, kSize);
    if (!mesa.ok()) {
        ADD_FAILURE() << "an OSMesa context of Mesa's own";
        return {};
    }
    const Gl gl = mesaGl();
    apply(gl, s);
    return readRaster(gl);
}

void expectNear(const Vec4& got, const Vec4& want, int n, const char* what) {
    for (int k = 0; k < n; ++k)
        EXPECT_NEAR(got[static_cast<std::size_t>(k)], want[static_cast<std::size_t>(k)], 1e-5f) << what << "[" << k << "]";
}

// glshim's raster colors of the scene against the spec's, and Mesa's against the same (where Mesa
// follows the spec).
void checkScene(const Scene& s, bool mesaFollowsTheSpec = true) {
    const Expected want = specColors(s);
    const Raster mesa = mesaRaster(s);
    const ForwardContext fc;
    ASSERT_NE(fc.c, nullptr);
    apply(glshimGl(), s);
    const Raster got = readRaster(glshimGl());
    EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));
    EXPECT_EQ(got.valid, 1.0f);
    expectNear(got.color, want.primary, 4, "glshim's GL_CURRENT_RASTER_COLOR");
    expectNear(got.secondary, want.secondary, 3, "glshim's GL_CURRENT_RASTER_SECONDARY_COLOR");
    if (mesaFollowsTheSpec) {
        expectNear(mesa.color, want.primary, 4, "Mesa's GL_CURRENT_RASTER_COLOR");
        expectNear(mesa.secondary, want.secondary, 3, "Mesa's GL_CURRENT_RASTER_SECONDARY_COLOR");
    }
    expectNear(got.position, mesa.position, 4, "GL_CURRENT_RASTER_POSITION, glshim against Mesa");
    EXPECT_NEAR(got.distance, mesa.distance, 1e-5f);
    EXPECT_EQ(mesa.valid, 1.0f);
}

// The light straight above the position along the normal: n·VP = 1, the material's diffuse.
TEST(RasterPosition, LitByAPositionalLightAtItsOwnPosition) {
    Scene s;
    s.light = {0, 0, 1, 1};
    s.raster = {0, 0, 0, 1};
    EXPECT_FLOAT_EQ(specColors(s).primary[0], 0.8f);
    checkScene(s);
}

// Lit at the origin the light would be 54.7° off the normal (0.46); at the raster position it is
// straight above it (0.8).
TEST(RasterPosition, LitAtTheRasterPositionNotTheOrigin) {
    Scene s;
    s.light = {0.5f, 0.5f, 0.5f, 1};
    s.raster = {0.5f, 0.5f, 0, 1};
    EXPECT_FLOAT_EQ(specColors(s).primary[0], 0.8f);
    checkScene(s);
}

// The light level with the origin (n·VP = 0 there) and above the position: the distance
// attenuation is the eye-space distance from the position, after the modelview and the w divide.
// NOTE: Mesa 22.3 (llvmpipe) gives 0.338 here, not 0.533: its raster position is not lit at the
// w-divided eye position; for w = 1 (the other scenes) it agrees with the spec.
TEST(RasterPosition, EyePositionThroughModelviewAndHomogeneousW) {
    Scene s;
    s.light = {0.5f, 0.25f, 0.0f, 1};
    s.raster = {0.5f, 0.5f, -0.5f, 2};  // (0.25, 0.25, -0.25) object; eye (0.5, 0.25, -0.25)
    s.translate = {0.25f, 0, 0};
    s.linear = 2;  // d = 0.25: attenuation 1 / 1.5
    EXPECT_NEAR(specColors(s).primary[0], 0.8f / 1.5f, 1e-6f);
    checkScene(s, false);
}

// Separate specular: the specular term goes to the raster secondary color, the primary holds the
// diffuse term; color material takes the diffuse (and its alpha) from the current color.
TEST(RasterPosition, SeparateSpecularAndColorMaterial) {
    Scene s;
    s.light = {0.5f, 0.0f, 0.5f, 1};
    s.raster = {0.5f, 0, 0, 1};
    s.specular = 0.5f;
    s.separateSpecular = true;
    s.colorMaterial = true;
    s.color = {0.5f, 0.25f, 1.0f, 0.5f};
    const Expected want = specColors(s);
    EXPECT_FLOAT_EQ(want.secondary[0], 0.5f);
    EXPECT_FLOAT_EQ(want.primary[1], 0.25f);
    checkScene(s);
}

// A single color: the specular term is in the primary color (clamped), the secondary is zero.
TEST(RasterPosition, SingleColorSpecularClamped) {
    Scene s;
    s.light = {0, 0.5f, 0.5f, 1};
    s.raster = {0, 0.5f, 0, 1};
    s.specular = 1;
    EXPECT_FLOAT_EQ(specColors(s).primary[0], 1.0f);
    checkScene(s);
}

// The light behind the surface at the raster position (it is in front at the origin): the raster
// color is the front color, not the back one, even with two-sided lighting.
TEST(RasterPosition, FrontColorEvenWithTwoSidedLighting) {
    const ForwardContext fc;
    ASSERT_NE(fc.c, nullptr);
    glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_TRUE);
    Scene s;
    s.light = {0.5f, 0, 0.25f, 1};
    s.raster = {0.5f, 0, 0.5f, 1};
    apply(glshimGl(), s);
    const Raster got = readRaster(glshimGl());
    EXPECT_EQ(got.valid, 1.0f);
    expectNear(got.color, {0, 0, 0, 1}, 4, "the front color: no light reaches the front");
}

// Outside the clip volume the raster position is invalid.
TEST(RasterPosition, OutsideTheClipVolumeIsInvalid) {
    const ForwardContext fc;
    ASSERT_NE(fc.c, nullptr);
    Scene s;
    s.raster = {1.5f, 0, 0, 1};
    apply(glshimGl(), s);
    GLboolean valid = GL_TRUE;
    glGetBooleanv(GL_CURRENT_RASTER_POSITION_VALID, &valid);
    EXPECT_EQ(valid, GL_FALSE);
    s.raster = {0.5f, 0, 0, 1};
    apply(glshimGl(), s);
    glGetBooleanv(GL_CURRENT_RASTER_POSITION_VALID, &valid);
    EXPECT_EQ(valid, GL_TRUE);
}

// The window position (GL 2.1 §2.13): the current colors and texture coordinates as they are,
// unlit even with lighting on; the position as given (z 0: the near depth).
TEST(RasterPosition, WindowPositionIsNotLit) {
    const ForwardContext fc;
    ASSERT_NE(fc.c, nullptr);
    Scene s;
    s.raster = {0.5f, 0.5f, 0, 1};
    apply(glshimGl(), s);  // lighting on, a lit raster position first
    glColor4f(0.3f, 0.6f, 0.9f, 0.7f);
    glSecondaryColor3f(0.1f, 0.2f, 0.4f);
    glTexCoord4f(0.25f, 0.5f, 0.75f, 1.0f);
    glWindowPos2f(3, 4);
    const Raster got = readRaster(glshimGl());
    EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));
    EXPECT_EQ(got.valid, 1.0f);
    expectNear(got.color, {0.3f, 0.6f, 0.9f, 0.7f}, 4, "GL_CURRENT_RASTER_COLOR");
    expectNear(got.secondary, {0.1f, 0.2f, 0.4f, 0}, 3, "GL_CURRENT_RASTER_SECONDARY_COLOR");
    expectNear(got.position, {3, 4, 0, 1}, 4, "GL_CURRENT_RASTER_POSITION");
    expectNear(got.texCoords, {0.25f, 0.5f, 0.75f, 1.0f}, 4, "GL_CURRENT_RASTER_TEXTURE_COORDS");
    // The current color glshim answers is still the program's, and a later glRasterPos is lit.
    GLfloat current[4] = {};
    glGetFloatv(GL_CURRENT_COLOR, current);
    expectNear({current[0], current[1], current[2], current[3]}, {0.3f, 0.6f, 0.9f, 0.7f}, 4, "GL_CURRENT_COLOR");
    glRasterPos4f(0.0f, 0.0f, 0.0f, 1.0f);  // the light at (0, 0, 1): n·VP = 1
    GLfloat lit[4] = {};
    glGetFloatv(GL_CURRENT_RASTER_COLOR, lit);
    expectNear({lit[0], lit[1], lit[2], lit[3]}, {0.8f, 0.8f, 0.8f, 1.0f}, 4, "a later glRasterPos");
}

// The position, distance and texture coordinates of a lit raster position: the position in
// window coordinates, the distance from the eye to the position, the current texture coordinates.
TEST(RasterPosition, PositionDistanceAndTextureCoordinates) {
    const ForwardContext fc;
    ASSERT_NE(fc.c, nullptr);
    glTexCoord2f(0.125f, 0.375f);
    Scene s;
    s.raster = {0.25f, 0.5f, 0, 1};
    s.translate = {0.25f, 0, 0};
    apply(glshimGl(), s);
    const Raster got = readRaster(glshimGl());
    EXPECT_EQ(got.valid, 1.0f);
    // Window coordinates: ((x + 1) / 2 · 32, (y + 1) / 2 · 32, (z + 1) / 2).
    expectNear(got.position, {24, 24, 0.5f, 1}, 4, "GL_CURRENT_RASTER_POSITION");
    EXPECT_NEAR(got.distance, std::sqrt(0.5f), 1e-5f);
    expectNear(got.texCoords, {0.125f, 0.375f, 0, 1}, 4, "GL_CURRENT_RASTER_TEXTURE_COORDS");
    // The light at (0, 0, 1), the position at (0.5, 0.5, 0): n·VP = 1/√1.5.
    expectNear(got.color, {0.8f / std::sqrt(1.5f), 0.8f / std::sqrt(1.5f), 0.8f / std::sqrt(1.5f), 1}, 4,
               "GL_CURRENT_RASTER_COLOR");
}

// A glRasterPos kept in a display list is lit when the list executes, at its own position, by
// the lighting state of that moment.
TEST(RasterPosition, InADisplayListLitWhenExecuted) {
    for (GLenum mode : {GL_COMPILE, GL_COMPILE_AND_EXECUTE}) {
        const ForwardContext fc;
        ASSERT_NE(fc.c, nullptr);
        Scene s;
        s.light = {0.5f, 0.5f, 0.5f, 1};
        s.raster = {0.5f, 0.5f, 0, 1};
        apply(glshimGl(), s);
        const GLuint list = glGenLists(1);
        glNewList(list, mode);
        glRasterPos3f(0.5f, 0.5f, 0);
        glEndList();
        GLfloat got[4] = {};
        glGetFloatv(GL_CURRENT_RASTER_COLOR, got);
        expectNear({got[0], got[1], got[2], got[3]}, {0.8f, 0.8f, 0.8f, 1}, 4, "the list's position, before the list executes");
        glRasterPos3f(0, 0, 0);  // another color first: the light 54.7° off the normal
        glDisable(GL_LIGHTING);
        glColor4f(0.1f, 0.2f, 0.3f, 0.4f);
        glCallList(list);
        glGetFloatv(GL_CURRENT_RASTER_COLOR, got);
        expectNear({got[0], got[1], got[2], got[3]}, {0.1f, 0.2f, 0.3f, 0.4f}, 4, "unlit: the current color");
        glEnable(GL_LIGHTING);
        glCallList(list);
        glGetFloatv(GL_CURRENT_RASTER_COLOR, got);
        expectNear({got[0], got[1], got[2], got[3]}, {0.8f, 0.8f, 0.8f, 1}, 4, "lit at the list's position");
        EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));
        glDeleteLists(list, 1);
    }
}

}  // namespace

namespace {

// With a vertex shader the raster position is the shader's (GL 2.1 §2.13): it reads the current
// color unlit and the lighting state as the program set it.
TEST(RasterPosition, VertexShaderReadsTheUnlitColor) {
    const ForwardContext fc;
    ASSERT_NE(fc.c, nullptr);
    Scene s;
    s.raster = {0.5f, 0.5f, 0, 1};
    apply(glshimGl(), s);  // lighting on
    const GLfloat diffuse[4] = {1, 1, 0.25f, 1};
    glLightfv(GL_LIGHT0, GL_DIFFUSE, diffuse);
    const char* source =
        "#version 110\n"
        "void main() {\n"
        "  gl_FrontColor = vec4(gl_Color.rg, gl_LightSource[0].diffuse.b, 1.0);\n"
        "  gl_Position = ftransform();\n"
        "}\n";
    const GLuint shader = glCreateShader(GL_VERTEX_SHADER);
    glShaderSource(shader, 1, &source, nullptr);
    glCompileShader(shader);
    GLint ok = 0;
    glGetShaderiv(shader, GL_COMPILE_STATUS, &ok);
    ASSERT_EQ(ok, GL_TRUE);
    const GLuint program = glCreateProgram();
    glAttachShader(program, shader);
    glLinkProgram(program);
    glGetProgramiv(program, GL_LINK_STATUS, &ok);
    ASSERT_EQ(ok, GL_TRUE);
    glUseProgram(program);
    glColor4f(0.3f, 0.6f, 0.9f, 1);
    glRasterPos3f(0.5f, 0.5f, 0);
    GLfloat got[4] = {};
    glGetFloatv(GL_CURRENT_RASTER_COLOR, got);
    expectNear({got[0], got[1], got[2], got[3]}, {0.3f, 0.6f, 0.25f, 1}, 4, "the shader's raster color");
    glUseProgram(0);
    glRasterPos3f(0.5f, 0.5f, 0);
    glGetFloatv(GL_CURRENT_RASTER_COLOR, got);
    const float lit = 0.8f / std::sqrt(1.5f);  // the light at (0, 0, 1), diffuse (1, 1, 0.25)
    expectNear({got[0], got[1], got[2], got[3]}, {lit, lit, 0.25f * lit, 1}, 4, "fixed function again");
    EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));
    glDeleteProgram(program);
    glDeleteShader(shader);
}

}  // namespace
