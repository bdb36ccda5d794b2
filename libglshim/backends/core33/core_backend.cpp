// Core backend: lit primitives via a VAO, a streamed VBO ring and generated GLSL 3.30 programs, bindings restored (issue 4; GL 3.3 core §2.8–2.11).
#include "backends/core33/core_backend.hpp"

#include <cstddef>
#include <cstring>
#include <vector>

#include "backends/core33/core_driver.hpp"
#include "backends/core33/legacy_features.hpp"
#include "support/log.hpp"

namespace glshim::backends {

namespace core33 {

bool CoreDriver::complete() {
    return getIntegerv.get() && getError.get() && enable.get() && disable.get() && isEnabled.get() &&
           provokingVertex.get() && activeTexture.get() && genVertexArrays.get() && genBuffers.get() &&
           bindVertexArray.get() && enableVertexAttribArray.get() && bindBuffer.get() && bufferData.get() &&
           bufferSubData.get() && mapBufferRange.get() && unmapBuffer.get() && vertexAttribPointer.get() &&
           drawArrays.get() && createShader.get() && shaderSource.get() && compileShader.get() &&
           deleteShader.get() && linkProgram.get() && useProgram.get() && deleteProgram.get() &&
           getShaderiv.get() && getProgramiv.get() && getShaderInfoLog.get() && getProgramInfoLog.get() &&
           createProgram.get() && attachShader.get() && getUniformLocation.get() && uniformMatrix4fv.get() &&
           uniform1i.get();
}

CoreDriver& coreDriver() {
    static CoreDriver d;
    return d;
}

}  // namespace core33

namespace {

using core33::CoreDriver;
using core33::coreDriver;

constexpr std::size_t kStride = sizeof(OutVertex);
constexpr std::size_t kInitialCapacity = std::size_t{1} << 20;  // 1 MiB: ~15k vertices before the ring wraps

GLint queryInt(GLenum pname, GLint fallback) {
    GLint v = fallback;
    coreDriver().getIntegerv.get()(pname, &v);
    return v;
}

// Rounds up to a multiple of the vertex stride, so a batch starts at a whole vertex index.
std::size_t alignToStride(std::size_t bytes) { return (bytes + kStride - 1) / kStride * kStride; }

}  // namespace

bool CoreBackend::ensureObjects() {
    if (vao_ || broken_) return !broken_;
    CoreDriver& d = coreDriver();
    d.genVertexArrays.get()(1, &vao_);
    d.genBuffers.get()(1, &vbo_);
    d.bindVertexArray.get()(vao_);
    d.bindBuffer.get()(GL_ARRAY_BUFFER, vbo_);
    capacity_ = kInitialCapacity;
    d.bufferData.get()(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(capacity_), nullptr, GL_STREAM_DRAW);
    // The attribute pointers never change: every batch starts at a whole vertex of the one buffer
    // and is drawn with glDrawArrays(first = its vertex index).
    struct Attrib {
        GLuint index;
        std::size_t offset;
    };
    const Attrib attribs[] = {{core33::kPositionAttrib, offsetof(OutVertex, position)},
                              {core33::kColorAttrib, offsetof(OutVertex, color)},
                              {core33::kSecondaryColorAttrib, offsetof(OutVertex, secondaryColor)},
                              {core33::kTexCoordAttrib, offsetof(OutVertex, texCoord)}};
    for (const Attrib& a : attribs) {
        d.enableVertexAttribArray.get()(a.index);
        d.vertexAttribPointer.get()(a.index, 4, GL_FLOAT, GL_FALSE, static_cast<GLsizei>(kStride),
                                    reinterpret_cast<const void*>(a.offset));
    }
    if (!vao_ || !vbo_) {
        support::warnOnce("core backend: could not create its vertex array and buffer; nothing is drawn");
        broken_ = true;
    }
    return !broken_;
}

GLint CoreBackend::upload(const PrimitiveBatch& batch) {
    CoreDriver& d = coreDriver();
    const std::size_t n = batch.size();
    const std::size_t bytes = n * kStride;
    std::size_t start = alignToStride(offset_);
    if (bytes > capacity_) {
        while (capacity_ < bytes) capacity_ *= 2;
        d.bufferData.get()(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(capacity_), nullptr, GL_STREAM_DRAW);
        start = 0;
    } else if (start + bytes > capacity_) {
        // The ring wrapped: orphan the store, so draws still reading the old one are not disturbed.
        d.bufferData.get()(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(capacity_), nullptr, GL_STREAM_DRAW);
        start = 0;
    }
    // NOTE: unsynchronized is safe: a range is written once between two orphanings, never while
    // a draw may still read it.
    const GLbitfield access = GL_MAP_WRITE_BIT | GL_MAP_INVALIDATE_RANGE_BIT | GL_MAP_UNSYNCHRONIZED_BIT;
    void* p = d.mapBufferRange.get()(GL_ARRAY_BUFFER, static_cast<GLintptr>(start), static_cast<GLsizeiptr>(bytes),
                                     access);
    // The batch's per-attribute arrays are interleaved as the fixed attribute pointers expect.
    auto interleave = [&](OutVertex* dst) {
        for (std::size_t i = 0; i < n; ++i) dst[i] = batch.vertex(i);
    };
    bool written = false;
    if (p) {
        interleave(static_cast<OutVertex*>(p));
        written = d.unmapBuffer.get()(GL_ARRAY_BUFFER) == GL_TRUE;
    }
    if (!written) {
        std::vector<OutVertex> packed(n);
        interleave(packed.data());
        d.bufferSubData.get()(GL_ARRAY_BUFFER, static_cast<GLintptr>(start), static_cast<GLsizeiptr>(bytes),
                              packed.data());
    }
    offset_ = start + bytes;
    return static_cast<GLint>(start / kStride);
}

bool CoreBackend::textureActive() {
    if (!texture2DEnabled_) return false;
    CoreDriver& d = coreDriver();
    const GLint unit = queryInt(GL_ACTIVE_TEXTURE, GL_TEXTURE0);
    if (unit != GL_TEXTURE0) d.activeTexture.get()(GL_TEXTURE0);
    const GLint bound = queryInt(GL_TEXTURE_BINDING_2D, 0);
    if (unit != GL_TEXTURE0) d.activeTexture.get()(static_cast<GLenum>(unit));
    // NOTE: texture 0 in the core profile is an incomplete object, not the fixed-function
    // default texture; nothing bound means untextured, as an incomplete texture is in GL 2.1.
    return bound != 0;
}

void CoreBackend::drawPrimitives(const PrimitiveBatch& batch) {
    if (batch.empty() || broken_) return;
    CoreDriver& d = coreDriver();
    if (!checkedDriver_) {
        checkedDriver_ = true;
        if (!d.complete()) {
            broken_ = true;
            support::warnOnce("core backend: the driver lacks GL 3.3 core entry points; nothing is drawn");
            return;
        }
    }

    // What the program bound, put back after the draw: its own core rendering is undisturbed.
    const GLint prevProgram = queryInt(GL_CURRENT_PROGRAM, 0);
    const GLint prevVertexArray = queryInt(GL_VERTEX_ARRAY_BINDING, 0);
    const GLint prevArrayBuffer = queryInt(GL_ARRAY_BUFFER_BINDING, 0);

    if (batch.primitive == GL_TRIANGLES) {
        GLint mode[2] = {GL_FILL, GL_FILL};
        d.getIntegerv.get()(GL_POLYGON_MODE, mode);
        if (mode[0] != GL_FILL || mode[1] != GL_FILL) {
            for (std::size_t i = 0; i < batch.size(); ++i)
                if (!batch.edgeFlag[i]) {
                    core33::warnNotEmulated("glEdgeFlag with glPolygonMode(GL_LINE or GL_POINT)", "edge flag handling");
                    break;
                }
        }
    }

    core33::ProgramKey key;
    key.primitive = batch.primitive;
    key.flat = batch.flat;
    key.colorSum = batch.separateSpecular;
    key.textured = textureActive();
    core33::Program* program = programs_.get(key);
    if (program && ensureObjects()) {
        d.bindVertexArray.get()(vao_);
        d.bindBuffer.get()(GL_ARRAY_BUFFER, vbo_);
        d.useProgram.get()(program->id);
        const glm::mat4 mvp = batch.projection * batch.modelview;
        if (!program->uploaded || std::memcmp(&mvp, &program->lastModelviewProjection, sizeof mvp) != 0) {
            d.uniformMatrix4fv.get()(program->modelviewProjection, 1, GL_FALSE, &mvp[0][0]);
            program->lastModelviewProjection = mvp;
        }
        if (key.textured && (!program->uploaded || std::memcmp(&last_.textures[0], &program->lastTextureMatrix,
                                                               sizeof(glm::mat4)) != 0)) {
            d.uniformMatrix4fv.get()(program->textureMatrix, 1, GL_FALSE, &last_.textures[0][0][0]);
            program->lastTextureMatrix = last_.textures[0];
        }
        program->uploaded = true;
        const GLint first = upload(batch);
        // Flat varyings take the provoking vertex's value; glshim's is the last (GL 2.1 §2.14.7).
        const GLint prevProvoking = batch.flat ? queryInt(GL_PROVOKING_VERTEX, GL_LAST_VERTEX_CONVENTION)
                                               : GL_LAST_VERTEX_CONVENTION;
        if (prevProvoking != GL_LAST_VERTEX_CONVENTION) d.provokingVertex.get()(GL_LAST_VERTEX_CONVENTION);
        d.drawArrays.get()(batch.primitive, first, static_cast<GLsizei>(batch.size()));
        if (prevProvoking != GL_LAST_VERTEX_CONVENTION) d.provokingVertex.get()(static_cast<GLenum>(prevProvoking));
    }
    d.bindVertexArray.get()(static_cast<GLuint>(prevVertexArray));
    d.bindBuffer.get()(GL_ARRAY_BUFFER, static_cast<GLuint>(prevArrayBuffer));
    d.useProgram.get()(static_cast<GLuint>(prevProgram));
}

void CoreBackend::sync(const DriverSync& s) {
    // NOTE: no matrices: the core profile has none; the batch's modelview-projection is a uniform.
    CoreDriver& d = coreDriver();
    if (!synced_ || s.viewport != last_.viewport) {
        if (auto* f = d.viewport.get()) f(s.viewport[0], s.viewport[1], s.viewport[2], s.viewport[3]);
        last_.viewport = s.viewport;
    }
    if (!synced_ || s.depthRange != last_.depthRange) {
        if (auto* f = d.depthRange.get()) f(s.depthRange[0], s.depthRange[1]);
        last_.depthRange = s.depthRange;
    }
    if (!synced_ || s.frontFace != last_.frontFace) {
        if (auto* f = d.frontFace.get()) f(s.frontFace);
        last_.frontFace = s.frontFace;
    }
    last_.textures[0] = s.textures[0];  // sampled by the textured programs' uTextureMatrix
    synced_ = true;
}

void CoreBackend::dropCommand(const char* name) { core33::dropLegacyCommand(name); }

bool CoreBackend::takeCapability(GLenum cap, bool on) {
    if (cap == GL_TEXTURE_2D) {
        // Not a capability in the core profile: recorded here and emulated on unit 0 (GL_MODULATE).
        const GLint unit = coreDriver().getIntegerv.get() ? queryInt(GL_ACTIVE_TEXTURE, GL_TEXTURE0) : GL_TEXTURE0;
        if (unit == GL_TEXTURE0)
            texture2DEnabled_ = on;
        else if (on)
            core33::warnNotEmulated("glEnable(GL_TEXTURE_2D) on a texture unit other than GL_TEXTURE0",
                                    "fixed-function multitexturing");
        return true;
    }
    if (core33::legacyCapFeature(cap)) {
        // Disabling what the core profile does not have is already the picture it draws.
        if (on) core33::dropLegacyCap(cap);
        return true;
    }
    return false;
}

}  // namespace glshim::backends
