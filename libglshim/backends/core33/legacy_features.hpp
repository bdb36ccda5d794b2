// GL 1.x features with no core-profile equivalent: naming them and dropping them with one warning per feature (issue 4).
#pragma once

#include <GL/gl.h>

#include <cstdint>

namespace glshim::backends::core33 {

// The fixed-function feature the GL 1.x command `name` belongs to ("fog", "the texture
// environment", ...), for messages; a generic phrase for commands not in the table.
const char* legacyCommandFeature(const char* name);

// The feature a capability enables when it has no meaning in the core profile (GL_FOG: "fog"),
// or nullptr when the capability is valid there (GL_DEPTH_TEST, GL_BLEND, ...). GL_TEXTURE_2D is
// not in this list: the core backend emulates it on texture unit 0.
const char* legacyCapFeature(GLenum cap);
// The enum's name for messages ("GL_FOG"), or nullptr when it is not a legacy capability.
const char* legacyCapName(GLenum cap);

// A forwarded command that has no core-profile equivalent reached a context with the core
// backend: warns once per feature ("glFogf: fog has no core-profile equivalent; ignored").
void dropLegacyCommand(const char* name);
// glEnable of a legacy-only capability under the core backend: warns once per feature.
void dropLegacyCap(GLenum cap);
// Warns once per feature that `what` is not emulated by the core backend (free-form feature text).
void warnNotEmulated(const char* what, const char* feature);

// Legacy commands and capabilities dropped so far in this process (diagnostics).
std::uint64_t droppedLegacyCalls();

}  // namespace glshim::backends::core33
