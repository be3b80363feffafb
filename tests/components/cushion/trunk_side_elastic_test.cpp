// SIDEFS, SIDELS (easy::trunk_side_free_shape, easy::trunk_side_loaded_shape): a very stiff
// membrane gives the inextensible ICFS/ICLS shapes; the stretched length satisfies the law;
// the membrane law's inverse and energy; the virtual-work balance of a slow compression
// (strain energy = pressure work + ground work); every bad-input error.
#include "easy/components/cushion/trunk_side_elastic.hpp"

#include <gtest/gtest.h>

#include "elastic_test_support.hpp"

#include <cmath>
#include <string>

namespace {

using easy::membrane_law;
using easy::trunk_section;

trunk_section side() {
  return {.length = 4.0, .outer_y = 0.0, .outer_z = 0.0, .inner_y = -1.5, .inner_z = 0.3,
          .name = "side"};
}
constexpr double p_t = 432.0;  // 3 psig [psfg]

// K = 1e12 lb/ft: eps = N/K ~ 1e-9, so the shape moves by ~ l eps (sensitivity O(1)) ~ 4e-9 ft;
// 1e-6 ft leaves margin and still catches any elastic term of engineering size.
TEST(TrunkSideElastic, VeryStiffMembraneIsTheInextensibleShape) {
  const auto law = membrane_law::linear(1e12);
  for (double lambda : {0.2, 0.6, 0.9}) {
    const auto ref = easy::trunk_free_shape(side(), lambda);
    const auto e = easy::trunk_side_free_shape(side(), law, p_t, lambda);
    EXPECT_NEAR(e.shape.free_height, ref.free_height, 1e-6) << lambda;
    EXPECT_NEAR(e.shape.area, ref.area, 1e-6) << lambda;
    EXPECT_NEAR(e.shape.outer_radius, ref.outer_radius, 1e-6) << lambda;
    EXPECT_FALSE(e.shape.contact);
    for (double u : {0.1, 0.5, 0.8}) {  // compression: fraction of the stroke to z = 0.3 ft
      const double h = ref.free_height - u * (ref.free_height - 0.3);
      const auto rl = easy::trunk_loaded_shape(side(), lambda, h);
      const auto el = easy::trunk_side_loaded_shape(side(), law, p_t, lambda, h);
      EXPECT_TRUE(el.shape.contact);
      EXPECT_NEAR(el.shape.footprint, rl.footprint, 1e-6) << lambda << " " << h;
      EXPECT_NEAR(el.shape.area, rl.area, 1e-6) << lambda << " " << h;
      EXPECT_NEAR(el.shape.cushion_edge_y, rl.cushion_edge_y, 1e-6) << lambda << " " << h;
      EXPECT_NEAR(el.shape.outer_radius, rl.outer_radius, 1e-6) << lambda << " " << h;
    }
  }
}

// The solution is a membrane of length l = l_0 (1 + N/K) carrying N = p_t R_o: the
// compatibility equation, to its 1e-12 l_0 stopping rule (1e-11 relative with margin).
TEST(TrunkSideElastic, StretchedLengthSatisfiesTheLaw) {
  const double K = 5000;  // soft: eps ~ 0.1
  const auto law = membrane_law::linear(K);
  const auto f = easy::trunk_side_free_shape(side(), law, p_t, 0.5);
  EXPECT_NEAR(f.tension, p_t * f.shape.outer_radius, 1e-9 * f.tension);
  EXPECT_NEAR(f.stretched_length, 4.0 * (1 + f.tension / K), 1e-11 * 4.0);
  EXPECT_NEAR(f.strain, f.tension / K, 1e-11);
  EXPECT_GT(f.strain, 0.02);  // the case is genuinely elastic
  EXPECT_NEAR(f.strain_energy, 4.0 * 0.5 * K * f.strain * f.strain, 1e-9 * f.strain_energy);
  // The stretched membrane is the inextensible shape of the stretched length.
  trunk_section s = side();
  s.length = f.stretched_length;
  EXPECT_NEAR(easy::trunk_free_shape(s, 0.5).free_height, f.shape.free_height, 1e-12);
  // It hangs lower than the unstretched one.
  EXPECT_GT(f.shape.free_height, easy::trunk_free_shape(side(), 0.5).free_height + 0.05);
  const auto g = easy::trunk_side_loaded_shape(side(), law, p_t, 0.5, f.shape.free_height - 0.4);
  EXPECT_TRUE(g.shape.contact);
  EXPECT_NEAR(g.stretched_length, 4.0 * (1 + p_t * g.shape.outer_radius / K), 1e-11 * 4.0);
  // Compression relaxes the membrane (smaller arcs, less tension).
  EXPECT_LT(g.tension, f.tension);
}

// Piecewise-linear law: inverse and energy against hand values. Law (0,0), (0.01, 100),
// (0.03, 500): slopes 1e4 then 2e4 lb/ft, extended with 2e4.
TEST(TrunkSideElastic, MembraneLawInverseAndEnergy) {
  const membrane_law law{{0.0, 0.01, 0.03}, {0.0, 100.0, 500.0}};
  EXPECT_DOUBLE_EQ(law.strain_at(50), 0.005);
  EXPECT_DOUBLE_EQ(law.strain_at(300), 0.02);
  EXPECT_DOUBLE_EQ(law.strain_at(700), 0.04);
  EXPECT_DOUBLE_EQ(law.compliance_at(50), 1e-4);
  EXPECT_DOUBLE_EQ(law.compliance_at(700), 5e-5);
  // ∫ N de: 0.5*100*0.01 = 0.5; to 0.02: + (100 + 300)/2 * 0.01 = 2.5; to 0.03: 0.5 +
  // (100 + 500)/2 * 0.02 = 6.5; to 0.04: + (500 + 700)/2 * 0.01 = 12.5.
  EXPECT_NEAR(law.energy_density(0.005), 0.125, 1e-15);
  EXPECT_NEAR(law.energy_density(0.02), 2.5, 1e-14);
  EXPECT_NEAR(law.energy_density(0.03), 6.5, 1e-13);
  EXPECT_NEAR(law.energy_density(0.04), 12.5, 1e-13);
  // A linear law entered as a three-point table is the linear law.
  const membrane_law table{{0.0, 0.05, 0.2}, {0.0, 250.0, 1000.0}};
  const auto a = easy::trunk_side_free_shape(side(), table, p_t, 0.4);
  const auto b = easy::trunk_side_free_shape(side(), membrane_law::linear(5000), p_t, 0.4);
  EXPECT_NEAR(a.stretched_length, b.stretched_length, 1e-11);
  EXPECT_NEAR(a.strain_energy, b.strain_energy, 1e-8);
}

// Quasi-static compression at fixed p_t and lambda -> 0 (1e-6, so the cushion's work on the
// inner span is a 1e-6 relative term): U(h) - U(H) = p_t (A(h) - A(H)) + p_t ∫_h^H b dh'.
// Simpson's rule on 24 intervals of b(h), which is smooth (analytic) below touchdown: its error
// and the O(lambda) cushion term keep the measured mismatch at 1.7e-4 ft·lb/ft, 5e-7 of the
// pressure term (323 ft·lb/ft; dU = -50.8). Tolerance 1e-5 of the pressure term: 20x margin,
// while a wrong law in either the stretch or the energy (a factor, a missing l_0) misses by
// percent.
TEST(TrunkSideElastic, StrainEnergyBalancesPressureAndGroundWork) {
  const auto law = membrane_law::linear(5000);
  const double lambda = 1e-6;
  const auto free = easy::trunk_side_free_shape(side(), law, p_t, lambda);
  const double H = free.shape.free_height;
  const double h_end = H - 0.8;
  const int n = 24;
  const double dh = (H - h_end) / n;
  double integral = 0;
  easy::trunk_side_elastic_shape last{};
  for (int k = 0; k <= n; ++k) {
    const double h = H - k * dh;
    const auto s = k == 0 ? free : easy::trunk_side_loaded_shape(side(), law, p_t, lambda, h);
    const double w = (k == 0 || k == n) ? 1.0 : (k % 2 ? 4.0 : 2.0);
    integral += w * s.shape.footprint;
    if (k == n) last = s;
  }
  integral *= dh / 3;
  const double ground = p_t * integral;
  const double pressure = p_t * (last.shape.area - free.shape.area);
  const double dU = last.strain_energy - free.strain_energy;
  EXPECT_LT(dU, 0);  // the compression relaxes the membrane
  EXPECT_GT(ground, 100.0);
  EXPECT_NEAR(dU, pressure + ground, 1e-5 * std::abs(pressure))
      << "dU " << dU << " pressure " << pressure << " ground " << ground;
}

template <class F>
void expect_error(F&& f, const std::string& parameter) {
  elastic_test::expect_parameter_error(f, parameter, "side", "SIDEFS");
}

TEST(TrunkSideElastic, RejectsBadInputs) {
  const auto law = membrane_law::linear(5000);
  expect_error([&] { (void)easy::trunk_side_free_shape(side(), law, 0.0, 0.5); },
               "trunk_pressure");
  expect_error([&] { (void)easy::trunk_side_free_shape(side(), law, NAN, 0.5); },
               "trunk_pressure");
  expect_error([&] { (void)easy::trunk_side_free_shape(side(), {{0.0}, {0.0}}, p_t, 0.5); },
               "law.strain");
  expect_error(
      [&] { (void)easy::trunk_side_free_shape(side(), {{0.0, 0.1}, {1.0, 2.0}}, p_t, 0.5); },
      "law.tension");
  expect_error(
      [&] { (void)easy::trunk_side_free_shape(side(), {{0.0, 0.1, 0.05}, {0.0, 1, 2}}, p_t, 0.5); },
      "law.strain");
  expect_error(
      [&] { (void)easy::trunk_side_free_shape(side(), {{0.0, 0.1, 0.2}, {0.0, 2, 1}}, p_t, 0.5); },
      "law.tension");
  expect_error([&] { (void)easy::trunk_side_free_shape(side(), {{0.0, 1}, {0.0}}, p_t, 0.5); },
               "law.tension");
  expect_error([&] { (void)easy::trunk_side_loaded_shape(side(), law, p_t, 0.5, 0.2); },
               "height");
  expect_error([&] { (void)easy::trunk_side_loaded_shape(side(), law, p_t, 0.5, INFINITY); },
               "height");
  // The section's and lambda's own rules (trunk_section.hpp) still apply.
  EXPECT_THROW((void)easy::trunk_side_free_shape(side(), law, p_t, 1.0), easy::parameter_error);
  trunk_section bad = side();
  bad.length = 1.0;
  EXPECT_THROW((void)easy::trunk_side_free_shape(bad, law, p_t, 0.5), easy::parameter_error);
}

}  // namespace
