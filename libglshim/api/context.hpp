// A glshim context as the GL entry points own it: the state groups, the display lists, the pipeline and the backend; the thread's current one (GL 2.1 §2.5).
#pragma once

#include <memory>

#include "api/display_lists.hpp"
#include "backends/backend.hpp"
#include "geometry/pipeline.hpp"
#include "glshim/glshim.h"
#include "state/context.hpp"

namespace glshim::api {

// The composition: state groups below (state::Context, which validate and geometry read), and
// what only the entry points hold: the lists they record and replay, the pipeline they feed, the
// backend it draws with.
struct Context : glshim::state::Context {
    explicit Context(GlshimBackend b) : glshim::state::Context(b) {}
    Context(const Context&) = delete;
    Context& operator=(const Context&) = delete;

    DisplayLists lists;
    geometry::Pipeline pipeline;
    std::unique_ptr<backends::Backend> backendImpl;  // where lit primitives go (nullptr: nowhere)

    void setBackend(std::unique_ptr<backends::Backend> b) {
        backendImpl = std::move(b);
        pipeline.setBackend(backendImpl.get());
    }
    // The driver below the backend, for the commands glshim does not own (nullptr: none).
    backends::DriverPassthrough* driver() const { return backendImpl ? backendImpl->driver() : nullptr; }
};

namespace detail {
// NOTE: initial-exec TLS: every entry point reads it, and the default model for a shared library
// (general dynamic) makes each read a call to __tls_get_addr. The 8 bytes come from the static
// TLS block, which glibc keeps room in for libraries loaded later too (Mesa's libGL does the same
// for its dispatch pointer). __thread rather than thread_local: a pointer needs no dynamic
// initialisation, and an extern thread_local is read through an initialisation check.
extern __thread Context* tCurrentContext __attribute__((tls_model("initial-exec"), visibility("hidden")));
// The calling thread's current driver context is one glshim does not serve (OpenGL ES, a core
// profile the program created): glshim's entry points hand every call to the driver as issued.
extern __thread bool tForeignCurrent __attribute__((tls_model("initial-exec"), visibility("hidden")));
}  // namespace detail

// The calling thread's current context (thread-local), or nullptr.
inline Context* current() { return detail::tCurrentContext; }
inline void setCurrent(Context* ctx) { detail::tCurrentContext = ctx; }
inline bool foreignCurrent() { return detail::tForeignCurrent; }
inline void setForeignCurrent(bool foreign) { detail::tForeignCurrent = foreign; }

}  // namespace glshim::api
