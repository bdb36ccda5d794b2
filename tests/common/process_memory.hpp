// The test process's own memory, as Linux reports it (/proc/self/statm, getrusage): what the
// memory-bound and out-of-memory tests measure and cap.
#pragma once

#include <sys/resource.h>
#include <unistd.h>

#include <cstddef>
#include <cstdio>

namespace glshim::test {

inline constexpr std::size_t kMiB = std::size_t{1} << 20;

// Field `index` of /proc/self/statm (0: the address space, 1: resident) in bytes; 0 if unreadable.
inline std::size_t statmBytes(int index) {
    std::FILE* f = std::fopen("/proc/self/statm", "r");
    if (!f) return 0;
    unsigned long fields[2] = {0, 0};
    const int got = std::fscanf(f, "%lu %lu", &fields[0], &fields[1]);
    std::fclose(f);
    return got == 2 ? fields[index] * static_cast<std::size_t>(sysconf(_SC_PAGESIZE)) : 0;
}
inline std::size_t addressSpaceBytes() { return statmBytes(0); }
inline std::size_t residentBytes() { return statmBytes(1); }

// The largest resident set the process has had.
inline std::size_t peakResidentBytes() {
    rusage u{};
    getrusage(RUSAGE_SELF, &u);
    return static_cast<std::size_t>(u.ru_maxrss) * 1024;
}

}  // namespace glshim::test
