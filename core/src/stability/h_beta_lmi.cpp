// SPDX-License-Identifier: GPL-3.0-or-later
/// @file h_beta_lmi.cpp
/// The H_β LMI of h_beta_lmi.hpp as the SDP of sdp.hpp. Decision variables, in the balanced
/// coordinates: the free block Q of P̃ on the non-reset states, β̃, the entries of P̃_ρ, and t.
#include "resetlab/stability/h_beta_lmi.hpp"

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "resetlab/base/errors.hpp"
#include "resetlab/base/format.hpp"
#include "resetlab/lti/loop_metrics.hpp"
#include "sdp.hpp"

namespace resetlab {

using Eigen::MatrixXd;
using Eigen::VectorXd;

namespace {

constexpr double kConditionBound = 1e6;  // I ⪯ P̃ ⪯ κI
constexpr double kTolerance = 1e-7;      // |t| below it: zero to the solver's accuracy

// A diagonal similarity in powers of 2 that makes each state's row and column of A equally large
// (Parlett & Reinsch 1969; LAPACK dgebal without the permutation). Returns d with Ã = D⁻¹AD.
VectorXd balancing(const MatrixXd& a) {
  const Eigen::Index n = a.rows();
  VectorXd d = VectorXd::Ones(n);
  MatrixXd m = a;
  for (int sweep = 0; sweep < 100; ++sweep) {
    bool changed = false;
    for (Eigen::Index i = 0; i < n; ++i) {
      double c = 0.0, r = 0.0;
      for (Eigen::Index j = 0; j < n; ++j) {
        if (j == i) continue;
        c += std::abs(m(j, i));
        r += std::abs(m(i, j));
      }
      if (c == 0.0 || r == 0.0) continue;
      double f = 1.0;
      const double s = c + r;
      while (c < r / 2.0) { c *= 2.0; r /= 2.0; f *= 2.0; }
      while (c >= r * 2.0) { c /= 2.0; r *= 2.0; f /= 2.0; }
      if ((c + r) < 0.95 * s) {
        changed = true;
        d(i) *= f;
        m.col(i) *= f;
        m.row(i) /= f;
      }
    }
    if (!changed) break;
  }
  return d;
}

// The reset states that b0 selects: one unit column each.
std::vector<Eigen::Index> selectedStates(const MatrixXd& b0) {
  std::vector<Eigen::Index> out;
  for (Eigen::Index k = 0; k < b0.cols(); ++k) {
    Eigen::Index row = -1;
    for (Eigen::Index i = 0; i < b0.rows(); ++i) {
      if (b0(i, k) == 0.0) continue;
      if (b0(i, k) != 1.0 || row >= 0) throw InputError("H_beta LMI: B0 column " + std::to_string(k) + " is not a unit vector");
      row = i;
    }
    if (row < 0) throw InputError("H_beta LMI: B0 column " + std::to_string(k) + " is zero");
    out.push_back(row);
  }
  return out;
}

MatrixXd unitPair(Eigen::Index n, Eigen::Index i, Eigen::Index j) {
  MatrixXd e = MatrixXd::Zero(n, n);
  e(i, j) = 1.0;
  e(j, i) = 1.0;
  return e;
}

double maxEigenvalue(const MatrixXd& m) {
  return Eigen::SelfAdjointEigenSolver<MatrixXd>(0.5 * (m + m.transpose()), Eigen::EigenvaluesOnly).eigenvalues().maxCoeff();
}
double minEigenvalue(const MatrixXd& m) {
  return Eigen::SelfAdjointEigenSolver<MatrixXd>(0.5 * (m + m.transpose()), Eigen::EigenvaluesOnly).eigenvalues().minCoeff();
}

// True when A_ρᵀP_ρA_ρ ⪯ P_ρ follows from P_ρ ≻ 0: A_ρ = γI with |γ| ≤ 1.
bool jumpConditionImplied(const MatrixXd& aRho) {
  const double g = aRho.size() ? aRho(0, 0) : 0.0;
  return std::abs(g) <= 1.0 && aRho.isApprox(g * MatrixXd::Identity(aRho.rows(), aRho.cols()), 0.0);
}

}  // namespace

HBetaLmi hBetaLmi(const HBetaSystem& sys, const HBetaLmiOptions& options) {
  const Eigen::Index n = sys.aCl.rows();
  const std::vector<Eigen::Index> reset = selectedStates(sys.b0);
  const auto nr = static_cast<Eigen::Index>(reset.size());
  if (sys.aRho.rows() != nr || sys.aRho.cols() != nr)
    throw InputError("H_beta LMI: A_rho must be " + std::to_string(nr) + " x " + std::to_string(nr) + " on the reset states");
  if (sys.c1.rows() != 1 || sys.c1.cols() != n) throw InputError("H_beta LMI: c1 must be a row of " + std::to_string(n));
  std::vector<Eigen::Index> linear;
  for (Eigen::Index i = 0; i < n; ++i)
    if (std::find(reset.begin(), reset.end(), i) == reset.end()) linear.push_back(i);
  for (Eigen::Index i : reset)
    if (sys.c1(0, i) != 0.0) throw InputError("H_beta LMI: the reset surface c1 weighs reset state " + std::to_string(i));

  HBetaLmi out;
  // A_clᵀP + PA_cl ≺ 0 with P ≻ 0 needs A_cl Hurwitz: decided without the solver.
  const Eigen::VectorXcd ev = sortedEigenvalues(sys.aCl);
  double scale = 0.0;
  for (Eigen::Index i = 0; i < ev.size(); ++i) scale = std::max(scale, std::abs(ev(i)));
  if (!options.solveUnstable && ev.size() && ev(0).real() >= -1e-9 * std::max(scale, 1.0)) {
    out.verdict = HBetaVerdict::NotCertified;
    out.reason = "A_cl has a pole at " + formatNumber(ev(0).real(), 4) +
                 (ev(0).imag() != 0.0 ? " ± " + formatNumber(std::abs(ev(0).imag()), 4) + "j" : std::string()) +
                 " rad/s: no P ≻ 0 gives A_clᵀP + PA_cl ≺ 0";
    return out;
  }

  // Balanced, dimensionless coordinates: x = D x̃, Ã = D⁻¹A_clD/ν.
  const VectorXd d = balancing(sys.aCl);
  MatrixXd a = d.cwiseInverse().asDiagonal() * sys.aCl * d.asDiagonal();
  const double nu = a.norm();
  a /= nu;
  const Eigen::RowVectorXd c1 = sys.c1 * d.asDiagonal();
  MatrixXd aRho(nr, nr);
  for (Eigen::Index k = 0; k < nr; ++k)
    for (Eigen::Index l = 0; l < nr; ++l) aRho(k, l) = sys.aRho(k, l) * d(reset[l]) / d(reset[k]);

  // Variables: Q over the linear states, β̃, P̃_ρ, t (last). Each but t is a basis matrix of P̃.
  std::vector<MatrixXd> basis;
  std::vector<MatrixXd> basisRho;  // the n_r × n_r part, for the jump condition
  for (std::size_t i = 0; i < linear.size(); ++i)
    for (std::size_t j = i; j < linear.size(); ++j) {
      basis.push_back(unitPair(n, linear[i], linear[j]));
      basisRho.push_back(MatrixXd::Zero(nr, nr));
    }
  const auto betaStart = static_cast<Eigen::Index>(basis.size());
  for (Eigen::Index k = 0; k < nr; ++k) {
    MatrixXd e = MatrixXd::Zero(n, n);
    for (Eigen::Index l : linear) e(l, reset[k]) = e(reset[k], l) = c1(l);
    basis.push_back(e);
    basisRho.push_back(MatrixXd::Zero(nr, nr));
  }
  for (Eigen::Index k = 0; k < nr; ++k)
    for (Eigen::Index l = k; l < nr; ++l) {
      basis.push_back(unitPair(n, reset[k], reset[l]));
      basisRho.push_back(unitPair(nr, k, l));
    }
  const auto m = static_cast<Eigen::Index>(basis.size()) + 1;
  const Eigen::Index t = m - 1;

  detail::SdpProblem sdp;
  sdp.objective = VectorXd::Zero(m);
  sdp.objective(t) = 1.0;
  const MatrixXd identity = MatrixXd::Identity(n, n);
  detail::SdpBlock lower{-identity, {}}, upper{kConditionBound * identity, {}}, lyapunov{MatrixXd::Zero(n, n), {}};
  for (Eigen::Index i = 0; i < t; ++i) {
    lower.coefficient.push_back(-basis[i]);                                          // P̃ − I ⪰ 0
    upper.coefficient.push_back(basis[i]);                                           // κI − P̃ ⪰ 0
    lyapunov.coefficient.push_back(a.transpose() * basis[i] + basis[i] * a);         // −(ÃᵀP̃ + P̃Ã) − tI ⪰ 0
  }
  lower.coefficient.push_back(MatrixXd::Zero(n, n));
  upper.coefficient.push_back(MatrixXd::Zero(n, n));
  lyapunov.coefficient.push_back(identity);
  sdp.blocks = {lower, upper, lyapunov};
  const bool jumpImplied = jumpConditionImplied(aRho);
  if (!jumpImplied) {  // P̃_ρ − Ã_ρᵀP̃_ρÃ_ρ ⪰ 0
    detail::SdpBlock jump{MatrixXd::Zero(nr, nr), {}};
    for (Eigen::Index i = 0; i < m; ++i)
      jump.coefficient.push_back(aRho.transpose() * basisRho[i] * aRho - basisRho[i]);
    sdp.blocks.push_back(jump);
  }
  sdp.maxIterations = options.maxIterations;
  const detail::SdpSolution solution = detail::solveSdp(sdp);
  out.solverStatus = solution.status;

  // The certificate the solver returned, checked on its own.
  MatrixXd pBal = MatrixXd::Zero(n, n);
  for (Eigen::Index i = 0; i < t; ++i) pBal += solution.y(i) * basis[i];
  const double pMax = maxEigenvalue(pBal), pMin = minEigenvalue(pBal);
  const double decay = -maxEigenvalue(a.transpose() * pBal + pBal * a);
  MatrixXd pRhoBal(nr, nr);
  for (Eigen::Index k = 0; k < nr; ++k)
    for (Eigen::Index l = 0; l < nr; ++l) pRhoBal(k, l) = pBal(reset[k], reset[l]);
  const bool jumpHolds =
      jumpImplied || maxEigenvalue(aRho.transpose() * pRhoBal * aRho - pRhoBal) <= 1e-9 * std::max(pMax, 1e-300);
  const bool verified = pMax > 0.0 && pMin > 0.0 && decay > 0.0 && jumpHolds;
  if (verified) {
    out.verdict = HBetaVerdict::Certified;
    out.margin = decay / pMax;
    // Back to the HBetaSystem's states: P = D⁻¹P̃D⁻¹, β_k = β̃_k/d_k; normalised to λ_max(P_ρ) = 1.
    const VectorXd dInv = d.cwiseInverse();
    MatrixXd p = dInv.asDiagonal() * pBal * dInv.asDiagonal();
    MatrixXd pRho(nr, nr);
    for (Eigen::Index k = 0; k < nr; ++k)
      for (Eigen::Index l = 0; l < nr; ++l) pRho(k, l) = p(reset[k], reset[l]);
    const double norm = maxEigenvalue(pRho);
    out.p = p / norm;
    out.pRho = pRho / norm;
    out.beta = VectorXd(nr);
    for (Eigen::Index k = 0; k < nr; ++k) out.beta(k) = solution.y(betaStart + k) / d(reset[k]) / norm;
    std::string betaText;
    for (Eigen::Index k = 0; k < nr; ++k) betaText += (k ? ", " : "") + formatNumber(out.beta(k), 4);
    out.reason = "the H_β LMI holds with β = " + (nr > 1 ? "(" + betaText + ")" : betaText) + ", margin " +
                 formatNumber(*out.margin, 3);
    return out;
  }
  if (!solution.converged) {
    out.verdict = HBetaVerdict::Undecided;
    out.reason = "the SDP solver did not solve the H_β LMI (" + solution.status + ")";
    return out;
  }
  out.margin = solution.objective / std::max(pMax, 1.0);
  if (solution.objective < -kTolerance) {
    out.verdict = HBetaVerdict::NotCertified;
    out.reason = "no β, P_ρ ≻ 0 and P ≻ 0 satisfy the H_β LMI: its best margin is " + formatNumber(*out.margin, 3) +
                 " (< 0)";
  } else {
    out.verdict = HBetaVerdict::Undecided;
    out.reason = "the H_β LMI's best margin is " + formatNumber(*out.margin, 3) +
                 ", zero to the solver's accuracy: neither certified nor refuted";
  }
  return out;
}

HBetaLmi hBetaLmi(const Controller& controller, const TransferFunction& plant, const HBetaLmiOptions& options) {
  return hBetaLmi(hBetaSystem(controller, plant), options);
}

}  // namespace resetlab
