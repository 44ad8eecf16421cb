// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file tuning_problem.hpp
/// A tuning problem resolved against its design: the controller's starting spec, the variables
/// with their bounds, the objective and the constraints, every default filled in. The variables are
/// parameters of the controller's structure (their descriptors, parameters.hpp). The search works
/// in the unit cube: each variable maps [0, 1] onto its bounds, linearly or, for the parameters
/// whose descriptor says so (f_c and the ratios: scale parameters, whose octaves matter),
/// logarithmically.
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "resetlab/design/design.hpp"
#include "resetlab/design/tuning_settings.hpp"

namespace resetlab {

/// One decision variable with its bounds.
struct TuningVariableRange {
  TuningVariable variable;
  double low = 0.0;
  double high = 0.0;
  double start = 0.0;        ///< its value in the starting design (may lie outside the bounds)
  bool logarithmic = false;  ///< mapped to the unit interval in log scale

  /// The value at u ∈ [0, 1] (u is clamped): low at 0, high at 1.
  double fromUnit(double u) const;
  /// The u of `value`, clamped into [0, 1].
  double toUnit(double value) const;
};

struct TuningProblem {
  /// The settings with the defaults filled in: the variables, the bounds of each and the
  /// constraints are never empty here.
  TuningSettings settings;
  ControllerSpec start;       ///< the tuned controller's spec in the starting design
  std::string reference;      ///< the controller its gain rule refers to (empty: none)
  std::vector<TuningVariableRange> variables;  ///< in the order of settings.vary

  /// `start` with `values` (one per variable, in its unit) applied. A varied γ is written as
  /// that number; a varied phase margin makes what it solves "auto" (a Reset PID's γ).
  ControllerSpec specAt(std::span<const double> values) const;
  /// The starting values, clamped into the bounds.
  std::vector<double> startInBounds() const;
  /// True if a constraint needs the pseudo-sensitivity |S_∞| (peak_s_inf_db).
  bool needsPseudoSensitivity() const;
};

/// The bounds a variable gets when none are given, around the starting spec (its descriptor's
/// tuningBounds): γ in [−0.9, 0.9]; α in [0.3, 2]; f_c from half to twice the start (at most
/// f_s/10); each ratio from half to twice the start; the phase margin in [30°, 70°]. Each range
/// is widened to hold the start. Throws InputError if the structure has no such variable.
VariableBounds defaultBounds(const TuningVariable& v, const ControllerSpec& spec, const Design& design);

/// Resolves `settings` against `design` (validateTuningSettings first) and fills in the
/// defaults. `startGamma` is the γ the starting design's controller was tuned to: the start of a
/// varied γ when the spec says "auto" (empty if it could not be tuned: it then starts at 0, or
/// the nearest bound). Throws InputError, also when no controller is named.
TuningProblem resolveTuningProblem(const Design& design, const TuningSettings& settings,
                                   std::optional<double> startGamma);

}  // namespace resetlab
