// Whether glshim lights a draw, and the draws it hands to the driver as the program issued them
// (api/shaders.cpp, api/immediate.cpp): glshim changes a draw only when it is a fixed-function
// vertex-stage draw it lights.
#pragma once

#include "api/common.hpp"

namespace glshim::api {

// The vertex stage is the program's: a GLSL program with a vertex (or later pre-fragment)
// stage, a program pipeline with one, or an ARB/NV vertex program enabled (backends over a
// driver only; the driver is asked when its bindings may have changed).
bool vertexStageIsProgram(Context& c);

// A draw (or a glBegin) reaches the driver as issued: the vertex stage is the program's, or
// lighting is off on the forward backend (the driver's own fixed-function pipeline then gives
// what GL gives).
bool passThrough(Context& c);

// The driver's copy of the state glshim owns brought up to date for such a draw (the lighting
// too, where a shader may read it).
void syncForPassThrough(Context& c);

// Immediate mode handed to the driver: beginPassthrough issues the driver's glBegin; each vertex
// goes with the current values written since the previous one; endPassthrough issues glEnd.
void beginPassthrough(Context& c, GLenum mode);
void passthroughVertex(Context& c, const glm::vec4& position);
void endPassthrough(Context& c);
// Ends the open primitive and starts another of the same mode (primitive restart).
void restartPrimitive(Context& c);
// The current values written since the last vertex (and a material changed since), to the driver.
void flushPassthroughAttributes(Context& c);

// A driver list ran, or a shader command was forwarded: ask the driver again at the next draw.
inline void shaderStateChanged(Context& c) { c.shader.stale = true; }

}  // namespace glshim::api
