/* The scene the C programs of the drop-in and link-line tests draw, whichever way each reaches
 * GL: a dark blue clear and one triangle lit by GL_LIGHT0 with its normal toward the viewer. The
 * pixel at (16, 16) is printed as "pixel r g b"; the check scripts compare it natively and under
 * glshim (0.84 gray, 214/255, when lit). */
#ifndef GLSHIM_TESTS_LIT_TRIANGLE_H
#define GLSHIM_TESTS_LIT_TRIANGLE_H

#include <GL/gl.h>
#include <GL/glext.h>
#include <stdio.h>
#include <string.h>

/* The GL functions the scene uses, however the program got them. */
struct LitTriangleGL {
    void (*clearColor)(GLfloat, GLfloat, GLfloat, GLfloat);
    void (*clear)(GLbitfield);
    void (*enable)(GLenum);
    void (*begin)(GLenum);
    void (*end)(void);
    void (*normal3f)(GLfloat, GLfloat, GLfloat);
    void (*vertex2f)(GLfloat, GLfloat);
    void (*finish)(void);
    void (*readPixels)(GLint, GLint, GLsizei, GLsizei, GLenum, GLenum, void*);
};

/* The program's linked GL functions. */
#define LIT_TRIANGLE_LINKED \
    {glClearColor, glClear, glEnable, glBegin, glEnd, glNormal3f, glVertex2f, glFinish, glReadPixels}

/* Draws the scene and prints its pixel: read from `buffer` (an OSMesa color buffer 64 pixels wide)
 * when given, with readPixels otherwise. */
static inline void draw_lit_triangle(const struct LitTriangleGL* gl, const unsigned char* buffer) {
    gl->clearColor(0.0f, 0.0f, 0.5f, 1.0f);
    gl->clear(GL_COLOR_BUFFER_BIT);
    gl->enable(GL_LIGHTING);
    gl->enable(GL_LIGHT0);
    gl->begin(GL_TRIANGLES);
    gl->normal3f(0.0f, 0.0f, 1.0f);
    gl->vertex2f(-1.0f, -1.0f);
    gl->vertex2f(1.0f, -1.0f);
    gl->vertex2f(-1.0f, 1.0f);
    gl->end();
    gl->finish();
    unsigned char px[4] = {0, 0, 0, 0};
    if (buffer) memcpy(px, buffer + (16 * 64 + 16) * 4, sizeof px);
    else gl->readPixels(16, 16, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, px);
    printf("pixel %d %d %d\n", px[0], px[1], px[2]);
}

typedef void (*LitTriangleFn)(void);

/* A 64x64 RGBA8 framebuffer object bound for drawing (a surfaceless EGL context has no window),
 * its entry points taken from getProc as a toolkit's loader takes extensions. 0 when one is
 * missing. */
static inline int bind_lit_triangle_fbo(LitTriangleFn (*getProc)(const char*), void (*viewport)(GLint, GLint, GLsizei, GLsizei)) {
    PFNGLGENFRAMEBUFFERSPROC genFramebuffers = (PFNGLGENFRAMEBUFFERSPROC)getProc("glGenFramebuffers");
    PFNGLBINDFRAMEBUFFERPROC bindFramebuffer = (PFNGLBINDFRAMEBUFFERPROC)getProc("glBindFramebuffer");
    PFNGLGENRENDERBUFFERSPROC genRenderbuffers = (PFNGLGENRENDERBUFFERSPROC)getProc("glGenRenderbuffers");
    PFNGLBINDRENDERBUFFERPROC bindRenderbuffer = (PFNGLBINDRENDERBUFFERPROC)getProc("glBindRenderbuffer");
    PFNGLRENDERBUFFERSTORAGEPROC storage = (PFNGLRENDERBUFFERSTORAGEPROC)getProc("glRenderbufferStorage");
    PFNGLFRAMEBUFFERRENDERBUFFERPROC attach =
        (PFNGLFRAMEBUFFERRENDERBUFFERPROC)getProc("glFramebufferRenderbuffer");
    if (!genFramebuffers || !bindFramebuffer || !genRenderbuffers || !bindRenderbuffer || !storage || !attach)
        return 0;
    GLuint fbo = 0, rb = 0;
    genFramebuffers(1, &fbo);
    bindFramebuffer(GL_FRAMEBUFFER, fbo);
    genRenderbuffers(1, &rb);
    bindRenderbuffer(GL_RENDERBUFFER, rb);
    storage(GL_RENDERBUFFER, GL_RGBA8, 64, 64);
    attach(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, rb);
    viewport(0, 0, 64, 64);
    return 1;
}

#endif
