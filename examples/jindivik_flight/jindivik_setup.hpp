#pragma once
// The example's set-up, shared with benchmarks/jindivik_flight_bench.cpp: trim of the bare
// airframe, the wind and turbulence of the closed-loop run, and its trim.
#include <cmath>
#include <limits>
#include <string>

#include <nlohmann/json.hpp>

#include "easy/analysis/trim.hpp"
#include "easy/core/system.hpp"
#include "jindivik_data.hpp"
#include "jindivik_model.hpp"
#include "jindivik_point.hpp"

namespace jindivik {

inline constexpr double knot = 1.6878098571;  // ft/s (1852 m / 3600 s / 0.3048 m)
inline constexpr double step = 0.01;          // s, the fixed step of the run (and of RA)

/// Trims the bare airframe at airspeed vt [ft/s], altitude h [ft] and flight-path angle
/// gamma [deg]: free u, w, PIT (and v, p, r, ROL), PLA and elevator; z and YAW held.
template <class System>
flight_point trim_airframe(System& air, double vt, double h, double gamma) {
  const double a0 = 6 * easy::rad_per_deg;
  air.set_initial("rb.u", vt * std::cos(a0));
  air.set_initial("rb.w", vt * std::sin(a0));
  air.set_initial("rb.pit", 6 + gamma);
  air.set_initial("rb.z", -h);
  easy::trim_spec spec;
  spec.hold("rb.z", -h)
      .hold("rb.yaw", 0.0)
      .unsteady("rb.yaw")
      .derivative("rb.z", -vt * std::sin(gamma * easy::rad_per_deg))
      .free("pla", 20.0, 0.0, 100.0)
      .free("de", -2.0, -20.0, 20.0)
      .output("va.vt", vt);
  const auto r = easy::trim(air, spec);
  r.require_converged();
  r.apply(air);
  const auto& x = air.initial_state();
  return {x[static_cast<Eigen::Index>(air.state_index("rb.u"))],
          x[static_cast<Eigen::Index>(air.state_index("rb.w"))],
          x[static_cast<Eigen::Index>(air.state_index("rb.pit"))], air.input("pla"),
          air.input("de")};
}

/// The closed loop's wind, turbulence, autopilot and noise settings. Moderate turbulence:
/// W20 = 30 kt (MIL-F-8785C §3.7.3.2); shear: logarithmic, 15 kt at the seed's 50 ft tower
/// height, z0 = 0.15 ft (Category C flight phase, §3.7.3.3), blowing from runway north (a
/// headwind).
template <class System>
void configure_flight(System& sys, const nlohmann::json& data) {
  load(sys, data);
  sys.set_parameter("ar.touchdown_time", std::numeric_limits<double>::infinity());
  sys.set_parameter("gust.span", sys.parameter("dl.span"));
  sys.set_parameter("gust.w20", 30 * knot);
  sys.set_parameter("shear.profile", 1);
  sys.set_parameter("shear.w_ref", 15 * knot);
  sys.set_parameter("shear.h_ref", 50);
  sys.set_parameter("shear.z0", 0.15);
  sys.set_parameter("shear.wind_from", 0);
  int seed = 11;
  for (const char* n : {"n_u", "n_v", "n_w", "n_p"}) {
    sys.set_parameter(std::string(n) + ".seed", seed++);
    sys.set_parameter(std::string(n) + ".dt", step);
  }
  sys.set_input("course", 0);
}

/// Turbulence on (1) or off (0): the intensity of the four unit white noises.
template <class System>
void set_turbulence(System& sys, double intensity) {
  for (const char* n : {"n_u", "n_v", "n_w", "n_p"})
    sys.set_parameter(std::string(n) + ".intensity", intensity);
}

/// Trims the closed loop, calm, at the airframe's level point: pitch reference and lever held
/// at the airframe trim, the trim elevator free (the steady headwind changes the inertial
/// velocities, not the air-relative ones). Returns the number of iterations.
template <class System>
std::size_t trim_closed_loop(System& sys, const flight_point& level, double h) {
  set_turbulence(sys, 0);
  sys.template set_params<"pit_cmd">({easy::time_function::constant(level.pit)});
  sys.template set_params<"pla_cmd">({easy::time_function::constant(level.pla)});
  sys.set_initial("rb.u", level.u);
  sys.set_initial("rb.w", level.w);
  sys.set_initial("rb.pit", level.pit);
  sys.set_initial("rb.z", -h);
  sys.set_input("de_trim", level.de);
  easy::trim_spec spec;
  spec.hold("rb.z", -h).hold("rb.yaw", 0.0).unsteady("rb.yaw").free("de_trim");
  const auto r = easy::trim(sys, spec);
  r.require_converged();
  r.apply(sys);
  return r.iterations;
}

}  // namespace jindivik
