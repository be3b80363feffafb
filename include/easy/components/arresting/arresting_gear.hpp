#pragma once
/// EASY AS, Water Twister arresting gear (seed Vol. II §4.6.5): a steel cable pendant across
/// the runway, a nylon tape purchase element on each side wound layer on layer on a storage
/// reel, the reel splined to a vaned rotor turning in a water-filled casing. The seed's
/// flowchart (Table 8) and its derivation (Volume I, Section VIII) are lost; this model is
/// built from first principles (the ACLS modelling brief §5, and the sources below).
///
/// Geometry (runway = earth axes: x along the runway in the landing direction, y to the right,
/// z down). The pendant lies along y at station x_p, centred at y_p, half-span d; its ends run
/// over sheaves at (x_p, y_p -+ d) to the tapes. The hook point is r_h in body axes; its runway
/// position is (x, y) + L_EB r_h (the horizontal rows; 3-2-1 Euler angles). The hook engages at
/// lateral offset e = y_hook - y_p (|e| <= d) when it reaches the pendant, and holds the cable
/// there (no sliding through the hook throat), so each side k = left (-), right (+) has
///   L_k  = |hook - sheave_k|,  L_k0 = d -+ e          cable length, now and at engagement
///   delta_k = L_k - L_k0 - s_k                          stretch of cable + free tape
/// and the two sides pay out differently off centre.
///
/// Elasticity in series: the cable (stiffness EA over its length L_k0) and the free tape
/// (unstretched length l_k = tape_lead + s_k, tension T(eps) a user table, nonlinear):
///   delta_k = T L_k0 / EA + l_k eps(T),  T = 0 while delta_k <= 0 (a tape cannot push)
/// solved exactly: the right side is piecewise linear in T between the table's points.
///
/// Reel and rotor (per side; states s_k tape paid out [ft], omega_k rotor speed [rad/s]):
///   r(s)^2 = r_full^2 - t s / pi,  r_full^2 = r_hub^2 + t L_tape / pi     spiral wrap of tape t
///   I(s) = I_rotor + 1/2 mu (L_tape - s) (r^2 + r_hub^2)                 wound tape annulus
///   ds/dt = omega r,   I domega/dt = T r - k_w omega |omega|              water brake torque
/// The tape leaves the reel at the rim speed, so it carries no thrust term (dI/ds = -mu r^2:
/// the departing tape takes its own kinetic energy 1/2 mu (omega r)^2 ds/dt with it). The
/// brake torque k_w omega^2 is that of a turbulent water brake (torque ~ rho n^2 D^5).
///
/// Hook force, earth axes: F = sum_k T_k u_k, u_k the unit vector from the hook to sheave k;
/// body axes F_b = L_EB^T F; moments about the c.g. r_h x F_b.
///
/// The cable's kink wave (KINK, RES: cable_kink_wave.hpp). At engagement the hook strikes the
/// pendant at speed V (its speed along the runway); a strain wave leaves at c0 = sqrt(EA/mu_c)
/// and the kink follows at W. Until the kink reaches side k's sheave (t - t_e < L_k0 / W) the
/// cable near the hook is straight at the kink angle theta and carries T_kink = EA eps(V); the
/// tension at the hook on that side is max(T_k, T_kink), pulling along (-sin theta, -+cos theta).
/// The excess over the quasi-static elastic pull is work done on the cable's motion, not on the
/// tapes: this is the early tension spike before the tapes load up, and it ends when the kink
/// reaches the sheave (the hook load then drops back to the tapes' elastic pull).
///
/// Energy (states): E_brake = int sum k_w |omega|^3 dt (dissipated in the water);
/// E_cable = int [kink excess power + 1/2 mu (ds/dt)^3 + ds/dt (T eps - w(eps))] dt, the energy
/// into the cable's wave motion, the kinetic energy of the paid-out tape (massless in the force
/// balance), and the strain step where unstrained tape leaves the reel (w = int T deps).
/// energy_absorbed = E_brake + E_cable + sum 1/2 I omega^2 + sum (T^2 L_k0/(2 EA) + l_k w(eps)):
/// everything taken from the vehicle, equal to its lost kinetic energy (tested).
///
/// Engagement is a discrete state latched in `update` when the hook reaches the pendant. To
/// land on that instant, declare the state event {"<instance>.hook_to_pendant", falling}; a hook
/// found more than `engagement_tolerance` past the pendant (started behind it, or a long step
/// without the event) is a parameter_error on pendant_x. A hook outside the span misses (a
/// warning). Before engagement the gear exerts no force and its states do not move (an initial
/// rotor speed may be preset: the analytic check starts the reel at the vehicle's speed).
///
/// Assumptions: the hook point moves with the c.g. velocity (the body's rotation rates are not
/// added); the hook load is horizontal (the pendant and sheaves lie in the runway plane); the
/// cable and tapes are massless in the force balance apart from the kink wave; both sides have
/// the same reel, rotor and tape; the strain wave's reflection at the sheave is not modelled;
/// the hook holds the cable where it struck (a sliding hook would equalise the two tensions);
/// the tape's damping is neglected. The tape running out is fatal.
/// Sources: the seed §4.6.5 (the system's description); the ACLS modelling brief §5 (the reel
/// law, the geometry, the analytic check); NAVEDTRA 14353A, Aviation Boatswain's Mate E, ch. 9
/// (the E-28 shore-based gear: rotary hydrodynamic absorbers, purchase tapes on reels, a
/// pendant across the runway); BAK-12 descriptions (1.25 in pendant, up to 300 ft span,
/// 140,000 lb purchase tape, 1,200 ft runout, 65,000 lb at 180 kt; tarmacview.com glossary
/// "BAK-12"); the water brake (Wikipedia, "Water brake": energy passed to the water by
/// turbulence); its omega^2 torque is the Reynolds-independent turbulent scaling, torque ~ rho
/// omega^2 D^5 for a fully wetted rotor (dimensional analysis; the modelling brief §5).
///
/// ports   in:  x, y [ft] (c.g., runway axes); xd, yd [ft/s]; rol, pit, yaw [deg] (default 0)
///         out: hook_to_pendant [ft]; fx, fy, fz [lb] (body); tx, ty, tz [ft*lb] (about the
///              c.g., body); fx_earth, fy_earth [lb]; hook_load [lb]; tension_left,
///              tension_right [lb] (cable, at the hook); tape_tension_left, tape_tension_right
///              [lb]; payout_speed_left, payout_speed_right [ft/s]; reel_radius_left,
///              reel_radius_right [ft]; rotor_torque_left, rotor_torque_right [ft*lb];
///              cable_strain [-] and kink_angle [deg] (of the kink wave, 0 before engagement);
///              energy_absorbed [ft*lb]; engaged [0/1]
///         states: payout_left, payout_right [ft]; rotor_speed_left, rotor_speed_right
///              [rad/s]; energy_brake, energy_cable [ft*lb]
/// params  see `params` (lengths ft, masses slug, stiffness lb, inertia slug*ft^2)

#include <array>
#include <cmath>
#include <cstddef>
#include <string>
#include <utility>
#include <vector>

#include "easy/components/arresting/cable_kink_wave.hpp"
#include "easy/components/transforms/frame_matrix.hpp"
#include "easy/core/component.hpp"
#include "easy/core/errors.hpp"
#include "easy/core/ports.hpp"
#include "easy/core/scalar.hpp"

namespace easy {

/// The engagement, latched in `update` (discrete state).
struct arresting_engagement {
  bool engaged = false;
  double time = 0;           ///< t_e [s]
  double offset = 0;         ///< e, hook from the span's centre [ft]
  double speed = 0;          ///< V, the hook's speed along the runway [ft/s]
  double kink_tension = 0;   ///< EA eps(V) [lb]
  double kink_sin = 0, kink_cos = 1;   ///< of the kink angle
  double kink_end[2] = {0, 0};         ///< when the kink reaches the left, right sheave [s]
  double strain = 0, angle = 0;        ///< eps [-], theta [deg]
};

template <class T = double>
class arresting_gear {
 public:
  static constexpr component_info info{"arresting_gear", "AS", "easy"};

  static constexpr input<"x", "ft"> x{};
  static constexpr input<"y", "ft"> y{};
  static constexpr input<"xd", "ft/s"> xd{};
  static constexpr input<"yd", "ft/s"> yd{};
  static constexpr input<"rol", "deg", defaults_to(0)> rol{};
  static constexpr input<"pit", "deg", defaults_to(0)> pit{};
  static constexpr input<"yaw", "deg", defaults_to(0)> yaw{};

  using geometry = feedthrough<"x", "y", "rol", "pit", "yaw">;
  static constexpr output<"hook_to_pendant", "ft", feedthrough<"x", "rol", "pit", "yaw">>
      hook_to_pendant{};
  static constexpr output<"fx", "lb", geometry> fx{};
  static constexpr output<"fy", "lb", geometry> fy{};
  static constexpr output<"fz", "lb", geometry> fz{};
  static constexpr output<"tx", "ft*lb", geometry> tx{};
  static constexpr output<"ty", "ft*lb", geometry> ty{};
  static constexpr output<"tz", "ft*lb", geometry> tz{};
  static constexpr output<"fx_earth", "lb", geometry> fx_earth{};
  static constexpr output<"fy_earth", "lb", geometry> fy_earth{};
  static constexpr output<"hook_load", "lb", geometry> hook_load{};
  static constexpr output<"tension_left", "lb", geometry> tension_left{};
  static constexpr output<"tension_right", "lb", geometry> tension_right{};
  static constexpr output<"tape_tension_left", "lb", geometry> tape_tension_left{};
  static constexpr output<"tape_tension_right", "lb", geometry> tape_tension_right{};
  static constexpr output<"payout_speed_left", "ft/s", no_feedthrough> payout_speed_left{};
  static constexpr output<"payout_speed_right", "ft/s", no_feedthrough> payout_speed_right{};
  static constexpr output<"reel_radius_left", "ft", no_feedthrough> reel_radius_left{};
  static constexpr output<"reel_radius_right", "ft", no_feedthrough> reel_radius_right{};
  static constexpr output<"rotor_torque_left", "ft*lb", no_feedthrough> rotor_torque_left{};
  static constexpr output<"rotor_torque_right", "ft*lb", no_feedthrough> rotor_torque_right{};
  static constexpr output<"cable_strain", "-", no_feedthrough> cable_strain{};
  static constexpr output<"kink_angle", "deg", no_feedthrough> kink_angle{};
  static constexpr output<"energy_absorbed", "ft*lb", geometry> energy_absorbed{};
  static constexpr output<"engaged", "0/1", no_feedthrough> engaged{};

  static constexpr state<"payout_left", "ft"> payout_left{};
  static constexpr state<"payout_right", "ft"> payout_right{};
  static constexpr state<"rotor_speed_left", "rad/s"> rotor_speed_left{};
  static constexpr state<"rotor_speed_right", "rad/s"> rotor_speed_right{};
  static constexpr state<"energy_brake", "ft*lb"> energy_brake{};
  static constexpr state<"energy_cable", "ft*lb"> energy_cable{};

  static constexpr port_list ports{
      x, y, xd, yd, rol, pit, yaw, hook_to_pendant, fx, fy, fz, tx, ty, tz, fx_earth, fy_earth,
      hook_load, tension_left, tension_right, tape_tension_left, tape_tension_right,
      payout_speed_left, payout_speed_right, reel_radius_left, reel_radius_right,
      rotor_torque_left, rotor_torque_right, cable_strain, kink_angle, energy_absorbed, engaged,
      payout_left, payout_right, rotor_speed_left, rotor_speed_right, energy_brake, energy_cable};

  /// Representative light gear for a 3,000-4,000 lb vehicle at 100 kt (docs/arresting_gear.md
  /// gives the source or the estimate behind each number).
  struct params {
    T pendant_x = 0;                ///< runway station of the pendant [ft]
    T pendant_y = 0;                ///< lateral position of the span's centre [ft]
    T half_span = 75;               ///< d, centre to sheave [ft] (>= 0; 0: a straight pull)
    T cable_stiffness = 1.9e6;      ///< EA of the pendant [lb] (5/8 in 6x19 rope)
    T cable_mass = 0.0224;          ///< pendant mass per length [slug/ft]
    T tape_lead = 40;               ///< free tape, reel to pendant end, at rest [ft]
    std::vector<double> tape_strain{0.0, 0.02, 0.05, 0.10, 0.15, 0.20};  ///< [-]
    std::vector<double> tape_tension{0.0, 1000.0, 3500.0, 9000.0, 16000.0, 25000.0};  ///< [lb]
    T tape_thickness = 0.1 / 12;    ///< t [ft] (0: a drum of constant radius hub_radius)
    T tape_length = 600;            ///< tape on each reel [ft]
    T tape_mass = 0.0062;           ///< tape mass per length [slug/ft]
    T hub_radius = 0.75;            ///< empty reel radius [ft]
    T reel_radius_max = 1.5;        ///< flange radius: the most the reel holds [ft]
    T rotor_inertia = 3;            ///< rotor, shaft and empty reel [slug*ft^2]
    T brake_coefficient = 0.8;      ///< k_w, torque = k_w omega^2 [ft*lb*s^2]
    T hook_x = -12;                 ///< hook point, body axes from the c.g. [ft]
    T hook_y = 0;                   ///< [ft]
    T hook_z = 2;                   ///< [ft]
    double engagement_tolerance = 0.5;  ///< most the hook may be past the pendant when seen [ft]
    bool cable_wave = true;         ///< the kink wave's early tension (KINK); false: elastic only
  };
  static constexpr parameter_table<20> parameter_info{
      {{"pendant_x", "ft"}, {"pendant_y", "ft"}, {"half_span", "ft"},
       {"cable_stiffness", "lb"}, {"cable_mass", "slug/ft"}, {"tape_lead", "ft"},
       {"tape_strain", "table"}, {"tape_tension", "table"}, {"tape_thickness", "ft"},
       {"tape_length", "ft"}, {"tape_mass", "slug/ft"}, {"hub_radius", "ft"},
       {"reel_radius_max", "ft"}, {"rotor_inertia", "slug*ft^2"},
       {"brake_coefficient", "ft*lb*s^2"}, {"hook_x", "ft"}, {"hook_y", "ft"}, {"hook_z", "ft"},
       {"engagement_tolerance", "ft"}, {"cable_wave", "0/1"}}};

  using engagement_state = arresting_engagement;

  explicit arresting_gear(const params& p = {}) : p_(p) {
    const auto finite = [](std::string_view n, const T& v) { require_finite(info, n, v); };
    finite("pendant_x", p.pendant_x);
    finite("pendant_y", p.pendant_y);
    finite("half_span", p.half_span);
    require(info, value_of(p.half_span) >= 0, "half_span", p.half_span,
            "the pendant's half-span must not be negative");
    positive("cable_stiffness", p.cable_stiffness, "the cable's axial stiffness EA must be positive");
    positive("cable_mass", p.cable_mass, "the cable's mass per length must be positive");
    finite("tape_lead", p.tape_lead);
    require(info, value_of(p.tape_lead) >= 0, "tape_lead", p.tape_lead,
            "the free tape length must not be negative");
    validate_tape_table(p.tape_strain, p.tape_tension);
    finite("tape_thickness", p.tape_thickness);
    require(info, value_of(p.tape_thickness) >= 0, "tape_thickness", p.tape_thickness,
            "the tape thickness must not be negative");
    positive("tape_length", p.tape_length, "the tape length on the reel must be positive");
    finite("tape_mass", p.tape_mass);
    require(info, value_of(p.tape_mass) >= 0, "tape_mass", p.tape_mass,
            "the tape's mass per length must not be negative");
    positive("hub_radius", p.hub_radius, "the reel's hub radius must be positive");
    finite("reel_radius_max", p.reel_radius_max);
    require(info, value_of(p.reel_radius_max) >= value_of(p.hub_radius), "reel_radius_max",
            p.reel_radius_max, "the reel's flange radius must not be below its hub radius");
    const double capacity = pi * (value_of(p.reel_radius_max) * value_of(p.reel_radius_max) -
                                  value_of(p.hub_radius) * value_of(p.hub_radius));
    require(info, value_of(p.tape_thickness) * value_of(p.tape_length) <= capacity * (1 + 1e-12),
            "tape_length", p.tape_length,
            "the reel holds at most pi (reel_radius_max^2 - hub_radius^2) / tape_thickness = " +
                detail::format_number(value_of(p.tape_thickness) > 0
                                          ? capacity / value_of(p.tape_thickness)
                                          : capacity) +
                " ft of tape");
    positive("rotor_inertia", p.rotor_inertia, "the rotor's moment of inertia must be positive");
    positive("brake_coefficient", p.brake_coefficient,
             "the water brake's torque coefficient k_w must be positive");
    finite("hook_x", p.hook_x);
    finite("hook_y", p.hook_y);
    finite("hook_z", p.hook_z);
    require(info, std::isfinite(p.engagement_tolerance) && p.engagement_tolerance > 0,
            "engagement_tolerance", p.engagement_tolerance,
            "the engagement tolerance must be a positive distance");
  }
  /// Rebinding to another scalar keeps the engagement.
  template <class U>
  explicit arresting_gear(const arresting_gear<U>& other)
      : arresting_gear(convert<U>(other.parameters())) {
    e_ = other.engagement();
  }
  [[nodiscard]] const params& parameters() const { return p_; }
  [[nodiscard]] const engagement_state& engagement() const { return e_; }

  /// Reel radius r(s) [ft] after paying out s [ft] of tape (the spiral-wrap law).
  [[nodiscard]] T reel_radius(const T& payout) const {
    using std::sqrt;
    const T r2 = full_radius_squared() - p_.tape_thickness * payout / pi;
    return sqrt(max(r2, T(p_.hub_radius * p_.hub_radius)));
  }
  /// Reel plus rotor moment of inertia I(s) [slug*ft^2].
  [[nodiscard]] T reel_inertia(const T& payout) const {
    const T r = reel_radius(payout);
    const T wound = max(T(p_.tape_length - payout), T(0 * payout));  // none once run out
    return p_.rotor_inertia + 0.5 * p_.tape_mass * wound * (r * r + p_.hub_radius * p_.hub_radius);
  }

  template <class Ctx>
  void outputs(Ctx& c) const {
    const solution s = solve(c);
    c[hook_to_pendant] = s.hook_to_pendant;
    c[fx] = s.f_body[0];
    c[fy] = s.f_body[1];
    c[fz] = s.f_body[2];
    c[tx] = p_.hook_y * s.f_body[2] - p_.hook_z * s.f_body[1];
    c[ty] = p_.hook_z * s.f_body[0] - p_.hook_x * s.f_body[2];
    c[tz] = p_.hook_x * s.f_body[1] - p_.hook_y * s.f_body[0];
    c[fx_earth] = s.f_earth[0];
    c[fy_earth] = s.f_earth[1];
    using std::sqrt;
    c[hook_load] = sqrt(s.f_earth[0] * s.f_earth[0] + s.f_earth[1] * s.f_earth[1]);
    c[tension_left] = s.side[0].hook_tension;
    c[tension_right] = s.side[1].hook_tension;
    c[tape_tension_left] = s.side[0].tension;
    c[tape_tension_right] = s.side[1].tension;
    c[payout_speed_left] = s.side[0].payout_rate;
    c[payout_speed_right] = s.side[1].payout_rate;
    c[reel_radius_left] = s.side[0].radius;
    c[reel_radius_right] = s.side[1].radius;
    c[rotor_torque_left] = s.side[0].torque;
    c[rotor_torque_right] = s.side[1].torque;
    c[cable_strain] = T(e_.engaged ? e_.strain : 0.0);
    c[kink_angle] = T(e_.engaged ? e_.angle : 0.0);
    T stored = c[energy_brake] + c[energy_cable];
    for (const auto& k : s.side) stored += k.reel_energy + k.elastic_energy;
    c[energy_absorbed] = stored;
    c[engaged] = T(e_.engaged ? 1.0 : 0.0);
  }

  template <class Ctx>
  void derivatives(Ctx& c) const {
    if (!e_.engaged) {
      c.derivative(payout_left) = T(0);
      c.derivative(payout_right) = T(0);
      c.derivative(rotor_speed_left) = T(0);
      c.derivative(rotor_speed_right) = T(0);
      c.derivative(energy_brake) = T(0);
      c.derivative(energy_cable) = T(0);
      return;
    }
    const solution s = solve(c);
    c.derivative(payout_left) = s.side[0].payout_rate;
    c.derivative(payout_right) = s.side[1].payout_rate;
    c.derivative(rotor_speed_left) = s.side[0].spin_up;
    c.derivative(rotor_speed_right) = s.side[1].spin_up;
    c.derivative(energy_brake) = s.side[0].brake_power + s.side[1].brake_power;
    c.derivative(energy_cable) = s.side[0].cable_power + s.side[1].cable_power;
  }

  /// Latches the engagement when the hook reaches the pendant; after it, stops the run when a
  /// tape has run out (checked on accepted steps, not on an integrator's trial stages).
  template <class Ctx>
  bool update(Ctx& c) {
    if (e_.engaged) {
      for (const double payout : {value_of(c[payout_left]), value_of(c[payout_right])}) {
        if (payout > value_of(p_.tape_length))
          throw fatal_error(std::string(info.name) + " \"" + std::string(c.instance()) +
                            "\": the tape has run out (" + detail::format_number(payout) +
                            " ft paid out of " + detail::format_number(value_of(p_.tape_length)) +
                            " ft): the vehicle overruns the gear");
      }
      return false;
    }
    const auto hook = hook_position(c);
    const double past = value_of(p_.pendant_x) - value_of(hook[0]);  // hook_to_pendant
    if (past > 0) return false;
    const double offset = value_of(hook[1]) - value_of(p_.pendant_y);
    const double d = value_of(p_.half_span);
    if (std::abs(offset) > d) {
      c.warn("miss", [&] {
        return std::string("AS: the hook passes the pendant ") + detail::format_number(offset) +
               " ft from the span's centre, outside the half-span " + detail::format_number(d) +
               " ft: no engagement";
      });
      return false;
    }
    if (-past > p_.engagement_tolerance)
      throw parameter_error(
          info.label(), std::string(c.instance()), "pendant_x", detail::format_value(p_.pendant_x),
          "the hook must reach the pendant from ahead of it, but it is first seen " +
              detail::format_number(-past) + " ft past it (more than engagement_tolerance = " +
              detail::format_number(p_.engagement_tolerance) +
              " ft): start the run with the hook ahead of the pendant and declare the state "
              "event {\"" + std::string(c.instance()) + ".hook_to_pendant\", falling}");
    e_.engaged = true;
    e_.time = c.time();
    e_.offset = offset;
    e_.speed = std::max(0.0, value_of(c[xd]));
    if (p_.cable_wave && e_.speed > 0) {
      const auto w = cable_kink_wave(e_.speed, value_of(p_.cable_stiffness), value_of(p_.cable_mass));
      e_.kink_tension = w.tension;
      e_.strain = w.strain;
      e_.angle = w.kink_angle;
      e_.kink_sin = std::sin(w.kink_angle * rad_per_deg);
      e_.kink_cos = std::cos(w.kink_angle * rad_per_deg);
      e_.kink_end[0] = e_.time + (d + offset) / w.kink_speed;
      e_.kink_end[1] = e_.time + (d - offset) / w.kink_speed;
    }
    return true;
  }

 private:
  struct side_solution {
    T payout, radius, payout_rate, torque, spin_up, tension, hook_tension;
    T brake_power, cable_power, reel_energy, elastic_energy;
  };
  struct solution {
    T hook_to_pendant;
    std::array<T, 3> f_body;
    std::array<T, 2> f_earth;
    std::array<side_solution, 2> side;
  };
  /// The free tape's tension for stretch delta of cable (compliance cc) and tape (length lt).
  struct tape_state {
    T tension, strain, energy_density;  // [lb], [-], w(eps) [lb]
  };

  void positive(std::string_view name, const T& v, std::string_view rule) const {
    require_finite(info, name, v);
    require(info, value_of(v) > 0, name, v, rule);
  }
  static void validate_tape_table(const std::vector<double>& e, const std::vector<double>& f) {
    require(info, e.size() >= 2, "tape_strain", e.size(),
            "the tape table needs at least two points");
    require(info, f.size() == e.size(), "tape_tension", f.size(),
            "the tape table needs one tension per strain (" + std::to_string(e.size()) + ")");
    require(info, e[0] == 0 && f[0] == 0, "tape_tension", f[0],
            "the tape table must start at zero strain and zero tension");
    for (std::size_t i = 1; i < e.size(); ++i) {
      require(info, std::isfinite(e[i]) && e[i] > e[i - 1], "tape_strain", e[i],
              "the tape strains must be finite and strictly increasing (point " +
                  std::to_string(i) + ")");
      require(info, std::isfinite(f[i]) && f[i] > f[i - 1], "tape_tension", f[i],
              "the tape tension must be finite and strictly increasing with strain (a positive "
              "stiffness; point " + std::to_string(i) + ")");
    }
  }
  template <class U>
  static params convert(const typename arresting_gear<U>::params& o) {
    const auto v = [](const U& u) { return T(value_of(u)); };
    return {v(o.pendant_x),       v(o.pendant_y),        v(o.half_span),
            v(o.cable_stiffness), v(o.cable_mass),       v(o.tape_lead),
            o.tape_strain,        o.tape_tension,        v(o.tape_thickness),
            v(o.tape_length),     v(o.tape_mass),        v(o.hub_radius),
            v(o.reel_radius_max), v(o.rotor_inertia),    v(o.brake_coefficient),
            v(o.hook_x),          v(o.hook_y),           v(o.hook_z),
            o.engagement_tolerance, o.cable_wave};
  }

  [[nodiscard]] T full_radius_squared() const {
    return p_.hub_radius * p_.hub_radius + p_.tape_thickness * p_.tape_length / pi;
  }

  template <class Ctx>
  std::array<T, 2> hook_position(Ctx& c) const {
    const auto m = body_to_earth_matrix(T(c[rol] * rad_per_deg), T(c[pit] * rad_per_deg),
                                        T(c[yaw] * rad_per_deg));
    const auto r = multiply(m, p_.hook_x, p_.hook_y, p_.hook_z);
    return {T(c[x] + r[0]), T(c[y] + r[1])};
  }

  /// delta = T cc + lt eps(T), piecewise linear in T: the segment by value, then exact.
  [[nodiscard]] tape_state tape(const T& delta, const T& cc, const T& lt) const {
    const auto& e = p_.tape_strain;
    const auto& f = p_.tape_tension;
    if (value_of(delta) <= 0) return {T(0 * delta), T(0 * delta), T(0 * delta)};
    T d0 = T(0 * delta), w0 = T(0 * delta);
    for (std::size_t i = 0; i + 1 < e.size(); ++i) {
      const T d1 = f[i + 1] * cc + lt * e[i + 1];
      if (value_of(delta) <= value_of(d1) || i + 2 == e.size()) {
        const T frac = (delta - d0) / (d1 - d0);
        const T tension = f[i] + frac * (f[i + 1] - f[i]);
        const T strain = e[i] + frac * (e[i + 1] - e[i]);
        return {tension, strain, T(w0 + 0.5 * (f[i] + tension) * (strain - e[i]))};
      }
      w0 += 0.5 * (f[i] + f[i + 1]) * (e[i + 1] - e[i]);
      d0 = d1;
    }
    return {T(0 * delta), T(0 * delta), T(0 * delta)};  // not reached: the table has >= 2 points
  }

  template <class Ctx>
  solution solve(Ctx& c) const {
    using std::abs;
    using std::sqrt;
    solution s{};
    const auto hook = hook_position(c);
    s.hook_to_pendant = p_.pendant_x - hook[0];
    const T vx = c[xd], vy = c[yd];
    T fxe = T(0 * vx), fye = T(0 * vx);
    const T speeds[2] = {c[rotor_speed_left], c[rotor_speed_right]};
    const T payouts[2] = {c[payout_left], c[payout_right]};
    for (int k = 0; k < 2; ++k) {
      const double sign = k == 0 ? -1.0 : 1.0;  // left sheave at y_p - d, right at y_p + d
      side_solution& out = s.side[static_cast<std::size_t>(k)];
      const T& omega = speeds[k];
      out.payout = payouts[k];
      out.radius = reel_radius(out.payout);
      const T inertia = reel_inertia(out.payout);
      out.torque = p_.brake_coefficient * omega * abs(omega);
      out.reel_energy = 0.5 * inertia * omega * omega;
      out.tension = out.hook_tension = T(0 * vx);
      out.payout_rate = out.spin_up = out.brake_power = out.cable_power = T(0 * vx);
      out.elastic_energy = T(0 * vx);
      if (!e_.engaged) continue;
      const T dx = hook[0] - p_.pendant_x;
      const T dy = hook[1] - (p_.pendant_y + sign * p_.half_span);
      const T length = sqrt(dx * dx + dy * dy + 1e-12);  // 1e-6 ft: no 0/0 on a straight pull
      const T length0 = p_.half_span - sign * e_.offset;
      const T cc = length0 / p_.cable_stiffness;
      const T lt = p_.tape_lead + out.payout;
      const tape_state ts = tape(T(length - length0 - out.payout), cc, lt);
      out.tension = out.hook_tension = ts.tension;
      // The quasi-static pull toward the sheave, and the kink wave's while it lasts.
      const T ux = -dx / length, uy = -dy / length;
      T fx_k = ts.tension * ux, fy_k = ts.tension * uy;
      const bool kink = p_.cable_wave && c.time() < e_.kink_end[k] &&
                        e_.kink_tension > value_of(ts.tension);
      if (kink) {
        out.hook_tension = T(e_.kink_tension + 0 * vx);
        fx_k = T(-e_.kink_tension * e_.kink_sin + 0 * vx);
        fy_k = T(sign * e_.kink_tension * e_.kink_cos + 0 * vx);
        // Work done on the cable's wave motion: the kink pull's excess over the elastic one.
        out.cable_power -= (fx_k - ts.tension * ux) * vx + (fy_k - ts.tension * uy) * vy;
      }
      fxe += fx_k;
      fye += fy_k;
      out.payout_rate = omega * out.radius;
      out.spin_up = (ts.tension * out.radius - out.torque) / inertia;
      out.brake_power = out.torque * omega;
      out.cable_power += 0.5 * p_.tape_mass * out.payout_rate * out.payout_rate * out.payout_rate +
                         out.payout_rate * (ts.tension * ts.strain - ts.energy_density);
      out.elastic_energy = 0.5 * ts.tension * ts.tension * cc + lt * ts.energy_density;
    }
    s.f_earth = {fxe, fye};
    const auto m = body_to_earth_matrix(T(c[rol] * rad_per_deg), T(c[pit] * rad_per_deg),
                                        T(c[yaw] * rad_per_deg));
    s.f_body = multiply(transpose(m), fxe, fye, T(0 * vx));
    return s;
  }

  params p_;
  engagement_state e_{};
};

}  // namespace easy
