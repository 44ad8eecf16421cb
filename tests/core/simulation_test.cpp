// SPDX-License-Identifier: GPL-3.0-or-later
// The sampled closed loop (DESIGN §3.8) against hand-derived discrete-time oracles.
#include "resetlab/simulation/simulation.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <vector>

#include "resetlab/reset/controller.hpp"
#include "resetlab/base/errors.hpp"
#include "resetlab/reset/reset_element.hpp"
#include "resetlab/structures/tuning.hpp"

namespace resetlab {
namespace {

double maxAbs(const std::vector<double>& v) {
  double m = 0.0;
  for (double x : v) m = std::max(m, std::abs(x));
  return m;
}

Controller gain(double k) {
  Controller c;
  c.linearPart = tf({k}, {1.0});
  return c;
}

// Double integrator P(s) = 1/(m s²) (c = k = 0) with a pure gain K, measurement noise n and
// feedforward f. ZOH: P_d(z) = β(z + 1)/(z − 1)², β = h²/(2m), so with zero initial state
//   y_k = 2y_{k−1} − y_{k−2} + β(u_{k−1} + u_{k−2}),   u_k = K(r_k − y_k − n_k) + f_k.
// The closed loop z² − (2 − g)z + (1 + g), g = Kβ, has |z|² = 1 + g: a slowly growing
// oscillation, which makes any wiring or timing error visible.
TEST(SimulationLinear, DoubleIntegratorWithGainMatchesDifferenceEquation) {
  const double fs = 1000.0, h = 1.0 / fs, m = 2.0;
  const double beta = h * h / (2.0 * m);
  const double K = 0.02 / beta;  // g = 0.02
  const std::size_t n = 400;
  SimulationInput in;
  for (std::size_t k = 0; k < n; ++k) {
    const double t = static_cast<double>(k) * h;
    in.reference.push_back(1.0e-3 * (1.0 + std::sin(7.0 * t)));
    in.noise.push_back(1.0e-5 * std::cos(31.0 * t));
    in.feedforward.push_back(0.3 * std::sin(3.0 * t));
  }
  SimulationOptions o;
  o.divergenceBound = 1e6;  // the velocity state grows past 1 m/s; not what is tested here
  const SimulationResult r = simulateClosedLoop(gain(K), MassSpringDamper{m, 0.0, 0.0}, fs, in, o);
  ASSERT_FALSE(r.diverged);
  ASSERT_EQ(r.y.size(), n);
  std::vector<double> y(n), u(n);
  for (std::size_t k = 0; k < n; ++k) {
    y[k] = (k >= 1 ? 2.0 * y[k - 1] + beta * u[k - 1] : 0.0) + (k >= 2 ? -y[k - 2] + beta * u[k - 2] : 0.0);
    u[k] = K * (in.reference[k] - y[k] - in.noise[k]) + in.feedforward[k];
  }
  const double ys = maxAbs(y), us = maxAbs(u);
  for (std::size_t k = 0; k < n; ++k) {
    ASSERT_NEAR(r.y[k], y[k], 1e-12 * ys) << "k = " << k;
    ASSERT_NEAR(r.u[k], u[k], 1e-12 * us) << "k = " << k;
    ASSERT_NEAR(r.e[k], in.reference[k] - y[k], 1e-12 * ys) << "k = " << k;  // true error r − y
    ASSERT_DOUBLE_EQ(r.t[k], static_cast<double>(k) / fs);
    ASSERT_EQ(r.r[k], in.reference[k]);
    ASSERT_EQ(r.reset[k], 0);
  }
  EXPECT_EQ(r.resetCount, 0u);
}

// The default stage with a first-order low-pass controller K/(s/ω + 1) (Tustin, so D ≠ 0).
// Plant ZOH in closed form: A = [0 1; −k/m −c/m] has eigenvalues σ ± jω_d, σ = −c/(2m),
// ω_d = √(k/m − σ²), and e^{Ah} = e^{σh}[cos(ω_d h) I + sin(ω_d h)/ω_d (A − σI)],
// Γ = A⁻¹(e^{Ah} − I)B with B = [0; 1/m]. Controller: s = (2/h)(z − 1)/(z + 1) gives
// C_d(z) = K(z + 1)/((1 + α)z + (1 − α)), α = 2/(ωh), i.e.
//   u_k = (K(e_k + e_{k−1}) − (1 − α)u_{k−1})/(1 + α).
TEST(SimulationLinear, DampedStageWithTustinLowPassMatchesClosedForm) {
  const double fs = 20000.0, h = 1.0 / fs;
  const MassSpringDamper p{1.759, 24.52, 2.137e5};
  const double K = 5.0e4, w = 2.0 * kPi * 300.0;
  Controller c;
  c.linearPart = tf({K}, {1.0 / w, 1.0});

  const double sigma = -p.damping / (2.0 * p.mass);
  const double wd = std::sqrt(p.stiffness / p.mass - sigma * sigma);
  const double a11 = 0.0, a12 = 1.0, a21 = -p.stiffness / p.mass, a22 = -p.damping / p.mass;
  const double ex = std::exp(sigma * h), cs = std::cos(wd * h), sn = std::sin(wd * h) / wd;
  const double f11 = ex * (cs + sn * (a11 - sigma)), f12 = ex * sn * a12;
  const double f21 = ex * sn * a21, f22 = ex * (cs + sn * (a22 - sigma));
  // Γ = A⁻¹(Φ − I)B, A⁻¹ = [a22 −a12; −a21 a11]/det, (Φ − I)B = [f12; f22 − 1]/m.
  const double det = a11 * a22 - a12 * a21;
  const double v1 = f12 / p.mass, v2 = (f22 - 1.0) / p.mass;
  const double g1 = (a22 * v1 - a12 * v2) / det, g2 = (-a21 * v1 + a11 * v2) / det;
  const double alpha = 2.0 / (w * h);

  const std::size_t n = 3000;
  SimulationInput in;
  for (std::size_t k = 0; k < n; ++k) in.reference.push_back(k < 5 ? 0.0 : 1.0e-6);
  const SimulationResult r = simulateClosedLoop(c, p, fs, in);
  ASSERT_EQ(r.y.size(), n);
  double x1 = 0.0, x2 = 0.0, uPrev = 0.0, ePrev = 0.0;
  std::vector<double> y(n);
  for (std::size_t k = 0; k < n; ++k) {
    y[k] = x1;
    const double e = in.reference[k] - x1;
    const double u = (K * (e + ePrev) - (1.0 - alpha) * uPrev) / (1.0 + alpha);
    const double nx1 = f11 * x1 + f12 * x2 + g1 * u;
    const double nx2 = f21 * x1 + f22 * x2 + g2 * u;
    x1 = nx1;
    x2 = nx2;
    uPrev = u;
    ePrev = e;
  }
  const double ys = maxAbs(y);
  ASSERT_GT(ys, 1e-7);
  for (std::size_t k = 0; k < n; ++k) ASSERT_NEAR(r.y[k], y[k], 1e-12 * ys) << "k = " << k;
}

// A Reset PID whose base linear loop (γ = 1) is stable on the default stage: with α = 3 the
// element's corner lies above ω_d, so the base system is a lead. (With the paper's α = 0.7 the
// base linear loop is unstable, DESIGN §3.7, and a γ = 1 run diverges.)
ResetPidParameters exampleResetPid(double gamma) {
  const double wc = 2.0 * kPi * 150.0;
  ResetPidParameters p;
  p.kp = 4.6e5;
  p.integratorCorner = wc / 10.0;
  p.derivativeCorner = wc / 5.0;
  p.lowPassCorner = 7.0 * wc;
  p.alpha = 3.0;
  p.gamma = gamma;
  return p;
}

SimulationInput sineWithNoise(std::size_t n, double fs) {
  SimulationInput in;
  for (std::size_t k = 0; k < n; ++k) {
    const double t = static_cast<double>(k) / fs;
    in.reference.push_back(400e-9 * std::sin(2.0 * kPi * 40.0 * t));
    in.noise.push_back(20e-9 * std::sin(2.0 * kPi * 1234.5 * t + 0.3));
  }
  return in;
}

// γ = 1: A_ρ = 1, so the reset loop is linear. Its reset element is discretised by ZOH:
// x⁺ = a x + (1 − a)e, u_r = x, a = e^{−ω_r h}, i.e. (1 − a)/(z − a). The continuous G(s) whose
// Tustin image is exactly that follows from z = (1 + sh/2)/(1 − sh/2):
//   G(s) = (1 − a)(1 − sh/2)/((1 − a) + (1 + a)sh/2).
// Tustin maps products to products, so the linear controller G·Σ_nr, simulated entirely by
// Tustin, is the same discrete system as the γ = 1 reset run, in a different realisation.
TEST(SimulationReset, GammaOneEqualsTheLinearLoop) {
  const double fs = 20000.0, h = 1.0 / fs;
  const Controller reset = makeResetPid(exampleResetPid(1.0));
  const double wr = 3.0 * (2.0 * kPi * 150.0 / 5.0);  // α ω_d
  const double a = std::exp(-wr * h);
  Controller linear;
  linear.linearPart = tf({-(1.0 - a) * h / 2.0, 1.0 - a}, {(1.0 + a) * h / 2.0, 1.0 - a}) * reset.linearPart;
  const MassSpringDamper p = defaultStage();
  const SimulationInput in = sineWithNoise(20000, fs);
  const SimulationResult rr = simulateClosedLoop(reset, p, fs, in);
  const SimulationResult rl = simulateClosedLoop(linear, p, fs, in);
  ASSERT_FALSE(rr.diverged);
  ASSERT_FALSE(rl.diverged);
  EXPECT_GT(rr.resetCount, 100u);  // the jumps happened, as identities
  EXPECT_EQ(rl.resetCount, 0u);
  const double ys = maxAbs(rl.y), us = maxAbs(rl.u);
  for (std::size_t k = 0; k < rl.y.size(); ++k) {
    ASSERT_NEAR(rr.y[k], rl.y[k], 1e-9 * ys) << "k = " << k;
    ASSERT_NEAR(rr.u[k], rl.u[k], 1e-9 * us) << "k = " << k;
  }
}

// γ < 1 does change the loop (so the γ = 1 comparison above is not vacuous).
TEST(SimulationReset, GammaBelowOneChangesTheResponse) {
  const double fs = 20000.0;
  const SimulationInput in = sineWithNoise(4000, fs);
  const SimulationResult r1 = simulateClosedLoop(makeResetPid(exampleResetPid(1.0)), defaultStage(), fs, in);
  const SimulationResult r5 = simulateClosedLoop(makeResetPid(exampleResetPid(0.5)), defaultStage(), fs, in);
  ASSERT_EQ(r1.y.size(), r5.y.size());
  double diff = 0.0;
  for (std::size_t k = 0; k < r1.y.size(); ++k) diff = std::max(diff, std::abs(r1.y[k] - r5.y[k]));
  EXPECT_GT(diff, 1e-3 * maxAbs(r1.y));
}

TEST(SimulationReset, ConditionIsASignChangeOrAnArrivalAtZero) {
  EXPECT_TRUE(resetCondition(-1.0, 2.0));
  EXPECT_TRUE(resetCondition(1e-300, -1e-300));
  EXPECT_TRUE(resetCondition(0.0, 3.0));
  EXPECT_TRUE(resetCondition(0.0, -3.0));
  EXPECT_FALSE(resetCondition(0.0, 0.0));
  EXPECT_FALSE(resetCondition(2.0, 0.0));  // leaving zero is not a second reset
  EXPECT_FALSE(resetCondition(2.0, 1.0));
  EXPECT_FALSE(resetCondition(-2.0, -1.0));
}

// With Σ_nr = 0 the plant stays exactly at rest (y ≡ 0), so the measured error is r − n exactly.
// Sequence and the rule's verdict (e_{−1} = 0):
//   e:     0 1 2 −1 −1 0 0 3 0 −2 5 0 0 −1 1
//   reset: 0 0 0  1  0 1 0 0 1  0 1 1 0  0 1
TEST(SimulationReset, FiresExactlyAtSignChangesOfTheMeasuredError) {
  const std::vector<double> seq = {0, 1, 2, -1, -1, 0, 0, 3, 0, -2, 5, 0, 0, -1, 1};
  const std::vector<std::uint8_t> expected = {0, 0, 0, 1, 0, 1, 0, 0, 1, 0, 1, 1, 0, 0, 1};
  Controller c;
  c.resetElement = gfore(100.0, 0.0);
  c.linearPart = tf({0.0}, {1.0});
  // Through the reference: e = r.
  SimulationInput viaReference;
  for (double v : seq) viaReference.reference.push_back(v * 1e-6);
  const SimulationResult a = simulateClosedLoop(c, defaultStage(), 20000.0, viaReference);
  ASSERT_EQ(a.reset.size(), expected.size());
  for (std::size_t k = 0; k < expected.size(); ++k) EXPECT_EQ(a.reset[k], expected[k]) << "k = " << k;
  EXPECT_EQ(a.resetCount, 6u);
  // Through the sensor: r = 0, n = −seq, so the measured error is seq while the true error r − y
  // stays 0: the rule acts on the measured error.
  SimulationInput viaNoise;
  viaNoise.reference.assign(seq.size(), 0.0);
  for (double v : seq) viaNoise.noise.push_back(-v * 1e-6);
  const SimulationResult b = simulateClosedLoop(c, defaultStage(), 20000.0, viaNoise);
  for (std::size_t k = 0; k < expected.size(); ++k) {
    EXPECT_EQ(b.reset[k], expected[k]) << "k = " << k;
    EXPECT_EQ(b.e[k], 0.0);
  }
  // The element alone, same rule.
  std::vector<double> e(seq.begin(), seq.end());
  const ResetElementResponse alone = simulateResetElement(gfore(100.0, 0.0), 20000.0, e);
  for (std::size_t k = 0; k < expected.size(); ++k) EXPECT_EQ(alone.reset[k], expected[k]) << "k = " << k;
}

// GFORE ZOH: x⁺ = a x + (1 − a)e, a = e^{−ω_r h}. From rest with e = 1 for k < 10: x_k = 1 − a^k.
// At k = 10 the input turns to −1: the reset x ← γx acts before the output, so
// u_10 = γ(1 − a¹⁰), and x_11 = aγ(1 − a¹⁰) − (1 − a).
TEST(SimulationReset, JumpActsBeforeTheOutputOfThatSample) {
  const double fs = 1000.0, wr = 200.0, gamma = 0.5;
  const double a = std::exp(-wr / fs);
  std::vector<double> e(12, 1.0);
  e[10] = e[11] = -1.0;
  const ResetElementResponse r = simulateResetElement(gfore(wr, gamma), fs, e);
  for (int k = 0; k < 10; ++k) EXPECT_NEAR(r.output[static_cast<std::size_t>(k)], 1.0 - std::pow(a, k), 1e-14);
  EXPECT_EQ(r.reset[10], 1);
  EXPECT_NEAR(r.output[10], gamma * (1.0 - std::pow(a, 10)), 1e-14);
  EXPECT_NEAR(r.output[11], a * gamma * (1.0 - std::pow(a, 10)) - (1.0 - a), 1e-14);
  EXPECT_EQ(r.resetCount, 1u);
}

// Steady-state first harmonic of the element's response to a sinusoid vs the DF H₁ (DESIGN §3.4).
// The ZOH simulation is exact for the continuous element driven by the held staircase e_h(t),
// which crosses zero at the sample instants where the reset fires. Input e_k = sin(ωkh + ωh/2):
// the staircase's first harmonic is the sampled sine's times e^{−jωh/2}·sinc(ωh/2), i.e.
// E₁ = −j sinc(ωh/2) (the phasor of sinc(ωh/2)·sin ωt), whose zero crossings t = mπ/ω fall on
// samples when f_s/f is even. So the reset instants are those of the sine the DF assumes.
//
// The continuous output's first harmonic is computed exactly from the samples: on [t_k, t_k + h)
// the GFORE state is x(t_k + τ) = e_k + (x_k⁺ − e_k)e^{−ω_r τ} (x_k⁺ = u_r,k after any reset), so
//   ∫ x e^{−jωt} dt = e^{−jωt_k}[e_k(1 − e^{−jωh})/(jω) + (x_k⁺ − e_k)(1 − e^{−(ω_r + jω)h})/(ω_r + jω)].
// U₁ = (2/T_w)·Σ over the last 10 whole periods, and H_sim = U₁/E₁. What remains are the
// staircase's images near multiples of f_s, measured at ≤ 0.061 % and ≤ 0.040° up to f_s/50.
//
// The plain DFT of the output samples (what the sampled loop sees) adds the rectangle-rule error
// of a signal that jumps at the resets: it reaches −0.31 % / +0.36° at f_s/200 (γ = 0),
// −0.95 % / +0.90° at f_s/100 and −2.3 % / +2.0° at f_s/50; it is checked at ≤ f_s/200 only.
TEST(SimulationReset, SteadyStateFirstHarmonicMatchesTheDescribingFunction) {
  const double fs = 20000.0, h = 1.0 / fs;
  const double wr = 2.0 * kPi * 100.0;
  for (double gamma : {0.0, 0.5}) {
    const ResetElement element = gfore(wr, gamma);
    for (double f : {25.0, 50.0, 100.0, 200.0, 400.0}) {  // f_s/f = 800 … 50, all even
      const double w = 2.0 * kPi * f;
      const auto perPeriod = static_cast<std::size_t>(std::lround(fs / f));
      const std::size_t n = 40 * perPeriod, window = 10 * perPeriod;
      std::vector<double> e(n);
      for (std::size_t k = 0; k < n; ++k) e[k] = std::sin(w * static_cast<double>(k) * h + w * h / 2.0);
      const ResetElementResponse r = simulateResetElement(element, fs, e);
      const Complex jw(0.0, w), pole(wr, w);
      Complex exact = 0.0, sampled = 0.0;
      for (std::size_t k = n - window; k < n; ++k) {
        const Complex rot = std::polar(1.0, -w * static_cast<double>(k) * h);
        exact +=
            rot * (e[k] * (1.0 - std::exp(-jw * h)) / jw + (r.output[k] - e[k]) * (1.0 - std::exp(-pole * h)) / pole);
        sampled += rot * r.output[k];
      }
      exact *= 2.0 / (static_cast<double>(window) * h);
      sampled *= 2.0 / static_cast<double>(window);
      const double x = w * h / 2.0;
      const Complex held = Complex(0.0, -1.0) * (std::sin(x) / x);
      const Complex hDf = describingFunction(element, w);
      const Complex hExact = exact / held, hSampled = sampled / held;
      EXPECT_NEAR(std::abs(hExact) / std::abs(hDf), 1.0, 1e-3) << "gamma " << gamma << ", f " << f;
      EXPECT_NEAR(radToDeg(std::arg(hExact / hDf)), 0.0, 0.05) << "gamma " << gamma << ", f " << f;
      if (f <= fs / 200.0) {
        EXPECT_NEAR(std::abs(hSampled) / std::abs(hDf), 1.0, 0.01) << "gamma " << gamma << ", f " << f;
        EXPECT_NEAR(radToDeg(std::arg(hSampled / hDf)), 0.0, 0.5) << "gamma " << gamma << ", f " << f;
      }
    }
  }
}

// Tustin image of a biproper second-order N(s)/D(s) (coefficients highest power first, padded to
// three): multiplying by (1 + z⁻¹)² with s = (2/h)(1 − z⁻¹)/(1 + z⁻¹),
//   s²  → c²(1 − z⁻¹)²            = c²[1, −2, 1]
//   s   → c(1 − z⁻¹)(1 + z⁻¹)     = c[1, 0, −1]
//   1   → (1 + z⁻¹)²              = [1, 2, 1],       c = 2/h,
// so each polynomial maps to coefficients of z⁰, z⁻¹, z⁻².
std::array<double, 3> tustin2(const std::array<double, 3>& p, double h) {
  const double c = 2.0 / h;
  return {p[0] * c * c + p[1] * c + p[2], -2.0 * p[0] * c * c + 2.0 * p[2], p[0] * c * c - p[1] * c + p[2]};
}

// The whole reset loop by hand: GFORE by its ZOH recursion with the jump, Σ_nr by the Tustin
// difference equation from tustin2, the plant by the closed-form ZOH of the test above. The
// paper's Controller A numbers (γ = −0.36, α = 0.7), whose reset loop is stable.
TEST(SimulationReset, ClosedResetLoopMatchesAHandWrittenLoop) {
  const double fs = 20000.0, h = 1.0 / fs;
  const double wc = 2.0 * kPi * 150.0;
  const ResetPidParameters rp{9.24e5, wc / 10.0, wc / 5.0, 7.0 * wc, 0.7, -0.36};
  const Controller c = makeResetPid(rp);
  const MassSpringDamper p = defaultStage();
  const SimulationInput in = sineWithNoise(10000, fs);
  const SimulationResult r = simulateClosedLoop(c, p, fs, in);
  ASSERT_FALSE(r.diverged);

  // Σ_nr = Kp(s + ω_i)(s/ω_d + 1)/(s(s/ω_l + 1)).
  const std::array<double, 3> num = {rp.kp / rp.derivativeCorner,
                                     rp.kp * (1.0 + rp.integratorCorner / rp.derivativeCorner),
                                     rp.kp * rp.integratorCorner};
  const std::array<double, 3> den = {1.0 / rp.lowPassCorner, 1.0, 0.0};
  const std::array<double, 3> b = tustin2(num, h), a = tustin2(den, h);
  const double ar = std::exp(-rp.alpha * rp.derivativeCorner * h);
  // Plant ZOH, as in DampedStageWithTustinLowPassMatchesClosedForm.
  const double sigma = -p.damping / (2.0 * p.mass);
  const double wd = std::sqrt(p.stiffness / p.mass - sigma * sigma);
  const double a21 = -p.stiffness / p.mass, a22 = -p.damping / p.mass;
  const double ex = std::exp(sigma * h), cs = std::cos(wd * h), sn = std::sin(wd * h) / wd;
  const double f11 = ex * (cs - sn * sigma), f12 = ex * sn, f21 = ex * sn * a21, f22 = ex * (cs + sn * (a22 - sigma));
  const double det = -a21, v1 = f12 / p.mass, v2 = (f22 - 1.0) / p.mass;
  const double g1 = a22 * v1 / det - v2 / det, g2 = -a21 * v1 / det;

  double x1 = 0.0, x2 = 0.0, xr = 0.0, ePrev = 0.0;
  double ur1 = 0.0, ur2 = 0.0, v1p = 0.0, v2p = 0.0;  // u_r and Σ_nr output at k − 1, k − 2
  std::size_t resets = 0;
  const double ys = maxAbs(r.y);
  for (std::size_t k = 0; k < in.reference.size(); ++k) {
    const double y = x1;
    const double e = in.reference[k] - (y + in.noise[k]);
    const bool jump = (e > 0 && ePrev < 0) || (e < 0 && ePrev > 0) || (e == 0 && ePrev != 0);
    if (jump) {
      xr *= rp.gamma;
      ++resets;
    }
    const double ur = xr;
    xr = ar * xr + (1.0 - ar) * e;
    const double v = (b[0] * ur + b[1] * ur1 + b[2] * ur2 - a[1] * v1p - a[2] * v2p) / a[0];
    ur2 = ur1;
    ur1 = ur;
    v2p = v1p;
    v1p = v;
    ASSERT_NEAR(r.y[k], y, 1e-9 * ys) << "k = " << k;
    ASSERT_EQ(r.reset[k], jump ? 1 : 0) << "k = " << k;
    const double nx1 = f11 * x1 + f12 * x2 + g1 * v, nx2 = f21 * x1 + f22 * x2 + g2 * v;
    x1 = nx1;
    x2 = nx2;
    ePrev = e;
  }
  EXPECT_EQ(r.resetCount, resets);
  EXPECT_GT(resets, 100u);
}

// A two-state reset element (the GFORE plus a state that is neither reset nor seen, A_ρ =
// diag(γ, 1), C_R = [1 0]) takes the general-size path and must give the one-state result.
TEST(SimulationReset, GeneralSizePathEqualsTheFixedSizeOne) {
  const double fs = 20000.0;
  const ResetPidParameters rp = exampleResetPid(0.2);
  const Controller one = makeResetPid(rp);
  Controller two = one;
  const double wr = rp.alpha * rp.derivativeCorner;
  Eigen::MatrixXd aR(2, 2), bR(2, 1), cR(1, 2), dR(1, 1), aRho(2, 2);
  aR << -wr, 0.0, 0.0, -50.0;
  bR << wr, 1.0;
  cR << 1.0, 0.0;
  dR << 0.0;
  aRho << rp.gamma, 0.0, 0.0, 1.0;
  two.resetElement = resetElement(aR, bR, cR, dR, aRho);
  const SimulationInput in = sineWithNoise(5000, fs);
  const SimulationResult r1 = simulateClosedLoop(one, defaultStage(), fs, in);
  const SimulationResult r2 = simulateClosedLoop(two, defaultStage(), fs, in);
  ASSERT_EQ(r1.y.size(), r2.y.size());
  const double ys = maxAbs(r1.y);
  for (std::size_t k = 0; k < r1.y.size(); ++k) ASSERT_NEAR(r2.y[k], r1.y[k], 1e-9 * ys) << "k = " << k;
  EXPECT_EQ(r1.reset, r2.reset);
}

TEST(SimulationDivergence, UnstableDesignStopsWithATimeAndNoNaN) {
  const PidTuning t = tunePid(defaultStage().transferFunction(), 2.0 * kPi * 150.0, 45.0);
  PidParameters p = t.parameters;
  p.kp *= 100.0;  // far beyond the gain margin
  const double fs = 20000.0;
  SimulationInput in;
  in.reference.assign(20000, 1e-6);
  const SimulationResult r = simulateClosedLoop(makePid(p), defaultStage(), fs, in);
  ASSERT_TRUE(r.diverged);
  ASSERT_TRUE(r.divergenceTime.has_value());
  EXPECT_GT(*r.divergenceTime, 0.0);
  EXPECT_LT(*r.divergenceTime, 1.0);
  // Truncated before the sample that exceeded the bound: one sample per 1/f_s up to then.
  EXPECT_EQ(r.y.size(), static_cast<std::size_t>(std::lround(*r.divergenceTime * fs)));
  for (const std::vector<double>* v : {&r.t, &r.r, &r.y, &r.e, &r.u}) {
    EXPECT_EQ(v->size(), r.y.size());
    for (double x : *v) ASSERT_TRUE(std::isfinite(x));
  }
  EXPECT_EQ(r.reset.size(), r.y.size());
  EXPECT_LE(maxAbs(r.y), 1.0);
}

TEST(SimulationDivergence, TheBoundIsOptional) {
  const PidTuning t = tunePid(defaultStage().transferFunction(), 2.0 * kPi * 150.0, 45.0);
  SimulationInput in;
  in.reference.assign(2000, 1e-6);
  SimulationOptions tight;
  tight.divergenceBound = 0.5e-6;  // the 1 µm step response passes 0.5 µm
  const SimulationResult r = simulateClosedLoop(makePid(t.parameters), defaultStage(), 20000.0, in, tight);
  EXPECT_TRUE(r.diverged);
  const SimulationResult ok = simulateClosedLoop(makePid(t.parameters), defaultStage(), 20000.0, in);
  EXPECT_FALSE(ok.diverged);
  EXPECT_EQ(ok.y.size(), 2000u);
}

TEST(SimulationPaths, RecordFalseKeepsOnlyTheSameY) {
  const SimulationInput in = sineWithNoise(3000, 20000.0);
  const Controller c = makeResetPid(exampleResetPid(0.3));
  const SimulationResult full = simulateClosedLoop(c, defaultStage(), 20000.0, in);
  SimulationOptions o;
  o.record = false;
  const SimulationResult yOnly = simulateClosedLoop(c, defaultStage(), 20000.0, in, o);
  EXPECT_EQ(yOnly.y, full.y);
  EXPECT_TRUE(yOnly.t.empty() && yOnly.r.empty() && yOnly.e.empty() && yOnly.u.empty() && yOnly.reset.empty());
  EXPECT_EQ(yOnly.resetCount, full.resetCount);
}

TEST(SimulationPaths, SteppingInBlocksAndCopiesContinueTheSameRun) {
  const double fs = 20000.0;
  const SimulationInput in = sineWithNoise(3000, fs);
  const Controller c = makeResetPid(exampleResetPid(0.0));
  const SimulationResult whole = simulateClosedLoop(c, defaultStage(), fs, in);
  ClosedLoopSimulator sim(c, defaultStage(), fs);
  std::vector<double> y(3000);
  const std::span<const double> r(in.reference), n(in.noise);
  ASSERT_EQ(sim.advance(1000, r.subspan(0, 1000), {}, n.subspan(0, 1000), std::span<double>(y).subspan(0, 1000)),
            1000u);
  ClosedLoopSimulator copy = sim;
  ASSERT_EQ(sim.advance(2000, r.subspan(1000), {}, n.subspan(1000), std::span<double>(y).subspan(1000)), 2000u);
  EXPECT_EQ(y, whole.y);
  EXPECT_EQ(sim.resetCount(), whole.resetCount);
  EXPECT_EQ(sim.sampleIndex(), 3000u);
  std::vector<double> y2(2000);
  ASSERT_EQ(copy.advance(2000, r.subspan(1000), {}, n.subspan(1000), y2), 2000u);
  EXPECT_TRUE(std::equal(y2.begin(), y2.end(), y.begin() + 1000));
  sim.restart();
  EXPECT_EQ(sim.sampleIndex(), 0u);
  std::vector<double> y3(1000);
  sim.advance(1000, r.subspan(0, 1000), {}, n.subspan(0, 1000), y3);
  EXPECT_TRUE(std::equal(y3.begin(), y3.end(), whole.y.begin()));
}

TEST(SimulationPaths, BadInputIsRejected) {
  SimulationInput in;
  in.reference.assign(10, 0.0);
  in.feedforward.assign(9, 0.0);
  const Controller c = gain(1.0);
  EXPECT_THROW(simulateClosedLoop(c, defaultStage(), 20000.0, in), InputError);
  in.feedforward.clear();
  EXPECT_THROW(simulateClosedLoop(c, defaultStage(), 0.0, in), InputError);
  EXPECT_THROW(simulateClosedLoop(c, MassSpringDamper{-1.0, 0.0, 0.0}, 20000.0, in), InputError);
  SimulationOptions o;
  o.divergenceBound = 0.0;
  EXPECT_THROW(simulateClosedLoop(c, defaultStage(), 20000.0, in, o), InputError);
  Controller improper;
  improper.linearPart = tf({1.0, 0.0}, {1.0});
  EXPECT_THROW(simulateClosedLoop(improper, defaultStage(), 20000.0, in), InputError);
  in.reference[3] = std::nan("");
  EXPECT_THROW(simulateClosedLoop(c, defaultStage(), 20000.0, in), InputError);
  in.reference[3] = 0.0;
  in.noise.assign(10, 0.0);
  in.noise[9] = HUGE_VAL;
  EXPECT_THROW(simulateClosedLoop(c, defaultStage(), 20000.0, in), InputError);
  const SimulationResult empty = simulateClosedLoop(c, defaultStage(), 20000.0, SimulationInput{});
  EXPECT_TRUE(empty.y.empty());
  EXPECT_FALSE(empty.diverged);
}

}  // namespace
}  // namespace resetlab
