#pragma once
/// EASY FD, four-degree-of-freedom rigid body: forward and side velocity, roll and yaw rate
/// (u, v, p, r), for ground directional control studies (seed Vol. II §4.3.3, call list of
/// Table 28). The DS equations (easy/components/aircraft/rigid_body_6dof_symmetric.hpp; Etkin &
/// Reid, "Dynamics of Flight", 3rd ed., 1996, eqs. 4.7,1-4.7,4) with w = q = 0 and the pitch
/// attitude PIT an input:
///
///   u' = UDOT - g sθ + r v                 v' = VDOT + g sφ cθ - r u
///   Ixx p' - Ixz r' = TX                   Izz r' - Ixz p' = TZ      (q = 0 removes the
///                                                                     gyroscopic terms)
///   ROL' = p + r cφ tanθ                   YAW' = r cφ / cθ
///   [x', y', z'] = L_EB [u, v, 0]
///
/// States: u, v, p, r, ROL, YAW, z (the seed's Z, ZD, IZ). Inputs UDOT, VDOT are applied
/// specific forces (force/mass, no gravity; see SG). Equal to SG with w, q and PIT frozen.
///
/// ports   in:  udot, vdot [ft/s^2]; tx, tz [ft·lb]; pit [deg] (default 0); g [ft/s^2]
///         state: u, v [ft/s]; p, r [deg/s]; rol, yaw [deg]; z [ft] (earth, down)
///         out: ud, vd, ud0, vd0 [ft/s^2]; pdot, rdot [deg/s^2] (the seed's PDOT, ADOT);
///              rold, yawd [deg/s]; xd, yd, zd [ft/s]; h [ft]; cos_/sin_ rol, pit, yaw [-]
/// params  xxi, zzi [slug·ft^2]; xzi [slug·ft^2] (XZI² < XXI·ZZI)

#include "easy/components/aircraft/detail/rigid_body_math.hpp"
#include "easy/core/component.hpp"
#include "easy/core/errors.hpp"
#include "easy/core/ports.hpp"
#include "easy/core/scalar.hpp"

namespace easy {

template <class T = double>
class rigid_body_4dof {
 public:
  static constexpr component_info info{"rigid_body_4dof", "FD", "easy"};

  static constexpr input<"udot", "ft/s^2"> udot{};
  static constexpr input<"vdot", "ft/s^2"> vdot{};
  static constexpr input<"tx", "ft*lb"> tx{};
  static constexpr input<"tz", "ft*lb"> tz{};
  static constexpr input<"pit", "deg", defaults_to(0)> pit{};
  static constexpr input<"g", "ft/s^2", defaults_to(detail::standard_gravity_ft_s2)> g{};

  static constexpr state<"u", "ft/s"> u{};
  static constexpr state<"v", "ft/s"> v{};
  static constexpr state<"p", "deg/s"> p{};
  static constexpr state<"r", "deg/s"> r{};
  static constexpr state<"rol", "deg"> rol{};
  static constexpr state<"yaw", "deg"> yaw{};
  static constexpr state<"z", "ft"> z{};

  static constexpr output<"ud", "ft/s^2", feedthrough<"udot", "g", "pit">> ud{};
  static constexpr output<"vd", "ft/s^2", feedthrough<"vdot", "g", "pit">> vd{};
  static constexpr output<"ud0", "ft/s^2", feedthrough<"g", "pit">> ud0{};
  static constexpr output<"vd0", "ft/s^2", feedthrough<"g", "pit">> vd0{};
  static constexpr output<"pdot", "deg/s^2", feedthrough<"tx", "tz">> pdot{};
  static constexpr output<"rdot", "deg/s^2", feedthrough<"tx", "tz">> rdot{};
  static constexpr output<"rold", "deg/s", feedthrough<"pit">> rold{};
  static constexpr output<"yawd", "deg/s", feedthrough<"pit">> yawd{};
  static constexpr output<"xd", "ft/s", feedthrough<"pit">> xd{};
  static constexpr output<"yd", "ft/s", feedthrough<"pit">> yd{};
  static constexpr output<"zd", "ft/s", feedthrough<"pit">> zd{};
  static constexpr output<"h", "ft", no_feedthrough> h{};
  static constexpr output<"cos_rol", "-", no_feedthrough> cos_rol{};
  static constexpr output<"sin_rol", "-", no_feedthrough> sin_rol{};
  static constexpr output<"cos_pit", "-", feedthrough<"pit">> cos_pit{};
  static constexpr output<"sin_pit", "-", feedthrough<"pit">> sin_pit{};
  static constexpr output<"cos_yaw", "-", no_feedthrough> cos_yaw{};
  static constexpr output<"sin_yaw", "-", no_feedthrough> sin_yaw{};

  static constexpr port_list ports{udot, vdot, tx, tz, pit, g, u, v, p, r, rol, yaw, z, ud, vd,
                                   ud0, vd0, pdot, rdot, rold, yawd, xd, yd, zd, h, cos_rol,
                                   sin_rol, cos_pit, sin_pit, cos_yaw, sin_yaw};

  struct params {
    T xxi = 1;  ///< XXI, moment of inertia about x [slug·ft^2]
    T zzi = 1;  ///< ZZI, moment of inertia about z [slug·ft^2]
    T xzi = 0;  ///< XZI = ∫xz dm, product of inertia [slug·ft^2]
  };
  static constexpr parameter_table<3> parameter_info{
      {{"xxi", "slug*ft^2"}, {"zzi", "slug*ft^2"}, {"xzi", "slug*ft^2"}}};

  explicit rigid_body_4dof(const params& pr = {}) : p_(pr) {
    detail::require_moment_of_inertia(info, "xxi", pr.xxi);
    detail::require_moment_of_inertia(info, "zzi", pr.zzi);
    detail::require_xz_block(info, pr.xxi, pr.zzi, pr.xzi);
    gamma_ = pr.xxi * pr.zzi - pr.xzi * pr.xzi;
  }
  [[nodiscard]] const params& parameters() const { return p_; }

  template <class Ctx>
  void outputs(Ctx& c) const {
    const auto e = detail::make_euler_trig<T>(c[rol], c[pit], c[yaw]);
    detail::check_gimbal(e, info.name, c.instance());
    detail::write_euler_trig<rigid_body_4dof>(c, e);
    const T uu = c[u], vv = c[v], gg = c[g];
    const T pp = c[p] * rad_per_deg, rr = c[r] * rad_per_deg;
    const T u0 = -gg * e.stheta + rr * vv;
    const T v0 = gg * e.sphi * e.ctheta - rr * uu;
    c[ud0] = u0;
    c[vd0] = v0;
    c[ud] = c[udot] + u0;
    c[vd] = c[vdot] + v0;
    T pd, rd;
    detail::solve_roll_yaw(p_.xxi, p_.zzi, p_.xzi, gamma_, T(c[tx]), T(c[tz]), pd, rd);
    c[pdot] = pd * deg_per_rad;
    c[rdot] = rd * deg_per_rad;
    T fd, td, sd;
    detail::euler_rates(e, pp, T(0), rr, fd, td, sd);
    c[rold] = fd * deg_per_rad;
    c[yawd] = sd * deg_per_rad;
    detail::write_earth_velocity<rigid_body_4dof>(c, e, uu, vv, T(0));
    c[h] = -c[z];
  }

  template <class Ctx>
  void derivatives(Ctx& c) const {
    c.derivative(u) = c[ud];
    c.derivative(v) = c[vd];
    c.derivative(p) = c[pdot];
    c.derivative(r) = c[rdot];
    c.derivative(rol) = c[rold];
    c.derivative(yaw) = c[yawd];
    c.derivative(z) = c[zd];
  }

 private:
  params p_;
  T gamma_{};  ///< XXI·ZZI - XZI²
};

}  // namespace easy
