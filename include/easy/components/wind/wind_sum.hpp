#pragma once
/// EASY SV, summation of wind vectors (seed Vol. II §4.5.3): "the total wind components are
/// obtained by the summation of gust and steady/shear wind profiles in the body axis system".
///
///   u_t = u_g + u_w,   v_t = v_g + v_w,   w_t = w_g + w_w        (body axes)
///
/// Typically u_g, v_g, w_g from GW (dryden_gust) and u_w, v_w, w_w from WS (shear_wind); the
/// totals are the velocity of the air relative to the ground in body axes.
///
/// ports   in: ug, vg, wg, uw, vw, ww [ft/s]    out: ut, vt, wt [ft/s]
/// params  none

#include "easy/core/component.hpp"
#include "easy/core/ports.hpp"

namespace easy {

template <class T = double>
class wind_sum {
 public:
  static constexpr component_info info{"wind_sum", "SV", "easy"};

  static constexpr input<"ug", "ft/s", defaults_to(0.0)> ug{};
  static constexpr input<"vg", "ft/s", defaults_to(0.0)> vg{};
  static constexpr input<"wg", "ft/s", defaults_to(0.0)> wg{};
  static constexpr input<"uw", "ft/s", defaults_to(0.0)> uw{};
  static constexpr input<"vw", "ft/s", defaults_to(0.0)> vw{};
  static constexpr input<"ww", "ft/s", defaults_to(0.0)> ww{};
  static constexpr output<"ut", "ft/s", feedthrough<"ug", "uw">> ut{};
  static constexpr output<"vt", "ft/s", feedthrough<"vg", "vw">> vt{};
  static constexpr output<"wt", "ft/s", feedthrough<"wg", "ww">> wt{};
  static constexpr port_list ports{ug, vg, wg, uw, vw, ww, ut, vt, wt};

  struct params {};
  static constexpr parameter_table<0> parameter_info{};

  explicit wind_sum(const params& p = {}) : p_(p) {}
  [[nodiscard]] const params& parameters() const { return p_; }

  template <class Ctx>
  void outputs(Ctx& c) const {
    c[ut] = c[ug] + c[uw];
    c[vt] = c[vg] + c[vw];
    c[wt] = c[wg] + c[ww];
  }

 private:
  params p_;
};

}  // namespace easy
