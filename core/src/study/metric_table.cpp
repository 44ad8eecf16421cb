// SPDX-License-Identifier: GPL-3.0-or-later
/// @file metric_table.cpp
/// Every metric of a controller: one descriptor each, and the function that reads it.
#include "resetlab/study/metric_table.hpp"

#include <algorithm>
#include <cstdlib>
#include <exception>

#include "resetlab/base/format.hpp"
#include "resetlab/base/units.hpp"
#include "resetlab/harmonics/closed_loop_harmonics.hpp"
#include "resetlab/harmonics/reset_count.hpp"
#include "resetlab/simulation/move_settle.hpp"

namespace resetlab {

namespace {

using State = MetricValue::State;

MetricValue optional(const std::optional<double>& v) { return v ? MetricValue::of(*v) : MetricValue::none(); }

MetricValue hz(const std::optional<double>& omega) {
  return omega ? MetricValue::of(radPerSecToHz(*omega)) : MetricValue::none();
}

// Why a controller has no time-domain summaries: its runs diverged or failed, or were not asked for.
MetricValue runFailure(const ControllerResult& c) {
  if (!c.timeDomainError) return MetricValue::notComputed();
  const bool diverged = (c.trackingRun && c.trackingRun->diverged) || (c.noiseRun && c.noiseRun->diverged);
  return MetricValue::failed(diverged ? "diverged" : "failed", *c.timeDomainError);
}

MetricValue runError(const ControllerResult& c, const std::optional<ErrorSummary>& e, double ErrorSummary::*which) {
  return e ? MetricValue::of((*e).*which * 1e9) : runFailure(c);
}

std::string poleList(const std::vector<std::complex<double>>& poles) {
  std::string list;
  for (const std::complex<double>& p : poles)
    list += (list.empty() ? "" : ", ") + formatNumber(p.real(), 4) + (p.imag() < 0.0 ? " - " : " + ") +
            formatNumber(std::abs(p.imag()), 4) + "j";
  return list;
}

MetricValue kp(const ControllerResult& c, const StudyResult&) { return MetricValue::of(c.kp); }
MetricValue gamma(const ControllerResult& c, const StudyResult&) { return optional(c.gamma); }
MetricValue crossover(const ControllerResult& c, const StudyResult&) { return hz(c.metrics.crossover); }
MetricValue phaseMargin(const ControllerResult& c, const StudyResult&) { return optional(c.metrics.phaseMarginDeg); }
MetricValue gainMargin(const ControllerResult& c, const StudyResult&) { return optional(c.metrics.gainMarginDb); }
MetricValue phaseCrossover(const ControllerResult& c, const StudyResult&) { return hz(c.metrics.phaseCrossover); }
MetricValue bandwidth(const ControllerResult& c, const StudyResult&) { return hz(c.metrics.bandwidth); }
MetricValue peakSensitivity(const ControllerResult& c, const StudyResult&) {
  return MetricValue::of(c.metrics.peakSensitivityDb);
}
MetricValue peakSensitivityHz(const ControllerResult& c, const StudyResult&) {
  return MetricValue::of(radPerSecToHz(c.metrics.peakSensitivityFrequency));
}
MetricValue lowFrequencyGain(const ControllerResult& c, const StudyResult&) {
  return MetricValue::of(c.metrics.lowFrequencyGainDb);
}
MetricValue highFrequencyGain(const ControllerResult& c, const StudyResult&) {
  return MetricValue::of(c.metrics.highFrequencyGainDb);
}

MetricValue pseudoSensitivityPeak(const ControllerResult& c, const StudyResult&) {
  if (!hasElement(c.controller)) return MetricValue::notApplicable();
  if (c.harmonics && !c.harmonics->pseudoSensitivity.empty()) {
    const std::vector<double>& s = c.harmonics->pseudoSensitivity;
    return MetricValue::of(toDb(*std::max_element(s.begin(), s.end())));
  }
  if (c.harmonicsError) return MetricValue::failed("failed", *c.harmonicsError);
  return MetricValue::notComputed();
}

MetricValue trackingRms(const ControllerResult& c, const StudyResult&) {
  return runError(c, c.tracking, &ErrorSummary::rms);
}
MetricValue trackingMax(const ControllerResult& c, const StudyResult&) {
  return runError(c, c.tracking, &ErrorSummary::max);
}
MetricValue noiseRms(const ControllerResult& c, const StudyResult&) { return runError(c, c.noise, &ErrorSummary::rms); }
MetricValue noiseMax(const ControllerResult& c, const StudyResult&) { return runError(c, c.noise, &ErrorSummary::max); }

// DESIGN §4: the longest move-and-settle time of the tracking run, ms.
MetricValue settleTime(const ControllerResult& c, const StudyResult& study) {
  if (!c.tracking || !c.trackingRun || !study.inputs) return runFailure(c);
  const double band = study.design.scenario.settleBand;
  MoveSettle s;
  try {
    s = moveAndSettle(c.trackingRun->e, 1.0 / study.design.samplingHz, study.inputs->moveStarts, study.inputs->moveEnds,
                      band);
  } catch (const std::exception& e) {
    return MetricValue::failed("failed", e.what());
  }
  const std::string move = "move " + std::to_string(s.worstMove + 1) + " of " + std::to_string(s.moves.size());
  const std::string within = "±" + formatNumber(band * 1e9, 4) + " nm";
  if (!s.worst) {
    MetricValue v = MetricValue::none();
    v.detail = "The error of " + move + " is beyond " + within +
               (s.worstMove + 1 < s.moves.size() ? " when the next move starts." : " at the end of the run.");
    return v;
  }
  MetricValue v = MetricValue::of(*s.worst * 1e3);
  v.detail = "The longest is " + move + " (" + within + ").";
  return v;
}

// DESIGN §3.18: the resets of the noise run per second of it (the chattering a quantised, noisy
// error causes, which a reset band and a dwell tame).
MetricValue noiseResetsPerSecond(const ControllerResult& c, const StudyResult& study) {
  if (!c.noiseRun || c.noiseRun->diverged || c.noiseRun->y.empty()) return runFailure(c);
  const double seconds = static_cast<double>(c.noiseRun->y.size()) / study.design.samplingHz;
  MetricValue v = MetricValue::of(static_cast<double>(c.noiseRun->resetCount) / seconds);
  v.detail = std::to_string(c.noiseRun->resetCount) + " resets in " + formatNumber(seconds, 4) + " s (" +
             (c.controller.resetElement ? lawName(c.controller.resetLaw) : std::string("a linear controller never resets")) +
             ").";
  return v;
}

MetricValue runsBounded(const ControllerResult& c, const StudyResult&) {
  if (c.tracking && c.noise) return MetricValue::verdict("bounded", VerdictTone::Good);
  MetricValue v = runFailure(c);
  if (v.state == State::Failed && v.text == "diverged")
    return MetricValue::verdict("diverged", VerdictTone::Bad, v.detail);
  return v;
}

MetricValue resetsPerPeriod(const ControllerResult& c, const StudyResult&) {
  if (!hasElement(c.controller)) return MetricValue::notApplicable();
  if (c.identification) {
    std::vector<double> sweepHz;
    for (double omega : c.identification->omega) sweepHz.push_back(radPerSecToHz(omega));
    return resetCountValue(sweepHz, c.identification->resetsPerPeriod);
  }
  if (c.identificationError) return MetricValue::failed("failed", *c.identificationError);
  return MetricValue::notComputed();
}

MetricValue baseLinear(const ControllerResult& c, const StudyResult&) {
  const StabilityReport& s = c.stability;
  const std::string poles = poleList(s.rightmostPoles);
  if (!s.baseLinearChecked) return MetricValue::verdict(baseLinearVerdict(s), VerdictTone::Neutral, s.reason);
  return MetricValue::verdict(baseLinearVerdict(s), s.baseLinearStable ? VerdictTone::Good : VerdictTone::Bad,
                              poles.empty() ? std::string() : "Rightmost closed-loop poles (rad/s): " + poles);
}

MetricValue hBeta(const ControllerResult& c, const StudyResult&) {
  const StabilityReport& s = c.stability;
  std::string detail = s.reason;
  if (s.betaInterval)
    detail += " β ∈ (" + formatNumber(s.betaInterval->first, 4) + ", " + formatNumber(s.betaInterval->second, 4) + ").";
  const VerdictTone tone = s.hBeta == HBetaVerdict::Certified      ? VerdictTone::Good
                           : s.hBeta == HBetaVerdict::NotCertified ? VerdictTone::Bad
                                                                   : VerdictTone::Neutral;
  return MetricValue::verdict(toString(s.hBeta), tone, detail);
}

MetricValue circleCriterion(const ControllerResult& c, const StudyResult&) {
  const std::optional<CircleCriterionReport>& r = c.stability.circleCriterion;
  if (!r)
    return MetricValue::verdict(toString(CircleVerdict::NotChecked), VerdictTone::Neutral,
                                "the circle criterion certifies a HIGS: this controller has none");
  const VerdictTone tone = r->verdict == CircleVerdict::Certified      ? VerdictTone::Good
                           : r->verdict == CircleVerdict::NotCertified ? VerdictTone::Bad
                                                                       : VerdictTone::Neutral;
  return MetricValue::verdict(toString(r->verdict), tone, r->reason);
}

using Q = ConstraintQuantity;
using K = MetricKind;
using P = StudyPart;

// clang-format off
const MetricDescriptor kMetrics[] = {
    {"kp", "Kp", "", K::Number, 4, true,
     "Proportional gain Kp, set so that |L_DF(jω_c)| = 1 at the design crossover (for a general reset chain, the "
     "factor on C_pos). Paper: eqs. (pid1), (rpid1).",
     P::Tuning, "none", std::nullopt, false, kp},
    {"gamma", "γ", "", K::Number, 4, false,
     "Reset factor γ: at each zero crossing of the reset trigger, x_r(t⁺) = γ x_r(t) (A_ρ = γ); solved for the phase "
     "margin when \"auto\"; — for a controller without one. Paper: eq. (1), Fig. 2.",
     P::Tuning, "—", std::nullopt, false, gamma},
    {"crossover_hz", "Gain crossover", "Hz", K::Number, 1, false,
     "f_c: the first frequency where |L_DF(j2πf)| falls through 1 (0 dB); none if it never does. Paper: Section 4 "
     "(150 Hz for the PID and A, 200 Hz for B).",
     P::Tuning, "none", std::nullopt, false, crossover},
    {"phase_margin_deg", "Phase margin", "°", K::Number, 2, false,
     "PM = 180° + ∠L_DF(jω_c), on a continuous phase; none without a crossover. Paper: Section 4 (45° for all three "
     "controllers).",
     P::Tuning, "none", Q::PhaseMargin, false, phaseMargin},
    {"gain_margin_db", "Gain margin", "dB", K::Number, 2, false,
     "GM = −20 log₁₀|L_DF(j2πf₁₈₀)| at the phase crossover f₁₈₀, where ∠L_DF crosses −180°; none if it never does.",
     P::Tuning, "none", Q::GainMargin, false, gainMargin},
    {"phase_crossover_hz", "Phase crossover", "Hz", K::Number, 1, false,
     "f₁₈₀: the frequency where ∠L_DF(j2πf) crosses −180°, at which the gain margin is taken; none if it never does.",
     P::Tuning, "none", std::nullopt, false, phaseCrossover},
    {"bandwidth_hz", "Bandwidth", "Hz", K::Number, 1, false,
     "The first frequency where |T_DF| = |L_DF/(1 + L_DF)| falls below −3 dB. Paper: Figs. 12b, 13b.",
     P::Tuning, "none", Q::Bandwidth, false, bandwidth},
    {"peak_sensitivity_db", "Peak |S|", "dB", K::Number, 2, false,
     "max over f of |S_DF| = |1/(1 + L_DF(j2πf))|, the robustness of the DF loop. Paper: Fig. 12.",
     P::Tuning, "none", Q::PeakSensitivity, false, peakSensitivity},
    {"peak_sensitivity_hz", "Peak |S| frequency", "Hz", K::Number, 1, false,
     "The frequency where |S_DF| peaks.",
     P::Tuning, "none", std::nullopt, false, peakSensitivityHz},
    {"lf_gain_db", "|C| at {low_hz} Hz", "dB", K::Number, 2, false,
     "|C_DF(j2πf)| at the low probe (probes.low_hz, 5 Hz by default): the tracking index. Paper: Figs. 7a, 7b.",
     P::Tuning, "none", std::nullopt, false, lowFrequencyGain},
    {"hf_gain_db", "|C| at {high_hz} Hz", "dB", K::Number, 2, false,
     "|C_DF(j2πf)| at the high probe (probes.high_hz, 1.5 kHz by default): the amplification of sensor noise, the "
     "precision index. Paper: Figs. 7a, 7b.",
     P::Tuning, "none", std::nullopt, false, highFrequencyGain},
    {"harmonics.pseudo_sensitivity_peak_db", "Peak |S_∞|", "dB", K::Number, 2, false,
     "max over f of the pseudo-sensitivity |S_∞|: the peak error for a sine from the closed-loop harmonics that the DF "
     "leaves out (HOSIDFs); reset controllers only. DESIGN §3.11.",
     P::Harmonics, "none", Q::PeakPseudoSensitivity, false, pseudoSensitivityPeak},
    {"tracking.rms_nm", "RMS tracking error", "nm", K::Number, 2, false,
     "e_RMS = √(mean (r − y)²) on the triangular reference, from the end of the first move to the end of the last "
     "(the sampled loop at f_s). Paper: Fig. 9, Table 1.",
     P::TimeDomain, "none", Q::TrackingRms, true, trackingRms},
    {"tracking.max_nm", "Max tracking error", "nm", K::Number, 2, false,
     "max |r − y| on the triangular reference over the same window. Paper: Fig. 9, Table 1.",
     P::TimeDomain, "none", Q::TrackingMax, false, trackingMax},
    {"tracking.settle_ms", "Move-and-settle time", "ms", K::Number, 2, false,
     "For each move of the triangular reference, the time from its end until |r − y| stays within "
     "±scenario.settle_band_nm (10 nm by default) up to the start of the next move, or to the end of the rest after "
     "the last; the worst over the moves. Back to back, a move settles at 0 or not at all. The figure of merit of "
     "wafer stages and wire bonders. DESIGN §4.",
     P::TimeDomain, "does not settle", std::nullopt, false, settleTime},
    {"noise.rms_nm", "RMS error under noise", "nm", K::Number, 2, false,
     "√(mean (r − y)²) with r = 0 and uniform sensor noise, over the last scenario.noise.window_s. Paper: Fig. 10, "
     "Table 1.",
     P::TimeDomain, "none", Q::PrecisionRms, false, noiseRms},
    {"noise.max_nm", "Max error under noise", "nm", K::Number, 2, false,
     "max |r − y| with r = 0 and uniform sensor noise, over the last scenario.noise.window_s: the precision. Paper: "
     "Fig. 10, Table 1 (max. steady-state error).",
     P::TimeDomain, "none", Q::PrecisionMax, true, noiseMax},
    {"noise.resets_per_s", "Resets per second under noise", "1/s", K::Number, 0, false,
     "The resets of the noise run (r = 0, uniform sensor noise, with the rig's sensor and actuator) per second of the "
     "run (0 for a linear controller). A quantised, noisy error that dithers around zero resets at almost every sample; a "
     "reset band and a dwell time bound it. DESIGN §3.18.",
     P::TimeDomain, "none", std::nullopt, false, noiseResetsPerSecond},
    {"runs_bounded", "Sampled runs", "", K::Flag, 0, false,
     "Whether the tracking and the noise run of the sampled loop stay bounded (bounded, or diverged): the evidence of "
     "stability for these inputs where H_β cannot certify, not a proof. DESIGN §3.7, §3.8.",
     P::TimeDomain, "none", Q::NoDivergence, false, runsBounded},
    {"harmonics.max_resets_per_period", "Max resets per period", "", K::Number, 0, false,
     "The most resets counted in one period of the identification sweep's sensor sine. The describing function and the "
     "HOSIDFs assume two: where the count is higher, neither describes the loop. For a HIGS, its switches to gain mode. "
     "Controllers with an element only. DESIGN §3.11.",
     P::Identification, "none", std::nullopt, false, resetsPerPeriod},
    {"stability.base_linear", "Base linear loop", "", K::Flag, 0, false,
     "Whether the base linear closed loop (γ = 1, A_ρ = I) is stable: Hurwitz, or for a measured stage no net "
     "encirclement of −1 by L_bl. Paper: stability section; DESIGN §3.7, §3.12.",
     P::Tuning, "none", Q::BaseLinearStable, false, baseLinear},
    {"stability.h_beta", "H_β condition", "", K::Verdict, 0, false,
     "H_β (Beker et al. 2004): H_β(s) = [βC₀ + C₁](sI − A_cl)⁻¹B₀ strictly positive real for some β, with A_cl "
     "Hurwitz: certified, not certified (the value's note says why), or not checked. Paper: stability section (its "
     "“C₀” is A_cl); DESIGN §3.7.",
     P::Tuning, "none", Q::HBeta, false, hBeta},
    {"stability.circle_criterion", "Circle criterion (HIGS)", "", K::Verdict, 0, false,
     "For a HIGS, whose output lies in the sector [0, k_h] of its input: the loop with the HIGS's output set to zero "
     "stable and Re(1 + k_h G(jω)) > 0 at every ω, G = L/(1 + L C_par) from its output to minus its input: certified "
     "(globally asymptotically stable), not certified (sufficient only: the runs are then the evidence), or not "
     "checked (every controller without a HIGS). DESIGN §3.19.",
     P::Tuning, "none", std::nullopt, false, circleCriterion},
};
// clang-format on

}  // namespace

std::span<const MetricDescriptor> metricTable() { return kMetrics; }

const MetricDescriptor* findMetric(std::string_view id) {
  for (const MetricDescriptor& m : kMetrics)
    if (id == m.id) return &m;
  return nullptr;
}

const MetricDescriptor& metricOf(ConstraintQuantity quantity) {
  for (const MetricDescriptor& m : kMetrics)
    if (m.constraint == quantity) return m;
  std::abort();  // every quantity has its metric (metric_table_test)
}

MetricValue readMetric(const MetricDescriptor& metric, const ControllerResult& controller, const StudyResult& study) {
  if (!controller.ok()) return MetricValue::failed("cannot compute", *controller.error);
  return metric.read(controller, study);
}

MetricValue resetCountValue(std::span<const double> hz, std::span<const int> counts) {
  std::vector<double> measuredHz;
  std::vector<int> measured;
  for (std::size_t i = 0; i < hz.size() && i < counts.size(); ++i) {
    if (counts[i] < 0) continue;
    measuredHz.push_back(hz[i]);
    measured.push_back(counts[i]);
  }
  const std::optional<int> most = mostResetsPerPeriod(measured);
  if (!most) return MetricValue::notComputed();
  std::string bands;
  for (const DfUnreliableBand& b : dfUnreliableBands(measuredHz, measured))
    bands += (bands.empty() ? "" : ", ") + formatFixed(b.lowHz, 0) + "–" + formatFixed(b.highHz, 0) + " Hz (up to " +
             std::to_string(b.maxResetsPerPeriod) + ")";
  MetricValue v = MetricValue::of(*most);
  v.detail = bands.empty() ? "Two per period over the sweep so far: the DF's assumption holds."
                           : "More than two per period over " + bands + ": the DF does not hold there.";
  return v;
}

}  // namespace resetlab
