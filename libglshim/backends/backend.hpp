// The backend interface: what the geometry layer hands on, lit primitives ready to rasterize (architecture: backends/).
#pragma once

#include <GL/gl.h>

#include <array>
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
struct PrimitiveBatch {
    GLenum primitive = GL_TRIANGLES;  // GL_POINTS, GL_LINES or GL_TRIANGLES
    GLenum sourceMode = GL_TRIANGLES;  // the glBegin / draw mode they came from
    bool flat = false;
    bool separateSpecular = false;  // secondary colors are meaningful (lighting on, separate specular or color sum)
    glm::mat4 modelview{1.0f};
    glm::mat4 projection{1.0f};
    std::vector<OutVertex> vertices;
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
};

}  // namespace glshim::backends
