// Diagnostics on stderr, GLSHIM_LOG=off|warn|info|debug; warnings are printed once per message.
#include "support/log.hpp"

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <mutex>
#include <set>

namespace glshim::support {

LogLevel logLevel() {
    static const LogLevel level = [] {
        const char* v = std::getenv("GLSHIM_LOG");
        if (!v || !*v || std::strcmp(v, "warn") == 0) return LogLevel::Warn;
        if (std::strcmp(v, "off") == 0) return LogLevel::Off;
        if (std::strcmp(v, "info") == 0) return LogLevel::Info;
        if (std::strcmp(v, "debug") == 0) return LogLevel::Debug;
        std::fprintf(stderr, "glshim: warning: GLSHIM_LOG=%s is not off, warn, info or debug; using warn\n", v);
        return LogLevel::Warn;
    }();
    return level;
}

void warnOnce(const std::string& message) {
    if (logLevel() < LogLevel::Warn) return;
    static std::mutex m;
    static std::set<std::string> seen;
    std::lock_guard<std::mutex> lock(m);
    if (!seen.insert(message).second) return;
    std::fprintf(stderr, "glshim: warning: %s\n", message.c_str());
}

void logInfo(const std::string& message) {
    if (logLevel() >= LogLevel::Info) std::fprintf(stderr, "glshim: %s\n", message.c_str());
}

void logDebug(const std::string& message) {
    if (logLevel() >= LogLevel::Debug) std::fprintf(stderr, "glshim: debug: %s\n", message.c_str());
}

}  // namespace glshim::support
