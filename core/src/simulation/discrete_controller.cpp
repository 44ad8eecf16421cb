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
  c.parallel = detail::tustinBlock(controller.parallel, h);
  if (controller.higs) {
    // A static C_par beside a HIGS on v = e goes into the element's output: the series kernel.
    const TransferFunction& par = controller.parallel;
    const bool fold = isUnity(controller.pre) && par.num.size() == 1 && par.den.size() == 1;
    c.element = sampledHigs(*controller.higs, samplingHz, fold ? par.num[0] / par.den[0] : 0.0);
    if (fold) c.parallel = detail::tustinBlock(TransferFunction{{0.0}, {1.0}}, h);
  }
  c.post = detail::tustinBlock(controller.linearPart, h);
  return c;
}

}  // namespace resetlab
