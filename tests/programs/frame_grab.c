// A preloaded frame grabber for comparing real programs run natively and under glshim.
//
// It makes a program's frames repeatable and captures one of them:
//   - the clocks (gettimeofday, clock_gettime, time) are a virtual clock that starts at a fixed
//     instant and moves only by FRAME_GRAB_STEP_US (default 1/30 s) per swap and by whatever the
//     program asks to sleep (nanosleep, usleep, clock_nanosleep return at once), so animations
//     and random seeds taken from the time are the same in every run;
//   - getpid answers a constant (seeds are often time ^ pid);
//   - at swap FRAME_GRAB_AT (glXSwapBuffers, eglSwapBuffers, SDL_GL_SwapWindow, SDL_GL_SwapBuffers)
//     it reads the back buffer with glReadPixels, writes it to FRAME_GRAB_OUT as a binary PPM and
//     exits with status 0.
// Used by tests/programs/programs.sh (./run programs), never by the suite's tests.
#define _GNU_SOURCE
#include <dlfcn.h>
#include <errno.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/time.h>
#include <time.h>
#include <unistd.h>

// dlsym's object pointer as a function pointer (through an integer: ISO C has no direct cast).
#define FN(type, ptr) ((type)(uintptr_t)(ptr))
// glibc declares the time arguments nonnull; programs still pass NULL, and are answered.
#pragma GCC diagnostic ignored "-Wnonnull-compare"

#define GL_VIEWPORT 0x0BA2
#define GL_BACK 0x0405
#define GL_RGB 0x1907
#define GL_UNSIGNED_BYTE 0x1401
#define GL_PACK_ALIGNMENT 0x0D05
#define GL_READ_BUFFER 0x0C02
#define GL_READ_FRAMEBUFFER_BINDING 0x8CAA

static const int64_t kStart = 1700000000LL * 1000000LL;  // a fixed instant, in microseconds
static int64_t g_now = 0;                                  // microseconds since kStart
static long g_swaps = 0;

static long env_long(const char* name, long fallback) {
    const char* v = getenv(name);
    return v && *v ? strtol(v, NULL, 10) : fallback;
}

static void advance(int64_t us) {
    if (us > 0) g_now += us;
}

static void to_timespec(int64_t us, struct timespec* ts) {
    ts->tv_sec = (time_t)(us / 1000000);
    ts->tv_nsec = (long)(us % 1000000) * 1000;
}

int gettimeofday(struct timeval* tv, void* tz) {
    (void)tz;
    if (tv) {
        const int64_t t = kStart + g_now;
        tv->tv_sec = (time_t)(t / 1000000);
        tv->tv_usec = (suseconds_t)(t % 1000000);
    }
    return 0;
}

int clock_gettime(clockid_t id, struct timespec* ts) {
    if (!ts) return 0;
    // Process and thread CPU clocks stay the real ones: the program measures itself with them,
    // it does not animate with them.
    if (id == CLOCK_PROCESS_CPUTIME_ID || id == CLOCK_THREAD_CPUTIME_ID) {
        static int (*real)(clockid_t, struct timespec*);
        if (!real) real = FN(int (*)(clockid_t, struct timespec*), dlsym(RTLD_NEXT, "clock_gettime"));
        return real ? real(id, ts) : -1;
    }
    to_timespec(id == CLOCK_REALTIME ? kStart + g_now : g_now + 1000000, ts);
    return 0;
}

time_t time(time_t* out) {
    const time_t t = (time_t)((kStart + g_now) / 1000000);
    if (out) *out = t;
    return t;
}

pid_t getpid(void) { return 4242; }

int nanosleep(const struct timespec* req, struct timespec* rem) {
    if (req) advance((int64_t)req->tv_sec * 1000000 + req->tv_nsec / 1000);
    if (rem) rem->tv_sec = rem->tv_nsec = 0;
    return 0;
}

int clock_nanosleep(clockid_t id, int flags, const struct timespec* req, struct timespec* rem) {
    (void)id;
    if (req) {
        const int64_t us = (int64_t)req->tv_sec * 1000000 + req->tv_nsec / 1000;
        advance(flags & TIMER_ABSTIME ? us - (id == CLOCK_REALTIME ? kStart + g_now : g_now + 1000000) : us);
    }
    if (rem) rem->tv_sec = rem->tv_nsec = 0;
    return 0;
}

int usleep(useconds_t us) {
    advance(us);
    return 0;
}

unsigned int sleep(unsigned int s) {
    advance((int64_t)s * 1000000);
    return 0;
}

// The GL entry points the grab uses, from whatever comes after this library (glshim when it is
// preloaded after it, the driver otherwise).
static void* gl(const char* name) {
    void* p = dlsym(RTLD_NEXT, name);
    return p ? p : dlsym(RTLD_DEFAULT, name);
}

static void grab(void) {
    void (*getIntegerv)(unsigned, int*) = FN(void (*)(unsigned, int*), gl("glGetIntegerv"));
    void (*readBuffer)(unsigned) = FN(void (*)(unsigned), gl("glReadBuffer"));
    void (*pixelStorei)(unsigned, int) = FN(void (*)(unsigned, int), gl("glPixelStorei"));
    void (*readPixels)(int, int, int, int, unsigned, unsigned, void*) =
        FN(void (*)(int, int, int, int, unsigned, unsigned, void*), gl("glReadPixels"));
    const char* out = getenv("FRAME_GRAB_OUT");
    if (!getIntegerv || !readPixels || !out) {
        fprintf(stderr, "frame_grab: no glReadPixels or no FRAME_GRAB_OUT\n");
        _exit(3);
    }
    int vp[4] = {0, 0, 0, 0};
    const long w = env_long("FRAME_GRAB_WIDTH", 0), h = env_long("FRAME_GRAB_HEIGHT", 0);
    if (w > 0 && h > 0) {
        vp[2] = (int)w;
        vp[3] = (int)h;
    } else {
        getIntegerv(GL_VIEWPORT, vp);
    }
    if (vp[2] <= 0 || vp[3] <= 0 || vp[2] > 8192 || vp[3] > 8192) {
        fprintf(stderr, "frame_grab: no frame size\n");
        _exit(3);
    }
    int fbo = 0;
    getIntegerv(GL_READ_FRAMEBUFFER_BINDING, &fbo);
    if (fbo == 0 && readBuffer) readBuffer(GL_BACK);
    if (pixelStorei) pixelStorei(GL_PACK_ALIGNMENT, 1);
    const size_t row = (size_t)vp[2] * 3;
    unsigned char* px = malloc(row * (size_t)vp[3]);
    if (!px) _exit(3);
    readPixels(0, 0, vp[2], vp[3], GL_RGB, GL_UNSIGNED_BYTE, px);
    FILE* f = fopen(out, "wb");
    if (!f) _exit(3);
    fprintf(f, "P6\n%d %d\n255\n", vp[2], vp[3]);
    for (int y = vp[3] - 1; y >= 0; --y) fwrite(px + row * (size_t)y, 1, row, f);
    fclose(f);
    exit(0);  // atexit handlers run: glshim's GLSHIM_STATS report among them
}

// One swap: the frame is grabbed before it is shown, then the clock moves one frame on.
static void swapped(void) {
    ++g_swaps;
    if (g_swaps >= env_long("FRAME_GRAB_AT", 60)) grab();
    advance(env_long("FRAME_GRAB_STEP_US", 33333));
}

void glXSwapBuffers(void* dpy, unsigned long drawable) {
    static void (*real)(void*, unsigned long);
    swapped();
    if (!real) real = FN(void (*)(void*, unsigned long), dlsym(RTLD_NEXT, "glXSwapBuffers"));
    if (real) real(dpy, drawable);
}

unsigned eglSwapBuffers(void* dpy, void* surface) {
    static unsigned (*real)(void*, void*);
    swapped();
    if (!real) real = FN(unsigned (*)(void*, void*), dlsym(RTLD_NEXT, "eglSwapBuffers"));
    return real ? real(dpy, surface) : 0;
}

void SDL_GL_SwapWindow(void* window) {
    static void (*real)(void*);
    swapped();
    if (!real) real = FN(void (*)(void*), dlsym(RTLD_NEXT, "SDL_GL_SwapWindow"));
    if (real) real(window);
}

void SDL_GL_SwapBuffers(void) {
    static void (*real)(void);
    swapped();
    if (!real) real = FN(void (*)(void), dlsym(RTLD_NEXT, "SDL_GL_SwapBuffers"));
    if (real) real();
}
