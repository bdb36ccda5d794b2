// The driver's entry points: resolution below glshim and the cached pointer each caller keeps (drop-in use).
#pragma once

#include <atomic>
#include <cstddef>

namespace glshim::forward {

// The driver's definition of a GL or window-system function, or nullptr: the next definition
// after glshim (RTLD_NEXT), then the GL libraries the program dlopened and those glshim loaded
// itself (driver_libraries.cpp), then the driver's get-proc-address.
void* driverSym(const char* name);

// A driver entry point, resolved on first use and cached once found.
template <typename F>
class Proc {
public:
    explicit constexpr Proc(const char* name) : name_(name) {}
    F get() {
        F f = fn_.load(std::memory_order_acquire);
        if (!f) {
            f = reinterpret_cast<F>(driverSym(name_));
            if (f) fn_.store(f, std::memory_order_release);
        }
        return f;
    }

private:
    const char* name_;
    std::atomic<F> fn_{nullptr};
};

// One generated forwarder (cmake/gen_forwarders.py): the name and the forwarder's own address,
// which the exported symbol keeps unless glshim defines the name itself.
struct ForwarderEntry {
    const char* name;
    void* fn;
};

// A window-system function the driver does not provide was called: one clear error on stderr
// naming the library that should have provided it.
void missingDriverFunction(const char* name, const char* library);

}  // namespace glshim::forward
