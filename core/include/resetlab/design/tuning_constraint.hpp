// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file tuning_constraint.hpp
/// The constraints of the automatic tuner (DESIGN §3.15) and the expressions that name them on
/// the command line and in a design's `tuning` object. An expression is either a bound on a
/// quantity, `QUANTITY>=NUMBER` or `QUANTITY<=NUMBER` (spaces allowed around the parts), or a
/// condition written alone:
///
///   pm                  phase margin of the DF loop, degrees (none without a crossover: fails)
///   gm_db               gain margin, dB (a loop that never reaches −180° has none: holds)
///   peak_s_db           peak |S_DF|, dB
///   peak_s_inf_db       peak pseudo-sensitivity |S_∞|, dB (DESIGN §3.11)
///   bandwidth_hz        first frequency where |T_DF| < −3 dB, Hz
///   tracking_rms_nm     RMS tracking error of the sampled run, nm (also tracking_max_nm)
///   precision_rms_nm    RMS error under measurement noise, nm (also precision_max_nm)
///   no_divergence       both sampled runs stay bounded
///   base_linear_stable  the base linear closed loop (γ = 1) is Hurwitz
///   h_beta              the H_β condition certifies the reset loop (DESIGN §3.7)
///
/// no_divergence always holds at a candidate the tuner accepts: a diverged run has no error to
/// optimise. Naming it only lists it among the reported constraints.
#include <string>
#include <vector>

namespace resetlab {

enum class ConstraintQuantity {
  PhaseMargin,
  GainMargin,
  PeakSensitivity,
  PeakPseudoSensitivity,
  Bandwidth,
  TrackingRms,
  TrackingMax,
  PrecisionRms,
  PrecisionMax,
  NoDivergence,
  BaseLinearStable,
  HBeta,
};

enum class ConstraintSense {
  AtLeast,  ///< QUANTITY >= limit
  AtMost,   ///< QUANTITY <= limit
  Holds,    ///< a condition: it must hold
};

/// One constraint of a tuning problem.
struct TuningConstraint {
  ConstraintQuantity quantity = ConstraintQuantity::PhaseMargin;
  ConstraintSense sense = ConstraintSense::AtLeast;
  double limit = 0.0;  ///< in the quantity's unit; 0 for a condition

  bool operator==(const TuningConstraint&) const = default;
};

/// The expression's name of a quantity ("pm", "peak_s_db", "h_beta"). Its unit and its value are
/// those of the metric that carries it (metricOf in metric_table.hpp).
const char* quantityName(ConstraintQuantity q);
/// True for the conditions written alone (no_divergence, base_linear_stable, h_beta).
bool isCondition(ConstraintQuantity q);

/// Parses one expression. Throws InputError naming the expression and what was expected, e.g.
/// "constraint 'pm>40': expected '>=' or '<=' after 'pm'".
TuningConstraint parseConstraint(const std::string& expression);
/// The canonical expression ("pm>=40", "h_beta"); parseConstraint reads it back to the same value.
std::string toString(const TuningConstraint& c);

/// The constraints of a tuning problem that names none: pm>=40 and peak_s_db<=6.
std::vector<TuningConstraint> defaultConstraints();

}  // namespace resetlab
