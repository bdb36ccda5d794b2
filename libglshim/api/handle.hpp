// The opaque GlshimContext of the public API and the registry of contexts made for driver contexts.
#pragma once

#include <functional>
#include <memory>
#include <string>

#include "glshim/glshim.h"
#include "api/context.hpp"

struct GlshimContext {
    explicit GlshimContext(GlshimBackend b) : impl(b) {}
    ~GlshimContext() {
        if (onDestroy) onDestroy();
    }
    glshim::api::Context impl;
    std::function<void()> onDestroy;      // releases what the context owns outside glshim (a driver context)
    std::function<bool()> onMakeCurrent;  // makes that driver context current too; false if the driver refuses
    std::function<void()> onRelease;      // leaves the calling thread without that driver context
    std::string origin;  // what the context is and how glshim reached it (GLSHIM_LOG=info, GLSHIM_STATS)
    const void* driverContext = nullptr;  // the program's driver context it serves (contextForDriver)
    // The thread it is current on (at most one: api::makeCurrentHandle), and a destruction
    // waiting for it to let go (api::destroyHandle); both guarded by the context registry's mutex.
    int currentThreads = 0;
    bool destroyRequested = false;
};

namespace glshim::api {

// Makes handle current on this thread (nullptr: none), and with bindDriver the driver context
// glshim made for it (onMakeCurrent; a release or a switch to a context without one unbinds the
// previous one's, onRelease). bindDriver is false when the program's own make-current already
// set the driver's binding. False, and nothing changed, if handle is current on another thread
// (EGL 1.4 §3.7.3: EGL_BAD_ACCESS) or the driver refuses its context. A thread that ends
// releases its context.
bool makeCurrentHandle(GlshimContext* handle, bool bindDriver);
GlshimContext* currentHandle();
// Destroys handle: now if it is current nowhere (the calling thread releases it first), else
// when the last thread it is current on releases it (EGL 1.4 §3.7.1 defers the same way).
void destroyHandle(GlshimContext* handle);

// glshim's state for a driver context (GLX, EGL, OSMesa), created on first use (the driver
// context current) with the backend requestDriverBackend named, else by its profile and
// GLSHIM_BACKEND (backends/selection.hpp). nullptr for a nullptr key, and for a context glshim does
// not serve (*foreign is then true: every call on it goes to the driver as issued).
// `platform` and `via` say how glshim reached it (GLSHIM_LOG=info, GLSHIM_STATS).
GlshimContext* contextForDriver(const void* driverContext, const char* platform, const char* via, bool* foreign);
// Remembers the backend glshim chose when it created driverContext (interposed OSMesa creation).
void requestDriverBackend(const void* driverContext, GlshimBackend backend);
// The program destroys driverContext: glshim forgets it for new binds at once. Its state goes
// with destroyHandle, so after the last release if it is current on another thread.
// destroyDriver, if given, is the driver's own destruction, for a driver that does not itself
// wait for other threads to release the context (OSMesa; EGL and GLX do, EGL 1.4 §3.7.1, GLX 1.4
// §3.3.7): it runs when glshim's state goes, now or at that release.
void destroyContextForDriver(const void* driverContext, void (*destroyDriver)(void*) = nullptr);

// A new context with the given backend (null, capture, forward, core); nullptr if unavailable.
GlshimContext* newContext(GlshimBackend backend);

// Every live context, for GLSHIM_STATS at exit.
void registerContext(GlshimContext* handle);
void unregisterContext(GlshimContext* handle);

}  // namespace glshim::api
