// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file study.hpp
/// The one study pipeline of ResetLab. runStudy takes a design and a request and runs, in order,
/// the steps the request asks for:
///
///   the stage: P(jω), and the model the time domain simulates (a fit for measured data) — always
///   → tune and analyse (DF, margins, stability)  — always
///   → frequency responses on the figures' grid  — StudyRequest::responses
///   → closed-loop harmonics, pseudo-sensitivity — StudyRequest::harmonics
///   → time domain: tracking and noise runs      — StudyRequest::timeDomain
///   → identification of S and T                 — StudyRequest::identification
///   → design landscape of one Reset PID         — StudyRequest::landscape
///
/// The command line, the window and the report all ask this function, so they show the same
/// numbers. The result is a plain value, shared read-only (std::shared_ptr<const StudyResult>);
/// its large parts (runs, sweeps, responses) are shared with the previous result when an edit
/// left them unchanged. Nothing here draws or prints.
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "resetlab/design/design.hpp"
#include "resetlab/plant/frf_fit.hpp"
#include "resetlab/plant/vector_fit.hpp"
#include "resetlab/simulation/identification.hpp"
#include "resetlab/study/landscape_grid.hpp"
#include "resetlab/lti/loop_metrics.hpp"
#include "resetlab/base/parallel.hpp"
#include "resetlab/plant/plant_response.hpp"
#include "resetlab/stability/stability.hpp"
#include "resetlab/structures/structure.hpp"
#include "resetlab/structures/structures.hpp"
#include "resetlab/simulation/time_domain.hpp"

namespace resetlab {

struct ClosedLoopHarmonics;  // closed_loop_harmonics.hpp
struct ControllerResponses;  // controller_responses.hpp
struct DesignLandscape;      // design_landscape.hpp
class LandscapeCache;        // landscape_cache.hpp

/// Everything the pipeline found for one controller of the design.
struct ControllerResult {
  ControllerSpec spec;
  std::optional<std::string> error;  ///< set when the controller cannot be computed (DesignError)

  // Tuning and frequency analysis (always).
  Controller controller;
  double crossover = 0.0;            ///< design crossover ω_c (rad/s)
  double kp = 0.0;                   ///< Kp (for kind reset: the factor on C_pos)
  std::optional<double> gamma;       ///< γ where the structure has one (not pid, pci, or reset with A_ρ)
  /// What the structure's rule found (its corners in Hz, α, p …): `analyze --json`'s `parameters`.
  std::vector<TunedValue> tunedValues;
  ChainLabels chainLabels;           ///< what the blocks of `controller` are in its structure
  ControllerLead lead;               ///< the block that supplies its phase lead (Fig. 6)
  std::string gainRule;              ///< how its gain was set ("|L_DF(jω_c)| = 1", "fixed", …)
  std::map<std::string, double> solved;  ///< what the rule solved for "auto" parameters, by key
  LoopMetrics metrics;
  StabilityReport stability;

  // Frequency responses on the figures' grid (StudyRequest::responses).
  std::shared_ptr<const ControllerResponses> responses;

  // Closed-loop harmonics (StudyRequest::harmonics), for a controller with a reset element.
  std::shared_ptr<const ClosedLoopHarmonics> harmonics;
  std::optional<std::string> harmonicsError;  ///< e.g. a harmonic beyond a measured stage's data

  // Time domain (StudyRequest::timeDomain): the runs (diverged ones up to the divergence) and
  // their summaries, or why there are none.
  std::shared_ptr<const SimulationResult> trackingRun;
  std::shared_ptr<const SimulationResult> noiseRun;
  std::optional<ErrorSummary> tracking;
  std::optional<ErrorSummary> noise;
  std::optional<std::string> timeDomainError;  ///< e.g. "reset_a: the tracking simulation diverged at t = …"

  // Identification (StudyRequest::identification).
  std::shared_ptr<const IdentificationResult> identification;
  std::optional<std::string> identificationError;

  bool ok() const { return !error.has_value(); }
  /// True if both were tuned to the same controller (same kind, tuned values and chain).
  bool sameTuning(const ControllerResult& other) const;
};

struct StudyResult {
  Design design;
  PlantResponse plant;  ///< the stage the frequency analysis designs on: model or measured data, delay included
  /// What the sampled loop simulates: the model, or for measured data the fit below (absent when
  /// the fit failed: see stageError).
  std::optional<SimulatedStage> simulated;
  std::optional<MassSpringDamperFit> fit;   ///< a measured stage's mass-spring-damper fit
  /// A measured stage's full-order model (DESIGN §3.17), when the time domain runs on it (the
  /// default; plant.model_order).
  std::optional<FullOrderFit> fullOrderFit;
  std::optional<std::string> stageError;    ///< why there is no model to simulate
  std::vector<ControllerResult> controllers;  ///< in the design's order
  /// The inputs the runs were driven with (null when no run was asked for, or they could not be
  /// built: see inputsError).
  std::shared_ptr<const TimeDomainInputs> inputs;
  std::optional<std::string> inputsError;  ///< why the time-domain inputs could not be built
  std::shared_ptr<const DesignLandscape> landscape;
  std::optional<std::string> landscapeError;
  bool cancelled = false;  ///< the request's cancel flag stopped it: later parts are missing

  const ControllerResult* find(const std::string& name) const;
};

/// The steps of the pipeline, in order.
enum class StudyPart { Tuning, Responses, Harmonics, TimeDomain, Identification, Landscape };

/// The harmonics' default grid: this many log-spaced frequencies over the figures' range
/// (controller_responses.hpp), and the highest odd order.
inline constexpr int kHarmonicPoints = 200;
inline constexpr int kHarmonicOrder = 15;

/// The (γ, α) landscape of one Reset PID of the design (design_landscape.hpp).
struct LandscapeRequest {
  std::string controller;  ///< empty: the first Reset PID that could be tuned
  LandscapeGridSpec grid;
  bool tracking = true;    ///< also simulate the tracking run at every point
};

/// `points` log-spaced frequencies from `fromRatio`·ω_c to `toRatio`·ω_c, ω_c a controller's
/// crossover (its measured one, else its design target).
struct CrossoverBand {
  double fromRatio = 0.0;
  double toRatio = 0.0;
  int points = 0;
};

/// What a caller asks of runStudy. Tuning and the loop analysis always run.
struct StudyRequest {
  bool responses = false;       ///< the figures' frequency responses of every controller
  /// The closed-loop harmonics of every reset controller (HOSISFs, |S_∞|, σ₂, predicted resets).
  bool harmonics = false;
  int harmonicOrder = kHarmonicOrder;  ///< N: the odd orders 1, 3, …, N
  /// The harmonics' frequencies (Hz) instead of the default grid.
  std::optional<std::vector<double>> harmonicsHz;
  /// Or a band around each controller's own crossover ω_c instead (the tuner's |S_∞|).
  std::optional<CrossoverBand> harmonicsBand;
  bool timeDomain = false;      ///< the tracking and noise runs and their summaries
  bool identification = false;  ///< the identification sweep of S and T
  /// The identification frequencies (Hz) instead of the design's grid.
  std::optional<std::vector<double>> identificationHz;
  std::optional<LandscapeRequest> landscape;
  /// The controllers that get responses, runs and identification (empty: all of them).
  std::vector<std::string> only;

  /// An earlier result of the same pipeline, for an earlier version of the design: every part
  /// whose inputs are unchanged is taken from it instead of recomputed (a controller whose spec,
  /// stage, f_s and probes are the same keeps its tuning; one that refers to another, B matching
  /// the PID's HF gain, only if that one is kept too; a controller tuned the same keeps its
  /// responses, its runs when the stage and scenario are the same, and its identification when
  /// the identification settings are the same). It must outlive the call.
  const StudyResult* previous = nullptr;
  /// Landscapes computed before (a window keeps one across edits); null: none kept.
  LandscapeCache* landscapeCache = nullptr;
  /// Checked between steps and inside the long ones; when set, runStudy returns what it has with
  /// `cancelled` set.
  const CancelFlag* cancel = nullptr;

  /// Called on the calling thread after each part, with the result so far (the same value the
  /// final result starts from; later parts are absent). The pipeline goes on when it returns.
  std::function<void(StudyPart, const std::shared_ptr<const StudyResult>&)> partDone;
  /// Called for every identified point as it finishes (from the pipeline's threads, one call at a
  /// time), also for the points taken from `previous`.
  std::function<void(const std::string& controller, const IdentificationPoint&)> identificationPoint;
  /// Called as the landscape's points finish (from the pipeline's threads, one call at a time).
  std::function<void(std::size_t finished, std::size_t total)> landscapeProgress;
};

/// Runs the pipeline on `design` (DESIGN §2). A controller that cannot be computed carries its
/// message in `error` and the others go on; a failed run, sweep or landscape carries its message
/// likewise. Throws InputError for an invalid design, or a request that names a controller the
/// design does not have.
std::shared_ptr<const StudyResult> runStudy(const Design& design, const StudyRequest& request = {});

/// The metric probes of a design (grid and gain probes), rad/s, the grid inside the frequencies the
/// stage is known at (a measured stage's data).
MetricProbes probesOf(const Design& design, const PlantResponse& plant);

/// The band a measured stage's fit is weighted towards: from half the lowest design crossover to
/// twice the highest (Hz).
std::pair<double, double> fitBandHz(const Design& design);

}  // namespace resetlab
