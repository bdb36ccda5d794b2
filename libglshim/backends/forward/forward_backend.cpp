// Forward backend: draws glshim's lit primitives through the driver's own GL 1.x client arrays,
// driver lighting off, and restores every driver state it touches (GL 2.1 §2.8, §3.9 color sum).
#include "backends/forward/forward_backend.hpp"

#include <cstring>
#include <vector>

#include "backends/forward/proc.hpp"
#include "state/vertex_attribs.hpp"

namespace glshim::backends {

namespace {

using forward::Proc;

// The driver entry points the backend itself calls (never glshim's own exports).
struct Driver {
    Proc<void (*)(GLenum)> enable{"glEnable"}, disable{"glDisable"}, matrixMode{"glMatrixMode"},
        enableClientState{"glEnableClientState"}, disableClientState{"glDisableClientState"},
        frontFace{"glFrontFace"}, clientActiveTexture{"glClientActiveTexture"};
    Proc<GLboolean (*)(GLenum)> isEnabled{"glIsEnabled"};
    Proc<void (*)(const GLfloat*)> loadMatrixf{"glLoadMatrixf"}, color4fv{"glColor4fv"},
        secondaryColor3fv{"glSecondaryColor3fv"};
    Proc<void (*)(GLint, GLint, GLsizei, GLsizei)> viewport{"glViewport"};
    Proc<void (*)(GLclampd, GLclampd)> depthRange{"glDepthRange"};
    Proc<void (*)(GLbitfield)> pushClientAttrib{"glPushClientAttrib"};
    Proc<void (*)()> popClientAttrib{"glPopClientAttrib"};
    Proc<void (*)(GLenum, GLuint)> bindBuffer{"glBindBuffer"};
    Proc<void (*)(GLint, GLenum, GLsizei, const void*)> vertexPointer{"glVertexPointer"},
        colorPointer{"glColorPointer"}, secondaryColorPointer{"glSecondaryColorPointer"},
        texCoordPointer{"glTexCoordPointer"};
    Proc<void (*)(GLsizei, const void*)> edgeFlagPointer{"glEdgeFlagPointer"};
    Proc<void (*)(const GLfloat*)> texCoord4fv{"glTexCoord4fv"};
    Proc<void (*)(GLboolean)> edgeFlag{"glEdgeFlag"};
    Proc<void (*)(GLenum, GLint, GLsizei)> drawArrays{"glDrawArrays"};
    Proc<void (*)(GLenum)> shadeModel{"glShadeModel"}, activeTexture{"glActiveTexture"};
    Proc<void (*)(GLenum, const GLfloat*)> multiTexCoord4fv{"glMultiTexCoord4fv"};
    Proc<void (*)(GLfloat)> fogCoordf{"glFogCoordf"};
    Proc<void (*)(GLuint)> disableVertexAttribArray{"glDisableVertexAttribArray"};
    Proc<void (*)(GLenum, GLsizei, const void*)> normalPointer{"glNormalPointer"}, fogCoordPointer{"glFogCoordPointer"};
    Proc<void (*)(const GLfloat*)> normal3fv{"glNormal3fv"};
    Proc<void (*)(GLenum, GLenum, const GLfloat*)> lightfv{"glLightfv"}, materialfv{"glMaterialfv"};
    Proc<void (*)(GLenum, GLenum, GLfloat)> lightf{"glLightf"}, materialf{"glMaterialf"};
    Proc<void (*)(GLenum, const GLfloat*)> lightModelfv{"glLightModelfv"};
    Proc<void (*)(GLenum, GLint)> lightModeli{"glLightModeli"};
};

Driver& driverEntries() {
    static Driver d;
    return d;
}

constexpr GLenum kTextureUnits = 8;  // state::kMaxTextureCoords
constexpr GLenum kClientArrays[] = {GL_NORMAL_ARRAY, GL_INDEX_ARRAY, GL_FOG_COORD_ARRAY, GL_EDGE_FLAG_ARRAY,
                                    GL_SECONDARY_COLOR_ARRAY, GL_TEXTURE_COORD_ARRAY, GL_COLOR_ARRAY};

// One draw from client arrays: `arrays(d)` sets them up and draws. Everything changed is
// client-array state (saved by CLIENT_VERTEX_ARRAY_BIT, buffer bindings and the client active
// texture included), color sum, or the current colors, and all of it is put back.
template <typename F>
void withClientArrays(Driver& d, bool colorSum, const DriverSync& current, F&& arrays) {
    d.pushClientAttrib.get()(GL_CLIENT_VERTEX_ARRAY_BIT);
    if (auto* bind = d.bindBuffer.get()) bind(GL_ARRAY_BUFFER, 0);
    // The program's own arrays (the driver holds them) must not feed glshim's vertices: every
    // texture unit's, and generic attribute 0, which stands for the position where enabled.
    if (auto* cat = d.clientActiveTexture.get()) {
        for (GLenum u = 1; u < kTextureUnits; ++u) {
            cat(GL_TEXTURE0 + u);
            d.disableClientState.get()(GL_TEXTURE_COORD_ARRAY);
        }
        cat(GL_TEXTURE0);
    }
    if (auto* f = d.disableVertexAttribArray.get()) f(0);
    for (GLenum a : kClientArrays) d.disableClientState.get()(a);
    GLboolean colorSumWas = GL_FALSE;
    if (colorSum) {
        colorSumWas = d.isEnabled.get()(GL_COLOR_SUM);
        if (!colorSumWas) d.enable.get()(GL_COLOR_SUM);
    }
    arrays(d);
    if (colorSum && !colorSumWas) d.disable.get()(GL_COLOR_SUM);
    d.popClientAttrib.get()();
    // The driver's current colors are undefined after a color array draw (GL 2.1 §2.8): put back
    // ours.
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

// The per-vertex attributes glshim carries for the driver (backends::ExtraAttributes), as
// arrays of 4 floats per vertex in the batch's order. Inside withClientArrays.
void extraArrays(Driver& d, const PrimitiveBatch& batch) {
    thread_local std::vector<float> storage;
    const std::size_t n = batch.size();
    unsigned bits = batch.extras->mask;
    const int count = __builtin_popcount(bits);
    if (storage.size() < static_cast<std::size_t>(count) * 4 * n) storage.resize(static_cast<std::size_t>(count) * 4 * n);
    float* out = storage.data();
    for (; bits != 0; bits &= bits - 1) {
        const unsigned bit = bits & (~bits + 1u);
        batch.extras->fetch(bit, batch.serial.data(), n, out);
        if (bit == state::kAttrNormal) {
            d.enableClientState.get()(GL_NORMAL_ARRAY);
            if (auto* f = d.normalPointer.get()) f(GL_FLOAT, 4 * sizeof(float), out);
        } else if (bit == state::kAttrFogCoord) {
            d.enableClientState.get()(GL_FOG_COORD_ARRAY);
            if (auto* f = d.fogCoordPointer.get()) f(GL_FLOAT, 4 * sizeof(float), out);
        } else if (auto* cat = d.clientActiveTexture.get()) {
            GLenum unit = 1;
            while (state::unitTexCoordBit(unit) != bit) ++unit;
            cat(GL_TEXTURE0 + unit);
            d.enableClientState.get()(GL_TEXTURE_COORD_ARRAY);
            d.texCoordPointer.get()(4, GL_FLOAT, 0, out);
        }
        out += 4 * n;
    }
    if (auto* cat = d.clientActiveTexture.get()) cat(GL_TEXTURE0);
}

}  // namespace

void ForwardBackend::noteRestores() {
    if (driver_.restores() == restoresSeen_) return;
    restoresSeen_ = driver_.restores();
    synced_ = false;
    lightingSynced_ = false;
    currentSynced_ = false;
}

void ForwardBackend::loadMatrices(const glm::mat4& modelview, const glm::mat4& projection) {
    noteRestores();
    Driver& d = driverEntries();
    auto* mode = d.matrixMode.get();
    auto* load = d.loadMatrixf.get();
    if (!mode || !load) return;
    if (!synced_ || std::memcmp(&projection, &last_.projection, sizeof(glm::mat4)) != 0) {
        mode(GL_PROJECTION);
        load(&projection[0][0]);
        last_.projection = projection;
        projectionGeneration_ = 0;  // a draw's matrix: the sync that follows compares
    }
    if (!synced_ || std::memcmp(&modelview, &last_.modelview, sizeof(glm::mat4)) != 0) {
        mode(GL_MODELVIEW);
        load(&modelview[0][0]);
        last_.modelview = modelview;
        modelviewGeneration_ = 0;
    }
    mode(GL_MODELVIEW);
}

namespace {

void setEnabled(Driver& d, GLenum cap, bool on) { (on ? d.enable : d.disable).get()(cap); }

// A state generation that moved since the driver was given `known` (0: unknown, either side).
bool moved(std::uint64_t generation, std::uint64_t known) { return generation == 0 || generation != known; }

}  // namespace

void ForwardBackend::sync(const DriverSync& s) {
    noteRestores();
    Driver& d = driverEntries();
    if (!synced_ || moved(s.modelviewGeneration, modelviewGeneration_) ||
        moved(s.projectionGeneration, projectionGeneration_)) {
        loadMatrices(s.modelview, s.projection);
        modelviewGeneration_ = s.modelviewGeneration;
        projectionGeneration_ = s.projectionGeneration;
    }
    // Each texture unit's matrix, the driver's unit selection put back.
    bool selected = false;
    for (std::size_t u = 0; u < s.textures.size(); ++u) {
        if (synced_ && !moved(s.textureGenerations[u], textureGenerations_[u])) continue;
        textureGenerations_[u] = s.textureGenerations[u];
        if (synced_ && std::memcmp(&s.textures[u], &last_.textures[u], sizeof(glm::mat4)) == 0) continue;
        auto* mode = d.matrixMode.get();
        if (!mode) break;
        if (auto* at = d.activeTexture.get()) at(GL_TEXTURE0 + static_cast<GLenum>(u));
        else if (u > 0) break;
        selected = true;
        mode(GL_TEXTURE);
        d.loadMatrixf.get()(&s.textures[u][0][0]);
        mode(GL_MODELVIEW);
        last_.textures[u] = s.textures[u];
    }
    if (selected) {
        if (auto* at = d.activeTexture.get()) at(s.activeTexture);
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
    if (!synced_ || s.shadeModel != last_.shadeModel) {
        if (auto* f = d.shadeModel.get()) f(s.shadeModel);
        last_.shadeModel = s.shadeModel;
    }
    if (d.enable.get() && d.disable.get()) {
        if (!synced_ || s.normalize != last_.normalize) setEnabled(d, GL_NORMALIZE, last_.normalize = s.normalize);
        if (!synced_ || s.rescaleNormal != last_.rescaleNormal)
            setEnabled(d, GL_RESCALE_NORMAL, last_.rescaleNormal = s.rescaleNormal);
        if (!synced_ || s.colorSum != last_.colorSum) setEnabled(d, GL_COLOR_SUM, last_.colorSum = s.colorSum);
    }
    if (!synced_ || !currentSynced_ || s.color != last_.color) {
        if (auto* f = d.color4fv.get()) f(&s.color[0]);
        last_.color = s.color;
    }
    if (!synced_ || !currentSynced_ || s.secondaryColor != last_.secondaryColor) {
        if (auto* f = d.secondaryColor3fv.get()) f(&s.secondaryColor[0]);
        last_.secondaryColor = s.secondaryColor;
    }
    if (!synced_ || !currentSynced_ || s.normal != last_.normal) {
        if (auto* f = d.normal3fv.get()) f(&s.normal[0]);
        last_.normal = s.normal;
    }
    for (std::size_t u = 0; u < s.texCoords.size(); ++u) {
        if (synced_ && currentSynced_ && s.texCoords[u] == last_.texCoords[u]) continue;
        if (u == 0) {
            if (auto* f = d.texCoord4fv.get()) f(&s.texCoords[0][0]);
        } else if (auto* f = d.multiTexCoord4fv.get()) {
            f(GL_TEXTURE0 + static_cast<GLenum>(u), &s.texCoords[u][0]);
        }
        last_.texCoords[u] = s.texCoords[u];
    }
    if (!synced_ || !currentSynced_ || s.fogCoord != last_.fogCoord) {
        if (auto* f = d.fogCoordf.get()) f(s.fogCoord);
        last_.fogCoord = s.fogCoord;
    }
    if (!synced_ || !currentSynced_ || s.edgeFlag != last_.edgeFlag) {
        if (auto* f = d.edgeFlag.get()) f(s.edgeFlag ? GL_TRUE : GL_FALSE);
        last_.edgeFlag = s.edgeFlag;
    }
    if (s.lighting) syncLighting(*s.lighting, s.lightingGeneration);
    synced_ = true;
    currentSynced_ = true;
}

// NOTE: the positions and spot directions are eye-space values already: they are given with an
// identity modelview, so that the driver stores them unchanged.
void ForwardBackend::syncLighting(const DriverLighting& l, std::uint64_t generation) {
    Driver& d = driverEntries();
    if (lightingSynced_ && !moved(generation, lightingGeneration_)) return;
    lightingGeneration_ = generation;
    if (lightingSynced_ && l == lastLighting_) return;
    if (!d.lightfv.get() || !d.lightf.get() || !d.materialfv.get() || !d.materialf.get() || !d.lightModelfv.get() ||
        !d.lightModeli.get() || !d.matrixMode.get() || !d.loadMatrixf.get())
        return;
    const glm::mat4 identity(1.0f);
    d.matrixMode.get()(GL_MODELVIEW);
    d.loadMatrixf.get()(&identity[0][0]);
    for (int i = 0; i < 8; ++i) {
        const DriverLight& L = l.lights[static_cast<std::size_t>(i)];
        if (lightingSynced_ && L == lastLighting_.lights[static_cast<std::size_t>(i)]) continue;
        const GLenum light = GL_LIGHT0 + static_cast<GLenum>(i);
        d.lightfv.get()(light, GL_AMBIENT, &L.ambient[0]);
        d.lightfv.get()(light, GL_DIFFUSE, &L.diffuse[0]);
        d.lightfv.get()(light, GL_SPECULAR, &L.specular[0]);
        d.lightfv.get()(light, GL_POSITION, &L.position[0]);
        d.lightfv.get()(light, GL_SPOT_DIRECTION, &L.spotDirection[0]);
        d.lightf.get()(light, GL_SPOT_EXPONENT, L.spotExponent);
        d.lightf.get()(light, GL_SPOT_CUTOFF, L.spotCutoff);
        d.lightf.get()(light, GL_CONSTANT_ATTENUATION, L.constant);
        d.lightf.get()(light, GL_LINEAR_ATTENUATION, L.linear);
        d.lightf.get()(light, GL_QUADRATIC_ATTENUATION, L.quadratic);
    }
    d.loadMatrixf.get()(&last_.modelview[0][0]);
    for (int f = 0; f < 2; ++f) {
        const DriverMaterial& m = l.material[static_cast<std::size_t>(f)];
        if (lightingSynced_ && m == lastLighting_.material[static_cast<std::size_t>(f)]) continue;
        const GLenum face = f == 0 ? GL_FRONT : GL_BACK;
        d.materialfv.get()(face, GL_AMBIENT, &m.ambient[0]);
        d.materialfv.get()(face, GL_DIFFUSE, &m.diffuse[0]);
        d.materialfv.get()(face, GL_SPECULAR, &m.specular[0]);
        d.materialfv.get()(face, GL_EMISSION, &m.emission[0]);
        d.materialf.get()(face, GL_SHININESS, m.shininess);
    }
    d.lightModelfv.get()(GL_LIGHT_MODEL_AMBIENT, &l.modelAmbient[0]);
    d.lightModeli.get()(GL_LIGHT_MODEL_LOCAL_VIEWER, l.localViewer ? 1 : 0);
    d.lightModeli.get()(GL_LIGHT_MODEL_TWO_SIDE, l.twoSide ? 1 : 0);
    d.lightModeli.get()(GL_LIGHT_MODEL_COLOR_CONTROL, static_cast<GLint>(l.colorControl));
    lastLighting_ = l;
    lightingSynced_ = true;
}

void ForwardBackend::drawPrimitives(const PrimitiveBatch& batch) {
    Driver& d = driverEntries();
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
        if (batch.extras && batch.extras->mask) extraArrays(dr, batch);
        dr.drawArrays.get()(batch.primitive, 0, static_cast<GLsizei>(batch.size()));
    });
}

bool ForwardBackend::drawsDirect() const {
    Driver& d = driverEntries();
    return d.drawArrays.get() && d.pushClientAttrib.get() && d.popClientAttrib.get() && d.colorPointer.get() &&
           d.enableClientState.get() && d.disableClientState.get() && d.edgeFlag.get() &&
           d.secondaryColorPointer.get() && d.secondaryColor3fv.get() && d.color4fv.get() && d.isEnabled.get() &&
           d.enable.get() && d.disable.get();
}

namespace {

// A client pointer whose element `first` is `p` (integer arithmetic: the driver reads elements
// first … first + count − 1 only, all inside the array at p).
const void* rebased(const float* p, std::size_t first) {
    return reinterpret_cast<const void*>(reinterpret_cast<std::uintptr_t>(p) - first * 4 * sizeof(float));
}

}  // namespace

// NOTE: every array but the colors is the program's own, as the driver holds it: a draw costs the
// driver what the program's own draw would, less its lighting.
void ForwardBackend::drawDirect(const DirectDraw& draw) {
    Driver& d = driverEntries();
    if (draw.count == 0 || !drawsDirect()) return;
    loadMatrices(draw.modelview, draw.projection);
    d.pushClientAttrib.get()(GL_CLIENT_VERTEX_ARRAY_BIT);
    if (auto* bind = d.bindBuffer.get()) bind(GL_ARRAY_BUFFER, 0);
    GLboolean colorSumWas = GL_FALSE;
    if (draw.separateSpecular) {
        colorSumWas = d.isEnabled.get()(GL_COLOR_SUM);
        if (!colorSumWas) d.enable.get()(GL_COLOR_SUM);
    }
    d.enableClientState.get()(GL_COLOR_ARRAY);
    d.colorPointer.get()(4, GL_FLOAT, 0, rebased(draw.color, draw.first));
    if (draw.secondaryColor) {
        d.enableClientState.get()(GL_SECONDARY_COLOR_ARRAY);
        d.secondaryColorPointer.get()(3, GL_FLOAT, 4 * sizeof(float), rebased(draw.secondaryColor, draw.first));
    } else {
        d.disableClientState.get()(GL_SECONDARY_COLOR_ARRAY);
        d.secondaryColor3fv.get()(&draw.sharedSecondary[0]);
    }
    if (draw.ignoreEdgeFlags) {
        d.disableClientState.get()(GL_EDGE_FLAG_ARRAY);
        d.edgeFlag.get()(GL_TRUE);
    }
    d.drawArrays.get()(draw.mode, static_cast<GLint>(draw.first), static_cast<GLsizei>(draw.count));
    if (draw.separateSpecular && !colorSumWas) d.disable.get()(GL_COLOR_SUM);
    d.popClientAttrib.get()();
    // The driver's current colors are undefined after a color array draw (GL 2.1 §2.8): put back
    // ours; the same for the edge flag.
    d.color4fv.get()(&last_.color[0]);
    d.secondaryColor3fv.get()(&last_.secondaryColor[0]);
    if (draw.ignoreEdgeFlags) d.edgeFlag.get()(draw.programEdgeFlag ? GL_TRUE : GL_FALSE);
}

}  // namespace glshim::backends
