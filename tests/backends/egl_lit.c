/* A plain EGL (surfaceless) + GL 1.x program (no glshim calls): lights one triangle into a
 * framebuffer object and prints what it sees. Run with EGL_PLATFORM=surfaceless. */
#define GL_GLEXT_PROTOTYPES
#include <EGL/egl.h>
#include <EGL/eglext.h>
#include <GL/gl.h>
#include <GL/glext.h>
#include <dlfcn.h>
#include <stdio.h>

#include "lit_triangle.h"

int main(void) {
    EGLDisplay dpy = eglGetDisplay(EGL_DEFAULT_DISPLAY);
    if (dpy == EGL_NO_DISPLAY || !eglInitialize(dpy, NULL, NULL)) { fprintf(stderr, "no display\n"); return 2; }
    if (!eglBindAPI(EGL_OPENGL_API)) { fprintf(stderr, "no GL API\n"); return 2; }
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

    /* Under glshim a dlopen of the GL library answers glshim's own handle: glshim names the
     * driver's function itself. */
    void* (*driverProc)(const char*) = (void* (*)(const char*))dlsym(RTLD_DEFAULT, "glshimDriverProcAddress");
    void* gl = dlopen("libOpenGL.so.0", RTLD_LAZY | RTLD_NOLOAD);
    GLboolean (*driverIsEnabled)(GLenum) =
        driverProc ? (GLboolean (*)(GLenum))driverProc("glIsEnabled")
                   : gl ? (GLboolean (*)(GLenum))dlsym(gl, "glIsEnabled") : NULL;
    printf("driver_lighting %d\n", driverIsEnabled ? driverIsEnabled(GL_LIGHTING) : -1);
    printf("program_lighting %d\n", glIsEnabled(GL_LIGHTING));
    void (*p)(void) = eglGetProcAddress("glLightfv");
    printf("procaddress_is_linked_symbol %d\n", p == (void (*)(void))dlsym(RTLD_DEFAULT, "glLightfv"));
    eglMakeCurrent(dpy, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
    eglDestroyContext(dpy, ctx);
    eglTerminate(dpy);
    return 0;
}
