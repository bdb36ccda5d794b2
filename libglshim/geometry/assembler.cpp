// Primitive assembly: GL 2.1 §2.6.1 decompositions, §2.14.1 face choice by window-space area
// (GL 2.1 §3.5.1 rule, zero area is back-facing), §2.14.7 Table 2.12 provoking vertices.
#include "geometry/assembler.hpp"

#include <algorithm>
#include <array>
#include <cmath>


namespace glshim::geometry {

namespace {

// Clips a clip-space polygon to the near and far planes (together they imply w ≥ 0).
std::vector<glm::dvec4> clipNearFar(std::vector<glm::dvec4> poly) {
    for (int plane = 0; plane < 2; ++plane) {
        const double sign = plane == 0 ? 1.0 : -1.0;  // z + w ≥ 0, then w − z ≥ 0
        std::vector<glm::dvec4> out;
        const std::size_t n = poly.size();
        for (std::size_t i = 0; i < n; ++i) {
            const glm::dvec4& a = poly[i];
            const glm::dvec4& b = poly[(i + 1) % n];
            const double da = sign * a.z + a.w, db = sign * b.z + b.w;
            if (da >= 0.0) out.push_back(a);
            if ((da >= 0.0) != (db >= 0.0)) out.push_back(a + (b - a) * (da / (da - db)));
        }
        poly = std::move(out);
        if (poly.size() < 3) break;
    }
    return poly;
}

}  // namespace

namespace {

// The mode an adjacency mode draws without a geometry shader; 0 for the others.
GLenum adjacencyBase(GLenum mode) {
    switch (mode) {
        case GL_LINES_ADJACENCY: return GL_LINES;
        case GL_LINE_STRIP_ADJACENCY: return GL_LINE_STRIP;
        case GL_TRIANGLES_ADJACENCY: return GL_TRIANGLES;
        case GL_TRIANGLE_STRIP_ADJACENCY: return GL_TRIANGLE_STRIP;
        default: return 0;
    }
}

}  // namespace

void Assembler::begin(const AssemblyState& s, backends::Backend* backend) {
    s_ = s;
    adjacency_ = adjacencyBase(s.mode) != 0 ? s.mode : 0;
    adjacentCount_ = 0;
    if (adjacency_) s_.mode = adjacencyBase(s.mode);
    backend_ = backend;
    mvp_ = glm::dmat4(s.projection) * glm::dmat4(s.modelview);
    out_.clear();  // the arrays keep their storage from draw to draw
    out_.reserve(kFlushVertices + 8);  // a batch ends by kFlushVertices + 2 (the last triangle)
    out_.sourceMode = s_.mode;
    out_.extras = s.extras;
    out_.flat = s.flat;
    out_.separateSpecular = s.separateSpecular;
    out_.modelview = s.modelview;
    out_.projection = s.projection;
    switch (s_.mode) {
        case GL_POINTS: out_.primitive = GL_POINTS; break;
        case GL_LINES:
        case GL_LINE_STRIP:
        case GL_LINE_LOOP: out_.primitive = GL_LINES; break;
        default: out_.primitive = GL_TRIANGLES; break;
    }
    first_ = prev_ = Ref{};
    pend_.fill(Ref{});
    heldMain_.fill(Ref{});
    pendCount_ = 0;
    polygonPend_.clear();
    count_ = 0;
    triangles_ = 0;
    polygonDecided_ = !s.twoSided;
    polygonFront_ = true;
    polygonArea_ = polygonMagnitude_ = 0.0;
    polygonTerms_ = 0;
}

// Window-space signed area of the polygon (GL 2.1 §2.14.1 / §3.5.1), after clipping if it reaches
// behind the eye; > 0 is front (the sign is turned under CW).
Assembler::Area Assembler::windowArea(const Ref* vs, std::size_t n) const {
    // Triangles and quads (nearly every call) stay on the stack; clipping and longer polygons
    // take vectors.
    constexpr std::size_t kSmall = 4;
    std::array<glm::dvec4, kSmall> small;
    std::vector<glm::dvec4> large;
    glm::dvec4* clip = small.data();
    if (n > kSmall) {
        large.resize(n);
        clip = large.data();
    }
    bool allPositive = true;
    for (std::size_t i = 0; i < n; ++i) {
        clip[i] = mvp_ * glm::dvec4(read<&LitView::position, &LitVertex::position>(vs[i]));
        allPositive = allPositive && clip[i].w > 0.0;
    }
    std::size_t m = n;
    if (!allPositive) {
        large = clipNearFar(std::vector<glm::dvec4>(clip, clip + n));
        clip = large.data();
        m = large.size();
    }
    Area area;
    if (m < 3) return area;  // nothing of it is visible
    const double vx = s_.viewport[0], vy = s_.viewport[1], vw = s_.viewport[2], vh = s_.viewport[3];
    std::array<glm::dvec2, kSmall> winSmall;
    std::vector<glm::dvec2> winLarge;
    glm::dvec2* win = winSmall.data();
    if (m > kSmall) {
        winLarge.resize(m);
        win = winLarge.data();
    }
    for (std::size_t i = 0; i < m; ++i) {
        const double w = clip[i].w;
        if (!(w > 0.0)) return area;
        win[i] = {(clip[i].x / w + 1.0) * 0.5 * vw + vx, (clip[i].y / w + 1.0) * 0.5 * vh + vy};
    }
    double a = 0.0, magnitude = 0.0;
    for (std::size_t i = 0; i < m; ++i) {
        const glm::dvec2& p = win[i];
        const glm::dvec2& q = win[(i + 1) % m];
        a += p.x * q.y - q.x * p.y;
        magnitude += std::abs(p.x * q.y) + std::abs(q.x * p.y);
    }
    area.signedArea = s_.frontFace == GL_CW ? -a : a;
    area.magnitude = magnitude;
    area.seen = true;
    return area;
}

bool Assembler::isFront(const Ref* vs, std::size_t n) const {
    if (!s_.twoSided) return true;
    const Area a = windowArea(vs, n);
    if (!a.seen) return true;  // the choice cannot be seen
    return a.signedArea > 0.0;  // NOTE: zero-area polygons are back-facing in both modes
}

bool Assembler::edgeOf(const Ref& r) {
    if (r.kept) return r.kept->edgeFlag;
    return r.view->edge ? r.view->edge[r.i] != 0 : r.view->edgeValue;
}

std::uint32_t Assembler::serialOf(const Ref& r) {
    return r.kept ? r.kept->serial : r.view->serialBase + static_cast<std::uint32_t>(r.i);
}

LitVertex Assembler::copyOf(const Ref& r) { return r.kept ? *r.kept : r.view->at(r.i); }

void Assembler::emitVertex(const Ref& v, const Ref& provoking, bool front, bool edge) {
    const Ref& src = s_.flat ? provoking : v;
    std::size_t& i = out_.count;
    if (i == out_.position.size()) out_.reserve(2 * i + 16);  // past kFlushVertices + slack only
    out_.position[i] = read<&LitView::position, &LitVertex::position>(v);
    out_.color[i] = front ? read<&LitView::frontPrimary, &LitVertex::frontPrimary>(src)
                          : read<&LitView::backPrimary, &LitVertex::backPrimary>(src);
    out_.secondaryColor[i] = front ? read<&LitView::frontSecondary, &LitVertex::frontSecondary>(src)
                                   : read<&LitView::backSecondary, &LitVertex::backSecondary>(src);
    out_.texCoord[i] = read<&LitView::texCoord, &LitVertex::texCoord>(v);
    out_.edgeFlag[i] = edge ? GL_TRUE : GL_FALSE;
    out_.serial[i] = serialOf(v);
    ++i;
}

namespace {

// Writes attribute `a` of vertices index(0 … m−1) to out[0 … m−1]; Sequential: index(i) is index(0) + i.
template <bool Sequential, typename Index>
void writeColumns(glm::vec4* out, const Columns<4>& a, std::size_t m, Index index) {
    if (a.shared()) {
        std::fill_n(out, m, a.value);
        return;
    }
    if constexpr (Sequential) {
        writeVec4s(&out[0][0], a.offset(index(0)), m);
    } else {
        const float *x = a.col[0], *y = a.col[1], *z = a.col[2], *w = a.col[3];
        for (std::size_t i = 0; i < m; ++i) {
            const std::size_t j = index(i);
            out[i] = glm::vec4(x[j], y[j], z[j], w[j]);
        }
    }
}

}  // namespace

template <bool Sequential, typename Index>
void Assembler::emitPoints(const LitView& v, std::size_t count, Index index) {
    for (std::size_t done = 0; done < count;) {
        const std::size_t at = out_.size();
        const std::size_t m = std::min(count - done, kFlushVertices - std::min(kFlushVertices, at));
        out_.reserve(at + m);
        auto idx = [&](std::size_t i) { return index(done + i); };
        // Attribute by attribute: each output array is written in one sequential pass.
        const Columns<4>& sec = v.frontSecondary;
        if (sec.shared() && (at == 0 || (out_.sharedSecondaryColor && out_.secondaryColor[0] == sec.value))) {
            // One secondary color for the whole batch (lit with SINGLE_COLOR it is (0,0,0,1)).
            out_.secondaryColor[0] = sec.value;
            out_.sharedSecondaryColor = true;
        } else {
            out_.unshareSecondaryColor();
            writeColumns<Sequential>(out_.secondaryColor.data() + at, sec, m, idx);
        }
        writeColumns<Sequential>(out_.position.data() + at, v.position, m, idx);
        writeColumns<Sequential>(out_.color.data() + at, v.frontPrimary, m, idx);
        writeColumns<Sequential>(out_.texCoord.data() + at, v.texCoord, m, idx);
        GLboolean* e = out_.edgeFlag.data() + at;
        for (std::size_t i = 0; i < m; ++i) e[i] = (v.edge ? v.edge[idx(i)] != 0 : v.edgeValue) ? GL_TRUE : GL_FALSE;
        if (s_.extras) {
            std::uint32_t* serial = out_.serial.data() + at;
            for (std::size_t i = 0; i < m; ++i) serial[i] = v.serialBase + static_cast<std::uint32_t>(idx(i));
        }
        out_.count = at + m;
        done += m;
        count_ += m;
        primitives_ += m;
        if (out_.size() >= kFlushVertices) flush();
    }
}

namespace {

// Runs f on destruction: at the end of a push, also when an emit throws (std::bad_alloc), while
// the view is still alive.
template <typename F>
struct AtExit {
    F f;
    ~AtExit() { f(); }
};
template <typename F>
AtExit(F) -> AtExit<F>;

}  // namespace

void Assembler::push(const LitView& v) {
    if (s_.mode == GL_POINTS) return emitPoints<true>(v, v.count, [](std::size_t i) { return i; });
    const AtExit done{[this] { keep(); }};
    for (std::size_t i = 0; i < v.count; ++i) pushVertex({&v, i});
}

void Assembler::push(const LitView& v, const std::uint32_t* indices, std::size_t count) {
    if (s_.mode == GL_POINTS)
        return emitPoints<false>(v, count, [indices](std::size_t i) { return std::size_t{indices[i]}; });
    const AtExit done{[this] { keep(); }};
    for (std::size_t k = 0; k < count; ++k) pushVertex({&v, indices[k]});
}

void Assembler::keep() {
    std::array<LitVertex, kKeptRefs>& bank = kept_[keptBank_ ^= 1u];
    Ref* const refs[kKeptRefs] = {&first_,   &prev_,        &pend_[0],     &pend_[1],
                                  &pend_[2], &heldMain_[0], &heldMain_[1], &heldMain_[2]};
    for (std::size_t k = 0; k < kKeptRefs; ++k) {
        Ref& r = *refs[k];
        if (r.empty()) continue;
        bank[k] = copyOf(r);
        r = Ref{nullptr, 0, &bank[k]};
    }
}

void Assembler::emitPoint(const Ref& v) {
    out_.unshareSecondaryColor();
    emitVertex(v, v, true, edgeOf(v));
    ++primitives_;
    if (out_.size() >= kFlushVertices) flush();
}

void Assembler::emitLine(const Ref& a, const Ref& b, const Ref& provoking) {
    out_.unshareSecondaryColor();
    emitVertex(a, provoking, true, edgeOf(a));  // lines always take the front color
    emitVertex(b, provoking, true, edgeOf(b));
    ++primitives_;
    if (out_.size() >= kFlushVertices) flush();
}

void Assembler::emitTriangle(const Ref& a, const Ref& b, const Ref& c, const Ref& provoking, bool front, bool ea,
                             bool eb, bool ec) {
    out_.unshareSecondaryColor();
    emitVertex(a, provoking, front, ea);
    emitVertex(b, provoking, front, eb);
    emitVertex(c, provoking, front, ec);
    ++primitives_;
    if (out_.size() >= kFlushVertices) flush();
}

// GL 3.2 compatibility §2.6.1: without a geometry shader the adjacent vertices are ignored. The
// main vertices, in the order their base mode draws them (api/arrays.cpp:mainVertices says the
// same for arrays), each passed on once its primitive is complete: lines, vertices 1 and 2 of
// each four; a line strip, vertices 1 … n−2; triangles, 0, 2 and 4 of each six; a triangle
// strip, the even vertices, each once the odd one after it arrives (the last even vertex of an
// odd count belongs to no triangle). Their provoking vertices (Table 2.15) are then the base
// mode's.
void Assembler::pushAdjacent(const Ref& v) {
    const std::uint64_t j = adjacentCount_++;
    switch (adjacency_) {
        case GL_LINES_ADJACENCY:
            if (j % 4 == 1 || j % 4 == 2) heldMain_[j % 4 - 1] = v;
            if (j % 4 == 3) {
                pushMain(heldMain_[0]);
                pushMain(heldMain_[1]);
            }
            return;
        case GL_LINE_STRIP_ADJACENCY:
            if (j >= 2) pushMain(heldMain_[0]);
            heldMain_[0] = v;
            return;
        case GL_TRIANGLES_ADJACENCY:
            if (j % 2 == 0) heldMain_[j % 6 / 2] = v;
            if (j % 6 == 5)
                for (const Ref& m : heldMain_) pushMain(m);
            return;
        default:  // GL_TRIANGLE_STRIP_ADJACENCY
            if (j % 2 == 0) heldMain_[0] = v;
            else pushMain(heldMain_[0]);
            return;
    }
}

void Assembler::pushMain(const Ref& v) {
    const std::uint64_t i = count_++;
    const bool firstConvention = s_.provokingFirst;
    switch (s_.mode) {
        case GL_POINTS: emitPoint(v); return;
        case GL_LINES:
            if (pendCount_ == 1) {
                emitLine(pend_[0], v, firstConvention ? pend_[0] : v);
                pendCount_ = 0;
            } else {
                pend_[pendCount_++] = v;
            }
            return;
        case GL_LINE_LOOP:
        case GL_LINE_STRIP:
            if (i == 0) first_ = v;
            else emitLine(prev_, v, firstConvention ? prev_ : v);
            prev_ = v;
            return;
        case GL_TRIANGLES: {
            if (pendCount_ < 2) {
                pend_[pendCount_++] = v;
                return;
            }
            const Ref vs[3] = {pend_[0], pend_[1], v};
            emitTriangle(vs[0], vs[1], v, firstConvention ? vs[0] : v, isFront(vs, 3), edgeOf(vs[0]), edgeOf(vs[1]),
                         edgeOf(v));
            pendCount_ = 0;
            return;
        }
        case GL_TRIANGLE_STRIP: {
            if (pendCount_ < 2) {
                pend_[pendCount_++] = v;
                return;
            }
            // Odd triangles swap their first two vertices so every triangle keeps the strip's
            // orientation; the provoking vertex i + 2 stays last.
            const bool odd = (triangles_ & 1u) != 0;
            const Ref vs[3] = {pend_[odd ? 1 : 0], pend_[odd ? 0 : 1], v};
            // First-vertex convention: vertex i of the strip, the older of the two kept.
            emitTriangle(vs[0], vs[1], v, firstConvention ? pend_[0] : v, isFront(vs, 3), true, true, true);
            ++triangles_;
            pend_[0] = pend_[1];
            pend_[1] = v;
            return;
        }
        case GL_TRIANGLE_FAN:
            if (i == 0) {
                first_ = v;
            } else if (i >= 2) {
                const Ref vs[3] = {first_, prev_, v};
                // First-vertex convention: vertex i + 1, the first after the centre.
                emitTriangle(first_, prev_, v, firstConvention ? prev_ : v, isFront(vs, 3), true, true, true);
            }
            prev_ = v;
            return;
        case GL_QUADS: {
            if (pendCount_ < 3) {
                pend_[pendCount_++] = v;
                return;
            }
            // One face for the whole quad; flat colors come from v3 (4i). The split only
            // decides how smooth colors interpolate (see AssemblyState::quadsAsInLists).
            const Ref vs[4] = {pend_[0], pend_[1], pend_[2], v};
            const bool front = isFront(vs, 4);
            const Ref& p = s_.quadsFirst ? vs[0] : vs[3];
            const bool e0 = edgeOf(vs[0]), e1 = edgeOf(vs[1]), e2 = edgeOf(vs[2]), e3 = edgeOf(vs[3]);
            if (s_.quadsAsInLists) {
                emitTriangle(vs[0], vs[1], vs[3], p, front, e0, false, e3);
                emitTriangle(vs[1], vs[2], vs[3], p, front, e1, e2, false);
            } else {
                emitTriangle(vs[0], vs[1], vs[2], p, front, e0, e1, false);
                emitTriangle(vs[0], vs[2], vs[3], p, front, false, e2, e3);
            }
            pendCount_ = 0;
            return;
        }
        case GL_QUAD_STRIP: {
            if (pendCount_ < 3) {
                pend_[pendCount_++] = v;
                return;
            }
            // Quad of pairs (v0 v1)(v2 v3) is the polygon v0 v1 v3 v2, split as its fan
            // (v0 v1 v3), (v0 v3 v2) like Mesa's rasterizer; provoking v3 (2i + 2).
            const Ref v0 = pend_[0], v1 = pend_[1], v2 = pend_[2], v3 = v;
            const Ref vs[4] = {v0, v1, v3, v2};
            const bool front = isFront(vs, 4);
            const Ref& p = s_.quadsFirst ? v0 : v3;  // 2i − 1 first, 2i + 2 last
            emitTriangle(v0, v1, v3, p, front, true, true, false);
            emitTriangle(v0, v3, v2, p, front, false, true, true);
            pend_[0] = v2;  // the next quad's first pair
            pend_[1] = v3;
            pendCount_ = 2;
            return;
        }
        case GL_POLYGON:
            if (polygonDecided_) return streamPolygon(v, i);
            decidePolygon(v);
            return;
        default: return;
    }
}

// Two-sided: the face is the sign of the whole polygon's area (GL 2.1 §2.14.1). The polygon is
// convex (GL 2.1 §2.6.1; the spec defines nothing else), so every triangle of its fan (v_k, v_k+1,
// v_0) has that sign or no area, and the fan's areas add up to the polygon's, clipped parts
// too: once the fan so far has an area beyond its rounding error, its sign is the polygon's
// and the rest streams. Until then (the first triangles, unless they have no area or are all
// behind the eye) the vertices wait; a polygon that never decides is faced whole at glEnd.
void Assembler::decidePolygon(const Ref& v) {
    polygonPend_.push_back(copyOf(v));
    const std::size_t n = polygonPend_.size();
    if (n < 3) return;
    auto held = [this](std::size_t k) { return Ref{nullptr, 0, &polygonPend_[k]}; };
    const Ref vs[3] = {held(n - 2), held(n - 1), held(0)};
    const Area t = windowArea(vs, 3);
    // A triangle with a non-finite coordinate says nothing about the others.
    if (!t.seen || !std::isfinite(t.signedArea) || !std::isfinite(t.magnitude)) return;
    polygonArea_ += t.signedArea;
    polygonMagnitude_ += t.magnitude;
    polygonTerms_ += 6;
    // Recursive summation of the terms, each rounded too: within (terms + 2)·u of their
    // magnitudes (u = 2^-53), and the window coordinates' own rounding as much again.
    const double bound = 2.0 * static_cast<double>(polygonTerms_ + 2) * 0x1p-53 * polygonMagnitude_;
    if (!(std::abs(polygonArea_) > bound)) return;
    polygonDecided_ = true;
    polygonFront_ = polygonArea_ > 0.0;
    // NOTE: polygonPend_ no longer grows (until begin), so the Refs into it stay valid.
    for (std::size_t k = 0; k < n; ++k) streamPolygon(held(k), k);
}

// One-sided, the face picks nothing (the driver culls each triangle, all of one orientation).
// The fan streams one triangle behind, since only the last one has the closing edge
// v_{n−1} → v_0 as a boundary edge. pend_[0] is v_{i−2}.
void Assembler::streamPolygon(const Ref& v, std::uint64_t i) {
    if (i == 0) {
        first_ = v;
    } else if (i == 1) {
        prev_ = v;
    } else {
        if (i >= 3)
            emitTriangle(pend_[0], prev_, first_, first_, polygonFront_, edgeOf(pend_[0]), false,
                         i == 3 && edgeOf(first_));
        pend_[0] = prev_;
        prev_ = v;
    }
}

void Assembler::end() {
    // The closing segment (n, 1): vertex 1 last-vertex, vertex n first-vertex convention.
    if (s_.mode == GL_LINE_LOOP && count_ >= 2) emitLine(prev_, first_, s_.provokingFirst ? prev_ : first_);
    if (s_.mode == GL_POLYGON && polygonDecided_ && count_ >= 3) {
        // The streamed fan's last triangle (v_{n−2}, v_{n−1}, v_0), with its closing edge.
        emitTriangle(pend_[0], prev_, first_, first_, polygonFront_, edgeOf(pend_[0]), edgeOf(prev_),
                     count_ == 3 && edgeOf(first_));
    } else if (s_.mode == GL_POLYGON && polygonPend_.size() >= 3) {
        endUndecidedPolygon();
    }
    polygonPend_.clear();
    flush();
}

void Assembler::endUndecidedPolygon() {
    const std::size_t n = polygonPend_.size();
    std::vector<Ref> vs(n);
    for (std::size_t k = 0; k < n; ++k) vs[k] = Ref{nullptr, 0, &polygonPend_[k]};
    const bool front = isFront(vs.data(), n);
    // Fan (v_k, v_k+1, v_0): the provoking first vertex stays last in every triangle.
    for (std::size_t k = 1; k + 1 < n; ++k)
        emitTriangle(vs[k], vs[k + 1], vs[0], vs[0], front, edgeOf(vs[k]), k + 2 == n ? edgeOf(vs[k + 1]) : false,
                     k == 1 ? edgeOf(vs[0]) : false);
}

void Assembler::flush() {
    if (!out_.empty() && backend_) backend_->drawPrimitives(out_);
    out_.clear();
}

}  // namespace glshim::geometry
