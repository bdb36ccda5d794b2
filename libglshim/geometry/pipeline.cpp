// Geometry pipeline: batches of submitted vertices lit in bulk (GL 2.1 §2.14), then assembled (GL 2.1 §2.6.1, §2.14.7).
#include "geometry/pipeline.hpp"

#include <algorithm>
#include <chrono>
#include <cstring>
#include <iterator>

#if defined(__SSE__)
#include <xmmintrin.h>
#endif

#include "kernels/reference.hpp"
#include "kernels/simd.hpp"
#include "state/context.hpp"
#include "support/fp_env.hpp"

namespace glshim::geometry {

validate::DrawPredicates drawPredicates(const state::Context& c) {
    return validate::drawPredicates(c.lighting(), c.other.colorSumEnabled);
}

kernels::ReferenceInputs lightingInputs(const state::Context& c) {
    kernels::ReferenceInputs ri;
    ri.lighting = &c.lighting();
    ri.normalizeEnabled = c.transform.normalizeEnabled;
    ri.rescaleNormalEnabled = c.transform.rescaleNormalEnabled;
    ri.modelview = c.modelview.top();
    ri.currentColor = c.current.color;
    ri.currentSecondaryColor = c.current.secondaryColor;
    ri.lightingGeneration = c.lightingGeneration();
    ri.modelviewGeneration = c.modelview.generation();
    return ri;
}

namespace {

float clamp01(float v) { return v > 0.0f ? (v < 1.0f ? v : 1.0f) : 0.0f; }  // NaN → 0
glm::vec4 clamp01(const glm::vec4& v) { return {clamp01(v.x), clamp01(v.y), clamp01(v.z), clamp01(v.w)}; }

// clamp01 of n floats.
void clamp01Packed(const float* src, float* dst, std::size_t n) {
    std::size_t i = 0;
#if defined(__SSE__)
    // max(v, 0) gives its second operand for NaN and for −0, as clamp01 does; then min(·, 1).
    const __m128 zero = _mm_setzero_ps(), one = _mm_set1_ps(1.0f);
    for (; i + 4 <= n; i += 4) _mm_storeu_ps(dst + i, _mm_min_ps(_mm_max_ps(_mm_loadu_ps(src + i), zero), one));
#endif
    for (; i < n; ++i) dst[i] = clamp01(src[i]);
}

}  // namespace

int ImmediateExtras::slotOf(unsigned bit) {
    if (bit == kAttrFogCoord) return 0;
    if (bit == kAttrNormal) return kSlots - 1;
    for (int u = 1; u < kSlots - 1; ++u)
        if (bit == unitTexCoordBit(static_cast<unsigned>(u))) return u;
    return -1;
}

glm::vec4 ImmediateExtras::valueOf(const state::CurrentGroup& g, int slot) {
    if (slot == 0) return {g.fogCoord, 0.0f, 0.0f, 1.0f};
    if (slot == kSlots - 1) return {g.normal, 0.0f};
    return g.unitTexCoords[static_cast<std::size_t>(slot - 1)];
}

void ImmediateExtras::reset(const state::CurrentGroup& atBegin, bool normals) {
    begin_ = atBegin;
    mask = normals ? kAttrNormal : 0u;
    for (auto& v : values_) {
        // A long sequence's storage is given back (bounded by what one sequence of 64k vertices keeps).
        if (v.capacity() > (std::size_t{1} << 16)) std::vector<glm::vec4>().swap(v);
        v.clear();
    }
}

void ImmediateExtras::vertex(const state::CurrentGroup& cur, unsigned written, std::uint32_t serial) {
    if (const unsigned fresh = written & kExtraAttribs & ~mask) {
        // Vertices before its first write had the value at glBegin.
        for (unsigned bits = fresh; bits != 0; bits &= bits - 1) {
            const int slot = slotOf(bits & (~bits + 1u));
            values_[static_cast<std::size_t>(slot)].assign(serial, valueOf(begin_, slot));
        }
        mask |= fresh;
    }
    for (unsigned bits = mask; bits != 0; bits &= bits - 1) {
        const int slot = slotOf(bits & (~bits + 1u));
        std::vector<glm::vec4>& v = values_[static_cast<std::size_t>(slot)];
        v.resize(serial, valueOf(begin_, slot));  // no-op unless a vertex was skipped
        v.push_back(valueOf(cur, slot));
    }
}

void ImmediateExtras::fetch(unsigned bit, const std::uint32_t* serials, std::size_t n, float* out) const {
    const int slot = slotOf(bit);
    if (slot < 0) return;
    const std::vector<glm::vec4>& v = values_[static_cast<std::size_t>(slot)];
    const glm::vec4 fallback = valueOf(begin_, slot);
    for (std::size_t i = 0; i < n; ++i) {
        const glm::vec4 x = serials[i] < v.size() ? v[serials[i]] : fallback;
        for (int k = 0; k < 4; ++k) out[4 * i + static_cast<std::size_t>(k)] = x[k];
    }
}

AssemblyState Pipeline::assemblyState(const state::Context& c, GLenum mode, bool fromList) const {
    AssemblyState s;
    s.mode = mode;
    s.quadsAsInLists = fromList;
    const validate::DrawPredicates draw = drawPredicates(c);
    s.flat = draw.flat;
    if (s.flat && c.provokingVertexUsed && backend_ && backend_->driver()) {
        // Asked of the driver, which keeps the convention through lists and attribute stacks.
        GLint convention = 0, quads = 0;
        if (backend_->driver()->getIntegerv(GL_PROVOKING_VERTEX, &convention))
            s.provokingFirst = convention == GL_FIRST_VERTEX_CONVENTION;
        if (s.provokingFirst && backend_->driver()->getIntegerv(GL_QUADS_FOLLOW_PROVOKING_VERTEX_CONVENTION, &quads))
            s.quadsFirst = quads != 0;
    }
    s.twoSided = draw.twoSided;
    s.separateSpecular = draw.colorSum;
    s.frontFace = c.polygon.frontFace;
    s.modelview = c.modelview.top();
    s.projection = c.projection.top();
    s.viewport = c.viewport.viewport;
    return s;
}

// NOTE: the lighting state is compared through its object representation (bytes read, never
// written back): padding that differs after a glPopAttrib only costs one relighting.

void Pipeline::beginReuse(std::uint64_t tag, const glm::vec3* normal, const glm::vec4* color) {
    reuseTag_ = tag;
    reuseBatch_ = 0;
    reuseNormal_ = normal ? *normal : glm::vec3(0.0f);
    reuseColor_ = color ? *color : glm::vec4(0.0f);
}

LitInputs Pipeline::reuseInputs(const state::Context& c, std::size_t n) const {
    LitInputs in;
    in.modelview = c.modelview.top();
    in.normal = reuseNormal_;
    // The vertex color is a lighting input only under color material.
    in.color = c.lighting().colorMaterialEnabled ? reuseColor_ : glm::vec4(0.0f);
    in.normalize = c.transform.normalizeEnabled;
    in.rescale = c.transform.rescaleNormalEnabled;
    in.precision = kernels::precisionFromEnvironment();
    in.count = n;
    return in;
}

bool Pipeline::reuseLit(const state::Context& c, const LitColorCache::Key& key, std::size_t n) {
    const LitColorCache::Colors* kept = litCache_.find(key, c.lighting(), c.lightingGeneration(), reuseInputs(c, n));
    if (!kept) return false;
    useLitColors(*kept);
    return true;
}

void Pipeline::keepLit(const state::Context& c, const LitColorCache::Key& key, std::size_t n) {
    const LitColorCache::Colors colors = {lit_.frontPrimary, lit_.frontSecondary, lit_.backPrimary,
                                          lit_.backSecondary};
    // Not kept (larger than the budget, or out of memory): lit_ goes on referring to out_, and
    // the batch is lit again at the next replay.
    if (const LitColorCache::Colors* kept =
            litCache_.store(key, c.lighting(), c.lightingGeneration(), reuseInputs(c, n), colors, n))
        useLitColors(*kept);  // lit_ now refers to the kept copy, so the next batch may overwrite out_
}

void Pipeline::light(state::Context& c, const SoaView& in) {
    if (reuseTag_ == 0 || !drawPredicates(c).lit) return lightFresh(c, in);
    const LitColorCache::Key key{reuseTag_, reuseBatch_++};
    if (reuseLit(c, key, in.count)) {
        lit_.count = in.count;
        lit_.serialBase = in.serialBase;
        lit_.position = in.position;
        lit_.texCoord = in.texCoord;
        lit_.edge = in.edge;
        lit_.edgeValue = in.edgeValue;
        return;
    }
    lightFresh(c, in);
    keepLit(c, key, in.count);
}

void Pipeline::lightFresh(state::Context& c, const SoaView& in) {
    const std::size_t n = in.count;
    litPacked_ = false;
    lit_ = LitView{};
    lit_.count = n;
    lit_.serialBase = in.serialBase;
    lit_.position = in.position;
    lit_.texCoord = in.texCoord;
    lit_.edge = in.edge;
    lit_.edgeValue = in.edgeValue;
    if (out_.size() < 16 * n) out_.resize(16 * n);  // grows only: no refill per batch
    auto stream = [&](std::size_t k) { return out_.data() + k * n; };
    auto streams = [&](std::size_t base) {
        Columns<4> r;
        for (std::size_t k = 0; k < 4; ++k) r.col[k] = stream(base + k);
        return r;
    };
    if (!drawPredicates(c).lit) {
        // Lighting off: no lighting work, the vertex colors clamped (GL 2.1 §2.14.6).
        auto clamped = [&](const Columns<4>& src, std::size_t base) {
            Columns<4> r;
            if (src.shared()) {
                r.value = clamp01(src.value);
                return r;
            }
            r = streams(base);
            for (std::size_t k = 0; k < 4; ++k)
                for (std::size_t i = 0; i < n; ++i) stream(base + k)[i] = clamp01(src.col[k][i * src.stride]);
            return r;
        };
        const Columns<4>& col = in.color;
        if (packedFront_[0] && col.stride == 4 && !col.shared()) {
            // A direct draw from the program's RGBA array (read in place, so the four columns are
            // one packed array): the clamped colors go straight into the driver's.
            clamp01Packed(col.col[0], packedFront_[0], 4 * n);
            litPacked_ = true;
        } else {
            lit_.frontPrimary = lit_.backPrimary = clamped(in.color, 0);
        }
        lit_.frontSecondary = lit_.backSecondary = clamped(in.secondaryColor, 4);
        return;
    }
    const kernels::ReferenceInputs ri = lightingInputs(c);
    const bool simd = prepared_.prepare(ri, true, kernels::precisionFromEnvironment());
    if (simd && n > 1 && lightOnce(c, in)) return;
    // The evaluators read a normal and (with color material) a color per vertex: a shared value
    // is spread into columns for them; the SIMD kernel reads no color without color material.
    const bool needColor =
        !simd || prepared_.key().colorMaterial[0] != 0 || prepared_.key().colorMaterial[1] != 0;
    if (scratch_.size() < 7 * n) scratch_.resize(7 * n);
    auto column = [&](const float* col, float value, int slot) -> const float* {
        if (col) return col;
        float* dst = scratch_.data() + static_cast<std::size_t>(slot) * n;
        std::fill_n(dst, n, value);
        return dst;
    };
    kernels::VertexBatch b;
    b.count = n;
    for (std::size_t k = 0; k < 4; ++k) b.position[k] = {in.position.col[k], in.position.stride};
    for (int k = 0; k < 3; ++k)
        b.normal[k] = in.normal.shared() ? kernels::FloatStream{column(nullptr, in.normal.value[k], k), 1}
                                         : kernels::FloatStream{in.normal.col[k], in.normal.stride};
    for (int k = 0; k < 4; ++k)
        b.color[k] = !needColor          ? kernels::FloatStream{nullptr, 1}
                     : in.color.shared() ? kernels::FloatStream{column(nullptr, in.color.value[k], 3 + k), 1}
                                         : kernels::FloatStream{in.color.col[k], in.color.stride};
    b.hasColor = true;
    // Only the colors assembly can use are computed: the back colors when two-sided, the
    // secondary when separate specular; the others are copies or the constant (0,0,0,1).
    const validate::DrawPredicates draw = drawPredicates(c);
    const bool twoSided = draw.twoSided;
    const bool separate = draw.litSecondary;
    kernels::LitColors lc;
    for (std::size_t k = 0; k < 4; ++k) {
        lc.frontPrimary[k] = {stream(0 + k), 1};
        lc.frontSecondary[k] = {separate ? stream(4 + k) : nullptr, 1};
        lc.backPrimary[k] = {twoSided ? stream(8 + k) : nullptr, 1};
        lc.backSecondary[k] = {twoSided && separate ? stream(12 + k) : nullptr, 1};
        // A direct draw's front colors go straight into its packed RGBA arrays.
        if (packedFront_[0]) lc.frontPrimary[k] = {packedFront_[0] + k, 4};
        if (packedFront_[1] && separate) lc.frontSecondary[k] = {packedFront_[1] + k, 4};
    }
    litPacked_ = packedFront_[0] != nullptr;
    const auto t0 = std::chrono::steady_clock::now();
    // The SIMD kernel for every state it supports (derived once and cached across batches),
    // the scalar reference otherwise (architecture: kernels/).
    if (simd) {
        prepared_.light(b, lc, n >= kernels::kParallelVertices ? threads() : 1);
        stats.kernelKeys.insert(prepared_.keyHash());
    } else {
        kernels::lightReference(ri, b, lc);
        stats.kernelKeys.insert(0);
    }
    stats.lightingSeconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    stats.verticesLit += n;
    stats.lightingBatches += 1;
    setLitColors(c, {streams(0), streams(4), streams(8), streams(12)});
}

// lit_'s four colors from the evaluator's front/back primary/secondary (in that order): only
// those assembly can use; one-sided, the back ones are the front ones; single color, the
// secondary is the constant (0,0,0,1).
void Pipeline::setLitColors(const state::Context& c, const std::array<Columns<4>, 4>& computed) {
    const validate::DrawPredicates draw = drawPredicates(c);
    const bool twoSided = draw.twoSided;
    const bool separate = draw.litSecondary;
    Columns<4> noSecondary;
    noSecondary.value = {0.0f, 0.0f, 0.0f, 1.0f};
    lit_.frontPrimary = computed[0];
    lit_.frontSecondary = separate ? computed[1] : noSecondary;
    lit_.backPrimary = twoSided ? computed[2] : lit_.frontPrimary;
    lit_.backSecondary = twoSided ? (separate ? computed[3] : noSecondary) : lit_.frontSecondary;
}

void Pipeline::useLitColors(const std::array<Columns<4>, 4>& colors) {
    lit_.frontPrimary = colors[0];
    lit_.frontSecondary = colors[1];
    lit_.backPrimary = colors[2];
    lit_.backSecondary = colors[3];
}

// A constant normal (no normal array) with lights that ignore the vertex position (directional,
// infinite viewer, affine modelview: eye w = object w) and no per-vertex color gives every vertex
// the same colors, unless its w is 0 (the unlit result, spec notes §10): one vertex is lit for the
// batch.
bool Pipeline::lightOnce(state::Context& c, const SoaView& in) {
    const validate::LightingKey& key = prepared_.key();
    if (!in.normal.shared() || key.needEyePosition || !key.affineModelview) return false;
    if ((key.colorMaterial[0] != 0 || key.colorMaterial[1] != 0) && !in.color.shared()) return false;
    if (const float* w = in.position.col[3])
        for (std::size_t i = 0; i < in.count; ++i)
            if (w[i * in.position.stride] == 0.0f) return false;
    const float position[4] = {0.0f, 0.0f, 0.0f, 1.0f};
    const float normal[3] = {in.normal.value.x, in.normal.value.y, in.normal.value.z};
    const float color[4] = {in.color.value.x, in.color.value.y, in.color.value.z, in.color.value.w};
    float out[16];
    kernels::VertexBatch b;
    b.count = 1;
    for (std::size_t k = 0; k < 4; ++k) b.position[k] = {&position[k], 1};
    for (std::size_t k = 0; k < 3; ++k) b.normal[k] = {&normal[k], 1};
    for (std::size_t k = 0; k < 4; ++k) b.color[k] = {&color[k], 1};
    b.hasColor = true;
    kernels::LitColors lc;
    for (std::size_t k = 0; k < 4; ++k) {
        lc.frontPrimary[k] = {&out[k], 1};
        lc.frontSecondary[k] = {&out[4 + k], 1};
        lc.backPrimary[k] = {&out[8 + k], 1};
        lc.backSecondary[k] = {&out[12 + k], 1};
    }
    const auto t0 = std::chrono::steady_clock::now();
    prepared_.light(b, lc, 1);
    stats.kernelKeys.insert(prepared_.keyHash());
    stats.lightingSeconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    stats.verticesLit += 1;
    stats.lightingBatches += 1;
    auto shared = [&](std::size_t base) {
        Columns<4> r;
        r.value = {out[base], out[base + 1], out[base + 2], out[base + 3]};
        return r;
    };
    setLitColors(c, {shared(0), shared(4), shared(8), shared(12)});
    return true;
}

void Pipeline::lightAndAssemble(state::Context& c, const SoaView& in) {
    // Large draws are lit in parts of kParallelPart vertices, each split across the thread pool
    // (GLSHIM_THREADS; identical results), then assembled: the scratch a part needs is bounded
    // (16 MiB of lit colors), whatever the draw's size.
    if (in.count >= kernels::kParallelVertices && threads() > 1) {
        constexpr std::size_t kParallelPart = std::size_t{1} << 18;
        for (std::size_t first = 0; first < in.count; first += kParallelPart) {
            light(c, in.range(first, std::min(kParallelPart, in.count - first)));
            assembler_.push(lit_);
        }
        return;
    }
    // Otherwise in batches, so the evaluator's output stays in cache until assembly reads it.
    for (std::size_t first = 0; first < in.count; first += kBatchVertices) {
        light(c, in.range(first, std::min(kBatchVertices, in.count - first)));
        assembler_.push(lit_);
    }
}

unsigned Pipeline::threads() {
    if (threads_ == 0) threads_ = kernels::threadsFromEnvironment();
    return threads_;
}

void Pipeline::beginImmediate(state::Context& c, GLenum mode, bool fromList, bool normals) {
    extras_.reset(c.current, normals);
    begin(c, mode, fromList, &extras_);
    immediate_ = true;
}

void Pipeline::begin(state::Context& c, GLenum mode, bool fromList, const backends::ExtraAttributes* extras) {
    active_ = true;
    immediate_ = false;
    sequenceFlushed_ = 0;
    if (backend_ && backend_->driver()) backend_->sync(driverSync(c));
    pending_.count = 0;
    AssemblyState a = assemblyState(c, mode, fromList);
    a.extras = extras;
    assembler_.begin(a, backend_);
    primitivesAtBegin_ = assembler_.primitivesEmitted();
    stats.draws += 1;
}

void Pipeline::startPending(state::Context& c) {
    Pending& b = pending_;
    b.serialBase = sequenceFlushed_;
    const state::CurrentGroup& cur = c.current;
    // NOTE: the normal is stored per vertex even when it does not change: a shared normal would
    // let Pipeline::lightOnce light the batch once, which immediate mode never did (its
    // vertices_lit counts every vertex, as GLSHIM_STATS and the tests expect).
    b.perVertex = kAttrNormal;
    b.shared.normal = cur.normal;
    b.shared.color = cur.color;
    b.shared.secondaryColor = cur.secondaryColor;
    b.shared.texCoord = cur.texCoord;
    b.shared.edgeFlag = cur.edgeFlag;
    c.currentWritten = 0;
}

void Pipeline::addColumns(unsigned bits) {
    Pending& b = pending_;
    const std::size_t n = b.count;
    auto fill = [&](int base, int components, const float* value) {
        for (int k = 0; k < components; ++k) std::fill_n(b.column(base + k), n, value[k]);
    };
    if (bits & kAttrNormal) fill(Pending::kNormal, 3, &b.shared.normal[0]);
    if (bits & kAttrColor) fill(Pending::kColor, 4, &b.shared.color[0]);
    if (bits & kAttrSecondaryColor) fill(Pending::kSecondaryColor, 4, &b.shared.secondaryColor[0]);
    if (bits & kAttrTexCoord) fill(Pending::kTexCoord, 4, &b.shared.texCoord[0]);
    if (bits & kAttrEdgeFlag) std::fill_n(b.edge.data(), n, b.shared.edgeFlag ? 1 : 0);
    b.perVertex |= bits;
}

SoaView Pipeline::Pending::view() const {
    SoaView v;
    v.count = count;
    v.serialBase = serialBase;
    auto columns = [&](auto& dst, int base, unsigned bit, const auto& value) {
        if (bit && !(perVertex & bit)) {
            dst.value = value;
            return;
        }
        for (std::size_t k = 0; k < std::size(dst.col); ++k) dst.col[k] = column(base + static_cast<int>(k));
    };
    columns(v.position, kPosition, 0u, glm::vec4(0.0f));
    columns(v.normal, kNormal, kAttrNormal, shared.normal);
    columns(v.color, kColor, kAttrColor, shared.color);
    columns(v.secondaryColor, kSecondaryColor, kAttrSecondaryColor, shared.secondaryColor);
    columns(v.texCoord, kTexCoord, kAttrTexCoord, shared.texCoord);
    if (perVertex & kAttrEdgeFlag) {
        v.edge = edge.data();
    } else {
        v.edge = nullptr;
        v.edgeValue = shared.edgeFlag;
    }
    return v;
}

void Pipeline::flushFull(state::Context& c) {
    const support::NonStopFloatingPoint nonStop;  // no FP trap inside glshim (support/fp_env.hpp)
    flushLighting(c);
}

void Pipeline::flushLighting(state::Context& c) {
    if (pending_.count == 0) return;
    // Lit or lost to std::bad_alloc, the batch is done: the next vertex starts a new one (a full
    // batch left pending would be written past its end).
    struct Done {
        Pipeline& p;
        ~Done() {
            p.sequenceFlushed_ += static_cast<std::uint32_t>(p.pending_.count);
            p.pending_.count = 0;
        }
    } done{*this};
    light(c, pending_.view());
    assembler_.push(lit_);
}

void Pipeline::end(state::Context& c) {
    flushLighting(c);
    assembler_.end();
    immediate_ = false;
    stats.primitives += assembler_.primitivesEmitted() - primitivesAtBegin_;
    active_ = false;
}

void Pipeline::submit(state::Context& c, const SoaView& vertices) {
    flushLighting(c);  // vertices given one by one before these come first
    lightAndAssemble(c, vertices);
    stats.verticesSubmitted += vertices.count;
}

void Pipeline::drawBatch(state::Context& c, GLenum mode, const SoaView& vertices,
                         const backends::ExtraAttributes* extras) {
    begin(c, mode, false, extras);
    submit(c, vertices);
    end(c);
}

namespace {

// Whether every input of v that glshim reads is a program's array read in place (strided) or a
// single value: gathering more vertices of it then copies nothing.
bool readsInPlace(const SoaView& v) {
    auto inPlace = [](const auto& cols) {
        return cols.stride > 1 || std::all_of(std::begin(cols.col), std::end(cols.col), [](const float* p) { return p == nullptr; });
    };
    return inPlace(v.position) && inPlace(v.normal) && inPlace(v.color) && inPlace(v.secondaryColor) && inPlace(v.texCoord) &&
           v.edge == nullptr;
}

// Direct draws of one mode in chunks of this many vertices; 0: the whole draw at once.
std::size_t directChunk(GLenum mode) {
    switch (mode) {
        case GL_POINTS:
        case GL_LINES:
        case GL_QUADS: return kernels::kParallelVertices;  // a multiple of 2 and of 4
        case GL_TRIANGLES: return kernels::kParallelVertices - 1;  // a multiple of 3
        default: return 0;  // strips, loops, fans and polygons are one sequence
    }
}

// Modes whose vertices' edge flags mark boundary edges (GL 2.1 §2.6.2); strips and fans ignore
// them.
bool usesEdgeFlags(GLenum mode) { return mode == GL_TRIANGLES || mode == GL_QUADS || mode == GL_POLYGON; }

// A draw of a mode that cannot be cut takes one color buffer for all of it: up to this many vertices (64 MiB).
constexpr std::size_t kDirectWholeVertices = std::size_t{1} << 22;

// The primitives assembly counts for n vertices of `mode` (Assembler: one per point, line or triangle).
std::uint64_t primitivesOf(GLenum mode, std::uint64_t n) {
    switch (mode) {
        case GL_POINTS: return n;
        case GL_LINES: return n / 2;
        case GL_LINE_STRIP: return n >= 2 ? n - 1 : 0;
        case GL_LINE_LOOP: return n >= 2 ? n : 0;
        case GL_TRIANGLES: return n / 3;
        case GL_TRIANGLE_STRIP:
        case GL_TRIANGLE_FAN:
        case GL_POLYGON: return n >= 3 ? n - 2 : 0;
        case GL_QUADS: return 2 * (n / 4);
        case GL_QUAD_STRIP: return n >= 4 ? 2 * ((n - 2) / 2) : 0;
        default: return 0;
    }
}

}  // namespace

bool Pipeline::drawsDirect(const state::Context& c, GLenum mode, std::size_t count) const {
    if (active_ || reuseTag_ != 0 || !backend_ || !backend_->drawsDirect()) return false;
    if (directChunk(mode) == 0 && count > kDirectWholeVertices) return false;
    // A point is its own provoking vertex and takes its front colors (GL 2.1 §2.14.1); lines take
    // the front colors too. Triangles keep per-vertex colors only when smooth and one-sided.
    const validate::DrawPredicates draw = drawPredicates(c);
    const bool smooth = !draw.flat;
    switch (mode) {
        case GL_POINTS: return true;
        case GL_LINES:
        case GL_LINE_STRIP:
        case GL_LINE_LOOP: return smooth;
        // NOTE: Mesa outlines a quad strip under GL_LINE polygon mode unlike its assembly as
        // separate quads (DirectDraw.EveryModeDrawsWhatAssemblyDraws): glshim assembles them.
        case GL_QUAD_STRIP: return false;
        default: return smooth && !draw.twoSided;
    }
}

void Pipeline::drawDirect(state::Context& c, const backends::DirectDraw& arrays, const DirectGather& gather,
                          const DirectRelease& release) {
    backends::Backend* backend = backend_;
    backend->sync(driverSync(c));
    stats.draws += 1;
    backends::DirectDraw d = arrays;
    // NOTE: Mesa applies edge flags to strips and fans under GL_LINE polygon mode; the spec does
    // not (GL 2.1 §2.6.2): every edge of theirs is a boundary edge.
    d.ignoreEdgeFlags = !usesEdgeFlags(d.mode);
    const validate::DrawPredicates draw = drawPredicates(c);
    d.separateSpecular = draw.colorSum;
    d.modelview = c.modelview.top();
    d.projection = c.projection.top();
    const std::size_t n = arrays.count;
    const std::size_t chunk = directChunk(arrays.mode) != 0 ? directChunk(arrays.mode) : n;
    // The driver reads the positions itself: glshim's columns hold only what lighting reads. The
    // SIMD kernels read x, y and z only for positional lights, a local viewer or a projective
    // modelview; unlit colors read none.
    bool xyz = false;
    if (draw.lit) {
        xyz = !prepared_.prepare(lightingInputs(c), true, kernels::precisionFromEnvironment()) || prepared_.key().needEyePosition ||
              !prepared_.key().affineModelview;
    }
    const bool parallel = threads() > 1;
    // The evaluators write lit secondary colors only under separate specular.
    const bool separate = draw.litSecondary;
    for (std::size_t done = 0; done < n;) {
        const std::size_t m = std::min(chunk, n - done);
        if (directColor_.size() < 4 * m) directColor_.resize(4 * m);
        if (separate && directSecondary_.size() < 4 * m) directSecondary_.resize(4 * m);
        // The secondary colors go as one value while every batch has the same shared one.
        bool secondaryShared = true;
        glm::vec4 secondaryValue{0, 0, 0, 1};
        // Lights vertices [first, first + len) of the chunk into the packed color arrays: the
        // evaluators write them there themselves (litPacked_), or they are copied from lit_.
        auto lightInto = [&](const SoaView& in, std::size_t first) {
            {
                // Reset however light() ends (it may throw bad_alloc): later batches are not direct.
                struct Targets {
                    float** p;
                    ~Targets() { p[0] = p[1] = nullptr; }
                } targets{packedFront_};
                packedFront_[0] = directColor_.data() + 4 * first;
                packedFront_[1] = separate ? directSecondary_.data() + 4 * first : nullptr;
                light(c, in);
            }
            const std::size_t len = lit_.count;
            if (!litPacked_) writeVec4s(directColor_.data() + 4 * first, lit_.frontPrimary, len);
            const bool secondaryWritten = litPacked_ && separate;
            const Columns<4>& sec = lit_.frontSecondary;
            if (!secondaryWritten && secondaryShared && sec.shared() && (first == 0 || sec.value == secondaryValue)) {
                secondaryValue = sec.value;
                return;
            }
            if (directSecondary_.size() < 4 * m) directSecondary_.resize(4 * m);
            if (secondaryShared) {
                Columns<4> earlier;
                earlier.value = secondaryValue;
                writeVec4s(directSecondary_.data(), earlier, first);
                secondaryShared = false;
            }
            if (!secondaryWritten) writeVec4s(directSecondary_.data() + 4 * first, sec, len);
        };
        if (m >= kernels::kParallelVertices && parallel) {
            lightInto(gather(done, m, xyz), 0);  // at once, split across the thread pool
        } else {
            // Gathered batch by batch, so that copied columns stay in the first-level cache; a
            // chunk whose inputs are all the program's packed arrays read in place (or single
            // values) copies nothing, and is lit in one call without the per-batch costs.
            const std::size_t head = std::min(kBatchVertices, m);
            const SoaView probe = gather(done, head, xyz);
            if (head < m && readsInPlace(probe)) {
                lightInto(gather(done, m, xyz), 0);
            } else {
                lightInto(probe, 0);
                for (std::size_t first = head; first < m; first += kBatchVertices)
                    lightInto(gather(done + first, std::min(kBatchVertices, m - first), xyz), first);
            }
        }
        backends::DirectDraw part = d;
        part.first = d.first + done;
        part.count = m;
        part.color = directColor_.data();
        part.secondaryColor = secondaryShared ? nullptr : directSecondary_.data();
        part.sharedSecondary = secondaryValue;
        release();  // the driver may not draw from a buffer glshim has mapped (GL 2.1 §2.9)
        backend->drawDirect(part);
        done += m;
    }
    stats.verticesSubmitted += n;
    stats.primitives += primitivesOf(arrays.mode, n);
}

void Pipeline::drawIndexed(state::Context& c, GLenum mode, const SoaView& unique, const std::uint32_t* indices,
                           std::size_t count, bool fromList, const backends::ExtraAttributes* extras) {
    light(c, unique);  // each referenced vertex once; lit_ stays valid through begin()
    begin(c, mode, fromList, extras);
    assembler_.push(lit_, indices, count);
    stats.verticesSubmitted += count;
    end(c);
}

void Pipeline::pushIndexed(state::Context& c, const SoaView& unique, const std::uint32_t* indices,
                           std::size_t count) {
    light(c, unique);
    assembler_.push(lit_, indices, count);
    stats.verticesSubmitted += count;
}

backends::DriverSync driverSync(const state::Context& c, const float* rasterPosition) {
    backends::DriverSync s;
    s.modelview = c.modelview.top();
    s.projection = c.projection.top();
    for (std::size_t u = 0; u < s.textures.size(); ++u) s.textures[u] = c.textures[u].top();
    s.modelviewGeneration = c.modelview.generation();
    s.projectionGeneration = c.projection.generation();
    for (std::size_t u = 0; u < s.textures.size(); ++u) s.textureGenerations[u] = c.textures[u].generation();
    s.lightingGeneration = c.lightingGeneration();
    s.activeTexture = GL_TEXTURE0 + c.activeTexture;
    s.viewport = c.viewport.viewport;
    s.depthRange = c.viewport.depthRange;
    s.frontFace = c.polygon.frontFace;
    s.shadeModel = c.lighting().shadeModel;
    s.normalize = c.transform.normalizeEnabled;
    s.rescaleNormal = c.transform.rescaleNormalEnabled;
    s.colorSum = c.other.colorSumEnabled;
    s.color = c.current.color;
    s.secondaryColor = c.current.secondaryColor;
    s.normal = c.current.normal;
    for (std::size_t u = 0; u < s.texCoords.size(); ++u) s.texCoords[u] = c.current.texCoordOf(static_cast<GLuint>(u));
    s.fogCoord = c.current.fogCoord;
    s.edgeFlag = c.current.edgeFlag;
    if (rasterPosition && drawPredicates(c).lit) {
        // NOTE: the raster position is lit like a vertex (GL 2.1 §2.13): at its own eye-space
        // position (modelview × the object coordinates of glRasterPos), with the current normal
        // and color; the raster color is the front color, never the back one. The driver, its
        // lighting off, takes these as its current colors for the position it transforms and clips.
        const kernels::ReferenceInputs ri = lightingInputs(c);
        const float* pos = rasterPosition;
        const float* n = &c.current.normal[0];
        float pri[4], sec[4];
        kernels::lightReference(ri, kernels::VertexBatch::packed(1, pos, n, nullptr),
                                kernels::LitColors::packed(pri, sec, nullptr, nullptr));
        s.color = {pri[0], pri[1], pri[2], pri[3]};
        s.secondaryColor = {sec[0], sec[1], sec[2], sec[3]};
    }
    return s;
}

backends::DriverLighting driverLighting(const state::Context& c) {
    backends::DriverLighting d;
    const state::LightingGroup& g = c.lighting();
    for (std::size_t i = 0; i < d.lights.size(); ++i) {
        const state::Light& L = g.lights[i];
        backends::DriverLight& o = d.lights[i];
        o.ambient = L.ambient;
        o.diffuse = L.diffuse;
        o.specular = L.specular;
        o.position = L.position;
        o.spotDirection = L.spotDirection;
        o.spotExponent = L.spotExponent;
        o.spotCutoff = L.spotCutoff;
        o.constant = L.constantAttenuation;
        o.linear = L.linearAttenuation;
        o.quadratic = L.quadraticAttenuation;
        d.lightEnabled[i] = g.lightEnabled[i];
    }
    for (std::size_t f = 0; f < 2; ++f) {
        const state::Material& m = g.material[f];
        d.material[f] = {m.ambient, m.diffuse, m.specular, m.emission, m.shininess};
    }
    d.modelAmbient = g.modelAmbient;
    d.localViewer = g.localViewer;
    d.twoSide = g.twoSide;
    d.colorControl = g.colorControl;
    return d;
}

}  // namespace glshim::geometry
