// Stress-test machinery: library calls under unmasked FP traps, a Scene lit through every glshim path, and the checks of spec notes §10 (finite, [0,1], within the kernels' bounds).
#pragma once

#include <GL/gl.h>
#include <GL/glext.h>
#include <gtest/gtest.h>

#include <array>
#include <cfenv>
#include <cmath>
#include <csetjmp>
#include <csignal>
#include <cstdlib>
#include <sstream>
#include <string>
#include <vector>

#include "common/random_scene.hpp"
#include "glshim/glshim.h"
#include "kernels/double_reference.hpp"
#ifdef GLSHIM_STRESS_REFERENCE
#include "stress/reference_path.hpp"
#endif

namespace glshim::test::stress {

// The trap build (glshim_stress_fp_trap_tests) compiles the same tests with GLSHIM_STRESS_TRAPS:
// every library call then runs with invalid, divide-by-zero and overflow traps unmasked.
#ifdef GLSHIM_STRESS_TRAPS
inline constexpr bool kTraps = true;
#else
inline constexpr bool kTraps = false;
#endif
inline constexpr int kTrappedExceptions = FE_INVALID | FE_DIVBYZERO | FE_OVERFLOW;

// The kernels' stated accuracy against the reference (issue 6): GLSHIM_PRECISION=exact and fast.
// "reference" is the scalar evaluator itself (the oracle), called directly on the context's
// state where the build links it (glshim_stress_tests; not the trap build, whose contract is
// the public entry points), through the glshimLightVertices path only.
inline constexpr double kExactBound = 1e-5;
inline constexpr double kFastBound = 1e-3;
#ifdef GLSHIM_STRESS_REFERENCE
inline constexpr const char* kPrecisions[] = {"exact", "fast", "reference"};
#else
inline constexpr const char* kPrecisions[] = {"exact", "fast"};
#endif
inline double boundFor(const std::string& precision) { return precision == "fast" ? kFastBound : kExactBound; }


namespace detail {

inline sigjmp_buf gTrapJump;
inline volatile std::sig_atomic_t gTrapCode = 0;

inline void onSigfpe(int, siginfo_t* info, void*) {
    gTrapCode = info ? info->si_code : 0;
    siglongjmp(gTrapJump, 1);
}

inline const char* trapName(int code) {
    switch (code) {
        case FPE_FLTINV: return "invalid operation";
        case FPE_FLTDIV: return "division by zero";
        case FPE_FLTOVF: return "overflow";
        case FPE_FLTUND: return "underflow";
        case FPE_FLTRES: return "inexact";
        default: return "unknown code";
    }
}

inline void installTrapHandler() {
    static const bool installed = [] {
        struct sigaction sa {};
        sa.sa_sigaction = onSigfpe;
        sa.sa_flags = SA_SIGINFO;
        sigemptyset(&sa.sa_mask);
        sigaction(SIGFPE, &sa, nullptr);
        return true;
    }();
    (void)installed;
}

}  // namespace detail

// Runs `body`, which must contain library calls only (no test arithmetic, no assertions). In the
// trap build the traps are unmasked around it and a SIGFPE comes back here as a failure naming
// `what`; the context the body used is then abandoned (leaked), never touched again.
template <typename F>
::testing::AssertionResult libraryCall(const std::string& what, F&& body) {
    if constexpr (!kTraps) {
        body();
        return ::testing::AssertionSuccess();
    } else {
        detail::installTrapHandler();
        if (sigsetjmp(detail::gTrapJump, 1) == 0) {
            std::feclearexcept(FE_ALL_EXCEPT);
            feenableexcept(kTrappedExceptions);
            body();
            fedisableexcept(kTrappedExceptions);
            return ::testing::AssertionSuccess();
        }
        fedisableexcept(FE_ALL_EXCEPT);
        std::feclearexcept(FE_ALL_EXCEPT);
        return ::testing::AssertionFailure()
               << "SIGFPE (" << detail::trapName(detail::gTrapCode) << ") inside glshim during " << what;
    }
}

// Sets GLSHIM_PRECISION (the kernels read it on every call) for the scope.
class PrecisionScope {
public:
    explicit PrecisionScope(const std::string& p) { setenv("GLSHIM_PRECISION", p.c_str(), 1); }
    ~PrecisionScope() { unsetenv("GLSHIM_PRECISION"); }
    PrecisionScope(const PrecisionScope&) = delete;
    PrecisionScope& operator=(const PrecisionScope&) = delete;
};

// The ways a vertex reaches the lighting evaluator.
enum class Path { LightVertices, Immediate, DrawArrays, DrawElements, DisplayList };
inline constexpr Path kPaths[] = {Path::LightVertices, Path::Immediate, Path::DrawArrays, Path::DrawElements,
                                  Path::DisplayList};
// The direct reference call exists for the glshimLightVertices contract only.
inline bool pathTakes(const std::string& precision, Path p) { return precision != "reference" || p == Path::LightVertices; }
inline const char* pathName(Path p) {
    switch (p) {
        case Path::LightVertices: return "glshimLightVertices";
        case Path::Immediate: return "glBegin/glEnd";
        case Path::DrawArrays: return "glDrawArrays";
        case Path::DrawElements: return "glDrawElements";
        case Path::DisplayList: return "glCallList";
    }
    return "?";
}

enum Output { kFrontPrimary = 0, kFrontSecondary = 1, kBackPrimary = 2, kBackSecondary = 3 };
inline constexpr const char* kOutputNames[4] = {"front primary", "front secondary", "back primary",
                                                "back secondary"};

// Per vertex, the four lit colors; the draw paths (points: always the front color, spec notes §2.5)
// fill only the front ones.
struct Outputs {
    std::vector<std::array<ref::Rgba, 4>> colors;
    bool backKnown = false;
};

// A value derived by hand from the spec where the double transcription cannot be evaluated (it
// overflows or meets ∞−∞ on the way, though the real-number result is plain).
struct Expected {
    int vertex;
    Output output;
    ref::Rgba rgba;
};

struct Case {
    std::string name;
    scene::Scene scene;
    std::vector<Expected> expected;
    // Ill-conditioned (terms of ±1e30 cancelling): the result is only required to be finite in
    // [0,1], as for non-finite inputs.
    bool rangeOnly = false;
    // Vertices placed exactly on a decision threshold of the equation (cone edge, cos 0 = 1):
    // the exact kernels must decide as the spec does; the fast ones (approximate reciprocal
    // square roots) may fall on either side.
    std::vector<int> thresholdVertices;
    // Eye-space quantities beyond the float range (V·w⁻¹ near 1e45, products of FLT_MAX): the fast
    // kernels compute in float and are held to finiteness only.
    bool beyondFloat = false;
};

inline void PrintTo(const Case& c, std::ostream* os) { *os << c.name; }

// Reference results of a case, and whether the transcription is well defined on it: evaluating
// it raised none of invalid, divide-by-zero, overflow (so no ∞ or NaN stood in for a real number).
struct Reference {
    std::vector<ref::VertexColors> colors;
    bool wellDefined = false;
};

inline Reference evaluateReference(const scene::Scene& s) {
    Reference r;
    std::feclearexcept(FE_ALL_EXCEPT);
    r.colors = ref::evaluate(s);
    r.wellDefined = !std::fetestexcept(kTrappedExceptions);
    std::feclearexcept(FE_ALL_EXCEPT);
    return r;
}

inline std::array<ref::Rgba, 4> referenceOutputs(const ref::VertexColors& v) {
    return {v.frontPrimary, v.frontSecondary, v.backPrimary, v.backSecondary};
}

namespace detail {

inline std::vector<GlshimCapturedVertex> takeCapture(GlshimContext* ctx) {
    std::vector<GlshimCapturedVertex> all;
    const int n = glshimCaptureCount(ctx);
    for (int i = 0; i < n; ++i) {
        GlshimCapturedDraw d{};
        if (!glshimCaptureGet(ctx, i, &d)) continue;
        all.insert(all.end(), d.vertices, d.vertices + d.vertex_count);
    }
    glshimCaptureClear(ctx);
    return all;
}

inline void submitImmediate(const scene::Scene& s, int n) {
    glBegin(GL_POINTS);
    for (int i = 0; i < n; ++i) {
        const size_t u = static_cast<size_t>(i);
        if (!s.colors.empty()) glColor4fv(&s.colors[u * 4]);
        glNormal3fv(&s.normals[u * 3]);
        glVertex4fv(&s.positions[u * 4]);
    }
    glEnd();
}

}  // namespace detail

// Lights every vertex of s through `path` in a fresh capture context. The arrays and index buffer
// are the scene's own vectors; glDrawElements draws the vertices in reverse order through an
// element array buffer and the outputs are put back in vertex order.
inline ::testing::AssertionResult lightScene(const scene::Scene& s, Path path, const std::string& precision,
                                            Outputs& out) {
    const PrecisionScope ps(precision);
    const int n = s.vertexCount();
    const size_t un = static_cast<size_t>(n);
    GlshimContextDesc desc{GLSHIM_BACKEND_CAPTURE, 64, 64};
    GlshimContext* ctx = glshimCreateContext(&desc);
    if (!ctx) return ::testing::AssertionFailure() << "no capture context";
    glshimMakeCurrent(ctx);
    GLenum applyError = GL_NO_ERROR;
    if (auto r = libraryCall("applyScene", [&] {
            scene::applyScene(s);
            applyError = glGetError();
        });
        !r)
        return r;
    if (applyError != GL_NO_ERROR)
        return ::testing::AssertionFailure() << "loading the scene raised GL error 0x" << std::hex << applyError
                                             << " (the case asks for state GL rejects)";

    out.colors.assign(un, {});
    out.backKnown = path == Path::LightVertices;
    std::vector<GlshimCapturedVertex> captured;
    std::vector<GLuint> indices(un);
    for (size_t i = 0; i < un; ++i) indices[i] = static_cast<GLuint>(un - 1 - i);
    std::vector<float> lit[4];
    for (auto& o : lit) o.assign(un * 4, -7.0f);
    unsigned rc = 0;
    GLenum drawError = GL_NO_ERROR;
    const auto r = libraryCall(std::string(pathName(path)) + " (" + precision + ")", [&] {
        switch (path) {
            case Path::LightVertices:
#ifdef GLSHIM_STRESS_REFERENCE
                if (precision == "reference") {
                    rc = lightWithReference(n, s.positions.data(), s.normals.data(),
                                            s.colors.empty() ? nullptr : s.colors.data(), lit[0].data(),
                                            lit[1].data(), lit[2].data(), lit[3].data());
                    break;
                }
#endif
                rc = glshimLightVertices(n, s.positions.data(), s.normals.data(),
                                         s.colors.empty() ? nullptr : s.colors.data(), lit[0].data(), lit[1].data(),
                                         lit[2].data(), lit[3].data());
                break;
            case Path::Immediate: detail::submitImmediate(s, n); break;
            case Path::DisplayList:
                glNewList(1, GL_COMPILE);
                detail::submitImmediate(s, n);
                glEndList();
                glCallList(1);
                break;
            case Path::DrawArrays:
            case Path::DrawElements: {
                glEnableClientState(GL_VERTEX_ARRAY);
                glEnableClientState(GL_NORMAL_ARRAY);
                glVertexPointer(4, GL_FLOAT, 0, s.positions.data());
                glNormalPointer(GL_FLOAT, 0, s.normals.data());
                if (!s.colors.empty()) {
                    glEnableClientState(GL_COLOR_ARRAY);
                    glColorPointer(4, GL_FLOAT, 0, s.colors.data());
                }
                if (path == Path::DrawArrays) {
                    glDrawArrays(GL_POINTS, 0, n);
                } else {
                    GLuint buffer = 0;
                    glGenBuffers(1, &buffer);
                    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, buffer);
                    glBufferData(GL_ELEMENT_ARRAY_BUFFER, static_cast<GLsizeiptr>(un * sizeof(GLuint)),
                                 indices.data(), GL_STATIC_DRAW);
                    glDrawElements(GL_POINTS, n, GL_UNSIGNED_INT, nullptr);
                }
                break;
            }
        }
        drawError = glGetError();
        captured = detail::takeCapture(ctx);
    });
    if (!r) return r;  // the context is abandoned: a trap left it mid-call
    glshimMakeCurrent(nullptr);
    glshimDestroyContext(ctx);
    if (rc != 0 || drawError != GL_NO_ERROR)
        return ::testing::AssertionFailure() << pathName(path) << " raised GL error 0x" << std::hex
                                             << (rc ? rc : drawError);
    if (path == Path::LightVertices) {
        for (size_t v = 0; v < un; ++v)
            for (size_t o = 0; o < 4; ++o)
                for (size_t k = 0; k < 4; ++k) out.colors[v][o][k] = lit[o][v * 4 + k];
        return ::testing::AssertionSuccess();
    }
    if (captured.size() != un)
        return ::testing::AssertionFailure() << pathName(path) << " delivered " << captured.size() << " points, not "
                                             << n;
    for (size_t i = 0; i < un; ++i) {
        const size_t v = path == Path::DrawElements ? indices[i] : i;
        for (size_t k = 0; k < 4; ++k) {
            out.colors[v][kFrontPrimary][k] = captured[i].color[k];
            out.colors[v][kFrontSecondary][k] = captured[i].secondary_color[k];
        }
    }
    return ::testing::AssertionSuccess();
}

inline std::string where(const Case& c, Path p, const std::string& precision, size_t v, size_t o, size_t k) {
    std::ostringstream os;
    os << c.name << ", " << pathName(p) << " (" << precision << "), vertex " << v << " " << kOutputNames[o] << "["
       << k << "]";
    return os.str();
}

// spec notes §10: every output finite and in [0,1]; hand-derived values and (where it is well
// defined and the case well conditioned) the double transcription within the precision's bound.
inline void checkOutputs(const Case& c, Path p, const std::string& precision, const Outputs& got,
                         const Reference& reference) {
    const bool fast = precision == "fast";
    const double bound = boundFor(precision);
    const size_t outputs = got.backKnown ? 4 : 2;
    auto isThreshold = [&](size_t v) {
        for (int t : c.thresholdVertices)
            if (static_cast<size_t>(t) == v) return true;
        return false;
    };
    for (size_t v = 0; v < got.colors.size(); ++v)
        for (size_t o = 0; o < outputs; ++o)
            for (size_t k = 0; k < 4; ++k) {
                const double g = got.colors[v][o][k];
                EXPECT_TRUE(std::isfinite(g) && g >= 0.0 && g <= 1.0)
                    << where(c, p, precision, v, o, k) << " = " << g << ": not a finite value in [0,1]";
            }
    const bool heldToValues = !(fast && c.beyondFloat);
    for (const Expected& e : c.expected) {
        const size_t v = static_cast<size_t>(e.vertex), o = static_cast<size_t>(e.output);
        if (!heldToValues || o >= outputs || (fast && isThreshold(v))) continue;
        for (size_t k = 0; k < 4; ++k)
            EXPECT_NEAR(got.colors[v][o][k], e.rgba[k], bound)
                << where(c, p, precision, v, o, k) << " against the value derived from the spec";
    }
    if (!reference.wellDefined || c.rangeOnly || !heldToValues) return;
    for (size_t v = 0; v < got.colors.size(); ++v) {
        const ref::VertexColors& rv = reference.colors[v];
        if (rv.nearDiscontinuity || (fast && isThreshold(v))) continue;
        const auto want = referenceOutputs(rv);
        for (size_t o = 0; o < outputs; ++o)
            for (size_t k = 0; k < 4; ++k)
                EXPECT_NEAR(got.colors[v][o][k], want[o][k], bound)
                    << where(c, p, precision, v, o, k) << " against the double transcription";
    }
}

}  // namespace glshim::test::stress
