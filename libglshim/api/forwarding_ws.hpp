// What the generated window-system forwarders (GLX, EGL, OSMesa) need: the driver's entry points.
#pragma once

#include "backends/forward/proc.hpp"
