// SPDX-License-Identifier: GPL-3.0-or-later
// The sampled loop (simulation.hpp) for the chain of controller.hpp: partial reset, the shaping
// filter in the trigger and the chain kernel, against hand-written recursions.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <vector>

#include "resetlab/reset/controller.hpp"
#include "resetlab/base/errors.hpp"
#include "resetlab/reset/reset_element.hpp"
#include "resetlab/simulation/simulation.hpp"
#include "resetlab/structures/structures.hpp"

namespace resetlab {
namespace {

// So heavy that in 100 samples y stays below 1e−20 m: e = r − y is r to 1e−14 relative.
const MassSpringDamper kHeavy{1e12, 0.0, 0.0};

// s/s: unity, but not stored as 1, so the chain kernel runs.
const TransferFunction kUnityInDisguise{{1.0, 0.0}, {1.0, 0.0}};

// Two states, x₁ reset with γ and x₂ never (A_ρ = diag(γ, 1)):
//   A_R = diag(−a, −b), B_R = [a; b], C_R = [1 1], D_R = 0.
ResetElement partialReset(double a, double b, double gamma) {
  Eigen::MatrixXd aR(2, 2), bR(2, 1), cR(1, 2), dR(1, 1), rho(2, 2);
  aR << -a, 0.0, 0.0, -b;
  bR << a, b;
  cR << 1.0, 1.0;
  dR << 0.0;
  rho << gamma, 0.0, 0.0, 1.0;
  return resetElement(aR, bR, cR, dR, rho);
}

// ZOH of each state, p = e^{−ah}, q = e^{−bh}. From rest with e = 1 for k < 10:
// x₁ = 1 − p^k, x₂ = 1 − q^k. At k = 10, e = −1: the reset x₁ ← γx₁ before the output, so
//   u₁₀ = γ(1 − p¹⁰) + (1 − q¹⁰),
//   x₁,₁₁ = pγ(1 − p¹⁰) − (1 − p),  x₂,₁₁ = q(1 − q¹⁰) − (1 − q),  u₁₁ = x₁,₁₁ + x₂,₁₁,
// and no reset at k = 11 (e stays −1).
std::vector<double> partialResetOracle(double p, double q, double gamma) {
  std::vector<double> u;
  for (int k = 0; k < 10; ++k) u.push_back((1.0 - std::pow(p, k)) + (1.0 - std::pow(q, k)));
  const double x1 = gamma * (1.0 - std::pow(p, 10)), x2 = 1.0 - std::pow(q, 10);
  u.push_back(x1 + x2);
  u.push_back((p * x1 - (1.0 - p)) + (q * x2 - (1.0 - q)));
  return u;
}

TEST(SimulationPartialReset, OnlyTheResetStateJumps) {
  const double fs = 1000.0, a = 200.0, b = 30.0, gamma = -0.4;
  const double p = std::exp(-a / fs), q = std::exp(-b / fs);
  const std::vector<double> expected = partialResetOracle(p, q, gamma);
  std::vector<double> e(12, 1.0);
  e[10] = e[11] = -1.0;
  const ResetElementResponse alone = simulateResetElement(partialReset(a, b, gamma), fs, e);
  for (std::size_t k = 0; k < e.size(); ++k) EXPECT_NEAR(alone.output[k], expected[k], 1e-14) << "k = " << k;
  EXPECT_EQ(alone.resetCount, 1u);
  EXPECT_EQ(alone.reset[10], 1);

  // The same element in the closed loop, C_pos = 1 on a plant that does not move: u_k is R's
  // output, through the series kernel and through the chain kernel.
  for (const bool chain : {false, true}) {
    Controller c;
    c.resetElement = partialReset(a, b, gamma);
    if (chain) c.pre = kUnityInDisguise;
    SimulationInput in;
    for (double v : e) in.reference.push_back(v * 1e-6);
    const SimulationResult r = simulateClosedLoop(c, kHeavy, fs, in);
    ASSERT_EQ(r.u.size(), e.size());
    for (std::size_t k = 0; k < e.size(); ++k) EXPECT_NEAR(r.u[k], 1e-6 * expected[k], 1e-19) << "chain " << chain << " k " << k;
    EXPECT_EQ(r.resetCount, 1u);
  }
}

// The Tustin image of N(s)/D(s) (same degree n, highest power first) as a difference equation in
// z⁻¹, expanded by hand: s^k → (2/h)^k (1 − z⁻¹)^k (1 + z⁻¹)^{n−k}.
struct Recursion {
  std::vector<double> b, a;  // Σ a_i w_{k−i} = Σ b_i v_{k−i}
};

std::vector<double> times(const std::vector<double>& p, double c0, double c1) {  // p·(c0 + c1 z⁻¹)
  std::vector<double> out(p.size() + 1, 0.0);
  for (std::size_t i = 0; i < p.size(); ++i) {
    out[i] += c0 * p[i];
    out[i + 1] += c1 * p[i];
  }
  return out;
}

Recursion tustin(const std::vector<double>& num, const std::vector<double>& den, double h) {
  const std::size_t n = den.size() - 1;
  const auto map = [&](const std::vector<double>& poly) {
    std::vector<double> out(n + 1, 0.0);
    for (std::size_t i = 0; i < poly.size(); ++i) {
      const std::size_t k = poly.size() - 1 - i;  // power of s
      std::vector<double> term{std::pow(2.0 / h, static_cast<double>(k)) * poly[i]};
      for (std::size_t m = 0; m < k; ++m) term = times(term, 1.0, -1.0);
      for (std::size_t m = k; m < n; ++m) term = times(term, 1.0, 1.0);
      for (std::size_t m = 0; m <= n; ++m) out[m] += term[m];
    }
    return out;
  };
  return {map(num), map(den)};
}

std::vector<double> filter(const Recursion& f, const std::vector<double>& v) {
  std::vector<double> w(v.size(), 0.0);
  for (std::size_t k = 0; k < v.size(); ++k) {
    double acc = 0.0;
    for (std::size_t i = 0; i < f.b.size() && i <= k; ++i) acc += f.b[i] * v[k - i];
    for (std::size_t i = 1; i < f.a.size() && i <= k; ++i) acc -= f.a[i] * w[k - i];
    w[k] = acc / f.a[0];
  }
  return w;
}

TEST(SimulationShapingFilter, TheResetFiresOnTheSignChangesOfTheFilteredError) {
  const double fs = 20000.0, h = 1.0 / fs;
  const double w1 = 2.0 * kPi * 40.0, w2 = 2.0 * kPi * 400.0, wn = 2.0 * kPi * 60.0;
  // First, second and third order: the series kernel's fixed sizes and the chain kernel.
  const std::vector<std::pair<std::vector<double>, std::vector<double>>> filters = {
      {{1.0 / w1, 1.0}, {1.0 / w2, 1.0}},
      {{1.0}, {1.0 / (wn * wn), 0.2 / wn, 1.0}},
      {{0.0, 0.0, 1.0 / w1, 1.0}, {1.0 / (wn * wn * w2), 0.2 / (wn * w2) + 1.0 / (wn * wn), 0.2 / wn + 1.0 / w2, 1.0}}};
  std::vector<double> e(2000);
  for (std::size_t k = 0; k < e.size(); ++k) {
    const double t = static_cast<double>(k) * h;
    e[k] = std::sin(2.0 * kPi * 25.0 * t) + 0.6 * std::sin(2.0 * kPi * 330.0 * t + 0.4);
  }
  for (const auto& [num, den] : filters) {
    std::vector<double> paddedNum(den.size() - num.size(), 0.0);
    paddedNum.insert(paddedNum.end(), num.begin(), num.end());
    const std::vector<double> trigger = filter(tustin(paddedNum, den, h), e);
    std::vector<std::uint8_t> expected(e.size(), 0);
    for (std::size_t k = 0; k < e.size(); ++k) expected[k] = resetCondition(trigger[k], k ? trigger[k - 1] : 0.0) ? 1 : 0;
    const TransferFunction cs = tf(num, den);
    const ResetElementResponse alone = simulateResetElement(gfore(300.0, 0.0), fs, e, cs);
    for (const bool chain : {false, true}) {
      Controller c;
      c.resetElement = gfore(300.0, 0.0);
      c.shapingFilter = cs;
      if (chain) c.pre = kUnityInDisguise;
      SimulationInput in;
      for (double v : e) in.reference.push_back(v * 1e-6);
      const SimulationResult r = simulateClosedLoop(c, kHeavy, fs, in);
      ASSERT_EQ(r.reset.size(), e.size());
      std::size_t fired = 0;
      for (std::size_t k = 0; k < e.size(); ++k) {
        ASSERT_EQ(r.reset[k], expected[k]) << "order " << den.size() - 1 << " chain " << chain << " k " << k;
        ASSERT_EQ(alone.reset[k], expected[k]) << "order " << den.size() - 1 << " k " << k;
        fired += expected[k];
      }
      EXPECT_GE(fired, 4u);  // the 25 Hz crossings at least (2.5 periods)
      // The element integrates e itself: its output is the element's alone, times 1e−6.
      for (std::size_t k = 0; k < e.size(); ++k) ASSERT_NEAR(r.u[k], 1e-6 * alone.output[k], 1e-18) << k;
    }
  }
}

// The first harmonic of the element's steady-state response to a sinusoid, with the reset on
// C_s e, against shapedSidf (DESIGN §3.13: ≤ 1 % and 0.5° up to f_s/50). As for the plain DF
// (simulation_test.cpp), the input e_k = sin(ωkh + ωh/2 + θ₀) holds as a staircase whose first
// harmonic is sinc(ωh/2) sin(ωt + θ₀); C_s of it crosses zero at ωt = φ − θ₀ + mπ, φ = −∠C_s(jω).
// θ₀ = φ − jωh (j = round(φ/ωh)) puts those instants on samples, where the sampled trigger, which
// crosses half a sample earlier, fires. The continuous output's harmonic is integrated exactly
// from the samples: x(t_k + τ) = e_k + (x_k⁺ − e_k)e^{−ω_r τ} for the GFORE.
TEST(SimulationShapingFilter, FirstHarmonicMatchesTheShapedDescribingFunction) {
  const double fs = 20000.0, h = 1.0 / fs, wr = 2.0 * kPi * 100.0;
  const TransferFunction cs = tf({1.0 / (2.0 * kPi * 50.0), 1.0}, {1.0 / (2.0 * kPi * 500.0), 1.0});
  for (double gamma : {0.0, 0.4}) {
    const ResetElement element = gfore(wr, gamma);
    for (double f : {25.0, 50.0, 100.0, 200.0, 400.0}) {  // f_s/f = 800 … 50, all even
      const double w = 2.0 * kPi * f, phi = shapingPhase(cs, w);
      const double theta0 = phi - w * h * std::round(phi / (w * h));
      const auto perPeriod = static_cast<std::size_t>(std::lround(fs / f));
      const std::size_t n = 40 * perPeriod, window = 10 * perPeriod;
      std::vector<double> e(n);
      for (std::size_t k = 0; k < n; ++k) e[k] = std::sin(w * static_cast<double>(k) * h + w * h / 2.0 + theta0);
      const ResetElementResponse r = simulateResetElement(element, fs, e, cs);
      std::size_t inWindow = 0;
      for (std::size_t k = n - window; k < n; ++k) inWindow += r.reset[k];
      ASSERT_EQ(inWindow, 20u) << f;  // two per period
      const Complex jw(0.0, w), pole(wr, w);
      Complex exact = 0.0;
      for (std::size_t k = n - window; k < n; ++k) {
        const Complex rot = std::polar(1.0, -w * static_cast<double>(k) * h);
        exact += rot * (e[k] * (1.0 - std::exp(-jw * h)) / jw + (r.output[k] - e[k]) * (1.0 - std::exp(-pole * h)) / pole);
      }
      exact *= 2.0 / (static_cast<double>(window) * h);
      const double x = w * h / 2.0;
      const Complex held = Complex(0.0, -1.0) * (std::sin(x) / x) * std::polar(1.0, theta0);
      const Complex expected = shapedSidf(element, w, 1, phi);
      EXPECT_NEAR(std::abs(exact / held) / std::abs(expected), 1.0, 0.01) << "γ " << gamma << ", f " << f;
      EXPECT_NEAR(radToDeg(std::arg(exact / held / expected)), 0.0, 0.5) << "γ " << gamma << ", f " << f;
      // The filter matters: the plain DF is off by more than that.
      if (gamma == 0.0) {
        EXPECT_GT(std::abs(expected / describingFunction(element, w) - 1.0), 0.02) << f;
      }
    }
  }
}

TEST(SimulationChain, AChainWithUnitBlocksIsTheSeriesLoop) {
  // C_pre = s/s and C_par = 0 run on the chain kernel; the numbers are the series kernel's up to
  // the rounding of another realisation.
  const double wc = 2.0 * kPi * 150.0;
  const ResetPidParameters rp{4.6e5, wc / 10.0, wc / 5.0, 7.0 * wc, 3.0, 0.2};
  SimulationInput in;
  for (std::size_t k = 0; k < 6000; ++k) {
    const double t = static_cast<double>(k) / 20000.0;
    in.reference.push_back(400e-9 * std::sin(2.0 * kPi * 40.0 * t));
    in.noise.push_back(20e-9 * std::sin(2.0 * kPi * 1234.5 * t + 0.3));
  }
  for (const std::optional<TransferFunction>& cs :
       {std::optional<TransferFunction>{}, std::optional<TransferFunction>{tf({1.0 / 300.0, 1.0}, {1.0 / 3000.0, 1.0})},
        std::optional<TransferFunction>{tf({1.0}, {1.0 / 9e4, 0.01, 1.0})}}) {
    const Controller series = makeResetPid(rp, cs);
    Controller chain = series;
    chain.pre = kUnityInDisguise;
    const SimulationResult a = simulateClosedLoop(series, MassSpringDamper{}, 20000.0, in);
    const SimulationResult b = simulateClosedLoop(chain, MassSpringDamper{}, 20000.0, in);
    ASSERT_FALSE(a.diverged);
    ASSERT_EQ(a.y.size(), b.y.size());
    double scale = 0.0;
    for (double y : a.y) scale = std::max(scale, std::abs(y));
    for (std::size_t k = 0; k < a.y.size(); ++k) ASSERT_NEAR(b.y[k], a.y[k], 1e-9 * scale) << k;
    EXPECT_EQ(a.reset, b.reset);
    EXPECT_GT(a.resetCount, 20u);
  }
}

// A linear chain (no R) with C_pre on the chain kernel is C_pos C_pre (controller.hpp, and what
// the export writes: w = v): the Tustin image of a product is the product of the images, so the
// series loop with C_pos C_pre gives the same run up to the rounding of another realisation.
TEST(SimulationChain, ALinearChainIsCPosAfterCPre) {
  const double wc = 2.0 * kPi * 150.0;
  Controller chain = makePid({4.6e5, wc / 10.0, wc / 3.0, 3.0 * wc, 7.0 * wc});
  chain.pre = tf({1.0 / 300.0, 1.0}, {1.0 / 3000.0, 1.0});
  Controller series = chain;
  series.pre = tf({1.0}, {1.0});
  series.linearPart = chain.linearPart * chain.pre;
  SimulationInput in;
  for (std::size_t k = 0; k < 4000; ++k) in.reference.push_back(400e-9 * std::sin(2.0 * kPi * 40.0 * static_cast<double>(k) / 20000.0));
  const SimulationResult a = simulateClosedLoop(series, MassSpringDamper{}, 20000.0, in);
  const SimulationResult b = simulateClosedLoop(chain, MassSpringDamper{}, 20000.0, in);
  ASSERT_FALSE(a.diverged);
  ASSERT_EQ(a.u.size(), b.u.size());
  double scale = 0.0;
  for (const double u : a.u) scale = std::max(scale, std::abs(u));
  ASSERT_GT(scale, 0.0);
  for (std::size_t k = 0; k < a.u.size(); ++k) ASSERT_NEAR(b.u[k], a.u[k], 1e-9 * scale) << k;
}

TEST(SimulationChain, ParallelPathAddsToTheResetOutput) {
  // PCI k(p[1/s]₀ + (1 − p)/s) with C_pos = 1 on a plant that does not move, e = 1: between
  // resets both integrators ramp by ZOH / Tustin steps; R: x_k = kh; C_par (Tustin of (1 − p)k/s):
  // w_k = (1 − p)k h(k + 1/2)... summed: u_k = pk·kh + (1 − p)k·h(k + 1/2) (no sign change, no reset).
  const double fs = 1000.0, h = 1.0 / fs, k = 2.0, p = 0.3;
  SimulationInput in;
  in.reference.assign(50, 1e-6);
  const SimulationResult r = simulateClosedLoop(makePci({k, p}), kHeavy, fs, in);
  for (std::size_t i = 0; i < 50; ++i) {
    const double n = static_cast<double>(i);
    EXPECT_NEAR(r.u[i], 1e-6 * (p * k * n * h + (1.0 - p) * k * h * (n + 0.5)), 1e-18) << i;
  }
  EXPECT_EQ(r.resetCount, 0u);
}

TEST(SimulationChain, AnInvalidChainIsRejected) {
  Controller c;
  c.parallel = tf({1.0}, {1.0});  // C_par without R
  SimulationInput in;
  in.reference.assign(10, 0.0);
  EXPECT_THROW(simulateClosedLoop(c, MassSpringDamper{}, 20000.0, in), InputError);
  Controller improper = makeClegg({1.0, 0.0});
  improper.pre = tf({1.0, 0.0}, {1.0});
  EXPECT_THROW(simulateClosedLoop(improper, MassSpringDamper{}, 20000.0, in), InputError);
  EXPECT_THROW(simulateResetElement(gfore(1.0, 0.0), 1000.0, std::vector<double>(3, 0.0), tf({1.0, 0.0}, {1.0})), InputError);
}

}  // namespace
}  // namespace resetlab
