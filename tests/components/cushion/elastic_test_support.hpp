#pragma once
// Shared by the elastic trunk tests (SIDEFS/SIDELS, ENDFS/ENDLS, ELAS, TS): an
// easy::parameter_error naming the parameter and the instance, its message naming the seed code.
#include <gtest/gtest.h>

#include <string>

#include "easy/core/errors.hpp"

namespace elastic_test {

template <class F>
void expect_parameter_error(F&& f, const std::string& parameter, const std::string& instance,
                            const std::string& code) {
  try {
    f();
    ADD_FAILURE() << "no error for " << parameter;
  } catch (const easy::parameter_error& e) {
    EXPECT_EQ(e.parameter(), parameter) << e.what();
    EXPECT_EQ(e.instance(), instance) << e.what();
    EXPECT_NE(std::string(e.what()).find(code), std::string::npos) << e.what();
  }
}

}  // namespace elastic_test
