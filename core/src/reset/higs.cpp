// SPDX-License-Identifier: GPL-3.0-or-later
#include "resetlab/reset/higs.hpp"

#include <cmath>
#include <string>

#include "resetlab/base/errors.hpp"
#include "resetlab/base/format.hpp"

namespace resetlab {

namespace {


// ∫_lo^hi sin(mθ) dθ and ∫_lo^hi cos(mθ) dθ for an integer m ≥ 0.
double sinIntegral(int m, double lo, double hi) {
  if (m == 0) return 0.0;
  return (std::cos(m * lo) - std::cos(m * hi)) / m;
}
double cosIntegral(int m, double lo, double hi) {
  if (m == 0) return hi - lo;
  return (std::sin(m * hi) - std::sin(m * lo)) / m;
}

}  // namespace

Higs higs(double integratorGain, double sectorGain) {
  if (!(integratorGain > 0.0) || !std::isfinite(integratorGain))
    throw InputError("HIGS: omega_h (its integrator gain ω_h) must be finite and > 0 rad/s, got " + formatNumber(integratorGain));
  if (!(sectorGain > 0.0) || !std::isfinite(sectorGain))
    throw InputError("HIGS: k_h (its sector and gain-mode gain) must be finite and > 0, got " + formatNumber(sectorGain));
  return {integratorGain, sectorGain};
}

double higsSwitchAngle(const Higs& h, double omega) { return 2.0 * std::atan(h.sectorGain * omega / h.integratorGain); }

Complex higsSidf(const Higs& h, double omega, int order) {
  if (order < 1) throw InputError("HIGS describing function: order must be >= 1, got " + std::to_string(order));
  if (!(omega > 0.0) || !std::isfinite(omega))
    throw InputError("HIGS describing function: omega must be finite and > 0 rad/s, got " + formatNumber(omega));
  if (order % 2 == 0) return Complex(0.0);
  const int n = order;
  const double g = higsSwitchAngle(h, omega), r = h.integratorGain / omega, k = h.sectorGain;
  // Integrator mode on [0, γ]: (ω_h/ω)(1 − cos θ); cos θ·sin nθ = ½[sin (n+1)θ + sin (n−1)θ],
  // cos θ·cos nθ = ½[cos (n+1)θ + cos (n−1)θ].
  const double bInt = sinIntegral(n, 0.0, g) - 0.5 * (sinIntegral(n + 1, 0.0, g) + sinIntegral(n - 1, 0.0, g));
  const double aInt = cosIntegral(n, 0.0, g) - 0.5 * (cosIntegral(n + 1, 0.0, g) + cosIntegral(n - 1, 0.0, g));
  // Gain mode on [γ, π]: k_h sin θ; sin θ·sin nθ = ½[cos (n−1)θ − cos (n+1)θ],
  // sin θ·cos nθ = ½[sin (n+1)θ − sin (n−1)θ].
  const double bGain = 0.5 * (cosIntegral(n - 1, g, kPi) - cosIntegral(n + 1, g, kPi));
  const double aGain = 0.5 * (sinIntegral(n + 1, g, kPi) - sinIntegral(n - 1, g, kPi));
  return (2.0 / kPi) * Complex(r * bInt + k * bGain, r * aInt + k * aGain);
}

ResetElement higsIntegrator(const Higs& h) {
  return resetElement(Eigen::MatrixXd::Zero(1, 1), Eigen::MatrixXd::Constant(1, 1, h.integratorGain),
                      Eigen::MatrixXd::Constant(1, 1, 1.0), Eigen::MatrixXd::Zero(1, 1), Eigen::MatrixXd::Identity(1, 1));
}

}  // namespace resetlab
