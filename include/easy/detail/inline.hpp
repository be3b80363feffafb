#pragma once
// Forced inlining for the fused right-hand side. g++ 12 at -O2 leaves the per-group lambdas of
// system::evaluate_raw out of line once a model has a few components; every call then passes
// the state, input and output pointers through a captured frame on the stack, and the signals
// between components round-trip through memory. Measured on the 11-block pitch loop
// (benchmarks/rhs_bench.cpp): 11.6 ns per call out of line against 5.9 ns for the hand-written
// function. Inlining the plumbing lets the compiler see one function, as if written by hand.
//
// EASY_RESTRICT marks the state, input, derivative and output arrays of one evaluation as
// distinct (they always are: the system owns the outputs, the drivers own the rest). Without
// it every store to a derivative forces the outputs and states read after it to be reloaded.

#if defined(__GNUC__) || defined(__clang__)
#define EASY_ALWAYS_INLINE [[gnu::always_inline]] inline
#define EASY_LAMBDA_ALWAYS_INLINE __attribute__((always_inline))
#define EASY_RESTRICT __restrict__
#else
#define EASY_ALWAYS_INLINE inline
#define EASY_LAMBDA_ALWAYS_INLINE
#define EASY_RESTRICT
#endif
