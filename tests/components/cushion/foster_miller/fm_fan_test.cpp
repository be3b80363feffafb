// FMFAN and DYNFAN: polynomial values against hand sums, fan similarity (flow ∝ N, pressure ∝ N²),
// the two characteristics of one fan inverse to each other, the duct's momentum balance.
#include "easy/components/cushion/foster_miller/fm_fan.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "easy/core/dual.hpp"

namespace {

namespace fm = easy::foster_miller;

TEST(FosterMillerFan, PolynomialAndSlopeMatchHandSums) {
  const std::vector<double> c{3.0, -2.0, 0.5, 0.25};
  const double x = 1.7;
  EXPECT_NEAR(fm::polynomial(c, x), 3 - 2 * x + 0.5 * x * x + 0.25 * x * x * x, 1e-14);
  EXPECT_NEAR(fm::polynomial_slope(c, x), -2 + x + 0.75 * x * x, 1e-14);
  EXPECT_EQ(fm::polynomial(std::vector<double>{}, x), 0.0);
  // The slope equals the dual derivative of the value.
  const auto d = fm::polynomial(c, easy::dual<1>(x, 0));
  EXPECT_NEAR(d.derivative(0), fm::polynomial_slope(c, x), 1e-14);
}

TEST(FosterMillerFan, LinearCharacteristicsAreExactInverses) {
  // W = 45 − 0.225 p  <=>  p = 200 − (200/45) W: the defaults of PARAMS.
  const std::vector<double> a{45.0, -0.225}, b{200.0, -200.0 / 45};
  for (double p : {0.0, 37.0, 120.0, 199.0}) {
    const double w = fm::fan_static_flow(a, p, 1.0);
    EXPECT_NEAR(fm::fan_dynamic_pressure(b, w, 1.0), p, 1e-12);
    EXPECT_NEAR(fm::fan_flow_from_dynamic(b, p, 10.0), w, 1e-12);
  }
}

TEST(FosterMillerFan, QuadraticFanInvertsAndScalesBySimilarity) {
  // DYNFAN p = 180 + 0.5 W − 0.08 W² (a rising-then-falling fan curve); the static flow on the
  // falling branch is the root of the quadratic.
  const std::vector<double> b{180.0, 0.5, -0.08};
  const double p = 120;
  const double w_exact = (0.5 + std::sqrt(0.25 + 4 * 0.08 * (180 - p))) / (2 * 0.08);
  EXPECT_NEAR(fm::fan_flow_from_dynamic(b, p, 40.0), w_exact, 1e-10);
  // Similarity: at speed N the point (N W, N² p) lies on the scaled curve.
  const double n = 0.8;
  EXPECT_NEAR(fm::fan_dynamic_pressure(b, n * w_exact, n), n * n * p, 1e-10);
  const std::vector<double> a{45.0, -0.225};
  EXPECT_NEAR(fm::fan_static_flow(a, n * n * 100.0, n), n * fm::fan_static_flow(a, 100.0, 1.0), 1e-12);
  // A flat curve cannot be inverted.
  EXPECT_TRUE(std::isnan(fm::fan_flow_from_dynamic(std::vector<double>{100.0}, 50.0, 1.0)));
}

TEST(FosterMillerFan, DuctAcceleratesTheAirColumn) {
  // (L/A)·dṁ/dt = Δp with ṁ = W/(60 g) slug/s: 10 psf on a 4 ft, 0.5 ft² duct.
  const double g = 32.174, dp = 10;
  const double slug_rate = dp * 0.5 / 4.0;  // slug/s²
  EXPECT_NEAR(fm::fan_flow_rate(4.0, 0.5, dp, g), slug_rate * 60 * g, 1e-12);
}

TEST(FosterMillerFan, RejectsBadPolynomials) {
  const easy::component_info who{"foster_miller_trunk", "FM"};
  EXPECT_THROW(fm::check_fan_polynomial(who, "fan_static", {}), easy::parameter_error);
  EXPECT_THROW(fm::check_fan_polynomial(who, "fan_static", {1.0, NAN}), easy::parameter_error);
  try {
    fm::check_fan_polynomial(who, "fan_static", {1.0, INFINITY});
    FAIL();
  } catch (const easy::parameter_error& e) {
    EXPECT_EQ(e.parameter(), "fan_static[1]");
  }
}

}  // namespace
