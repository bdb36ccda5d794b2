/* GLUT's quadric and polyhedral shapes in immediate mode, with freeglut's layout: the same
 * vertices, primitive order (hence flat-shading provoking vertices) and outward CCW faces. */
#include <GL/glut.h>

#include <math.h>
#include <stdlib.h>

#define GLUT_PI 3.14159265358979323846

/* Angles 2*pi*k/n for k = 0..|n| (the last repeats the first); n < 0 runs clockwise. With
 * half set, the table spans pi instead of 2*pi (sphere stacks). Caller frees *s. */
static int circle_table(double** s, double** c, int n, int half) {
  int size = abs(n), k;
  double step = (half ? GLUT_PI : 2.0 * GLUT_PI) / (double)(n == 0 ? 1 : n);
  *s = malloc(sizeof(double) * (size_t)(size + 1));
  *c = malloc(sizeof(double) * (size_t)(size + 1));
  if (!*s || !*c) {
    free(*s);
    free(*c);
    *s = *c = NULL;
    return 0;
  }
  for (k = 0; k < size; k++) {
    (*s)[k] = sin(step * k);
    (*c)[k] = cos(step * k);
  }
  if (half) {
    (*s)[size] = 0.0;
    (*c)[size] = -1.0;
  } else {
    (*s)[size] = (*s)[0];
    (*c)[size] = (*c)[0];
  }
  return 1;
}

static void nv(double nx, double ny, double nz, double x, double y, double z) {
  glNormal3f((GLfloat)nx, (GLfloat)ny, (GLfloat)nz);
  glVertex3f((GLfloat)x, (GLfloat)y, (GLfloat)z);
}

/* ---- sphere: poles on z, slices clockwise seen from +z starting on +x, stacks top down ---- */

static void sphere_vertex(double r, const double* ss, const double* cs, const double* st,
                          const double* ct, int slice, int stack) {
  double x = cs[slice] * st[stack], y = ss[slice] * st[stack], z = ct[stack];
  nv(x, y, z, x * r, y * r, z * r);
}

static void sphere(double radius, GLint slices, GLint stacks, int wire) {
  double *ss, *cs, *st, *ct;
  int i, j;
  if (slices < 1 || stacks < 2) return;
  if (!circle_table(&ss, &cs, -slices, 0)) return;
  if (!circle_table(&st, &ct, stacks, 1)) {
    free(ss);
    free(cs);
    return;
  }
  if (wire) {
    for (j = 0; j < slices; j++) { /* meridians, pole to pole */
      glBegin(GL_LINE_STRIP);
      nv(0, 0, 1, 0, 0, radius);
      for (i = 1; i < stacks; i++) sphere_vertex(radius, ss, cs, st, ct, j, i);
      nv(0, 0, -1, 0, 0, -radius);
      glEnd();
    }
    for (i = 1; i < stacks; i++) { /* parallels */
      glBegin(GL_LINE_LOOP);
      for (j = 0; j < slices; j++) sphere_vertex(radius, ss, cs, st, ct, j, i);
      glEnd();
    }
  } else {
    /* top cap: ring 1 and the pole alternate */
    glBegin(GL_TRIANGLE_STRIP);
    for (j = 0; j <= slices; j++) {
      sphere_vertex(radius, ss, cs, st, ct, j, 1);
      nv(0, 0, 1, 0, 0, radius);
    }
    glEnd();
    /* bands: lower ring first */
    for (i = 1; i < stacks - 1; i++) {
      glBegin(GL_TRIANGLE_STRIP);
      for (j = 0; j <= slices; j++) {
        sphere_vertex(radius, ss, cs, st, ct, j, i + 1);
        sphere_vertex(radius, ss, cs, st, ct, j, i);
      }
      glEnd();
    }
    /* bottom cap: the pole and the last ring alternate */
    glBegin(GL_TRIANGLE_STRIP);
    for (j = 0; j <= slices; j++) {
      nv(0, 0, -1, 0, 0, -radius);
      sphere_vertex(radius, ss, cs, st, ct, j, stacks - 1);
    }
    glEnd();
  }
  free(ss);
  free(cs);
  free(st);
  free(ct);
}

void glutSolidSphere(double radius, GLint slices, GLint stacks) {
  sphere(radius, slices, stacks, 0);
}
void glutWireSphere(double radius, GLint slices, GLint stacks) {
  sphere(radius, slices, stacks, 1);
}

/* ---- cone: base disc at z = 0 (normal -z), apex at z = height, stacks rings up the side ---- */

static void cone(double base, double height, GLint slices, GLint stacks, int wire) {
  double *s, *c;
  double len = sqrt(height * height + base * base);
  double cosn, sinn, dz, dr;
  int i, j;
  if (slices < 1 || stacks < 1 || len == 0.0) return;
  if (!circle_table(&s, &c, -slices, 0)) return;
  cosn = height / len;
  sinn = base / len;
  dz = height / stacks;
  dr = base / stacks;
  if (wire) {
    glBegin(GL_LINES); /* one line per slice from the base ring to the apex */
    for (j = 0; j < slices; j++) {
      nv(c[j] * cosn, s[j] * cosn, sinn, c[j] * base, s[j] * base, 0.0);
      nv(c[j] * cosn, s[j] * cosn, sinn, 0.0, 0.0, height);
    }
    glEnd();
    for (i = 0; i < stacks; i++) { /* rings, base first */
      double z = dz * i, r = base - dr * i;
      glBegin(GL_LINE_LOOP);
      for (j = 0; j < slices; j++) nv(c[j] * cosn, s[j] * cosn, sinn, c[j] * r, s[j] * r, z);
      glEnd();
    }
  } else {
    glBegin(GL_TRIANGLE_STRIP); /* base disc: centre and rim alternate */
    for (j = 0; j <= slices; j++) {
      nv(0, 0, -1, 0, 0, 0);
      nv(0, 0, -1, c[j] * base, s[j] * base, 0);
    }
    glEnd();
    for (i = 0; i < stacks; i++) { /* side bands, lower ring first */
      double z0 = dz * i, r0 = base - dr * i;
      double z1 = dz * (i + 1), r1 = base - dr * (i + 1);
      glBegin(GL_TRIANGLE_STRIP);
      for (j = 0; j <= slices; j++) {
        nv(c[j] * cosn, s[j] * cosn, sinn, c[j] * r0, s[j] * r0, z0);
        nv(c[j] * cosn, s[j] * cosn, sinn, c[j] * r1, s[j] * r1, z1);
      }
      glEnd();
    }
  }
  free(s);
  free(c);
}

void glutSolidCone(double base, double height, GLint slices, GLint stacks) {
  cone(base, height, slices, stacks, 0);
}
void glutWireCone(double base, double height, GLint slices, GLint stacks) {
  cone(base, height, slices, stacks, 1);
}

/* ---- torus: around z; rings counter-clockwise around z, sides clockwise around the tube ---- */

static void torus(double inner, double outer, GLint sides, GLint rings, int wire) {
  double *sr, *cr, *ssd, *csd;
  int i, j;
  if (sides < 2 || rings < 2) return;
  if (!circle_table(&sr, &cr, rings, 0)) return;
  if (!circle_table(&ssd, &csd, -sides, 0)) {
    free(sr);
    free(cr);
    return;
  }
#define TORUS_VERTEX(ring, side)                                                     \
  nv(cr[ring] * csd[side], sr[ring] * csd[side], ssd[side],                          \
     cr[ring] * (outer + csd[side] * inner), sr[ring] * (outer + csd[side] * inner), \
     ssd[side] * inner)
  if (wire) {
    for (j = 0; j < rings; j++) {
      glBegin(GL_LINE_LOOP);
      for (i = 0; i < sides; i++) TORUS_VERTEX(j, i);
      glEnd();
    }
    for (i = 0; i < sides; i++) {
      glBegin(GL_LINE_LOOP);
      for (j = 0; j < rings; j++) TORUS_VERTEX(j, i);
      glEnd();
    }
  } else {
    for (i = 0; i < sides; i++) { /* one strip per side band, all the way round */
      glBegin(GL_TRIANGLE_STRIP);
      for (j = 0; j <= rings; j++) {
        TORUS_VERTEX(j, i);
        TORUS_VERTEX(j, i + 1);
      }
      glEnd();
    }
  }
#undef TORUS_VERTEX
  free(sr);
  free(cr);
  free(ssd);
  free(csd);
}

void glutSolidTorus(double innerRadius, double outerRadius, GLint sides, GLint rings) {
  torus(innerRadius, outerRadius, sides, rings, 0);
}
void glutWireTorus(double innerRadius, double outerRadius, GLint sides, GLint rings) {
  torus(innerRadius, outerRadius, sides, rings, 1);
}

/* ---- polyhedra: faces found as the convex hull of the vertices --------------------------- */

#define MAX_POLY_VERTS 20
#define MAX_POLY_FACES 20

typedef struct {
  int n_verts, n_faces;
  double v[MAX_POLY_VERTS][3];
  int face_n[MAX_POLY_FACES];     /* vertices per face */
  int face[MAX_POLY_FACES][5];    /* CCW seen from outside */
  double normal[MAX_POLY_FACES][3]; /* unit, outward */
  int built;
} Polyhedron;

static double dot3(const double* a, const double* b) {
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}
static void sub3(const double* a, const double* b, double* o) {
  o[0] = a[0] - b[0];
  o[1] = a[1] - b[1];
  o[2] = a[2] - b[2];
}
static void cross3(const double* a, const double* b, double* o) {
  o[0] = a[1] * b[2] - a[2] * b[1];
  o[1] = a[2] * b[0] - a[0] * b[2];
  o[2] = a[0] * b[1] - a[1] * b[0];
}

/* Every plane through three vertices with all the others behind it is a face; the vertices on
 * it are sorted by angle around the face centre, counter-clockwise about the outward normal. */
static void build_hull(Polyhedron* p) {
  int a, b, c, k, f;
  const double eps = 1e-6;
  p->n_faces = 0;
  for (a = 0; a < p->n_verts; a++)
    for (b = a + 1; b < p->n_verts; b++)
      for (c = b + 1; c < p->n_verts; c++) {
        double e1[3], e2[3], n[3], len, d, centre[3] = {0, 0, 0}, ref[3], ref2[3];
        double ang[5];
        int on[5], count = 0, dup = 0, outside = 0;
        sub3(p->v[b], p->v[a], e1);
        sub3(p->v[c], p->v[a], e2);
        cross3(e1, e2, n);
        len = sqrt(dot3(n, n));
        if (len < eps) continue;
        for (k = 0; k < 3; k++) n[k] /= len;
        d = dot3(n, p->v[a]);
        if (d < 0) {
          for (k = 0; k < 3; k++) n[k] = -n[k];
          d = -d;
        }
        for (k = 0; k < p->n_verts && !outside; k++) {
          double h = dot3(n, p->v[k]) - d;
          if (h > eps) outside = 1;
          else if (h > -eps) {
            if (count == 5) outside = 1;
            else on[count++] = k;
          }
        }
        if (outside) continue;
        for (f = 0; f < p->n_faces; f++)
          if (dot3(p->normal[f], n) > 1.0 - eps) dup = 1;
        if (dup || p->n_faces == MAX_POLY_FACES) continue;
        for (k = 0; k < count; k++) {
          centre[0] += p->v[on[k]][0] / count;
          centre[1] += p->v[on[k]][1] / count;
          centre[2] += p->v[on[k]][2] / count;
        }
        sub3(p->v[on[0]], centre, ref);
        cross3(n, ref, ref2);
        for (k = 0; k < count; k++) {
          double r[3];
          sub3(p->v[on[k]], centre, r);
          ang[k] = atan2(dot3(r, ref2), dot3(r, ref));
          if (ang[k] < -1e-9) ang[k] += 2.0 * GLUT_PI;
          if (ang[k] < 0) ang[k] = 0;
        }
        for (k = 1; k < count; k++) { /* insertion sort by angle */
          int m = k;
          while (m > 0 && ang[m - 1] > ang[m]) {
            double ta = ang[m];
            int tv = on[m];
            ang[m] = ang[m - 1];
            on[m] = on[m - 1];
            ang[m - 1] = ta;
            on[m - 1] = tv;
            m--;
          }
        }
        f = p->n_faces++;
        p->face_n[f] = count;
        for (k = 0; k < count; k++) p->face[f][k] = on[k];
        for (k = 0; k < 3; k++) p->normal[f][k] = n[k];
      }
  p->built = 1;
}

/* Solid faces are fanned into triangles from their first vertex, as freeglut decomposes them. */
static void draw_polyhedron(const Polyhedron* p, double scale, int wire) {
  int f, k;
  if (wire) {
    for (f = 0; f < p->n_faces; f++) {
      const double* n = p->normal[f];
      glBegin(GL_LINE_LOOP);
      for (k = 0; k < p->face_n[f]; k++) {
        const double* v = p->v[p->face[f][k]];
        nv(n[0], n[1], n[2], v[0] * scale, v[1] * scale, v[2] * scale);
      }
      glEnd();
    }
    return;
  }
  glBegin(GL_TRIANGLES);
  for (f = 0; f < p->n_faces; f++) {
    const double* n = p->normal[f];
    for (k = 1; k + 1 < p->face_n[f]; k++) {
      const double* v0 = p->v[p->face[f][0]];
      const double* v1 = p->v[p->face[f][k]];
      const double* v2 = p->v[p->face[f][k + 1]];
      nv(n[0], n[1], n[2], v0[0] * scale, v0[1] * scale, v0[2] * scale);
      nv(n[0], n[1], n[2], v1[0] * scale, v1[1] * scale, v1[2] * scale);
      nv(n[0], n[1], n[2], v2[0] * scale, v2[1] * scale, v2[2] * scale);
    }
  }
  glEnd();
}

static void set_vertex(Polyhedron* p, double x, double y, double z) {
  p->v[p->n_verts][0] = x;
  p->v[p->n_verts][1] = y;
  p->v[p->n_verts][2] = z;
  p->n_verts++;
}

/* Unit cube centred on the origin, scaled by glutSolidCube's size. */
static Polyhedron* cube_shape(void) {
  static Polyhedron p;
  if (!p.built) {
    int i;
    for (i = 0; i < 8; i++) set_vertex(&p, i & 1 ? 0.5 : -0.5, i & 2 ? 0.5 : -0.5, i & 4 ? 0.5 : -0.5);
    build_hull(&p);
  }
  return &p;
}

/* Vertices (+-1, +-1, +-1), (0, +-phi, +-1/phi) and cyclic: circumradius sqrt(3). */
static Polyhedron* dodecahedron_shape(void) {
  static Polyhedron p;
  if (!p.built) {
    const double phi = (1.0 + sqrt(5.0)) / 2.0, iphi = 1.0 / phi;
    int i;
    for (i = 0; i < 8; i++) set_vertex(&p, i & 1 ? 1 : -1, i & 2 ? 1 : -1, i & 4 ? 1 : -1);
    for (i = 0; i < 4; i++) {
      double a = i & 1 ? phi : -phi, b = i & 2 ? iphi : -iphi;
      set_vertex(&p, 0, a, b);
      set_vertex(&p, b, 0, a);
      set_vertex(&p, a, b, 0);
    }
    build_hull(&p);
  }
  return &p;
}

/* Vertices +-x, +-y, +-z: circumradius 1. */
static Polyhedron* octahedron_shape(void) {
  static Polyhedron p;
  if (!p.built) {
    set_vertex(&p, 1, 0, 0);
    set_vertex(&p, 0, 1, 0);
    set_vertex(&p, 0, 0, 1);
    set_vertex(&p, -1, 0, 0);
    set_vertex(&p, 0, -1, 0);
    set_vertex(&p, 0, 0, -1);
    build_hull(&p);
  }
  return &p;
}

/* One vertex on +x, one in the xy plane: circumradius 1 (freeglut's placement). */
static Polyhedron* tetrahedron_shape(void) {
  static Polyhedron p;
  if (!p.built) {
    const double r2 = sqrt(2.0), r6 = sqrt(6.0);
    set_vertex(&p, 1, 0, 0);
    set_vertex(&p, -1.0 / 3.0, 2.0 * r2 / 3.0, 0);
    set_vertex(&p, -1.0 / 3.0, -r2 / 3.0, r6 / 3.0);
    set_vertex(&p, -1.0 / 3.0, -r2 / 3.0, -r6 / 3.0);
    build_hull(&p);
  }
  return &p;
}

/* Vertices at +-x and two pentagons at x = +-1/sqrt(5): circumradius 1 (freeglut's placement). */
static Polyhedron* icosahedron_shape(void) {
  static Polyhedron p;
  if (!p.built) {
    const double h = 1.0 / sqrt(5.0), r = 2.0 / sqrt(5.0);
    int k;
    set_vertex(&p, 1, 0, 0);
    for (k = 0; k < 5; k++) {
      double a = 2.0 * GLUT_PI * k / 5.0;
      set_vertex(&p, h, r * cos(a), r * sin(a));
    }
    for (k = 0; k < 5; k++) {
      double a = 2.0 * GLUT_PI * k / 5.0 + GLUT_PI;
      set_vertex(&p, -h, r * cos(a), r * sin(a));
    }
    set_vertex(&p, -1, 0, 0);
    build_hull(&p);
  }
  return &p;
}

void glutSolidCube(double size) { draw_polyhedron(cube_shape(), size, 0); }
void glutWireCube(double size) { draw_polyhedron(cube_shape(), size, 1); }
void glutSolidDodecahedron(void) { draw_polyhedron(dodecahedron_shape(), 1.0, 0); }
void glutWireDodecahedron(void) { draw_polyhedron(dodecahedron_shape(), 1.0, 1); }
void glutSolidOctahedron(void) { draw_polyhedron(octahedron_shape(), 1.0, 0); }
void glutWireOctahedron(void) { draw_polyhedron(octahedron_shape(), 1.0, 1); }
void glutSolidTetrahedron(void) { draw_polyhedron(tetrahedron_shape(), 1.0, 0); }
void glutWireTetrahedron(void) { draw_polyhedron(tetrahedron_shape(), 1.0, 1); }
void glutSolidIcosahedron(void) { draw_polyhedron(icosahedron_shape(), 1.0, 0); }
void glutWireIcosahedron(void) { draw_polyhedron(icosahedron_shape(), 1.0, 1); }
