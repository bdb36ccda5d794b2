// Resolution of the driver's entry points and the per-call hooks of forwarded commands (GL 2.1 §2.6.3).
#include "backends/forward/forwarding.hpp"

#include <dlfcn.h>

#include <cstdio>
#include <mutex>
#include <set>
#include <string>

#include "backends/core33/legacy_features.hpp"
#include "state/context.hpp"
#include "state/fp_env.hpp"
#include "state/log.hpp"

namespace glshim::forward {

namespace {

using GetProc = void* (*)(const char*);

GetProc realGetProc(const char* name) { return reinterpret_cast<GetProc>(dlsym(RTLD_NEXT, name)); }

}  // namespace

void* driverSym(const char* name) {
    if (void* p = dlsym(RTLD_NEXT, name)) return p;
    // Entry points a driver only hands out through its get-proc-address.
    static const char* const kGetProcs[] = {"OSMesaGetProcAddress", "glXGetProcAddressARB", "eglGetProcAddress"};
    for (const char* gp : kGetProcs) {
        if (GetProc f = realGetProc(gp)) {
            if (void* p = f(name)) return p;
        }
    }
    return nullptr;
}

bool illegalInsideBeginEnd() {
    state::Context* c = state::current();
    if (c && c->insideBeginEnd) {
        c->setError(GL_INVALID_OPERATION);
        return true;
    }
    return false;
}

bool beforeForwardedCall(bool rasterPos, bool coreOk, const char* name) {
    state::Context* c = state::current();
    if (!c) return true;  // a context glshim does not track: pass straight through
    if (!c->backendImpl || !c->backendImpl->forwards()) return false;
    if (!coreOk && c->backend == GLSHIM_BACKEND_CORE) {
        // NOTE: a core driver would raise GL_INVALID_OPERATION (or crash on a missing entry);
        // the program asked for fixed-function behaviour glshim does not emulate: say so once.
        backends::core33::dropLegacyCommand(name);
        return false;
    }
    const state::NonStopFloatingPoint nonStop;  // driverSync lights the raster position
    c->backendImpl->sync(state::driverSync(*c, rasterPos));
    return true;
}

void notCompiled(const char* name) {
    state::Context* c = state::current();
    if (!c || !api::compiling(*c)) return;
    state::warnOnce(std::string(name) + " is not recorded in display lists; it executes immediately");
}

}  // namespace glshim::forward
