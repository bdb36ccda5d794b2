// What glshim_mesa_oracle writes and the Mesa tests read: the scene-results file layout
// (spec notes §10).
#pragma once

#include <cstdint>

namespace glshim::test::mesa {

// Results file: a header, then one record per scene, all little-endian (the same host writes and
// reads it). A value Mesa could not produce (a primitive clipped away, a singular modelview for
// the helper vertices of the back-facing triangle) is stored as NaN.
inline constexpr char kResultsMagic[8] = {'G', 'S', 'M', 'O', 'R', 'A', 'C', '1'};

struct ResultsHeader {
    char magic[8];
    std::uint32_t firstSeed;
    std::uint32_t sceneCount;
    std::uint32_t vertices;        // Options::vertices the scenes were generated with
    std::uint32_t allowEdgeCases;  // Options::allowEdgeCases
    std::uint32_t feedback;        // 1: primaries from feedback mode, 0: from rendering
};

// Per scene: this header, then vertexCount * kFloatsPerVertex floats.
struct SceneRecordHeader {
    std::uint32_t seed;
    std::uint32_t vertexCount;
};

// Per vertex, in this order: front primary RGBA, front secondary RGBA, back primary RGBA, back
// secondary RGBA (see MesaLighter for how each is obtained). Front colors come from GL_POINTS,
// back colors from a triangle that is back-facing in window space; with two-sided lighting off
// Mesa gives the triangle the front colors, which is also what glshim returns as its back colors.
inline constexpr int kFloatsPerVertex = 16;
inline constexpr int kFrontPrimary = 0;
inline constexpr int kFrontSecondary = 4;
inline constexpr int kBackPrimary = 8;
inline constexpr int kBackSecondary = 12;

}  // namespace glshim::test::mesa
