// API lighting state exactly as glGet returns it (GL 2.1 §2.14, Tables 2.10, 6.5, 6.10–6.14).
#pragma once

#include <GL/gl.h>

#include <array>
#include <cstring>
#include <type_traits>

#include <glm/glm.hpp>

namespace glshim::state {

inline constexpr int kMaxLights = 8;

struct Light {
    glm::vec4 ambient{0.0f, 0.0f, 0.0f, 1.0f};
    glm::vec4 diffuse{0.0f, 0.0f, 0.0f, 1.0f};
    glm::vec4 specular{0.0f, 0.0f, 0.0f, 1.0f};
    glm::vec4 position{0.0f, 0.0f, 1.0f, 0.0f};  // eye space, as M·P at call time, not divided by w
    glm::vec3 spotDirection{0.0f, 0.0f, -1.0f};  // eye space, M_u·d at call time, unnormalized
    float spotExponent = 0.0f;
    float spotCutoff = 180.0f;
    float constantAttenuation = 1.0f;
    float linearAttenuation = 0.0f;
    float quadraticAttenuation = 0.0f;
    bool operator==(const Light&) const = default;
};

struct Material {
    glm::vec4 ambient{0.2f, 0.2f, 0.2f, 1.0f};
    glm::vec4 diffuse{0.8f, 0.8f, 0.8f, 1.0f};
    glm::vec4 specular{0.0f, 0.0f, 0.0f, 1.0f};
    glm::vec4 emission{0.0f, 0.0f, 0.0f, 1.0f};
    float shininess = 0.0f;
    glm::vec3 colorIndexes{0.0f, 1.0f, 1.0f};
    bool operator==(const Material&) const = default;
};

// Bits of the material properties, for color-material tracking masks.
enum MaterialBit : unsigned {
    kMatAmbient = 1u << 0,
    kMatDiffuse = 1u << 1,
    kMatSpecular = 1u << 2,
    kMatEmission = 1u << 3,
};

// Everything GL_LIGHTING_BIT saves (Table 6.10–6.12 "lighting" rows), enables included.
struct LightingGroup {
    std::array<Light, kMaxLights> lights = initialLights();
    std::array<bool, kMaxLights> lightEnabled{};
    std::array<Material, 2> material{};  // [0] front, [1] back
    glm::vec4 modelAmbient{0.2f, 0.2f, 0.2f, 1.0f};
    bool localViewer = false;
    bool twoSide = false;
    GLenum colorControl = GL_SINGLE_COLOR;
    GLenum colorMaterialFace = GL_FRONT_AND_BACK;
    GLenum colorMaterialMode = GL_AMBIENT_AND_DIFFUSE;
    bool colorMaterialEnabled = false;
    bool lightingEnabled = false;
    GLenum shadeModel = GL_SMOOTH;
    bool operator==(const LightingGroup&) const = default;

    static std::array<Light, kMaxLights> initialLights() {
        std::array<Light, kMaxLights> l{};
        l[0].diffuse = glm::vec4(1.0f);
        l[0].specular = glm::vec4(1.0f);
        return l;
    }
};

// Bitwise equality of float state (−0 is not 0; a NaN equals its own bits): setters return early
// only when what they would store is there already, bit for bit. For types of floats alone.
template <typename T>
bool sameBits(const T& a, const T& b) {
    static_assert(sizeof(T) % sizeof(float) == 0);
    return std::memcmp(&a, &b, sizeof(T)) == 0;
}
static_assert(sizeof(Light) == 24 * sizeof(float) && sizeof(Material) == 20 * sizeof(float),
              "Light and Material hold floats alone (no padding for sameBits to read)");

inline bool sameBits(const LightingGroup& a, const LightingGroup& b) {
    return sameBits(a.lights, b.lights) && a.lightEnabled == b.lightEnabled && sameBits(a.material, b.material) &&
           sameBits(a.modelAmbient, b.modelAmbient) && a.localViewer == b.localViewer && a.twoSide == b.twoSide &&
           a.colorControl == b.colorControl && a.colorMaterialFace == b.colorMaterialFace &&
           a.colorMaterialMode == b.colorMaterialMode && a.colorMaterialEnabled == b.colorMaterialEnabled &&
           a.lightingEnabled == b.lightingEnabled && a.shadeModel == b.shadeModel;
}

// Which material properties of which faces color material replaces (spec notes §3), as masks per
// face ([0] front, [1] back). Zero masks when tracking is disabled.
struct ColorMaterialMasks {
    unsigned face[2] = {0, 0};
};

inline unsigned colorMaterialModeBits(GLenum mode) {
    switch (mode) {
        case GL_EMISSION: return kMatEmission;
        case GL_AMBIENT: return kMatAmbient;
        case GL_DIFFUSE: return kMatDiffuse;
        case GL_SPECULAR: return kMatSpecular;
        case GL_AMBIENT_AND_DIFFUSE: return kMatAmbient | kMatDiffuse;
        default: return 0;
    }
}

inline ColorMaterialMasks colorMaterialMasks(const LightingGroup& g) {
    ColorMaterialMasks m;
    if (!g.colorMaterialEnabled) return m;
    const unsigned bits = colorMaterialModeBits(g.colorMaterialMode);
    if (g.colorMaterialFace == GL_FRONT || g.colorMaterialFace == GL_FRONT_AND_BACK) m.face[0] = bits;
    if (g.colorMaterialFace == GL_BACK || g.colorMaterialFace == GL_FRONT_AND_BACK) m.face[1] = bits;
    return m;
}

// Whether writing color c into the properties selected by bits would change any of them.
inline bool materialColorChanges(const Material& m, unsigned bits, const glm::vec4& c) {
    return ((bits & kMatAmbient) && !sameBits(m.ambient, c)) || ((bits & kMatDiffuse) && !sameBits(m.diffuse, c)) ||
           ((bits & kMatSpecular) && !sameBits(m.specular, c)) || ((bits & kMatEmission) && !sameBits(m.emission, c));
}

// Writes color c into the properties selected by bits.
inline void applyMaterialColor(Material& m, unsigned bits, const glm::vec4& c) {
    if (bits & kMatAmbient) m.ambient = c;
    if (bits & kMatDiffuse) m.diffuse = c;
    if (bits & kMatSpecular) m.specular = c;
    if (bits & kMatEmission) m.emission = c;
}

}  // namespace glshim::state
