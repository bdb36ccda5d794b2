// The geometry pipeline of one context: SoA batches → bulk lighting → primitive assembly → backend (architecture: data flow).
#pragma once

#include <GL/gl.h>

#include <array>
#include <cstdint>
#include <functional>
#include <map>
#include <set>
#include <utility>
#include <vector>

#include "geometry/assembler.hpp"
#include "geometry/lit_cache.hpp"
#include "geometry/vertex.hpp"
#include "kernels/simd.hpp"
#include "validate/draw_predicates.hpp"
#include "state/current_group.hpp"
#include "state/lighting_state.hpp"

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

// The extra attributes (backends::ExtraAttributes) of an immediate-mode sequence: once one is
// written between glBegin and glEnd, every vertex of the sequence keeps its own value (the
// vertices before it the value it had at glBegin).
class ImmediateExtras final : public backends::ExtraAttributes {
public:
    // A new sequence; `normals`: every vertex keeps its normal too.
    void reset(const state::CurrentGroup& atBegin, bool normals);
    // Vertex `serial` with the current values `cur`; `written`: extra attributes written since
    // the previous vertex.
    void vertex(const state::CurrentGroup& cur, unsigned written, std::uint32_t serial);
    void fetch(unsigned bit, const std::uint32_t* serials, std::size_t n, float* out) const override;

private:
    static constexpr int kSlots = 9;  // fog coordinate, units 1 … 7, normal
    static int slotOf(unsigned bit);
    static glm::vec4 valueOf(const state::CurrentGroup& g, int slot);
    state::CurrentGroup begin_;
    std::array<std::vector<glm::vec4>, kSlots> values_;
};

// What lighting reads of a context besides the vertices (validate's inputs), with the generations
// that let validate reuse what it derived.
kernels::ReferenceInputs lightingInputs(const state::Context& c);
// What the context's lighting state means for this draw (validate/draw_predicates.hpp).
validate::DrawPredicates drawPredicates(const state::Context& c);

// What a driver below glshim must match before a forwarded command or a draw. With a
// `rasterPosition` (the object coordinates x, y, z, w of a glRasterPos about to reach the driver)
// and lighting on, the colors are those the position is lit to (GL 2.1 §2.13).
backends::DriverSync driverSync(const state::Context& c, const float* rasterPosition = nullptr);
// The lighting state as the driver's fixed-function state holds it, for draws whose vertex stage
// is the program's (shaders read it).
backends::DriverLighting driverLighting(const state::Context& c);

class Pipeline {
public:
    static constexpr std::size_t kBatchVertices = 1024;

    // Where the lit primitives go (nullptr: nowhere), set by the context that owns both.
    void setBackend(backends::Backend* backend) { backend_ = backend; }

    // A sequence of vertices forming primitives of `mode` (glBegin … glEnd, or a draw call).
    // `extras`: the per-vertex attributes its source keeps for the driver (none: null).
    void begin(state::Context& c, GLenum mode, bool fromList = false,
               const backends::ExtraAttributes* extras = nullptr);
    // As begin, for vertices specified one by one (glBegin, a display list's glBegin … glEnd):
    // the pipeline keeps their extra attributes itself. `normals`: their normals too (the
    // driver generates texture coordinates from them).
    void beginImmediate(state::Context& c, GLenum mode, bool fromList, bool normals);
    // One vertex of the open sequence at `position`, with the current values of c (GL 2.1 §2.7).
    // Inline, for the immediate-mode entry points: geometry/pipeline_vertex.hpp.
    [[gnu::always_inline]] inline void vertex(state::Context& c, const glm::vec4& position);
    // Lights what is pending now, before a state change that must not reach those vertices
    // (glMaterial between Begin and End).
    void flushLighting(state::Context& c);
    void end(state::Context& c);
    bool active() const { return active_; }
    // After std::bad_alloc inside a sequence: what was pending is dropped and the pipeline is
    // idle, ready for the next begin.
    void abandon() {
        pending_.count = 0;
        immediate_ = false;
        active_ = false;
        reuseTag_ = 0;
    }

    // Vertices of the open sequence given in bulk (after any pending ones), lit in place.
    void submit(state::Context& c, const SoaView& vertices);
    // A whole sequence in one call: `vertices` in submission order (serial numbers from 0).
    void drawBatch(state::Context& c, GLenum mode, const SoaView& vertices,
                   const backends::ExtraAttributes* extras = nullptr);
    void drawBatch(state::Context& c, GLenum mode, const SoaBatch& vertices) {
        drawBatch(c, mode, SoaView::of(vertices));
    }
    // One part of an indexed sequence opened by begin: each vertex of `unique` is lit once, then
    // the primitives follow `indices` into it. The assembler carries a primitive across parts,
    // so a large draw goes in parts of bounded size (a vertex's serial number is its position
    // in its part's `unique`: parts are for draws without extra attributes).
    void pushIndexed(state::Context& c, const SoaView& unique, const std::uint32_t* indices, std::size_t count);
    // Indexed: each vertex of `unique` is lit once, then primitives follow `indices` into it
    // (a vertex's serial number is its position in `unique`).
    void drawIndexed(state::Context& c, GLenum mode, const SoaView& unique, const std::uint32_t* indices,
                     std::size_t count, bool fromList = false, const backends::ExtraAttributes* extras = nullptr);
    void drawIndexed(state::Context& c, GLenum mode, const SoaBatch& unique, const std::uint32_t* indices,
                     std::size_t count, bool fromList = false) {
        drawIndexed(c, mode, SoaView::of(unique), indices, count, fromList);
    }

    // A DrawArrays the backend may rasterize itself (backends::DirectDraw): the backend takes
    // direct draws, and its primitives from the program's own arrays are what assembly would give.
    bool drawsDirect(const state::Context& c, GLenum mode, std::size_t count) const;
    // Such a draw of `arrays.count` vertices from `arrays.first`. gather(first, m, xyz) gives the
    // columns of vertices [first, first + m) of the draw (counted from its first vertex); without
    // xyz, positions need only their w column. release() lets go of what gather read the
    // program's buffer objects through, before each part of the draw reaches the driver.
    using DirectGather = std::function<SoaView(std::size_t first, std::size_t m, bool xyz)>;
    using DirectRelease = std::function<void()>;
    void drawDirect(state::Context& c, const backends::DirectDraw& arrays, const DirectGather& gather,
                    const DirectRelease& release);

    // Display-list replay: between these calls the vertices submitted are those of the block
    // `tag`, replayed from current normal `normal` and color `color` (null: the block sets them
    // before its first vertex, so they are not inputs). Each lighting batch keeps
    // its lit colors; the next replay with the same lighting state, modelview, normal flags and
    // precision reuses them instead of lighting again (issue 6).
    void beginReuse(std::uint64_t tag, const glm::vec3* normal, const glm::vec4* color);
    void endReuse() { reuseTag_ = 0; }
    // Drops the lit colors kept for block `tag` (its list was deleted or redefined).
    void forgetLit(std::uint64_t tag) { litCache_.forget(tag); }
    std::size_t litCacheBytes() const { return litCache_.bytes(); }
    // How many times this context's lighting was derived (validate::LightingCache::derivations).
    std::uint64_t lightingDerivations() const { return prepared_.derivations(); }

    Stats stats;

private:
    backends::Backend* backend_ = nullptr;
    LitInputs reuseInputs(const state::Context& c, std::size_t n) const;
    bool reuseLit(const state::Context& c, const LitColorCache::Key& key, std::size_t n);
    void keepLit(const state::Context& c, const LitColorCache::Key& key, std::size_t n);
    void lightFresh(state::Context& c, const SoaView& in);
    void setLitColors(const state::Context& c, const std::array<Columns<4>, 4>& computed);
    void useLitColors(const std::array<Columns<4>, 4>& colors);

    // Lights vertices [0, in.count) into lit_, which refers to `in` and to out_ until the next call.
    void light(state::Context& c, const SoaView& in);
    // lit_ as one lit vertex shared by all of `in`, where the state makes them alike; false if not.
    bool lightOnce(state::Context& c, const SoaView& in);
    // Lights `in` in batches of kBatchVertices (or at once, threaded, if large) and hands them to
    // the assembler.
    void lightAndAssemble(state::Context& c, const SoaView& in);
    unsigned threads();
    AssemblyState assemblyState(const state::Context& c, GLenum mode, bool fromList) const;

    // The vertices of the open sequence not lit yet. Positions and normals have columns; another
    // attribute has one only once its current value was written after the batch's first vertex:
    // until then every pending vertex has the value sampled at the first one (immediate mode
    // sets most attributes once per primitive, if at all), and a vertex costs a few stores.
    struct Pending {
        // Columns: position x y z w, normal x y z, color, secondary color, texture coordinates.
        static constexpr int kPosition = 0, kNormal = 4, kColor = 7, kSecondaryColor = 11, kTexCoord = 15,
                             kColumns = 19;
        std::size_t count = 0;
        std::uint32_t serialBase = 0;  // the first pending vertex's number in the sequence
        unsigned perVertex = 0;  // VertexAttribBits that have columns
        VertexIn shared;         // the other attributes' values, common to the pending vertices
        std::vector<float> storage = std::vector<float>(kColumns * kBatchVertices);
        std::vector<std::uint8_t> edge = std::vector<std::uint8_t>(kBatchVertices);
        float* column(int k) { return storage.data() + static_cast<std::size_t>(k) * kBatchVertices; }
        const float* column(int k) const { return storage.data() + static_cast<std::size_t>(k) * kBatchVertices; }
        SoaView view() const;
    };
    // Pending::shared from the current values, at a batch's first vertex.
    void startPending(state::Context& c);
    // Columns for the attributes `bits`, filled with their shared values up to the count.
    void addColumns(unsigned bits);
    // flushLighting for a full batch, under the FP guard (an entry point may not hold it).
    void flushFull(state::Context& c);

    bool active_ = false;
    Pending pending_;
    ImmediateExtras extras_;
    bool immediate_ = false;             // vertices come one by one (extras_ records theirs)
    std::uint32_t sequenceFlushed_ = 0;  // vertices of the open sequence lit before the pending ones
    LitView lit_;
    std::vector<float> out_;      // SoA lit colors: 16 streams of the batch's length
    std::vector<float> scratch_;  // columns for a shared normal or color the evaluator reads per vertex
    std::vector<float> directColor_, directSecondary_;  // a direct draw's lit colors, 4 floats per vertex
    // Where lightFresh writes the front primary and secondary colors as packed RGBA instead of
    // out_ (a direct draw; null otherwise), and whether the last call did (lit_'s front colors
    // are then not in out_).
    float* packedFront_[2] = {nullptr, nullptr};
    bool litPacked_ = false;
    Assembler assembler_;
    std::uint64_t primitivesAtBegin_ = 0;
    kernels::PreparedLighting prepared_;  // derived lighting, reused while the inputs are unchanged
    unsigned threads_ = 0;
    std::uint64_t reuseTag_ = 0;  // 0: not replaying a block
    std::uint32_t reuseBatch_ = 0;
    glm::vec3 reuseNormal_{0.0f};
    glm::vec4 reuseColor_{0.0f};
    LitColorCache litCache_;  // bounded in all it holds (geometry/lit_cache.hpp)
};

}  // namespace glshim::geometry
