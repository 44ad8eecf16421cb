// SPDX-License-Identifier: GPL-3.0-or-later
/// @file simulation.cpp
/// The sampled closed loop of DESIGN §3.8. The per-sample kernel is a template on the state
/// dimensions (plant, Σ_nr, reset element) so the paper's loops (2 + 2 + 1 and 2 + 3 + 0 states)
/// run on fixed-size, unrolled matrices; any other size takes the dynamic instantiation. Nothing
/// is allocated inside the sample loop.
#include "resetlab/simulation.hpp"

#include <cmath>
#include <string>

#include "resetlab/errors.hpp"
#include "resetlab/format.hpp"
#include "resetlab/state_space.hpp"

namespace resetlab {

namespace {

using Eigen::Dynamic;
using Eigen::MatrixXd;
using Eigen::VectorXd;

// Where the kernel writes one block of samples; any pointer may be null (not recorded).
struct Outputs {
  double* t = nullptr;
  double* r = nullptr;
  double* y = nullptr;
  double* e = nullptr;
  double* u = nullptr;
  std::uint8_t* reset = nullptr;
};

// The discretised loop in dynamic matrices, before it is moved into a kernel.
struct DiscreteLoop {
  MatrixXd ap, bp;  // plant, physical coordinates [y, ẏ, …]
  VectorXd cp;      // y = cpᵀ x_p
  MatrixXd ac, bc;  // Σ_nr (Tustin)
  VectorXd cc;
  double dc = 0.0;
  bool hasReset = false;
  MatrixXd ar, br, aRho;  // reset element (ZOH)
  VectorXd cr;
  double dr = 0.0;
};

void requireSampling(double samplingHz) {
  if (!std::isfinite(samplingHz) || samplingHz <= 0.0)
    throw InputError("sampling_hz must be finite and > 0, got " + formatNumber(samplingHz));
}

// Exact ZOH of the plant, then the similarity transform T = [C; CA; …; CA^{n−1}] (the observability
// matrix) so that the plant state is [y, ẏ, …]: for the all-pole mass-spring-damper CB = 0, so
// these are position and velocity. ZOH commutes with a similarity transform, so the discrete
// transfer function is unchanged.
void discretisePlant(const MassSpringDamper& plant, double h, DiscreteLoop& out) {
  validate(plant);
  const StateSpace ps = ss(plant.transferFunction());
  if (ps.D(0, 0) != 0.0) throw InputError("the plant must be strictly proper");
  const DiscreteStateSpace pd = c2dZoh(ps, h);
  const Eigen::Index n = ps.order();
  MatrixXd obs(n, n);
  MatrixXd row = ps.C;
  for (Eigen::Index i = 0; i < n; ++i) {
    obs.row(i) = row;
    row = row * ps.A;
  }
  const Eigen::FullPivLU<MatrixXd> lu(obs);
  if (lu.isInvertible()) {
    out.ap = obs * pd.A * lu.inverse();
    out.bp = obs * pd.B;
    out.cp = VectorXd::Unit(n, 0);  // C T⁻¹ = e₁ᵀ since the first row of T is C
  } else {
    out.ap = pd.A;
    out.bp = pd.B;
    out.cp = pd.C.transpose();
  }
}

DiscreteLoop discretise(const Controller& controller, const MassSpringDamper& plant, double samplingHz) {
  requireSampling(samplingHz);
  const double h = 1.0 / samplingHz;
  DiscreteLoop d;
  discretisePlant(plant, h, d);
  const StateSpace cs = ss(controller.linearPart);
  if (cs.order() == 0) {
    d.ac = MatrixXd::Zero(0, 0);
    d.bc = MatrixXd::Zero(0, 1);
    d.cc = VectorXd::Zero(0);
    d.dc = cs.D(0, 0);
  } else {
    const DiscreteStateSpace cd = c2dTustin(cs, h);
    d.ac = cd.A;
    d.bc = cd.B;
    d.cc = cd.C.transpose();
    d.dc = cd.D(0, 0);
  }
  if (controller.resetElement) {
    const ResetElement& re = *controller.resetElement;
    const DiscreteStateSpace rd = c2dZoh(re.baseLinear(), h);
    d.hasReset = true;
    d.ar = rd.A;
    d.br = rd.B;
    d.cr = re.C_R.transpose();
    d.dr = re.D_R(0, 0);
    d.aRho = re.aRho;
  } else {
    d.ar = MatrixXd::Zero(0, 0);
    d.br = MatrixXd::Zero(0, 1);
    d.cr = VectorXd::Zero(0);
    d.aRho = MatrixXd::Zero(0, 0);
  }
  return d;
}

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

}  // namespace

struct ClosedLoopSimulator::Impl {
  double samplingHz = 0.0;
  double bound = 1.0;
  std::size_t k = 0;
  double ePrevious = 0.0;
  bool diverged = false;
  std::optional<double> divergenceTime;
  std::size_t resets = 0;

  Impl() = default;
  Impl(const Impl&) = default;
  Impl& operator=(const Impl&) = delete;
  virtual ~Impl() = default;
  virtual std::unique_ptr<Impl> clone() const = 0;
  virtual void zeroStates() = 0;
  // Runs up to `count` samples; any input pointer may be null (zero). Returns the samples run.
  virtual std::size_t run(std::size_t count, const double* r, const double* ff, const double* n,
                          const Outputs& out) = 0;

  void restart() {
    k = 0;
    ePrevious = 0.0;
    diverged = false;
    divergenceTime.reset();
    resets = 0;
    zeroStates();
  }
  void markDiverged() {
    diverged = true;
    divergenceTime = static_cast<double>(k) / samplingHz;
  }
};

namespace {

// OutputIsFirstState: y = C_p x_p is x_p[0] (the physical coordinates of discretisePlant), read
// directly so that the product with C_p = [1, 0, …] is not on the sample's dependency chain (the
// same value: 1·x₀ + 0·x₁ = x₀ for the finite states the loop accepts).
template <int NP, int NC, int NR, bool OutputIsFirstState = false>
class Kernel final : public ClosedLoopSimulator::Impl {
 public:
  explicit Kernel(const DiscreteLoop& d) {
    ap_ = d.ap;
    bp_ = d.bp;
    cp_ = d.cp;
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
    xp_ = zeros<NP>(d.ap.rows());
    xc_ = zeros<NC>(d.ac.rows());
    xr_ = zeros<NR>(d.ar.rows());
  }

  std::unique_ptr<Impl> clone() const override { return std::make_unique<Kernel>(*this); }

  void zeroStates() override {
    xp_.setZero();
    xc_.setZero();
    xr_.setZero();
  }

  std::size_t run(std::size_t count, const double* r, const double* ff, const double* n, const Outputs& out) override {
    if (diverged) return 0;
    // Work on local copies (kept in registers for the fixed sizes; one allocation per block for
    // the dynamic ones), written back at the end.
    Vec<NP> xp = xp_, tp = xp_;
    Vec<NC> xc = xc_, tc = xc_;
    Vec<NR> xr = xr_, tr = xr_;
    const bool reset = resetActive();
    const double b = bound;
    double ePrev = ePrevious;
    std::size_t fired = 0;
    std::size_t i = 0;
    for (; i < count; ++i) {
      double y = 0.0;
      if constexpr (OutputIsFirstState) {
        y = xp[0];
      } else {
        y = cp_.dot(xp);
      }
      if (!(std::abs(y) <= b && within<NP>(xp, b) && within<NC>(xc, b) && within<NR>(xr, b))) {
        markAt(i);
        break;
      }
      const double ri = r ? r[i] : 0.0;
      const double e = ri - (n ? y + n[i] : y);
      double ur = e;
      bool jump = false;
      if constexpr (NR != 0) {
        if (reset) {
          jump = resetCondition(e, ePrev);
          if constexpr (NR == 1) {
            // A select rather than a branch: under measurement noise the reset fires at random.
            xr[0] *= jump ? aRho_(0, 0) : 1.0;
          } else if (jump) {
            tr.noalias() = aRho_ * xr;
            xr = tr;
          }
          fired += jump ? 1 : 0;
          ur = cr_.dot(xr) + dr_ * e;
          tr.noalias() = ar_ * xr;
          tr.noalias() += br_ * e;
          xr = tr;
        }
      }
      ePrev = e;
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
      if (out.t) out.t[i] = static_cast<double>(k + i) / samplingHz;
      if (out.r) out.r[i] = ri;
      if (out.y) out.y[i] = y;
      if (out.e) out.e[i] = ri - y;
      if (out.u) out.u[i] = u;
      if (out.reset) out.reset[i] = jump ? 1 : 0;
      tp.noalias() = ap_ * xp;
      tp.noalias() += bp_ * u;
      xp = tp;
    }
    if (!diverged) k += i;
    xp_ = xp;
    xc_ = xc;
    xr_ = xr;
    ePrevious = ePrev;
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
  Mat<NC> ac_;
  Vec<NC> bc_, cc_, xc_;
  double dc_ = 0.0;
  bool hasReset_ = false;
  Mat<NR> ar_, aRho_;
  Vec<NR> br_, cr_, xr_;
  double dr_ = 0.0;
};

template <int NP, int NC>
std::unique_ptr<ClosedLoopSimulator::Impl> makeWithReset(const DiscreteLoop& d) {
  const auto nr = d.ar.rows();
  const bool first = d.cp.size() == NP && d.cp == VectorXd::Unit(NP, 0);
  if (!d.hasReset || nr == 0) {
    if (first) return std::make_unique<Kernel<NP, NC, 0, true>>(d);
    return std::make_unique<Kernel<NP, NC, 0>>(d);
  }
  if (nr == 1) {
    if (first) return std::make_unique<Kernel<NP, NC, 1, true>>(d);
    return std::make_unique<Kernel<NP, NC, 1>>(d);
  }
  return std::make_unique<Kernel<Dynamic, Dynamic, Dynamic>>(d);
}

std::unique_ptr<ClosedLoopSimulator::Impl> makeKernel(const DiscreteLoop& d) {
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
  return std::make_unique<Kernel<Dynamic, Dynamic, Dynamic>>(d);
}

std::unique_ptr<ClosedLoopSimulator::Impl> build(const Controller& controller, const MassSpringDamper& plant,
                                                 double samplingHz, double divergenceBound) {
  if (std::isnan(divergenceBound) || divergenceBound <= 0.0)
    throw InputError("simulation divergence bound must be > 0, got " + formatNumber(divergenceBound));
  std::unique_ptr<ClosedLoopSimulator::Impl> impl = makeKernel(discretise(controller, plant, samplingHz));
  impl->samplingHz = samplingHz;
  impl->bound = divergenceBound;
  return impl;
}

void requireFinite(std::span<const double> v, const char* what) {
  for (std::size_t k = 0; k < v.size(); ++k) {
    if (!std::isfinite(v[k]))
      throw InputError(std::string("simulation ") + what + " must be finite, got " + formatNumber(v[k]) + " at sample " +
                       std::to_string(k));
  }
}

const double* optionalInput(std::span<const double> v, std::size_t count, const char* what) {
  requireFinite(v, what);
  if (v.empty()) return nullptr;
  if (v.size() != count) {
    throw InputError(std::string("simulation ") + what + " must be empty or hold " + std::to_string(count) +
                     " samples (one per reference sample), got " + std::to_string(v.size()));
  }
  return v.data();
}

}  // namespace

ClosedLoopSimulator::ClosedLoopSimulator(const Controller& controller, const MassSpringDamper& plant, double samplingHz,
                                         double divergenceBound)
    : impl_(build(controller, plant, samplingHz, divergenceBound)) {}

ClosedLoopSimulator::ClosedLoopSimulator(const ClosedLoopSimulator& other) : impl_(other.impl_->clone()) {}

ClosedLoopSimulator& ClosedLoopSimulator::operator=(const ClosedLoopSimulator& other) {
  if (this != &other) impl_ = other.impl_->clone();
  return *this;
}

ClosedLoopSimulator::ClosedLoopSimulator(ClosedLoopSimulator&&) noexcept = default;
ClosedLoopSimulator& ClosedLoopSimulator::operator=(ClosedLoopSimulator&&) noexcept = default;
ClosedLoopSimulator::~ClosedLoopSimulator() = default;

std::size_t ClosedLoopSimulator::advance(std::size_t count, std::span<const double> reference,
                                         std::span<const double> feedforward, std::span<const double> noise,
                                         std::span<double> y, std::span<std::uint8_t> resets) {
  const double* r = optionalInput(reference, count, "reference");
  const double* ff = optionalInput(feedforward, count, "feedforward");
  const double* n = optionalInput(noise, count, "noise");
  if (!y.empty() && y.size() != count)
    throw InputError("simulation output y must be empty or hold " + std::to_string(count) + " samples, got " +
                     std::to_string(y.size()));
  if (!resets.empty() && resets.size() != count)
    throw InputError("simulation output resets must be empty or hold " + std::to_string(count) + " samples, got " +
                     std::to_string(resets.size()));
  Outputs out;
  out.y = y.empty() ? nullptr : y.data();
  out.reset = resets.empty() ? nullptr : resets.data();
  return impl_->run(count, r, ff, n, out);
}

void ClosedLoopSimulator::restart() { impl_->restart(); }
double ClosedLoopSimulator::sampleTime() const { return 1.0 / impl_->samplingHz; }
std::size_t ClosedLoopSimulator::sampleIndex() const { return impl_->k; }
bool ClosedLoopSimulator::diverged() const { return impl_->diverged; }
std::optional<double> ClosedLoopSimulator::divergenceTime() const { return impl_->divergenceTime; }
std::size_t ClosedLoopSimulator::resetCount() const { return impl_->resets; }

void simulateClosedLoop(const Controller& controller, const MassSpringDamper& plant, double samplingHz,
                        const SimulationInput& input, const SimulationOptions& options, SimulationResult& result) {
  const std::unique_ptr<ClosedLoopSimulator::Impl> impl = build(controller, plant, samplingHz, options.divergenceBound);
  const std::size_t count = input.reference.size();
  requireFinite(input.reference, "reference");
  const double* r = count ? input.reference.data() : nullptr;
  const double* ff = optionalInput(input.feedforward, count, "feedforward");
  const double* n = optionalInput(input.noise, count, "noise");

  const std::size_t recorded = options.record ? count : 0;
  result.t.resize(recorded);
  result.r.resize(recorded);
  result.y.resize(count);
  result.e.resize(recorded);
  result.u.resize(recorded);
  result.reset.resize(recorded);
  Outputs out;
  out.y = result.y.data();
  if (options.record) {
    out.t = result.t.data();
    out.r = result.r.data();
    out.e = result.e.data();
    out.u = result.u.data();
    out.reset = result.reset.data();
  }
  const std::size_t done = count ? impl->run(count, r, ff, n, out) : 0;
  if (done < count) {
    for (std::vector<double>* v : {&result.t, &result.r, &result.y, &result.e, &result.u})
      if (!v->empty()) v->resize(done);
    if (!result.reset.empty()) result.reset.resize(done);
  }
  result.diverged = impl->diverged;
  result.divergenceTime = impl->divergenceTime;
  result.resetCount = impl->resets;
}

SimulationResult simulateClosedLoop(const Controller& controller, const MassSpringDamper& plant, double samplingHz,
                                    const SimulationInput& input, const SimulationOptions& options) {
  SimulationResult result;
  simulateClosedLoop(controller, plant, samplingHz, input, options, result);
  return result;
}

ResetElementResponse simulateResetElement(const ResetElement& element, double samplingHz,
                                          std::span<const double> input) {
  requireSampling(samplingHz);
  for (double e : input)
    if (!std::isfinite(e)) throw InputError("reset element input must be finite");
  const DiscreteStateSpace d = c2dZoh(element.baseLinear(), 1.0 / samplingHz);
  const VectorXd c = element.C_R.transpose();
  const double dr = element.D_R(0, 0);
  VectorXd x = VectorXd::Zero(element.order()), tmp = x;
  ResetElementResponse out;
  out.output.resize(input.size());
  out.reset.resize(input.size());
  double ePrev = 0.0;
  for (std::size_t k = 0; k < input.size(); ++k) {
    const double e = input[k];
    const bool jump = resetCondition(e, ePrev);
    if (jump) {
      tmp.noalias() = element.aRho * x;
      x = tmp;
      ++out.resetCount;
    }
    out.output[k] = c.dot(x) + dr * e;
    out.reset[k] = jump ? 1 : 0;
    tmp.noalias() = d.A * x;
    tmp.noalias() += d.B * e;
    x = tmp;
    ePrev = e;
  }
  return out;
}

}  // namespace resetlab
