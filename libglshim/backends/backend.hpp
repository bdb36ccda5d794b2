// The backend interface: what the geometry layer hands on, lit primitives ready to rasterize (architecture: backends/).
#pragma once

#include <GL/gl.h>

#include <array>
#include <algorithm>
#include <cstddef>
#include <vector>

#include <glm/glm.hpp>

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
    }
    // Back to one secondary color per vertex (before a vertex with another one is added).
    void unshareSecondaryColor() {
        if (!sharedSecondaryColor) return;
        sharedSecondaryColor = false;
        std::fill(secondaryColor.begin() + 1, secondaryColor.begin() + static_cast<std::ptrdiff_t>(count),
                  secondaryColor[0]);
    }
    void push(const OutVertex& v) {
        unshareSecondaryColor();
        if (count == position.size()) reserve(2 * count + 16);
        position[count] = v.position;
        color[count] = v.color;
        secondaryColor[count] = v.secondaryColor;
        texCoord[count] = v.texCoord;
        edgeFlag[count] = v.edgeFlag ? GL_TRUE : GL_FALSE;
        ++count;
    }
    OutVertex vertex(std::size_t i) const {
        const glm::vec4& secondary = secondaryColor[sharedSecondaryColor ? 0 : i];
        return {position[i], color[i], secondary, texCoord[i], edgeFlag[i] != GL_FALSE};
    }
};

// One client array as the program gave it (GL 2.1 §2.8), for a driver to read in place.
struct ClientArray {
    const void* pointer = nullptr;  // the draw's first element; null: the array is not used
    GLint size = 4;
    GLenum type = GL_FLOAT;
    GLsizei stride = 0;
};

// A draw a driver rasterizes itself, in the program's own mode, from the program's position,
// texture coordinate and edge flag arrays and glshim's lit colors (one RGBA float vector per
// vertex). Only where that is what glshim's assembly would give: points (front colors), or
// smooth shading without two-sided lighting (every vertex of a primitive keeps its own colors).
struct DirectDraw {
    GLenum mode = GL_POINTS;  // the draw's own mode, GL_POINTS … GL_POLYGON
    std::size_t count = 0;
    ClientArray position;
    ClientArray texCoord;           // null pointer: every vertex has currentTexCoord
    glm::vec4 currentTexCoord{0, 0, 0, 1};
    const GLboolean* edgeFlag = nullptr;  // the edge flag array (null: every vertex has currentEdgeFlag)
    GLsizei edgeFlagStride = 0;
    bool currentEdgeFlag = true;
    bool programEdgeFlag = true;  // the program's current edge flag, the driver's after the draw
    const float* color = nullptr;            // count RGBA vectors
    const float* secondaryColor = nullptr;   // count RGBA vectors, or null: every vertex has sharedSecondary
    glm::vec4 sharedSecondary{0, 0, 0, 1};
    bool separateSpecular = false;  // color sum on (lit with separate specular, or COLOR_SUM)
    glm::mat4 modelview{1.0f};
    glm::mat4 projection{1.0f};
};

// The state a driver below glshim needs to match the program's view of GL: what glshim owns but
// the driver's own commands (clip planes, texgen, raster position, culling) depend on.
struct DriverSync {
    glm::mat4 modelview{1.0f}, projection{1.0f}, texture{1.0f};
    std::array<int, 4> viewport{0, 0, 0, 0};
    std::array<float, 2> depthRange{0.0f, 1.0f};
    GLenum frontFace = GL_CCW;
    glm::vec4 color{1.0f};           // the color a forwarded glRasterPos samples (lit when lighting is on)
    glm::vec4 secondaryColor{0, 0, 0, 1};
};

class Backend {
public:
    virtual ~Backend() = default;
    virtual void drawPrimitives(const PrimitiveBatch& batch) = 0;
    // Backends over a driver may take DirectDraws (drawDirect), which skip glshim's assembly.
    virtual bool drawsDirect() const { return false; }
    virtual void drawDirect(const DirectDraw&) {}

    // Backends over a driver (forward) see every command glshim does not own; others drop them.
    virtual bool forwards() const { return false; }
    virtual void sync(const DriverSync&) {}
    // Capabilities, queries and errors glshim does not answer itself.
    virtual void enableCap(GLenum, bool) {}
    virtual bool isEnabledCap(GLenum, GLboolean*) { return false; }
    virtual bool getBooleanv(GLenum, GLboolean*) { return false; }
    virtual bool getIntegerv(GLenum, GLint*) { return false; }
    virtual bool getFloatv(GLenum, GLfloat*) { return false; }
    virtual bool getDoublev(GLenum, GLdouble*) { return false; }
    virtual GLenum takeError() { return GL_NO_ERROR; }
    // glPushAttrib / glPopAttrib for the driver's own groups (texture, blend, fog, …).
    virtual void pushAttrib(GLbitfield) {}
    virtual void popAttrib() {}
    // True when popAttrib restores the driver's enables itself; otherwise glshim re-issues the
    // recorded enables a pop changed.
    virtual bool restoresOwnAttribs() const { return false; }

    // Backends over a driver with display lists (forward): the driver compiles the commands glshim
    // forwards into lists of its own, one per run of forwarded commands between glshim's own
    // (api/lists.cpp). newDriverList starts one (glNewList with `mode`) and returns its name (0:
    // none); endDriverList ends it; callDriverList executes one; deleteDriverList frees one.
    virtual bool compilesLists() const { return false; }
    virtual GLuint newDriverList(GLenum) { return 0; }
    virtual void endDriverList() {}
    virtual void callDriverList(GLuint) {}
    virtual void deleteDriverList(GLuint) {}
};

}  // namespace glshim::backends
