/* Headless GLUT runtime: one OSMesa "window", a virtual clock, injected input and PNG output. */
#include <GL/glut.h>
#include <GL/osmesa.h>

#include <errno.h>
#include <limits.h>
#include <png.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* One injected input event, delivered before frame `frame` (0-based) is displayed. */
typedef enum { EV_KEY, EV_SPECIAL, EV_DRAG } EventKind;
typedef struct {
  EventKind kind;
  int frame;
  int code;           /* key (EV_KEY) or GLUT_KEY_* (EV_SPECIAL) */
  int x0, y0, x1, y1; /* EV_DRAG */
} Event;

typedef struct {
  unsigned int due; /* virtual ms */
  unsigned long seq;
  void (*func)(int);
  int value;
} Timer;

static struct {
  int initialised;
  int frames;
  double frame_ms;
  char* keys;
  char* out;
  int readpixels; /* read the frame back with glReadPixels instead of from the buffer */
  int verbose;

  unsigned int display_mode;
  int init_x, init_y, init_w, init_h;
  int win_w, win_h;
  int window;
  char title[256];
  OSMesaContext ctx;
  unsigned char* pixels;

  int frame;           /* frames completed */
  unsigned int now_ms; /* virtual clock */
  int in_loop;
  int frame_written;
  int mouse_x, mouse_y;

  Event* events;
  int n_events, events_cap, next_event;
  Timer* timers;
  int n_timers, timers_cap;
  unsigned long timer_seq;

  void (*display)(void);
  void (*reshape)(int, int);
  void (*keyboard)(unsigned char, int, int);
  void (*keyboard_up)(unsigned char, int, int);
  void (*special)(int, int, int);
  void (*special_up)(int, int, int);
  void (*mouse)(int, int, int, int);
  void (*motion)(int, int);
  void (*passive_motion)(int, int);
  void (*idle)(void);
} G = {.frames = 1, .frame_ms = 1000.0 / 60.0, .init_x = -1, .init_y = -1, .init_w = 300,
       .init_h = 300};

static void die(const char* fmt, ...) {
  va_list ap;
  va_start(ap, fmt);
  fputs("glshim_glut: ", stderr);
  vfprintf(stderr, fmt, ap);
  fputc('\n', stderr);
  va_end(ap);
  exit(2);
}

static char* dup_string(const char* s) {
  size_t n = strlen(s) + 1;
  char* d = malloc(n);
  if (!d) die("out of memory");
  memcpy(d, s, n);
  return d;
}

static int parse_int(const char* what, const char* s, int lo, int hi) {
  char* end = NULL;
  long v;
  errno = 0;
  v = strtol(s, &end, 10);
  if (errno || end == s || *end || v < lo || v > hi) die("%s: bad value '%s'", what, s);
  return (int)v;
}

static double parse_ms(const char* what, const char* s) {
  char* end = NULL;
  double v = strtod(s, &end);
  if (end == s || *end || !(v >= 0.0) || v > 1e6) die("%s: bad value '%s'", what, s);
  return v;
}

/* ---- input sequences ------------------------------------------------------------------- */

static void push_event(Event e) {
  if (G.n_events == G.events_cap) {
    int cap = G.events_cap ? G.events_cap * 2 : 64;
    Event* p = realloc(G.events, (size_t)cap * sizeof(Event));
    if (!p) die("out of memory");
    G.events = p;
    G.events_cap = cap;
  }
  G.events[G.n_events++] = e;
}

typedef struct {
  const char* name;
  int special; /* 1: special callback, 0: keyboard callback */
  int code;
} KeyName;

static const KeyName kKeyNames[] = {
    {"F1", 1, GLUT_KEY_F1},
    {"F2", 1, GLUT_KEY_F2},
    {"F3", 1, GLUT_KEY_F3},
    {"F4", 1, GLUT_KEY_F4},
    {"F5", 1, GLUT_KEY_F5},
    {"F6", 1, GLUT_KEY_F6},
    {"F7", 1, GLUT_KEY_F7},
    {"F8", 1, GLUT_KEY_F8},
    {"F9", 1, GLUT_KEY_F9},
    {"F10", 1, GLUT_KEY_F10},
    {"F11", 1, GLUT_KEY_F11},
    {"F12", 1, GLUT_KEY_F12},
    {"LEFT", 1, GLUT_KEY_LEFT},
    {"UP", 1, GLUT_KEY_UP},
    {"RIGHT", 1, GLUT_KEY_RIGHT},
    {"DOWN", 1, GLUT_KEY_DOWN},
    {"PAGE_UP", 1, GLUT_KEY_PAGE_UP},
    {"PAGE_DOWN", 1, GLUT_KEY_PAGE_DOWN},
    {"HOME", 1, GLUT_KEY_HOME},
    {"END", 1, GLUT_KEY_END},
    {"INSERT", 1, GLUT_KEY_INSERT},
    {"SPACE", 0, ' '},
    {"ESC", 0, 27},
    {"ENTER", 0, 13},
    {"TAB", 0, 9},
    {"BACKSPACE", 0, 8},
    {"DELETE", 0, 127},
    {"LT", 0, '<'},
    {"GT", 0, '>'},
};

/* Parses SEQ (see README.md): plain characters are keys; <NAME>, <NAME*n>, <c*n> are named or
 * repeated keys; <@k> delivers what follows after frame k (k frames displayed), <+k> k frames
 * after the previous mark; <DRAG x0,y0,x1,y1> is a left-button drag. */
static void parse_keys(const char* seq) {
  int frame = 0;
  const char* p = seq;
  while (*p) {
    Event e;
    memset(&e, 0, sizeof e);
    if (*p != '<' || p[1] == '\0' || !strchr(p + 1, '>')) {
      e.kind = EV_KEY;
      e.frame = frame;
      e.code = (unsigned char)*p++;
      push_event(e);
      continue;
    }
    {
      const char* close = strchr(p + 1, '>');
      char tok[64];
      size_t len = (size_t)(close - (p + 1));
      char* star;
      int repeat = 1, i;
      if (len == 0) {
        /* "<>" : a literal '<' followed by '>' */
        e.kind = EV_KEY;
        e.frame = frame;
        e.code = '<';
        push_event(e);
        p++;
        continue;
      }
      if (len >= sizeof tok) die("--glut-keys: token too long near '%s'", p);
      memcpy(tok, p + 1, len);
      tok[len] = '\0';
      p = close + 1;

      if (tok[0] == '@' || tok[0] == '+') {
        int k = parse_int("--glut-keys frame mark", tok + 1, 0, INT_MAX / 2);
        int target = tok[0] == '@' ? k : frame + k;
        if (target < frame) die("--glut-keys: <%s> goes back in time", tok);
        frame = target;
        continue;
      }
      if (strncmp(tok, "DRAG ", 5) == 0) {
        if (sscanf(tok + 5, "%d,%d,%d,%d", &e.x0, &e.y0, &e.x1, &e.y1) != 4)
          die("--glut-keys: bad drag <%s> (want <DRAG x0,y0,x1,y1>)", tok);
        e.kind = EV_DRAG;
        e.frame = frame;
        push_event(e);
        continue;
      }
      star = strrchr(tok, '*');
      if (star && star != tok && star[1]) {
        repeat = parse_int("--glut-keys repeat", star + 1, 1, 10000);
        *star = '\0';
      }
      if (strlen(tok) == 1) {
        e.kind = EV_KEY;
        e.code = (unsigned char)tok[0];
      } else {
        size_t k;
        int found = 0;
        for (k = 0; k < sizeof kKeyNames / sizeof kKeyNames[0]; k++) {
          if (strcmp(kKeyNames[k].name, tok) == 0) {
            e.kind = kKeyNames[k].special ? EV_SPECIAL : EV_KEY;
            e.code = kKeyNames[k].code;
            found = 1;
            break;
          }
        }
        if (!found) die("--glut-keys: unknown key <%s>", tok);
      }
      e.frame = frame;
      for (i = 0; i < repeat; i++) push_event(e);
    }
  }
}

static void deliver(const Event* e) {
  switch (e->kind) {
    case EV_KEY:
      if (G.keyboard) G.keyboard((unsigned char)e->code, G.mouse_x, G.mouse_y);
      if (G.keyboard_up) G.keyboard_up((unsigned char)e->code, G.mouse_x, G.mouse_y);
      break;
    case EV_SPECIAL:
      if (G.special) G.special(e->code, G.mouse_x, G.mouse_y);
      if (G.special_up) G.special_up(e->code, G.mouse_x, G.mouse_y);
      break;
    case EV_DRAG:
      G.mouse_x = e->x0;
      G.mouse_y = e->y0;
      if (G.mouse) G.mouse(GLUT_LEFT_BUTTON, GLUT_DOWN, e->x0, e->y0);
      G.mouse_x = e->x1;
      G.mouse_y = e->y1;
      if (G.motion) G.motion(e->x1, e->y1);
      if (G.mouse) G.mouse(GLUT_LEFT_BUTTON, GLUT_UP, e->x1, e->y1);
      break;
  }
}

/* ---- PNG ------------------------------------------------------------------------------- */

/* `frame`: RGBA rows, bottom row first. */
static void write_png_rows(const char* path, const unsigned char* frame) {
  FILE* f;
  png_structp png;
  png_infop info;
  png_bytep row;
  int y, x;
  f = fopen(path, "wb");
  if (!f) die("cannot write %s: %s", path, strerror(errno));
  png = png_create_write_struct(PNG_LIBPNG_VER_STRING, NULL, NULL, NULL);
  info = png ? png_create_info_struct(png) : NULL;
  row = malloc((size_t)G.win_w * 3);
  if (!png || !info || !row) die("out of memory writing %s", path);
  if (setjmp(png_jmpbuf(png))) die("libpng failed writing %s", path);
  png_init_io(png, f);
  png_set_IHDR(png, info, (png_uint_32)G.win_w, (png_uint_32)G.win_h, 8, PNG_COLOR_TYPE_RGB,
               PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
  png_write_info(png, info);
  /* OSMesa's row 0 is the bottom of the window; PNG rows go top down. */
  for (y = G.win_h - 1; y >= 0; y--) {
    const unsigned char* src = frame + (size_t)y * (size_t)G.win_w * 4;
    for (x = 0; x < G.win_w; x++) {
      row[3 * x + 0] = src[4 * x + 0];
      row[3 * x + 1] = src[4 * x + 1];
      row[3 * x + 2] = src[4 * x + 2];
    }
    png_write_row(png, row);
  }
  png_write_end(png, NULL);
  png_destroy_write_struct(&png, &info);
  free(row);
  if (fclose(f) != 0) die("cannot write %s: %s", path, strerror(errno));
  if (G.verbose) fprintf(stderr, "glshim_glut: wrote %s\n", path);
}

/* The frame comes straight from the OSMesa buffer, or through glReadPixels if asked. */
static void write_png(const char* path) {
  unsigned char* frame;
  if (!G.pixels) die("no window to write to %s", path);
  if (!G.readpixels) {
    write_png_rows(path, G.pixels);
    return;
  }
  frame = malloc((size_t)G.win_w * (size_t)G.win_h * 4);
  if (!frame) die("out of memory writing %s", path);
  glReadPixels(0, 0, G.win_w, G.win_h, GL_RGBA, GL_UNSIGNED_BYTE, frame);
  write_png_rows(path, frame);
  free(frame);
}

/* Writes the frame being finished if it is one we were asked for. */
static void maybe_write_frame(void) {
  if (!G.out || G.frame_written || !G.in_loop) return;
  if (strchr(G.out, '%')) {
    char path[4096];
    snprintf(path, sizeof path, G.out, G.frame + 1);
    glFinish();
    write_png(path);
  } else if (G.frame + 1 == G.frames) {
    glFinish();
    write_png(G.out);
  }
  G.frame_written = 1;
}

/* ---- initialisation -------------------------------------------------------------------- */

/* Takes "--name VALUE" or "--name=VALUE" at argv[*i]; returns VALUE or NULL if not this name. */
static const char* take_arg(int argc, char** argv, int* i, const char* name) {
  size_t n = strlen(name);
  if (strncmp(argv[*i], name, n) != 0) return NULL;
  if (argv[*i][n] == '=') return argv[*i] + n + 1;
  if (argv[*i][n] != '\0') return NULL;
  if (*i + 1 >= argc) die("%s needs a value", name);
  (*i)++;
  return argv[*i];
}

static int parse_readback(const char* s) {
  if (strcmp(s, "buffer") == 0) return 0;
  if (strcmp(s, "readpixels") == 0) return 1;
  die("--glut-readback: want 'buffer' or 'readpixels', not '%s'", s);
  return 0;
}

void glutInit(int* pargc, char** argv) {
  const char* env;
  int i, o;
  if (G.initialised) return;
  G.initialised = 1;

  if ((env = getenv("GLSHIM_GLUT_FRAMES")) && *env)
    G.frames = parse_int("GLSHIM_GLUT_FRAMES", env, 1, INT_MAX / 2);
  if ((env = getenv("GLSHIM_GLUT_FRAME_MS")) && *env)
    G.frame_ms = parse_ms("GLSHIM_GLUT_FRAME_MS", env);
  if ((env = getenv("GLSHIM_GLUT_KEYS")) && *env) G.keys = dup_string(env);
  if ((env = getenv("GLSHIM_GLUT_OUT")) && *env) G.out = dup_string(env);
  if ((env = getenv("GLSHIM_GLUT_READBACK")) && *env) G.readpixels = parse_readback(env);
  if ((env = getenv("GLSHIM_GLUT_VERBOSE")) && *env) G.verbose = atoi(env);

  if (pargc && argv) {
    int argc = *pargc;
    for (i = 1, o = 1; i < argc; i++) {
      const char* v;
      if ((v = take_arg(argc, argv, &i, "--glut-frames"))) {
        G.frames = parse_int("--glut-frames", v, 1, INT_MAX / 2);
      } else if ((v = take_arg(argc, argv, &i, "--glut-frame-ms"))) {
        G.frame_ms = parse_ms("--glut-frame-ms", v);
      } else if ((v = take_arg(argc, argv, &i, "--glut-keys"))) {
        free(G.keys);
        G.keys = dup_string(v);
      } else if ((v = take_arg(argc, argv, &i, "--glut-out"))) {
        free(G.out);
        G.out = dup_string(v);
      } else if ((v = take_arg(argc, argv, &i, "--glut-readback"))) {
        G.readpixels = parse_readback(v);
      } else if (strcmp(argv[i], "--glut-verbose") == 0) {
        G.verbose = 1;
      } else {
        argv[o++] = argv[i];
      }
    }
    if (o < argc) argv[o] = NULL;
    *pargc = o;
  }
  if (G.keys) parse_keys(G.keys);
}

void glutInitWindowPosition(int x, int y) {
  G.init_x = x;
  G.init_y = y;
}

void glutInitWindowSize(int width, int height) {
  if (width > 0 && height > 0) {
    G.init_w = width;
    G.init_h = height;
  }
}

void glutInitDisplayMode(unsigned int displayMode) { G.display_mode = displayMode; }

int glutCreateWindow(const char* title) {
  GLint depth = (G.display_mode & GLUT_DEPTH) ? 24 : 0;
  GLint stencil = (G.display_mode & GLUT_STENCIL) ? 8 : 0;
  GLint accum = (G.display_mode & GLUT_ACCUM) ? 16 : 0;
  if (!G.initialised) die("glutCreateWindow called before glutInit");
  if (G.window) die("only one window is supported");
  G.win_w = G.init_w;
  G.win_h = G.init_h;
  G.pixels = calloc((size_t)G.win_w * (size_t)G.win_h, 4);
  if (!G.pixels) die("out of memory for a %dx%d window", G.win_w, G.win_h);
  G.ctx = OSMesaCreateContextExt(OSMESA_RGBA, depth, stencil, accum, NULL);
  if (!G.ctx) die("OSMesaCreateContextExt failed");
  if (!OSMesaMakeCurrent(G.ctx, G.pixels, GL_UNSIGNED_BYTE, G.win_w, G.win_h))
    die("OSMesaMakeCurrent failed");
  glutSetWindowTitle(title);
  G.window = 1;
  return G.window;
}

void glutDestroyWindow(int window) {
  if (window != G.window || !G.window) return;
  OSMesaMakeCurrent(NULL, NULL, GL_UNSIGNED_BYTE, 0, 0);
  OSMesaDestroyContext(G.ctx);
  free(G.pixels);
  G.ctx = NULL;
  G.pixels = NULL;
  G.window = 0;
}

int glutGetWindow(void) { return G.window; }

void glutSetWindowTitle(const char* title) {
  snprintf(G.title, sizeof G.title, "%s", title ? title : "");
}

void glutReshapeWindow(int width, int height) {
  /* The buffer is fixed at creation; a resize is reported as the original size. */
  (void)width;
  (void)height;
}

void glutPostRedisplay(void) {}

void glutSwapBuffers(void) {
  glFlush();
  maybe_write_frame();
}

/* ---- callbacks ------------------------------------------------------------------------- */

void glutDisplayFunc(void (*callback)(void)) { G.display = callback; }
void glutReshapeFunc(void (*callback)(int, int)) { G.reshape = callback; }
void glutKeyboardFunc(void (*callback)(unsigned char, int, int)) { G.keyboard = callback; }
void glutKeyboardUpFunc(void (*callback)(unsigned char, int, int)) { G.keyboard_up = callback; }
void glutSpecialFunc(void (*callback)(int, int, int)) { G.special = callback; }
void glutSpecialUpFunc(void (*callback)(int, int, int)) { G.special_up = callback; }
void glutMouseFunc(void (*callback)(int, int, int, int)) { G.mouse = callback; }
void glutMotionFunc(void (*callback)(int, int)) { G.motion = callback; }
void glutPassiveMotionFunc(void (*callback)(int, int)) { G.passive_motion = callback; }
void glutIdleFunc(void (*callback)(void)) { G.idle = callback; }

void glutTimerFunc(unsigned int time, void (*callback)(int), int value) {
  Timer t;
  if (!callback) return;
  if (G.n_timers == G.timers_cap) {
    int cap = G.timers_cap ? G.timers_cap * 2 : 16;
    Timer* p = realloc(G.timers, (size_t)cap * sizeof(Timer));
    if (!p) die("out of memory");
    G.timers = p;
    G.timers_cap = cap;
  }
  t.due = G.now_ms + time;
  t.seq = G.timer_seq++;
  t.func = callback;
  t.value = value;
  G.timers[G.n_timers++] = t;
}

/* Fires every timer due by now, earliest first (ties in registration order). A timer that a
 * callback registers waits for the next frame, so a 0 ms timer re-arming itself cannot spin. */
static void run_timers(void) {
  unsigned long registered_before = G.timer_seq;
  for (;;) {
    int best = -1, i;
    Timer t;
    for (i = 0; i < G.n_timers; i++) {
      if (G.timers[i].due > G.now_ms || G.timers[i].seq >= registered_before) continue;
      if (best < 0 || G.timers[i].due < G.timers[best].due ||
          (G.timers[i].due == G.timers[best].due && G.timers[i].seq < G.timers[best].seq))
        best = i;
    }
    if (best < 0) return;
    t = G.timers[best];
    G.timers[best] = G.timers[--G.n_timers];
    t.func(t.value);
  }
}

int glutGet(GLenum query) {
  switch (query) {
    case GLUT_ELAPSED_TIME: return (int)G.now_ms;
    case GLUT_WINDOW_X: return G.init_x < 0 ? 0 : G.init_x;
    case GLUT_WINDOW_Y: return G.init_y < 0 ? 0 : G.init_y;
    case GLUT_WINDOW_WIDTH: return G.window ? G.win_w : 0;
    case GLUT_WINDOW_HEIGHT: return G.window ? G.win_h : 0;
    case GLUT_WINDOW_BUFFER_SIZE: return 32;
    case GLUT_WINDOW_RED_SIZE:
    case GLUT_WINDOW_GREEN_SIZE:
    case GLUT_WINDOW_BLUE_SIZE:
    case GLUT_WINDOW_ALPHA_SIZE: return 8;
    case GLUT_WINDOW_DEPTH_SIZE: return (G.display_mode & GLUT_DEPTH) ? 24 : 0;
    case GLUT_WINDOW_STENCIL_SIZE: return (G.display_mode & GLUT_STENCIL) ? 8 : 0;
    case GLUT_WINDOW_ACCUM_RED_SIZE:
    case GLUT_WINDOW_ACCUM_GREEN_SIZE:
    case GLUT_WINDOW_ACCUM_BLUE_SIZE:
    case GLUT_WINDOW_ACCUM_ALPHA_SIZE: return (G.display_mode & GLUT_ACCUM) ? 16 : 0;
    case GLUT_WINDOW_DOUBLEBUFFER: return (G.display_mode & GLUT_DOUBLE) ? 1 : 0;
    case GLUT_WINDOW_RGBA: return 1;
    case GLUT_WINDOW_PARENT:
    case GLUT_WINDOW_NUM_CHILDREN:
    case GLUT_WINDOW_COLORMAP_SIZE:
    case GLUT_WINDOW_NUM_SAMPLES:
    case GLUT_WINDOW_STEREO:
    case GLUT_WINDOW_CURSOR: return 0;
    case GLUT_SCREEN_WIDTH: return 1920;
    case GLUT_SCREEN_HEIGHT: return 1080;
    case GLUT_SCREEN_WIDTH_MM: return 508;
    case GLUT_SCREEN_HEIGHT_MM: return 286;
    case GLUT_DISPLAY_MODE_POSSIBLE: return 1;
    case GLUT_INIT_WINDOW_X: return G.init_x;
    case GLUT_INIT_WINDOW_Y: return G.init_y;
    case GLUT_INIT_WINDOW_WIDTH: return G.init_w;
    case GLUT_INIT_WINDOW_HEIGHT: return G.init_h;
    case GLUT_INIT_DISPLAY_MODE: return (int)G.display_mode;
    default: return -1;
  }
}

int glutGetModifiers(void) { return 0; }

/* ---- the loop -------------------------------------------------------------------------- */

static void set_clock(int frame) { G.now_ms = (unsigned int)((double)frame * G.frame_ms + 1e-9); }

void glutMainLoop(void) {
  if (!G.window) die("glutMainLoop called without a window");
  if (!G.display) die("glutMainLoop called without a display callback");
  G.in_loop = 1;
  set_clock(0);
  if (G.reshape) {
    G.reshape(G.win_w, G.win_h);
  } else {
    glViewport(0, 0, G.win_w, G.win_h);
  }
  for (G.frame = 0; G.frame < G.frames; G.frame++) {
    set_clock(G.frame);
    G.frame_written = 0;
    while (G.next_event < G.n_events && G.events[G.next_event].frame <= G.frame)
      deliver(&G.events[G.next_event++]);
    if (G.idle) G.idle();
    run_timers();
    G.display();
    /* A single-buffered program never calls glutSwapBuffers: write what it drew. */
    maybe_write_frame();
  }
  if (G.next_event < G.n_events)
    fprintf(stderr, "glshim_glut: %d injected events after the last frame were dropped\n",
            G.n_events - G.next_event);
  glutDestroyWindow(G.window);
  free(G.events);
  free(G.timers);
  free(G.keys);
  free(G.out);
  exit(0);
}
