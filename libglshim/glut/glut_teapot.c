/* The Utah (Newell) teapot: bicubic Bezier patches evaluated on the CPU into triangles with
 * normals from the patch derivatives, placed and wound as GLUT draws it (front faces CW). */
#include <GL/glut.h>

#include <math.h>

/* Newell's control points (z up), as GLUT ships them, plus the bottom freeglut added. The ten
 * patches cover the quadrant x >= 0, y <= 0; rim, body, lid and bottom are repeated in all
 * four quadrants, handle and spout mirrored across y = 0 only. */
static const int kPatches[10][16] = {
    {0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15},                   /* rim */
    {12, 13, 14, 15, 16, 17, 18, 19, 20, 21, 22, 23, 24, 25, 26, 27},         /* body */
    {24, 25, 26, 27, 28, 29, 30, 31, 32, 33, 34, 35, 36, 37, 38, 39},         /* body */
    {40, 41, 42, 40, 43, 44, 45, 46, 47, 47, 47, 47, 48, 49, 50, 51},         /* lid */
    {48, 49, 50, 51, 52, 53, 54, 55, 56, 57, 58, 59, 60, 61, 62, 63},         /* lid */
    {64, 64, 64, 64, 65, 66, 67, 68, 69, 70, 71, 72, 39, 38, 37, 36},         /* bottom */
    {73, 74, 75, 76, 77, 78, 79, 80, 81, 82, 83, 84, 85, 86, 87, 88},         /* handle */
    {85, 86, 87, 88, 89, 90, 91, 92, 93, 94, 95, 96, 97, 98, 99, 100},        /* handle */
    {101, 102, 103, 104, 105, 106, 107, 108, 109, 110, 111, 112, 113, 114, 115, 116}, /* spout */
    {113, 114, 115, 116, 117, 118, 119, 120, 121, 122, 123, 124, 125, 126, 127, 128}, /* spout */
};
enum { kMirroredFour = 6 }; /* patches [0, 6) get four copies, the rest two */
enum { kLidPatch = 3, kBottomPatch = 5 };

static const double kPoints[129][3] = {
    {1.4, 0.0, 2.4},        {1.4, -0.784, 2.4},      {0.784, -1.4, 2.4},      {0.0, -1.4, 2.4},
    {1.3375, 0.0, 2.53125}, {1.3375, -0.749, 2.53125}, {0.749, -1.3375, 2.53125},
    {0.0, -1.3375, 2.53125}, {1.4375, 0.0, 2.53125}, {1.4375, -0.805, 2.53125},
    {0.805, -1.4375, 2.53125}, {0.0, -1.4375, 2.53125}, {1.5, 0.0, 2.4},    {1.5, -0.84, 2.4},
    {0.84, -1.5, 2.4},      {0.0, -1.5, 2.4},        {1.75, 0.0, 1.875},      {1.75, -0.98, 1.875},
    {0.98, -1.75, 1.875},   {0.0, -1.75, 1.875},     {2.0, 0.0, 1.35},        {2.0, -1.12, 1.35},
    {1.12, -2.0, 1.35},     {0.0, -2.0, 1.35},       {2.0, 0.0, 0.9},         {2.0, -1.12, 0.9},
    {1.12, -2.0, 0.9},      {0.0, -2.0, 0.9},        {2.0, 0.0, 0.45},        {2.0, -1.12, 0.45},
    {1.12, -2.0, 0.45},     {0.0, -2.0, 0.45},       {1.5, 0.0, 0.225},       {1.5, -0.84, 0.225},
    {0.84, -1.5, 0.225},    {0.0, -1.5, 0.225},      {1.5, 0.0, 0.15},        {1.5, -0.84, 0.15},
    {0.84, -1.5, 0.15},     {0.0, -1.5, 0.15},       {0.0, 0.0, 3.15},        {0.0, -0.002, 3.15},
    {0.002, 0.0, 3.15},     {0.8, 0.0, 3.15},        {0.8, -0.45, 3.15},      {0.45, -0.8, 3.15},
    {0.0, -0.8, 3.15},      {0.0, 0.0, 2.85},        {0.2, 0.0, 2.7},         {0.2, -0.112, 2.7},
    {0.112, -0.2, 2.7},     {0.0, -0.2, 2.7},        {0.4, 0.0, 2.55},        {0.4, -0.224, 2.55},
    {0.224, -0.4, 2.55},    {0.0, -0.4, 2.55},       {1.3, 0.0, 2.55},        {1.3, -0.728, 2.55},
    {0.728, -1.3, 2.55},    {0.0, -1.3, 2.55},       {1.3, 0.0, 2.4},         {1.3, -0.728, 2.4},
    {0.728, -1.3, 2.4},     {0.0, -1.3, 2.4},        {0.0, 0.0, 0.0},         {0.0, -1.425, 0.0},
    {0.798, -1.425, 0.0},   {1.425, -0.798, 0.0},    {1.425, 0.0, 0.0},       {0.0, -1.5, 0.075},
    {0.84, -1.5, 0.075},    {1.5, -0.84, 0.075},     {1.5, 0.0, 0.075},       {-1.6, 0.0, 2.025},
    {-1.6, -0.3, 2.025},    {-1.5, -0.3, 2.25},      {-1.5, 0.0, 2.25},       {-2.3, 0.0, 2.025},
    {-2.3, -0.3, 2.025},    {-2.5, -0.3, 2.25},      {-2.5, 0.0, 2.25},       {-2.7, 0.0, 2.025},
    {-2.7, -0.3, 2.025},    {-3.0, -0.3, 2.25},      {-3.0, 0.0, 2.25},       {-2.7, 0.0, 1.8},
    {-2.7, -0.3, 1.8},      {-3.0, -0.3, 1.8},       {-3.0, 0.0, 1.8},        {-2.7, 0.0, 1.575},
    {-2.7, -0.3, 1.575},    {-3.0, -0.3, 1.35},      {-3.0, 0.0, 1.35},       {-2.5, 0.0, 1.125},
    {-2.5, -0.3, 1.125},    {-2.65, -0.3, 0.9375},   {-2.65, 0.0, 0.9375},    {-2.0, 0.0, 0.9},
    {-2.0, -0.3, 0.9},      {-1.9, -0.3, 0.6},       {-1.9, 0.0, 0.6},        {1.7, 0.0, 1.425},
    {1.7, -0.66, 1.425},    {1.7, -0.66, 0.6},       {1.7, 0.0, 0.6},         {2.6, 0.0, 1.425},
    {2.6, -0.66, 1.425},    {3.1, -0.66, 0.825},     {3.1, 0.0, 0.825},       {2.3, 0.0, 2.1},
    {2.3, -0.25, 2.1},      {2.4, -0.25, 2.025},     {2.4, 0.0, 2.025},       {2.7, 0.0, 2.4},
    {2.7, -0.25, 2.4},      {3.3, -0.25, 2.4},       {3.3, 0.0, 2.4},         {2.8, 0.0, 2.475},
    {2.8, -0.25, 2.475},    {3.525, -0.25, 2.49375}, {3.525, 0.0, 2.49375},   {2.9, 0.0, 2.475},
    {2.9, -0.15, 2.475},    {3.45, -0.15, 2.5125},   {3.45, 0.0, 2.5125},     {2.8, 0.0, 2.4},
    {2.8, -0.15, 2.4},      {3.2, -0.15, 2.4},       {3.2, 0.0, 2.4},
};

/* GLUT centres the teapot: it draws the data turned -90 degrees about x (z up becomes y up),
 * halved, and shifted down by half the lid height (freeglut: 1.575). */
#define TEAPOT_Z_OFFSET 1.575

enum { kSolidSubdiv = 8, kWireSubdiv = 10, kMaxSubdiv = 10 };
enum { kCopies = kMirroredFour * 4 + (10 - kMirroredFour) * 2 }; /* 32 patches */

typedef struct {
  float p[kMaxSubdiv][kMaxSubdiv][3]; /* at size 1, GLUT orientation */
  float n[kMaxSubdiv][kMaxSubdiv][3];
} PatchGrid;

typedef struct {
  int subdiv;
  int built;
  int flipped; /* 1 if (u, v) run clockwise about the outward normal */
  PatchGrid grid[kCopies];
} TeapotMesh;

static TeapotMesh g_solid = {.subdiv = kSolidSubdiv};
static TeapotMesh g_wire = {.subdiv = kWireSubdiv};

static void bernstein(double t, double b[4], double d[4]) {
  double s = 1.0 - t;
  b[0] = s * s * s;
  b[1] = 3.0 * t * s * s;
  b[2] = 3.0 * t * t * s;
  b[3] = t * t * t;
  d[0] = -3.0 * s * s;
  d[1] = 3.0 * s * s - 6.0 * t * s;
  d[2] = 6.0 * t * s - 3.0 * t * t;
  d[3] = 3.0 * t * t;
}

/* Position and the two partial derivatives at (u, v); u runs along the patch rows (the
 * profile), v along the columns (around the axis). */
static void eval_patch(double cp[4][4][3], double u, double v, double pos[3], double du[3],
                       double dv[3]) {
  double bu[4], dbu[4], bv[4], dbv[4];
  int i, j, k;
  bernstein(u, bu, dbu);
  bernstein(v, bv, dbv);
  for (k = 0; k < 3; k++) pos[k] = du[k] = dv[k] = 0.0;
  for (i = 0; i < 4; i++)
    for (j = 0; j < 4; j++)
      for (k = 0; k < 3; k++) {
        pos[k] += bu[i] * bv[j] * cp[i][j][k];
        du[k] += dbu[i] * bv[j] * cp[i][j][k];
        dv[k] += bu[i] * dbv[j] * cp[i][j][k];
      }
}

/* The patch's own surface, in GLUT's orientation at size 1: z up becomes y up, (x, y, z) ->
 * (x, z, -y), halved and centred. Normals: dv x du (times sign) points outward. */
static void eval_grid(int patch, int subdiv, double sign, PatchGrid* g) {
  double cp[4][4][3];
  int i, j, a, b;
  for (i = 0; i < 4; i++)
    for (j = 0; j < 4; j++) {
      const double* q = kPoints[kPatches[patch][i * 4 + j]];
      cp[i][j][0] = q[0];
      cp[i][j][1] = q[1];
      cp[i][j][2] = q[2];
    }
  for (a = 0; a < subdiv; a++)
    for (b = 0; b < subdiv; b++) {
      double u = (double)a / (subdiv - 1), v = (double)b / (subdiv - 1);
      double pos[3], du[3], dv[3], n[3], len;
      eval_patch(cp, u, v, pos, du, dv);
      n[0] = sign * (dv[1] * du[2] - dv[2] * du[1]);
      n[1] = sign * (dv[2] * du[0] - dv[0] * du[2]);
      n[2] = sign * (dv[0] * du[1] - dv[1] * du[0]);
      len = sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
      /* NOTE: the lid's knob top and the bottom's centre are rows collapsed to a point, where
       * the derivatives vanish; the surface normal there is straight up or down. */
      if (a == 0 && (patch == kLidPatch || patch == kBottomPatch)) {
        n[0] = n[1] = 0.0;
        n[2] = patch == kLidPatch ? 1.0 : -1.0;
        len = 1.0;
      } else if (len < 1e-12) {
        n[0] = n[1] = 0.0;
        n[2] = 1.0;
        len = 1.0;
      }
      g->p[a][b][0] = (float)(pos[0] * 0.5);
      g->p[a][b][1] = (float)((pos[2] - TEAPOT_Z_OFFSET) * 0.5);
      g->p[a][b][2] = (float)(-pos[1] * 0.5);
      g->n[a][b][0] = (float)(n[0] / len);
      g->n[a][b][1] = (float)(n[2] / len);
      g->n[a][b][2] = (float)(-n[1] / len);
    }
}

/* The copies, as freeglut makes them: rim, body, lid and bottom turned 90, 180 and 270
 * degrees about y; handle and spout mirrored in z = 0 with the rows (u) reversed, which keeps
 * the winding. */
static void rotated_copy(const PatchGrid* src, int quarter, int subdiv, PatchGrid* dst) {
  int a, b;
  for (a = 0; a < subdiv; a++)
    for (b = 0; b < subdiv; b++) {
      const float* p = src->p[a][b];
      const float* n = src->n[a][b];
      switch (quarter) {
        case 1:
          dst->p[a][b][0] = p[2], dst->p[a][b][1] = p[1], dst->p[a][b][2] = -p[0];
          dst->n[a][b][0] = n[2], dst->n[a][b][1] = n[1], dst->n[a][b][2] = -n[0];
          break;
        case 2:
          dst->p[a][b][0] = -p[0], dst->p[a][b][1] = p[1], dst->p[a][b][2] = -p[2];
          dst->n[a][b][0] = -n[0], dst->n[a][b][1] = n[1], dst->n[a][b][2] = -n[2];
          break;
        default:
          dst->p[a][b][0] = -p[2], dst->p[a][b][1] = p[1], dst->p[a][b][2] = p[0];
          dst->n[a][b][0] = -n[2], dst->n[a][b][1] = n[1], dst->n[a][b][2] = n[0];
          break;
      }
    }
}

static void mirrored_copy(const PatchGrid* src, int subdiv, PatchGrid* dst) {
  int a, b;
  for (a = 0; a < subdiv; a++)
    for (b = 0; b < subdiv; b++) {
      const float* p = src->p[subdiv - 1 - a][b];
      const float* n = src->n[subdiv - 1 - a][b];
      dst->p[a][b][0] = p[0], dst->p[a][b][1] = p[1], dst->p[a][b][2] = -p[2];
      dst->n[a][b][0] = n[0], dst->n[a][b][1] = n[1], dst->n[a][b][2] = -n[2];
    }
}

static void build_mesh(TeapotMesh* m) {
  int patch, copy = 0;
  /* dv x du points outward for Newell's data: rows run down the profile, columns from +x
   * towards -y. Checked on the body, so that a data change cannot flip the normals. */
  double sign = 1.0;
  {
    double cp[4][4][3], pos[3], du[3], dv[3], nx, ny;
    int i, j;
    for (i = 0; i < 4; i++)
      for (j = 0; j < 4; j++) {
        const double* q = kPoints[kPatches[1][i * 4 + j]];
        cp[i][j][0] = q[0];
        cp[i][j][1] = q[1];
        cp[i][j][2] = q[2];
      }
    eval_patch(cp, 0.5, 0.5, pos, du, dv);
    nx = dv[1] * du[2] - dv[2] * du[1];
    ny = dv[2] * du[0] - dv[0] * du[2];
    if (nx * pos[0] + ny * pos[1] < 0) sign = -1.0;
  }
  m->flipped = sign < 0;
  for (patch = 0; patch < 10; patch++) {
    PatchGrid* g = &m->grid[copy];
    eval_grid(patch, m->subdiv, sign, g);
    if (patch < kMirroredFour) {
      rotated_copy(g, 1, m->subdiv, &m->grid[copy + 1]);
      rotated_copy(g, 2, m->subdiv, &m->grid[copy + 2]);
      rotated_copy(g, 3, m->subdiv, &m->grid[copy + 3]);
      copy += 4;
    } else {
      mirrored_copy(g, m->subdiv, &m->grid[copy + 1]);
      copy += 2;
    }
  }
  m->built = 1;
}

static void emit(const PatchGrid* g, int a, int b, float size) {
  glNormal3fv(g->n[a][b]);
  glVertex3f(g->p[a][b][0] * size, g->p[a][b][1] * size, g->p[a][b][2] * size);
}

void glutSolidTeapot(double size) {
  int c, a, b, n = g_solid.subdiv;
  float s = (float)size;
  if (!g_solid.built) build_mesh(&g_solid);
  /* NOTE: GLUT's teapot has clockwise front faces; programs that cull or light two-sided wrap
   * it in glFrontFace(GL_CW). With dv x du outward, each grid cell as (a,b) (a+1,b+1) (a,b+1)
   * and (a,b) (a+1,b) (a+1,b+1) winds clockwise seen from outside. */
  glBegin(GL_TRIANGLES);
  for (c = 0; c < kCopies; c++) {
    const PatchGrid* g = &g_solid.grid[c];
    for (a = 0; a + 1 < n; a++)
      for (b = 0; b + 1 < n; b++) {
        if (!g_solid.flipped) {
          emit(g, a, b, s);
          emit(g, a + 1, b + 1, s);
          emit(g, a, b + 1, s);
          emit(g, a, b, s);
          emit(g, a + 1, b, s);
          emit(g, a + 1, b + 1, s);
        } else {
          emit(g, a, b, s);
          emit(g, a, b + 1, s);
          emit(g, a + 1, b + 1, s);
          emit(g, a, b, s);
          emit(g, a + 1, b + 1, s);
          emit(g, a + 1, b, s);
        }
      }
  }
  glEnd();
}

void glutWireTeapot(double size) {
  int c, a, b, n = g_wire.subdiv;
  float s = (float)size;
  if (!g_wire.built) build_mesh(&g_wire);
  /* every patch's lines along the profile first, then every patch's lines around */
  for (c = 0; c < kCopies; c++)
    for (b = 0; b < n; b++) {
      glBegin(GL_LINE_STRIP);
      for (a = 0; a < n; a++) emit(&g_wire.grid[c], a, b, s);
      glEnd();
    }
  for (c = 0; c < kCopies; c++)
    for (a = 0; a < n; a++) {
      glBegin(GL_LINE_STRIP);
      for (b = 0; b < n; b++) emit(&g_wire.grid[c], a, b, s);
      glEnd();
    }
}
