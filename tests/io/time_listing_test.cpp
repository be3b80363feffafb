// time_listing (OUTFM): the chosen columns of a recorded run as a table under a heading of
// names and units, or as CSV; compared with the exact expected text.
#include "easy/io/time_listing.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <sstream>
#include <stdexcept>
#include <string>

#include "easy/core/errors.hpp"

namespace {

/// x = e^-t and v = -e^-t at t = 0, 0.5, 1 (the values typed in full: the listing rounds them).
easy::time_history decay() {
  easy::time_history h({"body.x", "body.v", "lag.fo"}, {"ft", "ft/s", "deg"});
  for (double t : {0.0, 0.5, 1.0}) h.append(t, {std::exp(-t), -std::exp(-t), 1e-5 * t});
  return h;
}

TEST(TimeListing, TableOfChosenColumnsWithNamesAndUnits) {
  std::ostringstream os;
  easy::write_time_listing(os, decay(), {.columns = {"body.v", "lag.fo"}, .title = "OUTFM"});
  // e^-0.5 = 0.60653066, e^-1 = 0.36787944: six significant digits, %g form.
  EXPECT_EQ(os.str(),
            "OUTFM\n"
            "            t         body.v         lag.fo\n"
            "          [s]         [ft/s]          [deg]\n"
            "            0             -1              0\n"
            "          0.5      -0.606531          5e-06\n"
            "            1      -0.367879          1e-05\n");
}

TEST(TimeListing, EveryColumnAndDigits) {
  std::ostringstream os;
  easy::write_time_listing(os, decay(), {.digits = 3});
  EXPECT_EQ(os.str(),
            "         t      body.x      body.v      lag.fo\n"
            "       [s]        [ft]      [ft/s]       [deg]\n"
            "         0           1          -1           0\n"
            "       0.5       0.607      -0.607       5e-06\n"
            "         1       0.368      -0.368       1e-05\n");
}

TEST(TimeListing, WideNamesWidenTheirColumn) {
  easy::time_history h({"a_rather_long_signal_name"}, {"lb/min"});
  h.append(0.25, {2});
  std::ostringstream os;
  easy::write_time_listing(os, h, {.digits = 2});
  EXPECT_EQ(os.str(),
            "        t  a_rather_long_signal_name\n"
            "      [s]                   [lb/min]\n"
            "     0.25                          2\n");
}

TEST(TimeListing, CsvOfChosenColumnsReadsBackExactly) {
  std::ostringstream os;
  easy::write_time_listing(os, decay(), {.columns = {"body.x"}, .format = easy::time_listing_format::csv});
  EXPECT_EQ(os.str(),
            "t [s],body.x [ft]\n"
            "0,1\n"
            "0.5,0.60653065971263342\n"
            "1,0.36787944117144233\n");
  EXPECT_EQ(std::stod("0.60653065971263342"), std::exp(-0.5));
}

TEST(TimeListing, UnknownColumnAndBadDigitsThrow) {
  std::ostringstream os;
  try {
    easy::write_time_listing(os, decay(), {.columns = {"body.z"}});
    FAIL() << "no error";
  } catch (const easy::name_error& e) {
    EXPECT_NE(std::string(e.what()).find("no column named 'body.z'"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("'body.x'"), std::string::npos) << e.what();
  }
  EXPECT_THROW(easy::write_time_listing(os, decay(), {.digits = 0}), std::invalid_argument);
  EXPECT_THROW(easy::write_time_listing(os, decay(), {.digits = 18}), std::invalid_argument);
}

}  // namespace
