/* -*- c++ -*- ----------------------------------------------------------
   MAGI-SPH: which vector instruction set the pair loop's block form runs
   with (issue 19). The plugin is built for plain x86-64 (SSE2); the block
   loops are compiled a second and third time for AVX2 and AVX-512
   (function target attributes, pair_magi_block.h) and one is chosen at run
   time, from what the CPU has and pair_style magi's `simd` keyword. The
   arithmetic is the same (IEEE double, no fused multiply-adds: the plugin
   is compiled in ISO mode, -ffp-contract=off), so every level gives the
   same bits; only the number of pairs per instruction differs.
------------------------------------------------------------------------- */

#ifndef LMP_MAGI_SIMD_LEVEL_H
#define LMP_MAGI_SIMD_LEVEL_H

#if defined(__x86_64__) && (defined(__GNUC__) || defined(__clang__))
#define MAGI_SIMD_X86 1
#else
#define MAGI_SIMD_X86 0
#endif

// The attributes of a loop's copies: `flatten` inlines every call below
// it, so the whole loop is generated for the target. AVX-512 with 256-bit
// vectors (its masks and 32 registers): the loops' blocks hold 15-130
// pairs, and 8-wide vectors left the short ones in their remainders
// (docs/performance.md). Clang has no prefer-vector-width in the attribute.
#define MAGI_TARGET_BASE __attribute__((flatten))
#if MAGI_SIMD_X86
#define MAGI_TARGET_AVX2 __attribute__((target("avx2"), flatten))
#if defined(__clang__)
#define MAGI_TARGET_AVX512 __attribute__((target("avx512f,avx512vl,avx512dq"), flatten))
#else
#define MAGI_TARGET_AVX512 __attribute__((target("avx512f,avx512vl,avx512dq,prefer-vector-width=256"), flatten))
#endif
#endif

#include <cstring>

namespace magi {

// AUTO: the widest the CPU has; the others: at most that one
enum SimdLevel { SIMD_UNKNOWN = -2, SIMD_AUTO = -1, SIMD_BASE = 0, SIMD_AVX2 = 1, SIMD_AVX512 = 2 };

// the widest level this CPU runs (SIMD_BASE off x86-64)
inline int simd_cpu_level()
{
#if MAGI_SIMD_X86
  __builtin_cpu_init();
  if (__builtin_cpu_supports("avx512f") && __builtin_cpu_supports("avx512vl") &&
      __builtin_cpu_supports("avx512dq"))
    return SIMD_AVX512;
  if (__builtin_cpu_supports("avx2")) return SIMD_AVX2;
#endif
  return SIMD_BASE;
}

// the level a run uses: the request, capped at what the CPU has
inline int simd_run_level(int requested)
{
  const int cpu = simd_cpu_level();
  return requested == SIMD_AUTO || requested > cpu ? cpu : requested;
}

inline const char *simd_name(int level)
{
  switch (level) {
    case SIMD_AUTO:
      return "auto";
    case SIMD_AVX2:
      return "avx2";
    case SIMD_AVX512:
      return "avx512";
    default:
      return "sse2";
  }
}

// a keyword's value: auto, sse2, avx2, avx512 (SIMD_UNKNOWN: none of them)
inline int simd_parse(const char *word)
{
  for (int l = SIMD_AUTO; l <= SIMD_AVX512; l++)
    if (std::strcmp(word, simd_name(l)) == 0) return l;
  return SIMD_UNKNOWN;
}

}    // namespace magi

#endif
