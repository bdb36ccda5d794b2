// Reaching the driver below glshim: the hook every generated GL forwarder runs before it calls the
// driver (GL 2.1 §2.6.3 errors between Begin and End, §5.4 display lists, context adoption).
#pragma once

#include <GL/gl.h>
#include <GL/glext.h>

#include <array>
#include <limits>

#include "api/common.hpp"
#include "api/lists.hpp"
#include "backends/forward/proc.hpp"

namespace glshim::api {

// What a generated forwarder tells beforeCall about its command.
enum CallFlags : unsigned {
    kInsideBeginEnd = 1u << 0,  // legal between glBegin and glEnd
    kRasterPos = 1u << 1,       // glRasterPos: lit at its own position when lighting is on; kept by glshim's lists
    kCoreProfile = 1u << 2,     // declared by glcorearb.h: exists in the core profile
    kNotCompiled = 1u << 3,     // never held by a display list: executes at once (GL 4.6 compat §21.4.1)
};

// Decides whether the forwarded command `name` reaches the driver now. True: call the driver (a
// context glshim does not serve is current, or none at all, or glshim's context forwards and the
// driver's state glshim owns is in step, or the driver compiles the command into the display list
// being compiled). False: the command is an error between glBegin and glEnd, or the context's
// backend has no driver, or the core backend drops a command the core profile lacks (one warning
// per feature).
bool beforeCall(unsigned flags, const char* name);

// As beforeCall for a glRasterPos of the object coordinates `position` (x, y, z, w; nullptr where
// the program gave none): the driver, its lighting off, receives as its current colors those the
// position is lit to when lighting is on (GL 2.1 §2.13), and then transforms and clips it itself.
bool beforeRasterPos(unsigned flags, const char* name, const float* position);

// A glRasterPos coordinate as the lighting takes it: a double beyond the float range saturates
// (its conversion would be undefined), NaN stays NaN.
inline float rasterCoordinate(double v) {
    constexpr double kMax = std::numeric_limits<float>::max();
    return v > kMax ? std::numeric_limits<float>::infinity() : v < -kMax ? -std::numeric_limits<float>::infinity()
                                                                         : static_cast<float>(v);
}

// True when glshim keeps the display list being compiled itself (no driver lists below it) and
// records forwarded commands as calls of their entry points.
bool compilesInGlshim(Context& c);

// Warns once that `name` executes immediately even while glshim compiles a display list.
void notCompiled(const char* name);

// Every forwarder glshim generates, by name (gl, glx, egl, osmesa), for get-proc-address.
extern const forward::ForwarderEntry kGlForwarders[];
extern const std::size_t kGlForwarderCount;
extern const forward::ForwarderEntry kGlxForwarders[];
extern const std::size_t kGlxForwarderCount;
extern const forward::ForwarderEntry kEglForwarders[];
extern const std::size_t kEglForwarderCount;
extern const forward::ForwarderEntry kOsmesaForwarders[];
extern const std::size_t kOsmesaForwarderCount;

}  // namespace glshim::api

// Where glshim keeps the list being compiled (compilesInGlshim), records `call` (re-issuing this
// entry point with by-value arguments) and returns under GL_COMPILE.
#define GLSHIM_COMPILE_FORWARDED(call) GLSHIM_COMPILE_IF(::glshim::api::compilesInGlshim(*rc_), call)
// As GLSHIM_COMPILE_FORWARDED for a v-form: copies `count` (≤ N) elements of `ptr` now; `call` uses P_.
#define GLSHIM_COMPILE_FORWARDED_V(T, N, count, ptr, call) \
    GLSHIM_COMPILE_V_IF(::glshim::api::compilesInGlshim(*rc_), T, N, count, ptr, call)

// A forwarded command legal between glBegin and glEnd, while a list is compiled: glshim records it
// itself where it keeps the list, or where a glBegin of the list is open (the driver could not
// keep it among glshim's vertices); it returns under GL_COMPILE.
#define GLSHIM_COMPILE_INSIDE_BEGIN_END(call) \
    GLSHIM_COMPILE_IF(rc_->lists.block || ::glshim::api::compilesInGlshim(*rc_), call)
#define GLSHIM_COMPILE_INSIDE_BEGIN_END_V(T, N, count, ptr, call) \
    GLSHIM_COMPILE_V_IF(rc_->lists.block || ::glshim::api::compilesInGlshim(*rc_), T, N, count, ptr, call)
