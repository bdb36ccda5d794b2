// The forward backend: lit primitives drawn by the driver below glshim with its lighting off (issue: drop-in).
#pragma once

#include "backends/backend.hpp"
#include "backends/driver_buffers.hpp"

namespace glshim::backends {

class ForwardBackend final : public Backend {
public:
    void drawPrimitives(const PrimitiveBatch& batch) override;
    bool forwards() const override { return true; }
    bool drawsDirect() const override;
    void drawDirect(const DirectDraw& draw) override;
    void sync(const DriverSync& s) override;
    void driverLightingChanged() override { lightingSynced_ = false; }
    void driverCurrentChanged() override { currentSynced_ = false; }
    void flushDriverVertices(GLenum mode) override;
    void enableCap(GLenum cap, bool on) override;
    bool isEnabledCap(GLenum cap, GLboolean* out) override;
    bool getBooleanv(GLenum pname, GLboolean* out) override;
    bool getIntegerv(GLenum pname, GLint* out) override;
    bool getFloatv(GLenum pname, GLfloat* out) override;
    bool getDoublev(GLenum pname, GLdouble* out) override;
    GLenum takeError() override;
    void pushAttrib(GLbitfield mask) override;
    void popAttrib() override;
    bool restoresOwnAttribs() const override { return true; }
    bool compilesLists() const override;
    GLuint newDriverList(GLenum mode) override;
    void endDriverList() override;
    void callDriverList(GLuint name) override;
    void deleteDriverList(GLuint name) override;
    const std::uint8_t* mapBuffer(GLuint name, std::size_t* size, bool* busy) override {
        return buffers_.map(name, size, busy);
    }
    void unmapBuffer(GLuint name) override { buffers_.unmap(name); }

private:
    void loadMatrices(const glm::mat4& modelview, const glm::mat4& projection);
    void syncLighting(const DriverLighting& l);
    bool synced_ = false;
    DriverSync last_;
    DriverBuffers buffers_;
    bool lightingSynced_ = false;
    bool currentSynced_ = false;  // last_'s current values are the driver's
    DriverLighting lastLighting_;
};

}  // namespace glshim::backends
