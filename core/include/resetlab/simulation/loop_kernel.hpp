// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file loop_kernel.hpp
/// The sampled closed loop of simulation.hpp as its kernels see it, for the implementations of
/// an element (element_model.hpp): the discretised loop, the kernel interface behind
/// ClosedLoopSimulator, where a kernel writes its samples, and the fixed-size vectors the kernels
/// and the elements' flows share. Not for other callers: use simulation.hpp.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <memory>
#include <optional>
#include <vector>

#include <Eigen/Dense>

#include "resetlab/simulation/discrete_controller.hpp"
#include "resetlab/simulation/quantiser.hpp"
#include "resetlab/plant/rig.hpp"

namespace resetlab::detail {

/// A state of N entries on the stack (Eigen::Dynamic: on the heap). A zero size is stored as one
/// entry and never used (the code guards it with `if constexpr`).
constexpr int storage(int n) { return n == 0 ? 1 : n; }
template <int N>
using Vec = Eigen::Matrix<double, storage(N), 1>;
template <int N>
using Mat = Eigen::Matrix<double, storage(N), storage(N)>;

/// N zeros (n of them when N is Dynamic).
template <int N>
Vec<N> zeros(Eigen::Index n) {
  if constexpr (N == Eigen::Dynamic) {
    return Eigen::VectorXd::Zero(n);
  } else {
    return Vec<N>::Zero();
  }
}

/// |x_i| ≤ bound for the first n entries (false for NaN).
template <class V>
bool within(const V& x, Eigen::Index n, double bound) {
  bool ok = true;
  for (Eigen::Index i = 0; i < n; ++i) ok &= std::abs(x[i]) <= bound;
  return ok;
}
/// The same for every entry; always true for a size N = 0.
template <int N>
bool within(const Vec<N>& x, double bound) {
  if constexpr (N == 0) {
    return true;
  } else {
    return within(x, x.size(), bound);
  }
}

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

/// The discretised loop: the controller (discrete_controller.hpp) and the plant.
struct DiscreteLoop {
  DiscreteController controller;
  bool series = true;      ///< C_pre = 1 and C_par = 0: the series kernel applies
  Eigen::MatrixXd ap;      ///< plant, physical coordinates [y, ẏ, …], then the delayed forces
  Eigen::VectorXd bp, cp;  ///< x_p⁺ = ap x_p + bp w, y = cpᵀ x_p
  /// The physical plant states (checked against the divergence bound); the rest of x_p are the
  /// past forces of the plant delay (N), bounded by the states that produced them.
  Eigen::Index boundedPlantStates = 0;
};

/// How a kernel runs its samples (rig.hpp): the ideal loop; the rig without a computation delay,
/// in the same order; or the rig with d_c ≥ 1, ahead. There the plant's force at sample k was
/// commanded d_c samples before, so x_p(k+1), y_{k+1} and its reading are computed before the
/// controller of sample k. The arithmetic is the same, operation for operation, in another order:
/// the next reading then neither waits on this sample's reset (a branch that the noise makes hard
/// to predict) nor is thrown away when the reset was mispredicted.
enum class RigMode { Ideal, Now, Ahead };

/// run.template operator()<mode>(): a kernel's sample loop for the mode it runs in.
template <class Run>
std::size_t runInMode(RigMode mode, Run&& run) {
  switch (mode) {
    case RigMode::Ideal:
      return run.template operator()<RigMode::Ideal>();
    case RigMode::Now:
      return run.template operator()<RigMode::Now>();
    case RigMode::Ahead:
      break;
  }
  return run.template operator()<RigMode::Ahead>();
}

/// The sensor, actuator and computation of rig.hpp on the loop's samples, with the past commands
/// of the computation delay. The kernels call it only when the rig is not ideal (a branch taken
/// once per block), so the ideal loop runs the code it ran before; within a block they work on a
/// Pass (its numbers in registers, the past commands in a ring of 2^m ≥ d_c entries).
struct RigPath {
  bool ideal = true;
  double resolution = 0.0;  ///< q_s
  double limit = 0.0;       ///< u_max
  double dacStep = 0.0;     ///< Δ
  /// u_dac of the last d_c samples, that of sample j at j mod 2^m (never empty: 2^m ≥ 1)
  std::vector<double> delayed = std::vector<double>(1, 0.0);
  std::size_t delay = 0;        ///< d_c
  std::size_t sample = 0;       ///< the samples commanded since rest

  RigPath() = default;
  explicit RigPath(const Rig& rig)
      : ideal(rig.isIdeal()),
        resolution(rig.sensorResolution),
        limit(rig.forceLimit),
        dacStep(rig.dacStep()),
        delayed(ringSize(static_cast<std::size_t>(rig.computationDelay)), 0.0),
        delay(static_cast<std::size_t>(rig.computationDelay)) {}

  RigMode mode() const { return ideal ? RigMode::Ideal : delay == 0 ? RigMode::Now : RigMode::Ahead; }

  /// One block's view of the path; `end` hands back its progress.
  struct Pass {
    Quantiser sensor, dac;
    bool quantiseSensor, quantiseDac;
    double limit;  ///< u_max, or +∞ without saturation
    double* ring;
    std::size_t mask, delay, sample;
    double last;  ///< with d_c = 1, the ring's one entry, held in a register

    /// The reading of sample i: y_meas = Q_s(y + n_i) (n null: no noise).
    double read(double y, const double* n, std::size_t i) const {
      const double v = n ? y + n[i] : y;
      return quantiseSensor ? sensor(v) : v;
    }
    /// u_dac = Q_u(sat(u_cmd)), the force a command becomes (u finite: the kernels stop before a
    /// non-finite one). Without a computation delay the plant receives it at once.
    double convert(double u) const {
      u = std::min(std::max(u, -limit), limit);
      return quantiseDac ? dac(u) : u;
    }
    /// With d_c ≥ 1: the force the plant receives at this sample, u_dac of d_c samples earlier.
    double due() const { return delay == 1 ? last : ring[(sample - delay) & mask]; }
    /// With d_c ≥ 1, after `due`: this sample's command, for d_c samples later.
    void issue(double u) {
      if (delay == 1) {
        last = convert(u);
      } else {
        ring[sample & mask] = convert(u);
      }
      ++sample;
    }
  };
  Pass begin() {
    return {Quantiser(resolution), Quantiser(dacStep), resolution > 0.0,   dacStep > 0.0,
            limit > 0.0 ? limit : HUGE_VAL, delayed.data(), delayed.size() - 1, delay, sample, delayed[0]};
  }
  void end(const Pass& p) {
    sample = p.sample;
    if (delay == 1) delayed[0] = p.last;
  }

  /// No command before sample 0.
  void rest() {
    for (double& u : delayed) u = 0.0;
    sample = 0;
  }

 private:
  static std::size_t ringSize(std::size_t d) {
    std::size_t n = 1;
    while (n < d) n *= 2;
    return n;
  }
};

/// The state of a simulator and the kernel that advances it (ClosedLoopSimulator's).
struct LoopKernel {
  double samplingHz = 0.0;
  double bound = 1.0;
  std::size_t k = 0;
  bool diverged = false;
  std::optional<double> divergenceTime;
  std::size_t resets = 0;
  RigPath rig;  ///< ideal unless set (rig.hpp)

  LoopKernel() = default;
  LoopKernel(const LoopKernel&) = default;
  LoopKernel& operator=(const LoopKernel&) = delete;
  virtual ~LoopKernel() = default;
  virtual std::unique_ptr<LoopKernel> clone() const = 0;
  /// Every state at rest, the element's trigger included.
  virtual void zeroStates() = 0;
  /// Runs up to `count` samples; any input pointer may be null (zero). Returns the samples run.
  virtual std::size_t run(std::size_t count, const double* r, const double* ff, const double* n,
                          const Outputs& out) = 0;

  /// Back to sample 0 at rest, not diverged.
  void restart();
  /// Diverged at sample k.
  void markDiverged();
};

}  // namespace resetlab::detail
