#pragma once
// A small air-bag drop model for the AB tests: the 2-DOF body TT on the air bags AB, the body's
// specific force fz/m through a gain. Two bags of three elements, 6 ft long, 3 ft apart.
#include "easy/components/aircraft/rigid_body_2dof.hpp"
#include "easy/components/blocks/multiply_add.hpp"
#include "easy/components/cushion/air_bags.hpp"
#include "easy/core/model.hpp"
#include "easy/core/system.hpp"

namespace air_bag_test {

using drop_model = easy::model<
    easy::instance<"rb", easy::rigid_body_2dof>, easy::instance<"ab", easy::air_bags>,
    easy::instance<"accel", easy::multiply_add>, easy::connect<"rb.h", "ab.h">,
    easy::connect<"rb.zd", "ab.zd">, easy::connect<"rb.pit", "ab.pit">,
    easy::connect<"rb.pitd", "ab.pitd">, easy::connect<"ab.fz", "accel.fin">,
    easy::connect<"accel.fo", "rb.wdot">, easy::connect<"ab.my", "rb.ty">>;
using drop_system = easy::system<drop_model>;

inline constexpr double mass = 20.0;  // slug (644 lb)
inline constexpr double weight = mass * easy::detail::standard_gravity_ft_s2;

/// Symmetric bags (l = 2 ft, attachments 1 ft apart: free height 0.696 ft) hung 1 ft below the
/// c.g., three 2 ft elements each; `holes`: open area per ft of a band across the bottom.
inline easy::air_bags<>::params bag_params(double holes = 0.0, double friction = 0.3) {
  easy::air_bags<>::params p;
  p.ic = {{.section = {.length = 2.0, .outer_y = 0.5, .outer_z = 0, .inner_y = -0.5, .inner_z = 0,
                       .name = "bag"},
           .depth_points = 12, .max_compression = 0.5, .friction_points = 9, .max_friction = 0.5}};
  for (int k = 0; k < 2; ++k) {
    auto& b = p.bags[static_cast<std::size_t>(k)];
    b.name = k == 0 ? "left" : "right";
    b.outboard = k == 0 ? -1 : 1;
    b.elements.clear();
    for (double x : {-2.0, 0.0, 2.0}) b.elements.push_back({.x = x, .y = b.outboard * 1.5, .attach_z = 1.0, .width = 2.0});
    b.extra_volume = 0.5;
    if (holes > 0) b.holes = {{.s_begin = 0.8, .s_end = 1.2, .open_area = holes, .footprint_factor = 0.2, .name = "vents"}};
  }
  p.friction = friction;
  p.monitor = {1, 4};
  return p;
}

inline void configure(drop_system& sys, const easy::air_bags<>::params& p) {
  sys.set_params<"rb">({.yyi = 100});
  sys.set_params<"ab">(p);
  sys.set_params<"accel">({.c1 = 1 / mass, .c2 = 0});
}

}  // namespace air_bag_test
