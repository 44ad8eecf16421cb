// SPDX-License-Identifier: GPL-3.0-or-later
// The HIGS (higs.hpp, higs_element.hpp; DESIGN §3.19). Oracles: the DF values of DESIGN §3.19
// (closed form, checked there against a simulated sine); its limits, the Clegg integrator's
// (ω_h/ω)(4/π − j) and the gain k_h; the higher harmonics against a Simpson quadrature of the
// piecewise output written out here; the sampled element against a simulated sine at 1 MHz
// (first and third harmonic within 0.5 %) and against its own sector, sample by sample.
#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <string>
#include <vector>

#include "resetlab/base/errors.hpp"
#include "resetlab/design/design_io.hpp"
#include "resetlab/reset/higs.hpp"
#include "resetlab/simulation/higs_element.hpp"
#include "resetlab/simulation/simulation.hpp"
#include "resetlab/study/study.hpp"
#include "test_helpers.hpp"

namespace resetlab {
namespace {

using testing::complexNear;

constexpr double kPi = 3.14159265358979323846;

TEST(Higs, DescribingFunctionMatchesTheDesignOracles) {
  EXPECT_TRUE(complexNear(higsSidf(higs(1.0, 1.0), 1.0), {0.818310, -0.181690}, 2e-6));
  EXPECT_TRUE(complexNear(higsSidf(higs(1.0, 5.0), 1.0), {1.240464, -0.751907}, 2e-6));
  EXPECT_TRUE(complexNear(higsSidf(higs(30.0 * 2.0 * kPi, 1.0), 50.0 * 2.0 * kPi), {0.624903, -0.225058}, 2e-6));
}

TEST(Higs, DescribingFunctionTendsToTheCleggIntegratorAndToTheGain) {
  const double wh = 3.0, w = 2.0;
  const Complex clegg = (wh / w) * Complex(4.0 / kPi, -1.0);
  EXPECT_LT(std::abs(higsSidf(higs(wh, 1e7), w) - clegg) / std::abs(clegg), 1e-6);
  for (const double k : {1e-4, 1e-6}) {
    const Complex n = higsSidf(higs(wh, k), w);
    EXPECT_LT(std::abs(n - k) / k, 10.0 * k * w / wh) << "k_h = " << k;  // the first correction is O(k_h ω/ω_h)
  }
}

// b_n + j a_n of the piecewise output by composite Simpson on [0, γ] and [γ, π].
Complex quadrature(double wh, double k, double w, int n) {
  const double g = 2.0 * std::atan(k * w / wh);
  const auto u = [&](double t) { return t <= g ? (wh / w) * (1.0 - std::cos(t)) : k * std::sin(t); };
  const auto simpson = [&](double lo, double hi, auto f) {
    const int m = 20000;
    const double h = (hi - lo) / m;
    double s = f(lo) + f(hi);
    for (int i = 1; i < m; ++i) s += (i % 2 ? 4.0 : 2.0) * f(lo + i * h);
    return s * h / 3.0;
  };
  const auto sn = [&](double t) { return u(t) * std::sin(n * t); };
  const auto cn = [&](double t) { return u(t) * std::cos(n * t); };
  const double b = simpson(0.0, g, sn) + simpson(g, kPi, sn), a = simpson(0.0, g, cn) + simpson(g, kPi, cn);
  return (2.0 / kPi) * Complex(b, a);
}

TEST(Higs, HigherHarmonicsAreTheFourierCoefficientsOfThePiecewiseOutput) {
  for (const double k : {0.3, 1.0, 5.0})
    for (const int n : {1, 3, 5, 7}) {
      EXPECT_TRUE(complexNear(higsSidf(higs(2.0, k), 1.5, n), quadrature(2.0, k, 1.5, n), 1e-9)) << "k_h " << k << " n " << n;
    }
  EXPECT_EQ(higsSidf(higs(2.0, 1.0), 1.5, 2), Complex(0.0));
  EXPECT_THROW(higsSidf(higs(2.0, 1.0), 1.5, 0), InputError);
}

// u_k of the sampled HIGS for v_k, from rest.
struct HigsRun {
  std::vector<double> u;
  std::vector<std::uint8_t> fired;
};
HigsRun respond(const Higs& h, double fs, const std::vector<double>& v) {
  HigsRun r{std::vector<double>(v.size()), std::vector<std::uint8_t>(v.size())};
  sampledHigs(h, fs)->respond(v, v, r.u, r.fired);
  return r;
}

TEST(Higs, SimulatedSineMatchesTheFirstAndThirdHarmonic) {
  const double fs = 1.0e6, f = 50.0, w = 2.0 * kPi * f;
  const auto perPeriod = static_cast<std::size_t>(fs / f);
  for (const Higs h : {higs(30.0 * 2.0 * kPi, 1.0), higs(2.0 * kPi * 50.0, 5.0), higs(2.0 * kPi * 200.0, 0.5)}) {
    std::vector<double> v(4 * perPeriod);
    for (std::size_t k = 0; k < v.size(); ++k) v[k] = std::sin(w * static_cast<double>(k) / fs);
    const HigsRun r = respond(h, fs, v);
    for (const int n : {1, 3}) {
      Complex c(0.0);  // over the last two periods
      for (std::size_t k = 2 * perPeriod; k < v.size(); ++k) {
        const double t = n * w * static_cast<double>(k) / fs;
        c += r.u[k] * Complex(std::sin(t), std::cos(t));
      }
      c *= 2.0 / static_cast<double>(2 * perPeriod);
      const Complex expected = higsSidf(h, w, n);
      EXPECT_LT(std::abs(c - expected) / std::abs(expected), 0.005)
          << "ω_h " << h.integratorGain << " k_h " << h.sectorGain << " n " << n << ": " << c << " vs " << expected;
    }
    // Two entries into gain mode per period: the DF's assumption.
    std::size_t entries = 0;
    for (std::size_t k = 2 * perPeriod; k < v.size(); ++k) entries += r.fired[k];
    EXPECT_EQ(entries, 4u);
  }
}

TEST(Higs, SampledOutputNeverLeavesTheSector) {
  const double fs = 20000.0, k = 2.5;
  std::vector<double> v(20000);
  for (std::size_t i = 0; i < v.size(); ++i) {
    const double t = static_cast<double>(i) / fs;
    v[i] = std::sin(2.0 * kPi * 37.0 * t) + 0.7 * std::sin(2.0 * kPi * 410.0 * t + 0.4) - 0.2;
  }
  const HigsRun r = respond(higs(2.0 * kPi * 80.0, k), fs, v);
  for (std::size_t i = 0; i < v.size(); ++i) {
    EXPECT_GE(r.u[i] * v[i], 0.0) << i;
    EXPECT_LE(std::abs(r.u[i]), k * std::abs(v[i])) << i;
  }
}

TEST(Higs, OutputStaysInTheSectorInTheClosedLoop) {
  // R alone (C_pos = 1) on the paper's stage: u_k is the HIGS's output for its input e_k.
  Controller c;
  c.higs = higs(2.0 * kPi * 100.0, 3.0);
  SimulationInput input;
  input.reference.assign(4000, 0.0);
  for (std::size_t i = 0; i < input.reference.size(); ++i)
    input.reference[i] = 1e-6 * std::sin(2.0 * kPi * 60.0 * static_cast<double>(i) / 20000.0);
  const SimulationResult run = simulateClosedLoop(c, MassSpringDamper{}, 20000.0, input);
  ASSERT_FALSE(run.diverged);
  std::size_t entries = 0;
  for (std::size_t i = 0; i < run.u.size(); ++i) {
    EXPECT_GE(run.u[i] * run.e[i], 0.0) << i;
    EXPECT_LE(std::abs(run.u[i]), 3.0 * std::abs(run.e[i]) * (1.0 + 1e-15)) << i;
    entries += run.reset[i];
  }
  EXPECT_EQ(entries, run.resetCount);
  EXPECT_GT(entries, 0u);
}

TEST(Higs, BadGainsNameTheirKey) {
  const auto message = [](auto f) {
    try {
      f();
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_NE(message([] { higs(0.0, 1.0); }).find("omega_h"), std::string::npos);
  EXPECT_NE(message([] { higs(-1.0, 1.0); }).find("omega_h"), std::string::npos);
  EXPECT_NE(message([] { higs(1.0, 0.0); }).find("k_h"), std::string::npos);
  EXPECT_NE(message([] { higs(1.0, -2.0); }).find("k_h"), std::string::npos);
  for (const std::string kind : {"higs_pid", "higs_lead"}) {
    for (const std::string& entry : {std::string("\"higs_gain\": 0"), std::string("\"higs_gain\": -1"),
                                     std::string(kind == "higs_pid" ? "\"integrator_ratio\": -10" : "\"higs_ratio\": 0")}) {
      const std::string text = R"({"schema": "resetlab.design/1", "controllers": [{"name": "h", "kind": ")" + kind +
                               "\", " + entry + "}]}";
      const std::string what = message([&] { parseDesign(text); });
      const std::string key = entry.substr(1, entry.find('"', 1) - 1);
      EXPECT_NE(what.find(key), std::string::npos) << kind << " " << entry << ": " << what;
    }
  }
}

TEST(Higs, StructuresTuneToTheirTargets) {
  const Design design = loadDesign(std::string(RESETLAB_EXAMPLES_DIR) + "/higs_design.json");
  StudyRequest request;
  request.only = {"higs_pid", "higs_lead"};
  const std::shared_ptr<const StudyResult> study = runStudy(design, request);
  for (const char* name : {"higs_pid", "higs_lead"}) {
    const ControllerResult& c = *study->find(name);
    ASSERT_TRUE(c.ok()) << name << ": " << *c.error;
    ASSERT_TRUE(c.controller.higs.has_value()) << name;
    const double wc = 2.0 * kPi * c.spec.crossoverHz;
    const Complex loop = controllerResponse(c.controller, wc) * study->plant.at(wc);
    EXPECT_NEAR(std::abs(loop), 1.0, 1e-9) << name;
    EXPECT_NEAR(180.0 + std::arg(loop) * 180.0 / kPi, c.spec.phaseMarginDeg, 1e-6) << name;
  }
}

}  // namespace
}  // namespace resetlab
