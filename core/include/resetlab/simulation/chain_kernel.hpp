// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file chain_kernel.hpp
/// The chain kernel of the sampled loop, for the implementations of an element
/// (element_model.hpp): any C_pre, C_par, C_pos and shaping filter, on dynamic matrices
/// (temporaries sized once, nothing allocated in the sample loop), with the element E (the
/// interface of series_kernel.hpp) inline. Per sample, after the plant output and the error e_k
/// (simulation.hpp, step 1):
///   v_k = C_pre(e)_k;  s_k = C_s(v)_k (or v_k; only if E reads it);  u_r = R's step(v_k, s_k);
///   w_k = u_r + C_par(v)_k;  u_k = C_pos(w)_k + feedforward_k,
/// every linear block by Tustin with its direct feed-through, and each state advanced with its
/// input of sample k.
#include <cmath>
#include <memory>

#include "resetlab/simulation/hybrid_element.hpp"
#include "resetlab/simulation/loop_kernel.hpp"

namespace resetlab::detail {

/// A discretised linear block with its state and a temporary for the update.
struct LinearBlockState {
  DiscreteLinearBlock block;
  Eigen::VectorXd x, t;

  /// At rest.
  explicit LinearBlockState(DiscreteLinearBlock b);
  double step(double v) { return block.step(x, t, v); }
  /// |x_i| ≤ bound for every state (false for NaN).
  bool within(double bound) const { return detail::within<Eigen::Dynamic>(x, bound); }
};

template <class E>
class ChainKernel final : public LoopKernel {
 public:
  ChainKernel(const DiscreteLoop& d, const E& element)
      : ap_(d.ap),
        bp_(d.bp),
        cp_(d.cp),
        boundedPlantStates_(d.boundedPlantStates),
        xp_(Eigen::VectorXd::Zero(d.ap.rows())),
        tp_(xp_),
        pre_(d.controller.pre),
        parallel_(d.controller.parallel),
        post_(d.controller.post),
        shaping_(d.controller.shaping.value_or(DiscreteLinearBlock{})),
        hasShaping_(E::kReadsTrigger && d.controller.shaping.has_value()),
        element_(element),
        xr_(element.rest()) {}

  std::unique_ptr<LoopKernel> clone() const override { return std::make_unique<ChainKernel>(*this); }

  void zeroStates() override {
    xp_.setZero();
    xr_ = element_.rest();
    for (LinearBlockState* b : {&pre_, &parallel_, &post_, &shaping_}) b->x.setZero();
  }

  std::size_t run(std::size_t count, const double* r, const double* ff, const double* n, const Outputs& out) override {
    if (diverged) return 0;
    return runInMode(rig.mode(), [&]<RigMode kMode>() { return runSamples<kMode>(count, r, ff, n, out); });
  }

 private:
  // The sample loop, in the order of kMode (loop_kernel.hpp's RigMode). Flattened: with several
  // instantiations in one unit the compiler's inlining budget no longer covers every call of the
  // loop body, and the ideal loop ran 17 % slower for it.
  template <RigMode kMode>
  [[gnu::flatten]] std::size_t runSamples(std::size_t count, const double* r, const double* ff, const double* n, const Outputs& out) {
    constexpr bool kAhead = kMode == RigMode::Ahead;
    const double b = bound;
    RigPath::Pass path = rig.begin();
    double yAhead = 0.0, measuredAhead = 0.0;  // ahead: y_k and its reading, from the sample before
    if constexpr (kAhead) {
      yAhead = cp_.dot(xp_);
      if (count > 0) measuredAhead = path.read(yAhead, n, 0);
    }
    std::size_t i = 0;
    for (; i < count; ++i) {
      const double y = kAhead ? yAhead : cp_.dot(xp_);
      if (!(std::abs(y) <= b && within(xp_, boundedPlantStates_, b) && element_.within(xr_, b) && pre_.within(b) &&
            parallel_.within(b) && post_.within(b) && shaping_.within(b))) {
        markAt(i);
        break;
      }
      double yNext = 0.0, measuredNext = 0.0;
      if constexpr (kAhead) {
        tp_.noalias() = ap_ * xp_;
        tp_.noalias() += bp_ * path.due();
        yNext = cp_.dot(tp_);
        if (i + 1 < count) measuredNext = path.read(yNext, n, i + 1);
      }
      const double ri = r ? r[i] : 0.0;
      double measured;
      if constexpr (kAhead) {
        measured = measuredAhead;
      } else if constexpr (kMode == RigMode::Now) {
        measured = path.read(y, n, i);
      } else {
        measured = n ? y + n[i] : y;
      }
      const double e = ri - measured;
      const double v = pre_.step(e);
      double trigger = v;
      if constexpr (E::kReadsTrigger) {
        if (hasShaping_) trigger = shaping_.step(v);
      }
      const ElementOutput step = element_.step(xr_, v, trigger);
      resets += step.fired;
      const double w = step.output + parallel_.step(v);
      const double uc = post_.step(w);
      const double u = ff ? uc + ff[i] : uc;
      if (!std::isfinite(u)) {
        markAt(i);
        break;
      }
      out.write(i, k + i, samplingHz, ri, y, u, step.fired);
      if constexpr (kAhead) {
        path.issue(u);
        yAhead = yNext;
        measuredAhead = measuredNext;
      } else {
        tp_.noalias() = ap_ * xp_;
        if constexpr (kMode == RigMode::Now) {
          tp_.noalias() += bp_ * path.convert(u);
        } else {
          tp_.noalias() += bp_ * u;
        }
      }
      xp_.swap(tp_);
    }
    if (!diverged) k += i;
    if constexpr (kAhead) rig.end(path);
    return i;
  }

  void markAt(std::size_t i) {
    k += i;
    markDiverged();
  }

  Eigen::MatrixXd ap_;
  Eigen::VectorXd bp_, cp_;
  Eigen::Index boundedPlantStates_;  // the physical plant states; the rest are delayed forces
  Eigen::VectorXd xp_, tp_;
  LinearBlockState pre_, parallel_, post_, shaping_;
  bool hasShaping_;
  E element_;
  typename E::State xr_;
};

}  // namespace resetlab::detail
