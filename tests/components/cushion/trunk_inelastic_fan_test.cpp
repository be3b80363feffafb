// TK fed by the tip-turbine fan FT (easy::turbofan), wired as in
// examples/jindivik_acls_landing/landing_model.hpp (the trunk pressure state tk.pt in psia
// through a gain -> fan.p3, fan.w3 -> tk.w_fan, fan.t3 -> tk.t_fan; from the state, not from
// tk.pt_abs, so that the fan's exit temperature is evaluated before TK's flows need it), on the 2-DOF body: easy::trim finds the static equilibrium, where the
// turbine passes its drive air (dP1/dt = 0), the fan's delivery equals the trunk's outflow
// and the total leakage, the jets equal the cushion leak, and lift equals weight; the trunk
// chambers take the fan's mixed exit temperature.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "drop_model.hpp"
#include "easy/components/pneumatics/turbofan.hpp"

namespace {

using fan_model = easy::model<
    easy::instance<"rb", easy::rigid_body_2dof>, easy::instance<"tk", easy::trunk_inelastic>,
    easy::instance<"accel", easy::multiply_add>, easy::instance<"fan", easy::turbofan>,
    easy::instance<"pt_abs", easy::multiply_add>,
    easy::external<"w_drive", "lb/min", 20.0>, easy::external<"t_drive", "degR", 600.0>,
    easy::external<"t_amb", "degR", 518.67>, easy::external<"p_amb", "psia", 14.696>,
    easy::connect<"rb.h", "tk.h">, easy::connect<"rb.zd", "tk.zd">, easy::connect<"rb.pit", "tk.pit">,
    easy::connect<"rb.pitd", "tk.pitd">, easy::connect<"tk.fz", "accel.fin">,
    easy::connect<"accel.fo", "rb.wdot">, easy::connect<"tk.my", "rb.ty">,
    easy::connect<"w_drive", "fan.w1">, easy::connect<"t_drive", "fan.t1">, easy::connect<"t_amb", "fan.t2">,
    easy::connect<"p_amb", "fan.p2">, easy::connect<"p_amb", "tk.p_amb">, easy::connect<"tk.pt", "pt_abs.fin">,
    easy::connect<"pt_abs.fo", "fan.p3">,
    easy::connect<"fan.w3", "tk.w_fan">, easy::connect<"fan.t3", "tk.t_fan">>;

// Drive air 20 lb/min at 600 R. With this trunk (frozen circles, 1 in² of jets per ft) the fan
// holds the vehicle on its cushion with the trunk just clear of the ground (a daylight gap of
// ~1e-3 ft: the gap sets the leak the fan supplies; with 12 lb/min the trim lands exactly at
// touchdown), so the lift is the cushion's, p_c A_c.
constexpr double w_drive = 20.0;

TEST(TrunkInelasticFan, FanFedTrunkReachesTheStaticEquilibrium) {
  easy::system<fan_model> sys;
  sys.set_params<"rb">({.yyi = 1500});
  sys.set_params<"tk">(trunk_test::trunk_params());
  sys.set_params<"accel">({.c1 = 1 / trunk_test::mass, .c2 = 0});
  sys.set_params<"pt_abs">({.c1 = 1 / 144.0, .c2 = 14.696});
  // FT's default maps: WC rises linearly with P1/P3, the total flow TOT falls with the trunk
  // pressure (a falling characteristic) and rises with the drive pressure P1.
  sys.set_initial("rb.z", -1.95);
  sys.set_initial("tk.pt", 70);
  sys.set_initial("tk.pc", 45);
  sys.set_initial("fan.p1", 37);
  for (const char* s : {"rb.q", "rb.pit"}) sys.freeze(s);
  easy::trim_spec spec;
  spec.unsteady("rb.z").hold("rb.w", 0.0);
  const auto r = easy::trim(sys, spec, {.tolerance = 1e-10});
  ASSERT_TRUE(r.converged) << r.report();
  r.apply(sys);
  const auto x0 = sys.initial_state();
  auto v = [&](const char* n) { return sys.value(n, x0, 0.0); };
  const double w3 = v("fan.w3");
  std::printf("equilibrium: h %.4f ft, p_t %.2f psfg, p_c %.2f psfg, P1 %.3f psia, W3 %.3f lb/min (turbine %.3f, entrained %.3f), T3 %.2f R\n",
              v("rb.h"), v("tk.pt"), v("tk.pc"), v("fan.p1"), w3, v("fan.wt"), v("fan.w2"), v("fan.t3"));
  ASSERT_GT(w3, 1.0);
  // The turbine passes the drive air: P1 steady. Tolerance 1e-8 of the flows: trim's residual
  // 1e-10 on the scaled derivatives.
  EXPECT_NEAR(v("fan.wt"), w_drive, 1e-8 * w3);
  // Fan flow = trunk outflow = total leakage; the jets feed the cushion leak.
  EXPECT_NEAR(w3, v("tk.w_jet") + v("tk.w_perf") + v("tk.w_relief"), 1e-8 * w3);
  EXPECT_NEAR(v("tk.w_jet"), v("tk.w_leak"), 1e-8 * w3);
  EXPECT_NEAR(w3, v("tk.w_leak") + v("tk.w_perf") + v("tk.w_relief"), 1e-8 * w3);
  // The entrained ambient air makes up the rest of the delivery (W3 > WICAL: the fan pumps).
  EXPECT_NEAR(v("fan.w2"), w3 - w_drive, 1e-8 * w3);
  // Lift = weight = p_c A_c + p_t A_fp (1e-6: trim's residual on the heave acceleration).
  EXPECT_NEAR(v("tk.lift"), trunk_test::weight, 1e-6 * trunk_test::weight);
  EXPECT_NEAR(v("tk.lift"), v("tk.pc") * v("tk.a_c") + v("tk.pt") * v("tk.a_fp"), 1e-9 * trunk_test::weight);
  EXPECT_GT(v("tk.pt"), v("tk.pc"));
  EXPECT_GT(v("tk.pc"), 0.0);
  EXPECT_GT(v("rb.h"), 2.1);  // free trunk: touchdown at h = 1 ft attachment + 1.1 ft depth
  EXPECT_LT(v("rb.h"), 2.11);
  // The fan's exit pressure is the trunk's absolute pressure, and the chambers take its exit
  // temperature, the flow-weighted mix (0.81·T1·WICAL + W2·T2)/W3 (FT's law).
  EXPECT_NEAR(v("pt_abs.fo"), v("tk.pt_abs"), 1e-12);
  const double t3 = (0.81 * 600.0 * w_drive + v("fan.w2") * 518.67) / w3;
  EXPECT_NEAR(v("tk.tt"), t3, 1e-9 * t3);
  EXPECT_NEAR(v("tk.tc"), t3, 1e-9 * t3);
}

}  // namespace
