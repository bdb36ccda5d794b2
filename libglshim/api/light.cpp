// glLight*, glGetLight*, glLightModel*: GL 2.1 §2.14.2, §6.1.3, with spec notes §5 errors and §10 rules.
#include <type_traits>

#include <glm/glm.hpp>

#include "api/common.hpp"
#include "api/lists.hpp"

namespace glshim::api {
namespace {

int lightIndex(GLenum light) {
    if (light < GL_LIGHT0 || light >= GL_LIGHT0 + state::kMaxLights) return -1;
    return static_cast<int>(light - GL_LIGHT0);
}

// Number of values a light pname takes, or 0 if it is not a light pname.
int lightPnameSize(GLenum pname) {
    switch (pname) {
        case GL_AMBIENT:
        case GL_DIFFUSE:
        case GL_SPECULAR:
        case GL_POSITION: return 4;
        case GL_SPOT_DIRECTION: return 3;
        case GL_SPOT_EXPONENT:
        case GL_SPOT_CUTOFF:
        case GL_CONSTANT_ATTENUATION:
        case GL_LINEAR_ATTENUATION:
        case GL_QUADRATIC_ATTENUATION: return 1;
        default: return 0;
    }
}

bool isColorPname(GLenum pname) { return pname == GL_AMBIENT || pname == GL_DIFFUSE || pname == GL_SPECULAR; }

int lightModelSize(GLenum pname) { return pname == GL_LIGHT_MODEL_AMBIENT ? 4 : 1; }

// Validates light and pname; returns the light index or −1 after recording the error.
int checkLight(Context* c, GLenum light, GLenum pname, bool scalar) {
    const int i = lightIndex(light);
    const int n = lightPnameSize(pname);
    if (i < 0 || n == 0 || (scalar && n != 1)) {
        c->setError(GL_INVALID_ENUM);
        return -1;
    }
    return i;
}

// Stores already-converted values (Table 2.10 ranges; NaN passes, as spec notes §10 says); an
// equal value leaves the lighting group unmarked.
void storeLight(Context* c, int i, GLenum pname, const float* p) {
    const auto li = static_cast<std::size_t>(i);
    state::Light L = c->lighting().lights[li];
    switch (pname) {
        case GL_SPOT_EXPONENT:
            if (p[0] < 0.0f || p[0] > 128.0f) return c->setError(GL_INVALID_VALUE);
            L.spotExponent = p[0];
            break;
        case GL_SPOT_CUTOFF:
            if ((p[0] < 0.0f || p[0] > 90.0f) && p[0] != 180.0f) return c->setError(GL_INVALID_VALUE);
            L.spotCutoff = p[0];
            break;
        case GL_CONSTANT_ATTENUATION:
        case GL_LINEAR_ATTENUATION:
        case GL_QUADRATIC_ATTENUATION:
            if (p[0] < 0.0f) return c->setError(GL_INVALID_VALUE);
            (pname == GL_CONSTANT_ATTENUATION ? L.constantAttenuation
             : pname == GL_LINEAR_ATTENUATION ? L.linearAttenuation
                                              : L.quadraticAttenuation) = p[0];
            break;
        case GL_AMBIENT: L.ambient = glm::vec4(p[0], p[1], p[2], p[3]); break;
        case GL_DIFFUSE: L.diffuse = glm::vec4(p[0], p[1], p[2], p[3]); break;
        case GL_SPECULAR: L.specular = glm::vec4(p[0], p[1], p[2], p[3]); break;
        case GL_POSITION: {
            // NOTE: snapshot in eye space with the modelview current now (GL 2.1 §2.14.2); not
            // divided by w.
            const glm::dmat4 M(c->modelview.top());
            L.position = glm::vec4(M * glm::dvec4(p[0], p[1], p[2], p[3]));
            break;
        }
        case GL_SPOT_DIRECTION: {
            // NOTE: the upper 3×3 of M, not the inverse transpose; stored unnormalized.
            const glm::dmat3 Mu(glm::dmat4(c->modelview.top()));
            L.spotDirection = glm::vec3(Mu * glm::dvec3(p[0], p[1], p[2]));
            break;
        }
        default: return;
    }
    if (!state::sameBits(L, c->lighting().lights[li])) c->editLighting().lights[li] = L;
}

void lightv(GLenum light, GLenum pname, const float* p, bool scalar) {
    const support::NonStopFloatingPoint nonStop;  // no FP trap inside glshim (support/fp_env.hpp)
    Context* c = ctxOutsideBeginEnd();
    if (!c) return;
    const int i = checkLight(c, light, pname, scalar);
    if (i < 0) return;
    if (!p) return c->setError(GL_INVALID_VALUE);
    storeLight(c, i, pname, p);
}

void lightiv(GLenum light, GLenum pname, const GLint* p, bool scalar) {
    const support::NonStopFloatingPoint nonStop;
    Context* c = ctxOutsideBeginEnd();
    if (!c) return;
    const int i = checkLight(c, light, pname, scalar);
    if (i < 0) return;
    if (!p) return c->setError(GL_INVALID_VALUE);
    float f[4] = {0, 0, 0, 0};
    const int n = lightPnameSize(pname);
    for (int k = 0; k < n; ++k) f[k] = isColorPname(pname) ? signedToFloat(p[k]) : static_cast<float>(p[k]);
    storeLight(c, i, pname, f);
}

// Reads a light parameter as floats; returns the count.
int readLight(const state::Light& L, GLenum pname, float* out) {
    auto put = [&](const float* v, int n) {
        for (int k = 0; k < n; ++k) out[k] = v[k];
        return n;
    };
    switch (pname) {
        case GL_AMBIENT: return put(&L.ambient[0], 4);
        case GL_DIFFUSE: return put(&L.diffuse[0], 4);
        case GL_SPECULAR: return put(&L.specular[0], 4);
        case GL_POSITION: return put(&L.position[0], 4);
        case GL_SPOT_DIRECTION: return put(&L.spotDirection[0], 3);
        case GL_SPOT_EXPONENT: return put(&L.spotExponent, 1);
        case GL_SPOT_CUTOFF: return put(&L.spotCutoff, 1);
        case GL_CONSTANT_ATTENUATION: return put(&L.constantAttenuation, 1);
        case GL_LINEAR_ATTENUATION: return put(&L.linearAttenuation, 1);
        case GL_QUADRATIC_ATTENUATION: return put(&L.quadraticAttenuation, 1);
        default: return 0;
    }
}

template <typename T>
void getLight(GLenum light, GLenum pname, T* out) {
    const support::NonStopFloatingPoint nonStop;  // widening a stored signaling NaN raises invalid
    Context* c = ctxOutsideBeginEnd();
    if (!c) return;
    const int i = checkLight(c, light, pname, false);
    if (i < 0) return;
    if (!out) return c->setError(GL_INVALID_VALUE);
    float v[4];
    const int n = readLight(c->lighting().lights[static_cast<std::size_t>(i)], pname, v);
    for (int k = 0; k < n; ++k) {
        if constexpr (std::is_same_v<T, GLint>)
            out[k] = isColorPname(pname) ? colorToInt(v[k]) : roundToInt(v[k]);
        else
            out[k] = v[k];
    }
}

// glLightModel (GL 2.1 §2.14.2): values already converted; `isInt` selects the color conversion.
void lightModel(GLenum pname, const void* params, bool scalar, bool isInt) {
    const support::NonStopFloatingPoint nonStop;
    Context* c = ctxOutsideBeginEnd();
    if (!c) return;
    const bool known = pname == GL_LIGHT_MODEL_AMBIENT || pname == GL_LIGHT_MODEL_LOCAL_VIEWER ||
                       pname == GL_LIGHT_MODEL_TWO_SIDE || pname == GL_LIGHT_MODEL_COLOR_CONTROL;
    if (!known || (scalar && pname == GL_LIGHT_MODEL_AMBIENT)) return c->setError(GL_INVALID_ENUM);
    if (!params) return c->setError(GL_INVALID_VALUE);
    const auto* fp = static_cast<const GLfloat*>(params);
    const auto* ip = static_cast<const GLint*>(params);
    const state::LightingGroup& g = c->lighting();
    switch (pname) {
        case GL_LIGHT_MODEL_AMBIENT: {
            glm::vec4 a;
            for (int k = 0; k < 4; ++k) a[k] = isInt ? signedToFloat(ip[k]) : fp[k];
            if (!state::sameBits(a, g.modelAmbient)) c->editLighting().modelAmbient = a;
            return;
        }
        case GL_LIGHT_MODEL_LOCAL_VIEWER: {
            const bool v = isInt ? ip[0] != 0 : fp[0] != 0.0f;
            if (v != g.localViewer) c->editLighting().localViewer = v;
            return;
        }
        case GL_LIGHT_MODEL_TWO_SIDE: {
            const bool v = isInt ? ip[0] != 0 : fp[0] != 0.0f;
            if (v != g.twoSide) c->editLighting().twoSide = v;
            return;
        }
        case GL_LIGHT_MODEL_COLOR_CONTROL: {
            const double v = isInt ? static_cast<double>(ip[0]) : static_cast<double>(fp[0]);
            GLenum control = 0;
            if (v == GL_SINGLE_COLOR)
                control = GL_SINGLE_COLOR;
            else if (v == GL_SEPARATE_SPECULAR_COLOR)
                control = GL_SEPARATE_SPECULAR_COLOR;
            else
                return c->setError(GL_INVALID_ENUM);
            if (control != g.colorControl) c->editLighting().colorControl = control;
            return;
        }
        default: return;
    }
}

}  // namespace
}  // namespace glshim::api

using namespace glshim::api;

GLSHIM_EXPORT void glLightf(GLenum light, GLenum pname, GLfloat param) {
    GLSHIM_ENTRY(glLightf, light, pname, param);
    GLSHIM_COMPILE(glLightf(light, pname, param));
    lightv(light, pname, &param, true); }
GLSHIM_EXPORT void glLighti(GLenum light, GLenum pname, GLint param) {
    GLSHIM_ENTRY(glLighti, light, pname, param);
    GLSHIM_COMPILE(glLighti(light, pname, param));
    lightiv(light, pname, &param, true); }
GLSHIM_EXPORT void glLightfv(GLenum light, GLenum pname, const GLfloat* params) {
    GLSHIM_ENTRY(glLightfv, light, pname, params);
    GLSHIM_COMPILE_V(GLfloat, 4, lightPnameSize(pname), params, glLightfv(light, pname, P_));
    lightv(light, pname, params, false); }
GLSHIM_EXPORT void glLightiv(GLenum light, GLenum pname, const GLint* params) {
    GLSHIM_ENTRY(glLightiv, light, pname, params);
    GLSHIM_COMPILE_V(GLint, 4, lightPnameSize(pname), params, glLightiv(light, pname, P_));
    lightiv(light, pname, params, false); }
GLSHIM_EXPORT void glGetLightfv(GLenum light, GLenum pname, GLfloat* params) {
    GLSHIM_ENTRY(glGetLightfv, light, pname, params);
    getLight(light, pname, params);
}
GLSHIM_EXPORT void glGetLightiv(GLenum light, GLenum pname, GLint* params) {
    GLSHIM_ENTRY(glGetLightiv, light, pname, params);
    getLight(light, pname, params);
}

GLSHIM_EXPORT void glLightModelf(GLenum pname, GLfloat param) {
    GLSHIM_ENTRY(glLightModelf, pname, param);
    GLSHIM_COMPILE(glLightModelf(pname, param));
    lightModel(pname, &param, true, false); }
GLSHIM_EXPORT void glLightModeli(GLenum pname, GLint param) {
    GLSHIM_ENTRY(glLightModeli, pname, param);
    GLSHIM_COMPILE(glLightModeli(pname, param));
    lightModel(pname, &param, true, true); }
GLSHIM_EXPORT void glLightModelfv(GLenum pname, const GLfloat* params) {
    GLSHIM_ENTRY(glLightModelfv, pname, params);
    GLSHIM_COMPILE_V(GLfloat, 4, lightModelSize(pname), params, glLightModelfv(pname, P_));
    lightModel(pname, params, false, false); }
GLSHIM_EXPORT void glLightModeliv(GLenum pname, const GLint* params) {
    GLSHIM_ENTRY(glLightModeliv, pname, params);
    GLSHIM_COMPILE_V(GLint, 4, lightModelSize(pname), params, glLightModeliv(pname, P_));
    lightModel(pname, params, false, true); }
