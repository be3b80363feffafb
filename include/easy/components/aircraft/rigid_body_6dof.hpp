#pragma once
/// EASY SG, generalized six-degree-of-freedom rigid body (seed Vol. II §4.3.1; the seed's
/// equations, Vol. I §2.4.1, are not available: these are the standard flat-earth equations of
/// Etkin & Reid, "Dynamics of Flight", 3rd ed., 1996, eqs. 4.7,1-4.7,4, and Stevens & Lewis,
/// "Aircraft Control and Simulation", 2nd ed., 2003, eqs. 1.7-18 to 1.7-24, with the full
/// inertia tensor). Twelve states: body velocities u, v, w; body rates p, q, r; Euler angles
/// ROL, PIT, YAW (3-2-1); earth-axis position x, y, z (z down).
///
/// Force inputs are specific forces, as in the seed's call lists (UDOT, VDOT: "body-axis
/// linear acceleration", ft/s^2): the applied non-gravitational force divided by the mass,
/// (aero + thrust + ground) / m, as OL and DL output them. Gravity is added here from the input
/// g. So the rigid body has no mass parameter; the mass lives where forces are summed (OL, DL).
///
///   u' = UDOT - g sθ      + r v - q w                                     (translation)
///   v' = VDOT + g sφ cθ   + p w - r u
///   w' = WDOT + g cφ cθ   + q u - p v
///   I ω' = M - ω × (I ω),  I = [[Ixx, -Ixy, -Ixz], [-Ixy, Iyy, -Iyz], [-Ixz, -Iyz, Izz]]
///                          (Ixy = ∫xy dm etc.; Etkin eq. 4.7,3)                 (rotation)
///   Euler rates and earth velocities: see easy/components/aircraft/detail/rigid_body_math.hpp.
///
/// Feedthrough: ud, vd, wd read UDOT/VDOT/WDOT and g only; pdot, qdot, rdot read the torques
/// only; every other output depends on the states alone, so an aerodynamic component that reads
/// the states (or the Euler trigonometry) and writes forces makes no algebraic loop.
/// At PIT = ±90 deg the Euler rates are singular: a fatal_error stops the run.
///
/// ports   in:  udot, vdot, wdot [ft/s^2] (applied specific force, body axes, no gravity)
///              tx, ty, tz [ft·lb] (moments about the c.g., body axes)
///              g [ft/s^2] (gravity; default 32.17405)
///         state: u, v, w [ft/s]; p, q, r [deg/s]; rol, pit, yaw [deg]; x, y, z [ft] (earth)
///         out: ud, vd, wd [ft/s^2] (du/dt, dv/dt, dw/dt)
///              ud0, vd0, wd0 [ft/s^2] (du/dt etc. with zero applied force: gravity and
///                   the rotating-frame terms; used by OL and DL for the alpha-dot solution)
///              pdot, qdot, rdot [deg/s^2]; rold, pitd, yawd [deg/s] (Euler rates)
///              xd, yd, zd [ft/s] (earth-axis velocity); h [ft] (altitude, -z)
///              cos_rol, sin_rol, cos_pit, sin_pit, cos_yaw, sin_yaw [-]
/// params  xxi, yyi, zzi [slug·ft^2] (moments of inertia), xzi, xyi, yzi [slug·ft^2] (products
///         of inertia); the tensor must be positive definite and obey the triangle inequality.

#include <array>

#include "easy/components/aircraft/detail/rigid_body_math.hpp"
#include "easy/core/component.hpp"
#include "easy/core/errors.hpp"
#include "easy/core/ports.hpp"
#include "easy/core/scalar.hpp"

namespace easy {

template <class T = double>
class rigid_body_6dof {
 public:
  static constexpr component_info info{"rigid_body_6dof", "SG", "easy"};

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
  static constexpr state<"x", "ft"> x{};
  static constexpr state<"y", "ft"> y{};
  static constexpr state<"z", "ft"> z{};

  static constexpr output<"ud", "ft/s^2", feedthrough<"udot", "g">> ud{};
  static constexpr output<"vd", "ft/s^2", feedthrough<"vdot", "g">> vd{};
  static constexpr output<"wd", "ft/s^2", feedthrough<"wdot", "g">> wd{};
  static constexpr output<"ud0", "ft/s^2", feedthrough<"g">> ud0{};
  static constexpr output<"vd0", "ft/s^2", feedthrough<"g">> vd0{};
  static constexpr output<"wd0", "ft/s^2", feedthrough<"g">> wd0{};
  static constexpr output<"pdot", "deg/s^2", feedthrough<"tx", "ty", "tz">> pdot{};
  static constexpr output<"qdot", "deg/s^2", feedthrough<"tx", "ty", "tz">> qdot{};
  static constexpr output<"rdot", "deg/s^2", feedthrough<"tx", "ty", "tz">> rdot{};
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
                                   yaw, x, y, z, ud, vd, wd, ud0, vd0, wd0, pdot, qdot, rdot,
                                   rold, pitd, yawd, xd, yd, zd, h, cos_rol, sin_rol, cos_pit,
                                   sin_pit, cos_yaw, sin_yaw};

  struct params {
    T xxi = 1;  ///< XXI, moment of inertia about x [slug·ft^2]
    T yyi = 1;  ///< YYI, moment of inertia about y [slug·ft^2]
    T zzi = 1;  ///< ZZI, moment of inertia about z [slug·ft^2]
    T xzi = 0;  ///< XZI = ∫xz dm, product of inertia [slug·ft^2]
    T xyi = 0;  ///< XYI = ∫xy dm, product of inertia [slug·ft^2]
    T yzi = 0;  ///< YZI = ∫yz dm, product of inertia [slug·ft^2]
  };
  static constexpr parameter_table<6> parameter_info{{{"xxi", "slug*ft^2"},
                                                      {"yyi", "slug*ft^2"},
                                                      {"zzi", "slug*ft^2"},
                                                      {"xzi", "slug*ft^2"},
                                                      {"xyi", "slug*ft^2"},
                                                      {"yzi", "slug*ft^2"}}};

  explicit rigid_body_6dof(const params& pr = {}) : p_(pr) {
    detail::require_moment_of_inertia(info, "xxi", pr.xxi);
    detail::require_moment_of_inertia(info, "yyi", pr.yyi);
    detail::require_moment_of_inertia(info, "zzi", pr.zzi);
    require_finite(info, "xyi", pr.xyi);
    require_finite(info, "yzi", pr.yzi);
    detail::require_xz_block(info, pr.xxi, pr.zzi, pr.xzi);
    detail::require_triangle(info, pr.xxi, pr.yyi, pr.zzi);
    // The tensor J = [[a, -f, -e], [-f, b, -d], [-e, -d, c]] and its inverse by cofactors.
    const T a = pr.xxi, b = pr.yyi, cc = pr.zzi, d = pr.yzi, e = pr.xzi, f = pr.xyi;
    const T c00 = b * cc - d * d, c11 = a * cc - e * e, c22 = a * b - f * f;
    const T c01 = f * cc + d * e, c02 = f * d + b * e, c12 = a * d + f * e;
    const T det = a * c00 - f * c01 - e * c02;
    require(info, value_of(a * b - f * f) > 0, "xyi", pr.xyi,
            "the product of inertia must satisfy XYI^2 < XXI·YYI (positive-definite inertia)");
    require(info, value_of(det) > 0, "yzi", pr.yzi,
            "the inertia tensor must be positive definite (its determinant is not positive)");
    inv_ = {c00 / det, c11 / det, c22 / det, c01 / det, c02 / det, c12 / det};
  }
  [[nodiscard]] const params& parameters() const { return p_; }

  template <class Ctx>
  void outputs(Ctx& c) const {
    const auto e = detail::make_euler_trig<T>(c[rol], c[pit], c[yaw]);
    detail::check_gimbal(e, info.name, c.instance());
    const T uu = c[u], vv = c[v], ww = c[w];
    const T pp = c[p] * rad_per_deg, qq = c[q] * rad_per_deg, rr = c[r] * rad_per_deg;
    const T gg = c[g];
    detail::write_euler_trig<rigid_body_6dof>(c, e);

    const T u0 = -gg * e.stheta + rr * vv - qq * ww;  // eq. 4.7,1 without the applied force
    const T v0 = gg * e.sphi * e.ctheta + pp * ww - rr * uu;
    const T w0 = gg * e.cphi * e.ctheta + qq * uu - pp * vv;
    c[ud0] = u0;
    c[vd0] = v0;
    c[wd0] = w0;
    c[ud] = c[udot] + u0;
    c[vd] = c[vdot] + v0;
    c[wd] = c[wdot] + w0;

    // I ω' = M - ω × (I ω)
    const T hx = p_.xxi * pp - p_.xyi * qq - p_.xzi * rr;
    const T hy = -p_.xyi * pp + p_.yyi * qq - p_.yzi * rr;
    const T hz = -p_.xzi * pp - p_.yzi * qq + p_.zzi * rr;
    const T mx = c[tx] - (qq * hz - rr * hy);
    const T my = c[ty] - (rr * hx - pp * hz);
    const T mz = c[tz] - (pp * hy - qq * hx);
    c[pdot] = (inv_[0] * mx + inv_[3] * my + inv_[4] * mz) * deg_per_rad;
    c[qdot] = (inv_[3] * mx + inv_[1] * my + inv_[5] * mz) * deg_per_rad;
    c[rdot] = (inv_[4] * mx + inv_[5] * my + inv_[2] * mz) * deg_per_rad;

    T fd, td, sd;
    detail::euler_rates(e, pp, qq, rr, fd, td, sd);
    c[rold] = fd * deg_per_rad;
    c[pitd] = td * deg_per_rad;
    c[yawd] = sd * deg_per_rad;
    detail::write_earth_velocity<rigid_body_6dof>(c, e, uu, vv, ww);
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
    c.derivative(x) = c[xd];
    c.derivative(y) = c[yd];
    c.derivative(z) = c[zd];
  }

 private:
  params p_;
  /// The inverse inertia tensor, symmetric: entries (00, 11, 22, 01, 02, 12).
  std::array<T, 6> inv_{};
};

}  // namespace easy
