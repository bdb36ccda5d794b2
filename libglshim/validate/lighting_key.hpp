// The LightingKey: the bools and enums of the lighting state that select kernel code (architecture: principle 1).
#pragma once

#include <cstdint>

namespace glshim::validate {

enum class LightKind : std::uint8_t { Directional = 0, Point = 1, Spot = 2 };
enum class NormalMode : std::uint8_t { Transform = 0, Rescale = 1, Normalize = 2 };
// Which material properties track the vertex color (GL_COLOR_MATERIAL), none when disabled.
enum class ColorMaterialMode : std::uint8_t { None = 0, Emission, Ambient, Diffuse, Specular, AmbientAndDiffuse };

// One light as the kernel sees it. Zero-initialised, no padding outside the bitfields.
struct LightKey {
    std::uint8_t kind = 0;  // LightKind
    std::uint8_t attenuationTrivial : 1 = 0;  // (k0,k1,k2) = (1,0,0) or directional: no distance
    std::uint8_t attenuationMayBeInfinite : 1 = 0;  // k0 == 0: spec notes §10 saturation rules needed
    std::uint8_t specularActive : 1 = 0;   // some side has a non-zero light × material specular
    std::uint8_t spotExponentZero : 1 = 0;  // 0^0 = 1: no power for the spot
    std::uint8_t reserved : 2 = 0;
};

struct LightingKey {
    std::uint8_t lightCount = 0;  // enabled lights that contribute (dark lights are dropped)
    LightKey lights[8]{};
    std::uint8_t localViewer : 1 = 0;
    std::uint8_t twoSided : 1 = 0;
    std::uint8_t separateSpecular : 1 = 0;
    std::uint8_t affineModelview : 1 = 0;  // last row (0,0,0,1): eye w = object w
    std::uint8_t needEyePosition : 1 = 0;  // a positional light or a local viewer
    std::uint8_t fast : 1 = 0;             // GLSHIM_PRECISION=fast (float lanes, approximations)
    std::uint8_t reserved : 2 = 0;
    std::uint8_t normalMode = 0;         // NormalMode
    std::uint8_t colorMaterial[2] = {0, 0};  // ColorMaterialMode per side

    // A stable 64-bit summary for statistics and caches.
    std::uint64_t hash() const {
        std::uint64_t h = 1469598103934665603ull;
        auto mix = [&h](std::uint64_t v) { h = (h ^ v) * 1099511628211ull; };
        mix(lightCount);
        for (const LightKey& l : lights)
            mix(static_cast<std::uint64_t>(l.kind) | (static_cast<std::uint64_t>(l.attenuationTrivial) << 2) |
                (static_cast<std::uint64_t>(l.attenuationMayBeInfinite) << 3) |
                (static_cast<std::uint64_t>(l.specularActive) << 4) | (static_cast<std::uint64_t>(l.spotExponentZero) << 5));
        mix(static_cast<std::uint64_t>(localViewer) | (static_cast<std::uint64_t>(twoSided) << 1) |
            (static_cast<std::uint64_t>(separateSpecular) << 2) | (static_cast<std::uint64_t>(affineModelview) << 3) |
            (static_cast<std::uint64_t>(needEyePosition) << 4) | (static_cast<std::uint64_t>(fast) << 5));
        mix(normalMode);
        mix(colorMaterial[0] | (static_cast<std::uint64_t>(colorMaterial[1]) << 8));
        return h;
    }
};

}  // namespace glshim::validate
