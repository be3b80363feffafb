// The slide-out's modes (docs/landing.md, "Stability of the slide-out"): runs the default landing
// to t = tend, trims the state there with the runway speed held (rb.u unsteady; position and
// heading neutral), linearizes it (easy::linearize) and prints its modes (easy::modal_report).
// Arguments name=value: tend [s] (40), method (1 bdf, 0 rosenbrock4), damp [lb*s/ft per ft^2 of
// flattened area: a trunk damping table c = damp * A], sink [ft/s], ah [ft] (approach height),
// and any scalar model parameter by name, e.g. tk.film_gap=0.002 (T1's value: unstable).
// Not part of the default build (EXCLUDE_FROM_ALL):
//   cmake --build build -j1 --target jindivik_slide_out_modes
//   ./build/examples/jindivik_acls_landing/jindivik_slide_out_modes tend=40 tk.film_gap=0.002
#include <stdexcept>
#include <ctime>
#include <cstdio>
#include <iostream>
#include "easy/analysis/modal.hpp"
#include "easy/io/number_text.hpp"
#include "landing_setup.hpp"
int main(int argc, char** argv) {
  auto d = landing::read_data(JINDIVIK_DATA, JINDIVIK_ACLS_DATA);
  auto o = d.run;
  double damp = 0, tend = 40; int method = 1;
  std::vector<std::pair<std::string, double>> sets;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    const auto e = a.find('=');
    if (e == std::string::npos || e == 0) {
      std::fprintf(stderr, "jindivik_slide_out_modes: argument '%s' is not name=value\n", argv[i]);
      return 1;
    }
    const std::string n = a.substr(0, e), text = a.substr(e + 1);
    try {
      if (n == "method") {
        method = easy::parse_integer<int>(text, "argument method", 0, 1);
        continue;
      }
      const double v = easy::parse_decimal(text, "argument " + n);
      if (n == "damp") damp = v;
      else if (n == "tend") tend = v;
      else if (n == "sink") o.sink_rate = v;
      else if (n == "ah") o.approach_height = v;
      else sets.push_back({n, v});  // a model parameter: set_parameter refuses an unknown name
    } catch (const std::invalid_argument& x) {
      std::fprintf(stderr, "jindivik_slide_out_modes: %s\n", x.what());
      return 1;
    }
  }
  o.t_max = tend;
  landing::landing_system sys;
  landing::configure(sys, d, o);
  auto tp = sys.params<"tk">();
  if (damp > 0) { tp.damping_area = {0.0, 100.0}; tp.damping = {0.0, 100.0 * damp}; }
  sys.set_params<"tk">(tp);
  for (auto& [n, v] : sets) sys.set_parameter(n, v);
  auto fp = landing::trim_approach(sys, d, o);
  auto c0 = std::clock();
  constexpr auto stiff_pair = easy::compile_only<easy::integrator::bdf, easy::integrator::rosenbrock4>;
  auto run = landing::run_landing<stiff_pair>(sys, d, o, fp, 0.01,
                                              method ? easy::integrator::bdf : easy::integrator::rosenbrock4);
  double cpu = double(std::clock() - c0) / CLOCKS_PER_SEC;
  const auto& s = run.summary;
  std::printf("cpu %.2f s, t_end %.2f steps %zu rej %zu rhs %zu jac %zu restarts %zu\n", cpu, run.sim.final_time,
              run.sim.steps, run.sim.rejected_steps, run.sim.rhs_evaluations, run.sim.jacobian_evaluations, run.sim.restarts);
  std::printf("td %.3f sink %.3f pitch %.3f nz %.3f pt %.1f pc %.1f stop %.2f\n", s.t_touchdown, s.touchdown_sink_rate,
              s.touchdown_pitch, s.peak_load_factor, s.peak_trunk_pressure, s.peak_cushion_pressure, s.t_stop);
  const auto& h = run.sim.history;
  // amplitude of pitch / nz over the last 5 s
  const auto& t = h.time(); const auto& pit = h.column("rb.pit"); const auto& wd = h.column("ol.wdot");
  double pmin = 1e9, pmax = -1e9, nmin = 1e9, nmax = -1e9;
  for (size_t k = 0; k < t.size(); ++k) if (t[k] > run.sim.final_time - 5) {
    pmin = std::min(pmin, pit[k]); pmax = std::max(pmax, pit[k]); nmin = std::min(nmin, -wd[k]/landing::g0); nmax = std::max(nmax, -wd[k]/landing::g0); }
  std::printf("last 5 s: pitch %.3f..%.3f nz %.3f..%.3f\n", pmin, pmax, nmin, nmax);
  // equilibrium at the current runway speed
  sys.set_initial_state(run.sim.final_state);
  auto eq = sys;
  easy::trim_spec spec;
  spec.hold("rb.yaw").unsteady("rb.yaw").hold("pos.x").unsteady("pos.x").hold("rb.u").unsteady("rb.u");
  auto r = easy::trim(eq, spec, {.time = run.sim.final_time, .tolerance = 1e-7});
  std::printf("trim converged %d\n", int(r.converged));
  if (!r.converged) return 1;
  r.apply(eq);
  const auto& xe = eq.initial_state();
  auto at = [&](const char* n) { return xe[static_cast<Eigen::Index>(sys.state_index(n))]; };
  std::printf("eq: z %.4f pit %.4f pt %.3f pc %.3f u %.3f lift %.1f\n", at("rb.z"), at("rb.pit"), at("tk.pt"), at("tk.pc"), at("rb.u"),
              eq.value("tk.lift", xe, run.sim.final_time));
  auto lin = easy::linearize(eq, xe, eq.inputs(), {.time = run.sim.final_time});
  auto modes = easy::modal_analysis(lin);
  std::cout << easy::modal_report(modes, 4);
}
