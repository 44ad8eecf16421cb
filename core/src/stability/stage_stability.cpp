// SPDX-License-Identifier: GPL-3.0-or-later
#include "resetlab/stability/stage_stability.hpp"

#include <algorithm>
#include <cmath>

#include "resetlab/base/format.hpp"
#include "resetlab/lti/loop_metrics.hpp"
#include "resetlab/lti/pade.hpp"
#include "resetlab/stability/frf_stability.hpp"

namespace resetlab {

namespace {

constexpr int kModelGridPoints = 8000;

// The integrators of a transfer function: its poles at s = 0 (trailing zero coefficients).
int polesAtOrigin(const TransferFunction& g) {
  int n = 0;
  for (auto it = g.den.rbegin(); it != g.den.rend() && *it == 0.0; ++it) ++n;
  return n;
}

std::string withSource(const std::string& reason, const PlantResponse& plant) {
  return reason + (plant.isMeasured() ? " (from the measured FRF)" : " (from the frequency response: the delay has no state space)");
}

// The circle criterion of a HIGS from the stage's frequency response: G = L/(1 + L C_par) at the
// grid's frequencies, and the zero-output loop: with C_par = 0 it is open, so stable iff L is
// (open-loop stable apart from its integrators, the assumption of frf_stability.hpp); else the
// Nyquist count of L C_par.
CircleCriterionReport higsCircleCriterion(const Controller& c, const PlantResponse& plant,
                                          const std::vector<double>& omega) {
  const TransferFunction linear = c.pre * c.linearPart;
  std::vector<Complex> g(omega.size()), loopPar(omega.size());
  for (std::size_t i = 0; i < omega.size(); ++i) {
    const Complex l = linear.at(omega[i]) * plant.at(omega[i]);
    loopPar[i] = l * c.parallel.at(omega[i]);
    g[i] = l / (1.0 + loopPar[i]);
  }
  const int integrators = polesAtOrigin(linear) + (plant.model() ? polesAtOrigin(*plant.model()) : 0);
  NyquistReport zeroOutput;
  if (isZero(c.parallel)) {
    zeroOutput.verdict = integrators == 0 ? NyquistVerdict::Stable : NyquistVerdict::Unstable;
    zeroOutput.reason = integrators == 0 ? "the open loop L, stable" : "the open loop L, with an integrator (a pole at 0)";
  } else {
    const int parIntegrators = integrators + polesAtOrigin(c.parallel);
    if (parIntegrators > 1) {
      zeroOutput.reason = "L C_par has more integrators than the test from data covers";
    } else {
      zeroOutput = nyquistFromFrf(omega, loopPar, parIntegrators);
    }
  }
  return circleCriterionFromFrf(omega, g, c.higs->sectorGain, zeroOutput);
}

// The chain on the time scale t′ = ω₀t: every block as onTimeScale, R's flow ẋ = (A_R x + B_R e)/ω₀.
// H_β, its β and P_ρ, and so every verdict, are those of the chain itself: H′_β(s′) = H_β(ω₀s′).
Controller onTimeScale(Controller c, double w0) {
  c.pre = onTimeScale(c.pre, w0);
  c.linearPart = onTimeScale(c.linearPart, w0);
  c.parallel = onTimeScale(c.parallel, w0);
  if (c.shapingFilter) c.shapingFilter = onTimeScale(*c.shapingFilter, w0);
  if (c.resetElement) {
    c.resetElement->A_R /= w0;
    c.resetElement->B_R /= w0;
  }
  return c;
}

// The state-space verdicts (the LMI for more than one reset state) on the model the sampled loop
// runs, G(s) with e^{−sτ} as its Padé approximant, beside the Nyquist count from the frequency
// response, which stays the base linear verdict. On the time scale of the data's middle
// frequency: the loop's polynomials then keep their accuracy with the modes and the
// approximant's poles a decade or more above the crossover.
StabilityReport onSimulatedModel(const Controller& controller, const SimulatedStage& simulated,
                                 const NyquistReport& nyquist, const PlantResponse& plant) {
  const double w0 = std::sqrt(std::max(plant.lowestOmega(), 1e-3) *
                              std::min(plant.highestOmega(), hzToRadPerSec(1e5)));
  const TransferFunction model = onTimeScale(
      simulated.dynamics().transferFunction() * padeDelay(simulated.delay, kCertificatePadeOrder), w0);
  StabilityReport report = analyseStability(onTimeScale(controller, w0), model);
  for (Complex& p : report.rightmostPoles) p *= w0;
  report.baseLinearStable = nyquist.verdict == NyquistVerdict::Stable;
  report.baseLinearChecked = nyquist.verdict != NyquistVerdict::NotChecked;
  std::string on = simulated.fullOrder ? "the full-order model of order " + std::to_string(simulated.fullOrder->order())
                                       : std::string("the mass-spring-damper model");
  if (simulated.delay > 0.0)
    on += " with its " + formatNumber(simulated.delay * 1e3) + " ms delay as a Padé approximant of order " +
          std::to_string(kCertificatePadeOrder);
  report.reason = withSource(nyquist.reason, plant) + "; on " + on + " that the sampled loop simulates: " + report.reason;
  return report;
}

}  // namespace

std::vector<double> stabilityGrid(const PlantResponse& plant) {
  if (const FrfInterpolant* data = plant.data()) return data->omega();
  return logspace(hzToRadPerSec(0.01), hzToRadPerSec(1.0e5), kModelGridPoints);
}

StabilityReport analyseStability(const Controller& controller, const PlantResponse& plant,
                                 const SimulatedStage* simulated) {
  if (plant.model() && plant.delay() == 0.0) return analyseStability(controller, *plant.model());
  const TransferFunction base = baseLinearTransferFunction(controller);
  int integrators = polesAtOrigin(base);
  if (const TransferFunction* model = plant.model()) integrators += polesAtOrigin(*model);
  const std::vector<double> omega = stabilityGrid(plant);
  std::vector<Complex> loop(omega.size());
  for (std::size_t i = 0; i < omega.size(); ++i) loop[i] = base.at(omega[i]) * plant.at(omega[i]);
  StabilityReport report;
  if (integrators > 1) {
    report.baseLinearChecked = false;
    report.reason = withSource("the base linear loop has " + std::to_string(integrators) +
                                   " integrators; the test from data covers at most one: not checked",
                               plant);
    return report;
  }
  const NyquistReport nyquist = nyquistFromFrf(omega, loop, integrators);
  if (controller.higs) {
    report.baseLinearStable = nyquist.verdict == NyquistVerdict::Stable;
    report.baseLinearChecked = nyquist.verdict != NyquistVerdict::NotChecked;
    report.circleCriterion = higsCircleCriterion(controller, plant, omega);
    report.reason = withSource("a HIGS does not reset, so H_β does not apply; " + report.circleCriterion->reason, plant);
    return report;
  }
  if (!controller.resetElement || controller.resetElement->resetStateCount() == 0) {
    report.baseLinearStable = nyquist.verdict == NyquistVerdict::Stable;
    report.baseLinearChecked = nyquist.verdict != NyquistVerdict::NotChecked;
    report.reason = withSource(std::string(controller.resetElement ? "γ = 1: the loop is its base linear loop: "
                                                                   : "linear controller: ") + nyquist.reason,
                               plant);
    return report;
  }
  if (controller.resetElement->resetStateCount() != 1 || controller.resetElement->order() != 1) {
    if (simulated) return onSimulatedModel(controller, *simulated, nyquist, plant);
    report.baseLinearStable = nyquist.verdict == NyquistVerdict::Stable;
    report.baseLinearChecked = nyquist.verdict != NyquistVerdict::NotChecked;
    report.reason = withSource(nyquist.reason + "; more than one reset state: the H_β test from the frequency response "
                                                "covers one reset state, and there is no model for the LMI",
                               plant);
    return report;
  }
  // The Reset PID's Lur'e blocks (DESIGN §3.11): C_pre = 1, R = Σ_r, C_par = D_R, C_pos = Σ_nr.
  const StateSpace r = controller.resetElement->baseLinear();
  std::vector<Complex> reset(omega.size()), post(omega.size()), parallel;
  const double dR = controller.resetElement->D_R(0, 0);
  if (dR != 0.0) parallel.assign(omega.size(), Complex(dR));
  for (std::size_t i = 0; i < omega.size(); ++i) {
    reset[i] = r.at(omega[i]) - dR;
    post[i] = controller.linearPart.at(omega[i]) * plant.at(omega[i]);
  }
  HBetaFrfBlocks blocks;
  blocks.omega = omega;
  blocks.loop = post;
  blocks.reset = reset;
  blocks.parallel = parallel;
  blocks.loopPolesAtOrigin = polesAtOrigin(controller.linearPart) + (plant.model() ? polesAtOrigin(*plant.model()) : 0);
  report = hBetaFromFrf(blocks, nyquist);
  report.reason = withSource(report.reason, plant);
  return report;
}

}  // namespace resetlab
