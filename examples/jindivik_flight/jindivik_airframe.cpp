// The Jindivik example's first half (jindivik_flight_parts.hpp): the bare airframe trimmed in
// level flight and in a 3 deg descent (easy::trim), and its linear modes at the level trim
// (easy::linearize, exact Jacobian; easy::modal_analysis), named by their participation factors.
#include <cmath>
#include <complex>
#include <cstdio>
#include <initializer_list>
#include <string>
#include <vector>

#include "easy/analysis/linearize.hpp"
#include "easy/analysis/modal.hpp"
#include "jindivik_flight_parts.hpp"
#include "jindivik_setup.hpp"

namespace {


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

jindivik::airframe_trims jindivik::analyse_airframe(const nlohmann::json& data, double vt,
                                                    double h0, double gamma0) {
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

  return {level, descent};
}
