// The core backend: lit primitives drawn with GL 3.3 core calls only (streamed VBO, generated programs), issue 4.
#pragma once

#include <cstddef>

#include "backends/backend.hpp"
#include "backends/driver_buffers.hpp"
#include "backends/core33/programs.hpp"

namespace glshim::backends {

// Draws into the driver context current with the glshim context that owns it (a core profile
// context, or any context of GL 3.3 or later). Forwarded commands that exist in the core profile
// reach the driver; the others are dropped with a warning (forwarding.cpp).
class CoreBackend final : public Backend {
public:
    CoreBackend() = default;
    // NOTE: makes no GL call. The driver context may already be gone (headless contexts destroy
    // it first); its VAO, buffer and programs go with it.
    ~CoreBackend() override = default;

    void drawPrimitives(const PrimitiveBatch& batch) override;
    bool forwards() const override { return true; }
    void sync(const DriverSync& s) override;
    void enableCap(GLenum cap, bool on) override;
    bool isEnabledCap(GLenum cap, GLboolean* out) override;
    bool getBooleanv(GLenum pname, GLboolean* out) override;
    bool getIntegerv(GLenum pname, GLint* out) override;
    bool getFloatv(GLenum pname, GLfloat* out) override;
    bool getDoublev(GLenum pname, GLdouble* out) override;
    GLenum takeError() override;
    const std::uint8_t* mapBuffer(GLuint name, std::size_t* size, bool* busy) override {
        return buffers_.map(name, size, busy);
    }
    void unmapBuffer(GLuint name) override { buffers_.unmap(name); }

    // Programs built so far (diagnostics, tests through GLSHIM_LOG=debug).
    std::size_t programCount() const { return programs_.size(); }

private:
    // Creates the VAO and the streamed buffer on first use (the context is current then).
    bool ensureObjects();
    bool textureActive();
    // Copies the batch into the streamed buffer (bound to GL_ARRAY_BUFFER); the first vertex index.
    GLint upload(const PrimitiveBatch& batch);

    bool checkedDriver_ = false;
    bool broken_ = false;  // the driver lacks GL 3.3 core entry points (or objects): nothing is drawn
    GLuint vao_ = 0;
    GLuint vbo_ = 0;
    std::size_t capacity_ = 0;  // bytes of vbo_'s data store
    std::size_t offset_ = 0;    // where the next batch goes (a multiple of the vertex stride)
    core33::ProgramCache programs_;

    bool texture2DEnabled_ = false;  // GL_TEXTURE_2D on unit 0, which the driver never sees
    bool synced_ = false;
    DriverSync last_;
    DriverBuffers buffers_;
};

}  // namespace glshim::backends
