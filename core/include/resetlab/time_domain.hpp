// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file time_domain.hpp
/// The paper's time-domain experiments on a tuned study (DESIGN §3.8–3.10, §4):
///  - tracking: the triangular reference (±400 nm by default) with the design's feedforward and no
///    noise; RMS and max of r − y over everything after the first (0 → +amplitude) move;
///  - noise (precision): r = 0 with seeded uniform measurement noise; RMS and max of r − y over the
///    last `window` seconds;
///  - identification of S and T by sine injection (identification.hpp).
/// Errors are in metres.
#include <optional>
#include <string>

#include "resetlab/identification.hpp"
#include "resetlab/simulation.hpp"
#include "resetlab/study.hpp"
#include "resetlab/trajectory.hpp"

namespace resetlab {

/// Rest appended after the last move of the tracking reference, s.
inline constexpr double kTrackingSettle = 0.05;

enum class SimulationCase { Tracking, Noise };
const char* toString(SimulationCase c);  ///< "tracking" | "noise"
/// Parses "tracking" or "noise"; throws InputError otherwise.
SimulationCase parseSimulationCase(const std::string& name);

/// The tracking reference of a design: triangleWave(trajectory, f_s, kTrackingSettle).
SampledTrajectory trackingReference(const Design& design);

/// Tracking run: reference = trackingReference(design), feedforward per design, no noise.
/// Throws DesignError if the controller could not be tuned (its message), InputError as
/// simulateClosedLoop. A diverged run is returned as such (diverged, truncated).
SimulationResult simulateTracking(const StudyResult& study, const ControllerResult& controller);

/// Noise run: r = 0 for duration·f_s + 1 samples (t from 0 to the duration), noise uniform in
/// [−amplitude, amplitude) from the design's seed. Throws as simulateTracking.
SimulationResult simulateNoise(const StudyResult& study, const ControllerResult& controller);

/// simulateTracking or simulateNoise.
SimulationResult simulate(const StudyResult& study, const ControllerResult& controller, SimulationCase which);

/// The inputs of the tracking and the noise run. They depend on the stage, f_s and the scenario,
/// not on the controllers: one set serves every controller, and every edit of a controller.
struct TimeDomainInputs {
  SimulationInput tracking;      ///< trackingReference(design) with the design's feedforward
  std::size_t firstMoveEnd = 0;  ///< first sample of the tracking metrics (end of the first move)
  SimulationInput noise;         ///< r = 0 with the seeded measurement noise
  Design source;                 ///< the design they were built from (its controllers are dropped)

  /// True if `design` has the same stage, f_s, trajectory, feedforward and noise (amplitude, seed,
  /// duration) as `source`, so that these are its inputs too.
  bool builtFor(const Design& design) const;
};

/// The inputs of `design`'s runs. Throws InputError as simulateTracking and simulateNoise.
TimeDomainInputs timeDomainInputs(const Design& design);

/// The run `which` of one controller on inputs built for the study's design (builtFor), as
/// simulate(study, controller, which) returns it. Throws DesignError if the controller could not
/// be tuned, InputError if the inputs were built for another setup or as simulateClosedLoop.
SimulationResult simulate(const StudyResult& study, const ControllerResult& controller, SimulationCase which,
                          const TimeDomainInputs& inputs);

/// RMS and max of |e| over the samples k ≥ firstMoveEnd. Throws InputError if that range is empty
/// or the run diverged.
ErrorSummary trackingError(const SimulationResult& result, std::size_t firstMoveEnd);

/// RMS and max of |e| over the last `window` seconds: the samples with t ≥ t_last − window.
/// Throws InputError if window is not finite and > 0, the run is empty or diverged.
ErrorSummary settledError(const SimulationResult& result, double window);

/// One run of one controller: its result, or why there is none.
struct RunOutcome {
  std::optional<SimulationResult> result;
  std::string error;  ///< what the simulation threw, when `result` is empty
};

/// simulate(study, controller, which, inputs), with what it throws caught into `error`.
RunOutcome trySimulate(const StudyResult& study, const ControllerResult& controller, SimulationCase which,
                       const TimeDomainInputs& inputs);

/// "reset_a: the tracking simulation diverged at t = 0.1234 s".
std::string divergedMessage(const std::string& controller, SimulationCase which, const SimulationResult& run);

/// The summaries of one controller from its two runs, as addTimeDomain, the window and the report
/// give them. The first of: tracking could not run, tracking diverged, noise could not run, noise
/// diverged, sets c.timeDomainError ("reset_a: …") and leaves both summaries empty; otherwise
/// c.tracking = trackingError(tracking, firstMoveEnd) and c.noise = settledError(noise, window).
/// The noise outcome is not looked at when the tracking run failed.
void summariseRuns(ControllerResult& c, const RunOutcome& tracking, const RunOutcome& noise, std::size_t firstMoveEnd,
                   double window);

/// For every controller that ok(): runs tracking and noise and summarises them (summariseRuns).
/// Controllers run in parallel threads. Throws InputError / DesignError if the inputs themselves
/// cannot be built.
void addTimeDomain(StudyResult& study);

/// Identification of S and T for one controller on the design's grid and settings.
/// Throws DesignError if the controller could not be tuned, InputError as identifyClosedLoop.
IdentificationResult identify(const StudyResult& study, const ControllerResult& controller,
                              const IdentificationOptions& options = {});

}  // namespace resetlab
