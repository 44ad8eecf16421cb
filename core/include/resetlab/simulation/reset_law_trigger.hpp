// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file reset_law_trigger.hpp
/// The reset laws of DESIGN §3.18 as a trigger of hybrid_element.hpp, for a reset element whose
/// law is not the plain zero crossing (zero_crossing.hpp keeps that one, and its speed). From the
/// trigger signal s_k and its state (s_{k−1}, and the samples since the last reset):
///   band δ:  asked_k = |s_k| ≤ δ < |s_{k−1}|  (s enters [−δ, δ] from outside, moving toward 0)
///            or s_k > δ ∧ s_{k−1} < −δ, or s_k < −δ ∧ s_{k−1} > δ  (s jumps across the band);
///            once per visit of the band, since inside it |s_{k−1}| ≤ δ. δ = 0 is the zero crossing.
///   dwell:   fired_k = asked_k ∧ (samples since the last reset ≥ n_Δ = ⌈Δ f_s⌉); a reset asked
///            for sooner is dropped. n_Δ = 0 fires whenever asked.
/// At rest s_{−1} = 0 and the last reset is long past (n_Δ samples ago), so nothing fires at k = 0.
/// Written without short-circuits, like resetCondition. In the exported C its state is
/// s->trigger_prev and s->trigger_since.
#include <algorithm>
#include <cmath>
#include <ostream>
#include <string>

#include "resetlab/reset/reset_law.hpp"
#include "resetlab/simulation/c_code.hpp"
#include "resetlab/simulation/sampled_element.hpp"

namespace resetlab {

/// The band condition of the file comment (δ ≥ 0), in fewer comparisons: every case asks
/// |s_{k−1}| > δ (so s_{k−1} ≠ 0); then either |s_k| ≤ δ, or |s_k| > δ (so s_k ≠ 0) and the sign
/// changed. False where s_k or s_{k−1} is NaN, as the cases are.
inline bool bandCondition(double s, double sPrevious, double band) {
  const double a = std::abs(s);
  const double aPrevious = std::abs(sPrevious);
  return (aPrevious > band) & ((a <= band) | ((a > band) & ((s < 0.0) != (sPrevious < 0.0))));
}

/// The trigger of the file comment.
struct ResetLawTrigger {
  static constexpr bool kReads = true;
  struct State {
    double previous = 0.0;  ///< s_{k−1}
    long since = 0;         ///< samples since the last reset, saturated at n_Δ
  };

  double band = 0.0;       ///< δ, the trigger signal's units
  long dwellSamples = 0;   ///< n_Δ = ⌈Δ f_s⌉

  /// The law at f_s (validated: validateResetLaw).
  static ResetLawTrigger of(const ResetLaw& law, double samplingHz) {
    return {law.band, resetlab::dwellSamples(law.dwell, samplingHz)};
  }

  State rest() const { return {0.0, dwellSamples}; }
  bool fires(State& x, double s) const {
    const bool fired = bandCondition(s, x.previous, band) & (x.since >= dwellSamples);
    x.previous = s;
    x.since = fired ? 1 : std::min(x.since + 1, dwellSamples);
    return fired;
  }

  ElementPart describe() const;
  void writeCState(std::ostream& o, const CCode& c) const;
  void writeCInit(std::ostream& o, const CCode& c) const;
  void writeCFire(std::ostream& o, const CCode& c, const std::string& s, const std::string& fire) const;
};

}  // namespace resetlab
