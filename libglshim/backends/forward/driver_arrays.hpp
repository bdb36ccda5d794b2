// The driver's client-array state, read back for glshim's copy (forward backend, GL 2.1 Tables 6.6–6.9).
#pragma once

#include <GL/gl.h>

namespace glshim::forward {

// The queries of one array: its enable, size (0: implied), type (0: implied), stride, buffer
// binding and pointer.
struct DriverArrayQuery {
    GLenum cap, size, type, stride, buffer, pointer;
};

struct DriverArrayState {
    bool enabled = false;
    GLint size = 4;
    GLenum type = GL_FLOAT;
    GLsizei stride = 0;
    const void* pointer = nullptr;
    GLuint buffer = 0;
};

// Reads one array of the driver into `out` (only the values the query names). `texUnit`: the
// client texture unit its texture coordinate queries need selected (the driver's selection
// `activeUnit` is put back), or −1.
bool readDriverArray(const DriverArrayQuery& q, int texUnit, GLuint activeUnit, DriverArrayState& out);

}  // namespace glshim::forward
