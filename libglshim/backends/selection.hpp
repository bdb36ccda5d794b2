// Which backend a driver context gets: GLSHIM_BACKEND=forward|core, default by the context's profile (issue 4).
#pragma once

#include <optional>
#include <string>

#include "glshim/glshim.h"

namespace glshim::backends {

// GLSHIM_BACKEND read now: forward or core; nullopt when unset (or not one of those, after a warning).
std::optional<GlshimBackend> backendFromEnvironment();

// What glshim does with the driver context current on this thread, made current for the first
// time: `backend`, or nullopt when glshim does not serve it and passes every call through (an
// OpenGL ES context; a core profile, or GL 3.1 without ARB_compatibility, that the program
// created). `requested`: what glshim decided when it created that context itself (interposed
// creation). Compatibility contexts get the forward backend unless GLSHIM_BACKEND=core and the
// context offers GL 3.3. `description` says what the context is, for GLSHIM_LOG=info.
struct DriverContextChoice {
    std::optional<GlshimBackend> backend;
    std::string description;
};
DriverContextChoice chooseForCurrentDriverContext(std::optional<GlshimBackend> requested);

}  // namespace glshim::backends
