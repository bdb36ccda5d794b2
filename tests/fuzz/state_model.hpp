// An independent model of the GL state the fuzzer's calls touch, written from spec notes §2-§5 and §10 and from the decided semantics, not from glshim's code: what every glGet must answer and which error each call raises.
#pragma once

#include <GL/gl.h>
#include <GL/glext.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <map>
#include <memory>
#include <set>
#include <vector>

namespace glshim::fuzz {

inline constexpr int kMaxLights = 8;
inline constexpr int kMaxAttribDepth = 16;
inline constexpr int kMaxClientAttribDepth = 16;
inline constexpr int kMaxListNesting = 64;
inline constexpr int kMaxGenListsRange = 1 << 20;  // glshim's limit: more names at once is OUT_OF_MEMORY
inline constexpr int kStackMax[3] = {32, 32, 10};  // modelview, projection, texture (Mesa's depths)
inline constexpr int kMaxViewport = 16384;
inline constexpr std::size_t kFuzzBufferSize = 4096;

// ---- The calls ---------------------------------------------------------------------------

enum class OpKind : std::uint8_t {
    Light, Material, LightModel, Enable, ColorMaterial, ShadeModel, FrontFace,
    MatrixMode, LoadIdentity, LoadMatrix, MultMatrix, Translate, Rotate, Scale, Frustum, Ortho, PushMatrix, PopMatrix,
    PushAttrib, PopAttrib, Viewport, DepthRange,
    Begin, End, Vertex, Normal, Color, SecondaryColor, TexCoord, EdgeFlag, Rect,
    NewList, EndList, CallList, CallLists, DeleteLists, GenLists, ListBase, IsList,
    GenBuffer, BindBuffer, BufferData, BufferSubData, MapBuffer, UnmapBuffer, DeleteBuffer, WriteMapped,
    ArrayPointer, ClientState, PushClientAttrib, PopClientAttrib, DrawArrays, DrawElements, ArrayElement,
    LightVertices, GetError, Fill, Precision, NoContext, Recreate, OtherThread, RedefineLoop,
    Count
};

// One decoded call with its arguments. `form` picks the entry point variant (f, i, fv, iv; the
// number of components; the matrix element type...).
struct Op {
    OpKind kind = OpKind::GetError;
    std::uint8_t form = 0;
    GLenum e[3] = {0, 0, 0};
    float f[16] = {};
    double d[6] = {};
    std::int32_t i[4] = {0, 0, 0, 0};
    std::uint32_t u[3] = {0, 0, 0};
    std::vector<std::uint32_t> offsets;  // CallLists: the offsets read from the caller's array now
    std::uintptr_t ptr = 0;              // ArrayPointer: the pointer passed
    // Draws and glArrayElement compiled into a list are dereferenced then (GL 2.1 §5.4): what was
    // found.
    GLenum recordedError = GL_NO_ERROR;
    bool recordedDraw = false;  // geometry (or an element) was recorded
    unsigned recordedAttribs = 0;
    bool recordedVertex = false;
};

// Ops recorded into a display list; the rest execute at once even while compiling (GL 2.1 §5.4).
inline bool isCompiled(OpKind k) {
    switch (k) {
        case OpKind::NewList: case OpKind::EndList: case OpKind::DeleteLists: case OpKind::GenLists:
        case OpKind::IsList: case OpKind::GenBuffer: case OpKind::BindBuffer: case OpKind::BufferData:
        case OpKind::BufferSubData: case OpKind::MapBuffer: case OpKind::UnmapBuffer: case OpKind::DeleteBuffer:
        case OpKind::WriteMapped: case OpKind::ArrayPointer: case OpKind::ClientState:
        case OpKind::PushClientAttrib: case OpKind::PopClientAttrib: case OpKind::LightVertices:
        case OpKind::GetError: case OpKind::Fill: case OpKind::Precision: case OpKind::NoContext:
        case OpKind::Recreate: case OpKind::OtherThread: case OpKind::RedefineLoop:
            return false;
        default: return true;
    }
}

// ---- State -------------------------------------------------------------------------------

using Vec4 = std::array<float, 4>;
using Mat = std::array<float, 16>;  // column-major, as stored (float)

struct LightM {
    Vec4 ambient{0, 0, 0, 1}, diffuse{0, 0, 0, 1}, specular{0, 0, 0, 1}, position{0, 0, 1, 0};
    std::array<float, 3> spotDirection{0, 0, -1};
    float exponent = 0, cutoff = 180, k0 = 1, k1 = 0, k2 = 0;
    // Set through a modelview the model could not follow exactly: read back from glshim.
    bool positionUnknown = false, directionUnknown = false;
};

struct MaterialM {
    Vec4 ambient{0.2f, 0.2f, 0.2f, 1}, diffuse{0.8f, 0.8f, 0.8f, 1}, specular{0, 0, 0, 1}, emission{0, 0, 0, 1};
    float shininess = 0;
    std::array<float, 3> indexes{0, 1, 1};
    bool unknown[4] = {false, false, false, false};  // ambient, diffuse, specular, emission
};

// GL_LIGHTING_BIT (spec notes §4): everything, the lighting enables included.
struct LightingM {
    LightM lights[kMaxLights];
    bool lightEnabled[kMaxLights] = {};
    MaterialM material[2];
    Vec4 modelAmbient{0.2f, 0.2f, 0.2f, 1};
    bool localViewer = false, twoSide = false;
    GLenum colorControl = GL_SINGLE_COLOR, cmFace = GL_FRONT_AND_BACK, cmMode = GL_AMBIENT_AND_DIFFUSE;
    bool cmEnabled = false, lightingEnabled = false;
    GLenum shadeModel = GL_SMOOTH;
    LightingM() {
        lights[0].diffuse = {1, 1, 1, 1};
        lights[0].specular = {1, 1, 1, 1};
    }
};

// Caps glshim records without interpreting, with their initial values; the polygon-group ones
// are saved by GL_POLYGON_BIT too.
inline constexpr GLenum kRecordedCaps[] = {GL_DEPTH_TEST, GL_BLEND, GL_CULL_FACE, GL_DITHER, GL_TEXTURE_2D, GL_FOG,
                                           GL_POLYGON_OFFSET_FILL};
inline bool recordedCapInitial(GLenum cap) { return cap == GL_DITHER; }
inline bool isPolygonCap(GLenum cap) { return cap == GL_CULL_FACE || cap == GL_POLYGON_OFFSET_FILL; }

struct CurrentM {
    Vec4 color{1, 1, 1, 1}, secondary{0, 0, 0, 1}, texCoord{0, 0, 0, 1};
    std::array<float, 3> normal{0, 0, 1};
    bool edgeFlag = true;
    // Indeterminate after array draws (GL 2.1 §2.8): read back from glshim.
    bool colorUnknown = false, secondaryUnknown = false, normalUnknown = false, texUnknown = false,
         edgeUnknown = false;
};

struct MatEntry {
    Mat m{1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1};
    bool unknown = false;
};

enum ArrayKindM { kVertexA, kNormalA, kColorA, kSecondaryA, kIndexA, kTexA, kFogA, kEdgeA, kArrayCount };

struct ArrayM {
    bool enabled = false;
    GLint size = 4;
    GLenum type = GL_FLOAT;
    GLsizei stride = 0;
    std::uintptr_t pointer = 0;  // as given (a client address or a buffer offset)
    GLuint buffer = 0;
    bool orphaned = false;
};

struct ClientM {
    std::array<ArrayM, kArrayCount> arrays;
    GLuint arrayBuffer = 0, elementBuffer = 0, packBuffer = 0, unpackBuffer = 0;
    ClientM() {
        arrays[kSecondaryA].size = 3;
        arrays[kNormalA].size = 3;
        arrays[kIndexA].size = arrays[kFogA].size = arrays[kEdgeA].size = 1;
        arrays[kEdgeA].type = GL_UNSIGNED_BYTE;
    }
};

struct BufferM {
    std::vector<std::uint8_t> data;
    bool mapped = false;
};

struct AttribM {
    GLbitfield mask = 0;
    LightingM lighting;
    // GL_ENABLE_BIT
    bool lightingE = false, cmE = false, normalizeE = false, rescaleE = false, colorSumE = false;
    bool lightsE[kMaxLights] = {};
    std::map<GLenum, bool> caps;
    // GL_TRANSFORM_BIT
    GLenum matrixMode = GL_MODELVIEW;
    bool normalizeT = false, rescaleT = false;
    CurrentM current;
    std::array<int, 4> viewport{};
    std::array<float, 2> depthRange{0, 1};
    GLenum frontFace = GL_CCW;
    std::map<GLenum, bool> polygonCaps;
    GLuint listBase = 0;
};

struct ClientAttribM {
    GLbitfield mask = 0;
    ClientM client;
};

using List = std::vector<Op>;

struct Model {
    LightingM L;
    bool normalize = false, rescale = false, colorSum = false;
    std::map<GLenum, bool> caps;  // recorded caps that were set
    CurrentM cur;
    GLenum matrixMode = GL_MODELVIEW;
    std::vector<MatEntry> stacks[3] = {{MatEntry{}}, {MatEntry{}}, {MatEntry{}}};
    std::array<int, 4> viewport{0, 0, 64, 64};
    std::array<float, 2> depthRange{0, 1};
    GLenum frontFace = GL_CCW;
    std::vector<AttribM> attribStack;

    std::map<GLuint, std::shared_ptr<const List>> lists;
    std::shared_ptr<List> compiling;
    GLuint compilingName = 0;
    GLenum compilingMode = 0;
    GLuint listBase = 0;
    int callDepth = 0;

    ClientM client;
    std::vector<ClientAttribM> clientStack;
    std::map<GLuint, BufferM> buffers;
    std::set<GLuint> reservedBuffers;

    bool inside = false;
    GLenum error = GL_NO_ERROR;
    const std::uint8_t* fuzzBuffer = nullptr;  // client arrays point into it

    void setError(GLenum e) {
        if (error == GL_NO_ERROR) error = e;
    }
    GLenum takeError() {
        const GLenum e = error;
        error = GL_NO_ERROR;
        return e;
    }
    int stackIndex() const { return matrixMode == GL_PROJECTION ? 1 : matrixMode == GL_TEXTURE ? 2 : 0; }
    MatEntry& top() { return stacks[stackIndex()].back(); }
    bool compilingNow() const { return compiling && callDepth == 0; }
};

// ---- Conversions of GL 2.1 Table 2.9 and §6.1.2 ---------------------------------------------

inline float intColor(std::int32_t c) { return static_cast<float>((2.0 * c + 1.0) / 4294967295.0); }
inline float byteColor(std::int8_t c) { return static_cast<float>((2.0 * c + 1.0) / 255.0); }
inline float ubyteColor(std::uint8_t c) { return static_cast<float>(c / 255.0); }

// ---- Matrices (GL 2.1 §2.11.2): products in double of the stored floats, stored as float ----

using DMat = std::array<double, 16>;

inline DMat toD(const Mat& m) {
    DMat r{};
    for (int i = 0; i < 16; ++i) r[static_cast<std::size_t>(i)] = m[static_cast<std::size_t>(i)];
    return r;
}
inline DMat identityD() { return {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1}; }
inline DMat mulD(const DMat& a, const DMat& b) {
    DMat r{};
    for (int c = 0; c < 4; ++c)
        for (int row = 0; row < 4; ++row) {
            double s = 0.0;
            for (int k = 0; k < 4; ++k)
                s += a[static_cast<std::size_t>(k * 4 + row)] * b[static_cast<std::size_t>(c * 4 + k)];
            r[static_cast<std::size_t>(c * 4 + row)] = s;
        }
    return r;
}
inline Mat toF(const DMat& m) {
    Mat r{};
    for (int i = 0; i < 16; ++i) r[static_cast<std::size_t>(i)] = static_cast<float>(m[static_cast<std::size_t>(i)]);
    return r;
}
// True if the model can no longer follow the stored values exactly enough to compare them:
// non-finite entries or magnitudes where float rounding of different summation orders shows.
inline bool beyondModel(const Mat& m) {
    for (float v : m)
        if (!std::isfinite(v) || std::fabs(v) > 1e20f) return true;
    return false;
}

inline DMat rotationD(double angle, double x, double y, double z) {
    if (!std::isfinite(x) || !std::isfinite(y) || !std::isfinite(z)) return identityD();
    const double m = std::max(std::fabs(x), std::max(std::fabs(y), std::fabs(z)));
    if (m == 0.0) return identityD();  // no axis
    x /= m;
    y /= m;
    z /= m;
    const double len = std::sqrt(x * x + y * y + z * z);
    x /= len;
    y /= len;
    z /= len;
    const double a = angle * 3.14159265358979323846 / 180.0, c = std::cos(a), s = std::sin(a), t = 1.0 - c;
    return {x * x * t + c,     y * x * t + z * s, x * z * t - y * s, 0,
            x * y * t - z * s, y * y * t + c,     y * z * t + x * s, 0,
            x * z * t + y * s, y * z * t - x * s, z * z * t + c,     0,
            0,                 0,                 0,                 1};
}

// ---- The model's reaction to each call ------------------------------------------------------
// (errors per GL 2.1 §2.5 / spec notes §5, state per spec notes §2-§4 and §10)

class Semantics {
public:
    explicit Semantics(Model& m) : m_(m) {}

    // Applies a call as GL would: records it while compiling, executes it unless GL_COMPILE.
    // `replay` is true for ops run from a display list.
    void apply(const Op& op, bool replay = false) {
        if (m_.compilingNow() && isCompiled(op.kind)) {
            record(op);
            if (m_.compilingMode == GL_COMPILE) return;
        }
        execute(op, replay);
    }

    // Results of calls the model cannot predict but must check: names handed out.
    void genLists(GLsizei range, GLuint first) {
        if (m_.inside) return m_.setError(GL_INVALID_OPERATION);
        if (range < 0) return m_.setError(GL_INVALID_VALUE);
        if (range > kMaxGenListsRange) return m_.setError(GL_OUT_OF_MEMORY);
        for (GLsizei k = 0; k < range; ++k) m_.lists[first + static_cast<GLuint>(k)] = std::make_shared<List>();
    }

    // The offsets a glCallLists array holds, for the element type, or false for a bad type.
    static bool decodeNames(GLenum type, const std::uint8_t* p, std::int32_t n, std::vector<std::uint32_t>& out) {
        out.clear();
        for (std::int32_t k = 0; k < n; ++k) {
            std::uint32_t v = 0;
            switch (type) {
                case GL_BYTE: v = static_cast<std::uint32_t>(static_cast<std::int32_t>(static_cast<std::int8_t>(p[k]))); break;
                case GL_UNSIGNED_BYTE: v = p[k]; break;
                case GL_SHORT: { std::int16_t s; std::memcpy(&s, p + 2 * k, 2); v = static_cast<std::uint32_t>(static_cast<std::int32_t>(s)); break; }
                case GL_UNSIGNED_SHORT: { std::uint16_t s; std::memcpy(&s, p + 2 * k, 2); v = s; break; }
                case GL_INT: case GL_UNSIGNED_INT: std::memcpy(&v, p + 4 * k, 4); break;
                case GL_FLOAT: {
                    // Names are integers: toward zero, NaN → 0, saturating outside the GLint range.
                    float f;
                    std::memcpy(&f, p + 4 * k, 4);
                    const std::int32_t i = std::isnan(f) ? 0 : f >= 2147483648.0f ? 2147483647
                                           : f < -2147483648.0f ? (-2147483647 - 1) : static_cast<std::int32_t>(f);
                    v = static_cast<std::uint32_t>(i);
                    break;
                }
                case GL_2_BYTES: v = static_cast<std::uint32_t>(p[2 * k]) << 8 | p[2 * k + 1]; break;
                case GL_3_BYTES: v = static_cast<std::uint32_t>(p[3 * k]) << 16 | static_cast<std::uint32_t>(p[3 * k + 1]) << 8 | p[3 * k + 2]; break;
                case GL_4_BYTES: v = static_cast<std::uint32_t>(p[4 * k]) << 24 | static_cast<std::uint32_t>(p[4 * k + 1]) << 16 |
                                     static_cast<std::uint32_t>(p[4 * k + 2]) << 8 | p[4 * k + 3]; break;
                default: return false;
            }
            out.push_back(v);
        }
        return true;
    }
    static std::size_t callListsElementSize(GLenum type) {
        switch (type) {
            case GL_BYTE: case GL_UNSIGNED_BYTE: return 1;
            case GL_SHORT: case GL_UNSIGNED_SHORT: case GL_2_BYTES: return 2;
            case GL_3_BYTES: return 3;
            case GL_INT: case GL_UNSIGNED_INT: case GL_FLOAT: case GL_4_BYTES: return 4;
            default: return 0;
        }
    }

    // Whether glCallList(name) now runs at most `budget` commands. NOTE: a list that calls
    // itself twice runs 2^64 commands within the nesting limit, in any GL; the harness does not
    // issue such calls (a hang is not what it looks for).
    bool callWithin(GLuint name, std::uint64_t budget) const {
        std::uint64_t count = 0;
        GLuint base = m_.listBase;
        bool baseKnown = true;
        bool inside = m_.inside;
        return walk(name, m_.callDepth, budget, count, base, baseKnown, inside);
    }

    // A draw's outcome from the arrays as they are now (GL 2.1 §2.8, §2.9 and glshim's guards): the
    // error, or none with `reads` telling whether vertex data is read at all.
    struct DrawCheck {
        GLenum error = GL_NO_ERROR;
        bool reads = false;
        std::uint64_t limit = ~std::uint64_t{0};  // elements readable in every buffer-backed array
        unsigned attribs = 0;                     // bits of the enabled attribute arrays
    };
    static std::size_t typeSize(GLenum t) {
        switch (t) {
            case GL_BYTE: case GL_UNSIGNED_BYTE: return 1;
            case GL_SHORT: case GL_UNSIGNED_SHORT: return 2;
            case GL_INT: case GL_UNSIGNED_INT: case GL_FLOAT: return 4;
            case GL_DOUBLE: return 8;
            default: return 0;
        }
    }
    static std::size_t elementSize(const ArrayM& a) { return static_cast<std::size_t>(a.size) * typeSize(a.type); }
    static std::size_t strideOf(const ArrayM& a) { return a.stride ? static_cast<std::size_t>(a.stride) : elementSize(a); }
    // The arrays a draw reads (the index and fog arrays feed nothing glshim computes).
    static constexpr ArrayKindM kReadArrays[6] = {kVertexA, kNormalA, kColorA, kSecondaryA, kTexA, kEdgeA};

    DrawCheck resolve() const {
        DrawCheck r;
        for (ArrayKindM k : kReadArrays) {
            const ArrayM& a = m_.client.arrays[k];
            if (!a.enabled) continue;
            if (k != kVertexA) r.attribs |= 1u << k;
            if (a.orphaned) { r.error = GL_INVALID_OPERATION; return r; }
            if (a.buffer == 0) {
                if (a.pointer == 0) { r.error = GL_INVALID_OPERATION; return r; }  // NULL client pointer
                continue;
            }
            const auto it = m_.buffers.find(a.buffer);
            if (it == m_.buffers.end() || it->second.mapped) { r.error = GL_INVALID_OPERATION; return r; }
            const std::size_t size = it->second.data.size(), e = elementSize(a);
            const std::uintptr_t off = a.pointer;
            const std::uint64_t count = (off > size || size - off < e) ? 0 : (size - off - e) / strideOf(a) + 1;
            r.limit = std::min(r.limit, count);
        }
        r.reads = true;
        return r;
    }

private:
    bool walk(GLuint name, int depth, std::uint64_t budget, std::uint64_t& count, GLuint& base, bool& baseKnown,
              bool& inside) const {
        if (depth >= kMaxListNesting) return true;
        const auto it = m_.lists.find(name);
        if (it == m_.lists.end()) return true;
        for (const Op& op : *it->second) {
            if (++count > budget) return false;
            switch (op.kind) {
                case OpKind::CallList:
                    if (!walk(op.u[0], depth + 1, budget, count, base, baseKnown, inside)) return false;
                    break;
                case OpKind::CallLists:
                    if (!baseKnown) return false;
                    for (std::uint32_t off : op.offsets)
                        if (!walk(base + off, depth + 1, budget, count, base, baseKnown, inside)) return false;
                    break;
                // glListBase between Begin and End is an INVALID_OPERATION and changes nothing.
                case OpKind::ListBase:
                    if (!inside) base = op.u[0];
                    break;
                case OpKind::Begin:  // a bad mode fails outside; a nested Begin fails, still inside
                    if (op.e[0] <= GL_POLYGON) inside = true;
                    break;
                case OpKind::End: inside = false; break;   // an End outside fails, still outside
                case OpKind::PopAttrib: baseKnown = false; break;  // may restore another base
                default: break;
            }
        }
        return true;
    }

    void record(const Op& op) {
        Op r = op;
        if (op.kind == OpKind::DrawArrays || op.kind == OpKind::DrawElements) {
            const DrawCheck d = drawCheck(op);
            r.recordedError = d.error;
            r.recordedDraw = d.error == GL_NO_ERROR && d.reads;
            r.recordedAttribs = d.attribs;
            if (r.recordedError == GL_NO_ERROR && !r.recordedDraw) return;  // nothing drawn: nothing recorded
        } else if (op.kind == OpKind::ArrayElement) {
            const DrawCheck d = elementCheck(op.i[0]);
            r.recordedError = d.error;
            r.recordedDraw = d.error == GL_NO_ERROR && (d.attribs != 0 || m_.client.arrays[kVertexA].enabled);
            r.recordedAttribs = d.attribs;
            r.recordedVertex = m_.client.arrays[kVertexA].enabled;
            if (r.recordedError == GL_NO_ERROR && !r.recordedDraw) return;
        }
        m_.compiling->push_back(r);
    }

    // Errors of a draw as issued now (GL 2.1 §2.6.3, §2.8, §2.9; glshim guards for negative firsts,
    // NULL client pointers and reads past a buffer object).
    DrawCheck drawCheck(const Op& op) const {
        DrawCheck r;
        if (m_.inside) { r.error = GL_INVALID_OPERATION; return r; }
        const GLenum mode = op.e[0];
        if (mode > GL_POLYGON) { r.error = GL_INVALID_ENUM; return r; }
        if (op.kind == OpKind::DrawArrays) {
            const std::int32_t first = op.i[0], count = op.i[1];
            if (count < 0 || first < 0) { r.error = GL_INVALID_VALUE; return r; }
            if (count == 0 || !m_.client.arrays[kVertexA].enabled) return r;
            DrawCheck s = resolve();
            if (s.error) return s;
            if (static_cast<std::uint64_t>(first) + static_cast<std::uint64_t>(count) - 1 >= s.limit) {
                s.error = GL_INVALID_OPERATION;
                return s;
            }
            return s;
        }
        // DrawElements / DrawRangeElements (form bit 0): i[0] count, e[1] type, u[0] offset,
        // u[1..2] the range; form bit 1: a NULL client index pointer.
        const std::int32_t count = op.i[0];
        if (count < 0 || ((op.form & 1) && op.u[2] < op.u[1])) { r.error = GL_INVALID_VALUE; return r; }
        const std::size_t isize = op.e[1] == GL_UNSIGNED_BYTE ? 1 : op.e[1] == GL_UNSIGNED_SHORT ? 2
                                  : op.e[1] == GL_UNSIGNED_INT ? 4 : 0;
        if (isize == 0) { r.error = GL_INVALID_ENUM; return r; }
        if (count == 0 || !m_.client.arrays[kVertexA].enabled) return r;
        const std::size_t bytes = static_cast<std::size_t>(count) * isize;
        const std::uint8_t* src = nullptr;
        if (m_.client.elementBuffer) {
            const auto it = m_.buffers.find(m_.client.elementBuffer);
            if (it == m_.buffers.end() || it->second.mapped) { r.error = GL_INVALID_OPERATION; return r; }
            const std::size_t size = it->second.data.size();
            if (op.u[0] > size || size - op.u[0] < bytes) { r.error = GL_INVALID_OPERATION; return r; }
            src = it->second.data.data() + op.u[0];
        } else {
            if (op.form & 2) { r.error = GL_INVALID_VALUE; return r; }  // NULL indices (a glshim guard)
            src = m_.fuzzBuffer + op.u[0];
        }
        DrawCheck s = resolve();
        if (s.error) return s;
        std::uint32_t maxIndex = 0;
        for (std::int32_t k = 0; k < count; ++k) {
            std::uint32_t v = 0;
            std::memcpy(&v, src + static_cast<std::size_t>(k) * isize, isize);  // little-endian host
            maxIndex = std::max(maxIndex, v);
        }
        if (maxIndex >= s.limit) s.error = GL_INVALID_OPERATION;
        return s;
    }

    DrawCheck elementCheck(std::int32_t i) const {
        DrawCheck r;
        if (i < 0) { r.error = GL_INVALID_VALUE; return r; }
        DrawCheck s = resolve();
        if (s.error) return s;
        if (!m_.client.arrays[kVertexA].enabled && s.attribs == 0) { s.reads = false; return s; }
        if (static_cast<std::uint64_t>(i) >= s.limit) s.error = GL_INVALID_OPERATION;
        return s;
    }

    // The attributes an array draw or element leaves indeterminate (GL 2.1 §2.8) or sets.
    void attribsTouched(unsigned attribs) {
        if (attribs & (1u << kNormalA)) m_.cur.normalUnknown = true;
        if (attribs & (1u << kColorA)) {
            m_.cur.colorUnknown = true;
            colorMaterialFollows();
        }
        if (attribs & (1u << kSecondaryA)) m_.cur.secondaryUnknown = true;
        if (attribs & (1u << kTexA)) m_.cur.texUnknown = true;
        if (attribs & (1u << kEdgeA)) m_.cur.edgeUnknown = true;
    }

    // spec notes §3: the tracked properties of the tracked faces become the current color.
    void colorMaterialFollows() {
        if (!m_.L.cmEnabled) return;
        const bool faces[2] = {m_.L.cmFace != GL_BACK, m_.L.cmFace != GL_FRONT};
        for (int f = 0; f < 2; ++f) {
            if (!faces[f]) continue;
            MaterialM& mt = m_.L.material[f];
            auto set = [&](Vec4& v, int bit) {
                v = m_.cur.color;
                mt.unknown[bit] = m_.cur.colorUnknown;
            };
            switch (m_.L.cmMode) {
                case GL_AMBIENT: set(mt.ambient, 0); break;
                case GL_DIFFUSE: set(mt.diffuse, 1); break;
                case GL_SPECULAR: set(mt.specular, 2); break;
                case GL_EMISSION: set(mt.emission, 3); break;
                default: set(mt.ambient, 0); set(mt.diffuse, 1); break;
            }
        }
    }
    static unsigned trackedBits(GLenum mode) {
        switch (mode) {
            case GL_AMBIENT: return 1u;
            case GL_DIFFUSE: return 2u;
            case GL_SPECULAR: return 4u;
            case GL_EMISSION: return 8u;
            default: return 3u;
        }
    }

    void execute(const Op& op, bool replay) {
        Model& m = m_;
        const bool in = m.inside;
        switch (op.kind) {
            case OpKind::Light: return light(op);
            case OpKind::Material: return material(op);
            case OpKind::LightModel: return lightModel(op);
            case OpKind::Enable: return enable(op.e[0], op.form != 0);
            case OpKind::ColorMaterial: {
                if (in) return m.setError(GL_INVALID_OPERATION);
                const GLenum face = op.e[0], mode = op.e[1];
                const bool faceOk = face == GL_FRONT || face == GL_BACK || face == GL_FRONT_AND_BACK;
                const bool modeOk = mode == GL_EMISSION || mode == GL_AMBIENT || mode == GL_DIFFUSE ||
                                    mode == GL_SPECULAR || mode == GL_AMBIENT_AND_DIFFUSE;
                if (!faceOk || !modeOk) return m.setError(GL_INVALID_ENUM);
                m.L.cmFace = face;
                m.L.cmMode = mode;
                colorMaterialFollows();  // takes effect at once while tracking (spec notes §3)
                return;
            }
            case OpKind::ShadeModel:
                if (in) return m.setError(GL_INVALID_OPERATION);
                if (op.e[0] != GL_FLAT && op.e[0] != GL_SMOOTH) return m.setError(GL_INVALID_ENUM);
                m.L.shadeModel = op.e[0];
                return;
            case OpKind::FrontFace:
                if (in) return m.setError(GL_INVALID_OPERATION);
                if (op.e[0] != GL_CW && op.e[0] != GL_CCW) return m.setError(GL_INVALID_ENUM);
                m.frontFace = op.e[0];
                return;
            case OpKind::MatrixMode:
                if (in) return m.setError(GL_INVALID_OPERATION);
                if (op.e[0] != GL_MODELVIEW && op.e[0] != GL_PROJECTION && op.e[0] != GL_TEXTURE)
                    return m.setError(GL_INVALID_ENUM);
                m.matrixMode = op.e[0];
                return;
            case OpKind::LoadIdentity:
                if (in) return m.setError(GL_INVALID_OPERATION);
                m.top() = MatEntry{};
                return;
            case OpKind::LoadMatrix:
            case OpKind::MultMatrix: {
                if (in) return m.setError(GL_INVALID_OPERATION);
                DMat a{};
                for (int c = 0; c < 4; ++c)
                    for (int r = 0; r < 4; ++r) {
                        const int src = op.form & 2 ? r * 4 + c : c * 4 + r;  // form bit 1: transpose
                        // The d forms carry the same (float) values, exactly widened.
                        a[static_cast<std::size_t>(c * 4 + r)] = static_cast<double>(op.f[src]);
                    }
                if (op.kind == OpKind::LoadMatrix) return setTop(a, false);
                return setTop(mulD(toD(m.top().m), a), m.top().unknown);
            }
            case OpKind::Translate: {
                if (in) return m.setError(GL_INVALID_OPERATION);
                DMat t = identityD();
                t[12] = op.d[0];
                t[13] = op.d[1];
                t[14] = op.d[2];
                return setTop(mulD(toD(m.top().m), t), m.top().unknown);
            }
            case OpKind::Scale: {
                if (in) return m.setError(GL_INVALID_OPERATION);
                DMat s = identityD();
                s[0] = op.d[0];
                s[5] = op.d[1];
                s[10] = op.d[2];
                return setTop(mulD(toD(m.top().m), s), m.top().unknown);
            }
            case OpKind::Rotate:
                if (in) return m.setError(GL_INVALID_OPERATION);
                // Huge angles: sin and cos of an argument that one rounding moves by whole turns.
                return setTop(mulD(toD(m.top().m), rotationD(op.d[0], op.d[1], op.d[2], op.d[3])),
                              m.top().unknown || !(std::fabs(op.d[0]) < 1e5));
            case OpKind::Frustum:
            case OpKind::Ortho: {
                if (in) return m.setError(GL_INVALID_OPERATION);
                const double l = op.d[0], r = op.d[1], b = op.d[2], t = op.d[3], n = op.d[4], f = op.d[5];
                DMat p{};
                if (op.kind == OpKind::Frustum) {
                    if (n <= 0.0 || f <= 0.0 || n == f || l == r || b == t) return m.setError(GL_INVALID_VALUE);
                    p[0] = 2 * n / (r - l);
                    p[5] = 2 * n / (t - b);
                    p[8] = (r + l) / (r - l);
                    p[9] = (t + b) / (t - b);
                    p[10] = -(f + n) / (f - n);
                    p[11] = -1;
                    p[14] = -2 * f * n / (f - n);
                } else {
                    if (l == r || b == t || n == f) return m.setError(GL_INVALID_VALUE);
                    p = identityD();
                    p[0] = 2 / (r - l);
                    p[5] = 2 / (t - b);
                    p[10] = -2 / (f - n);
                    p[12] = -(r + l) / (r - l);
                    p[13] = -(t + b) / (t - b);
                    p[14] = -(f + n) / (f - n);
                }
                return setTop(mulD(toD(m.top().m), p), m.top().unknown);
            }
            case OpKind::PushMatrix: {
                if (in) return m.setError(GL_INVALID_OPERATION);
                auto& s = m.stacks[m.stackIndex()];
                if (static_cast<int>(s.size()) >= kStackMax[m.stackIndex()]) return m.setError(GL_STACK_OVERFLOW);
                s.push_back(s.back());
                return;
            }
            case OpKind::PopMatrix: {
                if (in) return m.setError(GL_INVALID_OPERATION);
                auto& s = m.stacks[m.stackIndex()];
                if (s.size() <= 1) return m.setError(GL_STACK_UNDERFLOW);
                s.pop_back();
                return;
            }
            case OpKind::PushAttrib: return pushAttrib(op.u[0]);
            case OpKind::PopAttrib: return popAttrib();
            case OpKind::Viewport:
                if (in) return m.setError(GL_INVALID_OPERATION);
                if (op.i[2] < 0 || op.i[3] < 0) return m.setError(GL_INVALID_VALUE);
                m.viewport = {op.i[0], op.i[1], std::min(op.i[2], kMaxViewport), std::min(op.i[3], kMaxViewport)};
                return;
            case OpKind::DepthRange: {
                if (in) return m.setError(GL_INVALID_OPERATION);
                auto clamp01 = [](double v) { return static_cast<float>(v > 0.0 ? (v < 1.0 ? v : 1.0) : 0.0); };
                m.depthRange = {clamp01(op.d[0]), clamp01(op.d[1])};
                return;
            }
            case OpKind::Begin:
                if (in) return m.setError(GL_INVALID_OPERATION);
                if (op.e[0] > GL_POLYGON) return m.setError(GL_INVALID_ENUM);
                m.inside = true;
                return;
            case OpKind::End:
                if (!in) return m.setError(GL_INVALID_OPERATION);
                m.inside = false;
                return;
            case OpKind::Vertex: return;  // a vertex changes no state (outside Begin/End: no effect)
            case OpKind::Normal:
                m.cur.normal = {op.f[0], op.f[1], op.f[2]};
                m.cur.normalUnknown = false;
                return;
            case OpKind::Color:
                m.cur.color = {op.f[0], op.f[1], op.f[2], op.f[3]};
                m.cur.colorUnknown = false;
                colorMaterialFollows();
                return;
            case OpKind::SecondaryColor:
                m.cur.secondary = {op.f[0], op.f[1], op.f[2], 1.0f};
                m.cur.secondaryUnknown = false;
                return;
            case OpKind::TexCoord:
                m.cur.texCoord = {op.f[0], op.f[1], op.f[2], op.f[3]};
                m.cur.texUnknown = false;
                return;
            case OpKind::EdgeFlag:
                m.cur.edgeFlag = op.form != 0;
                m.cur.edgeUnknown = false;
                return;
            case OpKind::Rect:
                // GL 2.1 §2.6.3: not allowed between Begin and End: an error, ignored. A list keeps
                // the glRect itself (GL 2.1 §5.4), which fails the same way when the list runs
                // inside a primitive (its Begin(POLYGON) … End never closes the open one).
                if (!in) return;  // Begin(POLYGON) … End: no state left behind
                m.setError(GL_INVALID_OPERATION);
                return;
            case OpKind::NewList:
                if (in) return m.setError(GL_INVALID_OPERATION);
                if (op.e[0] != GL_COMPILE && op.e[0] != GL_COMPILE_AND_EXECUTE) return m.setError(GL_INVALID_ENUM);
                if (op.u[0] == 0) return m.setError(GL_INVALID_VALUE);
                if (m.compiling) return m.setError(GL_INVALID_OPERATION);
                m.compiling = std::make_shared<List>();
                m.compilingName = op.u[0];
                m.compilingMode = op.e[0];
                return;
            case OpKind::EndList:
                if (in || !m.compiling) return m.setError(GL_INVALID_OPERATION);
                m.lists[m.compilingName] = m.compiling;  // replaced only now (GL 2.1 §5.4)
                m.compiling.reset();
                m.compilingName = 0;
                m.compilingMode = 0;
                return;
            case OpKind::CallList: return callList(op.u[0]);
            case OpKind::CallLists: {
                const std::int32_t n = op.i[0];
                if (n < 0) return m.setError(GL_INVALID_VALUE);
                if (callListsElementSize(op.e[0]) == 0) return m.setError(GL_INVALID_ENUM);
                for (std::uint32_t off : op.offsets) callList(m.listBase + off);
                return;
            }
            case OpKind::DeleteLists:
                if (in) return m.setError(GL_INVALID_OPERATION);
                if (op.i[0] < 0) return m.setError(GL_INVALID_VALUE);
                for (auto it = m.lists.lower_bound(op.u[0]); it != m.lists.end();) {
                    // [name, name + range): no wrap past the last name.
                    if (static_cast<std::uint64_t>(it->first) >= std::uint64_t{op.u[0]} + static_cast<std::uint64_t>(op.i[0])) break;
                    it = m.lists.erase(it);
                }
                return;
            case OpKind::ListBase:
                if (in) return m.setError(GL_INVALID_OPERATION);
                m.listBase = op.u[0];
                return;
            case OpKind::DrawArrays:
            case OpKind::DrawElements: {
                if (replay) {
                    if (op.recordedError) return m.setError(op.recordedError);
                    if (in) return m.setError(GL_INVALID_OPERATION);
                    attribsTouched(op.recordedAttribs);  // the list replays the arrays' values
                    return;
                }
                const DrawCheck d = drawCheck(op);
                if (d.error) return m.setError(d.error);
                if (d.reads) attribsTouched(d.attribs);  // indeterminate after the draw (GL 2.1 §2.8)
                return;
            }
            case OpKind::ArrayElement: {
                if (replay) {
                    if (op.recordedError) return m.setError(op.recordedError);
                    attribsTouched(op.recordedAttribs);
                    return;
                }
                const DrawCheck d = elementCheck(op.i[0]);
                if (d.error) return m.setError(d.error);
                attribsTouched(d.attribs);
                return;
            }
            case OpKind::GetError:
                if (in) return m.setError(GL_INVALID_OPERATION);
                return;  // the harness compares and clears
            case OpKind::ArrayPointer: return arrayPointer(op);
            case OpKind::ClientState: {
                if (in) return m.setError(GL_INVALID_OPERATION);
                const int k = clientCap(op.e[0]);
                if (k < 0) return m.setError(GL_INVALID_ENUM);
                m.client.arrays[static_cast<std::size_t>(k)].enabled = op.form != 0;
                return;
            }
            case OpKind::PushClientAttrib:
                if (in) return m.setError(GL_INVALID_OPERATION);
                if (static_cast<int>(m.clientStack.size()) >= kMaxClientAttribDepth) return m.setError(GL_STACK_OVERFLOW);
                m.clientStack.push_back({op.u[0], m.client});
                return;
            case OpKind::PopClientAttrib: {
                if (in) return m.setError(GL_INVALID_OPERATION);
                if (m.clientStack.empty()) return m.setError(GL_STACK_UNDERFLOW);
                const ClientAttribM e = m.clientStack.back();
                m.clientStack.pop_back();
                if (e.mask & GL_CLIENT_VERTEX_ARRAY_BIT) {
                    m.client.arrays = e.client.arrays;
                    m.client.arrayBuffer = e.client.arrayBuffer;
                    m.client.elementBuffer = e.client.elementBuffer;
                }
                if (e.mask & GL_CLIENT_PIXEL_STORE_BIT) {
                    m.client.packBuffer = e.client.packBuffer;
                    m.client.unpackBuffer = e.client.unpackBuffer;
                }
                return;
            }
            case OpKind::BindBuffer: {
                if (in) return m.setError(GL_INVALID_OPERATION);
                GLuint* b = binding(op.e[0]);
                if (!b) return m.setError(GL_INVALID_ENUM);
                if (op.u[0] != 0 && !m.buffers.count(op.u[0])) {
                    m.buffers[op.u[0]] = BufferM{};  // binding an unused name creates it (GL 2.1 §2.9)
                    m.reservedBuffers.erase(op.u[0]);
                }
                *b = op.u[0];
                return;
            }
            case OpKind::BufferData: {
                // e[0] target, i[0] size, u[0] source offset (form 1: NULL data), e[1] usage.
                if (in) return m.setError(GL_INVALID_OPERATION);
                if (!binding(op.e[0])) return m.setError(GL_INVALID_ENUM);
                if (op.i[0] < 0) return m.setError(GL_INVALID_VALUE);
                if (!validUsage(op.e[1])) return m.setError(GL_INVALID_ENUM);
                BufferM* b = bound(op.e[0]);
                if (!b) return;
                const std::size_t n = static_cast<std::size_t>(op.i[0]);
                b->data.assign(n, 0);
                if (op.form == 0 && n) std::memcpy(b->data.data(), m.fuzzBuffer + op.u[0], n);
                b->mapped = false;
                return;
            }
            case OpKind::BufferSubData: {
                // e[0] target, i[0] offset, i[1] size, u[0] source offset.
                if (in) return m.setError(GL_INVALID_OPERATION);
                if (!binding(op.e[0])) return m.setError(GL_INVALID_ENUM);
                if (op.i[0] < 0 || op.i[1] < 0) return m.setError(GL_INVALID_VALUE);
                BufferM* b = bound(op.e[0]);
                if (!b) return;
                const std::size_t o = static_cast<std::size_t>(op.i[0]), n = static_cast<std::size_t>(op.i[1]);
                if (o > b->data.size() || b->data.size() - o < n) return m.setError(GL_INVALID_VALUE);
                if (b->mapped) return m.setError(GL_INVALID_OPERATION);
                if (n) std::memcpy(b->data.data() + o, m.fuzzBuffer + op.u[0], n);
                return;
            }
            case OpKind::MapBuffer: {
                if (in) return m.setError(GL_INVALID_OPERATION);
                if (!binding(op.e[0])) return m.setError(GL_INVALID_ENUM);
                if (op.e[1] != GL_READ_ONLY && op.e[1] != GL_WRITE_ONLY && op.e[1] != GL_READ_WRITE)
                    return m.setError(GL_INVALID_ENUM);
                BufferM* b = bound(op.e[0]);
                if (!b) return;
                if (b->mapped) return m.setError(GL_INVALID_OPERATION);
                b->mapped = true;
                return;
            }
            case OpKind::UnmapBuffer: {
                if (in) return m.setError(GL_INVALID_OPERATION);
                BufferM* b = bound(op.e[0]);
                if (!b) return;
                if (!b->mapped) return m.setError(GL_INVALID_OPERATION);
                b->mapped = false;
                return;
            }
            case OpKind::DeleteBuffer: {
                if (in) return m.setError(GL_INVALID_OPERATION);
                const GLuint name = op.u[0];
                if (name == 0) return;
                m.reservedBuffers.erase(name);
                if (!m.buffers.erase(name)) return;
                // GL 2.1 §2.9.1: bindings revert to 0; arrays that sourced it point at nothing (a
                // glshim guard makes drawing from them INVALID_OPERATION); saved client state too.
                auto scrub = [name](ClientM& c) {
                    for (GLuint* b : {&c.arrayBuffer, &c.elementBuffer, &c.packBuffer, &c.unpackBuffer})
                        if (*b == name) *b = 0;
                    for (ArrayM& a : c.arrays)
                        if (a.buffer == name) {
                            a.buffer = 0;
                            a.orphaned = true;
                        }
                };
                scrub(m.client);
                for (ClientAttribM& e : m.clientStack) scrub(e.client);
                return;
            }
            default: return;  // the harness: names handed out, buffer writes, context changes
        }
    }

public:
    GLuint* binding(GLenum target) {
        switch (target) {
            case GL_ARRAY_BUFFER: return &m_.client.arrayBuffer;
            case GL_ELEMENT_ARRAY_BUFFER: return &m_.client.elementBuffer;
            case GL_PIXEL_PACK_BUFFER: return &m_.client.packBuffer;
            case GL_PIXEL_UNPACK_BUFFER: return &m_.client.unpackBuffer;
            default: return nullptr;
        }
    }
    // The buffer bound to target, or nullptr after the error: INVALID_ENUM for the target,
    // INVALID_OPERATION for no buffer.
    BufferM* bound(GLenum target) {
        GLuint* b = binding(target);
        if (!b) {
            m_.setError(GL_INVALID_ENUM);
            return nullptr;
        }
        const auto it = m_.buffers.find(*b);
        if (*b == 0 || it == m_.buffers.end()) {
            m_.setError(GL_INVALID_OPERATION);
            return nullptr;
        }
        return &it->second;
    }
    static bool validUsage(GLenum u) {
        switch (u) {
            case GL_STREAM_DRAW: case GL_STREAM_READ: case GL_STREAM_COPY: case GL_STATIC_DRAW: case GL_STATIC_READ:
            case GL_STATIC_COPY: case GL_DYNAMIC_DRAW: case GL_DYNAMIC_READ: case GL_DYNAMIC_COPY: return true;
            default: return false;
        }
    }
    static int clientCap(GLenum cap) {
        switch (cap) {
            case GL_VERTEX_ARRAY: return kVertexA;
            case GL_NORMAL_ARRAY: return kNormalA;
            case GL_COLOR_ARRAY: return kColorA;
            case GL_SECONDARY_COLOR_ARRAY: return kSecondaryA;
            case GL_INDEX_ARRAY: return kIndexA;
            case GL_TEXTURE_COORD_ARRAY: return kTexA;
            case GL_FOG_COORD_ARRAY: return kFogA;
            case GL_EDGE_FLAG_ARRAY: return kEdgeA;
            default: return -1;
        }
    }
    // Table 2.4.
    static bool legalType(int kind, GLenum t) {
        switch (kind) {
            case kVertexA: case kTexA: return t == GL_SHORT || t == GL_INT || t == GL_FLOAT || t == GL_DOUBLE;
            case kNormalA: return t == GL_BYTE || t == GL_SHORT || t == GL_INT || t == GL_FLOAT || t == GL_DOUBLE;
            case kColorA: case kSecondaryA:
                return t == GL_BYTE || t == GL_UNSIGNED_BYTE || t == GL_SHORT || t == GL_UNSIGNED_SHORT || t == GL_INT ||
                       t == GL_UNSIGNED_INT || t == GL_FLOAT || t == GL_DOUBLE;
            case kEdgeA: return t == GL_UNSIGNED_BYTE;
            default: return false;
        }
    }
    static bool legalSize(int kind, GLint size) {
        switch (kind) {
            case kVertexA: return size >= 2 && size <= 4;
            case kTexA: return size >= 1 && size <= 4;
            case kColorA: return size == 3 || size == 4;
            default: return size == (kind == kNormalA || kind == kSecondaryA ? 3 : 1);
        }
    }

private:
    // e[0] the array (ArrayKindM), i[0] size, e[1] type, i[1] stride, u[0] the pointer value.
    void arrayPointer(const Op& op) {
        if (m_.inside) return m_.setError(GL_INVALID_OPERATION);
        const int kind = static_cast<int>(op.e[0]);
        if (op.i[1] < 0) return m_.setError(GL_INVALID_VALUE);
        if (!legalType(kind, op.e[1])) return m_.setError(GL_INVALID_ENUM);
        if (!legalSize(kind, op.i[0])) return m_.setError(GL_INVALID_VALUE);
        ArrayM& a = m_.client.arrays[static_cast<std::size_t>(kind)];
        a.size = op.i[0];
        a.type = op.e[1];
        a.stride = op.i[1];
        a.pointer = op.ptr;
        a.buffer = m_.client.arrayBuffer;
        a.orphaned = false;
    }

    void setTop(const DMat& product, bool wasUnknown) {
        MatEntry& t = m_.top();
        t.m = toF(product);
        t.unknown = wasUnknown || beyondModel(t.m);
    }

    void callList(GLuint name) {
        if (m_.callDepth >= kMaxListNesting) return;  // deeper calls are ignored (GL 2.1 §5.4)
        const auto it = m_.lists.find(name);
        if (it == m_.lists.end()) return;
        const std::shared_ptr<const List> keep = it->second;
        ++m_.callDepth;
        for (const Op& op : *keep) apply(op, true);
        --m_.callDepth;
    }

    static int lightPnameSize(GLenum p) {
        switch (p) {
            case GL_AMBIENT: case GL_DIFFUSE: case GL_SPECULAR: case GL_POSITION: return 4;
            case GL_SPOT_DIRECTION: return 3;
            case GL_SPOT_EXPONENT: case GL_SPOT_CUTOFF: case GL_CONSTANT_ATTENUATION:
            case GL_LINEAR_ATTENUATION: case GL_QUADRATIC_ATTENUATION: return 1;
            default: return 0;
        }
    }

    // form: 0 fv, 1 f, 2 iv, 3 i.
    void light(const Op& op) {
        if (m_.inside) return m_.setError(GL_INVALID_OPERATION);
        const GLenum id = op.e[0], pname = op.e[1];
        const int n = lightPnameSize(pname);
        const bool scalar = op.form == 1 || op.form == 3;
        if (id < GL_LIGHT0 || id >= GL_LIGHT0 + kMaxLights || n == 0 || (scalar && n != 1))
            return m_.setError(GL_INVALID_ENUM);
        const bool isInt = op.form >= 2;
        const bool color = pname == GL_AMBIENT || pname == GL_DIFFUSE || pname == GL_SPECULAR;
        float v[4];
        for (int k = 0; k < 4; ++k) v[k] = isInt ? (color ? intColor(op.i[k]) : static_cast<float>(op.i[k])) : op.f[k];
        LightM& L = m_.L.lights[id - GL_LIGHT0];
        switch (pname) {
            case GL_SPOT_EXPONENT:
                if (v[0] < 0.0f || v[0] > 128.0f) return m_.setError(GL_INVALID_VALUE);
                L.exponent = v[0];
                return;
            case GL_SPOT_CUTOFF:
                if ((v[0] < 0.0f || v[0] > 90.0f) && v[0] != 180.0f) return m_.setError(GL_INVALID_VALUE);
                L.cutoff = v[0];
                return;
            case GL_CONSTANT_ATTENUATION: case GL_LINEAR_ATTENUATION: case GL_QUADRATIC_ATTENUATION:
                if (v[0] < 0.0f) return m_.setError(GL_INVALID_VALUE);
                (pname == GL_CONSTANT_ATTENUATION ? L.k0 : pname == GL_LINEAR_ATTENUATION ? L.k1 : L.k2) = v[0];
                return;
            case GL_AMBIENT: L.ambient = {v[0], v[1], v[2], v[3]}; return;
            case GL_DIFFUSE: L.diffuse = {v[0], v[1], v[2], v[3]}; return;
            case GL_SPECULAR: L.specular = {v[0], v[1], v[2], v[3]}; return;
            case GL_POSITION: {
                // spec notes §2.1: M·P with the modelview of this moment, all four components, not
                // divided.
                const MatEntry& mv = m_.stacks[0].back();
                const DMat M = toD(mv.m);
                for (int r = 0; r < 4; ++r) {
                    double s = 0.0;
                    for (int k = 0; k < 4; ++k) s += M[static_cast<std::size_t>(k * 4 + r)] * v[k];
                    L.position[static_cast<std::size_t>(r)] = static_cast<float>(s);
                }
                L.positionUnknown = mv.unknown || !finiteModerate(L.position.data(), 4);
                return;
            }
            case GL_SPOT_DIRECTION: {
                // spec notes §2.2: the upper 3×3 of the modelview, stored unnormalized.
                const MatEntry& mv = m_.stacks[0].back();
                const DMat M = toD(mv.m);
                for (int r = 0; r < 3; ++r) {
                    double s = 0.0;
                    for (int k = 0; k < 3; ++k) s += M[static_cast<std::size_t>(k * 4 + r)] * v[k];
                    L.spotDirection[static_cast<std::size_t>(r)] = static_cast<float>(s);
                }
                L.directionUnknown = mv.unknown || !finiteModerate(L.spotDirection.data(), 3);
                return;
            }
            default: return;
        }
    }
    static bool finiteModerate(const float* v, int n) {
        for (int k = 0; k < n; ++k)
            if (!std::isfinite(v[k]) || std::fabs(v[k]) > 1e20f) return false;
        return true;
    }

    static int materialPnameSize(GLenum p) {
        switch (p) {
            case GL_AMBIENT: case GL_DIFFUSE: case GL_SPECULAR: case GL_EMISSION: case GL_AMBIENT_AND_DIFFUSE: return 4;
            case GL_COLOR_INDEXES: return 3;
            case GL_SHININESS: return 1;
            default: return 0;
        }
    }

    void material(const Op& op) {
        // Legal between Begin and End (GL 2.1 §2.6.3).
        const GLenum face = op.e[0], pname = op.e[1];
        const unsigned faces = face == GL_FRONT ? 1u : face == GL_BACK ? 2u : face == GL_FRONT_AND_BACK ? 3u : 0u;
        const bool scalar = op.form == 1 || op.form == 3;
        if (!faces || materialPnameSize(pname) == 0 || (scalar && pname != GL_SHININESS))
            return m_.setError(GL_INVALID_ENUM);
        const bool isInt = op.form >= 2;
        const bool color = pname != GL_SHININESS && pname != GL_COLOR_INDEXES;
        float v[4];
        for (int k = 0; k < 4; ++k) v[k] = isInt ? (color ? intColor(op.i[k]) : static_cast<float>(op.i[k])) : op.f[k];
        if (pname == GL_SHININESS && (v[0] < 0.0f || v[0] > 128.0f)) return m_.setError(GL_INVALID_VALUE);
        // Appendix B item 11: a tracked property ignores glMaterial.
        unsigned tracked[2] = {0, 0};
        if (m_.L.cmEnabled) {
            const unsigned bits = trackedBits(m_.L.cmMode);
            if (m_.L.cmFace != GL_BACK) tracked[0] = bits;
            if (m_.L.cmFace != GL_FRONT) tracked[1] = bits;
        }
        for (int f = 0; f < 2; ++f) {
            if (!(faces & (1u << f))) continue;
            MaterialM& mt = m_.L.material[f];
            const Vec4 c{v[0], v[1], v[2], v[3]};
            auto set = [&](Vec4& dst, unsigned bit, int index) {
                if (tracked[f] & bit) return;
                dst = c;
                mt.unknown[index] = false;
            };
            switch (pname) {
                case GL_AMBIENT: set(mt.ambient, 1u, 0); break;
                case GL_DIFFUSE: set(mt.diffuse, 2u, 1); break;
                case GL_SPECULAR: set(mt.specular, 4u, 2); break;
                case GL_EMISSION: set(mt.emission, 8u, 3); break;
                case GL_AMBIENT_AND_DIFFUSE: set(mt.ambient, 1u, 0); set(mt.diffuse, 2u, 1); break;
                case GL_SHININESS: mt.shininess = v[0]; break;
                default: mt.indexes = {v[0], v[1], v[2]}; break;
            }
        }
    }

    // form: 0 fv, 1 f, 2 iv, 3 i.
    void lightModel(const Op& op) {
        if (m_.inside) return m_.setError(GL_INVALID_OPERATION);
        const GLenum p = op.e[0];
        const bool known = p == GL_LIGHT_MODEL_AMBIENT || p == GL_LIGHT_MODEL_LOCAL_VIEWER ||
                           p == GL_LIGHT_MODEL_TWO_SIDE || p == GL_LIGHT_MODEL_COLOR_CONTROL;
        const bool scalar = op.form == 1 || op.form == 3, isInt = op.form >= 2;
        if (!known || (scalar && p == GL_LIGHT_MODEL_AMBIENT)) return m_.setError(GL_INVALID_ENUM);
        switch (p) {
            case GL_LIGHT_MODEL_AMBIENT:
                for (int k = 0; k < 4; ++k) m_.L.modelAmbient[static_cast<std::size_t>(k)] = isInt ? intColor(op.i[k]) : op.f[k];
                return;
            case GL_LIGHT_MODEL_LOCAL_VIEWER: m_.L.localViewer = isInt ? op.i[0] != 0 : op.f[0] != 0.0f; return;
            case GL_LIGHT_MODEL_TWO_SIDE: m_.L.twoSide = isInt ? op.i[0] != 0 : op.f[0] != 0.0f; return;
            default: {
                const double v = isInt ? static_cast<double>(op.i[0]) : static_cast<double>(op.f[0]);
                if (v == GL_SINGLE_COLOR) m_.L.colorControl = GL_SINGLE_COLOR;
                else if (v == GL_SEPARATE_SPECULAR_COLOR) m_.L.colorControl = GL_SEPARATE_SPECULAR_COLOR;
                else m_.setError(GL_INVALID_ENUM);
                return;
            }
        }
    }

public:
    // glshim's own enable flags; nullptr for the caps it only records (or rejects).
    bool* ownedEnable(GLenum cap) {
        if (cap >= GL_LIGHT0 && cap < GL_LIGHT0 + kMaxLights) return &m_.L.lightEnabled[cap - GL_LIGHT0];
        switch (cap) {
            case GL_LIGHTING: return &m_.L.lightingEnabled;
            case GL_COLOR_MATERIAL: return &m_.L.cmEnabled;
            case GL_NORMALIZE: return &m_.normalize;
            case GL_RESCALE_NORMAL: return &m_.rescale;
            case GL_COLOR_SUM: return &m_.colorSum;
            default: return nullptr;
        }
    }
    static bool isRecordedCap(GLenum cap) {
        for (GLenum c : kRecordedCaps)
            if (c == cap) return true;
        return false;
    }
    bool capValue(GLenum cap) {
        if (bool* owned = ownedEnable(cap)) return *owned;
        const auto it = m_.caps.find(cap);
        return it == m_.caps.end() ? recordedCapInitial(cap) : it->second;
    }

private:
    void enable(GLenum cap, bool on) {
        if (m_.inside) return m_.setError(GL_INVALID_OPERATION);
        if (bool* owned = ownedEnable(cap)) {
            const bool was = *owned;
            *owned = on;
            if (cap == GL_COLOR_MATERIAL && on && !was) colorMaterialFollows();  // spec notes §3: at once
            return;
        }
        if (!isRecordedCap(cap)) return m_.setError(GL_INVALID_ENUM);
        m_.caps[cap] = on;
    }

    void pushAttrib(GLbitfield mask) {
        if (m_.inside) return m_.setError(GL_INVALID_OPERATION);
        if (static_cast<int>(m_.attribStack.size()) >= kMaxAttribDepth) return m_.setError(GL_STACK_OVERFLOW);
        AttribM e;
        e.mask = mask;
        if (mask & GL_LIGHTING_BIT) e.lighting = m_.L;
        if (mask & GL_ENABLE_BIT) {
            e.lightingE = m_.L.lightingEnabled;
            e.cmE = m_.L.cmEnabled;
            e.normalizeE = m_.normalize;
            e.rescaleE = m_.rescale;
            e.colorSumE = m_.colorSum;
            for (int i = 0; i < kMaxLights; ++i) e.lightsE[i] = m_.L.lightEnabled[i];
            e.caps = m_.caps;
        }
        if (mask & GL_TRANSFORM_BIT) {
            e.matrixMode = m_.matrixMode;
            e.normalizeT = m_.normalize;
            e.rescaleT = m_.rescale;
        }
        if (mask & GL_CURRENT_BIT) e.current = m_.cur;
        if (mask & GL_VIEWPORT_BIT) {
            e.viewport = m_.viewport;
            e.depthRange = m_.depthRange;
        }
        if (mask & GL_POLYGON_BIT) {
            e.frontFace = m_.frontFace;
            for (const auto& [cap, on] : m_.caps)
                if (isPolygonCap(cap)) e.polygonCaps[cap] = on;
        }
        if (mask & GL_LIST_BIT) e.listBase = m_.listBase;
        m_.attribStack.push_back(e);
    }

    void popAttrib() {
        if (m_.inside) return m_.setError(GL_INVALID_OPERATION);
        if (m_.attribStack.empty()) return m_.setError(GL_STACK_UNDERFLOW);
        const AttribM e = m_.attribStack.back();
        m_.attribStack.pop_back();
        // The enables first (re-enabling tracking copies the current color, as glEnable does),
        // then the lighting group: with tracking on, the popped material wins (spec notes §10).
        if (e.mask & GL_ENABLE_BIT) {
            const bool cmWas = m_.L.cmEnabled;
            m_.L.lightingEnabled = e.lightingE;
            m_.L.cmEnabled = e.cmE;
            m_.normalize = e.normalizeE;
            m_.rescale = e.rescaleE;
            m_.colorSum = e.colorSumE;
            for (int i = 0; i < kMaxLights; ++i) m_.L.lightEnabled[i] = e.lightsE[i];
            m_.caps = e.caps;
            if (e.cmE && !cmWas) colorMaterialFollows();
        }
        if (e.mask & GL_LIGHTING_BIT) m_.L = e.lighting;
        if (e.mask & GL_TRANSFORM_BIT) {
            m_.matrixMode = e.matrixMode;
            m_.normalize = e.normalizeT;
            m_.rescale = e.rescaleT;
        }
        if (e.mask & GL_CURRENT_BIT) m_.cur = e.current;
        if (e.mask & GL_VIEWPORT_BIT) {
            m_.viewport = e.viewport;
            m_.depthRange = e.depthRange;
        }
        if (e.mask & GL_POLYGON_BIT) {
            m_.frontFace = e.frontFace;
            for (GLenum cap : kRecordedCaps) {
                if (!isPolygonCap(cap)) continue;
                const auto it = e.polygonCaps.find(cap);
                if (it != e.polygonCaps.end()) m_.caps[cap] = it->second;
                else m_.caps.erase(cap);
            }
        }
        if (e.mask & GL_LIST_BIT) m_.listBase = e.listBase;
    }

    Model& m_;
};

}  // namespace glshim::fuzz
