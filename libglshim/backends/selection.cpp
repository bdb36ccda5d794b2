// Backend choice for driver contexts: the context's profile (GL 3.2 §6.1.5 CONTEXT_PROFILE_MASK) and GLSHIM_BACKEND (issue 4).
#include "backends/selection.hpp"

#include <GL/gl.h>
#include <GL/glext.h>

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>

#include "backends/forward/proc.hpp"
#include "support/log.hpp"

namespace glshim::backends {

namespace {

struct Profile {
    int major = 0, minor = 0;
    bool core = false;
    bool es = false;
    bool compatibility = true;  // GL 3.1 offers it only with ARB_compatibility
    std::string version;
    bool atLeast(int maj, int min) const { return major > maj || (major == maj && minor >= min); }
};

// The current driver context's version and profile; 0.0 when it cannot be asked.
Profile currentProfile() {
    static constinit forward::Proc<const GLubyte* (*)(GLenum)> getString("glGetString");
    static constinit forward::Proc<const GLubyte* (*)(GLenum, GLuint)> getStringi("glGetStringi");
    static constinit forward::Proc<void (*)(GLenum, GLint*)> getIntegerv("glGetIntegerv");
    Profile p;
    auto* gs = getString.get();
    const char* version = gs ? reinterpret_cast<const char*>(gs(GL_VERSION)) : nullptr;
    if (!version) return Profile{};
    p.version = version;
    const char* numbers = version;
    if (std::strncmp(version, "OpenGL ES", 9) == 0) {
        p.es = true;
        numbers = std::strpbrk(version, "0123456789");
        if (!numbers) return p;
    }
    if (std::sscanf(numbers, "%d.%d", &p.major, &p.minor) != 2) return Profile{};
    if (p.es) return p;
    // NOTE: CONTEXT_PROFILE_MASK exists from GL 3.2 on; asking an older context raises an error.
    if (p.atLeast(3, 2) && getIntegerv.get()) {
        GLint mask = 0;
        getIntegerv.get()(GL_CONTEXT_PROFILE_MASK, &mask);
        p.core = (mask & GL_CONTEXT_CORE_PROFILE_BIT) != 0;
    } else if (p.major == 3 && p.minor == 1 && getIntegerv.get() && getStringi.get()) {
        GLint n = 0;
        getIntegerv.get()(GL_NUM_EXTENSIONS, &n);
        p.compatibility = false;
        for (GLint i = 0; i < n && !p.compatibility; ++i) {
            const GLubyte* e = getStringi.get()(GL_EXTENSIONS, static_cast<GLuint>(i));
            p.compatibility = e && std::strcmp(reinterpret_cast<const char*>(e), "GL_ARB_compatibility") == 0;
        }
    }
    return p;
}

}  // namespace

std::optional<GlshimBackend> backendFromEnvironment() {
    const char* v = std::getenv("GLSHIM_BACKEND");
    if (!v || !*v) return std::nullopt;
    if (std::strcmp(v, "forward") == 0) return GLSHIM_BACKEND_FORWARD;
    if (std::strcmp(v, "core") == 0) return GLSHIM_BACKEND_CORE;
    support::warnOnce(std::string("GLSHIM_BACKEND=") + v + " is not forward or core; using the default");
    return std::nullopt;
}

DriverContextChoice chooseForCurrentDriverContext(std::optional<GlshimBackend> requested) {
    const Profile p = currentProfile();
    DriverContextChoice c;
    c.description = p.version.empty() ? std::string("no GL_VERSION") : "\"" + p.version + "\"";
    if (p.version.empty()) return c;  // nothing glshim can serve
    if (p.es) {
        c.description += ", OpenGL ES: passed through";
        return c;
    }
    if (p.core || !p.compatibility) {
        // A core-profile context glshim made itself (GLSHIM_BACKEND=core) is the core backend's;
        // one the program asked for is a modern program's, with no fixed function to emulate.
        if (requested == GLSHIM_BACKEND_CORE) {
            c.backend = GLSHIM_BACKEND_CORE;
            c.description += ", core profile glshim created: core backend";
        } else {
            c.description += ", core profile the program created: passed through";
        }
        return c;
    }
    const std::optional<GlshimBackend> env = backendFromEnvironment();
    const std::optional<GlshimBackend> want = requested ? requested : env;
    if (want == GLSHIM_BACKEND_CORE) {
        if (p.atLeast(3, 3)) {
            c.backend = GLSHIM_BACKEND_CORE;
            c.description += ", compatibility profile: core backend (GLSHIM_BACKEND=core)";
            return c;
        }
        support::warnOnce("GLSHIM_BACKEND=core needs GL 3.3; this context offers " + std::to_string(p.major) + "." +
                        std::to_string(p.minor) + ": using the forward backend");
    }
    c.backend = GLSHIM_BACKEND_FORWARD;
    c.description += ", compatibility profile: forward backend";
    return c;
}

}  // namespace glshim::backends
