#pragma once
/// EASY LL, lead-lag, time-constant form (seed Vol. II §3.4.3, eq. 3.4-4):
///
///   FO / FIN = GAIN·(1 + TC1·s) / (1 + TC2·s)
///
/// Realised as GAIN·[TC1/TC2 + (1 − TC1/TC2)/(1 + TC2·s)]: one state x, the input lagged by TC2,
///   dx/dt = (FIN − x) / TC2,    FO = GAIN·[(TC1/TC2)·FIN + (1 − TC1/TC2)·x]
/// FO feeds through from FIN (unless TC1 = 0).
///
/// Unit step response from rest (eq. 3.4-5): FO(t) = GAIN·(1 + (TC1 − TC2)/TC2 · e^(−t/TC2)).
///
/// ports   in: fin [any]    out: fo [any]    state: x [any] (the lagged input)
/// params  gain [out/in], tc1 [s] (lead), tc2 [s] (lag; TC2 ≠ 0, as the seed requires)

#include "easy/core/component.hpp"
#include "easy/core/errors.hpp"
#include "easy/core/ports.hpp"

namespace easy {

template <class T = double>
class lead_lag {
 public:
  static constexpr component_info info{"lead_lag", "LL", "easy"};

  static constexpr input<"fin", "any"> fin{};
  static constexpr output<"fo", "any"> fo{};
  static constexpr state<"x", "any"> x{};
  static constexpr port_list ports{fin, fo, x};

  struct params {
    T gain = 1;  ///< GAIN [out/in]
    T tc1 = 1;   ///< TC1, lead time constant [s]
    T tc2 = 1;   ///< TC2, lag time constant [s]
  };
  static constexpr parameter_table<3> parameter_info{
      {{"gain", "out/in"}, {"tc1", "s"}, {"tc2", "s"}}};

  explicit lead_lag(const params& p = {}) : p_(p) {
    require_finite(info, "gain", p.gain);
    require_finite(info, "tc1", p.tc1);
    require_finite(info, "tc2", p.tc2);
    require(info, p.tc2 != 0, "tc2", p.tc2, "the lag time constant TC2 must be nonzero");
  }
  [[nodiscard]] const params& parameters() const { return p_; }

  template <class Ctx>
  void outputs(Ctx& c) const {
    const T r = p_.tc1 / p_.tc2;
    c[fo] = p_.gain * (r * c[fin] + (T(1) - r) * c[x]);
  }
  template <class Ctx>
  void derivatives(Ctx& c) const {
    c.derivative(x) = (c[fin] - c[x]) / p_.tc2;
  }

 private:
  params p_;
};

}  // namespace easy
