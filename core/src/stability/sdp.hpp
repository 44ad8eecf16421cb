// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file sdp.hpp
/// A small semidefinite programme in the dual (LMI) form that the stability certificates need,
///   maximise bᵀy  subject to  C_k − Σ_i y_i A_{k,i} ⪰ 0  for every block k,
/// with dense symmetric blocks, solved by DSDP (Benson & Ye; Debian libdsdp-dev). The solver sits
/// behind this one function so that a certificate states its LMI in matrices, not solver calls.
#include <Eigen/Dense>
#include <string>
#include <vector>

namespace resetlab::detail {

struct SdpBlock {
  Eigen::MatrixXd constant;                  ///< C_k (symmetric)
  std::vector<Eigen::MatrixXd> coefficient;  ///< A_{k,i}, one per variable (symmetric; empty: zero)
};

struct SdpProblem {
  Eigen::VectorXd objective;  ///< b
  std::vector<SdpBlock> blocks;
  int maxIterations = 200;
};

struct SdpSolution {
  bool converged = false;  ///< the solver stopped with a solution, both problems feasible
  std::string status;      ///< the solver's termination reason and solution type, in words
  Eigen::VectorXd y;
  double objective = 0.0;  ///< bᵀy
  int iterations = 0;
};

/// Solves `problem`. Never throws for a problem the solver cannot solve: `converged` is false and
/// `status` says why. Throws std::invalid_argument for inconsistent dimensions.
SdpSolution solveSdp(const SdpProblem& problem);

}  // namespace resetlab::detail
