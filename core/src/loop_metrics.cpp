// SPDX-License-Identifier: GPL-3.0-or-later
#include "resetlab/loop_metrics.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "resetlab/errors.hpp"

namespace resetlab {

std::vector<double> logspace(double start, double stop, int count) {
  if (!(start > 0.0) || !(stop > start) || count < 2)
    throw InputError("logspace needs 0 < start < stop and at least 2 points");
  std::vector<double> out(static_cast<std::size_t>(count));
  const double l0 = std::log(start), step = (std::log(stop) - l0) / (count - 1);
  for (int i = 0; i < count; ++i) out[static_cast<std::size_t>(i)] = std::exp(l0 + step * i);
  out.back() = stop;
  return out;
}

std::vector<double> unwrappedPhase(std::span<const Complex> response) {
  // A zero or non-finite value has no phase (NaN); unwrapping continues from the last value that had one.
  std::vector<double> phase(response.size(), std::numeric_limits<double>::quiet_NaN());
  std::size_t last = response.size();
  for (std::size_t i = 0; i < response.size(); ++i) {
    const Complex z = response[i];
    if (!(std::isfinite(z.real()) && std::isfinite(z.imag())) || z == Complex(0.0)) continue;
    phase[i] = last == response.size() ? std::arg(z) : phase[last] + std::arg(z / response[last]);
    last = i;
  }
  return phase;
}

namespace {

// Bisection on log ω for a sign change of f between a and b (f(a) and f(b) of opposite sign).
template <typename F>
double bisectLog(F f, double a, double b) {
  double fa = f(a);
  for (int i = 0; i < 80; ++i) {
    const double m = std::sqrt(a * b);
    const double fm = f(m);
    if ((fm > 0.0) == (fa > 0.0)) {
      a = m;
      fa = fm;
    } else {
      b = m;
    }
    if (b / a - 1.0 < 1e-13) break;
  }
  return std::sqrt(a * b);
}

// Golden-section search for the maximum of f on [a, b] in log ω.
template <typename F>
double maximiseLog(F f, double a, double b) {
  const double g = 0.5 * (std::sqrt(5.0) - 1.0);
  double la = std::log(a), lb = std::log(b);
  double l1 = lb - g * (lb - la), l2 = la + g * (lb - la);
  double f1 = f(std::exp(l1)), f2 = f(std::exp(l2));
  for (int i = 0; i < 100 && lb - la > 1e-12; ++i) {
    if (f1 < f2) {
      la = l1;
      l1 = l2;
      f1 = f2;
      l2 = la + g * (lb - la);
      f2 = f(std::exp(l2));
    } else {
      lb = l2;
      l2 = l1;
      f2 = f1;
      l1 = lb - g * (lb - la);
      f1 = f(std::exp(l1));
    }
  }
  return std::exp(0.5 * (la + lb));
}

double wrapDeg(double deg) {
  double w = std::fmod(deg + 180.0, 360.0);
  if (w <= 0.0) w += 360.0;
  return w - 180.0;  // (−180, 180]
}

}  // namespace

LoopMetrics loopMetrics(const FrequencyFunction& loop, const FrequencyFunction& controller, const MetricProbes& probes) {
  const std::vector<double> w = logspace(probes.gridStart, probes.gridStop, probes.gridPoints);
  std::vector<Complex> l(w.size());
  for (std::size_t i = 0; i < w.size(); ++i) l[i] = loop(w[i]);
  for (const Complex& z : l) {
    if (!std::isfinite(z.real()) || !std::isfinite(z.imag()))
      throw DesignError("the loop response is not finite on the analysis grid");
  }
  const std::vector<double> phase = unwrappedPhase(l);
  // Continuous phase near grid point i: the grid phase plus the principal difference.
  auto phaseNear = [&](std::size_t i, double omega) { return phase[i] + std::arg(loop(omega) / l[i]); };

  LoopMetrics m;
  const auto logMag = [&](double omega) { return std::log(std::abs(loop(omega))); };
  for (std::size_t i = 0; i + 1 < w.size(); ++i) {
    if (std::abs(l[i]) >= 1.0 && std::abs(l[i + 1]) < 1.0) {
      const double wc = bisectLog(logMag, w[i], w[i + 1]);
      m.crossover = wc;
      m.phaseMarginDeg = wrapDeg(180.0 + radToDeg(phaseNear(i, wc)));
      break;
    }
  }

  // Gain margin: every crossing of −180° + k·360°; keep the one closest to instability.
  for (std::size_t i = 0; i + 1 < w.size(); ++i) {
    const double k0 = std::floor((phase[i] + kPi) / (2 * kPi));
    const double k1 = std::floor((phase[i + 1] + kPi) / (2 * kPi));
    if (k0 == k1) continue;
    const double level = -kPi + 2 * kPi * std::max(k0, k1);
    const double wp = bisectLog([&](double omega) { return phaseNear(i, omega) - level; }, w[i], w[i + 1]);
    const double gm = -toDb(std::abs(loop(wp)));
    if (!m.gainMarginDb || std::abs(gm) < std::abs(*m.gainMarginDb)) {
      m.gainMarginDb = gm;
      m.phaseCrossover = wp;
    }
  }

  const double halfPower = 1.0 / std::sqrt(2.0);
  const auto tMagMinusHalf = [&](double omega) {
    const Complex z = loop(omega);
    return std::abs(z / (1.0 + z)) - halfPower;
  };
  for (std::size_t i = 0; i + 1 < w.size(); ++i) {
    const double t0 = std::abs(l[i] / (1.0 + l[i])), t1 = std::abs(l[i + 1] / (1.0 + l[i + 1]));
    if (t0 >= halfPower && t1 < halfPower) {
      m.bandwidth = bisectLog(tMagMinusHalf, w[i], w[i + 1]);
      break;
    }
  }

  const auto sMag = [&](double omega) { return std::abs(1.0 / (1.0 + loop(omega))); };
  std::size_t peak = 0;
  for (std::size_t i = 1; i < w.size(); ++i)
    if (std::abs(1.0 / (1.0 + l[i])) > std::abs(1.0 / (1.0 + l[peak]))) peak = i;
  double wPeak = w[peak];
  if (peak > 0 && peak + 1 < w.size()) wPeak = maximiseLog(sMag, w[peak - 1], w[peak + 1]);
  m.peakSensitivityFrequency = wPeak;
  m.peakSensitivityDb = toDb(std::max(sMag(wPeak), std::abs(1.0 / (1.0 + l[peak]))));

  m.lowFrequencyGainDb = toDb(std::abs(controller(probes.lowFrequency)));
  m.highFrequencyGainDb = toDb(std::abs(controller(probes.highFrequency)));
  return m;
}

}  // namespace resetlab
