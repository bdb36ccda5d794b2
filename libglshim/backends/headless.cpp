// Headless OSMesa drawables for the contexts glshimCreateContext makes (forward and core backends).
#include "backends/headless.hpp"

#include <GL/gl.h>
#include <dlfcn.h>

#include <cstdlib>
#include <memory>
#include <new>

#include "backends/forward/driver_libraries.hpp"
#include "support/log.hpp"

namespace glshim::backends {

namespace {

// OSMesa, reached through dlopen so that libglshim.so does not depend on it.
struct OSMesa {
    using CreateAttribs = void* (*)(const int*, void*);
    using MakeCurrent = GLboolean (*)(void*, void*, GLenum, GLsizei, GLsizei);
    using Destroy = void (*)(void*);
    using GetIntegerv = void (*)(GLenum, GLint*);
    CreateAttribs createAttribs = nullptr;
    MakeCurrent makeCurrent = nullptr;
    Destroy destroy = nullptr;
    GetIntegerv getIntegerv = nullptr;
    bool ok = false;
};

const OSMesa& osmesa() {
    static const OSMesa o = [] {
        OSMesa r;
        void* h = forward::systemLibrary(forward::Library::OSMesa);
        if (!h) return r;
        r.createAttribs = reinterpret_cast<OSMesa::CreateAttribs>(dlsym(h, "OSMesaCreateContextAttribs"));
        r.makeCurrent = reinterpret_cast<OSMesa::MakeCurrent>(dlsym(h, "OSMesaMakeCurrent"));
        r.destroy = reinterpret_cast<OSMesa::Destroy>(dlsym(h, "OSMesaDestroyContext"));
        r.getIntegerv = reinterpret_cast<OSMesa::GetIntegerv>(dlsym(h, "glGetIntegerv"));
        r.ok = r.createAttribs && r.makeCurrent && r.destroy && r.getIntegerv;
        return r;
    }();
    return o;
}

// OSMesa attribute names (GL/osmesa.h), kept here so no OSMesa header is needed.
constexpr int kOsmesaFormat = 0x22, kOsmesaDepthBits = 0x30, kOsmesaStencilBits = 0x31, kOsmesaProfile = 0x33,
              kOsmesaCoreProfile = 0x34, kOsmesaCompatProfile = 0x35, kOsmesaMajor = 0x36, kOsmesaMinor = 0x37,
              kOsmesaRgba = GL_RGBA;

// A headless context's OSMesa context and the pixels it draws into.
struct Surface {
    void* context = nullptr;
    unsigned char* pixels = nullptr;
    int width = 0, height = 0;
    int fits = -1;  // whether the driver can draw to it (1, 0; -1: not asked yet), bind makes it known
    // Binds it to the calling thread; false if the driver cannot draw to it (no OSMesa context
    // is then current, unless the refusal was known already and nothing was bound).
    bool bind() {
        const bool ask = fits < 0;
        if (ask) {
            // NOTE: OSMesa accepts any size, then silently draws nothing where llvmpipe cannot
            // allocate the buffers (taking seconds over it). GL_MAX_VIEWPORT_DIMS is the largest
            // drawable the driver promises (GL 2.1 §2.11.1, Table 6.49): asked with a 1x1 drawable.
            if (!osmesa().makeCurrent(context, pixels, GL_UNSIGNED_BYTE, 1, 1)) return refused();
            GLint dims[2] = {0, 0};
            osmesa().getIntegerv(GL_MAX_VIEWPORT_DIMS, dims);
            fits = width <= dims[0] && height <= dims[1];
        }
        if (!fits) {
            if (ask) release();  // the 1x1 binding
            support::warnOnce("glshimMakeCurrent: the headless context is larger than the driver's "
                            "GL_MAX_VIEWPORT_DIMS; not made current");
            return false;
        }
        if (!osmesa().makeCurrent(context, pixels, GL_UNSIGNED_BYTE, width, height)) return refused();
        forward::setCurrentPlatform(forward::Platform::OSMesa);
        return true;
    }
    static bool refused() {
        support::warnOnce("OSMesa refused to make a headless context current");
        release();
        return false;
    }
    static void release() {
        // NOTE: OSMesaMakeCurrent(NULL, NULL, ...) is OSMesa's release.
        osmesa().makeCurrent(nullptr, nullptr, GL_UNSIGNED_BYTE, 0, 0);
        forward::setCurrentPlatform(forward::Platform::None);
    }
    void destroy() {
        if (context) osmesa().destroy(context);
        context = nullptr;
        std::free(pixels);
        pixels = nullptr;
    }
    ~Surface() { destroy(); }
};

}  // namespace

std::optional<HeadlessDrawable> createHeadlessDrawable(bool core, int width, int height) {
    const OSMesa& o = osmesa();
    if (!o.ok) {
        support::warnOnce("OSMesa (libOSMesa.so.8) is not available: no headless context");
        return std::nullopt;
    }
    const int w = width > 0 ? width : 1, h = height > 0 ? height : 1;
    // NOTE: calloc, not a vector: a large buffer is mapped on demand (nothing is touched before
    // the driver accepts the size), and a size that cannot be had is a NULL context, not an abort.
    std::unique_ptr<Surface> surface(new (std::nothrow) Surface);
    if (surface) surface->pixels = static_cast<unsigned char*>(std::calloc(static_cast<std::size_t>(w) * static_cast<std::size_t>(h), 4));
    if (!surface || !surface->pixels) {
        support::warnOnce("glshimCreateContext: no memory for the drawable's pixels: no headless context");
        return std::nullopt;
    }
    surface->width = w;
    surface->height = h;
    // The forward backend draws with the driver's fixed-function pipeline (compatibility); the
    // core backend needs GLSL 3.30 and vertex array objects, and gets no more than a 3.3 core context.
    const int compatAttribs[] = {kOsmesaFormat, kOsmesaRgba, kOsmesaDepthBits, 24, kOsmesaStencilBits, 8,
                                 kOsmesaProfile, kOsmesaCompatProfile, 0};
    const int coreAttribs[] = {kOsmesaFormat, kOsmesaRgba, kOsmesaDepthBits, 24, kOsmesaStencilBits, 8,
                               kOsmesaProfile, kOsmesaCoreProfile, kOsmesaMajor, 3, kOsmesaMinor, 3, 0};
    surface->context = o.createAttribs(core ? coreAttribs : compatAttribs, nullptr);
    if (!surface->context) {
        support::warnOnce(core ? "OSMesa could not create a 3.3 core-profile context: no core headless context"
                             : "OSMesa could not create a compatibility context: no forward headless context");
        return std::nullopt;
    }
    std::shared_ptr<Surface> s(std::move(surface));
    HeadlessDrawable d;
    d.bind = [s] { return s->bind(); };
    d.release = &Surface::release;
    d.destroy = [s] { s->destroy(); };
    d.width = w;
    d.height = h;
    return d;
}

}  // namespace glshim::backends
