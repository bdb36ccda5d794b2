// The geometry pipeline of one context: SoA batches → bulk lighting → primitive assembly → backend (architecture: data flow).
#pragma once

#include <GL/gl.h>

#include <cstdint>
#include <set>
#include <vector>

#include "geometry/assembler.hpp"
#include "geometry/vertex.hpp"
#include "kernels/simd.hpp"

namespace glshim::state {
struct Context;
}

namespace glshim::geometry {

// Lighting work done, for GLSHIM_STATS and for tests that count evaluator work.
struct Stats {
    std::uint64_t verticesLit = 0;     // vertices that went through the lighting evaluator
    std::uint64_t lightingBatches = 0;  // evaluator calls
    std::uint64_t verticesSubmitted = 0;
    std::uint64_t primitives = 0;
    std::uint64_t draws = 0;
    std::set<std::uint64_t> kernelKeys;  // distinct lighting kernel keys used (0: the scalar reference)
    double lightingSeconds = 0.0;        // time spent in the evaluator
};

class Pipeline {
public:
    static constexpr std::size_t kBatchVertices = 1024;

    // A sequence of vertices forming primitives of `mode` (glBegin … glEnd, or a draw call).
    void begin(state::Context& c, GLenum mode, bool fromList = false);
    void vertex(state::Context& c, const VertexIn& v);
    // Lights what is pending now, before a state change that must not reach those vertices
    // (glMaterial between Begin and End).
    void flushLighting(state::Context& c);
    void end(state::Context& c);
    bool active() const { return active_; }

    // Vertices of the open sequence given in bulk (after any pending ones), lit in place.
    void submit(state::Context& c, const SoaView& vertices);
    // A whole sequence in one call: `vertices` in submission order.
    void drawBatch(state::Context& c, GLenum mode, const SoaView& vertices);
    void drawBatch(state::Context& c, GLenum mode, const SoaBatch& vertices) {
        drawBatch(c, mode, SoaView::of(vertices));
    }
    // Indexed: each vertex of `unique` is lit once, then primitives follow `indices` into it.
    void drawIndexed(state::Context& c, GLenum mode, const SoaView& unique, const std::uint32_t* indices,
                     std::size_t count, bool fromList = false);
    void drawIndexed(state::Context& c, GLenum mode, const SoaBatch& unique, const std::uint32_t* indices,
                     std::size_t count, bool fromList = false) {
        drawIndexed(c, mode, SoaView::of(unique), indices, count, fromList);
    }

    Stats stats;

private:
    // Lights vertices [0, in.count) into lit_, which refers to `in` and to out_ until the next call.
    void light(state::Context& c, const SoaView& in);
    // lit_ as one lit vertex shared by all of `in`, where the state makes them alike; false if not.
    bool lightOnce(state::Context& c, const SoaView& in);
    // Lights `in` in batches of kBatchVertices (or at once, threaded, if large) and hands them to
    // the assembler.
    void lightAndAssemble(state::Context& c, const SoaView& in);
    unsigned threads();
    AssemblyState assemblyState(const state::Context& c, GLenum mode, bool fromList) const;

    bool active_ = false;
    SoaBatch pending_;
    LitView lit_;
    std::vector<float> out_;      // SoA lit colors: 16 streams of the batch's length
    std::vector<float> scratch_;  // columns for a shared normal or color the evaluator reads per vertex
    Assembler assembler_;
    std::uint64_t primitivesAtBegin_ = 0;
    kernels::PreparedLighting prepared_;  // derived lighting, reused while the inputs are unchanged
    unsigned threads_ = 0;
};

}  // namespace glshim::geometry
