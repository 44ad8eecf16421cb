// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Comparisons with tolerances that say where two values differ, and readable names for the cases
// of parameterised tests.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <complex>
#include <sstream>
#include <stdexcept>
#include <string>
#include <string_view>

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

/// `f` throws an InputError (or another std::exception) whose message names `key`.
template <class F>
void expectInputErrorNaming(F f, const std::string& key) {
  try {
    f();
    ADD_FAILURE() << "no error naming " << key;
  } catch (const std::exception& e) {
    EXPECT_NE(std::string(e.what()).find(key), std::string::npos) << e.what();
  }
}

/// A GoogleTest name from free text: letters and digits are kept, every other run of characters
/// becomes one '_', and a minus sign before a number becomes "minus": "A_rho size" → "A_rho_size",
/// "gamma -0.5" → "gamma_minus0_5".
inline std::string testName(std::string_view text) {
  const auto isDigit = [](char c) { return c >= '0' && c <= '9'; };
  std::string out;
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if ((c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || isDigit(c)) {
      out += c;
    } else if (c == '-' && i + 1 < text.size() && (isDigit(text[i + 1]) || text[i + 1] == '.')) {
      if (!out.empty() && out.back() != '_') out += '_';
      out += "minus";
    } else if (!out.empty() && out.back() != '_') {
      out += '_';
    }
  }
  while (!out.empty() && out.back() == '_') out.pop_back();
  return out.empty() ? std::string("unnamed") : out;
}

/// `value` as a test name ("0.8" → "0_8", "-0.5" → "minus0_5").
inline std::string testName(double value) {
  std::ostringstream s;
  s << value;
  return testName(s.str());
}

/// The name generator of INSTANTIATE_TEST_SUITE_P for a parameter type with a `caseName(param)`
/// found next to it: the case's name as testName gives it.
struct CaseNames {
  template <typename Param>
  std::string operator()(const ::testing::TestParamInfo<Param>& info) const {
    return testName(caseName(info.param));
  }
};

}  // namespace resetlab::testing
