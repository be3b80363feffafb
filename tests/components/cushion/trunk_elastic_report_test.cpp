// XXPRT (easy::write_trunk_elastic_history): prints the recorded trunk variables of an
// instance in a fixed order with units, thins the rows to `every` seconds, ignores other
// instances' columns, and names the instance when nothing is recorded.
#include "easy/components/cushion/trunk_elastic_report.hpp"

#include <gtest/gtest.h>

#include <sstream>
#include <stdexcept>
#include <string>

namespace {

easy::time_history history() {
  easy::time_history h({"ts.lift", "ts.pt", "ts.mon_n1", "ts.mon_h1", "rb.h"},
                       {"lb", "psfg", "lb/ft", "ft", "ft"});
  for (int k = 0; k <= 10; ++k) {
    const double t = 0.002 * k;
    h.append(t, {3000.0 + k, 200.0 + 0.5 * k, 80.0 - k, 0.6 - 0.01 * k, 1.8});
  }
  return h;
}

TEST(TrunkElasticReport, PrintsTheRecordedTrunkVariables) {
  std::ostringstream os;
  easy::write_trunk_elastic_history(os, history(), "ts");
  const std::string s = os.str();
  EXPECT_NE(s.find("XXPRT: trunk_elastic (TS) \"ts\""), std::string::npos) << s;
  // Fixed order: pt before lift, then the monitors h before n; the other instance is left out.
  const auto pt = s.find("pt [psfg]"), lift = s.find("lift [lb]"), mh = s.find("mon_h1 [ft]"),
             mn = s.find("mon_n1 [lb/ft]");
  ASSERT_NE(pt, std::string::npos);
  EXPECT_LT(pt, lift);
  EXPECT_LT(lift, mh);
  EXPECT_LT(mh, mn);
  EXPECT_EQ(s.find("rb.h"), std::string::npos);
  // Row of t = 0.01: p_t 202.5, lift 3005, mon_h1 0.55, mon_n1 75.
  EXPECT_NE(s.find("     0.0100     202.5000    3005.0000       0.5500      75.0000"),
            std::string::npos)
      << s;
  int rows = 0;
  for (char c : s) rows += c == '\n';
  EXPECT_EQ(rows, 2 + 11);  // title, header, every row
}

TEST(TrunkElasticReport, ThinsRowsAndRejectsAnEmptySelection) {
  std::ostringstream os;
  easy::write_trunk_elastic_history(os, history(), "ts", 0.005);
  int rows = 0;
  for (char c : os.str()) rows += c == '\n';
  EXPECT_EQ(rows, 2 + 5);  // t = 0, 0.006 (first at or after 0.005), 0.010, 0.016, 0.020
  EXPECT_NE(os.str().find("     0.0060"), std::string::npos) << os.str();
  EXPECT_THROW(easy::write_trunk_elastic_history(os, history(), "other"), std::invalid_argument);
}

}  // namespace
