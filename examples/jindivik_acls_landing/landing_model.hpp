#pragma once
// The Jindivik ACLS landing: the closed-loop Jindivik of examples/jindivik_flight (DS rigid
// body, OL/DL aerodynamics, ES engine, AP/AR autopilots, RA/GW Dryden gusts, WS shear, SV wind
// sum) fitted with its air cushion landing system:
//
//   eng.p_bleed, eng.t_bleed -> inlet (restriction) -> duct (DU) -> valve (DV)
//     -> fan (FT tip-turbine fan, entraining ambient air) -> tk (TK inelastic trunk and cushion)
//   eng.thrust + tk.* + gear.* -> fsum (S3) -> ol.fx_ext, ol.fz_ext, ol.ty_ext (longitudinal)
//                                            and dl.fy_ext, dl.tx_ext, dl.tz_ext (lateral)
//   tk.pt -> pt_abs (psfg to psia) -> fan.p3: the fan reads the trunk's state, not its output
//            tk.pt_abs, so that the fan and the trunk (whose outputs read the fan's t3) make no
//            component-level loop
//   rb.zd, rb.h, va.vt -> flare (MC); flare.fo + pit_cmd.y -> pit_sum (MC) -> pit_lim (SA) -> ap.pitr:
//            the pitch reference. In the approach and after touchdown flare's weights are zero
//            and pit_cmd.y passes; in the flare they make the sink-rate law (landing_setup.hpp,
//            flare_law) added to the trim pitch, and pit_lim holds the sum between the flare's
//            pitch limits
//   brake_cmd (a ramp 0 -> 1 after touchdown) -> the brake schedule's state events, whose handler
//            raises tk.friction in steps (landing_setup.hpp, run_landing)
//   va.vt, pla_cmd.y -> speed_hold (MC) -> pla_lim (SA, 0 .. 100 deg) -> eng.pla: the
//            autothrottle of the approach and the flare, PLA = pla_cmd + K_V (V_ref - V); from
//            touchdown on its gain is zero and pla_cmd (idle) passes (landing_setup.hpp)
//   rb.xd -> pos (runway position, an integrator) -> tk.x;  tk.ground is the runway (TERRA)
//   pos.fo, pos_y.fo (lateral position), rb.xd, rb.yd, rb attitude -> gear (AS arresting gear:
//            body-axis hook load about the c.g. at the hook point). Arrestment off is the
//            pendant beyond the runway (landing_setup.hpp): the gear never engages and its
//            force is exactly zero, so the off landing is the same model with zero gear load
//
// The trunk's ground loads are body-axis forces and moments about the c.g.; OL and DL add them
// to the aerodynamic forces (their *_ext inputs) and divide by the mass, as the rigid body's
// specific-force inputs require. Aerodynamic ground effect is not modelled. Shared by the
// example (jindivik_acls_landing.cpp), its test (tests/examples/jindivik_acls_landing_test.cpp)
// and benchmarks/landing_bench.cpp.
#include "easy/components/arresting/arresting_gear.hpp"
#include "easy/components/blocks/force_moment_sum.hpp"
#include "easy/components/blocks/limited_integrator.hpp"
#include "easy/components/blocks/multiply_add.hpp"
#include "easy/components/blocks/saturation.hpp"
#include "easy/components/cushion/trunk_inelastic.hpp"
#include "easy/components/pneumatics/duct.hpp"
#include "easy/components/pneumatics/duct_valve.hpp"
#include "easy/components/pneumatics/flow_restriction.hpp"
#include "easy/components/pneumatics/turbofan.hpp"
#include "jindivik_model.hpp"

namespace landing {

using landing_model = easy::model<
    easy::instance<"rb", easy::rigid_body_6dof_symmetric>,
    easy::instance<"va", easy::aero_variables>, easy::instance<"ol", easy::longitudinal_aero>,
    easy::instance<"dl", easy::lateral_aero>, easy::instance<"eng", easy::engine_simple>,
    easy::instance<"ap", easy::jindivik_pitch_autopilot>,
    easy::instance<"ar", easy::jindivik_roll_autopilot>, easy::instance<"de", easy::weighted_sum>,
    easy::instance<"n_u", easy::white_noise>, easy::instance<"n_v", easy::white_noise>,
    easy::instance<"n_w", easy::white_noise>, easy::instance<"n_p", easy::white_noise>,
    easy::instance<"gust", easy::dryden_gust>, easy::instance<"shear", easy::shear_wind>,
    easy::instance<"wind", easy::wind_sum>, easy::instance<"pit_cmd", easy::signal_source>,
    easy::instance<"pla_cmd", easy::signal_source>, easy::instance<"valve_cmd", easy::signal_source>,
    easy::instance<"inlet", easy::flow_restriction>, easy::instance<"duct", easy::duct>,
    easy::instance<"valve", easy::duct_valve>, easy::instance<"fan", easy::turbofan>,
    easy::instance<"tk", easy::trunk_inelastic>, easy::instance<"fsum", easy::force_moment_sum_3>,
    easy::instance<"pos", easy::limited_integrator>, easy::instance<"pos_y", easy::limited_integrator>,
    easy::instance<"gear", easy::arresting_gear>,
    easy::instance<"pt_abs", easy::multiply_add>, easy::instance<"flare", easy::weighted_sum>,
    easy::instance<"pit_sum", easy::weighted_sum>, easy::instance<"pit_lim", easy::saturation>, easy::instance<"brake_cmd", easy::signal_source>,
    easy::instance<"speed_hold", easy::weighted_sum>, easy::instance<"pla_lim", easy::saturation>,
    easy::external<"de_trim", "deg">,
    easy::external<"course", "deg">, easy::external<"course_band", "deg", 2.0>,
    easy::external<"p_amb", "psia", 14.696>, easy::external<"t_amb", "degR", 518.67>,
    // air data
    easy::connect<"rb.u", "va.u">, easy::connect<"rb.v", "va.v">, easy::connect<"rb.w", "va.w">,
    easy::connect<"wind.ut", "va.uw">, easy::connect<"wind.vt", "va.vw">,
    easy::connect<"wind.wt", "va.ww">,
    // longitudinal forces: aerodynamics, thrust and the trunk
    easy::connect<"va.qbar", "ol.qbar">, easy::connect<"va.vt", "ol.vt">,
    easy::connect<"va.alpha", "ol.alpha">, easy::connect<"va.cos_alpha", "ol.cos_alpha">,
    easy::connect<"va.sin_alpha", "ol.sin_alpha">, easy::connect<"va.ua", "ol.ua">,
    easy::connect<"va.wa", "ol.wa">, easy::connect<"rb.q", "ol.q">,
    easy::connect<"rb.ud0", "ol.ud0">, easy::connect<"rb.wd0", "ol.wd0">,
    easy::connect<"de.fo", "ol.de">, easy::connect<"eng.thrust", "fsum.fx1">,
    easy::connect<"tk.fx", "fsum.fx2">, easy::connect<"tk.fy", "fsum.fy2">,
    easy::connect<"tk.fz", "fsum.fz2">, easy::connect<"tk.mx", "fsum.mx2">,
    easy::connect<"tk.my", "fsum.my2">, easy::connect<"tk.mz", "fsum.mz2">,
    easy::connect<"gear.fx", "fsum.fx3">, easy::connect<"gear.fy", "fsum.fy3">,
    easy::connect<"gear.fz", "fsum.fz3">, easy::connect<"gear.tx", "fsum.mx3">,
    easy::connect<"gear.ty", "fsum.my3">, easy::connect<"gear.tz", "fsum.mz3">,
    easy::connect<"fsum.fx", "ol.fx_ext">, easy::connect<"fsum.fz", "ol.fz_ext">,
    easy::connect<"fsum.my", "ol.ty_ext">,
    // lateral forces
    easy::connect<"va.qbar", "dl.qbar">, easy::connect<"va.vt", "dl.vt">,
    easy::connect<"va.beta", "dl.beta">, easy::connect<"va.cos_alpha", "dl.cos_alpha">,
    easy::connect<"va.sin_alpha", "dl.sin_alpha">, easy::connect<"va.ua", "dl.ua">,
    easy::connect<"va.va", "dl.va">, easy::connect<"va.wa", "dl.wa">,
    easy::connect<"rb.p", "dl.p">, easy::connect<"rb.r", "dl.r">,
    easy::connect<"rb.vd0", "dl.vd0">, easy::connect<"rb.ud", "dl.ud">,
    easy::connect<"rb.wd", "dl.wd">, easy::connect<"ar.ail", "dl.da">,
    easy::connect<"fsum.fy", "dl.fy_ext">, easy::connect<"fsum.mx", "dl.tx_ext">,
    easy::connect<"fsum.mz", "dl.tz_ext">,
    // equations of motion
    easy::connect<"ol.udot", "rb.udot">, easy::connect<"ol.wdot", "rb.wdot">,
    easy::connect<"ol.ty", "rb.ty">, easy::connect<"dl.vdot", "rb.vdot">,
    easy::connect<"dl.tx", "rb.tx">, easy::connect<"dl.tz", "rb.tz">,
    // engine
    easy::connect<"va.vt", "speed_hold.fin">, easy::connect<"pla_cmd.y", "speed_hold.fio">,
    easy::connect<"speed_hold.fo", "pla_lim.fin">, easy::connect<"pla_lim.fo", "eng.pla">,
    easy::connect<"va.mach", "eng.mach">,
    easy::connect<"p_amb", "eng.p_amb">, easy::connect<"t_amb", "eng.t_amb">,
    // autopilots
    easy::connect<"rb.pit", "ap.pit">, easy::connect<"rb.pitd", "ap.pitd">,
    easy::connect<"rb.zd", "flare.fin">, easy::connect<"rb.h", "flare.fio">,
    easy::connect<"va.vt", "flare.fip">, easy::connect<"flare.fo", "pit_sum.fio">,
    easy::connect<"pit_cmd.y", "pit_sum.fin">, easy::connect<"pit_sum.fo", "pit_lim.fin">,
    easy::connect<"pit_lim.fo", "ap.pitr">, easy::connect<"ap.ele", "de.fin">,
    easy::connect<"de_trim", "de.fio">, easy::connect<"rb.yaw", "ar.azi">,
    easy::connect<"course", "ar.crs">, easy::connect<"course_band", "ar.dc">,
    easy::connect<"rb.rol", "ar.rol">, easy::connect<"rb.rold", "ar.rold">,
    easy::connect<"rb.r", "ar.r">,
    // wind
    easy::connect<"rb.h", "gust.h">, easy::connect<"va.vt", "gust.vt">,
    easy::connect<"n_u.ra", "gust.nu">, easy::connect<"n_v.ra", "gust.nv">,
    easy::connect<"n_w.ra", "gust.nw">, easy::connect<"n_p.ra", "gust.np">,
    easy::connect<"rb.h", "shear.h">, easy::connect<"rb.cos_rol", "shear.cos_rol">,
    easy::connect<"rb.sin_rol", "shear.sin_rol">, easy::connect<"rb.cos_pit", "shear.cos_pit">,
    easy::connect<"rb.sin_pit", "shear.sin_pit">, easy::connect<"rb.cos_yaw", "shear.cos_yaw">,
    easy::connect<"rb.sin_yaw", "shear.sin_yaw">, easy::connect<"gust.ug", "wind.ug">,
    easy::connect<"gust.vg", "wind.vg">, easy::connect<"gust.wg", "wind.wg">,
    easy::connect<"shear.uw", "wind.uw">, easy::connect<"shear.vw", "wind.vw">,
    easy::connect<"shear.ww", "wind.ww">,
    // air supply: engine bleed -> inlet -> duct -> valve -> tip-turbine fan -> trunk
    easy::connect<"eng.p_bleed", "inlet.p1">, easy::connect<"eng.t_bleed", "inlet.t1">,
    easy::connect<"duct.p1", "inlet.p2">, easy::connect<"inlet.w", "duct.w1">,
    easy::connect<"inlet.t2", "duct.t1">, easy::connect<"valve.p1", "duct.p2">,
    easy::connect<"t_amb", "duct.tw">, easy::connect<"duct.w2", "valve.w1">,
    easy::connect<"duct.t2", "valve.t1">, easy::connect<"fan.p1", "valve.p2">,
    easy::connect<"valve_cmd.y", "valve.opening">, easy::connect<"t_amb", "valve.tw">,
    easy::connect<"valve.w2", "fan.w1">, easy::connect<"valve.t2", "fan.t1">,
    easy::connect<"t_amb", "fan.t2">, easy::connect<"p_amb", "fan.p2">,
    easy::connect<"tk.pt", "pt_abs.fin">, easy::connect<"pt_abs.fo", "fan.p3">, easy::connect<"fan.w3", "tk.w_fan">,
    easy::connect<"fan.t3", "tk.t_fan">, easy::connect<"p_amb", "tk.p_amb">,
    // trunk motion
    easy::connect<"rb.h", "tk.h">, easy::connect<"rb.zd", "tk.zd">,
    easy::connect<"rb.pit", "tk.pit">, easy::connect<"rb.pitd", "tk.pitd">,
    easy::connect<"rb.rol", "tk.rol">, easy::connect<"rb.rold", "tk.rold">,
    easy::connect<"rb.xd", "pos.fin">, easy::connect<"pos.fo", "tk.x">,
    easy::connect<"rb.xd", "tk.u">,
    // arresting gear: the hook's runway position and velocity, the body's attitude
    easy::connect<"rb.yd", "pos_y.fin">, easy::connect<"pos.fo", "gear.x">,
    easy::connect<"pos_y.fo", "gear.y">, easy::connect<"rb.xd", "gear.xd">,
    easy::connect<"rb.yd", "gear.yd">, easy::connect<"rb.rol", "gear.rol">,
    easy::connect<"rb.pit", "gear.pit">, easy::connect<"rb.yaw", "gear.yaw">>;

using landing_system = easy::system<landing_model>;

}  // namespace landing
