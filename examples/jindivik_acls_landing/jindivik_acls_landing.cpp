// The Jindivik ACLS landing: trimmed approach on a glide slope, flare, touchdown on the air
// cushion (first trunk contact), slide-out with runway friction (and, with --arrestment on, the
// hook caught by the arresting gear AS), stop; one easy::bdf run with
// the phase changes as state events. Prints the landing summary; writes
// jindivik_acls_landing.csv and jindivik_acls_landing.png. Run with --help for the options.
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <string>
#include <vector>

#include "easy/analysis/plot.hpp"
#include "landing_setup.hpp"

namespace {

const char* usage =
    "usage: jindivik_acls_landing [options]\n"
    "  --sink-rate FT_S        approach sink rate on the glide slope, ft/s (0 .. 30)\n"
    "  --approach-speed FT_S   approach airspeed, ft/s (120 .. 300)\n"
    "  --weight LB             landing weight, lb (2400 .. 3650)\n"
    "  --wind KT               headwind at 50 ft, kt (-10 .. 40; negative: tailwind)\n"
    "  --turbulence KT         Dryden W20 (MIL-F-8785C), kt (0 calm, 15 light, 30 moderate)\n"
    "  --seed N                first seed of the four white noises (>= 1)\n"
    "  --arrestment on|off     arresting gear AS: the hook catches a pendant across the runway\n"
    "  --pendant-distance FT   pendant beyond the threshold (the glide path's 50 ft point), ft (0 .. 10000]\n"
    "  --data PATH             ACLS data and run defaults (default: data/jindivik_acls.json)\n"
    "  --flight-data PATH      airframe data (default: examples/jindivik_flight/data/jindivik.json)\n"
    "  --output PREFIX         output files PREFIX.csv, PREFIX.png (default: jindivik_acls_landing)\n"
    "  --help                  this text\n"
    "Defaults of the first nine come from the \"run\" section of the ACLS data file.\n";

double parse_number(const std::string& option, const char* text) {
  char* end = nullptr;
  const double v = std::strtod(text, &end);
  if (end == text || *end != '\0')
    throw easy::data_error("jindivik_acls_landing: option " + option + ": '" + text + "' is not a number");
  return v;
}

}  // namespace

int main(int argc, char** argv) try {
  std::string acls_path = JINDIVIK_ACLS_DATA, flight_path = JINDIVIK_DATA, prefix = "jindivik_acls_landing";
  std::vector<std::pair<std::string, std::string>> given;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--help" || a == "-h") {
      std::printf("%s", usage);
      return 0;
    }
    if (a.rfind("--", 0) != 0 || i + 1 >= argc)
      throw easy::data_error("jindivik_acls_landing: unknown or incomplete option '" + a + "' (see --help)");
    const std::string v = argv[++i];
    if (a == "--data") acls_path = v;
    else if (a == "--flight-data") flight_path = v;
    else if (a == "--output") prefix = v;
    else given.emplace_back(a, v);
  }
  auto data = landing::read_data(flight_path, acls_path);
  auto o = data.run;  // a copy: trim_approach continues from the data file's approach (data.run) to this one
  for (const auto& [a, v] : given) {
    if (a == "--sink-rate") o.sink_rate = parse_number(a, v.c_str());
    else if (a == "--approach-speed") o.approach_speed = parse_number(a, v.c_str());
    else if (a == "--weight") o.weight = parse_number(a, v.c_str());
    else if (a == "--wind") o.wind = parse_number(a, v.c_str());
    else if (a == "--turbulence") o.turbulence = parse_number(a, v.c_str());
    else if (a == "--seed") o.seed = static_cast<int>(parse_number(a, v.c_str()));
    else if (a == "--arrestment") {
      if (v != "on" && v != "off")
        throw easy::data_error("jindivik_acls_landing: option --arrestment: '" + v + "' must be on or off");
      o.arrestment = v == "on";
    } else if (a == "--pendant-distance") {
      o.pendant_distance = parse_number(a, v.c_str());
    } else {
      throw easy::data_error("jindivik_acls_landing: unknown option '" + a + "' (see --help)");
    }
  }
  landing::validate(o);

  landing::landing_system sys;
  landing::configure(sys, data, o);
  const auto fp = landing::trim_approach(sys, data, o);
  const auto& x0 = sys.initial_state();
  std::printf("Jindivik ACLS landing: %.0f lb, approach %.1f ft/s (%.1f kt) at %.1f ft/s sink from %.0f ft,\n"
              "  headwind %.1f kt at 50 ft, turbulence W20 = %.0f kt (seed %d)\n",
              o.weight, o.approach_speed, o.approach_speed / landing::knot, o.sink_rate, o.approach_height,
              o.wind, o.turbulence, o.seed);
  std::printf("trimmed approach: pitch %.2f deg, alpha %.2f deg, PLA %.1f deg, trim elevator %.2f deg;\n"
              "  ACLS inflated: bleed %.1f psia, fan drive %.1f psia, fan flow %.1f lb/min, trunk %.1f psfg\n",
              fp.pit, sys.value("va.alpha", x0, 0), fp.pla, sys.input("de_trim"), sys.value("eng.p_bleed", x0, 0),
              sys.value("fan.p1", x0, 0), sys.value("fan.w3", x0, 0), sys.value("tk.pt", x0, 0));

  const auto run = landing::run_landing(sys, data, o, fp);
  const auto& s = run.summary;
  const auto& sim = run.sim;
  std::printf("\nLANDING SUMMARY\n");
  std::printf("  flare at            %8.2f s\n", s.t_flare);
  std::printf("  touchdown at        %8.2f s   airspeed %.1f ft/s (%.1f kt), ground speed %.1f ft/s\n",
              s.t_touchdown, s.touchdown_airspeed, s.touchdown_airspeed / landing::knot, s.touchdown_ground_speed);
  std::printf("  touchdown sink rate %8.2f ft/s\n", s.touchdown_sink_rate);
  std::printf("  touchdown attitude  pitch %.2f deg, roll %.2f deg\n", s.touchdown_pitch, s.touchdown_roll);
  std::printf("  peak load factor    %8.2f g (after touchdown)\n", s.peak_load_factor);
  std::printf("  peak trunk pressure %8.1f psfg, peak cushion pressure %.1f psfg\n", s.peak_trunk_pressure,
              s.peak_cushion_pressure);
  std::printf("  slide-out           %8.0f ft in %.1f s; stopping distance from 50 ft %.0f ft\n",
              s.slide_out_distance, s.t_stop - s.t_touchdown, s.stopping_distance);
  std::printf("  attitude over run   pitch %.2f .. %.2f deg, |roll| <= %.2f deg\n", s.pitch_min, s.pitch_max,
              s.roll_max);
  if (o.arrestment) {
    std::printf("  arrestment          pendant at runway x %.0f ft (%.0f ft beyond the threshold)\n", s.pendant_x,
                o.pendant_distance);
    if (!std::isnan(s.t_engage))
      std::printf("  hook engaged at     %8.2f s   ground speed %.1f ft/s (%.1f kt); peak hook load %.0f lb (%.2f W)\n"
                  "  arrestment runout   %8.0f ft to the stop; energy taken by the gear %.4g ft*lb\n",
                  s.t_engage, s.engage_speed, s.engage_speed / landing::knot, s.peak_hook_load,
                  s.peak_hook_load / o.weight, s.arrest_runout, s.arrest_energy);
  }
  if (s.exceedances.empty()) {
    std::printf("  limits              none exceeded\n");
  } else {
    for (const auto& e : s.exceedances) std::printf("  LIMIT EXCEEDED      %s\n", e.c_str());
  }
  std::printf("integration: bdf, %zu steps (%zu rejected), %zu RHS, %zu Jacobians, %zu restarts\n",
              sim.steps, sim.rejected_steps, sim.rhs_evaluations, sim.jacobian_evaluations, sim.restarts);

  // CSV of the recording plus the load factor; the plots
  const auto& h = sim.history;
  auto names = h.names();
  auto units = h.units();
  names.push_back("nz");
  units.push_back("g");
  easy::time_history out(names, units);
  const auto& wd = h.column("ol.wdot");
  for (std::size_t k = 0; k < h.rows(); ++k) {
    std::vector<double> row;
    row.reserve(names.size());
    for (std::size_t c = 0; c < h.columns(); ++c) row.push_back(h.column(c)[k]);
    row.push_back(-wd[k] / landing::g0);
    out.append(h.time()[k], row);
  }
  out.write_csv(prefix + ".csv");
  std::vector<easy::plot_panel> panels{{{"rb.h"}, "height [ft]"},
                                       {{"pos.fo"}, "runway x [ft]"},
                                       {{"rb.zd", "rb.xd"}, "sink, ground speed [ft/s]"},
                                       {{"rb.pit", "rb.rol", "va.alpha"}, "attitude [deg]"},
                                       {{"nz"}, "load factor [g]"},
                                       {{"tk.pt", "tk.pc"}, "pressure [psfg]"},
                                       {{"tk.a_fp", "tk.a_c"}, "area [ft^2]"},
                                       {{"tk.lift", "tk.fx", "tk.fz"}, "trunk force [lb]"}};
  if (o.arrestment) panels.push_back({{"gear.hook_load", "gear.fx", "gear.fz"}, "hook force [lb]"});
  easy::plot_png(out, {.path = prefix + ".png",
                       .title = o.arrestment ? "Jindivik ACLS landing: approach, flare, touchdown, arrested slide-out"
                                             : "Jindivik ACLS landing: approach, flare, touchdown, slide-out",
                       .panels = panels});
  std::printf("wrote %s.csv and %s.png\n", prefix.c_str(), prefix.c_str());
  return 0;
} catch (const std::exception& e) {
  std::fprintf(stderr, "jindivik_acls_landing: %s\n", e.what());
  return 1;
}
