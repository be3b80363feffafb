// 1,000 dispersed Jindivik descents through turbulence (dispersion_campaign.hpp): the closed
// loop of examples/jindivik_flight with a new turbulence realisation, dispersed turbulence
// intensity, shear and aerodynamics per run, on all cores (easy::monte_carlo), or across MPI
// ranks when built as jindivik_dispersion_mpi (easy::monte_carlo_mpi; `mpirun -np N`).
// Writes jindivik_dispersion.csv (one row per run), the summary on stdout, and the plots
// jindivik_dispersion_nz.png (histogram of the peak load factor), _scatter.png (peak load
// factor against W20), _height.png (the first 20 runs' height and their envelope).
// Usage: jindivik_dispersion [runs = 1000] [threads = all cores; under MPI: per rank, 1]
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <string>

#include "dispersion_campaign.hpp"
#include "easy/analysis/monte_carlo.hpp"
#include "easy/io/number_text.hpp"
#ifdef JINDIVIK_DISPERSION_MPI
#include "easy/analysis/monte_carlo_mpi.hpp"
#endif

int main(int argc, char** argv) try {
#ifdef JINDIVIK_DISPERSION_MPI
  easy::mpi_environment mpi(argc, argv);
  const bool root = mpi.rank() == 0;
#else
  const bool root = true;
#endif
  namespace jd = jindivik_dispersion;
  // whole numbers only ("1e3", "-1", "10x" refused: easy::parse_integer); 0 threads: one per core
  const std::size_t runs = argc > 1 ? easy::parse_integer<std::size_t>(argv[1], "argument runs", 1) : 1000;
  const unsigned threads = argc > 2 ? easy::parse_integer<unsigned>(argv[2], "argument threads", 0, 1024) : 0;
  const auto proto = jd::prototype(JINDIVIK_DATA);
  auto spec = jd::spec(runs, threads);
  if (!root) spec.progress = {};
  const auto start = std::chrono::steady_clock::now();
#ifdef JINDIVIK_DISPERSION_MPI
  const auto result = easy::monte_carlo_mpi(proto, spec, jd::run_flight{});
  if (!root) return 0;
  std::printf("%d MPI ranks, %u threads each\n", mpi.size(), threads > 0 ? threads : 1);
#else
  const auto result = easy::monte_carlo(proto, spec, jd::run_flight{});
  std::printf("%u threads\n", easy::detail::thread_count(threads));
#endif
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::printf("%zu runs of %.0f s in %.2f s wall: %.0f runs per hour\n\n", runs, jd::t_end, seconds,
              static_cast<double>(runs) / seconds * 3600);
  std::printf("%s", result.summary_text().c_str());

  // The worst run, rerun alone: the same numbers.
  const auto worst = result.summary("nz_max");
  const auto again = easy::monte_carlo_single(proto, spec, worst.max_run, jd::run_flight{});
  std::printf("\nhighest peak load factor %.4f in run %zu (seed %llu); rerun alone: %.4f (%s)\n", worst.max,
              worst.max_run, static_cast<unsigned long long>(again.seed), again.outputs[0],
              again.outputs == result.runs[worst.max_run].outputs ? "identical" : "DIFFERENT");

  result.write_csv("jindivik_dispersion.csv");
  easy::histogram_png(result, "nz_max", {.path = "jindivik_dispersion_nz.png",
                                         .title = "Peak normal load factor, " + std::to_string(runs) + " descents"});
  easy::scatter_png(result, "gust.w20", "nz_max", {.path = "jindivik_dispersion_scatter.png",
                                                   .title = "Peak load factor against turbulence W20 [ft/s]"});
  easy::envelope_png(result, "rb.h", {.path = "jindivik_dispersion_height.png",
                                      .title = "Height, runs 0-19 and their envelope"});
  std::printf("wrote jindivik_dispersion.csv, jindivik_dispersion_nz.png, _scatter.png, _height.png\n");
  return 0;
} catch (const std::exception& e) {
  std::fprintf(stderr, "jindivik_dispersion: %s\n", e.what());
  return 1;
}
