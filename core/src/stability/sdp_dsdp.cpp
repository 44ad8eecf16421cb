// SPDX-License-Identifier: GPL-3.0-or-later
/// @file sdp_dsdp.cpp
/// sdp.hpp with DSDP 5 (its dual form is exactly sdp.hpp's). DSDP keeps pointers to the data
/// arrays instead of copying them, so they live in `packed` until DSDPDestroy.
#include <dsdp/dsdp5.h>

#include <memory>
#include <stdexcept>
#include <string>

#include "sdp.hpp"

namespace resetlab::detail {

namespace {

// DSDP's packed symmetric storage: the lower triangle by rows, (i, j ≤ i) at i(i + 1)/2 + j.
std::vector<double> packed(const Eigen::MatrixXd& m) {
  std::vector<double> v;
  v.reserve(static_cast<std::size_t>(m.rows() * (m.rows() + 1) / 2));
  for (Eigen::Index i = 0; i < m.rows(); ++i)
    for (Eigen::Index j = 0; j <= i; ++j) v.push_back(0.5 * (m(i, j) + m(j, i)));
  return v;
}

const char* reasonText(DSDPTerminationReason r) {
  switch (r) {
    case DSDP_CONVERGED: return "converged";
    case DSDP_INFEASIBLE_START: return "infeasible start";
    case DSDP_SMALL_STEPS: return "short steps (numerical difficulties)";
    case DSDP_INDEFINITE_SCHUR_MATRIX: return "indefinite Schur matrix";
    case DSDP_MAX_IT: return "iteration limit reached";
    case DSDP_NUMERICAL_ERROR: return "numerical error";
    case DSDP_UPPERBOUND: return "objective bound reached";
    case DSDP_USER_TERMINATION: return "stopped";
    case CONTINUE_ITERATING: return "not finished";
  }
  return "unknown stop";
}

const char* typeText(DSDPSolutionType t) {
  switch (t) {
    case DSDP_PDFEASIBLE: return "primal and dual feasible";
    case DSDP_UNBOUNDED: return "dual unbounded, primal infeasible";
    case DSDP_INFEASIBLE: return "dual infeasible, primal unbounded";
    case DSDP_PDUNKNOWN: return "feasibility unknown";
  }
  return "feasibility unknown";
}

struct DsdpDeleter {
  void operator()(DSDP_C* d) const { DSDPDestroy(d); }
};

}  // namespace

SdpSolution solveSdp(const SdpProblem& problem) {
  const Eigen::Index m = problem.objective.size();
  for (const SdpBlock& b : problem.blocks) {
    if (b.constant.rows() != b.constant.cols() || (!b.coefficient.empty() && Eigen::Index(b.coefficient.size()) != m))
      throw std::invalid_argument("solveSdp: inconsistent block dimensions");
  }
  SdpSolution out;
  DSDP raw = nullptr;
  if (DSDPCreate(static_cast<int>(m), &raw) != 0) {
    out.status = "DSDP could not be created";
    return out;
  }
  const std::unique_ptr<DSDP_C, DsdpDeleter> dsdp(raw);
  SDPCone cone = nullptr;
  int err = DSDPCreateSDPCone(raw, static_cast<int>(problem.blocks.size()), &cone);
  std::vector<std::vector<double>> data;  // alive until DSDPDestroy
  data.reserve(problem.blocks.size() * static_cast<std::size_t>(m + 1));
  for (std::size_t k = 0; k < problem.blocks.size() && err == 0; ++k) {
    const SdpBlock& b = problem.blocks[k];
    const int bk = static_cast<int>(k), n = static_cast<int>(b.constant.rows());
    err = SDPConeSetBlockSize(cone, bk, n);
    if (err == 0) err = SDPConeSetSparsity(cone, bk, static_cast<int>(m + 1));
    const auto add = [&](int variable, const Eigen::MatrixXd& a) {
      if (err != 0 || a.size() == 0 || a.isZero(0.0)) return;
      data.push_back(packed(a));
      err = SDPConeSetADenseVecMat(cone, bk, variable, n, 1.0, data.back().data(), static_cast<int>(data.back().size()));
    };
    add(0, b.constant);
    for (std::size_t i = 0; i < b.coefficient.size(); ++i) add(static_cast<int>(i) + 1, b.coefficient[i]);
  }
  for (Eigen::Index i = 0; i < m && err == 0; ++i) err = DSDPSetDualObjective(raw, static_cast<int>(i) + 1, problem.objective(i));
  if (err == 0) err = DSDPSetGapTolerance(raw, 1e-8);
  if (err == 0) err = DSDPSetMaxIts(raw, problem.maxIterations);
  if (err == 0) err = DSDPSetup(raw);
  if (err != 0) {
    out.status = "DSDP rejected the problem (error " + std::to_string(err) + ")";
    return out;
  }
  const int solved = DSDPSolve(raw);
  DSDPTerminationReason reason = CONTINUE_ITERATING;
  DSDPSolutionType type = DSDP_PDUNKNOWN;
  DSDPStopReason(raw, &reason);
  DSDPGetSolutionType(raw, &type);
  DSDPGetIts(raw, &out.iterations);
  out.status = std::string("DSDP: ") + reasonText(reason) + ", " + typeText(type);
  if (solved != 0) out.status += " (error " + std::to_string(solved) + ")";
  out.y = Eigen::VectorXd::Zero(m);
  if (m > 0) DSDPGetY(raw, out.y.data(), static_cast<int>(m));
  out.objective = problem.objective.dot(out.y);
  out.converged = solved == 0 && reason == DSDP_CONVERGED && type == DSDP_PDFEASIBLE;
  return out;
}

}  // namespace resetlab::detail
