#pragma once
/// EASY TG, engine thrust to body-axis forces and moments (seed Vol. II §3.5.19: "transform
/// engine thrust into body axis forces and moments (torques) by using user provided direction
/// cosines and moment arms"). With the thrust line's direction cosines (l, m, n) in body axes
/// and the thrust point r = (x, y, z) measured from the centre of gravity in body axes,
///
///   F = THRUST · (l, m, n)
///   M = r × F = (y·Fz − z·Fy,  z·Fx − x·Fz,  x·Fy − y·Fx)
///
/// (rigid-body statics: the moment of a force about the CG is r × F; e.g. Meriam & Kraige,
/// Engineering Mechanics: Statics, ch. 2). Body axes x forward, y right, z down; moments
/// positive right-handed about the axes (roll, pitch, yaw).
/// Assumptions (the listing is lost): the "moment arms" are the three coordinates of the
/// thrust point, and one TG serves one engine (sum several with S2/S3). The direction cosines
/// must form a unit vector to within 1e-3 in l² + m² + n² (allowing cosines rounded to three or
/// four figures); they are used as given, not renormalised.
///
/// ports   in: thrust [lb]    out: fx, fy, fz [lb]; mx, my, mz [ft*lb]
/// params  l, m, n [1] (direction cosines of the thrust line); x, y, z [ft] (thrust point
///         from the CG)

#include <cmath>

#include "easy/core/component.hpp"
#include "easy/core/errors.hpp"
#include "easy/core/ports.hpp"
#include "easy/core/scalar.hpp"

namespace easy {

template <class T = double>
class thrust_to_body {
 public:
  static constexpr component_info info{"thrust_to_body", "TG", "easy"};

  static constexpr input<"thrust", "lb"> thrust{};
  static constexpr output<"fx", "lb"> fx{};
  static constexpr output<"fy", "lb"> fy{};
  static constexpr output<"fz", "lb"> fz{};
  static constexpr output<"mx", "ft*lb"> mx{};
  static constexpr output<"my", "ft*lb"> my{};
  static constexpr output<"mz", "ft*lb"> mz{};
  static constexpr port_list ports{thrust, fx, fy, fz, mx, my, mz};

  struct params {
    T l = 1;  ///< direction cosine of the thrust line with body x [1]
    T m = 0;  ///< direction cosine with body y [1]
    T n = 0;  ///< direction cosine with body z [1]
    T x = 0;  ///< thrust point forward of the CG [ft]
    T y = 0;  ///< thrust point right of the CG [ft]
    T z = 0;  ///< thrust point below the CG [ft]
  };
  static constexpr parameter_table<6> parameter_info{
      {{"l", "1"}, {"m", "1"}, {"n", "1"}, {"x", "ft"}, {"y", "ft"}, {"z", "ft"}}};

  explicit thrust_to_body(const params& p = {}) : p_(p) {
    require_finite(info, "l", p.l);
    require_finite(info, "m", p.m);
    require_finite(info, "n", p.n);
    require_finite(info, "x", p.x);
    require_finite(info, "y", p.y);
    require_finite(info, "z", p.z);
    const double norm2 = value_of(p.l * p.l + p.m * p.m + p.n * p.n);
    require(info, std::abs(norm2 - 1) <= 1e-3, "l, m, n", norm2,
            "the direction cosines must form a unit vector: l² + m² + n² (the value given) must "
            "be 1 to within 1e-3");
  }
  [[nodiscard]] const params& parameters() const { return p_; }

  template <class Ctx>
  void outputs(Ctx& c) const {
    const T f_x = c[thrust] * p_.l, f_y = c[thrust] * p_.m, f_z = c[thrust] * p_.n;
    c[fx] = f_x;
    c[fy] = f_y;
    c[fz] = f_z;
    c[mx] = p_.y * f_z - p_.z * f_y;  // M = r × F
    c[my] = p_.z * f_x - p_.x * f_z;
    c[mz] = p_.x * f_y - p_.y * f_x;
  }

 private:
  params p_;
};

}  // namespace easy
