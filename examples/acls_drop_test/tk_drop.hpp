#pragma once
// The TK drop of the comparison (acls_drop_comparison.cpp): the vehicle of drop_test_model.hpp on
// the inelastic trunk, data/acls_drop_test.json.
#include <string>

#include "easy/analysis/time_history.hpp"

namespace acls_drop {

/// Loads `data_path`, trims the static equilibrium, drops from 0.1 ft above it at `sink_ftps`
/// (easy::integrator::bdf, exact Jacobian) and returns "h" [ft] and "n" [g] (lift / weight) every
/// 0.002 s up to `t_end` [s].
easy::time_history drop_history(const std::string& data_path, double sink_ftps, double t_end);

}  // namespace acls_drop
