// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file plant.hpp
/// The Lorentz-actuated precision stage: a mass-spring-damper model P(s) = 1/(m s² + c s + k)
/// from force (N) to position (m), or a measured FRF of it (DESIGN §3.12), either with a delay.
#include <memory>
#include <string>

#include <optional>

#include "resetlab/plant/measured_frf.hpp"
#include "resetlab/lti/linear_block.hpp"
#include "resetlab/lti/state_space.hpp"
#include "resetlab/lti/transfer_function.hpp"

namespace resetlab {

struct MassSpringDamper {
  double mass = 1.759;        ///< m, kg
  double damping = 24.52;     ///< c, N·s/m
  double stiffness = 2.137e5; ///< k, N/m

  TransferFunction transferFunction() const { return tf({1.0}, {mass, damping, stiffness}); }
  /// Undamped natural frequency √(k/m), rad/s.
  double naturalFrequency() const;
  /// ζ = c / (2√(km)).
  double dampingRatio() const;

  bool operator==(const MassSpringDamper&) const = default;
};

/// The default stage of DESIGN §4: a fitted stand-in (the paper gives no numbers) chosen so that
/// the paper's tuning rules return its gains. Resonance 55.5 Hz, ζ = 0.02.
MassSpringDamper defaultStage();
/// True if `plant` is exactly the default stage (what the window and the reports label a fitted
/// stand-in).
bool isDefaultStage(const MassSpringDamper& plant);

/// Throws InputError naming the field if m, c or k is not usable (m > 0, c ≥ 0, k ≥ 0, finite).
void validate(const MassSpringDamper& plant);

/// What the frequency analysis designs on.
enum class PlantKind {
  MassSpringDamper,  ///< the model's transfer function
  MeasuredFrf,       ///< the measured FRF, interpolated between its points
};
const char* toString(PlantKind kind);  ///< "mass_spring_damper" | "frf", as the design file names them

/// What the time domain of a measured stage runs on (DESIGN §3.17).
enum class TimeDomainModel {
  FullOrder,         ///< the vector-fitted full-order model (vector_fit.hpp): the default
  MassSpringDamper,  ///< the mass-spring-damper fit (frf_fit.hpp)
  Given,             ///< the design file's own model (PlantSpec::givenModel)
};

/// The stage of a design, as its file gives it (DESIGN §6.3).
struct PlantSpec {
  PlantKind kind = PlantKind::MassSpringDamper;
  MassSpringDamper model;  ///< the model: the stage itself for kind MassSpringDamper
  /// The measured FRF's file, an absolute path once read (required for kind MeasuredFrf; a model
  /// may keep the file it was fitted to), and its points.
  std::string frfFile;
  std::shared_ptr<const MeasuredFrf> frf;
  double delay = 0.0;     ///< τ, s, on any kind: P(s)·e^{−sτ} (for data: added to what they hold)
  bool fitDelay = true;   ///< MeasuredFrf: the time-domain model fits a delay of its own as well
  /// MeasuredFrf: the time domain's model (plant.model_order, plant.model), its order (empty:
  /// "auto", the lowest meeting the target) and the band error target (plant.model_error_db).
  TimeDomainModel timeDomainModel = TimeDomainModel::FullOrder;
  std::optional<int> modelOrder;
  double modelErrorDb = 0.5;
  /// TimeDomainModel::Given: the stage's dynamics without the delay (plant.model: a strictly
  /// proper SISO transfer function or state space), and the delay that goes with it.
  std::shared_ptr<const LinearBlock> givenModel;
  double givenModelDelay = 0.0;  ///< s (plant.model.delay_s), added to plant.delay_s

  /// Equal kind, model, file, points (by value), delay and fit setting.
  bool operator==(const PlantSpec& other) const;
};

/// The dynamics the sampled loop advances (simulation.hpp): the mass-spring-damper, or a
/// strictly proper SISO state space (a full-order model), which then replaces it.
struct StageDynamics {
  StageDynamics(const MassSpringDamper& model) : massSpringDamper(model) {}  // NOLINT(google-explicit-constructor): a model is a plant
  StageDynamics(std::shared_ptr<const StateSpace> model) : stateSpace(std::move(model)) {}  // NOLINT(google-explicit-constructor)

  MassSpringDamper massSpringDamper;
  std::shared_ptr<const StateSpace> stateSpace;  ///< when set, the loop runs this one

  /// G(s) without the delay.
  TransferFunction transferFunction() const;
};

/// What the sampled loop simulates: a mass-spring-damper with a transport delay. For a measured
/// stage it is the full-order model fitted to the data (vector_fit.hpp), its delay included,
/// with the mass-spring-damper fit (frf_fit.hpp) kept for the feedforward and the labels.
struct SimulatedStage {
  MassSpringDamper model;  ///< the dynamics unless `fullOrder` is set; always the feedforward's m̂, ĉ, k̂
  double delay = 0.0;      ///< s
  /// The full-order dynamics without the delay (null: the mass-spring-damper runs).
  std::shared_ptr<const StateSpace> fullOrder;

  /// P̂(jω) = G(jω)·e^{−jωτ} of what the loop advances, ω in rad/s.
  Complex at(double omega) const;
  /// What the loop advances: `fullOrder` if set, else `model`.
  StageDynamics dynamics() const { return fullOrder ? StageDynamics(fullOrder) : StageDynamics(model); }
  /// Equal model, delay and full-order dynamics (by value).
  bool operator==(const SimulatedStage& other) const;
};

/// The state space the sampled loop runs for a given model (plant.model): a transfer function
/// with simple poles in the block form of PoleResidueModel (each mode's share of the position),
/// otherwise ss(); a state space as given. Throws InputError naming plant.model if it is not
/// SISO, finite and strictly proper.
StateSpace stageStateSpace(const LinearBlock& model);

/// Throws InputError naming the key if the spec cannot be used: the model's values, a delay that is
/// not finite and ≥ 0 (plant.delay_s), a measured kind without data (plant.file), a model order
/// outside 1–30 (plant.model_order), an error target not > 0 (plant.model_error_db), a given
/// model that stageStateSpace refuses (plant.model).
void validate(const PlantSpec& plant);

}  // namespace resetlab
