// SPDX-License-Identifier: GPL-3.0-or-later
#include "resetlab/simulation/feedforward.hpp"

#include <cmath>
#include <string>

#include "resetlab/base/errors.hpp"
#include "resetlab/base/format.hpp"

namespace resetlab {

namespace {

void requireLength(const std::vector<double>& v, std::size_t n, const char* what) {
  if (v.size() != n) {
    throw InputError(std::string("feedforward needs the reference ") + what + " at every sample: " + std::to_string(n) +
                     " values expected, got " + std::to_string(v.size()));
  }
}

}  // namespace

std::vector<double> feedforwardForce(const SampledTrajectory& reference, const MassSpringDamper& plant,
                                     const FeedforwardSpec& spec) {
  if (!std::isfinite(spec.mismatch) || spec.mismatch < 0.0) {
    throw InputError("scenario.feedforward.mismatch must be a finite number >= 0, got " + formatNumber(spec.mismatch));
  }
  validate(plant);
  const std::size_t n = reference.size();
  std::vector<double> force(n, 0.0);
  if (spec.kind == FeedforwardKind::None) return force;
  requireLength(reference.acceleration, n, "acceleration");
  const double m = spec.mismatch * plant.mass;
  if (spec.kind == FeedforwardKind::Acceleration) {
    for (std::size_t k = 0; k < n; ++k) force[k] = m * reference.acceleration[k];
    return force;
  }
  requireLength(reference.velocity, n, "velocity");
  const double c = spec.mismatch * plant.damping;
  const double s = spec.mismatch * plant.stiffness;
  for (std::size_t k = 0; k < n; ++k)
    force[k] = m * reference.acceleration[k] + c * reference.velocity[k] + s * reference.position[k];
  return force;
}

}  // namespace resetlab
