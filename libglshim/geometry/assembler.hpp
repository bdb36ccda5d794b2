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

// Consumes lit vertices in submission order and emits independent points, lines and triangles
// to a backend, in bounded batches.
// NOTE: not copyable: between begin and end its primitive state refers into its own storage
// (the kept vertices).
class Assembler {
public:
    static constexpr std::size_t kFlushVertices = 3 * 1024;

    Assembler() = default;
    Assembler(const Assembler&) = delete;
    Assembler& operator=(const Assembler&) = delete;

    void begin(const AssemblyState& s, backends::Backend* backend);
    // Vertices [0, v.count) of a lit range, in order; points go straight to the output batch.
    void push(const LitView& v);
    // Vertices v[indices[i]] for i in [0, count), in order.
    void push(const LitView& v, const std::uint32_t* indices, std::size_t count);
    // Completes the primitive sequence (line-loop closing segment, polygon) and flushes.
    void end();

    std::uint64_t primitivesEmitted() const { return primitives_; }

private:
    // A vertex as the primitive logic reads it, in place: vertex i of the view being pushed, or
    // (kept non-null) a copy the assembler holds across pushes.
    // NOTE: references, not LitVertex copies: the lit vertices are columns (LitView) and the
    // output is columns (PrimitiveBatch); only the few a primitive still needs after a push
    // returns are copied, by keep().
    struct Ref {
        const LitView* view = nullptr;
        std::size_t i = 0;
        const LitVertex* kept = nullptr;
        bool empty() const { return view == nullptr && kept == nullptr; }
    };
    // Vertex r's attribute: LitView column C, or LitVertex member M of a kept copy.
    template <Columns<4> LitView::*C, glm::vec4 LitVertex::*M>
    static glm::vec4 read(const Ref& r) {
        return r.kept ? r.kept->*M : (r.view->*C).at(r.i);
    }
    static bool edgeOf(const Ref& r);
    static std::uint32_t serialOf(const Ref& r);
    static LitVertex copyOf(const Ref& r);
    // One vertex of the sequence, in the base mode or an adjacency mode.
    void pushVertex(const Ref& v) { adjacency_ ? pushAdjacent(v) : pushMain(v); }
    // A vertex of the base mode's sequence.
    void pushMain(const Ref& v);
    // A vertex of an adjacency mode's sequence: its main vertices go on in the base mode.
    void pushAdjacent(const Ref& v);
    // Copies the vertices the primitive state still refers to out of the view a push is done
    // with (into the other bank of kept_, which they may already point into).
    void keep();
    // Window-space signed area of a polygon (GL 2.1 §2.14.1, after near/far clipping; its sign
    // already turned by glFrontFace), with the sum of the magnitudes of its terms, which bounds its
    // rounding error; seen is false when nothing of it is in front of the eye.
    struct Area {
        double signedArea = 0.0, magnitude = 0.0;
        bool seen = false;
    };
    Area windowArea(const Ref* vs, std::size_t n) const;
    bool isFront(const Ref* vs, std::size_t n) const;
    // GL_POLYGON vertex i once its face is known (always, one-sided): the fan streams.
    void streamPolygon(const Ref& v, std::uint64_t i);
    // GL_POLYGON vertex under two-sided lighting while its face is not yet known.
    void decidePolygon(const Ref& v);
    // The polygon of the vertices held undecided until glEnd, faced whole.
    void endUndecidedPolygon();
    void emitPoint(const Ref& v);
    void emitLine(const Ref& a, const Ref& b, const Ref& provoking);
    // Triangles of one polygon (facing decided once for all of them, from `outline`).
    void emitTriangle(const Ref& a, const Ref& b, const Ref& c, const Ref& provoking, bool front, bool ea, bool eb,
                      bool ec);
    // Appends one output vertex (after unshareSecondaryColor: its secondary color is its own).
    void emitVertex(const Ref& v, const Ref& provoking, bool front, bool edge);
    // GL_POINTS: each vertex is its own primitive with its front colors (GL 2.1 §2.14.1,
    // Table 2.12).
    template <bool Sequential, typename Index>
    void emitPoints(const LitView& v, std::size_t count, Index index);
    void flush();

    AssemblyState s_;
    glm::dmat4 mvp_{1.0};
    backends::Backend* backend_ = nullptr;
    backends::PrimitiveBatch out_;
    // The primitive state: the first and previous vertices (strips' and fans' v_0, loops'
    // closing vertex, the polygon fan's centre), the vertices of the primitive being completed
    // (pend_[0 … pendCount_), a polygon's v_{i−2} in pend_[0]).
    Ref first_, prev_;
    std::array<Ref, 3> pend_{};
    std::size_t pendCount_ = 0;
    std::uint64_t count_ = 0;      // vertices pushed since begin
    std::uint64_t triangles_ = 0;  // strip parity
    std::uint64_t primitives_ = 0;
    // GL 3.2 adjacency modes (s_.mode is then their base mode): the main vertices held until
    // their primitive is complete.
    GLenum adjacency_ = 0;
    std::uint64_t adjacentCount_ = 0;
    std::array<Ref, 3> heldMain_{};
    // Copies of the vertices above between pushes, one slot per Ref, in two banks: keep() reads
    // one and writes the other.
    static constexpr std::size_t kKeptRefs = 8;
    std::array<std::array<LitVertex, kKeptRefs>, 2> kept_{};
    unsigned keptBank_ = 0;
    // GL_POLYGON under two-sided lighting: the face, decided once the fan's area so far is
    // beyond its rounding error (until then the vertices wait, copied, in polygonPend_).
    bool polygonDecided_ = true, polygonFront_ = true;
    double polygonArea_ = 0.0, polygonMagnitude_ = 0.0;
    std::uint64_t polygonTerms_ = 0;
    std::vector<LitVertex> polygonPend_;
};

}  // namespace glshim::geometry
