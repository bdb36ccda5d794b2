// Headless contexts glshim creates itself: OSMesa (compatibility for forward, core for core).
#pragma once

#include "glshim/glshim.h"

namespace glshim::backends {

// A context over a new OSMesa context of desc.width × desc.height; nullptr if OSMesa or the
// requested profile is not available.
GlshimContext* createHeadlessContext(const GlshimContextDesc& desc);

}  // namespace glshim::backends
