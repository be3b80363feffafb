// The Foster-Miller trunk FM in its two modes (docs/cushion.md, "The Foster-Miller trunk"):
//  1. STATIC: the static equilibrium of a 3,217 lb vehicle on a 12 ft x 6 ft racetrack trunk,
//     and its heave, pitch and roll load maps (fm_load_maps_*.csv/png);
//  2. the same equilibrium found by easy::trim on the dynamic heave-pitch-roll model
//     (heave_pitch_roll_model: FM on heave_pitch_roll_body);
//  3. the linear modes from easy::linearize (frequencies and damping ratios), the roll mode
//     and its stiffness against STATIC's roll map;
//  4. a level drop at 4 ft/s from 0.3 ft above the equilibrium (fm_drop.csv/png): peak load
//     factor, the height it settles to against STATIC;
//  5. the same drop released at 2 deg of roll (fm_drop_rolled.csv/png): the low side touches
//     first, the roll moment rights the vehicle.
#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include "easy/analysis/linearize.hpp"
#include "easy/analysis/plot.hpp"
#include "easy/analysis/simulate.hpp"
#include "easy/analysis/trim.hpp"
#include "easy/components/cushion/foster_miller/fm_vehicle.hpp"

namespace fm = easy::foster_miller;

int main() {
  constexpr double mass = 100, ixx = 500, iyy = 1500, izz = 1900, g = 9.80665 / 0.3048, weight = mass * g;
  easy::foster_miller_trunk<>::params p;
  p.plan = {.x0 = 0, .side_length = 6, .half_width = 3, .attach_z = 1, .side_segments = 3, .end_segments = 4};
  p.shape = {.side_height = {1.15, -0.06}, .side_radius = 0.8, .end_radius = 0.8, .end_center_depth = 0.3};
  p.valve = {.diameter = 0.25, .crack_pressure = 120, .spring_rate = 500, .max_lift = 0.06};
  fm::heave_pitch_roll_system sys;
  fm::configure(sys, {.mass = mass, .ixx = ixx, .iyy = iyy, .izz = izz}, p);
  const auto& trunk = sys.component<"fm">();

  // 1. STATIC.
  const auto eq = fm::static_equilibrium(trunk, weight, 2.0);
  std::printf("STATIC: converged %d, h %.4f ft, pitch %.4f deg, roll %.4f deg\n", eq.converged, eq.h, eq.pitch,
              eq.roll);
  std::printf("        p_t %.3f psfg, p_c %.3f psfg, lambda %.4f, W_fan %.3f lb/min (jets %.3f, holes %.3f, "
              "valve %.3f, leak %.3f), footprint %.3f ft2, cushion %.3f ft2, fan power %.3f hp\n",
              eq.pt, eq.pc, eq.lambda, eq.w_supply, eq.w_jet, eq.w_perf, eq.w_relief, eq.w_leak, eq.a_fp, eq.a_c,
              eq.fan_power);
  auto map_of = [&](fm::load_axis axis, double lo, double hi, double step, const char* name, const char* unit) {
    std::vector<double> at;
    for (double v = lo; v <= hi + 1e-9; v += step) at.push_back(v);
    const auto map = fm::load_map(trunk, axis, at, eq);
    easy::time_history h({"lift", "my", "mx", "pt", "pc"}, {"lb", "ft*lb", "ft*lb", "psfg", "psfg"});
    for (std::size_t i = 0; i < map.size(); ++i)
      h.append(at[i], {map[i].lift, map[i].my, map[i].mx, map[i].pt, map[i].pc});
    const std::string stem = std::string("fm_load_map_") + name;
    h.write_csv(stem + ".csv");
    easy::plot_png(h, {.path = stem + ".png", .title = std::string("FM load map in ") + name,
                       .xlabel = std::string(name) + " [" + unit + "]",
                       .panels = {{{"lift"}, "lift [lb]"}, {{"my", "mx"}, "moment [ft lb]"}, {{"pt", "pc"}, "psfg"}}});
  };
  map_of(fm::load_axis::heave, eq.h - 0.15, eq.h + 0.15, 0.01, "heave", "ft");
  map_of(fm::load_axis::pitch, -1.5, 1.5, 0.1, "pitch", "deg");
  map_of(fm::load_axis::roll, -1.5, 1.5, 0.1, "roll", "deg");

  // 2. The same equilibrium by easy::trim on the dynamic model (pitch and roll held level).
  fm::set_static_point(sys, eq);
  sys.set_initial("rb.z", -(eq.h + 0.05));
  sys.set_initial("fm.pt", 0.8 * eq.pt);
  sys.set_initial("fm.pc", 0.8 * eq.pc);
  for (const char* s : {"rb.pitd", "rb.pit", "rb.rold", "rb.rol"}) sys.freeze(s);
  easy::trim_spec spec;
  spec.unsteady("rb.z").hold("rb.zd", 0.0);
  const auto tr = easy::trim(sys, spec, {.tolerance = 1e-10});
  tr.require_converged();
  tr.apply(sys);
  sys.release_all();
  const auto x0 = sys.initial_state();
  std::printf("trim:   h %.4f ft (STATIC %.4f), p_t %.3f (%.3f), p_c %.3f (%.3f) psfg\n", sys.value("rb.h", x0, 0.0),
              eq.h, x0[sys.state_index("fm.pt")], eq.pt, x0[sys.state_index("fm.pc")], eq.pc);

  // 3. Linear modes about the equilibrium; the roll pair is the roll block's (left-right
  // symmetry decouples roll from heave, pitch and the pressures).
  const auto lin = easy::linearize(sys, x0, sys.inputs(), {.outputs = {"rb.z"}});
  const Eigen::EigenSolver<Eigen::MatrixXd> es(lin.A);
  const auto ir = static_cast<Eigen::Index>(lin.state_index("rb.rol"));
  const auto ird = static_cast<Eigen::Index>(lin.state_index("rb.rold"));
  const Eigen::MatrixXcd vectors = es.eigenvectors();
  for (int k = 0; k < es.eigenvalues().size(); ++k) {
    const auto l = es.eigenvalues()[k];
    if (l.imag() < 0) continue;
    const Eigen::VectorXcd v = vectors.col(k);
    const bool roll = std::abs(v[ir]) + std::abs(v[ird]) > 0.5 * v.norm();
    std::printf("mode:   %+9.4f %+9.4fi 1/s   %6.3f Hz   zeta %.3f%s\n", l.real(), l.imag(),
                std::abs(l) / (2 * easy::pi), -l.real() / std::abs(l), roll ? "   (roll)" : "");
  }
  const double k_roll = -ixx * lin.A(ird, ir), c_roll = -ixx * lin.A(ird, ird);
  const auto roll_map = fm::load_map(trunk, fm::load_axis::roll, {-0.005, 0.005}, eq);
  const double k_static = -(roll_map[1].mx - roll_map[0].mx) / (0.01 * easy::rad_per_deg);
  std::printf("roll:   stiffness %.1f ft lb/rad (STATIC's map, +-0.005 deg: %.1f), damping %.1f ft lb s/rad, "
              "undamped %.3f Hz, zeta %.3f\n", k_roll, k_static, c_roll, std::sqrt(k_roll / ixx) / (2 * easy::pi),
              c_roll / (2 * std::sqrt(k_roll * ixx)));

  // 4. The level drop; 5. the same drop released at 2 deg of roll.
  for (const double roll0 : {0.0, 2.0}) {
    auto x = x0;
    x[sys.state_index("rb.z")] = -(eq.h + 0.3);
    x[sys.state_index("rb.zd")] = 4.0;
    x[sys.state_index("rb.rol")] = roll0;
    sys.set_initial_state(x);
    const auto run =
        easy::simulate(sys, {.t1 = 15.0, .rtol = 1e-8, .atol = 1e-10, .print_interval = 0.005,
                             .record = {"rb.h", "rb.rol", "rb.rold", "fm.pt", "fm.pc", "fm.lift", "fm.mx", "fm.a_fp",
                                        "fm.w_relief"}});
    double n_peak = 0, roll_rate = 0, t_right = 0, overshoot = 0;
    for (std::size_t i = 0; i < run.history.rows(); ++i) {
      n_peak = std::max(n_peak, run.history.at(i, "fm.lift") / weight);
      roll_rate = std::max(roll_rate, std::abs(run.history.at(i, "rb.rold")));
      if (std::abs(run.history.at(i, "rb.rol")) >= 0.01 * roll0) t_right = run.history.time()[i];
      overshoot = std::min(overshoot, run.history.at(i, "rb.rol"));
    }
    const std::size_t last = run.history.rows() - 1;
    std::printf("drop:   4 ft/s from 0.3 ft above, roll %.1f deg: peak load factor %.3f g; h at 15 s %.4f ft "
                "(STATIC %.4f); roll at 15 s %.3g deg, peak roll rate %.2f deg/s", roll0, n_peak,
                run.history.at(last, "rb.h"), eq.h, run.history.at(last, "rb.rol"), roll_rate);
    if (roll0 > 0)
      std::printf(", overshoot %.3f deg, within 1 %% of the initial roll after %.3f s", overshoot, t_right);
    std::printf("\n");
    const std::string stem = roll0 > 0 ? "fm_drop_rolled" : "fm_drop";
    run.history.write_csv(stem + ".csv");
    easy::plot_png(run.history, {.path = stem + ".png",
                                 .title = roll0 > 0 ? "FM drop, 4 ft/s, 2 deg roll" : "FM drop, 4 ft/s",
                                 .panels = {{{"rb.h"}, "h [ft]"}, {{"rb.rol"}, "roll [deg]"},
                                            {{"fm.pt", "fm.pc"}, "psfg"}, {{"fm.lift"}, "lift [lb]"},
                                            {{"fm.mx"}, "M_x [ft lb]"}, {{"fm.a_fp"}, "footprint [ft^2]"},
                                            {{"fm.w_relief"}, "relief [lb/min]"}}});
  }
  std::printf("wrote fm_load_map_{heave,pitch,roll}.csv/png, fm_drop.csv/png, fm_drop_rolled.csv/png\n");
  return 0;
}
