// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file tuning_candidate.hpp
/// One candidate of the automatic tuner: the tuned controller with a set of values of its
/// variables, computed by the study pipeline (runStudy with the time domain) and reduced to the
/// numbers the objective and the constraints read. Errors in metres, margins in degrees and dB.
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "resetlab/base/parallel.hpp"
#include "resetlab/study/study.hpp"
#include "resetlab/design/tuning_constraint.hpp"

namespace resetlab {

/// What the pipeline found for one candidate.
struct CandidateMetrics {
  bool tuned = false;     ///< the controller was tuned and analysed (the frequency-domain values)
  /// True if it was tuned and both sampled runs gave their errors (no divergence).
  bool computed = false;
  std::string failure;  ///< why not, when !computed (the pipeline's message)
  double kp = 0.0;
  std::optional<double> gamma;  ///< the γ it was tuned to (Reset PID)
  std::optional<double> phaseMarginDeg;
  std::optional<double> gainMarginDb;
  std::optional<double> bandwidthHz;
  double peakSensitivityDb = 0.0;
  std::optional<double> peakPseudoSensitivityDb;  ///< when a constraint asks for it
  bool baseLinearStable = false;
  HBetaVerdict hBeta = HBetaVerdict::NotChecked;
  ErrorSummary tracking;   ///< RMS and max tracking error, m
  ErrorSummary precision;  ///< RMS and max error under noise, m
};

/// A constraint at a candidate: the quantity's value (in the constraint's unit; 1 or 0 for a
/// condition; empty if the candidate has none, e.g. no crossover for pm) and how far it is from
/// holding (0 when it holds; in the quantity's unit, 1 for a condition).
struct ConstraintValue {
  TuningConstraint constraint;
  std::optional<double> value;
  bool holds = false;
  double violation = 0.0;
};

/// Every constraint at `metrics`. A quantity the candidate does not have (no crossover for pm,
/// no runs for a time-domain error) fails with a violation of 100, except the gain margin (none:
/// the phase never reaches −180°: holds). Nothing holds at a candidate that was not tuned.
std::vector<ConstraintValue> checkConstraints(const std::vector<TuningConstraint>& constraints,
                                              const CandidateMetrics& metrics);

/// Where the tuner reads the peak pseudo-sensitivity: 80 log-spaced frequencies from 4ω_c/15
/// (where N = 15 harmonics are within 0.05 dB, closed_loop_harmonics.hpp) to 10ω_c.
inline constexpr CrossoverBand kPseudoSensitivityBand{4.0 / 15.0, 10.0, 80};

/// The peak pseudo-sensitivity |S_∞| of a computed controller of `study` in dB: its metric
/// harmonics.pseudo_sensitivity_peak_db, the largest of its closed-loop harmonics (the study's,
/// asked on kPseudoSensitivityBand); |S_DF| for a linear controller; empty for a reset controller
/// without harmonics (harmonicsError says why).
std::optional<double> peakPseudoSensitivityDb(const ControllerResult& controller, const StudyResult& study);

/// Evaluates candidates for one controller of one design. Built once per tuning run: it runs the
/// pipeline on the starting design (the tuned controller and the one its gain rule refers to,
/// with their runs), and every candidate then runs it again with that study as `previous`, so the
/// time-domain inputs and the reference controller are shared and only the candidate is
/// computed. Thread-safe: evaluate may be called from many threads at once.
class CandidateEvaluator {
 public:
  /// `pseudoSensitivity`: also compute peakPseudoSensitivityDb. Throws InputError if the design
  /// has no controller `controller`, or its time-domain inputs cannot be built (the tuner needs
  /// the runs).
  CandidateEvaluator(const Design& design, const std::string& controller, bool pseudoSensitivity);

  struct Outcome {
    CandidateMetrics metrics;
    std::shared_ptr<const StudyResult> study;  ///< the pipeline's result
    bool cancelled = false;                    ///< `cancel` stopped it: the metrics mean nothing
  };

  /// The candidate whose tuned controller has `spec` (its name unchanged).
  Outcome evaluate(const ControllerSpec& spec, const CancelFlag* cancel = nullptr) const;
  /// The starting design's controller (computed once, by the constructor).
  const Outcome& start() const { return start_; }
  /// The whole design with the tuned controller's spec replaced by `spec`.
  Design designWith(const ControllerSpec& spec) const;

 private:
  Outcome outcomeOf(std::shared_ptr<const StudyResult> study) const;

  Design design_;   // the whole design
  Design reduced_;  // the tuned controller and its reference only
  std::string name_;
  bool pseudoSensitivity_ = false;
  StudyRequest request_;
  Outcome start_;
};

}  // namespace resetlab
