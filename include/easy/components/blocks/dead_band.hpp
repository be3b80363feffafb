#pragma once
/// EASY SB, saturation with dead band (seed Vol. II §3.5.12). The seed's listing is lost; this
/// is the standard dead-zone-plus-saturation characteristic:
///
///   FO = 0                          for DL <= FIN <= DU        (dead band)
///   FO = K·(FIN − DU)               for FIN > DU
///   FO = K·(FIN − DL)               for FIN < DL
///   then FO is limited to [OL, OU]                             (saturation)
///
/// ports   in: fin [any]    out: fo [any]
/// params  gain K [out/in]; dead_lower DL <= dead_upper DU [in];
///         out_lower OL <= 0 <= out_upper OU [out] (the dead band's 0 lies inside the limits)

#include "easy/core/component.hpp"
#include "easy/core/errors.hpp"
#include "easy/core/ports.hpp"
#include "easy/core/scalar.hpp"

namespace easy {

template <class T = double>
class dead_band {
 public:
  static constexpr component_info info{"dead_band", "SB", "easy"};

  static constexpr input<"fin", "any"> fin{};
  static constexpr output<"fo", "any"> fo{};
  static constexpr port_list ports{fin, fo};

  struct params {
    T gain = 1;          ///< K, slope outside the dead band [out/in]
    T dead_lower = -0.1; ///< DL, lower edge of the dead band [in]
    T dead_upper = 0.1;  ///< DU, upper edge of the dead band [in]
    T out_lower = -1;    ///< OL, lower output limit [out]
    T out_upper = 1;     ///< OU, upper output limit [out]
  };
  static constexpr parameter_table<5> parameter_info{{{"gain", "out/in"},
                                                      {"dead_lower", "in"},
                                                      {"dead_upper", "in"},
                                                      {"out_lower", "out"},
                                                      {"out_upper", "out"}}};

  explicit dead_band(const params& p = {}) : p_(p) {
    require_finite(info, "gain", p.gain);
    require_finite(info, "dead_lower", p.dead_lower);
    require_finite(info, "dead_upper", p.dead_upper);
    require_finite(info, "out_lower", p.out_lower);
    require_finite(info, "out_upper", p.out_upper);
    require(info, p.dead_lower <= p.dead_upper, "dead_lower", p.dead_lower,
            "the dead band's lower edge must not exceed its upper edge");
    require(info, p.out_lower <= 0, "out_lower", p.out_lower,
            "the lower output limit must be <= 0 (the output in the dead band)");
    require(info, p.out_upper >= 0, "out_upper", p.out_upper,
            "the upper output limit must be >= 0 (the output in the dead band)");
  }
  [[nodiscard]] const params& parameters() const { return p_; }

  [[nodiscard]] T characteristic(const T& u) const {
    T y(0);
    if (value_of(u) > value_of(p_.dead_upper)) {
      y = p_.gain * (u - p_.dead_upper);
    } else if (value_of(u) < value_of(p_.dead_lower)) {
      y = p_.gain * (u - p_.dead_lower);
    }
    return easy::clamp(y, p_.out_lower, p_.out_upper);
  }

  template <class Ctx>
  void outputs(Ctx& c) const {
    c[fo] = characteristic(c[fin]);
  }

 private:
  params p_;
};

}  // namespace easy
