// The ACLS drop test with the three cushion models of the seed side by side: the inelastic trunk
// TK (§4.6.1), the elastic trunk TS (§4.6.2) and the air bags AB (§4.6.4), each carrying the same
// Jindivik-size vehicle (data/acls_drop_test.json, acls_drop_ts.json, acls_drop_ab.json). Each is
// trimmed to its static equilibrium and dropped from 0.1 ft above it at 2, 4 and 6 ft/s by the
// stiff integrator (easy::integrator::bdf, exact Jacobian). Faster drops are left out: the air
// bags as estimated in acls_drop_ab.json bottom beyond their tables from 8 ft/s (docs/cushion.md).
// Writes acls_drop_comparison.csv/png (height and load factor of the three at 4 ft/s) and
// acls_drop_comparison_peaks.csv (peak load factor of each model at each sink rate).
#include <algorithm>
#include <cstdio>
#include <exception>
#include <string>
#include <vector>

#include "ab_drop.hpp"
#include "easy/analysis/plot.hpp"
#include "tk_drop.hpp"
#include "ts_drop.hpp"

namespace {

double peak(const easy::time_history& h, const char* column) {
  double m = 0;
  for (std::size_t i = 0; i < h.rows(); ++i) m = std::max(m, h.at(i, column));
  return m;
}

}  // namespace

int main() try {
  const std::string dir = ACLS_DROP_DATA_DIR;
  const double t_end = 3.0;
  const std::vector<double> sinks{2, 4, 6};
  easy::time_history peaks({"n_tk", "n_ts", "n_ab"}, {"g", "g", "g"});
  easy::time_history at4;
  for (double s : sinks) {
    const auto tk = acls_drop::drop_history(dir + "/acls_drop_test.json", s, t_end);
    const auto ts = acls_drop_ts::drop_history(dir + "/acls_drop_ts.json", s, t_end);
    const auto ab = acls_drop_ab::drop_history(dir + "/acls_drop_ab.json", s, t_end);
    peaks.append(s, {peak(tk, "n"), peak(ts, "n"), peak(ab, "n")});
    std::printf("sink %4.1f ft/s: peak load factor TK %.3f g, TS %.3f g, AB %.3f g\n", s, peak(tk, "n"),
                peak(ts, "n"), peak(ab, "n"));
    if (s == 4) {
      at4 = easy::time_history({"h_tk", "h_ts", "h_ab", "n_tk", "n_ts", "n_ab"}, {"ft", "ft", "ft", "g", "g", "g"});
      for (double t : tk.time())
        at4.append(t, {tk.value_at(t, "h"), ts.value_at(t, "h"), ab.value_at(t, "h"), tk.value_at(t, "n"),
                       ts.value_at(t, "n"), ab.value_at(t, "n")});
    }
  }
  at4.write_csv("acls_drop_comparison.csv");
  peaks.write_csv("acls_drop_comparison_peaks.csv");
  easy::plot_png(at4, {.path = "acls_drop_comparison.png",
                       .title = "ACLS drop at 4 ft/s: inelastic trunk TK, elastic trunk TS, air bags AB",
                       .panels = {{{"h_tk", "h_ts", "h_ab"}, "c.g. height [ft]"},
                                  {{"n_tk", "n_ts", "n_ab"}, "load factor [g]"}}});
  std::printf("wrote acls_drop_comparison.csv/png, acls_drop_comparison_peaks.csv\n");
  return 0;
} catch (const std::exception& e) {
  std::fprintf(stderr, "acls_drop_comparison: %s\n", e.what());
  return 1;
}
