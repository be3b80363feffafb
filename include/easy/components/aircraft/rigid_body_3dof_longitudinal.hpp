#pragma once
/// EASY TL, three-degree-of-freedom longitudinal rigid body: forward and vertical velocity and
/// pitch rate (u, w, q), for long-period (phugoid) studies (seed Vol. II §4.3.4, call list of
/// Table 112). The DS equations (Etkin & Reid, "Dynamics of Flight", 3rd ed., 1996, eqs.
/// 4.7,1-4.7,4) with v = p = r = 0 and the roll and yaw attitudes ROL, YAW inputs:
///
///   u' = UDOT - g sθ - q w                 w' = WDOT + g cφ cθ + q u
///   Iyy q' = TY                            PIT' = q cφ
///   [x', y', z'] = L_EB [u, 0, w]
///
/// States: u, w, q, PIT, z. Erratum: the seed's Table 112 calls the z-axis acceleration input
/// "VDOT"; it is the z-axis (w) acceleration and is named wdot here. Inputs UDOT, WDOT are
/// applied specific forces (force/mass, no gravity; see SG). Equal to SG with v, p, r, ROL and
/// YAW frozen.
///
/// ports   in:  udot, wdot [ft/s^2]; ty [ft·lb]; rol, yaw [deg] (default 0); g [ft/s^2]
///         state: u, w [ft/s]; q [deg/s]; pit [deg]; z [ft] (earth, down)
///         out: ud, wd, ud0, wd0 [ft/s^2]; qdot [deg/s^2]; pitd [deg/s]; xd, yd, zd [ft/s];
///              h [ft]; cos_/sin_ rol, pit, yaw [-]
/// params  yyi [slug·ft^2]

#include "easy/components/aircraft/detail/rigid_body_math.hpp"
#include "easy/core/component.hpp"
#include "easy/core/errors.hpp"
#include "easy/core/ports.hpp"
#include "easy/core/scalar.hpp"

namespace easy {

template <class T = double>
class rigid_body_3dof_longitudinal {
 public:
  static constexpr component_info info{"rigid_body_3dof_longitudinal", "TL", "easy"};

  static constexpr input<"udot", "ft/s^2"> udot{};
  static constexpr input<"wdot", "ft/s^2"> wdot{};
  static constexpr input<"ty", "ft*lb"> ty{};
  static constexpr input<"rol", "deg", defaults_to(0)> rol{};
  static constexpr input<"yaw", "deg", defaults_to(0)> yaw{};
  static constexpr input<"g", "ft/s^2", defaults_to(detail::standard_gravity_ft_s2)> g{};

  static constexpr state<"u", "ft/s"> u{};
  static constexpr state<"w", "ft/s"> w{};
  static constexpr state<"q", "deg/s"> q{};
  static constexpr state<"pit", "deg"> pit{};
  static constexpr state<"z", "ft"> z{};

  static constexpr output<"ud", "ft/s^2", feedthrough<"udot", "g">> ud{};
  static constexpr output<"wd", "ft/s^2", feedthrough<"wdot", "g", "rol">> wd{};
  static constexpr output<"ud0", "ft/s^2", feedthrough<"g">> ud0{};
  static constexpr output<"wd0", "ft/s^2", feedthrough<"g", "rol">> wd0{};
  static constexpr output<"qdot", "deg/s^2", feedthrough<"ty">> qdot{};
  static constexpr output<"pitd", "deg/s", feedthrough<"rol">> pitd{};
  static constexpr output<"xd", "ft/s", feedthrough<"rol", "yaw">> xd{};
  static constexpr output<"yd", "ft/s", feedthrough<"rol", "yaw">> yd{};
  static constexpr output<"zd", "ft/s", feedthrough<"rol">> zd{};
  static constexpr output<"h", "ft", no_feedthrough> h{};
  static constexpr output<"cos_rol", "-", feedthrough<"rol">> cos_rol{};
  static constexpr output<"sin_rol", "-", feedthrough<"rol">> sin_rol{};
  static constexpr output<"cos_pit", "-", no_feedthrough> cos_pit{};
  static constexpr output<"sin_pit", "-", no_feedthrough> sin_pit{};
  static constexpr output<"cos_yaw", "-", feedthrough<"yaw">> cos_yaw{};
  static constexpr output<"sin_yaw", "-", feedthrough<"yaw">> sin_yaw{};

  static constexpr port_list ports{udot, wdot, ty, rol, yaw, g, u, w, q, pit, z, ud, wd, ud0,
                                   wd0, qdot, pitd, xd, yd, zd, h, cos_rol, sin_rol, cos_pit,
                                   sin_pit, cos_yaw, sin_yaw};

  struct params {
    T yyi = 1;  ///< YYI, moment of inertia about y [slug·ft^2]
  };
  static constexpr parameter_table<1> parameter_info{{{"yyi", "slug*ft^2"}}};

  explicit rigid_body_3dof_longitudinal(const params& pr = {}) : p_(pr) {
    detail::require_moment_of_inertia(info, "yyi", pr.yyi);
  }
  [[nodiscard]] const params& parameters() const { return p_; }

  template <class Ctx>
  void outputs(Ctx& c) const {
    const auto e = detail::make_euler_trig<T>(c[rol], c[pit], c[yaw]);
    detail::write_euler_trig<rigid_body_3dof_longitudinal>(c, e);
    const T uu = c[u], ww = c[w], gg = c[g];
    const T qq = c[q] * rad_per_deg;
    const T u0 = -gg * e.stheta - qq * ww;
    const T w0 = gg * e.cphi * e.ctheta + qq * uu;
    c[ud0] = u0;
    c[wd0] = w0;
    c[ud] = c[udot] + u0;
    c[wd] = c[wdot] + w0;
    c[qdot] = c[ty] / p_.yyi * deg_per_rad;
    c[pitd] = c[q] * e.cphi;
    detail::write_earth_velocity<rigid_body_3dof_longitudinal>(c, e, uu, T(0), ww);
    c[h] = -c[z];
  }

  template <class Ctx>
  void derivatives(Ctx& c) const {
    c.derivative(u) = c[ud];
    c.derivative(w) = c[wd];
    c.derivative(q) = c[qdot];
    c.derivative(pit) = c[pitd];
    c.derivative(z) = c[zd];
  }

 private:
  params p_;
};

}  // namespace easy
