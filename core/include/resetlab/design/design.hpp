// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file design.hpp
/// A design: what a `resetlab.design/1` file holds. Plain values in SI units (positions in m,
/// frequencies in Hz as in the file, converted to rad/s where the core computes).
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "resetlab/design/tuning_settings.hpp"
#include "resetlab/plant/plant.hpp"
#include "resetlab/plant/rig.hpp"
#include "resetlab/structures/controller_spec.hpp"

namespace resetlab {

enum class FeedforwardKind { None, Acceleration, Inverse };
const char* toString(FeedforwardKind k);  ///< "none" | "acceleration" | "inverse"

struct TrajectorySpec {
  double amplitude = 400e-9;     ///< m, the triangle wave goes between ±amplitude
  int moves = 4;                 ///< number of 2·amplitude moves after the first one
  double maxVelocity = 10e-6;    ///< m/s
  double maxAcceleration = 1e-3; ///< m/s²
  double maxJerk = 0.25;         ///< m/s³
  double maxSnap = 500.0;        ///< m/s⁴
  double settle = 0.05;          ///< s at rest after the last move: simulated and plotted, in no metric

  bool operator==(const TrajectorySpec&) const = default;
};

struct FeedforwardSpec {
  FeedforwardKind kind = FeedforwardKind::Acceleration;
  double mismatch = 1.0;  ///< the model used by feedforward is the stage times this factor

  bool operator==(const FeedforwardSpec&) const = default;
};

struct NoiseSpec {
  double amplitude = 50e-9;  ///< m, uniform in [−amplitude, amplitude]
  std::uint64_t seed = 1;
  double duration = 1.0;     ///< s
  double window = 0.5;       ///< s, metrics over the last `window` seconds

  bool operator==(const NoiseSpec&) const = default;
};

struct IdentificationSpec {
  double startHz = 10.0;
  double stopHz = 2000.0;
  int points = 40;
  double amplitude = 100e-9;   ///< m, injected sine at the sensor
  double settleTime = 0.2;     ///< s, at least
  int settlePeriods = 20;      ///< and at least this many periods
  int measurePeriods = 10;     ///< whole periods used for the first harmonic

  bool operator==(const IdentificationSpec&) const = default;
};

struct ScenarioSpec {
  TrajectorySpec trajectory;
  FeedforwardSpec feedforward;
  NoiseSpec noise;
  IdentificationSpec identification;
  /// m: a move has settled once |e| stays within ±settleBand (the move-and-settle time, DESIGN §4)
  double settleBand = 10e-9;
  /// The sensor, actuator and computation delay of the rig (DESIGN §3.17; rig.hpp): the keys
  /// sensor.resolution_m, actuator.force_limit_n, actuator.dac_bits, computation_delay_samples,
  /// all off by default.
  Rig rig{};

  bool operator==(const ScenarioSpec&) const = default;
};

struct ProbeSpec {
  double lowHz = 5.0;     ///< tracking index: controller gain here
  double highHz = 1500.0; ///< precision index

  bool operator==(const ProbeSpec&) const = default;
};

struct Design {
  std::string name = "Paper design";
  PlantSpec plant;
  double samplingHz = 20000.0;
  std::vector<ControllerSpec> controllers;
  ScenarioSpec scenario;
  ProbeSpec probes;
  /// The automatic tuner's settings kept with the design (the `tuning` object); none: not kept.
  std::optional<TuningSettings> tuning;

  /// The controller named `name`, or nullptr.
  const ControllerSpec* find(const std::string& name) const;
};

/// Checks ranges and cross references; throws InputError naming the key and the expected value.
void validate(const Design& design);

/// Checks the tuner's `settings` against `design`, naming `key` and the field in the message
/// ("tuning.vary"; with `key` empty, the command line's option: "--vary"):
///  - the controller exists (when named);
///  - each variable is a parameter of its controller's structure (a PID has no γ) and appears once;
///  - the phase margin is not varied together with what it solves (a Reset PID's γ: with γ a
///    number the PM target has no effect);
///  - bounds are given only for varied variables (the defaults of the controller's kind when none
///    are named), are non-empty (low < high) and inside the parameter's range (γ in (−1, 1],
///    f_c ≤ f_s/10, ratios and α > 0, PM in (0°, 180°));
///  - w ∈ [0, 1], budget ∈ [10, 10⁶].
/// Throws InputError.
void validateTuningSettings(const TuningSettings& settings, const Design& design, const std::string& key = "tuning");

}  // namespace resetlab
