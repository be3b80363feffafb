#pragma once
/// EASY FMFAN and DYNFAN, the Foster-Miller ACLS fan (seed Vol. II §3.8.6, §3.8.4): the fan's
/// static characteristic, flow from pressure, and its dynamic characteristic, pressure from
/// flow, each a user polynomial (the seed: "fan flow is calculated from a user defined
/// polynomial function of fan pressure", "fan pressure is calculated from a user defined
/// polynomial function of fan flow"). The FMA report (NASA CR-2917) that fixes the form is not
/// available; this is our derivation (docs/cushion.md, "Foster-Miller trunk FM").
///
///   FMFAN  (static):   W = N·Σ a_k (p/N²)^k                                         eq. F1
///   DYNFAN (dynamic):  p_fan = N²·Σ b_k (W/N)^k                                     eq. F2
///   duct:              dW/dt = 60·g·(A_d/L_d)·(p_fan(W) − p_t)                      eq. F3
///
/// W the fan flow [lb/min], p the gauge pressure at the fan exit [psf], N the fan speed as a
/// fraction of the design speed (fan similarity: flow ∝ N, pressure ∝ N²; Yun & Bliault, Theory
/// and Design of Air Cushion Craft, 2000, ch. 11). In the static mode the trunk receives
/// W = FMFAN(p_t) at once; in the dynamic mode the fan flow is a state: the air column of the
/// fan duct (length L_d [ft], area A_d [ft²]) is accelerated by the difference between the fan
/// pressure and the trunk pressure (eq. F3 is the momentum balance (L_d/A_d)·dṁ/dt = Δp with
/// ṁ = W/(60 g) slug/s), which is the classical compressor-duct (Helmholtz) model of E. M.
/// Greitzer, J. Eng. Power 98 (1976) 190-198, without its plenum (the trunk is the plenum).
/// The two characteristics describe one fan: fan_flow_from_dynamic inverts F2 by Newton so the
/// user can check a pair (and the test does).

#include <cmath>
#include <cstddef>
#include <string>
#include <vector>

#include "easy/core/component.hpp"
#include "easy/core/errors.hpp"
#include "easy/core/scalar.hpp"

namespace easy::foster_miller {

/// Σ c_k x^k by Horner's rule (c_0 first; any contiguous container of double); 0 for an
/// empty polynomial.
template <class C, class T>
T polynomial(const C& c, const T& x) {
  T s = T(0);
  for (std::size_t k = c.size(); k-- > 0;) s = s * x + c[k];
  return s;
}
/// d/dx Σ c_k x^k.
template <class C, class T>
T polynomial_slope(const C& c, const T& x) {
  T s = T(0);
  for (std::size_t k = c.size(); k-- > 1;) s = s * x + static_cast<double>(k) * c[k];
  return s;
}

/// eq. F1, FMFAN: static fan flow [lb/min] at exit gauge pressure p [psf], speed ratio n [-].
template <class T>
T fan_static_flow(const std::vector<double>& a, const T& p, const T& n) {
  return n * polynomial(a, T(p / (n * n)));
}

/// eq. F2, DYNFAN: fan pressure [psfg] at flow w [lb/min], speed ratio n [-].
template <class T>
T fan_dynamic_pressure(const std::vector<double>& b, const T& w, const T& n) {
  return n * n * polynomial(b, T(w / n));
}

/// eq. F3: dW/dt [lb/min/s] of the fan duct, length [ft], area [ft²], driving pressure
/// difference [psf], g [ft/s²].
template <class T>
T fan_flow_rate(double duct_length, double duct_area, const T& dp, double g) {
  return 60.0 * g * duct_area / duct_length * dp;
}

/// The flow [lb/min] at which DYNFAN gives pressure p [psfg] (speed ratio 1), by Newton from
/// w0; NaN if Newton fails (a flat or non-monotone characteristic). Plain double: a check.
inline double fan_flow_from_dynamic(const std::vector<double>& b, double p, double w0) {
  double w = w0;
  for (int i = 0; i < 60; ++i) {
    const double r = polynomial(b, w) - p, d = polynomial_slope(b, w);
    if (d == 0 || !std::isfinite(d)) return std::nan("");
    const double step = r / d;
    w -= step;
    if (std::fabs(step) <= 1e-13 * (1 + std::fabs(w))) return w;
  }
  return std::nan("");
}

/// Validates a fan polynomial (1..8 finite coefficients) for component `who`.
inline void check_fan_polynomial(const component_info& who, const char* name, const std::vector<double>& c) {
  require(who, !c.empty() && c.size() <= 8, name, c.size(),
          "a fan polynomial needs one to eight coefficients (c_0 first)");
  for (std::size_t k = 0; k < c.size(); ++k)
    require(who, std::isfinite(c[k]), std::string(name) + "[" + std::to_string(k) + "]", c[k],
            "the polynomial coefficients must be finite");
}

}  // namespace easy::foster_miller
