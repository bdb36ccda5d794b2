// Resolution of the driver's entry points for glshim's forwarders and proxies (the next library, the
// vendor libraries, their get-proc-address).
#include "backends/forward/proc.hpp"

#include <dlfcn.h>

#include <cstdio>
#include <cstring>
#include <mutex>
#include <set>
#include <string>

#include "backends/forward/driver_libraries.hpp"

namespace glshim::forward {

namespace {

using GetProc = void* (*)(const char*);

// A symbol of glshim's own (glshim's handle may answer where the program dlopened glshim as a GL
// library): never the driver's.
bool isOwn(void* p) {
    Dl_info info{};
    static const void* selfBase = [] {
        Dl_info self{};
        return dladdr(reinterpret_cast<void*>(&isOwn), &self) ? self.dli_fbase : nullptr;
    }();
    return p && dladdr(p, &info) && info.dli_fbase == selfBase;
}

}  // namespace

void* driverSym(const char* name) {
    if (void* p = dlsym(RTLD_NEXT, name); p && !isOwn(p)) return p;
    if (void* p = librarySymbol(name)) return p;
    // Entry points a driver only hands out through its get-proc-address.
    static const char* const kGetProcs[] = {"OSMesaGetProcAddress", "glXGetProcAddressARB", "eglGetProcAddress"};
    const bool windowSystem = std::strncmp(name, "glX", 3) == 0 || std::strncmp(name, "egl", 3) == 0 ||
                              std::strncmp(name, "OSMesa", 6) == 0;
    for (const char* gp : kGetProcs) {
        // A GL name from the get-proc-address of the current platform's library first.
        void* f = dlsym(RTLD_NEXT, gp);
        if (!f || isOwn(f)) f = loadedSymbol(gp);
        if (!f) continue;
        if (windowSystem && std::strncmp(name, gp, 3) != 0) continue;
        if (void* p = reinterpret_cast<GetProc>(f)(name); p && !isOwn(p)) return p;
    }
    return nullptr;
}

void missingDriverFunction(const char* name, const char* library) {
    // One line per name (the library itself, when missing, was named by systemLibrary already).
    static std::mutex m;
    static std::set<std::string> seen;
    std::lock_guard<std::mutex> lock(m);
    if (!seen.insert(name).second) return;
    std::fprintf(stderr, "glshim: error: %s is not provided by %s (or %s is missing): the call does nothing\n", name,
                 library, library);
}

}  // namespace glshim::forward
