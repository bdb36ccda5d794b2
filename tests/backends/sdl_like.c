/* A GLX program that reaches GL as SDL does: it links no GL library, dlopens libGL.so.1, takes
 * the GLX functions from that handle and everything else (glXMakeCurrent included) from
 * glXGetProcAddressARB. It lights one triangle and prints what it sees. Run plainly (Mesa lights
 * it) and under glshim (preloaded, or through the drop-in directory: glshim lights it). */
#include <GL/gl.h>
#include <GL/glx.h>
#include <X11/Xlib.h>
#include <dlfcn.h>
#include <stdio.h>
#include <string.h>

#include "lit_triangle.h"

typedef void (*Fn)(void);

static void* gl;
static Fn (*getProc)(const GLubyte*);

/* ISO C forbids converting a data pointer to a function pointer; POSIX dlsym requires it to work. */
static Fn sym(const char* name) {
    Fn f;
    void* p = dlsym(gl, name);
    memcpy(&f, &p, sizeof f);
    return f;
}
static Fn proc(const char* name) { return getProc((const GLubyte*)name); }

int main(void) {
    gl = dlopen("libGL.so.1", RTLD_LAZY | RTLD_LOCAL);
    if (!gl) { fprintf(stderr, "no libGL.so.1\n"); return 2; }
    getProc = (Fn (*)(const GLubyte*))sym("glXGetProcAddressARB");
    XVisualInfo* (*chooseVisual)(Display*, int, int*) = (XVisualInfo * (*)(Display*, int, int*)) sym("glXChooseVisual");
    GLXContext (*createContext)(Display*, XVisualInfo*, GLXContext, Bool) =
        (GLXContext (*)(Display*, XVisualInfo*, GLXContext, Bool))sym("glXCreateContext");
    void (*destroyContext)(Display*, GLXContext) = (void (*)(Display*, GLXContext))sym("glXDestroyContext");
    if (!getProc || !chooseVisual || !createContext || !destroyContext) { fprintf(stderr, "no GLX\n"); return 2; }
    Bool (*makeCurrent)(Display*, GLXDrawable, GLXContext) = (Bool (*)(Display*, GLXDrawable, GLXContext))proc("glXMakeCurrent");
    void (*clearColor)(GLfloat, GLfloat, GLfloat, GLfloat) = (void (*)(GLfloat, GLfloat, GLfloat, GLfloat))proc("glClearColor");
    void (*clear)(GLbitfield) = (void (*)(GLbitfield))proc("glClear");
    void (*enable)(GLenum) = (void (*)(GLenum))proc("glEnable");
    void (*begin)(GLenum) = (void (*)(GLenum))proc("glBegin");
    void (*end)(void) = (void (*)(void))proc("glEnd");
    void (*normal3f)(GLfloat, GLfloat, GLfloat) = (void (*)(GLfloat, GLfloat, GLfloat))proc("glNormal3f");
    void (*vertex2f)(GLfloat, GLfloat) = (void (*)(GLfloat, GLfloat))proc("glVertex2f");
    void (*finish)(void) = (void (*)(void))proc("glFinish");
    void (*readPixels)(GLint, GLint, GLsizei, GLsizei, GLenum, GLenum, void*) =
        (void (*)(GLint, GLint, GLsizei, GLsizei, GLenum, GLenum, void*))proc("glReadPixels");
    if (!makeCurrent || !clear || !enable || !begin || !readPixels) { fprintf(stderr, "no GL\n"); return 2; }

    Display* dpy = XOpenDisplay(NULL);
    if (!dpy) { fprintf(stderr, "no display\n"); return 2; }
    int attribs[] = {GLX_RGBA, GLX_RED_SIZE, 8, GLX_GREEN_SIZE, 8, GLX_BLUE_SIZE, 8, None};
    XVisualInfo* vi = chooseVisual(dpy, DefaultScreen(dpy), attribs);
    if (!vi) { fprintf(stderr, "no visual\n"); return 2; }
    XSetWindowAttributes swa;
    memset(&swa, 0, sizeof swa);
    swa.colormap = XCreateColormap(dpy, RootWindow(dpy, vi->screen), vi->visual, AllocNone);
    Window win = XCreateWindow(dpy, RootWindow(dpy, vi->screen), 0, 0, 64, 64, 0, vi->depth, InputOutput, vi->visual,
                               CWColormap, &swa);
    GLXContext ctx = createContext(dpy, vi, NULL, True);
    if (!ctx || !makeCurrent(dpy, win, ctx)) { fprintf(stderr, "no context\n"); return 2; }

    const struct LitTriangleGL scene = {clearColor, clear, enable, begin, end, normal3f, vertex2f, finish, readPixels};
    draw_lit_triangle(&scene, NULL);
    /* What glshim's handle answered: glshim's own function, or the driver's. */
    printf("handle_is_glshim %d\n", dlsym(gl, "glshimVersion") != NULL);
    makeCurrent(dpy, None, NULL);
    destroyContext(dpy, ctx);
    XDestroyWindow(dpy, win);
    XCloseDisplay(dpy);
    return 0;
}
