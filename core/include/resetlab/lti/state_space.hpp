// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file state_space.hpp
/// Continuous-time state-space systems ẋ = A x + B u, y = C x + D u (SISO unless stated).
#include <Eigen/Dense>

#include "resetlab/lti/transfer_function.hpp"

namespace resetlab {

struct StateSpace {
  Eigen::MatrixXd A;
  Eigen::MatrixXd B;
  Eigen::MatrixXd C;
  Eigen::MatrixXd D;

  int order() const { return static_cast<int>(A.rows()); }
  /// C (sI − A)⁻¹ B + D at a complex point (SISO: the (0,0) entry).
  Complex operator()(Complex s) const;
  Complex at(double omega) const { return (*this)(Complex(0.0, omega)); }
};

/// The same dimensions and entries.
bool operator==(const StateSpace& a, const StateSpace& b);

/// The transfer function C(sI − A)⁻¹B + D of a SISO system: den = det(sI − A),
/// num = det(sI − A + BC) − det(sI − A) + D det(sI − A) (matrix determinant lemma). Throws
/// InputError if the system is not SISO or its dimensions disagree.
TransferFunction tf(const StateSpace& sys);
/// Controllable canonical realisation of a proper transfer function; throws InputError if improper.
StateSpace ss(const TransferFunction& g);
/// The series connection: u → first → second → y.
StateSpace series(const StateSpace& first, const StateSpace& second);
/// Negative unity feedback around a SISO system (requires 1 + D ≠ 0).
StateSpace feedback(const StateSpace& forward);
/// Eigenvalues of A.
Eigen::VectorXcd poles(const StateSpace& sys);
/// Eigenvalues of a square matrix, sorted by decreasing real part.
Eigen::VectorXcd sortedEigenvalues(const Eigen::MatrixXd& a);
/// True if every eigenvalue of A has a negative real part.
bool isHurwitz(const Eigen::MatrixXd& a);
/// The matrix exponential e^A (Padé approximation with scaling and squaring, Eigen's
/// MatrixFunctions), instantiated once here for every caller.
Eigen::MatrixXd expm(const Eigen::MatrixXd& a);

/// A discrete-time system x⁺ = A x + B u, y = C x + D u with sample time `sampleTime` (s).
struct DiscreteStateSpace {
  Eigen::MatrixXd A;
  Eigen::MatrixXd B;
  Eigen::MatrixXd C;
  Eigen::MatrixXd D;
  double sampleTime = 0.0;

  int order() const { return static_cast<int>(A.rows()); }
  /// C (zI − A)⁻¹ B + D at a complex z.
  Complex operator()(Complex z) const;
  /// Response at e^{jωh}.
  Complex at(double omega) const;
};

/// Exact zero-order-hold discretisation (matrix exponential of the augmented matrix).
DiscreteStateSpace c2dZoh(const StateSpace& sys, double sampleTime);
/// Bilinear (Tustin) discretisation without prewarping.
DiscreteStateSpace c2dTustin(const StateSpace& sys, double sampleTime);

}  // namespace resetlab
