// 1,000 dispersed Jindivik ACLS landings (issue 15): the landing of examples/jindivik_acls_landing
// (trimmed approach, flare, touchdown on the air cushion, slide-out, stop) with a new turbulence
// realisation and dispersed weight, approach speed, sink rate, headwind, turbulence intensity and
// trunk jet discharge coefficient per run, on all cores (easy::monte_carlo), or across MPI ranks
// when built as landing_dispersion_mpi (easy::monte_carlo_mpi; `mpirun -np N`).
//
// The dispersions are illustrations, not a certified set (each a stated assumption):
//   weight          normal 3,197 lb (the data file's), sd 150 lb, truncated to 2,600 .. 3,600 lb
//   approach speed  normal 210 ft/s, sd 6 ft/s (about 3.5 kt: speed-hold scatter), 190 .. 230
//   sink rate       normal 8 ft/s, sd 1.5 ft/s, truncated to 3 .. 13 ft/s
//   headwind        uniform 0 .. 25 kt at 50 ft
//   turbulence W20  uniform 0 .. 15 kt (calm to light, MIL-F-8785C), new seeds every run
//   trunk cd_jet    normal about the data file's value, sd 5 % (jet-hole discharge scatter)
// Writes landing_dispersion.csv (one row per run: the draws and the results), the summary on
// stdout, landing_dispersion_nz.png (histogram of the peak load factor), _scatter.png (peak load
// factor against touchdown sink rate), _height.png (the first runs' height and their envelope).
// The CSV also has each run's accepted steps and integrator restarts (its cost).
// Usage: landing_dispersion [runs = 1000] [threads = all cores; under MPI: per rank, 1]
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <string>
#include <vector>

#include "easy/analysis/monte_carlo.hpp"
#include "easy/io/number_text.hpp"
#ifdef LANDING_DISPERSION_MPI
#include "easy/analysis/monte_carlo_mpi.hpp"
#endif
#include "landing_setup.hpp"

namespace {

double truncated(double mean, double sd, double lo, double hi, double z) {
  return std::clamp(mean + sd * z, lo, hi);
}

/// One landing with the run's draws. The draws are free numbers of the run's own stream
/// (monte_carlo_run::normal, uniform), because weight, speeds and wind are options of the run
/// (they change the trim), not parameters of the model.
struct run_landing_with_draws {
  const landing::landing_data& data;
  double cd_jet_nominal;

  /// The landing; a run that ended early (run_landing's `failure`, e.g. a trunk element crushed,
  /// its local height through zero: the trunk bottomed out, outside TK's range) is thrown as a
  /// fatal error with the run's draws, so that the recorded failure says which landing it was
  /// and why.
  landing::landing_run run_or_explain(landing::landing_system& sys, const landing::run_options& o,
                                      const jindivik::flight_point& fp, double cd_jet) const {
    // recorded every 0.01 s as the single landing is: the peaks (load factor, pressures) are
    // taken from the rows, and the trunk's heave mode (about 6 Hz) needs them that dense
    auto r = landing::run_landing(sys, data, o, fp, 0.01);
    if (r.failure.empty()) return r;
    using easy::detail::format_number;
    throw easy::fatal_error("landing at weight " + format_number(o.weight) + " lb, approach speed " +
                            format_number(o.approach_speed) + " ft/s, sink rate " + format_number(o.sink_rate) +
                            " ft/s, headwind " + format_number(o.wind) + " kt, W20 " +
                            format_number(o.turbulence) + " kt, cd_jet " + format_number(cd_jet) +
                            (r.failure.find("crushed") != std::string::npos
                                 ? " (the trunk bottomed out on the runway: a contact harder than the "
                                   "trunk model's range, recorded as a failed landing): "
                                 : ": ") +
                            r.failure);
  }

  std::vector<double> operator()(landing::landing_system& sys, easy::monte_carlo_run& run) const {
    auto o = data.run;
    o.weight = truncated(o.weight, 150, 2600, 3600, run.normal(0));
    o.approach_speed = truncated(o.approach_speed, 6, 190, 230, run.normal(1));
    o.sink_rate = truncated(o.sink_rate, 1.5, 3, 13, run.normal(2));
    o.wind = 25 * run.uniform(0);
    o.turbulence = 15 * run.uniform(1);
    o.seed = 1 + static_cast<int>(run.uniform(2) * 1e6);
    const double cd_jet = cd_jet_nominal * (1 + 0.05 * run.normal(3));
    landing::configure(sys, data, o);
    sys.set_parameter("tk.cd_jet", cd_jet);
    const auto fp = landing::trim_approach(sys, data, o);
    const auto r = run_or_explain(sys, o, fp, cd_jet);
    const auto& s = r.summary;
    if (run.wants_history()) run.keep(r.sim.history);
    return {o.weight,
            o.approach_speed,
            o.sink_rate,
            o.wind,
            o.turbulence,
            cd_jet,
            s.touchdown_sink_rate,
            s.touchdown_pitch,
            s.peak_load_factor,
            s.peak_trunk_pressure,
            s.peak_cushion_pressure,
            s.slide_out_distance,
            s.stopping_distance,
            s.pitch_max,
            static_cast<double>(s.exceedances.size() + s.failures.size()),  // limits exceeded and no-landing reasons
            static_cast<double>(r.sim.steps),
            static_cast<double>(r.sim.restarts)};
  }
};

}  // namespace

int main(int argc, char** argv) try {
#ifdef LANDING_DISPERSION_MPI
  easy::mpi_environment mpi(argc, argv);
  const bool root = mpi.rank() == 0;
#else
  const bool root = true;
#endif
  // whole numbers only ("1e3", "-1", "10x" refused: easy::parse_integer); 0 threads: one per core
  const std::size_t runs = argc > 1 ? easy::parse_integer<std::size_t>(argv[1], "argument runs", 1) : 1000;
  const unsigned threads = argc > 2 ? easy::parse_integer<unsigned>(argv[2], "argument threads", 0, 1024) : 0;
  const auto data = landing::read_data(JINDIVIK_DATA, JINDIVIK_ACLS_DATA);
  landing::landing_system proto;
  landing::configure(proto, data, data.run);
  const double cd_jet = proto.parameter("tk.cd_jet");

  easy::monte_carlo_spec spec{
      .seed = 2027,
      .runs = runs,
      .outputs = {"weight", "approach_speed", "sink_rate", "wind", "w20", "cd_jet", "td_sink_rate",
                  "td_pitch", "nz_peak", "pt_peak", "pc_peak", "slide_out", "stopping_distance", "pitch_max",
                  "exceedances", "steps", "restarts"},
      .threads = threads};
  for (std::size_t i = 0; i < std::min<std::size_t>(runs, 10); ++i) spec.keep_histories.push_back(i);
  if (!root) spec.progress = {};
  const auto start = std::chrono::steady_clock::now();
#ifdef LANDING_DISPERSION_MPI
  const auto result = easy::monte_carlo_mpi(proto, spec, run_landing_with_draws{data, cd_jet});
  if (!root) return 0;
  std::printf("%d MPI ranks, %u threads each\n", mpi.size(), threads > 0 ? threads : 1);
#else
  const auto result = easy::monte_carlo(proto, spec, run_landing_with_draws{data, cd_jet});
  std::printf("%u threads\n", easy::detail::thread_count(threads));
#endif
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::printf("%zu landings in %.1f s wall: %.0f landings per hour\n\n", runs, seconds,
              static_cast<double>(runs) / seconds * 3600);
  std::printf("%s", result.summary_text().c_str());

  const auto nz = result.summary("nz_peak");
  std::printf("\npeak load factor: mean %.3f g, 99th percentile %.3f g, worst %.3f g (run %zu)\n", nz.mean,
              nz.percentile(99), nz.max, nz.max_run);
  result.write_csv("landing_dispersion.csv");
  easy::histogram_png(result, "nz_peak", {.path = "landing_dispersion_nz.png",
                                          .title = "Peak load factor after touchdown, " + std::to_string(runs) +
                                                   " landings"});
  easy::scatter_png(result, "td_sink_rate", "nz_peak",
                    {.path = "landing_dispersion_scatter.png",
                     .title = "Peak load factor [g] against touchdown sink rate [ft/s]"});
  easy::envelope_png(result, "rb.h", {.path = "landing_dispersion_height.png",
                                      .title = "Height, runs 0-9 and their envelope"});
  std::printf("wrote landing_dispersion.csv, landing_dispersion_nz.png, _scatter.png, _height.png\n");
  return 0;
} catch (const std::exception& e) {
  std::fprintf(stderr, "landing_dispersion: %s\n", e.what());
  return 1;
}
