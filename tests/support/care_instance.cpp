// The one compiled easy::solve_care of the test suite (see care_extern.hpp).
#include "care_extern.hpp"

template easy::care_solution easy::solve_care<0>(const Eigen::MatrixXd&, const Eigen::MatrixXd&,
                                                 const Eigen::MatrixXd&, const Eigen::MatrixXd&,
                                                 const Eigen::MatrixXd&, const easy::care_options&);
template easy::care_solution easy::solve_care<0>(const Eigen::MatrixXd&, const Eigen::MatrixXd&,
                                                 const Eigen::MatrixXd&, const Eigen::MatrixXd&,
                                                 const easy::care_options&);
