// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file c_code.hpp
/// The C99 in which an exported controller is written (export/controller_export.hpp, DESIGN §6.4),
/// and in which a sampled element (sampled_element.hpp) writes its own step, so that the element's
/// law in C sits next to its law in C++. Every coefficient is a literal; a term with a zero
/// coefficient is left out and a unit coefficient is not written, which changes no result:
/// x + 0·y = x and 1·y = y exactly for finite y. The state lives in a struct behind `s`
/// (s->field[i]).
#include <ostream>
#include <string>
#include <utility>
#include <vector>

#include <Eigen/Dense>

namespace resetlab {

/// The arithmetic of the exported C: double (the simulation's, to rounding) or float.
enum class ExportPrecision { Double, Float32 };

/// How the chosen precision spells a type, a literal and a sum.
struct CCode {
  ExportPrecision precision = ExportPrecision::Double;

  /// "double" or "float".
  const char* real() const;
  /// "0.0" or "0.0f".
  const char* zero() const;
  /// A literal that reads back as the same double (17 significant digits), or as the nearest
  /// float (9 digits and an f).
  std::string literal(double v) const;
  /// c₀·x₀ + c₁·x₁ + … in that order, without the zero terms ("0.0" if all are zero).
  std::string sum(const std::vector<std::pair<double, std::string>>& terms) const;
  /// "s->field[i]".
  static std::string state(const std::string& field, long i);
  /// The state update x ← M x (+ B·in when `b` is set) of the field `field`, as a block of
  /// statements (each new entry first, then all of them stored), indented by `indent`.
  void update(std::ostream& o, const std::string& field, const Eigen::MatrixXd& m, const Eigen::VectorXd* b,
              const std::string& in, const std::string& indent) const;
};

}  // namespace resetlab
