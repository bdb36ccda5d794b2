// Client vertex arrays, buffer objects and the client attribute stack glshim tracks (GL 2.1 §2.8, §2.9, Tables 6.6–6.9).
#pragma once

#include <GL/gl.h>
#include <GL/glext.h>

#include <array>
#include <cstdint>
#include <map>
#include <set>
#include <vector>

namespace glshim::state {

inline constexpr int kMaxClientAttribStackDepth = 16;

// The arrays of Table 6.6–6.8, in a fixed order (index into VertexArrayGroup::arrays).
enum ArrayKind : int {
    kVertexArray,
    kNormalArray,
    kColorArray,
    kSecondaryColorArray,
    kIndexArray,
    kTexCoordArray,
    kFogCoordArray,
    kEdgeFlagArray,
    kArrayKinds,
};

// One array as its pointer command specified it.
struct ArrayState {
    bool enabled = false;
    GLint size = 4;
    GLenum type = GL_FLOAT;
    GLsizei stride = 0;             // as specified; 0 means tightly packed
    const void* pointer = nullptr;  // a client address, or an offset into `buffer`
    GLuint buffer = 0;              // ARRAY_BUFFER_BINDING when the pointer was specified (§2.9.1)
    // NOTE: glshim guard: `buffer` was deleted, so `pointer` is an offset into nothing. GL would
    // read it as a client address; glshim refuses to draw from it (GL_INVALID_OPERATION) until
    // the pointer is specified again.
    bool orphaned = false;
    bool operator==(const ArrayState&) const = default;
};

// Initial values of Tables 6.6–6.8 (sizes the spec fixes are stored too, for fetching).
inline std::array<ArrayState, kArrayKinds> initialArrays() {
    std::array<ArrayState, kArrayKinds> a{};
    a[kVertexArray].size = 4;
    a[kNormalArray].size = 3;
    a[kColorArray].size = 4;
    a[kSecondaryColorArray].size = 3;
    a[kIndexArray].size = 1;
    a[kTexCoordArray].size = 4;
    a[kFogCoordArray].size = 1;
    a[kEdgeFlagArray].size = 1;
    a[kEdgeFlagArray].type = GL_UNSIGNED_BYTE;  // GLboolean; EDGE_FLAG_ARRAY has no type state
    return a;
}

// GL_CLIENT_VERTEX_ARRAY_BIT: the arrays and the buffer bindings of Table 6.9.
struct VertexArrayGroup {
    std::array<ArrayState, kArrayKinds> arrays = initialArrays();
    GLuint arrayBuffer = 0;         // ARRAY_BUFFER_BINDING
    GLuint elementArrayBuffer = 0;  // ELEMENT_ARRAY_BUFFER_BINDING
    bool operator==(const VertexArrayGroup&) const = default;
};

// GL_CLIENT_PIXEL_STORE_BIT, the parts glshim owns: the pixel buffer object bindings (§2.9).
struct PixelStoreGroup {
    GLuint packBuffer = 0;    // PIXEL_PACK_BUFFER_BINDING
    GLuint unpackBuffer = 0;  // PIXEL_UNPACK_BUFFER_BINDING
    bool operator==(const PixelStoreGroup&) const = default;
};

// A buffer object (Table 2.6): glshim keeps the data store itself.
struct BufferObject {
    std::vector<std::uint8_t> data;
    GLenum usage = GL_STATIC_DRAW;
    GLenum access = GL_READ_WRITE;
    bool mapped = false;
};

struct ClientAttribEntry {
    GLbitfield mask = 0;
    VertexArrayGroup vertexArray;
    PixelStoreGroup pixelStore;
};

struct ClientArrays {
    VertexArrayGroup vertexArray;
    PixelStoreGroup pixelStore;
    // Buffer objects of this context: a name becomes an object when it is first bound (§2.9).
    std::map<GLuint, BufferObject> buffers;
    std::set<GLuint> reservedNames;  // returned by glGenBuffers and not yet bound
    GLuint nextName = 1;             // where glGenBuffers starts looking
    std::vector<ClientAttribEntry> attribStack;
};

}  // namespace glshim::state
