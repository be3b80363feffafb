// The Jindivik in flight (data/jindivik.json, loaded at run time):
//   1. trim in steady level flight at the approach speed (easy::trim),
//   2. the linear modes of the bare airframe at that point (easy::linearize, exact Jacobian;
//      easy::modal_analysis, named by their participation factors):
//      short period, phugoid, Dutch roll, roll subsidence, spiral,
//   3. a closed-loop run with the AP/AR autopilots: level flight, then a 3 deg descent
//      commanded at t = 10 s through moderate turbulence (MIL-F-8785C Dryden, W20 = 30 kt)
//      and a logarithmic wind shear (a 15 kt headwind at the 50 ft tower height).
// Writes jindivik_flight.csv and jindivik_flight.png. Usage: jindivik_flight [data.json]
#include <algorithm>
#include <cmath>
#include <complex>
#include <cstdio>
#include <exception>
#include <initializer_list>
#include <limits>
#include <string>
#include <vector>

#include "easy/analysis/linearize.hpp"
#include "easy/analysis/modal.hpp"
#include "easy/analysis/plot.hpp"
#include "easy/analysis/simulate.hpp"
#include "easy/analysis/trim.hpp"
#include "jindivik_data.hpp"
#include "jindivik_model.hpp"
#include "jindivik_setup.hpp"

namespace {

using jindivik::flight_point;
using jindivik::knot;

struct mode {
  std::string name;
  std::complex<double> lambda;
};

/// The airframe's modes (easy::linearize, easy::modal_analysis), each named by where it lives:
/// the participation factors (independent of the states' units) summed over the longitudinal
/// states (u, w, q, PIT), the lateral ones (v, p, r, ROL, YAW) and the rest (thrust, height);
/// then, within each group, by speed.
template <class System>
std::vector<mode> airframe_modes(const System& air) {
  const auto modes = easy::modal_analysis(easy::linearize(air));
  std::printf("%s", easy::modal_report(modes).c_str());
  auto share = [](const easy::mode& m, std::initializer_list<const char*> states) {
    double sum = 0;
    for (const auto& p : m.participation)
      for (const char* s : states)
        if (p.state == s) sum += p.factor;
    return sum;
  };
  std::vector<mode> out;
  std::vector<const easy::mode*> lon_osc, lat_osc, lat_real;
  for (const auto& m : modes) {
    const double lon = share(m, {"rb.u", "rb.w", "rb.q", "rb.pit"});
    const double lat = share(m, {"rb.v", "rb.p", "rb.r", "rb.rol", "rb.yaw"});
    const double other = 1 - lon - lat;
    if (m.natural_frequency < 1e-9 || other > lon + lat) {
      out.push_back({m.natural_frequency < 1e-9 ? "neutral (heading, height)" : "engine lag",
                     m.eigenvalue});
    } else if (m.oscillatory) {
      (lon > lat ? lon_osc : lat_osc).push_back(&m);
    } else if (lat > lon) {
      lat_real.push_back(&m);
    } else {
      out.push_back({"longitudinal real", m.eigenvalue});
    }
  }
  // modal_analysis sorts by natural frequency, slowest first.
  if (!lon_osc.empty()) out.push_back({"short period", lon_osc.back()->eigenvalue});
  if (lon_osc.size() >= 2) out.push_back({"phugoid", lon_osc.front()->eigenvalue});
  for (const auto* m : lat_osc) out.push_back({"Dutch roll", m->eigenvalue});
  if (!lat_real.empty()) out.push_back({"roll subsidence", lat_real.back()->eigenvalue});
  if (lat_real.size() >= 2) out.push_back({"spiral", lat_real.front()->eigenvalue});
  return out;
}

void print_mode(const mode& m) {
  const double re = m.lambda.real(), im = m.lambda.imag();
  if (im > 0) {
    const double wn = std::abs(m.lambda), zeta = -re / wn;
    std::printf("  %-26s  lambda = %9.4f %+9.4fi   wn = %7.4f rad/s  zeta = %7.4f  period = %7.2f s\n",
                m.name.c_str(), re, im, wn, zeta, 2 * easy::pi / im);
  } else if (std::abs(re) < 1e-9) {
    std::printf("  %-26s  lambda = %9.2g\n", m.name.c_str(), re);
  } else if (re < 0) {
    std::printf("  %-26s  lambda = %9.4f              time constant = %8.3f s\n", m.name.c_str(),
                re, -1 / re);
  } else {
    std::printf("  %-26s  lambda = %9.4f              unstable, time to double = %8.2f s\n",
                m.name.c_str(), re, std::log(2.0) / re);
  }
}

}  // namespace

int main(int argc, char** argv) try {
  const std::string path = argc > 1 ? argv[1] : JINDIVIK_DATA;
  const auto data = easy::read_json_file(path);
  const double vt = jindivik::condition(data, "airspeed", "ft/s");
  const double h0 = jindivik::condition(data, "altitude", "ft");
  const double gamma0 = jindivik::condition(data, "flight_path_angle", "deg");
  std::printf("Jindivik in flight: data %s\n", path.c_str());

  // ---- 1. trim of the bare airframe ----------------------------------------------------------
  easy::system<jindivik::airframe_model> air;
  jindivik::load(air, data);
  const flight_point level = jindivik::trim_airframe(air, vt, h0, gamma0);
  const auto air_level = air;
  const double alpha = std::atan2(level.w, level.u) * easy::deg_per_rad;
  std::printf("\nsteady level flight, VT = %.1f ft/s (%.1f kt), h = %.0f ft:\n", vt, vt / knot, h0);
  std::printf("  alpha = %.3f deg, PIT = %.3f deg, elevator = %.3f deg, PLA = %.2f deg,"
              " thrust = %.1f lb\n",
              alpha, level.pit, level.de, level.pla,
              air.value("eng.thrust", air.initial_state(), 0));
  const flight_point descent = jindivik::trim_airframe(air, vt, h0, -3.0);
  std::printf("steady 3 deg descent: PIT = %.3f deg, elevator = %.3f deg, PLA = %.2f deg\n",
              descent.pit, descent.de, descent.pla);

  // ---- 2. linear modes ----------------------------------------------------------------------
  std::printf("\nlinear modes of the airframe at the level trim (controls fixed):\n");
  const auto named = airframe_modes(air_level);
  std::printf("named:\n");
  for (const auto& m : named) print_mode(m);
  const double g = 9.80665 / 0.3048;
  std::printf("  (Lanchester's phugoid estimate sqrt(2) g / V = %.4f rad/s)\n",
              std::sqrt(2.0) * g / vt);

  // ---- 3. closed loop through turbulence and shear ------------------------------------------
  easy::system<jindivik::flight_model> sys;
  jindivik::configure_flight(sys, data);
  const std::size_t iterations = jindivik::trim_closed_loop(sys, level, h0);
  const auto& x0 = sys.initial_state();
  std::printf("\nclosed-loop trim in the %.1f kt headwind at %.0f ft: VT = %.2f ft/s, u = %.2f ft/s,"
              " PIT = %.3f deg, trim elevator %.3f deg (%zu iterations)\n",
              sys.value("shear.wmag", x0, 0) / knot, h0, sys.value("va.vt", x0, 0),
              x0[static_cast<Eigen::Index>(sys.state_index("rb.u"))],
              x0[static_cast<Eigen::Index>(sys.state_index("rb.pit"))], sys.input("de_trim"),
              iterations);

  jindivik::set_turbulence(sys, 1);
  const double t_descent = 10, t_end = 45;
  sys.set_params<"pit_cmd">({easy::time_function::step(descent.pit - level.pit, t_descent, level.pit)});
  sys.set_params<"pla_cmd">({easy::time_function::step(descent.pla - level.pla, t_descent, level.pla)});
  const std::vector<std::string> rec{
      "va.vt",  "va.alpha", "va.beta", "rb.pit", "rb.rol", "rb.yaw", "rb.h",     "rb.q",
      "rb.p",   "rb.r",     "de.fo",   "ar.ail", "eng.thrust", "wind.ut", "wind.vt", "wind.wt",
      "gust.wg", "pit_cmd.y", "rb.zd"};
  const double step = jindivik::step;
  // rk4 only is compiled (build time, docs/build_time.md).
  const auto run = easy::simulate<easy::compile_only<easy::integrator::rk4>>(
      sys, {.t1 = t_end, .method = easy::integrator::rk4, .dt = step, .print_interval = 0.05, .record = rec});
  const auto& hist = run.history;
  auto extreme = [&](const char* name, bool largest) {
    const auto& c = hist.column(name);
    return largest ? *std::max_element(c.begin(), c.end()) : *std::min_element(c.begin(), c.end());
  };
  std::printf("\nclosed loop, rk4 dt = %.3f s, %zu steps, %.0f s:\n", step, run.steps, t_end);
  std::printf("  airspeed   %.1f .. %.1f ft/s      alpha %.2f .. %.2f deg\n", extreme("va.vt", false),
              extreme("va.vt", true), extreme("va.alpha", false), extreme("va.alpha", true));
  std::printf("  roll       %.2f .. %.2f deg        heading %.2f .. %.2f deg\n",
              extreme("rb.rol", false), extreme("rb.rol", true), extreme("rb.yaw", false),
              extreme("rb.yaw", true));
  std::printf("  height     %.0f ft -> %.0f ft;  headwind %.1f kt -> %.1f kt (shear)\n",
              hist.column("rb.h").front(), hist.final("rb.h"), -hist.column("wind.ut").front() / knot,
              -hist.final("wind.ut") / knot);
  std::printf("  elevator   %.2f .. %.2f deg        aileron %.2f .. %.2f deg\n",
              extreme("de.fo", false), extreme("de.fo", true), extreme("ar.ail", false),
              extreme("ar.ail", true));

  hist.write_csv("jindivik_flight.csv");
  easy::plot_png(hist, {.path = "jindivik_flight.png",
                        .title = "Jindivik: 3 deg descent through moderate turbulence and shear",
                        .panels = {{{"va.vt"}, "ft/s"},
                                   {{"rb.h"}, "ft"},
                                   {{"rb.pit", "pit_cmd.y", "va.alpha", "de.fo"}, "deg"},
                                   {{"rb.rol", "rb.yaw", "va.beta", "ar.ail"}, "deg"},
                                   {{"wind.ut", "wind.vt", "wind.wt"}, "ft/s"}}});
  std::printf("wrote jindivik_flight.csv and jindivik_flight.png\n");
  return 0;
} catch (const std::exception& e) {
  std::fprintf(stderr, "jindivik_flight: %s\n", e.what());
  return 1;
}
