// Which backend a driver context gets: GLSHIM_BACKEND=forward|core, default by the context's profile (issue 4).
#pragma once

#include <optional>

#include "glshim/glshim.h"

namespace glshim::backends::core33 {

// GLSHIM_BACKEND read now: forward or core; nullopt when unset (or not one of those, after a warning).
std::optional<GlshimBackend> backendFromEnvironment();

// The backend for the driver context current on this thread, made current for the first time.
// `requested`: what glshim decided when it created that context itself (interposed creation).
// Core-profile contexts get the core backend, others the forward backend unless GLSHIM_BACKEND=core
// and the context offers GL 3.3.
GlshimBackend chooseForCurrentDriverContext(std::optional<GlshimBackend> requested);

}  // namespace glshim::backends::core33
