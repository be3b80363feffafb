#pragma once
/// EASY TD, three-degree-of-freedom lateral rigid body: side velocity, roll and yaw rate
/// (v, p, r), for lateral-directional stability studies (seed Vol. II §4.3.5). The DS equations
/// (Etkin & Reid, "Dynamics of Flight", 3rd ed., 1996, eqs. 4.7,1-4.7,4) with q = 0 and the
/// longitudinal motion held: the forward and vertical velocities u, w and the pitch attitude
/// PIT are inputs (e.g. the trim values):
///
///   v' = VDOT + g sφ cθ + p w - r u
///   Ixx p' - Ixz r' = TX                   Izz r' - Ixz p' = TZ
///   ROL' = p + r cφ tanθ                   YAW' = r cφ / cθ
///   [x', y', z'] = L_EB [u, v, w]          (output only: no position states)
///
/// States: v, p, r, ROL, YAW. VDOT is the applied specific force (force/mass, no gravity; see
/// SG). Equal to SG with u, w, q and PIT frozen at the values given here.
///
/// ports   in:  vdot [ft/s^2]; tx, tz [ft·lb]; u [ft/s]; w [ft/s] (default 0);
///              pit [deg] (default 0); g [ft/s^2]
///         state: v [ft/s]; p, r [deg/s]; rol, yaw [deg]
///         out: vd, vd0 [ft/s^2]; pdot, rdot [deg/s^2]; rold, yawd [deg/s]; xd, yd, zd [ft/s];
///              cos_/sin_ rol, pit, yaw [-]
/// params  xxi, zzi [slug·ft^2]; xzi [slug·ft^2] (XZI² < XXI·ZZI)

#include "easy/components/aircraft/detail/rigid_body_math.hpp"
#include "easy/core/component.hpp"
#include "easy/core/errors.hpp"
#include "easy/core/ports.hpp"
#include "easy/core/scalar.hpp"

namespace easy {

template <class T = double>
class rigid_body_3dof_lateral {
 public:
  static constexpr component_info info{"rigid_body_3dof_lateral", "TD", "easy"};

  static constexpr input<"vdot", "ft/s^2"> vdot{};
  static constexpr input<"tx", "ft*lb"> tx{};
  static constexpr input<"tz", "ft*lb"> tz{};
  static constexpr input<"u", "ft/s"> u{};
  static constexpr input<"w", "ft/s", defaults_to(0)> w{};
  static constexpr input<"pit", "deg", defaults_to(0)> pit{};
  static constexpr input<"g", "ft/s^2", defaults_to(detail::standard_gravity_ft_s2)> g{};

  static constexpr state<"v", "ft/s"> v{};
  static constexpr state<"p", "deg/s"> p{};
  static constexpr state<"r", "deg/s"> r{};
  static constexpr state<"rol", "deg"> rol{};
  static constexpr state<"yaw", "deg"> yaw{};

  static constexpr output<"vd", "ft/s^2", feedthrough<"vdot", "g", "u", "w", "pit">> vd{};
  static constexpr output<"vd0", "ft/s^2", feedthrough<"g", "u", "w", "pit">> vd0{};
  static constexpr output<"pdot", "deg/s^2", feedthrough<"tx", "tz">> pdot{};
  static constexpr output<"rdot", "deg/s^2", feedthrough<"tx", "tz">> rdot{};
  static constexpr output<"rold", "deg/s", feedthrough<"pit">> rold{};
  static constexpr output<"yawd", "deg/s", feedthrough<"pit">> yawd{};
  static constexpr output<"xd", "ft/s", feedthrough<"u", "w", "pit">> xd{};
  static constexpr output<"yd", "ft/s", feedthrough<"u", "w", "pit">> yd{};
  static constexpr output<"zd", "ft/s", feedthrough<"u", "w", "pit">> zd{};
  static constexpr output<"cos_rol", "-", no_feedthrough> cos_rol{};
  static constexpr output<"sin_rol", "-", no_feedthrough> sin_rol{};
  static constexpr output<"cos_pit", "-", feedthrough<"pit">> cos_pit{};
  static constexpr output<"sin_pit", "-", feedthrough<"pit">> sin_pit{};
  static constexpr output<"cos_yaw", "-", no_feedthrough> cos_yaw{};
  static constexpr output<"sin_yaw", "-", no_feedthrough> sin_yaw{};

  static constexpr port_list ports{vdot, tx, tz, u, w, pit, g, v, p, r, rol, yaw, vd, vd0,
                                   pdot, rdot, rold, yawd, xd, yd, zd, cos_rol, sin_rol,
                                   cos_pit, sin_pit, cos_yaw, sin_yaw};

  struct params {
    T xxi = 1;  ///< XXI, moment of inertia about x [slug·ft^2]
    T zzi = 1;  ///< ZZI, moment of inertia about z [slug·ft^2]
    T xzi = 0;  ///< XZI = ∫xz dm, product of inertia [slug·ft^2]
  };
  static constexpr parameter_table<3> parameter_info{
      {{"xxi", "slug*ft^2"}, {"zzi", "slug*ft^2"}, {"xzi", "slug*ft^2"}}};

  explicit rigid_body_3dof_lateral(const params& pr = {}) : p_(pr) {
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
    detail::write_euler_trig<rigid_body_3dof_lateral>(c, e);
    const T uu = c[u], vv = c[v], ww = c[w];
    const T pp = c[p] * rad_per_deg, rr = c[r] * rad_per_deg;
    const T v0 = c[g] * e.sphi * e.ctheta + pp * ww - rr * uu;
    c[vd0] = v0;
    c[vd] = c[vdot] + v0;
    T pd, rd;
    detail::solve_roll_yaw(p_.xxi, p_.zzi, p_.xzi, gamma_, T(c[tx]), T(c[tz]), pd, rd);
    c[pdot] = pd * deg_per_rad;
    c[rdot] = rd * deg_per_rad;
    T fd, td, sd;
    detail::euler_rates(e, pp, T(0), rr, fd, td, sd);
    c[rold] = fd * deg_per_rad;
    c[yawd] = sd * deg_per_rad;
    detail::write_earth_velocity<rigid_body_3dof_lateral>(c, e, uu, vv, ww);
  }

  template <class Ctx>
  void derivatives(Ctx& c) const {
    c.derivative(v) = c[vd];
    c.derivative(p) = c[pdot];
    c.derivative(r) = c[rdot];
    c.derivative(rol) = c[rold];
    c.derivative(yaw) = c[yawd];
  }

 private:
  params p_;
  T gamma_{};  ///< XXI·ZZI - XZI²
};

}  // namespace easy
