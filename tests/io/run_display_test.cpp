// run_display (OO): chosen variables shown while a run progresses, on a first-order lag whose
// step response is known: fo = GAIN (1 - e^(-t/TC)), d(fo)/dt = (GAIN/TC) e^(-t/TC).
#include "easy/io/run_display.hpp"

#include <gtest/gtest.h>

#include <sstream>
#include <stdexcept>
#include <string>

#include "easy/analysis/simulate.hpp"
#include "easy/components/blocks/first_order_lag.hpp"
#include "easy/core/errors.hpp"
#include "easy/core/model.hpp"
#include "easy/core/system.hpp"

namespace {

using lag_model = easy::model<easy::instance<"lag", easy::first_order_lag>, easy::external<"u", "ft", 1.0>,
                              easy::connect<"u", "lag.fin">>;

// rtol 1e-10 puts the integration error some 5 orders below the 6th significant digit; no
// printed value lies near a rounding boundary (the 7th digits are 3, 5 (0.7768698), 6 (...)):
//   t    1 - e^-t       e^-t
//   0.5  0.39346934     0.60653066
//   1    0.63212056     0.36787944
//   1.5  0.77686984     0.22313016
//   2    0.86466472     0.13533528
const easy::simulation_options base{.t1 = 2, .rtol = 1e-10, .atol = 1e-12, .print_interval = 0.5};

TEST(RunDisplay, ShowsChosenSignalsAtThePrintTimes) {
  easy::system<lag_model> sys;
  std::ostringstream os;
  easy::run_display show(os, {"lag.fo", "d(lag.fo)", "u"}, {.title = "OO: lag"});
  auto opts = base;
  show.attach(sys, opts);
  const auto run = easy::simulate(sys, opts);
  // Units follow the model: the lag is fed by u in ft, so fo is in ft and d(fo) in ft/s.
  EXPECT_EQ(os.str(),
            "OO: lag\n"
            "            t         lag.fo      d(lag.fo)              u\n"
            "          [s]           [ft]         [ft/s]           [ft]\n"
            "            0              0              1              1\n"
            "          0.5       0.393469       0.606531              1\n"
            "            1       0.632121       0.367879              1\n"
            "          1.5        0.77687        0.22313              1\n"
            "            2       0.864665       0.135335              1\n");
  EXPECT_EQ(show.rows_shown(), run.history.rows());
  // A derivative and an external are not in the default recording: attach recorded every
  // state and output, and added them.
  EXPECT_TRUE(run.history.has("lag.fo"));
  EXPECT_TRUE(run.history.has("d(lag.fo)"));
}

TEST(RunDisplay, RowsAppearWhileTheRunProgresses) {
  // A state event at fo = 0.5 (t = ln 2 = 0.693 s) stops the clock mid-run: the handler sees
  // the rows at t = 0 and 0.5 on the stream, and not yet the one at t = 1.
  easy::system<lag_model> sys;
  std::ostringstream os;
  easy::run_display show(os, easy::instance_signals(sys, "lag"));
  auto opts = base;
  opts.events = {{.signal = "lag.fo", .direction = easy::crossing::rising, .level = 0.5}};
  show.attach(sys, opts);
  std::string at_event;
  easy::simulate(sys, opts, [&](const easy::event_record&, auto&, auto&) { at_event = os.str(); });
  EXPECT_EQ(at_event,
            "            t         lag.fo\n"
            "          [s]           [ft]\n"
            "            0              0\n"
            "          0.5       0.393469\n"
            "     0.693147            0.5\n");  // the row just before the event
  EXPECT_NE(os.str().find("            1       0.632121\n"), std::string::npos);
}

TEST(RunDisplay, EveryOtherRowRepeatedHeadingAndANewTablePerRun) {
  easy::system<lag_model> sys;
  std::ostringstream os;
  easy::run_display show(os, {"lag.fo"}, {.digits = 3, .every = 2, .heading_every = 2});
  auto opts = base;
  opts.record = {"lag.fo"};
  show.attach(sys, opts);
  EXPECT_EQ(opts.record, std::vector<std::string>{"lag.fo"});  // nothing to add
  const std::string table =
      "         t      lag.fo\n"
      "       [s]        [ft]\n"
      "         0           0\n"
      "         1       0.632\n"
      "         t      lag.fo\n"
      "       [s]        [ft]\n"
      "         2       0.865\n";
  easy::simulate(sys, opts);
  EXPECT_EQ(os.str(), table);
  EXPECT_EQ(show.rows_shown(), 3U);
  easy::simulate(sys, opts);  // a second run with the same options: a second table
  EXPECT_EQ(os.str(), table + table);
}

TEST(RunDisplay, RejectsUnknownNamesAndBadOptions) {
  easy::system<lag_model> sys;
  std::ostringstream os;
  easy::run_display show(os, {"lag.fx"});
  auto opts = base;
  EXPECT_THROW(show.attach(sys, opts), easy::name_error);
  EXPECT_THROW(easy::instance_signals(sys, "gear"), easy::name_error);
  EXPECT_THROW(easy::run_display(os, {}), std::invalid_argument);
  EXPECT_THROW(easy::run_display(os, {"lag.fo"}, {.every = 0}), std::invalid_argument);
  EXPECT_THROW(easy::run_display(os, {"lag.fo"}, {.digits = 0}), std::invalid_argument);
}

}  // namespace
