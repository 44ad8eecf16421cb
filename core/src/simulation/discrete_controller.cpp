// SPDX-License-Identifier: GPL-3.0-or-later
/// @file discrete_controller.cpp
/// The controller's blocks in discrete time (discrete_controller.hpp): the linear ones by Tustin,
/// R as its sampled element.
#include "resetlab/simulation/discrete_controller.hpp"

#include "resetlab/simulation/higs_element.hpp"
#include "resetlab/simulation/reset_law_element.hpp"
#include "simulation_loop.hpp"

namespace resetlab {

Eigen::Index DiscreteController::stateCount() const {
  return pre.order() + (shaping ? shaping->order() : 0) + (element ? element->order() : 0) + parallel.order() +
         post.order();
}

DiscreteController discreteController(const Controller& controller, double samplingHz) {
  detail::requireSampling(samplingHz);
  validate(controller);
  const double h = 1.0 / samplingHz;
  DiscreteController c;
  c.samplingHz = samplingHz;
  c.pre = detail::tustinBlock(controller.pre, h);
  if (controller.shapingFilter) c.shaping = detail::tustinBlock(*controller.shapingFilter, h);
  if (controller.resetElement) c.element = sampledResetElement(*controller.resetElement, controller.resetLaw, samplingHz);
  if (controller.higs) c.element = sampledHigs(*controller.higs, samplingHz);
  c.parallel = detail::tustinBlock(controller.parallel, h);
  c.post = detail::tustinBlock(controller.linearPart, h);
  return c;
}

}  // namespace resetlab
