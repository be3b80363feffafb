#pragma once
// The ACLS drop test on the elastic trunk TS (trunk_elastic.hpp): the Jindivik-size vehicle of
// drop_test_model.hpp (2-DOF body TT, fan line, fz/m) with TS in place of TK, its data in
// data/acls_drop_ts.json. For the coordinator's TK/TS comparison main (not part of
// acls_drop_test.cpp).
#include <string>

#include "easy/analysis/time_history.hpp"

namespace acls_drop_ts {

/// Loads the TS drop-test vehicle from `data_path`, trims its static equilibrium (fan flow =
/// leakage, lift = weight, zero pitching moment; w = q = 0 held), drops it from 0.1 ft above
/// the equilibrium at `sink_ftps` [ft/s] and integrates to `t_end` [s] with easy::integrator::bdf
/// (exact Jacobian, rtol 1e-6, atol 1e-8). Returns columns "h" [ft] (c.g. height) and "n" [g]
/// (lift / weight) every 0.002 s.
easy::time_history drop_history(const std::string& data_path, double sink_ftps, double t_end);

}  // namespace acls_drop_ts
