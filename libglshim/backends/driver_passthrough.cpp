// The driver below glshim for the commands glshim does not own, shared by the forward and core backends.
#include "backends/driver_passthrough.hpp"

#include <GL/glext.h>

#include "backends/forward/proc.hpp"

namespace glshim::backends {

namespace {

using forward::Proc;

struct Entries {
    Proc<void (*)(GLenum)> enable{"glEnable"}, disable{"glDisable"};
    Proc<GLboolean (*)(GLenum)> isEnabled{"glIsEnabled"};
    Proc<void (*)(GLenum, GLboolean*)> getBooleanv{"glGetBooleanv"};
    Proc<void (*)(GLenum, GLint*)> getIntegerv{"glGetIntegerv"};
    Proc<void (*)(GLenum, GLfloat*)> getFloatv{"glGetFloatv"};
    Proc<void (*)(GLenum, GLdouble*)> getDoublev{"glGetDoublev"};
    Proc<GLenum (*)()> getError{"glGetError"};
    Proc<void (*)(GLbitfield)> pushAttrib{"glPushAttrib"};
    Proc<void (*)()> popAttrib{"glPopAttrib"};
    Proc<GLuint (*)(GLsizei)> genLists{"glGenLists"};
    Proc<void (*)(GLuint, GLenum)> newList{"glNewList"};
    Proc<void (*)()> endList{"glEndList"};
    Proc<void (*)(GLuint)> callList{"glCallList"};
    Proc<void (*)(GLuint, GLsizei)> deleteLists{"glDeleteLists"};
    Proc<void (*)(GLenum, GLint, GLsizei)> drawArrays{"glDrawArrays"};
};

Entries& entries() {
    static Entries e;
    return e;
}

// GL_QUADS_FOLLOW_PROVOKING_VERTEX_CONVENTION is compatibility state a core driver does not have
// (GL_INVALID_ENUM there): quads are glshim's own on a core profile, and follow the convention,
// as Mesa's do.
template <typename T>
bool answeredForCore(DriverPassthrough::Profile profile, GLenum pname, T* out) {
    if (profile != DriverPassthrough::Profile::Core || pname != GL_QUADS_FOLLOW_PROVOKING_VERTEX_CONVENTION)
        return false;
    *out = static_cast<T>(GL_TRUE);
    return true;
}

template <typename T, typename F>
bool ask(Proc<F>& query, DriverPassthrough::Profile profile, GLenum pname, T* out) {
    if (answeredForCore(profile, pname, out)) return true;
    auto* f = query.get();
    if (f) f(pname, out);
    return f != nullptr;
}

}  // namespace

bool DriverPassthrough::acceptsCompatibilityCommand(const char* name) {
    if (profile_ == Profile::Compatibility) return true;
    if (filter_) filter_->dropCommand(name);
    return false;
}

void DriverPassthrough::enableCap(GLenum cap, bool on) {
    if (filter_ && filter_->takeCapability(cap, on)) return;
    if (auto* f = on ? entries().enable.get() : entries().disable.get()) f(cap);
}

bool DriverPassthrough::isEnabledCap(GLenum cap, GLboolean* out) {
    auto* f = entries().isEnabled.get();
    if (!f) return false;
    *out = f(cap);
    return true;
}

bool DriverPassthrough::getBooleanv(GLenum pname, GLboolean* out) { return ask(entries().getBooleanv, profile_, pname, out); }
bool DriverPassthrough::getIntegerv(GLenum pname, GLint* out) { return ask(entries().getIntegerv, profile_, pname, out); }
bool DriverPassthrough::getFloatv(GLenum pname, GLfloat* out) { return ask(entries().getFloatv, profile_, pname, out); }
bool DriverPassthrough::getDoublev(GLenum pname, GLdouble* out) { return ask(entries().getDoublev, profile_, pname, out); }

GLenum DriverPassthrough::takeError() {
    auto* f = entries().getError.get();
    return f ? f() : GL_NO_ERROR;
}

void DriverPassthrough::pushAttrib(GLbitfield mask) {
    if (profile_ != Profile::Compatibility) return;
    if (auto* f = entries().pushAttrib.get()) f(mask);
}

void DriverPassthrough::popAttrib() {
    if (profile_ != Profile::Compatibility) return;
    if (auto* f = entries().popAttrib.get()) f();
    ++restores_;
}

bool DriverPassthrough::compilesLists() const {
    if (profile_ != Profile::Compatibility) return false;
    Entries& e = entries();
    return e.genLists.get() && e.newList.get() && e.endList.get() && e.callList.get() && e.deleteLists.get();
}

GLuint DriverPassthrough::newDriverList(GLenum mode) {
    if (!compilesLists()) return 0;
    Entries& e = entries();
    const GLuint name = e.genLists.get()(1);
    if (name != 0) e.newList.get()(name, mode);
    return name;
}

void DriverPassthrough::endDriverList() {
    if (!compilesLists()) return;
    entries().endList.get()();
}

void DriverPassthrough::callDriverList(GLuint name) {
    if (!compilesLists()) return;
    entries().callList.get()(name);
}

void DriverPassthrough::deleteDriverList(GLuint name) {
    if (!compilesLists()) return;
    entries().deleteLists.get()(name, 1);
}

// NOTE: a draw of no vertices in the blocks' own mode: every draw makes a driver draw what it
// buffered first (Mesa: FLUSH_FOR_DRAW), and this one validates as the blocks did and draws
// nothing. Without it the driver may draw them only at its teardown (a program's atexit).
void DriverPassthrough::flushVertices(GLenum mode) {
    if (profile_ != Profile::Compatibility) return;
    if (auto* f = entries().drawArrays.get()) f(mode, 0, 0);
}

}  // namespace glshim::backends
