/*
 * Tutorial 13 - positional, directional and spot lights.
 *
 * GL_POSITION's w picks the kind: w = 1 a point in the scene, w = 0 a direction. A spot is a
 * positional light with a direction, a cutoff and an exponent; positional lights attenuate.
 * The floor is a 50x50 mesh so that per-vertex lighting can show the spot and the falloff.
 *
 *   GL_LIGHT1  positional at (-2, 2, 2)
 *   GL_LIGHT2  directional from (1, 1, 1)
 *   GL_LIGHT3  spot at (0, 4, 0) pointing down, cutoff 30, exponent 10
 *
 * Keys:  1 2 3 only that light      F1 F2 F3 toggle each light
 *        a attenuation (1,0,0) / (1,0.2,0.08) / (0,0,0.25)
 *        [ ] spot cutoff -/+ 5 (0..90)   0 cutoff 180 (no spot)
 *        ; ' spot exponent -/+ 5 (0..128)
 *        m markers   left/right move the sphere
 *        space pause   r reset   h help   Esc quit   mouse drag rotates
 */
#include <GL/glut.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>

#define FLOOR_CELLS 50

static int light_on[3];          /* GL_LIGHT1..GL_LIGHT3 */
static int attenuation;          /* index into attenuations */
static float cutoff, exponent;
static int markers, paused;
static float sphere_x;

static float rot_x, rot_y;
static int dragging, drag_x, drag_y;
static int last_ms;
static double anim_seconds;

static GLuint floor_list;

static const GLfloat attenuations[3][3] = {
    {1.0f, 0.0f, 0.0f}, {1.0f, 0.2f, 0.08f}, {0.0f, 0.0f, 0.25f}};

static GLfloat light1_pos[] = {-2.0f, 2.0f, 2.0f, 1.0f};
static GLfloat light2_pos[] = {1.0f, 1.0f, 1.0f, 0.0f};
static GLfloat light3_pos[] = {0.0f, 4.0f, 0.0f, 1.0f};
static GLfloat light3_dir[] = {0.0f, -1.0f, 0.0f};

static void reset(void)
{
    light_on[0] = 1;
    light_on[1] = 0;
    light_on[2] = 0;
    attenuation = 0;
    cutoff = 30.0f;
    exponent = 10.0f;
    markers = 0;
    paused = 0;
    sphere_x = 0.0f;
    rot_x = rot_y = 0.0f;
    anim_seconds = 0.0;
}

static void print_help(void)
{
    printf("Tutorial 13 - positional, directional and spot lights\n");
    printf("  1 2 3     only light 1 (positional) / 2 (directional) / 3 (spot)\n");
    printf("  F1 F2 F3  toggle light 1 / 2 / 3\n");
    printf("  a         attenuation (1,0,0) / (1,0.2,0.08) / (0,0,0.25)\n");
    printf("  [ ]       spot cutoff -/+ 5 degrees (0..90)\n");
    printf("  0         spot cutoff 180 (an ordinary positional light)\n");
    printf("  ; '       spot exponent -/+ 5 (0..128)\n");
    printf("  m         markers: point, direction line, cone\n");
    printf("  left/right  move the sphere along x\n");
    printf("  space pause   r reset   h help   Esc quit\n");
    printf("  mouse     drag to rotate\n");
    fflush(stdout);
}

static void build_floor(void)
{
    int i, j;
    const float size = 10.0f, step = size / FLOOR_CELLS;
    floor_list = glGenLists(1);
    glNewList(floor_list, GL_COMPILE);
    glNormal3f(0.0f, 1.0f, 0.0f);
    glBegin(GL_QUADS);
    for (i = 0; i < FLOOR_CELLS; i++) {
        for (j = 0; j < FLOOR_CELLS; j++) {
            float x0 = -size / 2 + j * step, x1 = x0 + step;
            float z0 = -size / 2 + i * step, z1 = z0 + step;
            glVertex3f(x0, -1.0f, z0);   /* counter-clockwise seen from above */
            glVertex3f(x0, -1.0f, z1);
            glVertex3f(x1, -1.0f, z1);
            glVertex3f(x1, -1.0f, z0);
        }
    }
    glEnd();
    glEndList();
}

static void init(void)
{
    GLfloat white[] = {1.0f, 1.0f, 1.0f, 1.0f};
    GLfloat dim[] = {0.1f, 0.1f, 0.1f, 1.0f};
    GLenum lights[3] = {GL_LIGHT1, GL_LIGHT2, GL_LIGHT3};
    int i;

    glClearColor(0.05f, 0.05f, 0.08f, 1.0f);
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_LIGHTING);
    glShadeModel(GL_SMOOTH);
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, dim);
    for (i = 0; i < 3; i++) {
        glLightfv(lights[i], GL_AMBIENT, dim);
        glLightfv(lights[i], GL_DIFFUSE, white);
        glLightfv(lights[i], GL_SPECULAR, white);
    }
    glPointSize(6.0f);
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

static void object_material(void)
{
    GLfloat diffuse[] = {0.8f, 0.8f, 0.8f, 1.0f};
    GLfloat specular[] = {0.5f, 0.5f, 0.5f, 1.0f};
    glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, diffuse);
    glMaterialfv(GL_FRONT, GL_SPECULAR, specular);
    glMaterialf(GL_FRONT, GL_SHININESS, 32.0f);
}

static void floor_material(void)
{
    GLfloat diffuse[] = {0.6f, 0.6f, 0.6f, 1.0f};
    GLfloat none[] = {0.0f, 0.0f, 0.0f, 1.0f};
    glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, diffuse);
    glMaterialfv(GL_FRONT, GL_SPECULAR, none);
    glMaterialf(GL_FRONT, GL_SHININESS, 0.0f);
}

static void draw_markers(void)
{
    glDisable(GL_LIGHTING);
    if (light_on[0]) {
        glColor3f(1.0f, 1.0f, 0.3f);
        glBegin(GL_POINTS);
        glVertex3fv(light1_pos);
        glEnd();
    }
    if (light_on[1]) {
        glColor3f(0.3f, 1.0f, 1.0f);
        glBegin(GL_LINES);
        glVertex3f(0.0f, 0.0f, 0.0f);
        glVertex3f(3.0f * light2_pos[0], 3.0f * light2_pos[1], 3.0f * light2_pos[2]);
        glEnd();
    }
    if (light_on[2]) {
        glColor3f(1.0f, 0.5f, 1.0f);
        glBegin(GL_POINTS);
        glVertex3fv(light3_pos);
        glEnd();
        if (cutoff > 0.0f && cutoff < 90.0f) {
            /* the cone the spot lights, from the light down to the floor */
            float height = light3_pos[1] + 1.0f;
            float radius = height * (float)tan(cutoff * 3.14159265358979 / 180.0);
            glPushMatrix();
            glTranslatef(light3_pos[0], -1.0f, light3_pos[2]);
            glRotatef(-90.0f, 1.0f, 0.0f, 0.0f);    /* the cone's +z axis becomes +y */
            glutWireCone(radius, height, 24, 1);
            glPopMatrix();
        }
    }
    glEnable(GL_LIGHTING);
}

static void display(void)
{
    GLenum lights[3] = {GL_LIGHT1, GL_LIGHT2, GL_LIGHT3};
    GLfloat spin;
    int i, now = glutGet(GLUT_ELAPSED_TIME);
    if (!paused)
        anim_seconds += (now - last_ms) / 1000.0;
    last_ms = now;
    spin = (GLfloat)(anim_seconds * 30.0);

    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    gluLookAt(0.0, 5.0, 9.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0);
    glRotatef(rot_x, 1.0f, 0.0f, 0.0f);
    glRotatef(rot_y, 0.0f, 1.0f, 0.0f);

    /* positions (and the spot direction) go through the modelview now: after the view */
    glLightfv(GL_LIGHT1, GL_POSITION, light1_pos);
    glLightfv(GL_LIGHT2, GL_POSITION, light2_pos);
    glLightfv(GL_LIGHT3, GL_POSITION, light3_pos);
    glLightfv(GL_LIGHT3, GL_SPOT_DIRECTION, light3_dir);
    glLightf(GL_LIGHT3, GL_SPOT_CUTOFF, cutoff);
    glLightf(GL_LIGHT3, GL_SPOT_EXPONENT, exponent);
    for (i = 0; i < 3; i++) {
        glLightf(lights[i], GL_CONSTANT_ATTENUATION, attenuations[attenuation][0]);
        glLightf(lights[i], GL_LINEAR_ATTENUATION, attenuations[attenuation][1]);
        glLightf(lights[i], GL_QUADRATIC_ATTENUATION, attenuations[attenuation][2]);
        if (light_on[i])
            glEnable(lights[i]);
        else
            glDisable(lights[i]);
    }

    floor_material();
    glCallList(floor_list);

    object_material();
    glPushMatrix();
    glTranslatef(sphere_x, -0.3f, 1.0f);
    glutSolidSphere(0.7, 32, 24);
    glPopMatrix();

    glPushMatrix();
    glTranslatef(-2.5f, -0.37f, -1.0f);
    glRotatef(spin, 0.0f, 1.0f, 0.0f);
    glFrontFace(GL_CW);              /* GLUT's teapot is wound clockwise */
    glutSolidTeapot(0.8);
    glFrontFace(GL_CCW);
    glPopMatrix();

    glPushMatrix();
    glTranslatef(2.5f, -0.4f, -1.0f);
    glRotatef(30.0f, 0.0f, 1.0f, 0.0f);
    glutSolidCube(1.2);
    glPopMatrix();

    if (markers)
        draw_markers();

    glutSwapBuffers();
}

static void only_light(int which)
{
    int i;
    for (i = 0; i < 3; i++)
        light_on[i] = (i == which);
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
    case '1':
    case '2':
    case '3':
        only_light(key - '1');
        break;
    case 'a':
        attenuation = (attenuation + 1) % 3;
        break;
    case '[':
        if (cutoff > 90.0f)
            cutoff = 90.0f;
        else if (cutoff >= 5.0f)
            cutoff -= 5.0f;
        break;
    case ']':
        if (cutoff <= 85.0f)
            cutoff += 5.0f;
        break;
    case '0':
        cutoff = 180.0f;
        break;
    case ';':
        exponent = exponent >= 5.0f ? exponent - 5.0f : 0.0f;
        break;
    case '\'':
        exponent = exponent <= 123.0f ? exponent + 5.0f : 128.0f;
        break;
    case 'm':
        markers = !markers;
        break;
    default:
        return;
    }
    glutPostRedisplay();
}

static void special(int key, int x, int y)
{
    (void)x;
    (void)y;
    switch (key) {
    case GLUT_KEY_F1:
    case GLUT_KEY_F2:
    case GLUT_KEY_F3:
        light_on[key - GLUT_KEY_F1] = !light_on[key - GLUT_KEY_F1];
        break;
    case GLUT_KEY_LEFT:
        if (sphere_x > -3.5f)
            sphere_x -= 0.5f;
        break;
    case GLUT_KEY_RIGHT:
        if (sphere_x < 3.5f)
            sphere_x += 0.5f;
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
    glutCreateWindow("Tutorial 13 - positional, directional and spot lights");
    reset();
    init();
    last_ms = glutGet(GLUT_ELAPSED_TIME);
    glutReshapeFunc(reshape);
    glutDisplayFunc(display);
    glutKeyboardFunc(keyboard);
    glutSpecialFunc(special);
    glutMouseFunc(mouse);
    glutMotionFunc(motion);
    glutIdleFunc(idle);
    glutMainLoop();
    return 0;
}
