#pragma once
/// EASY LE, first-order lead-lag, pole-zero form (seed Vol. II §3.4.4, eq. 3.4-6):
///
///   FO / FIN = GAIN·(s + Z0) / (s + P0)
///
/// Realised as GAIN·[1 + (Z0 − P0)/(s + P0)]: one state x,
///   dx/dt = FIN − P0·x,    FO = GAIN·(FIN + (Z0 − P0)·x)
///
/// Unit step response from rest: FO(t) = GAIN·[Z0/P0 + (1 − Z0/P0)·e^(−P0·t)] for P0 ≠ 0,
/// GAIN·(1 + Z0·t) for P0 = 0.
///
/// ports   in: fin [any]    out: fo [any]    state: x [any·s]
/// params  gain [out/in], z0 [1/s] (zero at s = −Z0), p0 [1/s] (pole at s = −P0)

#include "easy/core/component.hpp"
#include "easy/core/errors.hpp"
#include "easy/core/ports.hpp"

namespace easy {

template <class T = double>
class lead_lag_pole_zero {
 public:
  static constexpr component_info info{"lead_lag_pole_zero", "LE", "easy"};

  static constexpr input<"fin", "any"> fin{};
  static constexpr output<"fo", "any"> fo{};
  static constexpr state<"x", "any*s"> x{};
  static constexpr port_list ports{fin, fo, x};

  struct params {
    T gain = 1;  ///< GAIN [out/in]
    T z0 = 1;    ///< Z0, zero location (zero at s = −Z0) [1/s]
    T p0 = 1;    ///< P0, pole location (pole at s = −P0) [1/s]
  };
  static constexpr parameter_table<3> parameter_info{
      {{"gain", "out/in"}, {"z0", "1/s"}, {"p0", "1/s"}}};

  explicit lead_lag_pole_zero(const params& p = {}) : p_(p) {
    require_finite(info, "gain", p.gain);
    require_finite(info, "z0", p.z0);
    require_finite(info, "p0", p.p0);
  }
  [[nodiscard]] const params& parameters() const { return p_; }

  template <class Ctx>
  void outputs(Ctx& c) const {
    c[fo] = p_.gain * (c[fin] + (p_.z0 - p_.p0) * c[x]);
  }
  template <class Ctx>
  void derivatives(Ctx& c) const {
    c.derivative(x) = c[fin] - p_.p0 * c[x];
  }

 private:
  params p_;
};

}  // namespace easy
