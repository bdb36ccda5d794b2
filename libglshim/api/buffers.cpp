// Buffer objects kept by glshim itself (no driver below the null/capture backends): GL 2.1 §2.9, §6.1.13, ARB_vertex_buffer_object.
#include <climits>
#include <cstring>
#include <new>
#include <stdexcept>

#include "api/arrays.hpp"
#include "api/forwarding.hpp"
#include "backends/forward/passthrough.hpp"

namespace glshim::api {

GLuint* bufferBinding(Context& c, GLenum target) {
    switch (target) {
        case GL_ARRAY_BUFFER: return &c.client.vertexArray.arrayBuffer;
        case GL_ELEMENT_ARRAY_BUFFER: return &c.client.vertexArray.elementArrayBuffer;
        case GL_PIXEL_PACK_BUFFER: return &c.client.pixelStore.packBuffer;
        case GL_PIXEL_UNPACK_BUFFER: return &c.client.pixelStore.unpackBuffer;
        default: return nullptr;
    }
}

namespace {

using state::BufferObject;

bool validUsage(GLenum usage) {
    switch (usage) {
        case GL_STREAM_DRAW: case GL_STREAM_READ: case GL_STREAM_COPY:
        case GL_STATIC_DRAW: case GL_STATIC_READ: case GL_STATIC_COPY:
        case GL_DYNAMIC_DRAW: case GL_DYNAMIC_READ: case GL_DYNAMIC_COPY:
            return true;
        default: return false;
    }
}

// A data store of `size` bytes whose data() is never null (a mapped empty buffer still has an address).
std::vector<std::uint8_t> makeStore(std::size_t size, const void* data) {
    std::vector<std::uint8_t> store;
    store.reserve(size > 0 ? size : 1);
    if (data) {
        const auto* bytes = static_cast<const std::uint8_t*>(data);
        store.assign(bytes, bytes + size);
    } else {
        store.resize(size);  // NOTE: undefined contents in GL; glshim zeroes them
    }
    return store;
}

// The buffer object bound to target, after the checks every buffer command makes: the target
// (INVALID_ENUM) and a bound buffer (INVALID_OPERATION). nullptr after recording the error.
BufferObject* boundBuffer(Context& c, GLenum target) {
    const GLuint* binding = bufferBinding(c, target);
    if (!binding) {
        c.setError(GL_INVALID_ENUM);
        return nullptr;
    }
    const auto it = c.client.buffers.find(*binding);
    if (*binding == 0 || it == c.client.buffers.end()) {
        c.setError(GL_INVALID_OPERATION);
        return nullptr;
    }
    return &it->second;
}

// A deleted buffer's bindings in this context revert to zero (GL 2.1 §2.9.1); arrays that sourced
// it are left pointing at nothing (state::ArrayState::orphaned).
void unbindEverywhere(state::ClientArrays& client, GLuint name) {
    auto scrubArrays = [name](state::VertexArrayGroup& g) {
        if (g.arrayBuffer == name) g.arrayBuffer = 0;
        if (g.elementArrayBuffer == name) g.elementArrayBuffer = 0;
        for (state::ArrayState& a : g.arrays) {
            if (a.buffer != name) continue;
            a.buffer = 0;
            a.orphaned = true;
        }
    };
    auto scrubPixels = [name](state::PixelStoreGroup& p) {
        if (p.packBuffer == name) p.packBuffer = 0;
        if (p.unpackBuffer == name) p.unpackBuffer = 0;
    };
    scrubArrays(client.vertexArray);
    scrubPixels(client.pixelStore);
    // NOTE: saved client attributes are scrubbed too, so a pop never resurrects a deleted name.
    for (state::ClientAttribEntry& e : client.attribStack) {
        scrubArrays(e.vertexArray);
        scrubPixels(e.pixelStore);
    }
}

void genBuffers(GLsizei n, GLuint* buffers) {
    Context* c = ctxOutsideBeginEnd();
    if (!c) return;
    if (n < 0 || (n > 0 && !buffers)) return c->setError(GL_INVALID_VALUE);
    state::ClientArrays& cl = c->client;
    const GLuint firstNext = cl.nextName;
    GLsizei given = 0;
    try {
        for (; given < n; ++given) {
            GLuint name = cl.nextName;
            while (name == 0 || cl.buffers.count(name) || cl.reservedNames.count(name)) ++name;
            cl.reservedNames.insert(name);
            cl.nextName = name + 1;
            buffers[given] = name;
        }
    } catch (const std::bad_alloc&) {
        // Out of memory part way: none of this call's names stays reserved (the state as before).
        for (GLsizei i = 0; i < given; ++i) cl.reservedNames.erase(buffers[i]);
        cl.nextName = firstNext;
        return c->setError(GL_OUT_OF_MEMORY);
    }
}

void deleteBuffers(GLsizei n, const GLuint* buffers) {
    Context* c = ctxOutsideBeginEnd();
    if (!c) return;
    if (n < 0 || (n > 0 && !buffers)) return c->setError(GL_INVALID_VALUE);
    state::ClientArrays& cl = c->client;
    for (GLsizei i = 0; i < n; ++i) {
        const GLuint name = buffers[i];
        if (name == 0) continue;  // zero and unused names are silently ignored
        cl.reservedNames.erase(name);
        if (cl.buffers.erase(name)) unbindEverywhere(cl, name);  // a mapped buffer is unmapped with it
    }
}

GLboolean isBuffer(GLuint name) {
    Context* c = ctxOutsideBeginEnd();
    if (!c) return GL_FALSE;
    // NOTE: a name from glGenBuffers becomes a buffer object only when first bound.
    return name != 0 && c->client.buffers.count(name) ? GL_TRUE : GL_FALSE;
}

void bindBuffer(GLenum target, GLuint name) {
    Context* c = ctxOutsideBeginEnd();
    if (!c) return;
    GLuint* binding = bufferBinding(*c, target);
    if (!binding) return c->setError(GL_INVALID_ENUM);
    if (name != 0 && !c->client.buffers.count(name)) {
        // Binding an unused name creates the object (GL 2.1 allows names glGenBuffers did not return).
        try {
            c->client.buffers[name].data = makeStore(0, nullptr);
        } catch (const std::bad_alloc&) {
            return c->setError(GL_OUT_OF_MEMORY);
        }
        c->client.reservedNames.erase(name);
    }
    *binding = name;
}

void bufferData(GLenum target, GLsizeiptr size, const void* data, GLenum usage) {
    Context* c = ctxOutsideBeginEnd();
    if (!c) return;
    if (!bufferBinding(*c, target)) return c->setError(GL_INVALID_ENUM);
    if (size < 0) return c->setError(GL_INVALID_VALUE);
    if (!validUsage(usage)) return c->setError(GL_INVALID_ENUM);
    BufferObject* b = boundBuffer(*c, target);
    if (!b) return;
    std::vector<std::uint8_t> store;
    try {
        store = makeStore(static_cast<std::size_t>(size), data);
    } catch (const std::bad_alloc&) {
        return c->setError(GL_OUT_OF_MEMORY);
    } catch (const std::length_error&) {
        return c->setError(GL_OUT_OF_MEMORY);
    }
    // NOTE: respecifying a mapped buffer unmaps it (as Mesa does); Table 2.7 gives the new state.
    b->data = std::move(store);
    b->usage = usage;
    b->access = GL_READ_WRITE;
    b->mapped = false;
}

// The checks BufferSubData and GetBufferSubData share; nullptr after recording an error.
BufferObject* subDataBuffer(Context& c, GLenum target, GLintptr offset, GLsizeiptr size, const void* data) {
    if (!bufferBinding(c, target)) {
        c.setError(GL_INVALID_ENUM);
        return nullptr;
    }
    if (offset < 0 || size < 0) {
        c.setError(GL_INVALID_VALUE);
        return nullptr;
    }
    BufferObject* b = boundBuffer(c, target);
    if (!b) return nullptr;
    const std::size_t o = static_cast<std::size_t>(offset), n = static_cast<std::size_t>(size);
    if (o > b->data.size() || b->data.size() - o < n || (n > 0 && !data)) {
        c.setError(GL_INVALID_VALUE);
        return nullptr;
    }
    if (b->mapped) {
        c.setError(GL_INVALID_OPERATION);
        return nullptr;
    }
    return b;
}

void bufferSubData(GLenum target, GLintptr offset, GLsizeiptr size, const void* data) {
    Context* c = ctxOutsideBeginEnd();
    if (!c) return;
    BufferObject* b = subDataBuffer(*c, target, offset, size, data);
    if (!b || size == 0) return;
    std::memcpy(b->data.data() + offset, data, static_cast<std::size_t>(size));
}

void getBufferSubData(GLenum target, GLintptr offset, GLsizeiptr size, void* data) {
    Context* c = ctxOutsideBeginEnd();
    if (!c) return;
    const BufferObject* b = subDataBuffer(*c, target, offset, size, data);
    if (!b || size == 0) return;
    std::memcpy(data, b->data.data() + offset, static_cast<std::size_t>(size));
}

void* mapBuffer(GLenum target, GLenum access) {
    Context* c = ctxOutsideBeginEnd();
    if (!c) return nullptr;
    if (!bufferBinding(*c, target)) {
        c->setError(GL_INVALID_ENUM);
        return nullptr;
    }
    if (access != GL_READ_ONLY && access != GL_WRITE_ONLY && access != GL_READ_WRITE) {
        c->setError(GL_INVALID_ENUM);
        return nullptr;
    }
    BufferObject* b = boundBuffer(*c, target);
    if (!b) return nullptr;
    if (b->mapped) {
        c->setError(GL_INVALID_OPERATION);
        return nullptr;
    }
    b->mapped = true;
    b->access = access;
    return b->data.data();
}

GLboolean unmapBuffer(GLenum target) {
    Context* c = ctxOutsideBeginEnd();
    if (!c) return GL_FALSE;
    BufferObject* b = boundBuffer(*c, target);
    if (!b) return GL_FALSE;
    if (!b->mapped) {
        c->setError(GL_INVALID_OPERATION);
        return GL_FALSE;
    }
    b->mapped = false;
    return GL_TRUE;  // the store never becomes corrupt here
}

void getBufferParameteriv(GLenum target, GLenum pname, GLint* params) {
    Context* c = ctxOutsideBeginEnd();
    if (!c) return;
    if (!bufferBinding(*c, target)) return c->setError(GL_INVALID_ENUM);
    if (pname != GL_BUFFER_SIZE && pname != GL_BUFFER_USAGE && pname != GL_BUFFER_ACCESS && pname != GL_BUFFER_MAPPED)
        return c->setError(GL_INVALID_ENUM);
    const BufferObject* b = boundBuffer(*c, target);
    if (!b) return;
    if (!params) return c->setError(GL_INVALID_VALUE);
    switch (pname) {
        case GL_BUFFER_SIZE:
            *params = b->data.size() > static_cast<std::size_t>(INT_MAX) ? INT_MAX : static_cast<GLint>(b->data.size());
            break;
        case GL_BUFFER_USAGE: *params = static_cast<GLint>(b->usage); break;
        case GL_BUFFER_ACCESS: *params = static_cast<GLint>(b->access); break;
        default: *params = b->mapped ? GL_TRUE : GL_FALSE; break;
    }
}

void getBufferPointerv(GLenum target, GLenum pname, void** params) {
    Context* c = ctxOutsideBeginEnd();
    if (!c) return;
    if (!bufferBinding(*c, target)) return c->setError(GL_INVALID_ENUM);
    if (pname != GL_BUFFER_MAP_POINTER) return c->setError(GL_INVALID_ENUM);
    BufferObject* b = boundBuffer(*c, target);
    if (!b) return;
    if (!params) return c->setError(GL_INVALID_VALUE);
    *params = b->mapped ? b->data.data() : nullptr;
}

}  // namespace
}  // namespace glshim::api

using namespace glshim::api;

// NOTE: buffer object commands are never compiled into display lists (GL 2.1 §5.4).
// On a backend over a driver (forward, core) the program's buffer objects are the driver's: every
// command, every target, reaches it as issued; glshim maps a buffer only to read what it lights
// (backends::DriverBuffers).
#define GLSHIM_DRIVER_BUFFERS(name, ...)                                                            \
    do {                                                                                            \
        if (Context* dc_ = ctx(); dc_ && dc_->driver()) {        \
            if (!glshim::api::beforeCall(glshim::api::kCoreProfile, #name))                         \
                return decltype(::name(__VA_ARGS__))();                                             \
            GLSHIM_CALL_DRIVER(name, __VA_ARGS__);                                                  \
        }                                                                                           \
    } while (0)

namespace glshim::api {
namespace {
// A deleted buffer's name in glshim's copy of the driver's arrays: refused from then on, as for
// glshim's own buffers (state::ArrayState::orphaned), until the pointer is specified again.
void orphanDriverArrays(Context* c, GLsizei n, const GLuint* names) {
    if (!c || !names || n <= 0) return;
    auto orphan = [&](state::ArrayState& a) {
        for (GLsizei i = 0; i < n; ++i)
            if (a.buffer != 0 && a.buffer == names[i]) a.orphaned = true;
    };
    for (state::ArrayState& a : c->client.vertexArray.arrays) orphan(a);
    for (state::ArrayState& a : c->client.vertexArray.unitTexCoords) orphan(a);
}
}  // namespace
}  // namespace glshim::api

// The core names and the ARB_vertex_buffer_object aliases share one implementation.
#define GLSHIM_BUFFER_ENTRY_POINTS(S)                                                               \
    GLSHIM_EXPORT void glGenBuffers##S(GLsizei n, GLuint* buffers) {                                \
        GLSHIM_ENTRY(glGenBuffers##S, n, buffers);                                                  \
        GLSHIM_DRIVER_BUFFERS(glGenBuffers##S, n, buffers);                                         \
        genBuffers(n, buffers);                                                                     \
    }                                                                                               \
    GLSHIM_EXPORT void glDeleteBuffers##S(GLsizei n, const GLuint* buffers) {                       \
        GLSHIM_ENTRY(glDeleteBuffers##S, n, buffers);                                               \
        if (Context* oc_ = ctx(); oc_ && oc_->driver() &&        \
                                  !oc_->insideBeginEnd)                                             \
            orphanDriverArrays(oc_, n, buffers);                                                    \
        GLSHIM_DRIVER_BUFFERS(glDeleteBuffers##S, n, buffers);                                      \
        deleteBuffers(n, buffers);                                                                  \
    }                                                                                               \
    GLSHIM_EXPORT GLboolean glIsBuffer##S(GLuint buffer) {                                          \
        GLSHIM_ENTRY(glIsBuffer##S, buffer);                                                        \
        GLSHIM_DRIVER_BUFFERS(glIsBuffer##S, buffer);                                               \
        return isBuffer(buffer);                                                                    \
    }                                                                                               \
    GLSHIM_EXPORT void glBindBuffer##S(GLenum target, GLuint buffer) {                              \
        GLSHIM_ENTRY(glBindBuffer##S, target, buffer);                                              \
        GLSHIM_DRIVER_BUFFERS(glBindBuffer##S, target, buffer);                                     \
        bindBuffer(target, buffer);                                                                 \
    }                                                                                               \
    GLSHIM_EXPORT void glBufferData##S(GLenum target, GLsizeiptr size, const void* data, GLenum usage) { \
        GLSHIM_ENTRY(glBufferData##S, target, size, data, usage);                                   \
        GLSHIM_DRIVER_BUFFERS(glBufferData##S, target, size, data, usage);                          \
        bufferData(target, size, data, usage);                                                      \
    }                                                                                               \
    GLSHIM_EXPORT void glBufferSubData##S(GLenum target, GLintptr offset, GLsizeiptr size, const void* data) { \
        GLSHIM_ENTRY(glBufferSubData##S, target, offset, size, data);                               \
        GLSHIM_DRIVER_BUFFERS(glBufferSubData##S, target, offset, size, data);                      \
        bufferSubData(target, offset, size, data);                                                  \
    }                                                                                               \
    GLSHIM_EXPORT void glGetBufferSubData##S(GLenum target, GLintptr offset, GLsizeiptr size, void* data) { \
        GLSHIM_ENTRY(glGetBufferSubData##S, target, offset, size, data);                            \
        GLSHIM_DRIVER_BUFFERS(glGetBufferSubData##S, target, offset, size, data);                   \
        getBufferSubData(target, offset, size, data);                                               \
    }                                                                                               \
    GLSHIM_EXPORT void* glMapBuffer##S(GLenum target, GLenum access) {                              \
        GLSHIM_ENTRY(glMapBuffer##S, target, access);                                               \
        GLSHIM_DRIVER_BUFFERS(glMapBuffer##S, target, access);                                      \
        return mapBuffer(target, access);                                                           \
    }                                                                                               \
    GLSHIM_EXPORT GLboolean glUnmapBuffer##S(GLenum target) {                                       \
        GLSHIM_ENTRY(glUnmapBuffer##S, target);                                                     \
        GLSHIM_DRIVER_BUFFERS(glUnmapBuffer##S, target);                                            \
        return unmapBuffer(target);                                                                 \
    }                                                                                               \
    GLSHIM_EXPORT void glGetBufferParameteriv##S(GLenum target, GLenum pname, GLint* params) {      \
        GLSHIM_ENTRY(glGetBufferParameteriv##S, target, pname, params);                             \
        GLSHIM_DRIVER_BUFFERS(glGetBufferParameteriv##S, target, pname, params);                    \
        getBufferParameteriv(target, pname, params);                                                \
    }                                                                                               \
    GLSHIM_EXPORT void glGetBufferPointerv##S(GLenum target, GLenum pname, void** params) {         \
        GLSHIM_ENTRY(glGetBufferPointerv##S, target, pname, params);                                \
        GLSHIM_DRIVER_BUFFERS(glGetBufferPointerv##S, target, pname, params);                       \
        getBufferPointerv(target, pname, params);                                                   \
    }

GLSHIM_BUFFER_ENTRY_POINTS()
GLSHIM_BUFFER_ENTRY_POINTS(ARB)
