// The driver's immediate mode, for glBegin … glEnd that glshim does not light (GL 2.1 §2.6).
#include "backends/forward/passthrough.hpp"

#include <GL/glext.h>

namespace glshim::forward {

namespace {

struct Immediate {
    Proc<void (*)(GLenum)> begin{"glBegin"};
    Proc<void (*)()> end{"glEnd"};
    Proc<void (*)(const GLfloat*)> vertex4fv{"glVertex4fv"}, normal3fv{"glNormal3fv"}, color4fv{"glColor4fv"},
        secondaryColor3fv{"glSecondaryColor3fv"}, texCoord4fv{"glTexCoord4fv"};
    Proc<void (*)(GLboolean)> edgeFlag{"glEdgeFlag"};
    Proc<void (*)(GLfloat)> fogCoordf{"glFogCoordf"};
    Proc<void (*)(GLenum, const GLfloat*)> multiTexCoord4fv{"glMultiTexCoord4fv"};
    Proc<void (*)(GLint)> arrayElement{"glArrayElement"};
    Proc<void (*)(GLenum, GLenum, const GLfloat*)> materialfv{"glMaterialfv"};
    Proc<void (*)(GLenum, GLfloat*)> getFloatv{"glGetFloatv"};
    Proc<void (*)(GLenum, GLboolean*)> getBooleanv{"glGetBooleanv"};
};

Immediate& immediate() {
    static Immediate d;
    return d;
}

template <typename F, typename... A>
void call(Proc<F>& p, A... a) {
    if (auto* f = p.get()) f(a...);
}

}  // namespace

void driverBegin(GLenum mode) { call(immediate().begin, mode); }
void driverEnd() { call(immediate().end); }
void driverVertex(const glm::vec4& position) { call(immediate().vertex4fv, &position[0]); }
void driverNormal(const glm::vec3& n) { call(immediate().normal3fv, &n[0]); }
void driverColor(const glm::vec4& c) { call(immediate().color4fv, &c[0]); }
void driverSecondaryColor(const glm::vec4& c) { call(immediate().secondaryColor3fv, &c[0]); }
void driverTexCoord(const glm::vec4& t) { call(immediate().texCoord4fv, &t[0]); }
void driverEdgeFlag(bool flag) { call(immediate().edgeFlag, static_cast<GLboolean>(flag ? GL_TRUE : GL_FALSE)); }
void driverFogCoord(float f) { call(immediate().fogCoordf, f); }
void driverMultiTexCoord(GLuint unit, const glm::vec4& t) {
    call(immediate().multiTexCoord4fv, GL_TEXTURE0 + static_cast<GLenum>(unit), &t[0]);
}
void driverArrayElement(GLint i) { call(immediate().arrayElement, i); }
void driverMaterial(GLenum face, GLenum pname, const float* v) { call(immediate().materialfv, face, pname, v); }

void readDriverCurrent(DriverCurrent& out) {
    Immediate& d = immediate();
    auto* f = d.getFloatv.get();
    if (!f) return;
    f(GL_CURRENT_COLOR, &out.color[0]);
    f(GL_CURRENT_SECONDARY_COLOR, &out.secondaryColor[0]);
    f(GL_CURRENT_NORMAL, &out.normal[0]);
    f(GL_CURRENT_TEXTURE_COORDS, &out.texCoord[0]);
    f(GL_CURRENT_FOG_COORD, &out.fogCoord);
    GLboolean edge = GL_TRUE;
    if (auto* b = d.getBooleanv.get()) b(GL_EDGE_FLAG, &edge);
    out.edgeFlag = edge != GL_FALSE;
}

}  // namespace glshim::forward
