#pragma once
/// EASY PT, pitch control thruster (seed Vol. II §4.4.4): "provides longitudinal dynamic stability to an ACLS equipped vehicle".
/// Design common to YC, PT and RT: see detail/control_thruster.hpp. Mode 0 uses the pitch
/// attitude angle PIT (deg) less the reference; mode 1 an input control signal.
///
///   f = table(x) [· F_engine]     (normal force, along body z (+ down))
///   TY = -ARM·f  (r × F for F = (0, 0, f) at (ARM, 0, 0); ARM is the thruster's x station
///                from the c.g., + forward: a downward force ahead of the c.g. pitches nose down)
/// A pair of opposed thrusters is two instances.
///
/// ports   in:  angle [deg] (PIT; default 0); signal [any] (default 0); engine_thrust [lb]
///              (default 0)
///         out: fz [lb] (normal force, along body z (+ down)); ty [ft·lb] (pitching moment)
/// params  mode [code] (0 angle, 1 signal); reference [deg or signal]; table (table1d: x ->
///         lb, or fraction of engine thrust) [table]; proportional [code]; arm [ft]
///         (x station of the thruster from the c.g., + forward)

#include "easy/components/propulsion/detail/control_thruster.hpp"
#include "easy/core/component.hpp"
#include "easy/core/ports.hpp"

namespace easy {

template <class T = double>
class pitch_thruster {
 public:
  static constexpr component_info info{"pitch_thruster", "PT", "easy"};

  static constexpr input<"angle", "deg", defaults_to(0)> angle{};
  static constexpr input<"signal", "any", defaults_to(0)> signal{};
  static constexpr input<"engine_thrust", "lb", defaults_to(0)> engine_thrust{};
  static constexpr output<"fz", "lb"> fz{};
  static constexpr output<"ty", "ft*lb"> ty{};
  static constexpr port_list ports{angle, signal, engine_thrust, fz, ty};

  using params = detail::thruster_params<T>;
  static constexpr auto parameter_info = detail::thruster_parameter_info;

  explicit pitch_thruster(const params& p = {}) : p_(p) { detail::check_thruster(info, p); }
  [[nodiscard]] const params& parameters() const { return p_; }

  template <class Ctx>
  void outputs(Ctx& c) const {
    const T f = detail::thruster_force<pitch_thruster>(c, p_);
    c[fz] = f;
    c[ty] = -p_.arm * f;
  }

 private:
  params p_;
};

}  // namespace easy
