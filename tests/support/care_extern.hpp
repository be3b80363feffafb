#pragma once
// The tests that solve Riccati equations (riccati_test, lqr_test, optimal_controller_test) share
// one compiled easy::solve_care (care_instance.cpp, in the easy_test_instances library) instead
// of each instantiating Eigen's complex Schur, complex SVD and eigen solvers again: riccati_test
// alone took 92.5 s of CPU to compile at -O1 (2026-12-18). Include after the easy headers.
#include <Eigen/Core>

#include "easy/analysis/riccati.hpp"

extern template easy::care_solution easy::solve_care<0>(const Eigen::MatrixXd&, const Eigen::MatrixXd&,
                                                        const Eigen::MatrixXd&, const Eigen::MatrixXd&,
                                                        const Eigen::MatrixXd&, const easy::care_options&);
extern template easy::care_solution easy::solve_care<0>(const Eigen::MatrixXd&, const Eigen::MatrixXd&,
                                                        const Eigen::MatrixXd&, const Eigen::MatrixXd&,
                                                        const easy::care_options&);
