// Probes that make Mesa show each known lighting deviation from GL 2.1 (spec notes §10, §1.7, §5.6, §5.7).
#include "oracle_deviations.hpp"

#include <GL/gl.h>
#include <GL/glext.h>

#include <cstdio>
#include <functional>
#include <map>

#include "mesa_lighter.hpp"

namespace glshim::test::mesa {
namespace {

void print(const char* key, const float* v, int n) {
    std::printf("%s", key);
    for (int i = 0; i < n; ++i) std::printf(" %.9g", static_cast<double>(v[i]));
    std::printf("\n");
}

void printInts(const char* key, const GLint* v, int n) {
    std::printf("%s", key);
    for (int i = 0; i < n; ++i) std::printf(" %d", v[i]);
    std::printf("\n");
}

// One vertex at the eye-space origin with the given normal, under an identity modelview.
std::vector<MesaVertexColors> lightOne(MesaLighter& lighter, const float normal[3],
                                       const float* color,
                                       PrimarySource source = PrimarySource::Render) {
    const float pos[4] = {0.0f, 0.0f, 0.0f, 1.0f};
    return lighter.light(1, pos, normal, color, source);
}

// glColorMaterial(GL_BACK, GL_DIFFUSE) with two-sided lighting and a glColor per vertex: the
// back diffuse tracks the color (spec notes §3), so a back face lit head-on by one light shows
// 0.04 + color (spec notes §10: (138,163,189) for color (0.5,0.6,0.7)). The control tracks
// GL_FRONT_AND_BACK. Each case gets a fresh context.
void colorMaterialBackOnlyTwoSide() {
    const float behind[4] = {0.0f, 0.0f, -1.0f, 0.0f};  // the light shines on the back side
    const float normal[3] = {0.0f, 0.0f, 1.0f};
    const float color[4] = {0.5f, 0.6f, 0.7f, 1.0f};
    for (GLenum face : {GL_BACK, GL_FRONT_AND_BACK}) {
        MesaLighter lighter;
        if (!lighter.ok()) return;
        const char* prefix = face == GL_BACK ? "" : "control_";
        glEnable(GL_LIGHTING);
        glEnable(GL_LIGHT0);
        glLightfv(GL_LIGHT0, GL_POSITION, behind);
        glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_TRUE);
        glColorMaterial(face, GL_DIFFUSE);
        glEnable(GL_COLOR_MATERIAL);
        glColor4fv(color);

        char key[96];
        const auto rendered = lightOne(lighter, normal, color, PrimarySource::Render);
        std::snprintf(key, sizeof key, "%srender_back_primary", prefix);
        print(key, rendered[0].backPrimary.data(), 4);
        const auto fed = lightOne(lighter, normal, color, PrimarySource::Feedback);
        std::snprintf(key, sizeof key, "%sfeedback_back_primary", prefix);
        print(key, fed[0].backPrimary.data(), 4);

        // What an ordinary render shows: a large back-facing triangle through the fixed-function
        // fragment path, read at an inner pixel.
        glMatrixMode(GL_PROJECTION);
        glLoadIdentity();
        glMatrixMode(GL_MODELVIEW);
        glLoadIdentity();
        glShadeModel(GL_SMOOTH);
        glClearColor(0.0f, 0.0f, 0.0f, 0.0f);
        glClear(GL_COLOR_BUFFER_BIT);
        glBegin(GL_TRIANGLES);
        glColor4fv(color);
        glNormal3fv(normal);
        glVertex3f(-0.9f, -0.9f, 0.0f);
        glVertex3f(-0.9f, 0.9f, 0.0f);
        glVertex3f(0.9f, -0.9f, 0.0f);  // clockwise: back-facing under GL_CCW
        glEnd();
        glFinish();
        const auto px = lighter.readPixel(MesaLighter::kWidth / 2 - 40, MesaLighter::kHeight / 2 - 40);
        std::snprintf(key, sizeof key, "%sfixed_function_back_primary", prefix);
        print(key, px.data(), 4);
    }
}

// glEnable(GL_COLOR_MATERIAL) copies the current color into the tracked properties at once
// (spec notes §3). Mesa keeps a glMaterial value of the tracked property that was set shortly
// before instead, until something flushes its current values (any glGet does): glGetMaterial and
// the lit color both show the stale glMaterial value until the next glColor. The control flushes
// (glGetFloatv) between glMaterial and glEnable. Each case gets a fresh context.
void colorMaterialEnableAfterMaterial() {
    const float materialDiffuse[4] = {0.25f, 0.25f, 0.25f, 1.0f};
    const float color[4] = {0.5f, 0.6f, 0.7f, 1.0f};
    const float normal[3] = {0.0f, 0.0f, 1.0f};
    for (bool flush : {false, true}) {
        MesaLighter lighter;
        if (!lighter.ok()) return;
        const char* prefix = flush ? "control_" : "";
        glEnable(GL_LIGHTING);
        glEnable(GL_LIGHT0);
        glColorMaterial(GL_FRONT_AND_BACK, GL_DIFFUSE);
        glMaterialfv(GL_FRONT_AND_BACK, GL_DIFFUSE, materialDiffuse);
        glColor4fv(color);
        if (flush) {
            float scratch[4];
            glGetFloatv(GL_CURRENT_COLOR, scratch);
        }
        glEnable(GL_COLOR_MATERIAL);
        float v[4] = {};
        char key[96];
        glGetMaterialfv(GL_FRONT, GL_DIFFUSE, v);
        std::snprintf(key, sizeof key, "%smaterial_diffuse", prefix);
        print(key, v, 4);
        const auto lit = lightOne(lighter, normal, nullptr);  // the current color, no glColor
        std::snprintf(key, sizeof key, "%sfront_primary", prefix);
        print(key, lit[0].frontPrimary.data(), 4);
    }
}

// Shininess 0 (0^0 = 1, spec notes §1.7): the specular term is f_i * s_cm * s_cli wherever
// n.VP > 0. Each case lights one vertex (normal +z) with one light whose n.VP = 0.6, so the spec's
// secondary color is att * spot * 1. Mesa's fixed-function program replicates n.VP into all of
// LIT's source channels when the shininess is known to be 0, which is only harmless on its
// "degenerate LIT" path; lights that need attenuation or a spot factor use the real LIT, whose
// exponent then is n.VP: specular = att * spot * (n.VP)^(n.VP).
void shininessZeroAttenuatedLight() {
    MesaLighter lighter;
    if (!lighter.ok()) return;
    const float zero[4] = {0.0f, 0.0f, 0.0f, 1.0f};
    const float one[4] = {1.0f, 1.0f, 1.0f, 1.0f};
    const float normal[3] = {0.0f, 0.0f, 1.0f};
    struct Case {
        const char* name;
        float position[4];
        float spotDirection[3];
        float cutoff;
        float constant;
    };
    const Case cases[] = {
        {"directional", {0.0f, 0.8f, 0.6f, 0.0f}, {0.0f, 0.0f, -1.0f}, 180.0f, 1.0f},
        {"directional_spot", {0.0f, 0.8f, 0.6f, 0.0f}, {0.0f, -0.8f, -0.6f}, 90.0f, 1.0f},
        {"positional", {0.0f, 4.0f, 3.0f, 1.0f}, {0.0f, 0.0f, -1.0f}, 180.0f, 1.0f},
        {"positional_attenuated", {0.0f, 4.0f, 3.0f, 1.0f}, {0.0f, 0.0f, -1.0f}, 180.0f, 2.0f},
        {"positional_spot", {0.0f, 4.0f, 3.0f, 1.0f}, {0.0f, -0.8f, -0.6f}, 60.0f, 1.0f},
    };
    for (const Case& c : cases) {
        glMatrixMode(GL_MODELVIEW);
        glLoadIdentity();
        glEnable(GL_LIGHTING);
        glEnable(GL_LIGHT0);
        glLightfv(GL_LIGHT0, GL_AMBIENT, zero);
        glLightfv(GL_LIGHT0, GL_DIFFUSE, zero);
        glLightfv(GL_LIGHT0, GL_SPECULAR, one);
        glLightfv(GL_LIGHT0, GL_POSITION, c.position);
        glLightfv(GL_LIGHT0, GL_SPOT_DIRECTION, c.spotDirection);
        glLightf(GL_LIGHT0, GL_SPOT_EXPONENT, 0.0f);
        glLightf(GL_LIGHT0, GL_SPOT_CUTOFF, c.cutoff);
        glLightf(GL_LIGHT0, GL_CONSTANT_ATTENUATION, c.constant);
        glLightModelfv(GL_LIGHT_MODEL_AMBIENT, zero);
        glLightModeli(GL_LIGHT_MODEL_COLOR_CONTROL, GL_SEPARATE_SPECULAR_COLOR);
        glMaterialfv(GL_FRONT_AND_BACK, GL_AMBIENT, zero);
        glMaterialfv(GL_FRONT_AND_BACK, GL_DIFFUSE, zero);
        glMaterialfv(GL_FRONT_AND_BACK, GL_EMISSION, zero);
        glMaterialfv(GL_FRONT_AND_BACK, GL_SPECULAR, one);
        glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, 0.0f);
        const auto colors = lightOne(lighter, normal, nullptr);
        char key[96];
        std::snprintf(key, sizeof key, "%s_front_secondary", c.name);
        print(key, colors[0].frontSecondary.data(), 4);
    }
}

// Two-sided lighting, front shininess 0, back shininess 10: the front specular is f_i * s_cm *
// s_cli wherever n.VP > 0 (0^0 = 1, spec notes §1.7), also where n.h <= 0. One directional light
// along +y, separate specular, only specular material and light colors; the normal
// (0, 0.6, -0.8) gives n.VP = 0.6 and n.h < 0. Controls: the same one-sided, and a normal with
// n.h > 0.
void shininessZeroOneSideTwoSide() {
    const float zero[4] = {0.0f, 0.0f, 0.0f, 1.0f};
    const float one[4] = {1.0f, 1.0f, 1.0f, 1.0f};
    const float light[4] = {0.0f, 1.0f, 0.0f, 0.0f};
    struct Case {
        const char* name;
        bool twoSide;
        float normal[3];
    };
    const Case cases[] = {
        {"front_secondary", true, {0.0f, 0.6f, -0.8f}},
        {"control_one_sided_front_secondary", false, {0.0f, 0.6f, -0.8f}},
        {"control_positive_n_dot_h_front_secondary", true, {0.0f, 0.6f, 0.8f}},
    };
    for (const Case& c : cases) {
        MesaLighter lighter;
        if (!lighter.ok()) return;
        glEnable(GL_LIGHTING);
        glEnable(GL_LIGHT0);
        glLightfv(GL_LIGHT0, GL_POSITION, light);
        glLightfv(GL_LIGHT0, GL_DIFFUSE, zero);
        glLightfv(GL_LIGHT0, GL_SPECULAR, one);
        glLightModelfv(GL_LIGHT_MODEL_AMBIENT, zero);
        glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, c.twoSide ? GL_TRUE : GL_FALSE);
        glLightModeli(GL_LIGHT_MODEL_COLOR_CONTROL, GL_SEPARATE_SPECULAR_COLOR);
        glMaterialfv(GL_FRONT_AND_BACK, GL_AMBIENT, zero);
        glMaterialfv(GL_FRONT_AND_BACK, GL_DIFFUSE, zero);
        glMaterialfv(GL_FRONT_AND_BACK, GL_SPECULAR, one);
        glMaterialf(GL_FRONT, GL_SHININESS, 0.0f);
        glMaterialf(GL_BACK, GL_SHININESS, 10.0f);
        const auto colors = lightOne(lighter, c.normal, nullptr);
        print(c.name, colors[0].frontSecondary.data(), 4);
    }
}

// An eye normal of length 3 (no NORMALIZE) with shininess 128: (n.h)^128 = 3^128 overflows
// float. The only light is a spot that points away from the vertex, so spot = 0 and the whole
// term is 0 (eq. 2.5): the color is the scene ambient 0.2 * 0.2 = 0.04. The control uses
// shininess 60 (3^60 fits in a float).
void specularPowerOverflow() {
    const float position[4] = {0.0f, 0.0f, 5.0f, 1.0f};
    const float awayFromVertex[3] = {0.0f, 0.0f, 1.0f};
    const float one[4] = {1.0f, 1.0f, 1.0f, 1.0f};
    const float normal[3] = {0.0f, 0.0f, 3.0f};
    for (float shininess : {128.0f, 60.0f}) {
        MesaLighter lighter;
        if (!lighter.ok()) return;
        glEnable(GL_LIGHTING);
        glEnable(GL_LIGHT0);
        glLightfv(GL_LIGHT0, GL_POSITION, position);
        glLightfv(GL_LIGHT0, GL_SPOT_DIRECTION, awayFromVertex);
        glLightf(GL_LIGHT0, GL_SPOT_CUTOFF, 45.0f);
        glMaterialfv(GL_FRONT_AND_BACK, GL_SPECULAR, one);
        glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, shininess);
        const auto colors = lightOne(lighter, normal, nullptr);
        print(shininess == 128.0f ? "front_primary" : "control_front_primary",
              colors[0].frontPrimary.data(), 4);
    }
}

// The scalar setters with a vector pname (spec notes §5.2, §5.7): INVALID_ENUM and nothing set.
// Prints "<what> <glGetError> <value read back...>".
void scalarSetterVectorPname() {
    MesaLighter lighter;
    if (!lighter.ok()) return;
    while (glGetError() != GL_NO_ERROR) {
    }
    float v[4] = {};
    GLint e[1] = {};

    glLightf(GL_LIGHT1, GL_AMBIENT, 0.5f);
    e[0] = static_cast<GLint>(glGetError());
    glGetLightfv(GL_LIGHT1, GL_AMBIENT, v);
    printInts("light_ambient_error", e, 1);
    print("light_ambient", v, 4);

    glLightf(GL_LIGHT1, GL_POSITION, 2.0f);
    e[0] = static_cast<GLint>(glGetError());
    glGetLightfv(GL_LIGHT1, GL_POSITION, v);
    printInts("light_position_error", e, 1);
    print("light_position", v, 4);

    glLighti(GL_LIGHT1, GL_SPOT_DIRECTION, 3);
    e[0] = static_cast<GLint>(glGetError());
    glGetLightfv(GL_LIGHT1, GL_SPOT_DIRECTION, v);
    printInts("light_spot_direction_error", e, 1);
    print("light_spot_direction", v, 3);

    glLightModelf(GL_LIGHT_MODEL_AMBIENT, 0.5f);
    e[0] = static_cast<GLint>(glGetError());
    glGetFloatv(GL_LIGHT_MODEL_AMBIENT, v);
    printInts("light_model_ambient_error", e, 1);
    print("light_model_ambient", v, 4);

    glMaterialf(GL_FRONT, GL_EMISSION, 0.5f);
    e[0] = static_cast<GLint>(glGetError());
    glGetMaterialfv(GL_FRONT, GL_EMISSION, v);
    printInts("material_emission_error", e, 1);
    print("material_emission", v, 4);
}

// glPopAttrib(GL_LIGHTING_BIT) restores every lighting-group value (spec notes §4, GL 2.1 §6.1.15).
// Mesa skips the material when a light parameter also changed after the push.
void popAttribMaterialWithLightChange() {
    MesaLighter lighter;
    if (!lighter.ok()) return;
    const float saved[4] = {0.1f, 0.2f, 0.3f, 1.0f};
    const float newer[4] = {0.6f, 0.5f, 0.4f, 1.0f};
    const float lightDiffuse[4] = {0.9f, 0.8f, 0.7f, 1.0f};
    float v[4] = {};
    for (bool changeLight : {true, false}) {
        glMaterialfv(GL_FRONT, GL_EMISSION, saved);
        glPushAttrib(GL_LIGHTING_BIT);
        if (changeLight) glLightfv(GL_LIGHT3, GL_DIFFUSE, lightDiffuse);
        glMaterialfv(GL_FRONT, GL_EMISSION, newer);
        glPopAttrib();
        glGetMaterialfv(GL_FRONT, GL_EMISSION, v);
        print(changeLight ? "with_light_change_emission" : "material_only_emission", v, 4);
        if (changeLight) {
            glGetLightfv(GL_LIGHT3, GL_DIFFUSE, v);
            print("with_light_change_light3_diffuse", v, 4);
        }
    }
    GLint e[1] = {static_cast<GLint>(glGetError())};
    printInts("error", e, 1);
}

// Integer queries of float light state round to nearest (spec notes §5.6); Mesa's glGetLightiv
// casts.
void getLightivTruncates() {
    MesaLighter lighter;
    if (!lighter.ok()) return;
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    const float position[4] = {1.7f, -1.7f, 2.5f, 0.6f};
    const float direction[3] = {-0.6f, 2.7f, -2.5f};
    glLightfv(GL_LIGHT0, GL_POSITION, position);
    glLightfv(GL_LIGHT0, GL_SPOT_DIRECTION, direction);
    glLightf(GL_LIGHT0, GL_SPOT_EXPONENT, 10.6f);
    glLightf(GL_LIGHT0, GL_SPOT_CUTOFF, 45.7f);
    glLightf(GL_LIGHT0, GL_CONSTANT_ATTENUATION, 1.6f);
    glLightf(GL_LIGHT0, GL_LINEAR_ATTENUATION, 0.5f);
    glLightf(GL_LIGHT0, GL_QUADRATIC_ATTENUATION, 2.5f);
    GLint v[4] = {};
    glGetLightiv(GL_LIGHT0, GL_POSITION, v);
    printInts("position", v, 4);
    glGetLightiv(GL_LIGHT0, GL_SPOT_DIRECTION, v);
    printInts("spot_direction", v, 3);
    glGetLightiv(GL_LIGHT0, GL_SPOT_EXPONENT, v);
    printInts("spot_exponent", v, 1);
    glGetLightiv(GL_LIGHT0, GL_SPOT_CUTOFF, v);
    printInts("spot_cutoff", v, 1);
    glGetLightiv(GL_LIGHT0, GL_CONSTANT_ATTENUATION, v);
    printInts("constant_attenuation", v, 1);
    glGetLightiv(GL_LIGHT0, GL_LINEAR_ATTENUATION, v);
    printInts("linear_attenuation", v, 1);
    glGetLightiv(GL_LIGHT0, GL_QUADRATIC_ATTENUATION, v);
    printInts("quadratic_attenuation", v, 1);
}

const std::map<std::string, std::function<void()>>& probes() {
    static const std::map<std::string, std::function<void()>> kProbes = {
        {"ColorMaterialBackOnlyTwoSide", colorMaterialBackOnlyTwoSide},
        {"ColorMaterialEnableAfterMaterial", colorMaterialEnableAfterMaterial},
        {"ShininessZeroAttenuatedLight", shininessZeroAttenuatedLight},
        {"ShininessZeroOneSideTwoSide", shininessZeroOneSideTwoSide},
        {"SpecularPowerOverflow", specularPowerOverflow},
        {"ScalarSetterVectorPname", scalarSetterVectorPname},
        {"PopAttribMaterialWithLightChange", popAttribMaterialWithLightChange},
        {"GetLightivTruncates", getLightivTruncates},
    };
    return kProbes;
}

}  // namespace

bool runDeviationProbe(const std::string& name) {
    const auto it = probes().find(name);
    if (it == probes().end()) return false;
    it->second();
    std::fflush(stdout);
    return true;
}

void listDeviationProbes() {
    for (const auto& [name, fn] : probes()) std::printf("%s\n", name.c_str());
}

}  // namespace glshim::test::mesa
