/*
 * Tutorial 12 - light and the orientation of surfaces.
 *
 * Lighting needs normals: they must be there, face outward and be unit length. In a row: a
 * hand-made cube (GL_QUADS, one normal per face), a UV sphere compiled into display lists
 * (per-vertex, per-face or no normals: then the cube's last normal sticks), and a 16x16 quad. One positional light, GL_LIGHT1, with a small unlit marker.
 * Colours come in through glColor and GL_COLOR_MATERIAL (front faces only).
 *
 * Keys:  l lighting   1 light 1   s flat / smooth   n sphere: per-vertex / per-face / no normals
 *        v show normals   i invert the surfaces (normals and winding: inside out)
 *        z quad under glScalef(1,1,3), then also GL_NORMALIZE, then back
 *        t two-sided lighting   c colour material   arrows move the light
 *        space pause   r reset   h help   Esc quit   mouse drag rotates
 */
#include <GL/glut.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>

#define PI 3.14159265358979323846
#define SLICES 24
#define STACKS 12
#define QUAD_CELLS 16
#define NORMAL_LENGTH 0.25f

enum { NORMALS_PER_FACE, NORMALS_PER_VERTEX, NORMALS_NONE };
enum { SCALE_OFF, SCALE_ON, SCALE_NORMALIZE };

static int lighting, light1, smooth, normal_mode, show_normals, inverted, scale_mode;
static int two_side, color_material, paused;
static GLfloat light_pos[4];

static GLuint sphere_list, sphere_normals_list;
static int lists_built_for = -1;     /* normal_mode * 2 + inverted of the compiled lists */

static float rot_x, rot_y;
static int dragging, drag_x, drag_y;
static int last_ms;
static double anim_seconds;

static void reset(void)
{
    lighting = 1;
    light1 = 1;
    smooth = 1;
    normal_mode = NORMALS_PER_VERTEX;
    show_normals = 0;
    inverted = 0;
    scale_mode = SCALE_OFF;
    two_side = 0;
    color_material = 1;
    paused = 0;
    light_pos[0] = 0.0f;
    light_pos[1] = 2.0f;
    light_pos[2] = 3.0f;
    light_pos[3] = 1.0f;
    rot_x = rot_y = 0.0f;
    anim_seconds = 0.0;
}

static void print_help(void)
{
    printf("Tutorial 12 - light and the orientation of surfaces\n");
    printf("  l       lighting on/off\n");
    printf("  1       light 1 on/off\n");
    printf("  s       flat / smooth shading\n");
    printf("  n       sphere normals: per-vertex / per-face / none (the last normal sticks)\n");
    printf("  v       show normals as lines\n");
    printf("  i       invert the surfaces (normals and winding)\n");
    printf("  z       quad scaled by (1,1,3) / also GL_NORMALIZE / neither\n");
    printf("  t       two-sided lighting on/off\n");
    printf("  c       colour material on/off\n");
    printf("  arrows  move the light\n");
    printf("  space   pause   r reset   h help   Esc quit\n");
    printf("  mouse   drag to rotate\n");
    fflush(stdout);
}

/* One vertex with its normal (none at all if with_normal is 0); in "lines" mode, a line
 * showing the normal instead. Normals are negated for inside-out surfaces. */
static void put(const GLfloat *n, const GLfloat *v, int with_normal, int lines)
{
    GLfloat s = inverted ? -1.0f : 1.0f;
    if (lines) {
        if (!with_normal)
            return;
        glVertex3fv(v);
        glVertex3f(v[0] + s * n[0] * NORMAL_LENGTH, v[1] + s * n[1] * NORMAL_LENGTH,
                   v[2] + s * n[2] * NORMAL_LENGTH);
        return;
    }
    if (with_normal)
        glNormal3f(s * n[0], s * n[1], s * n[2]);
    glVertex3fv(v);
}

/* A quad given counter-clockwise from outside; inside out, it is sent clockwise. With n NULL
 * every corner gets face_n; with face_n NULL too, no normal is sent. */
static void put_quad(const GLfloat *face_n, GLfloat v[4][3], GLfloat n[4][3], int lines)
{
    int k;
    for (k = 0; k < 4; k++) {
        int i = inverted ? 3 - k : k;
        put(n ? n[i] : face_n, v[i], face_n != NULL || n != NULL, lines);
    }
}

static void sphere_point(int stack, int slice, GLfloat p[3])
{
    double theta = PI * stack / STACKS, phi = 2.0 * PI * slice / SLICES;
    p[0] = (GLfloat)(sin(theta) * cos(phi));
    p[1] = (GLfloat)cos(theta);
    p[2] = (GLfloat)(-sin(theta) * sin(phi));
}

/* The UV sphere, radius 1, as GL_QUADS (the ones at the poles have two equal corners). */
static void sphere_geometry(int lines)
{
    int i, j, k;
    glBegin(lines ? GL_LINES : GL_QUADS);
    for (i = 0; i < STACKS; i++) {
        for (j = 0; j < SLICES; j++) {
            GLfloat v[4][3], face_n[3], d1[3], d2[3], len;
            sphere_point(i, j, v[0]);
            sphere_point(i + 1, j, v[1]);
            sphere_point(i + 1, j + 1, v[2]);
            sphere_point(i, j + 1, v[3]);
            /* the face normal: cross product of the diagonals (works for the pole quads) */
            for (k = 0; k < 3; k++) {
                d1[k] = v[2][k] - v[0][k];
                d2[k] = v[3][k] - v[1][k];
            }
            face_n[0] = d1[1] * d2[2] - d1[2] * d2[1];
            face_n[1] = d1[2] * d2[0] - d1[0] * d2[2];
            face_n[2] = d1[0] * d2[1] - d1[1] * d2[0];
            len = (GLfloat)sqrt(face_n[0] * face_n[0] + face_n[1] * face_n[1] +
                                face_n[2] * face_n[2]);
            for (k = 0; k < 3; k++)
                face_n[k] /= len;
            /* on a unit sphere the position is the vertex normal */
            if (normal_mode == NORMALS_PER_VERTEX)
                put_quad(NULL, v, v, lines);
            else if (normal_mode == NORMALS_PER_FACE)
                put_quad(face_n, v, NULL, lines);
            else
                put_quad(NULL, v, NULL, lines);   /* whatever normal is current applies */
        }
    }
    glEnd();
}

static void build_sphere_lists(void)
{
    if (lists_built_for == normal_mode * 2 + inverted)
        return;
    if (!sphere_list) {
        sphere_list = glGenLists(2);
        sphere_normals_list = sphere_list + 1;
    }
    glNewList(sphere_list, GL_COMPILE);
    sphere_geometry(0);
    glEndList();
    glNewList(sphere_normals_list, GL_COMPILE);
    sphere_geometry(1);
    glEndList();
    lists_built_for = normal_mode * 2 + inverted;
}

/* The hand-made cube: half-size 0.7, one quad and one normal per face. */
static void cube_geometry(int lines)
{
    static const GLfloat face_normals[6][3] = {
        {0, 0, 1}, {0, 0, -1}, {1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}};
    static const int corners[6][4] = {/* corner c: bit 0 set = +x, bit 1 = +y, bit 2 = +z */
                                      {4, 5, 7, 6}, {1, 0, 2, 3}, {5, 1, 3, 7},
                                      {0, 4, 6, 2}, {6, 7, 3, 2}, {0, 1, 5, 4}};
    int f, k;
    glBegin(lines ? GL_LINES : GL_QUADS);
    for (f = 0; f < 6; f++) {
        GLfloat v[4][3];
        for (k = 0; k < 4; k++) {
            int c = corners[f][k];
            v[k][0] = (c & 1) ? 0.7f : -0.7f;
            v[k][1] = (c & 2) ? 0.7f : -0.7f;
            v[k][2] = (c & 4) ? 0.7f : -0.7f;
        }
        put_quad(face_normals[f], v, NULL, lines);
    }
    glEnd();
}

/* The 2x2 quad in the z = 0 plane, facing +z, as QUAD_CELLS strips of QUAD_CELLS cells. */
static void quad_geometry(int lines)
{
    static const GLfloat n[3] = {0.0f, 0.0f, 1.0f};
    int i, j;
    for (i = 0; i < QUAD_CELLS; i++) {
        GLfloat y_top = 1.0f - 2.0f * i / QUAD_CELLS;
        GLfloat y_bottom = 1.0f - 2.0f * (i + 1) / QUAD_CELLS;
        glBegin(lines ? GL_LINES : GL_QUAD_STRIP);
        for (j = 0; j <= QUAD_CELLS; j++) {
            GLfloat x = -1.0f + 2.0f * j / QUAD_CELLS;
            GLfloat top[3], bottom[3];
            top[0] = bottom[0] = x;
            top[1] = y_top;
            bottom[1] = y_bottom;
            top[2] = bottom[2] = 0.0f;
            /* (top, bottom) pairs make counter-clockwise quads; inside out, (bottom, top) */
            if (!inverted) {
                put(n, top, 1, lines);
                put(n, bottom, 1, lines);
            } else {
                put(n, bottom, 1, lines);
                put(n, top, 1, lines);
            }
        }
        glEnd();
    }
}

static void init(void)
{
    GLfloat ambient[] = {0.25f, 0.25f, 0.25f, 1.0f};
    GLfloat diffuse[] = {1.0f, 1.0f, 1.0f, 1.0f};     /* light 1 is black by default */
    GLfloat specular[] = {0.0f, 0.0f, 0.0f, 1.0f};

    glClearColor(0.1f, 0.1f, 0.15f, 1.0f);
    glEnable(GL_DEPTH_TEST);
    glLightfv(GL_LIGHT1, GL_AMBIENT, ambient);
    glLightfv(GL_LIGHT1, GL_DIFFUSE, diffuse);
    glLightfv(GL_LIGHT1, GL_SPECULAR, specular);
    glColorMaterial(GL_FRONT, GL_AMBIENT_AND_DIFFUSE);
    glPointSize(8.0f);
}

static void reshape(int w, int h)
{
    if (h == 0)
        h = 1;
    glViewport(0, 0, w, h);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluPerspective(45.0, (GLdouble)w / (GLdouble)h, 0.1, 100.0);
    glMatrixMode(GL_MODELVIEW);
}

static void set_enable(GLenum cap, int on)
{
    if (on)
        glEnable(cap);
    else
        glDisable(cap);
}

static void display(void)
{
    GLfloat spin;
    int now = glutGet(GLUT_ELAPSED_TIME);
    if (!paused)
        anim_seconds += (now - last_ms) / 1000.0;
    last_ms = now;
    spin = (GLfloat)(anim_seconds * 20.0);

    build_sphere_lists();

    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    gluLookAt(0.0, 1.5, 8.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0);
    glRotatef(rot_x, 1.0f, 0.0f, 0.0f);
    glRotatef(rot_y, 0.0f, 1.0f, 0.0f);
    glLightfv(GL_LIGHT1, GL_POSITION, light_pos);    /* after the view, every frame */

    set_enable(GL_LIGHTING, lighting);
    set_enable(GL_LIGHT1, light1);
    set_enable(GL_NORMALIZE, scale_mode == SCALE_NORMALIZE);
    glShadeModel(smooth ? GL_SMOOTH : GL_FLAT);
    glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, two_side ? GL_TRUE : GL_FALSE);
    if (color_material) {
        glEnable(GL_COLOR_MATERIAL);
    } else {
        /* without it glColor no longer reaches the material: everything is GL's default */
        GLfloat mat_ambient[] = {0.2f, 0.2f, 0.2f, 1.0f};
        GLfloat mat_diffuse[] = {0.8f, 0.8f, 0.8f, 1.0f};
        glDisable(GL_COLOR_MATERIAL);
        glMaterialfv(GL_FRONT_AND_BACK, GL_AMBIENT, mat_ambient);
        glMaterialfv(GL_FRONT_AND_BACK, GL_DIFFUSE, mat_diffuse);
    }

    /* the cube, red */
    glPushMatrix();
    glTranslatef(-2.8f, 0.0f, 0.0f);
    glRotatef(20.0f, 1.0f, 0.0f, 0.0f);
    glRotatef(30.0f + spin, 0.0f, 1.0f, 0.0f);
    glColor3f(0.9f, 0.2f, 0.2f);
    cube_geometry(0);
    glPopMatrix();

    /* the sphere, green, from its display list */
    glPushMatrix();
    glRotatef(spin, 0.0f, 1.0f, 0.0f);
    glColor3f(0.2f, 0.8f, 0.3f);
    glCallList(sphere_list);
    glPopMatrix();

    /* the quad, blue, optionally squashed through a non-uniform scale */
    glPushMatrix();
    glTranslatef(2.8f, 0.0f, 0.0f);
    if (scale_mode != SCALE_OFF)
        glScalef(1.0f, 1.0f, 3.0f);
    glColor3f(0.25f, 0.4f, 0.95f);
    quad_geometry(0);
    glPopMatrix();

    /* unlit overlays: the normals and the light marker */
    glDisable(GL_LIGHTING);
    if (show_normals) {
        glColor3f(1.0f, 1.0f, 0.4f);
        glPushMatrix();
        glTranslatef(-2.8f, 0.0f, 0.0f);
        glRotatef(20.0f, 1.0f, 0.0f, 0.0f);
        glRotatef(30.0f + spin, 0.0f, 1.0f, 0.0f);
        cube_geometry(1);
        glPopMatrix();
        glPushMatrix();
        glRotatef(spin, 0.0f, 1.0f, 0.0f);
        glCallList(sphere_normals_list);
        glPopMatrix();
        glPushMatrix();
        glTranslatef(2.8f, 0.0f, 0.0f);
        if (scale_mode != SCALE_OFF)
            glScalef(1.0f, 1.0f, 3.0f);
        quad_geometry(1);
        glPopMatrix();
    }
    glColor3f(1.0f, 1.0f, 0.0f);
    glBegin(GL_POINTS);
    glVertex3fv(light_pos);
    glEnd();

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
    case 'l':
        lighting = !lighting;
        break;
    case '1':
        light1 = !light1;
        break;
    case 's':
        smooth = !smooth;
        break;
    case 'n':
        normal_mode = normal_mode == NORMALS_PER_VERTEX ? NORMALS_PER_FACE
                      : normal_mode == NORMALS_PER_FACE ? NORMALS_NONE
                                                        : NORMALS_PER_VERTEX;
        break;
    case 'v':
        show_normals = !show_normals;
        break;
    case 'i':
        inverted = !inverted;
        break;
    case 'z':
        scale_mode = (scale_mode + 1) % 3;
        break;
    case 't':
        two_side = !two_side;
        break;
    case 'c':
        color_material = !color_material;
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
    case GLUT_KEY_LEFT:
        light_pos[0] -= 0.5f;
        break;
    case GLUT_KEY_RIGHT:
        light_pos[0] += 0.5f;
        break;
    case GLUT_KEY_UP:
        light_pos[1] += 0.5f;
        break;
    case GLUT_KEY_DOWN:
        light_pos[1] -= 0.5f;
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
    glutCreateWindow("Tutorial 12 - light and the orientation of surfaces");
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
