// Which vertex attributes a value sets, as bits: current values written, recorded or array-sourced attributes (GL 2.1 §2.7).
#pragma once

namespace glshim::state {

// The attributes besides the position a vertex takes from the current values (GL 2.1 §2.7), as
// bits: which ones a recorded vertex or an array sets, and which current values were written since
// the pipeline last sampled them.
enum VertexAttribBits : unsigned {
    kAttrNormal = 1u << 0,
    kAttrColor = 1u << 1,
    kAttrSecondaryColor = 1u << 2,
    kAttrTexCoord = 1u << 3,
    kAttrEdgeFlag = 1u << 4,
};
inline constexpr unsigned kAllVertexAttribs = kAttrNormal | kAttrColor | kAttrSecondaryColor | kAttrTexCoord | kAttrEdgeFlag;
// The attributes glshim carries for the driver but never lights (backends::ExtraAttributes): the
// fog coordinate and the texture coordinates of units 1 … 7.
inline constexpr unsigned kAttrFogCoord = 1u << 5;
inline constexpr unsigned kAttrUnitTexCoord1 = 1u << 6;
inline constexpr unsigned kExtraAttribs = 0xFFu << 5;
inline constexpr unsigned unitTexCoordBit(unsigned unit) { return kAttrUnitTexCoord1 << (unit - 1); }

}  // namespace glshim::state
