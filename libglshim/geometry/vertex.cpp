// SoA vertex storage of the geometry layer (architecture: batches, not vertices).
#include "geometry/vertex.hpp"

#include <algorithm>

#if defined(__SSE__)
#include <xmmintrin.h>
#endif

namespace glshim::geometry {

void writeVec4s(float* out, const Columns<4>& a, std::size_t n) {
    if (a.shared()) {
        for (std::size_t i = 0; i < n; ++i) std::copy_n(&a.value[0], 4, out + 4 * i);
        return;
    }
    const float *x = a.col[0], *y = a.col[1], *z = a.col[2], *w = a.col[3];
    std::size_t i = 0;
#if defined(__SSE__)
    // Four vertices at a time: a 4×4 transpose of the columns into XYZW / RGBA vectors.
    for (; i + 4 <= n; i += 4) {
        __m128 r0 = _mm_loadu_ps(x + i), r1 = _mm_loadu_ps(y + i);
        __m128 r2 = _mm_loadu_ps(z + i), r3 = _mm_loadu_ps(w + i);
        _MM_TRANSPOSE4_PS(r0, r1, r2, r3);
        float* o = out + 4 * i;
        _mm_storeu_ps(o, r0);
        _mm_storeu_ps(o + 4, r1);
        _mm_storeu_ps(o + 8, r2);
        _mm_storeu_ps(o + 12, r3);
    }
#endif
    for (; i < n; ++i) {
        out[4 * i] = x[i];
        out[4 * i + 1] = y[i];
        out[4 * i + 2] = z[i];
        out[4 * i + 3] = w[i];
    }
}

void SoaBatch::reserve(std::size_t n) {
    for (auto* v : {&px, &py, &pz, &pw, &nx, &ny, &nz, &cr, &cg, &cb, &ca, &sr, &sg, &sb, &sa, &ts, &tt, &tr, &tq})
        v->reserve(n);
    edge.reserve(n);
}

void SoaBatch::clear() {
    for (auto* v : {&px, &py, &pz, &pw, &nx, &ny, &nz, &cr, &cg, &cb, &ca, &sr, &sg, &sb, &sa, &ts, &tt, &tr, &tq})
        v->clear();
    edge.clear();
}

void SoaBatch::push(const VertexIn& v) {
    // Every column grows first (std::bad_alloc leaves the batch as it was, with room in some
    // columns at most), then none allocates.
    bool full = edge.size() == edge.capacity();
    for (const auto* c : {&px, &py, &pz, &pw, &nx, &ny, &nz, &cr, &cg, &cb, &ca, &sr, &sg, &sb, &sa, &ts, &tt, &tr, &tq})
        full = full || c->size() == c->capacity();
    if (full) reserve(px.size() < 16 ? 16 : 2 * px.size());
    px.push_back(v.position.x); py.push_back(v.position.y); pz.push_back(v.position.z); pw.push_back(v.position.w);
    nx.push_back(v.normal.x); ny.push_back(v.normal.y); nz.push_back(v.normal.z);
    cr.push_back(v.color.r); cg.push_back(v.color.g); cb.push_back(v.color.b); ca.push_back(v.color.a);
    sr.push_back(v.secondaryColor.r); sg.push_back(v.secondaryColor.g); sb.push_back(v.secondaryColor.b);
    sa.push_back(v.secondaryColor.a);
    ts.push_back(v.texCoord.s); tt.push_back(v.texCoord.t); tr.push_back(v.texCoord.p); tq.push_back(v.texCoord.q);
    edge.push_back(v.edgeFlag ? 1 : 0);
}

VertexIn SoaBatch::at(std::size_t i) const {
    VertexIn v;
    v.position = {px[i], py[i], pz[i], pw[i]};
    v.normal = {nx[i], ny[i], nz[i]};
    v.color = {cr[i], cg[i], cb[i], ca[i]};
    v.secondaryColor = {sr[i], sg[i], sb[i], sa[i]};
    v.texCoord = {ts[i], tt[i], tr[i], tq[i]};
    v.edgeFlag = edge[i] != 0;
    return v;
}

SoaView SoaView::of(const SoaBatch& b) {
    SoaView v;
    v.count = b.size();
    const std::vector<float>* cols[] = {&b.px, &b.py, &b.pz, &b.pw, &b.cr, &b.cg, &b.cb, &b.ca, &b.sr,
                                        &b.sg, &b.sb, &b.sa, &b.ts, &b.tt, &b.tr, &b.tq};
    Columns<4>* dst[] = {&v.position, &v.color, &v.secondaryColor, &v.texCoord};
    for (int a = 0; a < 4; ++a)
        for (int k = 0; k < 4; ++k) dst[a]->col[k] = cols[a * 4 + k]->data();
    v.normal.col[0] = b.nx.data();
    v.normal.col[1] = b.ny.data();
    v.normal.col[2] = b.nz.data();
    v.edge = b.edge.data();
    if (v.count == 0) v = SoaView{};  // empty vectors may have null data: nothing to point at
    return v;
}

namespace {
// The kAttr* group of each FrozenBatch column (0: the position).
constexpr unsigned frozenGroup(int c) {
    return c < 4 ? 0u : c < 7 ? kAttrNormal : c < 11 ? kAttrColor : c < 15 ? kAttrSecondaryColor : kAttrTexCoord;
}
const std::vector<float>& soaColumn(const SoaBatch& b, int c) {
    const std::vector<float>* cols[FrozenBatch::kColumns] = {&b.px, &b.py, &b.pz, &b.pw, &b.nx, &b.ny, &b.nz,
                                                             &b.cr, &b.cg, &b.cb, &b.ca, &b.sr, &b.sg, &b.sb,
                                                             &b.sa, &b.ts, &b.tt, &b.tr, &b.tq};
    return *cols[c];
}
}  // namespace

FrozenBatch::FrozenBatch(std::size_t n, unsigned used) : n_(n), used_(used & kAllVertexAttribs) {
    int kept = 0;
    for (int c = 0; c < kColumns; ++c) {
        const unsigned g = frozenGroup(c);
        offset_[static_cast<std::size_t>(c)] = (g == 0 || (used_ & g)) ? kept++ : -1;
    }
    data_.resize(static_cast<std::size_t>(kept) * n_);
    if (used_ & kAttrEdgeFlag) edge_.resize(n_);
}

FrozenBatch::FrozenBatch(const SoaBatch& b, unsigned used, std::size_t first, std::size_t n) : FrozenBatch(n, used) {
    copy(b, first, 0, n);
}

void FrozenBatch::copy(const SoaBatch& b, std::size_t first, std::size_t at, std::size_t n) {
    if (n == 0) return;
    for (int c = 0; c < kColumns; ++c)
        if (const std::int32_t o = offset_[static_cast<std::size_t>(c)]; o >= 0)
            std::copy_n(soaColumn(b, c).data() + first, n, data_.data() + static_cast<std::size_t>(o) * n_ + at);
    if (used_ & kAttrEdgeFlag) std::copy_n(b.edge.data() + first, n, edge_.data() + at);
}

VertexIn FrozenBatch::at(std::size_t i) const {
    VertexIn v;
    auto get = [&](int c) { return column(c)[i]; };
    v.position = {get(0), get(1), get(2), get(3)};
    if (used_ & kAttrNormal) v.normal = {get(4), get(5), get(6)};
    if (used_ & kAttrColor) v.color = {get(7), get(8), get(9), get(10)};
    if (used_ & kAttrSecondaryColor) v.secondaryColor = {get(11), get(12), get(13), get(14)};
    if (used_ & kAttrTexCoord) v.texCoord = {get(15), get(16), get(17), get(18)};
    if (used_ & kAttrEdgeFlag) v.edgeFlag = edge_[i] != 0;
    return v;
}

SoaView SoaView::of(const FrozenBatch& b) {
    SoaView v;
    v.count = b.size();
    if (v.count == 0) return v;
    const VertexIn defaults;
    for (int k = 0; k < 4; ++k) v.position.col[k] = b.column(k);
    if (b.used() & kAttrNormal)
        for (int k = 0; k < 3; ++k) v.normal.col[k] = b.column(4 + k);
    else
        v.normal.value = defaults.normal;
    Columns<4>* groups[] = {&v.color, &v.secondaryColor, &v.texCoord};
    const unsigned bits[] = {kAttrColor, kAttrSecondaryColor, kAttrTexCoord};
    const glm::vec4 values[] = {defaults.color, defaults.secondaryColor, defaults.texCoord};
    for (int g = 0; g < 3; ++g) {
        if (b.used() & bits[g])
            for (int k = 0; k < 4; ++k) groups[g]->col[k] = b.column(7 + 4 * g + k);
        else
            groups[g]->value = values[g];
    }
    v.edge = b.edge();
    v.edgeValue = defaults.edgeFlag;
    return v;
}

SoaView SoaView::range(std::size_t first, std::size_t n) const {
    SoaView v = *this;
    v.count = n;
    v.serialBase = serialBase + static_cast<std::uint32_t>(first);
    v.position = position.offset(first);
    v.normal = normal.offset(first);
    v.color = color.offset(first);
    v.secondaryColor = secondaryColor.offset(first);
    v.texCoord = texCoord.offset(first);
    if (edge) v.edge = edge + first;
    return v;
}

namespace {
template <int N>
Columns<N> gatherColumns(const Columns<N>& src, const std::uint32_t* idx, std::size_t n,
                         std::vector<float>* const (&dst)[N]) {
    if (src.shared()) return src;
    Columns<N> out;
    for (int k = 0; k < N; ++k) {
        std::vector<float>& d = *dst[k];
        d.resize(n);
        const float* col = src.col[k];
        for (std::size_t i = 0; i < n; ++i) d[i] = col[std::size_t{idx[i]} * src.stride];
        out.col[k] = d.data();
    }
    return out;
}
}  // namespace

SoaView gatherView(const SoaView& src, const std::uint32_t* idx, std::size_t n, SoaBatch& b) {
    SoaView v;
    v.count = n;
    if (n == 0) return v;
    std::vector<float>* const position[4] = {&b.px, &b.py, &b.pz, &b.pw};
    std::vector<float>* const normal[3] = {&b.nx, &b.ny, &b.nz};
    std::vector<float>* const color[4] = {&b.cr, &b.cg, &b.cb, &b.ca};
    std::vector<float>* const secondary[4] = {&b.sr, &b.sg, &b.sb, &b.sa};
    std::vector<float>* const texCoord[4] = {&b.ts, &b.tt, &b.tr, &b.tq};
    v.position = gatherColumns(src.position, idx, n, position);
    v.normal = gatherColumns(src.normal, idx, n, normal);
    v.color = gatherColumns(src.color, idx, n, color);
    v.secondaryColor = gatherColumns(src.secondaryColor, idx, n, secondary);
    v.texCoord = gatherColumns(src.texCoord, idx, n, texCoord);
    v.edgeValue = src.edgeValue;
    if (src.edge) {
        b.edge.resize(n);
        for (std::size_t i = 0; i < n; ++i) b.edge[i] = src.edge[idx[i]];
        v.edge = b.edge.data();
    }
    return v;
}

VertexIn SoaView::at(std::size_t i) const {
    VertexIn v;
    v.position = position.at(i);
    v.normal = normal.at(i);
    v.color = color.at(i);
    v.secondaryColor = secondaryColor.at(i);
    v.texCoord = texCoord.at(i);
    v.edgeFlag = edge ? edge[i] != 0 : edgeValue;
    return v;
}

}  // namespace glshim::geometry
