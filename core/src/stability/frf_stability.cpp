// SPDX-License-Identifier: GPL-3.0-or-later
#include "resetlab/stability/frf_stability.hpp"

#include <cmath>
#include <iomanip>
#include <limits>
#include <sstream>

#include "resetlab/base/errors.hpp"
#include "resetlab/base/format.hpp"
#include "resetlab/lti/loop_metrics.hpp"

namespace resetlab {

const char* toString(NyquistVerdict v) {
  switch (v) {
    case NyquistVerdict::Stable: return "stable";
    case NyquistVerdict::Unstable: return "unstable";
    case NyquistVerdict::NotChecked: return "not checked";
  }
  return "?";
}

namespace {

constexpr double kHighEndMagnitude = 0.1;  // −20 dB
constexpr double kTypeZeroStartPhase = kPi / 6.0;  // 30° from the real axis
constexpr double kLargestPhaseStep = kPi / 2.0;

std::string fmt(double v, int precision = 4) { return formatNumber(v + 0.0, precision); }  // + 0.0: no "-0"

// Hz with four significant digits, whole numbers from 1 kHz up (10000 rather than 1e+04).
std::string hzNumber(double omega) {
  const double hz = radPerSecToHz(omega);
  return formatPlain(hz, 4);
}

std::string hzText(double omega) { return hzNumber(omega) + " Hz"; }

std::string rangeText(std::span<const double> omega) {
  return hzNumber(omega.front()) + "–" + hzNumber(omega.back()) + " Hz";
}

std::string dbText(Complex z) { return fmt(toDb(std::abs(z)), 3) + " dB"; }

void requireSameLength(std::size_t n, std::size_t other, const char* what) {
  if (other != n)
    throw InputError(std::string("frequency-response stability test: ") + what + " has " + std::to_string(other) +
                     " values for " + std::to_string(n) + " frequencies");
}

void validateSweep(std::span<const double> omega, std::span<const Complex> values, const char* what) {
  requireSameLength(omega.size(), values.size(), what);
  if (omega.size() < 2) throw InputError("frequency-response stability test: needs at least 2 frequencies");
  for (std::size_t i = 0; i < omega.size(); ++i) {
    if (!std::isfinite(omega[i]) || !(omega[i] > 0.0) || (i > 0 && !(omega[i] > omega[i - 1])))
      throw InputError("frequency-response stability test: frequencies must be finite, > 0 and increasing");
    if (!std::isfinite(values[i].real()) || !std::isfinite(values[i].imag()) || values[i] == Complex(0.0))
      throw InputError(std::string("frequency-response stability test: ") + what + " must be finite and ≠ 0 at " +
                       hzText(omega[i]));
  }
}

NyquistReport notChecked(std::string why) {
  NyquistReport r;
  r.verdict = NyquistVerdict::NotChecked;
  r.reason = "not checked: " + std::move(why);
  return r;
}

}  // namespace

NyquistReport nyquistFromFrf(std::span<const double> omega, std::span<const Complex> loop, int polesAtOrigin) {
  validateSweep(omega, loop, "L_bl");
  if (polesAtOrigin != 0 && polesAtOrigin != 1)
    throw InputError("the Nyquist test from data handles loops with 0 or 1 integrator, got " + std::to_string(polesAtOrigin));
  const std::size_t n = omega.size();
  const Complex first = loop.front(), last = loop.back();
  const std::string range = rangeText(omega);
  if (std::abs(last) >= kHighEndMagnitude)
    return notChecked("the data end at " + hzText(omega.back()) + " with |L| = " + dbText(last) +
                      "; they must reach |L| < −20 dB");
  if (polesAtOrigin == 1 && (std::abs(first) <= 1.0 || !(std::arg(first) < 0.0) || std::arg(first) <= -kPi))
    return notChecked("the data start at " + hzText(omega.front()) + " with |L| = " + dbText(first) + " and ∠L = " +
                      fmt(radToDeg(std::arg(first))) +
                      "°; a loop with an integrator must start below its crossover (|L| > 0 dB) with the phase "
                      "between −180° and 0°");
  if (polesAtOrigin == 0 && std::min(std::abs(std::arg(first)), kPi - std::abs(std::arg(first))) > kTypeZeroStartPhase)
    return notChecked("the data start at " + hzText(omega.front()) + " where ∠L = " + fmt(radToDeg(std::arg(first))) +
                      "°; a loop without an integrator must start where L is within 30° of the real axis");

  if (polesAtOrigin == 0 && first.real() < -1.0 && first.imag() == 0.0)
    return notChecked("the data start on the real axis left of −1 (L = " + fmt(first.real()) + " at " +
                      hzText(omega.front()) + "), where the count is ambiguous");

  std::vector<Complex> unit(n);
  for (std::size_t i = 0; i < n; ++i) unit[i] = loop[i] / std::abs(loop[i]);
  const std::vector<double> phase = unwrappedPhase(unit);

  NyquistReport r;
  int crossings = 0;
  for (std::size_t i = 0; i + 1 < n; ++i) {
    const double a = phase[i], b = phase[i + 1];
    const double la = std::log(std::abs(loop[i])), lb = std::log(std::abs(loop[i + 1]));
    if (std::abs(b - a) > kLargestPhaseStep && std::max(la, lb) > 0.0)
      return notChecked("the phase of L moves by " + fmt(radToDeg(std::abs(b - a)), 3) + "° between " + hzText(omega[i]) +
                        " and " + hzText(omega[i + 1]) + " where |L| > 1; sample the loop more densely");
    if (a == b) continue;
    // Odd multiples q·π with q in [min, max) of the phase step: the step crosses the negative
    // real axis there, at the interpolated magnitude.
    const double lowQ = std::min(a, b) / kPi, highQ = std::max(a, b) / kPi;
    for (double q = 2.0 * std::ceil((lowQ - 1.0) / 2.0) + 1.0; q < highQ; q += 2.0) {
      const double t = (q * kPi - a) / (b - a);
      if (la + t * (lb - la) <= 0.0) continue;  // inside the unit circle: right of −1
      crossings += b < a ? 1 : -1;              // falling phase: clockwise
      r.criticalCrossingsHz.push_back(radPerSecToHz(std::exp(std::log(omega[i]) + t * std::log(omega[i + 1] / omega[i]))));
    }
  }
  r.encirclements = 2 * crossings;
  if (polesAtOrigin == 0 && first.real() < -1.0) r.encirclements += first.imag() > 0.0 ? 1 : -1;

  if (r.encirclements < 0) {
    r.verdict = NyquistVerdict::NotChecked;
    r.reason = "not checked: L_bl encircles −1 " + std::to_string(-r.encirclements) +
               " times counter-clockwise over " + range +
               ", which an open-loop stable L_bl cannot do; the assumption or the data are wrong";
  } else if (r.encirclements == 0) {
    r.verdict = NyquistVerdict::Stable;
    r.reason = "the base linear loop is stable: L_bl(jω) does not encircle −1 over " + range +
               " (L_bl open-loop stable assumed)";
  } else {
    r.verdict = NyquistVerdict::Unstable;
    r.reason = "the base linear loop is unstable: L_bl(jω) encircles −1 " + std::to_string(r.encirclements) +
               " times clockwise" +
               (r.criticalCrossingsHz.empty() ? std::string()
                                              : " (crossing the real axis left of −1 at " +
                                                    hzText(hzToRadPerSec(r.criticalCrossingsHz.front())) + ")") +
               ", so the closed loop has " + std::to_string(r.encirclements) + " poles in the right half-plane";
  }
  return r;
}

StabilityReport hBetaFromFrf(const HBetaFrfBlocks& b, const NyquistReport& baseLinear) {
  const std::size_t n = b.omega.size();
  validateSweep(b.omega, b.loop, "L");
  validateSweep(b.omega, b.reset, "C_R");
  for (const auto& [values, what] : {std::pair{b.parallel, "C_par"}, std::pair{b.shaping, "C_s"}}) {
    if (values.empty()) continue;
    requireSameLength(n, values.size(), what);
    for (const Complex z : values)
      if (!std::isfinite(z.real()) || !std::isfinite(z.imag()))
        throw InputError(std::string("frequency-response stability test: ") + what + " must be finite");
  }
  if (b.loopPolesAtOrigin != 0 && b.loopPolesAtOrigin != 1)
    throw InputError("the H_β test from data handles loops with 0 or 1 integrator, got " +
                     std::to_string(b.loopPolesAtOrigin));

  StabilityReport r;
  r.baseLinearStable = baseLinear.verdict == NyquistVerdict::Stable;
  r.baseLinearChecked = baseLinear.verdict != NyquistVerdict::NotChecked;
  if (baseLinear.verdict == NyquistVerdict::NotChecked) {
    r.hBeta = HBetaVerdict::NotChecked;
    r.reason = "H_β needs the base linear loop stable, and it was " + baseLinear.reason;
    return r;
  }
  if (baseLinear.verdict == NyquistVerdict::Unstable) {
    r.hBeta = HBetaVerdict::NotCertified;
    r.reason = "the base linear closed loop (γ = 1) is unstable (" + std::to_string(baseLinear.encirclements) +
               " clockwise encirclements of −1 by L_bl); H_β needs it stable, so stability rests on the "
               "time-domain simulation";
    return r;
  }

  // Half-lines N_y + β′N_x > 0, as in the state-space test (stability.cpp).
  constexpr double inf = std::numeric_limits<double>::infinity();
  double lo = -inf, hi = inf, loAt = 0.0, hiAt = 0.0;
  std::optional<double> infeasibleAt;
  const auto constrain = [&](double ny, double nx, double at) {
    if (std::abs(nx) <= 1e-14 * std::max(std::abs(ny), std::abs(nx))) {
      if (ny <= 0.0 && !infeasibleAt) infeasibleAt = at;
      return;
    }
    const double bound = -ny / nx;
    if (nx > 0.0 && bound > lo) {
      lo = bound;
      loAt = at;
    } else if (nx < 0.0 && bound < hi) {
      hi = bound;
      hiAt = at;
    }
  };
  const auto parallel = [&](std::size_t i) { return b.parallel.empty() ? Complex(0.0) : b.parallel[i]; };
  const auto shaping = [&](std::size_t i) { return b.shaping.empty() ? Complex(1.0) : b.shaping[i]; };
  if (b.loopPolesAtOrigin == 1) {
    // ω → 0 with |L| → ∞: (N_y + β′N_x)/|L|² → Re(conj(C_R + C_par)(C_par + β′C_s)C_R).
    const Complex cr = b.reset.front(), cp = parallel(0), cs = shaping(0);
    constrain((std::conj(cr + cp) * cp * cr).real(), (std::conj(cr + cp) * cs * cr).real(), 0.0);
  }
  for (std::size_t i = 0; i < n; ++i) {
    const Complex l = b.loop[i], cr = b.reset[i], cp = parallel(i), cs = shaping(i);
    const Complex m1 = 1.0 + l * (cr + cp), m2 = l * cs * cr, m3 = (1.0 + l * cp) * cr;
    constrain((std::conj(m1) * m3).real(), (std::conj(m1) * m2).real(), b.omega[i]);
  }

  const std::string range = rangeText(b.omega);
  const auto where = [](double at) { return at == 0.0 ? std::string("ω → 0") : hzText(at); };
  if (infeasibleAt) {
    r.hBeta = HBetaVerdict::NotCertified;
    r.reason = "N_y + β′N_x ≤ 0 at " + where(*infeasibleAt) + " for every β′";
  } else if (!(lo < hi)) {
    r.hBeta = HBetaVerdict::NotCertified;
    r.reason = "no β′ makes N_y + β′N_x positive over " + range + ": positivity at " + where(loAt) + " needs β′ > " +
               fmt(lo) + " but at " + where(hiAt) + " needs β′ < " + fmt(hi);
  } else {
    r.hBeta = HBetaVerdict::Certified;
    r.betaInterval = std::pair{lo, hi};
    r.reason = "N_y + β′N_x > 0 over the data (" + range + ") for β′ in (" + fmt(lo) + ", " + fmt(hi) +
               "): the H_β condition holds over the data";
  }
  return r;
}

}  // namespace resetlab
