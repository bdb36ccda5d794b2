// Display-list recording hooks the entry points call (GL 2.1 §5.4).
#pragma once

#include <array>
#include <functional>
#include <utility>

#include "api/common.hpp"
#include "geometry/vertex.hpp"
#include "api/display_lists.hpp"

namespace glshim::api {

// Per-vertex attributes a recorded geometry block specifies itself; the others are taken from the
// current values when the list is executed (as glArrayElement / glBegin…glEnd in a list do).
using enum geometry::VertexAttribBits;
using geometry::kAttrFogCoord;
using geometry::kExtraAttribs;
using geometry::unitTexCoordBit;

// While a list is being compiled, appends `replay` to it. Returns true when the command must
// not also execute now (GL_COMPILE); false when it executes too (GL_COMPILE_AND_EXECUTE) or
// when no list is being compiled.
bool recordCommand(Context& c, std::function<void(Context&)> replay);

// Gives vertices [first, first + n) of a draw being recorded into `out` (replacing what it held).
using GatherPart = std::function<void(std::size_t first, std::size_t n, geometry::SoaBatch& out)>;

// While a list is being compiled, records a whole primitive sequence of `count` vertices in
// batch form (a draw call with its arrays dereferenced now), gathered part by part so that
// recording holds one part beside the list's compact copy. `explicitAttribs` says which
// attributes come from the vertices; the rest are the current values at execution. Returns as
// recordCommand does. `carried`: the attributes the draw took from arrays glshim does not light
// (kept per vertex).
bool recordGeometry(Context& c, GLenum mode, std::size_t count, const GatherPart& gather, unsigned explicitAttribs,
                    api::CarriedColumns carried = {});

// As recordGeometry for an indexed draw: `unique` vertices, each referenced vertex once, and
// `indices` the primitive sequence into them, so a replay lights each vertex once too.
bool recordIndexedGeometry(Context& c, GLenum mode, std::size_t unique, const GatherPart& gather,
                           const std::vector<std::uint32_t>& indices, unsigned explicitAttribs,
                           api::CarriedColumns carried = {});

// Forward backend: while a list is being compiled, the commands glshim forwards are compiled by
// the driver into a list of its own, one per run of them between glshim's commands, which the
// list executes in its place. openDriverSegment starts a run (after bringing the driver's state
// up to date under GL_COMPILE_AND_EXECUTE, where the commands execute too); every command glshim
// records ends it (closeDriverSegment).
void openDriverSegment(Context& c);
void closeDriverSegment(Context& c);

// True while compiling (glNewList … glEndList), except while a called list executes.
// Inline: every immediate-mode call asks.
inline bool compiling(const Context& c) { return c.lists.compiling != nullptr && c.lists.callDepth == 0; }

// Immediate-mode recording: glBegin/glEnd open and close a geometry block; attributes and
// vertices inside it are stored in batch form. Outside a block they record `replay`.
bool recordBegin(Context& c, GLenum mode);
bool recordEnd(Context& c);
bool recordAttribCompiling(Context& c, unsigned bit, const geometry::VertexIn& value,
                           std::function<void(Context&)> replay);
bool recordVertexCompiling(Context& c, const glm::vec4& position, std::function<void(Context&)> replay);
// NOTE: templates so that immediate mode outside a list (every glVertex, glNormal, glColor)
// never builds the std::function: the attribute lambdas capture a whole VertexIn, which
// std::function keeps on the heap (about a fifth of immediate mode's instructions).
template <typename F>
bool recordAttrib(Context& c, unsigned bit, const geometry::VertexIn& value, F&& replay) {
    return compiling(c) && recordAttribCompiling(c, bit, value, std::forward<F>(replay));
}
template <typename F>
bool recordVertex(Context& c, const glm::vec4& position, F&& replay) {
    return compiling(c) && recordVertexCompiling(c, position, std::forward<F>(replay));
}

}  // namespace glshim::api

// While a list is compiled and `also` holds (an expression that may name the context rc_),
// records `call` (an expression re-issuing this entry point with by-value arguments) into it, and
// returns from the entry point under GL_COMPILE.
#define GLSHIM_COMPILE_IF(also, call)                                                               \
    do {                                                                                            \
        if (::glshim::api::Context* rc_ = ::glshim::api::current();                             \
            rc_ && ::glshim::api::compiling(*rc_) && (also)) {                                      \
            if (::glshim::api::recordCommand(*rc_, [=](::glshim::api::Context&) { call; })) return; \
        }                                                                                           \
    } while (0)

// As GLSHIM_COMPILE_IF for a v-form: copies `count` (≤ N) elements of `ptr` now; `call` uses P_.
#define GLSHIM_COMPILE_V_IF(also, T, N, count, ptr, call)                                           \
    do {                                                                                            \
        if (::glshim::api::Context* rc_ = ::glshim::api::current();                             \
            rc_ && ::glshim::api::compiling(*rc_) && (also)) {                                      \
            std::array<T, N> a_{};                                                                  \
            const bool has_ = (ptr) != nullptr;                                                     \
            const int n_ = (count);                                                                 \
            for (int k_ = 0; has_ && k_ < n_ && k_ < (N); ++k_) a_[static_cast<std::size_t>(k_)] = (ptr)[k_]; \
            if (::glshim::api::recordCommand(*rc_, [=](::glshim::api::Context&) {                 \
                    const T* P_ = has_ ? a_.data() : nullptr;                                       \
                    call;                                                                           \
                }))                                                                                 \
                return;                                                                             \
        }                                                                                           \
    } while (0)

#define GLSHIM_COMPILE(call) GLSHIM_COMPILE_IF(true, call)
#define GLSHIM_COMPILE_V(T, N, count, ptr, call) GLSHIM_COMPILE_V_IF(true, T, N, count, ptr, call)

namespace glshim::api {

// A NULL pointer to a v-form: GL_INVALID_VALUE, when the command executes (spec notes §10).
inline void nullArgument(Context& c) {
    if (recordCommand(c, [](Context& cc) { cc.setError(GL_INVALID_VALUE); })) return;
    c.setError(GL_INVALID_VALUE);
}

}  // namespace glshim::api
