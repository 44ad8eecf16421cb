// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file plant_response.hpp
/// The stage as the frequency analysis sees it (DESIGN §3.12): P(jω) = G(jω)·e^{−jωτ}, with G a
/// parametric model (a transfer function: the mass-spring-damper) or a measured FRF interpolated
/// between its points, and τ the plant delay. Tuning, loop metrics, stability, responses and
/// harmonics all evaluate the stage through this one type, so they run alike on a model and on
/// data. A measured stage is never extrapolated: a frequency outside the data throws a
/// DesignError that names it. Frequencies in rad/s. Cheap to copy: the data are shared.
#include <limits>
#include <memory>

#include "resetlab/plant/measured_frf.hpp"
#include "resetlab/plant/plant.hpp"
#include "resetlab/lti/transfer_function.hpp"

namespace resetlab {

class PlantResponse {
public:
  /// The default stage model (plant.hpp, defaultStage), without delay.
  PlantResponse();
  /// A parametric stage G(s) with a delay τ (s, ≥ 0).
  PlantResponse(TransferFunction model, double delay = 0.0);  // NOLINT(google-explicit-constructor): a model is a plant
  /// A measured stage with a delay τ added to the data (s, ≥ 0).
  explicit PlantResponse(std::shared_ptr<const FrfInterpolant> data, double delay = 0.0);

  /// P(jω). Throws DesignError for ω outside the data of a measured stage.
  Complex at(double omega) const;
  /// ∠P(jω), rad, continuous in ω from low frequency (a model's phase unwrapped from 10⁻⁴ω, a
  /// measurement's from its first point), the delay's −ωτ included.
  double continuousPhase(double omega) const;

  bool isMeasured() const { return data_ != nullptr; }
  /// The parametric model G(s) (null for a measured stage).
  const TransferFunction* model() const { return data_ ? nullptr : &model_; }
  /// The measured data (null for a model).
  const FrfInterpolant* data() const { return data_.get(); }
  double delay() const { return delay_; }

  /// The frequencies P is known at: all for a model, [first, last] of the data for a measurement.
  bool covers(double omega) const { return !data_ || data_->covers(omega); }
  double lowestOmega() const { return data_ ? data_->lowest() : 0.0; }
  double highestOmega() const { return data_ ? data_->highest() : std::numeric_limits<double>::infinity(); }

private:
  TransferFunction model_;
  std::shared_ptr<const FrfInterpolant> data_;
  double delay_ = 0.0;
};

/// The model the sampled loop simulates, as a response: G(s)·e^{−sτ} of the simulated stage.
inline PlantResponse plantResponse(const SimulatedStage& stage) {
  return PlantResponse(stage.dynamics().transferFunction(), stage.delay);
}

}  // namespace resetlab
