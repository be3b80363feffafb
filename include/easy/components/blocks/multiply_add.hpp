#pragma once
/// EASY MA, multiply and add (seed Vol. II §3.5.8, eq. 3.5-2):
///
///   F0 = C1·FIN + C2
///
/// The seed's example: a symmetrical flow merge of two engine bleeds into one pack, FIN the
/// flow of one engine, C1 = 2, C2 = 0.
///
/// ports   in: fin [any]    out: fo [any] (the seed's F0)
/// params  c1 [out/in], c2 [out]

#include "easy/core/component.hpp"
#include "easy/core/errors.hpp"
#include "easy/core/ports.hpp"

namespace easy {

template <class T = double>
class multiply_add {
 public:
  static constexpr component_info info{"multiply_add", "MA", "easy"};

  static constexpr input<"fin", "any"> fin{};
  static constexpr output<"fo", "any"> fo{};
  static constexpr port_list ports{fin, fo};

  struct params {
    T c1 = 1;  ///< C1, gain on FIN [out/in]
    T c2 = 0;  ///< C2, constant [out]
  };
  static constexpr parameter_table<2> parameter_info{{{"c1", "out/in"}, {"c2", "out"}}};

  explicit multiply_add(const params& p = {}) : p_(p) {
    require_finite(info, "c1", p.c1);
    require_finite(info, "c2", p.c2);
  }
  [[nodiscard]] const params& parameters() const { return p_; }

  template <class Ctx>
  void outputs(Ctx& c) const {
    c[fo] = p_.c1 * c[fin] + p_.c2;  // eq. 3.5-2
  }

 private:
  params p_;
};

}  // namespace easy
