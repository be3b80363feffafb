#pragma once
/// EASY VA, aerodynamic variables from the rigid-body states (seed Vol. II §4.3.7; the seed's
/// equations, Vol. I §2.4.7, are not available: these are the standard definitions of Etkin &
/// Reid, "Dynamics of Flight", 3rd ed., 1996, §4.3 and eq. 4.3,2, and Stevens & Lewis, "Aircraft
/// Control and Simulation", 2nd ed., 2003, eqs. 2.3-6 and 2.3-1).
///
/// The wind is the velocity of the air mass, resolved in body axes (e.g. the sum of gust and
/// shear from SV). The velocity relative to the air is the body velocity less the wind:
///   ua = u - uw,  va = v - vw,  wa = w - ww
///   VT = sqrt(ua² + va² + wa²),  α = atan2(wa, ua),  β = atan2(va, sqrt(ua² + wa²))
///   q̄ = ½ ρ VT²,  M = VT / a
/// The body-to-stability transformation is a rotation by α about the body y axis
/// (Stevens & Lewis eq. 2.3-1): its cos α and sin α, and cos β and sin β, are outputs, so OL and
/// DL rotate forces, moments and rates without recomputing them. cos α = ua/√(ua² + wa²), etc.;
/// at zero airspeed (in x-z) α (β) is 0.
///
/// The switch `dof` makes VA compatible with every rigid-body component: the wind is applied
/// only along the velocity components that are degrees of freedom of that component (a held
/// velocity is a reference value and takes no gust):
///   0  SG, DS  (u, v, w)    all three wind components
///   1  TL      (u, w)       uw, ww          (v is 0 or the value wired to it)
///   2  TT      (w)          ww              (u is TT's forward-speed input)
///   3  FD      (u, v)       uw, vw          (w is 0: FD has no heave)
///   4  TD      (v)          vw              (u, w are TD's reference inputs)
///
/// ports   in:  u [ft/s]; v, w [ft/s] (default 0); uw, vw, ww [ft/s] (wind, body axes,
///              default 0); rho [slug/ft^3] (default 0.0023769, sea level, US Standard
///              Atmosphere 1976); a [ft/s] (speed of sound, default 1116.45, sea level)
///         out: vt [ft/s]; alpha, beta [deg]; qbar [lb/ft^2]; mach [-]; ua, va, wa [ft/s];
///              cos_alpha, sin_alpha, cos_beta, sin_beta [-]
/// params  dof [code] (0..4, above)

#include <cmath>
#include <string>

#include "easy/core/component.hpp"
#include "easy/core/errors.hpp"
#include "easy/core/ports.hpp"
#include "easy/core/scalar.hpp"

namespace easy {

/// Which rigid-body component VA serves (the velocity components that take wind).
enum class aero_dof : int { uvw = 0, uw = 1, w = 2, uv = 3, v = 4 };

template <class T = double>
class aero_variables {
 public:
  static constexpr component_info info{"aero_variables", "VA", "easy"};

  static constexpr input<"u", "ft/s"> u{};
  static constexpr input<"v", "ft/s", defaults_to(0)> v{};
  static constexpr input<"w", "ft/s", defaults_to(0)> w{};
  static constexpr input<"uw", "ft/s", defaults_to(0)> uw{};
  static constexpr input<"vw", "ft/s", defaults_to(0)> vw{};
  static constexpr input<"ww", "ft/s", defaults_to(0)> ww{};
  /// 1.225 kg/m^3 and 340.294 m/s (US Standard Atmosphere 1976, sea level) in slug/ft^3, ft/s.
  static constexpr input<"rho", "slug/ft^3", defaults_to(0.00237689)> rho{};
  static constexpr input<"a", "ft/s", defaults_to(1116.45)> a{};

  using velocity_inputs = feedthrough<"u", "v", "w", "uw", "vw", "ww">;
  using xz_inputs = feedthrough<"u", "w", "uw", "ww">;
  static constexpr output<"vt", "ft/s", velocity_inputs> vt{};
  static constexpr output<"alpha", "deg", xz_inputs> alpha{};
  static constexpr output<"beta", "deg", velocity_inputs> beta{};
  static constexpr output<"qbar", "lb/ft^2", feedthrough<"u", "v", "w", "uw", "vw", "ww", "rho">>
      qbar{};
  static constexpr output<"mach", "-", feedthrough<"u", "v", "w", "uw", "vw", "ww", "a">> mach{};
  static constexpr output<"ua", "ft/s", feedthrough<"u", "uw">> ua{};
  static constexpr output<"va", "ft/s", feedthrough<"v", "vw">> va{};
  static constexpr output<"wa", "ft/s", feedthrough<"w", "ww">> wa{};
  static constexpr output<"cos_alpha", "-", xz_inputs> cos_alpha{};
  static constexpr output<"sin_alpha", "-", xz_inputs> sin_alpha{};
  static constexpr output<"cos_beta", "-", velocity_inputs> cos_beta{};
  static constexpr output<"sin_beta", "-", velocity_inputs> sin_beta{};

  static constexpr port_list ports{u,    v,     w,  uw, vw, ww, rho, a, vt, alpha, beta, qbar,
                                   mach, ua,    va, wa, cos_alpha, sin_alpha, cos_beta,
                                   sin_beta};

  struct params {
    aero_dof dof = aero_dof::uvw;  ///< which rigid-body component this serves [code]
  };
  static constexpr parameter_table<1> parameter_info{{{"dof", "code"}}};

  explicit aero_variables(const params& p = {}) : p_(p) {
    const int d = static_cast<int>(p.dof);
    require(info, d >= 0 && d <= 4, "dof", d,
            "the DOF switch must be 0 (SG, DS), 1 (TL), 2 (TT), 3 (FD) or 4 (TD)");
  }
  [[nodiscard]] const params& parameters() const { return p_; }

  template <class Ctx>
  void outputs(Ctx& c) const {
    using std::atan2;
    using std::sqrt;
    const aero_dof d = p_.dof;
    const bool wind_u = d == aero_dof::uvw || d == aero_dof::uw || d == aero_dof::uv;
    const bool wind_v = d == aero_dof::uvw || d == aero_dof::uv || d == aero_dof::v;
    const bool wind_w = d == aero_dof::uvw || d == aero_dof::uw || d == aero_dof::w;
    const T uu = wind_u ? T(c[u] - c[uw]) : T(c[u]);
    const T vv = wind_v ? T(c[v] - c[vw]) : T(c[v]);
    const T wv = wind_w ? T(c[w] - c[ww]) : T(c[w]);
    c[ua] = uu;
    c[va] = vv;
    c[wa] = wv;
    const T vxz2 = uu * uu + wv * wv;
    const T v2 = vxz2 + vv * vv;
    const T vxz = value_of(vxz2) > 0 ? T(sqrt(vxz2)) : T(0);
    const T vtot = value_of(v2) > 0 ? T(sqrt(v2)) : T(0);
    c[vt] = vtot;
    c[qbar] = 0.5 * c[rho] * v2;
    if (value_of(c[a]) > 0) {
      c[mach] = vtot / c[a];
    } else {
      c[mach] = T(0);
      c.warn("speed_of_sound", [&] {
        return "the speed of sound a = " + detail::format_number(value_of(c[a])) +
               " ft/s is not positive; Mach is set to 0";
      });
    }
    if (value_of(vxz) > 0) {
      c[alpha] = atan2(wv, uu) * deg_per_rad;
      c[cos_alpha] = uu / vxz;
      c[sin_alpha] = wv / vxz;
    } else {
      c[alpha] = T(0);
      c[cos_alpha] = T(1);
      c[sin_alpha] = T(0);
    }
    if (value_of(vtot) > 0) {
      c[beta] = atan2(vv, vxz) * deg_per_rad;
      c[cos_beta] = vxz / vtot;
      c[sin_beta] = vv / vtot;
    } else {
      c[beta] = T(0);
      c[cos_beta] = T(1);
      c[sin_beta] = T(0);
    }
  }

 private:
  params p_;
};

}  // namespace easy
