#pragma once
/// EASY TF, second-order transfer function with first-order numerator (seed Vol. II §3.4.5,
/// eq. 3.4-7):
///
///   FO / FIN = (Z1·s + Z0) / (s² + P1·s + P0)
///
/// Controllable canonical form, states X1 and X2 = dX1/dt:
///   dX1/dt = X2,   dX2/dt = FIN − P0·X1 − P1·X2,   FO = Z0·X1 + Z1·X2   (no feedthrough)
///
/// Unit step response from rest, underdamped (P0 > P1²/4), eq. 3.4-8:
///   FO = A·e^(−γt)·cos ωt + ((B − γA)/ω)·e^(−γt)·sin ωt − A,
///   A = −Z0/P0,  B = Z1 − Z0·P1/P0,  γ = P1/2,  ω² = P0 − (P1/2)².
/// Erratum: the seed prints ω² = P0 − (P1)²/2; the roots of s² + P1·s + P0 are
/// −P1/2 ± j·sqrt(P0 − P1²/4), so ω² = P0 − P1²/4 (as the seed's own eq. 3.4-10 for TZ has it).
/// The test checks the corrected formula.
///
/// ports   in: fin [any]    out: fo [any]    states: x1 [any·s²], x2 [any·s]
/// params  z0 [out/(in·s²)], z1 [out/(in·s)], p0 [1/s²], p1 [1/s]

#include "easy/core/component.hpp"
#include "easy/core/errors.hpp"
#include "easy/core/ports.hpp"

namespace easy {

template <class T = double>
class second_order {
 public:
  static constexpr component_info info{"second_order", "TF", "easy"};

  static constexpr input<"fin", "any"> fin{};
  static constexpr output<"fo", "any", no_feedthrough> fo{};
  static constexpr state<"x1", "any*s^2"> x1{};
  static constexpr state<"x2", "any*s"> x2{};
  static constexpr port_list ports{fin, fo, x1, x2};

  struct params {
    T z0 = 1;  ///< Z0, numerator constant [out/(in·s²)]
    T z1 = 0;  ///< Z1, numerator s coefficient [out/(in·s)]
    T p0 = 1;  ///< P0, denominator constant [1/s²]
    T p1 = 1;  ///< P1, denominator s coefficient [1/s]
  };
  static constexpr parameter_table<4> parameter_info{
      {{"z0", "out/(in*s^2)"}, {"z1", "out/(in*s)"}, {"p0", "1/s^2"}, {"p1", "1/s"}}};

  explicit second_order(const params& p = {}) : p_(p) {
    require_finite(info, "z0", p.z0);
    require_finite(info, "z1", p.z1);
    require_finite(info, "p0", p.p0);
    require_finite(info, "p1", p.p1);
  }
  [[nodiscard]] const params& parameters() const { return p_; }

  template <class Ctx>
  void outputs(Ctx& c) const {
    c[fo] = p_.z0 * c[x1] + p_.z1 * c[x2];
  }
  template <class Ctx>
  void derivatives(Ctx& c) const {
    c.derivative(x1) = c[x2];
    c.derivative(x2) = c[fin] - p_.p0 * c[x1] - p_.p1 * c[x2];  // eq. 3.4-7
  }

 private:
  params p_;
};

}  // namespace easy
