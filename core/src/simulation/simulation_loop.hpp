// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// The sampled closed loop of simulation.hpp, inside the core: the discretised loop, the kernel
// interface behind ClosedLoopSimulator (LoopKernel), and the two kernels that implement it —
//  - the series kernel (simulation_kernel.cpp) for C_pre = 1 and C_par = 0, the paper's loops,
//    templated on the state dimensions so that they run on fixed-size matrices;
//  - the chain kernel (simulation_chain.cpp) for any other chain, on dynamic matrices.
#include <cmath>
#include <cstdint>
#include <memory>
#include <optional>

#include <Eigen/Dense>

#include "resetlab/reset/controller.hpp"
#include "resetlab/plant/plant.hpp"
#include "resetlab/lti/transfer_function.hpp"

namespace resetlab::detail {

/// Where a kernel writes one block of samples; any pointer may be null (not recorded).
struct Outputs {
  double* t = nullptr;
  double* r = nullptr;
  double* y = nullptr;
  double* e = nullptr;
  double* u = nullptr;
  std::uint8_t* reset = nullptr;

  /// Writes entry i of the block, the loop's sample `sample` at f_s, where a pointer is set: t, r,
  /// y, e = r − y, u and the reset flag. The time is computed only when it is recorded.
  void write(std::size_t i, std::size_t sample, double samplingHz, double reference, double output, double force,
             bool fired) const {
    if (t) t[i] = static_cast<double>(sample) / samplingHz;
    if (r) r[i] = reference;
    if (y) y[i] = output;
    if (e) e[i] = reference - output;
    if (u) u[i] = force;
    if (reset) reset[i] = fired ? 1 : 0;
  }
};

/// A SISO linear block discretised by Tustin: x⁺ = a x + b v, w = cᵀx + d v (order 0: w = d v).
struct DiscreteBlock {
  Eigen::MatrixXd a = Eigen::MatrixXd::Zero(0, 0);
  Eigen::VectorXd b = Eigen::VectorXd::Zero(0);
  Eigen::VectorXd c = Eigen::VectorXd::Zero(0);
  double d = 0.0;

  Eigen::Index order() const { return a.rows(); }
};

/// Tustin image of a proper transfer function. Throws InputError if it is improper.
DiscreteBlock tustinBlock(const TransferFunction& g, double sampleTime);

/// The discretised loop, before it is moved into a kernel.
struct DiscreteLoop {
  Eigen::MatrixXd ap, bp;  ///< plant, physical coordinates [y, ẏ, …], then the delayed forces
  Eigen::VectorXd cp;      ///< y = cpᵀ x_p
  /// The physical plant states (checked against the divergence bound); the rest of x_p are the
  /// past forces of the plant delay (N), bounded by the states that produced them.
  Eigen::Index boundedPlantStates = 0;
  Eigen::MatrixXd ac, bc;  ///< C_pos (Tustin)
  Eigen::VectorXd cc;
  double dc = 0.0;
  bool hasReset = false;
  Eigen::MatrixXd ar, br, aRho;  ///< R (ZOH of its own state equation)
  Eigen::VectorXd cr;
  double dr = 0.0;
  bool series = true;                    ///< C_pre = 1 and C_par = 0: the series kernel applies
  DiscreteBlock pre;                     ///< C_pre (the chain kernel's)
  DiscreteBlock parallel;                ///< C_par (the chain kernel's)
  std::optional<DiscreteBlock> shaping;  ///< C_s on R's trigger
};

/// Discretises the controller's blocks only (C_pre, C_s, R, C_par, C_pos and `series`), the
/// plant fields left empty: what the loop runs, and what an exported controller runs. Throws
/// InputError as simulateClosedLoop.
DiscreteLoop discretiseController(const Controller& controller, double samplingHz);

/// Discretises the loop of `controller` on `plant` with its delay (s) (simulation.hpp's file
/// comment). Throws InputError as simulateClosedLoop.
DiscreteLoop discretise(const Controller& controller, const MassSpringDamper& plant, double plantDelay,
                        double samplingHz);

/// Throws InputError unless f_s is finite and > 0.
void requireSampling(double samplingHz);

/// The state of a simulator and the kernel that advances it (ClosedLoopSimulator's).
struct LoopKernel {
  double samplingHz = 0.0;
  double bound = 1.0;
  std::size_t k = 0;
  double triggerPrevious = 0.0;  ///< the trigger (e, or C_s v) at the previous sample
  bool diverged = false;
  std::optional<double> divergenceTime;
  std::size_t resets = 0;

  LoopKernel() = default;
  LoopKernel(const LoopKernel&) = default;
  LoopKernel& operator=(const LoopKernel&) = delete;
  virtual ~LoopKernel() = default;
  virtual std::unique_ptr<LoopKernel> clone() const = 0;
  virtual void zeroStates() = 0;
  /// Runs up to `count` samples; any input pointer may be null (zero). Returns the samples run.
  virtual std::size_t run(std::size_t count, const double* r, const double* ff, const double* n,
                          const Outputs& out) = 0;

  void restart() {
    k = 0;
    triggerPrevious = 0.0;
    diverged = false;
    divergenceTime.reset();
    resets = 0;
    zeroStates();
  }
  void markDiverged() {
    diverged = true;
    divergenceTime = static_cast<double>(k) / samplingHz;
  }
};

/// The series kernel for a loop with `series` set (fixed sizes where it can).
std::unique_ptr<LoopKernel> makeSeriesKernel(const DiscreteLoop& loop);
/// The chain kernel, for any loop.
std::unique_ptr<LoopKernel> makeChainKernel(const DiscreteLoop& loop);

/// |x_i| ≤ bound for every entry (false for NaN).
inline bool within(const Eigen::VectorXd& x, double bound) {
  bool ok = true;
  for (Eigen::Index i = 0; i < x.size(); ++i) ok &= std::abs(x[i]) <= bound;
  return ok;
}
/// The same for the first n entries.
inline bool within(const Eigen::VectorXd& x, Eigen::Index n, double bound) {
  bool ok = true;
  for (Eigen::Index i = 0; i < n; ++i) ok &= std::abs(x[i]) <= bound;
  return ok;
}

}  // namespace resetlab::detail
