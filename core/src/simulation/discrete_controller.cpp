// SPDX-License-Identifier: GPL-3.0-or-later
#include "resetlab/simulation/discrete_controller.hpp"

#include "simulation_loop.hpp"

namespace resetlab {

namespace {

DiscreteLinearBlock linearBlock(const detail::DiscreteBlock& b) { return {b.a, b.b, b.c, b.d}; }

}  // namespace

Eigen::Index DiscreteController::stateCount() const {
  return pre.order() + (shaping ? shaping->order() : 0) + (reset ? reset->order() : 0) + parallel.order() +
         post.order();
}

DiscreteController discreteController(const Controller& controller, double samplingHz) {
  const detail::DiscreteLoop loop = detail::discretiseController(controller, samplingHz);
  DiscreteController c;
  c.samplingHz = samplingHz;
  c.pre = linearBlock(loop.pre);
  if (loop.shaping) c.shaping = linearBlock(*loop.shaping);
  if (loop.hasReset && loop.ar.rows() > 0)
    c.reset = DiscreteResetBlock{loop.ar, loop.br.col(0), loop.cr, loop.dr, loop.aRho};
  c.parallel = linearBlock(loop.parallel);
  c.post.a = loop.ac;
  c.post.b = loop.bc.rows() ? Eigen::VectorXd(loop.bc.col(0)) : Eigen::VectorXd::Zero(0);
  c.post.c = loop.cc;
  c.post.d = loop.dc;
  return c;
}

}  // namespace resetlab
