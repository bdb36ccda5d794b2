// Shared helpers of the GL entry points: context access, Begin/End checks, value conversions (GL 2.1 §2.5, Table 2.9).
#pragma once

#include <GL/gl.h>
#include <GL/glext.h>

#include <cmath>
#include <cstdint>
#include <limits>
#include <new>
#include <stdexcept>

#include "backends/forward/proc.hpp"
#include "api/context.hpp"
#include "support/fp_env.hpp"

#define GLSHIM_EXPORT extern "C" __attribute__((visibility("default")))

namespace glshim::api {
// Called when a GL entry point runs on a thread where glshim has no context current: adopts the
// driver context current on the thread, if any (then api::current() returns its glshim
// state). True when the call must go to the driver untouched: the thread's current driver
// context is one glshim does not serve (OpenGL ES, a core profile the program created).
// False with nothing current at all: the call does nothing, as GL says (one warning). api/interpose.cpp.
bool resolveNoContext(const char* entryPoint);
}  // namespace glshim::api

namespace glshim::api {
// The driver draws the vertices of passed-through blocks it still holds, as it would at the state
// change the command running now is (Context::driverVerticesPending). api/immediate.cpp.
void flushDriverVertices(Context& c);
}  // namespace glshim::api

// The first statement of every GL entry point glshim owns: on a thread without a glshim context,
// adopt the driver's current context, or hand the call to the driver as issued when that context
// is one glshim does not serve. A state command also lets the driver draw the vertices glshim
// passed it (GLSHIM_ENTRY); vertices and current values do not (GLSHIM_ENTRY_ATTRIB), as a driver
// keeps buffering across them.
#define GLSHIM_ENTRY_IMPL(stateCommand, name, ...)                                                  \
    do {                                                                                            \
        if (::glshim::api::Context* ec_ = ::glshim::api::current(); __builtin_expect(ec_ != nullptr, 1)) { \
            ++ec_->stateEpoch;                                                                      \
            if (stateCommand && __builtin_expect(ec_->driverVerticesPending, 0))                    \
                ::glshim::api::flushDriverVertices(*ec_);                                           \
        } else if (::glshim::api::resolveNoContext(#name)) {                                        \
            static constinit ::glshim::forward::Proc<decltype(&::name)> driver_(#name);             \
            if (auto* f_ = driver_.get()) return f_(__VA_ARGS__);                                   \
            return decltype(::name(__VA_ARGS__))();                                                 \
        }                                                                                           \
    } while (0)
#define GLSHIM_ENTRY(name, ...) GLSHIM_ENTRY_IMPL(true, name, __VA_ARGS__)
#define GLSHIM_ENTRY_ATTRIB(name, ...) GLSHIM_ENTRY_IMPL(false, name, __VA_ARGS__)

namespace glshim::api {


namespace state = glshim::state;
namespace support = glshim::support;

// The current context, or nullptr when there is none (the call is then ignored).
inline Context* ctx() { return api::current(); }

// The current context for a command that is illegal between Begin and End (GL 2.1 §2.6.3): nullptr
// (after recording GL_INVALID_OPERATION) when inside, or when there is no context.
inline Context* ctxOutsideBeginEnd() {
    Context* c = api::current();
    if (c && c->insideBeginEnd) {
        c->setError(GL_INVALID_OPERATION);
        return nullptr;
    }
    return c;
}

// Runs `body`; running out of memory inside it is GL_OUT_OF_MEMORY raised into c, never an
// exception through the C ABI (which would abort the program). False when it ran out.
template <typename F>
bool withoutThrowing(Context& c, F&& body) noexcept {
    try {
        body();
        return true;
    } catch (const std::bad_alloc&) {
    } catch (const std::length_error&) {
    }
    c.setError(GL_OUT_OF_MEMORY);
    return false;
}

// Signed integer → float, Table 2.9: (2c + 1) / (2^b − 1).
inline float signedToFloat(GLint c) { return static_cast<float>((2.0 * c + 1.0) / 4294967295.0); }
inline float signedToFloat(GLshort c) { return static_cast<float>((2.0 * c + 1.0) / 65535.0); }
inline float signedToFloat(GLbyte c) { return static_cast<float>((2.0 * c + 1.0) / 255.0); }
inline float unsignedToFloat(GLuint c) { return static_cast<float>(c / 4294967295.0); }
inline float unsignedToFloat(GLushort c) { return static_cast<float>(c / 65535.0); }
inline float unsignedToFloat(GLubyte c) { return static_cast<float>(c / 255.0); }

inline GLint clampToInt(double v) {
    if (std::isnan(v)) return 0;
    if (v >= 2147483647.0) return std::numeric_limits<GLint>::max();
    if (v <= -2147483648.0) return std::numeric_limits<GLint>::min();
    return static_cast<GLint>(v);
}

// Color (and normal, depth range) → integer, GL 2.1 §6.1.2: c = ((2^32 − 1) f − 1) / 2, rounded
// half up.
inline GLint colorToInt(float f) { return clampToInt(std::floor((4294967295.0 * f - 1.0) / 2.0 + 0.5)); }

// Other float state → integer: nearest, half up (GL 2.1 §6.1.2), clamped.
inline GLint roundToInt(double f) { return clampToInt(std::floor(f + 0.5)); }

// Specifies a vertex with the current values (between Begin and End); immediate.cpp.
void submitVertex(Context& c, const glm::vec4& position);

// Sets the current color, and the tracked material properties with it (GL 2.1 §2.14.3);
// current.cpp.
void setCurrentColor(Context& c, const glm::vec4& color);

// Copies the current color into the tracked material properties (GL 2.1 §2.14.3); material.cpp.
void applyColorMaterial(Context& c);

}  // namespace glshim::api
