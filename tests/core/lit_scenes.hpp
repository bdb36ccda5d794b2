// Lit GL 1.x scenes drawn identically through any backend: spheres, a two-sided bowl, points and lines, color sum, texturing.
#pragma once

#include <GL/gl.h>
#include <GL/glext.h>

#include <cmath>
#include <vector>

namespace glshim::test {

inline void setCamera() {
    glClearColor(0.0f, 0.0f, 0.0f, 0.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glFrustum(-1.0, 1.0, -1.0, 1.0, 2.0, 10.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glTranslatef(0.0f, 0.0f, -5.0f);
}

inline void material(GLenum face, float r, float g, float b, float alpha, float shininess) {
    const GLfloat ambient[] = {r * 0.2f, g * 0.2f, b * 0.2f, alpha};
    const GLfloat diffuse[] = {r, g, b, alpha};
    const GLfloat specular[] = {0.9f, 0.9f, 0.8f, alpha};
    glMaterialfv(face, GL_AMBIENT, ambient);
    glMaterialfv(face, GL_DIFFUSE, diffuse);
    glMaterialfv(face, GL_SPECULAR, specular);
    glMaterialf(face, GL_SHININESS, shininess);
}

inline void twoLights(bool spot) {
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glEnable(GL_LIGHT1);
    const GLfloat dir[] = {0.6f, 0.7f, 0.9f, 0.0f};
    const GLfloat white[] = {0.9f, 0.9f, 0.9f, 1.0f};
    glLightfv(GL_LIGHT0, GL_POSITION, dir);
    glLightfv(GL_LIGHT0, GL_DIFFUSE, white);
    glLightfv(GL_LIGHT0, GL_SPECULAR, white);
    const GLfloat pos[] = {-2.0f, 1.0f, 3.0f, 1.0f};
    const GLfloat warm[] = {0.8f, 0.6f, 0.3f, 1.0f};
    glLightfv(GL_LIGHT1, GL_POSITION, pos);
    glLightfv(GL_LIGHT1, GL_DIFFUSE, warm);
    glLightfv(GL_LIGHT1, GL_SPECULAR, warm);
    glLightf(GL_LIGHT1, GL_LINEAR_ATTENUATION, 0.1f);
    if (spot) {
        const GLfloat spotDir[] = {0.5f, -0.2f, -1.0f};
        glLightfv(GL_LIGHT1, GL_SPOT_DIRECTION, spotDir);
        glLightf(GL_LIGHT1, GL_SPOT_CUTOFF, 35.0f);
        glLightf(GL_LIGHT1, GL_SPOT_EXPONENT, 8.0f);
    }
}

// A latitude-longitude sphere of quad strips (normals = unit positions); `cap` < 1 cuts it open
// at the top (a bowl: the inside shows back faces).
inline void sphere(float radius, int slices, int stacks, float cap = 1.0f) {
    const float pi = 3.14159265358979f;
    for (int i = 0; i < stacks; ++i) {
        const float t0 = -0.5f * pi + pi * cap * static_cast<float>(i) / static_cast<float>(stacks);
        const float t1 = -0.5f * pi + pi * cap * static_cast<float>(i + 1) / static_cast<float>(stacks);
        glBegin(GL_QUAD_STRIP);
        for (int j = 0; j <= slices; ++j) {
            const float p = 2.0f * pi * static_cast<float>(j) / static_cast<float>(slices);
            for (float t : {t1, t0}) {
                const float x = std::cos(t) * std::cos(p), y = std::sin(t), z = std::cos(t) * std::sin(p);
                glNormal3f(x, y, z);
                glVertex3f(radius * x, radius * y, radius * z);
            }
        }
        glEnd();
    }
}

// Smooth shading, two lights (one positional, attenuated), separate specular, local viewer.
inline void sceneSmoothSeparateSpecular() {
    setCamera();
    glEnable(GL_DEPTH_TEST);
    twoLights(false);
    glLightModeli(GL_LIGHT_MODEL_COLOR_CONTROL, GL_SEPARATE_SPECULAR_COLOR);
    glLightModeli(GL_LIGHT_MODEL_LOCAL_VIEWER, GL_TRUE);
    material(GL_FRONT_AND_BACK, 0.8f, 0.3f, 0.2f, 1.0f, 40.0f);
    glRotatef(20.0f, 1.0f, 0.0f, 0.0f);
    sphere(1.6f, 32, 20);
}

// Flat shading (the provoking vertex's color), a spot light, single color.
inline void sceneFlatSpot() {
    setCamera();
    glEnable(GL_DEPTH_TEST);
    glShadeModel(GL_FLAT);
    twoLights(true);
    material(GL_FRONT_AND_BACK, 0.2f, 0.7f, 0.4f, 1.0f, 20.0f);
    glRotatef(-30.0f, 0.0f, 1.0f, 0.0f);
    sphere(1.6f, 18, 12);
    // Independent triangles and a fan as well.
    glBegin(GL_TRIANGLES);
    glNormal3f(0.0f, 0.0f, 1.0f);
    glVertex3f(-1.9f, -1.9f, 1.0f);
    glNormal3f(0.3f, 0.3f, 0.9f);
    glVertex3f(-1.0f, -1.9f, 1.0f);
    glNormal3f(-0.3f, 0.6f, 0.7f);
    glVertex3f(-1.5f, -1.0f, 1.0f);
    glEnd();
}

// Two-sided lighting on an open bowl: red outside, blue inside (back faces), front face CW on the
// second bowl to check that glFrontFace reaches the driver's facing too.
inline void sceneTwoSidedBowl() {
    setCamera();
    glEnable(GL_DEPTH_TEST);
    twoLights(false);
    glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_TRUE);
    glLightModeli(GL_LIGHT_MODEL_COLOR_CONTROL, GL_SEPARATE_SPECULAR_COLOR);
    material(GL_FRONT, 0.9f, 0.2f, 0.1f, 1.0f, 30.0f);
    material(GL_BACK, 0.1f, 0.3f, 0.9f, 0.8f, 10.0f);
    glPushMatrix();
    glTranslatef(-0.9f, 0.0f, 0.0f);
    glRotatef(50.0f, 1.0f, 0.0f, 0.0f);
    sphere(0.9f, 24, 12, 0.7f);
    glPopMatrix();
    glFrontFace(GL_CW);
    glPushMatrix();
    glTranslatef(0.9f, 0.2f, 0.0f);
    glRotatef(-60.0f, 1.0f, 0.2f, 0.0f);
    sphere(0.9f, 24, 12, 0.7f);
    glPopMatrix();
    glFrontFace(GL_CCW);
}

// Culling (a core-valid capability forwarded to the driver) with a clockwise front face.
inline void sceneCullClockwise() {
    setCamera();
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_CULL_FACE);
    glCullFace(GL_BACK);
    glFrontFace(GL_CW);
    twoLights(false);
    material(GL_FRONT_AND_BACK, 0.7f, 0.7f, 0.2f, 1.0f, 60.0f);
    // With CW front faces the sphere's outside is culled: the inside of its far half shows.
    sphere(1.6f, 24, 16);
}

// Lit points (size 4) and lines (1 pixel): strips, loops and independent segments.
inline void scenePointsLines() {
    setCamera();
    twoLights(false);
    material(GL_FRONT_AND_BACK, 0.9f, 0.9f, 0.3f, 1.0f, 10.0f);
    glPointSize(4.0f);
    glBegin(GL_POINTS);
    for (int i = 0; i < 7; ++i)
        for (int j = 0; j < 7; ++j) {
            const float x = -1.8f + 0.6f * static_cast<float>(i), y = -1.8f + 0.6f * static_cast<float>(j);
            glNormal3f(x * 0.3f, y * 0.3f, 1.0f);
            glVertex3f(x, y, 0.0f);
        }
    glEnd();
    glPointSize(1.0f);
    material(GL_FRONT_AND_BACK, 0.3f, 0.9f, 0.9f, 0.8f, 10.0f);
    glBegin(GL_LINE_LOOP);
    for (int i = 0; i < 40; ++i) {
        const float a = 6.2831853f * static_cast<float>(i) / 40.0f;
        glNormal3f(std::cos(a), std::sin(a), 0.5f);
        glVertex3f(1.5f * std::cos(a), 1.5f * std::sin(a), 0.5f);
    }
    glEnd();
    glShadeModel(GL_FLAT);
    glBegin(GL_LINES);
    for (int i = 0; i < 8; ++i) {
        const float y = -1.0f + 0.25f * static_cast<float>(i);
        glNormal3f(0.0f, y, 1.0f);
        glVertex3f(-1.0f, y, 0.2f);
        glNormal3f(0.5f, -y, 1.0f);
        glVertex3f(1.0f, y + 0.1f, 0.2f);
    }
    glEnd();
    glShadeModel(GL_SMOOTH);
}

// Lighting off: the color sum with per-vertex primary and secondary colors; smooth and flat.
inline void sceneColorSumUnlit() {
    setCamera();
    glEnable(GL_COLOR_SUM);
    glBegin(GL_TRIANGLE_STRIP);
    for (int i = 0; i <= 6; ++i) {
        const float x = -1.8f + 0.6f * static_cast<float>(i);
        glColor4f(0.6f, 0.2f + 0.1f * static_cast<float>(i), 0.3f, 1.0f);
        glSecondaryColor3f(0.1f * static_cast<float>(i), 0.0f, 0.3f);
        glVertex3f(x, 0.2f, 0.0f);
        glColor4f(0.2f, 0.5f, 0.1f * static_cast<float>(i), 1.0f);
        glSecondaryColor3f(0.0f, 0.4f, 0.05f * static_cast<float>(i));
        glVertex3f(x, 1.6f, 0.0f);
    }
    glEnd();
    glShadeModel(GL_FLAT);
    glBegin(GL_POLYGON);
    for (int i = 0; i < 6; ++i) {
        const float a = 6.2831853f * static_cast<float>(i) / 6.0f;
        glColor4f(0.5f + 0.4f * std::cos(a), 0.5f, 0.5f + 0.4f * std::sin(a), 0.8f);
        glSecondaryColor3f(0.2f, 0.1f * static_cast<float>(i), 0.0f);
        glVertex3f(1.0f * std::cos(a), -1.0f + 0.7f * std::sin(a), 0.0f);
    }
    glEnd();
    glShadeModel(GL_SMOOTH);
    glDisable(GL_COLOR_SUM);
}

// Two intersecting spheres with color material, the depth test deciding the overlap.
inline void sceneDepthColorMaterial() {
    setCamera();
    glEnable(GL_DEPTH_TEST);
    twoLights(false);
    material(GL_FRONT_AND_BACK, 1.0f, 1.0f, 1.0f, 1.0f, 25.0f);
    glColorMaterial(GL_FRONT_AND_BACK, GL_AMBIENT_AND_DIFFUSE);
    glEnable(GL_COLOR_MATERIAL);
    glColor4f(0.9f, 0.5f, 0.1f, 1.0f);
    glPushMatrix();
    glTranslatef(-0.5f, 0.0f, 0.0f);
    sphere(1.1f, 24, 16);
    glPopMatrix();
    glColor4f(0.2f, 0.4f, 0.9f, 0.6f);
    glPushMatrix();
    glTranslatef(0.6f, 0.2f, -0.3f);
    sphere(1.1f, 24, 16);
    glPopMatrix();
    glDisable(GL_COLOR_MATERIAL);
}

// A lit, textured quad (GL_MODULATE, linear filtering) with separate specular added after
// texturing, a texture matrix, and a projective texture coordinate (q != 1).
inline void sceneTexturedLit() {
    setCamera();
    twoLights(false);
    glLightModeli(GL_LIGHT_MODEL_COLOR_CONTROL, GL_SEPARATE_SPECULAR_COLOR);
    material(GL_FRONT_AND_BACK, 1.0f, 1.0f, 1.0f, 1.0f, 15.0f);
    std::vector<unsigned char> texels(8 * 8 * 4);
    for (int y = 0; y < 8; ++y)
        for (int x = 0; x < 8; ++x) {
            unsigned char* t = &texels[static_cast<std::size_t>(y * 8 + x) * 4];
            const bool on = ((x ^ y) & 1) != 0;
            t[0] = on ? 230 : 40;
            t[1] = static_cast<unsigned char>(30 * x);
            t[2] = on ? 60 : 200;
            t[3] = 255;
        }
    GLuint tex = 0;
    glGenTextures(1, &tex);
    glBindTexture(GL_TEXTURE_2D, tex);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_REPEAT);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_REPEAT);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, 8, 8, 0, GL_RGBA, GL_UNSIGNED_BYTE, texels.data());
    glEnable(GL_TEXTURE_2D);
    glMatrixMode(GL_TEXTURE);
    glLoadIdentity();
    glScalef(1.5f, 1.5f, 1.0f);
    glTranslatef(0.1f, 0.0f, 0.0f);
    glMatrixMode(GL_MODELVIEW);
    glRotatef(-35.0f, 1.0f, 0.0f, 0.0f);
    glBegin(GL_QUADS);
    glNormal3f(0.0f, 0.0f, 1.0f);
    glTexCoord2f(0.0f, 0.0f);
    glVertex3f(-1.8f, -1.8f, 0.0f);
    glTexCoord2f(1.0f, 0.0f);
    glVertex3f(0.0f, -1.8f, 0.0f);
    glTexCoord2f(1.0f, 1.0f);
    glVertex3f(0.0f, 0.0f, 0.0f);
    glTexCoord2f(0.0f, 1.0f);
    glVertex3f(-1.8f, 0.0f, 0.0f);
    glEnd();
    glBegin(GL_TRIANGLES);
    glNormal3f(0.2f, 0.1f, 1.0f);
    glTexCoord4f(0.0f, 0.0f, 0.0f, 1.0f);
    glVertex3f(0.1f, 0.1f, 0.0f);
    glTexCoord4f(2.0f, 0.0f, 0.0f, 2.0f);
    glVertex3f(1.9f, 0.1f, 0.0f);
    glTexCoord4f(0.5f, 0.5f, 0.0f, 0.5f);
    glVertex3f(1.0f, 1.9f, 0.0f);
    glEnd();
    glDisable(GL_TEXTURE_2D);
    glMatrixMode(GL_TEXTURE);
    glLoadIdentity();
    glMatrixMode(GL_MODELVIEW);
    glDeleteTextures(1, &tex);
}

}  // namespace glshim::test
