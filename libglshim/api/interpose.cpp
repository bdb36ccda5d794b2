// Every way a program reaches GL goes through glshim: the window-system make-current and destroy
// calls (per-driver-context glshim state), get-proc-address, dlopen of the GL libraries, and the
// adoption of a driver context made current where glshim did not see it (drop-in use).
#include <GL/gl.h>
#include <dlfcn.h>

#include <atomic>
#include <cstdio>
#include <cstring>
#include <string>
#include <string_view>
#include <unordered_map>
#include <vector>

#include "api/common.hpp"
#include "backends/selection.hpp"
#include "backends/forward/driver_libraries.hpp"
#include "api/forwarding.hpp"
#include "api/handle.hpp"
#include "support/log.hpp"

namespace {

using glshim::forward::Library;
using glshim::forward::Platform;
using glshim::forward::Proc;
using VoidFn = void (*)();

// glshim's own handle, as a dlopen of its file gives it.
void* selfHandle() {
    static void* self = glshim::forward::realDlopen(glshim::forward::selfPath(), RTLD_LAZY | RTLD_NOLOAD);
    return self;
}

// The forwarders glshim generated, by name: an export that is still one is not glshim's own.
const std::unordered_map<std::string_view, void*>& forwarders() {
    static const auto* table = [] {
        auto* m = new std::unordered_map<std::string_view, void*>;
        using namespace glshim::api;
        const std::pair<const glshim::forward::ForwarderEntry*, std::size_t> all[] = {{kGlForwarders, kGlForwarderCount},
                                                                     {kGlxForwarders, kGlxForwarderCount},
                                                                     {kEglForwarders, kEglForwarderCount},
                                                                     {kOsmesaForwarders, kOsmesaForwarderCount}};
        for (const auto& [entries, n] : all)
            for (std::size_t i = 0; i < n; ++i) m->emplace(entries[i].name, entries[i].fn);
        return m;
    }();
    return *table;
}

bool glName(const char* name) {
    return std::strncmp(name, "gl", 2) == 0 || std::strncmp(name, "egl", 3) == 0 || std::strncmp(name, "OSMesa", 6) == 0;
}

// What get-proc-address answers for `name`: glshim's function when glshim defines it, its
// forwarder when the driver has the function (`driverHas`), else nullptr (the driver's answer).
void* ownSym(const char* name, bool driverHas) {
    if (!name || !glName(name) || !selfHandle()) return nullptr;
    void* own = dlsym(selfHandle(), name);
    if (!own) return nullptr;
    const auto& fw = forwarders();
    const auto it = fw.find(name);
    const bool forwarder = it != fw.end() && it->second == own;
    return !forwarder || driverHas ? own : nullptr;
}

const char* platformName(Platform p) {
    switch (p) {
        case Platform::OSMesa: return "OSMesa";
        case Platform::GLX: return "GLX";
        case Platform::EGL: return "EGL";
        default: return "no";
    }
}

// After the driver made `driverCtx` current (or released with nullptr), do the same for glshim.
void afterMakeCurrent(const void* driverCtx, Platform platform, const char* via) {
    bool foreign = false;
    // The platform first: the questions contextForDriver asks the driver resolve GL names by it.
    glshim::forward::setCurrentPlatform(driverCtx ? platform : Platform::None);
    GlshimContext* h = glshim::api::contextForDriver(driverCtx, platformName(platform), via, &foreign);
    glshim::api::setForeignCurrent(foreign);
    if (!glshim::api::makeCurrentHandle(h, false)) {
        // NOTE: the driver let a context current on another thread be made current here too
        // (OSMesa does not check; EGL and GLX refuse): glshim's state for it stays with the other
        // thread, and this thread's calls reach the driver as issued.
        glshim::support::warnOnce(std::string(via) +
                                ": the context is current on another thread; glshim leaves it to the driver on this one");
        glshim::api::makeCurrentHandle(nullptr, false);
        glshim::api::setForeignCurrent(true);
        return;
    }
    if (h && h->impl.viewport.viewport == std::array<int, 4>{0, 0, 0, 0}) {
        // The viewport starts as the drawable's size on first make-current (GL 2.1 §2.11.1): ask
        // the driver.
        static constinit Proc<void (*)(GLenum, GLint*)> getIntegerv("glGetIntegerv");
        if (auto* f = getIntegerv.get()) {
            GLint vp[4] = {0, 0, 0, 0};
            f(GL_VIEWPORT, vp);
            h->impl.viewport.viewport = {vp[0], vp[1], vp[2], vp[3]};
        }
    }
}

// The driver context current on this thread, and its window system, from the libraries in the
// process (none is loaded for the question).
const void* driverCurrentContext(Platform* platform) {
    using GetCurrent = void* (*)();
    struct Probe {
        const char* name;
        Platform platform;
    };
    static const Probe kProbes[] = {
        {"OSMesaGetCurrentContext", Platform::OSMesa}, {"glXGetCurrentContext", Platform::GLX},
        {"eglGetCurrentContext", Platform::EGL}};
    for (const Probe& p : kProbes) {
        void* f = dlsym(RTLD_NEXT, p.name);
        if (!f) f = glshim::forward::loadedSymbol(p.name);
        if (!f) continue;
        if (void* ctx = reinterpret_cast<GetCurrent>(f)()) {
            *platform = p.platform;
            return ctx;
        }
    }
    return nullptr;
}

// OSMesa attribute names (GL/osmesa.h).
constexpr int kOsmesaFormat = 0x22, kOsmesaDepthBits = 0x30, kOsmesaStencilBits = 0x31, kOsmesaAccumBits = 0x32,
              kOsmesaProfile = 0x33, kOsmesaCoreProfile = 0x34, kOsmesaMajor = 0x36, kOsmesaMinor = 0x37;

using OSMesaCreateAttribs = void* (*)(const int*, void*);

OSMesaCreateAttribs realCreateAttribs() {
    static constinit Proc<OSMesaCreateAttribs> real("OSMesaCreateContextAttribs");
    return real.get();
}

// With GLSHIM_BACKEND=core an OSMesa context is created as a 3.3 (or the requested later) core
// profile context, and the core backend draws into it; nullptr if the driver refuses.
void* createCoreInstead(const std::vector<int>& pairs, void* sharelist) {
    OSMesaCreateAttribs create = realCreateAttribs();
    if (!create) return nullptr;
    std::vector<int> a;
    int major = 3, minor = 3;
    for (std::size_t i = 0; i + 1 < pairs.size(); i += 2) {
        const int name = pairs[i], value = pairs[i + 1];
        if (name == kOsmesaMajor) major = value;
        else if (name == kOsmesaMinor) minor = value;
        else if (name == kOsmesaProfile || name == kOsmesaAccumBits) continue;  // no accumulation buffer in core
        else a.insert(a.end(), {name, value});
    }
    if (major < 3 || (major == 3 && minor < 3)) {
        major = 3;
        minor = 3;
    }
    a.insert(a.end(), {kOsmesaProfile, kOsmesaCoreProfile, kOsmesaMajor, major, kOsmesaMinor, minor, 0});
    void* ctx = create(a.data(), sharelist);
    if (ctx) {
        glshim::api::requestDriverBackend(ctx, GLSHIM_BACKEND_CORE);
    } else {
        glshim::support::warnOnce("GLSHIM_BACKEND=core: OSMesa could not create a core-profile context; "
                                "creating the requested context with the forward backend");
    }
    return ctx;
}

bool coreRequested() { return glshim::backends::backendFromEnvironment() == GLSHIM_BACKEND_CORE; }

// The driver's get-proc-address answer for `name`.
template <typename Gpa, typename Name>
VoidFn driverProc(Proc<Gpa>& real, Name name) {
    auto* f = real.get();
    return f ? f(name) : nullptr;
}

}  // namespace

namespace glshim::api {

bool resolveNoContext(const char* entryPoint) {
    if (api::foreignCurrent()) return true;
    Platform platform = Platform::None;
    const void* drv = driverCurrentContext(&platform);
    if (!drv) {
        // One warning for the process: a program that calls GL without a context usually does
        // it again and again.
        static std::atomic<bool> warned{false};
        if (!warned.exchange(true))
            support::warnOnce(std::string(entryPoint) +
                            " was called with no GL context current: ignored, as GL does (and any later such call)");
        return false;
    }
    // NOTE: made current where glshim did not see it (a loader glshim does not interpose):
    // the driver's context is adopted as if glshim had seen its make-current.
    afterMakeCurrent(drv, platform, (std::string("adoption at ") + entryPoint).c_str());
    return api::foreignCurrent();
}

}  // namespace glshim::api

// ---- dlopen -----------------------------------------------------------------------------------

// NOTE: a program (SDL, GLFW, waffle, Qt, libepoxy, glad) that dlopens a GL library gets glshim's
// own handle, whose dlsym finds glshim's definition of every GL, GLX, EGL and OSMesa name (its
// generated forwarders reach the real library, which is loaded and kept); every other file is the
// system's dlopen.
GLSHIM_EXPORT void* dlopen(const char* fileName, int flags) {
    const Library lib = glshim::forward::libraryOfFileName(fileName);
    void* real = glshim::forward::realDlopen(fileName, flags);
    if (lib == Library::Count || !real) return real;
    glshim::forward::noteProgramHandle(lib, real);
    void* self = glshim::forward::realDlopen(glshim::forward::selfPath(), (flags & ~RTLD_NOLOAD) | RTLD_NOLOAD);
    if (!self) return real;
    glshim::support::logDebug(std::string("dlopen(\"") + fileName + "\") answered with glshim's own handle");
    return self;
}

// ---- OSMesa (GL/osmesa.h): OSMesaContext is a pointer ------------------------------------------

GLSHIM_EXPORT void* OSMesaCreateContextAttribs(const int* attribList, void* sharelist) {
    OSMesaCreateAttribs create = realCreateAttribs();
    if (!create) {
        glshim::forward::missingDriverFunction("OSMesaCreateContextAttribs", "libOSMesa.so.8");
        return nullptr;
    }
    std::vector<int> pairs;
    bool askedCore = false;
    for (const int* p = attribList; p && p[0] != 0; p += 2) {
        pairs.insert(pairs.end(), {p[0], p[1]});
        if (p[0] == kOsmesaProfile && p[1] == kOsmesaCoreProfile) askedCore = true;
    }
    if (!askedCore && coreRequested())
        if (void* ctx = createCoreInstead(pairs, sharelist)) return ctx;
    return create(attribList, sharelist);
}

GLSHIM_EXPORT void* OSMesaCreateContextExt(GLenum format, GLint depthBits, GLint stencilBits, GLint accumBits,
                                           void* sharelist) {
    if (coreRequested()) {
        const std::vector<int> pairs = {kOsmesaFormat, static_cast<int>(format), kOsmesaDepthBits, depthBits,
                                        kOsmesaStencilBits, stencilBits};
        if (void* ctx = createCoreInstead(pairs, sharelist)) return ctx;
    }
    static constinit Proc<void* (*)(GLenum, GLint, GLint, GLint, void*)> real("OSMesaCreateContextExt");
    auto* f = real.get();
    if (!f) {
        glshim::forward::missingDriverFunction("OSMesaCreateContextExt", "libOSMesa.so.8");
        return nullptr;
    }
    return f(format, depthBits, stencilBits, accumBits, sharelist);
}

GLSHIM_EXPORT void* OSMesaCreateContext(GLenum format, void* sharelist) {
    if (coreRequested()) {
        // NOTE: Mesa's OSMesaCreateContext is OSMesaCreateContextExt(format, 24, 8, 0, sharelist).
        const std::vector<int> pairs = {kOsmesaFormat, static_cast<int>(format), kOsmesaDepthBits, 24,
                                        kOsmesaStencilBits, 8};
        if (void* ctx = createCoreInstead(pairs, sharelist)) return ctx;
    }
    static constinit Proc<void* (*)(GLenum, void*)> real("OSMesaCreateContext");
    auto* f = real.get();
    if (!f) {
        glshim::forward::missingDriverFunction("OSMesaCreateContext", "libOSMesa.so.8");
        return nullptr;
    }
    return f(format, sharelist);
}

GLSHIM_EXPORT GLboolean OSMesaMakeCurrent(void* ctx, void* buffer, GLenum type, GLsizei width, GLsizei height) {
    static constinit Proc<GLboolean (*)(void*, void*, GLenum, GLsizei, GLsizei)> real("OSMesaMakeCurrent");
    auto* f = real.get();
    if (!f) {
        glshim::forward::missingDriverFunction("OSMesaMakeCurrent", "libOSMesa.so.8");
        return GL_FALSE;
    }
    const GLboolean ok = f(ctx, buffer, type, width, height);
    if (ok) afterMakeCurrent(ctx, Platform::OSMesa, "OSMesaMakeCurrent");
    return ok;
}

GLSHIM_EXPORT void OSMesaDestroyContext(void* ctx) {
    static constinit Proc<void (*)(void*)> real("OSMesaDestroyContext");
    // NOTE: OSMesa would free a context another thread is drawing with: glshim defers that
    // destruction to the thread's release, as EGL and GLX drivers do themselves.
    glshim::api::destroyContextForDriver(ctx, real.get());
}

GLSHIM_EXPORT VoidFn OSMesaGetProcAddress(const char* name) {
    static constinit Proc<VoidFn (*)(const char*)> real("OSMesaGetProcAddress");
    const VoidFn driver = driverProc(real, name);
    if (void* own = ownSym(name, driver != nullptr)) return reinterpret_cast<VoidFn>(own);
    return driver;
}

// ---- GLX (GL/glx.h): Display* and GLXContext are pointers, GLXDrawable an XID, Bool an int -----

GLSHIM_EXPORT int glXMakeCurrent(void* dpy, unsigned long drawable, void* ctx) {
    static constinit Proc<int (*)(void*, unsigned long, void*)> real("glXMakeCurrent");
    auto* f = real.get();
    if (!f) {
        glshim::forward::missingDriverFunction("glXMakeCurrent", "libGL.so.1");
        return 0;
    }
    const int ok = f(dpy, drawable, ctx);
    if (ok) afterMakeCurrent(ctx, Platform::GLX, "glXMakeCurrent");
    return ok;
}

GLSHIM_EXPORT int glXMakeContextCurrent(void* dpy, unsigned long draw, unsigned long read, void* ctx) {
    static constinit Proc<int (*)(void*, unsigned long, unsigned long, void*)> real("glXMakeContextCurrent");
    auto* f = real.get();
    if (!f) {
        glshim::forward::missingDriverFunction("glXMakeContextCurrent", "libGL.so.1");
        return 0;
    }
    const int ok = f(dpy, draw, read, ctx);
    if (ok) afterMakeCurrent(ctx, Platform::GLX, "glXMakeContextCurrent");
    return ok;
}

GLSHIM_EXPORT int glXMakeCurrentReadSGI(void* dpy, unsigned long draw, unsigned long read, void* ctx) {
    static constinit Proc<int (*)(void*, unsigned long, unsigned long, void*)> real("glXMakeCurrentReadSGI");
    auto* f = real.get();
    if (!f) {
        glshim::forward::missingDriverFunction("glXMakeCurrentReadSGI", "libGL.so.1");
        return 0;
    }
    const int ok = f(dpy, draw, read, ctx);
    if (ok) afterMakeCurrent(ctx, Platform::GLX, "glXMakeCurrentReadSGI");
    return ok;
}

GLSHIM_EXPORT void glXDestroyContext(void* dpy, void* ctx) {
    static constinit Proc<void (*)(void*, void*)> real("glXDestroyContext");
    glshim::api::destroyContextForDriver(ctx);
    if (auto* f = real.get()) f(dpy, ctx);
}

GLSHIM_EXPORT VoidFn glXGetProcAddressARB(const GLubyte* name) {
    static constinit Proc<VoidFn (*)(const GLubyte*)> real("glXGetProcAddressARB");
    const VoidFn driver = driverProc(real, name);
    if (void* own = ownSym(reinterpret_cast<const char*>(name), driver != nullptr)) return reinterpret_cast<VoidFn>(own);
    return driver;
}

GLSHIM_EXPORT VoidFn glXGetProcAddress(const GLubyte* name) { return glXGetProcAddressARB(name); }

// ---- EGL (EGL/egl.h): EGLDisplay, EGLSurface and EGLContext are pointers, EGLBoolean an unsigned int

GLSHIM_EXPORT unsigned int eglMakeCurrent(void* dpy, void* draw, void* read, void* ctx) {
    static constinit Proc<unsigned int (*)(void*, void*, void*, void*)> real("eglMakeCurrent");
    auto* f = real.get();
    if (!f) {
        glshim::forward::missingDriverFunction("eglMakeCurrent", "libEGL.so.1");
        return 0;
    }
    const unsigned int ok = f(dpy, draw, read, ctx);
    if (ok) afterMakeCurrent(ctx, Platform::EGL, "eglMakeCurrent");
    return ok;
}

GLSHIM_EXPORT unsigned int eglDestroyContext(void* dpy, void* ctx) {
    static constinit Proc<unsigned int (*)(void*, void*)> real("eglDestroyContext");
    glshim::api::destroyContextForDriver(ctx);
    auto* f = real.get();
    return f ? f(dpy, ctx) : 0;
}

GLSHIM_EXPORT VoidFn eglGetProcAddress(const char* name) {
    static constinit Proc<VoidFn (*)(const char*)> real("eglGetProcAddress");
    const VoidFn driver = driverProc(real, name);
    if (void* own = ownSym(name, driver != nullptr)) return reinterpret_cast<VoidFn>(own);
    return driver;
}

// ---- glshim's own view of the driver -----------------------------------------------------------

GLSHIM_EXPORT void* glshimDriverProcAddress(const char* name) {
    return name ? glshim::forward::driverSym(name) : nullptr;
}
