// The per-context GL state glshim owns: plain state groups (GL 2.1 §2.5, §6).
#pragma once

#include <GL/gl.h>

#include <array>
#include <cstdint>
#include <cstring>
#include <map>
#include <memory>
#include <vector>

#include <glm/glm.hpp>

#include "state/client_arrays.hpp"
#include "state/current_group.hpp"
#include "glshim/glshim.h"
#include "state/lighting_state.hpp"
#include "state/vertex_attribs.hpp"

namespace glshim::state {

// Implementation limits of a context without a driver; a backend over a driver takes the
// driver's own (Context::adoptDriverLimits). These are Mesa's.
inline constexpr int kMaxModelviewStackDepth = 32;
inline constexpr int kMaxProjectionStackDepth = 32;
inline constexpr int kMaxTextureStackDepth = 10;
inline constexpr int kMaxAttribStackDepth = 16;
inline constexpr int kMaxViewportDim = 16384;

// A matrix stack (GL 2.1 §2.11.2). Its top is written only through set, push and pop, and each
// change of the top moves generation() on (an equal value does not): lighting derived from the
// modelview matrix is re-derived only after it moved.
class MatrixStack {
public:
    int maxDepth = 1;
    const glm::mat4& top() const { return entries_.back(); }
    int depth() const { return static_cast<int>(entries_.size()); }
    void set(const glm::mat4& m) {
        if (std::memcmp(&m, &entries_.back(), sizeof m) == 0) return;  // bits: −0 is not 0
        entries_.back() = m;
        ++generation_;
    }
    void push() { entries_.push_back(entries_.back()); }  // the top keeps its value
    void pop() {
        const bool same = std::memcmp(&entries_[entries_.size() - 2], &entries_.back(), sizeof(glm::mat4)) == 0;
        entries_.pop_back();
        if (!same) ++generation_;
    }
    std::uint64_t generation() const { return generation_; }
    bool operator==(const MatrixStack& o) const { return maxDepth == o.maxDepth && entries_ == o.entries_; }

private:
    std::vector<glm::mat4> entries_{glm::mat4(1.0f)};  // back() is the top
    std::uint64_t generation_ = 1;
};

// GL_TRANSFORM_BIT (the parts glshim owns): matrix mode and the normal enables.
struct TransformGroup {
    GLenum matrixMode = GL_MODELVIEW;
    bool normalizeEnabled = false;
    bool rescaleNormalEnabled = false;
    bool operator==(const TransformGroup&) const = default;
};

// GL_VIEWPORT_BIT.
struct ViewportGroup {
    std::array<int, 4> viewport{0, 0, 0, 0};
    std::array<float, 2> depthRange{0.0f, 1.0f};
    bool operator==(const ViewportGroup&) const = default;
};

// GL_POLYGON_BIT (the parts glshim owns); the polygon enables (CULL_FACE, POLYGON_SMOOTH,
// POLYGON_STIPPLE, POLYGON_OFFSET_*) are saved from the recorded enables beside it.
struct PolygonGroup {
    GLenum frontFace = GL_CCW;
    bool operator==(const PolygonGroup&) const = default;
};
inline constexpr GLenum kPolygonGroupEnables[] = {GL_CULL_FACE, GL_POLYGON_SMOOTH, GL_POLYGON_STIPPLE,
                                                  GL_POLYGON_OFFSET_FILL, GL_POLYGON_OFFSET_LINE,
                                                  GL_POLYGON_OFFSET_POINT};

// Enables glshim does not interpret but records (GL_ENABLE_BIT saves them too).
struct OtherEnables {
    std::map<GLenum, bool> caps;  // only caps that were set; others have their initial value
    bool colorSumEnabled = false;
    bool operator==(const OtherEnables&) const = default;
};

struct AttribEntry {
    GLbitfield mask = 0;
    LightingGroup lighting;  // GL_LIGHTING_BIT
    // GL_ENABLE_BIT: the enables of every group.
    struct Enables {
        bool lighting = false;
        std::array<bool, kMaxLights> lights{};
        bool colorMaterial = false;
        bool normalize = false;
        bool rescaleNormal = false;
        OtherEnables other;
    } enables;
    TransformGroup transform;  // GL_TRANSFORM_BIT
    CurrentGroup current;      // GL_CURRENT_BIT
    ViewportGroup viewport;    // GL_VIEWPORT_BIT
    PolygonGroup polygon;      // GL_POLYGON_BIT
    std::map<GLenum, bool> polygonEnables;  // GL_POLYGON_BIT: recorded polygon enables
    GLuint listBase = 0;       // GL_LIST_BIT
    GLuint activeTexture = 0;  // GL_TEXTURE_BIT: ACTIVE_TEXTURE − TEXTURE0
};

inline constexpr unsigned kRestart = 1u << 0, kRestartFixed = 1u << 1, kRestartNV = 1u << 2;

// What runs the vertex stage on a backend over a driver: glshim tracks the program's shaders only
// to know when its own fixed-function lighting does not apply (api/shaders.cpp).
struct ShaderState {
    bool used = false;               // the program called a shader command: asking the driver is safe
    bool stale = true;               // the driver's bindings may have changed (a list ran, a program was linked)
    GLuint program = 0;              // GL_CURRENT_PROGRAM
    bool programHasVertexStage = false;
    bool pipelineUsed = false;       // glBindProgramPipeline was called (GL 4.1)
    GLuint pipeline = 0;             // GL_PROGRAM_PIPELINE_BINDING
    bool pipelineHasVertexStage = false;
    bool vertexProgramEnabled = false;  // GL_VERTEX_PROGRAM_ARB (= GL_VERTEX_PROGRAM_NV)
    std::map<GLuint, bool> hasVertexStage;  // per linked program (cleared entry by entry on relink)
};

struct Context {
    explicit Context(GlshimBackend b);

    GlshimBackend backend;
    // GL_LIGHTING_BIT: read through lighting(), written through editLighting(), which marks the
    // group changed (validate re-derives lighting only then). Setters compare before they edit,
    // so that an equal value marks nothing.
    const LightingGroup& lighting() const { return lighting_; }
    LightingGroup& editLighting() {
        ++lightingGeneration_;
        return lighting_;
    }
    std::uint64_t lightingGeneration() const { return lightingGeneration_; }
    CurrentGroup current;
    TransformGroup transform;
    ViewportGroup viewport;
    PolygonGroup polygon;
    OtherEnables other;
    MatrixStack modelview, projection;
    std::array<MatrixStack, kMaxTextureCoords> textures;  // one per texture coordinate set
    GLuint activeTexture = 0;  // ACTIVE_TEXTURE − TEXTURE0 (may name a unit without coordinates)
    bool driverLimitsRead = false;  // adoptDriverLimits ran (on the first make-current)
    int maxAttribStackDepth = kMaxAttribStackDepth;
    int maxClientAttribStackDepth = kMaxClientAttribStackDepth;
    std::vector<AttribEntry> attribStack;
    // The texture matrix stack of the active texture unit (unit 0's when it has none).
    MatrixStack& texture() { return textures[activeTexture < kMaxTextureCoords ? activeTexture : 0]; }
    const MatrixStack& texture() const { return textures[activeTexture < kMaxTextureCoords ? activeTexture : 0]; }

    ClientArrays client;  // client arrays, buffer objects, client attrib stack

    ShaderState shader;
    // Texture coordinate generation was enabled once: the driver may read the normals of what
    // glshim draws (sphere, normal and reflection maps), so glshim's own draws give them.
    bool texgenUsed = false;
    // Which primitive restart the program enabled once (asked of the driver at indexed draws).
    unsigned primitiveRestartUsed = 0;
    // glProvokingVertex was called once (the convention is then asked of the driver where flat
    // shading needs it; before, it is GL's default, the last vertex).
    bool provokingVertexUsed = false;

    GLenum error = GL_NO_ERROR;
    bool insideBeginEnd = false;
    GLenum beginMode = 0;
    // glBegin … glEnd goes to the driver as issued (the vertex stage is not glshim's to light):
    // glshim keeps its current values and hands each vertex to the driver (api/immediate.cpp).
    bool passthroughBegin = false;
    bool passthroughMaterialDirty = false;  // a material changed since the last passthrough vertex
    bool passthroughCurrentFromDriver = false;  // the driver's glArrayElement set current values
    // The driver may hold vertices of passed-through blocks it has not drawn yet (a GL driver
    // buffers immediate mode until a state change, which glshim's own commands never show it):
    // the next state command glshim runs makes it draw them (api::flushDriverVertices).
    bool driverVerticesPending = false;
    GLenum passthroughMode = GL_POINTS;  // the last passed-through block's mode

    // Counts the entry points glshim ran (GLSHIM_ENTRY): the driver's copy of glshim's state is
    // brought up to date before a forwarded command only when it moved (glshim::api::beforeCall).
    std::uint64_t stateEpoch = 0;
    std::uint64_t syncedEpoch = ~std::uint64_t{0};

    // The current values written since the pipeline last sampled them (VertexAttribBits; the
    // pipeline clears it when it samples them).
    unsigned currentWritten = 0;
    void writeNormal(const glm::vec3& v) {
        current.normal = v;
        currentWritten |= kAttrNormal;
    }
    // The color alone; api::setCurrentColor also applies color material (GL 2.1 §2.14.3).
    void writeColor(const glm::vec4& v) {
        current.color = v;
        currentWritten |= kAttrColor;
    }
    void writeSecondaryColor(const glm::vec4& v) {
        current.secondaryColor = v;
        currentWritten |= kAttrSecondaryColor;
    }
    void writeTexCoord(const glm::vec4& v) {
        current.texCoord = v;
        currentWritten |= kAttrTexCoord;
    }
    void writeEdgeFlag(bool v) {
        current.edgeFlag = v;
        currentWritten |= kAttrEdgeFlag;
    }
    void writeCurrent(const CurrentGroup& g) {
        current = g;
        currentWritten |= kAllVertexAttribs | kExtraAttribs;
    }

    // Records err if no error is pending (GL 2.1 §2.5: the first error sticks).
    void setError(GLenum err) {
        if (error == GL_NO_ERROR) error = err;
    }
    // The stack of the matrix mode, or nullptr: TEXTURE with an active unit that has no texture
    // coordinates (GL 2.1 §2.11.2: INVALID_OPERATION).
    MatrixStack* currentStack();
    // The driver's stack depths and attribute-stack depths (a backend over a driver).
    void adoptDriverLimits(int modelview, int projection, int texture, int attrib, int clientAttrib);

private:
    LightingGroup lighting_;
    std::uint64_t lightingGeneration_ = 1;
};

}  // namespace glshim::state
