// Vertices as the geometry layer carries them: submitted attributes, lit colors (GL 2.1 §2.6–2.7, §2.14).
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

#include <glm/glm.hpp>

#include "state/vertex_attribs.hpp"

namespace glshim::geometry {

// The attribute bits (state/vertex_attribs.hpp), by their geometry names.
using state::VertexAttribBits;
using state::kAttrNormal;
using state::kAttrColor;
using state::kAttrSecondaryColor;
using state::kAttrTexCoord;
using state::kAttrEdgeFlag;
using state::kAllVertexAttribs;
using state::kAttrFogCoord;
using state::kAttrUnitTexCoord1;
using state::kExtraAttribs;
using state::unitTexCoordBit;

// The attributes a vertex takes when it is specified (GL 2.1 §2.7: current values are sampled).
struct VertexIn {
    glm::vec4 position{0, 0, 0, 1};
    glm::vec3 normal{0, 0, 1};
    glm::vec4 color{1, 1, 1, 1};
    glm::vec4 secondaryColor{0, 0, 0, 1};
    glm::vec4 texCoord{0, 0, 0, 1};
    bool edgeFlag = true;
};

// A vertex after lighting: both sides' colors; the face is chosen during assembly.
struct LitVertex {
    glm::vec4 position{0, 0, 0, 1};  // object space
    glm::vec4 frontPrimary{0}, frontSecondary{0}, backPrimary{0}, backSecondary{0};
    glm::vec4 texCoord{0, 0, 0, 1};
    bool edgeFlag = true;
    std::uint32_t serial = 0;  // its number in the primitive sequence (backends::ExtraAttributes)
};

// Structure-of-arrays storage of submitted vertices, lit in bulk.
struct SoaBatch {
    std::vector<float> px, py, pz, pw, nx, ny, nz, cr, cg, cb, ca, sr, sg, sb, sa, ts, tt, tr, tq;
    std::vector<std::uint8_t> edge;

    std::size_t size() const { return px.size(); }
    bool empty() const { return px.empty(); }
    void reserve(std::size_t n);
    void clear();
    void push(const VertexIn& v);
    VertexIn at(std::size_t i) const;
    bool operator==(const SoaBatch&) const = default;
};

// A recorded batch kept compactly (display-list blocks): only the attribute groups the
// recording set (`used`, kAttr* bits; the position always), in one allocation of float columns
// and one of edge flags. A group not kept reads as VertexIn's default and is never a lighting
// input: a replay takes that attribute from the current values.
class FrozenBatch {
public:
    FrozenBatch() = default;
    FrozenBatch(const SoaBatch& b, unsigned used) : FrozenBatch(b, used, 0, b.size()) {}
    // Vertices [first, first + n) of b. Throws std::bad_alloc.
    FrozenBatch(const SoaBatch& b, unsigned used, std::size_t first, std::size_t n);
    // n vertices of the groups `used`, to be given part by part with fill(). Throws std::bad_alloc.
    FrozenBatch(std::size_t n, unsigned used);
    // Vertices [0, part.size()) of `part` as vertices [at, at + part.size()).
    void fill(const SoaBatch& part, std::size_t at) { copy(part, 0, at, part.size()); }
    std::size_t size() const { return n_; }
    unsigned used() const { return used_; }
    VertexIn at(std::size_t i) const;
    const float* column(int c) const {
        const std::int32_t o = offset_[static_cast<std::size_t>(c)];
        return o < 0 ? nullptr : data_.data() + static_cast<std::size_t>(o) * n_;
    }
    // The columns by index: 0–3 position, 4–6 normal, 7–10 color, 11–14 secondary, 15–18 texture.
    static constexpr int kColumns = 19;
    std::size_t bytes() const { return data_.capacity() * sizeof(float) + edge_.capacity(); }
    const std::uint8_t* edge() const { return edge_.empty() ? nullptr : edge_.data(); }

private:
    void copy(const SoaBatch& b, std::size_t first, std::size_t at, std::size_t n);
    std::size_t n_ = 0;
    unsigned used_ = 0;
    std::vector<float> data_;
    std::vector<std::uint8_t> edge_;
    std::array<std::int32_t, kColumns> offset_{};  // in columns of n floats; -1: not kept
};

// A recorded sequence kept as FrozenBatch parts of kPart vertices (the last one shorter), so
// that recording holds at most one part in uncompacted form.
class FrozenParts {
public:
    static constexpr std::size_t kPart = 65536;
    void append(FrozenBatch b) {  // throws std::bad_alloc (then nothing changed)
        const std::size_t n = b.size();
        parts_.push_back(std::move(b));
        n_ += n;
    }
    std::size_t size() const { return n_; }
    VertexIn at(std::size_t i) const { return parts_[i / kPart].at(i % kPart); }
    const std::vector<FrozenBatch>& parts() const { return parts_; }

private:
    std::vector<FrozenBatch> parts_;
    std::size_t n_ = 0;
};

// N float columns of a vertex range, or (columns null) one value every vertex shares: an
// attribute with no enabled array takes the current value, so nothing is copied per vertex.
template <int N>
struct Columns {
    const float* col[N]{};
    glm::vec<N, float> value{};
    // Floats from one vertex's component to the next's. Only the evaluators' inputs may be
    // strided (a program's packed position, color or normal array read in place: 4 or 3).
    std::size_t stride = 1;
    bool shared() const { return col[0] == nullptr; }
    glm::vec<N, float> at(std::size_t i) const {
        if (shared()) return value;
        const std::size_t j = i * stride;
        if constexpr (N == 3)
            return {col[0][j], col[1][j], col[2][j]};
        else
            return {col[0][j], col[1][j], col[2][j], col[3][j]};
    }
    Columns offset(std::size_t first) const {
        Columns r = *this;
        if (!shared())
            for (int k = 0; k < N; ++k) r.col[k] += first * stride;
        return r;
    }
};

// Submitted vertices [0, count) as the pipeline reads them: columns of a SoaBatch (or of any
// caller's storage) without a copy.
struct SoaView {
    std::size_t count = 0;
    std::uint32_t serialBase = 0;  // the serial number of vertex 0 in its primitive sequence
    Columns<4> position, color, secondaryColor, texCoord;
    Columns<3> normal;
    const std::uint8_t* edge = nullptr;  // null: every vertex has edgeValue
    bool edgeValue = true;

    static SoaView of(const SoaBatch& b);
    // The kept groups as columns; the others as VertexIn's defaults, shared.
    static SoaView of(const FrozenBatch& b);
    SoaView range(std::size_t first, std::size_t n) const;
    VertexIn at(std::size_t i) const;
};

// Vertices src[idx[i]] for i < n as a view of their own, their columns copied into `scratch` (a
// shared value stays shared; serialBase 0). Throws std::bad_alloc.
SoaView gatherView(const SoaView& src, const std::uint32_t* idx, std::size_t n, SoaBatch& scratch);

// Vertices [0, n) of `a` as n packed 4-float vectors at `out` (a shared value is repeated).
void writeVec4s(float* out, const Columns<4>& a, std::size_t n);

// Lit vertices [0, count): columns of positions and carried attributes, and the four lit colors
// (streams of the evaluator's output, or shared values).
struct LitView {
    std::size_t count = 0;
    std::uint32_t serialBase = 0;  // as SoaView's
    Columns<4> position, texCoord, frontPrimary, frontSecondary, backPrimary, backSecondary;
    const std::uint8_t* edge = nullptr;
    bool edgeValue = true;

    LitVertex at(std::size_t i) const {
        return {position.at(i),      frontPrimary.at(i), frontSecondary.at(i), backPrimary.at(i),
                backSecondary.at(i), texCoord.at(i),     edge ? edge[i] != 0 : edgeValue,
                serialBase + static_cast<std::uint32_t>(i)};
    }
};

}  // namespace glshim::geometry
