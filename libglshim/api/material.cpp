// glMaterial*, glGetMaterial*, glColorMaterial, glShadeModel: GL 2.1 §2.14.2–2.14.3, §2.14.7, §6.1.3.
#include <array>
#include <type_traits>

#include "api/common.hpp"
#include "api/lists.hpp"

namespace glshim::api {
namespace {

using state::Material;

// Faces a face enum selects: bit 0 front, bit 1 back; 0 if invalid.
unsigned faceBits(GLenum face) {
    switch (face) {
        case GL_FRONT: return 1u;
        case GL_BACK: return 2u;
        case GL_FRONT_AND_BACK: return 3u;
        default: return 0u;
    }
}

int materialPnameSize(GLenum pname) {
    switch (pname) {
        case GL_AMBIENT:
        case GL_DIFFUSE:
        case GL_SPECULAR:
        case GL_EMISSION:
        case GL_AMBIENT_AND_DIFFUSE: return 4;
        case GL_COLOR_INDEXES: return 3;
        case GL_SHININESS: return 1;
        default: return 0;
    }
}

bool isColorPname(GLenum pname) {
    return pname == GL_AMBIENT || pname == GL_DIFFUSE || pname == GL_SPECULAR || pname == GL_EMISSION ||
           pname == GL_AMBIENT_AND_DIFFUSE;
}

unsigned pnameBits(GLenum pname) {
    switch (pname) {
        case GL_AMBIENT: return state::kMatAmbient;
        case GL_DIFFUSE: return state::kMatDiffuse;
        case GL_SPECULAR: return state::kMatSpecular;
        case GL_EMISSION: return state::kMatEmission;
        case GL_AMBIENT_AND_DIFFUSE: return state::kMatAmbient | state::kMatDiffuse;
        default: return 0;
    }
}

void storeMaterial(Context* c, unsigned faces, GLenum pname, const float* p) {
    if (pname == GL_SHININESS && (p[0] < 0.0f || p[0] > 128.0f)) return c->setError(GL_INVALID_VALUE);
    const state::ColorMaterialMasks cm = state::colorMaterialMasks(c->lighting());
    std::array<Material, 2> next = c->lighting().material;
    for (unsigned f = 0; f < 2; ++f) {
        if (!(faces & (1u << f))) continue;
        Material& m = next[f];
        if (pname == GL_SHININESS) {
            m.shininess = p[0];
        } else if (pname == GL_COLOR_INDEXES) {
            m.colorIndexes = glm::vec3(p[0], p[1], p[2]);
        } else {
            // NOTE: a tracked property ignores glMaterial, silently (appendix B item 11).
            state::applyMaterialColor(m, pnameBits(pname) & ~cm.face[f], glm::vec4(p[0], p[1], p[2], p[3]));
        }
    }
    // The material it holds already: nothing changes, between Begin and End neither.
    if (state::sameBits(next, c->lighting().material)) return;
    // NOTE: between Begin and End the change applies from the next vertex on: light the
    // vertices specified so far with the old material first (never collapsed per batch).
    if (c->insideBeginEnd) c->pipeline.flushLighting(*c);
    c->passthroughMaterialDirty = c->passthroughBegin;  // a shader reads it from the next vertex on
    c->editLighting().material = next;
}

template <typename T>
void material(GLenum face, GLenum pname, const T* p, bool scalar) {
    const support::NonStopFloatingPoint nonStop;  // no FP trap inside glshim (support/fp_env.hpp)
    Context* c = ctx();  // legal between Begin and End (GL 2.1 §2.6.3)
    if (!c) return;
    const unsigned faces = faceBits(face);
    const int n = materialPnameSize(pname);
    if (!faces || n == 0 || (scalar && pname != GL_SHININESS)) return c->setError(GL_INVALID_ENUM);
    if (!p) return c->setError(GL_INVALID_VALUE);
    float f[4] = {0, 0, 0, 0};
    for (int k = 0; k < n; ++k) {
        if constexpr (std::is_same_v<T, GLint>)
            f[k] = isColorPname(pname) ? signedToFloat(p[k]) : static_cast<float>(p[k]);
        else
            f[k] = p[k];
    }
    storeMaterial(c, faces, pname, f);
}

template <typename T>
void getMaterial(GLenum face, GLenum pname, T* out) {
    const support::NonStopFloatingPoint nonStop;  // widening a stored signaling NaN raises invalid
    Context* c = ctxOutsideBeginEnd();
    if (!c) return;
    if ((face != GL_FRONT && face != GL_BACK) || materialPnameSize(pname) == 0 || pname == GL_AMBIENT_AND_DIFFUSE)
        return c->setError(GL_INVALID_ENUM);
    if (!out) return c->setError(GL_INVALID_VALUE);
    const Material& m = c->lighting().material[face == GL_FRONT ? 0 : 1];
    const float* v = nullptr;
    int n = 4;
    switch (pname) {
        case GL_AMBIENT: v = &m.ambient[0]; break;
        case GL_DIFFUSE: v = &m.diffuse[0]; break;
        case GL_SPECULAR: v = &m.specular[0]; break;
        case GL_EMISSION: v = &m.emission[0]; break;
        case GL_SHININESS: v = &m.shininess; n = 1; break;
        default: v = &m.colorIndexes[0]; n = 3; break;
    }
    for (int k = 0; k < n; ++k) {
        if constexpr (std::is_same_v<T, GLint>)
            out[k] = isColorPname(pname) ? colorToInt(v[k]) : roundToInt(v[k]);
        else
            out[k] = v[k];
    }
}

}  // namespace

// Copies the current color into the tracked material properties (GL 2.1 §2.14.3).
void applyColorMaterial(Context& c) {
    const state::ColorMaterialMasks cm = state::colorMaterialMasks(c.lighting());
    const std::array<Material, 2>& m = c.lighting().material;
    if (!state::materialColorChanges(m[0], cm.face[0], c.current.color) &&
        !state::materialColorChanges(m[1], cm.face[1], c.current.color))
        return;  // the tracked properties hold the color already
    state::LightingGroup& g = c.editLighting();
    state::applyMaterialColor(g.material[0], cm.face[0], c.current.color);
    state::applyMaterialColor(g.material[1], cm.face[1], c.current.color);
    if (c.passthroughBegin) c.passthroughMaterialDirty = true;
}

}  // namespace glshim::api

using namespace glshim::api;

GLSHIM_EXPORT void glMaterialf(GLenum face, GLenum pname, GLfloat param) {
    GLSHIM_ENTRY(glMaterialf, face, pname, param);
    GLSHIM_COMPILE(glMaterialf(face, pname, param));
    material(face, pname, &param, true); }
GLSHIM_EXPORT void glMateriali(GLenum face, GLenum pname, GLint param) {
    GLSHIM_ENTRY(glMateriali, face, pname, param);
    GLSHIM_COMPILE(glMateriali(face, pname, param));
    material(face, pname, &param, true); }
GLSHIM_EXPORT void glMaterialfv(GLenum face, GLenum pname, const GLfloat* params) {
    GLSHIM_ENTRY(glMaterialfv, face, pname, params);
    GLSHIM_COMPILE_V(GLfloat, 4, materialPnameSize(pname), params, glMaterialfv(face, pname, P_));
    material(face, pname, params, false); }
GLSHIM_EXPORT void glMaterialiv(GLenum face, GLenum pname, const GLint* params) {
    GLSHIM_ENTRY(glMaterialiv, face, pname, params);
    GLSHIM_COMPILE_V(GLint, 4, materialPnameSize(pname), params, glMaterialiv(face, pname, P_));
    material(face, pname, params, false); }
GLSHIM_EXPORT void glGetMaterialfv(GLenum face, GLenum pname, GLfloat* params) {
    GLSHIM_ENTRY(glGetMaterialfv, face, pname, params);
    getMaterial(face, pname, params);
}
GLSHIM_EXPORT void glGetMaterialiv(GLenum face, GLenum pname, GLint* params) {
    GLSHIM_ENTRY(glGetMaterialiv, face, pname, params);
    getMaterial(face, pname, params);
}

GLSHIM_EXPORT void glColorMaterial(GLenum face, GLenum mode) {
    GLSHIM_ENTRY(glColorMaterial, face, mode);
    GLSHIM_COMPILE(glColorMaterial(face, mode));
    Context* c = ctxOutsideBeginEnd();
    if (!c) return;
    if (faceBits(face) == 0 || state::colorMaterialModeBits(mode) == 0) return c->setError(GL_INVALID_ENUM);
    if (face != c->lighting().colorMaterialFace || mode != c->lighting().colorMaterialMode) {
        state::LightingGroup& g = c->editLighting();
        g.colorMaterialFace = face;
        g.colorMaterialMode = mode;
    }
    // NOTE: takes effect at once while tracking is enabled (GL 2.1 §2.14.3).
    if (c->lighting().colorMaterialEnabled) applyColorMaterial(*c);
}

GLSHIM_EXPORT void glShadeModel(GLenum mode) {
    GLSHIM_ENTRY(glShadeModel, mode);
    GLSHIM_COMPILE(glShadeModel(mode));
    Context* c = ctxOutsideBeginEnd();
    if (!c) return;
    if (mode != GL_FLAT && mode != GL_SMOOTH) return c->setError(GL_INVALID_ENUM);
    if (mode != c->lighting().shadeModel) c->editLighting().shadeModel = mode;
}
