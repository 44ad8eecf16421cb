// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file parameters.hpp
/// The parameters of a controller structure: the values a design file holds for one controller
/// (Parameters, by key) and what each one is (ParameterDescriptor: key, symbol, unit, range,
/// default, scale, and how it is read and written). Every front end — the design reader and
/// writer, validation, the tuner, the window's controls and undoable edits, the report — reads a
/// structure's parameters through its descriptors (structure.hpp), never by name in code.
/// Frequencies in Hz and angles in degrees, as in the design file.
#include <Eigen/Dense>
#include <functional>
#include <limits>
#include <map>
#include <optional>
#include <string>
#include <variant>
#include <vector>

#include "resetlab/lti/linear_block.hpp"

namespace resetlab {

struct ControllerSpec;  // controller_spec.hpp

/// "auto": the value is solved by the structure's tuning rule (γ for the phase margin, say).
struct Auto {
  bool operator==(const Auto&) const = default;
};

/// One parameter's value: a number, "auto", a name or choice, a linear block, or a matrix.
using ParameterValue = std::variant<double, Auto, std::string, LinearBlock, Eigen::MatrixXd>;

/// Equal type and equal contents (matrices of the same size and entries).
bool sameValue(const ParameterValue& a, const ParameterValue& b);

/// The values of one controller's parameters, by the design file's key.
class Parameters {
public:
  bool has(const std::string& key) const { return values_.count(key) != 0; }
  /// Throws InputError naming the key if it is absent.
  const ParameterValue& at(const std::string& key) const;
  void set(const std::string& key, ParameterValue value) { values_[key] = std::move(value); }
  void erase(const std::string& key) { values_.erase(key); }

  /// The number at `key`; empty when it is "auto" or absent.
  std::optional<double> number(const std::string& key) const;
  /// The number at `key`; `fallback` when it is "auto" or absent.
  double number(const std::string& key, double fallback) const { return number(key).value_or(fallback); }
  bool isAuto(const std::string& key) const;
  /// The name or choice at `key`; `fallback` when absent.
  std::string text(const std::string& key, const std::string& fallback = {}) const;
  /// The block or matrix at `key`, or null.
  const LinearBlock* block(const std::string& key) const;
  const Eigen::MatrixXd* matrix(const std::string& key) const;

  const std::map<std::string, ParameterValue>& values() const { return values_; }
  bool operator==(const Parameters& other) const;

private:
  std::map<std::string, ParameterValue> values_;
};

/// What kind of value a parameter holds.
enum class ParameterType {
  Number,  ///< a number in its range (or "auto" where allowed)
  Choice,  ///< one of `choices`
  Name,    ///< the name of another controller of the design
  Block,   ///< a linear block (transfer function or state space)
  Matrix,  ///< a matrix (e.g. A_ρ)
};

/// One option of a Choice parameter.
struct ParameterChoice {
  std::string value;  ///< as written in the design file: "before"
  std::string label;  ///< as the window and the report say it: "before Σ_nr (eq. rpid1)"
};

/// A number's valid range; an infinite end is open.
struct ParameterRange {
  double low = -std::numeric_limits<double>::infinity();
  double high = std::numeric_limits<double>::infinity();
  bool lowClosed = false;
  bool highClosed = false;

  bool contains(double v) const;
  /// "> 0", ">= 0", "in (-1, 1]", "in [0, 1]" (the unit appended where given: "in (0, 180) degrees").
  std::string text(const std::string& unit = {}) const;
};

/// Everything a front end needs to know about one parameter of a structure.
struct ParameterDescriptor {
  std::string key;          ///< the design file's key: "alpha"
  std::string symbol;       ///< the paper's symbol, for labels: "α", "ω_c/ω_i"
  std::string unit;         ///< "Hz", "°" or "" (a ratio or factor)
  std::string description;  ///< a sentence or two: what it does, its formula, the paper's value
  ParameterType type = ParameterType::Number;

  // Numbers.
  ParameterRange range;
  bool autoAllowed = false;           ///< "auto" accepted (solved by the tuning rule)
  std::optional<double> defaultValue;  ///< empty: "auto" (with autoAllowed)
  /// The text of the expected value in messages, when the range's own is not what the user reads
  /// ("a number in (-1, 1] or \"auto\""); empty: expectedText() and expectedTypeText() say it.
  std::string expected;
  bool logarithmic = false;   ///< edited on a log scale (slider, tuner)
  double sliderLow = 0.0;     ///< the window's slider range
  double sliderHigh = 1.0;
  int decimals = 2;           ///< shown with this many decimals
  /// The tuner's variable name (`--vary`, tuning.vary): "crossover", "gamma"; empty: not a decision
  /// variable of the tuner.
  std::string tuningName;
  /// The tuner's default bounds from the starting value (and f_s, Hz), when tuningName is set.
  std::function<std::pair<double, double>(double start, double samplingHz)> tuningBounds;
  /// Varying the phase-margin target sets this parameter to "auto" (it is what the target solves).
  bool solvedForPhaseMargin = false;
  /// The parameter whose "auto" this one is the target of (the CgLp's phase, for γ): it has an
  /// effect only while that one is "auto" (the window disables it otherwise).
  std::string targetOf;
  /// The window offers a control for it (numbers and choices); false: it is edited in the design
  /// file (a reference's name, a fixed factor on C_pos).
  bool editable = true;

  // Choices and names.
  std::vector<ParameterChoice> choices;
  std::string defaultText;  ///< the default choice or name

  // Blocks and matrices.
  bool required = false;  ///< must be given (the general chain's R); else absent is its default

  /// How the value is read and written: by default the spec's Parameters at `key`; the loop
  /// targets every structure shares (crossover_hz, phase_margin_deg) are fields of the spec.
  std::function<ParameterValue(const ControllerSpec&)> get;
  std::function<void(ControllerSpec&, const ParameterValue&)> set;

  /// The value in `spec` (its Parameters, or `get`); the default when absent.
  ParameterValue valueIn(const ControllerSpec& spec) const;
  /// Writes `value` into `spec`.
  void assign(ControllerSpec& spec, const ParameterValue& value) const;
  /// The default value (a number, "auto", a choice, or absent for an optional block: monostate
  /// is not a value, so such a descriptor has no default and is not set).
  std::optional<ParameterValue> defaultParameterValue() const;
  /// The expected value in a message about a number out of range ("> 0", "a number in (-1, 1] or
  /// \"auto\"").
  std::string expectedText() const;
  /// The same about a value of the wrong type ("a number", "a number > 0 or \"auto\"").
  std::string expectedTypeText() const;
  /// Whether `value` is one of the choices.
  bool hasChoice(const std::string& value) const;
  /// The label of a choice value (the value itself if unknown).
  std::string choiceLabel(const std::string& value) const;
  /// The symbol with its unit in brackets: "f_c [Hz]", "α".
  std::string labelWithUnit() const;
};

}  // namespace resetlab
