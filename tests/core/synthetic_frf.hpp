// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Synthetic frequency responses for the measured-FRF tests: transfer functions sampled on a grid,
// seeded complex noise, the loop blocks of a controller, and the example stage of
// resources/examples/example_stage_frf.csv.
#include <charconv>
#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

#include "resetlab/reset/controller.hpp"
#include "resetlab/lti/loop_metrics.hpp"
#include "resetlab/plant/measured_frf.hpp"
#include "resetlab/simulation/measurement_noise.hpp"
#include "resetlab/plant/plant.hpp"

namespace resetlab::testing {

/// Standard normal samples by the Box–Muller transform on xoshiro256** (both written out, so the
/// sequence is the same with every standard library).
class GaussianNoise {
public:
  explicit GaussianNoise(std::uint64_t seed) : rng_(seed) {}
  double next() {
    if (haveSpare_) {
      haveSpare_ = false;
      return spare_;
    }
    const double u1 = 1.0 - rng_.nextDouble();  // (0, 1]
    const double u2 = rng_.nextDouble();
    const double radius = std::sqrt(-2.0 * std::log(u1));
    spare_ = radius * std::sin(2.0 * kPi * u2);
    haveSpare_ = true;
    return radius * std::cos(2.0 * kPi * u2);
  }

private:
  Xoshiro256StarStar rng_;
  double spare_ = 0.0;
  bool haveSpare_ = false;
};

/// P·(1 + ε) with ε = σ(g₁ + j g₂)/√2, g standard normal: complex noise of RMS σ relative to |P|.
inline void addComplexNoise(std::vector<Complex>& values, double sigma, std::uint64_t seed) {
  GaussianNoise noise(seed);
  for (Complex& v : values) {
    const double re = noise.next(), im = noise.next();
    v *= 1.0 + sigma / std::sqrt(2.0) * Complex(re, im);
  }
}

/// `count` log-spaced frequencies in Hz from `startHz` to `stopHz`.
inline std::vector<double> logspaceHz(double startHz, double stopHz, int count) { return logspace(startHz, stopHz, count); }

/// g(jω)·e^{−jωτ} sampled at the given frequencies (Hz), with ω = 2π·hz as the CSV reader makes it.
template <typename Response>
MeasuredFrf sampledFrf(const Response& g, const std::vector<double>& hz, double delay = 0.0,
                       std::string source = "sampled") {
  MeasuredFrf frf;
  frf.source = std::move(source);
  for (double f : hz) {
    const double w = hzToRadPerSec(f);
    frf.omega.push_back(w);
    frf.response.push_back(g.at(w) * delayFactor(w, delay));
  }
  return frf;
}

/// Integrators (poles at s = 0) of a transfer function: trailing zero denominator coefficients.
inline int polesAtOrigin(const TransferFunction& g) {
  int count = 0;
  for (auto it = g.den.rbegin(); it != g.den.rend() && *it == 0.0; ++it) ++count;
  return count;
}

/// The blocks of a one-state Reset PID (or a linear controller) on a plant response, at ω:
/// L = Σ_nr·P, C_R = base linear Σ_r, L_bl = L·C_R (= C·P for a linear controller).
struct LoopSamples {
  std::vector<double> omega;
  std::vector<Complex> loop, reset, baseLinearLoop;
};

template <typename PlantResponse>
LoopSamples loopSamples(const Controller& c, const PlantResponse& plant, const std::vector<double>& omega) {
  LoopSamples s;
  s.omega = omega;
  for (double w : omega) {
    const Complex l = c.linearPart.at(w) * plant(w);
    const Complex r = c.resetElement ? c.resetElement->baseLinear().at(w) : Complex(1.0);
    s.loop.push_back(l);
    s.reset.push_back(r);
    s.baseLinearLoop.push_back(l * r);
  }
  return s;
}

/// The synthetic two-mass stage of resources/examples/example_stage_frf.csv, force on mass 1 to the
/// position of mass 1 (collocated): mass 1 is the default stage (m₁, c₁, k₁ to the frame), mass 2
/// (m₂ = 0.2 kg) hangs on it through k₂ = 4.5e6 N/m and c₂ = 20 N·s/m.
///   P(s) = (m₂s² + c₂s + k₂) / [(m₁s² + (c₁ + c₂)s + k₁ + k₂)(m₂s² + c₂s + k₂) − (c₂s + k₂)²].
struct TwoMassStage {
  double m1 = 1.759, c1 = 24.52, k1 = 2.137e5;
  double m2 = 0.2, c2 = 20.0, k2 = 4.5e6;

  TransferFunction transferFunction() const {
    const Polynomial second{m2, c2, k2}, coupling{c2, k2};
    const Polynomial den = polyadd(polymul({m1, c1 + c2, k1 + k2}, second), polymul({-c2, -k2}, coupling));
    return tf(second, den);
  }
};

inline constexpr double kExampleDelay = 1.0e-4;      // s
inline constexpr double kExampleNoise = 0.01;        // relative RMS
inline constexpr std::uint64_t kExampleSeed = 1;
inline constexpr int kExamplePoints = 2000;

/// The text of resources/examples/example_stage_frf.csv: the two-mass stage with a 0.1 ms delay and 1 %
/// complex noise, 2000 log-spaced points from 1 Hz to 10 kHz, written with 10 significant digits.
inline std::string exampleStageFrfCsv() {
  const TwoMassStage stage;
  const std::vector<double> hz = logspaceHz(1.0, 1.0e4, kExamplePoints);
  MeasuredFrf frf = sampledFrf(stage.transferFunction(), hz, kExampleDelay);
  addComplexNoise(frf.response, kExampleNoise, kExampleSeed);
  std::string out =
      "# ResetLab example stage FRF. SYNTHETIC DATA, not a measurement.\n"
      "# Force (N) on mass 1 to position (m) of mass 1 of a two-mass stage:\n"
      "#   mass 1: m1 = 1.759 kg, c1 = 24.52 N*s/m, k1 = 2.137e5 N/m to the frame (the default stage);\n"
      "#   mass 2: m2 = 0.2 kg on mass 1 through k2 = 4.5e6 N/m and c2 = 20 N*s/m\n"
      "#   (antiresonance near 755 Hz, resonance near 800 Hz, damping ratio about 0.01);\n"
      "#   times a 0.1 ms transport delay exp(-j*w*0.0001), with 1 % complex noise:\n"
      "#   P*(1 + 0.01*(g1 + j*g2)/sqrt(2)), g1, g2 standard normal by Box-Muller on xoshiro256**, seed 1.\n"
      "# 2000 log-spaced points from 1 Hz to 10 kHz, 10 significant digits.\n"
      "# Generated by tests/core/example_frf_test.cpp, which checks this file byte for byte.\n"
      "hz,re,im\n";
  const auto append = [&out](double v, char end) {
    char buffer[32];
    const auto result = std::to_chars(buffer, buffer + sizeof buffer, v, std::chars_format::general, 10);
    out.append(buffer, result.ptr);
    out += end;
  };
  for (std::size_t i = 0; i < hz.size(); ++i) {
    append(hz[i], ',');
    append(frf.response[i].real(), ',');
    append(frf.response[i].imag(), '\n');
  }
  return out;
}

}  // namespace resetlab::testing
