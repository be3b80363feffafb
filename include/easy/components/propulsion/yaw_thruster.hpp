#pragma once
/// EASY YC, yaw control thruster (seed Vol. II §4.4.3): "to simulate the effect of an auxiliary yaw thruster used to augment lateral dynamic
/// stability of an ACLS equipped aircraft".
/// Design common to YC, PT and RT: see detail/control_thruster.hpp. Mode 0 uses the yaw
/// attitude angle YAW (deg) less the reference; mode 1 an input control signal.
///
///   f = table(x) [· F_engine]     (side force, along body y)
///   TZ = ARM·f   (r × F for F = (0, f, 0) at (ARM, 0, 0); ARM is the thruster's x station
///                from the c.g., + forward: a side force ahead of the c.g. yaws the nose toward it)
/// A pair of opposed thrusters is two instances.
///
/// ports   in:  angle [deg] (YAW; default 0); signal [any] (default 0); engine_thrust [lb]
///              (default 0)
///         out: fy [lb] (side force, along body y); tz [ft·lb] (yawing moment)
/// params  mode [code] (0 angle, 1 signal); reference [deg or signal]; table (table1d: x ->
///         lb, or fraction of engine thrust) [table]; proportional [code]; arm [ft]
///         (x station of the thruster from the c.g., + forward)

#include "easy/components/propulsion/detail/control_thruster.hpp"
#include "easy/core/component.hpp"
#include "easy/core/ports.hpp"

namespace easy {

template <class T = double>
class yaw_thruster {
 public:
  static constexpr component_info info{"yaw_thruster", "YC", "easy"};

  static constexpr input<"angle", "deg", defaults_to(0)> angle{};
  static constexpr input<"signal", "any", defaults_to(0)> signal{};
  static constexpr input<"engine_thrust", "lb", defaults_to(0)> engine_thrust{};
  static constexpr output<"fy", "lb"> fy{};
  static constexpr output<"tz", "ft*lb"> tz{};
  static constexpr port_list ports{angle, signal, engine_thrust, fy, tz};

  using params = detail::thruster_params<T>;
  static constexpr auto parameter_info = detail::thruster_parameter_info;

  explicit yaw_thruster(const params& p = {}) : p_(p) { detail::check_thruster(info, p); }
  [[nodiscard]] const params& parameters() const { return p_; }

  template <class Ctx>
  void outputs(Ctx& c) const {
    const T f = detail::thruster_force<yaw_thruster>(c, p_);
    c[fy] = f;
    c[tz] = p_.arm * f;
  }

 private:
  params p_;
};

}  // namespace easy
