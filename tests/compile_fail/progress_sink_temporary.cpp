// Diagnostic: a temporary lambda with captures given as a Monte Carlo progress sink would dangle
// (easy::progress_sink keeps a pointer to its callable, not a copy).
// expect: keeps a reference to its callable
#include <cstddef>

#include "easy/analysis/monte_carlo.hpp"

int main() {
  std::size_t reports = 0;
  auto count = [&reports](const easy::monte_carlo_progress&) { ++reports; };
  easy::monte_carlo_spec spec;
#ifdef EASY_FLIP
  spec.progress = [&reports](const easy::monte_carlo_progress&) { ++reports; };
#else
  spec.progress = count;
#endif
  spec.progress(easy::monte_carlo_progress{});
  return static_cast<int>(reports) - 1;
}
