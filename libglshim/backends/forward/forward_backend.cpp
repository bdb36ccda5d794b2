// Forward backend: draws glshim's lit primitives through the driver's own GL 1.x client arrays,
// driver lighting off, and restores every driver state it touches (GL 2.1 §2.8, §3.9 color sum).
#include "backends/forward/forward_backend.hpp"

#include <cstring>

#include "backends/forward/forwarding.hpp"

namespace glshim::backends {

namespace {

using forward::Proc;

// The driver entry points the backend itself calls (never glshim's own exports).
struct Driver {
    Proc<void (*)(GLenum)> enable{"glEnable"}, disable{"glDisable"}, matrixMode{"glMatrixMode"},
        enableClientState{"glEnableClientState"}, disableClientState{"glDisableClientState"},
        frontFace{"glFrontFace"}, clientActiveTexture{"glClientActiveTexture"};
    Proc<GLboolean (*)(GLenum)> isEnabled{"glIsEnabled"};
    Proc<void (*)(GLenum, GLboolean*)> getBooleanv{"glGetBooleanv"};
    Proc<void (*)(GLenum, GLint*)> getIntegerv{"glGetIntegerv"};
    Proc<void (*)(GLenum, GLfloat*)> getFloatv{"glGetFloatv"};
    Proc<void (*)(GLenum, GLdouble*)> getDoublev{"glGetDoublev"};
    Proc<GLenum (*)()> getError{"glGetError"};
    Proc<void (*)(const GLfloat*)> loadMatrixf{"glLoadMatrixf"}, color4fv{"glColor4fv"},
        secondaryColor3fv{"glSecondaryColor3fv"};
    Proc<void (*)(GLint, GLint, GLsizei, GLsizei)> viewport{"glViewport"};
    Proc<void (*)(GLclampd, GLclampd)> depthRange{"glDepthRange"};
    Proc<void (*)(GLbitfield)> pushClientAttrib{"glPushClientAttrib"}, pushAttrib{"glPushAttrib"};
    Proc<void (*)()> popAttrib{"glPopAttrib"};
    Proc<void (*)()> popClientAttrib{"glPopClientAttrib"};
    Proc<void (*)(GLenum, GLuint)> bindBuffer{"glBindBuffer"};
    Proc<void (*)(GLint, GLenum, GLsizei, const void*)> vertexPointer{"glVertexPointer"},
        colorPointer{"glColorPointer"}, secondaryColorPointer{"glSecondaryColorPointer"},
        texCoordPointer{"glTexCoordPointer"};
    Proc<void (*)(GLsizei, const void*)> edgeFlagPointer{"glEdgeFlagPointer"};
    Proc<void (*)(const GLfloat*)> texCoord4fv{"glTexCoord4fv"};
    Proc<void (*)(GLboolean)> edgeFlag{"glEdgeFlag"};
    Proc<void (*)(GLenum, GLint, GLsizei)> drawArrays{"glDrawArrays"};
    Proc<GLuint (*)(GLsizei)> genLists{"glGenLists"};
    Proc<void (*)(GLuint, GLenum)> newList{"glNewList"};
    Proc<void (*)()> endList{"glEndList"};
    Proc<void (*)(GLuint)> callList{"glCallList"};
    Proc<void (*)(GLuint, GLsizei)> deleteLists{"glDeleteLists"};
};

Driver& driver() {
    static Driver d;
    return d;
}

constexpr GLenum kClientArrays[] = {GL_NORMAL_ARRAY, GL_INDEX_ARRAY, GL_FOG_COORD_ARRAY, GL_EDGE_FLAG_ARRAY,
                                    GL_SECONDARY_COLOR_ARRAY, GL_TEXTURE_COORD_ARRAY, GL_COLOR_ARRAY};

// One draw from client arrays: `arrays(d)` sets them up and draws. Everything changed is
// client-array state (saved by CLIENT_VERTEX_ARRAY_BIT, buffer bindings and the client active
// texture included), color sum, or the current colors, and all of it is put back.
template <typename F>
void withClientArrays(Driver& d, bool colorSum, const DriverSync& current, F&& arrays) {
    d.pushClientAttrib.get()(GL_CLIENT_VERTEX_ARRAY_BIT);
    if (auto* bind = d.bindBuffer.get()) bind(GL_ARRAY_BUFFER, 0);
    for (GLenum a : kClientArrays) d.disableClientState.get()(a);
    GLboolean colorSumWas = GL_FALSE;
    if (colorSum) {
        colorSumWas = d.isEnabled.get()(GL_COLOR_SUM);
        if (!colorSumWas) d.enable.get()(GL_COLOR_SUM);
    }
    if (auto* cat = d.clientActiveTexture.get()) cat(GL_TEXTURE0);
    arrays(d);
    if (colorSum && !colorSumWas) d.disable.get()(GL_COLOR_SUM);
    d.popClientAttrib.get()();
    // The driver's current colors are undefined after a color array draw (§2.8): put back ours.
    if (auto* f = d.color4fv.get()) f(&current.color[0]);
    if (auto* f = d.secondaryColor3fv.get()) f(&current.secondaryColor[0]);
}

// The secondary colors: an array of RGBA vectors (the RGB read), or one value for every vertex,
// given as the current value (put back by withClientArrays).
void secondaryColors(Driver& d, const float* array, const float* shared) {
    if (!array) {
        if (auto* f = d.secondaryColor3fv.get()) f(shared);
    } else if (d.secondaryColorPointer.get()) {
        d.enableClientState.get()(GL_SECONDARY_COLOR_ARRAY);
        d.secondaryColorPointer.get()(3, GL_FLOAT, sizeof(glm::vec4), array);
    }
}

}  // namespace

void ForwardBackend::loadMatrices(const glm::mat4& modelview, const glm::mat4& projection) {
    Driver& d = driver();
    auto* mode = d.matrixMode.get();
    auto* load = d.loadMatrixf.get();
    if (!mode || !load) return;
    if (!synced_ || std::memcmp(&projection, &last_.projection, sizeof(glm::mat4)) != 0) {
        mode(GL_PROJECTION);
        load(&projection[0][0]);
        last_.projection = projection;
    }
    if (!synced_ || std::memcmp(&modelview, &last_.modelview, sizeof(glm::mat4)) != 0) {
        mode(GL_MODELVIEW);
        load(&modelview[0][0]);
        last_.modelview = modelview;
    }
    mode(GL_MODELVIEW);
}

void ForwardBackend::sync(const DriverSync& s) {
    Driver& d = driver();
    loadMatrices(s.modelview, s.projection);
    if (!synced_ || std::memcmp(&s.texture, &last_.texture, sizeof(glm::mat4)) != 0) {
        if (auto* mode = d.matrixMode.get()) {
            mode(GL_TEXTURE);
            d.loadMatrixf.get()(&s.texture[0][0]);
            mode(GL_MODELVIEW);
        }
        last_.texture = s.texture;
    }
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
    if (!synced_ || s.color != last_.color) {
        if (auto* f = d.color4fv.get()) f(&s.color[0]);
        last_.color = s.color;
    }
    if (!synced_ || s.secondaryColor != last_.secondaryColor) {
        if (auto* f = d.secondaryColor3fv.get()) f(&s.secondaryColor[0]);
        last_.secondaryColor = s.secondaryColor;
    }
    synced_ = true;
}

void ForwardBackend::drawPrimitives(const PrimitiveBatch& batch) {
    Driver& d = driver();
    if (batch.empty() || !d.drawArrays.get() || !d.pushClientAttrib.get()) return;
    loadMatrices(batch.modelview, batch.projection);

    withClientArrays(d, batch.separateSpecular, last_, [&](Driver& dr) {
        // One tightly packed array per attribute (see PrimitiveBatch).
        dr.enableClientState.get()(GL_VERTEX_ARRAY);
        dr.vertexPointer.get()(4, GL_FLOAT, 0, batch.position.data());
        dr.enableClientState.get()(GL_COLOR_ARRAY);
        dr.colorPointer.get()(4, GL_FLOAT, 0, batch.color.data());
        // NOTE: the secondary color always goes: with lighting on it is the lit one ((0,0,0)
        // under SINGLE_COLOR), which fragment programs and color sum may read.
        secondaryColors(dr, batch.sharedSecondaryColor ? nullptr : &batch.secondaryColor[0][0], &batch.secondaryColor[0][0]);
        dr.enableClientState.get()(GL_TEXTURE_COORD_ARRAY);
        dr.texCoordPointer.get()(4, GL_FLOAT, 0, batch.texCoord.data());
        if (batch.primitive == GL_TRIANGLES) {
            dr.enableClientState.get()(GL_EDGE_FLAG_ARRAY);
            dr.edgeFlagPointer.get()(0, batch.edgeFlag.data());
        }
        dr.drawArrays.get()(batch.primitive, 0, static_cast<GLsizei>(batch.size()));
    });
}

bool ForwardBackend::drawsDirect() const {
    Driver& d = driver();
    return d.drawArrays.get() && d.pushClientAttrib.get() && d.popClientAttrib.get() && d.vertexPointer.get() &&
           d.colorPointer.get() && d.enableClientState.get() && d.disableClientState.get() && d.texCoordPointer.get() &&
           d.texCoord4fv.get() && d.edgeFlag.get() && d.edgeFlagPointer.get() && d.secondaryColorPointer.get() &&
           d.secondaryColor3fv.get() && d.color4fv.get() && d.isEnabled.get() && d.enable.get() && d.disable.get();
}

// The program's arrays are read in place, so a draw costs the driver what the program's own
// draw would, less its lighting.
void ForwardBackend::drawDirect(const DirectDraw& draw) {
    Driver& d = driver();
    if (draw.count == 0 || !drawsDirect()) return;
    loadMatrices(draw.modelview, draw.projection);
    withClientArrays(d, draw.separateSpecular, last_, [&](Driver& dr) {
        dr.enableClientState.get()(GL_VERTEX_ARRAY);
        dr.vertexPointer.get()(draw.position.size, draw.position.type, draw.position.stride, draw.position.pointer);
        dr.enableClientState.get()(GL_COLOR_ARRAY);
        dr.colorPointer.get()(4, GL_FLOAT, 0, draw.color);
        secondaryColors(dr, draw.secondaryColor, &draw.sharedSecondary[0]);
        if (draw.texCoord.pointer) {
            dr.enableClientState.get()(GL_TEXTURE_COORD_ARRAY);
            dr.texCoordPointer.get()(draw.texCoord.size, draw.texCoord.type, draw.texCoord.stride, draw.texCoord.pointer);
        } else {
            dr.texCoord4fv.get()(&draw.currentTexCoord[0]);
        }
        if (draw.edgeFlag) {
            dr.enableClientState.get()(GL_EDGE_FLAG_ARRAY);
            dr.edgeFlagPointer.get()(draw.edgeFlagStride, draw.edgeFlag);
        } else {
            dr.edgeFlag.get()(draw.currentEdgeFlag ? GL_TRUE : GL_FALSE);
        }
        dr.drawArrays.get()(draw.mode, 0, static_cast<GLsizei>(draw.count));
    });
    // The same for the current texture coordinate and edge flag: the program's go back.
    if (draw.texCoord.pointer) d.texCoord4fv.get()(&draw.currentTexCoord[0]);
    if (draw.edgeFlag || draw.currentEdgeFlag != draw.programEdgeFlag)
        d.edgeFlag.get()(draw.programEdgeFlag ? GL_TRUE : GL_FALSE);
}

void ForwardBackend::enableCap(GLenum cap, bool on) {
    if (auto* f = on ? driver().enable.get() : driver().disable.get()) f(cap);
}

bool ForwardBackend::isEnabledCap(GLenum cap, GLboolean* out) {
    auto* f = driver().isEnabled.get();
    if (!f) return false;
    *out = f(cap);
    return true;
}

bool ForwardBackend::getBooleanv(GLenum pname, GLboolean* out) {
    auto* f = driver().getBooleanv.get();
    if (f) f(pname, out);
    return f != nullptr;
}
bool ForwardBackend::getIntegerv(GLenum pname, GLint* out) {
    auto* f = driver().getIntegerv.get();
    if (f) f(pname, out);
    return f != nullptr;
}
bool ForwardBackend::getFloatv(GLenum pname, GLfloat* out) {
    auto* f = driver().getFloatv.get();
    if (f) f(pname, out);
    return f != nullptr;
}
bool ForwardBackend::getDoublev(GLenum pname, GLdouble* out) {
    auto* f = driver().getDoublev.get();
    if (f) f(pname, out);
    return f != nullptr;
}

void ForwardBackend::pushAttrib(GLbitfield mask) {
    if (auto* f = driver().pushAttrib.get()) f(mask);
}

void ForwardBackend::popAttrib() {
    if (auto* f = driver().popAttrib.get()) f();
    // The driver restored its copies of state glshim syncs (viewport, front face, colors):
    // sync them again before the next use.
    synced_ = false;
}

bool ForwardBackend::compilesLists() const {
    Driver& d = driver();
    return d.genLists.get() && d.newList.get() && d.endList.get() && d.callList.get() && d.deleteLists.get();
}

GLuint ForwardBackend::newDriverList(GLenum mode) {
    Driver& d = driver();
    if (!compilesLists()) return 0;
    const GLuint name = d.genLists.get()(1);
    if (name != 0) d.newList.get()(name, mode);
    return name;
}

void ForwardBackend::endDriverList() {
    if (auto* f = driver().endList.get()) f();
}

void ForwardBackend::callDriverList(GLuint name) {
    if (auto* f = driver().callList.get()) f(name);
}

void ForwardBackend::deleteDriverList(GLuint name) {
    if (auto* f = driver().deleteLists.get()) f(name, 1);
}

GLenum ForwardBackend::takeError() {
    auto* f = driver().getError.get();
    return f ? f() : GL_NO_ERROR;
}

}  // namespace glshim::backends
