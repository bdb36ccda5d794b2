// Primitive assembly: decomposition, window-space facing and the provoking vertex (GL 2.1 §2.6.1, §2.14.1, §2.14.7, §3.5.1).
#pragma once

#include <GL/gl.h>

#include <array>
#include <cstdint>
#include <vector>

#include <glm/glm.hpp>

#include "backends/backend.hpp"
#include "geometry/vertex.hpp"

namespace glshim::geometry {

// What assembly needs to know about the draw; constant between glBegin and glEnd.
struct AssemblyState {
    GLenum mode = GL_POINTS;  // GL 3.2's adjacency modes too (over a GL 3.2 driver)
    bool flat = false;
    // GL_FIRST_VERTEX_CONVENTION (GL 3.2 Table 2.15): flat colors from each primitive's first
    // vertex; quadsFirst when quads follow it too (GL_QUADS_FOLLOW_PROVOKING_VERTEX_CONVENTION).
    bool provokingFirst = false;
    bool quadsFirst = false;
    bool twoSided = false;          // lighting on and LIGHT_MODEL_TWO_SIDE: faces matter
    bool separateSpecular = false;  // secondary colors carry meaning
    GLenum frontFace = GL_CCW;
    // How a quad is split when its vertex colors differ (the spec leaves a quad's interior to the
    // implementation): Mesa splits quads in display lists as (v0 v1 v3)(v1 v2 v3) and elsewhere
    // as the fan (v0 v1 v2)(v0 v2 v3); glshim follows it so smooth quads look the same.
    bool quadsAsInLists = false;
    glm::mat4 modelview{1.0f};
    glm::mat4 projection{1.0f};
    std::array<int, 4> viewport{0, 0, 0, 0};
    // The per-vertex attributes the vertices' source keeps for the driver (null: none): output
    // vertices then carry their serial numbers.
    const backends::ExtraAttributes* extras = nullptr;
};

// Consumes lit vertices one at a time in submission order and emits independent points, lines
// and triangles to a backend, in bounded batches.
class Assembler {
public:
    static constexpr std::size_t kFlushVertices = 3 * 1024;

    void begin(const AssemblyState& s, backends::Backend* backend);
    void push(const LitVertex& v);
    // Vertices [0, v.count) of a lit range, in order; points go straight to the output batch.
    void push(const LitView& v);
    // Vertices v[indices[i]] for i in [0, count), in order.
    void push(const LitView& v, const std::uint32_t* indices, std::size_t count);
    // Completes the primitive sequence (line-loop closing segment, polygon) and flushes.
    void end();

    std::uint64_t primitivesEmitted() const { return primitives_; }

private:
    // A vertex of the base mode's sequence.
    void pushMain(const LitVertex& v);
    // A vertex of an adjacency mode's sequence: its main vertices go on in the base mode.
    void pushAdjacent(const LitVertex& v);
    // Window-space signed area of a polygon (GL 2.1 §2.14.1, after near/far clipping; its sign
    // already turned by glFrontFace), with the sum of the magnitudes of its terms, which bounds its
    // rounding error; seen is false when nothing of it is in front of the eye.
    struct Area {
        double signedArea = 0.0, magnitude = 0.0;
        bool seen = false;
    };
    Area windowArea(const LitVertex* const* vs, std::size_t n) const;
    bool isFront(const LitVertex* const* vs, std::size_t n) const;
    // GL_POLYGON vertex i once its face is known (always, one-sided): the fan streams.
    void streamPolygon(const LitVertex& v, std::uint64_t i);
    // GL_POLYGON vertex under two-sided lighting while its face is not yet known.
    void decidePolygon(const LitVertex& v);
    void emitPoint(const LitVertex& v);
    void emitLine(const LitVertex& a, const LitVertex& b, const LitVertex& provoking);
    // Triangles of one polygon (facing decided once for all of them, from `outline`).
    void emitTriangle(const LitVertex& a, const LitVertex& b, const LitVertex& c, const LitVertex& provoking,
                      bool front, bool ea, bool eb, bool ec);
    // Appends one output vertex (after unshareSecondaryColor: its secondary color is its own).
    void emitVertex(const LitVertex& v, const LitVertex& provoking, bool front, bool edge);
    // GL_POINTS: each vertex is its own primitive with its front colors (GL 2.1 §2.14.1,
    // Table 2.12).
    template <bool Sequential, typename Index>
    void emitPoints(const LitView& v, std::size_t count, Index index);
    void flush();

    AssemblyState s_;
    glm::dmat4 mvp_{1.0};
    backends::Backend* backend_ = nullptr;
    backends::PrimitiveBatch out_;
    std::vector<LitVertex> vertices_;  // a lit range as whole vertices (modes other than points)
    std::vector<LitVertex> pend_;  // vertices of the primitive being completed
    LitVertex first_, prev_;
    std::uint64_t count_ = 0;      // vertices pushed since begin
    std::uint64_t triangles_ = 0;  // strip parity
    std::uint64_t primitives_ = 0;
    // GL 3.2 adjacency modes (s_.mode is then their base mode): the main vertices held until
    // their primitive is complete.
    GLenum adjacency_ = 0;
    std::uint64_t adjacentCount_ = 0;
    std::array<LitVertex, 3> heldMain_{};
    // GL_POLYGON under two-sided lighting: the face, decided once the fan's area so far is
    // beyond its rounding error (until then the vertices wait in pend_).
    bool polygonDecided_ = true, polygonFront_ = true;
    double polygonArea_ = 0.0, polygonMagnitude_ = 0.0;
    std::uint64_t polygonTerms_ = 0;
};

}  // namespace glshim::geometry
