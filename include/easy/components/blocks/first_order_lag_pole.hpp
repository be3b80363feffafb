#pragma once
/// EASY LG, first-order lag, pole form (seed Vol. II §3.4.2, eq. 3.4-3):
///
///   FO / FIN = Z0 / (s + P0)        d(FO)/dt = Z0·FIN − P0·FO
///
/// Unit step response from rest: FO(t) = (Z0/P0)·(1 − e^(−P0·t)) for P0 ≠ 0, Z0·t for P0 = 0
/// (an integrator).
///
/// ports   in: fin [any]    state: fo [any] (also the output)
/// params  z0 [out/(in·s)] (the seed calls it the "zero location"; it is the numerator
///         constant), p0 [1/s] (pole at s = −P0)

#include "easy/core/component.hpp"
#include "easy/core/errors.hpp"
#include "easy/core/ports.hpp"

namespace easy {

template <class T = double>
class first_order_lag_pole {
 public:
  static constexpr component_info info{"first_order_lag_pole", "LG", "easy"};

  static constexpr input<"fin", "any"> fin{};
  static constexpr state<"fo", "any"> fo{};
  static constexpr port_list ports{fin, fo};

  struct params {
    T z0 = 1;  ///< Z0, numerator constant [out/(in·s)]
    T p0 = 1;  ///< P0, pole location (pole at s = −P0) [1/s]
  };
  static constexpr parameter_table<2> parameter_info{{{"z0", "out/(in*s)"}, {"p0", "1/s"}}};

  explicit first_order_lag_pole(const params& p = {}) : p_(p) {
    require_finite(info, "z0", p.z0);
    require_finite(info, "p0", p.p0);
  }
  [[nodiscard]] const params& parameters() const { return p_; }

  template <class Ctx>
  void derivatives(Ctx& c) const {
    c.derivative(fo) = p_.z0 * c[fin] - p_.p0 * c[fo];  // eq. 3.4-3
  }

 private:
  params p_;
};

}  // namespace easy
