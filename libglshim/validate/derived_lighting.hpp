// Derived lighting: per-draw eye-space vectors, light × material products, base colors, cos cutoff (GL 2.1 §2.14.1).
#pragma once

#include <cstdint>

#include "validate/lighting_inputs.hpp"
#include "validate/lighting_key.hpp"

namespace glshim::validate {

// The numbers the batch kernels read, beside the LightingKey that selects the code. T is the
// lane type: double for GLSHIM_PRECISION=exact, float for fast.
template <typename T>
struct DerivedLightT {
    T position[3] = {0, 0, 0};   // positional: dehomogenized eye-space position
    T direction[3] = {0, 0, 0};  // directional: unit(P.xyz) = VP
    T halfVector[3] = {0, 0, 0};  // directional, infinite viewer: unit(VP + (0,0,1))
    T k0 = 1, k1 = 0, k2 = 0;
    T spotDirection[3] = {0, 0, 0};  // unit(ŝ), zero stays zero
    T cosCutoff = -1;                // in double, 90 → 0 exactly (spec notes §10)
    T spotExponent = 0;
    // Per side: light × material products (a_cm*a_cli, d_cm*d_cli, s_cm*s_cli); with color
    // material the light colors alone (the material factor comes per vertex). A directional
    // spot's constant spot factor is folded in.
    T ambient[2][3] = {}, diffuse[2][3] = {}, specular[2][3] = {};
    bool ambientFolded = false;  // its ambient term is part of the base color
};

template <typename T>
struct DerivedLightingT {
    LightingKey key;
    T modelview[16] = {};     // column-major, m[col*4 + row]
    T normalMatrix[9] = {};   // row r: n_eye[r] = Σ_c normalMatrix[r*3+c] · n_obj[c] (rescale included)
    DerivedLightT<T> lights[8];
    // Per side: emission + a_cm*a_cs + Σ ambients of unattenuated lights (constant material),
    // the unlit (eye w = 0) base emission + a_cm*a_cs, the material (for color material) and alpha.
    T base[2][3] = {}, unlitBase[2][3] = {};
    T emission[2][3] = {}, ambient[2][3] = {}, diffuse[2][3] = {}, specular[2][3] = {};
    T sceneAmbient[3] = {};
    T alpha[2] = {1, 1};
    T shininess[2] = {0, 0};
};

using DerivedLighting = DerivedLightingT<double>;

// Derives the kernel inputs for lighting `batch`-like data under `in` (hasColor: whether vertices
// carry colors). Returns false when the state needs something the kernels do not handle (then the
// scalar reference lights the batch): lighting off, non-finite parameters.
bool deriveLighting(const LightingInputs& in, bool hasColor, bool fast, DerivedLighting& out);

// The float copy used by the fast kernels.
DerivedLightingT<float> toFloat(const DerivedLighting& d);

}  // namespace glshim::validate
