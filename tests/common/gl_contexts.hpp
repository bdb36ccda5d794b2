// Contexts the backend tests draw in: a glshim context of a backend and size, current while the
// object lives; and a plain OSMesa context glshim does not serve (Mesa's own GL, every call
// reached through glshimDriverProcAddress), current while the object lives, for comparing with
// what Mesa itself does. Both need the OSMesa driver (the backend tests link it).
#pragma once

#include <GL/gl.h>

#include <vector>

#include "glshim/glshim.h"

namespace glshim::test {

class CurrentContext {
public:
    CurrentContext(GlshimBackend backend, int width, int height) {
        GlshimContextDesc desc{backend, width, height};
        c = glshimCreateContext(&desc);
        if (c) glshimMakeCurrent(c);
    }
    ~CurrentContext() {
        glshimMakeCurrent(nullptr);
        if (c) glshimDestroyContext(c);
    }
    CurrentContext(const CurrentContext&) = delete;
    CurrentContext& operator=(const CurrentContext&) = delete;

    GlshimContext* c = nullptr;
};

// The driver's own entry point `name` (nullptr if it has none).
template <typename F>
F driverProc(const char* name) {
    return reinterpret_cast<F>(glshimDriverProcAddress(name));
}

class MesaContext {
public:
    // An RGBA context of width × height with a 16-bit depth buffer; no glshim context is
    // current meanwhile. ok() says whether it was made current.
    MesaContext(int width, int height) : surface_(4 * static_cast<std::size_t>(width) * static_cast<std::size_t>(height)) {
        auto create = driverProc<void* (*)(GLenum, GLint, GLint, GLint, void*)>("OSMesaCreateContextExt");
        makeCurrent_ = driverProc<GLboolean (*)(void*, void*, GLenum, GLsizei, GLsizei)>("OSMesaMakeCurrent");
        destroy_ = driverProc<void (*)(void*)>("OSMesaDestroyContext");
        if (!create || !makeCurrent_ || !destroy_) return;
        glshimMakeCurrent(nullptr);
        m_ = create(0x1908 /* OSMESA_RGBA */, 16, 0, 0, nullptr);
        ok_ = m_ && makeCurrent_(m_, surface_.data(), GL_UNSIGNED_BYTE, width, height);
    }
    ~MesaContext() {
        if (makeCurrent_) makeCurrent_(nullptr, nullptr, 0, 0, 0);
        if (m_) destroy_(m_);
    }
    MesaContext(const MesaContext&) = delete;
    MesaContext& operator=(const MesaContext&) = delete;

    bool ok() const { return ok_; }

private:
    std::vector<unsigned char> surface_;
    GLboolean (*makeCurrent_)(void*, void*, GLenum, GLsizei, GLsizei) = nullptr;
    void (*destroy_)(void*) = nullptr;
    void* m_ = nullptr;
    bool ok_ = false;
};

}  // namespace glshim::test
