// SPDX-License-Identifier: GPL-3.0-or-later
#include "resetlab/harmonics/closed_loop_harmonics.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <optional>
#include <string>
#include <utility>

#include "resetlab/base/errors.hpp"
#include "resetlab/base/format.hpp"
#include "resetlab/lti/state_space.hpp"

namespace resetlab {

namespace {

// Samples per period, per odd order of the sum: the highest harmonic N gets about 16 samples per
// cycle, enough to separate its crossings and to bracket every maximum for the refinement.
int samplesPerPeriod(int maxOrder) { return 16 * (maxOrder + 1); }

void validate(const LureLoop& loop, std::span<const double> omega, int maxOrder) {
  if (maxOrder < 1 || maxOrder % 2 == 0)
    throw InputError("closedLoopHarmonics: maxOrder must be odd and >= 1 (the odd harmonics 1, 3, ..., N), got " +
                     std::to_string(maxOrder));
  for (std::size_t i = 0; i < omega.size(); ++i) {
    if (!std::isfinite(omega[i]) || !(omega[i] > 0.0))
      throw InputError("closedLoopHarmonics: omega[" + std::to_string(i) + "] must be finite and > 0 rad/s, got " +
                       formatNumber(omega[i]));
  }
  const std::pair<const FrequencyFunction*, const char*> blocks[] = {{&loop.pre, "pre (C_pre)"},
                                                                     {&loop.parallel, "parallel (C_par)"},
                                                                     {&loop.post, "post (C_pos)"},
                                                                     {&loop.plant, "plant (P)"}};
  for (const auto& [block, name] : blocks)
    if (!*block) throw InputError(std::string("closedLoopHarmonics: LureLoop.") + name + " is empty");
  const ResetElement& r = loop.reset;
  resetElement(r.A_R, r.B_R, r.C_R, r.D_R, r.aRho);  // throws on inconsistent or non-finite matrices
  if (r.D_R(0, 0) != 0.0)
    throw InputError("closedLoopHarmonics: LureLoop.reset must be strictly proper (D_R = 0), got D_R = " +
                     formatNumber(r.D_R(0, 0)) + "; move the feed-through into LureLoop.parallel (lureForm does)");
}

// R_bl(jω): the base linear reset element; closed form for one state.
class BaseLinear {
 public:
  explicit BaseLinear(const ResetElement& r) {
    if (r.order() == 1) {
      scalar_ = {r.A_R(0, 0), r.B_R(0, 0) * r.C_R(0, 0)};
    } else {
      general_ = r.baseLinear();
    }
  }
  Complex at(double omega) const {
    if (general_) return general_->at(omega);
    return scalar_.second / Complex(-scalar_.first, omega);
  }

 private:
  std::pair<double, double> scalar_{0.0, 0.0};  // (a, c·b): cb/(jω − a)
  std::optional<StateSpace> general_;
};

// The linear maps of the Lur'e loop at one frequency.
struct LinearMaps {
  Complex uz, wz, uy, wy;
};

LinearMaps linearMaps(const LureLoop& loop, double omega) {
  const Complex pre = loop.pre(omega), pos = loop.post(omega), p = loop.plant(omega);
  const Complex wz = 1.0 / (1.0 + p * pos * loop.parallel(omega) * pre);
  const Complex uz = -p * pos * wz;
  return {uz, wz, pre * uz, pre * wz};
}

// The sums x(θ) = Σ_m Im(c_m e^{j(2m+1)θ}) = Σ_n |c_n| sin(nθ + ∠c_n) over odd n share one table
// of sin and cos of nθ_k. Odd harmonics only, so x(θ + π) = −x(θ): the half period [0, π) holds
// every value of |x| and half of the crossings.
class OddHarmonicSampler {
 public:
  OddHarmonicSampler(int harmonics, int halfSamples)
      : harmonics_(harmonics),
        half_(halfSamples),
        step_(kPi / halfSamples),
        sin_(static_cast<std::size_t>(harmonics * halfSamples)),
        cos_(sin_.size()),
        samples_(static_cast<std::size_t>(halfSamples)) {
    // e^{j(n+2)θ} = e^{jnθ}·e^{j2θ}: one sincos per sample, products for the harmonics.
    for (int k = 0; k < half_; ++k) {
      const Complex z = std::polar(1.0, step_ * k);
      const Complex z2 = z * z;
      Complex p = z;
      for (int m = 0; m < harmonics_; ++m) {
        sin_[index(m, k)] = p.imag();
        cos_[index(m, k)] = p.real();
        p *= z2;
      }
    }
  }

  // max over the period of |x(θ)|.
  double peak(std::span<const Complex> c) {
    sample(c);
    double best = 0.0;
    for (double v : samples_) best = std::max(best, std::abs(v));
    // |x''| ≤ M₂ = Σ n²|c_n|, so within step/2 of a sample |x| exceeds it by at most M₂ step²/8:
    // every local maximum of the samples that close to the best may hold the true peak.
    double m2 = 0.0;
    for (int m = 0; m < harmonics_; ++m) m2 += square(2 * m + 1) * std::abs(c[static_cast<std::size_t>(m)]);
    const double threshold = best - m2 * step_ * step_ / 8.0;
    double peakValue = best;
    for (int k = 0; k < half_; ++k) {
      const double here = std::abs(samples_[static_cast<std::size_t>(k)]);
      const double before = std::abs(samples_[static_cast<std::size_t>((k + half_ - 1) % half_)]);
      const double after = std::abs(samples_[static_cast<std::size_t>((k + 1) % half_)]);
      if (here < threshold || here < before || here < after) continue;
      peakValue = std::max(peakValue, refine(c, step_ * k));
    }
    return peakValue;
  }

  // Sign changes of x(θ) over one period, wrap-around included; exact zeros are skipped.
  int crossings(std::span<const Complex> c) {
    sample(c);
    int first = 0, last = 0, changes = 0;
    for (double v : samples_) {
      const int sign = (v > 0.0) - (v < 0.0);
      if (sign == 0) continue;
      if (first == 0) first = sign;
      if (last != 0 && sign != last) ++changes;
      last = sign;
    }
    if (first == 0) return 0;
    // The second half is the first with the sign flipped: it repeats these changes, and the joins
    // (last → −first, −last → first) each change sign when last = first.
    return 2 * (changes + (last == first ? 1 : 0));
  }

 private:
  static double square(int n) { return static_cast<double>(n) * n; }
  std::size_t index(int m, int k) const { return static_cast<std::size_t>(m * half_ + k); }

  void sample(std::span<const Complex> c) {
    std::fill(samples_.begin(), samples_.end(), 0.0);
    for (int m = 0; m < harmonics_; ++m) {
      const double re = c[static_cast<std::size_t>(m)].real(), im = c[static_cast<std::size_t>(m)].imag();
      const double* s = &sin_[index(m, 0)];
      const double* co = &cos_[index(m, 0)];
      for (int k = 0; k < half_; ++k) samples_[static_cast<std::size_t>(k)] += re * s[k] + im * co[k];
    }
  }

  // Newton's method on x'(θ) = 0 from a sample, kept within one step of it; never returns less
  // than the sample itself.
  double refine(std::span<const Complex> c, double theta0) const {
    double theta = theta0;
    for (int iteration = 0; iteration < 4; ++iteration) {
      const auto [x, dx, ddx] = derivatives(c, theta);
      if (!(x * ddx < 0.0)) break;  // not curving towards an extremum of |x|
      theta = std::clamp(theta - dx / ddx, theta0 - step_, theta0 + step_);
    }
    return std::max(std::abs(derivatives(c, theta)[0]), std::abs(derivatives(c, theta0)[0]));
  }

  // x, x', x'' at θ.
  std::array<double, 3> derivatives(std::span<const Complex> c, double theta) const {
    const Complex z = std::polar(1.0, theta);
    const Complex z2 = z * z;
    Complex p = z;
    double x = 0.0, dx = 0.0, ddx = 0.0;
    for (int m = 0; m < harmonics_; ++m) {
      const double n = 2.0 * m + 1.0;
      const Complex term = c[static_cast<std::size_t>(m)] * p;
      x += term.imag();
      dx += n * term.real();
      ddx -= n * n * term.imag();
      p *= z2;
    }
    return {x, dx, ddx};
  }

  int harmonics_;
  int half_;
  double step_;
  std::vector<double> sin_, cos_;  // [m·half + k]: sin, cos of (2m + 1)θ_k
  std::vector<double> samples_;
};

}  // namespace

LureLoop lureForm(const Controller& controller, const PlantResponse& plant) {
  if (!hasElement(controller))
    throw InputError("lureForm: the controller is linear (it has no reset element), so it has no higher harmonics");
  ResetElement r = elementBaseLinear(controller);
  if (!controller.higs) r = *controller.resetElement;
  const double feedThrough = r.D_R(0, 0);
  r.D_R.setZero();
  LureLoop loop;
  loop.reset = std::move(r);
  loop.higs = controller.higs;
  loop.post = [linear = controller.linearPart](double w) { return linear.at(w); };
  loop.plant = [plant](double w) { return plant.at(w); };
  if (isUnity(controller.pre)) {
    loop.pre = [](double) { return Complex(1.0); };
  } else {
    loop.pre = [pre = controller.pre](double w) { return pre.at(w); };
  }
  if (isZero(controller.parallel)) {
    loop.parallel = [feedThrough](double) { return Complex(feedThrough); };
  } else {
    loop.parallel = [parallel = controller.parallel, feedThrough](double w) { return parallel.at(w) + feedThrough; };
  }
  if (controller.shapingFilter) loop.shaping = [cs = *controller.shapingFilter](double w) { return cs.at(w); };
  return loop;
}

namespace {

// Where S^n(ω_i) is stored; empty for an even n (no stored value: the harmonic is 0).
std::optional<std::size_t> harmonicIndex(const ClosedLoopHarmonics& h, std::size_t i, int n) {
  if (i >= h.omega.size())
    throw InputError("ClosedLoopHarmonics: frequency index " + std::to_string(i) + " is out of range (" +
                     std::to_string(h.omega.size()) + " frequencies)");
  if (n < 1 || n > h.maxOrder)
    throw InputError("ClosedLoopHarmonics: order must be in [1, " + std::to_string(h.maxOrder) + "], got " +
                     std::to_string(n));
  if (n % 2 == 0) return std::nullopt;
  return i * static_cast<std::size_t>(h.harmonicCount()) + static_cast<std::size_t>(n / 2);
}

}  // namespace

Complex ClosedLoopHarmonics::sensitivity(std::size_t i, int n) const {
  const std::optional<std::size_t> k = harmonicIndex(*this, i, n);
  return k ? errorHarmonics[*k] : Complex(0.0);
}

Complex ClosedLoopHarmonics::resetInputSensitivity(std::size_t i, int n) const {
  const std::optional<std::size_t> k = harmonicIndex(*this, i, n);
  return k ? resetInputHarmonics[*k] : Complex(0.0);
}

ClosedLoopHarmonics closedLoopHarmonics(const LureLoop& loop, std::span<const double> omega, int maxOrder) {
  validate(loop, omega, maxOrder);
  ClosedLoopHarmonics out;
  out.omega.assign(omega.begin(), omega.end());
  out.maxOrder = maxOrder;
  const int harmonics = out.harmonicCount();
  const std::size_t count = static_cast<std::size_t>(harmonics);
  out.errorHarmonics.resize(omega.size() * count);
  out.resetInputHarmonics.resize(omega.size() * count);
  out.pseudoSensitivity.resize(omega.size());
  out.sigma2.resize(omega.size());
  out.predictedResetsPerPeriod.resize(omega.size());

  const BaseLinear baseLinear(loop.reset);
  OddHarmonicSampler sampler(harmonics, samplesPerPeriod(maxOrder) / 2);
  std::vector<Complex> trigger(count);
  for (std::size_t i = 0; i < omega.size(); ++i) {
    const double w = omega[i];
    const std::span<Complex> sz(&out.errorHarmonics[i * count], count);
    const std::span<Complex> sy(&out.resetInputHarmonics[i * count], count);

    const LinearMaps g1 = linearMaps(loop, w);
    const double phi = loop.shaping ? -std::arg(loop.shaping(w)) : 0.0;
    const auto harmonic = [&](int n) {
      if (loop.higs) return higsSidf(*loop.higs, w, n);
      return loop.shaping ? shapedSidf(loop.reset, w, n, phi) : sidf(loop.reset, w, n);
    };
    const Complex h1 = harmonic(1);
    const Complex s1wy = g1.wy / (1.0 - g1.uy * h1);
    sz[0] = g1.wz + g1.uz * h1 * s1wy;
    sy[0] = s1wy;

    // e^{j(n−1)∠S¹_wy}, advanced by e^{j2∠S¹_wy} from one odd order to the next.
    const double m1 = std::abs(s1wy);
    const Complex unit = m1 > 0.0 ? s1wy / m1 : Complex(1.0);
    const Complex turn = unit * unit;
    Complex rotation = 1.0;
    double higher = 0.0;  // Σ_{n≥3} |S^n_wz|²
    for (int m = 1; m < harmonics; ++m) {
      const int n = 2 * m + 1;
      const double nw = n * w;
      rotation *= turn;
      const LinearMaps gn = linearMaps(loop, nw);
      const Complex d = harmonic(n) * s1wy * rotation / (1.0 - gn.uy * baseLinear.at(nw));
      sz[static_cast<std::size_t>(m)] = gn.uz * d;
      sy[static_cast<std::size_t>(m)] = gn.uy * d;
      higher += std::norm(sz[static_cast<std::size_t>(m)]);
    }
    // σ₂ = (√(|S¹|² + Σ) − |S¹|)/|S¹| without the cancellation: exactly 0 when Σ = 0.
    const double first = std::abs(sz[0]);
    out.sigma2[i] = higher / (first * (std::sqrt(first * first + higher) + first));
    out.pseudoSensitivity[i] = sampler.peak(sz);
    if (loop.shaping) {
      // The trigger C_s y: each harmonic through C_s(jnω).
      for (int m = 0; m < harmonics; ++m) trigger[static_cast<std::size_t>(m)] = loop.shaping((2 * m + 1) * w) * sy[static_cast<std::size_t>(m)];
      out.predictedResetsPerPeriod[i] = sampler.crossings(trigger);
    } else {
      out.predictedResetsPerPeriod[i] = sampler.crossings(sy);
    }
  }
  return out;
}

double pseudoSensitivityAt(const ClosedLoopHarmonics& h, double omega) {
  const std::vector<double>& w = h.omega;
  if (w.empty()) throw InputError("pseudo-sensitivity: no frequencies to interpolate between");
  if (!(omega >= w.front() && omega <= w.back()))
    throw InputError("pseudo-sensitivity: " + formatNumber(radPerSecToHz(omega)) + " Hz is outside the computed " +
                     formatNumber(radPerSecToHz(w.front())) + "–" + formatNumber(radPerSecToHz(w.back())) + " Hz");
  const auto hi = std::lower_bound(w.begin(), w.end(), omega);
  const auto i = static_cast<std::size_t>(hi - w.begin());
  if (*hi == omega || i == 0) return h.pseudoSensitivity[i];
  const double t = std::log(omega / w[i - 1]) / std::log(w[i] / w[i - 1]);
  return std::exp((1.0 - t) * std::log(h.pseudoSensitivity[i - 1]) + t * std::log(h.pseudoSensitivity[i]));
}

}  // namespace resetlab
