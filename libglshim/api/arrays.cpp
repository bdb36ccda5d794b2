// Vertex arrays: pointers, client enables, glInterleavedArrays, glArrayElement, the draw calls and the client attribute stack (GL 2.1 §2.8, §6.1.15, §5.4).
#include "api/arrays.hpp"

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <limits>
#include <new>
#include <optional>
#include <stdexcept>
#include <vector>

#include "api/array_fetch.hpp"
#include "api/lists.hpp"
#include "api/passthrough.hpp"
#include "api/forwarding.hpp"
#include "backends/forward/passthrough.hpp"
#include "support/log.hpp"

namespace glshim::api {

// Adjacency modes exist from GL 3.2 on: over a driver of that version. glshim's own GL (the
// capture and null backends) is GL 2.1, where they are GL_INVALID_ENUM.
bool adjacencyAllowed(Context& c) {
    if (!c.driver()) return false;
    static constinit forward::Proc<const GLubyte* (*)(GLenum)> getString("glGetString");
    const auto gs = getString.get();
    const char* v = gs ? reinterpret_cast<const char*>(gs(GL_VERSION)) : nullptr;
    int major = 0, minor = 0;
    return v && std::sscanf(v, "%d.%d", &major, &minor) == 2 && (major > 3 || (major == 3 && minor >= 2));
}

namespace {

using state::ArrayState;

// NOTE: on the forward backend the driver keeps the program's client arrays (those of every
// vertex array object): glshim's copy is read back from it where it changed (refreshArrays), so
// a draw glshim does not light reaches the driver with the arrays the program gave.
bool driverArrays(const Context& c) { return c.backend == GLSHIM_BACKEND_FORWARD && c.backendImpl; }

// The arrays a client-array command may change, as stale bits (kind −1: all of them).
void markStale(Context& c, int kind) {
    c.client.staleArrays |= kind < 0 ? state::kAllArraysStale : state::staleBit(kind, c.client.vertexArray.clientActiveTexture);
}

void freshArrays(Context& c) {
    if (c.client.staleArrays && driverArrays(c)) refreshArrays(c);
}

// Recommendations only (glGet MAX_ELEMENTS_VERTICES / _INDICES): glshim draws any count.
constexpr int kMaxElementsVertices = 65536;
constexpr int kMaxElementsIndices = 65536;

// DrawArrays longer than this stream through a chunk of this many vertices (bounded memory),
// large enough for the pipeline to split it across threads.
constexpr std::size_t kStreamVertices = kernels::kParallelVertices;

// Table 2.4: the types each array accepts.
bool legalType(int kind, GLenum type) {
    switch (kind) {
        case state::kVertexArray:
        case state::kTexCoordArray:
            return type == GL_SHORT || type == GL_INT || type == GL_FLOAT || type == GL_DOUBLE;
        case state::kNormalArray:
            return type == GL_BYTE || type == GL_SHORT || type == GL_INT || type == GL_FLOAT || type == GL_DOUBLE;
        case state::kColorArray:
        case state::kSecondaryColorArray:
            return type == GL_BYTE || type == GL_UNSIGNED_BYTE || type == GL_SHORT || type == GL_UNSIGNED_SHORT ||
                   type == GL_INT || type == GL_UNSIGNED_INT || type == GL_FLOAT || type == GL_DOUBLE;
        case state::kIndexArray:
            return type == GL_UNSIGNED_BYTE || type == GL_SHORT || type == GL_INT || type == GL_FLOAT ||
                   type == GL_DOUBLE;
        case state::kFogCoordArray: return type == GL_FLOAT || type == GL_DOUBLE;
        case state::kEdgeFlagArray: return type == GL_UNSIGNED_BYTE;  // GLboolean, implied by the command
        default: return false;
    }
}

// Table 2.4: the sizes each array accepts.
bool legalSize(int kind, GLint size) {
    switch (kind) {
        case state::kVertexArray: return size >= 2 && size <= 4;
        case state::kTexCoordArray: return size >= 1 && size <= 4;
        case state::kColorArray: return size == 3 || size == 4;
        case state::kSecondaryColorArray: return size == 3;
        case state::kNormalArray: return size == 3;
        default: return size == 1;  // index, fog coordinate, edge flag
    }
}

// Records a pointer with the ARRAY_BUFFER binding of this moment (GL 2.1 §2.9.1).
void setPointer(Context& c, int kind, GLint size, GLenum type, GLsizei stride, const void* ptr) {
    ArrayState& a = c.client.vertexArray.array(kind);
    a.size = size;
    a.type = type;
    a.stride = stride;
    a.pointer = ptr;
    a.buffer = c.client.vertexArray.arrayBuffer;
    if (c.driver()) {
        // The driver's binding (its buffer objects), as the core backend's arrays record it.
        GLint name = 0;
        c.driver()->getIntegerv(GL_ARRAY_BUFFER_BINDING, &name);
        a.buffer = static_cast<GLuint>(name);
    }
    a.orphaned = false;
}

// NOTE: client-state commands execute immediately, even while a list is being compiled
// (GL 2.1 §5.4).
void arrayPointer(int kind, GLint size, GLenum type, GLsizei stride, const void* ptr) {
    Context* c = ctxOutsideBeginEnd();
    if (!c) return;
    // The order of the checks is Mesa's: stride, type, size.
    if (stride < 0) return c->setError(GL_INVALID_VALUE);
    if (!legalType(kind, type)) return c->setError(GL_INVALID_ENUM);
    if (!legalSize(kind, size)) return c->setError(GL_INVALID_VALUE);
    setPointer(*c, kind, size, type, stride, ptr);
}

// The array of a client capability, or -1.
int clientCap(GLenum cap) {
    switch (cap) {
        case GL_VERTEX_ARRAY: return state::kVertexArray;
        case GL_NORMAL_ARRAY: return state::kNormalArray;
        case GL_COLOR_ARRAY: return state::kColorArray;
        case GL_SECONDARY_COLOR_ARRAY: return state::kSecondaryColorArray;
        case GL_INDEX_ARRAY: return state::kIndexArray;
        case GL_TEXTURE_COORD_ARRAY: return state::kTexCoordArray;
        case GL_FOG_COORD_ARRAY: return state::kFogCoordArray;
        case GL_EDGE_FLAG_ARRAY: return state::kEdgeFlagArray;
        default: return -1;
    }
}

// The array of a glGetPointerv pname, or -1.
int pointerPname(GLenum pname) {
    switch (pname) {
        case GL_VERTEX_ARRAY_POINTER: return state::kVertexArray;
        case GL_NORMAL_ARRAY_POINTER: return state::kNormalArray;
        case GL_COLOR_ARRAY_POINTER: return state::kColorArray;
        case GL_SECONDARY_COLOR_ARRAY_POINTER: return state::kSecondaryColorArray;
        case GL_INDEX_ARRAY_POINTER: return state::kIndexArray;
        case GL_TEXTURE_COORD_ARRAY_POINTER: return state::kTexCoordArray;
        case GL_FOG_COORD_ARRAY_POINTER: return state::kFogCoordArray;
        case GL_EDGE_FLAG_ARRAY_POINTER: return state::kEdgeFlagArray;
        default: return -1;
    }
}

void setClientState(GLenum cap, bool value) {
    Context* c = ctxOutsideBeginEnd();
    if (!c) return;
    if (cap == GL_PRIMITIVE_RESTART_NV) c->primitiveRestartUsed |= state::kRestartNV;
    const int kind = clientCap(cap);
    if (kind < 0) return c->setError(GL_INVALID_ENUM);
    c->client.vertexArray.array(kind).enabled = value;
}

void getPointer(GLenum pname, void** params) {
    Context* c = ctxOutsideBeginEnd();
    if (!c) return;
    const int kind = pointerPname(pname);
    if (kind < 0) return c->setError(GL_INVALID_ENUM);
    if (!params) return c->setError(GL_INVALID_VALUE);
    *params = const_cast<void*>(c->client.vertexArray.array(kind).pointer);
}

// Table 2.5: one interleaved format.
struct InterleavedFormat {
    GLenum format;
    bool et, ec, en;  // texture coordinates, color, normal present
    GLint st, sc, sv;
    GLenum tc;  // color type
    int pc, pn, pv, s;  // byte offsets of color, normal, vertex; element size
};

constexpr int kF = static_cast<int>(sizeof(GLfloat));
constexpr int kC = kF * ((4 + kF - 1) / kF);  // 4 unsigned bytes, rounded up to a multiple of f
constexpr InterleavedFormat kInterleaved[] = {
    {GL_V2F, false, false, false, 0, 0, 2, 0, 0, 0, 0, 2 * kF},
    {GL_V3F, false, false, false, 0, 0, 3, 0, 0, 0, 0, 3 * kF},
    {GL_C4UB_V2F, false, true, false, 0, 4, 2, GL_UNSIGNED_BYTE, 0, 0, kC, kC + 2 * kF},
    {GL_C4UB_V3F, false, true, false, 0, 4, 3, GL_UNSIGNED_BYTE, 0, 0, kC, kC + 3 * kF},
    {GL_C3F_V3F, false, true, false, 0, 3, 3, GL_FLOAT, 0, 0, 3 * kF, 6 * kF},
    {GL_N3F_V3F, false, false, true, 0, 0, 3, 0, 0, 0, 3 * kF, 6 * kF},
    {GL_C4F_N3F_V3F, false, true, true, 0, 4, 3, GL_FLOAT, 0, 4 * kF, 7 * kF, 10 * kF},
    {GL_T2F_V3F, true, false, false, 2, 0, 3, 0, 0, 0, 2 * kF, 5 * kF},
    {GL_T4F_V4F, true, false, false, 4, 0, 4, 0, 0, 0, 4 * kF, 8 * kF},
    {GL_T2F_C4UB_V3F, true, true, false, 2, 4, 3, GL_UNSIGNED_BYTE, 2 * kF, 0, kC + 2 * kF, kC + 5 * kF},
    {GL_T2F_C3F_V3F, true, true, false, 2, 3, 3, GL_FLOAT, 2 * kF, 0, 5 * kF, 8 * kF},
    {GL_T2F_N3F_V3F, true, false, true, 2, 0, 3, 0, 0, 2 * kF, 5 * kF, 8 * kF},
    {GL_T2F_C4F_N3F_V3F, true, true, true, 2, 4, 3, GL_FLOAT, 2 * kF, 6 * kF, 9 * kF, 12 * kF},
    {GL_T4F_C4F_N3F_V4F, true, true, true, 4, 4, 4, GL_FLOAT, 4 * kF, 8 * kF, 11 * kF, 15 * kF},
};

// pointer + offset without pointer arithmetic (the pointer may be a buffer offset, even 0).
const void* offsetPointer(const void* p, int offset) {
    return reinterpret_cast<const void*>(reinterpret_cast<std::uintptr_t>(p) + static_cast<std::uintptr_t>(offset));
}

// ---- Draws ---------------------------------------------------------------------------------

// An error of a draw command: raised when the command executes, so a list being compiled
// records it (GL 2.1 §5.4: "errors are generated when the list is executed").
void drawError(Context& c, GLenum err) {
    if (recordCommand(c, [err](Context& cc) { cc.setError(err); })) return;
    c.setError(err);
}

bool validMode(GLenum mode) { return mode <= GL_POLYGON; }

bool adjacencyMode(GLenum mode) { return mode >= GL_LINES_ADJACENCY && mode <= GL_TRIANGLE_STRIP_ADJACENCY; }

// The primitives an adjacency mode draws without a geometry shader (GL 3.2 compatibility §2.6.1:
// "the adjacent vertices are ignored"): the base mode, and the sequence's main vertices `at(i)`
// of i < n in the order that mode draws them. Lines: vertices 1 and 2 of each four; a line
// strip: vertices 1 … n−2; triangles: 0, 2, 4 of each six; a triangle strip: the even vertices
// 0 … 2(T+1) of its T = ⌊(n−4)/2⌋ triangles, whose strip order and provoking vertex (Table 2.12)
// are those of GL_TRIANGLE_STRIP over them.
template <typename At>
GLenum mainVertices(GLenum mode, std::size_t n, At at, std::vector<std::uint32_t>& out) {
    out.clear();
    switch (mode) {
        case GL_LINES_ADJACENCY:
            for (std::size_t i = 0; i + 4 <= n; i += 4) out.insert(out.end(), {at(i + 1), at(i + 2)});
            return GL_LINES;
        case GL_LINE_STRIP_ADJACENCY:
            for (std::size_t i = 1; n >= 4 && i + 1 < n; ++i) out.push_back(at(i));
            return GL_LINE_STRIP;
        case GL_TRIANGLES_ADJACENCY:
            for (std::size_t i = 0; i + 6 <= n; i += 6) out.insert(out.end(), {at(i), at(i + 2), at(i + 4)});
            return GL_TRIANGLES;
        default:  // GL_TRIANGLE_STRIP_ADJACENCY
            if (n >= 6)
                for (std::size_t i = 0; i <= 2 * ((n - 4) / 2 + 1); i += 2) out.push_back(at(i));
            return GL_TRIANGLE_STRIP;
    }
}

bool vertexArrayEnabled(const Context& c) { return c.client.vertexArray.arrays[state::kVertexArray].enabled; }

// Runs a draw body; running out of memory is GL_OUT_OF_MEMORY, never an exception through the C ABI.
// A draw the pipeline had begun is abandoned (a draw call is never inside glBegin … glEnd).
template <typename F>
void guarded(Context& c, F&& body) {
    if (!withoutThrowing(c, body) && !c.insideBeginEnd) c.pipeline.abandon();
}

// DrawArrays once its arguments are valid (count ≥ 0, first ≥ 0, mode valid).
// A draw that draws nothing still fails between glBegin and glEnd when a list runs it
// (GL 2.1 §2.6.3).
void recordEmptyDraw(Context& c) {
    recordCommand(c, [](Context& cc) {
        if (cc.insideBeginEnd) cc.setError(GL_INVALID_OPERATION);
    });
}

void drawElementRun(Context& c, GLenum mode, std::vector<std::uint32_t> idx, DrawSources& s, BufferMaps& maps,
                    GLint baseVertex);

void drawArrays(Context& c, GLenum mode, GLint first, GLsizei count) {
    // NOTE: without the vertex array no primitives are generated (GL 2.1 §2.8), and nothing is
    // read.
    freshArrays(c);
    if (count == 0 || !vertexArrayEnabled(c)) return recordEmptyDraw(c);
    BufferMaps maps(c.driver());
    DrawSources s;
    if (const GLenum err = resolveSources(c, s, &maps)) return drawError(c, err);
    const std::uint64_t base = static_cast<std::uint64_t>(first);
    const std::size_t n = static_cast<std::size_t>(count);
    if (base + n - 1 >= s.limit) return drawError(c, GL_INVALID_OPERATION);  // past a buffer's end
    if (adjacencyMode(mode)) {
        // Drawn as the indexed draw of its main vertices (each lit once).
        std::vector<std::uint32_t> idx;
        const GLenum drawn = mainVertices(mode, n, [base](std::size_t i) { return static_cast<std::uint32_t>(base + i); }, idx);
        if (idx.empty()) return recordEmptyDraw(c);
        return drawElementRun(c, drawn, std::move(idx), s, maps, 0);
    }
    if (compiling(c)) {
        // Dereferenced now; the list keeps the vertices (GL 2.1 §5.4), and the attributes it
        // carries.
        api::CarriedColumns carried;
        captureCarried(c, &maps, base, nullptr, n, carried);
        const bool recorded = recordGeometry(
            c, mode, n, [&](std::size_t at, std::size_t m, geometry::SoaBatch& out) { gatherVertices(c, s, nullptr, base + at, m, out); },
            s.attribs, std::move(carried));
        maps.release();
        if (recorded) return;
        resolveSources(c, s, &maps);  // GL_COMPILE_AND_EXECUTE: drawn as outside a list
    }
    // Columns of the enabled arrays only, reused from draw to draw (bounded: one chunk).
    thread_local geometry::SoaBatch columns;
    if (c.pipeline.drawsDirect(c, mode, n)) {
        // The driver reads the program's own arrays; glshim only lights (backends::DirectDraw).
        backends::DirectDraw d;
        d.mode = mode;
        d.first = static_cast<std::size_t>(base);
        d.count = n;
        d.programEdgeFlag = c.current.edgeFlag;
        return c.pipeline.drawDirect(
            c, d,
            [&](std::size_t at, std::size_t m, bool xyz) {
                // The buffers are mapped again for each part (released before the driver draws it).
                if (!maps.holding()) resolveSources(c, s, &maps);
                return gatherColumns(c, s, nullptr, base + at, m, columns, {xyz, true, false});
            },
            [&] { maps.release(); });
    }
    // NOTE: glshim's own assembly draws from glshim's arrays, so the program's buffers may stay
    // mapped until it ends: its texture coordinates of units 1 …, fog coordinates and normals are
    // read from them (ArrayExtras).
    ArrayExtras extras;
    extras.first = base;
    extras.resolve(c, &maps, c.texgenUsed);
    const backends::ExtraAttributes* carried = extras.mask ? &extras : nullptr;
    if (n <= kStreamVertices) return c.pipeline.drawBatch(c, mode, gatherColumns(c, s, nullptr, base, n, columns), carried);
    // Long draws stream through one bounded chunk; the pipeline still sees one primitive sequence.
    c.pipeline.begin(c, mode, false, carried);
    for (std::size_t done = 0; done < n;) {
        const std::size_t m = std::min(kStreamVertices, n - done);
        geometry::SoaView v = gatherColumns(c, s, nullptr, base + done, m, columns);
        v.serialBase = static_cast<std::uint32_t>(done);
        c.pipeline.submit(c, v);
        done += m;
    }
    c.pipeline.end(c);
}

// The program's element array buffer: glshim's own, or (backends over a driver) the driver's
// binding of the current vertex array object.
GLuint elementArrayBuffer(Context& c) {
    if (!c.driver()) return c.client.vertexArray.elementArrayBuffer;
    GLint name = 0;
    c.driver()->getIntegerv(GL_ELEMENT_ARRAY_BUFFER_BINDING, &name);
    return static_cast<GLuint>(name);
}

// The restart index of a draw of index `type` when primitive restart is on (GL 3.1 §2.8.1,
// GL 4.3's fixed index, NV_primitive_restart), asked of the driver where the program enabled
// one of them; false when it is off.
bool restartIndex(Context& c, GLenum type, std::uint32_t* index) {
    const unsigned used = c.primitiveRestartUsed;
    if (!used || !c.driver()) return false;
    GLboolean on = GL_FALSE;
    GLint value = 0;
    if ((used & state::kRestartFixed) && c.driver()->isEnabledCap(GL_PRIMITIVE_RESTART_FIXED_INDEX, &on) && on) {
        *index = type == GL_UNSIGNED_BYTE ? 0xFFu : type == GL_UNSIGNED_SHORT ? 0xFFFFu : 0xFFFFFFFFu;
        return true;
    }
    if ((used & state::kRestart) && c.driver()->isEnabledCap(GL_PRIMITIVE_RESTART, &on) && on &&
        c.driver()->getIntegerv(GL_PRIMITIVE_RESTART_INDEX, &value)) {
        *index = static_cast<std::uint32_t>(value);
        return true;
    }
    if ((used & state::kRestartNV) && c.driver()->isEnabledCap(GL_PRIMITIVE_RESTART_NV, &on) && on &&
        c.driver()->getIntegerv(GL_PRIMITIVE_RESTART_INDEX_NV, &value)) {
        *index = static_cast<std::uint32_t>(value);
        return true;
    }
    return false;
}

// Indices `idx` (element values) drawn in parts of kIndexPart: each part's vertices are
// gathered and lit once (a vertex in two parts twice), so what the draw needs beside the
// program's arrays is bounded by the part, not by the draw. Carried attributes (texture units
// 1 …, fog coordinates) are fetched by serial when the assembly hands vertices on: the serials
// run over the parts' vertices in order (`serials`, 4 bytes each).
void drawElementParts(Context& c, GLenum mode, const std::vector<std::uint32_t>& idx, DrawSources& s, BufferMaps& maps) {
    geometry::SoaBatch batch;
    ArrayExtras extras;
    extras.resolve(c, &maps, c.texgenUsed);
    drawIndexParts(c, mode, false, idx.data(), idx.size(), extras, [&](const std::vector<std::uint32_t>& unique) {
        return gatherColumns(c, s, unique.data(), 0, unique.size(), batch);
    });
}

// The indices `idx` (element values) as one primitive sequence of `mode`: each referenced vertex
// is fetched and lit once, primitives follow the remapped indices; a list keeps it in that form.
// `baseVertex` is added to every index first (ARB_draw_elements_base_vertex, GL 3.2 §2.8.3).
void drawElementRun(Context& c, GLenum mode, std::vector<std::uint32_t> idx, DrawSources& s, BufferMaps& maps,
                    GLint baseVertex) {
    if (adjacencyMode(mode)) {
        std::vector<std::uint32_t> main;
        mode = mainVertices(mode, idx.size(), [&idx](std::size_t i) { return idx[i]; }, main);
        idx = std::move(main);
    }
    if (idx.empty()) return;
    if (baseVertex != 0) {
        const auto [lo, hi] = std::minmax_element(idx.begin(), idx.end());
        // NOTE: glshim guard: an index that the base vertex takes below 0 or past 2^32 − 1 names
        // no vertex (GL leaves it undefined); as an index past a buffer's end, nothing is drawn.
        const std::int64_t first = std::int64_t{*lo} + baseVertex, last = std::int64_t{*hi} + baseVertex;
        if (first < 0 || last > std::int64_t{UINT32_MAX}) return drawError(c, GL_INVALID_OPERATION);
        for (std::uint32_t& i : idx) i = static_cast<std::uint32_t>(std::int64_t{i} + baseVertex);
    }
    const std::uint32_t maxIndex = *std::max_element(idx.begin(), idx.end());
    if (maxIndex >= s.limit) return drawError(c, GL_INVALID_OPERATION);  // an index past a buffer's end
    if (!compiling(c) && idx.size() > kIndexPart) return drawElementParts(c, mode, idx, s, maps);
    geometry::SoaBatch batch;
    std::vector<std::uint32_t> unique;
    compactIndices(idx, unique);
    if (compiling(c)) {
        api::CarriedColumns carried;
        captureCarried(c, &maps, 0, unique.data(), unique.size(), carried);
        // A list keeps the draw in the same form, so its replays light each vertex once too.
        if (recordIndexedGeometry(
                c, mode, unique.size(),
                [&](std::size_t at, std::size_t m, geometry::SoaBatch& out) { gatherVertices(c, s, unique.data() + at, 0, m, out); },
                idx, s.attribs, std::move(carried)))
            return;
        // GL_COMPILE_AND_EXECUTE: drawn as outside a list
        if (idx.size() > kIndexPart) {
            for (std::uint32_t& i : idx) i = unique[i];  // the element values again
            return drawElementParts(c, mode, idx, s, maps);
        }
    }
    ArrayExtras extras;
    extras.elements = unique.data();
    extras.resolve(c, &maps, c.texgenUsed);
    c.pipeline.drawIndexed(c, mode, gatherColumns(c, s, unique.data(), 0, unique.size(), batch), idx.data(),
                           idx.size(), false, extras.mask ? &extras : nullptr);
}

// DrawElements once its arguments are valid (count ≥ 0, mode and type valid); `baseVertex` as
// DrawElementsBaseVertex adds it (after the restart comparison, GL 3.2 §2.8.3).
void drawElements(Context& c, GLenum mode, GLsizei count, GLenum type, const void* indices, GLint baseVertex = 0) {
    freshArrays(c);
    if (count == 0 || !vertexArrayEnabled(c)) return recordEmptyDraw(c);
    const std::size_t n = static_cast<std::size_t>(count);
    const std::size_t bytes = n * indexSize(type);
    // Allocated once the indices are known to exist: a count past the buffer's end costs nothing.
    std::vector<std::uint32_t> idx;
    BufferMaps maps(c.driver());
    if (const GLuint name = elementArrayBuffer(c)) {
        // The indices pointer is an offset into the element array buffer (GL 2.1 §2.9.2).
        const std::uint8_t* data = nullptr;
        std::size_t size = 0;
        if (const auto it = c.client.buffers.find(name); it != c.client.buffers.end()) {
            if (it->second.mapped) return drawError(c, GL_INVALID_OPERATION);
            data = it->second.data.data();
            size = it->second.data.size();
        } else {
            bool busy = false;
            data = maps.map(name, &size, &busy);
            if (busy) return drawError(c, GL_INVALID_OPERATION);
        }
        const std::uintptr_t offset = reinterpret_cast<std::uintptr_t>(indices);
        if (!data || offset > size || size - offset < bytes) return drawError(c, GL_INVALID_OPERATION);
        idx.resize(n);
        readIndices(type, data + offset, n, idx.data());
        maps.release();
    } else if (!indices) {
        return drawError(c, GL_INVALID_VALUE);  // a glshim guard, as for NULL v-form pointers
    }
    DrawSources s;
    if (const GLenum err = resolveSources(c, s, &maps)) return drawError(c, err);
    if (!elementArrayBuffer(c)) {
        // The program's own indices are copied only once the draw is known to read them.
        idx.resize(n);
        readIndices(type, indices, n, idx.data());
    }
    std::uint32_t restart = 0;
    if (!restartIndex(c, type, &restart)) return drawElementRun(c, mode, std::move(idx), s, maps, baseVertex);
    // NOTE: the restart index ends one primitive sequence and starts the next; it is never a vertex
    // (a list keeps the sequences as the restart state of its compilation made them).
    for (std::size_t at = 0; at < n;) {
        std::size_t end = at;
        while (end < n && idx[end] != restart) ++end;
        drawElementRun(c, mode, std::vector<std::uint32_t>(idx.begin() + static_cast<std::ptrdiff_t>(at),
                                                           idx.begin() + static_cast<std::ptrdiff_t>(end)),
                       s, maps, baseVertex);
        at = end + 1;
    }
}

// The attributes of `mask` from v become current, as glNormal/glColor/… would set them.
void applyAttribs(Context& c, const geometry::VertexIn& v, unsigned mask) {
    if (mask & kAttrNormal) c.writeNormal(v.normal);
    if (mask & kAttrColor) setCurrentColor(c, v.color);  // color material follows (GL 2.1 §2.14.3)
    if (mask & kAttrSecondaryColor) c.writeSecondaryColor(v.secondaryColor);
    if (mask & kAttrTexCoord) c.writeTexCoord(v.texCoord);
    if (mask & kAttrEdgeFlag) c.writeEdgeFlag(v.edgeFlag);
}

void arrayElement(Context& c, GLint i) {
    // NOTE: glshim guard: a negative index would read before the array (the spec says nothing).
    if (i < 0) return drawError(c, GL_INVALID_VALUE);
    if (c.passthroughBegin && !compiling(c)) {
        // The driver's own glArrayElement (every array it holds, buffer objects included, which
        // glshim may not map between glBegin and glEnd): glshim reads the current values it set
        // back at glEnd.
        flushPassthroughAttributes(c);
        c.passthroughCurrentFromDriver = true;
        return forward::driverArrayElement(i);
    }
    BufferMaps maps(c.driver());
    DrawSources s;
    if (const GLenum err = resolveSources(c, s, &maps)) return drawError(c, err);
    if (!s.vertex && s.attribs == 0) return;
    if (std::uint32_t restart = 0; c.insideBeginEnd && !c.passthroughBegin && restartIndex(c, GL_UNSIGNED_INT, &restart) &&
                                   static_cast<std::uint32_t>(i) == restart) {
        // NOTE: the restart index as an element restarts the primitive (NV_primitive_restart,
        // GL 3.1 §2.8): a list keeps the restart, not the element.
        if (recordCommand(c, [](Context& cc) { restartPrimitive(cc); })) return;
        return restartPrimitive(c);
    }
    if (static_cast<std::uint64_t>(i) >= s.limit) return drawError(c, GL_INVALID_OPERATION);
    thread_local geometry::SoaBatch one;  // reused: glArrayElement is called once per vertex
    gatherVertices(c, s, nullptr, static_cast<std::uint64_t>(i), 1, one);
    // The element's texture coordinates of units 1 … and fog coordinate (its carried attributes).
    ArrayExtras extras;
    extras.first = static_cast<std::uint64_t>(i);
    extras.resolve(c, &maps, false);
    std::array<glm::vec4, 8> carried{};
    for (unsigned bits = extras.mask; bits != 0; bits &= bits - 1) {
        const unsigned bit = bits & (~bits + 1u);
        const std::uint32_t serial = 0;
        extras.fetch(bit, &serial, 1, &carried[bit == kAttrFogCoord ? 0 : static_cast<std::size_t>(__builtin_ctz(bit) - 5)][0]);
    }
    maps.release();
    const geometry::VertexIn v = one.at(0);
    const unsigned attribs = s.attribs;
    auto applyCarried = [extras = extras.mask, carried](Context& cc) {
        for (unsigned bits = extras; bits != 0; bits &= bits - 1) {
            const unsigned bit = bits & (~bits + 1u);
            if (bit == kAttrFogCoord) cc.current.fogCoord = carried[0].x;
            else cc.current.unitTexCoords[static_cast<std::size_t>(__builtin_ctz(bit) - 6)] = carried[static_cast<std::size_t>(__builtin_ctz(bit) - 5)];
            cc.currentWritten |= bit;
        }
    };

    if (compiling(c)) {
        // Compiled as the commands it issues, with the array data dereferenced now
        // (GL 2.1 §2.8, §5.4).
        bool skip = false;
        if (extras.mask) skip = recordCommand(c, applyCarried);
        if (attribs) skip = recordAttrib(c, attribs, v, [v, attribs](Context& cc) { applyAttribs(cc, v, attribs); });
        if (s.vertex) {
            const glm::vec4 p = v.position;
            skip = recordVertex(c, p, [p](Context& cc) {
                if (cc.insideBeginEnd) submitVertex(cc, p);
            });
        }
        if (skip) return;
    }
    applyAttribs(c, v, attribs);
    applyCarried(c);
    // NOTE: outside Begin/End the vertex has no effect, as for glVertex.
    if (s.vertex && c.insideBeginEnd) submitVertex(c, v.position);
}

// The checks every draw makes first: a context, outside Begin/End, a valid mode.
Context* drawContext(GLenum mode) {
    Context* c = ctx();
    if (!c) return nullptr;
    if (c->insideBeginEnd) {
        drawError(*c, GL_INVALID_OPERATION);
        return nullptr;
    }
    if (!validMode(mode) && !(adjacencyMode(mode) && adjacencyAllowed(*c))) {
        drawError(*c, GL_INVALID_ENUM);
        return nullptr;
    }
    return c;
}

void drawArraysEntry(GLenum mode, GLint first, GLsizei count) {
    const support::NonStopFloatingPoint nonStop;  // no FP trap inside glshim (support/fp_env.hpp)
    Context* c = drawContext(mode);
    if (!c) return;
    // NOTE: a negative first is a glshim guard (GL 2.1 leaves it undefined): it would read before the arrays.
    if (count < 0 || first < 0) return drawError(*c, GL_INVALID_VALUE);
    guarded(*c, [&] { drawArrays(*c, mode, first, count); });
}

void drawElementsEntry(GLenum mode, GLsizei count, GLenum type, const void* indices) {
    const support::NonStopFloatingPoint nonStop;
    Context* c = drawContext(mode);
    if (!c) return;
    if (count < 0) return drawError(*c, GL_INVALID_VALUE);
    if (indexSize(type) == 0) return drawError(*c, GL_INVALID_ENUM);
    guarded(*c, [&] { drawElements(*c, mode, count, type, indices); });
}

void drawRangeElementsEntry(GLenum mode, GLuint start, GLuint end, GLsizei count, GLenum type, const void* indices) {
    const support::NonStopFloatingPoint nonStop;
    Context* c = drawContext(mode);
    if (!c) return;
    if (count < 0 || end < start) return drawError(*c, GL_INVALID_VALUE);
    if (indexSize(type) == 0) return drawError(*c, GL_INVALID_ENUM);
    // NOTE: [start, end] is only a promise; indices outside it are still drawn correctly.
    guarded(*c, [&] { drawElements(*c, mode, count, type, indices); });
}

void multiDrawArraysEntry(GLenum mode, const GLint* first, const GLsizei* count, GLsizei drawcount) {
    const support::NonStopFloatingPoint nonStop;
    Context* c = drawContext(mode);
    if (!c) return;
    if (drawcount < 0 || (drawcount > 0 && (!first || !count))) return drawError(*c, GL_INVALID_VALUE);
    for (GLsizei i = 0; i < drawcount; ++i)
        if (count[i] < 0 || first[i] < 0) return drawError(*c, GL_INVALID_VALUE);
    // Each is a DrawArrays of its own: a separate primitive sequence.
    for (GLsizei i = 0; i < drawcount; ++i) guarded(*c, [&] { drawArrays(*c, mode, first[i], count[i]); });
}

void multiDrawElementsEntry(GLenum mode, const GLsizei* count, GLenum type, const void* const* indices,
                            GLsizei drawcount) {
    const support::NonStopFloatingPoint nonStop;
    Context* c = drawContext(mode);
    if (!c) return;
    if (drawcount < 0 || (drawcount > 0 && (!count || !indices))) return drawError(*c, GL_INVALID_VALUE);
    for (GLsizei i = 0; i < drawcount; ++i)
        if (count[i] < 0) return drawError(*c, GL_INVALID_VALUE);
    if (indexSize(type) == 0) return drawError(*c, GL_INVALID_ENUM);
    for (GLsizei i = 0; i < drawcount; ++i)
        guarded(*c, [&] { drawElements(*c, mode, count[i], type, indices[i]); });
}

// ---- Instanced, base-vertex and indirect draws (GL 3.1–4.3 in the compatibility profile) ----
// NOTE: fixed-function vertex processing reads no instance: neither gl_InstanceID nor a generic
// attribute's divisor reaches it, and the base instance only offsets instanced attributes. A lit
// instanced draw is therefore its draw repeated once per instance, in instance order (GL 4.6
// compatibility §10.4: DrawArraysInstanced is the loop of DrawArraysOneInstance over instances).

// Runs `draw` `instances` times, in instance order, stopping at the first error it raises
// (every further instance would fail the same way). False when it stopped so.
template <typename F>
bool drawInstances(Context& c, std::uint64_t instances, F&& draw) {
    for (std::uint64_t i = 0; i < instances; ++i) {
        const GLenum before = c.error;
        guarded(c, draw);
        if (c.error != before) return false;
    }
    return true;
}

// ARB_draw_instanced and ARB_draw_indirect: "INVALID_OPERATION is generated if [these commands
// are] called during display list compilation"; nothing is compiled or executed.
bool refusedWhileCompiling(Context& c) {
    if (!compiling(c)) return false;
    c.setError(GL_INVALID_OPERATION);
    return true;
}

void drawArraysInstancedEntry(GLenum mode, GLint first, GLsizei count, GLsizei instances) {
    const support::NonStopFloatingPoint nonStop;
    Context* c = drawContext(mode);
    if (!c || refusedWhileCompiling(*c)) return;
    if (count < 0 || first < 0 || instances < 0) return drawError(*c, GL_INVALID_VALUE);
    // A draw of no vertices draws nothing however many instances it has (and reads nothing).
    const GLsizei repeats = count == 0 ? std::min<GLsizei>(instances, 1) : instances;
    drawInstances(*c, static_cast<std::uint64_t>(repeats), [&] { drawArrays(*c, mode, first, count); });
}

void drawElementsInstancedEntry(GLenum mode, GLsizei count, GLenum type, const void* indices, GLsizei instances,
                                GLint baseVertex) {
    const support::NonStopFloatingPoint nonStop;
    Context* c = drawContext(mode);
    if (!c || refusedWhileCompiling(*c)) return;
    if (count < 0 || instances < 0) return drawError(*c, GL_INVALID_VALUE);
    if (indexSize(type) == 0) return drawError(*c, GL_INVALID_ENUM);
    const GLsizei repeats = count == 0 ? std::min<GLsizei>(instances, 1) : instances;
    drawInstances(*c, static_cast<std::uint64_t>(repeats), [&] { drawElements(*c, mode, count, type, indices, baseVertex); });
}

// The vertex count glDrawTransformFeedback* draws (GL 4.0 §2.17.3: that of the last capture into
// the object `id`, on `stream`) is the driver's alone: glshim asks it with the driver's own draw
// of them as points, discarded before rasterization and counted by a GL_PRIMITIVES_GENERATED
// query (one point per vertex). Nothing when it cannot be asked that way: the program has such a
// query of its own active, or transform feedback is active (the counting draw would be
// captured), or the driver lacks the commands; the draw then goes to the driver as issued.
std::optional<std::uint64_t> capturedVertices(GLuint id, GLuint stream) {
    using namespace forward;
    static constinit Proc<void (*)(GLenum, GLenum, GLint*)> getQueryiv("glGetQueryiv");
    static constinit Proc<void (*)(GLsizei, GLuint*)> genQueries("glGenQueries");
    static constinit Proc<void (*)(GLsizei, const GLuint*)> deleteQueries("glDeleteQueries");
    static constinit Proc<void (*)(GLenum, GLuint)> beginQuery("glBeginQuery");
    static constinit Proc<void (*)(GLenum)> endQuery("glEndQuery");
    static constinit Proc<void (*)(GLuint, GLenum, GLuint64*)> getQueryObjectui64v("glGetQueryObjectui64v");
    static constinit Proc<void (*)(GLenum, GLboolean*)> getBooleanv("glGetBooleanv");
    static constinit Proc<GLboolean (*)(GLenum)> isEnabled("glIsEnabled");
    static constinit Proc<void (*)(GLenum)> enable("glEnable");
    static constinit Proc<void (*)(GLenum)> disable("glDisable");
    static constinit Proc<void (*)(GLenum, GLuint)> drawTransformFeedback("glDrawTransformFeedback");
    static constinit Proc<void (*)(GLenum, GLuint, GLuint)> drawTransformFeedbackStream("glDrawTransformFeedbackStream");
    auto* draw = drawTransformFeedback.get();
    auto* drawStream = drawTransformFeedbackStream.get();
    if (!getQueryiv.get() || !genQueries.get() || !deleteQueries.get() || !beginQuery.get() || !endQuery.get() ||
        !getQueryObjectui64v.get() || !getBooleanv.get() || !isEnabled.get() || !enable.get() || !disable.get() ||
        !draw || (stream != 0 && !drawStream))
        return std::nullopt;
    GLint active = 0;
    getQueryiv.get()(GL_PRIMITIVES_GENERATED, GL_CURRENT_QUERY, &active);
    GLboolean capturing = GL_FALSE;
    getBooleanv.get()(GL_TRANSFORM_FEEDBACK_ACTIVE, &capturing);
    if (active != 0 || capturing) return std::nullopt;
    GLuint query = 0;
    genQueries.get()(1, &query);
    if (query == 0) return std::nullopt;
    const bool discarding = isEnabled.get()(GL_RASTERIZER_DISCARD) != GL_FALSE;
    if (!discarding) enable.get()(GL_RASTERIZER_DISCARD);
    beginQuery.get()(GL_PRIMITIVES_GENERATED, query);
    // A bad id or an object never ended is the driver's error here, as issued; it draws nothing.
    if (stream == 0) draw(GL_POINTS, id);
    else drawStream(GL_POINTS, id, stream);
    endQuery.get()(GL_PRIMITIVES_GENERATED);
    if (!discarding) disable.get()(GL_RASTERIZER_DISCARD);
    GLuint64 points = 0;
    getQueryObjectui64v.get()(query, GL_QUERY_RESULT, &points);
    deleteQueries.get()(1, &query);
    return points;
}

// glDrawTransformFeedback{,Stream}{,Instanced}: lit, glDrawArraysInstanced(mode, 0, count,
// instances) of the count captured (the arrays bound now are read, as the driver reads them).
// Returns false where glshim does not draw it: the caller sends it to the driver as issued.
bool drawTransformFeedbackEntry(GLenum mode, GLuint id, GLuint stream, GLsizei instances) {
    const support::NonStopFloatingPoint nonStop;
    Context* c = ctx();
    // Recorded by the driver into its lists (glshim's own lists and invalid modes are its too).
    if (!c || compiling(*c) || c->insideBeginEnd || !c->driver() ||
        (!validMode(mode) && !(adjacencyMode(mode) && adjacencyAllowed(*c))))
        return false;
    if (instances < 0) {
        drawError(*c, GL_INVALID_VALUE);
        return true;
    }
    syncForPassThrough(*c);  // the driver's arrays and buffers are the program's for the count
    const std::optional<std::uint64_t> count = capturedVertices(id, stream);
    if (!count) {
        glshim::support::warnOnce("glDrawTransformFeedback: the captured vertex count cannot be asked of the driver now "
                        "(a GL_PRIMITIVES_GENERATED query or transform feedback active); drawn by the driver, unlit");
        return false;
    }
    if (*count == 0) return true;
    if (*count > static_cast<std::uint64_t>(std::numeric_limits<GLsizei>::max())) {
        drawError(*c, GL_OUT_OF_MEMORY);
        return true;
    }
    const GLsizei n = static_cast<GLsizei>(*count);
    drawInstances(*c, static_cast<std::uint64_t>(instances), [&] { drawArrays(*c, mode, 0, n); });
    return true;
}

// DrawElementsBaseVertex, DrawRangeElementsBaseVertex, MultiDrawElementsBaseVertex: compiled
// into lists as DrawElements is (the indices dereferenced at compilation, GL 2.1 §5.4).
void drawElementsBaseVertexEntry(GLenum mode, GLsizei count, GLenum type, const void* indices, GLint baseVertex) {
    const support::NonStopFloatingPoint nonStop;
    Context* c = drawContext(mode);
    if (!c) return;
    if (count < 0) return drawError(*c, GL_INVALID_VALUE);
    if (indexSize(type) == 0) return drawError(*c, GL_INVALID_ENUM);
    guarded(*c, [&] { drawElements(*c, mode, count, type, indices, baseVertex); });
}

void multiDrawElementsBaseVertexEntry(GLenum mode, const GLsizei* count, GLenum type, const void* const* indices,
                                      GLsizei drawcount, const GLint* baseVertex) {
    const support::NonStopFloatingPoint nonStop;
    Context* c = drawContext(mode);
    if (!c) return;
    if (drawcount < 0 || (drawcount > 0 && (!count || !indices || !baseVertex))) return drawError(*c, GL_INVALID_VALUE);
    for (GLsizei i = 0; i < drawcount; ++i)
        if (count[i] < 0) return drawError(*c, GL_INVALID_VALUE);
    if (indexSize(type) == 0) return drawError(*c, GL_INVALID_ENUM);
    for (GLsizei i = 0; i < drawcount; ++i)
        guarded(*c, [&] { drawElements(*c, mode, count[i], type, indices[i], baseVertex[i]); });
}

// `count` records of `bytes` each, `step` bytes apart from offset `indirect`, of an indirect
// draw: in the driver's buffer bound to `binding` (GL_DRAW_INDIRECT_BUFFER_BINDING,
// GL_PARAMETER_BUFFER_BINDING), mapped once for all of them and let go of before anything is
// drawn, or, with none bound and `clientAllowed` (the compatibility profile's indirect draws,
// ARB_draw_indirect), in client memory. Copied into `out` (count·bytes: no more than the buffer,
// or the program's own array, holds unless the records overlap). False with the error raised.
bool readIndirect(Context& c, GLenum binding, const void* indirect, std::size_t count, std::size_t bytes,
                  std::uintptr_t step, std::vector<std::uint8_t>& out, bool clientAllowed) {
    out.clear();
    if (count == 0) return true;
    GLint name = 0;
    if (c.driver()) c.driver()->getIntegerv(binding, &name);
    const std::uintptr_t offset = reinterpret_cast<std::uintptr_t>(indirect);
    const std::uint8_t* src = static_cast<const std::uint8_t*>(indirect);
    BufferMaps maps(c.driver());
    if (name == 0) {
        if (!clientAllowed) return c.setError(GL_INVALID_OPERATION), false;
        // NOTE: glshim guard: a NULL client pointer holds no parameters.
        if (!indirect) return c.setError(GL_INVALID_VALUE), false;
    } else {
        // GL 4.3 §10.4: an offset that is not a multiple of sizeof(uint) is INVALID_VALUE,
        // parameters past the buffer's end (or a mapped buffer) INVALID_OPERATION.
        if (offset % 4 != 0) return c.setError(GL_INVALID_VALUE), false;
        std::size_t size = 0;
        bool busy = false;
        const std::uint8_t* data = maps.map(static_cast<GLuint>(name), &size, &busy);
        const std::uint64_t span = std::uint64_t{count - 1} * step + bytes;
        if (busy || !data || offset > size || size - offset < span) return c.setError(GL_INVALID_OPERATION), false;
        src = data + offset;
    }
    try {
        out.resize(count * bytes);
    } catch (const std::bad_alloc&) {
        return c.setError(GL_OUT_OF_MEMORY), false;
    }
    for (std::size_t i = 0; i < count; ++i) std::memcpy(out.data() + i * bytes, src + i * step, bytes);
    return true;
}

struct ArraysIndirectCommand {
    GLuint count, instanceCount, first, baseInstance;
};
struct ElementsIndirectCommand {
    GLuint count, instanceCount, firstIndex;
    GLint baseVertex;
    GLuint baseInstance;
};

// A parameter of an indirect command as the GLsizei/GLint the direct form takes; one that does
// not fit names vertices past any array (INVALID_OPERATION, as an index past a buffer's end).
bool fitsInt(GLuint v) { return v <= static_cast<GLuint>(INT32_MAX); }

// The commands of an indirect draw of `drawcount` records `stride` apart (0: packed), each drawn
// by draw(cmd) as its direct form once per instance.
template <typename Cmd, typename Draw>
void drawIndirectCommands(Context& c, const void* indirect, GLsizei drawcount, GLsizei stride, Draw&& draw) {
    if (drawcount < 0 || stride % 4 != 0) return c.setError(GL_INVALID_VALUE);
    const std::uintptr_t step = stride == 0 ? sizeof(Cmd) : static_cast<std::uintptr_t>(stride);
    std::vector<std::uint8_t> records;
    if (!readIndirect(c, GL_DRAW_INDIRECT_BUFFER_BINDING, indirect, static_cast<std::size_t>(drawcount), sizeof(Cmd),
                      step, records, true))
        return;
    for (GLsizei i = 0; i < drawcount; ++i) {
        Cmd cmd{};
        std::memcpy(&cmd, records.data() + static_cast<std::size_t>(i) * sizeof(Cmd), sizeof cmd);
        if (cmd.count == 0 || cmd.instanceCount == 0) continue;
        if (!fitsInt(cmd.count) || !fitsInt(cmd.instanceCount)) return c.setError(GL_INVALID_OPERATION);
        if (!drawInstances(c, cmd.instanceCount, [&] { draw(cmd); })) return;
    }
}

void drawArraysIndirectCommands(GLenum mode, const void* indirect, GLsizei drawcount, GLsizei stride) {
    const support::NonStopFloatingPoint nonStop;
    Context* c = drawContext(mode);
    if (!c || refusedWhileCompiling(*c)) return;
    drawIndirectCommands<ArraysIndirectCommand>(*c, indirect, drawcount, stride, [&](const ArraysIndirectCommand& cmd) {
        // A first past INT32_MAX names vertices past any array.
        if (!fitsInt(cmd.first)) return c->setError(GL_INVALID_OPERATION);
        drawArrays(*c, mode, static_cast<GLint>(cmd.first), static_cast<GLsizei>(cmd.count));
    });
}

void drawElementsIndirectCommands(GLenum mode, GLenum type, const void* indirect, GLsizei drawcount, GLsizei stride) {
    const support::NonStopFloatingPoint nonStop;
    Context* c = drawContext(mode);
    if (!c || refusedWhileCompiling(*c)) return;
    if (indexSize(type) == 0) return c->setError(GL_INVALID_ENUM);
    // GL 4.3 §10.4: the indices of an indirect draw are always in the element array buffer.
    if (elementArrayBuffer(*c) == 0) return c->setError(GL_INVALID_OPERATION);
    drawIndirectCommands<ElementsIndirectCommand>(*c, indirect, drawcount, stride, [&](const ElementsIndirectCommand& cmd) {
        const void* indices = reinterpret_cast<const void*>(static_cast<std::uintptr_t>(cmd.firstIndex) * indexSize(type));
        drawElements(*c, mode, static_cast<GLsizei>(cmd.count), type, indices, cmd.baseVertex);
    });
}

// ARB_indirect_parameters: the draw count is a GLsizei at offset `drawcountOffset` of the
// parameter buffer, clamped to maxdrawcount.
bool indirectDrawCount(GLenum mode, GLintptr drawcountOffset, GLsizei maxdrawcount, GLsizei* out) {
    Context* c = drawContext(mode);
    if (!c || refusedWhileCompiling(*c)) return false;
    if (maxdrawcount < 0) return c->setError(GL_INVALID_VALUE), false;
    std::vector<std::uint8_t> record;
    if (!readIndirect(*c, GL_PARAMETER_BUFFER_BINDING, reinterpret_cast<const void*>(drawcountOffset), 1,
                      sizeof(GLsizei), 0, record, false))
        return false;
    GLsizei n = 0;
    std::memcpy(&n, record.data(), sizeof n);
    *out = std::clamp<GLsizei>(n, 0, maxdrawcount);
    return true;
}

}  // namespace

bool queryClientEnable(const Context& c, GLenum cap, bool* value) {
    const int kind = clientCap(cap);
    if (kind < 0 || driverArrays(c)) return false;  // the driver's arrays answer themselves
    *value = c.client.vertexArray.array(kind).enabled;
    return true;
}

bool queryClientArrays(const Context& c, GLenum pname, double* out, int* count) {
    if (driverArrays(c)) return false;  // the driver's arrays answer themselves
    bool enabled = false;
    if (queryClientEnable(c, pname, &enabled)) {
        out[0] = enabled ? 1.0 : 0.0;
        *count = 1;
        return true;
    }
    const state::VertexArrayGroup& g = c.client.vertexArray;
    auto A = [&](int kind) -> const ArrayState& { return g.array(kind); };
    // Buffer objects of a backend over a driver are the driver's: it answers for their bindings.
    const bool driverBuffers = c.driver();
    if (driverBuffers && (pname == GL_ARRAY_BUFFER_BINDING || pname == GL_ELEMENT_ARRAY_BUFFER_BINDING ||
                          pname == GL_PIXEL_PACK_BUFFER_BINDING || pname == GL_PIXEL_UNPACK_BUFFER_BINDING))
        return false;
    double v = 0.0;
    switch (pname) {
        case GL_VERTEX_ARRAY_SIZE: v = A(state::kVertexArray).size; break;
        case GL_VERTEX_ARRAY_TYPE: v = A(state::kVertexArray).type; break;
        case GL_VERTEX_ARRAY_STRIDE: v = A(state::kVertexArray).stride; break;
        case GL_VERTEX_ARRAY_BUFFER_BINDING: v = A(state::kVertexArray).buffer; break;
        case GL_NORMAL_ARRAY_TYPE: v = A(state::kNormalArray).type; break;
        case GL_NORMAL_ARRAY_STRIDE: v = A(state::kNormalArray).stride; break;
        case GL_NORMAL_ARRAY_BUFFER_BINDING: v = A(state::kNormalArray).buffer; break;
        case GL_COLOR_ARRAY_SIZE: v = A(state::kColorArray).size; break;
        case GL_COLOR_ARRAY_TYPE: v = A(state::kColorArray).type; break;
        case GL_COLOR_ARRAY_STRIDE: v = A(state::kColorArray).stride; break;
        case GL_COLOR_ARRAY_BUFFER_BINDING: v = A(state::kColorArray).buffer; break;
        case GL_SECONDARY_COLOR_ARRAY_SIZE: v = A(state::kSecondaryColorArray).size; break;
        case GL_SECONDARY_COLOR_ARRAY_TYPE: v = A(state::kSecondaryColorArray).type; break;
        case GL_SECONDARY_COLOR_ARRAY_STRIDE: v = A(state::kSecondaryColorArray).stride; break;
        case GL_SECONDARY_COLOR_ARRAY_BUFFER_BINDING: v = A(state::kSecondaryColorArray).buffer; break;
        case GL_INDEX_ARRAY_TYPE: v = A(state::kIndexArray).type; break;
        case GL_INDEX_ARRAY_STRIDE: v = A(state::kIndexArray).stride; break;
        case GL_INDEX_ARRAY_BUFFER_BINDING: v = A(state::kIndexArray).buffer; break;
        case GL_TEXTURE_COORD_ARRAY_SIZE: v = A(state::kTexCoordArray).size; break;
        case GL_TEXTURE_COORD_ARRAY_TYPE: v = A(state::kTexCoordArray).type; break;
        case GL_TEXTURE_COORD_ARRAY_STRIDE: v = A(state::kTexCoordArray).stride; break;
        case GL_TEXTURE_COORD_ARRAY_BUFFER_BINDING: v = A(state::kTexCoordArray).buffer; break;
        case GL_FOG_COORD_ARRAY_TYPE: v = A(state::kFogCoordArray).type; break;
        case GL_FOG_COORD_ARRAY_STRIDE: v = A(state::kFogCoordArray).stride; break;
        case GL_FOG_COORD_ARRAY_BUFFER_BINDING: v = A(state::kFogCoordArray).buffer; break;
        case GL_EDGE_FLAG_ARRAY_STRIDE: v = A(state::kEdgeFlagArray).stride; break;
        case GL_EDGE_FLAG_ARRAY_BUFFER_BINDING: v = A(state::kEdgeFlagArray).buffer; break;
        case GL_ARRAY_BUFFER_BINDING: v = g.arrayBuffer; break;
        case GL_ELEMENT_ARRAY_BUFFER_BINDING: v = g.elementArrayBuffer; break;
        case GL_PIXEL_PACK_BUFFER_BINDING: v = c.client.pixelStore.packBuffer; break;
        case GL_PIXEL_UNPACK_BUFFER_BINDING: v = c.client.pixelStore.unpackBuffer; break;
        case GL_CLIENT_ACTIVE_TEXTURE: v = GL_TEXTURE0 + g.clientActiveTexture; break;
        case GL_CLIENT_ATTRIB_STACK_DEPTH: v = static_cast<double>(c.client.attribStack.size()); break;
        case GL_MAX_CLIENT_ATTRIB_STACK_DEPTH: v = c.maxClientAttribStackDepth; break;
        case GL_MAX_ELEMENTS_VERTICES: v = kMaxElementsVertices; break;
        case GL_MAX_ELEMENTS_INDICES: v = kMaxElementsIndices; break;
        default: return false;
    }
    out[0] = v;
    *count = 1;
    return true;
}

}  // namespace glshim::api

using namespace glshim::api;
namespace gs = glshim::state;
namespace fw = glshim::forward;

// On the forward backend a client-array command goes to the driver as issued; glshim's copy of
// the arrays it may change is read back from the driver before glshim next reads them.
#define GLSHIM_DRIVER_ARRAYS(kind, name, ...)                                                       \
    do {                                                                                            \
        if (Context* dc_ = ctx(); dc_ && driverArrays(*dc_)) {                                      \
            if (!glshim::api::beforeCall(0u, #name)) return;                                        \
            markStale(*dc_, kind);                                                                  \
            GLSHIM_CALL_DRIVER(name, __VA_ARGS__);                                                  \
        }                                                                                           \
    } while (0)

// A draw glshim does not light (the vertex stage is the program's, or lighting is off on the
// forward backend) reaches the driver as issued, after the driver's copy of glshim's state is
// brought up to date. While a list is compiled, glshim keeps the draw (it may light it later).
#define GLSHIM_PASS_DRAW(name, ...)                                                                 \
    do {                                                                                            \
        if (Context* pc_ = ctx(); pc_ && !compiling(*pc_) && passThrough(*pc_)) {                   \
            if (!glshim::api::beforeCall(glshim::api::kCoreProfile, #name)) return;                 \
            syncForPassThrough(*pc_);                                                               \
            GLSHIM_CALL_DRIVER(name, __VA_ARGS__);                                                  \
        }                                                                                           \
    } while (0)

// ---- Array pointers (Table 2.4) ------------------------------------------------------------

GLSHIM_EXPORT void glVertexPointer(GLint size, GLenum type, GLsizei stride, const GLvoid* ptr) {
    GLSHIM_ENTRY(glVertexPointer, size, type, stride, ptr);
    GLSHIM_DRIVER_ARRAYS(gs::kVertexArray, glVertexPointer, size, type, stride, ptr);
    arrayPointer(gs::kVertexArray, size, type, stride, ptr);
}
GLSHIM_EXPORT void glNormalPointer(GLenum type, GLsizei stride, const GLvoid* ptr) {
    GLSHIM_ENTRY(glNormalPointer, type, stride, ptr);
    GLSHIM_DRIVER_ARRAYS(gs::kNormalArray, glNormalPointer, type, stride, ptr);
    arrayPointer(gs::kNormalArray, 3, type, stride, ptr);
}
GLSHIM_EXPORT void glColorPointer(GLint size, GLenum type, GLsizei stride, const GLvoid* ptr) {
    GLSHIM_ENTRY(glColorPointer, size, type, stride, ptr);
    GLSHIM_DRIVER_ARRAYS(gs::kColorArray, glColorPointer, size, type, stride, ptr);
    arrayPointer(gs::kColorArray, size, type, stride, ptr);
}
GLSHIM_EXPORT void glSecondaryColorPointer(GLint size, GLenum type, GLsizei stride, const void* ptr) {
    GLSHIM_ENTRY(glSecondaryColorPointer, size, type, stride, ptr);
    GLSHIM_DRIVER_ARRAYS(gs::kSecondaryColorArray, glSecondaryColorPointer, size, type, stride, ptr);
    arrayPointer(gs::kSecondaryColorArray, size, type, stride, ptr);
}
GLSHIM_EXPORT void glIndexPointer(GLenum type, GLsizei stride, const GLvoid* ptr) {
    GLSHIM_ENTRY(glIndexPointer, type, stride, ptr);
    GLSHIM_DRIVER_ARRAYS(gs::kIndexArray, glIndexPointer, type, stride, ptr);
    arrayPointer(gs::kIndexArray, 1, type, stride, ptr);
}
GLSHIM_EXPORT void glTexCoordPointer(GLint size, GLenum type, GLsizei stride, const GLvoid* ptr) {
    GLSHIM_ENTRY(glTexCoordPointer, size, type, stride, ptr);
    GLSHIM_DRIVER_ARRAYS(gs::kTexCoordArray, glTexCoordPointer, size, type, stride, ptr);
    arrayPointer(gs::kTexCoordArray, size, type, stride, ptr);
}
GLSHIM_EXPORT void glFogCoordPointer(GLenum type, GLsizei stride, const void* ptr) {
    GLSHIM_ENTRY(glFogCoordPointer, type, stride, ptr);
    GLSHIM_DRIVER_ARRAYS(gs::kFogCoordArray, glFogCoordPointer, type, stride, ptr);
    arrayPointer(gs::kFogCoordArray, 1, type, stride, ptr);
}
GLSHIM_EXPORT void glEdgeFlagPointer(GLsizei stride, const GLvoid* ptr) {
    GLSHIM_ENTRY(glEdgeFlagPointer, stride, ptr);
    GLSHIM_DRIVER_ARRAYS(gs::kEdgeFlagArray, glEdgeFlagPointer, stride, ptr);
    arrayPointer(gs::kEdgeFlagArray, 1, GL_UNSIGNED_BYTE, stride, ptr);
}

// EXT_secondary_color, EXT_fog_coord and EXT_vertex_array names (the count is ignored, as Mesa does).
GLSHIM_EXPORT void glSecondaryColorPointerEXT(GLint size, GLenum type, GLsizei stride, const void* ptr) {
    GLSHIM_ENTRY(glSecondaryColorPointerEXT, size, type, stride, ptr);
    GLSHIM_DRIVER_ARRAYS(gs::kSecondaryColorArray, glSecondaryColorPointerEXT, size, type, stride, ptr);
    arrayPointer(gs::kSecondaryColorArray, size, type, stride, ptr);
}
GLSHIM_EXPORT void glFogCoordPointerEXT(GLenum type, GLsizei stride, const void* ptr) {
    GLSHIM_ENTRY(glFogCoordPointerEXT, type, stride, ptr);
    GLSHIM_DRIVER_ARRAYS(gs::kFogCoordArray, glFogCoordPointerEXT, type, stride, ptr);
    arrayPointer(gs::kFogCoordArray, 1, type, stride, ptr);
}
GLSHIM_EXPORT void glVertexPointerEXT(GLint size, GLenum type, GLsizei stride, GLsizei count, const void* ptr) {
    GLSHIM_ENTRY(glVertexPointerEXT, size, type, stride, count, ptr);
    GLSHIM_DRIVER_ARRAYS(gs::kVertexArray, glVertexPointerEXT, size, type, stride, count, ptr);
    arrayPointer(gs::kVertexArray, size, type, stride, ptr);
}
GLSHIM_EXPORT void glNormalPointerEXT(GLenum type, GLsizei stride, GLsizei count, const void* ptr) {
    GLSHIM_ENTRY(glNormalPointerEXT, type, stride, count, ptr);
    GLSHIM_DRIVER_ARRAYS(gs::kNormalArray, glNormalPointerEXT, type, stride, count, ptr);
    arrayPointer(gs::kNormalArray, 3, type, stride, ptr);
}
GLSHIM_EXPORT void glColorPointerEXT(GLint size, GLenum type, GLsizei stride, GLsizei count, const void* ptr) {
    GLSHIM_ENTRY(glColorPointerEXT, size, type, stride, count, ptr);
    GLSHIM_DRIVER_ARRAYS(gs::kColorArray, glColorPointerEXT, size, type, stride, count, ptr);
    arrayPointer(gs::kColorArray, size, type, stride, ptr);
}
GLSHIM_EXPORT void glIndexPointerEXT(GLenum type, GLsizei stride, GLsizei count, const void* ptr) {
    GLSHIM_ENTRY(glIndexPointerEXT, type, stride, count, ptr);
    GLSHIM_DRIVER_ARRAYS(gs::kIndexArray, glIndexPointerEXT, type, stride, count, ptr);
    arrayPointer(gs::kIndexArray, 1, type, stride, ptr);
}
GLSHIM_EXPORT void glTexCoordPointerEXT(GLint size, GLenum type, GLsizei stride, GLsizei count, const void* ptr) {
    GLSHIM_ENTRY(glTexCoordPointerEXT, size, type, stride, count, ptr);
    GLSHIM_DRIVER_ARRAYS(gs::kTexCoordArray, glTexCoordPointerEXT, size, type, stride, count, ptr);
    arrayPointer(gs::kTexCoordArray, size, type, stride, ptr);
}
GLSHIM_EXPORT void glEdgeFlagPointerEXT(GLsizei stride, GLsizei count, const GLboolean* ptr) {
    GLSHIM_ENTRY(glEdgeFlagPointerEXT, stride, count, ptr);
    GLSHIM_DRIVER_ARRAYS(gs::kEdgeFlagArray, glEdgeFlagPointerEXT, stride, count, ptr);
    arrayPointer(gs::kEdgeFlagArray, 1, GL_UNSIGNED_BYTE, stride, ptr);
}

// ---- Client state --------------------------------------------------------------------------

// NV_primitive_restart: legal between glBegin and glEnd, where it ends the primitive and starts
// another of the same mode.
GLSHIM_EXPORT void glPrimitiveRestartNV(void) {
    GLSHIM_ENTRY(glPrimitiveRestartNV);
    Context* c = ctx();
    if (!c) return;
    if (recordCommand(*c, [](Context&) { glPrimitiveRestartNV(); })) return;
    if (!c->insideBeginEnd) return c->setError(GL_INVALID_OPERATION);
    restartPrimitive(*c);
}

GLSHIM_EXPORT void glEnableClientState(GLenum cap) {
    GLSHIM_ENTRY(glEnableClientState, cap);
    if (Context* c = ctx(); c && cap == GL_PRIMITIVE_RESTART_NV) c->primitiveRestartUsed |= state::kRestartNV;
    GLSHIM_DRIVER_ARRAYS(clientCap(cap), glEnableClientState, cap);
    setClientState(cap, true);
}
GLSHIM_EXPORT void glDisableClientState(GLenum cap) {
    GLSHIM_ENTRY(glDisableClientState, cap);
    GLSHIM_DRIVER_ARRAYS(clientCap(cap), glDisableClientState, cap);
    setClientState(cap, false);
}

// The client texture unit pointer and client-state commands for texture coordinates name
// (GL 2.1 §2.8).
GLSHIM_EXPORT void glClientActiveTexture(GLenum texture) {
    GLSHIM_ENTRY(glClientActiveTexture, texture);
    Context* c = ctx();
    if (c && driverArrays(*c)) {
        if (!glshim::api::beforeCall(0u, "glClientActiveTexture")) return;
        static constinit fw::Proc<void (*)(GLenum)> driverFn("glClientActiveTexture");
        if (auto* f = driverFn.get()) f(texture);
        // Kept as the driver accepted it (its own range).
        GLint unit = GL_TEXTURE0;
        c->driver()->getIntegerv(GL_CLIENT_ACTIVE_TEXTURE, &unit);
        c->client.vertexArray.clientActiveTexture = static_cast<GLuint>(unit - GL_TEXTURE0) < gs::kMaxTextureCoords
                                                        ? static_cast<GLuint>(unit - GL_TEXTURE0)
                                                        : 0;
        return;
    }
    c = ctxOutsideBeginEnd();
    if (!c) return;
    if (texture < GL_TEXTURE0 || texture >= GL_TEXTURE0 + gs::kMaxTextureCoords) return c->setError(GL_INVALID_ENUM);
    c->client.vertexArray.clientActiveTexture = texture - GL_TEXTURE0;
}
GLSHIM_EXPORT void glClientActiveTextureARB(GLenum texture) { glClientActiveTexture(texture); }

// Vertex array objects (GL 3.0 §2.10): each holds its own client arrays, which the driver keeps.
#define GLSHIM_VERTEX_ARRAY_COMMAND(name, params, ...)                                              \
    GLSHIM_EXPORT void name params {                                                                \
        GLSHIM_ENTRY(name, __VA_ARGS__);                                                            \
        Context* c = ctx();                                                                         \
        if (!glshim::api::beforeCall(glshim::api::kCoreProfile, #name)) return;                     \
        if (c) markStale(*c, -1);                                                                   \
        GLSHIM_CALL_DRIVER(name, __VA_ARGS__);                                                      \
    }
GLSHIM_VERTEX_ARRAY_COMMAND(glBindVertexArray, (GLuint array), array)
GLSHIM_VERTEX_ARRAY_COMMAND(glBindVertexArrayAPPLE, (GLuint array), array)
GLSHIM_VERTEX_ARRAY_COMMAND(glDeleteVertexArrays, (GLsizei n, const GLuint* arrays), n, arrays)
GLSHIM_VERTEX_ARRAY_COMMAND(glDeleteVertexArraysAPPLE, (GLsizei n, const GLuint* arrays), n, arrays)

GLSHIM_EXPORT void glGetPointerv(GLenum pname, GLvoid** params) {
    GLSHIM_ENTRY(glGetPointerv, pname, params);
    GLSHIM_DRIVER_ARRAYS(0, glGetPointerv, pname, params);
    getPointer(pname, params);
}
GLSHIM_EXPORT void glGetPointervEXT(GLenum pname, void** params) {
    GLSHIM_ENTRY(glGetPointervEXT, pname, params);
    GLSHIM_DRIVER_ARRAYS(0, glGetPointervEXT, pname, params);
    getPointer(pname, params);
}

// GL 2.1 §2.8: the command sequence InterleavedArrays stands for, with Table 2.5.
GLSHIM_EXPORT void glInterleavedArrays(GLenum format, GLsizei stride, const GLvoid* pointer) {
    GLSHIM_ENTRY(glInterleavedArrays, format, stride, pointer);
    Context* c = ctxOutsideBeginEnd();
    if (!c) return;
    if (stride < 0) return c->setError(GL_INVALID_VALUE);
    const InterleavedFormat* fmt = nullptr;
    for (const InterleavedFormat& f : kInterleaved)
        if (f.format == format) fmt = &f;
    if (!fmt) return c->setError(GL_INVALID_ENUM);
    const GLsizei str = stride != 0 ? stride : fmt->s;
    if (driverArrays(*c)) {
        // The same commands for the driver, as the spec defines them (Mesa's own
        // glInterleavedArrays leaves the secondary color and fog coordinate arrays enabled).
        glDisableClientState(GL_EDGE_FLAG_ARRAY);
        glDisableClientState(GL_INDEX_ARRAY);
        glDisableClientState(GL_SECONDARY_COLOR_ARRAY);
        glDisableClientState(GL_FOG_COORD_ARRAY);
        (fmt->et ? glEnableClientState : glDisableClientState)(GL_TEXTURE_COORD_ARRAY);
        if (fmt->et) glTexCoordPointer(fmt->st, GL_FLOAT, str, pointer);
        (fmt->ec ? glEnableClientState : glDisableClientState)(GL_COLOR_ARRAY);
        if (fmt->ec) glColorPointer(fmt->sc, fmt->tc, str, offsetPointer(pointer, fmt->pc));
        (fmt->en ? glEnableClientState : glDisableClientState)(GL_NORMAL_ARRAY);
        if (fmt->en) glNormalPointer(GL_FLOAT, str, offsetPointer(pointer, fmt->pn));
        glEnableClientState(GL_VERTEX_ARRAY);
        glVertexPointer(fmt->sv, GL_FLOAT, str, offsetPointer(pointer, fmt->pv));
        return;
    }
    auto& arrays = c->client.vertexArray.arrays;
    // NOTE: GL 2.1 also disables the secondary color and fog coordinate arrays here; Mesa only
    // disables the edge flag and index arrays.
    arrays[gs::kEdgeFlagArray].enabled = false;
    arrays[gs::kIndexArray].enabled = false;
    arrays[gs::kSecondaryColorArray].enabled = false;
    arrays[gs::kFogCoordArray].enabled = false;
    c->client.vertexArray.array(gs::kTexCoordArray).enabled = fmt->et;
    if (fmt->et) setPointer(*c, gs::kTexCoordArray, fmt->st, GL_FLOAT, str, pointer);
    arrays[gs::kColorArray].enabled = fmt->ec;
    if (fmt->ec) setPointer(*c, gs::kColorArray, fmt->sc, fmt->tc, str, offsetPointer(pointer, fmt->pc));
    arrays[gs::kNormalArray].enabled = fmt->en;
    if (fmt->en) setPointer(*c, gs::kNormalArray, 3, GL_FLOAT, str, offsetPointer(pointer, fmt->pn));
    arrays[gs::kVertexArray].enabled = true;
    setPointer(*c, gs::kVertexArray, fmt->sv, GL_FLOAT, str, offsetPointer(pointer, fmt->pv));
}

// ---- Client attribute stack (GL 2.1 §6.1.15) -----------------------------------------------

GLSHIM_EXPORT void glPushClientAttrib(GLbitfield mask) {
    GLSHIM_ENTRY(glPushClientAttrib, mask);
    GLSHIM_DRIVER_ARRAYS(0, glPushClientAttrib, mask);
    Context* c = ctxOutsideBeginEnd();
    if (!c) return;
    auto& stack = c->client.attribStack;
    if (static_cast<int>(stack.size()) >= c->maxClientAttribStackDepth) return c->setError(GL_STACK_OVERFLOW);
    gs::ClientAttribEntry e;
    e.mask = mask;
    if (mask & GL_CLIENT_VERTEX_ARRAY_BIT) e.vertexArray = c->client.vertexArray;
    // NOTE: of the pixel-store group glshim owns only the pixel buffer bindings.
    if (mask & GL_CLIENT_PIXEL_STORE_BIT) e.pixelStore = c->client.pixelStore;
    stack.push_back(std::move(e));
}

GLSHIM_EXPORT void glPopClientAttrib(void) {
    GLSHIM_ENTRY(glPopClientAttrib);
    if (Context* dc = ctx(); dc && driverArrays(*dc)) {
        if (!glshim::api::beforeCall(0u, "glPopClientAttrib")) return;
        static constinit fw::Proc<void (*)()> driverFn("glPopClientAttrib");
        if (auto* f = driverFn.get()) f();
        markStale(*dc, -1);
        GLint unit = GL_TEXTURE0;
        dc->driver()->getIntegerv(GL_CLIENT_ACTIVE_TEXTURE, &unit);
        dc->client.vertexArray.clientActiveTexture =
            static_cast<GLuint>(unit - GL_TEXTURE0) < gs::kMaxTextureCoords ? static_cast<GLuint>(unit - GL_TEXTURE0) : 0;
        return;
    }
    Context* c = ctxOutsideBeginEnd();
    if (!c) return;
    auto& stack = c->client.attribStack;
    if (stack.empty()) return c->setError(GL_STACK_UNDERFLOW);
    const gs::ClientAttribEntry e = std::move(stack.back());
    stack.pop_back();
    if (e.mask & GL_CLIENT_VERTEX_ARRAY_BIT) c->client.vertexArray = e.vertexArray;
    if (e.mask & GL_CLIENT_PIXEL_STORE_BIT) c->client.pixelStore = e.pixelStore;
}

// ---- Transferring array elements and drawing -----------------------------------------------

GLSHIM_EXPORT void glArrayElement(GLint i) {
    GLSHIM_ENTRY(glArrayElement, i);
    const support::NonStopFloatingPoint nonStop;
    if (Context* c = ctx()) guarded(*c, [&] { arrayElement(*c, i); });  // legal between Begin and End
}
GLSHIM_EXPORT void glArrayElementEXT(GLint i) {
    GLSHIM_ENTRY(glArrayElementEXT, i);
    const support::NonStopFloatingPoint nonStop;
    if (Context* c = ctx()) guarded(*c, [&] { arrayElement(*c, i); });
}

GLSHIM_EXPORT void glDrawArrays(GLenum mode, GLint first, GLsizei count) {
    GLSHIM_ENTRY(glDrawArrays, mode, first, count);
    GLSHIM_PASS_DRAW(glDrawArrays, mode, first, count);
    drawArraysEntry(mode, first, count);
}
GLSHIM_EXPORT void glDrawArraysEXT(GLenum mode, GLint first, GLsizei count) {
    GLSHIM_ENTRY(glDrawArraysEXT, mode, first, count);
    GLSHIM_PASS_DRAW(glDrawArraysEXT, mode, first, count);
    drawArraysEntry(mode, first, count);
}

GLSHIM_EXPORT void glDrawElements(GLenum mode, GLsizei count, GLenum type, const GLvoid* indices) {
    GLSHIM_ENTRY(glDrawElements, mode, count, type, indices);
    GLSHIM_PASS_DRAW(glDrawElements, mode, count, type, indices);
    drawElementsEntry(mode, count, type, indices);
}

GLSHIM_EXPORT void glDrawRangeElements(GLenum mode, GLuint start, GLuint end, GLsizei count, GLenum type,
                                       const GLvoid* indices) {
    GLSHIM_ENTRY(glDrawRangeElements, mode, start, end, count, type, indices);
    GLSHIM_PASS_DRAW(glDrawRangeElements, mode, start, end, count, type, indices);
    drawRangeElementsEntry(mode, start, end, count, type, indices);
}
GLSHIM_EXPORT void glDrawRangeElementsEXT(GLenum mode, GLuint start, GLuint end, GLsizei count, GLenum type,
                                          const void* indices) {
    GLSHIM_ENTRY(glDrawRangeElementsEXT, mode, start, end, count, type, indices);
    GLSHIM_PASS_DRAW(glDrawRangeElementsEXT, mode, start, end, count, type, indices);
    drawRangeElementsEntry(mode, start, end, count, type, indices);
}

GLSHIM_EXPORT void glMultiDrawArrays(GLenum mode, const GLint* first, const GLsizei* count, GLsizei drawcount) {
    GLSHIM_ENTRY(glMultiDrawArrays, mode, first, count, drawcount);
    GLSHIM_PASS_DRAW(glMultiDrawArrays, mode, first, count, drawcount);
    multiDrawArraysEntry(mode, first, count, drawcount);
}
GLSHIM_EXPORT void glMultiDrawArraysEXT(GLenum mode, const GLint* first, const GLsizei* count, GLsizei primcount) {
    GLSHIM_ENTRY(glMultiDrawArraysEXT, mode, first, count, primcount);
    GLSHIM_PASS_DRAW(glMultiDrawArraysEXT, mode, first, count, primcount);
    multiDrawArraysEntry(mode, first, count, primcount);
}

GLSHIM_EXPORT void glMultiDrawElements(GLenum mode, const GLsizei* count, GLenum type, const void* const* indices,
                                       GLsizei drawcount) {
    GLSHIM_ENTRY(glMultiDrawElements, mode, count, type, indices, drawcount);
    GLSHIM_PASS_DRAW(glMultiDrawElements, mode, count, type, indices, drawcount);
    multiDrawElementsEntry(mode, count, type, indices, drawcount);
}
GLSHIM_EXPORT void glMultiDrawElementsEXT(GLenum mode, const GLsizei* count, GLenum type, const void* const* indices,
                                          GLsizei primcount) {
    GLSHIM_ENTRY(glMultiDrawElementsEXT, mode, count, type, indices, primcount);
    GLSHIM_PASS_DRAW(glMultiDrawElementsEXT, mode, count, type, indices, primcount);
    multiDrawElementsEntry(mode, count, type, indices, primcount);
}

// ---- Instanced, base-vertex and indirect draws --------------------------------------------
// Each reaches the driver as issued where glshim does not light it; lit, it is the direct form
// repeated per instance and per command (see drawArraysInstancedEntry).

GLSHIM_EXPORT void glDrawArraysInstanced(GLenum mode, GLint first, GLsizei count, GLsizei instancecount) {
    GLSHIM_ENTRY(glDrawArraysInstanced, mode, first, count, instancecount);
    GLSHIM_PASS_DRAW(glDrawArraysInstanced, mode, first, count, instancecount);
    drawArraysInstancedEntry(mode, first, count, instancecount);
}
GLSHIM_EXPORT void glDrawArraysInstancedARB(GLenum mode, GLint first, GLsizei count, GLsizei primcount) {
    GLSHIM_ENTRY(glDrawArraysInstancedARB, mode, first, count, primcount);
    GLSHIM_PASS_DRAW(glDrawArraysInstancedARB, mode, first, count, primcount);
    drawArraysInstancedEntry(mode, first, count, primcount);
}
GLSHIM_EXPORT void glDrawArraysInstancedEXT(GLenum mode, GLint start, GLsizei count, GLsizei primcount) {
    GLSHIM_ENTRY(glDrawArraysInstancedEXT, mode, start, count, primcount);
    GLSHIM_PASS_DRAW(glDrawArraysInstancedEXT, mode, start, count, primcount);
    drawArraysInstancedEntry(mode, start, count, primcount);
}
GLSHIM_EXPORT void glDrawArraysInstancedBaseInstance(GLenum mode, GLint first, GLsizei count, GLsizei instancecount,
                                                     GLuint baseinstance) {
    GLSHIM_ENTRY(glDrawArraysInstancedBaseInstance, mode, first, count, instancecount, baseinstance);
    GLSHIM_PASS_DRAW(glDrawArraysInstancedBaseInstance, mode, first, count, instancecount, baseinstance);
    drawArraysInstancedEntry(mode, first, count, instancecount);
}

// GL 4.0 / ARB_transform_feedback2 and 3: the count is that of the last capture (see
// drawTransformFeedbackEntry).
#define GLSHIM_TRANSFORM_FEEDBACK_DRAW(name, stream, instances, ...)                              \
    do {                                                                                            \
        if (drawTransformFeedbackEntry(mode, id, stream, instances)) return;                        \
        if (!glshim::api::beforeCall(glshim::api::kCoreProfile, #name)) return;                     \
        if (Context* pc_ = ctx()) syncForPassThrough(*pc_);                                         \
        GLSHIM_CALL_DRIVER(name, __VA_ARGS__);                                                      \
    } while (0)
GLSHIM_EXPORT void glDrawTransformFeedback(GLenum mode, GLuint id) {
    GLSHIM_ENTRY(glDrawTransformFeedback, mode, id);
    GLSHIM_PASS_DRAW(glDrawTransformFeedback, mode, id);
    GLSHIM_TRANSFORM_FEEDBACK_DRAW(glDrawTransformFeedback, 0u, 1, mode, id);
}
GLSHIM_EXPORT void glDrawTransformFeedbackStream(GLenum mode, GLuint id, GLuint stream) {
    GLSHIM_ENTRY(glDrawTransformFeedbackStream, mode, id, stream);
    GLSHIM_PASS_DRAW(glDrawTransformFeedbackStream, mode, id, stream);
    GLSHIM_TRANSFORM_FEEDBACK_DRAW(glDrawTransformFeedbackStream, stream, 1, mode, id, stream);
}
GLSHIM_EXPORT void glDrawTransformFeedbackInstanced(GLenum mode, GLuint id, GLsizei instancecount) {
    GLSHIM_ENTRY(glDrawTransformFeedbackInstanced, mode, id, instancecount);
    GLSHIM_PASS_DRAW(glDrawTransformFeedbackInstanced, mode, id, instancecount);
    GLSHIM_TRANSFORM_FEEDBACK_DRAW(glDrawTransformFeedbackInstanced, 0u, instancecount, mode, id, instancecount);
}
GLSHIM_EXPORT void glDrawTransformFeedbackStreamInstanced(GLenum mode, GLuint id, GLuint stream, GLsizei instancecount) {
    GLSHIM_ENTRY(glDrawTransformFeedbackStreamInstanced, mode, id, stream, instancecount);
    GLSHIM_PASS_DRAW(glDrawTransformFeedbackStreamInstanced, mode, id, stream, instancecount);
    GLSHIM_TRANSFORM_FEEDBACK_DRAW(glDrawTransformFeedbackStreamInstanced, stream, instancecount, mode, id, stream,
                                   instancecount);
}

GLSHIM_EXPORT void glDrawElementsInstanced(GLenum mode, GLsizei count, GLenum type, const void* indices,
                                           GLsizei instancecount) {
    GLSHIM_ENTRY(glDrawElementsInstanced, mode, count, type, indices, instancecount);
    GLSHIM_PASS_DRAW(glDrawElementsInstanced, mode, count, type, indices, instancecount);
    drawElementsInstancedEntry(mode, count, type, indices, instancecount, 0);
}
GLSHIM_EXPORT void glDrawElementsInstancedARB(GLenum mode, GLsizei count, GLenum type, const void* indices,
                                              GLsizei primcount) {
    GLSHIM_ENTRY(glDrawElementsInstancedARB, mode, count, type, indices, primcount);
    GLSHIM_PASS_DRAW(glDrawElementsInstancedARB, mode, count, type, indices, primcount);
    drawElementsInstancedEntry(mode, count, type, indices, primcount, 0);
}
GLSHIM_EXPORT void glDrawElementsInstancedEXT(GLenum mode, GLsizei count, GLenum type, const void* indices,
                                              GLsizei primcount) {
    GLSHIM_ENTRY(glDrawElementsInstancedEXT, mode, count, type, indices, primcount);
    GLSHIM_PASS_DRAW(glDrawElementsInstancedEXT, mode, count, type, indices, primcount);
    drawElementsInstancedEntry(mode, count, type, indices, primcount, 0);
}
GLSHIM_EXPORT void glDrawElementsInstancedBaseInstance(GLenum mode, GLsizei count, GLenum type, const void* indices,
                                                       GLsizei instancecount, GLuint baseinstance) {
    GLSHIM_ENTRY(glDrawElementsInstancedBaseInstance, mode, count, type, indices, instancecount, baseinstance);
    GLSHIM_PASS_DRAW(glDrawElementsInstancedBaseInstance, mode, count, type, indices, instancecount, baseinstance);
    drawElementsInstancedEntry(mode, count, type, indices, instancecount, 0);
}
GLSHIM_EXPORT void glDrawElementsInstancedBaseVertex(GLenum mode, GLsizei count, GLenum type, const void* indices,
                                                     GLsizei instancecount, GLint basevertex) {
    GLSHIM_ENTRY(glDrawElementsInstancedBaseVertex, mode, count, type, indices, instancecount, basevertex);
    GLSHIM_PASS_DRAW(glDrawElementsInstancedBaseVertex, mode, count, type, indices, instancecount, basevertex);
    drawElementsInstancedEntry(mode, count, type, indices, instancecount, basevertex);
}
GLSHIM_EXPORT void glDrawElementsInstancedBaseVertexBaseInstance(GLenum mode, GLsizei count, GLenum type,
                                                                 const void* indices, GLsizei instancecount,
                                                                 GLint basevertex, GLuint baseinstance) {
    GLSHIM_ENTRY(glDrawElementsInstancedBaseVertexBaseInstance, mode, count, type, indices, instancecount, basevertex,
                 baseinstance);
    GLSHIM_PASS_DRAW(glDrawElementsInstancedBaseVertexBaseInstance, mode, count, type, indices, instancecount,
                     basevertex, baseinstance);
    drawElementsInstancedEntry(mode, count, type, indices, instancecount, basevertex);
}

GLSHIM_EXPORT void glDrawElementsBaseVertex(GLenum mode, GLsizei count, GLenum type, const void* indices,
                                            GLint basevertex) {
    GLSHIM_ENTRY(glDrawElementsBaseVertex, mode, count, type, indices, basevertex);
    GLSHIM_PASS_DRAW(glDrawElementsBaseVertex, mode, count, type, indices, basevertex);
    drawElementsBaseVertexEntry(mode, count, type, indices, basevertex);
}
GLSHIM_EXPORT void glDrawRangeElementsBaseVertex(GLenum mode, GLuint start, GLuint end, GLsizei count, GLenum type,
                                                 const void* indices, GLint basevertex) {
    GLSHIM_ENTRY(glDrawRangeElementsBaseVertex, mode, start, end, count, type, indices, basevertex);
    GLSHIM_PASS_DRAW(glDrawRangeElementsBaseVertex, mode, start, end, count, type, indices, basevertex);
    if (Context* c = ctx(); c && end < start && !c->insideBeginEnd && count >= 0)
        return drawError(*c, GL_INVALID_VALUE);
    // NOTE: [start, end] is only a promise; indices outside it are still drawn correctly.
    drawElementsBaseVertexEntry(mode, count, type, indices, basevertex);
}
GLSHIM_EXPORT void glMultiDrawElementsBaseVertex(GLenum mode, const GLsizei* count, GLenum type,
                                                 const void* const* indices, GLsizei drawcount,
                                                 const GLint* basevertex) {
    GLSHIM_ENTRY(glMultiDrawElementsBaseVertex, mode, count, type, indices, drawcount, basevertex);
    GLSHIM_PASS_DRAW(glMultiDrawElementsBaseVertex, mode, count, type, indices, drawcount, basevertex);
    multiDrawElementsBaseVertexEntry(mode, count, type, indices, drawcount, basevertex);
}

GLSHIM_EXPORT void glDrawArraysIndirect(GLenum mode, const void* indirect) {
    GLSHIM_ENTRY(glDrawArraysIndirect, mode, indirect);
    GLSHIM_PASS_DRAW(glDrawArraysIndirect, mode, indirect);
    drawArraysIndirectCommands(mode, indirect, 1, 0);
}
GLSHIM_EXPORT void glDrawElementsIndirect(GLenum mode, GLenum type, const void* indirect) {
    GLSHIM_ENTRY(glDrawElementsIndirect, mode, type, indirect);
    GLSHIM_PASS_DRAW(glDrawElementsIndirect, mode, type, indirect);
    drawElementsIndirectCommands(mode, type, indirect, 1, 0);
}
GLSHIM_EXPORT void glMultiDrawArraysIndirect(GLenum mode, const void* indirect, GLsizei drawcount, GLsizei stride) {
    GLSHIM_ENTRY(glMultiDrawArraysIndirect, mode, indirect, drawcount, stride);
    GLSHIM_PASS_DRAW(glMultiDrawArraysIndirect, mode, indirect, drawcount, stride);
    drawArraysIndirectCommands(mode, indirect, drawcount, stride);
}
GLSHIM_EXPORT void glMultiDrawElementsIndirect(GLenum mode, GLenum type, const void* indirect, GLsizei drawcount,
                                               GLsizei stride) {
    GLSHIM_ENTRY(glMultiDrawElementsIndirect, mode, type, indirect, drawcount, stride);
    GLSHIM_PASS_DRAW(glMultiDrawElementsIndirect, mode, type, indirect, drawcount, stride);
    drawElementsIndirectCommands(mode, type, indirect, drawcount, stride);
}
GLSHIM_EXPORT void glMultiDrawArraysIndirectCount(GLenum mode, const void* indirect, GLintptr drawcount,
                                                  GLsizei maxdrawcount, GLsizei stride) {
    GLSHIM_ENTRY(glMultiDrawArraysIndirectCount, mode, indirect, drawcount, maxdrawcount, stride);
    GLSHIM_PASS_DRAW(glMultiDrawArraysIndirectCount, mode, indirect, drawcount, maxdrawcount, stride);
    if (GLsizei n = 0; indirectDrawCount(mode, drawcount, maxdrawcount, &n))
        drawArraysIndirectCommands(mode, indirect, n, stride);
}
GLSHIM_EXPORT void glMultiDrawElementsIndirectCount(GLenum mode, GLenum type, const void* indirect, GLintptr drawcount,
                                                    GLsizei maxdrawcount, GLsizei stride) {
    GLSHIM_ENTRY(glMultiDrawElementsIndirectCount, mode, type, indirect, drawcount, maxdrawcount, stride);
    GLSHIM_PASS_DRAW(glMultiDrawElementsIndirectCount, mode, type, indirect, drawcount, maxdrawcount, stride);
    if (GLsizei n = 0; indirectDrawCount(mode, drawcount, maxdrawcount, &n))
        drawElementsIndirectCommands(mode, type, indirect, n, stride);
}
GLSHIM_EXPORT void glMultiDrawArraysIndirectCountARB(GLenum mode, const void* indirect, GLintptr drawcount,
                                                     GLsizei maxdrawcount, GLsizei stride) {
    GLSHIM_ENTRY(glMultiDrawArraysIndirectCountARB, mode, indirect, drawcount, maxdrawcount, stride);
    GLSHIM_PASS_DRAW(glMultiDrawArraysIndirectCountARB, mode, indirect, drawcount, maxdrawcount, stride);
    if (GLsizei n = 0; indirectDrawCount(mode, drawcount, maxdrawcount, &n))
        drawArraysIndirectCommands(mode, indirect, n, stride);
}
GLSHIM_EXPORT void glMultiDrawElementsIndirectCountARB(GLenum mode, GLenum type, const void* indirect,
                                                       GLintptr drawcount, GLsizei maxdrawcount, GLsizei stride) {
    GLSHIM_ENTRY(glMultiDrawElementsIndirectCountARB, mode, type, indirect, drawcount, maxdrawcount, stride);
    GLSHIM_PASS_DRAW(glMultiDrawElementsIndirectCountARB, mode, type, indirect, drawcount, maxdrawcount, stride);
    if (GLsizei n = 0; indirectDrawCount(mode, drawcount, maxdrawcount, &n))
        drawElementsIndirectCommands(mode, type, indirect, n, stride);
}

// ---- The provoking vertex (GL 3.2 §2.19, ARB/EXT_provoking_vertex) -------------------------
// The driver keeps the convention (through lists and attribute stacks too); glshim only notes
// that the program set one, and asks the driver for it where its flat shading needs it.

GLSHIM_EXPORT void glProvokingVertex(GLenum mode) {
    GLSHIM_ENTRY(glProvokingVertex, mode);
    if (Context* c = ctx()) c->provokingVertexUsed = true;
    if (!glshim::api::beforeCall(glshim::api::kCoreProfile, "glProvokingVertex")) return;
    GLSHIM_CALL_DRIVER(glProvokingVertex, mode);
}
GLSHIM_EXPORT void glProvokingVertexEXT(GLenum mode) {
    GLSHIM_ENTRY(glProvokingVertexEXT, mode);
    if (Context* c = ctx()) c->provokingVertexUsed = true;
    if (!glshim::api::beforeCall(0u, "glProvokingVertexEXT")) return;
    GLSHIM_CALL_DRIVER(glProvokingVertexEXT, mode);
}
