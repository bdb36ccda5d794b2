// The backend interface: what the geometry layer hands on, lit primitives ready to rasterize (architecture: backends/).
#pragma once

#include <GL/gl.h>

#include <array>
#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <vector>

#include <glm/glm.hpp>

#include "backends/driver_passthrough.hpp"

namespace glshim::backends {

// One vertex of a lit primitive: the object-space position, the chosen (front or back,
// flat-propagated) colors, and the carried attributes.
struct OutVertex {
    glm::vec4 position{0, 0, 0, 1};
    glm::vec4 color{0, 0, 0, 1};
    glm::vec4 secondaryColor{0, 0, 0, 1};
    glm::vec4 texCoord{0, 0, 0, 1};
    bool edgeFlag = true;
};

// Per-vertex values a lit primitive carries for the driver but glshim never lights or
// assembles: texture coordinates of units 1 …, the fog coordinate, the normal (which the driver's
// texture coordinate generation reads). Kept by the source of the vertices (immediate mode, the
// program's arrays, a display list) for a whole primitive sequence, by each vertex's serial
// number in it; a backend asks for those of the vertices it draws.
class ExtraAttributes {
public:
    virtual ~ExtraAttributes() = default;
    // Attribute bits that vary per vertex (state/vertex_attribs.hpp: kAttrFogCoord, unitTexCoordBit(u), kAttrNormal).
    unsigned mask = 0;
    // Attribute `bit` of vertices serials[0 … n) as 4 floats each into out (a normal: x y z, 0).
    virtual void fetch(unsigned bit, const std::uint32_t* serials, std::size_t n, float* out) const = 0;
};

// Independent primitives of one type. With flat shading every vertex of a primitive already
// carries its provoking vertex's colors, so a backend may draw them smoothly.
// NOTE: one packed array per attribute, not an array of OutVertex: a driver reads separate
// tightly packed client arrays markedly faster than one interleaved array (llvmpipe: ~1.4x).
// The arrays are storage: vertices [0, size()) are the batch, the rest is room to append
// without reallocating or refilling.
struct PrimitiveBatch {
    GLenum primitive = GL_TRIANGLES;  // GL_POINTS, GL_LINES or GL_TRIANGLES
    GLenum sourceMode = GL_TRIANGLES;  // the glBegin / draw mode they came from
    bool flat = false;
    bool separateSpecular = false;  // secondary colors are meaningful (lighting on, separate specular or color sum)
    glm::mat4 modelview{1.0f};
    glm::mat4 projection{1.0f};
    std::vector<glm::vec4> position, color, secondaryColor, texCoord;
    std::vector<GLboolean> edgeFlag;
    // Each vertex's serial number in its primitive sequence, for `extras` (null: none).
    std::vector<std::uint32_t> serial;
    const ExtraAttributes* extras = nullptr;
    std::size_t count = 0;  // vertices in the batch
    // Every vertex has secondaryColor[0]: a backend over a driver may give it as the current
    // value rather than as an array.
    bool sharedSecondaryColor = false;

    std::size_t size() const { return count; }
    bool empty() const { return count == 0; }
    void clear() {
        count = 0;
        sharedSecondaryColor = false;
    }
    // Room for n vertices in every array.
    void reserve(std::size_t n) {
        if (position.size() >= n) return;
        position.resize(n);
        color.resize(n);
        secondaryColor.resize(n);
        texCoord.resize(n);
        edgeFlag.resize(n);
        serial.resize(n);
    }
    // Back to one secondary color per vertex (before a vertex with another one is added).
    void unshareSecondaryColor() {
        if (!sharedSecondaryColor) return;
        sharedSecondaryColor = false;
        std::fill(secondaryColor.begin() + 1, secondaryColor.begin() + static_cast<std::ptrdiff_t>(count),
                  secondaryColor[0]);
    }
    OutVertex vertex(std::size_t i) const {
        const glm::vec4& secondary = secondaryColor[sharedSecondaryColor ? 0 : i];
        return {position[i], color[i], secondary, texCoord[i], edgeFlag[i] != GL_FALSE};
    }
};

// A draw a driver rasterizes itself, in the program's own mode, from the program's own arrays as
// the driver holds them (positions, texture coordinates, every other attribute, buffer objects
// included), with glshim's lit colors in place of the program's color arrays (one RGBA float
// vector per vertex). Only where that is what glshim's assembly would give: points (front
// colors), or smooth shading without two-sided lighting (every vertex of a primitive keeps its
// own colors).
struct DirectDraw {
    GLenum mode = GL_POINTS;  // the draw's own mode, GL_POINTS … GL_POLYGON
    std::size_t first = 0;    // the program's first vertex
    std::size_t count = 0;
    // NOTE: Mesa applies edge flags to strips and fans under GL_LINE polygon mode; the spec does
    // not (GL 2.1 §2.6.2): for such modes the edge flag array is off and every edge is a boundary
    // edge.
    bool ignoreEdgeFlags = false;
    bool programEdgeFlag = true;  // the program's current edge flag, the driver's after the draw
    const float* color = nullptr;            // count RGBA vectors, for vertices first … first + count − 1
    const float* secondaryColor = nullptr;   // count RGBA vectors, or null: every vertex has sharedSecondary
    glm::vec4 sharedSecondary{0, 0, 0, 1};
    bool separateSpecular = false;  // color sum on (lit with separate specular, or COLOR_SUM)
    glm::mat4 modelview{1.0f};
    glm::mat4 projection{1.0f};
};

// One light and one material as the driver's fixed-function state holds them, for shaders that
// read it (gl_LightSource, gl_FrontMaterial, ARB vertex program state.light): glshim keeps the
// lighting, the driver's copy follows it before such draws.
struct DriverLight {
    glm::vec4 ambient{0}, diffuse{0}, specular{0}, position{0};  // position: eye space, as stored
    glm::vec3 spotDirection{0};                                 // eye space, as stored
    float spotExponent = 0, spotCutoff = 180, constant = 1, linear = 0, quadratic = 0;
    bool operator==(const DriverLight&) const = default;
};
struct DriverMaterial {
    glm::vec4 ambient{0}, diffuse{0}, specular{0}, emission{0};
    float shininess = 0;
    bool operator==(const DriverMaterial&) const = default;
};
struct DriverLighting {
    std::array<DriverLight, 8> lights{};
    std::array<bool, 8> lightEnabled{};
    std::array<DriverMaterial, 2> material{};  // front, back
    glm::vec4 modelAmbient{0};
    bool localViewer = false, twoSide = false;
    GLenum colorControl = GL_SINGLE_COLOR;
    bool operator==(const DriverLighting&) const = default;
};

// The state a driver below glshim needs to match the program's view of GL: what glshim owns but
// the driver's own commands (clip planes, texgen, raster position, culling, fog, shaders, draws
// glshim passes through) depend on.
struct DriverSync {
    static constexpr int kTextureUnits = 8;  // state::kMaxTextureCoords
    glm::mat4 modelview{1.0f}, projection{1.0f};
    std::array<glm::mat4, kTextureUnits> textures{glm::mat4(1.0f), glm::mat4(1.0f), glm::mat4(1.0f), glm::mat4(1.0f),
                                                  glm::mat4(1.0f), glm::mat4(1.0f), glm::mat4(1.0f), glm::mat4(1.0f)};
    GLenum activeTexture = GL_TEXTURE0;  // the driver's selection, which glshim's syncing puts back
    std::array<int, 4> viewport{0, 0, 0, 0};
    std::array<float, 2> depthRange{0.0f, 1.0f};
    GLenum frontFace = GL_CCW;
    GLenum shadeModel = GL_SMOOTH;
    bool normalize = false, rescaleNormal = false, colorSum = false;
    // The current values (GL 2.1 §2.7). The color is the one a forwarded glRasterPos samples (lit
    // when lighting is on).
    glm::vec4 color{1.0f};
    glm::vec4 secondaryColor{0, 0, 0, 1};
    glm::vec3 normal{0, 0, 1};
    std::array<glm::vec4, kTextureUnits> texCoords{glm::vec4(0, 0, 0, 1), glm::vec4(0, 0, 0, 1), glm::vec4(0, 0, 0, 1),
                                                   glm::vec4(0, 0, 0, 1), glm::vec4(0, 0, 0, 1), glm::vec4(0, 0, 0, 1),
                                                   glm::vec4(0, 0, 0, 1), glm::vec4(0, 0, 0, 1)};
    float fogCoord = 0.0f;
    bool edgeFlag = true;
    // The lighting state, for a draw whose vertex stage is the program's (nullptr otherwise: the
    // driver's copy is left as it was).
    const DriverLighting* lighting = nullptr;
    // Generations of the matrices and of the lighting group (state::MatrixStack::generation,
    // state::Context::lightingGeneration): a backend looks again only at what moved since it last
    // gave it to the driver. 0: not known; the values are compared.
    std::uint64_t modelviewGeneration = 0, projectionGeneration = 0, lightingGeneration = 0;
    std::array<std::uint64_t, kTextureUnits> textureGenerations{};
};

// Where lit primitives go. Two sides: drawing (lit primitive batches, and direct draws a driver
// rasterizes from the program's own arrays) and, for backends over a driver, the driver below
// (driver(): every command glshim does not own reaches it there, one shared pass-through).
class Backend {
public:
    virtual ~Backend() = default;

    virtual void drawPrimitives(const PrimitiveBatch& batch) = 0;
    // Backends over a driver may take DirectDraws (drawDirect), which skip glshim's assembly.
    virtual bool drawsDirect() const { return false; }
    virtual void drawDirect(const DirectDraw&) {}

    // The driver below (nullptr: none; the capture and headless backends draw nowhere else).
    DriverPassthrough* driver() { return driver_; }
    const DriverPassthrough* driver() const { return driver_; }

    // Backends over a driver: bring the driver's copy of what glshim owns up to date before a
    // draw or a forwarded command.
    virtual void sync(const DriverSync&) {}
    // glshim changed the driver's lighting itself (materials between glBegin and glEnd): the next
    // sync with lighting gives all of it again.
    virtual void driverLightingChanged() {}
    // glshim gave the driver current values itself (immediate mode it passed through): the next
    // sync gives all of them again.
    virtual void driverCurrentChanged() {}

protected:
    Backend() = default;
    explicit Backend(DriverPassthrough* driver) : driver_(driver) {}

private:
    DriverPassthrough* driver_ = nullptr;
};

}  // namespace glshim::backends
