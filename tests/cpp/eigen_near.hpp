#pragma once
/// EXPECT_EIGEN_NEAR / ASSERT_EIGEN_NEAR: element-wise comparison of two Eigen
/// vectors or matrices within an absolute tolerance. On failure it prints both
/// values and their difference.

#include <gtest/gtest.h>

#include <Eigen/Core>
#include <cmath>
#include <sstream>

namespace terraclean::testing {

template <typename A, typename B>
::testing::AssertionResult eigen_near(const char* a_expr, const char* b_expr, const char* tol_expr,
                                      const Eigen::MatrixBase<A>& a, const Eigen::MatrixBase<B>& b,
                                      double tolerance) {
  const Eigen::IOFormat format(17, Eigen::DontAlignCols, ", ", "; ", "", "", "(", ")");
  if (a.rows() != b.rows() || a.cols() != b.cols()) {
    return ::testing::AssertionFailure() << a_expr << " is " << a.rows() << "x" << a.cols() << " but " << b_expr
                                         << " is " << b.rows() << "x" << b.cols();
  }
  const auto difference = (a.derived().template cast<double>() - b.derived().template cast<double>()).eval();
  const double largest = difference.cwiseAbs().maxCoeff();
  if (std::isfinite(largest) && largest <= tolerance) {
    return ::testing::AssertionSuccess();
  }
  std::ostringstream out;
  out << a_expr << " and " << b_expr << " differ by " << largest << " > " << tol_expr << " (" << tolerance
      << ")\n  " << a_expr << " = " << a.format(format) << "\n  " << b_expr << " = " << b.format(format)
      << "\n  difference = " << difference.format(format);
  return ::testing::AssertionFailure() << out.str();
}

}  // namespace terraclean::testing

#define EXPECT_EIGEN_NEAR(a, b, tolerance) \
  EXPECT_PRED_FORMAT3(::terraclean::testing::eigen_near, a, b, tolerance)
#define ASSERT_EIGEN_NEAR(a, b, tolerance) \
  ASSERT_PRED_FORMAT3(::terraclean::testing::eigen_near, a, b, tolerance)
