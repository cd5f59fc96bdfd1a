// Internal: function multiversioning for the blade-element loops (rotor.cpp, flapping.cpp) and model.cpp's
// coupled solve, the 8-lane vector type of their short sums (Lanes, below), the lane sums of eight such
// vectors (lane_sums8) and a sign test over 8 lanes (any_lane_not_negative); inflow.cpp picks powers by lane
// index with them.
//
// Those loops are written for the compiler to vectorize over azimuth stations (8 doubles per AVX-512
// register, 4 per AVX2 register, 2 with the x86-64 baseline's SSE2). GCC's target_clones builds each marked
// function three times and picks one at load time from the CPU (__builtin_cpu_supports), so the binaries
// stay portable and the rest of the code base is compiled for the baseline only.
// (Compiling everything with -march=native instead makes GCC 12 warn inside Eigen's AVX-512 code, a
// known false positive of -Wmaybe-uninitialized in avx512fintrin.h, and ties the binaries to the CPU.)
#pragma once

#include <type_traits>

// HELIX_SINGLE_TARGET compiles one version for the instruction set of the compiler's flags instead
// (tests/model/check_vectorized.py checks each clone's loops that way).
// HELIX_HAVE_SIMD_CLONES says which (1: the clones, 0: one version).
#if defined(__GNUC__) && !defined(__clang__) && defined(__x86_64__) && defined(__linux__) && \
    !defined(HELIX_SINGLE_TARGET)
#define HELIX_HAVE_SIMD_CLONES 1
#define HELIX_SIMD_CLONES __attribute__((target_clones("avx512f", "avx2", "default")))
#else
#define HELIX_HAVE_SIMD_CLONES 0
#define HELIX_SIMD_CLONES
#endif

namespace helix::model {
// Whether the HELIX_SIMD_CLONES functions run their AVX-512 version: the loader's choice, which takes the
// first of the clones' targets that the CPU supports (or the compiler's flags under HELIX_SINGLE_TARGET).
inline bool simd_clones_use_avx512() {
#if HELIX_HAVE_SIMD_CLONES
  return __builtin_cpu_supports("avx512f");
#elif defined(__AVX512F__)
  return true;
#else
  return false;
#endif
}
}  // namespace helix::model

// kAzimuthLanes (8) doubles as one GCC vector (vector extension; one AVX-512 register, two AVX2 or four SSE2
// registers in the other clones), for the short sums of rotor.cpp and flapping.cpp: written as scalar lane
// loops, GCC unrolls those completely and then vectorizes them with half-width vectors and a store-to-load
// stall.
// Aligned to 8 and may_alias, so that a Lanes pointer may point at any 8 consecutive doubles of a double
// array. (Used by dereferencing only: a function returning a 64-byte vector would change the ABI of the
// non-AVX-512 clones, GCC's -Wpsabi.)
namespace helix::model {
typedef double Lanes __attribute__((vector_size(64), aligned(8), may_alias));
inline constexpr int kLanes = sizeof(Lanes) / sizeof(double);  // = kAzimuthLanes (blade_geometry.hpp)
// Lane indices of __builtin_shuffle on Lanes, and 8 ints (e.g. exponents of a table) to convert to them.
typedef long long LaneIndex __attribute__((vector_size(64)));
typedef int LaneExponents __attribute__((vector_size(32), aligned(4), may_alias));

// One Lanes vector as two 4-double vectors (one AVX2 register each) for the short sums of rotor.cpp: GCC 12
// keeps a 64-byte Lanes value of a loop-carried sum in AVX2 registers poorly (its avx2 clone moved the
// accumulators through the stack and general registers), two 32-byte halves it keeps in registers.
typedef double Quad __attribute__((vector_size(32), aligned(8), may_alias));
struct Quads {
  Quad lo, hi;
};
[[gnu::always_inline]] inline Quads load_quads(const double* p) {
  return {*reinterpret_cast<const Quad*>(p), *reinterpret_cast<const Quad*>(p + 4)};
}
[[gnu::always_inline]] inline void store_quads(double* p, const Quads& v) {
  *reinterpret_cast<Quad*>(p) = v.lo;
  *reinterpret_cast<Quad*>(p + 4) = v.hi;
}
[[gnu::always_inline]] inline Quads operator+(const Quads& a, const Quads& b) { return {a.lo + b.lo, a.hi + b.hi}; }
[[gnu::always_inline]] inline Quads operator*(const Quads& a, const Quads& b) { return {a.lo * b.lo, a.hi * b.hi}; }
[[gnu::always_inline]] inline Quads operator*(double s, const Quads& a) { return {s * a.lo, s * a.hi}; }
[[gnu::always_inline]] inline Quads& operator+=(Quads& a, const Quads& b) { return a = a + b; }
// The first 4 lanes alone, where the lanes beyond are padding (a struct, so that no function returns a bare
// 32-byte vector: that would change the ABI of the non-AVX clones, GCC's -Wpsabi).
struct LowQuad {
  Quad lo;
};
[[gnu::always_inline]] inline LowQuad operator+(const LowQuad& a, const LowQuad& b) { return {a.lo + b.lo}; }
[[gnu::always_inline]] inline LowQuad operator*(const LowQuad& a, const LowQuad& b) { return {a.lo * b.lo}; }
[[gnu::always_inline]] inline LowQuad operator*(double s, const LowQuad& a) { return {s * a.lo}; }
[[gnu::always_inline]] inline LowQuad& operator+=(LowQuad& a, const LowQuad& b) { return a = a + b; }
// Loads and stores of either kind.
template <class V>
[[gnu::always_inline]] inline V load_lanes(const double* p) {
  if constexpr (std::is_same_v<V, Quads>) {
    return load_quads(p);
  } else {
    return {*reinterpret_cast<const Quad*>(p)};
  }
}
[[gnu::always_inline]] inline void store_lanes(double* p, const Quads& v) { store_quads(p, v); }
[[gnu::always_inline]] inline void store_lanes(double* p, const LowQuad& v) { *reinterpret_cast<Quad*>(p) = v.lo; }

// Shuffles by constant lane indices. clang (the fuzz targets' compiler, tests/fuzz) has no
// __builtin_shuffle; its __builtin_shufflevector takes the same indices as constants.
#if defined(__clang__)
#define HELIX_SHUFFLE2(a, b, ...) __builtin_shufflevector(a, b, __VA_ARGS__)
#define HELIX_SHUFFLE1(a, ...) __builtin_shufflevector(a, a, __VA_ARGS__)
#else
#define HELIX_SHUFFLE2(a, b, ...) __builtin_shuffle(a, b, LaneIndex{__VA_ARGS__})
#define HELIX_SHUFFLE1(a, ...) __builtin_shuffle(a, LaneIndex{__VA_ARGS__})
#endif

// The lane sums of eight vectors: out[q] = v[q][0] + ... + v[q][7], as an 8 x 8 transpose-add (14 shuffles
// and 7 vector additions instead of eight horizontal sums). After the three halving steps lane i holds the
// sum of input perm(i), perm = (0 4 2 6 1 5 3 7) (3-bit reversal, its own inverse), so the inputs are read
// in that order.
[[gnu::always_inline]] inline void lane_sums8(const Lanes* v, double* out) {
  Lanes u[4], w[2];
  constexpr int perm[8] = {0, 4, 2, 6, 1, 5, 3, 7};
  for (int p = 0; p < 4; ++p) {
    const Lanes a = v[perm[2 * p]], b = v[perm[2 * p + 1]];
    u[p] = HELIX_SHUFFLE2(a, b, 0, 1, 2, 3, 8, 9, 10, 11) + HELIX_SHUFFLE2(a, b, 4, 5, 6, 7, 12, 13, 14, 15);
  }
  for (int p = 0; p < 2; ++p) {
    w[p] = HELIX_SHUFFLE2(u[2 * p], u[2 * p + 1], 0, 1, 8, 9, 4, 5, 12, 13) +
           HELIX_SHUFFLE2(u[2 * p], u[2 * p + 1], 2, 3, 10, 11, 6, 7, 14, 15);
  }
  *reinterpret_cast<Lanes*>(out) =
      HELIX_SHUFFLE2(w[0], w[1], 0, 8, 2, 10, 4, 12, 6, 14) + HELIX_SHUFFLE2(w[0], w[1], 1, 9, 3, 11, 5, 13, 7, 15);
}

// Whether any of the 8 values at v is >= 0 (including +0 and a NaN whose sign bit is clear): the AND of
// their bits, folded over the lanes, lacks the sign bit. (GCC 12 lowers a comparison of Lanes vectors to one
// scalar comparison per lane; the bitwise fold stays in vector registers.)
[[gnu::always_inline]] inline bool any_lane_not_negative(const double* v) {
  typedef long long Bits __attribute__((vector_size(64), aligned(8), may_alias));
  Bits b = *reinterpret_cast<const Bits*>(v);
  b &= HELIX_SHUFFLE1(b, 4, 5, 6, 7, 0, 1, 2, 3);
  b &= HELIX_SHUFFLE1(b, 2, 3, 0, 1, 6, 7, 4, 5);
  b &= HELIX_SHUFFLE1(b, 1, 0, 3, 2, 5, 4, 7, 6);
  return b[0] >= 0;
}
}  // namespace helix::model
