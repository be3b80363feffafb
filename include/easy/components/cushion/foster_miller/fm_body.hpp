#pragma once
/// EASY FM, the Foster-Miller mode's heave-pitch-roll body (seed Vol. II §4.6.3: "the model
/// includes the ACLS vehicle body dynamics using two orthogonal coordinate frames of reference;
/// an inertial frame fixed in space and a vehicle frame fixed to the vehicle"; the FMA program is
/// NASA CR-2917's heave-pitch-roll analysis). Our derivation (the FMA report is not available):
/// a rigid vehicle whose c.g. moves only vertically and which does not yaw (a drop rig, or a
/// hovering vehicle whose horizontal motion is held), three degrees of freedom.
///
/// Frames and angles (as FM's ROTATE, fm_ground.hpp): inertial x along the runway, y right, z
/// down; vehicle x forward, y right, z down, origin at the c.g.; vehicle to inertial
/// R = R_y(θ)·R_x(φ), i.e. the aircraft 3-2-1 Euler angles with the yaw ψ held at 0: pitch θ,
/// roll φ (right wing down positive). Exact kinematics, not small-angle: with ψ ≡ 0 the body
/// rates are (Etkin & Reid, "Dynamics of Flight", 3rd ed., 1996, eq. 4.4,4 with ψ' = 0)
///
///   ω = (p, q, r) = (φ', θ' cφ, −θ' sφ)
///
/// Generalized coordinates z (c.g. depth below the datum), θ, φ; principal axes along the body
/// axes (Ixz neglected: a laterally symmetric vehicle, and the ACLS's moments are small);
/// kinetic energy T = ½ m z'² + ½ Ixx φ'² + ½ J(φ) θ'², J = Iyy c²φ + Izz s²φ. The horizontal
/// and yaw constraints are ideal (no work), so Lagrange's equations with the generalized forces
/// of the body-axis loads F, M about the c.g. (Q = F·∂v/∂q' + M·∂ω/∂q') are exact:
///
///   m z''  = F_down + m g,   F_down = −sθ fx + cθ sφ fy + cθ cφ fz         eq. B1
///   J θ''  = my cφ − mz sφ − J'(φ) φ' θ'                                   eq. B2
///   Ixx φ'' = mx + ½ J'(φ) θ'²,   J'(φ) = 2 (Izz − Iyy) sφ cφ              eq. B3
///
/// J > 0 for every φ: no gimbal singularity. Izz enters only through the gyroscopic terms, of
/// second order in the rates and zero in a linearization about rest; with Izz = Iyy eqs. B2-B3
/// are the small-angle equations Iyy θ'' = my cφ − mz sφ, Ixx φ'' = mx. The energy
/// T − m g z + (the trunk's energy) is conserved by a conservative trunk (the test checks it).
///
/// ports   in:  fx, fy, fz [lb] applied force, body axes (FM's fx, fy, fz); mx, my, mz [ft·lb]
///              applied moment about the c.g., body axes (FM's mx, my, mz); g [ft/s²]
///         state: z [ft] c.g. depth below the datum (earth, down); zd [ft/s] its rate (sink);
///              pit [deg] θ; pitd [deg/s] θ'; rol [deg] φ; rold [deg/s] φ'
///         out: h [ft] = −z, c.g. height over the datum; f_down [lb] F_down of eq. B1;
///              zdd [ft/s²]; pitdd, roldd [deg/s²]; p, q, r [deg/s] body rates (ω above)
/// params  mass [slug]; ixx, iyy, izz [slug·ft²] principal moments of inertia (positive, each
///         at most the sum of the other two)

#include <cmath>
#include <utility>

#include "easy/components/aircraft/detail/rigid_body_math.hpp"
#include "easy/core/component.hpp"
#include "easy/core/errors.hpp"
#include "easy/core/ports.hpp"
#include "easy/core/scalar.hpp"

namespace easy::foster_miller {

template <class T = double>
class heave_pitch_roll_body {
 public:
  static constexpr component_info info{"heave_pitch_roll_body", "FM", "easy::foster_miller"};

  static constexpr input<"fx", "lb"> fx{};
  static constexpr input<"fy", "lb"> fy{};
  static constexpr input<"fz", "lb"> fz{};
  static constexpr input<"mx", "ft*lb"> mx{};
  static constexpr input<"my", "ft*lb"> my{};
  static constexpr input<"mz", "ft*lb"> mz{};
  static constexpr input<"g", "ft/s^2", defaults_to(easy::detail::standard_gravity_ft_s2)> g{};

  static constexpr state<"z", "ft"> z{};
  static constexpr state<"zd", "ft/s"> zd{};
  static constexpr state<"pit", "deg"> pit{};
  static constexpr state<"pitd", "deg/s"> pitd{};
  static constexpr state<"rol", "deg"> rol{};
  static constexpr state<"rold", "deg/s"> rold{};

  static constexpr output<"h", "ft", no_feedthrough> h{};
  static constexpr output<"f_down", "lb", feedthrough<"fx", "fy", "fz">> f_down{};
  static constexpr output<"zdd", "ft/s^2", feedthrough<"fx", "fy", "fz", "g">> zdd{};
  static constexpr output<"pitdd", "deg/s^2", feedthrough<"my", "mz">> pitdd{};
  static constexpr output<"roldd", "deg/s^2", feedthrough<"mx">> roldd{};
  static constexpr output<"p", "deg/s", no_feedthrough> p{};
  static constexpr output<"q", "deg/s", no_feedthrough> q{};
  static constexpr output<"r", "deg/s", no_feedthrough> r{};

  static constexpr port_list ports{fx, fy, fz, mx,    my,    mz,     g,     z, zd, pit, pitd, rol,
                                   rold, h, f_down, zdd, pitdd, roldd, p, q, r};

  struct params {
    T mass = 1;  ///< m, vehicle mass [slug]
    T ixx = 1;   ///< Ixx, roll moment of inertia about the c.g. [slug·ft²]
    T iyy = 1;   ///< Iyy, pitch moment of inertia [slug·ft²]
    T izz = 1;   ///< Izz, yaw moment of inertia [slug·ft²] (gyroscopic terms only)
  };
  static constexpr parameter_table<4> parameter_info{
      {{"mass", "slug"}, {"ixx", "slug*ft^2"}, {"iyy", "slug*ft^2"}, {"izz", "slug*ft^2"}}};

  explicit heave_pitch_roll_body(const params& pr = {}) : p_(pr) {
    require_finite(info, "mass", pr.mass);
    require(info, value_of(pr.mass) > 0, "mass", pr.mass, "the vehicle mass must be positive (slug)");
    easy::detail::require_moment_of_inertia(info, "ixx", pr.ixx);
    easy::detail::require_moment_of_inertia(info, "iyy", pr.iyy);
    easy::detail::require_moment_of_inertia(info, "izz", pr.izz);
    const double a = value_of(pr.ixx), b = value_of(pr.iyy), cc = value_of(pr.izz);
    const std::pair<const char*, T> each[] = {{"ixx", pr.ixx}, {"iyy", pr.iyy}, {"izz", pr.izz}};
    const double rest[] = {b + cc, a + cc, a + b};
    for (int k = 0; k < 3; ++k)
      require(info, value_of(each[k].second) <= rest[k] * (1 + 1e-12), each[k].first, each[k].second,
              "a principal moment of inertia must not exceed the sum of the other two (a rigid body)");
  }
  [[nodiscard]] const params& parameters() const { return p_; }

  template <class Ctx>
  void outputs(Ctx& c) const {
    using std::cos;
    using std::sin;
    const T th = c[pit] * rad_per_deg, ph = c[rol] * rad_per_deg;
    const T st = sin(th), ct = cos(th), sp = sin(ph), cp = cos(ph);
    const T thd = c[pitd] * rad_per_deg, phd = c[rold] * rad_per_deg;
    c[h] = -c[z];
    const T fd = -st * c[fx] + ct * sp * c[fy] + ct * cp * c[fz];  // eq. B1
    c[f_down] = fd;
    c[zdd] = fd / p_.mass + c[g];
    const T j = p_.iyy * cp * cp + p_.izz * sp * sp;
    const T dj = 2 * (p_.izz - p_.iyy) * sp * cp;
    c[pitdd] = (c[my] * cp - c[mz] * sp - dj * phd * thd) / j * deg_per_rad;  // eq. B2
    c[roldd] = (c[mx] + 0.5 * dj * thd * thd) / p_.ixx * deg_per_rad;         // eq. B3
    c[p] = c[rold];
    c[q] = c[pitd] * cp;
    c[r] = -c[pitd] * sp;
  }

  template <class Ctx>
  void derivatives(Ctx& c) const {
    c.derivative(z) = c[zd];
    c.derivative(zd) = c[zdd];
    c.derivative(pit) = c[pitd];
    c.derivative(pitd) = c[pitdd];
    c.derivative(rol) = c[rold];
    c.derivative(rold) = c[roldd];
  }

 private:
  params p_;
};

}  // namespace easy::foster_miller
