// Reaching the driver below glshim: symbol resolution (dlsym RTLD_NEXT, then the driver's
// get-proc-address) and the hooks every forwarded entry point runs (GL 2.1 §2.6.3, §5.4).
#pragma once

#include <GL/gl.h>
#include <GL/glext.h>

#include <atomic>

#include "api/common.hpp"
#include "api/lists.hpp"

namespace glshim::forward {

// The driver's definition of a GL (or window-system) function, or nullptr.
void* driverSym(const char* name);

// A driver entry point, resolved on first use and cached once found.
template <typename F>
class Proc {
public:
    explicit Proc(const char* name) : name_(name) {}
    F get() {
        F f = fn_.load(std::memory_order_acquire);
        if (!f) {
            f = reinterpret_cast<F>(driverSym(name_));
            if (f) fn_.store(f, std::memory_order_release);
        }
        return f;
    }

private:
    const char* name_;
    std::atomic<F> fn_{nullptr};
};

// Records GL_INVALID_OPERATION and returns true when a glBegin is open in the current context.
bool illegalInsideBeginEnd();

// Brings the driver's transform state up to date before the forwarded call `name`; returns false
// when the call must not reach a driver: the current glshim context has no backend over a driver,
// or its backend is core and the command does not exist in the core profile (!coreOk: dropped
// with one warning per feature).
bool beforeForwardedCall(bool rasterPos, bool coreOk, const char* name);

// Warns once that `name` executes immediately even while a display list is compiled.
void notCompiled(const char* name);

}  // namespace glshim::forward
