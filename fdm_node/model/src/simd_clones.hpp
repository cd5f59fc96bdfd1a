// Internal: function multiversioning for the blade-element loops (rotor.cpp, flapping.cpp), and the 8-lane
// vector type of rotor.cpp's short sums (Lanes, below).
//
// Those loops are written for the compiler to vectorize over azimuth stations (8 doubles per AVX-512
// register, 4 per AVX2 register, 2 with the x86-64 baseline's SSE2). GCC's target_clones builds each marked
// function three times and picks one at load time from the CPU (__builtin_cpu_supports), so the binaries
// stay portable and the rest of the code base (Eigen in particular) is compiled for the baseline only.
// (Compiling everything with -march=native instead makes GCC 12 warn inside Eigen's AVX-512 code, a
// known false positive of -Wmaybe-uninitialized in avx512fintrin.h, and ties the binaries to the CPU.)
#pragma once

#if defined(__GNUC__) && !defined(__clang__) && defined(__x86_64__) && defined(__linux__)
#define HELIX_SIMD_CLONES __attribute__((target_clones("avx512f", "avx2", "default")))
#else
#define HELIX_SIMD_CLONES
#endif

// kAzimuthLanes (8) doubles as one GCC vector (vector extension; one AVX-512 register, two AVX2 or four SSE2
// registers in the other clones), for the short product loops of rotor.cpp: written as scalar lane loops, GCC
// unrolls those completely and then vectorizes them with half-width vectors and a store-to-load stall.
// Aligned to 8 and may_alias, so that a Lanes pointer may point at any 8 consecutive doubles of a double
// array. (Used by dereferencing only: a function returning a 64-byte vector would change the ABI of the
// non-AVX-512 clones, GCC's -Wpsabi.)
namespace helix::model {
typedef double Lanes __attribute__((vector_size(64), aligned(8), may_alias));
}  // namespace helix::model
