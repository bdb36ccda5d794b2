// The oracle's deviation probes: OSMesa-only code that shows each known Mesa deviation
// (spec notes §10).
#pragma once

#include <string>

namespace glshim::test::mesa {

// Runs the probe called `name` against the current OSMesa context setup (it creates its own) and
// prints "key value..." lines to stdout. Returns false for an unknown name.
bool runDeviationProbe(const std::string& name);

// The probe names, one per line.
void listDeviationProbes();

}  // namespace glshim::test::mesa
