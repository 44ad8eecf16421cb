// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file simulation.hpp
/// The sampled closed loop of DESIGN §3.8, as on the paper's 20 kHz rig. Sample time h = 1/f_s.
/// Per sample k, for the chain e → C_pre → v → [R ∥ C_par] → C_pos of controller.hpp:
///  1. y_k = C_p x_p; measured y_k + n_k; e_k = r_k − (y_k + n_k).
///  2. v_k = C_pre(e)_k; the trigger s_k = C_s(v)_k (v_k without a shaping filter). R's step
///     (sampled_element.hpp): its trigger, its jump, then its flow — for the reset element
///     (zero_crossing_reset.hpp): reset if s_k·s_{k−1} < 0, or s_k = 0 ≠ s_{k−1}: x_r ← A_ρ x_r;
///     then u_r = C_R x_r + D_R v_k and x_r advances by the ZOH of its own state equation (v_k
///     held over the sample).
///  3. u_k = C_pos(u_r + C_par(v))_k + feedforward_k (u_k = C_pos(v)_k + feedforward_k without R);
///     the plant (exact ZOH) advances under the
///     force w_k = u_k, or with a plant delay τ = (D + f)h (D whole samples, 0 ≤ f < 1)
///     w_k = (1 − f)·u_{k−D} + f·u_{k−D−1}: whole samples of transport delay plus a first-order
///     fractional-delay interpolation (DESIGN §3.12); u before sample 0 is 0.
/// For the paper's controllers (C_pre = 1, C_par = 0, no C_s) this is v = s = e and
/// u_k = Σ_nr(u_r) + feedforward_k.
///
/// Discretisation: the plant is c2dZoh(ss(P)), expressed in the physical coordinates
/// x_p = [y, ẏ] (m, m/s) for the mass-spring-damper; a full-order stage (StageDynamics::stateSpace,
/// DESIGN §3.17) is c2dZoh of its own state space, in its own coordinates; C_pre, C_s, C_par and C_pos (Σ_nr) are c2dTustin(ss(·)) and may have
/// direct feed-through (their outputs at sample k use their inputs at sample k; there is no
/// algebraic loop because y_k = C_p x_p has none);
/// the reset element is c2dZoh of (A_R, B_R), so a reset acts on its physical state. A linear
/// controller (no reset element) is the same loop without R. Every element starts at rest, its
/// trigger as if s_{−1} = 0, so no reset fires at k = 0.
///
/// With a rig (rig.hpp, SimulationOptions::rig) the measured position is quantised, and the force
/// saturated, quantised by the DAC and delayed by whole samples before the plant delay.
///
/// Divergence: the run stops as soon as |y|, any state (plant in m and m/s, controller states in
/// the units of its input) exceeds the bound or any value is not finite. The recorded vectors then
/// hold the samples before that one only; no NaN or infinity is ever stored.
#include <cstdint>
#include <memory>
#include <optional>
#include <span>
#include <vector>

#include "resetlab/plant/plant.hpp"
#include "resetlab/reset/controller.hpp"
#include "resetlab/simulation/discrete_controller.hpp"
#include "resetlab/plant/rig.hpp"
#include "resetlab/simulation/zero_crossing.hpp"  // resetCondition

namespace resetlab {

/// Per-sample inputs; `reference` sets the length, the others may be empty (zero).
struct SimulationInput {
  std::vector<double> reference;    ///< r_k, m
  std::vector<double> feedforward;  ///< added to the control force, N
  std::vector<double> noise;        ///< measurement noise n_k, m
};

struct SimulationOptions {
  double divergenceBound = 1.0;  ///< |y| (m) or any state beyond this stops the run as diverged
  double plantDelay = 0.0;       ///< s: the force reaches the stage this much later (DESIGN §3.12)
  bool record = true;            ///< store t, r, y, e, u, reset; otherwise only y
  /// The sensor, actuator and computation delay of rig.hpp (ideal by default): y_meas = Q_s(y + n),
  /// the plant receives Q_u(sat(u)) d_c samples later. The recorded u is the command u_cmd, the
  /// controller's output plus the feedforward, before the actuator.
  Rig rig{};
};

struct SimulationResult {
  std::vector<double> t, r, y, e, u;  ///< e is the true error r − y
  std::vector<std::uint8_t> reset;    ///< 1 where the reset fired at that sample
  bool diverged = false;
  std::optional<double> divergenceTime;  ///< s, when the bound was exceeded
  std::size_t resetCount = 0;
};

/// Runs the closed loop over `input.reference.size()` samples.
/// Throws InputError for an invalid plant (see validate), f_s not finite and > 0, a bound not
/// > 0, an invalid controller (validate(Controller): e.g. an improper block), a feedforward / noise vector that is neither empty nor as long as the
/// reference, or a non-finite input sample.
SimulationResult simulateClosedLoop(const Controller& controller, const StageDynamics& plant, double samplingHz,
                                    const SimulationInput& input, const SimulationOptions& options = {});

/// The same into `result`, reusing the storage of its vectors: repeated runs of similar length
/// (a slider being dragged, a benchmark) then allocate nothing. `result` is overwritten entirely.
void simulateClosedLoop(const Controller& controller, const StageDynamics& plant, double samplingHz,
                        const SimulationInput& input, const SimulationOptions& options, SimulationResult& result);

/// The same loop around a controller already in discrete time (discrete_controller.hpp), at its
/// f_s: the way in for an element other than the reset element of a Controller. Throws as
/// simulateClosedLoop, and InputError for blocks of inconsistent sizes or non-finite entries.
SimulationResult simulateClosedLoop(const DiscreteController& controller, const StageDynamics& plant,
                                    const SimulationInput& input, const SimulationOptions& options = {});

namespace detail {
struct LoopKernel;  ///< simulation_loop.hpp
}  // namespace detail

/// The same closed loop advanced block by block, for long runs that must be cancellable or that
/// need only y (the identification sweep). Copies are independent simulators in the same state.
/// Not thread-safe: use one object per thread.
class ClosedLoopSimulator {
 public:
  /// Discretises the loop (see the file comment) with the bound and plant delay of `options`
  /// (`record` does not apply). Throws as simulateClosedLoop.
  ClosedLoopSimulator(const Controller& controller, const StageDynamics& plant, double samplingHz,
                      const SimulationOptions& options = {});
  /// The same around a controller already in discrete time, at its f_s. Throws as the
  /// simulateClosedLoop of a DiscreteController.
  ClosedLoopSimulator(const DiscreteController& controller, const StageDynamics& plant,
                      const SimulationOptions& options = {});
  ClosedLoopSimulator(const ClosedLoopSimulator& other);
  ClosedLoopSimulator& operator=(const ClosedLoopSimulator& other);
  ClosedLoopSimulator(ClosedLoopSimulator&&) noexcept;
  ClosedLoopSimulator& operator=(ClosedLoopSimulator&&) noexcept;
  ~ClosedLoopSimulator();

  /// Advances `count` samples from the current state. `reference`, `feedforward` and `noise` are
  /// either empty (zero) or hold `count` values; `y`, if not empty, holds `count` values and
  /// receives y_k; `resets`, if not empty, holds `count` values and receives 1 where the reset
  /// fired. Returns the number of samples run: less than `count` (and 0 from then on) once the loop
  /// has diverged. Throws InputError on a span of the wrong length or a non-finite value.
  std::size_t advance(std::size_t count, std::span<const double> reference, std::span<const double> feedforward,
                      std::span<const double> noise, std::span<double> y, std::span<std::uint8_t> resets = {});

  /// Back to rest at sample 0 (all states zero, the trigger as if s_{−1} = 0, not diverged).
  void restart();

  double sampleTime() const;
  std::size_t sampleIndex() const;  ///< samples run since the start
  bool diverged() const;
  std::optional<double> divergenceTime() const;  ///< s
  std::size_t resetCount() const;

 private:
  std::unique_ptr<detail::LoopKernel> kernel_;  ///< the discretised loop and its state
};

/// The open-loop response u_r of a reset element alone to a sampled input e_k, with the same
/// discretisation and reset rule as the closed loop (ZOH of its state equation, e_k held).
struct ResetElementResponse {
  std::vector<double> output;       ///< u_r,k = C_R x_r + D_R e_k after any reset at k
  std::vector<std::uint8_t> reset;  ///< 1 where the reset fired
  std::size_t resetCount = 0;
};

/// Throws InputError if f_s is not finite and > 0 or the input holds a non-finite value.
ResetElementResponse simulateResetElement(const ResetElement& element, double samplingHz,
                                          std::span<const double> input);
/// The same with the reset on the sign changes of C_s e (DESIGN §3.13) instead of e: the shaping
/// filter discretised by Tustin, as in the closed loop, the element still driven by e itself.
/// Throws as above, and InputError for an improper C_s.
ResetElementResponse simulateResetElement(const ResetElement& element, double samplingHz,
                                          std::span<const double> input, const TransferFunction& shapingFilter);

}  // namespace resetlab
