// SPDX-License-Identifier: GPL-3.0-or-later
/// @file vector_fit.cpp
/// Relaxed vector fitting (vector_fit.hpp) and the full-order model of a measured stage.
#include "resetlab/plant/vector_fit.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <tuple>
#include <utility>

#include <Eigen/Dense>

#include "resetlab/base/errors.hpp"
#include "resetlab/base/format.hpp"
#include "resetlab/plant/frf_fit.hpp"  // fitWeight

namespace resetlab {

namespace {

// The pole step's stopping rule: the poles moved by less than this, relative.
constexpr double kConverged = 1e-12;
// The delay search's: its fits only rank the delays, so a looser one.
constexpr double kSearchConverged = 1e-8;
// The delay search fits at most this many points (a log-uniform subset).
constexpr std::size_t kSearchPoints = 500;

using Eigen::Index;
using Eigen::MatrixXd;
using Eigen::VectorXd;

bool isPair(Complex p) { return p.imag() != 0.0; }

// The real basis of Gustavsen (1999) at s: 1/(s − a) for a real pole; for a pair (a, ā) the two
// columns 1/(s − a) + 1/(s − ā) and j/(s − a) − j/(s − ā), whose real coefficients (c', c'') are the
// residue c' + jc'' of a.
void basisRow(Complex s, const std::vector<Complex>& poles, Complex* row) {
  Index j = 0;
  for (const Complex& a : poles) {
    const Complex u = 1.0 / (s - a);
    if (!isPair(a)) {
      row[j++] = u;
      continue;
    }
    const Complex v = 1.0 / (s - std::conj(a));
    row[j++] = u + v;
    row[j++] = Complex(0.0, 1.0) * (u - v);
  }
}

// Least squares min ‖M x − b‖ with the columns scaled to unit norm first (the basis columns of
// poles far apart differ by orders of magnitude).
VectorXd leastSquares(MatrixXd& m, const VectorXd& b) {
  VectorXd scale(m.cols());
  for (Index j = 0; j < m.cols(); ++j) {
    const double norm = m.col(j).norm();
    scale[j] = norm > 0.0 ? 1.0 / norm : 1.0;
    m.col(j) *= scale[j];
  }
  VectorXd x = m.colPivHouseholderQr().solve(b);
  return x.cwiseProduct(scale);
}

// Starting poles: pairs −β/100 ± jβ with β log-spaced over the data, and one real pole at the
// data's geometric mean frequency for an odd order.
std::vector<Complex> startingPoles(double lowest, double highest, int order) {
  std::vector<Complex> poles;
  const int pairs = order / 2;
  for (int k = 0; k < pairs; ++k) {
    const double t = pairs == 1 ? 0.5 : static_cast<double>(k) / (pairs - 1);
    const double beta = std::exp(std::log(lowest) + t * (std::log(highest) - std::log(lowest)));
    poles.emplace_back(-beta / 100.0, beta);
  }
  if (order % 2 == 1) poles.emplace_back(-std::sqrt(lowest * highest), 0.0);
  return poles;
}

// The zeros of σ(s) = Σ c̃_k/(s − a_k) + d̃: eig(A − b c̃ᵀ/d̃) with A, b the real block form of the
// poles (a pair α ± jβ: A = [α β; −β α], b = [2; 0]); unstable ones flipped, each pair kept once.
std::vector<Complex> sigmaZeros(const std::vector<Complex>& poles, const VectorXd& cTilde, double dTilde) {
  const Index n = cTilde.size();
  MatrixXd a = MatrixXd::Zero(n, n);
  VectorXd b = VectorXd::Zero(n);
  Index j = 0;
  for (const Complex& p : poles) {
    if (!isPair(p)) {
      a(j, j) = p.real();
      b[j++] = 1.0;
      continue;
    }
    a(j, j) = p.real();
    a(j, j + 1) = p.imag();
    a(j + 1, j) = -p.imag();
    a(j + 1, j + 1) = p.real();
    b[j] = 2.0;
    j += 2;
  }
  const MatrixXd h = a - b * cTilde.transpose() / dTilde;
  const Eigen::EigenSolver<MatrixXd> eig(h, false);
  std::vector<Complex> zeros;
  for (Index i = 0; i < n; ++i) {
    Complex z = eig.eigenvalues()[i];
    if (z.imag() < 0.0) continue;
    if (z.real() > 0.0) z = Complex(-z.real(), z.imag());
    zeros.push_back(z);
  }
  std::sort(zeros.begin(), zeros.end(), [](Complex x, Complex y) { return std::abs(x) < std::abs(y); });
  return zeros;
}

// The largest relative move between two pole sets of the same order (∞ if they differ in shape).
double poleChange(const std::vector<Complex>& before, const std::vector<Complex>& after) {
  if (before.size() != after.size()) return std::numeric_limits<double>::infinity();
  double change = 0.0;
  for (std::size_t k = 0; k < before.size(); ++k)
    change = std::max(change, std::abs(after[k] - before[k]) / std::max(std::abs(after[k]), 1e-300));
  return change;
}

// One relaxed pole step; the new poles.
std::vector<Complex> poleStep(std::span<const double> omega, std::span<const Complex> f, std::span<const double> w,
                              const std::vector<Complex>& poles, Index nb, bool fitDirect) {
  const Index n = static_cast<Index>(omega.size());
  const Index numerator = nb + (fitDirect ? 1 : 0);
  const Index cols = numerator + nb + 1;
  std::vector<Complex> phi(static_cast<std::size_t>(nb));
  MatrixXd m = MatrixXd::Zero(2 * n + 1, cols);
  VectorXd rhs = VectorXd::Zero(2 * n + 1);
  VectorXd sumPhi = VectorXd::Zero(nb);
  double dataNorm = 0.0;
  for (Index i = 0; i < n; ++i) {
    const std::size_t ui = static_cast<std::size_t>(i);
    basisRow(Complex(0.0, omega[ui]), poles, phi.data());
    const double wi = w[ui];
    const Complex fi = f[ui];
    dataNorm += std::norm(wi * fi);
    for (Index j = 0; j < nb; ++j) {
      const Complex a = wi * phi[static_cast<std::size_t>(j)];
      const Complex b = -wi * fi * phi[static_cast<std::size_t>(j)];
      m(2 * i, j) = a.real();
      m(2 * i + 1, j) = a.imag();
      m(2 * i, numerator + j) = b.real();
      m(2 * i + 1, numerator + j) = b.imag();
      sumPhi[j] += phi[static_cast<std::size_t>(j)].real();
    }
    if (fitDirect) m(2 * i, nb) = wi;
    m(2 * i, cols - 1) = -wi * fi.real();
    m(2 * i + 1, cols - 1) = -wi * fi.imag();
  }
  // The relaxation: Re Σ_i σ(jω_i) = N, scaled like the data rows (Gustavsen 2006).
  const double scale = std::sqrt(dataNorm) / static_cast<double>(n);
  m.row(2 * n).segment(numerator, nb) = scale * sumPhi.transpose();
  m(2 * n, cols - 1) = scale * static_cast<double>(n);
  rhs[2 * n] = scale * static_cast<double>(n);
  MatrixXd relaxed = m;
  VectorXd x = leastSquares(relaxed, rhs);
  double dTilde = x[cols - 1];
  VectorXd cTilde = x.segment(numerator, nb);
  if (!(std::abs(dTilde) >= 1e-8) || !std::isfinite(dTilde)) {
    // d̃ fixed to 1 (the original, non-relaxed step): its column moves to the right-hand side.
    MatrixXd fixed = m.topLeftCorner(2 * n, cols - 1);
    const VectorXd b = -m.col(cols - 1).head(2 * n);
    x = leastSquares(fixed, b);
    dTilde = 1.0;
    cTilde = x.segment(numerator, nb);
  }
  return sigmaZeros(poles, cTilde, dTilde);
}

// The residues (and d) for fixed poles.
PoleResidueModel residueStep(std::span<const double> omega, std::span<const Complex> f, std::span<const double> w,
                             const std::vector<Complex>& poles, Index nb, bool fitDirect) {
  const Index n = static_cast<Index>(omega.size());
  const Index cols = nb + (fitDirect ? 1 : 0);
  std::vector<Complex> phi(static_cast<std::size_t>(nb));
  MatrixXd m = MatrixXd::Zero(2 * n, cols);
  VectorXd rhs(2 * n);
  for (Index i = 0; i < n; ++i) {
    const std::size_t ui = static_cast<std::size_t>(i);
    basisRow(Complex(0.0, omega[ui]), poles, phi.data());
    const double wi = w[ui];
    for (Index j = 0; j < nb; ++j) {
      m(2 * i, j) = wi * phi[static_cast<std::size_t>(j)].real();
      m(2 * i + 1, j) = wi * phi[static_cast<std::size_t>(j)].imag();
    }
    if (fitDirect) m(2 * i, nb) = wi;
    rhs[2 * i] = wi * f[ui].real();
    rhs[2 * i + 1] = wi * f[ui].imag();
  }
  const VectorXd x = leastSquares(m, rhs);
  PoleResidueModel model;
  model.poles = poles;
  Index j = 0;
  for (const Complex& p : poles) {
    if (isPair(p)) {
      model.residues.emplace_back(x[j], x[j + 1]);
      j += 2;
    } else {
      model.residues.emplace_back(x[j++], 0.0);
    }
  }
  if (fitDirect) model.direct = x[nb];
  return model;
}

PoleResidueModel vectorFitTo(std::span<const double> omega, std::span<const Complex> values,
                             std::span<const double> weights, int order, const VectorFitOptions& options,
                             double tolerance);

std::string bandText(double lowHz, double highHz) { return formatPlain(lowHz) + "–" + formatPlain(highHz) + " Hz"; }

// How far errors are from a target, as a multiple of it (≤ 1 meets it).
double targetRatio(const FrfFitErrors& e, double targetDb) {
  return std::max(e.magnitudeDb / targetDb, e.phaseDeg / phaseTargetDeg(targetDb));
}

}  // namespace

PoleResidueModel vectorFit(std::span<const double> omega, std::span<const Complex> values,
                           std::span<const double> weights, int order, const VectorFitOptions& options) {
  return vectorFitTo(omega, values, weights, order, options, kConverged);
}

namespace {

PoleResidueModel vectorFitTo(std::span<const double> omega, std::span<const Complex> values,
                             std::span<const double> weights, int order, const VectorFitOptions& options,
                             double tolerance) {
  if (values.size() != omega.size() || weights.size() != omega.size())
    throw InputError("vector fit: omega, values and weights must have the same length");
  if (order < 1) throw InputError("vector fit: the order must be >= 1, got " + std::to_string(order));
  const std::size_t unknowns = 2 * static_cast<std::size_t>(order) + 2;
  if (2 * omega.size() < unknowns)
    throw InputError("vector fit: " + std::to_string(omega.size()) + " points are too few for order " +
                     std::to_string(order));
  for (std::size_t i = 0; i < omega.size(); ++i) {
    if (!(std::isfinite(omega[i]) && omega[i] > 0.0) || !std::isfinite(values[i].real()) ||
        !std::isfinite(values[i].imag()) || !(std::isfinite(weights[i]) && weights[i] > 0.0))
      throw InputError("vector fit: point " + std::to_string(i) + " is not finite (omega > 0, weight > 0)");
  }
  const auto [lo, hi] = std::minmax_element(omega.begin(), omega.end());
  std::vector<Complex> poles = startingPoles(*lo, *hi, order);
  if (!options.startingPoles.empty()) {
    PoleResidueModel given;
    given.poles = options.startingPoles;
    if (given.order() != order) throw InputError("vector fit: the starting poles are not of order " + std::to_string(order));
    poles = options.startingPoles;
  }
  const Index nb = order;
  for (int it = 0; it < options.iterations; ++it) {
    std::vector<Complex> next = poleStep(omega, values, weights, poles, nb, options.fitDirect);
    const double change = poleChange(poles, next);
    poles = std::move(next);
    if (change < tolerance) break;
  }
  return residueStep(omega, values, weights, poles, nb, options.fitDirect);
}

}  // namespace

double phaseTargetDeg(double targetDb) { return radToDeg(targetDb * std::log(10.0) / 20.0); }

FrfFitErrors fitErrors(const PoleResidueModel& model, double delay, const MeasuredFrf& frf, double lowHz,
                       double highHz) {
  FrfFitErrors e;
  for (std::size_t i = 0; i < frf.omega.size(); ++i) {
    const double hz = radPerSecToHz(frf.omega[i]);
    if (hz < lowHz || hz > highHz) continue;
    const Complex q = model.at(frf.omega[i]) * delayFactor(frf.omega[i], delay) / frf.response[i];
    const double db = std::abs(toDb(std::abs(q)));
    const double deg = std::abs(radToDeg(std::arg(q)));
    ++e.points;
    if (!(db <= e.magnitudeDb)) {
      e.magnitudeDb = db;
      e.magnitudeHz = hz;
    }
    if (!(deg <= e.phaseDeg)) {
      e.phaseDeg = deg;
      e.phaseHz = hz;
    }
  }
  return e;
}

FullOrderFit fitFullOrderModel(const MeasuredFrf& frf, double delay, double bandLowHz, double bandHighHz,
                               const FullOrderFitOptions& options) {
  validate(frf);
  if (!(std::isfinite(options.targetDb) && options.targetDb > 0.0))
    throw InputError("plant.model_error_db must be a finite number > 0, got " + formatNumber(options.targetDb));
  if (options.maxOrder < 1 || options.maxOrder > kMaxModelOrder)
    throw InputError("the highest model order must be 1 to " + std::to_string(kMaxModelOrder) + ", got " +
                     std::to_string(options.maxOrder));
  if (options.order && (*options.order < 1 || *options.order > kMaxModelOrder))
    throw InputError("plant.model_order must be \"auto\" or an integer from 1 to " + std::to_string(kMaxModelOrder) +
                     ", got " + std::to_string(*options.order));
  if (!(std::isfinite(delay) && delay >= 0.0))
    throw InputError("the delay kept outside the model must be finite and >= 0 s, got " + formatNumber(delay));
  if (!(std::isfinite(bandLowHz) && std::isfinite(bandHighHz) && bandLowHz > 0.0 && bandLowHz < bandHighHz))
    throw InputError("the fit band must satisfy 0 < low < high, got " + formatNumber(bandLowHz) + " to " +
                     formatNumber(bandHighHz) + " Hz");
  if (!(options.weightFloor > 0.0 && options.weightFloor <= 1.0))
    throw InputError("the fit weight floor must be in (0, 1], got " + formatNumber(options.weightFloor));

  // The weights √(W Δ)/|P|, and the data with a delay τ taken out.
  const std::size_t n = frf.omega.size();
  std::vector<double> weights(n);
  const double lo = hzToRadPerSec(bandLowHz), hi = hzToRadPerSec(bandHighHz);
  for (std::size_t i = 0; i < n; ++i) {
    const double left = std::log(frf.omega[i == 0 ? 0 : i - 1]), right = std::log(frf.omega[i + 1 == n ? i : i + 1]);
    const double width = 0.5 * (right - left);
    weights[i] = std::sqrt(fitWeight(frf.omega[i], lo, hi, options.weightFloor) * width) / std::abs(frf.response[i]);
  }
  std::vector<Complex> values(n);
  const auto removeDelay = [&](double tau) {
    for (std::size_t i = 0; i < n; ++i) values[i] = frf.response[i] / delayFactor(frf.omega[i], tau);
  };
  // The delay search's data: every k-th point (the first and last kept), weights scaled by √k.
  const std::size_t stride = std::max<std::size_t>(1, (n + kSearchPoints - 1) / kSearchPoints);
  std::vector<std::size_t> subset;
  for (std::size_t i = 0; i < n; i += stride) subset.push_back(i);
  if (subset.back() != n - 1) subset.push_back(n - 1);
  std::vector<double> subOmega(subset.size()), subWeights(subset.size());
  std::vector<Complex> subValues(subset.size());
  for (std::size_t k = 0; k < subset.size(); ++k) {
    subOmega[k] = frf.omega[subset[k]];
    subWeights[k] = weights[subset[k]] * std::sqrt(static_cast<double>(stride));
  }
  // The weighted residual over the subset of a fit of `order` at τ, warm-started from `poles`.
  const auto residual = [&](int order, double tau, const std::vector<Complex>& poles) {
    for (std::size_t k = 0; k < subset.size(); ++k)
      subValues[k] = frf.response[subset[k]] / delayFactor(subOmega[k], tau);
    VectorFitOptions o = options.fit;
    o.startingPoles = poles;
    const PoleResidueModel m = vectorFitTo(subOmega, subValues, subWeights, order, o, kSearchConverged);
    double sum = 0.0;
    for (std::size_t k = 0; k < subset.size(); ++k) sum += std::norm(subWeights[k] * (m.at(subOmega[k]) - subValues[k]));
    return sum;
  };
  removeDelay(delay);

  double tau = delay;
  const auto fitOrder = [&](int order) {
    FullOrderFit fit;
    fit.model = vectorFit(frf.omega, values, weights, order, options.fit);
    fit.delay = tau;
    fit.targetDb = options.targetDb;
    fit.bandLowHz = bandLowHz;
    fit.bandHighHz = bandHighHz;
    fit.band = fitErrors(fit.model, tau, frf, bandLowHz, bandHighHz);
    fit.all = fitErrors(fit.model, tau, frf, 0.0, std::numeric_limits<double>::infinity());
    if (fit.band.points == 0)
      throw DesignError("the measured FRF holds no point in the crossover band " + bandText(bandLowHz, bandHighHz) +
                        ", so no model can be fitted to it there");
    return fit;
  };
  // The user's order, or the lowest even one meeting the target (else the best, not met).
  const auto choose = [&]() -> std::pair<FullOrderFit, bool> {
    if (options.order) return {fitOrder(*options.order), true};
    std::optional<FullOrderFit> best;
    for (int order = 2; order <= options.maxOrder; order += 2) {
      if (2 * n < 2 * static_cast<std::size_t>(order) + 2) break;
      FullOrderFit fit = fitOrder(order);
      fit.orderChosen = true;
      if (targetRatio(fit.band, options.targetDb) <= 1.0) return {fit, true};
      if (!best || targetRatio(fit.band, options.targetDb) < targetRatio(best->band, options.targetDb)) best = fit;
    }
    if (!best) throw DesignError("the measured FRF has too few points for a model of order 2");
    return {*best, false};
  };
  auto [chosen, met] = choose();
  if (options.refineDelay) {
    // τ by the fit itself, at the order chosen at the estimate: a grid, then golden sections.
    const int order = chosen.order();
    const std::vector<Complex> poles = chosen.model.poles;
    double a = std::max(0.0, 0.75 * delay - 5e-6), b = 1.25 * delay + 5e-6;
    constexpr int kGrid = 9;
    double bestTau = delay, bestJ = residual(order, delay, poles);
    for (int k = 0; k < kGrid; ++k) {
      const double t = a + (b - a) * k / (kGrid - 1);
      const double j = residual(order, t, poles);
      if (j < bestJ) {
        bestJ = j;
        bestTau = t;
      }
    }
    const double step = (b - a) / (kGrid - 1);
    a = std::max(0.0, bestTau - step);
    b = bestTau + step;
    const double ratio = 0.5 * (std::sqrt(5.0) - 1.0), tolerance = 1e-3 * step;
    double x1 = b - ratio * (b - a), x2 = a + ratio * (b - a);
    double j1 = residual(order, x1, poles), j2 = residual(order, x2, poles);
    while (b - a > tolerance) {
      if (j1 < j2) {
        b = x2;
        x2 = x1;
        j2 = j1;
        x1 = b - ratio * (b - a);
        j1 = residual(order, x1, poles);
      } else {
        a = x1;
        x1 = x2;
        j1 = j2;
        x2 = a + ratio * (b - a);
        j2 = residual(order, x2, poles);
      }
    }
    const double refined = j1 < j2 ? x1 : x2;
    tau = std::min(j1, j2) < bestJ ? refined : bestTau;
    removeDelay(tau);
    std::tie(chosen, met) = choose();
  }
  if (met) return chosen;
  const std::optional<FullOrderFit> best = chosen;
  const FrfFitErrors& e = best->band;
  const bool magnitudeWorse = e.magnitudeDb / options.targetDb >= e.phaseDeg / phaseTargetDeg(options.targetDb);
  throw DesignError("no model order up to " + std::to_string(options.maxOrder) + " fits the measured FRF within " +
                    formatPlain(options.targetDb, 3) + " dB and " + formatPlain(phaseTargetDeg(options.targetDb), 3) +
                    "° over the crossover band " + bandText(bandLowHz, bandHighHz) +
                    " (plant.model_error_db): the best, order " + std::to_string(best->order()) + ", is off by " +
                    (magnitudeWorse ? formatPlain(e.magnitudeDb, 3) + " dB at " + formatPlain(e.magnitudeHz) + " Hz"
                                    : formatPlain(e.phaseDeg, 3) + "° at " + formatPlain(e.phaseHz) + " Hz") +
                    "; the time domain does not run on it");
}

}  // namespace resetlab
