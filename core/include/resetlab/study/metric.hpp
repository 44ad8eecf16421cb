// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file metric.hpp
/// What a metric is (DESIGN §2: "a metric is one descriptor in one table that every front end
/// iterates over"): its id, label, unit, decimals and definition, and the function that reads it
/// from a controller of a study; and what it reads. The table itself is metric_table.hpp.
///
/// Values are in the metric's unit, the unit of the design file and the front ends (Hz, °, dB,
/// nm, ms), never rad/s or metres. A value is a number or a verdict, or says why there is none:
/// the quantity does not exist for this loop (no gain margin), it is not a quantity of this
/// controller (the harmonics of a linear loop), it was not computed (a part of the pipeline that
/// was not asked for), or its computation failed (the controller, or the run it reads).
#include <optional>
#include <string>
#include <variant>

#include "resetlab/design/tuning_constraint.hpp"
#include "resetlab/study/study.hpp"

namespace resetlab {

/// How good a verdict is, for colour and for the tuner's conditions (a condition holds when Good).
enum class VerdictTone { Good, Bad, Neutral };

/// What a metric reads for one controller.
struct MetricValue {
  enum class State {
    Number,         ///< `number`, in the metric's unit
    Verdict,        ///< `text`, one of the metric's verdicts ("stable", "certified")
    None,           ///< the quantity does not exist for this loop: no gain margin, no crossover
    NotApplicable,  ///< not a quantity of this controller: the harmonics of a linear loop
    NotComputed,    ///< its part of the pipeline was not asked for, or has not finished
    Failed,         ///< its computation failed: `text` says how in a word, `detail` why
  };
  State state = State::NotComputed;
  double number = 0.0;
  std::string text;                         ///< Verdict: the verdict; Failed: "diverged", "failed", "cannot compute"
  VerdictTone tone = VerdictTone::Neutral;  ///< Verdict
  std::string detail;                       ///< for a tooltip: the rightmost poles, the H_β reason, the run's message

  /// A number; a value that is not finite does not exist (None).
  static MetricValue of(double number);
  static MetricValue verdict(std::string text, VerdictTone tone, std::string detail = {});
  static MetricValue none() { return MetricValue{State::None, 0.0, {}, VerdictTone::Neutral, {}}; }
  static MetricValue notApplicable() { return MetricValue{State::NotApplicable, 0.0, {}, VerdictTone::Neutral, {}}; }
  static MetricValue notComputed() { return MetricValue{State::NotComputed, 0.0, {}, VerdictTone::Neutral, {}}; }
  static MetricValue failed(std::string word, std::string why);

  bool isNumber() const { return state == State::Number; }
  bool isVerdict() const { return state == State::Verdict; }
  /// A verdict whose condition holds (stable, certified, bounded).
  bool holds() const { return isVerdict() && tone == VerdictTone::Good; }
};

enum class MetricKind {
  Number,   ///< a number in `unit`
  Verdict,  ///< one of a few texts ("certified", "not certified", "not checked"): a JSON string
  Flag,     ///< a verdict that holds or not ("stable" / "unstable"): a JSON bool, true when it holds
};

/// One metric. Every field but `read` is text or a constant, so the table is a constant.
struct MetricDescriptor {
  /// The key in `analyze --json` (DESIGN §6.2), a path for a nested key: "tracking.rms_nm".
  const char* id;
  /// As the front ends head its row: "Phase margin". "{low_hz}" and "{high_hz}" stand for the
  /// design's probe frequencies (metricLabel).
  const char* label;
  const char* unit;  ///< "Hz", "°", "dB", "nm", "ms"; "" for a gain, a ratio, a count, a verdict
  MetricKind kind;
  int digits;        ///< decimals shown, or significant digits if `significant`
  bool significant;  ///< digits are significant digits (Kp: 9.24e+05)
  /// The formula, the window and the source in the paper or DESIGN, for tooltips and the report.
  const char* definition;
  StudyPart part;    ///< the part of the pipeline that computes it (StudyRequest)
  const char* none;  ///< what State::None is called: "none", "—" (γ of a linear controller)
  /// The tuner's constraint on it (tuning_constraint.hpp), if it has one.
  std::optional<ConstraintQuantity> constraint;
  bool headline;  ///< one of the paper's Table 1: the report sets it in bold
  /// Reads it for a controller of `study` that could be computed (ControllerResult::ok()).
  MetricValue (*read)(const ControllerResult& controller, const StudyResult& study);
};

/// The label with the probe frequencies of `design`: "|C| at 5 Hz".
std::string metricLabel(const MetricDescriptor& metric, const Design& design);
/// The label and the unit as a row heading: "Phase margin [°]"; the label alone without a unit.
std::string metricHeading(const MetricDescriptor& metric, const Design& design);
/// A number of the metric with its decimals (or significant digits), no unit: "45.00", "9.24e+05".
std::string formatMetricNumber(const MetricDescriptor& metric, double number);
/// A value as plain text, no unit: the number, the verdict, the metric's `none`, "—" where it is
/// not applicable or not computed, the failure's word.
std::string metricText(const MetricDescriptor& metric, const MetricValue& value);
/// A metric's value as `analyze --json` and the Python module write it: a number, a verdict's
/// text, a flag's truth (empty when it was not checked), or empty where there is none, it was not
/// computed or it failed. Not a value at all (nullopt) where it is not a quantity of the controller
/// (the harmonics of a linear loop): the key is left out.
using MetricScalar = std::variant<std::monostate, double, bool, std::string>;
std::optional<MetricScalar> metricScalar(const MetricDescriptor& metric, const MetricValue& value);
/// A text with a unit: "150.0 Hz", "45.00°" (no space before a degree sign), the text alone for "".
std::string withUnit(const std::string& text, const char* unit);

}  // namespace resetlab
