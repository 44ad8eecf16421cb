// SPDX-License-Identifier: GPL-3.0-or-later
#include "resetlab/plant/frf_fit.hpp"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <limits>
#include <sstream>

#include <Eigen/Dense>

#include "resetlab/base/errors.hpp"
#include "resetlab/base/format.hpp"

namespace resetlab {

namespace {

constexpr std::size_t kMinimumBandPoints = 5;
constexpr double kInfinity = std::numeric_limits<double>::infinity();

struct Parameters {
  double m = 0.0, c = 0.0, k = 0.0, tau = 0.0;
};

// The weighted data the fit sees.
struct WeightedData {
  std::vector<double> omega;
  std::vector<Complex> p;
  std::vector<double> weight;
};

Complex dynamicStiffness(const Parameters& q, double omega) { return {q.k - q.m * omega * omega, q.c * omega}; }

Complex modelResponse(const Parameters& q, double omega) { return delayFactor(omega, q.tau) / dynamicStiffness(q, omega); }

// J = Σ w |ln(P̂/P)|², infinite if the model has a pole on the data.
double cost(const WeightedData& d, const Parameters& q) {
  double sum = 0.0;
  for (std::size_t i = 0; i < d.omega.size(); ++i) sum += d.weight[i] * std::norm(std::log(modelResponse(q, d.omega[i]) / d.p[i]));
  return std::isfinite(sum) ? sum : kInfinity;
}

// For a fixed τ: 1/(P e^{jωτ}) ≈ k − mω² + jcω by linear least squares with weights w|P|².
// The real part gives (k, m), the imaginary part c.
Parameters linearFit(const WeightedData& d, double tau) {
  const Eigen::Index n = static_cast<Eigen::Index>(d.omega.size());
  Eigen::MatrixXd a(n, 2);
  Eigen::VectorXd re(n);
  double cNum = 0.0, cDen = 0.0;
  double omegaRef = 0.0;
  for (std::size_t i = 0; i < d.omega.size(); ++i) omegaRef = std::max(omegaRef, d.omega[i]);
  for (Eigen::Index r = 0; r < n; ++r) {
    const std::size_t i = static_cast<std::size_t>(r);
    const double w = d.omega[i];
    const Complex target = 1.0 / (d.p[i] * delayFactor(w, -tau));
    const double rho = d.weight[i] * std::norm(d.p[i]), s = std::sqrt(rho);
    const double x = w / omegaRef;  // columns scaled to order one: k and m·ω_ref²
    a(r, 0) = s;
    a(r, 1) = -s * x * x;
    re(r) = s * target.real();
    cNum += rho * w * target.imag();
    cDen += rho * w * w;
  }
  const Eigen::Vector2d scale = a.colwise().norm().transpose().cwiseMax(1e-300);
  const Eigen::Vector2d z = (a * scale.cwiseInverse().asDiagonal()).colPivHouseholderQr().solve(re);
  Parameters q;
  q.k = z(0) / scale(0);
  q.m = z(1) / scale(1) / (omegaRef * omegaRef);
  q.c = cDen > 0.0 ? cNum / cDen : 0.0;
  q.tau = tau;
  return q;
}

// Levenberg–Marquardt on J in (m, c, k) or (m, c, k, τ), with Marquardt's diagonal scaling.
Parameters refine(const WeightedData& d, Parameters q, bool fitTau) {
  const int np = fitTau ? 4 : 3;
  double f = cost(d, q);
  double lambda = 1e-3;
  for (int iteration = 0; iteration < 200 && std::isfinite(f); ++iteration) {
    Eigen::Matrix4d jtj = Eigen::Matrix4d::Zero();
    Eigen::Vector4d g = Eigen::Vector4d::Zero();
    for (std::size_t i = 0; i < d.omega.size(); ++i) {
      const double w = d.omega[i];
      const Complex stiffness = dynamicStiffness(q, w);
      const Complex e = std::log(modelResponse(q, w) / d.p[i]);
      // ∂ln P̂/∂m = ω²/D, ∂/∂c = −jω/D, ∂/∂k = −1/D, ∂/∂τ = −jω.
      const Complex grad[4] = {w * w / stiffness, Complex(0.0, -w) / stiffness, -1.0 / stiffness, Complex(0.0, -w)};
      for (int r = 0; r < np; ++r) {
        g(r) += d.weight[i] * (std::conj(grad[r]) * e).real();
        for (int s = 0; s < np; ++s) jtj(r, s) += d.weight[i] * (std::conj(grad[r]) * grad[s]).real();
      }
    }
    bool accepted = false;
    Eigen::Vector4d step = Eigen::Vector4d::Zero();
    for (int attempt = 0; attempt < 30 && !accepted; ++attempt) {
      Eigen::MatrixXd lhs = jtj.topLeftCorner(np, np);
      lhs.diagonal() *= 1.0 + lambda;
      step.head(np) = lhs.ldlt().solve(-g.head(np));
      Parameters trial{q.m + step(0), q.c + step(1), q.k + step(2), q.tau + (fitTau ? step(3) : 0.0)};
      const double ft = step.allFinite() ? cost(d, trial) : kInfinity;
      if (ft < f) {
        const bool tiny = f - ft <= 1e-14 * f;
        q = trial;
        f = ft;
        lambda = std::max(lambda / 3.0, 1e-12);
        accepted = true;
        if (tiny) return q;
      } else {
        lambda *= 4.0;
      }
    }
    if (!accepted) break;  // no step lowers J: a minimum
    const bool small = std::abs(step(0)) <= 1e-13 * std::abs(q.m) && std::abs(step(1)) <= 1e-13 * (std::abs(q.c) + 1e-300) &&
                       std::abs(step(2)) <= 1e-13 * std::abs(q.k) && std::abs(step(3)) <= 1e-13 * (std::abs(q.tau) + 1e-12);
    if (small) break;
  }
  return q;
}

// The start for a fitted τ: the τ in [0, maxDelay] whose linear fit has the lowest J on `near`
// (the data whose band weight is well above the floor), on a grid that resolves their phase:
// steps of 0.25 rad at the highest of those frequencies.
double delaySearch(const WeightedData& near, double maxDelay) {
  const double top = near.omega.back();
  const int steps = std::clamp(static_cast<int>(std::ceil(maxDelay * top / 0.25)), 1, 2000);
  double best = 0.0, bestCost = kInfinity;
  for (int s = 0; s <= steps; ++s) {
    const double tau = maxDelay * s / steps;
    const double j = cost(near, linearFit(near, tau));
    if (j < bestCost) {
      bestCost = j;
      best = tau;
    }
  }
  return best;
}

std::string number(double v) { return formatPlain(v, 4); }

}  // namespace

double fitWeight(double omega, double bandLow, double bandHigh, double floor) {
  const double d = omega < bandLow ? std::log(bandLow / omega) : omega > bandHigh ? std::log(omega / bandHigh) : 0.0;
  const double sigma = 0.5 * std::log(2.0);  // half an octave
  return floor + (1.0 - floor) * std::exp(-0.5 * (d / sigma) * (d / sigma));
}

Complex MassSpringDamperFit::response(double omega) const {
  return modelResponse({model.mass, model.damping, model.stiffness, delay}, omega);
}

MassSpringDamperFit fitMassSpringDamper(const MeasuredFrf& frf, double bandLowHz, double bandHighHz,
                                        const MassSpringDamperFitOptions& options) {
  validate(frf);
  if (!(bandLowHz > 0.0) || !(bandHighHz > bandLowHz) || !std::isfinite(bandHighHz))
    throw InputError("the fit band must satisfy 0 < low < high (Hz), got " + number(bandLowHz) + "–" + number(bandHighHz));
  if (!(options.weightFloor > 0.0 && options.weightFloor <= 1.0))
    throw InputError("the fit weight floor must be in (0, 1], got " + number(options.weightFloor));
  if (!(options.maxDelay >= 0.0) || !std::isfinite(options.maxDelay))
    throw InputError("the largest delay to search must be a finite number >= 0 s, got " + number(options.maxDelay));
  if (options.fixedDelay && (!(*options.fixedDelay >= 0.0) || !std::isfinite(*options.fixedDelay)))
    throw InputError("a fixed delay must be a finite number >= 0 s, got " + number(*options.fixedDelay));
  const std::string band = number(bandLowHz) + "–" + number(bandHighHz) + " Hz";
  const double lo = hzToRadPerSec(bandLowHz), hi = hzToRadPerSec(bandHighHz);

  const std::size_t n = frf.omega.size();
  WeightedData all{frf.omega, frf.response, std::vector<double>(n)}, near;
  std::size_t inBand = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const double left = std::log(frf.omega[i > 0 ? i - 1 : i]), right = std::log(frf.omega[i + 1 < n ? i + 1 : i]);
    const double bandWeight = fitWeight(frf.omega[i], lo, hi, options.weightFloor);
    all.weight[i] = bandWeight * 0.5 * (right - left);
    if (frf.omega[i] >= lo && frf.omega[i] <= hi) ++inBand;
    if (bandWeight >= std::min(1.0, 10.0 * options.weightFloor)) {
      near.omega.push_back(frf.omega[i]);
      near.p.push_back(frf.response[i]);
      near.weight.push_back(all.weight[i]);
    }
  }
  if (inBand < kMinimumBandPoints)
    throw DesignError("the crossover band " + band + " holds " + std::to_string(inBand) + " points of the measured FRF " +
                      frf.source + " (" + number(radPerSecToHz(frf.omega.front())) + "–" +
                      number(radPerSecToHz(frf.omega.back())) + " Hz); the fit needs at least " +
                      std::to_string(kMinimumBandPoints));

  Parameters q;
  if (options.fixedDelay) {
    q = refine(all, linearFit(all, *options.fixedDelay), false);
  } else {
    // Refine on the data near the band first, where J is smooth in τ, then on all of it: the
    // floor-weighted high frequencies make J ripple in τ with period 2π/ω_max, and the first
    // refinement starts the second inside the right ripple.
    q = refine(all, refine(near, linearFit(near, delaySearch(near, options.maxDelay)), true), true);
    if (q.tau < 0.0) q = refine(all, linearFit(all, 0.0), false);  // the best τ ≥ 0 is on the bound
  }

  const auto notPhysical = [&](const std::string& what) {
    throw DesignError("the mass-spring-damper fit to " + frf.source + " over " + band + " is not physical: " + what +
                      "; the data there do not look like a mass-spring-damper");
  };
  if (!std::isfinite(q.m) || !std::isfinite(q.c) || !std::isfinite(q.k) || !std::isfinite(q.tau))
    notPhysical("the parameters did not converge");
  if (!(q.m > 0.0)) notPhysical("m = " + number(q.m) + " kg (needs m > 0)");
  if (q.c < 0.0) notPhysical("c = " + number(q.c) + " N·s/m (needs c >= 0)");
  if (q.k < 0.0) notPhysical("k = " + number(q.k) + " N/m (needs k >= 0)");

  MassSpringDamperFit fit;
  fit.model = {q.m, q.c, q.k};
  fit.delay = q.tau;
  fit.delayFitted = !options.fixedDelay;
  fit.fitBandLowHz = bandLowHz;
  fit.fitBandHighHz = bandHighHz;
  fit.bandPoints = inBand;
  double weightSum = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    const double w = frf.omega[i];
    weightSum += all.weight[i];
    if (w < lo || w > hi) continue;
    const Complex e = std::log(modelResponse(q, w) / frf.response[i]);
    const double db = std::abs(20.0 / std::log(10.0) * e.real()), deg = std::abs(radToDeg(e.imag()));
    if (db > fit.worstMagnitudeErrorDb) {
      fit.worstMagnitudeErrorDb = db;
      fit.worstMagnitudeErrorHz = radPerSecToHz(w);
    }
    if (deg > fit.worstPhaseErrorDeg) {
      fit.worstPhaseErrorDeg = deg;
      fit.worstPhaseErrorHz = radPerSecToHz(w);
    }
  }
  fit.rmsLogError = std::sqrt(cost(all, q) / weightSum);
  return fit;
}

}  // namespace resetlab
