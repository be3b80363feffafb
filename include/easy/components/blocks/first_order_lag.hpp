#pragma once
/// EASY LA, first-order lag, time-constant form (seed Vol. II §3.4.1, eq. 3.4-1):
///
///   FO / FIN = GAIN / (1 + TC·s)        d(FO)/dt = (GAIN·FIN − FO) / TC
///
/// Unit step response from rest (eq. 3.4-2): FO(t) = GAIN·(1 − e^(−t/TC)).
///
/// ports   in: fin [any]    state: fo [any] (also the output)
/// params  gain [out/in], tc [s] (TC ≠ 0, as the seed requires; TC < 0 is an unstable lag)

#include "easy/core/component.hpp"
#include "easy/core/errors.hpp"
#include "easy/core/ports.hpp"

namespace easy {

template <class T = double>
class first_order_lag {
 public:
  static constexpr component_info info{"first_order_lag", "LA", "easy"};

  static constexpr input<"fin", "any"> fin{};
  static constexpr state<"fo", "any"> fo{};
  static constexpr port_list ports{fin, fo};

  struct params {
    T gain = 1;  ///< GAIN, steady-state gain [out/in]
    T tc = 1;    ///< TC, time constant [s]
  };
  static constexpr parameter_table<2> parameter_info{{{"gain", "out/in"}, {"tc", "s"}}};

  explicit first_order_lag(const params& p = {}) : p_(p) {
    require_finite(info, "gain", p.gain);
    require_finite(info, "tc", p.tc);
    require(info, p.tc != 0, "tc", p.tc, "the time constant TC must be nonzero");
  }
  [[nodiscard]] const params& parameters() const { return p_; }

  template <class Ctx>
  void derivatives(Ctx& c) const {
    c.derivative(fo) = (p_.gain * c[fin] - c[fo]) / p_.tc;  // eq. 3.4-1
  }

 private:
  params p_;
};

}  // namespace easy
