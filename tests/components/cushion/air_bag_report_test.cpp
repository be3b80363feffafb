// VPRINB (easy::write_air_bag_report): the report lists every element's input arrays, the
// perforations and the stored ICB arrays with their values.
#include "easy/components/cushion/air_bag_report.hpp"

#include <gtest/gtest.h>

#include <sstream>

#include "air_bag_model.hpp"

namespace {

TEST(AirBagReport, ListsInputsAndIcArrays) {
  const easy::air_bags<> ab(air_bag_test::bag_params(0.004));
  std::ostringstream os;
  easy::write_air_bag_report(os, ab);
  const std::string r = os.str();
  EXPECT_NE(r.find("VPRINB: air_bags (AB), 2 bags, 1 element type(s), friction mu = 0.300"), std::string::npos);
  EXPECT_NE(r.find("bag \"left\" (outboard -y), 3 elements"), std::string::npos);
  EXPECT_NE(r.find("   5     0    2.000    1.500     1.000    2.000"), std::string::npos);  // last element
  EXPECT_NE(r.find("perforation \"vents\": s 0.800 .. 1.200 ft, 0.00400 ft^2/ft"), std::string::npos);
  const auto& t = ab.ic_tables()[0];
  EXPECT_NE(r.find("free shape: H = " + easy::detail::cushion::fixed(t.free_height(), 0, 4)), std::string::npos);
  // The footprint table's touchdown row (last) is all zeros, its first value the deepest b/l.
  EXPECT_NE(r.find("footprint/l over (Z0/l rows, MUT columns)"), std::string::npos);
  const auto& b = t.table(easy::air_bag_element_table::footprint_q);
  EXPECT_NE(r.find(easy::detail::cushion::fixed(b.values()[0], 8, 4)), std::string::npos);
  EXPECT_NE(r.find("anchor/l over"), std::string::npos);
}

}  // namespace
