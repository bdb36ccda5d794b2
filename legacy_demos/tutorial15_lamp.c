/*
 * Tutorial 15 - a lamp that really lights.
 *
 * GL_EMISSION only makes an object look lit; it lights nothing else. To make a lamp, put a
 * light source where the lamp is: here GL_LIGHT1 rides on a small glowing ball that orbits
 * the teapot. The ball's own light reaches its surface from inside (n.L <= 0), so the ball
 * shows its emission and nothing more.
 *
 * The orbit angle is theta = 45 + speed * t degrees, t the animation time (stopped by space):
 * the first frame, or any frame after pressing space before it, shows theta = 45 exactly.
 *
 * Keys:  e emission   l lamp light   a attenuation   f fill light   c lamp colour
 *        k skip the emission reset (watch it leak into the next object)
 *        + / - orbit speed   v local viewer
 *        space pause   r reset   h help   Esc quit   mouse drag rotates
 */
#include <GL/glut.h>
#include <stdio.h>
#include <stdlib.h>

#define FLOOR_CELLS 40
#define NUM_COLORS 4

static int emission_on, lamp_light_on, attenuation, fill_on, lamp_color, skip_reset;
static int local_viewer, paused;
static float speed; /* degrees per second */

static float rot_x, rot_y;
static int dragging, drag_x, drag_y;
static int last_ms;
static double anim_seconds;

static GLuint floor_list;

static const GLfloat lamp_colors[NUM_COLORS][4] = {
    {1.0f, 0.9f, 0.6f, 1.0f},   /* warm */
    {0.6f, 0.8f, 1.0f, 1.0f},   /* cool */
    {1.0f, 0.35f, 0.25f, 1.0f}, /* red */
    {0.5f, 1.0f, 0.5f, 1.0f}};  /* green */

static const GLfloat attenuations[3][3] = {
    {1.0f, 0.2f, 0.08f},  /* soft */
    {1.0f, 0.7f, 0.5f},   /* strong */
    {1.0f, 0.0f, 0.0f}};  /* none */

static void reset(void)
{
    emission_on = 1;
    lamp_light_on = 1;
    attenuation = 0;
    fill_on = 0;
    lamp_color = 0;
    skip_reset = 0;
    local_viewer = 0;
    paused = 0;
    speed = 30.0f;
    rot_x = rot_y = 0.0f;
    anim_seconds = 0.0;
}

static void print_help(void)
{
    printf("Tutorial 15 - a lamp that really lights\n");
    printf("  e      lamp emission on/off\n");
    printf("  l      lamp light (GL_LIGHT1) on/off\n");
    printf("  a      attenuation (1,0.2,0.08) / (1,0.7,0.5) / (1,0,0)\n");
    printf("  f      fill light (GL_LIGHT0, directional, 0.15) on/off\n");
    printf("  c      lamp colour\n");
    printf("  k      skip resetting the emission after the lamp\n");
    printf("  + / -  orbit speed\n");
    printf("  v      local viewer on/off\n");
    printf("  space  pause   r reset   h help   Esc quit\n");
    printf("  mouse  drag to rotate\n");
    fflush(stdout);
}

static void build_floor(void)
{
    int i, j;
    const float size = 10.0f, step = size / FLOOR_CELLS;
    floor_list = glGenLists(1);
    glNewList(floor_list, GL_COMPILE);
    for (i = 0; i < FLOOR_CELLS; i++) {
        float z0 = -size / 2 + i * step, z1 = z0 + step;
        glBegin(GL_TRIANGLE_STRIP);
        glNormal3f(0.0f, 1.0f, 0.0f);
        for (j = 0; j <= FLOOR_CELLS; j++) {
            float x = -size / 2 + j * step;
            glVertex3f(x, -1.0f, z0);    /* far edge first: counter-clockwise from above */
            glVertex3f(x, -1.0f, z1);
        }
        glEnd();
    }
    glEndList();
}

static void init(void)
{
    GLfloat black[] = {0.0f, 0.0f, 0.0f, 1.0f};
    GLfloat white[] = {1.0f, 1.0f, 1.0f, 1.0f};
    GLfloat fill[] = {0.15f, 0.15f, 0.15f, 1.0f};
    GLfloat scene_ambient[] = {0.1f, 0.1f, 0.1f, 1.0f};

    glClearColor(0.02f, 0.02f, 0.04f, 1.0f);
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_LIGHTING);
    glShadeModel(GL_SMOOTH);
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, scene_ambient);

    glLightfv(GL_LIGHT1, GL_AMBIENT, black);
    glLightfv(GL_LIGHT1, GL_SPECULAR, white);

    glLightfv(GL_LIGHT0, GL_AMBIENT, black);
    glLightfv(GL_LIGHT0, GL_DIFFUSE, fill);
    glLightfv(GL_LIGHT0, GL_SPECULAR, black);
    build_floor();
}

static void reshape(int w, int h)
{
    if (h == 0)
        h = 1;
    glViewport(0, 0, w, h);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluPerspective(45.0, (GLdouble)w / (GLdouble)h, 0.5, 100.0);
    glMatrixMode(GL_MODELVIEW);
}

static void material(const GLfloat *ambient, const GLfloat *diffuse, const GLfloat *specular,
                     GLfloat shininess)
{
    glMaterialfv(GL_FRONT, GL_AMBIENT, ambient);
    glMaterialfv(GL_FRONT, GL_DIFFUSE, diffuse);
    glMaterialfv(GL_FRONT, GL_SPECULAR, specular);
    glMaterialf(GL_FRONT, GL_SHININESS, shininess);
}

static void display(void)
{
    GLfloat fill_dir[] = {-1.0f, 2.0f, 1.0f, 0.0f};
    GLfloat at_lamp[] = {0.0f, 0.0f, 0.0f, 1.0f};
    GLfloat black[] = {0.0f, 0.0f, 0.0f, 1.0f};
    GLfloat no_emission[] = {0.0f, 0.0f, 0.0f, 1.0f};
    GLfloat floor_color[] = {0.6f, 0.6f, 0.6f, 1.0f};
    GLfloat pot_ambient[] = {0.2f, 0.2f, 0.2f, 1.0f};
    GLfloat pot_diffuse[] = {0.7f, 0.7f, 0.7f, 1.0f};
    GLfloat pot_specular[] = {0.9f, 0.9f, 0.9f, 1.0f};
    GLfloat ball_color[] = {0.3f, 0.5f, 0.8f, 1.0f};
    GLfloat ball_specular[] = {0.5f, 0.5f, 0.5f, 1.0f};
    GLfloat box_color[] = {0.8f, 0.4f, 0.3f, 1.0f};
    GLfloat box_specular[] = {0.3f, 0.3f, 0.3f, 1.0f};
    const GLfloat *color = lamp_colors[lamp_color];
    double theta;
    int now = glutGet(GLUT_ELAPSED_TIME);

    if (!paused)
        anim_seconds += (now - last_ms) / 1000.0;
    last_ms = now;
    theta = 45.0 + speed * anim_seconds;

    glLightModeli(GL_LIGHT_MODEL_LOCAL_VIEWER, local_viewer ? GL_TRUE : GL_FALSE);
    glLightfv(GL_LIGHT1, GL_DIFFUSE, color);
    glLightf(GL_LIGHT1, GL_CONSTANT_ATTENUATION, attenuations[attenuation][0]);
    glLightf(GL_LIGHT1, GL_LINEAR_ATTENUATION, attenuations[attenuation][1]);
    glLightf(GL_LIGHT1, GL_QUADRATIC_ATTENUATION, attenuations[attenuation][2]);
    if (lamp_light_on)
        glEnable(GL_LIGHT1);
    else
        glDisable(GL_LIGHT1);
    if (fill_on)
        glEnable(GL_LIGHT0);
    else
        glDisable(GL_LIGHT0);

    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    gluLookAt(0.0, 4.0, 8.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0);
    glRotatef(rot_x, 1.0f, 0.0f, 0.0f);
    glRotatef(rot_y, 0.0f, 1.0f, 0.0f);
    glLightfv(GL_LIGHT0, GL_POSITION, fill_dir);

    /* The lamp first: its light must be in place before anything it lights is drawn. */
    glPushMatrix();
    glRotatef((GLfloat)theta, 0.0f, 1.0f, 0.0f);
    glTranslatef(2.0f, 1.0f, 0.0f);
    glLightfv(GL_LIGHT1, GL_POSITION, at_lamp);
    material(black, black, black, 0.0f);
    glMaterialfv(GL_FRONT, GL_EMISSION, emission_on ? color : no_emission);
    glutSolidSphere(0.25, 24, 24);
    glPopMatrix();
    if (!skip_reset)
        glMaterialfv(GL_FRONT, GL_EMISSION, no_emission);

    /* the floor */
    material(floor_color, floor_color, black, 0.0f);
    glCallList(floor_list);

    /* the teapot at the origin */
    material(pot_ambient, pot_diffuse, pot_specular, 64.0f);
    glFrontFace(GL_CW);              /* GLUT's teapot is wound clockwise */
    glutSolidTeapot(1.0);
    glFrontFace(GL_CCW);

    /* a sphere on the right, a cube on the left */
    material(ball_color, ball_color, ball_specular, 32.0f);
    glPushMatrix();
    glTranslatef(2.5f, 0.0f, 0.0f);
    glutSolidSphere(0.7, 32, 24);
    glPopMatrix();

    material(box_color, box_color, box_specular, 16.0f);
    glPushMatrix();
    glTranslatef(-2.5f, 0.0f, 0.0f);
    glutSolidCube(1.2);
    glPopMatrix();

    glutSwapBuffers();
}

static void keyboard(unsigned char key, int x, int y)
{
    (void)x;
    (void)y;
    switch (key) {
    case 27:
        exit(0);
    case 'h':
        print_help();
        break;
    case ' ':
        paused = !paused;
        break;
    case 'r':
        reset();
        break;
    case 'e':
        emission_on = !emission_on;
        break;
    case 'l':
        lamp_light_on = !lamp_light_on;
        break;
    case 'a':
        attenuation = (attenuation + 1) % 3;
        break;
    case 'f':
        fill_on = !fill_on;
        break;
    case 'c':
        lamp_color = (lamp_color + 1) % NUM_COLORS;
        break;
    case 'k':
        skip_reset = !skip_reset;
        break;
    case '+':
    case '=':
        if (speed < 180.0f)
            speed += 15.0f;
        break;
    case '-':
        if (speed > -180.0f)
            speed -= 15.0f;
        break;
    case 'v':
        local_viewer = !local_viewer;
        break;
    default:
        return;
    }
    glutPostRedisplay();
}

static void mouse(int button, int state, int x, int y)
{
    if (button == GLUT_LEFT_BUTTON) {
        dragging = (state == GLUT_DOWN);
        drag_x = x;
        drag_y = y;
    }
}

static void motion(int x, int y)
{
    if (!dragging)
        return;
    rot_y += (x - drag_x) * 0.5f;
    rot_x += (y - drag_y) * 0.5f;
    drag_x = x;
    drag_y = y;
    glutPostRedisplay();
}

static void idle(void)
{
    if (!paused)
        glutPostRedisplay();
}

int main(int argc, char **argv)
{
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB | GLUT_DEPTH);
    glutInitWindowSize(640, 480);
    glutInitWindowPosition(100, 100);
    glutCreateWindow("Tutorial 15 - a lamp that really lights");
    reset();
    init();
    last_ms = glutGet(GLUT_ELAPSED_TIME);
    glutReshapeFunc(reshape);
    glutDisplayFunc(display);
    glutKeyboardFunc(keyboard);
    glutMouseFunc(mouse);
    glutMotionFunc(motion);
    glutIdleFunc(idle);
    glutMainLoop();
    return 0;
}
