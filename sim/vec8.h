// 8 doubles as one vector (GCC vector extensions, no intrinsics: any target compiles them; with
// AVX-512 one register), unaligned loads and stores, and an 8 x 8 transpose. Only for sim/'s
// kernels, which are built for the host's vector unit (sim/CMakeLists.txt).
#pragma once
#include <cstdint>
#include <cstring>

namespace silo::sim {

// GCC vector extensions (no intrinsics: any target compiles them, AVX-512 in one register).
typedef double Vec8 __attribute__((vector_size(64)));
typedef std::int64_t Idx8 __attribute__((vector_size(64)));

// Two-source shuffle with constant indices: GCC's __builtin_shuffle, or clang's __builtin_shufflevector
// (the fuzz build, fuzz/CMakeLists.txt, is clang's); the same lanes either way.
#if defined(__clang__)
#define SILO_SHUFFLE8(a, b, ...) __builtin_shufflevector(a, b, __VA_ARGS__)
#else
#define SILO_SHUFFLE8(a, b, ...) __builtin_shuffle(a, b, Idx8{__VA_ARGS__})
#endif

// (out-parameter, not a return value: a vector returned by value would have a different ABI
// with and without AVX-512, which GCC warns about when the engine is built without it)
[[gnu::always_inline]] inline void load8(Vec8& v, const double* p) { std::memcpy(&v, p, sizeof v); }
[[gnu::always_inline]] inline void store8(double* p, Vec8 v) { std::memcpy(p, &v, sizeof v); }

// In place: r[a][b] <- r[b][a] (rows of 8 doubles), in three rounds of shuffles.
[[gnu::always_inline]] inline void transpose8(Vec8 r[8]) {
  Vec8 t[8], u[8];
  for (int k = 0; k < 8; k += 2) {  // interleave pairs of rows, 1 lane at a time
    t[k] = SILO_SHUFFLE8(r[k], r[k + 1], 0, 8, 2, 10, 4, 12, 6, 14);
    t[k + 1] = SILO_SHUFFLE8(r[k], r[k + 1], 1, 9, 3, 11, 5, 13, 7, 15);
  }
  for (int k = 0; k < 8; k += 4) {  // 2 lanes at a time
    u[k] = SILO_SHUFFLE8(t[k], t[k + 2], 0, 1, 8, 9, 4, 5, 12, 13);
    u[k + 1] = SILO_SHUFFLE8(t[k + 1], t[k + 3], 0, 1, 8, 9, 4, 5, 12, 13);
    u[k + 2] = SILO_SHUFFLE8(t[k], t[k + 2], 2, 3, 10, 11, 6, 7, 14, 15);
    u[k + 3] = SILO_SHUFFLE8(t[k + 1], t[k + 3], 2, 3, 10, 11, 6, 7, 14, 15);
  }
  for (int k = 0; k < 4; ++k) {  // 4 lanes at a time
    r[k] = SILO_SHUFFLE8(u[k], u[k + 4], 0, 1, 2, 3, 8, 9, 10, 11);
    r[k + 4] = SILO_SHUFFLE8(u[k], u[k + 4], 4, 5, 6, 7, 12, 13, 14, 15);
  }
}

}  // namespace silo::sim
