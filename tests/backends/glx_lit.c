/* A plain GLX + GL 1.x program (no glshim calls): lights one triangle and prints what it sees.
 * Run plainly (Mesa lights it) and under LD_PRELOAD=libglshim.so (glshim lights it). */
#include <GL/gl.h>
#include <GL/glx.h>
#include <X11/Xlib.h>
#include <dlfcn.h>
#include <stdio.h>

#include "lit_triangle.h"

int main(void) {
    Display* dpy = XOpenDisplay(NULL);
    if (!dpy) { fprintf(stderr, "no display\n"); return 2; }
    int attribs[] = {GLX_RGBA, GLX_RED_SIZE, 8, GLX_GREEN_SIZE, 8, GLX_BLUE_SIZE, 8, GLX_DEPTH_SIZE, 16, None};
    XVisualInfo* vi = glXChooseVisual(dpy, DefaultScreen(dpy), attribs);
    if (!vi) { fprintf(stderr, "no visual\n"); return 2; }
    XSetWindowAttributes swa = {0};
    swa.colormap = XCreateColormap(dpy, RootWindow(dpy, vi->screen), vi->visual, AllocNone);
    Window win = XCreateWindow(dpy, RootWindow(dpy, vi->screen), 0, 0, 64, 64, 0, vi->depth, InputOutput,
                               vi->visual, CWColormap, &swa);
    GLXContext ctx = glXCreateContext(dpy, vi, NULL, True);
    if (!ctx || !glXMakeCurrent(dpy, win, ctx)) { fprintf(stderr, "no context\n"); return 2; }

    const struct LitTriangleGL scene = LIT_TRIANGLE_LINKED;
    draw_lit_triangle(&scene, NULL);

    /* What the driver itself has enabled: its own glIsEnabled, not the program's view. */
    /* Under glshim a dlopen of the GL library answers glshim's own handle: glshim names the
     * driver's function itself. */
    void* (*driverProc)(const char*) = (void* (*)(const char*))dlsym(RTLD_DEFAULT, "glshimDriverProcAddress");
    void* gl = dlopen("libGL.so.1", RTLD_LAZY | RTLD_NOLOAD);
    GLboolean (*driverIsEnabled)(GLenum) =
        driverProc ? (GLboolean (*)(GLenum))driverProc("glIsEnabled")
                   : gl ? (GLboolean (*)(GLenum))dlsym(gl, "glIsEnabled") : NULL;
    printf("driver_lighting %d\n", driverIsEnabled ? driverIsEnabled(GL_LIGHTING) : -1);
    printf("program_lighting %d\n", glIsEnabled(GL_LIGHTING));
    void (*p)(void) = glXGetProcAddressARB((const GLubyte*)"glLightfv");
    printf("procaddress_is_linked_symbol %d\n", p == (void (*)(void))dlsym(RTLD_DEFAULT, "glLightfv"));
    glXMakeCurrent(dpy, None, NULL);
    glXDestroyContext(dpy, ctx);
    XDestroyWindow(dpy, win);
    XCloseDisplay(dpy);
    return 0;
}
