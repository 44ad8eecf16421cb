// SPDX-License-Identifier: GPL-3.0-or-later
#include "resetlab/plant/plant_response.hpp"

#include <cmath>

#include "resetlab/base/errors.hpp"
#include "resetlab/base/format.hpp"
#include "resetlab/lti/loop_metrics.hpp"
#include "resetlab/plant/plant.hpp"

namespace resetlab {

namespace {

double checkedDelay(double delay) {
  if (!std::isfinite(delay) || delay < 0.0) throw InputError("plant.delay_s must be >= 0, got " + formatNumber(delay));
  return delay;
}

}  // namespace

PlantResponse::PlantResponse() : model_(defaultStage().transferFunction()) {}

PlantResponse::PlantResponse(TransferFunction model, double delay) : model_(std::move(model)), delay_(checkedDelay(delay)) {}

PlantResponse::PlantResponse(std::shared_ptr<const FrfInterpolant> data, double delay)
    : data_(std::move(data)), delay_(checkedDelay(delay)) {
  if (!data_) throw InputError("a measured plant needs its data");
}

Complex PlantResponse::at(double omega) const {
  const Complex g = data_ ? (*data_)(omega) : model_.at(omega);
  return delay_ == 0.0 ? g : g * delayFactor(omega, delay_);
}

double PlantResponse::continuousPhase(double omega) const {
  double phase = 0.0;
  if (data_) {
    phase = data_->unwrappedPhaseAt(omega);
  } else {
    const std::vector<double> grid = logspace(omega * 1e-4, omega, 400);
    phase = unwrappedPhase(frequencyResponse(model_, grid)).back();
  }
  return phase - omega * delay_;
}

}  // namespace resetlab
