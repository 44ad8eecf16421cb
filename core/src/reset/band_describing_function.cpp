// SPDX-License-Identifier: GPL-3.0-or-later
#include "resetlab/reset/band_describing_function.hpp"

#include <cmath>
#include <numbers>
#include <string>

#include "resetlab/base/errors.hpp"
#include "resetlab/base/format.hpp"
#include "resetlab/lti/state_space.hpp"

namespace resetlab {

double bandPhaseLead(double band, double triggerAmplitude) {
  if (triggerAmplitude <= band) return std::numbers::pi / 2.0;
  return std::asin(band / triggerAmplitude);
}

Complex bandSidf(const ResetElement& element, double omega, int order, double band, double triggerAmplitude,
                 double phase) {
  if (order < 1) throw InputError("response order must be >= 1, got " + std::to_string(order));
  if (!std::isfinite(band) || band < 0.0) throw InputError("reset band must be >= 0, got " + formatNumber(band));
  if (!std::isfinite(triggerAmplitude) || triggerAmplitude <= 0.0)
    throw InputError("describing-function amplitude must be > 0, got " + formatNumber(triggerAmplitude));
  if (triggerAmplitude <= band) {  // never leaves the band: the base linear element
    if (order != 1) return Complex(0.0);
    return tf(element.baseLinear()).at(omega);
  }
  return shapedSidf(element, omega, order, phase - bandPhaseLead(band, triggerAmplitude));
}

Complex controllerResponseAt(const Controller& c, double omega, double amplitude, int order) {
  if (!c.resetElement || c.resetLaw.band == 0.0) return controllerResponse(c, omega, order);
  if (order < 1) throw InputError("response order must be >= 1, got " + std::to_string(order));
  const Complex pre = c.pre.at(omega);
  double triggerAmplitude = amplitude * std::abs(pre);
  double phase = 0.0;
  if (c.shapingFilter) {
    const Complex cs = c.shapingFilter->at(omega);
    triggerAmplitude *= std::abs(cs);
    phase = -std::arg(cs);
  }
  const Complex h = bandSidf(*c.resetElement, omega, order, c.resetLaw.band, triggerAmplitude, phase);
  if (order == 1) return c.linearPart.at(omega) * (h + c.parallel.at(omega)) * pre;
  if (order % 2 == 0) return Complex(0.0);
  return c.linearPart.at(order * omega) * h * std::polar(std::abs(pre), order * std::arg(pre));
}

}  // namespace resetlab
