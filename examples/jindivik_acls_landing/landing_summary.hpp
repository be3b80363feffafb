#pragma once
// The landing's summary from a run's recording (the example, its tests, the dispersion), its
// outcome and exit code, and its text. Independent of the model: a summary is computed from a
// time history and the run's events, so that its rules are tested on synthetic histories.
//
// Outcome (the example's exit code, docs/landing.md "Command line and exit codes"):
//   0 landed    touchdown, stop on the runway, every limit kept
//   2 limits    landed and stopped, with a limit exceeded (listed in `exceedances`)
//   3 no landing  a reason in `failures`: the run failed (a non-finite value, no progress, the
//               model left its range), no touchdown, no stop within t_max, an upset (a lift-off
//               again of more than liftoff_height after touchdown), a stop in the air
//   1 bad input (the program's: an option or a data file refused before the run)
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <string>
#include <vector>

#include "easy/analysis/simulate.hpp"
#include "easy/analysis/time_history.hpp"
#include "easy/components/aircraft/detail/rigid_body_math.hpp"
#include "easy/core/errors.hpp"

namespace landing {

/// Limits the summary checks (jindivik_acls.json "limits").
struct landing_limits {
  double trunk_pressure = 0;  ///< psfg
  double load_factor = 0;     ///< g
  double pitch_min = 0, pitch_max = 0, roll = 0;  ///< deg
};

/// A c.g. height this far above its touchdown height after touchdown is a lift-off again (an
/// upset: the aircraft bounced off the cushion), and a stop this far above it a stop in the air
/// [ft]. The cushion's heave after a firm touchdown is about a foot (docs/landing.md); 5 ft is
/// clear of it and below any real bounce.
inline constexpr double liftoff_height = 5;

/// What a landing engineer reads first. NAN: did not happen (no touchdown, arrestment off).
struct landing_summary {
  double t_flare = NAN, t_touchdown = NAN, t_stop = NAN;  ///< s
  double t_end = NAN;                                      ///< last recorded time [s]
  double touchdown_airspeed = NAN, touchdown_ground_speed = NAN;  ///< ft/s
  double touchdown_sink_rate = NAN;                         ///< ft/s, down positive
  double touchdown_pitch = NAN, touchdown_roll = NAN;       ///< deg
  double touchdown_height = NAN;             ///< c.g. height at touchdown [ft]
  double max_height_after_touchdown = NAN;   ///< highest c.g. height after touchdown [ft]
  double peak_load_factor = NAN;                            ///< g, -(specific force z)/g, after touchdown
  double peak_trunk_pressure = NAN, peak_cushion_pressure = NAN;  ///< psfg
  double bottoming = 0;  ///< peak of tk.f_bottom [lb] (the trunk's bottoming load), 0 if not recorded
  double slide_out_distance = NAN;  ///< ft, touchdown to stop
  double stopping_distance = NAN;   ///< ft, from the 50 ft c.g. height to stop
  double pitch_min = NAN, pitch_max = NAN, roll_max = NAN;  ///< deg, over the run
  double roll_landing = NAN;   ///< largest |roll| from the flare on (the whole run without a flare) [deg]
  double roll_past_limit = 0;  ///< how far roll_landing went beyond the roll limit [deg] (0: within)
  // arrestment (NAN when off or not engaged)
  double pendant_x = NAN;        ///< runway station of the pendant [ft] (x = 0 at the start)
  double t_engage = NAN;         ///< hook engages the pendant [s]
  double engage_speed = NAN;     ///< ground speed at engagement [ft/s]
  double peak_hook_load = NAN;   ///< largest horizontal hook load [lb]
  double arrest_runout = NAN;    ///< c.g. travel from engagement to the stop [ft]
  double arrest_energy = NAN;    ///< energy taken by the gear, engagement to the end [ft*lb]
  bool stopped = false;
  bool stopped_in_air = false;   ///< the stop event with the c.g. above touchdown height + liftoff_height
  std::vector<std::string> exceedances{};  ///< limits exceeded in a landing (exit code 2)
  std::vector<std::string> failures{};     ///< why there was no landing (exit code 3)
};

/// The example's exit codes.
enum class outcome : int { landed = 0, bad_input = 1, limit_exceeded = 2, no_landing = 3 };

/// no_landing with a failure, limit_exceeded with an exceedance, else landed.
inline outcome landing_outcome(const landing_summary& s) {
  if (!s.failures.empty()) return outcome::no_landing;
  if (!s.exceedances.empty()) return outcome::limit_exceeded;
  return outcome::landed;
}

namespace detail {
/// printf of `value` with `format`, or "none" when it did not happen (NAN).
inline std::string or_none(const char* format, double value) {
  if (std::isnan(value)) return "none";
  char buf[64];
  std::snprintf(buf, sizeof buf, format, value);
  return buf;
}
}  // namespace detail

/// The summary of a recorded landing: `h` holds the signals of recorded_signals(arrestment)
/// (tk.f_bottom too, if the trunk records it), `events` the run's events ("flare",
/// "touchdown", "stop", "engage"), `run_failure` the message of a run that ended early ("" if
/// it did not). `pendant_x`: the pendant's runway station (arrestment on).
inline landing_summary summarize(const easy::time_history& h, const std::vector<easy::event_record>& events,
                                 const landing_limits& L, bool arrestment, double pendant_x,
                                 const std::string& run_failure = "") {
  using easy::detail::format_number;
  landing_summary s;
  for (const auto& e : events) {
    if (e.name == "flare" && std::isnan(s.t_flare)) s.t_flare = e.time;
    if (e.name == "touchdown" && std::isnan(s.t_touchdown)) s.t_touchdown = e.time;
    if (e.name == "stop") s.t_stop = e.time, s.stopped = true;
    if (e.name == "engage" && std::isnan(s.t_engage)) s.t_engage = e.time;
  }
  if (arrestment) s.pendant_x = pendant_x;
  const auto& t = h.time();
  const bool rows = h.rows() > 0;
  if (rows) s.t_end = t.back();
  if (rows && !std::isnan(s.t_touchdown)) {
    const double td = s.t_touchdown;
    s.touchdown_airspeed = h.value_at(td, "va.vt");
    s.touchdown_ground_speed = h.value_at(td, "rb.xd");
    s.touchdown_sink_rate = h.value_at(td, "rb.zd");
    s.touchdown_pitch = h.value_at(td, "rb.pit");
    s.touchdown_roll = h.value_at(td, "rb.rol");
    s.touchdown_height = h.value_at(td, "rb.h");
    double nz = -std::numeric_limits<double>::infinity(), pt = nz, pc = nz, hmax = s.touchdown_height;
    const auto &wd = h.column("ol.wdot"), &cpt = h.column("tk.pt"), &cpc = h.column("tk.pc"), &hh = h.column("rb.h");
    for (std::size_t k = 0; k < t.size(); ++k) {
      if (t[k] < td) continue;
      nz = std::max(nz, -wd[k] / easy::detail::standard_gravity_ft_s2);
      pt = std::max(pt, cpt[k]);
      pc = std::max(pc, cpc[k]);
      hmax = std::max(hmax, hh[k]);
    }
    s.peak_load_factor = nz;
    s.peak_trunk_pressure = pt;
    s.peak_cushion_pressure = pc;
    s.max_height_after_touchdown = hmax;
    const double x_end = h.final("pos.fo");
    s.slide_out_distance = x_end - h.value_at(td, "pos.fo");
    // the 50 ft point: the last time the c.g. was above 50 ft
    for (std::size_t k = t.size(); k-- > 0;)
      if (hh[k] >= 50) {
        s.stopping_distance = x_end - h.column("pos.fo")[k];
        break;
      }
    if (s.stopped) s.stopped_in_air = h.value_at(s.t_stop, "rb.h") > s.touchdown_height + liftoff_height;
  }
  if (rows && h.has("tk.f_bottom")) {
    const auto& fb = h.column("tk.f_bottom");
    s.bottoming = std::max(0.0, *std::max_element(fb.begin(), fb.end()));
  }
  if (rows && !std::isnan(s.t_engage)) {
    s.engage_speed = h.value_at(s.t_engage, "rb.xd");
    s.arrest_runout = h.final("pos.fo") - h.value_at(s.t_engage, "pos.fo");
    s.arrest_energy = h.final("gear.energy_absorbed");
    const auto& load = h.column("gear.hook_load");
    s.peak_hook_load = *std::max_element(load.begin(), load.end());
  }
  if (rows) {
    const auto &pit = h.column("rb.pit"), &rol = h.column("rb.rol");
    s.pitch_min = *std::min_element(pit.begin(), pit.end());
    s.pitch_max = *std::max_element(pit.begin(), pit.end());
    s.roll_max = 0;
    for (double r : rol) s.roll_max = std::max(s.roll_max, std::abs(r));
    // The roll limit is the wing tips' and the trunk edge's clearance over the runway: it holds
    // from the flare on (no flare: from touchdown; neither: the whole run). The approach's bank
    // in turbulence, hundreds of feet up, is the roll autopilot's, reported in roll_max.
    const double t_from = !std::isnan(s.t_flare) ? s.t_flare : !std::isnan(s.t_touchdown) ? s.t_touchdown : t.front();
    s.roll_landing = 0;
    for (std::size_t k = 0; k < t.size(); ++k)
      if (t[k] >= t_from) s.roll_landing = std::max(s.roll_landing, std::abs(rol[k]));
    s.roll_past_limit = std::max(0.0, s.roll_landing - L.roll);
  }
  // no landing
  auto fail = [&](bool bad, const std::string& why) { if (bad) s.failures.push_back(why); };
  fail(!run_failure.empty(), "the run failed" + (rows ? " (recorded to t = " + detail::or_none("%.2f", s.t_end) + " s)" : "") +
                                 ": " + run_failure);
  fail(std::isnan(s.t_touchdown), "no touchdown");
  fail(!s.stopped, "no stop within t_max");
  fail(s.max_height_after_touchdown > s.touchdown_height + liftoff_height,
       "upset: the c.g. rose to " + detail::or_none("%.2f", s.max_height_after_touchdown) +
           " ft after touchdown at " + detail::or_none("%.2f", s.touchdown_height) + " ft (a lift-off again: more than " + format_number(liftoff_height) +
           " ft above)");
  fail(s.stopped_in_air, "stopped in the air: the c.g. more than " + format_number(liftoff_height) +
                             " ft above its touchdown height at the stop");
  // limits
  auto over = [&](bool bad, const std::string& what) { if (bad) s.exceedances.push_back(what); };
  using detail::or_none;
  over(s.peak_trunk_pressure > L.trunk_pressure, "trunk pressure " + or_none("%.1f", s.peak_trunk_pressure) + " > " +
                                                     format_number(L.trunk_pressure) + " psfg");
  over(s.peak_load_factor > L.load_factor,
       "load factor " + or_none("%.2f", s.peak_load_factor) + " > " + format_number(L.load_factor) + " g");
  over(s.pitch_min < L.pitch_min || s.pitch_max > L.pitch_max,
       "pitch attitude " + or_none("%.2f", s.pitch_min) + " .. " + or_none("%.2f", s.pitch_max) + " deg outside [" +
           format_number(L.pitch_min) + ", " + format_number(L.pitch_max) + "] deg");
  over(s.bottoming > 0, "the trunk bottomed: the hard structure took up to " + detail::or_none("%.0f", s.bottoming) +
                            " lb (tk.f_bottom)");
  over(s.roll_past_limit > 0, "roll attitude " + or_none("%.2f", s.roll_landing) + " > " + format_number(L.roll) +
                                  " deg (from the flare on)");
  over(arrestment && std::isnan(s.t_engage), "arrestment on, but the hook did not reach the pendant");
  over(s.t_engage < s.t_touchdown, "the hook engaged the pendant before touchdown (in the air)");
  return s;
}


/// The summary as the example prints it: "none" for what did not happen, never "nan".
/// `weight` [lb] scales the hook load; `pendant_distance` [ft] beyond the threshold.
inline std::string summary_text(const landing_summary& s, bool arrestment, double weight, double pendant_distance) {
  using detail::or_none;
  const double knot = 1852.0 / 3600 / 0.3048;  // ft/s per kt
  std::string o = "\nLANDING SUMMARY\n";
  auto line = [&](const std::string& text) { o += "  " + text + "\n"; };
  line("flare at            " + or_none("%8.2f s", s.t_flare));
  line("touchdown at        " + or_none("%8.2f s", s.t_touchdown) +
       (std::isnan(s.t_touchdown) ? "" : "   airspeed " + or_none("%.1f ft/s", s.touchdown_airspeed) + " (" +
                                             or_none("%.1f kt", s.touchdown_airspeed / knot) + "), ground speed " +
                                             or_none("%.1f ft/s", s.touchdown_ground_speed)));
  line("touchdown sink rate " + or_none("%8.2f ft/s", s.touchdown_sink_rate));
  line("touchdown attitude  pitch " + or_none("%.2f deg", s.touchdown_pitch) + ", roll " +
       or_none("%.2f deg", s.touchdown_roll));
  line("peak load factor    " + or_none("%8.2f g", s.peak_load_factor) + " (after touchdown)");
  line("peak trunk pressure " + or_none("%8.1f psfg", s.peak_trunk_pressure) + ", peak cushion pressure " +
       or_none("%.1f psfg", s.peak_cushion_pressure));
  line("c.g. after touchdown highest " + or_none("%.2f ft", s.max_height_after_touchdown) + " (touchdown " +
       or_none("%.2f ft", s.touchdown_height) + "); trunk bottoming peak " + or_none("%.0f lb", s.bottoming));
  line("slide-out           " + or_none("%8.0f ft", s.slide_out_distance) + " in " +
       or_none("%.1f s", s.t_stop - s.t_touchdown) + "; stopping distance from 50 ft " +
       or_none("%.0f ft", s.stopping_distance));
  line("attitude over run   pitch " + or_none("%.2f", s.pitch_min) + " .. " + or_none("%.2f deg", s.pitch_max) +
       ", |roll| <= " + or_none("%.2f deg", s.roll_max) + " (from the flare on " + or_none("%.2f deg", s.roll_landing) +
       ")");
  if (arrestment) {
    line("arrestment          pendant at runway x " + or_none("%.0f ft", s.pendant_x) + " (" +
         or_none("%.0f ft", pendant_distance) + " beyond the threshold)");
    line("hook engaged at     " + or_none("%8.2f s", s.t_engage) +
         (std::isnan(s.t_engage) ? ""
                                 : "   ground speed " + or_none("%.1f ft/s", s.engage_speed) + "; peak hook load " +
                                       or_none("%.0f lb", s.peak_hook_load) + " (" +
                                       or_none("%.2f W", s.peak_hook_load / weight) + ")"));
    line("arrestment runout   " + or_none("%8.0f ft", s.arrest_runout) + " to the stop; energy taken by the gear " +
         or_none("%.4g ft*lb", s.arrest_energy));
  }
  if (s.exceedances.empty() && s.failures.empty()) line("limits              none exceeded");
  for (const auto& e : s.exceedances) line("LIMIT EXCEEDED      " + e);
  for (const auto& f : s.failures) line("NO LANDING          " + f);
  const char* verdict[] = {"landed within every limit (exit code 0)", "", "landed, a limit exceeded (exit code 2)",
                           "no landing (exit code 3)"};
  line("outcome             " + std::string(verdict[static_cast<int>(landing_outcome(s))]));
  return o;
}

}  // namespace landing
