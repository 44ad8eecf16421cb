// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file series_kernel.hpp
/// The series kernel of the sampled loop (C_pre = 1, C_par = 0: the paper's loops), for the
/// implementations of an element (element_model.hpp). A template on the element's type E and on
/// the state dimensions (plant, C_pos, shaping filter), so that the paper's loops (2 + 2 + 1 + 0
/// and 2 + 3 + 0 + 0 states) run on fixed-size, unrolled matrices with the element's step inline;
/// an element of dynamic order, and other sizes without a shaping filter, take the dynamic
/// instantiation. Nothing is allocated inside the sample loop. The element E provides
///   static constexpr int kOrder; static constexpr bool kReadsTrigger; using State = …;
///   State rest() const; bool within(const State&, double bound) const;
///   ElementOutput step(State&, double v, double s) const;
/// (hybrid_element.hpp's HybridElement, or the chain without R of element_model.hpp).
#include <cmath>
#include <memory>

#include "resetlab/simulation/hybrid_element.hpp"
#include "resetlab/simulation/loop_kernel.hpp"

namespace resetlab::detail {

// The plant's check: a fixed-size plant has no delay states; a dynamic one checks its first n
// (physical) states only, the rest being the delayed forces.
template <int N>
bool plantWithin(const Vec<N>& x, Eigen::Index n, double bound) {
  if constexpr (N == Eigen::Dynamic) {
    return within(x, n, bound);
  } else {
    return within<N>(x, bound);
  }
}

template <int NP, int NC, int NS, class E>
class SeriesKernel final : public LoopKernel {
 public:
  SeriesKernel(const DiscreteLoop& d, const E& element) : element_(element), xr_(element.rest()) {
    const DiscreteLinearBlock& post = d.controller.post;
    ap_ = d.ap;
    bp_ = d.bp;
    cp_ = d.cp;
    boundedPlantStates_ = d.boundedPlantStates;
    if constexpr (NC != 0) {
      ac_ = post.a;
      bc_ = post.b;
      cc_ = post.c;
    }
    dc_ = post.d;
    if constexpr (NS != 0) {
      const DiscreteLinearBlock& shaping = *d.controller.shaping;
      as_ = shaping.a;
      bs_ = shaping.b;
      cs_ = shaping.c;
      ds_ = shaping.d;
    }
    xp_ = zeros<NP>(d.ap.rows());
    xc_ = zeros<NC>(post.order());
    xs_ = zeros<NS>(NS == 0 ? 0 : d.controller.shaping->order());
  }

  std::unique_ptr<LoopKernel> clone() const override { return std::make_unique<SeriesKernel>(*this); }

  void zeroStates() override {
    xp_.setZero();
    xc_.setZero();
    xs_.setZero();
    xr_ = element_.rest();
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
    // Work on local copies (kept in registers for the fixed sizes; one allocation per block for
    // the dynamic ones), written back at the end.
    Vec<NP> xp = xp_, tp = xp_;
    Vec<NC> xc = xc_, tc = xc_;
    typename E::State xr = xr_;
    Vec<NS> xs = xs_, ts = xs_;
    const double b = bound;
    RigPath::Pass path = rig.begin();
    double yAhead = 0.0, measuredAhead = 0.0;  // ahead: y_k and its reading, from the sample before
    if constexpr (kAhead) {
      yAhead = cp_.dot(xp);
      if (count > 0) measuredAhead = path.read(yAhead, n, 0);
    }
    std::size_t fired = 0;
    std::size_t i = 0;
    for (; i < count; ++i) {
      const double y = kAhead ? yAhead : cp_.dot(xp);
      if (!(std::abs(y) <= b && plantWithin<NP>(xp, boundedPlantStates_, b) && within<NC>(xc, b) &&
            element_.within(xr, b) && within<NS>(xs, b))) {
        markAt(i);
        break;
      }
      double yNext = 0.0, measuredNext = 0.0;
      if constexpr (kAhead) {
        tp.noalias() = ap_ * xp;
        tp.noalias() += bp_ * path.due();
        yNext = cp_.dot(tp);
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
      double trigger = e;
      if constexpr (E::kReadsTrigger && NS != 0) {
        trigger = cs_.dot(xs) + ds_ * e;
        ts.noalias() = as_ * xs;
        ts.noalias() += bs_ * e;
        xs = ts;
      }
      const ElementOutput step = element_.step(xr, e, trigger);
      fired += step.fired;
      const double ur = step.output;
      double v = dc_ * ur;
      if constexpr (NC != 0) {
        v += cc_.dot(xc);
        tc.noalias() = ac_ * xc;
        tc.noalias() += bc_ * ur;
        xc = tc;
      }
      const double u = ff ? v + ff[i] : v;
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
        tp.noalias() = ap_ * xp;
        if constexpr (kMode == RigMode::Now) {
          tp.noalias() += bp_ * path.convert(u);
        } else {
          tp.noalias() += bp_ * u;
        }
      }
      xp = tp;
    }
    if (!diverged) k += i;
    if constexpr (kAhead) rig.end(path);
    xp_ = xp;
    xc_ = xc;
    xr_ = xr;
    xs_ = xs;
    resets += fired;
    return i;
  }

  void markAt(std::size_t i) {
    k += i;
    markDiverged();
  }

  E element_;
  typename E::State xr_;
  Mat<NP> ap_;
  Vec<NP> bp_, cp_, xp_;
  Eigen::Index boundedPlantStates_ = 0;
  Mat<NC> ac_;
  Vec<NC> bc_, cc_, xc_;
  double dc_ = 0.0;
  Mat<NS> as_;
  Vec<NS> bs_, cs_, xs_;
  double ds_ = 0.0;
};

/// Which series kernel runs a loop (series_kernel.cpp): none (the chain kernel does), the dynamic
/// one, or the one of fixed sizes (a plant of 2 states, C_pos of `post` ≤ 4 states, a shaping
/// filter of `shaping` = 1 or 2 states or none, and an element of fixed order).
struct SeriesShape {
  enum class Kind { None, Dynamic, Fixed };
  Kind kind = Kind::None;
  Eigen::Index post = 0;
  Eigen::Index shaping = 0;
};
/// The rule of the file comment for `loop` with an element of fixed order or not that reads its
/// trigger or not (a shaping filter it does not read is left out).
SeriesShape seriesShape(const DiscreteLoop& loop, bool fixedOrder, bool readsTrigger);

template <int NC, class E>
std::unique_ptr<LoopKernel> fixedSeriesKernel(Eigen::Index shaping, const DiscreteLoop& d, const E& element) {
  if constexpr (E::kReadsTrigger) {
    if (shaping == 1) return std::make_unique<SeriesKernel<2, NC, 1, E>>(d, element);
    if (shaping == 2) return std::make_unique<SeriesKernel<2, NC, 2, E>>(d, element);
  }
  return std::make_unique<SeriesKernel<2, NC, 0, E>>(d, element);
}

/// The series kernel of `loop` for the element E, or null where it does not apply (seriesShape).
template <class E>
std::unique_ptr<LoopKernel> makeSeriesKernel(const DiscreteLoop& d, const E& element) {
  const SeriesShape shape = seriesShape(d, E::kOrder != Eigen::Dynamic, E::kReadsTrigger);
  if (shape.kind == SeriesShape::Kind::None) return nullptr;
  if (shape.kind == SeriesShape::Kind::Dynamic)
    return std::make_unique<SeriesKernel<Eigen::Dynamic, Eigen::Dynamic, 0, E>>(d, element);
  if constexpr (E::kOrder != Eigen::Dynamic) {
    switch (shape.post) {
      case 0:
        return fixedSeriesKernel<0>(shape.shaping, d, element);
      case 1:
        return fixedSeriesKernel<1>(shape.shaping, d, element);
      case 2:
        return fixedSeriesKernel<2>(shape.shaping, d, element);
      case 3:
        return fixedSeriesKernel<3>(shape.shaping, d, element);
      case 4:
        return fixedSeriesKernel<4>(shape.shaping, d, element);
      default:
        break;
    }
  }
  return nullptr;
}

}  // namespace resetlab::detail
