#pragma once
// SPLAT_INLINE: always inline a small function into its caller. The pair loop and the momentum
// terms are written as nested lambdas and small functions; past GCC's inlining budget a pair
// body becomes a call per pair with its operands spilled (measured: the momentum pass 2.5x slower).
#if defined(__GNUC__) || defined(__clang__)
#define SPLAT_INLINE __attribute__((always_inline)) inline
#define SPLAT_INLINE_LAMBDA __attribute__((always_inline))
#else
#define SPLAT_INLINE inline
#define SPLAT_INLINE_LAMBDA
#endif
