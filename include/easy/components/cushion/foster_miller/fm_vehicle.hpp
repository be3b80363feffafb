#pragma once
/// EASY FM, the Foster-Miller mode's vehicle (seed Vol. II §4.6.3: "the model includes the ACLS
/// vehicle body dynamics using two orthogonal coordinate frames of reference; an inertial frame
/// fixed in space and a vehicle frame fixed to the vehicle"). The seed's FM integrates its own
/// heave-pitch-roll body; here FM (foster_miller_trunk.hpp) is wired to a body in two companion
/// models. The c.g. is the body origin; the runway speed u is held at 0 (drop tests and hover).
///
/// heave_pitch_roll_model: FM on its own three-degree-of-freedom body (fm_body.hpp, heave z,
/// pitch θ, roll φ with exact Euler kinematics, yaw and horizontal motion held), the
/// Foster-Miller mode proper (CR-2917's heave, pitch and roll):
///
///   m z'' = F_down + m g,  J(φ) θ'' = my cφ − mz sφ − J' φ' θ',  Ixx φ'' = mx + ½ J' θ'²
///
/// Wiring: rb.h → fm.h, rb.zd → fm.zd, rb.pit/pitd → fm.pit/pitd, rb.rol/rold → fm.rol/rold,
/// fm.fx, fy, fz, mx, my, mz → rb.fx, fy, fz, mx, my, mz.
///
/// heave_pitch_model: FM on the library's two-degree-of-freedom body TT (rigid_body_2dof: heave
/// w and pitch rate q, states w, q, pit, z), the body's specific force fz/m through a gain
/// (multiply_add): the modes the FMA heave-pitch program (NASA CR-2550) studies, kept for
/// models built on TT (roll held at 0).
///
///   m·(dw/dt − g cθ) = fz,   Iyy·dq/dt = my,   d(pit)/dt = q,   dz/dt = w cθ (earth down)
///
/// Wiring: rb.h → fm.h, rb.zd → fm.zd, rb.pit → fm.pit, rb.pitd → fm.pitd, fm.fz → accel.fin
/// (gain 1/m) → rb.wdot, fm.my → rb.ty.

#include "easy/components/aircraft/rigid_body_2dof.hpp"
#include "easy/components/blocks/multiply_add.hpp"
#include "easy/components/cushion/foster_miller/fm_body.hpp"
#include "easy/components/cushion/foster_miller/fm_static.hpp"
#include "easy/components/cushion/foster_miller_trunk.hpp"
#include "easy/core/model.hpp"
#include "easy/core/system.hpp"

namespace easy::foster_miller {

/// The heave-pitch vehicle on FM with the static fan (FMFAN).
using heave_pitch_model =
    model<instance<"rb", rigid_body_2dof>, instance<"fm", foster_miller_trunk>, instance<"accel", multiply_add>,
          connect<"rb.h", "fm.h">, connect<"rb.zd", "fm.zd">, connect<"rb.pit", "fm.pit">,
          connect<"rb.pitd", "fm.pitd">, connect<"fm.fz", "accel.fin">, connect<"accel.fo", "rb.wdot">,
          connect<"fm.my", "rb.ty">>;
using heave_pitch_system = system<heave_pitch_model>;

/// Sets the body (mass [slug], Iyy [slug·ft²]) and the trunk.
inline void configure(heave_pitch_system& sys, double mass, double iyy, const foster_miller_trunk<>::params& p) {
  require(foster_miller_trunk<>::info, std::isfinite(mass) && mass > 0, "mass", mass, "the vehicle mass must be positive");
  sys.set_params<"rb">({.yyi = iyy});
  sys.set_params<"fm">(p);
  sys.set_params<"accel">({.c1 = 1 / mass, .c2 = 0});
}

/// Puts the vehicle at rest at a STATIC point (pose and pressures).
inline void set_static_point(heave_pitch_system& sys, const static_point& s) {
  sys.set_initial("rb.z", -s.h);
  sys.set_initial("rb.pit", s.pitch);
  sys.set_initial("rb.w", 0.0);
  sys.set_initial("rb.q", 0.0);
  sys.set_initial("fm.pt", s.pt);
  sys.set_initial("fm.pc", s.pc);
}

/// The heave-pitch-roll vehicle on FM with the static fan (FMFAN).
using heave_pitch_roll_model =
    model<instance<"rb", heave_pitch_roll_body>, instance<"fm", foster_miller_trunk>, connect<"rb.h", "fm.h">,
          connect<"rb.zd", "fm.zd">, connect<"rb.pit", "fm.pit">, connect<"rb.pitd", "fm.pitd">,
          connect<"rb.rol", "fm.rol">, connect<"rb.rold", "fm.rold">, connect<"fm.fx", "rb.fx">,
          connect<"fm.fy", "rb.fy">, connect<"fm.fz", "rb.fz">, connect<"fm.mx", "rb.mx">,
          connect<"fm.my", "rb.my">, connect<"fm.mz", "rb.mz">>;
using heave_pitch_roll_system = system<heave_pitch_roll_model>;

/// Sets the body (mass [slug], inertias [slug·ft²]: heave_pitch_roll_body's rules) and the trunk.
inline void configure(heave_pitch_roll_system& sys, const heave_pitch_roll_body<>::params& body,
                      const foster_miller_trunk<>::params& p) {
  sys.set_params<"rb">(body);
  sys.set_params<"fm">(p);
}

/// Puts the heave-pitch-roll vehicle at rest at a STATIC point (pose and pressures).
inline void set_static_point(heave_pitch_roll_system& sys, const static_point& s) {
  sys.set_initial("rb.z", -s.h);
  sys.set_initial("rb.pit", s.pitch);
  sys.set_initial("rb.rol", s.roll);
  for (const char* v : {"rb.zd", "rb.pitd", "rb.rold"}) sys.set_initial(v, 0.0);
  sys.set_initial("fm.pt", s.pt);
  sys.set_initial("fm.pc", s.pc);
}

}  // namespace easy::foster_miller
