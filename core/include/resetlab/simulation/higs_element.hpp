// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file higs_element.hpp
/// The HIGS (higs.hpp, DESIGN §3.19) as a sampled element, in its projection form
///   u_k = Π_k(u_{k−1} + h ω_h v_k),  Π_k the clip to the interval between 0 and k_h v_k,
/// so that every output lies in the sector of its own sample. Its mode logic is its flow: it is
/// in gain mode at k when Π_k clipped to the k_h v_k end (u_k = k_h v_k, v_k ≠ 0), in integrator
/// mode otherwise (a clip to the 0 end is the integrator's start at a zero crossing of v). It has
/// no jump, and its trigger is its mode: it "fires" at each entry into gain mode — the samples the
/// loop counts as its resets, two per period of a sine as the DF assumes (one per half period).
/// A static C_par = d beside it (the PID's proportional path of a HIGS-PID) may be folded into its
/// output, u_r,k = u_k + d v_k (discreteController does so when C_pre = 1), so that the loop runs
/// in the series kernel. An element of element_model.hpp's kind; the C it exports computes the
/// same arithmetic.
#include <memory>
#include <ostream>
#include <string>

#include "resetlab/reset/higs.hpp"
#include "resetlab/simulation/hybrid_element.hpp"
#include "resetlab/simulation/sampled_element.hpp"

namespace resetlab {

/// The projection flow with its mode.
struct HigsFlow {
  static constexpr int kOrder = 1;
  struct State {
    double u = 0.0;
    bool gainMode = false;
  };
  double step = 0.0;    ///< h ω_h
  double sector = 0.0;  ///< k_h
  double feedThrough = 0.0;  ///< d: u_r = u + d v (a static C_par folded in; 0 without)

  State rest() const { return {}; }
  bool within(const State& x, double bound) const { return x.u <= bound && x.u >= -bound; }
  /// u_k from u_{k−1} and v_k; true in `entered` when it entered gain mode at k.
  double advance(State& x, double v, bool& entered) const {
    const double raw = x.u + step * v;
    const double edge = sector * v;
    const double lo = edge < 0.0 ? edge : 0.0, hi = edge < 0.0 ? 0.0 : edge;
    bool gain = false;
    if (raw > hi) {
      x.u = hi;
      gain = edge > 0.0;
    } else if (raw < lo) {
      x.u = lo;
      gain = edge < 0.0;
    } else {
      x.u = raw;
    }
    entered = gain && !x.gainMode;
    x.gainMode = gain;
    return x.u + feedThrough * v;
  }
  ElementPart describe() const;
  void writeCStep(std::ostream& o, const CCode& c, const std::string& v, const std::string& out) const;
};

/// The HIGS element: its flow, the mode as its trigger, no jump.
struct HigsElement {
  static constexpr int kOrder = 1;
  static constexpr bool kReadsTrigger = false;  // its mode comes from v itself, not from s
  using State = HigsFlow::State;

  HigsFlow flow;

  State rest() const { return flow.rest(); }
  bool within(const State& x, double bound) const { return flow.within(x, bound); }
  ElementOutput step(State& x, double v, double) const {
    bool entered = false;
    const double u = flow.advance(x, v, entered);
    return {u, entered};
  }
  Eigen::Index order() const { return 1; }
  ElementDescription describe() const;
  void writeCState(std::ostream& o, const CCode& c, SampledElement::CFields fields) const;
  void writeCInit(std::ostream& o, const CCode& c, SampledElement::CFields fields) const;
  void writeCStep(std::ostream& o, const CCode& c, const std::string& v, const std::string& s,
                  const std::string& output) const;
};

/// The HIGS sampled at f_s behind the SampledElement interface, with the feed-through d. Throws
/// InputError for f_s not finite and > 0, ω_h or k_h not finite and > 0 (naming omega_h or k_h),
/// or d not finite.
std::shared_ptr<const SampledElement> sampledHigs(const Higs& h, double samplingHz, double feedThrough = 0.0);

}  // namespace resetlab
