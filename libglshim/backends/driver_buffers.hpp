// Reading the driver's buffer objects (GL 2.1 §2.9) for the draws glshim lights itself: on a backend
// over a driver the program's buffers are the driver's, and glshim maps them only to read.
#pragma once

#include <GL/gl.h>

#include <cstddef>
#include <cstdint>

namespace glshim::backends {

class DriverBuffers {
public:
    // The contents of buffer `name`, readable until unmap(name). nullptr with *size 0 for a name
    // without a data store or with an empty one; nullptr with *busy for a buffer the program has
    // mapped itself (a draw sourcing it is GL_INVALID_OPERATION). The driver records no error.
    const std::uint8_t* map(GLuint name, std::size_t* size, bool* busy);
    void unmap(GLuint name);

private:
    // How the driver is asked: by name (GL 4.5 direct state access), through the copy-read
    // binding (GL 3.1), or through the array buffer binding (GL 1.5); the bindings are put back.
    enum class Api { Unknown, ArrayBuffer, CopyRead, Named };
    Api api();
    Api api_ = Api::Unknown;
};

}  // namespace glshim::backends
