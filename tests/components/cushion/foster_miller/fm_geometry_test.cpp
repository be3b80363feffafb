// HYCURV, TRUNK, SEGMNT, SHAPE1, SHAPE2, CDVCHP: the circular section against TK's frozen circle
// and a finite difference in its centre depth; SHAPE1's volumes and areas against the closed
// form of a racetrack planform; SHAPE2's rates and CDVCHP against finite differences.
#include "easy/components/cushion/foster_miller/fm_geometry.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "easy/components/cushion/detail/section_point.hpp"

namespace {

namespace fm = easy::foster_miller;
namespace dc = easy::detail::cushion;
const easy::component_info who{"foster_miller_trunk", "FM"};

TEST(FosterMillerGeometry, SectionIsTheFrozenCircle) {
  // Eq. T1 with a fixed centre depth reproduces TK's frozen circle (detail/section_point.hpp).
  for (double h : {1.3, 1.1, 1.0, 0.7, 0.45}) {
    const auto s = fm::trunk_section(0.8, 0.3, h);
    const auto f = dc::frozen_circle_at(0.8, 0.3, h);
    EXPECT_NEAR(s.area, f.area, 1e-13) << h;
    EXPECT_NEAR(s.footprint, f.footprint, 1e-13) << h;
    EXPECT_NEAR(s.daylight_gap, f.daylight_gap, 1e-13) << h;
    EXPECT_NEAR(s.free_height, 1.1, 1e-15);
  }
  // Centre on the plane: a half circle; chord 2R.
  const auto half = fm::trunk_section(1.0, 0.0, 5.0);
  EXPECT_NEAR(half.area, easy::pi / 2, 1e-14);
  EXPECT_NEAR(half.chord, 2.0, 1e-15);
}

TEST(FosterMillerGeometry, SectionSlopesInHeightAndCentreDepth) {
  // ∂A/∂h = b and ∂A/∂c = a − b; central differences (step 1e-6 ft, error ~1e-12 relative).
  const double r = 0.8, c = 0.25, h = 0.9, d = 1e-6;
  const auto s = fm::trunk_section(r, c, h);
  ASSERT_GT(s.footprint, 0.3);
  EXPECT_NEAR((fm::trunk_section(r, c, h + d).area - fm::trunk_section(r, c, h - d).area) / (2 * d), s.footprint, 1e-8);
  EXPECT_NEAR((fm::trunk_section(r, c + d, h).area - fm::trunk_section(r, c - d, h).area) / (2 * d),
              s.chord - s.footprint, 1e-8);
}

TEST(FosterMillerGeometry, HycurvIsThePolynomialClampedToTheRatioRange) {
  const std::vector<double> hk{1.2, -0.3, 0.1};
  const auto m = fm::hycurv(hk, 0.5);
  EXPECT_NEAR(m.height, 1.2 - 0.15 + 0.025, 1e-15);
  EXPECT_NEAR(m.slope, -0.3 + 0.1, 1e-15);
  EXPECT_NEAR(fm::hycurv(hk, 1.4).height, 1.0, 1e-15);  // λ > 1 clamped, no slope
  EXPECT_EQ(fm::hycurv(hk, 1.4).slope, 0.0);
  EXPECT_NEAR(fm::hycurv(hk, -0.2).height, 1.2, 1e-15);
}

TEST(FosterMillerGeometry, Shape1MatchesTheRacetrackClosedForm) {
  // Uniform circles (side H constant = end c + R): V_t = V_t0 + A_0·perimeter; the reference
  // polygon is a 2L·r rectangle plus a regular 2m-gon inscribed in r: m r² sin(π/m).
  const fm::planform pl{.side_length = 6, .half_width = 3, .attach_z = 1, .side_segments = 3, .end_segments = 5};
  const fm::trunk_shape sh{.side_height = {1.1}, .side_radius = 0.8, .end_radius = 0.8, .end_center_depth = 0.3};
  const dc::periphery ring(who, fm::segmnt(pl), 2, 1e-9);
  const int m = 5;
  const double perimeter = 2 * 6 + 2 * m * 2 * 3 * std::sin(easy::pi / (2 * m));
  EXPECT_NEAR(ring.perimeter(), perimeter, 1e-12);
  const double a_ref = 6 * 6 + m * 9 * std::sin(easy::pi / m);
  EXPECT_NEAR(ring.reference_area(), a_ref, 1e-12);
  const double a0 = fm::trunk_section(0.8, 0.3, 10.0).area;
  const double h = 3.0, cz = 1.0;
  const auto s = fm::shape1(ring, sh, cz, 2.0, 1.0, 0.5, h);
  EXPECT_NEAR(s.vt, 1.0 + a0 * perimeter, 1e-11);
  EXPECT_NEAR(s.vc, 2.0 + a_ref * (h - cz) - 0.5 * a0 * perimeter, 1e-11);
  EXPECT_NEAR(s.a_c, a_ref, 1e-11);  // no footprint: the cushion covers the reference polygon
  EXPECT_EQ(s.a_fp, 0.0);
  // Daylight under every segment: h − attach_z − H.
  EXPECT_NEAR(s.gap_area, perimeter * (h - 1 - 1.1), 1e-11);
}

struct pitched {
  fm::planform pl{.side_length = 6, .half_width = 3, .attach_z = 1, .side_segments = 4, .end_segments = 4};
  fm::trunk_shape sh{.side_height = {1.25, -0.35}, .side_radius = 0.8, .end_radius = 0.8, .end_center_depth = 0.3};
  dc::periphery ring{who, fm::segmnt(pl), 2, 1e-9};
  easy::terrain_profile<double> flat{};
  fm::vehicle_pose<double> v{2.0, 0.5, 0.03, 0.02, 0.1, -0.05, 0, 0};
  fm::shape_totals<double> at(const fm::vehicle_pose<double>& w, double lambda) const {
    return fm::shape2(ring, sh, 1.0, 2.0, 1.0, flat, w, lambda, [](const auto&) {});
  }
};

TEST(FosterMillerGeometry, Shape2RatesAndCdvchpMatchDifferences) {
  const pitched g;
  const double lambda = 0.6;
  const auto s = g.at(g.v, lambda);
  ASSERT_GT(s.a_fp, 1.0);  // some segments on the ground
  // Volume rates at fixed λ: central difference along the motion (dt 1e-6 s).
  const double dt = 1e-6;
  auto moved = [&](double t) {
    auto w = g.v;
    w.h -= g.v.zd * t;
    w.theta += g.v.theta_rate * t;
    w.phi += g.v.phi_rate * t;
    return g.at(w, lambda);
  };
  EXPECT_NEAR((moved(dt).vt - moved(-dt).vt) / (2 * dt), s.vt_rate, 1e-6 * std::abs(s.vt_rate) + 1e-8);
  EXPECT_NEAR((moved(dt).vc - moved(-dt).vc) / (2 * dt), s.vc_rate, 1e-6 * std::abs(s.vc_rate) + 1e-8);
  // CDVCHP: ∂V/∂λ at fixed pose, against a central difference (dλ 1e-6).
  const double dl = 1e-6;
  EXPECT_NEAR((g.at(g.v, lambda + dl).vc - g.at(g.v, lambda - dl).vc) / (2 * dl), s.dvc_dlambda, 1e-6);
  EXPECT_NEAR((g.at(g.v, lambda + dl).vt - g.at(g.v, lambda - dl).vt) / (2 * dl), s.dvt_dlambda, 1e-6);
  EXPECT_NEAR(fm::cdvchp(g.ring, g.sh, g.flat, g.v, lambda), s.dvc_dlambda, 1e-14);
  EXPECT_GT(s.dvc_dlambda, 0);  // H falls with λ here: the side trunks rise, the cushion grows
  EXPECT_NEAR(s.dvt_dlambda, -2 * s.dvc_dlambda, 1e-12);
}

TEST(FosterMillerGeometry, RejectsBadShapesAndPlanforms) {
  EXPECT_THROW(fm::check_trunk_shape(who, {.side_height = {2.0}, .side_radius = 0.8}), easy::parameter_error);
  EXPECT_THROW(fm::check_trunk_shape(who, {.end_radius = 0.8, .end_center_depth = 0.9}), easy::parameter_error);
  EXPECT_THROW(fm::check_trunk_shape(who, {.side_height = {}}), easy::parameter_error);
  EXPECT_NO_THROW(fm::check_trunk_shape(who, {}));
  EXPECT_THROW(fm::check_planform(who, {.side_length = 0}), easy::parameter_error);
  EXPECT_THROW(fm::check_planform(who, {.end_segments = 1}), easy::parameter_error);
  try {
    fm::check_planform(who, {.half_width = -1});
    FAIL();
  } catch (const easy::parameter_error& e) {
    EXPECT_EQ(e.parameter(), "planform.half_width");
  }
}

}  // namespace
