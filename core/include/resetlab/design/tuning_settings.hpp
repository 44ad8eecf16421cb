// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file tuning_settings.hpp
/// What the automatic tuner is asked to do (DESIGN §3.15): which controller, which of its design
/// parameters vary and within which bounds, the objective, the constraints, the seed and the
/// budget. A design file may hold these as its `tuning` object; the command line overrides them.
/// Units as in the design file: the crossover in Hz, the phase margin in degrees.
#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "resetlab/design/tuning_constraint.hpp"
#include "resetlab/structures/controller_spec.hpp"
#include "resetlab/structures/parameters.hpp"

namespace resetlab {

/// A design parameter of one controller the tuner may vary: the tuner name of a parameter of its
/// structure (ParameterDescriptor::tuningName: "gamma", "alpha", "crossover", "integrator_ratio",
/// "derivative_ratio", "lowpass_ratio", "phase_margin", …).
using TuningVariable = std::string;

/// Checks a name against every structure's tuner names; throws InputError listing them.
TuningVariable parseTuningVariable(const std::string& name);
/// Parses a comma-separated list ("gamma,alpha"); throws InputError for an unknown or repeated
/// name, or an empty list.
std::vector<TuningVariable> parseTuningVariables(const std::string& list);
/// The descriptor of `v` in the structure `kind`, or (empty kind) in the first structure that has
/// it; null if none has it.
const ParameterDescriptor* tuningParameter(const TuningVariable& v, const std::string& kind = {});
/// Its unit ("Hz", "°", or "" for a ratio or factor) and symbol ("f_c"), from tuningParameter.
std::string unitOf(const TuningVariable& v);
std::string symbolOf(const TuningVariable& v);

/// Bounds of one variable, low < high.
struct VariableBounds {
  double low = 0.0;
  double high = 0.0;

  bool operator==(const VariableBounds&) const = default;
};

enum class TuningObjective {
  Tracking,   ///< RMS tracking error of the sampled tracking run
  Precision,  ///< RMS (or max) error of the sampled run under measurement noise
  Weighted,   ///< w·tracking/tracking₀ + (1 − w)·precision/precision₀, normalised by the start
};
const char* toString(TuningObjective o);  ///< "tracking" | "precision" | "weighted"
/// Parses toString's names; throws InputError.
TuningObjective parseTuningObjective(const std::string& name);

enum class PrecisionMeasure { Rms, Max };
const char* toString(PrecisionMeasure m);  ///< "rms" | "max"
/// Parses toString's names; throws InputError.
PrecisionMeasure parsePrecisionMeasure(const std::string& name);

/// A tuning problem as a user states it. Empty lists take the defaults when the problem is
/// resolved (tuning_problem.hpp): the variables γ, α, f_c for a Reset PID (f_c and the PM for a
/// PID), bounds around the starting design, and the constraints pm>=40, peak_s_db<=6.
struct TuningSettings {
  std::string controller;  ///< the controller to tune (empty: to be named on the command line)
  TuningObjective objective = TuningObjective::Weighted;
  PrecisionMeasure precision = PrecisionMeasure::Rms;
  double trackingWeight = 0.5;  ///< w of the weighted objective, in [0, 1]
  std::vector<TuningVariable> vary;
  std::map<TuningVariable, VariableBounds> bounds;  ///< for varied variables only
  std::vector<TuningConstraint> constraints;
  std::uint64_t seed = 1;
  int budget = 3000;  ///< candidate evaluations, the starting design's included

  bool operator==(const TuningSettings&) const = default;
};

/// The variables varied when none are named, its structure's (StructureInfo): γ, α and f_c for a
/// Reset PID; f_c and the phase margin for a PID.
std::vector<TuningVariable> defaultVariables(const ControllerSpec& spec);

}  // namespace resetlab
