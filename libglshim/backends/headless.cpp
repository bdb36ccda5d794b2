// Headless OSMesa contexts, pixel read-back and PNG output (glshimCreateContext, glshimReadPixels, glshimWritePNG).
#include "backends/headless.hpp"

#include <GL/gl.h>
#include <dlfcn.h>
#include <png.h>

#include <cstdio>
#include <vector>

#include "backends/forward/driver_libraries.hpp"
#include "backends/forward/proc.hpp"
#include "api/common.hpp"
#include "state/handle.hpp"
#include "state/log.hpp"

namespace glshim::backends {

namespace {

// OSMesa, reached through dlopen so that libglshim.so does not depend on it.
struct OSMesa {
    using CreateAttribs = void* (*)(const int*, void*);
    using MakeCurrent = GLboolean (*)(void*, void*, GLenum, GLsizei, GLsizei);
    using Destroy = void (*)(void*);
    CreateAttribs createAttribs = nullptr;
    MakeCurrent makeCurrent = nullptr;
    Destroy destroy = nullptr;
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
        r.ok = r.createAttribs && r.makeCurrent && r.destroy;
        return r;
    }();
    return o;
}

// OSMesa attribute names (GL/osmesa.h), kept here so no OSMesa header is needed.
constexpr int kOsmesaFormat = 0x22, kOsmesaDepthBits = 0x30, kOsmesaStencilBits = 0x31, kOsmesaProfile = 0x33,
              kOsmesaCoreProfile = 0x34, kOsmesaCompatProfile = 0x35, kOsmesaMajor = 0x36, kOsmesaMinor = 0x37,
              kOsmesaRgba = GL_RGBA;

}  // namespace

GlshimContext* createHeadlessContext(const GlshimContextDesc& desc) {
    const OSMesa& o = osmesa();
    if (!o.ok) {
        state::warnOnce("OSMesa (libOSMesa.so.8) is not available: no headless context");
        return nullptr;
    }
    const bool core = desc.backend == GLSHIM_BACKEND_CORE;
    // The forward backend draws with the driver's fixed-function pipeline (compatibility); the
    // core backend needs GLSL 3.30 and vertex array objects, and gets no more than a 3.3 core context.
    const int compatAttribs[] = {kOsmesaFormat, kOsmesaRgba, kOsmesaDepthBits, 24, kOsmesaStencilBits, 8,
                                 kOsmesaProfile, kOsmesaCompatProfile, 0};
    const int coreAttribs[] = {kOsmesaFormat, kOsmesaRgba, kOsmesaDepthBits, 24, kOsmesaStencilBits, 8,
                               kOsmesaProfile, kOsmesaCoreProfile, kOsmesaMajor, 3, kOsmesaMinor, 3, 0};
    void* osctx = o.createAttribs(core ? coreAttribs : compatAttribs, nullptr);
    if (!osctx) {
        state::warnOnce(core ? "OSMesa could not create a 3.3 core-profile context: no core headless context"
                             : "OSMesa could not create a compatibility context: no forward headless context");
        return nullptr;
    }
    const int w = desc.width > 0 ? desc.width : 1, h = desc.height > 0 ? desc.height : 1;
    auto* buffer = new std::vector<unsigned char>(static_cast<std::size_t>(w) * static_cast<std::size_t>(h) * 4);
    GlshimContext* handle = state::newContext(core ? GLSHIM_BACKEND_CORE : GLSHIM_BACKEND_FORWARD);
    handle->onMakeCurrent = [osctx, buffer, w, h] {
        forward::setCurrentPlatform(forward::Platform::OSMesa);
        osmesa().makeCurrent(osctx, buffer->data(), GL_UNSIGNED_BYTE, w, h);
    };
    handle->onDestroy = [osctx, buffer] {
        osmesa().destroy(osctx);
        delete buffer;
    };
    handle->impl.viewport.viewport = {0, 0, w, h};
    return handle;
}

}  // namespace glshim::backends

GLSHIM_EXPORT int glshimReadPixels(int x, int y, int width, int height, unsigned char* rgba) {
    static constinit glshim::forward::Proc<void (*)(GLint, GLint, GLsizei, GLsizei, GLenum, GLenum, void*)> readPixels(
        "glReadPixels");
    static constinit glshim::forward::Proc<void (*)(GLenum, GLint)> pixelStorei("glPixelStorei");
    static constinit glshim::forward::Proc<void (*)()> finish("glFinish");
    if (!rgba || width <= 0 || height <= 0 || !readPixels.get() || !pixelStorei.get()) return 0;
    if (auto* f = finish.get()) f();
    pixelStorei.get()(GL_PACK_ALIGNMENT, 1);
    readPixels.get()(x, y, width, height, GL_RGBA, GL_UNSIGNED_BYTE, rgba);
    return 1;
}

GLSHIM_EXPORT int glshimWritePNG(const char* path, int width, int height, const unsigned char* rgba) {
    if (!path || !rgba || width <= 0 || height <= 0) return 0;
    FILE* f = std::fopen(path, "wb");
    if (!f) return 0;
    png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
    png_infop info = png ? png_create_info_struct(png) : nullptr;
    if (!png || !info || setjmp(png_jmpbuf(png))) {
        png_destroy_write_struct(&png, &info);
        std::fclose(f);
        return 0;
    }
    png_init_io(png, f);
    png_set_IHDR(png, info, static_cast<png_uint_32>(width), static_cast<png_uint_32>(height), 8,
                 PNG_COLOR_TYPE_RGBA, PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
    png_write_info(png, info);
    // GL rows run bottom-up; PNG rows top-down.
    for (int row = height - 1; row >= 0; --row)
        png_write_row(png, rgba + static_cast<std::size_t>(row) * static_cast<std::size_t>(width) * 4);
    png_write_end(png, nullptr);
    png_destroy_write_struct(&png, &info);
    return std::fclose(f) == 0;
}
