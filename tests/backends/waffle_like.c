/* An EGL (surfaceless) program that reaches GL as waffle does: it links no GL library, dlopens
 * libEGL.so.1 for the EGL functions and libOpenGL.so.0 for the GL ones (eglGetProcAddress for
 * what a library does not export), lights one triangle into a framebuffer object and prints
 * what it sees. Run plainly (Mesa lights it) and under glshim (glshim lights it). */
#include <EGL/egl.h>
#include <EGL/eglext.h>
#include <GL/gl.h>
#include <GL/glext.h>
#include <dlfcn.h>
#include <stdio.h>
#include <string.h>

#include "lit_triangle.h"

typedef void (*Fn)(void);

static void *egl, *opengl;

static Fn sym(void* lib, const char* name) {
    Fn f;
    void* p = dlsym(lib, name);
    memcpy(&f, &p, sizeof f);
    return f;
}

int main(void) {
    egl = dlopen("libEGL.so.1", RTLD_LAZY | RTLD_LOCAL);
    opengl = dlopen("libOpenGL.so.0", RTLD_LAZY | RTLD_LOCAL);
    if (!egl || !opengl) { fprintf(stderr, "no libEGL.so.1 or libOpenGL.so.0\n"); return 2; }
#define EGLFN(ret, name, params) ret(*name) params = (ret(*) params)sym(egl, #name)
    EGLFN(EGLDisplay, eglGetDisplay, (EGLNativeDisplayType));
    EGLFN(EGLBoolean, eglInitialize, (EGLDisplay, EGLint*, EGLint*));
    EGLFN(EGLBoolean, eglBindAPI, (EGLenum));
    EGLFN(EGLBoolean, eglChooseConfig, (EGLDisplay, const EGLint*, EGLConfig*, EGLint, EGLint*));
    EGLFN(EGLContext, eglCreateContext, (EGLDisplay, EGLConfig, EGLContext, const EGLint*));
    EGLFN(EGLBoolean, eglMakeCurrent, (EGLDisplay, EGLSurface, EGLSurface, EGLContext));
    EGLFN(EGLBoolean, eglDestroyContext, (EGLDisplay, EGLContext));
    EGLFN(EGLBoolean, eglTerminate, (EGLDisplay));
    EGLFN(Fn, eglGetProcAddress, (const char*));
#define GLFN(ret, name, params) ret(*name) params = (ret(*) params)sym(opengl, #name)
    GLFN(void, glViewport, (GLint, GLint, GLsizei, GLsizei));
    GLFN(void, glClearColor, (GLfloat, GLfloat, GLfloat, GLfloat));
    GLFN(void, glClear, (GLbitfield));
    GLFN(void, glEnable, (GLenum));
    GLFN(void, glBegin, (GLenum));
    GLFN(void, glEnd, (void));
    GLFN(void, glNormal3f, (GLfloat, GLfloat, GLfloat));
    GLFN(void, glVertex2f, (GLfloat, GLfloat));
    GLFN(void, glFinish, (void));
    GLFN(void, glReadPixels, (GLint, GLint, GLsizei, GLsizei, GLenum, GLenum, void*));
    if (!eglGetDisplay || !eglMakeCurrent || !eglGetProcAddress || !glBegin || !glReadPixels) {
        fprintf(stderr, "missing entry points\n");
        return 2;
    }

    EGLDisplay dpy = eglGetDisplay(EGL_DEFAULT_DISPLAY);
    if (dpy == EGL_NO_DISPLAY || !eglInitialize(dpy, NULL, NULL) || !eglBindAPI(EGL_OPENGL_API)) {
        fprintf(stderr, "no display\n");
        return 2;
    }
    EGLint cfgAttribs[] = {EGL_SURFACE_TYPE, EGL_PBUFFER_BIT, EGL_RENDERABLE_TYPE, EGL_OPENGL_BIT, EGL_NONE};
    EGLConfig cfg;
    EGLint n = 0;
    if (!eglChooseConfig(dpy, cfgAttribs, &cfg, 1, &n) || n < 1) { fprintf(stderr, "no config\n"); return 2; }
    EGLContext ctx = eglCreateContext(dpy, cfg, EGL_NO_CONTEXT, NULL);
    if (ctx == EGL_NO_CONTEXT || !eglMakeCurrent(dpy, EGL_NO_SURFACE, EGL_NO_SURFACE, ctx)) {
        fprintf(stderr, "no context\n");
        return 2;
    }
    if (!bind_lit_triangle_fbo(eglGetProcAddress, glViewport)) { fprintf(stderr, "no framebuffer objects\n"); return 2; }
    const struct LitTriangleGL scene = LIT_TRIANGLE_LINKED;
    draw_lit_triangle(&scene, NULL);
    printf("handle_is_glshim %d\n", dlsym(opengl, "glshimVersion") != NULL && dlsym(egl, "glshimVersion") != NULL);
    eglMakeCurrent(dpy, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
    eglDestroyContext(dpy, ctx);
    eglTerminate(dpy);
    return 0;
}
