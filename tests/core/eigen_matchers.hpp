// SPDX-License-Identifier: MIT
#pragma once
/// tests/core/eigen_matchers.hpp — the one Eigen comparison helper of the core tests.
///
///   EXPECT_TRUE(IsNear(actual, expected, 1e-12));
///
/// Passes when max_ij |a_ij − b_ij| ≤ tol; on failure prints both sides, their difference and
/// the largest entry of the difference. Works for real and complex matrices and vectors.

#include <Eigen/Core>
#include <gtest/gtest.h>

#include <sstream>

namespace rotviz::core::testing_support {

template <class DerivedA, class DerivedB>
::testing::AssertionResult IsNear(const Eigen::MatrixBase<DerivedA>& a,
                                  const Eigen::MatrixBase<DerivedB>& b, double tol) {
  if (a.rows() != b.rows() || a.cols() != b.cols()) {
    return ::testing::AssertionFailure() << "shape mismatch: " << a.rows() << "x" << a.cols()
                                         << " vs " << b.rows() << "x" << b.cols();
  }
  const auto diff = (a - b).eval();
  const double max_abs = diff.cwiseAbs().maxCoeff();
  if (max_abs <= tol) return ::testing::AssertionSuccess();  // NaN fails here
  const Eigen::IOFormat fmt(Eigen::FullPrecision, 0, ", ", "\n", "    [", "]");
  std::ostringstream os;
  os << "max |a - b| = " << max_abs << " > tol = " << tol << "\n  a =\n"
     << a.format(fmt) << "\n  b =\n" << b.format(fmt) << "\n  a - b =\n" << diff.format(fmt);
  return ::testing::AssertionFailure() << os.str();
}

}  // namespace rotviz::core::testing_support
