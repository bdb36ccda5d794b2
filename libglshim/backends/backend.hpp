// The backend interface: what the geometry layer hands on, lit primitives ready to rasterize (architecture: backends/).
#pragma once

#include <GL/gl.h>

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

class Backend {
public:
    virtual ~Backend() = default;
    virtual void drawPrimitives(const PrimitiveBatch& batch) = 0;
};

}  // namespace glshim::backends
