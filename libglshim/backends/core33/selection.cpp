// Backend choice for driver contexts: the context's profile (GL 3.2 §6.1.5 CONTEXT_PROFILE_MASK) and GLSHIM_BACKEND (issue 4).
#include "backends/core33/selection.hpp"

#include <GL/gl.h>
#include <GL/glext.h>

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>

#include "backends/forward/forwarding.hpp"
#include "state/log.hpp"

namespace glshim::backends::core33 {

namespace {

struct Profile {
    int major = 0, minor = 0;
    bool core = false;
    bool atLeast(int maj, int min) const { return major > maj || (major == maj && minor >= min); }
};

// The current driver context's version and profile; 0.0 when it cannot be asked (or is GL ES).
Profile currentProfile() {
    static forward::Proc<const GLubyte* (*)(GLenum)> getString("glGetString");
    static forward::Proc<void (*)(GLenum, GLint*)> getIntegerv("glGetIntegerv");
    Profile p;
    auto* gs = getString.get();
    const char* version = gs ? reinterpret_cast<const char*>(gs(GL_VERSION)) : nullptr;
    if (!version || std::sscanf(version, "%d.%d", &p.major, &p.minor) != 2) return Profile{};
    // NOTE: CONTEXT_PROFILE_MASK exists from GL 3.2 on; asking an older context raises an error.
    if (p.atLeast(3, 2) && getIntegerv.get()) {
        GLint mask = 0;
        getIntegerv.get()(GL_CONTEXT_PROFILE_MASK, &mask);
        p.core = (mask & GL_CONTEXT_CORE_PROFILE_BIT) != 0;
    }
    return p;
}

}  // namespace

std::optional<GlshimBackend> backendFromEnvironment() {
    const char* v = std::getenv("GLSHIM_BACKEND");
    if (!v || !*v) return std::nullopt;
    if (std::strcmp(v, "forward") == 0) return GLSHIM_BACKEND_FORWARD;
    if (std::strcmp(v, "core") == 0) return GLSHIM_BACKEND_CORE;
    state::warnOnce(std::string("GLSHIM_BACKEND=") + v + " is not forward or core; using the default");
    return std::nullopt;
}

GlshimBackend chooseForCurrentDriverContext(std::optional<GlshimBackend> requested) {
    const Profile p = currentProfile();
    const std::optional<GlshimBackend> env = backendFromEnvironment();
    if (p.core) {
        // A core context has no fixed-function pipeline for the forward backend to draw with.
        if (env == GLSHIM_BACKEND_FORWARD || requested == GLSHIM_BACKEND_FORWARD)
            state::warnOnce("GLSHIM_BACKEND=forward on a core-profile context: the forward backend needs a "
                            "compatibility context; using the core backend");
        return GLSHIM_BACKEND_CORE;
    }
    const std::optional<GlshimBackend> want = requested ? requested : env;
    if (want == GLSHIM_BACKEND_CORE) {
        if (p.atLeast(3, 3)) return GLSHIM_BACKEND_CORE;
        state::warnOnce("GLSHIM_BACKEND=core needs GL 3.3; this context offers " + std::to_string(p.major) + "." +
                        std::to_string(p.minor) + ": using the forward backend");
    }
    return GLSHIM_BACKEND_FORWARD;
}

}  // namespace glshim::backends::core33
