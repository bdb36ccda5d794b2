// Matrix stacks, glViewport and glDepthRange: GL 2.1 §2.11.1–2.11.2.
#include <algorithm>
#include <cmath>

#include "api/common.hpp"
#include "api/lists.hpp"

namespace glshim::api {
namespace {

using glm::dmat4;

// Replaces or post-multiplies the current matrix (C = C · M, GL 2.1 §2.11.2), products in double.
void apply(const dmat4& m, bool load) {
    Context* c = ctxOutsideBeginEnd();
    if (!c) return;
    state::MatrixStack* stack = c->currentStack();
    if (!stack) return c->setError(GL_INVALID_OPERATION);  // a texture unit without coordinates
    stack->set(load ? glm::mat4(m) : glm::mat4(dmat4(stack->top()) * m));
}

template <typename T>
dmat4 fromColumnMajor(const T* m, bool transpose) {
    dmat4 r;
    for (int col = 0; col < 4; ++col)
        for (int row = 0; row < 4; ++row) r[col][row] = static_cast<double>(transpose ? m[row * 4 + col] : m[col * 4 + row]);
    return r;
}

template <typename T>
void matrixv(const T* m, bool load, bool transpose) {
    Context* c = ctxOutsideBeginEnd();
    if (!c) return;
    if (!m) return c->setError(GL_INVALID_VALUE);
    apply(fromColumnMajor(m, transpose), load);
}

dmat4 rotation(double angleDegrees, double x, double y, double z) {
    double len = std::sqrt(x * x + y * y + z * z);
    if (!(len > 0.0) || !std::isfinite(len)) {
        // NOTE: an axis like (0, 0, 1e300) or (1e-45, 0, 0) still has a direction: scale by the
        // largest component before taking the length (spec notes §7, hypot-style).
        const double m = std::fmax(std::fabs(x), std::fmax(std::fabs(y), std::fabs(z)));
        if (!(m > 0.0) || !std::isfinite(m)) return dmat4(1.0);  // no axis: no rotation
        x /= m;
        y /= m;
        z /= m;
        len = std::sqrt(x * x + y * y + z * z);
        if (!(len > 0.0) || !std::isfinite(len)) return dmat4(1.0);  // a NaN component
    }
    x /= len;
    y /= len;
    z /= len;
    const double a = angleDegrees * (3.14159265358979323846 / 180.0);
    const double s = std::sin(a), co = std::cos(a), t = 1.0 - co;
    dmat4 r(1.0);  // r[col][row]
    r[0][0] = x * x * t + co;     r[1][0] = x * y * t - z * s; r[2][0] = x * z * t + y * s;
    r[0][1] = y * x * t + z * s;  r[1][1] = y * y * t + co;    r[2][1] = y * z * t - x * s;
    r[0][2] = x * z * t - y * s;  r[1][2] = y * z * t + x * s; r[2][2] = z * z * t + co;
    return r;
}

dmat4 translation(double x, double y, double z) {
    dmat4 r(1.0);
    r[3] = glm::dvec4(x, y, z, 1.0);
    return r;
}

dmat4 scaling(double x, double y, double z) {
    dmat4 r(1.0);
    r[0][0] = x;
    r[1][1] = y;
    r[2][2] = z;
    return r;
}

void frustum(double l, double r, double b, double t, double n, double f) {
    Context* c = ctxOutsideBeginEnd();
    if (!c) return;
    if (n <= 0.0 || f <= 0.0 || n == f || l == r || b == t) return c->setError(GL_INVALID_VALUE);
    dmat4 m(0.0);
    m[0][0] = 2.0 * n / (r - l);
    m[1][1] = 2.0 * n / (t - b);
    m[2][0] = (r + l) / (r - l);
    m[2][1] = (t + b) / (t - b);
    m[2][2] = -(f + n) / (f - n);
    m[2][3] = -1.0;
    m[3][2] = -2.0 * f * n / (f - n);
    apply(m, false);
}

void ortho(double l, double r, double b, double t, double n, double f) {
    Context* c = ctxOutsideBeginEnd();
    if (!c) return;
    if (l == r || b == t || n == f) return c->setError(GL_INVALID_VALUE);
    dmat4 m(1.0);
    m[0][0] = 2.0 / (r - l);
    m[1][1] = 2.0 / (t - b);
    m[2][2] = -2.0 / (f - n);
    m[3][0] = -(r + l) / (r - l);
    m[3][1] = -(t + b) / (t - b);
    m[3][2] = -(f + n) / (f - n);
    apply(m, false);
}

}  // namespace
}  // namespace glshim::api

using namespace glshim::api;

GLSHIM_EXPORT void glMatrixMode(GLenum mode) {
    GLSHIM_ENTRY(glMatrixMode, mode);
    GLSHIM_COMPILE(glMatrixMode(mode));
    Context* c = ctxOutsideBeginEnd();
    if (!c) return;
    if (mode != GL_MODELVIEW && mode != GL_PROJECTION && mode != GL_TEXTURE) return c->setError(GL_INVALID_ENUM);
    c->transform.matrixMode = mode;
}

GLSHIM_EXPORT void glLoadIdentity(void) {
    GLSHIM_ENTRY(glLoadIdentity);
    GLSHIM_COMPILE(glLoadIdentity());
    apply(dmat4(1.0), true);
}
GLSHIM_EXPORT void glLoadMatrixf(const GLfloat* m) {
    GLSHIM_ENTRY(glLoadMatrixf, m);
    const support::NonStopFloatingPoint nonStop;  // before any float argument is widened
    GLSHIM_COMPILE_V(GLfloat, 16, 16, m, glLoadMatrixf(P_));
    matrixv(m, true, false);
}
GLSHIM_EXPORT void glLoadMatrixd(const GLdouble* m) {
    GLSHIM_ENTRY(glLoadMatrixd, m);
    const support::NonStopFloatingPoint nonStop;  // before any float argument is widened
    GLSHIM_COMPILE_V(GLdouble, 16, 16, m, glLoadMatrixd(P_));
    matrixv(m, true, false);
}
GLSHIM_EXPORT void glMultMatrixf(const GLfloat* m) {
    GLSHIM_ENTRY(glMultMatrixf, m);
    const support::NonStopFloatingPoint nonStop;  // before any float argument is widened
    GLSHIM_COMPILE_V(GLfloat, 16, 16, m, glMultMatrixf(P_));
    matrixv(m, false, false);
}
GLSHIM_EXPORT void glMultMatrixd(const GLdouble* m) {
    GLSHIM_ENTRY(glMultMatrixd, m);
    const support::NonStopFloatingPoint nonStop;  // before any float argument is widened
    GLSHIM_COMPILE_V(GLdouble, 16, 16, m, glMultMatrixd(P_));
    matrixv(m, false, false);
}
GLSHIM_EXPORT void glLoadTransposeMatrixf(const GLfloat* m) {
    GLSHIM_ENTRY(glLoadTransposeMatrixf, m);
    const support::NonStopFloatingPoint nonStop;  // before any float argument is widened
    GLSHIM_COMPILE_V(GLfloat, 16, 16, m, glLoadTransposeMatrixf(P_));
    matrixv(m, true, true);
}
GLSHIM_EXPORT void glLoadTransposeMatrixd(const GLdouble* m) {
    GLSHIM_ENTRY(glLoadTransposeMatrixd, m);
    const support::NonStopFloatingPoint nonStop;  // before any float argument is widened
    GLSHIM_COMPILE_V(GLdouble, 16, 16, m, glLoadTransposeMatrixd(P_));
    matrixv(m, true, true);
}
GLSHIM_EXPORT void glMultTransposeMatrixf(const GLfloat* m) {
    GLSHIM_ENTRY(glMultTransposeMatrixf, m);
    const support::NonStopFloatingPoint nonStop;  // before any float argument is widened
    GLSHIM_COMPILE_V(GLfloat, 16, 16, m, glMultTransposeMatrixf(P_));
    matrixv(m, false, true);
}
GLSHIM_EXPORT void glMultTransposeMatrixd(const GLdouble* m) {
    GLSHIM_ENTRY(glMultTransposeMatrixd, m);
    const support::NonStopFloatingPoint nonStop;  // before any float argument is widened
    GLSHIM_COMPILE_V(GLdouble, 16, 16, m, glMultTransposeMatrixd(P_));
    matrixv(m, false, true);
}

GLSHIM_EXPORT void glTranslatef(GLfloat x, GLfloat y, GLfloat z) {
    GLSHIM_ENTRY(glTranslatef, x, y, z);
    const support::NonStopFloatingPoint nonStop;  // before any float argument is widened
    GLSHIM_COMPILE(glTranslatef(x, y, z));
    apply(translation(x, y, z), false);
}
GLSHIM_EXPORT void glTranslated(GLdouble x, GLdouble y, GLdouble z) {
    GLSHIM_ENTRY(glTranslated, x, y, z);
    const support::NonStopFloatingPoint nonStop;  // before any float argument is widened
    GLSHIM_COMPILE(glTranslated(x, y, z));
    apply(translation(x, y, z), false);
}
GLSHIM_EXPORT void glScalef(GLfloat x, GLfloat y, GLfloat z) {
    GLSHIM_ENTRY(glScalef, x, y, z);
    const support::NonStopFloatingPoint nonStop;  // before any float argument is widened
    GLSHIM_COMPILE(glScalef(x, y, z));
    apply(scaling(x, y, z), false);
}
GLSHIM_EXPORT void glScaled(GLdouble x, GLdouble y, GLdouble z) {
    GLSHIM_ENTRY(glScaled, x, y, z);
    const support::NonStopFloatingPoint nonStop;  // before any float argument is widened
    GLSHIM_COMPILE(glScaled(x, y, z));
    apply(scaling(x, y, z), false);
}
GLSHIM_EXPORT void glRotatef(GLfloat a, GLfloat x, GLfloat y, GLfloat z) {
    GLSHIM_ENTRY(glRotatef, a, x, y, z);
    const support::NonStopFloatingPoint nonStop;  // before any float argument is widened
    GLSHIM_COMPILE(glRotatef(a, x, y, z));
    apply(rotation(a, x, y, z), false);
}
GLSHIM_EXPORT void glRotated(GLdouble a, GLdouble x, GLdouble y, GLdouble z) {
    GLSHIM_ENTRY(glRotated, a, x, y, z);
    const support::NonStopFloatingPoint nonStop;  // before any float argument is widened
    GLSHIM_COMPILE(glRotated(a, x, y, z));
    apply(rotation(a, x, y, z), false);
}

GLSHIM_EXPORT void glFrustum(GLdouble l, GLdouble r, GLdouble b, GLdouble t, GLdouble n, GLdouble f) {
    GLSHIM_ENTRY(glFrustum, l, r, b, t, n, f);
    const support::NonStopFloatingPoint nonStop;  // before any float argument is widened
    GLSHIM_COMPILE(glFrustum(l, r, b, t, n, f));
    frustum(l, r, b, t, n, f);
}
GLSHIM_EXPORT void glOrtho(GLdouble l, GLdouble r, GLdouble b, GLdouble t, GLdouble n, GLdouble f) {
    GLSHIM_ENTRY(glOrtho, l, r, b, t, n, f);
    const support::NonStopFloatingPoint nonStop;  // before any float argument is widened
    GLSHIM_COMPILE(glOrtho(l, r, b, t, n, f));
    ortho(l, r, b, t, n, f);
}

GLSHIM_EXPORT void glPushMatrix(void) {
    GLSHIM_ENTRY(glPushMatrix);
    GLSHIM_COMPILE(glPushMatrix());
    Context* c = ctxOutsideBeginEnd();
    if (!c) return;
    state::MatrixStack* s = c->currentStack();
    if (!s) return c->setError(GL_INVALID_OPERATION);
    if (s->depth() >= s->maxDepth) return c->setError(GL_STACK_OVERFLOW);
    s->push();
}

GLSHIM_EXPORT void glPopMatrix(void) {
    GLSHIM_ENTRY(glPopMatrix);
    GLSHIM_COMPILE(glPopMatrix());
    Context* c = ctxOutsideBeginEnd();
    if (!c) return;
    state::MatrixStack* s = c->currentStack();
    if (!s) return c->setError(GL_INVALID_OPERATION);
    if (s->depth() <= 1) return c->setError(GL_STACK_UNDERFLOW);
    s->pop();
}

GLSHIM_EXPORT void glViewport(GLint x, GLint y, GLsizei w, GLsizei h) {
    GLSHIM_ENTRY(glViewport, x, y, w, h);
    GLSHIM_COMPILE(glViewport(x, y, w, h));
    Context* c = ctxOutsideBeginEnd();
    if (!c) return;
    if (w < 0 || h < 0) return c->setError(GL_INVALID_VALUE);
    c->viewport.viewport = {x, y, std::min(w, state::kMaxViewportDim), std::min(h, state::kMaxViewportDim)};
}

GLSHIM_EXPORT void glDepthRange(GLclampd n, GLclampd f) {
    GLSHIM_ENTRY(glDepthRange, n, f);
    const support::NonStopFloatingPoint nonStop;  // before any float argument is widened
    GLSHIM_COMPILE(glDepthRange(n, f));
    Context* c = ctxOutsideBeginEnd();
    if (!c) return;
    auto clamp01 = [](double v) { return static_cast<float>(v > 0.0 ? (v < 1.0 ? v : 1.0) : 0.0); };
    c->viewport.depthRange = {clamp01(n), clamp01(f)};
}
