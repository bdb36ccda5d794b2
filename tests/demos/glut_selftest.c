/* glut_selftest: checks the headless GLUT's loop against its contract (libglshim/glut/README.md).
 *
 * Run it with:
 *   glut_selftest --glut-frames 4 --glut-frame-ms 10 --glut-keys 'a<F1><@2>b<DRAG 1,2,5,7><+1>c' \
 *                 --glut-out OUT.png extra-arg
 * It records every callback with the virtual time and, when glutMainLoop exits, prints the log
 * and "PASS" or "FAIL: ..." (exit status 0 / 1, from an atexit handler). The frame drawn is
 * solid (51, 102, 153) so the PNG can be probed.
 */
#include <GL/glut.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static char log_buf[4096];
static int frames, reshapes, timer_fired, failures;
static const char *expected =
    "reshape 64x32 t=0;"
    "key a t=0;special 1 t=0;idle t=0;display t=0;"
    "idle t=10;timer 7 t=10;display t=10;"
    "key b t=20;mouse 0 0 1,2 t=20;motion 5,7 t=20;mouse 0 1 5,7 t=20;idle t=20;display t=20;"
    "key c t=30;idle t=30;display t=30;";

static void logf_(const char *fmt, int a, int b, int c, int d)
{
    char item[128];
    snprintf(item, sizeof item, fmt, a, b, c, d);
    strncat(log_buf, item, sizeof log_buf - strlen(log_buf) - 1);
}

static int now(void) { return glutGet(GLUT_ELAPSED_TIME); }

static void reshape(int w, int h) { reshapes++; logf_("reshape %dx%d t=%d;", w, h, now(), 0); }
static void keyboard(unsigned char k, int x, int y)
{
    (void)x;
    (void)y;
    logf_("key %c t=%d;", k, now(), 0, 0);
}
static void special(int k, int x, int y)
{
    (void)x;
    (void)y;
    logf_("special %d t=%d;", k, now(), 0, 0);
}
static void mouse(int b, int s, int x, int y)
{
    char item[64];
    snprintf(item, sizeof item, "mouse %d %d %d,%d t=%d;", b, s, x, y, now());
    strncat(log_buf, item, sizeof log_buf - strlen(log_buf) - 1);
}
static void motion(int x, int y) { logf_("motion %d,%d t=%d;", x, y, now(), 0); }
static void idle(void) { logf_("idle t=%d;", now(), 0, 0, 0); }
static void timer(int v)
{
    timer_fired++;
    logf_("timer %d t=%d;", v, now(), 0, 0);
}
static void display(void)
{
    frames++;
    logf_("display t=%d;", now(), 0, 0, 0);
    glClearColor(0.2f, 0.4f, 0.6f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    glutSwapBuffers();
}

static void check(int ok, const char *what)
{
    if (!ok) {
        printf("FAIL: %s\n", what);
        failures++;
    }
}

static void at_exit(void)
{
    printf("log: %s\n", log_buf);
    check(strcmp(log_buf, expected) == 0, "callback sequence");
    check(frames == 4, "4 frames");
    check(reshapes == 1, "one reshape");
    check(timer_fired == 1, "timer fired once");
    if (failures) {
        printf("expected: %s\n", expected);
        fflush(stdout);
        _Exit(1);
    }
    printf("PASS\n");
}

int main(int argc, char **argv)
{
    glutInit(&argc, argv);
    check(argc == 2 && strcmp(argv[1], "extra-arg") == 0 && argv[2] == NULL,
          "glutInit removes its own arguments and keeps the others");
    glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB | GLUT_DEPTH);
    glutInitWindowSize(64, 32);
    check(glutGet(GLUT_WINDOW_WIDTH) == 0, "no window yet");
    glutCreateWindow("selftest");
    check(glutGet(GLUT_WINDOW_WIDTH) == 64 && glutGet(GLUT_WINDOW_HEIGHT) == 32, "window size");
    check(glutGet(GLUT_WINDOW_DEPTH_SIZE) == 24 && glutGet(GLUT_WINDOW_DOUBLEBUFFER) == 1,
          "display mode");
    check(glutGet(GLUT_ELAPSED_TIME) == 0, "clock starts at 0");
    glutReshapeFunc(reshape);
    glutDisplayFunc(display);
    glutKeyboardFunc(keyboard);
    glutSpecialFunc(special);
    glutMouseFunc(mouse);
    glutMotionFunc(motion);
    glutIdleFunc(idle);
    glutTimerFunc(5, timer, 7);
    atexit(at_exit);
    glutMainLoop();
    printf("FAIL: glutMainLoop returned\n");
    return 1;
}
