// libFuzzer target: input bytes become GL 1.x call sequences (lighting, materials, matrices, Begin/End, client arrays and buffer objects, display lists, attribute stacks) on a capture context; after every call the glGet answers and errors must match an independent model (state_model.hpp) and every lit color must be finite in [0,1] (spec notes §10). Calls run with FP traps unmasked.
#include <GL/gl.h>
#include <GL/glext.h>

#include <cfenv>
#include <cmath>
#include <cstdarg>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <map>
#include <set>
#include <thread>
#include <vector>

#include "fuzz/fuzz_input.hpp"
#include "fuzz/state_model.hpp"
#include "glshim/glshim.h"

namespace glshim::fuzz {
namespace {

constexpr int kMaxOps = 256;
constexpr int kTrappedExceptions = FE_INVALID | FE_DIVBYZERO | FE_OVERFLOW;

alignas(16) std::uint8_t gBuffer[kFuzzBufferSize];  // every client array and index pointer points here

int gOpIndex = 0;
const char* gOpName = "";

[[noreturn]] __attribute__((format(printf, 1, 2))) void fail(const char* fmt, ...) {
    std::fprintf(stderr, "glshim fuzz: op %d (%s): ", gOpIndex, gOpName);
    va_list ap;
    va_start(ap, fmt);
    std::vfprintf(stderr, fmt, ap);
    va_end(ap);
    std::fputc('\n', stderr);
    std::abort();
}

// Library calls run with traps unmasked (spec notes §10: never an FP trap); the harness's own
// arithmetic on NaN and ∞ runs without.
// GLSHIM_FUZZ_TRACE=1: every call issued, with the error the model expects (to read an input).
bool trace() {
    static const bool on = std::getenv("GLSHIM_FUZZ_TRACE") != nullptr;
    return on;
}

bool trapsWanted() {
    static const bool wanted = std::getenv("GLSHIM_FUZZ_NO_TRAPS") == nullptr;
    return wanted;
}
int gTrapDepth = 0;
class Traps {
public:
    Traps() {
        if (!trapsWanted() || gTrapDepth++ > 0) return;
        std::feclearexcept(FE_ALL_EXCEPT);
        feenableexcept(kTrappedExceptions);
    }
    ~Traps() {
        if (!trapsWanted() || --gTrapDepth > 0) return;
        fedisableexcept(kTrappedExceptions);
        std::feclearexcept(FE_ALL_EXCEPT);
    }
    Traps(const Traps&) = delete;
    Traps& operator=(const Traps&) = delete;
};

// One library call (or a few) under traps; the harness's own float work (comparisons, widening
// a signaling NaN) stays outside.
template <typename F>
void gl(F&& call) {
    const Traps traps;
    call();
}

const char* kOpNames[] = {
    "Light", "Material", "LightModel", "Enable", "ColorMaterial", "ShadeModel", "FrontFace",
    "MatrixMode", "LoadIdentity", "LoadMatrix", "MultMatrix", "Translate", "Rotate", "Scale", "Frustum", "Ortho",
    "PushMatrix", "PopMatrix", "PushAttrib", "PopAttrib", "Viewport", "DepthRange",
    "Begin", "End", "Vertex", "Normal", "Color", "SecondaryColor", "TexCoord", "EdgeFlag", "Rect",
    "NewList", "EndList", "CallList", "CallLists", "DeleteLists", "GenLists", "ListBase", "IsList",
    "GenBuffer", "BindBuffer", "BufferData", "BufferSubData", "MapBuffer", "UnmapBuffer", "DeleteBuffer", "WriteMapped",
    "ArrayPointer", "ClientState", "PushClientAttrib", "PopClientAttrib", "DrawArrays", "DrawElements", "ArrayElement",
    "LightVertices", "GetError", "Fill", "Precision", "NoContext", "Recreate", "OtherThread", "RedefineLoop"};
static_assert(sizeof(kOpNames) / sizeof(kOpNames[0]) == static_cast<std::size_t>(OpKind::Count));

// Frequent calls appear several times: the first byte of an op indexes this table.
constexpr OpKind kOpTable[] = {
    OpKind::Light, OpKind::Light, OpKind::Light, OpKind::Material, OpKind::Material, OpKind::LightModel,
    OpKind::Enable, OpKind::Enable, OpKind::Enable, OpKind::ColorMaterial, OpKind::ShadeModel, OpKind::FrontFace,
    OpKind::MatrixMode, OpKind::LoadIdentity, OpKind::LoadMatrix, OpKind::MultMatrix, OpKind::Translate,
    OpKind::Rotate, OpKind::Scale, OpKind::Frustum, OpKind::Ortho, OpKind::PushMatrix, OpKind::PopMatrix,
    OpKind::PushAttrib, OpKind::PushAttrib, OpKind::PopAttrib, OpKind::PopAttrib, OpKind::Viewport,
    OpKind::DepthRange, OpKind::Begin, OpKind::Begin, OpKind::End, OpKind::End, OpKind::Vertex, OpKind::Vertex,
    OpKind::Vertex, OpKind::Vertex, OpKind::Normal, OpKind::Normal, OpKind::Color, OpKind::Color,
    OpKind::SecondaryColor, OpKind::TexCoord, OpKind::EdgeFlag, OpKind::Rect, OpKind::NewList, OpKind::NewList,
    OpKind::EndList, OpKind::EndList, OpKind::CallList, OpKind::CallList, OpKind::CallLists, OpKind::DeleteLists,
    OpKind::GenLists, OpKind::ListBase, OpKind::IsList, OpKind::GenBuffer, OpKind::BindBuffer, OpKind::BindBuffer,
    OpKind::BufferData, OpKind::BufferData, OpKind::BufferSubData, OpKind::MapBuffer, OpKind::UnmapBuffer,
    OpKind::DeleteBuffer, OpKind::WriteMapped, OpKind::ArrayPointer, OpKind::ArrayPointer, OpKind::ArrayPointer,
    OpKind::ClientState, OpKind::ClientState, OpKind::ClientState, OpKind::PushClientAttrib,
    OpKind::PopClientAttrib, OpKind::DrawArrays, OpKind::DrawArrays, OpKind::DrawElements, OpKind::DrawElements,
    OpKind::ArrayElement, OpKind::ArrayElement, OpKind::LightVertices, OpKind::LightVertices, OpKind::GetError,
    OpKind::Fill, OpKind::Fill, OpKind::Precision, OpKind::NoContext, OpKind::Recreate};
constexpr std::size_t kOpTableSize = sizeof(kOpTable) / sizeof(kOpTable[0]);
// Ops added later are two bytes, 0xFF then kLaterOpsMark + k: every saved input (corpus,
// regressions) decodes as it did when it was saved, unless it holds that pair.
constexpr OpKind kLaterOps[] = {OpKind::OtherThread, OpKind::RedefineLoop};
constexpr std::uint8_t kLaterOpsMark = 0xA5;

constexpr GLenum kClientCaps[] = {GL_VERTEX_ARRAY, GL_NORMAL_ARRAY, GL_COLOR_ARRAY, GL_SECONDARY_COLOR_ARRAY,
                                  GL_TEXTURE_COORD_ARRAY, GL_EDGE_FLAG_ARRAY, GL_VERTEX_ARRAY, GL_LIGHTING};
constexpr ArrayKindM kPointerKinds[] = {kVertexA, kVertexA, kNormalA, kColorA, kSecondaryA, kTexA, kEdgeA};

bool sameFloat(float a, float b) {
    if (std::isnan(a) && std::isnan(b)) return true;
    std::uint32_t x, y;
    std::memcpy(&x, &a, 4);
    std::memcpy(&y, &b, 4);
    return x == y;
}

// Values the model computes in double along another summation order: equal within rounding.
bool closeEnough(float got, float want, double scale) {
    return std::fabs(static_cast<double>(got) - static_cast<double>(want)) <= 1e-4 * (1.0 + scale);
}

double maxAbs(const float* v, int n) {
    double m = 0.0;
    for (int k = 0; k < n; ++k) m = std::max(m, std::fabs(static_cast<double>(v[k])));
    return m;
}

class Session {
public:
    Session() {
        for (std::size_t k = 0; k < kFuzzBufferSize / 4; ++k) {
            const float v = kInterestingFloats[(k * 7) % kInterestingCount];
            std::memcpy(gBuffer + 4 * k, &v, 4);
        }
        create();
    }
    ~Session() {
        glshimMakeCurrent(nullptr);
        glshimDestroyContext(ctx_);
    }
    Session(const Session&) = delete;
    Session& operator=(const Session&) = delete;

    void run(Input& in) {
        for (gOpIndex = 0; gOpIndex < kMaxOps && !in.empty(); ++gOpIndex) {
            Op op = decode(in);
            gOpName = kOpNames[static_cast<int>(op.kind)];
            step(op, in);
        }
        gOpName = "end";
        if (!model_.inside) checkAll();
    }

private:
    // ---- Decoding ----------------------------------------------------------------------

    static std::uint32_t listName(Input& in) {
        const std::uint8_t k = in.u8();
        return k < 240 ? k % 12 : in.u32();
    }
    std::uint32_t bufferName(Input& in) {
        const std::uint8_t k = in.u8();
        if (k < 160 && !bufferNames_.empty()) return *std::next(bufferNames_.begin(), k % bufferNames_.size());
        return k < 200 ? 0u : k % 10u;
    }

    Op decode(Input& in) {
        Op op;
        const std::uint8_t which = in.u8();
        const unsigned later = static_cast<unsigned>(in.peek() - kLaterOpsMark) & 0xFFu;
        if (which == 0xFF && later < sizeof(kLaterOps) / sizeof(kLaterOps[0])) {
            in.u8();
            op.kind = kLaterOps[later];
        } else {
            op.kind = kOpTable[which % kOpTableSize];
        }
        switch (op.kind) {
            case OpKind::Light:
                op.form = in.u8() % 4;
                op.e[0] = in.pick(kLights);
                op.e[1] = in.pick(kLightPnames);
                for (int k = 0; k < 4; ++k) op.f[k] = in.f();
                for (int k = 0; k < 4; ++k) op.i[k] = in.smallInt();
                break;
            case OpKind::Material:
                op.form = in.u8() % 4;
                op.e[0] = in.pick(kFaces);
                op.e[1] = in.pick(kMaterialPnames);
                for (int k = 0; k < 4; ++k) op.f[k] = in.f();
                for (int k = 0; k < 4; ++k) op.i[k] = in.smallInt();
                break;
            case OpKind::LightModel: {
                op.form = in.u8() % 4;
                op.e[0] = in.pick(kLightModelPnames);
                for (int k = 0; k < 4; ++k) op.f[k] = in.f();
                for (int k = 0; k < 4; ++k) op.i[k] = in.smallInt();
                const std::uint8_t cc = in.u8();  // COLOR_CONTROL wants its enums now and then
                if (op.e[0] == GL_LIGHT_MODEL_COLOR_CONTROL && cc < 160) {
                    const GLenum v = cc & 1 ? GL_SEPARATE_SPECULAR_COLOR : GL_SINGLE_COLOR;
                    op.f[0] = static_cast<float>(v);
                    op.i[0] = static_cast<std::int32_t>(v);
                }
                break;
            }
            case OpKind::Enable:
                op.e[0] = in.pick(kCaps);
                op.form = in.u8() % 3 != 0;  // enable more often than disable
                break;
            case OpKind::ColorMaterial:
                op.e[0] = in.pick(kFaces);
                op.e[1] = in.pick(kColorMaterialModes);
                break;
            case OpKind::ShadeModel: {
                constexpr GLenum v[] = {GL_FLAT, GL_SMOOTH, GL_FLAT + 7};
                op.e[0] = in.pick(v);
                break;
            }
            case OpKind::FrontFace: {
                constexpr GLenum v[] = {GL_CW, GL_CCW, GL_FRONT};
                op.e[0] = in.pick(v);
                break;
            }
            case OpKind::MatrixMode: op.e[0] = in.pick(kMatrixModes); break;
            case OpKind::LoadMatrix:
            case OpKind::MultMatrix:
                op.form = in.u8() % 4;  // bit 0: the d form, bit 1: transpose
                for (float& v : op.f) v = in.f();
                break;
            case OpKind::Translate:
            case OpKind::Scale:
                op.form = in.u8() % 2;
                for (int k = 0; k < 3; ++k) op.d[k] = op.form ? in.d() : static_cast<double>(in.f());
                break;
            case OpKind::Rotate:
                op.form = in.u8() % 2;
                for (int k = 0; k < 4; ++k) op.d[k] = op.form ? in.d() : static_cast<double>(in.f());
                break;
            case OpKind::Frustum:
            case OpKind::Ortho:
                for (double& v : op.d) v = in.d();
                break;
            case OpKind::PushAttrib: {
                constexpr GLbitfield masks[] = {GL_LIGHTING_BIT, GL_ENABLE_BIT, GL_TRANSFORM_BIT, GL_CURRENT_BIT,
                                                GL_VIEWPORT_BIT, GL_POLYGON_BIT, GL_LIST_BIT, GL_ALL_ATTRIB_BITS};
                const std::uint8_t a = in.u8(), b = in.u8();
                op.u[0] = masks[a % 8] | (b < 128 ? masks[b % 8] : 0u) | (b > 250 ? 0x80000000u : 0u);
                break;
            }
            case OpKind::Viewport:
                for (int k = 0; k < 4; ++k) op.i[k] = in.u8() < 220 ? in.u8() : in.smallInt();
                break;
            case OpKind::DepthRange:
                op.d[0] = in.d();
                op.d[1] = in.d();
                break;
            case OpKind::Begin: op.e[0] = in.pick(kPrimitiveModes); break;
            case OpKind::Vertex:
                op.form = in.u8() % 4;  // 2f, 3f, 4f, 3d
                for (int k = 0; k < 4; ++k) op.f[k] = in.f();
                break;
            case OpKind::Normal:
                op.form = in.u8() % 2;  // 3f, 3b
                for (int k = 0; k < 3; ++k) op.i[k] = static_cast<std::int8_t>(in.u8());
                for (int k = 0; k < 3; ++k) op.f[k] = op.form ? byteColor(static_cast<std::int8_t>(op.i[k])) : in.f();
                break;
            case OpKind::Color:
                op.form = in.u8() % 4;  // 4f, 3f, 4ub, 3b
                for (int k = 0; k < 4; ++k) op.i[k] = in.u8();
                for (int k = 0; k < 4; ++k) {
                    switch (op.form) {
                        case 0: op.f[k] = in.f(); break;
                        case 1: op.f[k] = k == 3 ? 1.0f : in.f(); break;
                        case 2: op.f[k] = ubyteColor(static_cast<std::uint8_t>(op.i[k])); break;
                        default: op.f[k] = k == 3 ? 1.0f : byteColor(static_cast<std::int8_t>(op.i[k])); break;
                    }
                }
                break;
            case OpKind::SecondaryColor:
            case OpKind::TexCoord:
                for (int k = 0; k < 4; ++k) op.f[k] = in.f();
                if (op.kind == OpKind::SecondaryColor) op.f[3] = 1.0f;
                break;
            case OpKind::EdgeFlag: op.form = in.u8() & 1; break;
            case OpKind::Rect:
                for (int k = 0; k < 4; ++k) op.f[k] = in.f();
                break;
            case OpKind::NewList:
                op.u[0] = listName(in);
                op.e[0] = in.pick(kListModes);
                break;
            case OpKind::CallList:
            case OpKind::IsList:
            case OpKind::ListBase:
                op.u[0] = op.kind == OpKind::ListBase && in.u8() > 200 ? 0xFFFFFFF8u : listName(in);
                break;
            case OpKind::CallLists: {
                // At most 24 names, inside gBuffer, aligned for their type (the caller's duty).
                op.i[0] = in.u8() < 240 ? in.u8() % 24 : std::min(in.smallInt(), 24);
                op.e[0] = in.pick(kCallListsTypes);
                op.u[0] = (in.u16() % (kFuzzBufferSize - 96)) & ~3u;
                if (op.i[0] > 0) Semantics::decodeNames(op.e[0], gBuffer + op.u[0], op.i[0], op.offsets);
                break;
            }
            case OpKind::DeleteLists:
                op.u[0] = listName(in);
                op.i[0] = in.u8() < 240 ? in.u8() % 8 : in.smallInt();
                break;
            case OpKind::GenLists: op.i[0] = in.u8() < 240 ? in.u8() % 5 : in.smallInt(); break;
            case OpKind::GenBuffer: break;
            case OpKind::BindBuffer:
            case OpKind::DeleteBuffer:
                op.e[0] = in.pick(kBufferTargets);
                op.u[0] = bufferName(in);
                break;
            case OpKind::BufferData:
                op.e[0] = in.pick(kBufferTargets);
                op.i[0] = in.u8() < 250 ? in.u16() % 1024 : -1;
                op.u[0] = static_cast<std::uint32_t>(in.u16() % (kFuzzBufferSize - 1024));
                op.e[1] = in.pick(kUsages);
                op.form = in.u8() < 32;  // NULL data
                break;
            case OpKind::BufferSubData:
                op.e[0] = in.pick(kBufferTargets);
                op.i[0] = in.u8() < 250 ? in.u16() % 1100 : -1;
                op.i[1] = in.u16() % 256;
                op.u[0] = static_cast<std::uint32_t>(in.u16() % (kFuzzBufferSize - 256));
                break;
            case OpKind::MapBuffer:
                op.e[0] = in.pick(kBufferTargets);
                op.e[1] = in.pick(kAccess);
                break;
            case OpKind::UnmapBuffer: op.e[0] = in.pick(kBufferTargets); break;
            case OpKind::WriteMapped:
                op.u[0] = in.u8();
                op.u[1] = in.u16();
                op.u[2] = in.u16();
                break;
            case OpKind::ArrayPointer: {
                const ArrayKindM kind = kPointerKinds[in.u8() % (sizeof(kPointerKinds) / sizeof(kPointerKinds[0]))];
                op.e[0] = static_cast<GLenum>(kind);
                const std::uint8_t s = in.u8();
                op.i[0] = kind == kNormalA || kind == kSecondaryA ? 3 : kind == kEdgeA ? 1 : (s % 8 < 6 ? 2 + s % 3 : s % 6);
                if (kind == kSecondaryA && s > 240) op.i[0] = 4;  // illegal
                op.e[1] = kind == kEdgeA ? GL_UNSIGNED_BYTE : in.pick(kArrayTypes);
                const std::uint8_t st = in.u8();
                op.i[1] = st < 200 ? (st % 5) * 4 : (st < 250 ? st % 64 : -4);
                op.u[0] = in.u16() % kFuzzBufferSize;
                op.form = in.u8() < 8;  // a NULL client pointer
                break;
            }
            case OpKind::ClientState:
                op.e[0] = in.pick(kClientCaps);
                op.form = in.u8() % 3 != 0;
                break;
            case OpKind::PushClientAttrib: {
                constexpr GLbitfield masks[] = {GL_CLIENT_VERTEX_ARRAY_BIT, GL_CLIENT_PIXEL_STORE_BIT,
                                                GL_CLIENT_ALL_ATTRIB_BITS};
                op.u[0] = masks[in.u8() % 3];
                break;
            }
            case OpKind::DrawArrays:
                op.e[0] = in.pick(kPrimitiveModes);
                op.i[0] = in.u8() < 240 ? in.u8() % 32 : in.smallInt();  // first
                op.i[1] = in.u8() < 240 ? in.u8() : in.smallInt();       // count
                break;
            case OpKind::DrawElements: {
                op.e[0] = in.pick(kPrimitiveModes);
                op.i[0] = in.u8() < 245 ? in.u8() % 64 : in.smallInt();
                op.e[1] = in.pick(kIndexTypes);
                op.u[0] = in.u16() % 1200;
                const std::uint8_t f = in.u8();
                op.form = static_cast<std::uint8_t>((f & 1) | (f > 248 ? 2 : 0));
                op.u[1] = in.u8();
                op.u[2] = in.u8() < 200 ? op.u[1] + in.u8() : in.u8();
                break;
            }
            case OpKind::ArrayElement: op.i[0] = in.u8() < 240 ? in.u8() % 64 : in.smallInt(); break;
            case OpKind::LightVertices:
                op.i[0] = in.u8() % 17;
                op.u[0] = (in.u16() % (kFuzzBufferSize - 17 * 44)) & ~3u;  // floats, aligned
                op.form = in.u8() & 1;  // with per-vertex colors
                break;
            case OpKind::Fill:
                op.u[0] = in.u16() % kFuzzBufferSize;
                op.u[1] = in.u8() % 64;
                break;
            case OpKind::Precision: op.form = in.u8() & 1; break;
            case OpKind::NoContext: op.i[0] = in.u8() % 5; break;
            case OpKind::OtherThread: op.i[0] = in.u8() % 6; break;
            case OpKind::RedefineLoop:
                // A list rebuilt and called again and again (a program's per-frame list): up to 128
                // rounds of up to 6 vertices of one mode.
                op.u[0] = listName(in);
                op.i[0] = 1 + in.u8() % 128;
                op.i[1] = in.u8() % 7;
                op.e[0] = in.pick(kPrimitiveModes);
                for (int k = 0; k < 4; ++k) op.f[k] = in.f();
                break;
            default: break;
        }
        return op;
    }

    // ---- Issuing a call ----------------------------------------------------------------

    // The pointer an array command receives: a client address in gBuffer, or an offset into
    // the bound ARRAY_BUFFER (GL 2.1 §2.9.1); form 1: NULL.
    std::uintptr_t arrayPointerValue(const Op& op) const {
        if (op.form) return 0;
        if (model_.client.arrayBuffer) return op.u[0];
        return reinterpret_cast<std::uintptr_t>(gBuffer + op.u[0]);
    }

    void issue(const Op& op, unsigned* result = nullptr) {
        // Arguments derived here, before the traps go on.
        double dv[16];
        for (int k = 0; k < 16; ++k) dv[k] = static_cast<double>(op.f[k]);
        float fv[4];
        for (int k = 0; k < 4; ++k) fv[k] = static_cast<float>(op.d[k]);
        const Traps traps;
        switch (op.kind) {
            case OpKind::Light:
                switch (op.form) {
                    case 0: glLightfv(op.e[0], op.e[1], op.f); break;
                    case 1: glLightf(op.e[0], op.e[1], op.f[0]); break;
                    case 2: glLightiv(op.e[0], op.e[1], op.i); break;
                    default: glLighti(op.e[0], op.e[1], op.i[0]); break;
                }
                return;
            case OpKind::Material:
                switch (op.form) {
                    case 0: glMaterialfv(op.e[0], op.e[1], op.f); break;
                    case 1: glMaterialf(op.e[0], op.e[1], op.f[0]); break;
                    case 2: glMaterialiv(op.e[0], op.e[1], op.i); break;
                    default: glMateriali(op.e[0], op.e[1], op.i[0]); break;
                }
                return;
            case OpKind::LightModel:
                switch (op.form) {
                    case 0: glLightModelfv(op.e[0], op.f); break;
                    case 1: glLightModelf(op.e[0], op.f[0]); break;
                    case 2: glLightModeliv(op.e[0], op.i); break;
                    default: glLightModeli(op.e[0], op.i[0]); break;
                }
                return;
            case OpKind::Enable: op.form ? glEnable(op.e[0]) : glDisable(op.e[0]); return;
            case OpKind::ColorMaterial: glColorMaterial(op.e[0], op.e[1]); return;
            case OpKind::ShadeModel: glShadeModel(op.e[0]); return;
            case OpKind::FrontFace: glFrontFace(op.e[0]); return;
            case OpKind::MatrixMode: glMatrixMode(op.e[0]); return;
            case OpKind::LoadIdentity: glLoadIdentity(); return;
            case OpKind::LoadMatrix:
            case OpKind::MultMatrix: {
                const bool load = op.kind == OpKind::LoadMatrix;
                switch (op.form) {
                    case 0: load ? glLoadMatrixf(op.f) : glMultMatrixf(op.f); break;
                    case 1: load ? glLoadMatrixd(dv) : glMultMatrixd(dv); break;
                    case 2: load ? glLoadTransposeMatrixf(op.f) : glMultTransposeMatrixf(op.f); break;
                    default: load ? glLoadTransposeMatrixd(dv) : glMultTransposeMatrixd(dv); break;
                }
                return;
            }
            case OpKind::Translate:
                if (op.form) glTranslated(op.d[0], op.d[1], op.d[2]);
                else glTranslatef(fv[0], fv[1], fv[2]);
                return;
            case OpKind::Scale:
                if (op.form) glScaled(op.d[0], op.d[1], op.d[2]);
                else glScalef(fv[0], fv[1], fv[2]);
                return;
            case OpKind::Rotate:
                if (op.form) glRotated(op.d[0], op.d[1], op.d[2], op.d[3]);
                else glRotatef(fv[0], fv[1], fv[2], fv[3]);
                return;
            case OpKind::Frustum: glFrustum(op.d[0], op.d[1], op.d[2], op.d[3], op.d[4], op.d[5]); return;
            case OpKind::Ortho: glOrtho(op.d[0], op.d[1], op.d[2], op.d[3], op.d[4], op.d[5]); return;
            case OpKind::PushMatrix: glPushMatrix(); return;
            case OpKind::PopMatrix: glPopMatrix(); return;
            case OpKind::PushAttrib: glPushAttrib(op.u[0]); return;
            case OpKind::PopAttrib: glPopAttrib(); return;
            case OpKind::Viewport: glViewport(op.i[0], op.i[1], op.i[2], op.i[3]); return;
            case OpKind::DepthRange: glDepthRange(op.d[0], op.d[1]); return;
            case OpKind::Begin: glBegin(op.e[0]); return;
            case OpKind::End: glEnd(); return;
            case OpKind::Vertex:
                switch (op.form) {
                    case 0: glVertex2f(op.f[0], op.f[1]); break;
                    case 1: glVertex3f(op.f[0], op.f[1], op.f[2]); break;
                    case 2: glVertex4fv(op.f); break;
                    default: glVertex3d(dv[0], dv[1], dv[2]); break;
                }
                return;
            case OpKind::Normal:
                if (op.form) glNormal3b(static_cast<GLbyte>(op.i[0]), static_cast<GLbyte>(op.i[1]), static_cast<GLbyte>(op.i[2]));
                else glNormal3fv(op.f);
                return;
            case OpKind::Color:
                switch (op.form) {
                    case 0: glColor4fv(op.f); break;
                    case 1: glColor3f(op.f[0], op.f[1], op.f[2]); break;
                    case 2: glColor4ub(static_cast<GLubyte>(op.i[0]), static_cast<GLubyte>(op.i[1]),
                                       static_cast<GLubyte>(op.i[2]), static_cast<GLubyte>(op.i[3])); break;
                    default: glColor3b(static_cast<GLbyte>(op.i[0]), static_cast<GLbyte>(op.i[1]),
                                       static_cast<GLbyte>(op.i[2])); break;
                }
                return;
            case OpKind::SecondaryColor: glSecondaryColor3fv(op.f); return;
            case OpKind::TexCoord: glTexCoord4fv(op.f); return;
            case OpKind::EdgeFlag: glEdgeFlag(op.form ? GL_TRUE : GL_FALSE); return;
            case OpKind::Rect: glRectf(op.f[0], op.f[1], op.f[2], op.f[3]); return;
            case OpKind::NewList: glNewList(op.u[0], op.e[0]); return;
            case OpKind::EndList: glEndList(); return;
            case OpKind::CallList: glCallList(op.u[0]); return;
            case OpKind::CallLists: glCallLists(op.i[0], op.e[0], gBuffer + op.u[0]); return;
            case OpKind::DeleteLists: glDeleteLists(op.u[0], op.i[0]); return;
            case OpKind::GenLists: *result = glGenLists(op.i[0]); return;
            case OpKind::ListBase: glListBase(op.u[0]); return;
            case OpKind::IsList: *result = glIsList(op.u[0]); return;
            case OpKind::GenBuffer: {
                GLuint name = 0;
                glGenBuffers(1, &name);
                *result = name;
                return;
            }
            case OpKind::BindBuffer: glBindBuffer(op.e[0], op.u[0]); return;
            case OpKind::BufferData:
                glBufferData(op.e[0], op.i[0], op.form ? nullptr : gBuffer + op.u[0], op.e[1]);
                return;
            case OpKind::BufferSubData: glBufferSubData(op.e[0], op.i[0], op.i[1], gBuffer + op.u[0]); return;
            case OpKind::MapBuffer: mapResult_ = glMapBuffer(op.e[0], op.e[1]); return;
            case OpKind::UnmapBuffer: *result = glUnmapBuffer(op.e[0]); return;
            case OpKind::DeleteBuffer: glDeleteBuffers(1, &op.u[0]); return;
            case OpKind::ArrayPointer: {
                const void* p = reinterpret_cast<const void*>(op.ptr);
                switch (static_cast<ArrayKindM>(op.e[0])) {
                    case kVertexA: glVertexPointer(op.i[0], op.e[1], op.i[1], p); break;
                    case kNormalA: glNormalPointer(op.e[1], op.i[1], p); break;
                    case kColorA: glColorPointer(op.i[0], op.e[1], op.i[1], p); break;
                    case kSecondaryA: glSecondaryColorPointer(op.i[0], op.e[1], op.i[1], p); break;
                    case kTexA: glTexCoordPointer(op.i[0], op.e[1], op.i[1], p); break;
                    default: glEdgeFlagPointer(op.i[1], p); break;
                }
                return;
            }
            case OpKind::ClientState: op.form ? glEnableClientState(op.e[0]) : glDisableClientState(op.e[0]); return;
            case OpKind::PushClientAttrib: glPushClientAttrib(op.u[0]); return;
            case OpKind::PopClientAttrib: glPopClientAttrib(); return;
            case OpKind::DrawArrays: glDrawArrays(op.e[0], op.i[0], op.i[1]); return;
            case OpKind::DrawElements: {
                const void* indices = model_.client.elementBuffer ? reinterpret_cast<const void*>(std::uintptr_t{op.u[0]})
                                      : (op.form & 2) ? nullptr
                                                      : static_cast<const void*>(gBuffer + op.u[0]);
                if (op.form & 1) glDrawRangeElements(op.e[0], op.u[1], op.u[2], op.i[0], op.e[1], indices);
                else glDrawElements(op.e[0], op.i[0], op.e[1], indices);
                return;
            }
            case OpKind::ArrayElement: glArrayElement(op.i[0]); return;
            case OpKind::GetError: *result = glGetError(); return;
            default: return;
        }
    }

    // ---- Client memory the library would read (the harness's duty as the caller) -------

    // True if a draw of elements [lo, hi] reads only inside gBuffer from every client array.
    bool clientReadsInside(std::uint64_t lo, std::uint64_t hi) const {
        for (ArrayKindM k : Semantics::kReadArrays) {
            const ArrayM& a = model_.client.arrays[k];
            if (!a.enabled || a.buffer != 0 || a.orphaned || a.pointer == 0) continue;
            const auto base = reinterpret_cast<std::uintptr_t>(gBuffer);
            if (a.pointer < base) return false;
            const std::uint64_t off = a.pointer - base, stride = Semantics::strideOf(a);
            const std::uint64_t end = off + hi * stride + Semantics::elementSize(a);
            if (off + lo * stride > kFuzzBufferSize || end > kFuzzBufferSize) return false;
        }
        return true;
    }

    // Whether issuing op keeps every read the library makes inside memory the harness owns, and
    // its display lists finite in practice.
    bool safe(const Op& op) const {
        if (op.kind == OpKind::CallList || op.kind == OpKind::CallLists) {
            if (model_.compilingNow() && model_.compilingMode == GL_COMPILE) return true;  // only recorded
            Semantics sem(const_cast<Model&>(model_));
            constexpr std::uint64_t kBudget = 100000;
            if (op.kind == OpKind::CallList) return sem.callWithin(op.u[0], kBudget);
            for (std::uint32_t off : op.offsets)
                if (!sem.callWithin(model_.listBase + off, kBudget / 24)) return false;
            return true;
        }
        const bool drawOp = op.kind == OpKind::DrawArrays || op.kind == OpKind::DrawElements ||
                            op.kind == OpKind::ArrayElement;
        if (!drawOp) return true;
        // NOTE: a draw compiled under COMPILE_AND_EXECUTE inside an open primitive is checked for
        // Begin/End when compiled as well as when run; the model follows the spec's run-time rule
        // only, so the fuzzer does not issue that combination.
        if (model_.compilingNow() && model_.inside && op.kind != OpKind::ArrayElement) return false;
        Semantics sem(const_cast<Model&>(model_));
        const Semantics::DrawCheck r = sem.resolve();
        if (r.error) return true;  // nothing is read
        if (op.kind == OpKind::ArrayElement) return op.i[0] < 0 || clientReadsInside(std::uint64_t(op.i[0]), std::uint64_t(op.i[0]));
        if (!model_.client.arrays[kVertexA].enabled) return true;
        if (op.kind == OpKind::DrawArrays) {
            if (op.i[0] < 0 || op.i[1] <= 0) return true;
            const std::uint64_t first = static_cast<std::uint64_t>(op.i[0]), last = first + static_cast<std::uint64_t>(op.i[1]) - 1;
            return last >= r.limit || clientReadsInside(first, last);
        }
        if (op.i[0] <= 0) return true;
        const std::size_t isize = op.e[1] == GL_UNSIGNED_BYTE ? 1 : op.e[1] == GL_UNSIGNED_SHORT ? 2 : 4;
        const std::uint8_t* src = nullptr;
        if (model_.client.elementBuffer) {
            const auto it = model_.buffers.find(model_.client.elementBuffer);
            if (it == model_.buffers.end() || it->second.mapped) return true;
            const std::size_t size = it->second.data.size(), bytes = static_cast<std::size_t>(op.i[0]) * isize;
            if (op.u[0] > size || size - op.u[0] < bytes) return true;
            src = it->second.data.data() + op.u[0];
        } else {
            if (op.form & 2) return true;
            if (op.u[0] + static_cast<std::size_t>(op.i[0]) * isize > kFuzzBufferSize) return false;
            src = gBuffer + op.u[0];
        }
        std::uint32_t maxIndex = 0;
        for (std::int32_t k = 0; k < op.i[0]; ++k) {
            std::uint32_t v = 0;
            std::memcpy(&v, src + static_cast<std::size_t>(k) * isize, isize);
            maxIndex = std::max(maxIndex, v);
        }
        return maxIndex >= r.limit || clientReadsInside(0, maxIndex);
    }

    // ---- One step: issue, model, check -------------------------------------------------

    void step(Op& op, Input& in) {
        switch (op.kind) {
            case OpKind::Fill:
                for (std::uint32_t k = 0; k < op.u[1]; ++k) gBuffer[(op.u[0] + k) % kFuzzBufferSize] = in.u8();
                return;
            case OpKind::Precision:
                setenv("GLSHIM_PRECISION", op.form ? "fast" : "exact", 1);
                return;
            case OpKind::NoContext: {
                // Calls with no current context are ignored (no crash, nothing changes).
                glshimMakeCurrent(nullptr);
                for (int k = 0; k < op.i[0]; ++k) {
                    Op other = decode(in);
                    if (other.kind == OpKind::ArrayPointer) other.ptr = arrayPointerValue(other);
                    unsigned ignored = 0;
                    if (isGlCall(other.kind)) issue(other, &ignored);
                }
                {
                    const Traps traps;
                    float out[4] = {-1, -1, -1, -1};
                    const float v[4] = {0, 0, 0, 1};
                    if (glshimLightVertices(1, v, v, nullptr, out, nullptr, nullptr, nullptr) != GL_INVALID_OPERATION)
                        fail("glshimLightVertices with no current context did not return INVALID_OPERATION");
                    if (glGetError() != GL_NO_ERROR) fail("glGetError with no current context is not NO_ERROR");
                }
                glshimMakeCurrent(ctx_);
                if (!model_.inside) checkAll();
                return;
            }
            case OpKind::OtherThread: {
                // The context moves to another thread for a few ops and comes back (issue 18.4:
                // one thread at a time); its state goes with it, so the model is unchanged.
                std::vector<Op> ops;
                for (int k = 0; k < op.i[0]; ++k) {
                    Op other = decode(in);
                    if (other.kind == OpKind::OtherThread) continue;  // one hop at a time
                    ops.push_back(std::move(other));
                }
                glshimMakeCurrent(nullptr);
                std::thread worker([&] {
                    if (glshimMakeCurrent(ctx_) != 1) fail("glshimMakeCurrent on another thread failed");
                    for (Op& other : ops) step(other, in);
                    glshimMakeCurrent(nullptr);
                });
                worker.join();
                if (glshimMakeCurrent(ctx_) != 1) fail("glshimMakeCurrent back on the first thread failed");
                if (!model_.inside) checkAll();
                return;
            }
            case OpKind::RedefineLoop: {
                // Compile, call, compile again: the model follows every call; the lit colors of
                // each replay are checked.
                for (std::int32_t round = 0; round < op.i[0]; ++round) {
                    Op newList;
                    newList.kind = OpKind::NewList;
                    newList.u[0] = op.u[0];
                    newList.e[0] = GL_COMPILE;
                    step(newList, in);
                    Op begin;
                    begin.kind = OpKind::Begin;
                    begin.e[0] = op.e[0];
                    step(begin, in);
                    for (std::int32_t v = 0; v < op.i[1]; ++v) {
                        Op normal;
                        normal.kind = OpKind::Normal;
                        for (int k = 0; k < 3; ++k) normal.f[k] = op.f[k] + static_cast<float>(round % 5);
                        step(normal, in);
                        Op vertex;
                        vertex.kind = OpKind::Vertex;
                        vertex.form = 1;
                        vertex.f[0] = static_cast<float>(v);
                        vertex.f[1] = op.f[3];
                        vertex.f[2] = static_cast<float>(round);
                        step(vertex, in);
                    }
                    Op end;
                    end.kind = OpKind::End;
                    step(end, in);
                    Op endList;
                    endList.kind = OpKind::EndList;
                    step(endList, in);
                    Op call;
                    call.kind = OpKind::CallList;
                    call.u[0] = op.u[0];
                    step(call, in);
                }
                return;
            }
            case OpKind::Recreate:
                // Destroyed in whatever state it is (inside Begin/End, compiling, mapped).
                glshimDestroyContext(ctx_);
                create();
                checkAll();
                return;
            case OpKind::WriteMapped: {
                if (mapped_.empty()) return;
                auto it = std::next(mapped_.begin(), static_cast<long>(op.u[0] % mapped_.size()));
                BufferM& b = model_.buffers.at(it->first);
                if (b.data.empty()) return;
                const std::size_t off = op.u[1] % b.data.size(), n = std::min<std::size_t>(op.u[2] % 64, b.data.size() - off);
                for (std::size_t k = 0; k < n; ++k) {
                    const std::uint8_t v = in.u8();
                    it->second[off + k] = v;  // through the pointer glMapBuffer returned
                    b.data[off + k] = v;
                }
                return;
            }
            case OpKind::LightVertices: return lightVertices(op);
            default: break;
        }
        if (op.kind == OpKind::ArrayPointer) op.ptr = arrayPointerValue(op);
        if (!safe(op)) {
            if (trace()) std::fprintf(stderr, "  %3d %-16s skipped (reads outside the harness's memory, or unbounded)\n", gOpIndex, gOpName);
            return;
        }

        const bool wasInside = model_.inside;
        unsigned result = 0;
        issue(op, &result);
        after(op, result);
        if (trace()) std::fprintf(stderr, "  %3d %-16s error 0x%x%s\n", gOpIndex, gOpName, model_.error, model_.inside ? " (inside)" : "");
        if (model_.inside) return;  // glGet and glGetError are errors between Begin and End
        checkError(wasInside ? "the Begin/End block ending here" : "this call");
        checkLitColors();
        if (wasInside || (gOpIndex % 16) == 0) return checkAll();
        checkFor(op.kind);
    }

    static bool isGlCall(OpKind k) {
        return k != OpKind::Fill && k != OpKind::Precision && k != OpKind::NoContext && k != OpKind::Recreate &&
               k != OpKind::OtherThread && k != OpKind::RedefineLoop &&
               k != OpKind::WriteMapped && k != OpKind::LightVertices;
    }

    // The model's side of a call, with what the call returned.
    void after(const Op& op, unsigned result) {
        Semantics sem(model_);
        switch (op.kind) {
            case OpKind::GenLists: {
                const bool ok = !model_.inside && op.i[0] > 0 && op.i[0] <= kMaxGenListsRange;
                if (ok && result == 0) fail("glGenLists(%d) returned 0", op.i[0]);
                if (!ok && result != 0) fail("glGenLists(%d) returned %u", op.i[0], result);
                if (ok && result != 0)
                    for (std::int32_t k = 0; k < op.i[0]; ++k)
                        if (model_.lists.count(result + static_cast<GLuint>(k)))
                            fail("glGenLists returned %u, but name %u is in use", result, result + static_cast<GLuint>(k));
                sem.genLists(op.i[0], result);
                if (ok)
                    for (std::int32_t k = 0; k < op.i[0]; ++k) listNames_.insert(result + static_cast<GLuint>(k));
                return;
            }
            case OpKind::IsList: {
                const bool want = !model_.inside && model_.lists.count(op.u[0]);
                if (model_.inside) model_.setError(GL_INVALID_OPERATION);
                if ((result == GL_TRUE) != want) fail("glIsList(%u) = %u, model says %d", op.u[0], result, want);
                return;
            }
            case OpKind::GenBuffer:
                if (model_.inside) {
                    model_.setError(GL_INVALID_OPERATION);
                    if (result != 0) fail("glGenBuffers inside Begin/End wrote a name");
                    return;
                }
                if (result == 0 || model_.buffers.count(result) || model_.reservedBuffers.count(result))
                    fail("glGenBuffers returned %u, which is zero or in use", result);
                model_.reservedBuffers.insert(result);
                bufferNames_.insert(result);
                return;
            case OpKind::MapBuffer: {
                const GLuint* b = sem.binding(op.e[0]);
                const GLuint name = b ? *b : 0;
                const bool wasMapped = name && model_.buffers.count(name) && model_.buffers.at(name).mapped;
                sem.apply(op);
                const bool nowMapped = name && model_.buffers.count(name) && model_.buffers.at(name).mapped;
                if ((mapResult_ != nullptr) != (nowMapped && !wasMapped))
                    fail("glMapBuffer returned %p, model says mapped %d", mapResult_, nowMapped && !wasMapped);
                if (mapResult_) mapped_[name] = static_cast<std::uint8_t*>(mapResult_);
                return;
            }
            case OpKind::UnmapBuffer: {
                const GLuint* b = sem.binding(op.e[0]);
                const GLuint name = b ? *b : 0;
                auto mappedNow = [&] { return name && model_.buffers.count(name) && model_.buffers.at(name).mapped; };
                const bool wasMapped = mappedNow();
                sem.apply(op);
                const bool unmapped = wasMapped && !mappedNow();
                if ((result == GL_TRUE) != unmapped) fail("glUnmapBuffer returned %u, model says %d", result, unmapped);
                dropUnmapped();
                return;
            }
            case OpKind::BufferData:
            case OpKind::DeleteBuffer:
            case OpKind::BindBuffer:
                sem.apply(op);
                if (op.kind == OpKind::BindBuffer && op.u[0]) bufferNames_.insert(op.u[0]);
                dropUnmapped();
                return;
            case OpKind::NewList:
                sem.apply(op);
                if (op.u[0]) listNames_.insert(op.u[0]);
                return;
            case OpKind::GetError: {
                if (model_.inside) {
                    sem.apply(op);
                    if (result != GL_NO_ERROR) fail("glGetError between Begin and End returned 0x%x", result);
                    return;
                }
                const GLenum want = model_.takeError();
                if (result != want) fail("glGetError returned 0x%x, model says 0x%x", result, want);
                return;
            }
            default: sem.apply(op); return;
        }
    }

    // Mapping pointers die with unmapping, respecification and deletion.
    void dropUnmapped() {
        for (auto it = mapped_.begin(); it != mapped_.end();) {
            const auto b = model_.buffers.find(it->first);
            it = (b == model_.buffers.end() || !b->second.mapped) ? mapped_.erase(it) : std::next(it);
        }
    }

    void lightVertices(const Op& op) {
        const int n = op.i[0];
        const float* pos = reinterpret_cast<const float*>(gBuffer + op.u[0]);
        const float* nrm = pos + 4 * n;
        const float* col = op.form ? nrm + 3 * n : nullptr;
        std::vector<float> out[4];
        for (auto& o : out) o.assign(static_cast<std::size_t>(4 * n), -1.0f);
        unsigned rc = 0;
        {
            const Traps traps;
            rc = glshimLightVertices(n, pos, nrm, col, out[0].data(), out[1].data(), out[2].data(), out[3].data());
        }
        if (rc != 0) fail("glshimLightVertices(%d) returned 0x%x", n, rc);
        for (const auto& o : out)
            for (float v : o)
                if (!(v >= 0.0f && v <= 1.0f)) fail("glshimLightVertices gave %g, not a finite value in [0,1]", static_cast<double>(v));
        if (!model_.inside) checkAll();  // and changed nothing
    }

    // ---- Checks ------------------------------------------------------------------------

    void checkError(const char* what) {
        GLenum got;
        {
            const Traps traps;
            got = glGetError();
        }
        const GLenum want = model_.takeError();
        if (got != want) fail("error after %s: glshim 0x%x, model 0x%x", what, got, want);
    }

    void checkLitColors() {
        int n = 0;
        gl([&] { n = glshimCaptureCount(ctx_); });
        for (int i = 0; i < n; ++i) {
            GlshimCapturedDraw d{};
            int ok = 0;
            gl([&] { ok = glshimCaptureGet(ctx_, i, &d); });
            if (!ok) fail("glshimCaptureGet(%d) failed", i);
            for (int v = 0; v < d.vertex_count; ++v)
                for (int k = 0; k < 4; ++k) {
                    const float c = d.vertices[v].color[k], s = d.vertices[v].secondary_color[k];
                    if (!(c >= 0.0f && c <= 1.0f) || !(s >= 0.0f && s <= 1.0f))
                        fail("lit vertex %d of draw %d: color[%d] = %g, secondary %g", v, i, k, static_cast<double>(c),
                             static_cast<double>(s));
                }
        }
        gl([&] { glshimCaptureClear(ctx_); });
    }

    void checkFor(OpKind k) {
        switch (k) {
            case OpKind::Light: case OpKind::Material: case OpKind::LightModel: case OpKind::ColorMaterial:
            case OpKind::ShadeModel: return checkLighting();
            case OpKind::Enable: checkEnables(); return checkLighting();
            case OpKind::FrontFace: case OpKind::Viewport: case OpKind::DepthRange: case OpKind::PushAttrib:
            case OpKind::Begin: case OpKind::End: case OpKind::Vertex: case OpKind::Rect: case OpKind::NewList:
            case OpKind::EndList: case OpKind::DeleteLists: case OpKind::GenLists: case OpKind::ListBase:
            case OpKind::IsList: return checkMisc();
            case OpKind::MatrixMode: case OpKind::LoadIdentity: case OpKind::LoadMatrix: case OpKind::MultMatrix:
            case OpKind::Translate: case OpKind::Rotate: case OpKind::Scale: case OpKind::Frustum: case OpKind::Ortho:
            case OpKind::PushMatrix: case OpKind::PopMatrix: return checkMatrices();
            case OpKind::Normal: case OpKind::Color: case OpKind::SecondaryColor: case OpKind::TexCoord:
            case OpKind::EdgeFlag: checkCurrent(); return checkLighting();
            case OpKind::GenBuffer: case OpKind::BindBuffer: case OpKind::BufferData: case OpKind::BufferSubData:
            case OpKind::MapBuffer: case OpKind::UnmapBuffer: case OpKind::DeleteBuffer: case OpKind::ArrayPointer:
            case OpKind::ClientState: case OpKind::PushClientAttrib: case OpKind::PopClientAttrib: return checkClient();
            case OpKind::GetError: return;
            default: return checkAll();  // lists run anything; pops and draws touch several groups
        }
    }

    void checkAll() {
        checkLighting();
        checkEnables();
        checkCurrent();
        checkMatrices();
        checkMisc();
        checkClient();
        checkError("the queries");  // the queries themselves raise nothing
    }

    // Exact fields.
    void expect4(const char* what, int index, const float* got, const float* want, int n) {
        for (int k = 0; k < n; ++k)
            if (!sameFloat(got[k], want[k]))
                fail("%s (index %d)[%d]: glshim %.9g, model %.9g", what, index, k, static_cast<double>(got[k]),
                     static_cast<double>(want[k]));
    }
    // Fields the model computes along another summation order: within rounding, else (beyond
    // the model, or unknown) read back.
    void expectClose(const char* what, int index, const float* got, float* want, int n, bool& unknown) {
        if (!unknown && !beyondModel(got, n)) {
            const double scale = std::max(maxAbs(want, n), maxAbs(got, n));
            for (int k = 0; k < n; ++k)
                if (!closeEnough(got[k], want[k], scale))
                    fail("%s (index %d)[%d]: glshim %.9g, model %.9g", what, index, k, static_cast<double>(got[k]),
                         static_cast<double>(want[k]));
        }
        for (int k = 0; k < n; ++k) want[k] = got[k];  // so rounding differences never accumulate
        unknown = beyondModel(got, n);
    }
    static bool beyondModel(const float* v, int n) {
        for (int k = 0; k < n; ++k)
            if (!std::isfinite(v[k]) || std::fabs(v[k]) > 1e20f) return true;
        return false;
    }
    GLint getInt(GLenum pname) {
        GLint v = -12345;
        const Traps traps;
        glGetIntegerv(pname, &v);
        return v;
    }
    void expectInt(const char* what, GLenum pname, GLint want) {
        const GLint got = getInt(pname);
        if (got != want) fail("%s: glshim %d, model %d", what, got, want);
    }

    void checkLighting() {
        constexpr GLenum pnames[] = {GL_AMBIENT, GL_DIFFUSE, GL_SPECULAR, GL_SPOT_EXPONENT, GL_SPOT_CUTOFF,
                                     GL_CONSTANT_ATTENUATION, GL_LINEAR_ATTENUATION, GL_QUADRATIC_ATTENUATION};
        for (int i = 0; i < kMaxLights; ++i) {
            LightM& L = model_.L.lights[i];
            const GLenum id = static_cast<GLenum>(GL_LIGHT0 + i);
            const float* want[] = {L.ambient.data(), L.diffuse.data(), L.specular.data(), &L.exponent, &L.cutoff,
                                   &L.k0, &L.k1, &L.k2};
            for (int p = 0; p < 8; ++p) {
                float got[4] = {-9, -9, -9, -9};
                gl([&] { glGetLightfv(id, pnames[p], got); });
                expect4("glGetLightfv", i * 100 + p, got, want[p], p < 3 ? 4 : 1);
            }
            float pos[4], dir[3];
            gl([&] {
                glGetLightfv(id, GL_POSITION, pos);
                glGetLightfv(id, GL_SPOT_DIRECTION, dir);
            });
            expectClose("light position", i, pos, L.position.data(), 4, L.positionUnknown);
            expectClose("spot direction", i, dir, L.spotDirection.data(), 3, L.directionUnknown);
            GLint ivalue = 0;  // one integer form per light: rounded to nearest (spec notes §5.6)
            gl([&] { glGetLightiv(id, GL_SPOT_CUTOFF, &ivalue); });
            const double c = L.cutoff;
            const GLint wantI = std::isnan(c) ? 0 : static_cast<GLint>(std::floor(c + 0.5));
            if (ivalue != wantI) fail("glGetLightiv(SPOT_CUTOFF) of light %d: %d, model %d", i, ivalue, wantI);
        }
        for (int f = 0; f < 2; ++f) {
            MaterialM& mt = model_.L.material[f];
            const GLenum face = f ? GL_BACK : GL_FRONT;
            Vec4* props[4] = {&mt.ambient, &mt.diffuse, &mt.specular, &mt.emission};
            constexpr GLenum ppn[4] = {GL_AMBIENT, GL_DIFFUSE, GL_SPECULAR, GL_EMISSION};
            for (int p = 0; p < 4; ++p) {
                float got[4];
                gl([&] { glGetMaterialfv(face, ppn[p], got); });
                if (mt.unknown[p]) {
                    std::memcpy(props[p]->data(), got, sizeof got);  // tracked an indeterminate color
                    mt.unknown[p] = false;
                }
                expect4("glGetMaterialfv", f * 10 + p, got, props[p]->data(), 4);
            }
            float s = 0, idx[3];
            gl([&] {
                glGetMaterialfv(face, GL_SHININESS, &s);
                glGetMaterialfv(face, GL_COLOR_INDEXES, idx);
            });
            expect4("shininess", f, &s, &mt.shininess, 1);
            expect4("color indexes", f, idx, mt.indexes.data(), 3);
        }
        float amb[4];
        gl([&] { glGetFloatv(GL_LIGHT_MODEL_AMBIENT, amb); });
        expect4("LIGHT_MODEL_AMBIENT", 0, amb, model_.L.modelAmbient.data(), 4);
        expectInt("LOCAL_VIEWER", GL_LIGHT_MODEL_LOCAL_VIEWER, model_.L.localViewer);
        expectInt("TWO_SIDE", GL_LIGHT_MODEL_TWO_SIDE, model_.L.twoSide);
        expectInt("COLOR_CONTROL", GL_LIGHT_MODEL_COLOR_CONTROL, static_cast<GLint>(model_.L.colorControl));
        expectInt("COLOR_MATERIAL_FACE", GL_COLOR_MATERIAL_FACE, static_cast<GLint>(model_.L.cmFace));
        expectInt("COLOR_MATERIAL_PARAMETER", GL_COLOR_MATERIAL_PARAMETER, static_cast<GLint>(model_.L.cmMode));
        expectInt("SHADE_MODEL", GL_SHADE_MODEL, static_cast<GLint>(model_.L.shadeModel));
    }

    void checkEnables() {
        Semantics sem(model_);
        constexpr GLenum caps[] = {GL_LIGHTING,       GL_LIGHT0,       GL_LIGHT1,   GL_LIGHT2,     GL_LIGHT3,
                                   GL_LIGHT4,         GL_LIGHT5,       GL_LIGHT6,   GL_LIGHT7,     GL_COLOR_MATERIAL,
                                   GL_NORMALIZE,      GL_RESCALE_NORMAL, GL_COLOR_SUM, GL_DEPTH_TEST, GL_BLEND,
                                   GL_CULL_FACE,      GL_DITHER,       GL_TEXTURE_2D, GL_FOG,        GL_POLYGON_OFFSET_FILL};
        const Traps traps;
        for (GLenum cap : caps) {
            const bool got = glIsEnabled(cap) == GL_TRUE;
            if (got != sem.capValue(cap)) fail("glIsEnabled(0x%x): glshim %d, model %d", cap, got, !got);
        }
    }

    void checkCurrent() {
        CurrentM& c = model_.cur;
        float color[4], sec[4], tex[4], nrm[3];
        GLboolean edge = GL_FALSE;
        {
            const Traps traps;
            glGetFloatv(GL_CURRENT_COLOR, color);
            glGetFloatv(GL_CURRENT_SECONDARY_COLOR, sec);
            glGetFloatv(GL_CURRENT_TEXTURE_COORDS, tex);
            glGetFloatv(GL_CURRENT_NORMAL, nrm);
            glGetBooleanv(GL_EDGE_FLAG, &edge);
        }
        auto sync = [](bool& unknown, float* dst, const float* src, int n) {
            if (!unknown) return;
            std::memcpy(dst, src, sizeof(float) * static_cast<std::size_t>(n));
            unknown = false;
        };
        sync(c.colorUnknown, c.color.data(), color, 4);
        sync(c.secondaryUnknown, c.secondary.data(), sec, 4);
        sync(c.texUnknown, c.texCoord.data(), tex, 4);
        sync(c.normalUnknown, c.normal.data(), nrm, 3);
        if (c.edgeUnknown) {
            c.edgeFlag = edge == GL_TRUE;
            c.edgeUnknown = false;
        }
        expect4("CURRENT_COLOR", 0, color, c.color.data(), 4);
        expect4("CURRENT_SECONDARY_COLOR", 0, sec, c.secondary.data(), 4);
        expect4("CURRENT_TEXTURE_COORDS", 0, tex, c.texCoord.data(), 4);
        expect4("CURRENT_NORMAL", 0, nrm, c.normal.data(), 3);
        if ((edge == GL_TRUE) != c.edgeFlag) fail("EDGE_FLAG: glshim %d, model %d", edge, c.edgeFlag);
    }

    void checkMatrices() {
        expectInt("MATRIX_MODE", GL_MATRIX_MODE, static_cast<GLint>(model_.matrixMode));
        constexpr GLenum depth[3] = {GL_MODELVIEW_STACK_DEPTH, GL_PROJECTION_STACK_DEPTH, GL_TEXTURE_STACK_DEPTH};
        constexpr GLenum mat[3] = {GL_MODELVIEW_MATRIX, GL_PROJECTION_MATRIX, GL_TEXTURE_MATRIX};
        for (int s = 0; s < 3; ++s) {
            expectInt("stack depth", depth[s], static_cast<GLint>(model_.stacks[s].size()));
            float got[16];
            {
                const Traps traps;
                glGetFloatv(mat[s], got);
            }
            MatEntry& top = model_.stacks[s].back();
            expectClose("matrix", s, got, top.m.data(), 16, top.unknown);
        }
    }

    void checkMisc() {
        GLint vp[4];
        float dr[2];
        {
            const Traps traps;
            glGetIntegerv(GL_VIEWPORT, vp);
            glGetFloatv(GL_DEPTH_RANGE, dr);
        }
        for (int k = 0; k < 4; ++k)
            if (vp[k] != model_.viewport[static_cast<std::size_t>(k)])
                fail("VIEWPORT[%d]: glshim %d, model %d", k, vp[k], model_.viewport[static_cast<std::size_t>(k)]);
        expect4("DEPTH_RANGE", 0, dr, model_.depthRange.data(), 2);
        expectInt("FRONT_FACE", GL_FRONT_FACE, static_cast<GLint>(model_.frontFace));
        expectInt("ATTRIB_STACK_DEPTH", GL_ATTRIB_STACK_DEPTH, static_cast<GLint>(model_.attribStack.size()));
        expectInt("LIST_BASE", GL_LIST_BASE, static_cast<GLint>(model_.listBase));
        expectInt("LIST_INDEX", GL_LIST_INDEX, model_.compiling ? static_cast<GLint>(model_.compilingName) : 0);
        expectInt("LIST_MODE", GL_LIST_MODE, model_.compiling ? static_cast<GLint>(model_.compilingMode) : 0);
        const Traps traps;
        for (GLuint name = 0; name < 12; ++name) checkIsList(name);
        for (GLuint name : listNames_) checkIsList(name);
    }
    void checkIsList(GLuint name) {
        const bool got = glIsList(name) == GL_TRUE, want = model_.lists.count(name) != 0;
        if (got != want) fail("glIsList(%u): glshim %d, model %d", name, got, want);
    }

    void checkClient() {
        constexpr GLenum caps[kArrayCount] = {GL_VERTEX_ARRAY, GL_NORMAL_ARRAY, GL_COLOR_ARRAY, GL_SECONDARY_COLOR_ARRAY,
                                              GL_INDEX_ARRAY, GL_TEXTURE_COORD_ARRAY, GL_FOG_COORD_ARRAY, GL_EDGE_FLAG_ARRAY};
        constexpr GLenum ptrs[kArrayCount] = {GL_VERTEX_ARRAY_POINTER, GL_NORMAL_ARRAY_POINTER, GL_COLOR_ARRAY_POINTER,
                                              GL_SECONDARY_COLOR_ARRAY_POINTER, GL_INDEX_ARRAY_POINTER,
                                              GL_TEXTURE_COORD_ARRAY_POINTER, GL_FOG_COORD_ARRAY_POINTER,
                                              GL_EDGE_FLAG_ARRAY_POINTER};
        constexpr GLenum bindings[kArrayCount] = {GL_VERTEX_ARRAY_BUFFER_BINDING, GL_NORMAL_ARRAY_BUFFER_BINDING,
                                                  GL_COLOR_ARRAY_BUFFER_BINDING, GL_SECONDARY_COLOR_ARRAY_BUFFER_BINDING,
                                                  GL_INDEX_ARRAY_BUFFER_BINDING, GL_TEXTURE_COORD_ARRAY_BUFFER_BINDING,
                                                  GL_FOG_COORD_ARRAY_BUFFER_BINDING, GL_EDGE_FLAG_ARRAY_BUFFER_BINDING};
        struct Param {
            int kind;
            GLenum size, type, stride;
        };
        constexpr Param params[] = {
            {kVertexA, GL_VERTEX_ARRAY_SIZE, GL_VERTEX_ARRAY_TYPE, GL_VERTEX_ARRAY_STRIDE},
            {kNormalA, 0, GL_NORMAL_ARRAY_TYPE, GL_NORMAL_ARRAY_STRIDE},
            {kColorA, GL_COLOR_ARRAY_SIZE, GL_COLOR_ARRAY_TYPE, GL_COLOR_ARRAY_STRIDE},
            {kSecondaryA, GL_SECONDARY_COLOR_ARRAY_SIZE, GL_SECONDARY_COLOR_ARRAY_TYPE, GL_SECONDARY_COLOR_ARRAY_STRIDE},
            {kTexA, GL_TEXTURE_COORD_ARRAY_SIZE, GL_TEXTURE_COORD_ARRAY_TYPE, GL_TEXTURE_COORD_ARRAY_STRIDE},
            {kEdgeA, 0, 0, GL_EDGE_FLAG_ARRAY_STRIDE}};
        const Traps traps;
        for (int k = 0; k < kArrayCount; ++k) {
            const ArrayM& a = model_.client.arrays[static_cast<std::size_t>(k)];
            if ((glIsEnabled(caps[k]) == GL_TRUE) != a.enabled) fail("client array %d enabled: model %d", k, a.enabled);
            void* p = reinterpret_cast<void*>(std::uintptr_t{1});
            glGetPointerv(ptrs[k], &p);
            if (reinterpret_cast<std::uintptr_t>(p) != a.pointer) fail("client array %d pointer: %p, model %#zx", k, p, a.pointer);
            expectInt("array buffer binding", bindings[k], static_cast<GLint>(a.buffer));
        }
        for (const Param& q : params) {
            const ArrayM& a = model_.client.arrays[static_cast<std::size_t>(q.kind)];
            if (q.size) expectInt("array size", q.size, a.size);
            if (q.type) expectInt("array type", q.type, static_cast<GLint>(a.type));
            expectInt("array stride", q.stride, a.stride);
        }
        expectInt("ARRAY_BUFFER_BINDING", GL_ARRAY_BUFFER_BINDING, static_cast<GLint>(model_.client.arrayBuffer));
        expectInt("ELEMENT_ARRAY_BUFFER_BINDING", GL_ELEMENT_ARRAY_BUFFER_BINDING, static_cast<GLint>(model_.client.elementBuffer));
        expectInt("PIXEL_PACK_BUFFER_BINDING", GL_PIXEL_PACK_BUFFER_BINDING, static_cast<GLint>(model_.client.packBuffer));
        expectInt("PIXEL_UNPACK_BUFFER_BINDING", GL_PIXEL_UNPACK_BUFFER_BINDING, static_cast<GLint>(model_.client.unpackBuffer));
        expectInt("CLIENT_ATTRIB_STACK_DEPTH", GL_CLIENT_ATTRIB_STACK_DEPTH, static_cast<GLint>(model_.clientStack.size()));
        for (GLuint name : bufferNames_) {
            const bool want = model_.buffers.count(name) != 0;
            if ((glIsBuffer(name) == GL_TRUE) != want) fail("glIsBuffer(%u): model %d", name, want);
        }
        if (const GLuint bound = model_.client.arrayBuffer) {
            const BufferM& b = model_.buffers.at(bound);
            GLint size = -1, mapped = -1;
            glGetBufferParameteriv(GL_ARRAY_BUFFER, GL_BUFFER_SIZE, &size);
            glGetBufferParameteriv(GL_ARRAY_BUFFER, GL_BUFFER_MAPPED, &mapped);
            if (size != static_cast<GLint>(b.data.size()) || (mapped == GL_TRUE) != b.mapped)
                fail("buffer %u: size %d mapped %d, model %zu %d", bound, size, mapped, b.data.size(), b.mapped);
            if (!b.mapped && !b.data.empty()) {  // the contents glshim keeps are the ones written
                std::vector<std::uint8_t> data(b.data.size());
                glGetBufferSubData(GL_ARRAY_BUFFER, 0, static_cast<GLsizeiptr>(data.size()), data.data());
                if (data != b.data) fail("buffer %u contents differ from the model", bound);
            }
        }
    }

    void create() {
        GlshimContextDesc desc{GLSHIM_BACKEND_CAPTURE, 64, 64};
        ctx_ = glshimCreateContext(&desc);
        if (!ctx_) fail("glshimCreateContext failed");
        glshimMakeCurrent(ctx_);
        model_ = Model{};
        model_.fuzzBuffer = gBuffer;
        mapped_.clear();
        bufferNames_.clear();
        listNames_.clear();
    }

    GlshimContext* ctx_ = nullptr;
    Model model_;
    void* mapResult_ = nullptr;
    std::map<GLuint, std::uint8_t*> mapped_;  // buffer name → the pointer glMapBuffer returned
    std::set<GLuint> bufferNames_, listNames_;
};

}  // namespace
}  // namespace glshim::fuzz

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    glshim::fuzz::Input in(data, size);
    glshim::fuzz::Session session;
    session.run(in);
    return 0;
}
