#pragma once
// The landing's data, options, trim, run and summary, shared by the example, its test and the
// benchmark. The flight data are examples/jindivik_flight/data/jindivik.json; the ACLS data and
// the run's defaults are data/jindivik_acls.json (every number with its source or its method).
//
// Phases (each change a state event of the one stiff run):
//   approach   trimmed on the glide slope (sink rate, airspeed), autopilots holding pitch and wings
//              level (course_band 180 deg: no bank-to-turn course commands; heading by AR's
//              yaw-rate integrals),
//              the autothrottle the approach speed (PLA = trim PLA + speed_hold_gain (V_ref - V),
//              V the airspeed: a headwind that shears off near the ground takes airspeed, and
//              power gives it back)
//   flare      rb.h falls through flare_height: the pitch reference follows the sink-rate law
//              (flare_law: a sink command that falls linearly with height to touchdown_sink_ratio
//              times the approach sink at the touchdown height); the autothrottle holds the speed
//   touchdown  the first trunk contact: tk.a_fp (footprint area) rises through 1e-4 ft²; the
//              pitch reference ramps to ground_pitch over derotation_time, the power lever goes
//              to idle_pla and the autothrottle's gain to zero (the idle engine still bleeds air
//              for the cushion)
//   slide-out  on the cushion, runway friction at the footprints; brake_delay after touchdown
//              the brakes raise the footprint friction from the trunk's rolling value to
//              brake_friction over brake_ramp_time ("brake" state events on brake_cmd.y)
//   engage     (arrestment on) the hook reaches the pendant: gear.hook_to_pendant falls through
//              0; the arresting gear AS latches the engagement and pulls from then on
//   stop       the runway speed rb.xd falls through stop_speed (terminal)
//
// Arrestment. The pendant lies across the runway pendant_distance beyond the threshold, the
// point where the trimmed glide path passes 50 ft (x = (approach_height - 50) rb.xd / rb.zd of
// the trimmed approach, runway x = 0 at the start). Off, the pendant is at off_pendant_x (far
// beyond any runway) and the engagement event is not declared: the gear never engages, its
// force is exactly zero and its states do not move.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <variant>
#include <vector>

#include <nlohmann/json.hpp>

#include "easy/analysis/simulate.hpp"
#include "easy/analysis/trim.hpp"
#include "easy/io/json_keys.hpp"
#include "easy/io/json_params.hpp"
#include "jindivik_data.hpp"
#include "jindivik_setup.hpp"
#include "landing_model.hpp"
#include "landing_summary.hpp"

namespace landing {

using jindivik::knot;
inline constexpr double g0 = easy::detail::standard_gravity_ft_s2;  // ft/s^2
/// The pendant's station when arrestment is off: beyond any runway [ft].
inline constexpr double off_pendant_x = 1e9;

/// The run's parameters: defaults in jindivik_acls.json ("run"), overridden on the command line.
struct run_options {
  double sink_rate = 8;         ///< approach sink rate on the glide slope [ft/s] (> 0, < 30)
  double approach_speed = 210;  ///< approach airspeed [ft/s] (120 .. 300)
  double weight = 3197;         ///< landing weight [lb] (2,400 .. 3,650)
  double wind = 15;             ///< headwind at 50 ft [kt] (-10 .. 40; negative: tailwind)
  double turbulence = 0;        ///< W20 of MIL-F-8785C [kt] (0: calm .. 60)
  int seed = 11;                ///< first seed of the four white noises (>= 1)
  bool arrestment = false;      ///< arresting gear AS on (pendant across the runway) or off
  double pendant_distance = 1500;  ///< pendant beyond the threshold (50 ft point) [ft] (> 0 .. 10,000)
  double approach_height = 200; ///< c.g. height at the start [ft] (50 .. 2000)
  double flare_height = 20;     ///< c.g. height where the flare starts [ft] (> 0)
  double touchdown_sink_ratio = 0.75;  ///< flare's sink command at touchdown / approach sink [-] (0.2 .. 1)
  double flare_gain = 1;        ///< sink-rate loop gain k_s = K·V [-] (K in rad per ft/s, V airspeed) (0.2 .. 10)
  double flare_height_gain = 1; ///< height-error loop gain k_h = K_h·V [1/s] (K_h in rad per ft) (0 .. 10)
  double flare_pitch_min = 0;   ///< lower limit of the flare's pitch reference [deg]
  double flare_pitch_max = 8;   ///< upper limit of the flare's pitch reference [deg]
  double touchdown_pitch = 4;   ///< the design's touchdown attitude (sets the touchdown height) [deg]
  double ground_pitch = 0;      ///< pitch reference on the cushion after touchdown [deg]
  double derotation_time = 2;   ///< ramp of the pitch reference to ground_pitch [s] (> 0)
  double idle_pla = 0;          ///< power lever from touchdown on [deg] (0 .. 100)
  double speed_hold_gain = 4;   ///< autothrottle gain K_V to touchdown [deg of PLA per ft/s] (0: off .. 20)
  double brake_friction = 1;    ///< footprint friction coefficient with the brakes on [-] (0 .. 2)
  double brake_delay = 2;       ///< brakes start this long after touchdown [s] (>= 0)
  double brake_ramp_time = 2;   ///< brakes reach brake_friction over this ramp [s] (> 0)
  double stop_speed = 1.7;      ///< runway speed that ends the slide-out [ft/s] (> 0)
  double t_max = 150;           ///< longest run [s] (> 0)
  double cl_max = 1.2;          ///< the airframe's maximum lift coefficient (check_envelope) [-] (> 0)
};

/// Hold time of the four turbulence white noises (RA) in a turbulent landing [s]. Every new
/// sample is a discrete update that restarts the stiff integrator (order 1, a fresh Jacobian):
/// jindivik_flight's fixed step, 0.01 s, made a turbulent landing ~6x dearer than a calm one.
/// 0.05 s is the run's max_dt, so the samples cost no extra steps; the held noise's spectrum is
/// flat times sinc²(ω·DT/2) (white_noise.hpp): -1 % at 7 rad/s, -2.5 % at 11 rad/s, -8 % at
/// 20 rad/s (= 1/DT), above the airframe's short period.
inline constexpr double noise_hold_time = 0.05;

struct landing_data {
  nlohmann::json flight, acls;
  run_options run{};
  landing_limits limits{};
  std::string acls_file = "the ACLS data";  ///< the ACLS file as errors name it ("'path'")
};

namespace detail {
/// A number of jindivik_acls.json outside "run" and "limits" (which have their own tables,
/// run_fields and limit_fields): section, key, unit, and for a whole number its least value.
struct acls_number {
  const char* section;
  const char* key;
  const char* unit;
  int least_whole = -1;  ///< >= 0: the entry is a whole number of at least this
};

/// Every number of the "trunk" and "fan_maps" sections that configure, trunk_params and
/// trim_approach read through detail::number. read_data checks each of them (present, a finite
/// number in its unit, a whole number where it must be) and refuses any other key of these
/// sections: a new entry in the data file needs its row here (detail::number refuses to read a
/// number without one, so the two cannot drift apart).
inline const std::vector<acls_number>& acls_numbers() {
  static const std::vector<acls_number> n{
      {"trunk", "plan_center_x", "ft"}, {"trunk", "side_length", "ft"}, {"trunk", "end_radius", "ft"},
      {"trunk", "attach_z", "ft"}, {"trunk", "side_elements", "-", 1}, {"trunk", "end_elements", "-", 1},
      {"trunk", "rake", "deg"}, {"trunk", "membrane_length", "ft"}, {"trunk", "inner_y", "ft"},
      {"trunk", "inner_z", "ft"}, {"trunk", "end_design_lambda", "-"}, {"trunk", "hole_band_begin", "ft"},
      {"trunk", "hole_band_end", "ft"}, {"trunk", "hole_open_area", "ft^2/ft"}, {"trunk", "ceiling_z", "ft"},
      {"trunk", "cushion_volume", "ft^3"}, {"trunk", "trunk_volume", "ft^3"}, {"trunk", "polytropic_n", "-"},
      {"trunk", "cd_jet", "-"}, {"trunk", "cd_gap", "-"}, {"trunk", "cd_footprint", "-"}, {"trunk", "cd_relief", "-"},
      {"trunk", "relief_crack", "psfg"}, {"trunk", "relief_full", "psfg"}, {"trunk", "relief_area", "in^2"},
      {"trunk", "cushion_relief_crack", "psfg"}, {"trunk", "cushion_relief_full", "psfg"},
      {"trunk", "cushion_relief_area", "in^2"}, {"trunk", "damping_per_area", "lb*s/ft/ft^2"},
      {"trunk", "damping_speed", "ft/s"}, {"trunk", "film_gap", "ft"}, {"trunk", "friction", "-"},
      {"trunk", "friction_speed", "ft/s"},
      {"fan_maps", "turbine_choked_flow", "lb/s"}, {"fan_maps", "free_delivery", "lb/min"},
      {"fan_maps", "shutoff_pressure", "psfg"}, {"fan_maps", "reference_drive", "psid"},
      {"fan_maps", "valve_opening", "deg"}};
  return n;
}

/// The "run" section: key, unit, the option it sets (a double, the integer seed, or arrestment,
/// 0 or 1). read_data reads every row and refuses any other key: a new option is one row here
/// (with its member and default in run_options and its rule in validate).
struct run_field {
  const char* key;
  const char* unit;
  std::variant<double run_options::*, int run_options::*, bool run_options::*> member;
};
inline const std::vector<run_field>& run_fields() {
  static const std::vector<run_field> f{{"sink_rate", "ft/s", &run_options::sink_rate},
                                        {"approach_speed", "ft/s", &run_options::approach_speed},
                                        {"weight", "lb", &run_options::weight},
                                        {"wind", "kt", &run_options::wind},
                                        {"turbulence", "kt", &run_options::turbulence},
                                        {"seed", "-", &run_options::seed},
                                        {"arrestment", "-", &run_options::arrestment},
                                        {"pendant_distance", "ft", &run_options::pendant_distance},
                                        {"approach_height", "ft", &run_options::approach_height},
                                        {"flare_height", "ft", &run_options::flare_height},
                                        {"touchdown_sink_ratio", "-", &run_options::touchdown_sink_ratio},
                                        {"flare_gain", "-", &run_options::flare_gain},
                                        {"flare_height_gain", "1/s", &run_options::flare_height_gain},
                                        {"flare_pitch_min", "deg", &run_options::flare_pitch_min},
                                        {"flare_pitch_max", "deg", &run_options::flare_pitch_max},
                                        {"touchdown_pitch", "deg", &run_options::touchdown_pitch},
                                        {"ground_pitch", "deg", &run_options::ground_pitch},
                                        {"derotation_time", "s", &run_options::derotation_time},
                                        {"brake_friction", "-", &run_options::brake_friction},
                                        {"brake_delay", "s", &run_options::brake_delay},
                                        {"brake_ramp_time", "s", &run_options::brake_ramp_time},
                                        {"cl_max", "-", &run_options::cl_max},
                                        {"idle_pla", "deg", &run_options::idle_pla},
                                        {"speed_hold_gain", "deg/(ft/s)", &run_options::speed_hold_gain},
                                        {"stop_speed", "ft/s", &run_options::stop_speed},
                                        {"t_max", "s", &run_options::t_max}};
  return f;
}

/// The "limits" section: key, unit, the limit it sets (as run_fields).
struct limit_field {
  const char* key;
  const char* unit;
  double landing_limits::* member;
};
inline const std::vector<limit_field>& limit_fields() {
  static const std::vector<limit_field> f{{"trunk_pressure", "psfg", &landing_limits::trunk_pressure},
                                          {"load_factor", "g", &landing_limits::load_factor},
                                          {"pitch_min", "deg", &landing_limits::pitch_min},
                                          {"pitch_max", "deg", &landing_limits::pitch_max},
                                          {"roll", "deg", &landing_limits::roll}};
  return f;
}

/// The tables of the "tables" section (detail::table1d) and the members a table may have.
inline const std::vector<std::string> acls_tables{"eng.bleed_p_table", "eng.bleed_t_table"};
inline const std::vector<std::string> table_members{"x", "x_name", "f", "unit", "source"};

/// sections.<name>.value of the ACLS data (read_data has checked the file: see acls_numbers).
/// Throws std::logic_error for a number that no table declares (add its row to acls_numbers).
inline double number(const nlohmann::json& data, const std::string& section, const std::string& name,
                     const std::string& unit) {
  bool declared = false;
  for (const auto& n : acls_numbers()) declared = declared || (section == n.section && name == n.key && unit == n.unit);
  for (const auto& f : run_fields()) declared = declared || (section == "run" && name == f.key && unit == f.unit);
  for (const auto& f : limit_fields()) declared = declared || (section == "limits" && name == f.key && unit == f.unit);
  if (!declared)
    throw std::logic_error("landing::detail::number: " + section + "." + name + " [" + unit +
                           "] is in no table of landing_setup.hpp: add it to acls_numbers (read_data then checks "
                           "it and accepts its key)");
  easy::json_section s(data, section, "jindivik_acls data");
  return s.number(name, unit);
}
/// Scales the rigid body's moments and product of inertia by `scale` in one set_params, so that
/// the body checks its triangle inequality on the scaled set: scaling them one at a time checks
/// half-scaled sets, which a lighter weight can make impossible (ZZI > XXI + YYI).
template <class System>
void scale_inertias(System& sys, double scale) {
  auto rb = sys.template params<"rb">();
  rb.xxi *= scale;
  rb.yyi *= scale;
  rb.zzi *= scale;
  rb.xzi *= scale;
  sys.template set_params<"rb">(rb);
}

/// The weight [lb]: mass in OL and DL, inertias scaled with it (radii of gyration held).
template <class System>
void set_weight(System& sys, double weight) {
  const double mass = weight / g0, scale = mass / sys.parameter("ol.mass");
  sys.set_parameter("ol.mass", mass);
  sys.set_parameter("dl.mass", mass);
  scale_inertias(sys, scale);
}
/// The headwind at 50 ft [kt] (negative: a tailwind, the shear blowing from the south).
template <class System>
void set_wind(System& sys, double wind) {
  sys.set_parameter("shear.w_ref", std::abs(wind) * knot);
  sys.set_parameter("shear.wind_from", wind >= 0 ? 0.0 : 180.0);
}

inline easy::table1d table1d(const nlohmann::json& data, const std::string& name) {
  const std::string where = "tables." + name;
  const auto& e = easy::json_object_member(easy::json_object_member(data, "tables", "jindivik_acls data"), name,
                                           "jindivik_acls data: tables");
  try {
    return easy::table1d(easy::json_numbers(e, "x", where), easy::json_numbers(e, "f", where));
  } catch (const easy::parameter_error& ex) {
    throw easy::data_error(where + ": " + ex.what());
  }
}
}  // namespace detail

/// Checks every option against its rule; throws easy::data_error naming the option.
inline void validate(const run_options& o) {
  auto need = [](bool ok, const char* name, double v, const char* rule) {
    if (!ok || !std::isfinite(v))
      throw easy::data_error("run option " + std::string(name) + " = " +
                             easy::detail::format_number(v) + ": " + rule);
  };
  need(o.sink_rate > 0 && o.sink_rate < 30, "sink_rate", o.sink_rate, "must be in (0, 30) ft/s");
  need(o.approach_speed >= 120 && o.approach_speed <= 300, "approach_speed", o.approach_speed,
       "must be in [120, 300] ft/s");
  need(o.weight >= 2400 && o.weight <= 3650, "weight", o.weight,
       "must be in [2400, 3650] lb (empty 1,350 kg to MTOW 1,655 kg)");
  need(o.wind >= -10 && o.wind <= 40, "wind", o.wind, "must be in [-10, 40] kt");
  need(o.turbulence >= 0 && o.turbulence <= 60, "turbulence", o.turbulence, "must be in [0, 60] kt");
  need(o.seed >= 1, "seed", o.seed, "must be at least 1");
  need(o.pendant_distance > 0 && o.pendant_distance <= 10000, "pendant_distance", o.pendant_distance,
       "must be in (0, 10000] ft beyond the threshold");
  need(o.approach_height >= 50 && o.approach_height <= 2000, "approach_height", o.approach_height,
       "must be in [50, 2000] ft");
  need(o.flare_height > 0 && o.flare_height < o.approach_height, "flare_height", o.flare_height,
       "must be positive and below the approach height");
  need(o.touchdown_sink_ratio >= 0.2 && o.touchdown_sink_ratio <= 1, "touchdown_sink_ratio", o.touchdown_sink_ratio,
       "must be in [0.2, 1] (1: no flare)");
  need(o.flare_gain >= 0.2 && o.flare_gain <= 10, "flare_gain", o.flare_gain, "must be in [0.2, 10]");
  need(o.flare_height_gain >= 0 && o.flare_height_gain <= 10, "flare_height_gain", o.flare_height_gain,
       "must be in [0, 10] 1/s");
  need(o.flare_pitch_min >= -10 && o.flare_pitch_min < o.flare_pitch_max, "flare_pitch_min", o.flare_pitch_min,
       "must be at least -10 deg and below flare_pitch_max");
  need(o.flare_pitch_max <= 20, "flare_pitch_max", o.flare_pitch_max, "must be at most 20 deg");
  need(o.touchdown_pitch >= -10 && o.touchdown_pitch <= 20, "touchdown_pitch", o.touchdown_pitch,
       "must be in [-10, 20] deg");
  need(o.ground_pitch >= -10 && o.ground_pitch <= 20, "ground_pitch", o.ground_pitch, "must be in [-10, 20] deg");
  need(o.derotation_time > 0, "derotation_time", o.derotation_time, "must be positive");
  need(o.cl_max > 0 && o.cl_max < 5, "cl_max", o.cl_max, "must be in (0, 5)");
  need(o.brake_friction >= 0 && o.brake_friction <= 2, "brake_friction", o.brake_friction,
       "must be in [0, 2] (TK's friction range)");
  need(o.brake_delay >= 0, "brake_delay", o.brake_delay, "must be at least 0 s");
  need(o.brake_ramp_time > 0, "brake_ramp_time", o.brake_ramp_time, "must be positive");
  need(o.idle_pla >= 0 && o.idle_pla <= 100, "idle_pla", o.idle_pla, "must be in [0, 100] deg");
  need(o.speed_hold_gain >= 0 && o.speed_hold_gain <= 20, "speed_hold_gain", o.speed_hold_gain,
       "must be in [0, 20] deg of PLA per ft/s");
  need(o.stop_speed > 0, "stop_speed", o.stop_speed, "must be positive");
  need(o.t_max > 0, "t_max", o.t_max, "must be positive");
}

/// Checks the limits: positive, pitch_min below pitch_max; `file` names the data file.
inline void validate(const landing_limits& L, const std::string& file) {
  using easy::detail::format_number;
  auto need = [&](bool ok, const std::string& what) {
    if (!ok) throw easy::data_error(file + ": limits." + what);
  };
  need(L.trunk_pressure > 0, "trunk_pressure = " + format_number(L.trunk_pressure) + ": must be positive (psfg)");
  need(L.load_factor > 0, "load_factor = " + format_number(L.load_factor) + ": must be positive (g)");
  need(L.roll > 0, "roll = " + format_number(L.roll) + ": must be positive (deg, the largest |roll|)");
  need(L.pitch_min < L.pitch_max, "pitch_min = " + format_number(L.pitch_min) + " must be below limits.pitch_max = " +
                                      format_number(L.pitch_max) + " (deg)");
}

/// Reads both data files and the run defaults. Every section is checked here, before any run:
/// an unknown key (with the nearest known one), a missing entry, a wrong unit, a fraction where
/// a whole number belongs, a section that is not an object are data_errors naming the file and
/// the key; the options and limits are validated. The parameters' names are checked when
/// configure applies them (easy::apply_json_parameters).
inline landing_data read_data(const std::string& flight_path, const std::string& acls_path) {
  landing_data d{jindivik::read_data_file(flight_path), easy::read_json_file(acls_path)};
  const std::string file = "'" + acls_path + "'";
  d.acls_file = file;
  easy::json_section top(d.acls, file);
  for (const char* doc : {"description", "units", "sources"}) top.allow(doc);
  (void)easy::json_object_member(d.acls, "parameters", file);
  top.allow("parameters");
  easy::json_section run(d.acls, "run", file);
  top.allow("run");
  for (const auto& f : detail::run_fields())
    std::visit(
        [&](auto member) {
          auto& field = d.run.*member;
          using F = std::remove_reference_t<decltype(field)>;
          if constexpr (std::is_same_v<F, bool>) field = run.integer<int>(f.key, f.unit, 0, 1) == 1;
          else if constexpr (std::is_same_v<F, int>) field = run.integer<int>(f.key, f.unit);
          else field = run.number(f.key, f.unit);
        },
        f.member);
  run.finish();
  easy::json_section limits(d.acls, "limits", file);
  top.allow("limits");
  for (const auto& f : detail::limit_fields()) d.limits.*f.member = limits.number(f.key, f.unit);
  limits.finish();
  for (const char* name : {"trunk", "fan_maps"}) {
    easy::json_section sec(d.acls, name, file);
    top.allow(name);
    for (const auto& n : detail::acls_numbers()) {
      if (std::string(n.section) != name) continue;
      if (n.least_whole >= 0) (void)sec.integer<int>(n.key, n.unit, n.least_whole);
      else (void)sec.number(n.key, n.unit);
    }
    sec.finish();
  }
  easy::json_section tables(d.acls, "tables", file);
  top.allow("tables");
  for (const auto& name : detail::acls_tables) {
    easy::require_known_keys(tables.entry(name), detail::table_members, tables.where() + "." + name);
    try {
      (void)detail::table1d(d.acls, name);
    } catch (const easy::data_error& e) {
      throw easy::data_error(file + ": " + e.what());
    }
  }
  tables.finish();
  top.finish();
  try {
    validate(d.run);
  } catch (const easy::data_error& e) {
    throw easy::data_error(file + ": run: " + e.what());
  }
  validate(d.limits, file);
  return d;
}

namespace detail {
/// A relief valve's area table: closed at `crack`, fully open (`area` in²) at `full` [psfg],
/// opening as the smoothstep 3u² − 2u³ of u = (p − crack)/(full − crack) on nine breakpoints (a
/// spring-loaded poppet's gradual lift; the table's slope has no jump at the crack or full
/// points, which the stiff integrator's Newton iteration would otherwise meet as a kink).
inline void relief_table(double crack, double full, double area, std::vector<double>& p, std::vector<double>& a) {
  if (!(full > crack))
    throw easy::data_error("jindivik_acls data: a relief valve's full-open pressure " + easy::detail::format_number(full) +
                           " psfg must exceed its crack pressure " + easy::detail::format_number(crack) + " psfg");
  p.clear();
  a.clear();
  for (int k = 0; k <= 8; ++k) {
    const double u = k / 8.0;
    p.push_back(crack + u * (full - crack));
    a.push_back(area * u * u * (3 - 2 * u));
  }
}
}  // namespace detail

/// The trunk's parameters from jindivik_acls.json ("trunk"): Digges membrane sides and frozen
/// nose and tail elements of one section (IC, trunk_element_tables.hpp), one perforated band of
/// holes per element (PERF: jets where it lies on the inner span, footprint and outer-span vents
/// elsewhere), trunk and cushion relief valves, a digressive trunk damper (docs/acls_design.md).
/// The relief valves' crack and full-open pressures are the data file's at the design weight
/// (run.weight) and are set in proportion to the landing weight (`weight_ratio` = W / W_design),
/// as an oleo's charge pressure is set for the weight: the plateau force then scales with W
/// and the load factor of a touchdown does not rise for the light vehicle.
inline easy::trunk_inelastic<>::params trunk_params(const nlohmann::json& a, double weight_ratio = 1) {
  using detail::number;
  auto v = [&](const char* name, const char* unit) { return number(a, "trunk", name, unit); };
  easy::trunk_inelastic<>::params p;
  const easy::trunk_section side{.length = v("membrane_length", "ft"), .outer_y = 0, .outer_z = 0,
                                 .inner_y = v("inner_y", "ft"), .inner_z = v("inner_z", "ft"), .name = "side"};
  auto ends = side;
  ends.name = "ends";
  p.ic = {{.section = side},
          {.section = ends, .model = easy::trunk_element_model::frozen, .design_lambda = v("end_design_lambda", "-")}};
  const easy::trunk_perforation band{.s_begin = v("hole_band_begin", "ft"), .s_end = v("hole_band_end", "ft"),
                                     .open_area = v("hole_open_area", "ft^2/ft"), .name = "holes"};
  p.types = {{.kind = easy::trunk_section_kind::ic_table, .ic = 0, .holes = {band}},
             {.kind = easy::trunk_section_kind::ic_table, .ic = 1, .holes = {band}}};
  p.elements = easy::racetrack_periphery(v("plan_center_x", "ft"), v("side_length", "ft"), v("end_radius", "ft"),
                                         v("attach_z", "ft"), static_cast<int>(v("side_elements", "-")),
                                         static_cast<int>(v("end_elements", "-")), 0, 1);
  // Rake: the attachment line pitched nose-down by `rake` (the trunk deeper forward), so that the
  // trunk's underside is level at the touchdown attitude pitch = rake and every element meets
  // the runway together (no first contact at the tail, no nose slap).
  const double rake = std::tan(v("rake", "deg") * easy::rad_per_deg);
  for (auto& e : p.elements) e.attach_z += e.x * rake;
  p.ceiling_z = v("ceiling_z", "ft");
  p.cushion_volume = v("cushion_volume", "ft^3");
  p.trunk_volume = v("trunk_volume", "ft^3");
  p.polytropic_n = v("polytropic_n", "-");
  p.cd_jet = v("cd_jet", "-");
  p.cd_gap = v("cd_gap", "-");
  p.cd_footprint = v("cd_footprint", "-");
  p.cd_relief = v("cd_relief", "-");
  const double k = weight_ratio;
  detail::relief_table(k * v("relief_crack", "psfg"), k * v("relief_full", "psfg"), v("relief_area", "in^2"),
                       p.relief_pressure, p.relief_area);
  detail::relief_table(k * v("cushion_relief_crack", "psfg"), k * v("cushion_relief_full", "psfg"),
                       v("cushion_relief_area", "in^2"), p.cushion_relief_pressure, p.cushion_relief_area);
  const double c = v("damping_per_area", "lb*s/ft/ft^2");
  p.damping_area = {0, 10};
  p.damping = {0, 10 * c};
  p.damping_speed = v("damping_speed", "ft/s");
  p.film_gap = v("film_gap", "ft");
  p.friction = v("friction", "-");
  p.friction_speed = v("friction_speed", "ft/s");
  const int ne = static_cast<int>(v("end_elements", "-")), ns = static_cast<int>(v("side_elements", "-"));
  p.monitor = {0, ne, ne + ns / 2, ne + ns};  // nose, a side, the tail (VPRINT)
  return p;
}

/// WC: corrected turbine flow [lb/s] against P1/P3, a convergent nozzle's flow function
/// (choked above P1/P3 = 1.893), `choked` lb/s when choked.
inline easy::table1d turbine_table(double choked) {
  const double g = 1.4, crit = std::pow(2 / (g + 1), g / (g - 1));
  auto shape = [&](double pr) {
    const double r = std::fmax(1 / pr, crit);
    return std::sqrt(std::pow(r, 2 / g) - std::pow(r, (g + 1) / g));
  };
  std::vector<double> x, y;
  for (double pr = 1.0; pr <= 4.0 + 1e-9; pr += 0.05) {
    x.push_back(pr);
    y.push_back(choked * shape(pr) / shape(4.0));
  }
  return easy::table1d(x, y);
}

/// TOT: fan delivery [lb/s] against trunk gauge pressure [psf] and drive pressure P1 [psia], a
/// linear fan line from free delivery w_free·sqrt(s) to shut-off p_shut·s, s = (P1 − 14.7)/ds.
inline easy::table2d fan_table(double w_free, double p_shut, double ds) {
  std::vector<double> x, y, f;
  for (double psf = 0; psf <= 1000 + 1e-9; psf += 25) x.push_back(psf);
  for (double p = 15; p <= 75 + 1e-9; p += 2.5) y.push_back(p);
  for (double a : x)
    for (double b : y) {
      const double s = std::fmax(b - 14.7, 0.0) / ds;
      const double shut = p_shut * s;
      f.push_back(shut > 0 ? std::fmax(w_free / 60 * std::sqrt(s) * (1 - a / shut), 0.0) : 0.0);
    }
  return easy::table2d(x, y, f);
}

namespace detail {
/// The approach's (and the slide-out's) pitch reference: the flare law's weights are zero,
/// pit_sum passes pit_cmd.y and pit_lim does not limit it.
template <class System>
void pass_pitch_command(System& sys) {
  sys.template set_params<"flare">({.c1 = 0, .c2 = 0, .c3 = 0, .c4 = 0});
  sys.template set_params<"pit_sum">({.c1 = 1, .c2 = 1, .c3 = 0, .c4 = 0});
  sys.template set_params<"pit_lim">({.c1 = 1, .c2 = 0, .c3 = 90, .c4 = 1, .c5 = 0, .c6 = -90});
}

/// The autothrottle: PLA = pla_cmd.y + gain (v_ref - va.vt), held by pla_lim to the lever's
/// travel, 0 .. 100 deg (gain [deg per ft/s], v_ref the airspeed to hold [ft/s]; gain 0: pla_cmd.y
/// passes).
template <class System>
void hold_speed(System& sys, double gain, double v_ref) {
  sys.template set_params<"speed_hold">({.c1 = -gain, .c2 = 1, .c3 = 0, .c4 = gain * v_ref});
  sys.template set_params<"pla_lim">({.c1 = 1, .c2 = 0, .c3 = 100, .c4 = 1, .c5 = 0, .c6 = 0});
}
}  // namespace detail

/// Every parameter of the landing model from the data and the options.
inline void configure(landing_system& sys, const landing_data& d, const run_options& o) {
  validate(o);
  const auto& a = d.acls;
  using detail::number;
  jindivik::configure_flight(sys, d.flight);
  detail::set_weight(sys, o.weight);
  detail::set_wind(sys, o.wind);
  sys.set_parameter("gust.w20", o.turbulence * knot);
  int seed = o.seed;
  for (const char* n : {"n_u", "n_v", "n_w", "n_p"}) {
    sys.set_parameter(std::string(n) + ".seed", seed++);
    // calm: hold the (unused) noise for the whole run, so that it makes no discrete updates
    sys.set_parameter(std::string(n) + ".dt", o.turbulence > 0 ? noise_hold_time : 1e4);
  }
  // engine bleed air
  auto engine = sys.params<"eng">();
  engine.bleed_p_table = detail::table1d(a, "eng.bleed_p_table");
  engine.bleed_t_table = detail::table1d(a, "eng.bleed_t_table");
  sys.set_params<"eng">(engine);
  // air supply and trunk: numeric parameters by name, then the fan maps and the trunk geometry
  easy::apply_json_parameters(sys, a.at("parameters"), d.acls_file + ": parameters");
  auto fan = sys.params<"fan">();
  fan.wc = turbine_table(number(a, "fan_maps", "turbine_choked_flow", "lb/s"));
  fan.tot = fan_table(number(a, "fan_maps", "free_delivery", "lb/min"),
                      number(a, "fan_maps", "shutoff_pressure", "psfg"),
                      number(a, "fan_maps", "reference_drive", "psid"));
  sys.set_params<"fan">(fan);
  sys.set_params<"tk">(trunk_params(a, o.weight / d.run.weight));
  sys.set_params<"valve_cmd">({easy::time_function::constant(number(a, "fan_maps", "valve_opening", "deg"))});
  sys.set_params<"pt_abs">({.c1 = 1.0 / 144, .c2 = sys.input("p_amb")});
  sys.set_params<"pos">({.gain = 1, .upper = 1e9, .lower = -1e9, .limit_gain = 0});
  sys.set_params<"pos_y">({.gain = 1, .upper = 1e9, .lower = -1e9, .limit_gain = 0});
  detail::pass_pitch_command(sys);
  detail::hold_speed(sys, o.speed_hold_gain, o.approach_speed);
  // The final approach flies wings level: AR's ground-commanded course control banks to its 30 deg
  // reference for any course error beyond course_band (2 deg in flight), and in light turbulence
  // (W20 = 15 kt) those turn commands rolled the approach to 9-17 deg and 2-14 deg from the flare
  // on (against the 8 deg tip-clearance limit). With the band at 180 deg the command is always
  // "straight": the reference stays 0 and the heading is held by AR's yaw-rate integral terms.
  sys.set_input("course_band", 180.0);
  sys.set_params<"brake_cmd">({easy::time_function::constant(0)});  // run_landing ramps it after touchdown
  // the arresting gear's hardware comes with "parameters" (gear.*); its pendant is placed by
  // run_landing once the approach is trimmed (off: beyond the runway)
  auto gear = sys.params<"gear">();
  gear.pendant_x = off_pendant_x;
  sys.set_params<"gear">(gear);
}

namespace detail {
/// The airframe trim at the options' weight, speed and glide slope, then one trim of the closed
/// loop with the ACLS inflated from the system's current initial state (the airframe trim's
/// body velocities and attitude written over it). Does not apply the result.
inline auto trim_approach_once(landing_system& sys, const landing_data& d, const run_options& o,
                               std::size_t max_iterations, jindivik::flight_point& fp) {
  easy::system<jindivik::airframe_model> air;
  jindivik::load(air, d.flight);
  set_weight(air, o.weight);
  const double gamma = -std::asin(o.sink_rate / o.approach_speed) * easy::deg_per_rad;
  fp = jindivik::trim_airframe(air, o.approach_speed, o.approach_height, gamma);
  set_weight(sys, o.weight);
  set_wind(sys, o.wind);
  sys.set_params<"pit_cmd">({easy::time_function::constant(fp.pit)});
  pass_pitch_command(sys);
  sys.set_params<"pla_cmd">({easy::time_function::constant(fp.pla)});
  hold_speed(sys, 0.0, o.approach_speed);  // the trim flies the airframe trim's power (trim_approach then closes the autothrottle)
  sys.set_initial("rb.u", fp.u);
  sys.set_initial("rb.w", fp.w);
  sys.set_initial("rb.pit", fp.pit);
  sys.set_initial("rb.z", -o.approach_height);
  sys.set_input("de_trim", fp.de);
  // The airframe trim is air-relative, the rigid body's velocities are inertial (aero_variables:
  // u_air = u - uw): start from the airframe trim moved by the body-axis wind at the approach
  // height. From the air-relative velocities themselves, 19 kt of headwind was enough for the
  // closed-loop trim to converge to a spurious steady state (alpha -0.6 deg, trim elevator
  // 196 deg) from which the landing looped the aircraft before touchdown.
  {
    const auto x0 = sys.initial_state();
    sys.set_initial("rb.u", fp.u + sys.value("wind.ut", x0, 0));
    sys.set_initial("rb.w", fp.w + sys.value("wind.wt", x0, 0));
  }
  easy::trim_spec spec;
  spec.hold("rb.z", -o.approach_height)
      .derivative("rb.z", o.sink_rate)
      .hold("rb.yaw", 0.0)
      .unsteady("rb.yaw")
      .hold("pos.x", 0.0)
      .unsteady("pos.x")
      .free("de_trim", fp.de, -20.0, 20.0);  // the airframe trim's elevator travel (jindivik::trim_airframe)
  auto r = easy::trim(sys, spec, {.tolerance = 1e-7, .max_iterations = max_iterations});
  // A steady state away from the approach (another airspeed or angle of attack than the
  // airframe's trim: the pitch and power commands are the airframe trim's, so the closed loop
  // must fly it) is not the approach asked for: reported as not converged.
  if (r.converged) {
    const double vt = sys.value("va.vt", r.x, 0), alpha = sys.value("va.alpha", r.x, 0);
    const double alpha_fp = std::atan2(fp.w, fp.u) * easy::deg_per_rad;
    if (std::abs(vt - o.approach_speed) > 0.01 * o.approach_speed || std::abs(alpha - alpha_fp) > 0.5) {
      r.converged = false;
      r.message = "a steady state away from the approach (airspeed " + easy::detail::format_number(vt) +
                  " ft/s, alpha " + easy::detail::format_number(alpha) + " deg; the airframe trim: " +
                  easy::detail::format_number(o.approach_speed) + " ft/s, " + easy::detail::format_number(alpha_fp) +
                  " deg)";
    }
  }
  return r;
}

/// Throws easy::trim_error "landing::trim_approach: no steady approach <where>: <the trim's
/// message and residuals>" unless r converged.
template <class Result>
void require_trimmed(const Result& r, const std::string& where) {
  try {
    r.require_converged();
  } catch (const easy::trim_error& e) {
    throw easy::trim_error("landing::trim_approach: no steady approach " + where + ": " + e.what());
  }
}

inline std::string approach_text(const run_options& o) {
  using easy::detail::format_number;
  return "weight " + format_number(o.weight) + " lb, approach speed " + format_number(o.approach_speed) +
         " ft/s, sink rate " + format_number(o.sink_rate) + " ft/s, headwind " + format_number(o.wind) + " kt";
}
}  // namespace detail

/// The highest angle of attack the airframe data allow [deg]: where the linear lift of
/// jindivik.json (CL = -(cz_0 + cz_alpha·alpha), stability axes) reaches run.cl_max, the
/// maximum lift coefficient the flight data's stall speed was estimated from.
inline double max_alpha(const landing_data& d) {
  const auto& p = d.flight.at("parameters");
  const double cz0 = easy::json_number(p.at("ol.cz_0"), "value", "jindivik data: parameters.ol.cz_0");
  const double cza = easy::json_number(p.at("ol.cz_alpha"), "value", "jindivik data: parameters.ol.cz_alpha");
  return (detail::number(d.acls, "run", "cl_max", "-") + cz0) / -cza * easy::deg_per_rad;
}

/// Refuses, before any trim or run, an approach the airframe cannot fly or the flare cannot land:
/// throws easy::data_error "landing::check_envelope: <the approach>: <the physical reason>".
///   - the approach speed: the lift coefficient the glide slope needs at the weight,
///     CL = W cos(gamma) / (q S) (thrust's share neglected, under 1 % of the lift), and the angle
///     of attack it takes on the airframe's linear lift curve, must stay at or below the
///     airframe's max_alpha (run.cl_max): below the stall speed the airframe data do not hold;
///   - the sink rate: the glide slope must be one the airframe flies in a steady state with
///     power at or above idle: the trim of the bare airframe on idle thrust at the approach
///     speed (its glide angle free) gives the steepest steady descent at that speed and weight;
///     a steeper one needs negative thrust, and the approach trim fails;
///   - the flare: flare_height above the approach's c.g. height at touchdown is checked by
///     run_landing (it needs the trimmed trunk).
inline void check_envelope(const landing_data& d, const run_options& o) {
  auto format_number = [](double v) {  // one decimal: the messages' numbers are estimates
    char b[32];
    std::snprintf(b, sizeof b, "%.1f", v);
    return std::string(b);
  };
  const std::string where = "landing::check_envelope: " + detail::approach_text(o) + ": ";
  const auto& f = d.flight;
  const double rho = easy::json_number(f.at("flight_condition").at("air_density"), "value",
                                       "jindivik data: flight_condition.air_density");
  const double area = easy::json_number(f.at("parameters").at("wing_area"), "value", "jindivik data: parameters.wing_area");
  const auto& p = f.at("parameters");
  const double cz0 = easy::json_number(p.at("ol.cz_0"), "value", "jindivik data: parameters.ol.cz_0");
  const double cza = easy::json_number(p.at("ol.cz_alpha"), "value", "jindivik data: parameters.ol.cz_alpha");
  const double cl_max = detail::number(d.acls, "run", "cl_max", "-");
  const double cos_gamma = std::sqrt(1 - std::pow(o.sink_rate / o.approach_speed, 2));
  const double lift = o.weight * cos_gamma;
  const double cl = lift / (0.5 * rho * o.approach_speed * o.approach_speed * area);
  const double alpha = (cl + cz0) / -cza * easy::deg_per_rad, alpha_max = max_alpha(d);
  if (alpha > alpha_max) {
    const double v_min = std::sqrt(2 * lift / (rho * area * cl_max));
    throw easy::data_error(where + "an approach speed of " + format_number(o.approach_speed) + " ft/s needs " +
                           format_number(alpha) + " deg angle of attack (CL " + easy::detail::format_number(std::round(cl * 100) / 100) +
                           "); the highest the airframe data allow is " + format_number(alpha_max) +
                           " deg (CL " + easy::detail::format_number(cl_max) + ", run.cl_max), reached at " +
                           format_number(v_min) + " ft/s at this weight: the approach speed must be at least that");
  }
  // The flare's margin: it raises the lift coefficient (the sink it takes out at constant speed,
  // and the airspeed the shear takes away), by 15-20 % in the runs measured; below 1.1 times the
  // stall speed (CL above 1/1.1^2 = 83 % of CLmax) the pitch reference saturates, the flare runs
  // out of angle of attack and the aircraft touches down tail-first and hard (165 ft/s at
  // 3,197 lb: 9.6 ft/s, 10.3 deg, 5.0 g).
  const double v_stall = std::sqrt(2 * lift / (rho * area * cl_max)), margin = 1.1;
  if (o.approach_speed < margin * v_stall)
    throw easy::data_error(where + "an approach speed of " + format_number(o.approach_speed) +
                           " ft/s is below 1.1 times the stall speed (" + format_number(v_stall) +
                           " ft/s at this weight, CL " + easy::detail::format_number(cl_max) +
                           "): the flare would run out of angle of attack; the approach speed must be at least " +
                           format_number(margin * v_stall) + " ft/s");
  // the steepest steady glide on idle thrust at the approach speed
  easy::system<jindivik::airframe_model> air;
  jindivik::load(air, f);
  detail::set_weight(air, o.weight);
  const double a0 = alpha * easy::rad_per_deg;
  air.set_initial("rb.u", o.approach_speed * std::cos(a0));
  air.set_initial("rb.w", o.approach_speed * std::sin(a0));
  air.set_initial("rb.pit", alpha - 3);
  air.set_initial("rb.z", -o.approach_height);
  air.set_input("pla", 0.0);
  easy::trim_spec spec;
  spec.hold("rb.z", -o.approach_height)
      .unsteady("rb.z")
      .hold("rb.yaw", 0.0)
      .unsteady("rb.yaw")
      .free("de", -2.0, -20.0, 20.0)
      .output("va.vt", o.approach_speed);
  const auto r = easy::trim(air, spec);
  if (!r.converged) throw easy::data_error(where + "no steady idle-thrust glide at this speed and weight: " + r.message);
  r.apply(air);
  const auto& x = air.initial_state();
  auto dx = x;
  air(x, dx, 0.0);
  const double idle_sink = dx[static_cast<Eigen::Index>(air.state_index("rb.z"))];
  if (o.sink_rate > idle_sink) {
    auto slope = [&](double sink) { return format_number(std::asin(sink / o.approach_speed) * easy::deg_per_rad); };
    throw easy::data_error(where + "a sink rate of " + format_number(o.sink_rate) + " ft/s (glide slope " +
                           slope(o.sink_rate) + " deg) needs less than idle thrust: on idle the airframe's steepest steady glide at " +
                           format_number(o.approach_speed) + " ft/s is " + format_number(idle_sink) + " ft/s (" +
                           slope(idle_sink) + " deg)");
  }
}

/// The trimmed approach: the bare airframe on the glide slope (jindivik::trim_airframe), then the
/// closed loop with the ACLS inflated (air supply and trunk pressures steady, out of ground
/// contact), its trim elevator free (within ±20 deg), from the airframe trim's velocities moved
/// by the wind at the approach height; a closed-loop point more than 1 % in airspeed or 0.5 deg
/// in angle of attack from the airframe trim counts as not converged (a spurious steady state;
/// docs/landing.md, "The approach trim in wind"). Returns the airframe trim.
///
/// The closed-loop trim starts from fixed guesses of the air supply and trunk pressures; they
/// are near the steady state of the data file's approach ("run" of jindivik_acls.json) but not
/// of every dispersed one (landing_dispersion: 13 of 40 failed from them). When they do not
/// converge, the trim continues from the data file's approach: weight, approach speed, sink rate,
/// headwind, the trunk's tk.cd_jet and its weight-scaled relief valves move from its values to the requested ones in steps (4 at first, halved where
/// one does not converge, at most 64), each trim starting from the previous steady state.
/// Throws easy::trim_error naming the approach and how far the continuation came if it stalls.
inline jindivik::flight_point trim_approach(landing_system& sys, const landing_data& d, const run_options& o) {
  check_envelope(d, o);
  jindivik::set_turbulence(sys, 0);
  sys.set_initial("duct.p1", 40);
  sys.set_initial("valve.p1", 35);
  sys.set_initial("fan.p1", 30);
  sys.set_initial("tk.pt", 100);
  sys.set_initial("tk.pc", 20);
  jindivik::flight_point fp;
  const auto start = sys.initial_state();
  auto r = detail::trim_approach_once(sys, d, o, 40, fp);
  const auto& n = d.run;
  const bool nominal = o.weight == n.weight && o.approach_speed == n.approach_speed &&
                       o.sink_rate == n.sink_rate && o.wind == n.wind;
  if (!r.converged && !nominal) {
    auto at = [&](double s) {
      auto m = o;
      m.weight = n.weight + s * (o.weight - n.weight);
      m.approach_speed = n.approach_speed + s * (o.approach_speed - n.approach_speed);
      m.sink_rate = n.sink_rate + s * (o.sink_rate - n.sink_rate);
      m.wind = n.wind + s * (o.wind - n.wind);
      return s >= 1 ? o : m;
    };
    // the trunk's jet discharge coefficient (landing_dispersion disperses it) and its relief
    // valves (set for the landing weight, trunk_params) too: the continuation starts from the data
    // file's trunk, whose approach converges from the fixed guesses
    const double cd_jet = sys.parameter("tk.cd_jet"), cd_jet_data = detail::number(d.acls, "trunk", "cd_jet", "-");
    const auto trunk = sys.params<"tk">();
    auto set_trunk = [&](double s) {
      auto p = trunk;
      if (s < 1) {
        const auto q = trunk_params(d.acls, at(s).weight / n.weight);
        p.relief_pressure = q.relief_pressure;
        p.relief_area = q.relief_area;
        p.cushion_relief_pressure = q.cushion_relief_pressure;
        p.cushion_relief_area = q.cushion_relief_area;
        p.cd_jet = cd_jet_data + s * (cd_jet - cd_jet_data);
      }
      sys.set_params<"tk">(p);
    };
    sys.set_initial_state(start);
    set_trunk(0);
    auto last = detail::trim_approach_once(sys, d, at(0), 100, fp);
    detail::require_trimmed(last, "at the data file's " + detail::approach_text(at(0)) +
                                      " (the continuation's start)");
    double done = 0, step = 0.25;
    while (done < 1) {
      const double next = std::min(1.0, done + step);
      last.apply(sys);
      set_trunk(next);
      r = detail::trim_approach_once(sys, d, at(next), 100, fp);
      if (r.converged) {
        done = next;
        last = r;
        step = std::min(0.25, 2 * step);
      } else if ((step /= 2) < 1.0 / 64) {
        detail::require_trimmed(r, "at " + detail::approach_text(o) +
                                       ": the continuation from the data file's approach stalled at " +
                                       detail::approach_text(at(done)) + " and its next step");
      }
    }
  }
  detail::require_trimmed(r, "at " + detail::approach_text(o));
  r.apply(sys);
  // the autothrottle holds the trimmed airspeed: at it, its output is the trim's power lever, so
  // the approach stays the steady state just found
  detail::hold_speed(sys, o.speed_hold_gain, sys.value("va.vt", sys.initial_state(), 0));
  jindivik::set_turbulence(sys, o.turbulence > 0 ? 1 : 0);
  return fp;
}

/// The signals the example records (and the test's energy bookkeeping uses); with arrestment,
/// the gear's loads and energy too.
inline std::vector<std::string> recorded_signals(bool arrestment = false) {
  std::vector<std::string> s{"rb.h",      "pos.fo",    "rb.xd",     "rb.zd",     "va.vt",     "va.alpha", "rb.pit",
          "rb.rol",    "rb.yaw",    "pit_cmd.y", "pit_lim.fo", "de.fo",     "eng.thrust", "ol.wdot", "ol.udot",
          "dl.vdot",   "ol.ty",     "dl.tx",     "dl.tz",     "rb.u",      "rb.v",     "rb.w",
          "rb.p",      "rb.q",      "rb.r",      "tk.pt",     "tk.pc",     "fan.p1",   "eng.p_bleed",
          "fan.w3",    "tk.w_jet",  "tk.w_leak", "tk.w_perf", "tk.a_fp",   "tk.a_c",   "tk.lift",
          "tk.fx",     "tk.fy",     "tk.fz",     "tk.mx",     "tk.my",     "tk.mz",    "tk.vt_rate",
          "tk.vc_rate", "tk.p_damping", "tk.p_bottom", "tk.f_bottom", "wind.ut",  "wind.wt"};
  if (arrestment)
    for (const char* n : {"gear.fx", "gear.fy", "gear.fz", "gear.tx", "gear.ty", "gear.tz", "gear.hook_load",
                          "gear.energy_absorbed", "gear.hook_to_pendant"})
      s.emplace_back(n);
  return s;
}

/// The c.g. height at first trunk contact [ft] at pitch `pitch` [deg], wings level, from the
/// trunk component itself: the height at which TK's footprint area tk.a_fp first exceeds the
/// touchdown event's 1e-4 ft², found by bisection (to 1e-9 ft) on the system's initial state (the
/// trimmed approach: its trunk pressures set the free trunk's shape).
inline double touchdown_height(const landing_system& sys, double pitch) {
  auto x = sys.initial_state();
  x[static_cast<Eigen::Index>(sys.state_index("rb.pit"))] = pitch;
  x[static_cast<Eigen::Index>(sys.state_index("rb.rol"))] = 0;
  const auto iz = static_cast<Eigen::Index>(sys.state_index("rb.z"));
  auto contact = [&](double h) {
    x[iz] = -h;
    return sys.value("tk.a_fp", x, 0.0) > 1e-4;
  };
  // down from 50 ft in 0.1 ft steps to the first contact (further down the trunk would be crushed)
  double hi = 50, lo = hi;
  while (!contact(lo)) {
    hi = lo;
    if ((lo -= 0.1) < 0)
      throw easy::data_error("landing::touchdown_height: the trunk touches the runway at no c.g. height in [0, 50] ft at pitch " +
                             easy::detail::format_number(pitch) + " deg");
  }
  while (hi - lo > 1e-9) (contact(0.5 * (lo + hi)) ? lo : hi) = 0.5 * (lo + hi);
  return hi;
}

/// The flight state where the flare engages (its law starts from it, so that the pitch reference
/// is continuous there).
struct flare_entry {
  double sink = 0;      ///< rb.zd, down positive [ft/s]
  double airspeed = 0;  ///< va.vt [ft/s]
  double alpha = 0;     ///< va.alpha [deg]
};

/// The airframe's zero-lift angle of attack [deg]: CL = -(cz_0 + cz_alpha·alpha) = 0 (jindivik.json).
inline double zero_lift_alpha(const landing_data& d) {
  const auto& p = d.flight.at("parameters");
  const double cz0 = easy::json_number(p.at("ol.cz_0"), "value", "jindivik data: parameters.ol.cz_0");
  const double cza = easy::json_number(p.at("ol.cz_alpha"), "value", "jindivik data: parameters.ol.cz_alpha");
  return -cz0 / cza * easy::deg_per_rad;
}

/// The flare's law: a sink-rate command that falls linearly with the c.g. height h, from the
/// sink s_f at the engagement (height h_f, airspeed V_f, angle of attack alpha_f) to r·s_f at the
/// touchdown height h_td,
///   s_cmd(h) = a + b h = s_f (r + (1 - r)(h - h_td)/(h_f - h_td)),
/// flown as the path it defines, dh/dt = -s_cmd(h) (an exponential flare, h_p(t) + a/b =
/// (h_f + a/b) exp(-b (t - t_f)); a straight line when r = 1), with the pitch reference [rad, ft/s]
///   theta_ref = theta_trim + (s_f - s_p)/V_f + K (s - s_p) + K_h (h_p - h) + K_v (V_f - V),
///   K = k_s / V_f,  K_h = k_h / V_f,  K_v = 2 (alpha_f - alpha_0) (1 + e_ap) / V_f,
/// s_p = s_cmd(h_p(t)) the path's sink: the feedforward of the path change (dgamma = dtheta at
/// constant angle of attack: a sink change ds = V dgamma), the sink error's feedback, the height
/// error's (the integral of the sink error: h_p - h = the integral of s - s_p, so that a steady
/// sink error does not stay), and the lift compensation (the flare keeps its power, but the
/// headwind falls off in the shear near the runway: at the airspeed V the lift
/// CL_alpha (alpha - alpha_0) q S is held by dalpha = 2 (alpha - alpha_0) dV/V, and the pitch
/// autopilot, proportional in attitude, holds that dalpha only with an attitude error e_ap dalpha,
/// which the reference adds; attitude_error). Every term is zero
/// at the engagement: the reference is continuous there. The parts that depend on the state go
/// to `flare` (MC: c1·rb.zd + c2·rb.h + c3·va.vt + c4), the path's to pit_cmd (a table of time,
/// every `table_step` s to `duration` s after the engagement, then held); pit_sum adds them.
/// Loop analysis: docs/landing.md, "Flare and touchdown".
struct flare_law {
  double t_flare = 0;          ///< engagement time [s]
  double h_flare = 0, h_td = 0;  ///< c.g. heights at the engagement and at first trunk contact [ft]
  double sink = 0, airspeed = 0, alpha = 0;  ///< s_f [ft/s], V_f [ft/s], alpha_f [deg] at the engagement
  double pitch_trim = 0;       ///< theta_trim [deg]
  double alpha_zero_lift = 0;  ///< alpha_0 [deg]
  double ratio = 1;            ///< r [-]
  double sink_gain = 1;        ///< k_s [-]
  double height_gain = 1;      ///< k_h [1/s]
  /// the pitch autopilot's steady attitude error per degree of angle of attack held [deg/deg]:
  /// AP's elevator demand k_attitude (theta - theta_ref) must hold the pitching moment,
  /// d(eta) = -(cm_alpha/cm_de) d(alpha), so theta - theta_ref = -(cm_alpha/cm_de)/k_attitude d(alpha)
  double attitude_error = 0;

  [[nodiscard]] double b() const { return sink * (1 - ratio) / (h_flare - h_td); }  // 1/s
  [[nodiscard]] double a() const { return sink * ratio - b() * h_td; }              // ft/s
  /// The path's height h_p at time t [ft].
  [[nodiscard]] double path_height(double t) const {
    const double tau = t - t_flare, bb = b();
    return bb > 0 ? -a() / bb + (h_flare + a() / bb) * std::exp(-bb * tau) : h_flare - sink * tau;
  }
  /// The path's time from the engagement to the touchdown height [s].
  [[nodiscard]] double path_duration() const {
    const double bb = b();
    return bb > 0 ? std::log((h_flare + a() / bb) / (h_td + a() / bb)) / bb : (h_flare - h_td) / sink;
  }
  [[nodiscard]] easy::weighted_sum<>::params state_weights() const {
    const double f = easy::deg_per_rad / airspeed;                    // deg per ft/s
    const double kv = 2 * (alpha - alpha_zero_lift) / airspeed * (1 + attitude_error);  // deg per ft/s
    return {.c1 = sink_gain * f, .c2 = -height_gain * f, .c3 = -kv, .c4 = kv * airspeed};
  }
  /// pit_cmd's table: theta_trim + (s_f - s_p)/V_f - K s_p + K_h h_p [deg].
  [[nodiscard]] easy::time_function path_reference(double duration, double table_step = 0.05) const {
    const double f = easy::deg_per_rad / airspeed;
    std::vector<double> t, v;
    for (double tau = 0; tau <= duration + 1e-9; tau += table_step) {
      const double hp = path_height(t_flare + tau), sp = a() + b() * hp;
      t.push_back(t_flare + tau);
      v.push_back(pitch_trim + f * (sink - sp) - sink_gain * f * sp + height_gain * f * hp);
    }
    return easy::time_function::table(std::move(t), std::move(v));
  }
};

/// The brake schedule's steps: brake_cmd.y rises from 0 to 1 over brake_ramp_time, and each of its
/// brake_steps levels k/brake_steps raises tk.friction to mu_roll + (mu_brake - mu_roll)·k/brake_steps.
inline constexpr int brake_steps = 10;

/// The footprint friction coefficient after the k-th brake step [-].
inline double brake_step_friction(double mu_roll, double mu_brake, int k) {
  return mu_roll + (mu_brake - mu_roll) * k / brake_steps;
}

/// The threshold: where the trimmed glide path (the system's initial state) passes 50 ft [ft of
/// runway x, x = 0 at the start].
inline double threshold_x(const landing_system& sys, const run_options& o) {
  const auto& x0 = sys.initial_state();
  return (o.approach_height - 50) * sys.value("rb.xd", x0, 0) / sys.value("rb.zd", x0, 0);
}

struct landing_run {
  easy::simulation_result<landing_system::state_type> sim;  ///< a failed run: what it recorded
  landing_summary summary;
  std::string failure{};  ///< why the run ended early ("" when it did not)
};

/// The phases as events of one stiff run (easy::bdf by default; rosenbrock4 for comparison) from
/// the trimmed approach; the summary.
template <easy::compiled_integrators Compiled = easy::compile_only<easy::integrator::bdf>>  // build time: bdf only
inline landing_run run_landing(landing_system& sys, const landing_data& d, const run_options& o,
                               const jindivik::flight_point& fp, double print_interval = 0.01,
                               easy::integrator method = easy::integrator::bdf) {
  const double h_td = touchdown_height(sys, o.touchdown_pitch);
  if (!(o.flare_height > h_td + 1))
    throw easy::data_error("landing::run_landing: option flare_height = " + easy::detail::format_number(o.flare_height) +
                           ": must be at least 1 ft above the c.g. height at first trunk contact, " +
                           easy::detail::format_number(h_td) + " ft at the touchdown pitch");
  const double alpha_0 = zero_lift_alpha(d);
  const double mu_roll = sys.parameter("tk.friction");
  std::vector<easy::state_event> events{
      {.signal = "rb.h", .direction = easy::crossing::falling, .level = o.flare_height, .name = "flare"},
      {.signal = "tk.a_fp", .direction = easy::crossing::rising, .level = 1e-4, .name = "touchdown"},
      {.signal = "rb.xd", .direction = easy::crossing::falling, .level = o.stop_speed, .terminal = true,
       .name = "stop"}};
  for (int k = 1; k <= brake_steps; ++k)
    events.push_back({.signal = "brake_cmd.y", .direction = easy::crossing::rising,
                      .level = (k - 0.5) / brake_steps, .name = "brake"});
  if (o.arrestment) {
    auto gear = sys.params<"gear">();
    gear.pendant_x = threshold_x(sys, o) + o.pendant_distance;
    sys.set_params<"gear">(gear);
    events.push_back({.signal = "gear.hook_to_pendant", .direction = easy::crossing::falling, .level = 0,
                      .name = "engage"});
  }
  bool flared = false, touched = false;
  int braked = 0;
  std::vector<easy::event_record> seen;  // the events so far, for a run that ends early
  auto handler = [&](const easy::event_record& e, landing_system& s, auto& x) {
    seen.push_back(e);
    if (e.name == "flare" && !flared && !touched) {
      flared = true;
      const flare_law law{.t_flare = e.time, .h_flare = s.value("rb.h", x, e.time), .h_td = h_td,
                          .sink = s.value("rb.zd", x, e.time), .airspeed = s.value("va.vt", x, e.time),
                          .alpha = s.value("va.alpha", x, e.time), .pitch_trim = fp.pit, .alpha_zero_lift = alpha_0,
                          .ratio = o.touchdown_sink_ratio, .sink_gain = o.flare_gain, .height_gain = o.flare_height_gain,
                          .attitude_error = s.parameter("ol.cm_alpha") / s.parameter("ol.cm_de") / s.parameter("ap.k_attitude")};
      s.set_params<"flare">(law.state_weights());
      s.set_params<"pit_cmd">({law.path_reference(2 * law.path_duration() + 5)});
      // the limits, widened to hold the trim pitch: no jump at the engagement
      s.set_params<"pit_lim">({.c1 = 1, .c2 = 0, .c3 = std::max(o.flare_pitch_max, fp.pit), .c4 = 1, .c5 = 0,
                               .c6 = std::min(o.flare_pitch_min, fp.pit)});
    } else if (e.name == "touchdown" && !touched) {
      touched = true;
      // the pitch reference from its value at contact to the ground attitude, the power to idle,
      // and the brake schedule
      const double pit_ref = s.value("pit_lim.fo", x, e.time);
      s.set_params<"pit_cmd">({easy::time_function::table({e.time, e.time + o.derotation_time, e.time + 1e4},
                                                          {pit_ref, o.ground_pitch, o.ground_pitch})});
      detail::pass_pitch_command(s);
      s.set_params<"pla_cmd">({easy::time_function::constant(o.idle_pla)});
      detail::hold_speed(s, 0.0, o.approach_speed);
      const double t_on = e.time + o.brake_delay;
      s.set_params<"brake_cmd">(
          {easy::time_function::table({t_on, t_on + o.brake_ramp_time, t_on + 1e4}, {0.0, 1.0, 1.0})});
    } else if (e.name == "brake" && braked < brake_steps) {
      s.set_parameter("tk.friction", brake_step_friction(mu_roll, o.brake_friction, ++braked));
    }
    return easy::event_action::proceed;
  };
  landing_run out;
  // A run that ends early (simulation_failure: a non-finite value, no progress; fatal_error: a
  // component outside its range) keeps what it recorded: the rows so far (for a fatal_error,
  // copied row by row through on_row, as the run's own history is lost with the exception).
  easy::time_history rows;
  easy::row_sink keep{[](void* c, const easy::time_history& h) {
                        auto& r = *static_cast<easy::time_history*>(c);
                        if (r.columns() == 0) r = easy::time_history(h.names(), h.units());
                        std::vector<double> row(h.columns());
                        for (std::size_t k = 0; k < row.size(); ++k) row[k] = h.column(k).back();
                        r.append(h.time().back(), row);
                      },
                      &rows};
  try {
    out.sim = easy::simulate<Compiled>(
        sys,
        {.t1 = o.t_max, .method = method, .dt = 1e-3, .rtol = 1e-6, .atol = 1e-6,
         .max_dt = 0.05, .print_interval = print_interval, .record = recorded_signals(o.arrestment), .events = events,
         .event_tol = 1e-8, .on_row = keep},
        handler);
  } catch (const easy::simulation_failure& f) {
    out.sim.history = f.history();
    out.sim.final_time = f.last_time();
    out.sim.events = seen;
    out.failure = f.what();
  } catch (const easy::fatal_error& f) {
    out.sim.history = std::move(rows);
    out.sim.final_time = out.sim.history.rows() > 0 ? out.sim.history.time().back() : 0.0;
    out.sim.events = seen;
    out.failure = std::string("the model left its range: ") + f.what();
  }
  out.summary = summarize(out.sim.history, out.sim.events, d.limits, o.arrestment,
                          o.arrestment ? sys.parameter("gear.pendant_x") : NAN, out.failure);
  return out;
}

}  // namespace landing
