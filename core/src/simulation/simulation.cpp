// SPDX-License-Identifier: GPL-3.0-or-later
/// @file simulation.cpp
/// The sampled closed loop of DESIGN §3.8: the public simulator over the kernel its element
/// instantiated (element_model.hpp: the series kernel for the paper's loops, the chain kernel
/// otherwise), and the open-loop response of a reset element.
#include "resetlab/simulation/simulation.hpp"

#include <cmath>
#include <string>

#include "resetlab/base/errors.hpp"
#include "resetlab/base/format.hpp"
#include "resetlab/simulation/zero_crossing_reset.hpp"
#include "resetlab/simulation/element_model.hpp"  // makeKernel
#include "simulation_loop.hpp"

namespace resetlab {

namespace {

using Eigen::VectorXd;
using detail::Outputs;

void requireBound(double divergenceBound) {
  if (std::isnan(divergenceBound) || divergenceBound <= 0.0)
    throw InputError("simulation divergence bound must be > 0, got " + formatNumber(divergenceBound));
}

std::unique_ptr<detail::LoopKernel> build(const detail::DiscreteLoop& loop, const SimulationOptions& options) {
  std::unique_ptr<detail::LoopKernel> kernel = detail::makeKernel(loop);
  kernel->samplingHz = loop.controller.samplingHz;
  kernel->bound = options.divergenceBound;
  kernel->rig = detail::RigPath(options.rig);
  return kernel;
}

std::unique_ptr<detail::LoopKernel> build(const Controller& controller, const StageDynamics& plant,
                                          double samplingHz, const SimulationOptions& options) {
  requireBound(options.divergenceBound);
  validateRig(options.rig, "scenario");
  return build(detail::discretise(controller, plant, options.plantDelay, samplingHz), options);
}

std::unique_ptr<detail::LoopKernel> build(const DiscreteController& controller, const StageDynamics& plant,
                                          const SimulationOptions& options) {
  requireBound(options.divergenceBound);
  validateRig(options.rig, "scenario");
  return build(detail::discretise(controller, plant, options.plantDelay), options);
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

ClosedLoopSimulator::ClosedLoopSimulator(const Controller& controller, const StageDynamics& plant, double samplingHz,
                                         const SimulationOptions& options)
    : kernel_(build(controller, plant, samplingHz, options)) {}

ClosedLoopSimulator::ClosedLoopSimulator(const DiscreteController& controller, const StageDynamics& plant,
                                         const SimulationOptions& options)
    : kernel_(build(controller, plant, options)) {}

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

namespace {

void runInto(detail::LoopKernel& kernel, const SimulationInput& input, const SimulationOptions& options,
             SimulationResult& result) {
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
  const std::size_t done = count ? kernel.run(count, r, ff, n, out) : 0;
  if (done < count) {
    for (std::vector<double>* v : {&result.t, &result.r, &result.y, &result.e, &result.u})
      if (!v->empty()) v->resize(done);
    if (!result.reset.empty()) result.reset.resize(done);
  }
  result.diverged = kernel.diverged;
  result.divergenceTime = kernel.divergenceTime;
  result.resetCount = kernel.resets;
}

}  // namespace

void simulateClosedLoop(const Controller& controller, const StageDynamics& plant, double samplingHz,
                        const SimulationInput& input, const SimulationOptions& options, SimulationResult& result) {
  runInto(*build(controller, plant, samplingHz, options), input, options, result);
}

SimulationResult simulateClosedLoop(const Controller& controller, const StageDynamics& plant, double samplingHz,
                                    const SimulationInput& input, const SimulationOptions& options) {
  SimulationResult result;
  simulateClosedLoop(controller, plant, samplingHz, input, options, result);
  return result;
}

SimulationResult simulateClosedLoop(const DiscreteController& controller, const StageDynamics& plant,
                                    const SimulationInput& input, const SimulationOptions& options) {
  SimulationResult result;
  runInto(*build(controller, plant, options), input, options, result);
  return result;
}

namespace {

// R alone, from rest: its trigger is e itself or C_s e (Tustin, as in the closed loop).
ResetElementResponse respond(const ResetElement& element, double samplingHz, std::span<const double> input,
                             const TransferFunction* shapingFilter) {
  detail::requireSampling(samplingHz);
  for (double e : input)
    if (!std::isfinite(e)) throw InputError("reset element input must be finite");
  const std::shared_ptr<const SampledElement> sampled = zeroCrossingReset(element, samplingHz);
  std::vector<double> trigger(input.begin(), input.end());
  if (shapingFilter) {
    const DiscreteLinearBlock shaping = detail::tustinBlock(*shapingFilter, 1.0 / samplingHz);
    VectorXd x = VectorXd::Zero(shaping.order()), scratch = x;
    for (double& s : trigger) s = shaping.step(x, scratch, s);
  }
  ResetElementResponse out;
  out.output.resize(input.size());
  out.reset.resize(input.size());
  sampled->respond(input, trigger, out.output, out.reset);
  for (const std::uint8_t fired : out.reset) out.resetCount += fired;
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
