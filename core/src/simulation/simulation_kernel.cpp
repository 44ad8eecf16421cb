// SPDX-License-Identifier: GPL-3.0-or-later
/// @file simulation_kernel.cpp
/// The series kernel of the sampled loop (C_pre = 1, C_par = 0): a template on the state
/// dimensions (plant, C_pos, R, shaping filter) so the paper's loops (2 + 2 + 1 + 0 and
/// 2 + 3 + 0 + 0 states) run on fixed-size, unrolled matrices; the other sizes without a shaping
/// filter take the dynamic instantiation. Nothing is allocated inside the sample loop.
#include <cmath>

#include "resetlab/simulation/simulation.hpp"
#include "simulation_loop.hpp"

namespace resetlab::detail {

namespace {

using Eigen::Dynamic;
using Eigen::VectorXd;

// A zero dimension is stored as size 1 and never used (guarded by `if constexpr`).
constexpr int storage(int n) { return n == 0 ? 1 : n; }

template <int N>
using Vec = Eigen::Matrix<double, storage(N), 1>;
template <int N>
using Mat = Eigen::Matrix<double, storage(N), storage(N)>;

template <int N>
Vec<N> zeros(Eigen::Index n) {
  if constexpr (N == Dynamic) {
    return VectorXd::Zero(n);
  } else {
    return Vec<N>::Zero();
  }
}

template <int N>
bool within(const Vec<N>& x, double bound) {
  if constexpr (N == 0) {
    return true;
  } else {
    bool ok = true;
    for (Eigen::Index i = 0; i < x.size(); ++i) ok &= std::abs(x[i]) <= bound;  // false for NaN
    return ok;
  }
}

// The plant's check: a fixed-size plant has no delay states; a dynamic one checks its first n
// (physical) states only, the rest being the delayed forces.
template <int N>
bool plantWithin(const Vec<N>& x, Eigen::Index n, double bound) {
  if constexpr (N == Dynamic) {
    return detail::within(x, n, bound);
  } else {
    return within<N>(x, bound);
  }
}

template <int NP, int NC, int NR, int NS>
class Kernel final : public LoopKernel {
 public:
  explicit Kernel(const DiscreteLoop& d) {
    ap_ = d.ap;
    bp_ = d.bp;
    cp_ = d.cp;
    boundedPlantStates_ = d.boundedPlantStates;
    if constexpr (NC != 0) {
      ac_ = d.ac;
      bc_ = d.bc;
      cc_ = d.cc;
    }
    dc_ = d.dc;
    hasReset_ = d.hasReset;
    if constexpr (NR != 0) {
      ar_ = d.ar;
      br_ = d.br;
      cr_ = d.cr;
      aRho_ = d.aRho;
    }
    dr_ = d.dr;
    if constexpr (NS != 0) {
      as_ = d.shaping->a;
      bs_ = d.shaping->b;
      cs_ = d.shaping->c;
      ds_ = d.shaping->d;
    }
    xp_ = zeros<NP>(d.ap.rows());
    xc_ = zeros<NC>(d.ac.rows());
    xr_ = zeros<NR>(d.ar.rows());
    xs_ = zeros<NS>(NS == 0 ? 0 : d.shaping->order());
  }

  std::unique_ptr<LoopKernel> clone() const override { return std::make_unique<Kernel>(*this); }

  void zeroStates() override {
    xp_.setZero();
    xc_.setZero();
    xr_.setZero();
    xs_.setZero();
  }

  std::size_t run(std::size_t count, const double* r, const double* ff, const double* n, const Outputs& out) override {
    if (diverged) return 0;
    // Work on local copies (kept in registers for the fixed sizes; one allocation per block for
    // the dynamic ones), written back at the end.
    Vec<NP> xp = xp_, tp = xp_;
    Vec<NC> xc = xc_, tc = xc_;
    Vec<NR> xr = xr_, tr = xr_;
    Vec<NS> xs = xs_, ts = xs_;
    const bool reset = resetActive();
    const double b = bound;
    double ePrev = triggerPrevious;
    std::size_t fired = 0;
    std::size_t i = 0;
    for (; i < count; ++i) {
      const double y = cp_.dot(xp);
      if (!(std::abs(y) <= b && plantWithin<NP>(xp, boundedPlantStates_, b) && within<NC>(xc, b) && within<NR>(xr, b) && within<NS>(xs, b))) {
        markAt(i);
        break;
      }
      const double ri = r ? r[i] : 0.0;
      const double e = ri - (n ? y + n[i] : y);
      double trigger = e;
      double ur = e;
      bool jump = false;
      if constexpr (NR != 0) {
        if (reset) {
          if constexpr (NS != 0) {
            trigger = cs_.dot(xs) + ds_ * e;
            ts.noalias() = as_ * xs;
            ts.noalias() += bs_ * e;
            xs = ts;
          }
          jump = resetCondition(trigger, ePrev);
          if (jump) {
            if constexpr (NR == 1) {
              xr[0] *= aRho_(0, 0);
            } else {
              tr.noalias() = aRho_ * xr;
              xr = tr;
            }
            ++fired;
          }
          ur = cr_.dot(xr) + dr_ * e;
          tr.noalias() = ar_ * xr;
          tr.noalias() += br_ * e;
          xr = tr;
        }
      }
      ePrev = trigger;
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
      out.write(i, k + i, samplingHz, ri, y, u, jump);
      tp.noalias() = ap_ * xp;
      tp.noalias() += bp_ * u;
      xp = tp;
    }
    if (!diverged) k += i;
    xp_ = xp;
    xc_ = xc;
    xr_ = xr;
    xs_ = xs;
    triggerPrevious = ePrev;
    resets += fired;
    return i;
  }

 private:
  bool resetActive() const {
    if constexpr (NR == 0) {
      return false;
    } else if constexpr (NR == Dynamic) {
      return hasReset_ && xr_.size() > 0;
    } else {
      return hasReset_;
    }
  }
  void markAt(std::size_t i) {
    k += i;
    markDiverged();
  }

  Mat<NP> ap_;
  Vec<NP> bp_, cp_, xp_;
  Eigen::Index boundedPlantStates_ = 0;
  Mat<NC> ac_;
  Vec<NC> bc_, cc_, xc_;
  double dc_ = 0.0;
  bool hasReset_ = false;
  Mat<NR> ar_, aRho_;
  Vec<NR> br_, cr_, xr_;
  double dr_ = 0.0;
  Mat<NS> as_;
  Vec<NS> bs_, cs_, xs_;
  double ds_ = 0.0;
};

template <int NP, int NC>
std::unique_ptr<LoopKernel> makeWithReset(const DiscreteLoop& d) {
  const auto nr = d.ar.rows();
  if (d.shaping) {
    // A shaping filter on a one-state R: fixed sizes up to second order, else the chain kernel.
    if (!d.hasReset || nr != 1) return nullptr;
    if (d.shaping->order() == 1) return std::make_unique<Kernel<NP, NC, 1, 1>>(d);
    if (d.shaping->order() == 2) return std::make_unique<Kernel<NP, NC, 1, 2>>(d);
    return nullptr;
  }
  if (!d.hasReset || nr == 0) return std::make_unique<Kernel<NP, NC, 0, 0>>(d);
  if (nr == 1) return std::make_unique<Kernel<NP, NC, 1, 0>>(d);
  return std::make_unique<Kernel<Dynamic, Dynamic, Dynamic, 0>>(d);
}

}  // namespace

std::unique_ptr<LoopKernel> makeSeriesKernel(const DiscreteLoop& d) {
  if (!d.series) return nullptr;
  if (d.ap.rows() == 2) {
    switch (d.ac.rows()) {
      case 0:
        return makeWithReset<2, 0>(d);
      case 1:
        return makeWithReset<2, 1>(d);
      case 2:
        return makeWithReset<2, 2>(d);
      case 3:
        return makeWithReset<2, 3>(d);
      case 4:
        return makeWithReset<2, 4>(d);
      default:
        break;
    }
  }
  if (d.shaping) return nullptr;
  return std::make_unique<Kernel<Dynamic, Dynamic, Dynamic, 0>>(d);
}

}  // namespace resetlab::detail
