// The ACLS drop test on the elastic trunk TS (ts_drop.hpp): model, data loading, trim, drop.
#include "ts_drop.hpp"

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "easy/analysis/simulate.hpp"
#include "easy/analysis/trim.hpp"
#include "easy/components/aircraft/rigid_body_2dof.hpp"
#include "easy/components/blocks/multiply_add.hpp"
#include "easy/components/cushion/trunk_elastic.hpp"
#include "easy/core/model.hpp"
#include "easy/core/system.hpp"
#include "easy/io/json_keys.hpp"
#include "easy/io/json_params.hpp"

namespace acls_drop_ts {
namespace {

using model = easy::model<
    easy::instance<"rb", easy::rigid_body_2dof>, easy::instance<"ts", easy::trunk_elastic>,
    easy::instance<"accel", easy::multiply_add>, easy::instance<"fan", easy::multiply_add>,
    easy::connect<"rb.h", "ts.h">, easy::connect<"rb.zd", "ts.zd">, easy::connect<"rb.pit", "ts.pit">,
    easy::connect<"rb.pitd", "ts.pitd">, easy::connect<"ts.pt", "fan.fin">,
    easy::connect<"fan.fo", "ts.w_fan">, easy::connect<"ts.fz", "accel.fin">,
    easy::connect<"accel.fo", "rb.wdot">, easy::connect<"ts.my", "rb.ty">>;
using ts_system = easy::system<model>;

// Sets every parameter of the data file on `sys`; returns the weight [lb].
double load(ts_system& sys, const nlohmann::json& d, const std::string& file) {
  // a key this loader does not read is an error (par.finish below; the top level here)
  easy::require_known_keys(d, {"description", "units", "sources", "parameters"}, file + ":");
  easy::json_section par(d, "parameters", file);
  auto v = [&](const char* n, const char* u) { return par.number(n, u); };
  auto whole = [&](const char* n) { return par.integer<int>(n, "-", 1); };
  const double mass = v("mass", "slug");
  sys.set_params<"rb">({.yyi = v("yyi", "slug*ft^2")});
  sys.set_params<"accel">({.c1 = 1 / mass, .c2 = 0});
  const double w0 = v("fan_free_flow", "lb/min"), shut = v("fan_shutoff", "psfg");
  sys.set_params<"fan">({.c1 = -w0 / shut, .c2 = w0});

  const easy::trunk_section side{.length = v("membrane_length", "ft"), .outer_y = 0, .outer_z = 0,
                                 .inner_y = v("inner_y", "ft"), .inner_z = v("inner_z", "ft"),
                                 .name = "side"};
  auto ends = side;
  ends.name = "ends";
  const auto meridian = easy::membrane_law::linear(v("meridian_stiffness", "lb/ft"));
  const auto hoop = easy::membrane_law::linear(v("hoop_stiffness", "lb/ft"));
  const auto pressures = easy::detail::trunk::even_grid(
      v("ts_pressure_min", "psfg"), v("ts_pressure_max", "psfg"),
      whole("ts_pressure_points"));
  easy::trunk_elastic<>::params p;
  p.elastic = {{.kind = easy::trunk_elastic_kind::side, .section = side, .meridian = meridian,
                .design_lambda = v("side_design_lambda", "-"), .pressure = pressures},
               {.kind = easy::trunk_elastic_kind::end, .section = ends, .meridian = meridian,
                .hoop = hoop, .plan_radius = v("end_radius", "ft"), .pressure = pressures}};
  const double jets = v("jet_area", "in^2/ft"), holes = v("hole_density", "in^2/ft^2");
  p.types = {{.elastic = 0, .jet_area = jets, .hole_density = holes},
             {.elastic = 1, .jet_area = jets, .hole_density = holes}};
  const double zat = v("attach_z", "ft");
  p.elements = easy::racetrack_periphery(0, v("side_length", "ft"), v("end_radius", "ft"), zat,
                                         whole("side_elements"), whole("end_elements"), 0, 1);
  p.ceiling_z = zat;
  p.polytropic_n = v("polytropic_n", "-");
  p.cushion_volume = v("cushion_volume_extra", "ft^3");
  p.trunk_volume = v("trunk_volume_extra", "ft^3");
  p.cd_jet = v("cd_jet", "-");
  p.cd_gap = v("cd_gap", "-");
  p.cd_footprint = v("cd_footprint", "-");
  p.film_gap = v("film_gap", "ft");
  const double crack = v("relief_crack", "psfg");
  p.relief_pressure = {crack, 1.2 * crack};
  p.relief_area = {0, v("relief_area_full", "in^2")};
  const double c = v("damping_per_area", "lb*s/ft/ft^2");
  p.damping_area = {0, 10};
  p.damping = {0, 10 * c};
  p.friction = 0;
  sys.set_params<"ts">(p);
  par.finish();
  return mass * easy::detail::standard_gravity_ft_s2;
}

}  // namespace

easy::time_history drop_history(const std::string& data_path, double sink_ftps, double t_end) {
  ts_system sys;
  const double weight = load(sys, easy::read_json_file(data_path), "'" + data_path + "'");
  // Initial guess: the TK example's equilibrium pressures at a height just below touchdown,
  // settled (pitch held: the trim holds q = 0). TS on this data set keeps a sustained heave
  // oscillation about its equilibrium, so the state at a fixed settling time is a phase of that
  // cycle, and from the high-pressure phases the trim finds no descent direction (after 4 s: the
  // trunk at 145 psfg carrying 1.18 W; the least unsteady phase, 149 psfg, fails too). The start
  // is the state of the lowest trunk pressure between 4 and 8 s, sampled every 0.1 s.
  sys.set_initial("rb.z", -1.75);
  sys.set_initial("ts.pt", 200);
  sys.set_initial("ts.pc", 140);
  auto settle = [&](double t0, double t1, double every) {
    const easy::simulation_options o{.t0 = t0, .t1 = t1, .method = easy::integrator::bdf, .rtol = 1e-6,
                                     .atol = 1e-8, .print_interval = every, .record = {"ts.pt"}};
    return easy::simulate<easy::compile_only<easy::integrator::bdf>>(sys, o);
  };
  sys.set_initial_state(settle(0, 4, 4).final_state);
  const auto x4 = sys.initial_state();
  const auto cycle = settle(4, 8, 0.1);
  const auto& pt = cycle.history.column("ts.pt");
  const auto lowest = static_cast<std::size_t>(std::min_element(pt.begin(), pt.end()) - pt.begin());
  const double t_start = cycle.history.time()[lowest];
  if (t_start > 4) sys.set_initial_state(settle(4, t_start, t_start - 4).final_state);
  else sys.set_initial_state(x4);
  if (std::getenv("ACLS_TS_DEBUG") != nullptr) {
    const auto xs = sys.initial_state();
    std::fprintf(stderr, "ts_drop: settled h = %.4f ft, p_t %.2f, p_c %.2f psfg, n %.4f\n",
                 sys.value("rb.h", xs, 0.0), sys.value("ts.pt", xs, 0.0),
                 sys.value("ts.pc", xs, 0.0), sys.value("ts.lift", xs, 0.0) / weight);
  }
  easy::trim_spec spec;
  spec.unsteady("rb.z").hold("rb.w", 0.0).hold("rb.q", 0.0);
  const auto trimmed = easy::trim(sys, spec, {.tolerance = 1e-9});
  trimmed.require_converged();
  trimmed.apply(sys);
  auto x0 = sys.initial_state();
  const double h_eq = sys.value("rb.h", x0, 0.0);
  x0[sys.state_index("rb.z")] = -(h_eq + 0.1);
  x0[sys.state_index("rb.w")] = sink_ftps;
  sys.set_initial_state(x0);
  const easy::simulation_options drop{.t1 = t_end, .method = easy::integrator::bdf, .rtol = 1e-6,
                                      .atol = 1e-8, .print_interval = 0.002,
                                      .record = {"rb.h", "ts.lift"}};
  const auto run = easy::simulate<easy::compile_only<easy::integrator::bdf>>(sys, drop);
  const auto& h = run.history;
  easy::time_history out({"h", "n"}, {"ft", "g"});
  out.reserve(h.rows());
  for (std::size_t i = 0; i < h.rows(); ++i)
    out.append(h.time()[i], {h.at(i, "rb.h"), h.at(i, "ts.lift") / weight});
  return out;
}

}  // namespace acls_drop_ts
