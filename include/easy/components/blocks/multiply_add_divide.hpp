#pragma once
/// EASY MB, multiply, add and divide (seed Vol. II §3.5.13, eq. 3.5-4):
///
///   FO = C1·FNA + C2·FNB + C3·FNA·FNB + C4·FNA/FNB + C5
///
/// A zero divisor is the seed's fatal condition (IFATAL): when C4 ≠ 0 and FNB = 0 the
/// evaluation throws easy::fatal_error naming the instance, the input FNB and the time.
/// Assumption (the listing is lost): with C4 = 0 there is no division, so FNB = 0 is allowed.
/// A divisor that is merely small is not an error: the quotient is large but finite.
///
/// ports   in: fna, fnb [any]    out: fo [any]
/// params  c1 [out/fna], c2 [out/fnb], c3 [out/(fna·fnb)], c4 [out·fnb/fna], c5 [out]

#include <string>

#include "easy/core/component.hpp"
#include "easy/core/errors.hpp"
#include "easy/core/ports.hpp"
#include "easy/core/scalar.hpp"

namespace easy {

template <class T = double>
class multiply_add_divide {
 public:
  static constexpr component_info info{"multiply_add_divide", "MB", "easy"};

  static constexpr input<"fna", "any"> fna{};
  static constexpr input<"fnb", "any"> fnb{};
  static constexpr output<"fo", "any"> fo{};
  static constexpr port_list ports{fna, fnb, fo};

  struct params {
    T c1 = 1;  ///< C1, weight of FNA [out/fna]
    T c2 = 1;  ///< C2, weight of FNB [out/fnb]
    T c3 = 0;  ///< C3, weight of FNA·FNB [out/(fna·fnb)]
    T c4 = 0;  ///< C4, weight of FNA/FNB [out·fnb/fna]
    T c5 = 0;  ///< C5, constant [out]
  };
  static constexpr parameter_table<5> parameter_info{{{"c1", "out/fna"},
                                                      {"c2", "out/fnb"},
                                                      {"c3", "out/(fna*fnb)"},
                                                      {"c4", "out*fnb/fna"},
                                                      {"c5", "out"}}};

  explicit multiply_add_divide(const params& p = {}) : p_(p) {
    require_finite(info, "c1", p.c1);
    require_finite(info, "c2", p.c2);
    require_finite(info, "c3", p.c3);
    require_finite(info, "c4", p.c4);
    require_finite(info, "c5", p.c5);
  }
  [[nodiscard]] const params& parameters() const { return p_; }

  template <class Ctx>
  void outputs(Ctx& c) const {
    const T& a = c[fna];
    const T& b = c[fnb];
    T out = p_.c1 * a + p_.c2 * b + p_.c3 * a * b + p_.c5;  // eq. 3.5-4
    if (value_of(p_.c4) != 0) {
      if (value_of(b) == 0) zero_divisor(c);
      out += p_.c4 * a / b;  // eq. 3.5-4, the quotient term
    }
    c[fo] = out;
  }

 private:
  template <class Ctx>
  [[noreturn]] void zero_divisor(const Ctx& c) const {
    throw fatal_error(
        std::string(info.name) + " \"" + std::string(c.instance()) +
        "\": the divisor input fnb (FNB) is 0 at t = " + detail::format_number(c.time()) +
        " s, so the term C4·FNA/FNB (C4 = " + detail::format_number(value_of(p_.c4)) +
        ") is undefined");
  }
  params p_;
};

}  // namespace easy
