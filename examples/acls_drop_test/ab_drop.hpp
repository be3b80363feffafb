#pragma once
// The ACLS drop test on air bags (seed §4.6.4 AB on §4.3.6 TT): the Jindivik-size vehicle of
// drop_test_model.hpp on two parallel air bags, each fed by a supply line W = W0·(1 − p/p_shut)
// and vented through a perforated band (data/acls_drop_ab.json, every number sourced or
// estimated).
//
//   rb (TT) --h, zd, pit, pitd--> ab (AB) --fz--> accel (fz/m) --> rb.wdot;  ab --my--> rb.ty
//   ab.p_left --> supply_left --> ab.w_left;   ab.p_right --> supply_right --> ab.w_right
//
// The static equilibrium is unique because the bags are vented and supplied (supply = vent flow
// in each bag, lift = weight, zero pitching moment); easy::trim finds it. A sealed bag would
// rest at any pressure with the matching height (a family of equilibria): this model does not
// use one.
#include <string>

#include "easy/analysis/time_history.hpp"

namespace acls_drop_ab {

/// Loads the AB drop-test vehicle from `data_path` (acls_drop_ab.json), trims it to its static
/// equilibrium, drops it from 0.1 ft above the equilibrium height at `sink_ftps` [ft/s] with
/// easy::integrator::bdf (with_stiff, rtol 1e-6) and returns, every 0.002 s up to `t_end` [s],
/// the columns "h" [ft] (c.g. height over the ground) and "n" [g] (bag lift over weight).
easy::time_history drop_history(const std::string& data_path, double sink_ftps, double t_end);

}  // namespace acls_drop_ab
