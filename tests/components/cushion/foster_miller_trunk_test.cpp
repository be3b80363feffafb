// FM in the EASY mode against TK for the same trunk: with frozen sides (HYCURV constant) both
// models are the same physics, so the loads, volumes, flows and pressure rates agree to
// round-off at any pose and pressures, and FM's STATIC pressures are a rest point of TK; with a
// pressure-dependent side height the difference is the CDVCHP/HYCURV effect, of the size that
// H'(λ) predicts. The parameter rules, with the instance named through a system.
#include "easy/components/cushion/foster_miller_trunk.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "easy/components/cushion/foster_miller/fm_static.hpp"
#include "easy/components/cushion/trunk_inelastic.hpp"
#include "easy/core/model.hpp"
#include "easy/core/system.hpp"

namespace {

namespace fm = easy::foster_miller;
using fm_trunk = easy::foster_miller_trunk<>;
using tk_system = easy::system<easy::model<
    easy::instance<"tk", easy::trunk_inelastic>, easy::external<"h", "ft">, easy::external<"zd", "ft/s">,
    easy::external<"pit", "deg">, easy::external<"pitd", "deg/s">, easy::external<"rol", "deg">,
    easy::external<"w_fan", "lb/min">, easy::connect<"h", "tk.h">, easy::connect<"zd", "tk.zd">,
    easy::connect<"pit", "tk.pit">, easy::connect<"pitd", "tk.pitd">, easy::connect<"rol", "tk.rol">,
    easy::connect<"w_fan", "tk.w_fan">>>;
using fm_system = easy::system<easy::model<
    easy::instance<"fm", easy::foster_miller_trunk>, easy::external<"h", "ft">, easy::external<"zd", "ft/s">,
    easy::external<"pit", "deg">, easy::external<"pitd", "deg/s">, easy::connect<"h", "fm.h">,
    easy::connect<"zd", "fm.zd">, easy::connect<"pit", "fm.pit">, easy::connect<"pitd", "fm.pitd">>>;

// The same 12 ft × 6 ft racetrack, circles R = 0.8 ft with centres 0.3 ft below the plane.
fm_trunk::params fm_params() {
  fm_trunk::params p;
  p.plan = {.x0 = 0.4, .side_length = 6, .half_width = 3, .attach_z = 1, .side_segments = 3, .end_segments = 4};
  p.shape = {.side_height = {1.1}, .side_radius = 0.8, .end_radius = 0.8, .end_center_depth = 0.3};
  return p;
}
easy::trunk_inelastic<>::params tk_params() {
  easy::trunk_inelastic<>::params p;
  p.types = {easy::trunk_section_type{.radius = 0.8, .center_depth = 0.3, .jet_area = 1.0, .hole_density = 0}};
  p.elements = easy::racetrack_periphery(0.4, 6, 3, 1.0, 3, 4, 0, 0);
  p.ceiling_z = 1.0;
  p.cushion_volume = 2.0;
  p.trunk_volume = 1.0;
  p.friction = 0;
  p.film_gap = 0.002;
  p.damping_area = {0, 20};  // c(A) = 500 A lb·s/ft: FM's 500 lb·s/ft³ per ft² of footprint
  p.damping = {0, 10000};
  return p;
}

struct tk_eval {
  tk_system sys;
  explicit tk_eval(const easy::trunk_inelastic<>::params& p) { sys.set_params<"tk">(p); }
  // Outputs and rates at a pose [ft, ft/s, deg, deg/s] and pressures [psfg] with the fan flow w.
  void at(double h, double zd, double pit, double pitd, double rol, double pt, double pc, double w) {
    sys.set_input("h", h);
    sys.set_input("zd", zd);
    sys.set_input("pit", pit);
    sys.set_input("pitd", pitd);
    sys.set_input("rol", rol);
    sys.set_input("w_fan", w);
    x = sys.initial_state();
    x[sys.state_index("tk.pt")] = pt;
    x[sys.state_index("tk.pc")] = pc;
    dx = x;
    sys(x, dx, 0.0);
  }
  double v(const char* n) const { return sys.value(n, x, 0.0); }
  tk_system::state_type x, dx;
};

TEST(FosterMillerTrunk, FrozenSidesReproduceTkExactly) {
  const fm_trunk f(fm_params());
  tk_eval tk(tk_params());
  struct pose { double h, zd, pit, pitd, rol, pt, pc; };
  for (const pose& q : {pose{2.2, 0.0, 0.0, 0.0, 0.0, 70, 45}, pose{1.95, 0.0, 0.0, 0.0, 0.0, 90, 40},
                        pose{1.95, 1.5, 0.0, 0.0, 0.0, 90, 40}, pose{1.95, 0.0, 1.2, 0.0, 0.0, 90, 40},
                        pose{1.95, 0.0, 0.0, 0.0, 0.8, 90, 40}, pose{1.95, 1.5, 1.2, -3.0, 0.8, 90, 40},
                        pose{2.05, -0.7, -2.0, 2.0, -1.5, 55, 50}}) {
    const fm::vehicle_pose<double> v{q.h, q.zd, q.pit * easy::rad_per_deg, q.rol * easy::rad_per_deg,
                                     q.pitd * easy::rad_per_deg, 0, 0, 0};
    const auto r = f.evaluate(v, q.pt, q.pc, 0.0, 1.0, 518.67, 14.696);
    tk.at(q.h, q.zd, q.pit, q.pitd, q.rol, q.pt, q.pc, r.w_supply);
    // Same equations in a different order of summation: round-off, 1e-10 relative.
    auto near = [](double a, double b) { return std::abs(a - b) <= 1e-10 * (1 + std::abs(b)); };
    EXPECT_PRED2(near, r.lift, tk.v("tk.lift")) << q.h << " " << q.zd << " " << q.pit << " " << q.rol;
    EXPECT_PRED2(near, r.loads.fz, tk.v("tk.fz"));
    EXPECT_PRED2(near, r.loads.my, tk.v("tk.my"));
    EXPECT_PRED2(near, r.loads.mx, tk.v("tk.mx"));
    EXPECT_PRED2(near, r.shape.vt, tk.v("tk.vt"));
    EXPECT_PRED2(near, r.shape.vc, tk.v("tk.vc"));
    EXPECT_PRED2(near, r.shape.a_c, tk.v("tk.a_c"));
    EXPECT_PRED2(near, r.flow.w_jet, tk.v("tk.w_jet"));
    EXPECT_PRED2(near, r.flow.w_leak, tk.v("tk.w_leak"));
    EXPECT_PRED2(near, r.pt_rate, tk.dx[tk.sys.state_index("tk.pt")]);
    EXPECT_PRED2(near, r.pc_rate, tk.dx[tk.sys.state_index("tk.pc")]);
    EXPECT_EQ(r.shape.dvc_dlambda, 0.0);  // frozen sides: no CDVCHP
  }
}

TEST(FosterMillerTrunk, StaticLoadMapsAreRestPointsOfTk) {
  // STATIC on FM; each point's pressures must give TK zero chamber rates (TK's own static map
  // for the same trunk). Rates scale: ~n P Q/V ~ 1e4 psf/s; FM's Newton stops below 1e-9 of it.
  const fm_trunk f(fm_params());
  tk_eval tk(tk_params());
  const double weight = 100 * 32.174;
  const auto eq = fm::static_equilibrium(f, weight, 2.0);
  ASSERT_TRUE(eq.converged);
  EXPECT_NEAR(eq.lift, weight, 1e-6 * weight);
  EXPECT_NEAR(eq.roll, 0.0, 1e-6);  // symmetric trunk
  EXPECT_NEAR(eq.w_supply, eq.w_jet + eq.w_perf + eq.w_relief, 1e-8 * eq.w_supply);
  EXPECT_NEAR(eq.w_jet, eq.w_leak, 1e-8 * eq.w_supply);
  std::printf("FM static: h %.5f ft pitch %.5f deg pt %.3f pc %.3f psf W %.3f lb/min a_fp %.3f power %.4f hp\n",
              eq.h, eq.pitch, eq.pt, eq.pc, eq.w_supply, eq.a_fp, eq.fan_power);
  const auto heave = fm::load_map(f, fm::load_axis::heave, {1.9, 1.95, 2.0, 2.05, 2.1}, eq);
  const auto pitch = fm::load_map(f, fm::load_axis::pitch, {-2.0, -1.0, 0.0, 1.0, 2.0}, eq);
  const auto roll = fm::load_map(f, fm::load_axis::roll, {-2.0, 0.0, 2.0}, eq);
  for (const auto* map : {&heave, &pitch, &roll})
    for (const auto& s : *map) {
      ASSERT_TRUE(s.converged);
      tk.at(s.h, 0, s.pitch, 0, s.roll, s.pt, s.pc, s.w_supply);
      EXPECT_LT(std::abs(tk.dx[tk.sys.state_index("tk.pt")]), 1e-5) << s.h << " " << s.pitch << " " << s.roll;
      EXPECT_LT(std::abs(tk.dx[tk.sys.state_index("tk.pc")]), 1e-5);
      EXPECT_NEAR(tk.v("tk.lift"), s.lift, 1e-9 * s.lift);
      EXPECT_NEAR(tk.v("tk.my"), s.my, 1e-9 * s.lift);
      EXPECT_NEAR(tk.v("tk.mx"), s.mx, 1e-9 * s.lift);
    }
  for (const auto& s : pitch) std::printf("pitch %.2f my %.2f lift %.2f pt %.3f pc %.3f\n", s.pitch, s.my, s.lift, s.pt, s.pc);
  for (const auto& s : roll) std::printf("roll %.2f mx %.2f lift %.2f\n", s.roll, s.mx, s.lift);
  // Lift falls with height; the roll map of a trunk symmetric about its x-z plane is odd in φ
  // (moment) and even (lift), to the static solver's tolerance (1e-9 relative, 1e-6 allowed).
  for (std::size_t i = 1; i < heave.size(); ++i) EXPECT_LT(heave[i].lift, heave[i - 1].lift);
  EXPECT_NEAR(roll[0].mx, -roll[2].mx, 1e-6 * eq.lift);
  EXPECT_NEAR(roll[0].lift, roll[2].lift, 1e-6 * eq.lift);
  EXPECT_NEAR(roll[1].mx, 0.0, 1e-6 * eq.lift);
  EXPECT_GT(roll[0].mx, 0);  // left wing down: the left footprints push it back up (restoring)
  // With every segment on the ground the leak is the film alone, so the pressures do not
  // depend on the pose (pitch −1..1 deg); at ±2 deg an end lifts off, the cushion vents and
  // the lift collapses: the map is that of a sealed cushion with a sharp venting edge.
  EXPECT_NEAR(pitch[1].pt, pitch[3].pt, 1e-9 * pitch[1].pt);
  EXPECT_LT(pitch[0].lift, 0.2 * eq.lift);
}

TEST(FosterMillerTrunk, PressureDependentSideHeightDiffersByItsHycurvSlope) {
  // H(λ) = 1.1 + 0.2 (λ − λ0) through TK's frozen H at the equilibrium ratio λ0: at λ0 the
  // geometry, so the loads, are TK's; the rates differ only through CDVCHP (TK has none),
  // and a change Δλ moves the side footprints by ~ ∂b/∂H·H'·Δλ.
  const fm_trunk f0(fm_params());
  const auto eq = fm::static_equilibrium(f0, 100 * 32.174, 2.0);
  ASSERT_TRUE(eq.converged);
  auto p = fm_params();
  p.shape.side_height = {1.1 - 0.2 * eq.lambda, 0.2};
  const fm_trunk f1(p);
  const fm::vehicle_pose<double> v{eq.h, 0.5, 0, 0, 0, 0, 0, 0};
  const auto a = f0.evaluate(v, eq.pt, eq.pc, 0.0, 1.0, 518.67, 14.696);
  const auto b = f1.evaluate(v, eq.pt, eq.pc, 0.0, 1.0, 518.67, 14.696);
  EXPECT_NEAR(a.lift, b.lift, 1e-9 * a.lift);
  EXPECT_NEAR(a.shape.vc, b.shape.vc, 1e-9 * a.shape.vc);
  EXPECT_GT(b.shape.dvt_dlambda, 0);
  EXPECT_NE(a.pt_rate, b.pt_rate);
  // Off the design ratio the side height moves: at λ0 + 0.05 the side free height is 0.01 ft
  // lower, so every loaded side footprint grows, and the lift with it.
  const double dl = 0.05;  // λ0 ≈ 0.91: stay below 1 (HYCURV clamps λ to [0, 1])
  const auto c0 = f0.evaluate(v, eq.pt, eq.pt * (eq.lambda + dl), 0.0, 1.0, 518.67, 14.696);
  const auto c1 = f1.evaluate(v, eq.pt, eq.pt * (eq.lambda + dl), 0.0, 1.0, 518.67, 14.696);
  EXPECT_GT(c1.shape.a_fp, c0.shape.a_fp);
  EXPECT_NEAR(c1.h_side - c0.h_side, 0.2 * dl, 1e-12);
}

TEST(FosterMillerTrunk, RejectsBadParametersNamingTheInstance) {
  fm_system sys;
  auto p = fm_params();
  p.cd_jet = 1.5;
  try {
    sys.set_params<"fm">(p);
    FAIL() << "cd_jet 1.5 accepted";
  } catch (const easy::parameter_error& e) {
    EXPECT_EQ(e.instance(), "fm");
    EXPECT_EQ(e.parameter(), "cd_jet");
    EXPECT_EQ(e.value(), "1.5");
    EXPECT_NE(e.rule().find("[0, 1]"), std::string::npos);
  }
  auto bad = [](auto edit) {
    auto q = fm_params();
    edit(q);
    try {
      fm_trunk t(q);
    } catch (const easy::parameter_error& e) {
      return e.parameter();
    }
    return std::string("accepted");
  };
  EXPECT_EQ(bad([](auto& q) { q.fan_static = {}; }), "fan_static");
  EXPECT_EQ(bad([](auto& q) { q.duct_area = 0; }), "duct_area");
  EXPECT_EQ(bad([](auto& q) { q.polytropic_n = 2.0; }), "polytropic_n");
  EXPECT_EQ(bad([](auto& q) { q.shape.side_height = {1.7}; }), "shape.side_height");
  EXPECT_EQ(bad([](auto& q) { q.plan.side_segments = 0; }), "planform.side_segments");
  EXPECT_EQ(bad([](auto& q) { q.valve.spring_rate = -1; }), "valve.spring_rate");
  EXPECT_EQ(bad([](auto& q) { q.damping = -1; }), "damping");
  EXPECT_EQ(bad([](auto& q) { q.hole_density = 200; }), "hole_density");
  EXPECT_EQ(bad([](auto&) {}), "accepted");
  // set_parameter reaches a numeric field by its parameter_info name.
  sys.set_params<"fm">(fm_params());
  sys.set_parameter("fm.cd_gap", 0.5);
  EXPECT_EQ(sys.params<"fm">().cd_gap, 0.5);
  static_assert(fm_trunk::parameter_meaning.size() == fm_trunk::parameter_info.size());
}

}  // namespace

namespace {

TEST(FosterMillerTrunk, DynamicFanRestsOnTheStaticCharacteristic) {
  // With DYNFAN the inverse of FMFAN (the PARAMS defaults), the dynamic-fan variant's rest
  // point is the static-fan one and its fan flow lies on FMFAN; off the rest point the duct
  // accelerates the flow by 60 g A/L (p_fan − p_t).
  const fm_trunk s(fm_params());
  const easy::foster_miller_trunk_dynamic_fan<> d(fm_params());
  const auto a = fm::static_pressures(s, 2.0, 0.5, 0.0);
  const auto b = fm::static_pressures(d, 2.0, 0.5, 0.0);
  ASSERT_TRUE(a.converged && b.converged);
  EXPECT_NEAR(a.pt, b.pt, 1e-7 * a.pt);
  EXPECT_NEAR(a.pc, b.pc, 1e-7 * a.pc);
  EXPECT_NEAR(b.wf, fm::fan_static_flow(fm_params().fan_static, b.pt, 1.0), 1e-7 * b.wf);
  const fm::vehicle_pose<double> v{2.0, 0, 0.5 * easy::rad_per_deg, 0, 0, 0, 0, 0};
  const auto r = d.evaluate(v, b.pt, b.pc, b.wf + 1.0, 1.0, 518.67, 14.696);
  EXPECT_NEAR(r.p_fan, b.pt - 200.0 / 45, 1e-9);
  EXPECT_NEAR(r.wf_rate, 60 * fm::gravity_ft_s2 * 0.5 / 4.0 * (-200.0 / 45), 1e-9);
  // The dynamic variant has the fan state.
  using dyn_system = easy::system<easy::model<
      easy::instance<"fm", easy::foster_miller_trunk_dynamic_fan>, easy::external<"h", "ft">,
      easy::external<"zd", "ft/s">, easy::external<"pit", "deg">, easy::external<"pitd", "deg/s">,
      easy::connect<"h", "fm.h">, easy::connect<"zd", "fm.zd">, easy::connect<"pit", "fm.pit">,
      easy::connect<"pitd", "fm.pitd">>>;
  dyn_system sys;
  sys.set_params<"fm">(fm_params());
  sys.set_input("h", 2.0);
  sys.set_input("pit", 0.5);
  auto x = sys.initial_state();
  x[sys.state_index("fm.pt")] = b.pt;
  x[sys.state_index("fm.pc")] = b.pc;
  x[sys.state_index("fm.wf")] = b.wf;
  auto dx = x;
  sys(x, dx, 0.0);
  for (const char* n : {"fm.pt", "fm.pc", "fm.wf"}) EXPECT_LT(std::abs(dx[sys.state_index(n)]), 1e-4) << n;
}

}  // namespace
