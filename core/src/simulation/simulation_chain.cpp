// SPDX-License-Identifier: GPL-3.0-or-later
/// @file simulation_chain.cpp
/// The chain kernel of the sampled loop: any C_pre, R, C_par, C_pos and shaping filter, on
/// dynamic matrices (temporaries sized once, nothing allocated in the sample loop). Per sample,
/// after the plant output and the error e_k (simulation.hpp, step 1):
///   v_k = C_pre(e)_k;  s_k = C_s(v)_k (or v_k);  reset if s changed sign: x_r ← A_ρ x_r;
///   u_r = C_R x_r + D_R v_k;  w_k = u_r + C_par(v)_k;  u_k = C_pos(w)_k + feedforward_k,
/// every linear block by Tustin with its direct feed-through, R by the ZOH of its own state
/// equation with v_k held, and each state advanced with its input of sample k.
#include <cmath>

#include "resetlab/simulation/simulation.hpp"
#include "simulation_loop.hpp"

namespace resetlab::detail {

namespace {

using Eigen::MatrixXd;
using Eigen::VectorXd;

// A discretised linear block with its state and a temporary for the update.
struct BlockState {
  DiscreteBlock block;
  VectorXd x, t;

  explicit BlockState(DiscreteBlock b) : block(std::move(b)), x(VectorXd::Zero(block.order())), t(x) {}
  // w_k = cᵀx + d v_k, then x ← a x + b v_k.
  double step(double v) {
    if (block.order() == 0) return block.d * v;
    const double w = block.c.dot(x) + block.d * v;
    t.noalias() = block.a * x;
    t.noalias() += block.b * v;
    x.swap(t);
    return w;
  }
};

DiscreteBlock postBlock(const DiscreteLoop& d) {
  DiscreteBlock b;
  b.a = d.ac;
  b.b = d.bc.rows() ? VectorXd(d.bc.col(0)) : VectorXd::Zero(0);
  b.c = d.cc;
  b.d = d.dc;
  return b;
}

class ChainKernel final : public LoopKernel {
 public:
  explicit ChainKernel(const DiscreteLoop& d)
      : ap_(d.ap),
        bp_(d.bp.col(0)),
        cp_(d.cp),
        boundedPlantStates_(d.boundedPlantStates),
        xp_(VectorXd::Zero(d.ap.rows())),
        tp_(xp_),
        pre_(d.pre),
        parallel_(d.parallel),
        post_(postBlock(d)),
        shaping_(d.shaping.value_or(DiscreteBlock{})),
        hasShaping_(d.shaping.has_value()),
        hasReset_(d.hasReset && d.ar.rows() > 0),
        ar_(d.ar),
        br_(d.br.rows() ? VectorXd(d.br.col(0)) : VectorXd::Zero(0)),
        cr_(d.cr),
        aRho_(d.aRho),
        dr_(d.dr),
        xr_(VectorXd::Zero(d.ar.rows())),
        tr_(xr_) {}

  std::unique_ptr<LoopKernel> clone() const override { return std::make_unique<ChainKernel>(*this); }

  void zeroStates() override {
    xp_.setZero();
    xr_.setZero();
    for (BlockState* b : {&pre_, &parallel_, &post_, &shaping_}) b->x.setZero();
  }

  std::size_t run(std::size_t count, const double* r, const double* ff, const double* n, const Outputs& out) override {
    if (diverged) return 0;
    const double b = bound;
    std::size_t i = 0;
    for (; i < count; ++i) {
      const double y = cp_.dot(xp_);
      if (!(std::abs(y) <= b && within(xp_, boundedPlantStates_, b) && within(xr_, b) && within(pre_.x, b) &&
            within(parallel_.x, b) && within(post_.x, b) && within(shaping_.x, b))) {
        markAt(i);
        break;
      }
      const double ri = r ? r[i] : 0.0;
      const double e = ri - (n ? y + n[i] : y);
      const double v = pre_.step(e);
      double ur = 0.0;
      bool jump = false;
      if (hasReset_) {
        const double trigger = hasShaping_ ? shaping_.step(v) : v;
        jump = resetCondition(trigger, triggerPrevious);
        triggerPrevious = trigger;
        if (jump) {
          tr_.noalias() = aRho_ * xr_;
          xr_.swap(tr_);
          ++resets;
        }
        ur = cr_.dot(xr_) + dr_ * v;
        tr_.noalias() = ar_ * xr_;
        tr_.noalias() += br_ * v;
        xr_.swap(tr_);
      }
      const double w = ur + parallel_.step(v);
      const double uc = post_.step(w);
      const double u = ff ? uc + ff[i] : uc;
      if (!std::isfinite(u)) {
        markAt(i);
        break;
      }
      out.write(i, k + i, samplingHz, ri, y, u, jump);
      tp_.noalias() = ap_ * xp_;
      tp_.noalias() += bp_ * u;
      xp_.swap(tp_);
    }
    if (!diverged) k += i;
    return i;
  }

 private:
  void markAt(std::size_t i) {
    k += i;
    markDiverged();
  }

  MatrixXd ap_;
  VectorXd bp_, cp_;
  Eigen::Index boundedPlantStates_;  // the physical plant states; the rest are delayed forces
  VectorXd xp_, tp_;
  BlockState pre_, parallel_, post_, shaping_;
  bool hasShaping_;
  bool hasReset_;
  MatrixXd ar_;
  VectorXd br_, cr_;
  MatrixXd aRho_;
  double dr_;
  VectorXd xr_, tr_;
};

}  // namespace

std::unique_ptr<LoopKernel> makeChainKernel(const DiscreteLoop& d) {
  return std::make_unique<ChainKernel>(d);
}

}  // namespace resetlab::detail
