/* A plain EGL (surfaceless) + GL 1.x program (no glshim calls): lights one triangle into a
 * framebuffer object and prints what it sees. Run with EGL_PLATFORM=surfaceless. */
#define GL_GLEXT_PROTOTYPES
#include <EGL/egl.h>
#include <EGL/eglext.h>
#include <GL/gl.h>
#include <GL/glext.h>
#include <dlfcn.h>
#include <stdio.h>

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
    PFNGLGENFRAMEBUFFERSPROC genFramebuffers = (PFNGLGENFRAMEBUFFERSPROC)eglGetProcAddress("glGenFramebuffers");
    PFNGLBINDFRAMEBUFFERPROC bindFramebuffer = (PFNGLBINDFRAMEBUFFERPROC)eglGetProcAddress("glBindFramebuffer");
    PFNGLGENRENDERBUFFERSPROC genRenderbuffers = (PFNGLGENRENDERBUFFERSPROC)eglGetProcAddress("glGenRenderbuffers");
    PFNGLBINDRENDERBUFFERPROC bindRenderbuffer = (PFNGLBINDRENDERBUFFERPROC)eglGetProcAddress("glBindRenderbuffer");
    PFNGLRENDERBUFFERSTORAGEPROC storage = (PFNGLRENDERBUFFERSTORAGEPROC)eglGetProcAddress("glRenderbufferStorage");
    PFNGLFRAMEBUFFERRENDERBUFFERPROC attach =
        (PFNGLFRAMEBUFFERRENDERBUFFERPROC)eglGetProcAddress("glFramebufferRenderbuffer");
    GLuint fbo = 0, rb = 0;
    genFramebuffers(1, &fbo);
    bindFramebuffer(GL_FRAMEBUFFER, fbo);
    genRenderbuffers(1, &rb);
    bindRenderbuffer(GL_RENDERBUFFER, rb);
    storage(GL_RENDERBUFFER, GL_RGBA8, 64, 64);
    attach(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, rb);
    glViewport(0, 0, 64, 64);

    glClearColor(0.0f, 0.0f, 0.5f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glBegin(GL_TRIANGLES);
    glNormal3f(0.0f, 0.0f, 1.0f);
    glVertex2f(-1.0f, -1.0f);
    glVertex2f(1.0f, -1.0f);
    glVertex2f(-1.0f, 1.0f);
    glEnd();
    glFinish();
    unsigned char px[4] = {0, 0, 0, 0};
    glReadPixels(16, 16, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, px);
    printf("pixel %d %d %d\n", px[0], px[1], px[2]);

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
