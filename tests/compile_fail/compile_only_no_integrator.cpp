// Diagnostic: easy::compile_only<> with no integrator would compile a simulate call that can run
// nothing; it is refused at compile time.
// expect: lists no integrator
#include "easy/analysis/simulate.hpp"

int main() {
#ifdef EASY_FLIP
  constexpr auto set = easy::compile_only<>;
#else
  constexpr auto set = easy::compile_only<easy::integrator::bdf>;
#endif
  return easy::compiles(set, easy::integrator::bdf) ? 0 : 1;
}
