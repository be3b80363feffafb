// The Foster-Miller mode's vehicles (heave-pitch on TT, heave-pitch-roll on its own body):
// STATIC's equilibrium is a rest point of the dynamic models; the heave, pitch and roll modes of
// easy::linearize (exact Jacobian on the dual scalar) predict small-perturbation simulations of
// the nonlinear model (roll: frequency, damping, decay rate); the linear roll stiffness is
// STATIC's dM_x/dφ; a level drop does not roll, a rolled release rights itself, the roll moment
// is odd; a sealed drop conserves kinetic + potential + polytropic energy (to the corner-term
// bound) and an open one only dissipates.
#include "easy/components/cushion/foster_miller/fm_vehicle.hpp"

#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <complex>
#include <cstdio>
#include <string>
#include <type_traits>
#include <vector>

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
template <class Sys>
double linear_vs_nonlinear(Sys sys, const easy::linear_model& lin, const char* perturbed, double eps,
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

// ½ m w² + ½ Iyy q² + m g h + E_t + E_c [ft·lb] at one row (TT's states w, q); with roll
// (heave_pitch_roll_body's zd, pitd, rold) ½ m z'² + ½ Ixx φ'² + ½ (Iyy c²φ + Izz s²φ) θ'² + ...
constexpr double ixx = 500, izz = 1900;  // slug·ft²: a 12 ft × 6 ft vehicle, Ixx ≈ Iyy (6/12)²·1.3
template <bool Roll>
double energy(const easy::time_history& h, std::size_t i, double n) {
  namespace dc = easy::detail::cushion;
  const double pa = 14.696 * 144, d2r = easy::rad_per_deg;
  double kinetic = 0;
  if constexpr (Roll) {
    const double zd = h.at(i, "rb.zd"), thd = h.at(i, "rb.pitd") * d2r, phd = h.at(i, "rb.rold") * d2r;
    const double sp = std::sin(h.at(i, "rb.rol") * d2r);
    kinetic = 0.5 * mass * zd * zd + 0.5 * ixx * phd * phd + 0.5 * (iyy * (1 - sp * sp) + izz * sp * sp) * thd * thd;
  } else {
    const double w = h.at(i, "rb.w"), q = h.at(i, "rb.q") * d2r;
    kinetic = 0.5 * mass * w * w + 0.5 * iyy * q * q;
  }
  return kinetic + weight * h.at(i, "rb.h") + dc::polytropic_energy(pa + h.at(i, "fm.pt"), h.at(i, "fm.vt"), pa, n) +
         dc::polytropic_energy(pa + h.at(i, "fm.pc"), h.at(i, "fm.vc"), pa, n);
}

// A sealed drop in contact and an open drop from 0.3 ft above touchdown, with a pitch rate
// (and, with Roll, an initial roll and roll rate).
template <bool Roll>
void drop_energy_bookkeeping() {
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
    std::conditional_t<Roll, fm::heave_pitch_roll_system, sys_t> sys;
    std::vector<std::string> record{"rb.h", "rb.pit", "fm.pt", "fm.pc", "fm.vt", "fm.vc", "fm.a_fp"};
    if constexpr (Roll) {
      fm::configure(sys, {.mass = mass, .ixx = ixx, .iyy = iyy, .izz = izz}, p);
      sys.set_initial("rb.zd", sealed ? 1.0 : 4.0);  // sink [ft/s]
      sys.set_initial("rb.pitd", 3.0);               // pitch rate [deg/s]
      sys.set_initial("rb.rol", 0.3);                // roll [deg]
      sys.set_initial("rb.rold", 4.0);               // roll rate [deg/s]
      for (const char* r : {"rb.zd", "rb.pitd", "rb.rol", "rb.rold"}) record.emplace_back(r);
    } else {
      fm::configure(sys, mass, iyy, p);
      sys.set_initial("rb.w", sealed ? 1.0 : 4.0);  // sink [ft/s]
      sys.set_initial("rb.q", 3.0);                  // and a pitch rate [deg/s]
      for (const char* r : {"rb.w", "rb.q"}) record.emplace_back(r);
    }
    // Sealed: start in contact (a sealed cushion would otherwise stop the body on its air
    // spring before the trunk touches); open: a 4 ft/s drop from 0.3 ft above touchdown.
    sys.set_initial("rb.z", sealed ? -2.06 : -2.4);
    sys.set_initial("fm.pt", 60);
    sys.set_initial("fm.pc", sealed ? 40 : 20);
    const auto run = easy::simulate(sys, {.t1 = 0.5, .rtol = 1e-11, .atol = 1e-12, .print_interval = 0.002,
                                          .record = record});
    const double e0 = energy<Roll>(run.history, 0, 1.4);
    double worst = 0, rise = 0, fp = 0, prev = e0, travel = 0, pc_max = 0, roll_travel = 0;
    for (std::size_t i = 0; i < run.history.rows(); ++i) {
      const double e = energy<Roll>(run.history, i, 1.4);
      worst = std::max(worst, std::abs(e - e0));
      rise = std::max(rise, e - prev);
      prev = e;
      fp = std::max(fp, run.history.at(i, "fm.a_fp"));
      pc_max = std::max(pc_max, run.history.at(i, "fm.pc"));
      if (i == 0) continue;
      travel += std::abs(run.history.at(i, "rb.h") - run.history.at(i - 1, "rb.h")) +
                6.0 * easy::rad_per_deg * std::abs(run.history.at(i, "rb.pit") - run.history.at(i - 1, "rb.pit"));
      if constexpr (Roll) {
        const double dr = 3.0 * easy::rad_per_deg * std::abs(run.history.at(i, "rb.rol") - run.history.at(i - 1, "rb.rol"));
        travel += dr;
        roll_travel += dr;
      }
    }
    ASSERT_GT(fp, 2.0);  // the trunk is on the ground
    std::printf("%s%s drop: E0 %.2f ft·lb, largest |E − E0| %.3g, largest rise per step %.3g, E_end %.2f\n",
                sealed ? "sealed" : "open", Roll ? " rolled" : "", e0, worst, rise, prev);
    // Sealed: the trunk's footprint loads are exactly −∂(E_t)/∂h_j, but the cushion's ground
    // area A_c carries the corner terms of eq. P1 ((b/2)² tan(turn/2) at each junction) that
    // its volume V_c = A_ref h − Σ w A/2 does not: the model is conservative to that order
    // (as TK's, which shares it). Bound: p_c,max × Σ_corners (b_max/2)² tan(turn/2) × the
    // travel of the footprints (c.g. heave + 6 ft × pitch + 3 ft × roll); b ≤ 0.9 ft here,
    // Σ tan = 3.28 for 4 chords per end (six 45° and four 22.5° turns). The integrator's share
    // is ~1e-8 E0.
    if (sealed) {
      const double corner_area = 3.28 * 0.45 * 0.45;
      std::printf("  corner bound %.3g ft·lb (pc_max %.2f psf, travel %.4f ft, of it roll %.4f ft)\n",
                  pc_max * corner_area * travel, pc_max, travel, roll_travel);
      EXPECT_LT(worst, pc_max * corner_area * travel + 1e-6 * std::abs(e0));
      EXPECT_GT(travel, 0.05);
      if constexpr (Roll) {
        EXPECT_GT(roll_travel, 0.005);  // the roll was exercised
      }
    } else {
      EXPECT_LT(rise, 1e-6 * std::abs(e0));  // throttling only dissipates
      EXPECT_LT(prev, e0 - 1.0);
    }
  }
}

TEST(FosterMillerVehicle, DropEnergyBookkeeping) { drop_energy_bookkeeping<false>(); }

// ---- The heave-pitch-roll vehicle (heave_pitch_roll_model: FM on heave_pitch_roll_body) ----

using roll_sys_t = fm::heave_pitch_roll_system;
const fm::heave_pitch_roll_body<>::params body{.mass = mass, .ixx = ixx, .iyy = iyy, .izz = izz};

roll_sys_t roll_at_equilibrium(fm::static_point& eq, const easy::foster_miller_trunk<>::params& p = trunk()) {
  roll_sys_t sys;
  fm::configure(sys, body, p);
  eq = fm::static_equilibrium(sys.component<"fm">(), weight, 2.0);
  fm::set_static_point(sys, eq);
  return sys;
}

Eigen::VectorXcd sorted_eigenvalues(const Eigen::MatrixXd& a) {
  Eigen::VectorXcd l = Eigen::EigenSolver<Eigen::MatrixXd>(a).eigenvalues();
  std::sort(l.begin(), l.end(), [](auto x, auto y) { return x.real() != y.real() ? x.real() < y.real() : x.imag() < y.imag(); });
  return l;
}

TEST(FosterMillerRollVehicle, LevelRestPointAndTheHeavePitchModesOfTt) {
  // STATIC's level equilibrium is a rest point of the three-DOF model, and its heave and pitch
  // modes are the heave-pitch model's (TT) to roundoff: at a level rest both bodies linearize to
  // the same heave and pitch equations; the roll pair is the extra one.
  fm::static_point eq;
  auto sys = roll_at_equilibrium(eq);
  ASSERT_TRUE(eq.converged);
  EXPECT_NEAR(eq.roll, 0.0, 1e-6);
  auto dx = sys.initial_state();
  sys(sys.initial_state(), dx, 0.0);
  EXPECT_LT(std::abs(dx[sys.state_index("rb.zd")]), 1e-7 * g);
  EXPECT_LT(std::abs(dx[sys.state_index("rb.pitd")]), 1e-6);
  EXPECT_LT(std::abs(dx[sys.state_index("rb.rold")]), 1e-9);
  EXPECT_LT(std::abs(dx[sys.state_index("fm.pt")]), 1e-4);
  const auto lin = easy::linearize(sys, sys.initial_state(), sys.inputs(), {.outputs = {"rb.z"}});
  fm::static_point eq2;
  auto tt = at_equilibrium(eq2);
  const auto lin_tt = easy::linearize(tt, tt.initial_state(), tt.inputs(), {.outputs = {"rb.z"}});
  const auto l3 = sorted_eigenvalues(lin.A), l2 = sorted_eigenvalues(lin_tt.A);
  ASSERT_EQ(l3.size(), l2.size() + 2);
  // Each TT eigenvalue is one of the three-DOF model's (relative 1e-7: eigenvalues of a
  // non-normal 6x6 from an exact Jacobian, conditioning ~1e3).
  for (const auto& l : l2) {
    double best = 1e300;
    for (const auto& m : l3) best = std::min(best, std::abs(l - m));
    EXPECT_LT(best, 1e-7 * (1 + std::abs(l))) << "TT eigenvalue " << l << " missing";
  }
}

// The roll block of A about the level rest: φ'' = a φ + b φ' (by left-right symmetry roll
// decouples from heave, pitch and the pressures to first order).
struct roll_block {
  double stiffness, damping;  // −a·Ixx [ft·lb/rad], −b·Ixx [ft·lb·s/rad]
  std::complex<double> eigenvalue;
};
roll_block roll_mode(const easy::linear_model& lin) {
  const auto ir = lin.state_index("rb.rol"), ird = lin.state_index("rb.rold");
  const double a = lin.A(static_cast<Eigen::Index>(ird), static_cast<Eigen::Index>(ir));
  const double b = lin.A(static_cast<Eigen::Index>(ird), static_cast<Eigen::Index>(ird));
  return {-a * ixx, -b * ixx, 0.5 * b + std::sqrt(std::complex<double>(0.25 * b * b + a))};
}

// Times of the zero crossings of `col` (linear interpolation between rows) and the magnitudes
// of its extremes (where `rate` crosses zero, interpolated linearly in the rate).
struct crossings {
  std::vector<double> zeros, extremes;
};
crossings crossings_of(const easy::time_history& h, const char* col, const char* rate) {
  crossings c;
  for (std::size_t i = 1; i < h.rows(); ++i) {
    const double a = h.at(i - 1, col), b = h.at(i, col), t0 = h.time()[i - 1], t1 = h.time()[i];
    if ((a > 0) != (b > 0)) c.zeros.push_back(t0 + (t1 - t0) * a / (a - b));
    const double va = h.at(i - 1, rate), vb = h.at(i, rate);
    if (i > 1 && (va > 0) != (vb > 0)) c.extremes.push_back(std::abs(a + (b - a) * va / (va - vb)));
  }
  return c;
}

TEST(FosterMillerRollVehicle, RollModePredictsARollPerturbation) {
  // Two trunks: the test trunk (damping 500 lb·s/ft³: the roll mode is overdamped) and the same
  // with damping 20 (lightly damped: a measurable frequency). A 0.05° roll release: the roll
  // footprints move by 0.05° × 3 ft = 2.6e-3 ft against a ~0.1 ft penetration, and by symmetry
  // the first nonlinear term is cubic: the nonlinear response departs from the linear one by
  // ~(2.6 %)² ~ 1e-3. Allowed: 1 % of the perturbation over 0.4 s, 1 % on the decay rate, the
  // damped frequency and the damping ratio (the interpolation errors of the measurements at
  // 5e-4 s rows, ~(ω Δt)²/8, are below 1e-5).
  for (const double damping : {500.0, 20.0}) {
    auto p = trunk();
    p.damping = damping;
    fm::static_point eq;
    auto sys = roll_at_equilibrium(eq, p);
    ASSERT_TRUE(eq.converged);
    const auto lin = easy::linearize(sys, sys.initial_state(), sys.inputs(), {.outputs = {"rb.z"}});
    const auto rm = roll_mode(lin);
    const double wn = std::sqrt(rm.stiffness / ixx), zeta = rm.damping / (2 * std::sqrt(rm.stiffness * ixx));
    std::printf("damping %.0f: roll mode %+.4f %+.4fi 1/s (wn %.4f rad/s, zeta %.4f), k_phi %.1f ft·lb/rad, "
                "c_phi %.2f ft·lb·s/rad\n", damping, rm.eigenvalue.real(), rm.eigenvalue.imag(), wn, zeta,
                rm.stiffness, rm.damping);
    // Left-right symmetry: the roll rows and columns couple to nothing else (roundoff ~1e-13).
    const auto ir = static_cast<Eigen::Index>(lin.state_index("rb.rol"));
    const auto ird = static_cast<Eigen::Index>(lin.state_index("rb.rold"));
    double coupling = 0;
    for (Eigen::Index k = 0; k < lin.A.rows(); ++k)
      if (k != ir && k != ird)
        coupling = std::max({coupling, std::abs(lin.A(ird, k)), std::abs(lin.A(k, ir)), std::abs(lin.A(k, ird))});
    EXPECT_LT(coupling, 1e-9);
    const auto all = sorted_eigenvalues(lin.A);
    double best = 1e300;
    for (const auto& l : all) best = std::min(best, std::abs(l - rm.eigenvalue));
    EXPECT_LT(best, 1e-7 * wn);
    for (const auto& l : all) EXPECT_LT(l.real(), 0) << "an unstable mode " << l;
    const double dphi = 0.05;
    const double err = linear_vs_nonlinear(sys, lin, "rb.rol", dphi, "rb.rol");
    std::printf("  roll release %.2f deg: largest linear-nonlinear difference %.3g deg\n", dphi, err);
    EXPECT_LT(err, 0.01 * dphi);
    auto x = sys.initial_state();
    x[sys.state_index("rb.rol")] += dphi;
    sys.set_initial_state(x);
    const auto run = easy::simulate(sys, {.t1 = 2.0, .rtol = 1e-10, .atol = 1e-12, .print_interval = 5e-4,
                                          .record = {"rb.rol", "rb.rold"}});
    const auto c = crossings_of(run.history, "rb.rol", "rb.rold");
    if (zeta > 1) {
      // Overdamped: no crossing; after the fast root has died (e^(−57·0.5)), ln φ falls at the
      // slow root's rate.
      EXPECT_TRUE(c.zeros.empty());
      const double slow = rm.eigenvalue.real();  // the root nearer zero
      const std::size_t i1 = 1000, i2 = 2000;    // t = 0.5 s and 1.0 s
      const double rate = std::log(run.history.at(i2, "rb.rol") / run.history.at(i1, "rb.rol")) /
                          (run.history.time()[i2] - run.history.time()[i1]);
      std::printf("  decay rate %.5f 1/s (linear %.5f)\n", rate, slow);
      EXPECT_NEAR(rate, slow, 0.01 * std::abs(slow));
    } else {
      ASSERT_GE(c.zeros.size(), 4u);
      ASSERT_GE(c.extremes.size(), 3u);
      const double wd = easy::pi * (c.zeros.size() - 1) / (c.zeros.back() - c.zeros.front());
      const double delta = std::log(c.extremes[0] / c.extremes[1]);  // π ζ / sqrt(1 − ζ²)
      const double zeta_sim = delta / std::sqrt(easy::pi * easy::pi + delta * delta);
      std::printf("  simulated: %zu zero crossings, omega_d %.5f rad/s (linear %.5f), zeta %.5f (linear %.5f)\n",
                  c.zeros.size(), wd, rm.eigenvalue.imag(), zeta_sim, zeta);
      EXPECT_NEAR(wd, rm.eigenvalue.imag(), 0.01 * rm.eigenvalue.imag());
      EXPECT_NEAR(zeta_sim, zeta, 0.01 * zeta);
    }
  }
}

TEST(FosterMillerRollVehicle, StaticRollStiffnessIsTheLinearModels) {
  // dM_x/dφ of STATIC's roll load map at the level equilibrium (pressures at rest, h and θ held)
  // against the linear model's stiffness with the pressure states at rest,
  // k = −Ixx (A_φ'φ − A_φ'p A_pp⁻¹ A_pφ). Central differences over ±0.01° and ±0.005°, and their
  // Richardson extrapolation (4 k(δ/2) − k(δ))/3: the differences' truncation is measured to
  // scale as δ² (1.05e-4 and 2.6e-5 relative: M_x stiffens by ~10 % at 0.25°), the
  // extrapolation's O(δ⁴) remainder is ~1e-9; STATIC's convergence (moments to 1e-9 W·ft) adds
  // ~1e-9 × 3217 ft·lb / 1.7e-4 rad ~ 2e-2 ft·lb/rad of 5e4, 4e-7: allowed 2e-6 relative.
  fm::static_point eq;
  auto sys = roll_at_equilibrium(eq);
  ASSERT_TRUE(eq.converged);
  const auto lin = easy::linearize(sys, sys.initial_state(), sys.inputs(), {.outputs = {"rb.z"}});
  auto idx = [&](const char* n) { return static_cast<Eigen::Index>(lin.state_index(n)); };
  const Eigen::Index ir = idx("rb.rol"), ird = idx("rb.rold"), ip[2] = {idx("fm.pt"), idx("fm.pc")};
  Eigen::Matrix2d app;
  Eigen::Vector2d apf, afp;
  for (int i = 0; i < 2; ++i) {
    apf[i] = lin.A(ip[i], ir);
    afp[i] = lin.A(ird, ip[i]);
    for (int j = 0; j < 2; ++j) app(i, j) = lin.A(ip[i], ip[j]);
  }
  const double k_lin = -ixx * (lin.A(ird, ir) - afp.dot(app.partialPivLu().solve(apf)));
  auto k_static = [&](double step) {
    const auto map = fm::load_map(sys.component<"fm">(), fm::load_axis::roll, {-step, step}, eq);
    return -(map[1].mx - map[0].mx) / (2 * step * easy::rad_per_deg);
  };
  const double k1 = k_static(0.01), k2 = k_static(0.005), k_static_0 = (4 * k2 - k1) / 3;
  std::printf("roll stiffness: STATIC %.4f (step 0.01 deg), %.4f (0.005 deg), extrapolated %.4f; linear %.4f "
              "ft·lb/rad\n", k1, k2, k_static_0, k_lin);
  EXPECT_GT(k_lin, 0);
  EXPECT_NEAR(k_static_0, k_lin, 2e-6 * k_lin);
  EXPECT_NEAR(k_lin, roll_mode(lin).stiffness, 1e-9 * k_lin);  // the pressures do not move with φ
}

// The same bookkeeping for the heave-pitch-roll body: ½ Ixx φ'² and ½ J(φ) θ'² join the kinetic
// energy, the roll joins the footprint travel of the corner bound.
TEST(FosterMillerRollVehicle, RolledDropEnergyBookkeeping) { drop_energy_bookkeeping<true>(); }

TEST(FosterMillerRollVehicle, SymmetryHeaveDropDoesNotRollAndARolledReleaseRights) {
  fm::static_point eq;
  auto sys = roll_at_equilibrium(eq);
  ASSERT_TRUE(eq.converged);
  const auto x0 = sys.initial_state();
  // A level 4 ft/s drop from 0.3 ft above the equilibrium: the loads of mirrored segments cancel
  // to roundoff (~1e-12 ft·lb), so roll stays at roundoff.
  auto x = x0;
  x[sys.state_index("rb.z")] = -(eq.h + 0.3);
  x[sys.state_index("rb.zd")] = 4.0;
  sys.set_initial_state(x);
  const auto drop = easy::simulate(sys, {.t1 = 1.0, .rtol = 1e-9, .atol = 1e-11, .print_interval = 0.002,
                                         .record = {"rb.rol", "fm.mx", "fm.a_fp"}});
  double roll = 0, mx = 0, fp = 0;
  for (std::size_t i = 0; i < drop.history.rows(); ++i) {
    roll = std::max(roll, std::abs(drop.history.at(i, "rb.rol")));
    mx = std::max(mx, std::abs(drop.history.at(i, "fm.mx")));
    fp = std::max(fp, drop.history.at(i, "fm.a_fp"));
  }
  std::printf("level drop: largest |roll| %.3g deg, |M_x| %.3g ft·lb, footprint %.3f ft²\n", roll, mx, fp);
  ASSERT_GT(fp, 2.0);
  EXPECT_LT(mx, 1e-8 * weight);
  EXPECT_LT(roll, 1e-9);
  // Released at 0.2° of roll from STATIC's level equilibrium (within the range where every
  // segment stays on the ground: the up side lifts off near 0.5° at this height and the cushion
  // vents, see the roll map): overdamped, φ never changes sign and decays with the slow roll
  // root (−1.73 1/s): below 1e-3 of φ0 after 5 s (e^(−8.6) = 1.8e-4).
  const double phi0 = 0.2;
  x = x0;
  x[sys.state_index("rb.rol")] = phi0;
  sys.set_initial_state(x);
  const auto rel = easy::simulate(sys, {.t1 = 5.0, .rtol = 1e-9, .atol = 1e-11, .print_interval = 0.01,
                                        .record = {"rb.rol"}});
  double smallest = 1e300;
  for (std::size_t i = 0; i < rel.history.rows(); ++i) smallest = std::min(smallest, rel.history.at(i, "rb.rol"));
  const double last = rel.history.at(rel.history.rows() - 1, "rb.rol");
  std::printf("rolled release %.2f deg: roll at 5 s %.3g deg, smallest %.3g deg\n", phi0, last, smallest);
  EXPECT_GT(smallest, 0);
  EXPECT_LT(last, 1e-3 * phi0);
  // The restoring moment is odd in φ and restoring (STATIC's roll map, each point from the
  // equilibrium's pressures): M_x(−φ) = −M_x(φ) to roundoff (mirrored segments; allowed 1e-9).
  for (const double phi : {0.1, 0.2, 0.25}) {
    const auto pos = fm::static_pressures(sys.component<"fm">(), eq.h, 0.0, phi, {}, eq.pt, eq.pc);
    const auto neg = fm::static_pressures(sys.component<"fm">(), eq.h, 0.0, -phi, {}, eq.pt, eq.pc);
    std::printf("  roll %+.2f deg: M_x %+.4f, at %+.2f: %+.4f ft·lb\n", phi, pos.mx, -phi, neg.mx);
    ASSERT_TRUE(pos.converged && neg.converged);
    EXPECT_LT(pos.mx, 0);
    EXPECT_NEAR(pos.mx, -neg.mx, 1e-9 * std::abs(pos.mx));
  }
}

}  // namespace
