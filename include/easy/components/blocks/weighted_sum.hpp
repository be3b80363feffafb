#pragma once
/// EASY MC, multiply and add with three variables (seed Vol. II §3.5.10, eq. 3.5-3):
///
///   FO = C1·FIN + C2·FIO + C3·FIP + C4
///
/// "A typical application for MC would be to simulate a summation of several variables in a
/// control loop." Unused inputs may stay unconnected (they default to 0).
///
/// ports   in: fin, fio, fip [any] (default 0)    out: fo [any]
/// params  c1, c2, c3 [out/in], c4 [out]

#include "easy/core/component.hpp"
#include "easy/core/errors.hpp"
#include "easy/core/ports.hpp"

namespace easy {

template <class T = double>
class weighted_sum {
 public:
  static constexpr component_info info{"weighted_sum", "MC", "easy"};

  static constexpr input<"fin", "any", defaults_to(0)> fin{};
  static constexpr input<"fio", "any", defaults_to(0)> fio{};
  static constexpr input<"fip", "any", defaults_to(0)> fip{};
  static constexpr output<"fo", "any"> fo{};
  static constexpr port_list ports{fin, fio, fip, fo};

  struct params {
    T c1 = 1;  ///< C1, weight of FIN [out/in]
    T c2 = 1;  ///< C2, weight of FIO [out/in]
    T c3 = 1;  ///< C3, weight of FIP [out/in]
    T c4 = 0;  ///< C4, constant [out]
  };
  static constexpr parameter_table<4> parameter_info{
      {{"c1", "out/in"}, {"c2", "out/in"}, {"c3", "out/in"}, {"c4", "out"}}};

  explicit weighted_sum(const params& p = {}) : p_(p) {
    require_finite(info, "c1", p.c1);
    require_finite(info, "c2", p.c2);
    require_finite(info, "c3", p.c3);
    require_finite(info, "c4", p.c4);
  }
  [[nodiscard]] const params& parameters() const { return p_; }

  template <class Ctx>
  void outputs(Ctx& c) const {
    c[fo] = p_.c1 * c[fin] + p_.c2 * c[fio] + p_.c3 * c[fip] + p_.c4;  // eq. 3.5-3
  }

 private:
  params p_;
};

}  // namespace easy
