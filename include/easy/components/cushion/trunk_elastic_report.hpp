#pragma once
/// EASY XXPRT, the elastic trunk's printout during a run (seed Vol. II §3.7.20: "printed output
/// of trunk variables during non-linear simulation").
///
///   auto run = easy::simulate(sys, {.record = {"ts.pt", "ts.pc", "ts.lift", "ts.mon_h1",
///                                              "ts.mon_n1"}});
///   easy::write_trunk_elastic_history(std::cout, run.history, "ts", 0.01);
///
/// The right-hand side stays allocation-free: TS writes its trunk variables as outputs
/// (trunk_elastic.hpp: pt, pc, lift, a_fp, a_c, f_brake, vt, vc, w_*, and per monitored
/// element mon_h/b/f/n: local height, footprint, ground reaction, meridian tension), the run
/// records them, and this function prints the recorded ones as a table: one row per recorded
/// time (or per `every` seconds: the first row at or after each multiple), one column per
/// trunk variable found in the history under `instance` + ".", in a fixed order, with units.
/// A history with none of them is an error (std::invalid_argument naming the instance).

#include <cmath>
#include <cstddef>
#include <cstdio>
#include <ostream>
#include <stdexcept>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "easy/analysis/time_history.hpp"

namespace easy {

inline void write_trunk_elastic_history(std::ostream& os, const time_history& h,
                                        std::string_view instance = "ts", double every = 0) {
  static const std::pair<const char*, const char*> scalars[] = {
      {"pt", "psfg"},  {"pc", "psfg"},    {"lift", "lb"},   {"a_fp", "ft^2"},
      {"a_c", "ft^2"}, {"f_brake", "lb"}, {"vt", "ft^3"},   {"vc", "ft^3"},
      {"w_jet", "lb/min"}, {"w_leak", "lb/min"}, {"w_perf", "lb/min"}, {"w_relief", "lb/min"}};
  static const std::pair<const char*, const char*> monitors[] = {
      {"mon_h", "ft"}, {"mon_b", "ft"}, {"mon_f", "lb"}, {"mon_n", "lb/ft"}};
  const std::string prefix = std::string(instance) + ".";
  std::vector<std::pair<std::string, std::string>> cols;  // (short name, unit)
  auto has = [&](const std::string& n) {
    for (const auto& c : h.names())
      if (c == n) return true;
    return false;
  };
  for (const auto& [n, u] : scalars)
    if (has(prefix + n)) cols.emplace_back(n, u);
  for (int k = 1; k <= 6; ++k)
    for (const auto& [n, u] : monitors) {
      const std::string nm = std::string(n) + std::to_string(k);
      if (has(prefix + nm)) cols.emplace_back(nm, u);
    }
  if (cols.empty())
    throw std::invalid_argument("easy::write_trunk_elastic_history: the history records no trunk "
                                "variable of \"" + std::string(instance) +
                                "\" (record e.g. " + prefix + "pt, " + prefix + "lift, " +
                                prefix + "mon_h1)");
  char buf[64];
  os << "XXPRT: trunk_elastic (TS) \"" << instance << "\"\n" << "      t [s]";
  for (const auto& [n, u] : cols) {
    std::snprintf(buf, sizeof buf, " %12s", (n + " [" + u + "]").c_str());
    os << buf;
  }
  os << '\n';
  double next = h.rows() ? h.time()[0] : 0;
  for (std::size_t i = 0; i < h.rows(); ++i) {
    const double t = h.time()[i];
    if (every > 0) {
      if (t + 1e-12 < next) continue;
      next = (std::floor(t / every + 1e-9) + 1) * every;
    }
    std::snprintf(buf, sizeof buf, "%11.4f", t);
    os << buf;
    for (const auto& c : cols) {
      std::snprintf(buf, sizeof buf, " %12.4f", h.at(i, prefix + c.first));
      os << buf;
    }
    os << '\n';
  }
}

}  // namespace easy
