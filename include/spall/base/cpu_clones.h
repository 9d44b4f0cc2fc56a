#pragma once

/**
 * Compute-bound kernels are compiled twice with GCC's target_clones: for x86-64-v3
 * (AVX2, FMA) and for plain x86-64. The loader picks the one the CPU runs, so the
 * binary stays portable and still uses 256-bit vectors where they exist.
 * SPALL_ALWAYS_INLINE makes the helpers of a cloned kernel inline into each clone
 * (a call would leave them compiled once, for the plain target).
 */
#if defined(__GNUC__) && defined(__x86_64__) && !defined(__clang__)
#  define SPALL_ALWAYS_INLINE inline __attribute__ ((always_inline))
#  define SPALL_CPU_CLONES __attribute__ ((target_clones ("arch=x86-64-v3", "default")))
#else
#  define SPALL_ALWAYS_INLINE inline
#  define SPALL_CPU_CLONES
#endif
