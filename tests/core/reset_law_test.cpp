// SPDX-License-Identifier: GPL-3.0-or-later
// The reset laws of DESIGN §3.18 (reset_law.hpp, reset_law_trigger.hpp, reset_law_element.hpp,
// band_describing_function.hpp). Oracles: the §3.18 band values (checked there against a
// simulated sine to 4 digits), the zero-crossing law of §3.8 for δ = 0 and Δ = 0, the dwell's
// definition (no two resets closer than ⌈Δ f_s⌉ samples), and the simulation for the export.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <complex>
#include <iostream>
#include <limits>
#include <numbers>
#include <vector>

#include "exported_c.hpp"
#include "resetlab/base/errors.hpp"
#include "resetlab/design/design_io.hpp"
#include "resetlab/export/controller_export.hpp"
#include "resetlab/reset/band_describing_function.hpp"
#include "resetlab/reset/controller.hpp"
#include "resetlab/simulation/element_model.hpp"
#include "resetlab/simulation/reset_law_element.hpp"
#include "resetlab/simulation/simulation.hpp"
#include "resetlab/simulation/zero_crossing_reset.hpp"
#include "test_helpers.hpp"

namespace resetlab {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kFs = 20000.0;

// FORE: ẋ = −ω_r x + e, u = ω_r x... as in §3.18's oracle: A_R = −1, B_R = 1, C_R = 1, D_R = 0.
ResetElement fore(double gamma) {
  Eigen::MatrixXd a(1, 1), b(1, 1), c(1, 1), d(1, 1), r(1, 1);
  a << -1.0;
  b << 1.0;
  c << 1.0;
  d << 0.0;
  r << gamma;
  return resetElement(a, b, c, d, r);
}

struct BandOracle {
  double gamma, omega, amplitude, band;
  std::complex<double> h1;
};
// DESIGN §3.18.
const BandOracle kOracles[] = {{0.0, 1.0, 1.0, 0.5, {0.5830, -0.1902}},
                               {-0.4, 1.0, 1.0, 0.3, {0.6940, -0.1281}},
                               {0.0, 3.0, 2.0, 0.2, {0.3296, -0.1969}}};

TEST(ResetLaw, BandDescribingFunctionMeetsTheDesignOracle) {
  for (const BandOracle& o : kOracles) {
    const Complex h = bandSidf(fore(o.gamma), o.omega, 1, o.band, o.amplitude);
    EXPECT_NEAR(h.real(), o.h1.real(), 6e-5) << "gamma " << o.gamma << " omega " << o.omega;
    EXPECT_NEAR(h.imag(), o.h1.imag(), 6e-5) << "gamma " << o.gamma << " omega " << o.omega;
  }
  // δ = 0 is the zero-crossing DF, and a sine that never leaves the band leaves R linear.
  EXPECT_TRUE(testing::complexNear(bandSidf(fore(0.0), 1.0, 1, 0.0, 1.0), describingFunction(fore(0.0), 1.0), 1e-14));
  EXPECT_TRUE(testing::complexNear(bandSidf(fore(0.0), 1.0, 1, 2.0, 1.0), Complex(1.0, 0.0) / Complex(1.0, 1.0), 1e-14));
}

// The first harmonic of a sampled band-reset FORE driven by A sin ωt, at a rate of 10⁴ samples a
// period, over whole periods after the transient: within 0.5 % of the oracle.
TEST(ResetLaw, ASimulatedSineMatchesTheBandDescribingFunction) {
  for (const BandOracle& o : kOracles) {
    const double fs = 1e4 * o.omega / (2.0 * kPi);
    const std::size_t period = 10000, periods = 40;
    std::vector<double> v(period * periods), u(v.size());
    std::vector<std::uint8_t> fired(v.size());
    for (std::size_t k = 0; k < v.size(); ++k)
      v[k] = o.amplitude * std::sin(2.0 * kPi * static_cast<double>(k) / static_cast<double>(period));
    sampledResetElement(fore(o.gamma), {o.band, 0.0}, fs)->respond(v, v, u, fired);
    Complex h(0.0, 0.0);
    const std::size_t first = period * (periods - 10);
    for (std::size_t k = first; k < v.size(); ++k) {
      const double phase = 2.0 * kPi * static_cast<double>(k) / static_cast<double>(period);
      h += u[k] * std::polar(1.0, -phase);
    }
    h *= 2.0 / static_cast<double>(v.size() - first);
    h /= Complex(0.0, -o.amplitude);  // the input's phasor: A sin ωt = Re(−jA e^{jωt})
    EXPECT_LE(std::abs(h - o.h1), 0.005 * std::abs(o.h1)) << "simulated " << h << " oracle " << o.h1;
    std::cout << "[ measured ] band " << o.band << ": simulated H1 = " << h << ", oracle " << o.h1 << "\n";
  }
}

// A noisy trigger with exact zeros, sign changes and runs inside a band.
std::vector<double> trigger() {
  std::vector<double> s;
  for (int k = 0; k < 4000; ++k) {
    const double t = k / kFs;
    double v = 1e-6 * std::sin(2 * kPi * 30 * t) + 3e-8 * std::sin(2 * kPi * 2377 * t + 0.3);
    if (k % 97 == 0) v = 0.0;
    s.push_back(v);
  }
  return s;
}

ResetPidParameters paperB() {
  ResetPidParameters p;
  p.kp = 1.74e6;
  p.integratorCorner = 2 * kPi * 20;
  p.derivativeCorner = 2 * kPi * 133;
  p.lowPassCorner = 2 * kPi * 1333;
  p.gamma = 0.3;
  return p;
}

TEST(ResetLaw, ZeroBandAndZeroDwellAreTheZeroCrossingExactly) {
  const std::vector<double> s = trigger();
  ZeroCrossingTrigger zc;
  ResetLawTrigger law{0.0, 0};
  ZeroCrossingTrigger::State xz = zc.rest();
  ResetLawTrigger::State xl = law.rest();
  int resets = 0;
  for (std::size_t k = 0; k < s.size(); ++k) {
    const bool a = zc.fires(xz, s[k]);
    ASSERT_EQ(a, law.fires(xl, s[k])) << "sample " << k;
    resets += a;
  }
  EXPECT_GT(resets, 40);
  // In closed loop: the law's element with δ = 0, Δ = 0 runs the paper's Reset PID B as today.
  const Controller c = makeResetPid(paperB());
  DiscreteController law0 = discreteController(c, kFs);
  law0.element = makeSampledElement(ResetLawReset<1>{zohFlow<1>(*c.resetElement, kFs), law, aRhoJump<1>(*c.resetElement)});
  SimulationInput in;
  for (int k = 0; k < 8000; ++k) {
    in.reference.push_back(400e-9 * std::sin(2 * kPi * 40 * k / kFs));
    in.noise.push_back(40e-9 * std::sin(2 * kPi * 3011 * k / kFs + 1.0));
  }
  const SimulationResult today = simulateClosedLoop(c, MassSpringDamper{}, kFs, in);
  const SimulationResult withLaw = simulateClosedLoop(law0, MassSpringDamper{}, in);
  EXPECT_EQ(today.y, withLaw.y);
  EXPECT_EQ(today.u, withLaw.u);
  EXPECT_EQ(today.reset, withLaw.reset);
  EXPECT_GT(today.resetCount, 10u);
}

TEST(ResetLaw, TheBandResetsOncePerVisitAndAcrossAJump) {
  ResetLawTrigger law{1.0, 0};
  ResetLawTrigger::State x = law.rest();
  const double s[] = {3.0, 2.0, 0.5, -0.5, 0.9, 2.0, 1.0, 0.0, -3.0, 4.0, -0.2};
  const bool expected[] = {false, false, true, false, false, false, true, false, false, true, true};
  for (std::size_t k = 0; k < std::size(s); ++k) EXPECT_EQ(law.fires(x, s[k]), expected[k]) << "sample " << k;
}

// The band condition against its three cases as DESIGN §3.18 states them, on every pair of a set
// of values around the band's edges, at zero (both signs), far below and beyond it, and NaN.
TEST(ResetLaw, TheBandConditionIsTheThreeCasesOfTheDesign) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  for (const double band : {0.0, 1e-9, 1.0}) {
    std::vector<double> values = {0.0, 1e-300, 0.5 * band, band, std::nextafter(band, inf), 2.0 * band, 3.0, inf};
    const std::size_t n = values.size();
    for (std::size_t i = 0; i < n; ++i) values.push_back(-values[i]);
    values.push_back(nan);
    for (const double s : values) {
      for (const double p : values) {
        const bool inside = std::abs(s) <= band && std::abs(p) > band;
        const bool across = (s > band && p < -band) || (s < -band && p > band);
        EXPECT_EQ(bandCondition(s, p, band), inside || across) << "s " << s << ", s_prev " << p << ", band " << band;
      }
    }
  }
}

TEST(ResetLaw, DwellSamplesAreTheCeilingOfDwellTimesRate) {
  EXPECT_EQ(dwellSamples(1e-3, 20000.0), 20);
  EXPECT_EQ(dwellSamples(1.01e-3, 20000.0), 21);
  EXPECT_EQ(dwellSamples(0.0, 20000.0), 0);
  EXPECT_EQ(dwellSamples(1e-5, 20000.0), 1);
}

SimulationInput noisyInput(std::size_t n) {
  SimulationInput in;
  std::uint64_t state = 12345;
  for (std::size_t k = 0; k < n; ++k) {
    state = state * 6364136223846793005ULL + 1442695040888963407ULL;
    const double u = static_cast<double>(state >> 11) / 9007199254740992.0;
    in.reference.push_back(0.0);
    in.noise.push_back(50e-9 * (2.0 * u - 1.0));
  }
  return in;
}

// Under white noise the zero-crossing Reset PID resets at most samples; a dwell of 1 ms spaces
// them by at least 20 samples and drops the rest.
TEST(ResetLaw, NoTwoResetsCloserThanTheDwellInClosedLoop) {
  Controller c = makeResetPid(paperB());
  const SimulationInput in = noisyInput(20000);
  const SimulationResult free = simulateClosedLoop(c, MassSpringDamper{}, kFs, in);
  for (const double dwell : {1e-3, 2.5e-4}) {
    c.resetLaw = {0.0, dwell};
    const SimulationResult run = simulateClosedLoop(c, MassSpringDamper{}, kFs, in);
    ASSERT_FALSE(run.diverged);
    const long n = dwellSamples(dwell, kFs);
    long last = -1, closest = 1L << 40;
    for (std::size_t k = 0; k < run.reset.size(); ++k) {
      if (!run.reset[k]) continue;
      if (last >= 0) closest = std::min(closest, static_cast<long>(k) - last);
      last = static_cast<long>(k);
    }
    EXPECT_GE(closest, n);
    EXPECT_GE(static_cast<double>(closest) / kFs, dwell - 1e-12);
    EXPECT_LT(run.resetCount, free.resetCount / 2);
    EXPECT_GT(run.resetCount, 10u);
    std::cout << "[ measured ] dwell " << dwell << " s: " << run.resetCount << " resets (zero crossing "
              << free.resetCount << "), closest " << closest << " samples\n";
  }
}

// The exported C with each law, fed the simulation's errors e_k, returns its outputs to 1e-12
// relative and fires at the same samples.
TEST(ResetLaw, TheExportCarriesEachLaw) {
  const ResetLaw laws[] = {{0.0, 0.0}, {5e-9, 0.0}, {0.0, 5e-4}, {5e-9, 5e-4}};
  for (const ResetLaw& law : laws) {
    Controller c = makeResetPid(paperB());
    c.resetLaw = law;
    ControllerExport e;
    e.name = e.cName = e.label = "law";
    e.kind = "reset_pid";
    e.designName = "test";
    e.designSha256 = std::string(64, '0');
    e.controller = discreteController(c, kFs);
    SimulationInput in = noisyInput(6000);
    for (std::size_t k = 0; k < in.reference.size(); ++k)
      in.reference[k] = 400e-9 * std::sin(2 * kPi * 40 * static_cast<double>(k) / kFs);
    const SimulationResult run = simulateClosedLoop(e.controller, MassSpringDamper{}, in);
    ASSERT_FALSE(run.diverged);
    std::string log;
    const auto driver = export_test::compileExport(e, ExportPrecision::Double, &log);
    ASSERT_FALSE(driver.empty()) << log;
    const auto rows = export_test::runDriver(driver, export_test::measuredErrorInput(run, in.noise));
    ASSERT_EQ(rows.size(), run.u.size());
    double peak = 0.0, worst = 0.0;
    std::size_t mismatches = 0;
    for (std::size_t k = 0; k < rows.size(); ++k) {
      peak = std::max(peak, std::abs(run.u[k]));
      worst = std::max(worst, std::abs(rows[k][0] - run.u[k]));
      mismatches += (rows[k][1] != 0.0) != (run.reset[k] != 0) ? 1 : 0;
    }
    EXPECT_LE(worst, 1e-12 * peak) << lawName(law);
    EXPECT_EQ(mismatches, 0u) << lawName(law);
    EXPECT_GT(run.resetCount, 5u);
    std::cout << "[ measured ] export, " << lawName(law) << ": " << run.resetCount << " resets, max relative error "
              << worst / peak << "\n";
  }
}

std::string designWith(const std::string& law) {
  return R"({"schema": "resetlab.design/1", "controllers": [{"name": "rb", "kind": "reset_pid", "crossover_hz": 200,
            "reset_law": )" +
         law + "}]}";
}

void expectRefused(const std::string& text, const std::string& key) {
  testing::expectInputErrorNaming([&] { (void)parseDesign(text, "test"); }, key);
}

TEST(ResetLaw, BadLawsNameTheKey) {
  expectRefused(designWith(R"({"band": -1e-9})"), "controllers[0].reset_law.band");
  expectRefused(designWith(R"({"dwell_s": -1})"), "controllers[0].reset_law.dwell_s");
  expectRefused(designWith(R"({"dwell_s": 5})"), "controllers[0].reset_law.dwell_s");
  expectRefused(designWith(R"({"width": 1})"), "width");
  EXPECT_THROW(validateResetLaw({std::nan(""), 0.0}, "k"), InputError);
  try {
    validateResetLaw({0.0, std::nan("")}, "controllers[2].reset_law");
    ADD_FAILURE();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("controllers[2].reset_law.dwell_s"), std::string::npos);
  }
  const Design d = parseDesign(designWith(R"({"band": 5e-9, "dwell_s": 0.001})"), "test");
  EXPECT_EQ(d.controllers[0].resetLaw, (ResetLaw{5e-9, 1e-3}));
  EXPECT_EQ(parseDesign(serializeDesign(d, "."), "again").controllers[0].resetLaw, d.controllers[0].resetLaw);
}

}  // namespace
}  // namespace resetlab
