#!/usr/bin/env bash
# Compile time of a translation unit holding the synthetic network of N = 10 ... 120 components
# (instantiating its system and right-hand side), at -O2, against the same TU without a model;
# with EASY_SIMULATE=1 the TU also calls easy::simulate (rk4 and dopri5 compiled), with
# EASY_SIMULATE=2 easy::simulate<easy::with_stiff> (the model on a dual number too).
# Run from the repository root: bash benchmarks/compile_time.sh [sizes...]
#   EASY_SIMULATE=1 ROUNDS=5 bash benchmarks/compile_time.sh 0 60 120
# ROUNDS (default 1) compiles every size that many times, the sizes interleaved within each round
# (so that a slow spell of a shared machine falls on all sizes alike), and prints the median CPU
# seconds with the range. EASY_INCLUDE points at another include/ tree (e.g. an older commit's,
# from `git archive <commit> include | tar -x -C /tmp/old`) to compare two versions.
set -euo pipefail
cd "$(dirname "$0")/.."
cxx=${CXX:-g++}
include=${EASY_INCLUDE:-include}
flags="-std=c++20 -O2 -I$include -Ibenchmarks -isystem /usr/include/eigen3"
simulate=${EASY_SIMULATE:-0}
rounds=${ROUNDS:-1}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
tu() {
  cat <<CPP
#include "synthetic_network.hpp"
#if EASY_SIMULATE
#include "easy/analysis/simulate.hpp"
#endif
#if EASY_NETWORK_SIZE > 0
using sys_t = easy::system<bench::network_model<EASY_NETWORK_SIZE>>;
sys_t sys;
void rhs(const sys_t::state_type& x, sys_t::state_type& dx) { sys(x, dx, 0.0); }
#if EASY_SIMULATE == 1
double run() { return easy::simulate(sys, {.t1 = 1}).final_time; }
#elif EASY_SIMULATE == 2
double run() { return easy::simulate<easy::with_stiff>(sys, {.t1 = 1, .method = easy::integrator::bdf}).final_time; }
#endif
#endif
int main() { return 0; }
CPP
}
tu > "$tmp/tu.cpp"
sizes=${*:-0 10 30 60}
# CPU seconds (user + system) rather than wall seconds: they grow less when other work shares
# the machine.
declare -A cpu peak
for r in $(seq "$rounds"); do
  for n in $sizes; do
    /usr/bin/time -f "%U %S %M" -o "$tmp/t" $cxx $flags -DEASY_SIMULATE=$simulate \
      -DEASY_NETWORK_SIZE=$n -c "$tmp/tu.cpp" -o "$tmp/tu.o"
    read -r user sys mem < "$tmp/t"
    cpu[$n]+="$(echo "$user + $sys" | bc) "
    peak[$n]=$((mem / 1024))
  done
done
printf "%-12s %-8s %-8s %-28s %s\n" components states wires "cpu s: median (min-max)" "peak MB"
for n in $sizes; do
  sorted=($(printf "%s\n" ${cpu[$n]} | sort -n))
  count=${#sorted[@]}
  median=${sorted[$((count / 2))]}
  printf "%-12s %-8s %-8s %-28s %d\n" $n $((2 * n)) $((3 * n)) \
    "$median (${sorted[0]}-${sorted[$((count - 1))]})" "${peak[$n]}"
done
