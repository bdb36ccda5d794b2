// Mesa's fixed-function lit colors read back from an OSMesa compatibility context (spec notes §10).
#pragma once

#include <GL/osmesa.h>

#include <array>
#include <vector>

namespace glshim::test::mesa {

// The four colors of one vertex as Mesa computed them; NaN where Mesa gave none.
struct MesaVertexColors {
    std::array<float, 4> frontPrimary;
    std::array<float, 4> frontSecondary;
    std::array<float, 4> backPrimary;
    std::array<float, 4> backSecondary;
};

// Where the primary colors come from (the secondary colors always come from rendering).
enum class PrimarySource {
    Render,    // the same rendering pass as the secondary colors (fast; the default)
    Feedback,  // feedback mode, GL_3D_COLOR (spec notes §10; about 10x slower per new lighting state)
};

// Owns an OSMesa context (current for its lifetime) and asks Mesa for lit vertex colors under
// whatever GL state the caller has set.
//
// Every vertex is drawn twice: as a GL_POINTS point (points always take the front colors,
// spec notes §2.5) and as the vertex of a small triangle that is back-facing in window space for
// the current glFrontFace (two-sided lighting then gives it the back colors; without two-sided
// lighting Mesa gives it the front colors, as glshim's back outputs are). The two helper vertices
// of the triangle carry the same normal and color and are placed through the inverse modelview.
// Lighting happens in eye space, which the projection does not touch, so the projection is
// free to put each primitive where it is wanted and to keep everything unclipped.
//
// Rendering (colors of both kinds): each primitive gets its own projection that puts it into its
// own 4x4-pixel cell of a 256x256 GL_FLOAT framebuffer, the vertex of interest on a pixel
// centre. An ARB fragment program writes fragment.color.primary (one pass) or
// fragment.color.secondary (another pass), and the vertex's pixel is read back: unquantised,
// with the face Mesa chose, no color sum or fog involved. Triangles are drawn with
// glPolygonMode(GL_POINT): facing (and so the front/back choice) is decided on the polygon
// before the polygon mode applies (GL 2.1 §3.5.4), and each vertex then rasterises as a point of
// its own color, so nothing is interpolated. (Filled triangles would not do: Mesa interpolates
// fragment.color.secondary of an ARB fragment program even under GL_FLAT.)
//
// Feedback (primaries only): all points in one glBegin/glEnd and all triangles in another, under
// one orthographic projection that holds every vertex; the vertex's own color is taken from its
// point token and from its polygon token's vertex at its window position.
class MesaLighter {
public:
    MesaLighter();
    ~MesaLighter();
    MesaLighter(const MesaLighter&) = delete;
    MesaLighter& operator=(const MesaLighter&) = delete;

    // False if no OSMesa context with a GL_FLOAT framebuffer, ARB fragment programs and the
    // llvmpipe driver could be made.
    bool ok() const { return ctx_ != nullptr; }

    // Lights n vertices (positions xyzw, normals xyz, colors RGBA or nullptr to keep the current
    // color) with the current GL state. Changes the projection matrix, viewport, shade model,
    // polygon mode and render state; leaves GL_MODELVIEW the current matrix mode and the
    // modelview matrix as it was.
    std::vector<MesaVertexColors> light(int n, const float* positions, const float* normals,
                                        const float* colors,
                                        PrimarySource source = PrimarySource::Render);

    // Maximum vertices per light() call (two cells per vertex).
    static constexpr int kMaxVertices = 2048;

    static constexpr int kWidth = 256;
    static constexpr int kHeight = 256;

    // Reads the RGBA of one pixel of the color buffer.
    std::array<float, 4> readPixel(int x, int y) const;

private:
    OSMesaContext ctx_ = nullptr;
    std::vector<float> colorBuffer_;
    unsigned primaryProgram_ = 0;
    unsigned secondaryProgram_ = 0;
};

}  // namespace glshim::test::mesa
