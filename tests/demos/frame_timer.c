/* frame_timer: an LD_PRELOAD library that times a GLUT program's frames from inside it.
 *
 *   GLSHIM_FRAME_TIMES=FILE LD_PRELOAD=libglshim_frame_timer.so <demo> --glut-frames N ...
 *
 * It wraps glutSwapBuffers: before handing over to the real one (glshim_glut's, or freeglut's)
 * it finishes the frame with glFinish (whichever glFinish the program binds to: glshim's or
 * OSMesa's) and reads CLOCK_MONOTONIC. At exit it writes to FILE
 *   first <ms from the library's load to the end of frame 1 (start-up + first frame)>
 *   <ms between the ends of frames k and k+1>, one line per frame after the first
 * so the steady-state time per frame (display callback, glshim's CPU lighting, llvmpipe) can be
 * taken as a median, free of process start-up and of the PNG written after the last frame.
 * Used by tests/scripts/demos.sh. Without GLSHIM_FRAME_TIMES it only passes calls through.
 */
#define _GNU_SOURCE
#include <dlfcn.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#define MAX_FRAMES 4096

static double start_ms, ends[MAX_FRAMES];
static int nframes;

static double now_ms(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec * 1e3 + (double)ts.tv_nsec / 1e6;
}

__attribute__((constructor)) static void frame_timer_start(void) { start_ms = now_ms(); }

__attribute__((destructor)) static void frame_timer_report(void)
{
    const char *path = getenv("GLSHIM_FRAME_TIMES");
    FILE *f;
    int i;
    if (!path || !*path || nframes == 0)
        return;
    f = fopen(path, "w");
    if (!f)
        return;
    fprintf(f, "first %.3f\n", ends[0] - start_ms);
    for (i = 1; i < nframes; i++)
        fprintf(f, "%.3f\n", ends[i] - ends[i - 1]);
    fclose(f);
}

typedef void (*VoidFn)(void);

/* ISO C forbids converting a data pointer to a function pointer; POSIX dlsym requires it to
 * work, so go through memcpy. */
static VoidFn lookup(void *handle, const char *name)
{
    void *p = dlsym(handle, name);
    VoidFn fn = NULL;
    if (p)
        memcpy(&fn, &p, sizeof fn);
    return fn;
}

void glutSwapBuffers(void)
{
    static VoidFn real_swap, gl_finish;
    if (!real_swap) {
        real_swap = lookup(RTLD_NEXT, "glutSwapBuffers");
        gl_finish = lookup(RTLD_DEFAULT, "glFinish");
        if (!real_swap) {
            fprintf(stderr, "frame_timer: no glutSwapBuffers below the preload\n");
            abort();
        }
    }
    if (gl_finish)
        gl_finish();
    if (nframes < MAX_FRAMES)
        ends[nframes++] = now_ms();
    real_swap();
}
