// FLOW, FORCE, STEQU: flows vanish with the pressure difference and scale with the effective
// area; a level segment's reaction and moment against hand sums; STEQU reduces to the
// polytropic chamber without CDVCHP and satisfies both chamber equations (eq. S1) with it.
#include "easy/components/cushion/foster_miller/fm_flow.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "easy/components/properties/humid_air.hpp"

namespace {

namespace fm = easy::foster_miller;
namespace dc = easy::detail::cushion;

TEST(FosterMillerFlow, FlowsScaleWithAreaAndVanishWithoutPressureDifference) {
  const double pa = 14.696, t = 518.67;
  const auto none = fm::flow(pa, pa, pa, t, 10.0, 0.5, 3.0, 2.0);
  EXPECT_EQ(none.w_jet, 0.0);
  EXPECT_EQ(none.w_leak, 0.0);
  EXPECT_EQ(none.w_perf, 0.0);
  const double pt = pa + 0.7, pc = pa + 0.4;
  const auto f = fm::flow(pt, pc, pa, t, 10.0, 0.5, 3.0, 2.0);
  EXPECT_NEAR(f.w_jet, 10.0 * dc::flow_per_area(pt, pc, t, 1.4), 1e-12);
  EXPECT_NEAR(f.w_leak, 144 * 0.5 * dc::flow_per_area(pc, pa, t, 1.4), 1e-10);
  EXPECT_NEAR(f.w_relief / f.w_perf, 2.0 / 3.0, 1e-14);
  // Orifice scale: the incompressible ρ A sqrt(2Δp/ρ) (upstream density) times the isentropic
  // expansion factor to first order, Y = 1 − 3(1 − r)/(4γ), r = P_c/P_t (1.04 % at 0.3 psi);
  // the second-order term is ~(1 − r)² ~ 4e-4.
  const double rho = pt * 144 / (easy::gas_constant_dry_air * t);  // lb/ft³
  const double q = 60 * rho * (1.0 / 144) * std::sqrt(2 * 0.3 * 144 * 32.174 / rho);
  const double y = 1 - 3 * (1 - pc / pt) / (4 * 1.4);
  EXPECT_NEAR(dc::flow_per_area(pt, pc, t, 1.4), q * y, 1e-3 * q);
}

TEST(FosterMillerFlow, ForceOfALevelSegmentIsItsFootprintLoad) {
  dc::body_loads<double> loads;
  const dc::attitude<double> level{0, 1, 0, 1};
  // 0.5 ft footprint on a 2 ft segment at (3, 1.5), p_t 100 psf, rising at 0.2 ft/s, 40 lb·s/ft³.
  const double f = fm::force(loads, level, 0.5, 2.0, 100.0, 0.2, 40.0, 0.0, 0.0, 3.0, 1.5, 1.0, 0.8);
  EXPECT_NEAR(f, 100 * 1.0, 1e-12);                  // the pressure lift
  const double total = 100 * 1.0 - 40 * 1.0 * 0.2;  // with the damping
  EXPECT_NEAR(loads.fz, -total, 1e-12);
  EXPECT_NEAR(loads.my, 3.0 * total, 1e-12);   // nose-up moment of a load ahead of the c.g.
  EXPECT_NEAR(loads.mx, -1.5 * total, 1e-12);  // a load under the right side rolls left wing down
  fm::force_cushion(loads, level, 50.0, 10.0, 0.0, 0.0);
  EXPECT_NEAR(loads.fz, -total - 500, 1e-12);
  // No footprint, no load.
  dc::body_loads<double> none;
  EXPECT_EQ(fm::force(none, level, 0.0, 2.0, 100.0, 0.2, 40.0, 0.0, 0.0, 3.0, 1.5, 1.0, 0.8), 0.0);
}

TEST(FosterMillerFlow, StequSolvesBothChamberEquations) {
  const double n = 1.4, pa = 2116.2, R = easy::gas_constant_dry_air, t = 518.67;
  const double ptg = 80, pcg = 50, lambda = pcg / ptg;
  const double Pt = pa + ptg, Pc = pa + pcg, vt = 20, vc = 90, vtr = -3, vcr = -25, wt = 0.1, wc = -0.05;
  const auto plain = fm::stequ(n, Pt, Pc, ptg, lambda, vt, vc, vtr, vcr, 0.0, 0.0, wt, wc, t, R);
  EXPECT_NEAR(plain.pt, dc::polytropic_pressure_rate(n, Pt, vt, vtr, wt, t, R), 1e-10);
  EXPECT_NEAR(plain.pc, dc::polytropic_pressure_rate(n, Pc, vc, vcr, wc, t, R), 1e-10);
  const double dvt = 6, dvc = -3;
  const auto r = fm::stequ(n, Pt, Pc, ptg, lambda, vt, vc, vtr, vcr, dvt, dvc, wt, wc, t, R);
  const double lr = (r.pc - lambda * r.pt) / ptg;
  // Each chamber: dP/dt = (n/V)(R T W − P (V̇_h + D λ̇)).
  EXPECT_NEAR(r.pt, dc::polytropic_pressure_rate(n, Pt, vt, vtr + dvt * lr, wt, t, R), 1e-9 * std::abs(r.pt));
  EXPECT_NEAR(r.pc, dc::polytropic_pressure_rate(n, Pc, vc, vcr + dvc * lr, wc, t, R), 1e-9 * std::abs(r.pc));
  EXPECT_GT(std::abs(r.pt - plain.pt), 1e-3 * std::abs(plain.pt));  // the coupling matters
}

}  // namespace
