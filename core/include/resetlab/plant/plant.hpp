// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file plant.hpp
/// The Lorentz-actuated precision stage: a mass-spring-damper model P(s) = 1/(m s² + c s + k)
/// from force (N) to position (m), or a measured FRF of it (DESIGN §3.12), either with a delay.
#include <memory>
#include <string>

#include "resetlab/plant/measured_frf.hpp"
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

  /// Equal kind, model, file, points (by value), delay and fit setting.
  bool operator==(const PlantSpec& other) const;
};

/// What the sampled loop simulates: a mass-spring-damper with a transport delay. For a measured
/// stage it is the model fitted to the data (frf_fit.hpp), its delay included.
struct SimulatedStage {
  MassSpringDamper model;
  double delay = 0.0;  ///< s

  bool operator==(const SimulatedStage&) const = default;
};

/// Throws InputError naming the key if the spec cannot be used: the model's values, a delay that is
/// not finite and ≥ 0 (plant.delay_s), a measured kind without data (plant.file).
void validate(const PlantSpec& plant);

}  // namespace resetlab
