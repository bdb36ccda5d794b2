// Context handles: thread-local current context, per-driver-context state, GLSHIM_STATS at exit.
#include "api/handle.hpp"

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <map>
#include <mutex>
#include <new>
#include <optional>
#include <set>

#include "backends/capture.hpp"
#include "backends/core33/core_backend.hpp"
#include "backends/selection.hpp"
#include "backends/forward/forward_backend.hpp"
#include "support/log.hpp"

namespace glshim::api {

namespace {

// The calling thread's current context; released when the thread ends, so a context current on
// a thread that exits without releasing it can still be destroyed.
struct CurrentSlot {
    GlshimContext* handle = nullptr;
    ~CurrentSlot();
};
thread_local CurrentSlot tCurrent;

struct Registry {
    std::mutex mutex;
    std::set<GlshimContext*> live;
    std::map<const void*, GlshimContext*> byDriver;
    std::map<const void*, GlshimBackend> requested;  // backends chosen when glshim created the driver context
    std::set<const void*> foreign;  // driver contexts glshim passes through
};

Registry& registry() {
    static Registry* r = new Registry;  // never destroyed: used from atexit and late destructors
    return *r;
}

bool statsEnabled() {
    const char* v = std::getenv("GLSHIM_STATS");
    return v && *v && std::strcmp(v, "0") != 0;
}

const char* backendName(GlshimBackend b) {
    switch (b) {
        case GLSHIM_BACKEND_FORWARD: return "forward";
        case GLSHIM_BACKEND_CORE: return "core";
        case GLSHIM_BACKEND_CAPTURE: return "capture";
        default: return "null";
    }
}

void printStats(const GlshimContext* h) {
    const geometry::Stats& s = h->impl.pipeline.stats;
    std::fprintf(stderr,
                 "glshim stats: context %p backend %s vertices_lit %llu batches %llu vertices_submitted %llu "
                 "primitives %llu draws %llu kernel_keys %zu lighting_ms %.3f%s%s\n",
                 static_cast<const void*>(h), backendName(h->impl.backend),
                 static_cast<unsigned long long>(s.verticesLit), static_cast<unsigned long long>(s.lightingBatches),
                 static_cast<unsigned long long>(s.verticesSubmitted), static_cast<unsigned long long>(s.primitives),
                 static_cast<unsigned long long>(s.draws), s.kernelKeys.size(), s.lightingSeconds * 1e3,
                 h->origin.empty() ? "" : " origin ", h->origin.c_str());
}

void printAllStats() {
    Registry& r = registry();
    std::lock_guard<std::mutex> lock(r.mutex);
    for (const GlshimContext* h : r.live) printStats(h);
}

void finishDestroy(GlshimContext* handle) {
    unregisterContext(handle);
    delete handle;
}

// Takes the calling thread's hold on handle: false if another thread has it current.
bool hold(GlshimContext* handle) {
    std::lock_guard<std::mutex> lock(registry().mutex);
    if (handle->currentThreads > 0) return false;
    ++handle->currentThreads;
    return true;
}

// Drops a hold; deletes handle if it was the last and its destruction was requested meanwhile.
void drop(GlshimContext* handle) {
    bool dead = false;
    {
        std::lock_guard<std::mutex> lock(registry().mutex);
        dead = --handle->currentThreads == 0 && handle->destroyRequested;
    }
    if (dead) finishDestroy(handle);
}

// Makes handle the slot's context (api::makeCurrentHandle).
bool switchCurrent(CurrentSlot& slot, GlshimContext* handle, bool bindDriver) {
    GlshimContext* old = slot.handle;
    if (old == handle) return !(bindDriver && handle && handle->onMakeCurrent) || handle->onMakeCurrent();
    if (handle && !hold(handle)) return false;
    if (bindDriver) {
        if (handle && handle->onMakeCurrent) {
            if (!handle->onMakeCurrent()) {
                // NOTE: a driver that refuses may have let go of the previous context: bind it again.
                if (old && old->onMakeCurrent) old->onMakeCurrent();
                drop(handle);
                return false;
            }
        } else if (old && old->onRelease) {
            // While the hold on old keeps its driver context alive.
            old->onRelease();
        }
    }
    slot.handle = handle;
    setCurrent(handle ? &handle->impl : nullptr);
    if (old) drop(old);
    return true;
}

CurrentSlot::~CurrentSlot() { switchCurrent(*this, nullptr, true); }

}  // namespace

bool makeCurrentHandle(GlshimContext* handle, bool bindDriver) {
    if (!switchCurrent(tCurrent, handle, bindDriver)) return false;
    Context* c = handle ? &handle->impl : nullptr;
    if (c && !c->driverLimitsRead && c->backend == GLSHIM_BACKEND_FORWARD && c->backendImpl) {
        // The stack depths a program sees are the driver's (Table 6.50 limits).
        c->driverLimitsRead = true;
        auto limit = [&](GLenum pname) {
            GLint v = 0;
            return c->driver()->getIntegerv(pname, &v) ? v : 0;
        };
        c->adoptDriverLimits(limit(GL_MAX_MODELVIEW_STACK_DEPTH), limit(GL_MAX_PROJECTION_STACK_DEPTH),
                             limit(GL_MAX_TEXTURE_STACK_DEPTH), limit(GL_MAX_ATTRIB_STACK_DEPTH),
                             limit(GL_MAX_CLIENT_ATTRIB_STACK_DEPTH));
    }
    return true;
}

GlshimContext* currentHandle() { return tCurrent.handle; }

void destroyHandle(GlshimContext* handle) {
    if (!handle) return;
    if (tCurrent.handle == handle) switchCurrent(tCurrent, nullptr, true);
    {
        std::lock_guard<std::mutex> lock(registry().mutex);
        if (handle->currentThreads > 0) {
            // NOTE: current on another thread, which keeps using it: it goes with the last release.
            handle->destroyRequested = true;
            return;
        }
    }
    finishDestroy(handle);
}

void registerContext(GlshimContext* handle) {
    static const bool stats = [] {
        if (statsEnabled()) std::atexit(printAllStats);
        return true;
    }();
    (void)stats;
    Registry& r = registry();
    std::lock_guard<std::mutex> lock(r.mutex);
    r.live.insert(handle);
}

void unregisterContext(GlshimContext* handle) {
    if (statsEnabled()) printStats(handle);  // one line per context, when it goes away
    Registry& r = registry();
    std::lock_guard<std::mutex> lock(r.mutex);
    r.live.erase(handle);
    for (auto it = r.byDriver.begin(); it != r.byDriver.end();) it = it->second == handle ? r.byDriver.erase(it) : ++it;
}

GlshimContext* newContext(GlshimBackend backend) {
    try {
        auto h = std::make_unique<GlshimContext>(backend);
        switch (backend) {
            case GLSHIM_BACKEND_CAPTURE: h->impl.setBackend(std::make_unique<backends::CaptureBackend>()); break;
            case GLSHIM_BACKEND_FORWARD: h->impl.setBackend(std::make_unique<backends::ForwardBackend>()); break;
            case GLSHIM_BACKEND_CORE: h->impl.setBackend(std::make_unique<backends::CoreBackend>()); break;
            case GLSHIM_BACKEND_NULL: break;
            default: return nullptr;
        }
        registerContext(h.get());
        return h.release();
    } catch (const std::bad_alloc&) {
        return nullptr;  // NOTE: registerContext is the last step that can fail: nothing to undo
    }
}

GlshimContext* contextForDriver(const void* driverContext, const char* platform, const char* via, bool* foreign) {
    *foreign = false;
    if (!driverContext) return nullptr;
    // NOTE: made current again on the thread that has it, maybe after the program destroyed it
    // (which waits for this thread's release): the same state, not a second one.
    if (tCurrent.handle && tCurrent.handle->driverContext == driverContext) return tCurrent.handle;
    Registry& r = registry();
    std::optional<GlshimBackend> requested;
    {
        std::lock_guard<std::mutex> lock(r.mutex);
        const auto it = r.byDriver.find(driverContext);
        if (it != r.byDriver.end()) return it->second;
        if (r.foreign.count(driverContext)) {
            *foreign = true;
            return nullptr;
        }
        const auto req = r.requested.find(driverContext);
        if (req != r.requested.end()) requested = req->second;
    }
    // NOTE: called right after the driver made driverContext current, so its profile can be asked.
    const backends::DriverContextChoice choice = backends::chooseForCurrentDriverContext(requested);
    char origin[512];
    std::snprintf(origin, sizeof origin, "%s context %p (%s), reached through %s", platform, driverContext,
                  choice.description.c_str(), via);
    support::logInfo(origin);
    if (!choice.backend) {
        std::lock_guard<std::mutex> lock(r.mutex);
        r.foreign.insert(driverContext);
        *foreign = true;
        return nullptr;
    }
    GlshimContext* h = newContext(*choice.backend);
    try {
        if (!h) throw std::bad_alloc();
        h->origin = origin;
        h->driverContext = driverContext;
        std::lock_guard<std::mutex> lock(r.mutex);
        r.byDriver[driverContext] = h;
        return h;
    } catch (const std::bad_alloc&) {
        // No memory for glshim's state: the driver gets this bind's calls as issued (and the next
        // make-current tries again).
        destroyHandle(h);
        *foreign = true;
        return nullptr;
    }
}

void requestDriverBackend(const void* driverContext, GlshimBackend backend) {
    if (!driverContext) return;
    Registry& r = registry();
    std::lock_guard<std::mutex> lock(r.mutex);
    r.requested[driverContext] = backend;
}

void destroyContextForDriver(const void* driverContext, void (*destroyDriver)(void*)) {
    void* const driver = const_cast<void*>(driverContext);
    GlshimContext* h = nullptr;
    {
        Registry& r = registry();
        std::lock_guard<std::mutex> lock(r.mutex);
        r.requested.erase(driverContext);
        r.foreign.erase(driverContext);
        const auto it = r.byDriver.find(driverContext);
        if (it != r.byDriver.end()) {
            h = it->second;
            r.byDriver.erase(it);  // the driver may reuse the address for its next context once destroyed
            // NOTE: a driver context (OSMesa) is not destroyed under a thread that has it current:
            // it goes with glshim's state for it, after that thread's release.
            if (destroyDriver) h->onDestroy = [destroyDriver, driver] { destroyDriver(driver); };
        }
    }
    if (h) {
        destroyHandle(h);
    } else if (destroyDriver) {
        destroyDriver(driver);
    }
}

}  // namespace glshim::api
