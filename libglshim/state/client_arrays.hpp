// Client vertex arrays and buffer objects glshim tracks (GL 2.1 §2.8, §2.9).
#pragma once

namespace glshim::state {

struct ClientArrays {};

}  // namespace glshim::state
