// Reading the driver's buffer objects for glshim's own draws, without an error or a binding left behind.
#include "backends/driver_buffers.hpp"

#include <GL/glext.h>

#include <cstdio>
#include <cstring>

#include "backends/forward/proc.hpp"

namespace glshim::backends {

namespace {

using forward::Proc;

struct BufferDriver {
    Proc<const GLubyte* (*)(GLenum)> getString{"glGetString"};
    Proc<GLboolean (*)(GLuint)> isBuffer{"glIsBuffer"};
    Proc<void (*)(GLenum, GLint*)> getIntegerv{"glGetIntegerv"};
    Proc<void (*)(GLenum, GLuint)> bindBuffer{"glBindBuffer"};
    Proc<void (*)(GLenum, GLenum, GLint*)> getBufferParameteriv{"glGetBufferParameteriv"};
    Proc<void* (*)(GLenum, GLenum)> mapBuffer{"glMapBuffer"};
    Proc<void* (*)(GLenum, GLintptr, GLsizeiptr, GLbitfield)> mapBufferRange{"glMapBufferRange"};
    Proc<GLboolean (*)(GLenum)> unmapBuffer{"glUnmapBuffer"};
    Proc<void (*)(GLuint, GLenum, GLint*)> getNamedBufferParameteriv{"glGetNamedBufferParameteriv"};
    Proc<void* (*)(GLuint, GLintptr, GLsizeiptr, GLbitfield)> mapNamedBufferRange{"glMapNamedBufferRange"};
    Proc<GLboolean (*)(GLuint)> unmapNamedBuffer{"glUnmapNamedBuffer"};
};

BufferDriver& driver() {
    static BufferDriver d;
    return d;
}

// The binding point a non-named request goes through, and its current binding.
GLenum bindingTarget(bool copyRead) { return copyRead ? GL_COPY_READ_BUFFER : GL_ARRAY_BUFFER; }
GLenum bindingQuery(bool copyRead) { return copyRead ? GL_COPY_READ_BUFFER_BINDING : GL_ARRAY_BUFFER_BINDING; }

}  // namespace

DriverBuffers::Api DriverBuffers::api() {
    if (api_ != Api::Unknown) return api_;
    BufferDriver& d = driver();
    int major = 1, minor = 5;
    const char* v = d.getString.get() ? reinterpret_cast<const char*>(d.getString.get()(GL_VERSION)) : nullptr;
    if (v && std::sscanf(v, "%d.%d", &major, &minor) != 2) major = 1, minor = 5;
    const bool atLeast45 = major > 4 || (major == 4 && minor >= 5);
    const bool atLeast31 = major > 3 || (major == 3 && minor >= 1);
    if (atLeast45 && d.getNamedBufferParameteriv.get() && d.mapNamedBufferRange.get() && d.unmapNamedBuffer.get())
        api_ = Api::Named;
    else if (atLeast31 && d.mapBufferRange.get())
        api_ = Api::CopyRead;
    else
        api_ = Api::ArrayBuffer;
    return api_;
}

const std::uint8_t* DriverBuffers::map(GLuint name, std::size_t* size, bool* busy) {
    *size = 0;
    *busy = false;
    BufferDriver& d = driver();
    // NOTE: a name without a data store (never bound, or deleted) makes every buffer command an
    // error; glIsBuffer asks without one.
    if (name == 0 || !d.isBuffer.get() || !d.isBuffer.get()(name)) return nullptr;
    const Api a = api();
    GLint bytes = 0, mapped = GL_FALSE;
    if (a == Api::Named) {
        d.getNamedBufferParameteriv.get()(name, GL_BUFFER_SIZE, &bytes);
        d.getNamedBufferParameteriv.get()(name, GL_BUFFER_MAPPED, &mapped);
        if (mapped) {
            *busy = true;
            return nullptr;
        }
        if (bytes <= 0) return nullptr;
        void* p = d.mapNamedBufferRange.get()(name, 0, bytes, GL_MAP_READ_BIT);
        *size = p ? static_cast<std::size_t>(bytes) : 0;
        return static_cast<const std::uint8_t*>(p);
    }
    const bool copyRead = a == Api::CopyRead;
    if (!d.getIntegerv.get() || !d.bindBuffer.get() || !d.getBufferParameteriv.get()) return nullptr;
    GLint previous = 0;
    d.getIntegerv.get()(bindingQuery(copyRead), &previous);
    const GLenum target = bindingTarget(copyRead);
    d.bindBuffer.get()(target, name);
    d.getBufferParameteriv.get()(target, GL_BUFFER_SIZE, &bytes);
    d.getBufferParameteriv.get()(target, GL_BUFFER_MAPPED, &mapped);
    void* p = nullptr;
    if (mapped) {
        *busy = true;
    } else if (bytes > 0) {
        p = copyRead ? d.mapBufferRange.get()(target, 0, bytes, GL_MAP_READ_BIT)
                     : (d.mapBuffer.get() ? d.mapBuffer.get()(target, GL_READ_ONLY) : nullptr);
    }
    d.bindBuffer.get()(target, static_cast<GLuint>(previous));
    *size = p ? static_cast<std::size_t>(bytes) : 0;
    return static_cast<const std::uint8_t*>(p);
}

void DriverBuffers::unmap(GLuint name) {
    BufferDriver& d = driver();
    if (api() == Api::Named) {
        d.unmapNamedBuffer.get()(name);
        return;
    }
    const bool copyRead = api() == Api::CopyRead;
    GLint previous = 0;
    d.getIntegerv.get()(bindingQuery(copyRead), &previous);
    const GLenum target = bindingTarget(copyRead);
    d.bindBuffer.get()(target, name);
    d.unmapBuffer.get()(target);
    d.bindBuffer.get()(target, static_cast<GLuint>(previous));
}

}  // namespace glshim::backends
