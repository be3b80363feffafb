#pragma once
// A trimmed point of the Jindivik airframe (jindivik_setup.hpp's trim_airframe), on its own so
// that code passing it between translation units need not include the model.

namespace jindivik {

/// Body velocities u, w [ft/s], pitch attitude PIT [deg], power lever PLA [deg], elevator [deg].
struct flight_point {
  double u = 0, w = 0, pit = 0, pla = 0, de = 0;
};

}  // namespace jindivik
