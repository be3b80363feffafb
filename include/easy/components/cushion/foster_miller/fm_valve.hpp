#pragma once
/// EASY VALVE, the Foster-Miller relief valve orifice area (seed Vol. II §3.8.20: "the pressure
/// relief valve area as a function of valve displacement"). Our derivation (the FMA report is
/// not available): a spring-loaded poppet of seat diameter d [ft] on the trunk, spring rate k
/// [lb/ft], preloaded to crack at p_crack [psfg], lift limited to x_max [ft]:
///
///   x = clamp((p_t − p_crack)·π d²/4 / k, 0, x_max)                                 eq. V1
///   A = min(π d x, π d²/4)                  (curtain area, capped by the seat port)   eq. V2
///
/// returned in in² (the orifice flows take in², detail/orifice.hpp). Flow forces on the poppet
/// are neglected (a quasi-static valve: its natural frequency is taken far above the trunk's).
/// A diameter of 0 is "no valve".

#include <cmath>

#include "easy/core/component.hpp"
#include "easy/core/errors.hpp"
#include "easy/core/scalar.hpp"

namespace easy::foster_miller {

/// The relief valve's dimensions.
struct relief_valve {
  double diameter = 0;         ///< d, seat diameter [ft] (0: no valve)
  double crack_pressure = 300; ///< p_crack, trunk gauge pressure at which it opens [psf]
  double spring_rate = 2000;   ///< k [lb/ft] (> 0)
  double max_lift = 0.05;      ///< x_max [ft] (> 0)
};

/// eq. V1: the poppet displacement [ft] at trunk gauge pressure p_t [psf].
template <class T>
T valve_lift(const relief_valve& v, const T& pt) {
  const double port = pi * v.diameter * v.diameter / 4;
  return clamp(T((pt - v.crack_pressure) * port / v.spring_rate), T(0), T(v.max_lift));
}

/// eq. V2: the open area [in²] at trunk gauge pressure p_t [psf].
template <class T>
T valve_area(const relief_valve& v, const T& pt) {
  if (v.diameter <= 0) return T(0);
  const double port = pi * v.diameter * v.diameter / 4;
  return 144.0 * min(T(pi * v.diameter * valve_lift(v, pt)), T(port));
}

inline void check_relief_valve(const component_info& who, const relief_valve& v) {
  require(who, std::isfinite(v.diameter) && v.diameter >= 0 && v.diameter < 10, "valve.diameter", v.diameter,
          "the relief valve diameter must lie in [0, 10) ft (0: no valve)");
  require(who, std::isfinite(v.crack_pressure) && v.crack_pressure >= 0, "valve.crack_pressure",
          v.crack_pressure, "the cracking pressure must be a non-negative gauge pressure in psf");
  require(who, std::isfinite(v.spring_rate) && v.spring_rate > 0, "valve.spring_rate", v.spring_rate,
          "the valve spring rate must be positive (lb/ft)");
  require(who, std::isfinite(v.max_lift) && v.max_lift > 0, "valve.max_lift", v.max_lift,
          "the largest poppet lift must be positive (ft)");
}

}  // namespace easy::foster_miller
