#pragma once
/// EASY SA, saturation with two slopes on each side (seed Vol. II §3.5.11, Table 82:
/// SA(F0, FIN, C1, C2, C3, C4, C5, C6)).
///
/// The seed: "C3 and C6 are values of the input at which saturation occurs. C3 is greater than
/// C6. The routine can simulate a change of slope at the origin (C1 ≠ C4) provided C6 is less
/// than zero. Similarly the slopes in the saturation region (C2 and C5) can differ."
/// With lin(u) = C1·u for u ≥ 0 and C4·u for u < 0, the characteristic is the continuous
/// piecewise-linear curve
///   F0 = lin(C3) + C2·(FIN − C3)   for FIN > C3         (upper saturation, slope C2)
///   F0 = lin(FIN)                  for C6 ≤ FIN ≤ C3    (slopes C1 and C4 meeting at 0)
///   F0 = lin(C6) + C5·(FIN − C6)   for FIN < C6         (lower saturation, slope C5)
/// The seed advises against zero saturation slopes and slope ratios above 100 (they slow the
/// steady-state solver); both are allowed.
///
/// ports   in: fin [any]    out: fo [any] (the seed's F0)
/// params  c1, c2, c3, c4, c5, c6 as above (slopes [out/in], intercepts [in]); C3 > C6

#include "easy/core/component.hpp"
#include "easy/core/errors.hpp"
#include "easy/core/ports.hpp"
#include "easy/core/scalar.hpp"

namespace easy {

template <class T = double>
class saturation {
 public:
  static constexpr component_info info{"saturation", "SA", "easy"};

  static constexpr input<"fin", "any"> fin{};
  static constexpr output<"fo", "any"> fo{};
  static constexpr port_list ports{fin, fo};

  struct params {
    T c1 = 1;   ///< slope for 0 <= FIN <= C3 [out/in]
    T c2 = 0;   ///< slope above C3 [out/in]
    T c3 = 1;   ///< upper saturation input [in]
    T c4 = 1;   ///< slope for C6 <= FIN < 0 [out/in]
    T c5 = 0;   ///< slope below C6 [out/in]
    T c6 = -1;  ///< lower saturation input [in]
  };
  static constexpr parameter_table<6> parameter_info{{{"c1", "out/in"},
                                                      {"c2", "out/in"},
                                                      {"c3", "in"},
                                                      {"c4", "out/in"},
                                                      {"c5", "out/in"},
                                                      {"c6", "in"}}};

  explicit saturation(const params& p = {}) : p_(p) {
    require_finite(info, "c1", p.c1);
    require_finite(info, "c2", p.c2);
    require_finite(info, "c3", p.c3);
    require_finite(info, "c4", p.c4);
    require_finite(info, "c5", p.c5);
    require_finite(info, "c6", p.c6);
    require(info, p.c3 > p.c6, "c3", p.c3,
            "the upper saturation input C3 must be greater than the lower one C6");
  }
  [[nodiscard]] const params& parameters() const { return p_; }

  /// The characteristic itself, for any input value.
  [[nodiscard]] T characteristic(const T& u) const {
    if (value_of(u) > value_of(p_.c3)) return lin(p_.c3) + p_.c2 * (u - p_.c3);
    if (value_of(u) < value_of(p_.c6)) return lin(p_.c6) + p_.c5 * (u - p_.c6);
    return lin(u);
  }

  template <class Ctx>
  void outputs(Ctx& c) const {
    c[fo] = characteristic(c[fin]);
  }

 private:
  [[nodiscard]] T lin(const T& u) const { return value_of(u) >= 0 ? T(p_.c1 * u) : T(p_.c4 * u); }
  params p_;
};

}  // namespace easy
