// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file paper_claims.hpp
/// The numbers behind the claims of the paper's Figs. 4, 5a and 7b that a design decides, computed
/// from a study (runStudy) so that the regenerated figures, the report and `analyze --json` quote
/// the same values:
///   - Fig. 4: the cutoff ratio of the GFORE (the paper's "β"; DESIGN §5 keeps the name for the
///     H_β multiplier) at the γ of each Reset PID, and the α that would compensate it;
///   - Fig. 5a: where the phase of the PID's tamed differentiator peaks;
///   - Fig. 7b: the paper's theoretical rule for Controller B (Reset PID A with Kp raised until its
///     gain at the high-frequency probe equals the PID's) and the loop metrics it gives.
/// The paper's controllers are found by their names in the design: "pid", "reset_a", "reset_b".
/// Angular frequencies in rad/s, phases in degrees.
#include <optional>
#include <string>
#include <vector>

#include "resetlab/lti/loop_metrics.hpp"
#include "resetlab/reset/controller.hpp"
#include "resetlab/study/study.hpp"

namespace resetlab {

/// The cutoff ratio of the GFORE [1/(s/ω_r + 1)]_γ: ω(−3 dB)/ω_r, the first frequency ratio at
/// which the magnitude of its describing function (DESIGN §3.2) falls to 1/√2. Independent of
/// ω_r; 1 for γ = 1 (the linear lag filter). Found on a log grid of ω/ω_r from 10⁻³ to 10³ and
/// refined by bisection (scalar_search.hpp). Throws InputError for γ outside (−1, 1].
double gforeCutoffRatio(double gamma);

/// The peak of the phase lead of (s/ω_d + 1)/(s/ω_t + 1).
struct LeadPhasePeak {
  double omega = 0.0;     ///< where the phase peaks, rad/s (√(ω_d ω_t) for this lead)
  double phaseDeg = 0.0;  ///< the peak phase, degrees
};
/// The peak of the lead's phase on [ω_d, ω_t] by golden-section search (scalar_search.hpp).
/// Throws InputError unless 0 < ω_d < ω_t, both finite.
LeadPhasePeak leadPhasePeak(double derivativeCorner, double tamingCorner);

/// A Reset PID of the design on Fig. 4.
struct ResetPidCutoff {
  std::string controller;    ///< its name ("reset_a", "reset_b")
  double gamma = 0.0;        ///< γ as tuned
  double alpha = 0.0;        ///< α of the design
  double cutoffRatio = 0.0;  ///< gforeCutoffRatio(γ); α = 1/cutoffRatio puts the DF's −3 dB point at ω_d
};

/// The paper's theoretical rule for Controller B applied to the design's Reset PID A.
struct TheoreticalControllerB {
  ResetPidParameters parameters;  ///< A's, with Kp raised (matchHighFrequencyGain, tuning.hpp)
  double kpFactor = 1.0;          ///< Kp(B)/Kp(A)
  LoopMetrics metrics;            ///< of its DF loop on the design's stage, at the design's probes
};

/// What paperClaims finds; a part is empty when the design lacks what it needs.
struct PaperClaims {
  /// "reset_a" and "reset_b", in that order, where computed as Reset PIDs.
  std::vector<ResetPidCutoff> cutoffs;
  /// The lead of the controller "pid", where computed as a PID.
  std::optional<LeadPhasePeak> pidLead;
  /// Needs "pid" computed as a PID and "reset_a" as a Reset PID.
  std::optional<TheoreticalControllerB> theoreticalB;
  /// Why theoreticalB is empty although both controllers are there (e.g. a crossover outside a
  /// measured stage's data).
  std::optional<std::string> theoreticalBError;
};

/// The claims of `study` (its tuning step is enough). Does not throw for a design without the
/// paper's controllers: the parts it cannot compute are empty.
PaperClaims paperClaims(const StudyResult& study);

}  // namespace resetlab
