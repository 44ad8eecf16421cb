// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file zero_crossing.hpp
/// The zero-crossing trigger of DESIGN §3.8 step 2, a trigger of hybrid_element.hpp: the element
/// fires at sample k when its trigger signal s (the measured error e, R's input v, or C_s v)
/// changes sign, s_k·s_{k−1} < 0, or arrives at zero, s_k = 0 ≠ s_{k−1}; at rest s_{−1} = 0, so
/// nothing fires at k = 0. Its state is s_{k−1}; in the exported C, s->trigger_prev.
#include <ostream>
#include <string>

#include "resetlab/simulation/c_code.hpp"
#include "resetlab/simulation/sampled_element.hpp"

namespace resetlab {

/// The reset condition on the trigger: a sign change, s·s_prev < 0, or an arrival at zero,
/// s = 0 ≠ s_prev. The sign change is tested on the signs, not on the product, which would
/// underflow to 0 for tiny errors. Written without short-circuits, so that the sample loop has no
/// branch on the sign of a noisy error.
constexpr bool resetCondition(double s, double sPrevious) {
  return ((s > 0.0) & (sPrevious < 0.0)) | ((s < 0.0) & (sPrevious > 0.0)) | ((s == 0.0) & (sPrevious != 0.0));
}

/// The trigger of the file comment.
struct ZeroCrossingTrigger {
  static constexpr bool kReads = true;
  struct State {
    double previous = 0.0;  ///< s_{k−1}
  };

  State rest() const { return {}; }
  bool fires(State& x, double s) const {
    const bool fired = resetCondition(s, x.previous);
    x.previous = s;
    return fired;
  }

  ElementPart describe() const;
  void writeCState(std::ostream& o, const CCode& c) const;
  void writeCInit(std::ostream& o, const CCode& c) const;
  void writeCFire(std::ostream& o, const CCode& c, const std::string& s, const std::string& fire) const;
};

}  // namespace resetlab
