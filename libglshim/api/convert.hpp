// Component conversions of GL 2.1 Table 2.9 shared by glColor/glNormal and the color/normal arrays (GL 2.1 §2.7, §2.8).
#pragma once

#include "api/common.hpp"

namespace glshim::api {

// Signed integer types (2c+1)/(2^b−1), unsigned types c/(2^b−1), floating-point types as given.
inline float conv(GLfloat c) { return c; }
inline float conv(GLdouble c) { return static_cast<float>(c); }
inline float conv(GLbyte c) { return signedToFloat(c); }
inline float conv(GLshort c) { return signedToFloat(c); }
inline float conv(GLint c) { return signedToFloat(c); }
inline float conv(GLubyte c) { return unsignedToFloat(c); }
inline float conv(GLushort c) { return unsignedToFloat(c); }
inline float conv(GLuint c) { return unsignedToFloat(c); }

}  // namespace glshim::api
