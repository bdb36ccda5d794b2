// Reading the driver's client arrays back (forward backend): glshim's copy follows the driver's.
#include "backends/forward/driver_arrays.hpp"

#include <GL/glext.h>

#include "backends/forward/proc.hpp"

namespace glshim::forward {

namespace {

struct ArrayDriver {
    Proc<GLboolean (*)(GLenum)> isEnabled{"glIsEnabled"};
    Proc<void (*)(GLenum, GLint*)> getIntegerv{"glGetIntegerv"};
    Proc<void (*)(GLenum, void**)> getPointerv{"glGetPointerv"};
    Proc<void (*)(GLenum)> clientActiveTexture{"glClientActiveTexture"};
};

ArrayDriver& driver() {
    static ArrayDriver d;
    return d;
}

}  // namespace

bool readDriverArray(const DriverArrayQuery& q, int texUnit, GLuint activeUnit, DriverArrayState& out) {
    ArrayDriver& d = driver();
    if (!d.isEnabled.get() || !d.getIntegerv.get() || !d.getPointerv.get()) return false;
    const bool select = texUnit >= 0 && static_cast<GLuint>(texUnit) != activeUnit && d.clientActiveTexture.get();
    if (select) d.clientActiveTexture.get()(GL_TEXTURE0 + static_cast<GLenum>(texUnit));
    auto integer = [&](GLenum pname, GLint fallback) {
        GLint v = fallback;
        if (pname) d.getIntegerv.get()(pname, &v);
        return v;
    };
    out.enabled = d.isEnabled.get()(q.cap) != GL_FALSE;
    out.size = integer(q.size, out.size);
    out.type = static_cast<GLenum>(integer(q.type, static_cast<GLint>(out.type)));
    out.stride = integer(q.stride, 0);
    out.buffer = static_cast<GLuint>(integer(q.buffer, 0));
    void* p = nullptr;
    d.getPointerv.get()(q.pointer, &p);
    out.pointer = p;
    if (select) d.clientActiveTexture.get()(GL_TEXTURE0 + activeUnit);
    return true;
}

}  // namespace glshim::forward
