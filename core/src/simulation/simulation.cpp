// SPDX-License-Identifier: GPL-3.0-or-later
/// @file simulation.cpp
/// The sampled closed loop of DESIGN §3.8: the public simulator over the kernels of
/// simulation_loop.hpp (the series kernel for the paper's loops, the chain kernel otherwise), and
/// the open-loop response of a reset element.
#include "resetlab/simulation/simulation.hpp"

#include <cmath>
#include <string>

#include "resetlab/base/errors.hpp"
#include "resetlab/base/format.hpp"
#include "resetlab/lti/state_space.hpp"
#include "simulation_loop.hpp"

namespace resetlab {

namespace {

using Eigen::MatrixXd;
using Eigen::VectorXd;
using detail::Outputs;

std::unique_ptr<detail::LoopKernel> build(const Controller& controller, const MassSpringDamper& plant,
                                                 double samplingHz, const SimulationOptions& options) {
  const double divergenceBound = options.divergenceBound;
  if (std::isnan(divergenceBound) || divergenceBound <= 0.0)
    throw InputError("simulation divergence bound must be > 0, got " + formatNumber(divergenceBound));
  const detail::DiscreteLoop loop = detail::discretise(controller, plant, options.plantDelay, samplingHz);
  std::unique_ptr<detail::LoopKernel> kernel = detail::makeSeriesKernel(loop);
  if (!kernel) kernel = detail::makeChainKernel(loop);
  kernel->samplingHz = samplingHz;
  kernel->bound = divergenceBound;
  return kernel;
}

void requireFinite(std::span<const double> v, const char* what) {
  for (std::size_t k = 0; k < v.size(); ++k) {
    if (!std::isfinite(v[k]))
      throw InputError(std::string("simulation ") + what + " must be finite, got " + formatNumber(v[k]) + " at sample " +
                       std::to_string(k));
  }
}

const double* optionalInput(std::span<const double> v, std::size_t count, const char* what) {
  requireFinite(v, what);
  if (v.empty()) return nullptr;
  if (v.size() != count) {
    throw InputError(std::string("simulation ") + what + " must be empty or hold " + std::to_string(count) +
                     " samples (one per reference sample), got " + std::to_string(v.size()));
  }
  return v.data();
}

}  // namespace

ClosedLoopSimulator::ClosedLoopSimulator(const Controller& controller, const MassSpringDamper& plant, double samplingHz,
                                         const SimulationOptions& options)
    : kernel_(build(controller, plant, samplingHz, options)) {}

ClosedLoopSimulator::ClosedLoopSimulator(const ClosedLoopSimulator& other) : kernel_(other.kernel_->clone()) {}

ClosedLoopSimulator& ClosedLoopSimulator::operator=(const ClosedLoopSimulator& other) {
  if (this != &other) kernel_ = other.kernel_->clone();
  return *this;
}

ClosedLoopSimulator::ClosedLoopSimulator(ClosedLoopSimulator&&) noexcept = default;
ClosedLoopSimulator& ClosedLoopSimulator::operator=(ClosedLoopSimulator&&) noexcept = default;
ClosedLoopSimulator::~ClosedLoopSimulator() = default;

std::size_t ClosedLoopSimulator::advance(std::size_t count, std::span<const double> reference,
                                         std::span<const double> feedforward, std::span<const double> noise,
                                         std::span<double> y, std::span<std::uint8_t> resets) {
  const double* r = optionalInput(reference, count, "reference");
  const double* ff = optionalInput(feedforward, count, "feedforward");
  const double* n = optionalInput(noise, count, "noise");
  if (!y.empty() && y.size() != count)
    throw InputError("simulation output y must be empty or hold " + std::to_string(count) + " samples, got " +
                     std::to_string(y.size()));
  if (!resets.empty() && resets.size() != count)
    throw InputError("simulation output resets must be empty or hold " + std::to_string(count) + " samples, got " +
                     std::to_string(resets.size()));
  Outputs out;
  out.y = y.empty() ? nullptr : y.data();
  out.reset = resets.empty() ? nullptr : resets.data();
  return kernel_->run(count, r, ff, n, out);
}

void ClosedLoopSimulator::restart() { kernel_->restart(); }
double ClosedLoopSimulator::sampleTime() const { return 1.0 / kernel_->samplingHz; }
std::size_t ClosedLoopSimulator::sampleIndex() const { return kernel_->k; }
bool ClosedLoopSimulator::diverged() const { return kernel_->diverged; }
std::optional<double> ClosedLoopSimulator::divergenceTime() const { return kernel_->divergenceTime; }
std::size_t ClosedLoopSimulator::resetCount() const { return kernel_->resets; }

void simulateClosedLoop(const Controller& controller, const MassSpringDamper& plant, double samplingHz,
                        const SimulationInput& input, const SimulationOptions& options, SimulationResult& result) {
  const std::unique_ptr<detail::LoopKernel> kernel = build(controller, plant, samplingHz, options);
  const std::size_t count = input.reference.size();
  requireFinite(input.reference, "reference");
  const double* r = count ? input.reference.data() : nullptr;
  const double* ff = optionalInput(input.feedforward, count, "feedforward");
  const double* n = optionalInput(input.noise, count, "noise");

  const std::size_t recorded = options.record ? count : 0;
  result.t.resize(recorded);
  result.r.resize(recorded);
  result.y.resize(count);
  result.e.resize(recorded);
  result.u.resize(recorded);
  result.reset.resize(recorded);
  Outputs out;
  out.y = result.y.data();
  if (options.record) {
    out.t = result.t.data();
    out.r = result.r.data();
    out.e = result.e.data();
    out.u = result.u.data();
    out.reset = result.reset.data();
  }
  const std::size_t done = count ? kernel->run(count, r, ff, n, out) : 0;
  if (done < count) {
    for (std::vector<double>* v : {&result.t, &result.r, &result.y, &result.e, &result.u})
      if (!v->empty()) v->resize(done);
    if (!result.reset.empty()) result.reset.resize(done);
  }
  result.diverged = kernel->diverged;
  result.divergenceTime = kernel->divergenceTime;
  result.resetCount = kernel->resets;
}

SimulationResult simulateClosedLoop(const Controller& controller, const MassSpringDamper& plant, double samplingHz,
                                    const SimulationInput& input, const SimulationOptions& options) {
  SimulationResult result;
  simulateClosedLoop(controller, plant, samplingHz, input, options, result);
  return result;
}

namespace {

ResetElementResponse respond(const ResetElement& element, double samplingHz, std::span<const double> input,
                             const TransferFunction* shapingFilter) {
  detail::requireSampling(samplingHz);
  for (double e : input)
    if (!std::isfinite(e)) throw InputError("reset element input must be finite");
  const double h = 1.0 / samplingHz;
  const DiscreteStateSpace d = c2dZoh(element.baseLinear(), h);
  const VectorXd c = element.C_R.transpose();
  const double dr = element.D_R(0, 0);
  VectorXd x = VectorXd::Zero(element.order()), tmp = x;
  // The trigger C_s e by Tustin, as in the closed loop.
  detail::DiscreteBlock shaping;
  if (shapingFilter) shaping = detail::tustinBlock(*shapingFilter, h);
  VectorXd xs = VectorXd::Zero(shaping.order()), ts = xs;
  ResetElementResponse out;
  out.output.resize(input.size());
  out.reset.resize(input.size());
  double triggerPrevious = 0.0;
  for (std::size_t k = 0; k < input.size(); ++k) {
    const double e = input[k];
    double trigger = e;
    if (shapingFilter) {
      trigger = shaping.order() ? shaping.c.dot(xs) + shaping.d * e : shaping.d * e;
      if (shaping.order()) {
        ts.noalias() = shaping.a * xs;
        ts.noalias() += shaping.b * e;
        xs.swap(ts);
      }
    }
    const bool jump = resetCondition(trigger, triggerPrevious);
    if (jump) {
      tmp.noalias() = element.aRho * x;
      x = tmp;
      ++out.resetCount;
    }
    out.output[k] = c.dot(x) + dr * e;
    out.reset[k] = jump ? 1 : 0;
    tmp.noalias() = d.A * x;
    tmp.noalias() += d.B * e;
    x = tmp;
    triggerPrevious = trigger;
  }
  return out;
}

}  // namespace

ResetElementResponse simulateResetElement(const ResetElement& element, double samplingHz,
                                          std::span<const double> input) {
  return respond(element, samplingHz, input, nullptr);
}

ResetElementResponse simulateResetElement(const ResetElement& element, double samplingHz, std::span<const double> input,
                                          const TransferFunction& shapingFilter) {
  return respond(element, samplingHz, input, &shapingFilter);
}

}  // namespace resetlab
