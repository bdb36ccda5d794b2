// The thread-local current context (GL 2.1 §2.5: one current context per thread).
#include "api/context.hpp"

namespace glshim::api::detail {
__thread Context* tCurrentContext __attribute__((tls_model("initial-exec"))) = nullptr;
__thread bool tForeignCurrent __attribute__((tls_model("initial-exec"))) = false;
}  // namespace glshim::api::detail
