// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Comparisons with tolerances that say where two values differ.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <complex>
#include <sstream>

namespace resetlab::testing {

/// |actual − expected| ≤ tol·max(1, |expected|) for complex values.
inline ::testing::AssertionResult complexNear(std::complex<double> actual, std::complex<double> expected,
                                              double relTol) {
  const double err = std::abs(actual - expected);
  const double scale = std::max(1e-300, std::abs(expected));
  if (err <= relTol * scale) return ::testing::AssertionSuccess();
  std::ostringstream s;
  s.precision(12);
  s << "actual " << actual << " expected " << expected << ": relative error " << err / scale << " > " << relTol;
  return ::testing::AssertionFailure() << s.str();
}

/// Matrices equal entry by entry within an absolute tolerance; names the first entry that differs.
inline ::testing::AssertionResult matricesNear(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b, double tol) {
  if (a.rows() != b.rows() || a.cols() != b.cols())
    return ::testing::AssertionFailure() << "sizes differ: " << a.rows() << "×" << a.cols() << " vs " << b.rows()
                                         << "×" << b.cols();
  for (Eigen::Index i = 0; i < a.rows(); ++i)
    for (Eigen::Index j = 0; j < a.cols(); ++j)
      if (std::abs(a(i, j) - b(i, j)) > tol)
        return ::testing::AssertionFailure() << "entry (" << i << "," << j << "): " << a(i, j) << " vs " << b(i, j)
                                             << " (tolerance " << tol << ")";
  return ::testing::AssertionSuccess();
}

}  // namespace resetlab::testing
