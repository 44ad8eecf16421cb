// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file design.hpp
/// A design: what a `resetlab.design/1` file holds. Plain values in SI units (positions in m,
/// frequencies in Hz as in the file, converted to rad/s where the core computes).
#include <cstdint>
#include <optional>
#include <string>
#include <variant>
#include <vector>

#include "resetlab/reset/controller.hpp"
#include "resetlab/plant/plant.hpp"
#include "resetlab/structures/tuning.hpp"
#include "resetlab/design/tuning_settings.hpp"

namespace resetlab {

/// How a Reset PID's Kp is chosen.
enum class GainRule {
  Crossover,               ///< |L_DF(jω_c)| = 1 at the given crossover (Controllers A and B)
  MatchHighFrequencyGain,  ///< the paper's theoretical rule for B: raise Kp to the reference's HF gain
};

/// A linear block of the general chain as the design file gives it: a transfer function
/// {"num", "den"} or a SISO state-space system {"A", "B", "C", "D"}.
using LinearBlock = std::variant<TransferFunction, StateSpace>;

/// The transfer function of a block (tf of a state-space one).
TransferFunction transferFunctionOf(const LinearBlock& block);

/// The blocks of the general chain (kind `reset`, DESIGN §3.13). Absent blocks are C_pre = 1,
/// C_par = 0, C_pos = 1.
struct ResetStructureSpec {
  std::optional<LinearBlock> pre;       ///< C_pre
  LinearBlock reset;                    ///< R: its states are those of the state-space form given,
                                        ///< or of ss() of the transfer function given
  std::optional<Eigen::MatrixXd> aRho;  ///< A_ρ; empty: γI with the controller's γ
  std::optional<LinearBlock> parallel;  ///< C_par
  std::optional<LinearBlock> post;      ///< C_pos (the gain Kp multiplies it)

  bool operator==(const ResetStructureSpec& other) const;
};

/// R of a structure: its state-space form with A_ρ (γI when `aRho` is empty). Throws InputError
/// for inconsistent dimensions.
ResetElement resetElementOf(const ResetStructureSpec& s, double gamma);
/// The chain of a structure with R's A_ρ as resetElementOf and Kp = 1.
Controller controllerOf(const ResetStructureSpec& s, double gamma);

/// One controller of a design, by its tuning rule.
struct ControllerSpec {
  std::string name;                  ///< identifier used on the command line ("pid", "reset_a")
  std::string label;                 ///< shown in plots and reports ("Reset PID A")
  ControllerKind kind = ControllerKind::Pid;
  double crossoverHz = 150.0;        ///< f_c
  double phaseMarginDeg = 45.0;      ///< target PM
  TuningRatios ratios;
  double alpha = 0.7;                ///< α (Reset PID; the CgLp's GFORE corner αω_r)
  std::optional<double> gamma;       ///< γ (reset_pid, cglp, clegg, reset); empty = "auto": solved
                                     ///< for the PM (the CgLp's phase for cglp; clegg needs a number)
  GainRule gainRule = GainRule::Crossover;
  std::string reference;             ///< for MatchHighFrequencyGain: the PID controller's name

  // The structures of DESIGN §3.13.
  std::optional<TransferFunction> shapingFilter;  ///< C_s in R's trigger (every kind with an R)
  ResetPlacement placement = ResetPlacement::BeforeLinearPart;  ///< reset_pid: Σ_r before or after Σ_nr
  double cglpPhaseDeg = 20.0;        ///< cglp: the CgLp's phase at ω_c that γ "auto" is solved for
  double resetRatio = 5.0;           ///< cglp: ω_c/ω_r
  double tamingRatio = 10.0;         ///< cglp: ω_t/ω_c of the CgLp's lead
  double pciWeight = 0.5;            ///< pci: p, the weight of the Clegg path
  std::optional<ResetStructureSpec> structure;  ///< reset: the blocks of the chain
  std::optional<double> kp;          ///< reset: a fixed gain on C_pos; empty: "auto" (crossover)

  /// The label, or the name when it has none: how every front end names the controller.
  const std::string& labelOrName() const { return label.empty() ? name : label; }
  bool operator==(const ControllerSpec&) const = default;
};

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
///  - each variable applies to its kind (a PID has no γ, α or derivative ratio) and appears once;
///  - γ and the phase margin are not varied together (with γ a number the PM target has no
///    effect);
///  - bounds are given only for varied variables (the defaults of the controller's kind when none
///    are named), are non-empty (low < high) and inside the variable's range (γ in (−1, 1],
///    f_c ≤ f_s/10, ratios and α > 0, PM in (0°, 180°));
///  - w ∈ [0, 1], budget ∈ [10, 10⁶].
/// Throws InputError.
void validateTuningSettings(const TuningSettings& settings, const Design& design, const std::string& key = "tuning");

}  // namespace resetlab
