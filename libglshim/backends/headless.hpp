// Headless contexts glshim creates itself: OSMesa (compatibility for forward, core for core).
#pragma once

#include <functional>
#include <optional>

namespace glshim::backends {

// A new OSMesa context and the width × height pixels it draws into, as the hooks a glshim
// context runs (api/handle.hpp); the last copy of a hook frees them.
struct HeadlessDrawable {
    std::function<bool()> bind;     // makes it current on the calling thread; false if the driver refuses
    std::function<void()> release;  // leaves the calling thread without it
    std::function<void()> destroy;
    int width = 0, height = 0;      // at least 1 × 1
};
// A core-profile 3.3 context when `core`, else a compatibility one; nothing if OSMesa or the
// profile is not available or the pixels cannot be had (each warned once).
std::optional<HeadlessDrawable> createHeadlessDrawable(bool core, int width, int height);

}  // namespace glshim::backends
