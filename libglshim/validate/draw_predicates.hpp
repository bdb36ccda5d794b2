// What a draw's lighting state means for assembly and the backends, derived once from the GL enums (GL 2.1 §2.14.1, §2.14.6–7, §3.9).
#pragma once

#include <GL/gl.h>

#include "state/lighting_state.hpp"

namespace glshim::validate {

// Geometry and the backends read these, never the enums they come from.
struct DrawPredicates {
    bool lit = false;  // GL_LIGHTING: glshim computes the colors
    // Lit with GL_LIGHT_MODEL_TWO_SIDE: back-facing primitives take the back colors (GL 2.1
    // §2.14.1), so faces matter.
    bool twoSided = false;
    // Lit with GL_SEPARATE_SPECULAR_COLOR: the evaluator computes secondary colors (GL 2.1
    // §2.14.1); unlit, secondary colors are the program's.
    bool litSecondary = false;
    // Secondary colors change the fragments (color sum, GL 2.1 §3.9): lit, the sum always
    // applies, GL_COLOR_SUM ignored, but the secondary color is (0, 0, 0) unless separate
    // specular; unlit, only with GL_COLOR_SUM.
    bool colorSum = false;
    bool localViewer = false;  // lit with GL_LIGHT_MODEL_LOCAL_VIEWER
    bool flat = false;         // GL_FLAT: each primitive takes its provoking vertex's colors (GL 2.1 §2.14.7)
};

inline DrawPredicates drawPredicates(const state::LightingGroup& g, bool colorSumEnabled) {
    DrawPredicates p;
    p.lit = g.lightingEnabled;
    p.twoSided = p.lit && g.twoSide;
    p.litSecondary = p.lit && g.colorControl == GL_SEPARATE_SPECULAR_COLOR;
    p.colorSum = p.lit ? p.litSecondary : colorSumEnabled;
    p.localViewer = p.lit && g.localViewer;
    p.flat = g.shadeModel == GL_FLAT;
    return p;
}

}  // namespace glshim::validate
