#pragma once
/// EASY TZ, second-order transfer function with second-order numerator (seed Vol. II §3.4.6,
/// eq. 3.4-9; call list TZ(X1, X1DOT, IX1, X2, X2DOT, IX2, F0, FIN, Z0, Z1, Z2, P0, P1)):
///
///   F0 / FIN = (Z2·s² + Z1·s + Z0) / (s² + P1·s + P0)
///
/// = Z2 + ((Z1 − Z2·P1)·s + (Z0 − Z2·P0)) / (s² + P1·s + P0); controllable canonical form:
///   dX1/dt = X2,   dX2/dt = FIN − P0·X1 − P1·X2,
///   F0 = Z2·FIN + (Z0 − Z2·P0)·X1 + (Z1 − Z2·P1)·X2      (feeds through when Z2 ≠ 0)
///
/// Unit step response from rest, underdamped, eq. 3.4-10:
///   F0 = A·e^(−γt)·cos ωt + ((B − γA)/ω)·e^(−γt)·sin ωt + C,
///   A = Z2 − Z0/P0,  B = Z1 − Z0·P1/P0,  C = Z0/P0,  γ = P1/2,  ω² = P0 − (P1/2)².
///
/// ports   in: fin [any]    out: fo [any] (the seed's F0)    states: x1 [any·s²], x2 [any·s]
/// params  z0 [out/(in·s²)], z1 [out/(in·s)], z2 [out/in], p0 [1/s²], p1 [1/s]

#include "easy/core/component.hpp"
#include "easy/core/errors.hpp"
#include "easy/core/ports.hpp"

namespace easy {

template <class T = double>
class second_order_biquad {
 public:
  static constexpr component_info info{"second_order_biquad", "TZ", "easy"};

  static constexpr input<"fin", "any"> fin{};
  static constexpr output<"fo", "any"> fo{};
  static constexpr state<"x1", "any*s^2"> x1{};
  static constexpr state<"x2", "any*s"> x2{};
  static constexpr port_list ports{fin, fo, x1, x2};

  struct params {
    T z0 = 1;  ///< Z0 [out/(in·s²)]
    T z1 = 0;  ///< Z1 [out/(in·s)]
    T z2 = 0;  ///< Z2 [out/in]
    T p0 = 1;  ///< P0 [1/s²]
    T p1 = 1;  ///< P1 [1/s]
  };
  static constexpr parameter_table<5> parameter_info{{{"z0", "out/(in*s^2)"},
                                                      {"z1", "out/(in*s)"},
                                                      {"z2", "out/in"},
                                                      {"p0", "1/s^2"},
                                                      {"p1", "1/s"}}};

  explicit second_order_biquad(const params& p = {}) : p_(p) {
    require_finite(info, "z0", p.z0);
    require_finite(info, "z1", p.z1);
    require_finite(info, "z2", p.z2);
    require_finite(info, "p0", p.p0);
    require_finite(info, "p1", p.p1);
  }
  [[nodiscard]] const params& parameters() const { return p_; }

  template <class Ctx>
  void outputs(Ctx& c) const {
    c[fo] = p_.z2 * c[fin] + (p_.z0 - p_.z2 * p_.p0) * c[x1] + (p_.z1 - p_.z2 * p_.p1) * c[x2];
  }
  template <class Ctx>
  void derivatives(Ctx& c) const {
    c.derivative(x1) = c[x2];
    c.derivative(x2) = c[fin] - p_.p0 * c[x1] - p_.p1 * c[x2];  // eq. 3.4-9
  }

 private:
  params p_;
};

}  // namespace easy
