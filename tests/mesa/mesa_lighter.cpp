// Reads Mesa's lit vertex colors back by rendering and by feedback (spec notes §10, §2.5;
// GL 2.1 §3.5.4).
#include "mesa_lighter.hpp"

#include <GL/gl.h>
#include <GL/glext.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <utility>

namespace glshim::test::mesa {
namespace {

constexpr float kNaN = std::numeric_limits<float>::quiet_NaN();
constexpr int kCellSize = 4;
constexpr int kCellsPerRow = MesaLighter::kWidth / kCellSize;
constexpr int kFeedbackVertexFloats = 7;  // GL_3D_COLOR: x y z r g b a

// Marks uncovered pixels. Mesa clamps the clear color to [0,1]; no color read back has this
// alpha (lit and current alphas are in [0,1] but Mesa writes 1 for a secondary color it computes
// and 0 for one it leaves unwritten; a primary alpha of exactly 0.3125 is vanishingly unlikely
// and would only make a vertex count as missing).
constexpr std::array<float, 4> kClear = {0.0f, 0.0f, 0.0f, 0.3125f};

const char kPrimaryProgram[] =
    "!!ARBfp1.0\n"
    "MOV result.color, fragment.color.primary;\n"
    "END\n";
const char kSecondaryProgram[] =
    "!!ARBfp1.0\n"
    "MOV result.color, fragment.color.secondary;\n"
    "END\n";

struct Vec4 {
    double v[4];
};

// Column-major 4x4 (as GL stores it) times a column vector.
Vec4 mul(const double* m, const Vec4& p) {
    Vec4 r{};
    for (int row = 0; row < 4; ++row) {
        double s = 0.0;
        for (int col = 0; col < 4; ++col) s += m[col * 4 + row] * p.v[col];
        r.v[row] = s;
    }
    return r;
}

// Gauss-Jordan with partial pivoting on a column-major matrix; false if (nearly) singular.
bool invert(const double* m, double* out) {
    double a[4][8];
    double scale = 0.0;
    for (int r = 0; r < 4; ++r) {
        for (int c = 0; c < 4; ++c) {
            a[r][c] = m[c * 4 + r];
            a[r][c + 4] = (r == c) ? 1.0 : 0.0;
            scale = std::fmax(scale, std::fabs(a[r][c]));
        }
    }
    if (!(scale > 0.0) || !std::isfinite(scale)) return false;
    for (int c = 0; c < 4; ++c) {
        int pivot = c;
        for (int r = c + 1; r < 4; ++r) {
            if (std::fabs(a[r][c]) > std::fabs(a[pivot][c])) pivot = r;
        }
        if (std::fabs(a[pivot][c]) <= 1e-12 * scale) return false;
        if (pivot != c) {
            for (int k = 0; k < 8; ++k) std::swap(a[c][k], a[pivot][k]);
        }
        const double inv = 1.0 / a[c][c];
        for (int k = 0; k < 8; ++k) a[c][k] *= inv;
        for (int r = 0; r < 4; ++r) {
            if (r == c || a[r][c] == 0.0) continue;
            const double f = a[r][c];
            for (int k = 0; k < 8; ++k) a[r][k] -= f * a[c][k];
        }
    }
    for (int r = 0; r < 4; ++r) {
        for (int c = 0; c < 4; ++c) out[c * 4 + r] = a[r][c + 4];
    }
    return true;
}

std::array<float, 4> nanColor() { return {kNaN, kNaN, kNaN, kNaN}; }

struct WindowPoint {
    double x, y;
};

double toNdcX(double windowX) { return 2.0 * windowX / MesaLighter::kWidth - 1.0; }
double toNdcY(double windowY) { return 2.0 * windowY / MesaLighter::kHeight - 1.0; }

// An affine projection x_ndc = s * x_e / w_e + tx (likewise y), z_ndc = 0: nothing is clipped
// as long as the NDC x and y stay inside [-1, 1] and w_e > 0.
void orthoProjection(double s, double tx, double ty, double* p) {
    std::memset(p, 0, 16 * sizeof(double));
    p[0] = s;
    p[5] = s;
    p[12] = tx;
    p[13] = ty;
    p[15] = 1.0;
}

// Object-space positions of a triangle's two helper vertices: the vertex's eye position moved by
// the window-space offsets `offsets` under a projection of scale s (NDC units per eye unit).
bool placeHelpers(const double* inverse, const Vec4& eye, double s, const WindowPoint offsets[2],
                  float helpers[2][4]) {
    bool finite = true;
    for (int h = 0; h < 2; ++h) {
        Vec4 e = eye;
        e.v[0] += eye.v[3] * (2.0 * offsets[h].x / MesaLighter::kWidth) / s;
        e.v[1] += eye.v[3] * (2.0 * offsets[h].y / MesaLighter::kHeight) / s;
        const Vec4 obj = mul(inverse, e);
        for (int c = 0; c < 4; ++c) {
            helpers[h][c] = static_cast<float>(obj.v[c]);
            finite = finite && std::isfinite(helpers[h][c]);
        }
    }
    return finite;
}

// Per vertex: where its primitives go in the rendering pass and in the feedback pass.
struct Prepared {
    bool drawable = false;  // finite eye position with w > 0
    bool triangle = false;  // helper vertices could be placed (invertible modelview)
    Vec4 eye{};
    // Rendering: one projection per primitive; pixels to read.
    double pointProjection[16]{};
    double triProjection[16]{};
    int pointPixel[2]{};
    int triPixel[2]{};
    float renderHelpers[2][4]{};
    // Feedback: window positions under the shared projection, and that projection's helpers.
    WindowPoint feedbackWindow{};
    float feedbackHelpers[2][4]{};
    bool feedbackTriangle = false;
};

void vertexCalls(const float* position, const float* normal, const float* color) {
    if (color != nullptr) glColor4fv(color);
    glNormal3fv(normal);
    glVertex4fv(position);
}

}  // namespace

MesaLighter::MesaLighter() {
    ctx_ = OSMesaCreateContextExt(OSMESA_RGBA, 24, 0, 0, nullptr);
    if (ctx_ == nullptr) return;
    colorBuffer_.assign(static_cast<std::size_t>(kWidth) * kHeight * 4u, 0.0f);
    if (!OSMesaMakeCurrent(ctx_, colorBuffer_.data(), GL_FLOAT, kWidth, kHeight)) {
        OSMesaDestroyContext(ctx_);
        ctx_ = nullptr;
        return;
    }
    GLuint programs[2] = {};
    glGenProgramsARB(2, programs);
    primaryProgram_ = programs[0];
    secondaryProgram_ = programs[1];
    for (const auto& [id, text] : {std::pair<GLuint, const char*>{primaryProgram_, kPrimaryProgram},
                                   std::pair<GLuint, const char*>{secondaryProgram_, kSecondaryProgram}}) {
        glBindProgramARB(GL_FRAGMENT_PROGRAM_ARB, id);
        glProgramStringARB(GL_FRAGMENT_PROGRAM_ARB, GL_PROGRAM_FORMAT_ASCII_ARB,
                           static_cast<GLsizei>(std::strlen(text)), text);
    }
    glBindProgramARB(GL_FRAGMENT_PROGRAM_ARB, 0);
    const auto* renderer = reinterpret_cast<const char*>(glGetString(GL_RENDERER));
    if (glGetError() != GL_NO_ERROR || renderer == nullptr ||
        std::strstr(renderer, "llvmpipe") == nullptr) {
        OSMesaDestroyContext(ctx_);
        ctx_ = nullptr;
    }
}

MesaLighter::~MesaLighter() {
    if (ctx_ != nullptr) {
        OSMesaMakeCurrent(nullptr, nullptr, 0, 0, 0);
        OSMesaDestroyContext(ctx_);
    }
}

std::array<float, 4> MesaLighter::readPixel(int x, int y) const {
    std::array<float, 4> px{};
    glReadPixels(x, y, 1, 1, GL_RGBA, GL_FLOAT, px.data());
    return px;
}

std::vector<MesaVertexColors> MesaLighter::light(int n, const float* positions,
                                                 const float* normals, const float* colors,
                                                 PrimarySource source) {
    std::vector<MesaVertexColors> out(static_cast<std::size_t>(std::max(n, 0)));
    for (auto& v : out) {
        v.frontPrimary = v.frontSecondary = v.backPrimary = v.backSecondary = nanColor();
    }
    if (n <= 0 || n > kMaxVertices || ctx_ == nullptr) return out;
    const auto idx = [](int i) { return static_cast<std::size_t>(i); };
    const auto colorOf = [&](int i) { return colors != nullptr ? colors + 4 * i : nullptr; };

    GLint frontFace = GL_CCW;
    glGetIntegerv(GL_FRONT_FACE, &frontFace);
    double modelview[16];
    glGetDoublev(GL_MODELVIEW_MATRIX, modelview);
    double inverse[16];
    const bool invertible = invert(modelview, inverse);

    // Helper offsets (window pixels) from the vertex of interest: h1 = (-3, 0), h2 = (-3, +3).
    // The order h1, h2, V is clockwise (signed area < 0), i.e. back-facing under GL_CCW; swap
    // the helpers under GL_CW so the triangle is back-facing either way (spec notes §2.5).
    WindowPoint offsets[2] = {{-3.0, 0.0}, {-3.0, 3.0}};
    if (frontFace == GL_CW) std::swap(offsets[0], offsets[1]);

    std::vector<Prepared> prep(idx(n));
    double minX = 0.0, maxX = 0.0, minY = 0.0, maxY = 0.0;
    bool any = false;
    for (int i = 0; i < n; ++i) {
        Prepared& pr = prep[idx(i)];
        const float* p = positions + 4 * i;
        pr.eye = mul(modelview, Vec4{{p[0], p[1], p[2], p[3]}});
        bool finite = true;
        for (double c : pr.eye.v) finite = finite && std::isfinite(c);
        // Clip w is eye w here: w <= 0 would be clipped away whatever the projection.
        if (!finite || !(pr.eye.v[3] > 0.0)) continue;
        pr.drawable = true;
        const double x = pr.eye.v[0] / pr.eye.v[3];
        const double y = pr.eye.v[1] / pr.eye.v[3];
        minX = any ? std::min(minX, x) : x;
        maxX = any ? std::max(maxX, x) : x;
        minY = any ? std::min(minY, y) : y;
        maxY = any ? std::max(maxY, y) : y;
        any = true;

        // Rendering: the point's vertex on the centre of pixel (1,1) of its cell; the triangle's
        // vertex on pixel (3,0) of the next cell, its helpers on (0,0) and (0,3).
        const int pointCell = 2 * i;
        const int triCell = 2 * i + 1;
        const int px0 = (pointCell % kCellsPerRow) * kCellSize;
        const int py0 = (pointCell / kCellsPerRow) * kCellSize;
        const int tx0 = (triCell % kCellsPerRow) * kCellSize;
        const int ty0 = (triCell / kCellsPerRow) * kCellSize;
        pr.pointPixel[0] = px0 + 1;
        pr.pointPixel[1] = py0 + 1;
        pr.triPixel[0] = tx0 + 3;
        pr.triPixel[1] = ty0;
        orthoProjection(1.0, toNdcX(pr.pointPixel[0] + 0.5) - x, toNdcY(pr.pointPixel[1] + 0.5) - y,
                        pr.pointProjection);
        orthoProjection(1.0, toNdcX(pr.triPixel[0] + 0.5) - x, toNdcY(pr.triPixel[1] + 0.5) - y,
                        pr.triProjection);
        pr.triangle = invertible && placeHelpers(inverse, pr.eye, 1.0, offsets, pr.renderHelpers);
    }
    if (!any) return out;

    // Everything that could change which pixels a primitive covers or the color a fragment
    // writes, other than the vertex colors themselves.
    glViewport(0, 0, kWidth, kHeight);
    glDepthRange(0.0, 1.0);
    for (GLenum cap : {GL_DEPTH_TEST, GL_CULL_FACE, GL_BLEND, GL_ALPHA_TEST, GL_SCISSOR_TEST,
                       GL_STENCIL_TEST, GL_FOG, GL_TEXTURE_1D, GL_TEXTURE_2D, GL_POINT_SMOOTH,
                       GL_POLYGON_SMOOTH, GL_POLYGON_STIPPLE, GL_COLOR_LOGIC_OP, GL_DITHER,
                       GL_MULTISAMPLE, GL_POINT_SPRITE, GL_VERTEX_PROGRAM_POINT_SIZE}) {
        glDisable(cap);
    }
    glPointSize(1.0f);
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    glShadeModel(GL_FLAT);

    // Rendering passes.
    std::vector<float> pixels(static_cast<std::size_t>(kWidth) * kHeight * 4u);
    const auto renderPass = [&](GLuint program, bool wantFront,
                                std::array<float, 4> MesaVertexColors::*front,
                                std::array<float, 4> MesaVertexColors::*back) {
        glPolygonMode(GL_FRONT_AND_BACK, GL_POINT);
        glBindProgramARB(GL_FRAGMENT_PROGRAM_ARB, program);
        glEnable(GL_FRAGMENT_PROGRAM_ARB);
        glClearColor(kClear[0], kClear[1], kClear[2], kClear[3]);
        glClear(GL_COLOR_BUFFER_BIT);
        for (int i = 0; i < n; ++i) {
            const Prepared& pr = prep[idx(i)];
            if (!pr.drawable) continue;
            const float* p = positions + 4 * i;
            const float* nrm = normals + 3 * i;
            if (wantFront) {
                glMatrixMode(GL_PROJECTION);
                glLoadMatrixd(pr.pointProjection);
                glMatrixMode(GL_MODELVIEW);
                glBegin(GL_POINTS);
                vertexCalls(p, nrm, colorOf(i));
                glEnd();
            }
            if (!pr.triangle) continue;
            glMatrixMode(GL_PROJECTION);
            glLoadMatrixd(pr.triProjection);
            glMatrixMode(GL_MODELVIEW);
            glBegin(GL_TRIANGLES);
            vertexCalls(pr.renderHelpers[0], nrm, colorOf(i));
            vertexCalls(pr.renderHelpers[1], nrm, colorOf(i));
            vertexCalls(p, nrm, colorOf(i));
            glEnd();
        }
        glDisable(GL_FRAGMENT_PROGRAM_ARB);
        glBindProgramARB(GL_FRAGMENT_PROGRAM_ARB, 0);
        glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
        glReadPixels(0, 0, kWidth, kHeight, GL_RGBA, GL_FLOAT, pixels.data());
        const auto pixel = [&](const int at[2]) {
            std::array<float, 4> c{};
            std::memcpy(c.data(), pixels.data() + (idx(at[1]) * kWidth + idx(at[0])) * 4u,
                        4 * sizeof(float));
            return c == kClear ? nanColor() : c;
        };
        for (int i = 0; i < n; ++i) {
            const Prepared& pr = prep[idx(i)];
            if (!pr.drawable) continue;
            if (wantFront) out[idx(i)].*front = pixel(pr.pointPixel);
            if (pr.triangle) out[idx(i)].*back = pixel(pr.triPixel);
        }
    };
    renderPass(secondaryProgram_, true, &MesaVertexColors::frontSecondary,
               &MesaVertexColors::backSecondary);
    if (source == PrimarySource::Render) {
        renderPass(primaryProgram_, true, &MesaVertexColors::frontPrimary,
                   &MesaVertexColors::backPrimary);
        glMatrixMode(GL_MODELVIEW);
        return out;
    }

    // Feedback pass: one projection for all, fitting the eye-space box into NDC [-0.8, 0.8].
    const double halfExtent = std::max({maxX - minX, maxY - minY, 1e-6}) * 0.5;
    const double scale = 0.8 / halfExtent;
    const double tx = -scale * (minX + maxX) * 0.5;
    const double ty = -scale * (minY + maxY) * 0.5;
    double projection[16];
    orthoProjection(scale, tx, ty, projection);
    for (int i = 0; i < n; ++i) {
        Prepared& pr = prep[idx(i)];
        if (!pr.drawable) continue;
        const double ndcX = scale * pr.eye.v[0] / pr.eye.v[3] + tx;
        const double ndcY = scale * pr.eye.v[1] / pr.eye.v[3] + ty;
        pr.feedbackWindow = {(ndcX + 1.0) * 0.5 * kWidth, (ndcY + 1.0) * 0.5 * kHeight};
        pr.feedbackTriangle =
            invertible && placeHelpers(inverse, pr.eye, scale, offsets, pr.feedbackHelpers);
    }
    glMatrixMode(GL_PROJECTION);
    glLoadMatrixd(projection);
    glMatrixMode(GL_MODELVIEW);
    std::vector<GLfloat> feedback(idx(n) * 32u + 64u);
    glFeedbackBuffer(static_cast<GLsizei>(feedback.size()), GL_3D_COLOR, feedback.data());
    glRenderMode(GL_FEEDBACK);
    glBegin(GL_POINTS);
    for (int i = 0; i < n; ++i) {
        if (prep[idx(i)].drawable) vertexCalls(positions + 4 * i, normals + 3 * i, colorOf(i));
    }
    glEnd();
    glBegin(GL_TRIANGLES);
    for (int i = 0; i < n; ++i) {
        const Prepared& pr = prep[idx(i)];
        if (!pr.drawable || !pr.feedbackTriangle) continue;
        vertexCalls(pr.feedbackHelpers[0], normals + 3 * i, colorOf(i));
        vertexCalls(pr.feedbackHelpers[1], normals + 3 * i, colorOf(i));
        vertexCalls(positions + 4 * i, normals + 3 * i, colorOf(i));
    }
    glEnd();
    const GLint used = glRenderMode(GL_RENDER);

    // Tokens come in submission order; each is checked against the window position its vertex
    // must have, so a dropped or clipped primitive leaves NaN instead of shifting the rest.
    const auto at = [](const GLfloat* v, WindowPoint w) {
        return std::fabs(v[0] - w.x) < 0.05 && std::fabs(v[1] - w.y) < 0.05;
    };
    int nextPoint = 0, nextTri = 0;
    const auto advance = [&](int& k, bool triangle) {
        while (k < n && !(prep[idx(k)].drawable && (!triangle || prep[idx(k)].feedbackTriangle))) ++k;
    };
    advance(nextPoint, false);
    advance(nextTri, true);
    for (GLint k = 0; k < used;) {
        const auto token = static_cast<GLenum>(feedback[static_cast<std::size_t>(k)]);
        const GLfloat* data = feedback.data() + k + 1;
        if (token == GL_POINT_TOKEN) {
            if (nextPoint < n && at(data, prep[idx(nextPoint)].feedbackWindow)) {
                std::memcpy(out[idx(nextPoint)].frontPrimary.data(), data + 3, 4 * sizeof(float));
            }
            ++nextPoint;
            advance(nextPoint, false);
            k += 1 + kFeedbackVertexFloats;
        } else if (token == GL_POLYGON_TOKEN) {
            const int count = static_cast<int>(data[0]);
            for (int v = 0; v < count && nextTri < n; ++v) {
                const GLfloat* vert = data + 1 + v * kFeedbackVertexFloats;
                if (at(vert, prep[idx(nextTri)].feedbackWindow)) {
                    std::memcpy(out[idx(nextTri)].backPrimary.data(), vert + 3, 4 * sizeof(float));
                }
            }
            ++nextTri;
            advance(nextTri, true);
            k += 2 + count * kFeedbackVertexFloats;
        } else if (token == GL_LINE_TOKEN || token == GL_LINE_RESET_TOKEN) {
            k += 1 + 2 * kFeedbackVertexFloats;
        } else if (token == GL_PASS_THROUGH_TOKEN) {
            k += 2;
        } else {
            break;  // unexpected token: the rest cannot be parsed
        }
    }
    return out;
}

}  // namespace glshim::test::mesa
