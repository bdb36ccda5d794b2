// Reading vertex arrays for a draw: resolution to memory, bounds, and the conversions of GL 2.1 §2.8 / Table 2.9.
#include "api/array_fetch.hpp"

#include <algorithm>
#include <utility>
#include <cstring>
#include <type_traits>

#if defined(__SSE__)
#include <xmmintrin.h>
#endif

#include "api/convert.hpp"
#include "backends/forward/driver_arrays.hpp"
#include "api/lists.hpp"

namespace glshim::api {
namespace {

using state::ArrayState;

GLenum resolveArray(const Context& c, const ArrayState& a, ResolvedArray& r, BufferMaps* maps) {
    r.bgra = a.size == GL_BGRA;
    r.size = r.bgra ? 4 : a.size;
    r.type = a.type;
    const std::size_t element = packedType(a.type) ? 4 : static_cast<std::size_t>(r.size) * typeSize(a.type);
    r.stride = a.stride != 0 ? static_cast<std::size_t>(a.stride) : element;
    if (a.orphaned) return GL_INVALID_OPERATION;
    if (a.buffer == 0) {
        if (!a.pointer) return GL_INVALID_OPERATION;
        r.base = static_cast<const std::uint8_t*>(a.pointer);
        r.count = kUnlimitedElements;
        return GL_NO_ERROR;
    }
    const std::uint8_t* data = nullptr;
    std::size_t size = 0;
    if (const auto it = c.client.buffers.find(a.buffer); it != c.client.buffers.end()) {
        // glshim's own buffer objects (no driver below it).
        const state::BufferObject& b = it->second;
        // NOTE: the GL may not source data from a mapped buffer object (GL 2.1 §2.9).
        if (b.mapped) return GL_INVALID_OPERATION;
        data = b.data.data();
        size = b.data.size();
    } else if (maps) {
        bool busy = false;
        data = maps->map(a.buffer, &size, &busy);
        if (busy) return GL_INVALID_OPERATION;
        if (!data) size = 0;
    } else {
        return GL_INVALID_OPERATION;
    }
    // The pointer is an offset into the buffer (GL 2.1 §2.9.1).
    const std::uintptr_t offset = reinterpret_cast<std::uintptr_t>(a.pointer);
    r.base = data;
    if (!data || offset > size || size - offset < element) {
        r.count = 0;
    } else {
        r.base += offset;
        r.count = (size - offset - element) / r.stride + 1;
    }
    return GL_NO_ERROR;
}

// IEEE half to float (GL 3.0 §2.1.1), without F16C.
float halfToFloat(std::uint16_t h) {
    const std::uint32_t sign = static_cast<std::uint32_t>(h & 0x8000u) << 16;
    const std::uint32_t exp = (h >> 10) & 0x1Fu, mant = h & 0x3FFu;
    std::uint32_t bits;
    if (exp == 0) {
        if (mant == 0) {
            bits = sign;
        } else {  // subnormal: normalise
            int e = -1;
            std::uint32_t m = mant;
            do {
                ++e;
                m <<= 1;
            } while (!(m & 0x400u));
            bits = sign | static_cast<std::uint32_t>(127 - 15 - e) << 23 | (m & 0x3FFu) << 13;
        }
    } else if (exp == 31) {
        bits = sign | 0x7F800000u | mant << 13;  // Inf, NaN
    } else {
        bits = sign | (exp + 127 - 15) << 23 | mant << 13;
    }
    float f;
    std::memcpy(&f, &bits, sizeof f);
    return f;
}

// Arrays of types that need more than a cast: half floats, packed words, BGRA order.
template <bool Normalized>
void gatherOther(const ResolvedArray& a, const std::uint32_t* idx, std::uint64_t first, std::size_t n, float* const* dst) {
    for (std::size_t i = 0; i < n; ++i) {
        const std::uint64_t e = idx ? idx[i] : first + i;
        const std::uint8_t* p = a.base + e * a.stride;
        float v[4] = {0, 0, 0, 1};
        if (packedType(a.type)) {
            std::uint32_t w;
            std::memcpy(&w, p, sizeof w);
            for (int k = 0; k < 4; ++k) v[k] = packedComponent(w, k, a.type == GL_INT_2_10_10_10_REV, Normalized);
        } else if (a.type == GL_HALF_FLOAT) {
            for (int k = 0; k < a.size; ++k) {
                std::uint16_t h;
                std::memcpy(&h, p + 2 * k, sizeof h);
                v[k] = halfToFloat(h);
            }
        } else {  // GL_BGRA of unsigned bytes
            for (int k = 0; k < 4; ++k) v[k] = Normalized ? conv(p[k]) : static_cast<float>(p[k]);
        }
        if (a.bgra) std::swap(v[0], v[2]);
        for (int k = 0; k < a.size; ++k) dst[k][i] = v[k];
    }
}

template <typename T, bool Normalized, std::size_t Size, bool Indexed>
void gatherSized(const ResolvedArray& a, const std::uint32_t* idx, std::uint64_t first, std::size_t n,
                 float* const* dst) {
    float* d[Size];
    for (std::size_t k = 0; k < Size; ++k) d[k] = dst[k];
    const std::uint8_t* base = a.base;
    const std::size_t stride = a.stride;
    std::size_t i = 0;
#if defined(__SSE__)
    if constexpr (std::is_same_v<T, GLfloat> && !Indexed && (Size == 3 || Size == 4)) {
        // Four elements at a time, transposed into the columns. A 3-component load reads 4 bytes
        // past its element, which belong to the next one: the last element never takes this path,
        // and neither do strides shorter than an element (overlapping elements are legal).
        for (; stride >= Size * sizeof(GLfloat) && i + 4 < n; i += 4) {
            const std::uint8_t* p = base + (first + i) * stride;
            __builtin_prefetch(p + 16 * stride);  // far enough ahead to hide a miss
            __m128 r0 = _mm_loadu_ps(reinterpret_cast<const float*>(p));
            __m128 r1 = _mm_loadu_ps(reinterpret_cast<const float*>(p + stride));
            __m128 r2 = _mm_loadu_ps(reinterpret_cast<const float*>(p + 2 * stride));
            __m128 r3 = _mm_loadu_ps(reinterpret_cast<const float*>(p + 3 * stride));
            _MM_TRANSPOSE4_PS(r0, r1, r2, r3);
            _mm_storeu_ps(d[0] + i, r0);
            _mm_storeu_ps(d[1] + i, r1);
            _mm_storeu_ps(d[2] + i, r2);
            if constexpr (Size == 4) _mm_storeu_ps(d[Size - 1] + i, r3);
        }
    }
#endif
    for (; i < n; ++i) {
        const std::uint64_t e = Indexed ? idx[i] : first + i;
        const std::uint8_t* p = base + e * stride;
        for (std::size_t k = 0; k < Size; ++k) {
            T v;
            std::memcpy(&v, p + k * sizeof(T), sizeof(T));  // arrays need not be aligned
            if constexpr (Normalized)
                d[k][i] = conv(v);
            else
                d[k][i] = static_cast<float>(v);
        }
    }
}

// The component count and indexing as template arguments, so the loops unroll.
template <typename T, bool Normalized>
void gatherTyped(const ResolvedArray& a, const std::uint32_t* idx, std::uint64_t first, std::size_t n,
                 float* const* dst) {
    auto sized = [&](auto size) {
        if (idx)
            gatherSized<T, Normalized, decltype(size)::value, true>(a, idx, first, n, dst);
        else
            gatherSized<T, Normalized, decltype(size)::value, false>(a, idx, first, n, dst);
    };
    switch (a.size) {
        case 1: return sized(std::integral_constant<std::size_t, 1>{});
        case 2: return sized(std::integral_constant<std::size_t, 2>{});
        case 3: return sized(std::integral_constant<std::size_t, 3>{});
        default: return sized(std::integral_constant<std::size_t, 4>{});  // sizes are 1–4 (Table 2.4)
    }
}

// Components [0, a.size) of n elements into dst[k]; Normalized: Table 2.9, else direct.
template <bool Normalized>
void gather(const ResolvedArray& a, const std::uint32_t* idx, std::uint64_t first, std::size_t n, float* const* dst) {
    if (a.bgra || a.type == GL_HALF_FLOAT || packedType(a.type)) return gatherOther<Normalized>(a, idx, first, n, dst);
    switch (a.type) {
        case GL_BYTE: return gatherTyped<GLbyte, Normalized>(a, idx, first, n, dst);
        case GL_UNSIGNED_BYTE: return gatherTyped<GLubyte, Normalized>(a, idx, first, n, dst);
        case GL_SHORT: return gatherTyped<GLshort, Normalized>(a, idx, first, n, dst);
        case GL_UNSIGNED_SHORT: return gatherTyped<GLushort, Normalized>(a, idx, first, n, dst);
        case GL_INT: return gatherTyped<GLint, Normalized>(a, idx, first, n, dst);
        case GL_UNSIGNED_INT: return gatherTyped<GLuint, Normalized>(a, idx, first, n, dst);
        case GL_FLOAT: return gatherTyped<GLfloat, Normalized>(a, idx, first, n, dst);
        case GL_DOUBLE: return gatherTyped<GLdouble, Normalized>(a, idx, first, n, dst);
        default: return;  // pointer commands accept no other type
    }
}

// An attribute of `comps` components: from the array when enabled (missing components take
// `defaults`), else every vertex takes `current`.
template <std::size_t N, bool Normalized>
void attribute(bool enabled, const ResolvedArray& a, const std::uint32_t* idx, std::uint64_t first, std::size_t n,
               std::vector<float>* const (&cols)[N], const float (&current)[N], const float (&defaults)[N]) {
    float* dst[N];
    for (std::size_t k = 0; k < N; ++k) {
        cols[k]->resize(n);
        dst[k] = cols[k]->data();
    }
    if (!enabled) {
        for (std::size_t k = 0; k < N; ++k) std::fill(cols[k]->begin(), cols[k]->end(), current[k]);
        return;
    }
    for (std::size_t k = static_cast<std::size_t>(a.size); k < N; ++k)
        std::fill(cols[k]->begin(), cols[k]->end(), defaults[k]);
    gather<Normalized>(a, idx, first, n, dst);
}

}  // namespace

float packedComponent(std::uint32_t word, int k, bool isSigned, bool normalized) {
    const int bits = k == 3 ? 2 : 10;
    const std::uint32_t raw = (word >> (10 * k)) & ((1u << bits) - 1u);
    if (!isSigned) return normalized ? static_cast<float>(raw) / static_cast<float>((1u << bits) - 1u) : static_cast<float>(raw);
    const int v = static_cast<int>(raw << (32 - bits)) >> (32 - bits);  // sign-extend
    if (!normalized) return static_cast<float>(v);
    // NOTE: the GL 4.2 rule (the driver's, a 4.2+ context): max(c / (2^(b−1) − 1), −1).
    const float m = static_cast<float>((1 << (bits - 1)) - 1);
    return std::max(static_cast<float>(v) / m, -1.0f);
}

// An unsigned float of `mantissa` bits of mantissa and 5 of exponent (no sign): GL 4.4 §2.3.4.
static float unsignedSmallFloat(std::uint32_t bits, int mantissa) {
    const std::uint32_t e = bits >> mantissa, m = bits & ((1u << mantissa) - 1u);
    const float scale = static_cast<float>(1u << mantissa);
    if (e == 0) return std::ldexp(static_cast<float>(m) / scale, -14);
    if (e == 31) return m ? std::numeric_limits<float>::quiet_NaN() : std::numeric_limits<float>::infinity();
    return std::ldexp(1.0f + static_cast<float>(m) / scale, static_cast<int>(e) - 15);
}

void unpack10f11f11f(std::uint32_t word, float out[3]) {
    out[0] = unsignedSmallFloat(word & 0x7ffu, 6);
    out[1] = unsignedSmallFloat((word >> 11) & 0x7ffu, 6);
    out[2] = unsignedSmallFloat(word >> 22, 5);
}

bool packedType(GLenum type) { return type == GL_INT_2_10_10_10_REV || type == GL_UNSIGNED_INT_2_10_10_10_REV; }

const std::uint8_t* BufferMaps::map(GLuint name, std::size_t* size, bool* busy) {
    for (const Entry& e : entries_)
        if (e.name == name) {
            *size = e.size;
            *busy = e.busy;
            return e.data;
        }
    Entry e{name, nullptr, 0, false};
    if (driver_) e.data = driver_->mapBuffer(name, &e.size, &e.busy);
    entries_.push_back(e);
    *size = e.size;
    *busy = e.busy;
    return e.data;
}

void BufferMaps::release() {
    for (const Entry& e : entries_)
        if (e.data && driver_) driver_->unmapBuffer(e.name);
    entries_.clear();
}

std::size_t typeSize(GLenum type) {
    switch (type) {
        case GL_BYTE:
        case GL_UNSIGNED_BYTE: return 1;
        case GL_SHORT:
        case GL_UNSIGNED_SHORT:
        case GL_HALF_FLOAT: return 2;
        case GL_INT_2_10_10_10_REV:
        case GL_UNSIGNED_INT_2_10_10_10_REV: return 4;
        case GL_INT:
        case GL_UNSIGNED_INT:
        case GL_FLOAT: return 4;
        case GL_DOUBLE: return 8;
        default: return 0;
    }
}

void ArrayExtras::resolve(Context& c, BufferMaps* maps, bool normals) {
    mask = 0;
    const state::VertexArrayGroup& g = c.client.vertexArray;
    auto take = [&](const ArrayState& a, int slot, unsigned bit) {
        if (!a.enabled) return;
        ResolvedArray r;
        if (resolveArray(c, a, r, maps) != GL_NO_ERROR) return;  // not readable: the current value stands
        arrays_[static_cast<std::size_t>(slot)] = r;
        mask |= bit;
    };
    take(g.arrays[state::kFogCoordArray], 0, kAttrFogCoord);
    for (GLuint u = 1; u < state::kMaxTextureCoords; ++u) take(g.texCoord(u), static_cast<int>(u), unitTexCoordBit(u));
    if (normals) take(g.arrays[state::kNormalArray], 8, kAttrNormal);
}

void ArrayExtras::fetch(unsigned bit, const std::uint32_t* serials, std::size_t n, float* out) const {
    int slot = -1;
    if (bit == kAttrFogCoord) slot = 0;
    else if (bit == kAttrNormal) slot = 8;
    else
        for (int u = 1; u < 8; ++u)
            if (bit == unitTexCoordBit(static_cast<unsigned>(u))) slot = u;
    if (slot < 0) return;
    const ResolvedArray& a = arrays_[static_cast<std::size_t>(slot)];
    // The elements, gathered in one pass into four columns (an element past a buffer's end reads
    // as the attribute's default).
    thread_local std::vector<std::uint32_t> index;
    thread_local std::vector<float> columns;
    index.resize(n);
    columns.resize(4 * n);
    const float defaults[4] = {0.0f, 0.0f, 0.0f, slot == 8 ? 0.0f : 1.0f};
    float* dst[4] = {columns.data(), columns.data() + n, columns.data() + 2 * n, columns.data() + 3 * n};
    for (int k = 0; k < 4; ++k) std::fill_n(dst[k], n, defaults[k]);
    std::size_t inside = 0;
    for (std::size_t i = 0; i < n; ++i) {
        const std::uint64_t e = elements ? elements[serials[i]] : first + serials[i];
        index[i] = e < a.count ? static_cast<std::uint32_t>(e) : 0u;
        inside += e < a.count ? 1 : 0;
    }
    if (inside > 0) {
        if (slot == 8) gather<true>(a, index.data(), 0, n, dst);  // normals convert as GL 2.1 §2.8 says
        else gather<false>(a, index.data(), 0, n, dst);
    }
    for (std::size_t i = 0; i < n; ++i) {
        const std::uint64_t e = elements ? elements[serials[i]] : first + serials[i];
        for (int k = 0; k < 4; ++k)
            out[4 * i + static_cast<std::size_t>(k)] = e < a.count && k < a.size ? dst[k][i] : defaults[k];
    }
}

void captureCarried(Context& c, BufferMaps* maps, std::uint64_t first, const std::uint32_t* elements, std::size_t n,
                    api::CarriedColumns& out) {
    ArrayExtras extras;
    extras.first = first;
    extras.elements = elements;
    extras.resolve(c, maps, false);
    out.mask = extras.mask;
    if (!out.mask || n == 0) return;
    std::vector<std::uint32_t> serials(n);
    for (std::size_t i = 0; i < n; ++i) serials[i] = static_cast<std::uint32_t>(i);
    for (unsigned bits = out.mask; bits != 0; bits &= bits - 1) {
        const unsigned bit = bits & (~bits + 1u);
        const int slot = api::CarriedColumns::slotOf(bit);
        if (slot < 0) continue;
        std::vector<glm::vec4>& dst = out.slot[static_cast<std::size_t>(slot)];
        dst.resize(n);
        extras.fetch(bit, serials.data(), n, &dst[0][0]);
    }
}

void refreshArrays(Context& c) {
    using Q = forward::DriverArrayQuery;
    // Table 6.6–6.8 queries per ArrayKind; 0 where the value is implied.
    static const Q kQueries[state::kArrayKinds] = {
        {GL_VERTEX_ARRAY, GL_VERTEX_ARRAY_SIZE, GL_VERTEX_ARRAY_TYPE, GL_VERTEX_ARRAY_STRIDE,
         GL_VERTEX_ARRAY_BUFFER_BINDING, GL_VERTEX_ARRAY_POINTER},
        {GL_NORMAL_ARRAY, 0, GL_NORMAL_ARRAY_TYPE, GL_NORMAL_ARRAY_STRIDE, GL_NORMAL_ARRAY_BUFFER_BINDING,
         GL_NORMAL_ARRAY_POINTER},
        {GL_COLOR_ARRAY, GL_COLOR_ARRAY_SIZE, GL_COLOR_ARRAY_TYPE, GL_COLOR_ARRAY_STRIDE,
         GL_COLOR_ARRAY_BUFFER_BINDING, GL_COLOR_ARRAY_POINTER},
        {GL_SECONDARY_COLOR_ARRAY, GL_SECONDARY_COLOR_ARRAY_SIZE, GL_SECONDARY_COLOR_ARRAY_TYPE,
         GL_SECONDARY_COLOR_ARRAY_STRIDE, GL_SECONDARY_COLOR_ARRAY_BUFFER_BINDING, GL_SECONDARY_COLOR_ARRAY_POINTER},
        {GL_INDEX_ARRAY, 0, GL_INDEX_ARRAY_TYPE, GL_INDEX_ARRAY_STRIDE, GL_INDEX_ARRAY_BUFFER_BINDING,
         GL_INDEX_ARRAY_POINTER},
        {GL_TEXTURE_COORD_ARRAY, GL_TEXTURE_COORD_ARRAY_SIZE, GL_TEXTURE_COORD_ARRAY_TYPE,
         GL_TEXTURE_COORD_ARRAY_STRIDE, GL_TEXTURE_COORD_ARRAY_BUFFER_BINDING, GL_TEXTURE_COORD_ARRAY_POINTER},
        {GL_FOG_COORD_ARRAY, 0, GL_FOG_COORD_ARRAY_TYPE, GL_FOG_COORD_ARRAY_STRIDE, GL_FOG_COORD_ARRAY_BUFFER_BINDING,
         GL_FOG_COORD_ARRAY_POINTER},
        {GL_EDGE_FLAG_ARRAY, 0, 0, GL_EDGE_FLAG_ARRAY_STRIDE, GL_EDGE_FLAG_ARRAY_BUFFER_BINDING,
         GL_EDGE_FLAG_ARRAY_POINTER},
    };
    state::VertexArrayGroup& g = c.client.vertexArray;
    const unsigned stale = c.client.staleArrays;
    c.client.staleArrays = 0;
    auto read = [&](int kind, GLuint unit, ArrayState& a) {
        if (!(stale & state::staleBit(kind, unit))) return;
        forward::DriverArrayState d;
        d.size = a.size;
        d.type = a.type;
        if (!forward::readDriverArray(kQueries[kind], kind == state::kTexCoordArray ? static_cast<int>(unit) : -1,
                                      g.clientActiveTexture, d))
            return;
        // NOTE: a deleted buffer leaves its offset as a pointer: it stays refused (ArrayState::orphaned).
        const bool stillOrphaned = a.orphaned && d.buffer == 0 && d.pointer == a.pointer;
        a.enabled = d.enabled;
        a.size = d.size;
        a.type = d.type;
        a.stride = d.stride;
        a.pointer = d.pointer;
        a.buffer = d.buffer;
        a.orphaned = stillOrphaned;
    };
    for (int kind = 0; kind < state::kArrayKinds; ++kind) read(kind, 0, g.arrays[static_cast<std::size_t>(kind)]);
    for (GLuint u = 1; u < state::kMaxTextureCoords; ++u) read(state::kTexCoordArray, u, g.texCoord(u));
}

GLenum resolveSources(Context& c, DrawSources& out, BufferMaps* maps) {
    // NOTE: never between the driver's own glBegin and glEnd (beginPassthrough read them first).
    if (c.client.staleArrays && c.backend == GLSHIM_BACKEND_FORWARD && c.backendImpl && !c.passthroughBegin)
        refreshArrays(c);
    const auto& arrays = c.client.vertexArray.arrays;
    out = DrawSources{};
    struct Slot {
        int kind;
        unsigned bit;
        ResolvedArray* dst;
    };
    const Slot slots[] = {
        {state::kVertexArray, 0, &out.position},
        {state::kNormalArray, kAttrNormal, &out.normal},
        {state::kColorArray, kAttrColor, &out.color},
        {state::kSecondaryColorArray, kAttrSecondaryColor, &out.secondaryColor},
        {state::kTexCoordArray, kAttrTexCoord, &out.texCoord},
        {state::kEdgeFlagArray, kAttrEdgeFlag, &out.edgeFlag},
    };
    // NOTE: the index and fog coordinate arrays are not read: nothing downstream uses them.
    for (const Slot& s : slots) {
        const ArrayState& a = arrays[static_cast<std::size_t>(s.kind)];
        if (!a.enabled) continue;
        if (const GLenum err = resolveArray(c, a, *s.dst, maps)) return err;
        out.limit = std::min(out.limit, s.dst->count);
        if (s.kind == state::kVertexArray)
            out.vertex = true;
        else
            out.attribs |= s.bit;
    }
    return GL_NO_ERROR;
}

void gatherVertices(const Context& c, const DrawSources& s, const std::uint32_t* idx, std::uint64_t first,
                    std::size_t n, geometry::SoaBatch& out) {
    const state::CurrentGroup& cur = c.current;
    {
        std::vector<float>* const cols[4] = {&out.px, &out.py, &out.pz, &out.pw};
        const float none[4] = {0.0f, 0.0f, 0.0f, 1.0f};
        attribute<4, false>(s.vertex, s.position, idx, first, n, cols, none, none);
    }
    {
        std::vector<float>* const cols[3] = {&out.nx, &out.ny, &out.nz};
        const float current[3] = {cur.normal.x, cur.normal.y, cur.normal.z};
        attribute<3, true>((s.attribs & kAttrNormal) != 0, s.normal, idx, first, n, cols, current, current);
    }
    {
        std::vector<float>* const cols[4] = {&out.cr, &out.cg, &out.cb, &out.ca};
        const float current[4] = {cur.color.r, cur.color.g, cur.color.b, cur.color.a};
        const float defaults[4] = {0.0f, 0.0f, 0.0f, 1.0f};
        attribute<4, true>((s.attribs & kAttrColor) != 0, s.color, idx, first, n, cols, current, defaults);
    }
    {
        std::vector<float>* const cols[4] = {&out.sr, &out.sg, &out.sb, &out.sa};
        const glm::vec4& sc = cur.secondaryColor;
        const float current[4] = {sc.r, sc.g, sc.b, sc.a};
        const float defaults[4] = {0.0f, 0.0f, 0.0f, 1.0f};
        attribute<4, true>((s.attribs & kAttrSecondaryColor) != 0, s.secondaryColor, idx, first, n, cols, current, defaults);
    }
    {
        std::vector<float>* const cols[4] = {&out.ts, &out.tt, &out.tr, &out.tq};
        const glm::vec4& tc = cur.texCoord;
        const float current[4] = {tc.s, tc.t, tc.p, tc.q};
        const float defaults[4] = {0.0f, 0.0f, 0.0f, 1.0f};
        attribute<4, false>((s.attribs & kAttrTexCoord) != 0, s.texCoord, idx, first, n, cols, current, defaults);
    }
    out.edge.resize(n);
    if (s.attribs & kAttrEdgeFlag) {
        const ResolvedArray& a = s.edgeFlag;
        for (std::size_t i = 0; i < n; ++i) {
            const std::uint64_t e = idx ? idx[i] : first + i;
            out.edge[i] = a.base[e * a.stride] != GL_FALSE ? 1 : 0;
        }
    } else {
        std::fill(out.edge.begin(), out.edge.end(), cur.edgeFlag ? 1 : 0);
    }
}

namespace {

// An enabled array's N components into columns of `cols` (grown, never shrunk or refilled);
// missing components are `defaults`.
template <int N, bool Normalized>
geometry::Columns<N> columnsOf(const ResolvedArray& a, const std::uint32_t* idx, std::uint64_t first, std::size_t n,
                               std::vector<float>* const (&cols)[N], const float (&defaults)[N]) {
    geometry::Columns<N> out;
    float* dst[N];
    for (std::size_t k = 0; k < N; ++k) {
        if (cols[k]->size() < n) cols[k]->resize(n);
        dst[k] = cols[k]->data();
        out.col[k] = dst[k];
    }
    for (std::size_t k = static_cast<std::size_t>(a.size); k < N; ++k) std::fill_n(dst[k], n, defaults[k]);
    gather<Normalized>(a, idx, first, n, dst);
    return out;
}

// An array of n floats per element, packed (stride n floats), aligned and read in order.
bool packedFloats(const ResolvedArray& a, int n, const std::uint32_t* idx) {
    return !idx && a.type == GL_FLOAT && a.size == n && a.stride == static_cast<std::size_t>(n) * sizeof(GLfloat) &&
           reinterpret_cast<std::uintptr_t>(a.base) % alignof(GLfloat) == 0;
}

// Such an array from element `first` on, as strided columns over its own memory.
template <int N>
geometry::Columns<N> inPlace(const ResolvedArray& a, std::uint64_t first) {
    geometry::Columns<N> out;
    const auto* p = reinterpret_cast<const float*>(a.base + first * a.stride);
    for (int k = 0; k < N; ++k) out.col[k] = p + k;
    out.stride = N;
    return out;
}

template <int N>
geometry::Columns<N> sharedValue(const float (&v)[N]) {
    geometry::Columns<N> out;
    for (int k = 0; k < N; ++k) out.value[k] = v[k];
    return out;
}

// An attribute the evaluators read: the current value when its array is disabled, else the
// program's packed array in place (when allowed), else gathered columns.
template <int N>
geometry::Columns<N> evaluatorInput(bool enabled, bool inPlaceOk, const ResolvedArray& a, const std::uint32_t* idx,
                                    std::uint64_t first, std::size_t n, std::vector<float>* const (&cols)[N],
                                    const float (&current)[N], const float (&defaults)[N]) {
    if (!enabled) return sharedValue(current);
    if (inPlaceOk && packedFloats(a, N, idx)) return inPlace<N>(a, first);
    return columnsOf<N, true>(a, idx, first, n, cols, defaults);
}

}  // namespace

geometry::SoaView gatherColumns(const Context& c, const DrawSources& s, const std::uint32_t* idx, std::uint64_t first,
                                std::size_t n, geometry::SoaBatch& out, EvaluatorInputs only) {
    const state::CurrentGroup& cur = c.current;
    geometry::SoaView v;
    v.count = n;
    const float none[4] = {0.0f, 0.0f, 0.0f, 1.0f};
    {
        std::vector<float>* const cols[4] = {&out.px, &out.py, &out.pz, &out.pw};
        if (s.vertex && only.inPlace && packedFloats(s.position, 4, idx)) {
            v.position = inPlace<4>(s.position, first);
        } else if (s.vertex && !only.positionXyz && !packedType(s.position.type)) {
            if (out.pw.size() < n) out.pw.resize(n);
            float* w = out.pw.data();
            if (s.position.size < 4) {
                std::fill_n(w, n, 1.0f);
            } else {
                // The w component alone, as a one-component array at the same stride.
                ResolvedArray a = s.position;
                a.base += 3 * typeSize(a.type);
                a.size = 1;
                gather<false>(a, idx, first, n, &w);
            }
            v.position.col[3] = w;
        } else if (s.vertex) {
            v.position = columnsOf<4, false>(s.position, idx, first, n, cols, none);
        } else {
            // Positions are always columns (the pipeline reads them per vertex).
            for (std::size_t k = 0; k < 4; ++k) {
                if (cols[k]->size() < n) cols[k]->resize(n);
                std::fill_n(cols[k]->data(), n, none[k]);
                v.position.col[k] = cols[k]->data();
            }
        }
    }
    {
        std::vector<float>* const cols[3] = {&out.nx, &out.ny, &out.nz};
        const float current[3] = {cur.normal.x, cur.normal.y, cur.normal.z};
        v.normal = evaluatorInput((s.attribs & kAttrNormal) != 0, only.inPlace, s.normal, idx, first, n, cols, current, current);
    }
    {
        std::vector<float>* const cols[4] = {&out.cr, &out.cg, &out.cb, &out.ca};
        const float current[4] = {cur.color.r, cur.color.g, cur.color.b, cur.color.a};
        v.color = evaluatorInput((s.attribs & kAttrColor) != 0, only.inPlace, s.color, idx, first, n, cols, current, none);
    }
    {
        std::vector<float>* const cols[4] = {&out.sr, &out.sg, &out.sb, &out.sa};
        const glm::vec4& sc = cur.secondaryColor;
        const float current[4] = {sc.r, sc.g, sc.b, sc.a};
        v.secondaryColor = (s.attribs & kAttrSecondaryColor)
                               ? columnsOf<4, true>(s.secondaryColor, idx, first, n, cols, none)
                               : sharedValue(current);
    }
    {
        std::vector<float>* const cols[4] = {&out.ts, &out.tt, &out.tr, &out.tq};
        const glm::vec4& tc = cur.texCoord;
        const float current[4] = {tc.s, tc.t, tc.p, tc.q};
        v.texCoord = (s.attribs & kAttrTexCoord) && only.texCoordAndEdge ? columnsOf<4, false>(s.texCoord, idx, first, n, cols, none)
                                                                          : sharedValue(current);
    }
    if ((s.attribs & kAttrEdgeFlag) && only.texCoordAndEdge) {
        if (out.edge.size() < n) out.edge.resize(n);
        const ResolvedArray& a = s.edgeFlag;
        for (std::size_t i = 0; i < n; ++i) {
            const std::uint64_t e = idx ? idx[i] : first + i;
            out.edge[i] = a.base[e * a.stride] != GL_FALSE ? 1 : 0;
        }
        v.edge = out.edge.data();
    } else {
        v.edgeValue = cur.edgeFlag;
    }
    return v;
}

std::size_t indexSize(GLenum type) {
    switch (type) {
        case GL_UNSIGNED_BYTE: return 1;
        case GL_UNSIGNED_SHORT: return 2;
        case GL_UNSIGNED_INT: return 4;
        default: return 0;
    }
}

namespace {
template <typename T>
std::uint32_t readTyped(const void* src, std::size_t count, std::uint32_t* out) {
    const auto* p = static_cast<const std::uint8_t*>(src);
    std::uint32_t maxValue = 0;
    for (std::size_t i = 0; i < count; ++i) {
        T v;
        std::memcpy(&v, p + i * sizeof(T), sizeof(T));
        out[i] = v;
        maxValue = std::max<std::uint32_t>(maxValue, v);
    }
    return maxValue;
}
}  // namespace

std::uint32_t readIndices(GLenum type, const void* src, std::size_t count, std::uint32_t* out) {
    switch (type) {
        case GL_UNSIGNED_BYTE: return readTyped<GLubyte>(src, count, out);
        case GL_UNSIGNED_SHORT: return readTyped<GLushort>(src, count, out);
        default: return readTyped<GLuint>(src, count, out);
    }
}

void compactIndices(std::vector<std::uint32_t>& indices, std::vector<std::uint32_t>& unique) {
    unique.clear();
    if (indices.empty()) return;
    const auto [lo, hi] = std::minmax_element(indices.begin(), indices.end());
    const std::uint32_t minValue = *lo;
    const std::uint64_t range = static_cast<std::uint64_t>(*hi) - minValue + 1;
    constexpr std::uint32_t kUnused = 0xFFFFFFFFu;
    if (range <= 2 * static_cast<std::uint64_t>(indices.size()) + 4096) {
        // Dense: a lookup table over [min, max].
        std::vector<std::uint32_t> table(static_cast<std::size_t>(range), kUnused);
        for (const std::uint32_t v : indices) table[v - minValue] = 0;
        for (std::size_t j = 0; j < table.size(); ++j) {
            if (table[j] == kUnused) continue;
            table[j] = static_cast<std::uint32_t>(unique.size());
            unique.push_back(minValue + static_cast<std::uint32_t>(j));
        }
        for (std::uint32_t& v : indices) v = table[v - minValue];
        return;
    }
    // Sparse: sort the distinct values and search.
    unique = indices;
    std::sort(unique.begin(), unique.end());
    unique.erase(std::unique(unique.begin(), unique.end()), unique.end());
    for (std::uint32_t& v : indices)
        v = static_cast<std::uint32_t>(std::lower_bound(unique.begin(), unique.end(), v) - unique.begin());
}

}  // namespace glshim::api
