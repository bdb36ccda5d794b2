// Enable-state lookup shared by glEnable, glIsEnabled, glGet* and glPushAttrib (GL 2.1 §2.14, Table 6.x).
#pragma once

#include "api/common.hpp"

namespace glshim::api {

// Caps glshim records without interpreting; sets *initial to the cap's initial value.
bool otherCapInitial(GLenum cap, bool* initial);
// The enable flag glshim owns for cap (lighting, lights, color material, normals, color sum), to
// read; nullptr for another cap.
const bool* ownedEnable(const Context& c, GLenum cap);
// The same flag to write: the lighting group's flags mark the group changed, so write only a
// value that differs.
bool* editOwnedEnable(Context& c, GLenum cap);
// Reads any known cap; false if the cap is unknown.
bool queryEnable(Context& c, GLenum cap, bool* value);

}  // namespace glshim::api
