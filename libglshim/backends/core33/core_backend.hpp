// The core backend: lit primitives drawn with GL 3.3 core calls only (streamed VBO, generated programs), issue 4.
#pragma once

#include <cstddef>

#include "backends/backend.hpp"
#include "backends/core33/programs.hpp"

namespace glshim::backends {

// Draws into the driver context current with the glshim context that owns it (a core profile
// context, or any context of GL 3.3 or later). Forwarded commands that exist in the core profile
// reach the driver; the others are dropped with a warning (forwarding.cpp).
class CoreBackend final : public Backend, private ProfileFilter {
public:
    CoreBackend() : Backend(&driver_) {}
    // NOTE: makes no GL call. The driver context may already be gone (headless contexts destroy
    // it first); its VAO, buffer and programs go with it.
    ~CoreBackend() override = default;

    void drawPrimitives(const PrimitiveBatch& batch) override;
    void sync(const DriverSync& s) override;

    // Programs built so far (diagnostics, tests through GLSHIM_LOG=debug).
    std::size_t programCount() const { return programs_.size(); }

private:
    // GL_TEXTURE_2D is recorded and emulated on unit 0; legacy capabilities are dropped.
    bool takeCapability(GLenum cap, bool on) override;
    // Warns once per feature (legacy_features.hpp).
    void dropCommand(const char* name) override;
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
    DriverPassthrough driver_{DriverPassthrough::Profile::Core, this};
};

}  // namespace glshim::backends
