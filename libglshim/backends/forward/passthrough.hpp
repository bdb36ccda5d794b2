// Draws that reach the driver as the program issued them (the vertex stage is not glshim's to
// light: a shader or vertex program runs it, or lighting is off on the forward backend): the
// driver's own immediate mode and draw calls, called by api/ with glshim's current values.
#pragma once

#include <GL/gl.h>

#include <glm/glm.hpp>

#include "backends/forward/proc.hpp"

namespace glshim::forward {

// The driver's immediate mode (GL 2.1 §2.6).
void driverBegin(GLenum mode);
void driverEnd();
void driverVertex(const glm::vec4& position);
void driverNormal(const glm::vec3& n);
void driverColor(const glm::vec4& c);
void driverSecondaryColor(const glm::vec4& c);
void driverTexCoord(const glm::vec4& t);
void driverEdgeFlag(bool flag);
void driverFogCoord(float f);
void driverMultiTexCoord(GLuint unit, const glm::vec4& t);
void driverArrayElement(GLint i);
// A material property of one face (GL_FRONT or GL_BACK), legal between glBegin and glEnd.
void driverMaterial(GLenum face, GLenum pname, const float* v);

// The driver's current values (GL 2.1 Table 6.5), read back after its own glArrayElement.
struct DriverCurrent {
    glm::vec4 color{1.0f}, secondaryColor{0, 0, 0, 1}, texCoord{0, 0, 0, 1};
    glm::vec3 normal{0, 0, 1};
    float fogCoord = 0.0f;
    bool edgeFlag = true;
};
void readDriverCurrent(DriverCurrent& out);

}  // namespace glshim::forward

// Calls the driver's own definition of the GL entry point `name` with the arguments given, and
// returns its result from the calling function (a default value if the driver has none).
#define GLSHIM_CALL_DRIVER(name, ...)                                                               \
    do {                                                                                            \
        static constinit ::glshim::forward::Proc<decltype(&::name)> driverFn_(#name);               \
        if (auto* f_ = driverFn_.get()) return f_(__VA_ARGS__);                                     \
        return decltype(::name(__VA_ARGS__))();                                                     \
    } while (0)
