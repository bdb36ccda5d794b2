// Stream indices of a SoA batch as the SIMD kernels read and write it (GL 2.1 §2.14).
#pragma once

namespace glshim::kernels {

inline constexpr int kPx = 0, kPy = 1, kPz = 2, kPw = 3, kNx = 4, kNy = 5, kNz = 6, kCr = 7, kCg = 8, kCb = 9, kCa = 10,
                     kInStreams = 11;
// Output streams: four RGBA groups.
inline constexpr int kFrontPrimary = 0, kFrontSecondary = 4, kBackPrimary = 8, kBackSecondary = 12, kOutStreams = 16;

// The compiled code a key takes (architecture: principle 1): a one-sided key with exactly one light
// has its own code per kind of light, with no loop; other keys loop over their lights, with the
// number of sides fixed at compile time.
enum class KernelShape : unsigned char { OneDirectional, OnePositional, OneSidedLights, TwoSidedLights };

// Unit-stride float streams; a null output is not written. A packed group is one interleaved
// array instead (xyzw positions, xyz normals, rgba colors: a program's own vertex arrays, or a
// driver's color array): its first stream points to it, and the group's other streams are unused.
struct SoaIo {
    const float* in[kInStreams] = {};
    float* out[kOutStreams] = {};
    bool packedPosition = false, packedNormal = false, packedColor = false;
    bool packedOut[4] = {};  // front primary, front secondary, back primary, back secondary
};

}  // namespace glshim::kernels
