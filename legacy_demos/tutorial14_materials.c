/*
 * Tutorial 14 - material properties.
 *
 * The Red Book's material.c scene: twelve spheres, one material each. Rows: no ambient,
 * grey ambient, coloured ambient. Columns: diffuse only, + specular (shininess 5),
 * + specular (shininess 100), + emission. One directional white light fixed to the viewer.
 *
 * Keys:  v local viewer      t two-sided lighting   s flat / smooth shading
 *        e emission column   g scene ambient 0 / 0.2 / 0.4
 *        o teapots instead of spheres                 + / - shininess x2 / /2
 *        p orthographic / perspective
 *        space pause   r reset   h help   Esc quit   mouse drag rotates
 */
#include <GL/glut.h>
#include <stdio.h>
#include <stdlib.h>

static int local_viewer = 0;
static int two_side = 0;
static int flat = 0;
static int emission_on = 1;
static int scene_ambient = 2;      /* index into scene_ambients */
static int teapots = 0;
static int perspective = 0;
static float shininess_scale = 1.0f;
static int paused = 0;

static float rot_x = 0.0f, rot_y = 0.0f; /* mouse drag */
static int dragging = 0, drag_x, drag_y;

static int last_ms = 0;
static double anim_seconds = 0.0; /* animation time, stops while paused */

static int win_w = 600, win_h = 450;

static const float scene_ambients[3] = {0.0f, 0.2f, 0.4f};

static void print_help(void)
{
    printf("Tutorial 14 - material properties\n");
    printf("  v      local viewer on/off\n");
    printf("  t      two-sided lighting on/off\n");
    printf("  s      flat / smooth shading\n");
    printf("  e      emission on the last column on/off\n");
    printf("  g      scene ambient 0 / 0.2 / 0.4\n");
    printf("  o      teapots instead of spheres\n");
    printf("  + / -  shininess x2 / x0.5\n");
    printf("  p      orthographic / perspective\n");
    printf("  space  pause   r reset   h help   Esc quit\n");
    printf("  mouse  drag to rotate\n");
    fflush(stdout);
}

static void reset(void)
{
    local_viewer = 0;
    two_side = 0;
    flat = 0;
    emission_on = 1;
    scene_ambient = 2;
    teapots = 0;
    perspective = 0;
    shininess_scale = 1.0f;
    paused = 0;
    rot_x = rot_y = 0.0f;
    anim_seconds = 0.0;
}

static void init(void)
{
    GLfloat ambient[] = {0.0f, 0.0f, 0.0f, 1.0f};
    GLfloat diffuse[] = {1.0f, 1.0f, 1.0f, 1.0f};

    glClearColor(0.0f, 0.1f, 0.1f, 0.0f);
    glEnable(GL_DEPTH_TEST);
    glShadeModel(GL_SMOOTH);

    glLightfv(GL_LIGHT0, GL_AMBIENT, ambient);
    glLightfv(GL_LIGHT0, GL_DIFFUSE, diffuse);
    /* GL_LIGHT0's specular is white by default */
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
}

static void set_projection(int w, int h)
{
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    if (perspective)
        gluPerspective(40.0, (GLfloat)w / (GLfloat)h, 1.0, 40.0);
    else if (w <= (h * 2))
        glOrtho(-6.0, 6.0, -3.0 * ((GLfloat)h * 2) / (GLfloat)w,
                3.0 * ((GLfloat)h * 2) / (GLfloat)w, -10.0, 10.0);
    else
        glOrtho(-6.0 * (GLfloat)w / ((GLfloat)h * 2), 6.0 * (GLfloat)w / ((GLfloat)h * 2),
                -3.0, 3.0, -10.0, 10.0);
    glMatrixMode(GL_MODELVIEW);
}

static void reshape(int w, int h)
{
    if (h == 0)
        h = 1;
    win_w = w;
    win_h = h;
    glViewport(0, 0, w, h);
    set_projection(w, h);
}

static void draw_object(GLfloat x, GLfloat y, GLfloat spin)
{
    glPushMatrix();
    glTranslatef(x, y, 0.0f);
    glRotatef(spin, 0.0f, 1.0f, 0.0f);
    if (teapots) {
        glFrontFace(GL_CW);             /* GLUT's teapot is wound clockwise */
        glutSolidTeapot(0.7);
        glFrontFace(GL_CCW);
    } else {
        glutSolidSphere(1.0, 16, 16);
    }
    glPopMatrix();
}

static void display(void)
{
    GLfloat position[] = {0.0f, 3.0f, 2.0f, 0.0f};
    GLfloat lmodel_ambient[] = {0.4f, 0.4f, 0.4f, 1.0f};

    GLfloat no_mat[] = {0.0f, 0.0f, 0.0f, 1.0f};
    GLfloat mat_ambient[] = {0.7f, 0.7f, 0.7f, 1.0f};
    GLfloat mat_ambient_color[] = {0.8f, 0.8f, 0.2f, 1.0f};
    GLfloat mat_diffuse[] = {0.1f, 0.5f, 0.8f, 1.0f};
    GLfloat mat_specular[] = {1.0f, 1.0f, 1.0f, 1.0f};
    GLfloat no_shininess[] = {0.0f};
    GLfloat low_shininess[] = {5.0f};
    GLfloat high_shininess[] = {100.0f};
    GLfloat mat_emission[] = {0.3f, 0.2f, 0.2f, 0.0f};

    const GLfloat *row_ambient[3];
    const GLfloat ys[3] = {3.0f, 0.0f, -3.0f};
    const GLfloat xs[4] = {-3.75f, -1.25f, 1.25f, 3.75f};
    GLfloat spin;
    int now, row;

    now = glutGet(GLUT_ELAPSED_TIME);
    if (!paused)
        anim_seconds += (now - last_ms) / 1000.0;
    last_ms = now;
    spin = (GLfloat)(anim_seconds * 30.0);   /* degrees: each object turns in place */

    row_ambient[0] = no_mat;
    row_ambient[1] = mat_ambient;
    row_ambient[2] = mat_ambient_color;

    lmodel_ambient[0] = lmodel_ambient[1] = lmodel_ambient[2] = scene_ambients[scene_ambient];
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, lmodel_ambient);
    glLightModeli(GL_LIGHT_MODEL_LOCAL_VIEWER, local_viewer ? GL_TRUE : GL_FALSE);
    glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, two_side ? GL_TRUE : GL_FALSE);
    glShadeModel(flat ? GL_FLAT : GL_SMOOTH);

    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glLoadIdentity();
    /* The light is set with an identity modelview: it stays fixed relative to the viewer. */
    glLightfv(GL_LIGHT0, GL_POSITION, position);
    if (perspective)
        glTranslatef(0.0f, 0.0f, -14.0f);
    glRotatef(rot_x, 1.0f, 0.0f, 0.0f);
    glRotatef(rot_y, 0.0f, 1.0f, 0.0f);

    for (row = 0; row < 3; row++) {
        GLfloat low[1], high[1];
        low[0] = low_shininess[0] * shininess_scale;
        high[0] = high_shininess[0] * shininess_scale;
        if (low[0] > 128.0f) low[0] = 128.0f;
        if (high[0] > 128.0f) high[0] = 128.0f;

        /* diffuse only */
        glMaterialfv(GL_FRONT, GL_AMBIENT, row_ambient[row]);
        glMaterialfv(GL_FRONT, GL_DIFFUSE, mat_diffuse);
        glMaterialfv(GL_FRONT, GL_SPECULAR, no_mat);
        glMaterialfv(GL_FRONT, GL_SHININESS, no_shininess);
        glMaterialfv(GL_FRONT, GL_EMISSION, no_mat);
        draw_object(xs[0], ys[row], spin);

        /* diffuse and specular, low shininess */
        glMaterialfv(GL_FRONT, GL_AMBIENT, row_ambient[row]);
        glMaterialfv(GL_FRONT, GL_DIFFUSE, mat_diffuse);
        glMaterialfv(GL_FRONT, GL_SPECULAR, mat_specular);
        glMaterialfv(GL_FRONT, GL_SHININESS, low);
        glMaterialfv(GL_FRONT, GL_EMISSION, no_mat);
        draw_object(xs[1], ys[row], spin);

        /* diffuse and specular, high shininess */
        glMaterialfv(GL_FRONT, GL_AMBIENT, row_ambient[row]);
        glMaterialfv(GL_FRONT, GL_DIFFUSE, mat_diffuse);
        glMaterialfv(GL_FRONT, GL_SPECULAR, mat_specular);
        glMaterialfv(GL_FRONT, GL_SHININESS, high);
        glMaterialfv(GL_FRONT, GL_EMISSION, no_mat);
        draw_object(xs[2], ys[row], spin);

        /* diffuse and emission */
        glMaterialfv(GL_FRONT, GL_AMBIENT, row_ambient[row]);
        glMaterialfv(GL_FRONT, GL_DIFFUSE, mat_diffuse);
        glMaterialfv(GL_FRONT, GL_SPECULAR, no_mat);
        glMaterialfv(GL_FRONT, GL_SHININESS, no_shininess);
        glMaterialfv(GL_FRONT, GL_EMISSION, emission_on ? mat_emission : no_mat);
        draw_object(xs[3], ys[row], spin);
    }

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
        set_projection(win_w, win_h);
        break;
    case 'v':
        local_viewer = !local_viewer;
        break;
    case 't':
        two_side = !two_side;
        break;
    case 's':
        flat = !flat;
        break;
    case 'e':
        emission_on = !emission_on;
        break;
    case 'g':
        scene_ambient = (scene_ambient + 1) % 3;
        break;
    case 'o':
        teapots = !teapots;
        break;
    case '+':
    case '=':
        if (shininess_scale < 64.0f)
            shininess_scale *= 2.0f;
        break;
    case '-':
        if (shininess_scale > 1.0f / 64.0f)
            shininess_scale *= 0.5f;
        break;
    case 'p':
        perspective = !perspective;
        set_projection(win_w, win_h);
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
    glutInitWindowSize(600, 450);
    glutInitWindowPosition(100, 100);
    glutCreateWindow("Tutorial 14 - material properties");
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
