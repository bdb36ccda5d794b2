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
// Texture coordinate sets glshim tracks (GL_MAX_TEXTURE_COORDS of Mesa and most drivers).
inline constexpr GLuint kMaxTextureCoords = 8;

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
    GLuint buffer = 0;              // ARRAY_BUFFER_BINDING when the pointer was specified (GL 2.1 §2.9.1)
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
    std::array<ArrayState, kArrayKinds> arrays = initialArrays();  // [kTexCoordArray]: unit 0's
    std::array<ArrayState, kMaxTextureCoords - 1> unitTexCoords = texCoordArrays();  // units 1 …
    GLuint clientActiveTexture = 0;  // CLIENT_ACTIVE_TEXTURE − TEXTURE0
    GLuint arrayBuffer = 0;          // ARRAY_BUFFER_BINDING
    GLuint elementArrayBuffer = 0;   // ELEMENT_ARRAY_BUFFER_BINDING
    bool operator==(const VertexArrayGroup&) const = default;

    static std::array<ArrayState, kMaxTextureCoords - 1> texCoordArrays() {
        std::array<ArrayState, kMaxTextureCoords - 1> a{};
        for (ArrayState& t : a) t.size = 4;
        return a;
    }
    // The texture coordinate array of unit u.
    ArrayState& texCoord(GLuint u) { return u == 0 ? arrays[kTexCoordArray] : unitTexCoords[u - 1]; }
    const ArrayState& texCoord(GLuint u) const { return u == 0 ? arrays[kTexCoordArray] : unitTexCoords[u - 1]; }
    // The array a pointer or client-state command names: texture coordinates of the client active unit.
    ArrayState& array(int kind) {
        return kind == kTexCoordArray ? texCoord(clientActiveTexture) : arrays[static_cast<std::size_t>(kind)];
    }
    const ArrayState& array(int kind) const {
        return kind == kTexCoordArray ? texCoord(clientActiveTexture) : arrays[static_cast<std::size_t>(kind)];
    }
};

// Which of glshim's copies of the driver's arrays are out of date (forward backend): bit `kind`
// for the arrays of ArrayKind (texture coordinates: unit 0), bit kArrayKinds + u − 1 for unit u's.
inline unsigned staleBit(int kind, GLuint texUnit) {
    return kind == kTexCoordArray && texUnit > 0 ? 1u << (kArrayKinds + texUnit - 1) : 1u << kind;
}
inline constexpr unsigned kAllArraysStale = ~0u;

// GL_CLIENT_PIXEL_STORE_BIT, the parts glshim owns: the pixel buffer object bindings (GL 2.1 §2.9).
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
    // Forward backend: the driver holds the program's arrays (and each vertex array object's);
    // glshim's copy is read back where it changed (api::refreshArrays).
    unsigned staleArrays = kAllArraysStale;
    PixelStoreGroup pixelStore;
    // Buffer objects of this context: a name becomes an object when it is first bound
    // (GL 2.1 §2.9).
    std::map<GLuint, BufferObject> buffers;
    std::set<GLuint> reservedNames;  // returned by glGenBuffers and not yet bound
    GLuint nextName = 1;             // where glGenBuffers starts looking
    std::vector<ClientAttribEntry> attribStack;
};

}  // namespace glshim::state
