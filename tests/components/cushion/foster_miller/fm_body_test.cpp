// The heave-pitch-roll body of the Foster-Miller mode, alone (the model on FM is tested in
// fm_vehicle_test.cpp): its body rates equal R^T dR/dt of FM's own ROTATE (fm_ground.hpp); its
// equations are Lagrange's for T = ½ m z'² + ½ ωᵀ I ω, checked through the power balance
// dT/dt = F_down z' + M·ω load by load (each moment component, each force component, and none:
// the gyroscopic terms alone conserve T); free fall; parameter rules.
#include "easy/components/cushion/foster_miller/fm_body.hpp"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <string>

#include "easy/components/cushion/foster_miller/fm_ground.hpp"
#include "easy/core/errors.hpp"
#include "easy/core/model.hpp"
#include "easy/core/system.hpp"

namespace {

namespace fm = easy::foster_miller;
using easy::connect;
using easy::external;
using easy::instance;
using body_model =
    easy::model<instance<"rb", fm::heave_pitch_roll_body>, external<"fx", "lb">, external<"fy", "lb">,
                external<"fz", "lb">, external<"mx", "ft*lb">, external<"my", "ft*lb">, external<"mz", "ft*lb">,
                connect<"fx", "rb.fx">, connect<"fy", "rb.fy">, connect<"fz", "rb.fz">, connect<"mx", "rb.mx">,
                connect<"my", "rb.my">, connect<"mz", "rb.mz">>;
using body_system = easy::system<body_model>;
constexpr double d2r = easy::rad_per_deg;
const fm::heave_pitch_roll_body<>::params inertia{.mass = 100, .ixx = 500, .iyy = 1500, .izz = 1900};

body_system make(double pit, double rol, double pitd, double rold) {
  body_system sys;
  sys.set_params<"rb">(inertia);
  sys.set_initial("rb.z", -2.0);
  sys.set_initial("rb.zd", 1.5);
  sys.set_initial("rb.pit", pit);
  sys.set_initial("rb.rol", rol);
  sys.set_initial("rb.pitd", pitd);
  sys.set_initial("rb.rold", rold);
  return sys;
}

TEST(FosterMillerBody, BodyRatesAreThoseOfRotate) {
  // ω× = Rᵀ dR/dt with R = R_y(θ) R_x(φ) of FM's ROTATE, dR/dt by central differences along
  // (θ', φ'); the truncation error ~ h² |R'''| ~ 1e-10 rad/s at h = 1e-5 s.
  const auto sys = make(17, -33, 40, -25);
  const auto x = sys.initial_state();
  const double th = 17 * d2r, ph = -33 * d2r, thd = 40 * d2r, phd = -25 * d2r, dt = 1e-5;
  const auto rp = fm::rotate(th + thd * dt, ph + phd * dt), rm = fm::rotate(th - thd * dt, ph - phd * dt);
  const auto r0 = fm::rotate(th, ph);
  std::array<std::array<double, 3>, 3> w{};
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      for (int k = 0; k < 3; ++k) w[i][j] += r0[k][i] * (rp[k][j] - rm[k][j]) / (2 * dt);
  EXPECT_NEAR(sys.value("rb.p", x, 0.0) * d2r, w[2][1], 1e-8);
  EXPECT_NEAR(sys.value("rb.q", x, 0.0) * d2r, w[0][2], 1e-8);
  EXPECT_NEAR(sys.value("rb.r", x, 0.0) * d2r, w[1][0], 1e-8);
  EXPECT_NEAR(sys.value("rb.h", x, 0.0), 2.0, 1e-15);
}

// ½ m z'² + ½ (Ixx p² + Iyy q² + Izz r²) from the body's own rates.
double kinetic(const body_system& sys, const body_system::state_type& x) {
  const double p = sys.value("rb.p", x, 0.0) * d2r, q = sys.value("rb.q", x, 0.0) * d2r;
  const double r = sys.value("rb.r", x, 0.0) * d2r, zd = x[sys.state_index("rb.zd")];
  return 0.5 * inertia.mass * zd * zd + 0.5 * (inertia.ixx * p * p + inertia.iyy * q * q + inertia.izz * r * r);
}

TEST(FosterMillerBody, PowerBalanceLoadByLoad) {
  // dT/dt along the motion (central difference of T over ±1e-6 s of the rates) must equal the
  // power of the loads, F_down z' + m g z' + M·ω, for each load alone and for none (the
  // gyroscopic terms of eqs. B2-B3 alone must conserve T). Relative error of the difference
  // ~1e-10; tolerance 1e-7 of the largest power term.
  const char* loads[] = {"", "fx", "fy", "fz", "mx", "my", "mz"};
  for (const auto& pose : {std::array<double, 4>{5, 12, 30, -50}, std::array<double, 4>{-40, 70, -80, 20}}) {
    for (const char* load : loads) {
      auto sys = make(pose[0], pose[1], pose[2], pose[3]);
      for (const char* l : {"fx", "fy", "fz", "mx", "my", "mz"}) sys.set_input(l, std::string(l) == load ? 700.0 : 0.0);
      const auto x = sys.initial_state();
      auto dx = x;
      sys(x, dx, 0.0);
      const double h = 1e-6;
      auto xp = x, xm = x;
      for (Eigen::Index i = 0; i < x.size(); ++i) {
        xp[i] += h * dx[i];
        xm[i] -= h * dx[i];
      }
      const double dtdt = (kinetic(sys, xp) - kinetic(sys, xm)) / (2 * h);
      const double zd = x[sys.state_index("rb.zd")];
      const double p = sys.value("rb.p", x, 0.0) * d2r, q = sys.value("rb.q", x, 0.0) * d2r,
                   r = sys.value("rb.r", x, 0.0) * d2r;
      const double g = 9.80665 / 0.3048;
      const double power = (sys.value("rb.f_down", x, 0.0) + inertia.mass * g) * zd + sys.input("mx") * p +
                           sys.input("my") * q + sys.input("mz") * r;
      const double scale = 700.0 * 2 + inertia.mass * g * zd;
      EXPECT_NEAR(dtdt, power, 1e-7 * scale) << "load " << load << " at pitch " << pose[0] << " roll " << pose[1];
    }
  }
}

TEST(FosterMillerBody, FreeFallAndSmallAngleLimit) {
  auto sys = make(0, 0, 0, 0);
  for (const char* l : {"fx", "fy", "fz", "mx", "my", "mz"}) sys.set_input(l, 0.0);
  const auto x = sys.initial_state();
  EXPECT_DOUBLE_EQ(sys.value("rb.zdd", x, 0.0), 9.80665 / 0.3048);
  // Level: Iyy θ'' = my, Ixx φ'' = mx, m z'' = fz + m g (exactly).
  sys.set_input("fz", -500.0);
  sys.set_input("my", 300.0);
  sys.set_input("mx", -200.0);
  EXPECT_NEAR(sys.value("rb.zdd", x, 0.0), -5.0 + 9.80665 / 0.3048, 1e-13);
  EXPECT_NEAR(sys.value("rb.pitdd", x, 0.0), 300.0 / 1500 / d2r, 1e-12);
  EXPECT_NEAR(sys.value("rb.roldd", x, 0.0), -200.0 / 500 / d2r, 1e-12);
}

TEST(FosterMillerBody, ParameterRules) {
  using body = fm::heave_pitch_roll_body<>;
  for (const body::params& bad :
       {body::params{.mass = 0}, body::params{.mass = -1}, body::params{.mass = NAN}, body::params{.ixx = 0},
        body::params{.iyy = -2}, body::params{.izz = INFINITY}, body::params{.ixx = 1, .iyy = 1, .izz = 3},
        body::params{.ixx = 5, .iyy = 1, .izz = 1}}) {
    EXPECT_THROW(body{bad}, easy::parameter_error);
  }
  try {
    body_system sys;
    sys.set_params<"rb">({.mass = -3});
    FAIL() << "a negative mass was accepted";
  } catch (const easy::parameter_error& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("mass"), std::string::npos) << what;
    EXPECT_NE(what.find("rb"), std::string::npos) << what;
    EXPECT_NE(what.find("-3"), std::string::npos) << what;
  }
  EXPECT_NO_THROW(body({.mass = 100, .ixx = 500, .iyy = 1500, .izz = 2000}));  // a flat plate: Izz = Ixx + Iyy
}

}  // namespace
