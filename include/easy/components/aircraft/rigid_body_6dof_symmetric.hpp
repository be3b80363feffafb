#pragma once
/// EASY DS, six-degree-of-freedom rigid body with the x-z plane a plane of symmetry (seed Vol. II
/// §4.3.2): as SG (easy/components/aircraft/rigid_body_6dof_symmetric.hpp) with XYI = YZI = 0, and the
/// earth-axis x and y positions not states (only their rates xd, yd are output). Ten states:
/// u, v, w; p, q, r; ROL, PIT, YAW; z. Equations: Etkin & Reid, "Dynamics of Flight", 3rd ed.,
/// 1996, eqs. 4.7,1-4.7,4; Stevens & Lewis, "Aircraft Control and Simulation", 2nd ed., 2003,
/// eq. 1.7-24 (the symmetric-aircraft moment equations).
///
/// Force inputs are specific forces, as in the seed's call lists (UDOT, VDOT: "body-axis
/// linear acceleration", ft/s^2): the applied non-gravitational force divided by the mass,
/// (aero + thrust + ground) / m, as OL and DL output them. Gravity is added here from the input
/// g. So the rigid body has no mass parameter; the mass lives where forces are summed (OL, DL).
///
///   u' = UDOT - g sθ      + r v - q w                                     (translation)
///   v' = VDOT + g sφ cθ   + p w - r u
///   w' = WDOT + g cφ cθ   + q u - p v
///   Ixx p' - Ixz r' = L + (Iyy - Izz) q r + Ixz p q                            (rotation)
///   Iyy q'          = M + (Izz - Ixx) r p + Ixz (r² - p²)
///   Izz r' - Ixz p' = N + (Ixx - Iyy) p q - Ixz q r
///   solved with Γ = Ixx Izz - Ixz²: p' = (Izz L' + Ixz N')/Γ, r' = (Ixz L' + Ixx N')/Γ.
///   Euler rates and earth velocities: see easy/components/aircraft/detail/rigid_body_math.hpp.
///
/// Feedthrough: ud, vd, wd read UDOT/VDOT/WDOT and g only; pdot and rdot read TX and TZ, qdot
/// reads TY; every other output depends on the states alone, so an aerodynamic component that reads
/// the states (or the Euler trigonometry) and writes forces makes no algebraic loop.
/// At PIT = ±90 deg the Euler rates are singular: a fatal_error stops the run.
///
/// ports   in:  udot, vdot, wdot [ft/s^2] (applied specific force, body axes, no gravity)
///              tx, ty, tz [ft·lb] (moments about the c.g., body axes)
///              g [ft/s^2] (gravity; default 32.17405)
///         state: u, v, w [ft/s]; p, q, r [deg/s]; rol, pit, yaw [deg]; z [ft] (earth, down)
///         out: ud, vd, wd [ft/s^2] (du/dt, dv/dt, dw/dt)
///              ud0, vd0, wd0 [ft/s^2] (du/dt etc. with zero applied force: gravity and
///                   the rotating-frame terms; used by OL and DL for the alpha-dot solution)
///              pdot, qdot, rdot [deg/s^2]; rold, pitd, yawd [deg/s] (Euler rates)
///              xd, yd, zd [ft/s] (earth-axis velocity); h [ft] (altitude, -z)
///              cos_rol, sin_rol, cos_pit, sin_pit, cos_yaw, sin_yaw [-]
/// params  xxi, yyi, zzi [slug·ft^2] (moments of inertia), xzi [slug·ft^2] (product of inertia
///         ∫xz dm); XZI² < XXI·ZZI and the triangle inequality are required.

#include "easy/components/aircraft/detail/rigid_body_math.hpp"
#include "easy/core/component.hpp"
#include "easy/core/errors.hpp"
#include "easy/core/ports.hpp"
#include "easy/core/scalar.hpp"

namespace easy {

template <class T = double>
class rigid_body_6dof_symmetric {
 public:
  static constexpr component_info info{"rigid_body_6dof_symmetric", "DS", "easy"};

  static constexpr input<"udot", "ft/s^2"> udot{};
  static constexpr input<"vdot", "ft/s^2"> vdot{};
  static constexpr input<"wdot", "ft/s^2"> wdot{};
  static constexpr input<"tx", "ft*lb"> tx{};
  static constexpr input<"ty", "ft*lb"> ty{};
  static constexpr input<"tz", "ft*lb"> tz{};
  static constexpr input<"g", "ft/s^2", defaults_to(detail::standard_gravity_ft_s2)> g{};

  static constexpr state<"u", "ft/s"> u{};
  static constexpr state<"v", "ft/s"> v{};
  static constexpr state<"w", "ft/s"> w{};
  static constexpr state<"p", "deg/s"> p{};
  static constexpr state<"q", "deg/s"> q{};
  static constexpr state<"r", "deg/s"> r{};
  static constexpr state<"rol", "deg"> rol{};
  static constexpr state<"pit", "deg"> pit{};
  static constexpr state<"yaw", "deg"> yaw{};
  static constexpr state<"z", "ft"> z{};

  static constexpr output<"ud", "ft/s^2", feedthrough<"udot", "g">> ud{};
  static constexpr output<"vd", "ft/s^2", feedthrough<"vdot", "g">> vd{};
  static constexpr output<"wd", "ft/s^2", feedthrough<"wdot", "g">> wd{};
  static constexpr output<"ud0", "ft/s^2", feedthrough<"g">> ud0{};
  static constexpr output<"vd0", "ft/s^2", feedthrough<"g">> vd0{};
  static constexpr output<"wd0", "ft/s^2", feedthrough<"g">> wd0{};
  static constexpr output<"pdot", "deg/s^2", feedthrough<"tx", "tz">> pdot{};
  static constexpr output<"qdot", "deg/s^2", feedthrough<"ty">> qdot{};
  static constexpr output<"rdot", "deg/s^2", feedthrough<"tx", "tz">> rdot{};
  static constexpr output<"rold", "deg/s", no_feedthrough> rold{};
  static constexpr output<"pitd", "deg/s", no_feedthrough> pitd{};
  static constexpr output<"yawd", "deg/s", no_feedthrough> yawd{};
  static constexpr output<"xd", "ft/s", no_feedthrough> xd{};
  static constexpr output<"yd", "ft/s", no_feedthrough> yd{};
  static constexpr output<"zd", "ft/s", no_feedthrough> zd{};
  static constexpr output<"h", "ft", no_feedthrough> h{};
  static constexpr output<"cos_rol", "-", no_feedthrough> cos_rol{};
  static constexpr output<"sin_rol", "-", no_feedthrough> sin_rol{};
  static constexpr output<"cos_pit", "-", no_feedthrough> cos_pit{};
  static constexpr output<"sin_pit", "-", no_feedthrough> sin_pit{};
  static constexpr output<"cos_yaw", "-", no_feedthrough> cos_yaw{};
  static constexpr output<"sin_yaw", "-", no_feedthrough> sin_yaw{};

  static constexpr port_list ports{udot, vdot, wdot, tx, ty, tz, g, u, v, w, p, q, r, rol, pit,
                                   yaw, z, ud, vd, wd, ud0, vd0, wd0, pdot, qdot, rdot,
                                   rold, pitd, yawd, xd, yd, zd, h, cos_rol, sin_rol, cos_pit,
                                   sin_pit, cos_yaw, sin_yaw};

  struct params {
    T xxi = 1;  ///< XXI, moment of inertia about x [slug·ft^2]
    T yyi = 1;  ///< YYI, moment of inertia about y [slug·ft^2]
    T zzi = 1;  ///< ZZI, moment of inertia about z [slug·ft^2]
    T xzi = 0;  ///< XZI = ∫xz dm, product of inertia [slug·ft^2]
  };
  static constexpr parameter_table<4> parameter_info{
      {{"xxi", "slug*ft^2"}, {"yyi", "slug*ft^2"}, {"zzi", "slug*ft^2"}, {"xzi", "slug*ft^2"}}};

  explicit rigid_body_6dof_symmetric(const params& pr = {}) : p_(pr) {
    detail::require_moment_of_inertia(info, "xxi", pr.xxi);
    detail::require_moment_of_inertia(info, "yyi", pr.yyi);
    detail::require_moment_of_inertia(info, "zzi", pr.zzi);
    detail::require_xz_block(info, pr.xxi, pr.zzi, pr.xzi);
    detail::require_triangle(info, pr.xxi, pr.yyi, pr.zzi);
    gamma_ = pr.xxi * pr.zzi - pr.xzi * pr.xzi;
  }
  [[nodiscard]] const params& parameters() const { return p_; }

  template <class Ctx>
  void outputs(Ctx& c) const {
    const auto e = detail::make_euler_trig<T>(c[rol], c[pit], c[yaw]);
    detail::check_gimbal(e, info.name, c.instance());
    const T uu = c[u], vv = c[v], ww = c[w];
    const T pp = c[p] * rad_per_deg, qq = c[q] * rad_per_deg, rr = c[r] * rad_per_deg;
    const T gg = c[g];
    detail::write_euler_trig<rigid_body_6dof_symmetric>(c, e);

    const T u0 = -gg * e.stheta + rr * vv - qq * ww;  // eq. 4.7,1 without the applied force
    const T v0 = gg * e.sphi * e.ctheta + pp * ww - rr * uu;
    const T w0 = gg * e.cphi * e.ctheta + qq * uu - pp * vv;
    c[ud0] = u0;
    c[vd0] = v0;
    c[wd0] = w0;
    c[ud] = c[udot] + u0;
    c[vd] = c[vdot] + v0;
    c[wd] = c[wdot] + w0;

    const T lp = c[tx] + (p_.yyi - p_.zzi) * qq * rr + p_.xzi * pp * qq;  // eq. 4.7,4
    const T mp = c[ty] + (p_.zzi - p_.xxi) * rr * pp + p_.xzi * (rr * rr - pp * pp);
    const T np = c[tz] + (p_.xxi - p_.yyi) * pp * qq - p_.xzi * qq * rr;
    T pd, rd;
    detail::solve_roll_yaw(p_.xxi, p_.zzi, p_.xzi, gamma_, lp, np, pd, rd);
    c[pdot] = pd * deg_per_rad;
    c[qdot] = mp / p_.yyi * deg_per_rad;
    c[rdot] = rd * deg_per_rad;

    T fd, td, sd;
    detail::euler_rates(e, pp, qq, rr, fd, td, sd);
    c[rold] = fd * deg_per_rad;
    c[pitd] = td * deg_per_rad;
    c[yawd] = sd * deg_per_rad;
    detail::write_earth_velocity<rigid_body_6dof_symmetric>(c, e, uu, vv, ww);
    c[h] = -c[z];
  }

  template <class Ctx>
  void derivatives(Ctx& c) const {
    c.derivative(u) = c[ud];
    c.derivative(v) = c[vd];
    c.derivative(w) = c[wd];
    c.derivative(p) = c[pdot];
    c.derivative(q) = c[qdot];
    c.derivative(r) = c[rdot];
    c.derivative(rol) = c[rold];
    c.derivative(pit) = c[pitd];
    c.derivative(yaw) = c[yawd];
    c.derivative(z) = c[zd];
  }

 private:
  params p_;
  T gamma_{};  ///< XXI·ZZI - XZI²
};

}  // namespace easy
