// SPDX-License-Identifier: GPL-3.0-or-later
#include "resetlab/stability/circle_criterion.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

#include "resetlab/base/errors.hpp"
#include "resetlab/base/format.hpp"
#include "resetlab/lti/loop_metrics.hpp"
#include "resetlab/lti/state_space.hpp"
#include "resetlab/reset/controller.hpp"
#include "resetlab/stability/frf_stability.hpp"

namespace resetlab {

namespace {

constexpr int kGridPoints = 4000;
constexpr double kInfinity = std::numeric_limits<double>::infinity();

std::string hz(double omega) { return formatNumber(radPerSecToHz(omega), 4) + " Hz"; }

// The report's verdict and reason from the zero-output loop and the minimum of Re(1 + k_h G).
CircleCriterionReport verdictOf(double sectorGain, bool zeroOutputStable, const std::string& zeroOutput,
                                double minReG, double worstOmega) {
  CircleCriterionReport r;
  r.sectorGain = sectorGain;
  r.margin = 1.0 + sectorGain * minReG;
  r.worstHz = std::isinf(worstOmega) ? kInfinity : radPerSecToHz(worstOmega);
  r.largestSectorGain = minReG >= 0.0 ? kInfinity : -1.0 / minReG;
  const std::string where = std::isinf(worstOmega) ? std::string("as ω → ∞") : "at " + hz(worstOmega);
  const std::string k = "k_h = " + formatNumber(sectorGain, 4);
  if (!zeroOutputStable) {
    r.verdict = CircleVerdict::NotCertified;
    r.reason = "the loop with the HIGS's output set to zero is " + zeroOutput +
               ", so the circle criterion cannot certify it (sufficient only: the simulation is the evidence)";
  } else if (r.margin > 0.0) {
    r.verdict = CircleVerdict::Certified;
    r.reason = "circle criterion: the loop with the HIGS's output set to zero is stable and Re(1 + k_h G) ≥ " +
               formatNumber(r.margin, 4) + " (" + where + ") for " + k + ": globally asymptotically stable" +
               (std::isinf(r.largestSectorGain) ? std::string(" for every k_h")
                                                 : " for k_h < " + formatNumber(r.largestSectorGain, 4));
  } else {
    r.verdict = CircleVerdict::NotCertified;
    r.reason = "circle criterion: Re(1 + k_h G) = " + formatNumber(r.margin, 4) + " " + where + " for " + k +
               " (it certifies k_h < " + formatNumber(r.largestSectorGain, 4) +
               "); the criterion is sufficient only, so the simulation is the evidence";
  }
  return r;
}

// The minimum of Re G(jω) over a grid, refined by golden section between the neighbours of the
// grid's minimum.
std::pair<double, double> minimumRealPart(const TransferFunction& g, const std::vector<double>& grid) {
  std::size_t best = 0;
  double low = kInfinity;
  for (std::size_t i = 0; i < grid.size(); ++i) {
    const double re = g.at(grid[i]).real();
    if (re < low) {
      low = re;
      best = i;
    }
  }
  double a = grid[best > 0 ? best - 1 : 0], b = grid[std::min(best + 1, grid.size() - 1)];
  const double ratio = 0.5 * (std::sqrt(5.0) - 1.0);
  double worst = grid[best];
  for (int it = 0; it < 80 && b - a > 1e-12 * b; ++it) {
    const double c = b - ratio * (b - a), d = a + ratio * (b - a);
    if (g.at(c).real() < g.at(d).real())
      b = d;
    else
      a = c;
  }
  const double mid = 0.5 * (a + b), reMid = g.at(mid).real();
  if (reMid < low) {
    low = reMid;
    worst = mid;
  }
  return {low, worst};
}

}  // namespace

const char* toString(CircleVerdict v) {
  switch (v) {
    case CircleVerdict::Certified:
      return "certified";
    case CircleVerdict::NotCertified:
      return "not certified";
    case CircleVerdict::NotChecked:
      return "not checked";
  }
  return "not checked";
}

TransferFunction higsLoopSeenFromElement(const Controller& c, const TransferFunction& plant) {
  if (!c.higs) throw InputError("circle criterion: the controller's R is not a HIGS");
  return feedback(c.pre * plant * c.linearPart, c.parallel);
}

CircleCriterionReport circleCriterion(const Controller& c, const TransferFunction& plant) {
  const TransferFunction g = higsLoopSeenFromElement(c, plant);
  const double k = c.higs->sectorGain;
  // The zero-output loop: every mode of the blocks, no cancellation.
  const Eigen::VectorXcd ev = g.den.size() > 1 ? poles(ss(g)) : Eigen::VectorXcd();
  double rightmost = -kInfinity;
  Complex pole(0.0);
  double lowest = kInfinity, highest = 0.0;
  for (Eigen::Index i = 0; i < ev.size(); ++i) {
    if (ev(i).real() > rightmost) {
      rightmost = ev(i).real();
      pole = ev(i);
    }
    if (std::abs(ev(i)) > 0.0) {
      lowest = std::min(lowest, std::abs(ev(i)));
      highest = std::max(highest, std::abs(ev(i)));
    }
  }
  for (const Complex& z : roots(g.num)) {
    if (std::abs(z) > 0.0) {
      lowest = std::min(lowest, std::abs(z));
      highest = std::max(highest, std::abs(z));
    }
  }
  if (!std::isfinite(lowest)) lowest = highest = 1.0;
  // A pole within rounding of the imaginary axis (an integrator's, computed as ±1e−13) is on it.
  const bool onAxis = std::abs(rightmost) <= 1e-9 * std::max(1.0, highest);
  const bool stable = ev.size() == 0 || (rightmost < 0.0 && !onAxis);
  std::string zeroOutput = "stable";
  if (!stable && onAxis && std::abs(pole.imag()) <= 1e-9 * std::max(1.0, highest))
    zeroOutput = "not asymptotically stable (a pole at s = 0: an integrator outside the HIGS)";
  else if (!stable)
    zeroOutput = std::string(onAxis ? "not asymptotically stable" : "unstable") + " (rightmost pole " +
                 formatNumber(pole.real(), 4) + (pole.imag() != 0.0 ? " ± " + formatNumber(std::abs(pole.imag()), 4) + "j" : "") +
                 " rad/s)";
  const std::vector<double> grid = logspace(lowest * 1e-3, highest * 1e3, kGridPoints);
  auto [minRe, worst] = minimumRealPart(g, grid);
  // ω → ∞: G → its feed-through (0 when strictly proper).
  const double atInfinity = g.num.size() == g.den.size() ? g.num.front() / g.den.front() : 0.0;
  if (atInfinity <= minRe) {
    minRe = atInfinity;
    worst = kInfinity;
  }
  return verdictOf(k, stable, zeroOutput, minRe, worst);
}

CircleCriterionReport circleCriterionFromFrf(std::span<const double> omega, std::span<const Complex> g,
                                             double sectorGain, const NyquistReport& zeroOutputLoop) {
  if (omega.size() != g.size() || omega.empty())
    throw InputError("circle criterion from data: omega and G must have the same, non-zero length");
  if (!(sectorGain > 0.0) || !std::isfinite(sectorGain))
    throw InputError("circle criterion: k_h must be finite and > 0, got " + formatNumber(sectorGain));
  double minRe = kInfinity, worst = omega.front();
  for (std::size_t i = 0; i < omega.size(); ++i) {
    if (g[i].real() < minRe) {
      minRe = g[i].real();
      worst = omega[i];
    }
  }
  if (zeroOutputLoop.verdict == NyquistVerdict::NotChecked) {
    CircleCriterionReport r = verdictOf(sectorGain, true, "", minRe, worst);
    r.verdict = CircleVerdict::NotChecked;
    r.reason = "circle criterion not checked: the loop with the HIGS's output set to zero: " + zeroOutputLoop.reason;
    return r;
  }
  CircleCriterionReport r = verdictOf(sectorGain, zeroOutputLoop.verdict == NyquistVerdict::Stable,
                                      "unstable (" + zeroOutputLoop.reason + ")", minRe, worst);
  r.reason += " (over the data's frequencies)";
  return r;
}

}  // namespace resetlab
