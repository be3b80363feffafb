// The Foster-Miller mode's heave-pitch vehicle: STATIC's equilibrium is a rest point of the
// dynamic model; the heave and pitch modes of easy::linearize (exact Jacobian on the dual
// scalar) predict small-perturbation simulations of the nonlinear model; a sealed drop
// conserves kinetic + potential + polytropic energy and an open one only dissipates.
#include "easy/components/cushion/foster_miller/fm_vehicle.hpp"

#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <cmath>
#include <complex>
#include <cstdio>

#include "easy/analysis/linearize.hpp"
#include "easy/analysis/simulate.hpp"
#include "easy/components/cushion/detail/chamber.hpp"

namespace {

namespace fm = easy::foster_miller;
using sys_t = fm::heave_pitch_system;
constexpr double mass = 100, iyy = 1500, g = 9.80665 / 0.3048, weight = mass * g;

// A fore-aft symmetric 12 ft × 6 ft racetrack: level equilibrium; side height falling with λ
// (a rising H(λ) steep enough, P_t·∂V_t/∂λ·λ/p_t > V_t/n, makes the pressures statically
// unstable through CDVCHP: docs/cushion.md).
easy::foster_miller_trunk<>::params trunk() {
  easy::foster_miller_trunk<>::params p;
  p.plan = {.x0 = 0, .side_length = 6, .half_width = 3, .attach_z = 1, .side_segments = 3, .end_segments = 4};
  p.shape = {.side_height = {1.15, -0.06}, .side_radius = 0.8, .end_radius = 0.8, .end_center_depth = 0.3};
  return p;
}

sys_t at_equilibrium(fm::static_point& eq) {
  sys_t sys;
  fm::configure(sys, mass, iyy, trunk());
  eq = fm::static_equilibrium(sys.component<"fm">(), weight, 2.0);
  fm::set_static_point(sys, eq);
  return sys;
}

TEST(FosterMillerVehicle, StaticEquilibriumIsARestPoint) {
  fm::static_point eq;
  const auto sys = at_equilibrium(eq);
  ASSERT_TRUE(eq.converged);
  EXPECT_NEAR(eq.pitch, 0.0, 1e-6);
  std::printf("equilibrium h %.5f ft pt %.3f pc %.3f psf lambda %.4f a_fp %.3f ft2 W_fan %.3f lb/min %.4f hp\n",
              eq.h, eq.pt, eq.pc, eq.lambda, eq.a_fp, eq.w_supply, eq.fan_power);
  auto dx = sys.initial_state();
  sys(sys.initial_state(), dx, 0.0);
  // Rates relative to their scales: w' ~ g, pressure rates ~ n P Q/V ~ 1e4 psf/s.
  EXPECT_LT(std::abs(dx[sys.state_index("rb.w")]), 1e-7 * g);
  EXPECT_LT(std::abs(dx[sys.state_index("rb.q")]), 1e-6);
  EXPECT_LT(std::abs(dx[sys.state_index("fm.pt")]), 1e-4);
  EXPECT_LT(std::abs(dx[sys.state_index("fm.pc")]), 1e-4);
}

// Largest difference over 0.4 s between the simulation from eq + dx0 and the linear
// prediction of state `probe`.
double linear_vs_nonlinear(sys_t sys, const easy::linear_model& lin, const char* perturbed, double eps,
                           const char* probe) {
  const Eigen::EigenSolver<Eigen::MatrixXd> es(lin.A);
  const auto eq = sys.initial_state();
  std::size_t ip = 0, iq = 0;
  for (std::size_t i = 0; i < lin.state_names.size(); ++i) {
    if (lin.state_names[i] == perturbed) ip = i;
    if (lin.state_names[i] == probe) iq = i;
  }
  Eigen::VectorXd dx0 = Eigen::VectorXd::Zero(lin.A.rows());
  dx0[static_cast<Eigen::Index>(ip)] = eps;
  const Eigen::MatrixXcd v = es.eigenvectors();
  const Eigen::VectorXcd c = v.partialPivLu().solve(dx0.cast<std::complex<double>>());
  auto x = eq;
  x[sys.state_index(perturbed)] += eps;
  sys.set_initial_state(x);
  const auto run = easy::simulate(sys, {.t1 = 0.4, .rtol = 1e-10, .atol = 1e-12, .print_interval = 0.005,
                                        .record = {probe}});
  const double x_eq = eq[sys.state_index(probe)];
  double worst = 0;
  for (std::size_t i = 0; i < run.history.rows(); ++i) {
    const double t = run.history.time()[i];
    const Eigen::VectorXcd modes = (es.eigenvalues() * t).array().exp() * c.array();
    const double linear = (v * modes)[static_cast<Eigen::Index>(iq)].real();
    worst = std::max(worst, std::abs(run.history.at(i, probe) - x_eq - linear));
  }
  return worst;
}

TEST(FosterMillerVehicle, HeaveAndPitchModesMatchSmallPerturbations) {
  fm::static_point eq;
  auto sys = at_equilibrium(eq);
  ASSERT_TRUE(eq.converged);
  const auto lin = easy::linearize(sys, sys.initial_state(), sys.inputs(), {.outputs = {"rb.z"}});
  const Eigen::EigenSolver<Eigen::MatrixXd> es(lin.A);
  int oscillatory = 0;
  for (int k = 0; k < es.eigenvalues().size(); ++k) {
    const auto l = es.eigenvalues()[k];
    std::printf("eigenvalue %+.4f %+.4fi  (%.3f Hz, zeta %.3f)\n", l.real(), l.imag(), std::abs(l) / (2 * easy::pi),
                -l.real() / std::abs(l));
    EXPECT_LT(l.real(), 0) << "an unstable mode " << l;
    oscillatory += l.imag() > 1 ? 1 : 0;
  }
  EXPECT_GE(oscillatory, 1);
  // Heave: raise the body by 2 mm (the footprint penetration is ~0.1 ft); pitch: 0.02 deg.
  // Second-order terms ~ eps/penetration ~ 2 %: allow 5 % of the perturbation.
  const double dz = 0.002, dth = 0.02;
  EXPECT_LT(linear_vs_nonlinear(sys, lin, "rb.z", -dz, "rb.z"), 0.05 * dz);
  EXPECT_LT(linear_vs_nonlinear(sys, lin, "rb.pit", dth, "rb.pit"), 0.05 * dth);
}

// ½ m w² + ½ Iyy q² + m g h + E_t + E_c [ft·lb] at one row.
double energy(const easy::time_history& h, std::size_t i, double n) {
  namespace dc = easy::detail::cushion;
  const double pa = 14.696 * 144;
  const double w = h.at(i, "rb.w"), q = h.at(i, "rb.q") * easy::rad_per_deg, hh = h.at(i, "rb.h");
  return 0.5 * mass * w * w + 0.5 * iyy * q * q + weight * hh +
         dc::polytropic_energy(pa + h.at(i, "fm.pt"), h.at(i, "fm.vt"), pa, n) +
         dc::polytropic_energy(pa + h.at(i, "fm.pc"), h.at(i, "fm.vc"), pa, n);
}

TEST(FosterMillerVehicle, DropEnergyBookkeeping) {
  // Sealed: no fan, no orifices, no damping, frozen sides (HYCURV constant: the side height
  // does no work; a pressure-dependent H(λ) is not derived from a potential, see docs).
  auto p = trunk();
  p.shape.side_height = {1.1};
  p.fan_static = {0.0};
  p.cd_jet = p.cd_gap = p.cd_footprint = p.cd_relief = 0;
  p.damping = 0;
  for (const bool sealed : {true, false}) {
    if (!sealed) {
      p.cd_jet = 0.6;
      p.cd_gap = 0.6;
    }
    sys_t sys;
    fm::configure(sys, mass, iyy, p);
    // Sealed: start in contact (a sealed cushion would otherwise stop the body on its air
    // spring before the trunk touches); open: a 4 ft/s drop from 0.3 ft above touchdown.
    sys.set_initial("rb.z", sealed ? -2.06 : -2.4);
    sys.set_initial("rb.w", sealed ? 1.0 : 4.0);  // sink [ft/s]
    sys.set_initial("rb.q", 3.0);                  // and a pitch rate [deg/s]
    sys.set_initial("fm.pt", 60);
    sys.set_initial("fm.pc", sealed ? 40 : 20);
    const auto run = easy::simulate(sys, {.t1 = 0.5, .rtol = 1e-11, .atol = 1e-12, .print_interval = 0.002,
                                          .record = {"rb.w", "rb.q", "rb.h", "rb.pit", "fm.pt", "fm.pc", "fm.vt", "fm.vc",
                                                     "fm.a_fp"}});
    const double e0 = energy(run.history, 0, 1.4);
    double worst = 0, rise = 0, fp = 0, prev = e0, travel = 0, pc_max = 0;
    for (std::size_t i = 0; i < run.history.rows(); ++i) {
      const double e = energy(run.history, i, 1.4);
      worst = std::max(worst, std::abs(e - e0));
      rise = std::max(rise, e - prev);
      prev = e;
      fp = std::max(fp, run.history.at(i, "fm.a_fp"));
      pc_max = std::max(pc_max, run.history.at(i, "fm.pc"));
      if (i > 0)
        travel += std::abs(run.history.at(i, "rb.h") - run.history.at(i - 1, "rb.h")) +
                  6.0 * easy::rad_per_deg * std::abs(run.history.at(i, "rb.pit") - run.history.at(i - 1, "rb.pit"));
    }
    ASSERT_GT(fp, 2.0);  // the trunk is on the ground
    std::printf("%s drop: E0 %.2f ft·lb, largest |E − E0| %.3g, largest rise per step %.3g, E_end %.2f\n",
                sealed ? "sealed" : "open", e0, worst, rise, prev);
    // Sealed: the trunk's footprint loads are exactly −∂(E_t)/∂h_j, but the cushion's ground
    // area A_c carries the corner terms of eq. P1 ((b/2)² tan(turn/2) at each junction) that
    // its volume V_c = A_ref h − Σ w A/2 does not: the model is conservative to that order
    // (as TK's, which shares it). Bound: p_c,max × Σ_corners (b_max/2)² tan(turn/2) × the
    // travel of the footprints (c.g. heave + 6 ft × pitch); b ≤ 0.9 ft here, Σ tan = 3.28 for
    // 4 chords per end (six 45° and four 22.5° turns). The integrator's share is ~1e-8 E0.
    if (sealed) {
      const double corner_area = 3.28 * 0.45 * 0.45;
      std::printf("  corner bound %.3g ft·lb (pc_max %.2f psf, travel %.4f ft)\n", pc_max * corner_area * travel,
                  pc_max, travel);
      EXPECT_LT(worst, pc_max * corner_area * travel + 1e-6 * std::abs(e0));
      EXPECT_GT(travel, 0.05);
    }
    else {
      EXPECT_LT(rise, 1e-6 * std::abs(e0));  // throttling only dissipates
      EXPECT_LT(prev, e0 - 1.0);
    }
  }
}

}  // namespace
