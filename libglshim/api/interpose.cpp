// Interposition of the window-system entry points: per-driver-context glshim state on make-current
// and destroy, and get-proc-address answering glshim's own entry points first (drop-in use).
#include <GL/gl.h>
#include <dlfcn.h>

#include <cstring>
#include <vector>

#include "api/common.hpp"
#include "backends/core33/selection.hpp"
#include "backends/forward/forwarding.hpp"
#include "state/handle.hpp"
#include "state/log.hpp"

namespace {

using glshim::forward::Proc;
using VoidFn = void (*)();

// glshim's own definition of `name`, if it exports one.
void* ownSym(const char* name) {
    static void* self = [] {
        Dl_info info{};
        if (!dladdr(reinterpret_cast<void*>(&ownSym), &info) || !info.dli_fname) return static_cast<void*>(nullptr);
        return dlopen(info.dli_fname, RTLD_LAZY | RTLD_NOLOAD);
    }();
    if (!self || !name) return nullptr;
    // Only GL entry points: the window-system names resolve to the driver's own.
    if (std::strncmp(name, "gl", 2) != 0 || std::strncmp(name, "glX", 3) == 0) return nullptr;
    return dlsym(self, name);
}

// After the driver made `driverCtx` current (or released with nullptr), do the same for glshim.
void afterMakeCurrent(const void* driverCtx) {
    GlshimContext* h = glshim::state::contextForDriver(driverCtx);
    const bool fresh = h && h->impl.viewport.viewport == std::array<int, 4>{0, 0, 0, 0};
    glshim::state::makeCurrentHandle(h);
    if (fresh) {
        // The viewport starts as the drawable's size on first make-current (§2.11.1): ask the driver.
        static Proc<void (*)(GLenum, GLint*)> getIntegerv("glGetIntegerv");
        if (auto* f = getIntegerv.get()) {
            GLint vp[4] = {0, 0, 0, 0};
            f(GL_VIEWPORT, vp);
            h->impl.viewport.viewport = {vp[0], vp[1], vp[2], vp[3]};
        }
    }
}

// OSMesa attribute names (GL/osmesa.h).
constexpr int kOsmesaFormat = 0x22, kOsmesaDepthBits = 0x30, kOsmesaStencilBits = 0x31, kOsmesaAccumBits = 0x32,
              kOsmesaProfile = 0x33, kOsmesaCoreProfile = 0x34, kOsmesaMajor = 0x36, kOsmesaMinor = 0x37;

using OSMesaCreateAttribs = void* (*)(const int*, void*);

OSMesaCreateAttribs realCreateAttribs() {
    static Proc<OSMesaCreateAttribs> real("OSMesaCreateContextAttribs");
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
        glshim::state::requestDriverBackend(ctx, GLSHIM_BACKEND_CORE);
    } else {
        glshim::state::warnOnce("GLSHIM_BACKEND=core: OSMesa could not create a core-profile context; "
                                "creating the requested context with the forward backend");
    }
    return ctx;
}

bool coreRequested() { return glshim::backends::core33::backendFromEnvironment() == GLSHIM_BACKEND_CORE; }

}  // namespace

// OSMesa (GL/osmesa.h): OSMesaContext is a pointer.
GLSHIM_EXPORT void* OSMesaCreateContextAttribs(const int* attribList, void* sharelist) {
    OSMesaCreateAttribs create = realCreateAttribs();
    if (!create) return nullptr;
    std::vector<int> pairs;
    bool askedCore = false;
    for (const int* p = attribList; p && p[0] != 0; p += 2) {
        pairs.insert(pairs.end(), {p[0], p[1]});
        if (p[0] == kOsmesaProfile && p[1] == kOsmesaCoreProfile) askedCore = true;
    }
    if (!askedCore && coreRequested())
        if (void* ctx = createCoreInstead(pairs, sharelist)) return ctx;
    void* ctx = create(attribList, sharelist);
    if (ctx && askedCore) glshim::state::requestDriverBackend(ctx, GLSHIM_BACKEND_CORE);
    return ctx;
}

GLSHIM_EXPORT void* OSMesaCreateContextExt(GLenum format, GLint depthBits, GLint stencilBits, GLint accumBits,
                                           void* sharelist) {
    if (coreRequested()) {
        const std::vector<int> pairs = {kOsmesaFormat, static_cast<int>(format), kOsmesaDepthBits, depthBits,
                                        kOsmesaStencilBits, stencilBits};
        if (void* ctx = createCoreInstead(pairs, sharelist)) return ctx;
    }
    static Proc<void* (*)(GLenum, GLint, GLint, GLint, void*)> real("OSMesaCreateContextExt");
    auto* f = real.get();
    return f ? f(format, depthBits, stencilBits, accumBits, sharelist) : nullptr;
}

GLSHIM_EXPORT void* OSMesaCreateContext(GLenum format, void* sharelist) {
    if (coreRequested()) {
        // NOTE: Mesa's OSMesaCreateContext is OSMesaCreateContextExt(format, 24, 8, 0, sharelist).
        const std::vector<int> pairs = {kOsmesaFormat, static_cast<int>(format), kOsmesaDepthBits, 24,
                                        kOsmesaStencilBits, 8};
        if (void* ctx = createCoreInstead(pairs, sharelist)) return ctx;
    }
    static Proc<void* (*)(GLenum, void*)> real("OSMesaCreateContext");
    auto* f = real.get();
    return f ? f(format, sharelist) : nullptr;
}

GLSHIM_EXPORT GLboolean OSMesaMakeCurrent(void* ctx, void* buffer, GLenum type, GLsizei width, GLsizei height) {
    static Proc<GLboolean (*)(void*, void*, GLenum, GLsizei, GLsizei)> real("OSMesaMakeCurrent");
    auto* f = real.get();
    if (!f) return GL_FALSE;
    const GLboolean ok = f(ctx, buffer, type, width, height);
    if (ok) afterMakeCurrent(ctx);
    return ok;
}

GLSHIM_EXPORT void OSMesaDestroyContext(void* ctx) {
    static Proc<void (*)(void*)> real("OSMesaDestroyContext");
    glshim::state::destroyContextForDriver(ctx);
    if (auto* f = real.get()) f(ctx);
}

GLSHIM_EXPORT VoidFn OSMesaGetProcAddress(const char* name) {
    if (void* own = ownSym(name)) return reinterpret_cast<VoidFn>(own);
    static Proc<VoidFn (*)(const char*)> real("OSMesaGetProcAddress");
    auto* f = real.get();
    return f ? f(name) : nullptr;
}

// GLX (GL/glx.h): Display* and GLXContext are pointers, GLXDrawable an XID, Bool an int.
GLSHIM_EXPORT int glXMakeCurrent(void* dpy, unsigned long drawable, void* ctx) {
    static Proc<int (*)(void*, unsigned long, void*)> real("glXMakeCurrent");
    auto* f = real.get();
    if (!f) return 0;
    const int ok = f(dpy, drawable, ctx);
    if (ok) afterMakeCurrent(ctx);
    return ok;
}

GLSHIM_EXPORT int glXMakeContextCurrent(void* dpy, unsigned long draw, unsigned long read, void* ctx) {
    static Proc<int (*)(void*, unsigned long, unsigned long, void*)> real("glXMakeContextCurrent");
    auto* f = real.get();
    if (!f) return 0;
    const int ok = f(dpy, draw, read, ctx);
    if (ok) afterMakeCurrent(ctx);
    return ok;
}

GLSHIM_EXPORT void glXDestroyContext(void* dpy, void* ctx) {
    static Proc<void (*)(void*, void*)> real("glXDestroyContext");
    glshim::state::destroyContextForDriver(ctx);
    if (auto* f = real.get()) f(dpy, ctx);
}

GLSHIM_EXPORT VoidFn glXGetProcAddressARB(const GLubyte* name) {
    if (void* own = ownSym(reinterpret_cast<const char*>(name))) return reinterpret_cast<VoidFn>(own);
    static Proc<VoidFn (*)(const GLubyte*)> real("glXGetProcAddressARB");
    auto* f = real.get();
    return f ? f(name) : nullptr;
}

GLSHIM_EXPORT VoidFn glXGetProcAddress(const GLubyte* name) { return glXGetProcAddressARB(name); }

// EGL (EGL/egl.h): EGLDisplay, EGLSurface and EGLContext are pointers, EGLBoolean an unsigned int.
GLSHIM_EXPORT unsigned int eglMakeCurrent(void* dpy, void* draw, void* read, void* ctx) {
    static Proc<unsigned int (*)(void*, void*, void*, void*)> real("eglMakeCurrent");
    auto* f = real.get();
    if (!f) return 0;
    const unsigned int ok = f(dpy, draw, read, ctx);
    if (ok) afterMakeCurrent(ctx);
    return ok;
}

GLSHIM_EXPORT unsigned int eglDestroyContext(void* dpy, void* ctx) {
    static Proc<unsigned int (*)(void*, void*)> real("eglDestroyContext");
    glshim::state::destroyContextForDriver(ctx);
    auto* f = real.get();
    return f ? f(dpy, ctx) : 0;
}

GLSHIM_EXPORT VoidFn eglGetProcAddress(const char* name) {
    if (void* own = ownSym(name)) return reinterpret_cast<VoidFn>(own);
    static Proc<VoidFn (*)(const char*)> real("eglGetProcAddress");
    auto* f = real.get();
    return f ? f(name) : nullptr;
}
