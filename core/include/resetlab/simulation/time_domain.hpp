// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file time_domain.hpp
/// The paper's time-domain experiments on the sampled loop (DESIGN §3.8–3.10, §4), and the one
/// rule that turns their runs into the numbers every front end shows:
///  - tracking: the triangular reference (±400 nm by default) with the design's feedforward and no
///    noise; RMS and max of r − y from the end of the first (0 → +amplitude) move to the end of the
///    last move. The rest after it (trajectory.settle_s) is simulated and plotted, but is in
///    neither figure;
///  - noise (precision): r = 0 with seeded uniform measurement noise; RMS and max of r − y over
///    the last `window` seconds.
/// Errors are in metres.
#include <optional>
#include <string>
#include <vector>

#include "resetlab/reset/controller.hpp"
#include "resetlab/design/design.hpp"
#include "resetlab/simulation/simulation.hpp"

namespace resetlab {

enum class SimulationCase { Tracking, Noise };
const char* toString(SimulationCase c);  ///< "tracking" | "noise"
/// Parses "tracking" or "noise"; throws InputError otherwise.
SimulationCase parseSimulationCase(const std::string& name);

/// RMS and maximum of |r − y| over a window, metres.
struct ErrorSummary {
  double rms = 0.0;
  double max = 0.0;

  bool operator==(const ErrorSummary&) const = default;
};

/// The inputs of the tracking and the noise run. They depend on the stage, f_s and the scenario,
/// not on the controllers: one set serves every controller, and every edit of a controller.
struct TimeDomainInputs {
  SimulatedStage stage;          ///< the stage the runs simulate (the design's model, or a fit)
  SimulationInput tracking;      ///< triangleWave(trajectory, f_s) with the design's feedforward
  std::size_t firstMoveEnd = 0;  ///< first sample of the tracking metrics (end of the first move)
  std::size_t lastMoveEnd = 0;   ///< last sample of the tracking metrics (end of the last move)
  std::vector<std::size_t> moveStarts;  ///< every move's first sample (SampledTrajectory)
  std::vector<std::size_t> moveEnds;    ///< every move's last sample
  SimulationInput noise;         ///< r = 0 with the seeded measurement noise
  Design source;                 ///< the design they were built from (its controllers are dropped)

  /// True if `design` on `stage` has the same stage, f_s, trajectory, feedforward and noise
  /// (amplitude, seed, duration) as `source`, so that these are its inputs too.
  bool builtFor(const Design& design, const SimulatedStage& stage) const;
};

/// The inputs of `design`'s runs on `stage` (whose model the feedforward inverts). Throws
/// InputError for a scenario that cannot be sampled (see triangleWave, feedforwardForce; a noise
/// run of more than 5·10⁷ samples).
TimeDomainInputs timeDomainInputs(const Design& design, const SimulatedStage& stage);

/// The run `which` of `controller` on the sampled loop of `design` and the inputs' stage. A
/// diverged run is returned as such (diverged, truncated). Throws InputError if the inputs were
/// built for another f_s or scenario, or as simulateClosedLoop.
SimulationResult simulate(const Controller& controller, const Design& design, SimulationCase which,
                          const TimeDomainInputs& inputs);

/// One run of one controller: its result, or why there is none.
struct RunOutcome {
  std::optional<SimulationResult> result;
  std::string error;  ///< what the simulation threw, when `result` is empty
};

/// simulate(controller, design, which, inputs), with what it throws caught into `error`.
RunOutcome trySimulate(const Controller& controller, const Design& design, SimulationCase which,
                       const TimeDomainInputs& inputs);

/// RMS and max of |e_k| over the samples first ≤ k ≤ last. Throws InputError if the run diverged
/// or does not reach `last`, or last < first.
ErrorSummary trackingError(const SimulationResult& result, std::size_t first, std::size_t last);
/// trackingError over the inputs' window [firstMoveEnd, lastMoveEnd].
ErrorSummary trackingError(const SimulationResult& result, const TimeDomainInputs& inputs);

/// RMS and max of |e| over the last `window` seconds: the samples with t ≥ t_last − window.
/// Throws InputError if window is not finite and > 0, the run is empty or diverged.
ErrorSummary settledError(const SimulationResult& result, double window);

/// "reset_a: the tracking simulation diverged at t = 0.1234 s".
std::string divergedMessage(const std::string& controller, SimulationCase which, const SimulationResult& run);

/// What the two runs of one controller say: both summaries, or why there are none.
struct RunSummaries {
  std::optional<ErrorSummary> tracking;  ///< trackingError(tracking run, inputs)
  std::optional<ErrorSummary> noise;     ///< settledError(noise run, window)
  std::optional<std::string> error;      ///< "reset_a: …", when the summaries are empty
};

/// The summaries of controller `name` from its two runs. The first of: tracking could not run,
/// tracking diverged, noise could not run, noise diverged, gives the error and no summaries.
RunSummaries summariseRuns(const std::string& name, const RunOutcome& tracking, const RunOutcome& noise,
                           const TimeDomainInputs& inputs, double window);

}  // namespace resetlab
