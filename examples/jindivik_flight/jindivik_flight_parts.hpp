#pragma once
// The example's two halves, each in a translation unit of its own (build time: one model and
// its analyses per unit, compiled in parallel; docs/build_time.md):
//   jindivik_airframe.cpp  the bare airframe: level and descent trims, linear modes;
//   jindivik_flight.cpp    the closed loop (its trim, the run, the CSV and the plot) and main.
#include <nlohmann/json.hpp>

#include "jindivik_point.hpp"

namespace jindivik {

/// The airframe's trims, level and in the 3 deg descent, at the data file's flight condition.
struct airframe_trims {
  flight_point level, descent;
};

/// Sections 1 and 2 of the example: trims the bare airframe level at airspeed vt [ft/s],
/// altitude h0 [ft] and flight-path angle gamma0 [deg], and in a 3 deg descent; prints them and
/// the named linear modes at the level trim.
airframe_trims analyse_airframe(const nlohmann::json& data, double vt, double h0, double gamma0);

/// Section 3: the closed loop trimmed at the level point, then the 3 deg descent commanded at
/// t = 10 s through turbulence and shear; prints its extremes and writes jindivik_flight.csv
/// and jindivik_flight.png.
void fly_closed_loop(const nlohmann::json& data, const airframe_trims& trims, double h0);

}  // namespace jindivik
