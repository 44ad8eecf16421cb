// SPDX-License-Identifier: GPL-3.0-or-later
#include "resetlab/lti/loop_metrics.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "resetlab/base/errors.hpp"
#include "resetlab/base/scalar_search.hpp"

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

double wrapDeg(double deg) {
  double w = std::fmod(deg + 180.0, 360.0);
  if (w <= 0.0) w += 360.0;
  return w - 180.0;  // (−180, 180]
}

// Neighbours on the analysis grid differ by at most 15° in phase and 1 dB in gain, unless
// kMaxHalvings halvings of their interval were not enough. Tested without transcendental
// functions: with p = b·conj(a), |∠(b/a)| ≤ 15° iff Re p > 0 and |Im p| ≤ tan 15° · Re p, and
// |b|/|a| is within 1 dB iff |b|² ≤ 10^0.1 |a|² and |a|² ≤ 10^0.1 |b|².
constexpr double kTanMaxPhaseStep = 0.26794919243112270;  // tan 15°
constexpr double kMaxPowerRatio = 1.2589254117941673;      // 10^(2·1 dB/20)
constexpr int kMaxHalvings = 8;

bool finite(Complex z) { return std::isfinite(z.real()) && std::isfinite(z.imag()); }

bool tooCoarse(Complex a, Complex b) {
  const double na = std::norm(a), nb = std::norm(b);
  if (na == 0.0 || nb == 0.0) return false;
  const Complex p = b * std::conj(a);
  const bool phaseClose = p.real() > 0.0 && std::abs(p.imag()) <= kTanMaxPhaseStep * p.real();
  return !phaseClose || nb > kMaxPowerRatio * na || na > kMaxPowerRatio * nb;
}

// Appends the points strictly inside (wa, wb), halving in log ω while the ends are too far apart.
void subdivide(const FrequencyFunction& loop, double wa, Complex la, double wb, Complex lb, int depth,
               std::vector<double>& w, std::vector<Complex>& l) {
  if (depth >= kMaxHalvings || !finite(la) || !finite(lb) || !tooCoarse(la, lb)) return;
  const double wm = std::sqrt(wa * wb);
  const Complex lm = loop(wm);
  subdivide(loop, wa, la, wm, lm, depth + 1, w, l);
  w.push_back(wm);
  l.push_back(lm);
  subdivide(loop, wm, lm, wb, lb, depth + 1, w, l);
}

}  // namespace

AnalysisGrid analysisGrid(const FrequencyFunction& loop, const MetricProbes& probes) {
  const std::vector<double> base = logspace(probes.gridStart, probes.gridStop, probes.gridPoints);
  AnalysisGrid g;
  g.omega.reserve(base.size() + base.size() / 4);
  g.response.reserve(g.omega.capacity());
  Complex previous = loop(base[0]);
  g.omega.push_back(base[0]);
  g.response.push_back(previous);
  for (std::size_t i = 1; i < base.size(); ++i) {
    const Complex next = loop(base[i]);
    subdivide(loop, base[i - 1], previous, base[i], next, 0, g.omega, g.response);
    g.omega.push_back(base[i]);
    g.response.push_back(next);
    previous = next;
  }
  return g;
}

LoopMetrics loopMetrics(const FrequencyFunction& loop, const FrequencyFunction& controller, const MetricProbes& probes) {
  const AnalysisGrid grid = analysisGrid(loop, probes);
  const std::vector<double>& w = grid.omega;
  const std::vector<Complex>& l = grid.response;
  for (const Complex& z : l) {
    if (!finite(z)) throw DesignError("the loop response is not finite on the analysis grid");
  }
  const std::vector<double> phase = unwrappedPhase(l);
  // Continuous phase near grid point i: the grid phase plus the principal difference.
  auto phaseNear = [&](std::size_t i, double omega) { return phase[i] + std::arg(loop(omega) / l[i]); };

  LoopMetrics m;
  const auto logMag = [&](double omega) { return std::log(std::abs(loop(omega))); };
  for (std::size_t i = 0; i + 1 < w.size(); ++i) {
    if (std::norm(l[i]) >= 1.0 && std::norm(l[i + 1]) < 1.0) {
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
  // |T| ≥ 1/√2 iff 2|L|² ≥ |1 + L|².
  const auto aboveHalfPower = [](Complex z) { return 2.0 * std::norm(z) >= std::norm(1.0 + z); };
  for (std::size_t i = 0; i + 1 < w.size(); ++i) {
    if (aboveHalfPower(l[i]) && !aboveHalfPower(l[i + 1])) {
      m.bandwidth = bisectLog(tMagMinusHalf, w[i], w[i + 1]);
      break;
    }
  }

  const auto sMag = [&](double omega) { return std::abs(1.0 / (1.0 + loop(omega))); };
  // The largest |S| on the grid is where |1 + L| is smallest.
  std::size_t peak = 0;
  double smallest = std::norm(1.0 + l[0]);
  for (std::size_t i = 1; i < w.size(); ++i) {
    const double d = std::norm(1.0 + l[i]);
    if (d < smallest) {
      smallest = d;
      peak = i;
    }
  }
  double wPeak = w[peak];
  if (peak > 0 && peak + 1 < w.size()) wPeak = maximiseLog(sMag, w[peak - 1], w[peak + 1]);
  m.peakSensitivityFrequency = wPeak;
  m.peakSensitivityDb = toDb(std::max(sMag(wPeak), std::abs(1.0 / (1.0 + l[peak]))));

  m.lowFrequencyGainDb = toDb(std::abs(controller(probes.lowFrequency)));
  m.highFrequencyGainDb = toDb(std::abs(controller(probes.highFrequency)));
  return m;
}

}  // namespace resetlab
