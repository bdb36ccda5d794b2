// Diagnostics on stderr: GLSHIM_LOG=warn|info|debug (default warn), each warning once per cause.
#pragma once

#include <string>

namespace glshim::support {

enum class LogLevel { Off = 0, Warn = 1, Info = 2, Debug = 3 };

LogLevel logLevel();
void warnOnce(const std::string& message);
void logInfo(const std::string& message);
void logDebug(const std::string& message);

}  // namespace glshim::support
