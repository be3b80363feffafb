#pragma once
/// EASY WS, steady or sheared wind (seed Vol. II §4.5.2): "the wind magnitude quoted at control
/// tower altitude of 50 feet is modified by a non-linear shear factor to reflect the change in
/// wind with altitude. The wind vector is assumed parallel to the ground plane. The wind
/// magnitude modified by shear is resolved along the runway coordinates North and East (fwd and
/// side) and transformed into body axis." (The seed's derivation, Vol. I §2.5.2, is not
/// available; the shear laws below are the standard ones.)
///
/// Wind speed at height h above ground, by `profile`:
///   steady        W = W_ref
///   logarithmic   W = W_ref·ln(h/z0) / ln(h_ref/z0) for h > z0, else 0 — the neutral surface
///                 layer; MIL-F-8785C §3.7.3.3 writes it with the 20 ft reference,
///                 u = W20·ln(h/z0)/ln(20/z0), z0 = 0.15 ft for Category C flight phases
///                 (terminal: takeoff, approach, landing) and 2.0 ft otherwise
///   power_law     W = W_ref·(h/h_ref)^p for h > 0, else 0 — p = 1/7 for open terrain
/// with the reference height h_ref = 50 ft (the seed's tower) by default; set h_ref = 20 ft to
/// use 8785C's W20 directly.
///
/// Direction: the wind blows from ψ_w (`wind_from`, deg clockwise from runway north, the runway
/// x axis), so the air moves over the ground with
///   W_N = −W·cos ψ_w,   W_E = −W·sin ψ_w,   W_D = 0            (runway axes: north, east, down)
/// and in body axes [u_w, v_w, w_w]ᵀ = L_BE(φ, θ, ψ)·[W_N, W_E, 0]ᵀ with the 3-2-1 Euler-angle
/// rotation (yaw ψ, pitch θ, roll φ) from runway to body axes:
///   L_BE = [[cθcψ,            cθsψ,            −sθ  ],
///           [sφsθcψ − cφsψ,   sφsθsψ + cφcψ,   sφcθ ],
///           [cφsθcψ + sφsψ,   cφsθsψ − sφcψ,   cφcθ ]].
/// The outputs are the velocity of the air relative to the ground: the airspeed vector is the
/// body velocity minus (u_w, v_w, w_w). The Euler-angle cosines and sines come in as inputs
/// (the rigid body computes them once); unconnected, they describe level flight heading north.
///
/// ports   in: h [ft], cos_rol, sin_rol, cos_pit, sin_pit, cos_yaw, sin_yaw [-]
///         out: wmag [ft/s], wn, we [ft/s] (runway axes), uw, vw, ww [ft/s] (body axes)
/// params  w_ref [ft/s] (≥ 0), h_ref [ft] (> 0; > z0 for the log law), wind_from [deg],
///         profile [code 0-2], z0 [ft] (> 0), exponent p [-] (> 0)

#include <cmath>

#include "easy/core/component.hpp"
#include "easy/core/errors.hpp"
#include "easy/core/ports.hpp"
#include "easy/core/scalar.hpp"

namespace easy {

/// WS shear laws.
enum class shear_profile : int {
  steady = 0,       ///< the same wind at every height
  logarithmic = 1,  ///< W_ref·ln(h/z0)/ln(h_ref/z0)
  power_law = 2,    ///< W_ref·(h/h_ref)^p
};

template <class T = double>
class shear_wind {
 public:
  static constexpr component_info info{"shear_wind", "WS", "easy"};

  static constexpr input<"h", "ft"> h{};
  static constexpr input<"cos_rol", "-", defaults_to(1.0)> cos_rol{};
  static constexpr input<"sin_rol", "-", defaults_to(0.0)> sin_rol{};
  static constexpr input<"cos_pit", "-", defaults_to(1.0)> cos_pit{};
  static constexpr input<"sin_pit", "-", defaults_to(0.0)> sin_pit{};
  static constexpr input<"cos_yaw", "-", defaults_to(1.0)> cos_yaw{};
  static constexpr input<"sin_yaw", "-", defaults_to(0.0)> sin_yaw{};
  static constexpr output<"wmag", "ft/s", feedthrough<"h">> wmag{};
  static constexpr output<"wn", "ft/s", feedthrough<"h">> wn{};
  static constexpr output<"we", "ft/s", feedthrough<"h">> we{};
  static constexpr output<"uw", "ft/s"> uw{};
  static constexpr output<"vw", "ft/s"> vw{};
  static constexpr output<"ww", "ft/s"> ww{};
  static constexpr port_list ports{h,    cos_rol, sin_rol, cos_pit, sin_pit, cos_yaw, sin_yaw,
                                   wmag, wn,      we,      uw,      vw,      ww};

  struct params {
    T w_ref = 0;                                   ///< W_ref, wind at h_ref [ft/s], ≥ 0
    T h_ref = 50;                                  ///< h_ref, reference (tower) height [ft]
    T wind_from = 0;                               ///< ψ_w, direction the wind blows from [deg]
    shear_profile profile = shear_profile::logarithmic;  ///< shear law
    T z0 = 0.15;                                   ///< z0, roughness length [ft] (log law)
    T exponent = 1.0 / 7.0;                        ///< p (power law) [-]
  };
  static constexpr parameter_table<6> parameter_info{{{"w_ref", "ft/s"},
                                                      {"h_ref", "ft"},
                                                      {"wind_from", "deg"},
                                                      {"profile", "code"},
                                                      {"z0", "ft"},
                                                      {"exponent", "-"}}};

  explicit shear_wind(const params& p = {}) : p_(p) {
    require_finite(info, "w_ref", p.w_ref);
    require(info, value_of(p.w_ref) >= 0, "w_ref", p.w_ref,
            "the reference wind speed must not be negative (give the direction in wind_from)");
    require_finite(info, "h_ref", p.h_ref);
    require(info, value_of(p.h_ref) > 0, "h_ref", p.h_ref, "the reference height must be positive");
    require_finite(info, "wind_from", p.wind_from);
    const int k = static_cast<int>(p.profile);
    require(info, k >= 0 && k <= 2, "profile", k,
            "the shear profile must be 0 (steady), 1 (logarithmic) or 2 (power law)");
    require_finite(info, "z0", p.z0);
    require(info, value_of(p.z0) > 0, "z0", p.z0, "the roughness length z0 must be positive");
    if (p.profile == shear_profile::logarithmic)
      require(info, value_of(p.h_ref) > value_of(p.z0), "h_ref", p.h_ref,
              "the reference height must be above the roughness length z0 for the log law");
    require_finite(info, "exponent", p.exponent);
    require(info, value_of(p.exponent) > 0, "exponent", p.exponent,
            "the power-law exponent must be positive");
  }
  [[nodiscard]] const params& parameters() const { return p_; }

  /// Wind speed [ft/s] at height h [ft].
  [[nodiscard]] T speed_at(const T& height) const {
    using std::exp;
    using std::log;
    switch (p_.profile) {
      case shear_profile::steady: return p_.w_ref;
      case shear_profile::logarithmic:
        if (value_of(height) <= value_of(p_.z0)) return T(0);
        return p_.w_ref * log(height / p_.z0) / log(p_.h_ref / p_.z0);
      case shear_profile::power_law:
        if (value_of(height) <= 0) return T(0);
        return p_.w_ref * exp(p_.exponent * log(height / p_.h_ref));  // (h/h_ref)^p, T exponent
    }
    return p_.w_ref;
  }

  template <class Ctx>
  void outputs(Ctx& c) const {
    using std::cos;
    using std::sin;
    const T w = speed_at(c[h]);
    const T psi = p_.wind_from * rad_per_deg;
    const T n = -w * cos(psi), e = -w * sin(psi);
    const T cf = c[cos_rol], sf = c[sin_rol], ct = c[cos_pit], st = c[sin_pit];
    const T cp = c[cos_yaw], sp = c[sin_yaw];
    c[wmag] = w;
    c[wn] = n;
    c[we] = e;
    c[uw] = ct * cp * n + ct * sp * e;
    c[vw] = (sf * st * cp - cf * sp) * n + (sf * st * sp + cf * cp) * e;
    c[ww] = (cf * st * cp + sf * sp) * n + (cf * st * sp - sf * cp) * e;
  }

 private:
  params p_;
};

}  // namespace easy
