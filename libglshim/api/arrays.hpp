// Client-array state lookups shared by glIsEnabled, glGet* and the buffer commands (GL 2.1 §2.8, §2.9, Tables 6.6–6.9).
#pragma once

#include "api/common.hpp"

namespace glshim::api {

// glIsEnabled of a client capability (VERTEX_ARRAY, NORMAL_ARRAY, COLOR_ARRAY,
// SECONDARY_COLOR_ARRAY, INDEX_ARRAY, TEXTURE_COORD_ARRAY, FOG_COORD_ARRAY, EDGE_FLAG_ARRAY).
// False if cap is not one of them.
bool queryClientEnable(const Context& c, GLenum cap, bool* value);

// glGet* of client-array state: the enables above, *_ARRAY_SIZE/TYPE/STRIDE/BUFFER_BINDING,
// ARRAY_BUFFER_BINDING, ELEMENT_ARRAY_BUFFER_BINDING, PIXEL_PACK/UNPACK_BUFFER_BINDING,
// CLIENT_ATTRIB_STACK_DEPTH, MAX_CLIENT_ATTRIB_STACK_DEPTH, MAX_ELEMENTS_VERTICES/INDICES.
// Every value is an integer, an enum or a boolean (0/1), to be returned as integer state.
// Writes *count (1) values to out (room for 4). False if pname is not one of them.
bool queryClientArrays(const Context& c, GLenum pname, double* out, int* count);

// The binding point of a buffer target (ARRAY_BUFFER, ELEMENT_ARRAY_BUFFER, PIXEL_PACK_BUFFER,
// PIXEL_UNPACK_BUFFER), or nullptr for another target; buffers.cpp.
GLuint* bufferBinding(Context& c, GLenum target);

// Whether the GL 3.2 adjacency modes are draw modes here: over a GL ≥ 3.2 driver (glshim's
// own GL, the capture and null backends, is GL 2.1).
bool adjacencyAllowed(Context& c);

}  // namespace glshim::api
