// SPDX-License-Identifier: GPL-3.0-or-later
#include "resetlab/stability/stability.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "resetlab/base/errors.hpp"
#include "resetlab/base/format.hpp"
#include "resetlab/base/scalar_search.hpp"
#include "resetlab/lti/loop_metrics.hpp"
#include "resetlab/stability/h_beta_lmi.hpp"

namespace resetlab {

using Eigen::MatrixXd;

const char* toString(HBetaVerdict v) {
  switch (v) {
    case HBetaVerdict::Certified: return "certified";
    case HBetaVerdict::NotCertified: return "not certified";
    case HBetaVerdict::NotChecked: return "not checked";
    case HBetaVerdict::Undecided: return "undecided";
  }
  return "?";
}

const char* baseLinearVerdict(const StabilityReport& report) {
  if (!report.baseLinearChecked) return "not checked";
  return report.baseLinearStable ? "stable" : "unstable";
}

namespace {

std::string describePoles(const std::vector<std::complex<double>>& poles) {
  std::string s;
  for (std::size_t i = 0; i < poles.size(); ++i) {
    if (i) s += ", ";
    const auto& p = poles[i];
    s += formatNumber(p.real(), 4);
    if (p.imag() != 0.0) s += (p.imag() > 0 ? " + " : " − ") + formatNumber(std::abs(p.imag()), 4) + "j";
  }
  return s + " rad/s";
}

// The rightmost pole and its conjugate (if complex): what decides stability.
std::vector<std::complex<double>> rightmost(const Eigen::VectorXcd& ev) {
  std::vector<std::complex<double>> out;
  if (ev.size() == 0) return out;
  out.push_back(ev(0));
  if (ev.size() > 1 && ev(0).imag() != 0.0) out.push_back(ev(1));
  return out;
}

Complex resolvent(const MatrixXd& a, const MatrixXd& b, const MatrixXd& c, double omega) {
  Eigen::MatrixXcd m = -a.cast<Complex>();
  m.diagonal().array() += Complex(0.0, omega);
  return (c.cast<Complex>() * m.partialPivLu().solve(b.cast<Complex>()))(0, 0);
}

std::string hz(double omega) { return formatNumber(radPerSecToHz(omega), 4) + " Hz"; }

}  // namespace

HBetaSystem hBetaSystem(const ResetElement& reset, const StateSpace& lp) {
  if (lp.D.size() && lp.D(0, 0) != 0.0)
    throw InputError("H_beta test needs Σ_nr·P strictly proper (no direct feed-through)");
  const Eigen::Index nr = reset.order(), nn = lp.order();
  HBetaSystem s;
  s.aCl = MatrixXd::Zero(nr + nn, nr + nn);
  // x_r' = A_R x_r + B_R e, e = −C_n x_n; x_n' = A_n x_n + B_n (C_R x_r + D_R e).
  s.aCl.topLeftCorner(nr, nr) = reset.A_R;
  s.aCl.topRightCorner(nr, nn) = -reset.B_R * lp.C;
  s.aCl.bottomLeftCorner(nn, nr) = lp.B * reset.C_R;
  s.aCl.bottomRightCorner(nn, nn) = lp.A - lp.B * reset.D_R * lp.C;
  s.b0 = MatrixXd::Zero(nr + nn, nr);
  s.b0.topRows(nr) = MatrixXd::Identity(nr, nr);
  s.c0 = MatrixXd::Zero(nr, nr + nn);
  s.c0.leftCols(nr) = MatrixXd::Identity(nr, nr);  // P_ρ normalised to 1
  s.c1 = MatrixXd::Zero(1, nr + nn);
  s.c1.rightCols(nn) = lp.C;
  s.aRho = reset.aRho;
  return s;
}

StabilityReport hBetaTest(const HBetaSystem& sys) {
  StabilityReport r;
  const Eigen::VectorXcd ev = sortedEigenvalues(sys.aCl);
  r.rightmostPoles = rightmost(ev);
  r.baseLinearStable = ev.size() == 0 || ev(0).real() < 0.0;
  if (sys.b0.cols() != 1) {
    r.hBeta = HBetaVerdict::NotChecked;
    r.reason = "more than one reset state: the H_β test covers one reset state";
    return r;
  }
  if (!r.baseLinearStable) {
    r.hBeta = HBetaVerdict::NotCertified;
    r.reason = "the base linear closed loop (γ = 1) is unstable, rightmost poles " + describePoles(r.rightmostPoles) +
               "; H_β needs it Hurwitz, so stability rests on the time-domain simulation";
    return r;
  }
  // Half-lines f₀(ω) + β f₁(ω) > 0 on a grid spanning the closed-loop dynamics, plus ω = 0 and the
  // ω → ∞ limit −C A B₀ of ω² Re H(jω).
  double lo = -std::numeric_limits<double>::infinity(), hi = std::numeric_limits<double>::infinity();
  double loAt = 0.0, hiAt = 0.0;
  bool infeasible = false;
  double infeasibleAt = 0.0;
  auto constrain = [&](double f0, double f1, double at) {
    const double scale = std::max(std::abs(f0), std::abs(f1));
    if (std::abs(f1) <= 1e-14 * scale) {
      if (f0 <= 0.0 && !infeasible) {
        infeasible = true;
        infeasibleAt = at;
      }
      return;
    }
    const double bound = -f0 / f1;
    if (f1 > 0.0 && bound > lo) {
      lo = bound;
      loAt = at;
    } else if (f1 < 0.0 && bound < hi) {
      hi = bound;
      hiAt = at;
    }
  };
  double wmin = std::numeric_limits<double>::infinity(), wmax = 0.0;
  for (Eigen::Index i = 0; i < ev.size(); ++i) {
    const double mag = std::abs(ev(i));
    if (mag > 0.0) {
      wmin = std::min(wmin, mag);
      wmax = std::max(wmax, mag);
    }
  }
  if (!(wmax > 0.0)) wmin = wmax = 1.0;
  const auto f = [&](double omega) {
    return std::pair{resolvent(sys.aCl, sys.b0, sys.c0, omega).real(), resolvent(sys.aCl, sys.b0, sys.c1, omega).real()};
  };
  {
    const auto [f0, f1] = f(0.0);
    constrain(f0, f1, 0.0);
  }
  const std::vector<double> grid = logspace(wmin * 1e-4, wmax * 1e4, 6000);
  std::vector<std::pair<double, double>> values(grid.size());
  for (std::size_t i = 0; i < grid.size(); ++i) {
    values[i] = f(grid[i]);
    constrain(values[i].first, values[i].second, grid[i]);
  }
  // Refine the binding constraints between grid points (the grid only brackets them).
  auto refine = [&](bool lower) {
    const double at = lower ? loAt : hiAt;
    const auto it = std::find(grid.begin(), grid.end(), at);
    if (it == grid.end() || it == grid.begin() || it + 1 == grid.end()) return;
    const double a = *(it - 1), b = *(it + 1);
    const auto bound = [&](double omega) {
      const auto [f0, f1] = f(omega);
      if (lower ? f1 <= 0.0 : f1 >= 0.0) return -std::numeric_limits<double>::infinity();
      return lower ? -f0 / f1 : f0 / f1;  // maximise lo, or maximise −hi
    };
    const double best = maximiseLog(bound, a, b);
    const double v = bound(best);
    if (lower && v > lo) { lo = v; loAt = best; }
    if (!lower && -v < hi) { hi = -v; hiAt = best; }
  };
  if (std::isfinite(lo)) refine(true);
  if (std::isfinite(hi)) refine(false);
  {
    const double g0 = -(sys.c0 * sys.aCl * sys.b0)(0, 0), g1 = -(sys.c1 * sys.aCl * sys.b0)(0, 0);
    constrain(g0, g1, std::numeric_limits<double>::infinity());
  }
  auto where = [](double at) {
    if (at == 0.0) return std::string("ω = 0");
    if (std::isinf(at)) return std::string("ω → ∞");
    return hz(at);
  };
  if (infeasible) {
    r.hBeta = HBetaVerdict::NotCertified;
    r.reason = "Re H_β(jω) ≤ 0 at " + where(infeasibleAt) + " for every β";
  } else if (!(lo < hi)) {
    r.hBeta = HBetaVerdict::NotCertified;
    r.reason = "no β makes H_β strictly positive real: positivity at " + where(loAt) + " needs β > " +
               formatNumber(lo, 4) + " but at " + where(hiAt) + " needs β < " + formatNumber(hi, 4);
  } else {
    r.hBeta = HBetaVerdict::Certified;
    r.betaInterval = std::pair{lo, hi};
    r.reason = "H_β is strictly positive real for β in (" + formatNumber(lo, 4) + ", " + formatNumber(hi, 4) +
               ") with P_ρ = 1";
  }
  return r;
}

namespace {

// The base linear closed loop of `loop` (unity negative feedback): stable or not, rightmost poles.
StabilityReport baseLinearReport(const StateSpace& loop) {
  StabilityReport r;
  const Eigen::VectorXcd ev = poles(feedback(loop));
  r.rightmostPoles = rightmost(ev);
  r.baseLinearStable = ev.size() == 0 || ev(0).real() < 0.0;
  r.hBeta = HBetaVerdict::NotChecked;
  return r;
}

}  // namespace

namespace {

// The chain of controller.hpp beyond the paper's series form (C_pre, C_par or a shaping filter).
StabilityReport chainStability(const Controller& controller, const TransferFunction& plant) {
  StabilityReport base = baseLinearReport(ss(baseLinearTransferFunction(controller) * plant));
  const std::string baseVerdict =
      base.baseLinearStable ? "stable" : "unstable (rightmost poles " + describePoles(base.rightmostPoles) + ")";
  const ResetElement& r = *controller.resetElement;
  if (r.resetStateCount() == 0) {
    base.reason = "A_ρ = I: the element never resets, so the loop is its base linear loop, which is " + baseVerdict;
    return base;
  }
  HBetaSystem system;
  try {
    system = hBetaSystem(controller, plant);
  } catch (const InputError& e) {
    base.reason = std::string(e.what()) + "; the base linear loop is " + baseVerdict;
    return base;
  }
  if (r.resetStateCount() > 1) {  // the LMI decides
    StabilityReport h = base;
    h.lmi = hBetaLmi(system);
    h.hBeta = h.lmi->verdict;
    h.reason = std::to_string(r.resetStateCount()) + " reset states, H_β LMI: " + h.lmi->reason +
               "; the base linear loop is " + baseVerdict;
    if (controller.shapingFilter) h.reason += " (reset surface: the shaping filter's output)";
    return h;
  }
  // A pole of A_cl at the origin (to rounding) that the minimal loop does not have: a mode of the
  // realisation, such as the difference of two integrators of the same signal (PCI).
  const Eigen::VectorXcd ev = sortedEigenvalues(system.aCl);
  double scale = 1.0, smallest = std::numeric_limits<double>::infinity();
  for (Eigen::Index i = 0; i < ev.size(); ++i) {
    scale = std::max(scale, std::abs(ev(i)));
    smallest = std::min(smallest, std::abs(ev(i)));
  }
  StabilityReport h = hBetaTest(system);
  if (base.baseLinearStable && (!h.baseLinearStable || smallest <= 1e-9 * scale)) {
    h.hBeta = HBetaVerdict::NotCertified;
    h.betaInterval.reset();
    const Complex mode = smallest <= 1e-9 * scale ? Complex(0.0) : h.rightmostPoles.front();
    h.reason = "the base linear loop is stable, but the chain's realisation has a mode it cannot move (A_cl pole " +
               describePoles({mode}) +
               ", e.g. two integrators of the same signal); H_β needs A_cl Hurwitz, so stability rests on the "
               "time-domain simulation";
  }
  if (h.hBeta == HBetaVerdict::Certified) h.lmi = hBetaLmi(system);
  if (controller.shapingFilter && h.hBeta != HBetaVerdict::NotChecked)
    h.reason += " (reset surface: the shaping filter's output)";
  h.baseLinearStable = base.baseLinearStable;
  h.rightmostPoles = base.rightmostPoles;
  return h;
}

}  // namespace

StabilityReport analyseStability(const Controller& controller, const TransferFunction& plant) {
  if (controller.higs) {
    StabilityReport r = baseLinearReport(ss(baseLinearTransferFunction(controller) * plant));
    r.circleCriterion = circleCriterion(controller, plant);
    r.reason = "a HIGS does not reset, so H_β does not apply; " + r.circleCriterion->reason;
    return r;
  }
  if (!controller.resetElement) {
    StabilityReport r = baseLinearReport(ss(baseLinearTransferFunction(controller) * plant));
    r.reason = r.baseLinearStable ? "linear controller: the closed loop is stable (no reset to certify)"
                                  : "linear controller: the closed loop is unstable, rightmost poles " +
                                        describePoles(r.rightmostPoles);
    return r;
  }
  if (!controller.isSeries()) return chainStability(controller, plant);
  if (controller.resetElement->resetStateCount() == 0) {
    StabilityReport r =
        baseLinearReport(series(controller.resetElement->baseLinear(), ss(controller.linearPart * plant)));
    r.reason = std::string("γ = 1: the element never resets, so the loop is its base linear loop, which is ") +
               (r.baseLinearStable ? "stable" : "unstable (rightmost poles " + describePoles(r.rightmostPoles) + ")");
    return r;
  }
  if (controller.resetElement->resetStateCount() != 1 || controller.resetElement->order() != 1)
    return chainStability(controller, plant);
  const HBetaSystem system = hBetaSystem(*controller.resetElement, ss(controller.linearPart * plant));
  StabilityReport r = hBetaTest(system);
  if (r.hBeta == HBetaVerdict::Certified) r.lmi = hBetaLmi(system);
  return r;
}

}  // namespace resetlab
