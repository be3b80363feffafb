#pragma once
/// EASY RT, roll control thruster (seed Vol. II §4.4.5): "provides roll stability".
/// Design common to YC, PT and RT: see detail/control_thruster.hpp. Mode 0 uses the roll
/// attitude angle ROL (deg) less the reference; mode 1 an input control signal.
///
///   f = table(x) [· F_engine]     (normal force, along body z (+ down))
///   TX = ARM·f   (r × F for F = (0, 0, f) at (0, ARM, 0); ARM is the thruster's y station
///                from the c.g., + right: a downward force on the right wing rolls it down)
/// A pair of opposed thrusters is two instances.
///
/// ports   in:  angle [deg] (ROL; default 0); signal [any] (default 0); engine_thrust [lb]
///              (default 0)
///         out: fz [lb] (normal force, along body z (+ down)); tx [ft·lb] (rolling moment)
/// params  mode [code] (0 angle, 1 signal); reference [deg or signal]; table (table1d: x ->
///         lb, or fraction of engine thrust) [table]; proportional [code]; arm [ft]
///         (y station of the thruster from the c.g., + right)

#include "easy/components/propulsion/detail/control_thruster.hpp"
#include "easy/core/component.hpp"
#include "easy/core/ports.hpp"

namespace easy {

template <class T = double>
class roll_thruster {
 public:
  static constexpr component_info info{"roll_thruster", "RT", "easy"};

  static constexpr input<"angle", "deg", defaults_to(0)> angle{};
  static constexpr input<"signal", "any", defaults_to(0)> signal{};
  static constexpr input<"engine_thrust", "lb", defaults_to(0)> engine_thrust{};
  static constexpr output<"fz", "lb"> fz{};
  static constexpr output<"tx", "ft*lb"> tx{};
  static constexpr port_list ports{angle, signal, engine_thrust, fz, tx};

  using params = detail::thruster_params<T>;
  static constexpr auto parameter_info = detail::thruster_parameter_info;

  explicit roll_thruster(const params& p = {}) : p_(p) { detail::check_thruster(info, p); }
  [[nodiscard]] const params& parameters() const { return p_; }

  template <class Ctx>
  void outputs(Ctx& c) const {
    const T f = detail::thruster_force<roll_thruster>(c, p_);
    c[fz] = f;
    c[tx] = p_.arm * f;
  }

 private:
  params p_;
};

}  // namespace easy
