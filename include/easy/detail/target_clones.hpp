#pragma once
// AVX2 clones of the AD evaluation. The exact Jacobian's cost is the derivative arithmetic of
// easy::dual (N multiply-adds per operation), which is SIMD-bound: built for baseline x86-64
// (SSE2, two doubles a register) a 12-state rigid-body state Jacobian costs about 8 right-hand
// sides, built for AVX2 about 4 (docs/benchmarks.md, "The 12-state rigid body"). GCC function
// multiversioning compiles one function twice, for AVX2 and for the build's target, and picks
// the copy at load time through an ifunc resolver, so the binary still runs on any x86-64
// (GCC manual, "Common Function Attributes", target_clones; ifunc needs ELF and glibc).
//
// EASY_AD_TARGET_CLONES goes on jacobian_evaluator's one AD evaluation. `flatten` inlines the
// model's component hooks into each copy: g++ keeps a large hook out of line otherwise, and
// the out-of-line hook (where the dual arithmetic is) would exist once, for the baseline ISA.
// "avx2" does not enable FMA, so no multiply-add is contracted in either copy and both compute
// the same IEEE operations in the same order: the results are bit-identical (tested,
// tests/analysis/jacobian_clones_test.cpp).
//
// EASY_AD_CLONE_BARRIER(c), on the context a hook receives: g++ 12's IPA-CP otherwise
// specialises the hook for the context's constant fields (a null pointer), and the specialised
// copy is one `flatten` cannot inline ("SSA form does not match", ipa-inline.cc), so the hook
// stays out of line. An empty asm that may change `c` hides those constants; it costs nothing
// once the hook is inlined.
//
// Off (both macros empty) for other compilers and targets, when the build already targets
// AVX2 (__AVX2__: one copy suffices), at -O0, under AddressSanitizer (sanitizer builds compile
// at -O0 for checking, not speed), with EASY_DUAL_NO_FORCED_INLINE (the option for a fast
// compile of a large model: the clones compile the AD right-hand side twice) and with
// EASY_NO_TARGET_CLONES. Define either the same in every translation unit of a program.
#if defined(__GNUC__) && !defined(__clang__) && defined(__x86_64__) && defined(__ELF__) && \
    defined(__gnu_linux__) && defined(__OPTIMIZE__) && !defined(__AVX2__) &&                  \
    !defined(__SANITIZE_ADDRESS__) && !defined(EASY_DUAL_NO_FORCED_INLINE) &&                \
    !defined(EASY_NO_TARGET_CLONES)
#define EASY_AD_CLONES 1
#define EASY_AD_TARGET_CLONES [[gnu::target_clones("avx2", "default"), gnu::flatten]]
#define EASY_AD_CLONE_BARRIER(c) __asm__("" : "+m"(c))
#else
#define EASY_AD_CLONES 0
#define EASY_AD_TARGET_CLONES
#define EASY_AD_CLONE_BARRIER(c) static_cast<void>(0)
#endif
