// Non-stop floating point inside glshim's entry points: a caller's unmasked FP traps never fire on glshim's own arithmetic (spec notes §10).
#pragma once

#include <cfenv>

#if defined(__SSE__)
#include <xmmintrin.h>
#endif

namespace glshim::support {

// NOTE: glshim's arithmetic on hostile values leans on IEEE non-stop semantics: the evaluator and
// the kernels let 1/0, 0·∞, ∞−∞, overflow and NaN comparisons happen and define the outcome
// afterwards (spec notes §10: NaN clamps to 0, +∞ to 1). A program that unmasked traps
// (feenableexcept, _MM_SET_EXCEPTION_MASK) would get SIGFPE inside a GL call instead. While a
// NonStopFloatingPoint is alive the traps are held (C99 7.6.4.2, feholdexcept); on exit the
// caller's environment is put back exactly, flags included, so glshim's internal exceptions neither
// trap nor leak into the caller's sticky flags, and the results are those of the default
// environment. With no trap unmasked (the normal case) it costs one read of the control registers.
class NonStopFloatingPoint {
public:
    NonStopFloatingPoint() noexcept : held_(trapsUnmasked()) {
        if (held_) std::feholdexcept(&saved_);
    }
    ~NonStopFloatingPoint() {
        if (held_) std::fesetenv(&saved_);
    }
    NonStopFloatingPoint(const NonStopFloatingPoint&) = delete;
    NonStopFloatingPoint& operator=(const NonStopFloatingPoint&) = delete;

    // True if any floating-point exception would trap on this thread.
    static bool trapsUnmasked() noexcept {
#if defined(__SSE__)
        // MXCSR exception masks (bits 7-12: invalid, denormal, divide, overflow, underflow,
        // precision): the SSE unit does glshim's float and double arithmetic.
        constexpr unsigned kMasks = 0x1F80u;
        if ((_mm_getcsr() & kMasks) != kMasks) return true;
#endif
#if defined(__x86_64__) || defined(__i386__)
        // The x87 control word's masks (bits 0-5), read inline: fegetexcept is a libm call,
        // and this runs on every glVertex.
        unsigned short cw;
        __asm__ volatile("fnstcw %0" : "=m"(cw));
        return (cw & 0x3Fu) != 0x3Fu;
#elif defined(__GLIBC__)
        return fegetexcept() != 0;  // the only unit's enabled traps
#else
        return false;
#endif
    }

private:
    bool held_;
    std::fenv_t saved_{};
};

}  // namespace glshim::support
