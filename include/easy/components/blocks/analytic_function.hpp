#pragma once
/// EASY AF, analytical function generator (seed Vol. II §3.5.7, eq. 3.5-1): a function of time
/// t selected by the code COD,
///
///   COD = 1   FO = C1 + C2·sin(C3·t + C4)
///   COD = 2   FO = C1 + C2·cos(C3·t + C4)
///   COD = 3   FO = C1 + C2·e^(−C5·t)·sin(C3·t + C4)
///   COD = 4   FO = C1 + C2·e^(−C5·t)·cos(C3·t + C4)
///   COD = 5   FO = C1 + C2·t
///   COD = 6   FO = C1 + C2·e^(−C3·t)
///
/// t is the simulation time (the seed's CTIME). The trigonometric arguments are in radians, as
/// FORTRAN's SIN and COS take them: C3 is a circular frequency [rad/s] and C4 a phase [rad].
/// For code 6, C3 is a decay rate [1/s]; for code 5, C2 is a slope [out/s]. Parameters a code
/// does not use are ignored (but must still be finite).
///
/// ports   out: fo [any] (no inputs; depends on time only)
/// params  code (COD) [1..6], c1 [out], c2 [out] (codes 1-4, 6) or [out/s] (code 5),
///         c3 [rad/s] (codes 1-4) or [1/s] (code 6), c4 [rad], c5 [1/s]

#include <cmath>

#include "easy/core/component.hpp"
#include "easy/core/errors.hpp"
#include "easy/core/ports.hpp"

namespace easy {

template <class T = double>
class analytic_function {
 public:
  static constexpr component_info info{"analytic_function", "AF", "easy"};

  static constexpr output<"fo", "any", no_feedthrough> fo{};
  static constexpr port_list ports{fo};

  struct params {
    int code = 1;  ///< COD, which function (1..6, see above)
    T c1 = 0;      ///< C1, offset [out]
    T c2 = 1;      ///< C2, amplitude [out] (code 5: slope [out/s])
    T c3 = 1;      ///< C3, circular frequency [rad/s] (code 6: decay rate [1/s])
    T c4 = 0;      ///< C4, phase [rad]
    T c5 = 0;      ///< C5, decay rate of codes 3 and 4 [1/s]
  };
  static constexpr parameter_table<6> parameter_info{{{"code", "code"},
                                                      {"c1", "out"},
                                                      {"c2", "out"},
                                                      {"c3", "rad/s"},
                                                      {"c4", "rad"},
                                                      {"c5", "1/s"}}};

  explicit analytic_function(const params& p = {}) : p_(p) {
    require(info, p.code >= 1 && p.code <= 6, "code", p.code,
            "the function code COD must be 1, 2, 3, 4, 5 or 6 (eq. 3.5-1)");
    require_finite(info, "c1", p.c1);
    require_finite(info, "c2", p.c2);
    require_finite(info, "c3", p.c3);
    require_finite(info, "c4", p.c4);
    require_finite(info, "c5", p.c5);
  }
  [[nodiscard]] const params& parameters() const { return p_; }

  /// The function of eq. 3.5-1 at time t [s].
  [[nodiscard]] T at(double t) const {
    using std::cos;
    using std::exp;
    using std::sin;
    switch (p_.code) {
      case 1:
        return p_.c1 + p_.c2 * sin(p_.c3 * t + p_.c4);
      case 2:
        return p_.c1 + p_.c2 * cos(p_.c3 * t + p_.c4);
      case 3:
        return p_.c1 + p_.c2 * exp(-p_.c5 * t) * sin(p_.c3 * t + p_.c4);
      case 4:
        return p_.c1 + p_.c2 * exp(-p_.c5 * t) * cos(p_.c3 * t + p_.c4);
      case 5:
        return p_.c1 + p_.c2 * t;
      default:
        return p_.c1 + p_.c2 * exp(-p_.c3 * t);  // code 6 (validated)
    }
  }

  template <class Ctx>
  void outputs(Ctx& c) const {
    c[fo] = at(c.time());  // eq. 3.5-1
  }

 private:
  params p_;
};

}  // namespace easy
