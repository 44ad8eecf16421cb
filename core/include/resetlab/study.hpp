// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file study.hpp
/// A study runs a design end to end: tune → analyse (DF, margins, stability) → simulate. It
/// returns plain values; nothing here draws or prints.
#include <atomic>
#include <optional>
#include <string>
#include <vector>

#include "resetlab/design.hpp"
#include "resetlab/loop_metrics.hpp"
#include "resetlab/stability.hpp"

namespace resetlab {

/// RMS and maximum of |r − y| over a window, metres.
struct ErrorSummary {
  double rms = 0.0;
  double max = 0.0;
};

struct ControllerResult {
  ControllerSpec spec;
  std::optional<std::string> error;  ///< set when the controller cannot be computed (DesignError)
  Controller controller;
  double crossover = 0.0;            ///< design crossover ω_c (rad/s)
  double kp = 0.0;
  std::optional<double> gamma;       ///< γ (Reset PID)
  std::optional<PidParameters> pid;
  std::optional<ResetPidParameters> resetPid;
  LoopMetrics metrics;
  StabilityReport stability;
  std::optional<ErrorSummary> tracking;       ///< filled by addTimeDomain
  std::optional<ErrorSummary> noise;          ///< filled by addTimeDomain
  std::optional<std::string> timeDomainError; ///< e.g. the simulation diverged at t = …

  bool ok() const { return !error.has_value(); }
};

struct StudyResult {
  Design design;
  TransferFunction plant;
  std::vector<ControllerResult> controllers;

  const ControllerResult* find(const std::string& name) const;
};

/// The metric probes of a design (grid and gain probes), rad/s.
MetricProbes probesOf(const Design& design);

/// Tunes every controller of the design and analyses it in the frequency domain. A controller that
/// cannot be computed carries its message in `error`; the others are still analysed.
/// Throws InputError for an invalid design.
StudyResult tuneAndAnalyse(const Design& design);

/// The same, reusing from `previous` (a study of an earlier version of the design) every
/// controller whose spec, stage, f_s and probes are unchanged; a controller that refers to another
/// (B matching the PID's HF gain) only if that one is reused too. The result equals
/// tuneAndAnalyse(design), with the time-domain summaries empty. Moving one slider then retunes
/// one controller instead of all of them.
StudyResult tuneAndAnalyse(const Design& design, const StudyResult& previous);

/// Tunes one controller of the design (throws DesignError if infeasible). Uses already-tuned
/// results in `study` for controllers this one refers to.
ControllerResult tuneController(const Design& design, const ControllerSpec& spec, const StudyResult& study);

}  // namespace resetlab
