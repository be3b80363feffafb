#!/usr/bin/env bash
# Builds and runs the whole test suite twice: an optimised build, then a build under
# AddressSanitizer and UndefinedBehaviorSanitizer. The optimised build also compiles the
# examples and benchmarks, after its tests have run. Run tools/setup-debian.sh first.
set -euo pipefail
cd "$(dirname "$0")/.."
jobs=$(nproc)

# The test executables build at -O1 (EASY_TEST_OPTIMIZATION), all with -Werror. -O1 compiles the
# tests about a third faster (paired compiles, 2026-12-17: rigid_body_2dof_test 19.1 -> 13.1 s,
# flow_merge_test 21.0 -> 11.6 s, trim_test 43.2 -> 27.5 s) and computes the same numbers: g++
# does not reorder floating-point arithmetic without -ffast-math, and x86-64 without -march has
# no FMA to contract into; the Jindivik flight example (trim, modes, a 50 s turbulent run)
# writes a byte-identical CSV and report at -O1 and -O3.
#
# The examples and benchmarks are only compile-checked here, at -O1 too (EASY_CHECK_OPTIMIZATION),
# except the README's landing example, which keeps -O3: the README's first command builds it so.
#
# EASY_NO_TARGET_CLONES: the suite builds without the AVX2 copy of the AD evaluation
# (easy/detail/target_clones.hpp), which compiles a model's dual right-hand side a second time
# (paired compiles, 2026-12-18: simulate_stiff_test at -O1 27.4 -> 36.2 s, jacobian_bench
# 46.9 -> 67.8 s) and would take this run past its budget. tests/analysis/jacobian_clones_test.cpp
# lifts the option and tests the copy, bit for bit against the uncloned evaluation.
echo "== release build: the test suite"
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release -DEASY_TEST_OPTIMIZATION="-O1;-DEASY_NO_TARGET_CLONES" \
      -DEASY_CHECK_OPTIMIZATION="-O1;-DEASY_NO_TARGET_CLONES"
cmake --build build -j"$jobs" --target easy_tests
ctest --test-dir build --output-on-failure -j"$jobs"

echo "== release build: examples and benchmarks (compile check)"
cmake --build build -j"$jobs"

# -O0: instrumented optimisation is what makes this build slow. Measured on 2 cores,
# tests/components/wind/dryden_gust_test.cpp under ASan + UBSan: -O1 builds in 29.9 s and runs
# in 15.9 s, -O0 builds in 19.3 s and runs in 95-101 s (the slowest test; the next,
# simulate_stiff_test, 42 s; CTest in all 142 s).
echo "== sanitizer build (ASan + UBSan)"
cmake -S . -B build-sanitize -DCMAKE_BUILD_TYPE=None -DCMAKE_CXX_FLAGS="-O0" \
      -DEASY_SANITIZE=ON -DEASY_BUILD_BENCHMARKS=OFF -DEASY_BUILD_EXAMPLES=OFF
cmake --build build-sanitize -j"$jobs"
ASAN_OPTIONS=detect_leaks=1 UBSAN_OPTIONS=print_stacktrace=1 \
  ctest --test-dir build-sanitize --output-on-failure -j"$jobs"
echo "== all tests passed"
