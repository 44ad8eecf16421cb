// SPDX-License-Identifier: GPL-3.0-or-later
// The element interface (sampled_element.hpp, hybrid_element.hpp, element_model.hpp) with two
// elements that exist only here, each written as one value type and run, unchanged, through the
// open-loop response, both loop kernels and the C export:
//  - the reset element with a trigger that has a state of its own: it fires on every other zero
//    crossing of s (the second, the fourth, …), as a reset band or a dwell time would keep one;
//  - a flow with no trigger and no jump whose state is its output, a clipped integrator
//    u_k = clip(u_{k−1} + g v_k, −L, L), shaped as the HIGS's projection is.
// Oracles: recursions written out below from their definitions (the ZOH of a GFORE is
// a = e^{−ω_r h}, b = 1 − a), and for the export the simulation, which the export does not call.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <nlohmann/json.hpp>
#include <ostream>
#include <string>
#include <vector>

#include "exported_c.hpp"
#include "resetlab/export/controller_export.hpp"
#include "resetlab/reset/controller.hpp"
#include "resetlab/reset/reset_element.hpp"
#include "resetlab/simulation/element_model.hpp"
#include "resetlab/simulation/simulation.hpp"
#include "resetlab/simulation/zero_crossing_reset.hpp"

namespace resetlab {
namespace {

constexpr double kFs = 20000.0;
constexpr double kPi = 3.14159265358979323846;
// So heavy that y stays below 1e−15 m in these runs, whose inputs are of order 1 (m, and hence
// a bound on the states above 1).
const MassSpringDamper kHeavy{1e12, 0.0, 0.0};
const SimulationOptions kWide{10.0, 0.0, true};

// Fires on the second, fourth, … zero crossing of s (a crossing as in DESIGN §3.8 step 2).
struct EveryOtherZeroCrossing {
  static constexpr bool kReads = true;
  struct State {
    double previous = 0.0;
    int parity = 0;  // crossings so far, mod 2
  };
  State rest() const { return {}; }
  bool fires(State& x, double s) const {
    const bool crossing = resetCondition(s, x.previous);
    x.previous = s;
    x.parity ^= crossing ? 1 : 0;
    return crossing && x.parity == 0;
  }
  ElementPart describe() const { return {"every_other_crossing", "reset on every other zero crossing of s", "", {}}; }
  void writeCState(std::ostream& o, const CCode& c) const {
    o << "    " << c.real() << " trigger_prev;\n    int parity;\n";
  }
  void writeCInit(std::ostream& o, const CCode& c) const {
    o << "    s->trigger_prev = " << c.zero() << ";\n    s->parity = 0;\n";
  }
  void writeCFire(std::ostream& o, const CCode& c, const std::string& s, const std::string& fire) const {
    const std::string z = c.zero();
    o << "    const int crossing = ((" << s << " > " << z << ") & (s->trigger_prev < " << z << ")) | ((" << s << " < "
      << z << ") & (s->trigger_prev > " << z << ")) | ((" << s << " == " << z << ") & (s->trigger_prev != " << z
      << "));\n"
      << "    s->trigger_prev = " << s << ";\n"
      << "    s->parity ^= crossing;\n"
      << "    const int " << fire << " = crossing & (s->parity == 0);\n";
  }
};

// x_k = clip(x_{k−1} + g v_k, −L, L), u_k = x_k: its state is its output.
struct ClippedIntegrator {
  static constexpr int kOrder = 1;
  struct State {
    double x = 0.0;
  };
  double gain = 0.0;   // g
  double limit = 0.0;  // L

  State rest() const { return {}; }
  bool within(const State& s, double bound) const { return std::abs(s.x) <= bound; }
  double step(State& s, double v) const {
    const double raw = s.x + gain * v;
    s.x = raw > limit ? limit : (raw < -limit ? -limit : raw);
    return s.x;
  }
  Eigen::Index order() const { return 1; }
  ElementPart describe() const {
    return {"clipped_integrator",
            "x <- clip(x + g v, -L, L); u_r = x",
            "u_r = x <- clip(x + g v, -L, L)",
            {{"g", ElementCoefficient::Shape::Number, Eigen::MatrixXd::Constant(1, 1, gain)},
             {"L", ElementCoefficient::Shape::Number, Eigen::MatrixXd::Constant(1, 1, limit)}}};
  }
  std::string cField() const { return "clip"; }
  void writeCState(std::ostream& o, const CCode& c) const { o << "    " << c.real() << " clip[1];\n"; }
  void writeCInit(std::ostream& o, const CCode& c) const { o << "    s->clip[0] = " << c.zero() << ";\n"; }
  void writeCStep(std::ostream& o, const CCode& c, const std::string& v, const std::string& out) const {
    o << "    {\n        const " << c.real() << " raw = s->clip[0] + " << c.literal(gain) << " * " << v << ";\n"
      << "        s->clip[0] = raw > " << c.literal(limit) << " ? " << c.literal(limit) << " : (raw < "
      << c.literal(-limit) << " ? " << c.literal(-limit) << " : raw);\n    }\n"
      << "    const " << c.real() << " " << out << " = s->clip[0];\n";
  }
};

using EveryOtherReset = HybridElement<LinearFlow<1>, EveryOtherZeroCrossing, MatrixJump<1>>;
using Clipped = HybridElement<ClippedIntegrator, NoTrigger, NoJump>;

// A GFORE 1/(s/ω_r + 1) reset with γ on every other crossing.
constexpr double kCorner = 2.0 * kPi * 300.0, kGamma = -0.3;
std::shared_ptr<const SampledElement> everyOtherReset() {
  const ResetElement r = gfore(kCorner, kGamma);
  return makeSampledElement(EveryOtherReset{zohFlow<1>(r, kFs), {}, aRhoJump<1>(r)});
}
// g = h·ω_i with ω_i = 2π·200 rad/s, L = 0.4 (in the units of v).
constexpr double kGain = 2.0 * kPi * 200.0 / kFs, kLimit = 0.4;
std::shared_ptr<const SampledElement> clipped(double limit = kLimit) {
  return makeSampledElement(Clipped{{kGain, limit}, {}, {}});
}

// The hand recursions of the file comment.
bool crossing(double s, double previous) {
  return (s > 0.0 && previous < 0.0) || (s < 0.0 && previous > 0.0) || (s == 0.0 && previous != 0.0);
}

struct Response {
  std::vector<double> u;
  std::vector<int> fired;
};

Response everyOtherOracle(const std::vector<double>& e) {
  const double a = std::exp(-kCorner / kFs), b = 1.0 - a;
  Response r;
  double x = 0.0, previous = 0.0;
  int crossings = 0;
  for (const double ek : e) {
    const bool c = crossing(ek, previous);
    previous = ek;
    crossings += c ? 1 : 0;
    const bool fire = c && crossings % 2 == 0;
    if (fire) x *= kGamma;
    r.u.push_back(x);
    r.fired.push_back(fire ? 1 : 0);
    x = a * x + b * ek;
  }
  return r;
}

Response clippedOracle(const std::vector<double>& e) {
  Response r;
  double x = 0.0;
  for (const double ek : e) {
    x = std::min(kLimit, std::max(-kLimit, x + kGain * ek));
    r.u.push_back(x);
    r.fired.push_back(0);
  }
  return r;
}

// Two tones with sign changes at irregular intervals, and an exact zero at k = 40 (an arrival at
// zero is a crossing).
std::vector<double> testInput(std::size_t n) {
  std::vector<double> e(n);
  for (std::size_t k = 0; k < n; ++k) {
    const double t = static_cast<double>(k) / kFs;
    e[k] = std::sin(2.0 * kPi * 130.0 * t) + 0.6 * std::sin(2.0 * kPi * 410.0 * t + 0.3);
  }
  e[40] = 0.0;
  return e;
}

// R alone in a loop with C_pos = 1 around a plant that does not move: u_k is R's output for the
// error e_k ≈ r_k, through the series kernel or, with a C_pre that is unity in disguise (a
// state of its own, C = 0, D = 1), through the chain kernel.
DiscreteController alone(std::shared_ptr<const SampledElement> element, bool chain) {
  Controller c;
  c.resetElement = gfore(kCorner, kGamma);
  DiscreteController d = discreteController(c, kFs);
  d.element = std::move(element);
  if (chain)
    d.pre = {Eigen::MatrixXd::Identity(1, 1), Eigen::VectorXd::Constant(1, 1.0 / kFs), Eigen::VectorXd::Zero(1), 1.0};
  return d;
}

// The run against the oracle applied to the errors e_k = r_k − y_k that the loop measured (near
// an exact zero of r, the sign of e_k is y's).
void expectMatches(const SimulationResult& run, Response (*oracle)(const std::vector<double>&),
                   const std::string& what) {
  const Response expected = oracle(run.e);
  ASSERT_EQ(run.u.size(), expected.u.size()) << what;
  std::size_t fired = 0;
  for (std::size_t k = 0; k < run.u.size(); ++k) {
    EXPECT_NEAR(run.u[k], expected.u[k], 1e-12) << what << " k = " << k;
    EXPECT_EQ(run.reset[k], expected.fired[k]) << what << " k = " << k;
    fired += static_cast<std::size_t>(expected.fired[k]);
  }
  EXPECT_EQ(run.resetCount, fired) << what;
}

TEST(SampledElement, ATriggerWithAStateOfItsOwnRunsInBothKernels) {
  const std::vector<double> e = testInput(600);
  const Response expected = everyOtherOracle(e);
  std::size_t crossings = 0;
  for (std::size_t k = 1; k < e.size(); ++k) crossings += crossing(e[k], e[k - 1]) ? 1 : 0;
  ASSERT_GE(crossings, 8u);  // enough for the parity to matter

  std::vector<double> u(e.size());
  std::vector<std::uint8_t> fired(e.size());
  everyOtherReset()->respond(e, e, u, fired);
  for (std::size_t k = 0; k < e.size(); ++k) {
    EXPECT_NEAR(u[k], expected.u[k], 1e-12) << "k = " << k;
    EXPECT_EQ(fired[k], expected.fired[k]) << "k = " << k;
  }

  const SimulationInput in{e, {}, {}};
  for (const bool chain : {false, true})
    expectMatches(simulateClosedLoop(alone(everyOtherReset(), chain), kHeavy, in, kWide), everyOtherOracle,
                  chain ? "chain kernel" : "series kernel");
}

TEST(SampledElement, AFlowWithoutTriggerOrJumpRunsInBothKernels) {
  const std::vector<double> e = testInput(600);
  const Response expected = clippedOracle(e);
  std::size_t clippedSamples = 0;
  for (const double x : expected.u) clippedSamples += std::abs(x) == kLimit ? 1 : 0;
  ASSERT_GT(clippedSamples, 20u);  // the projection is active, not only the integrator
  EXPECT_FALSE(clipped()->readsTrigger());

  const SimulationInput in{e, {}, {}};
  for (const bool chain : {false, true}) {
    DiscreteController d = alone(clipped(), chain);
    // A shaping filter on an element that reads no trigger changes nothing.
    d.shaping = DiscreteLinearBlock{Eigen::MatrixXd::Constant(1, 1, 0.5), Eigen::VectorXd::Ones(1),
                                    Eigen::VectorXd::Constant(1, -3.0), 0.2};
    expectMatches(simulateClosedLoop(d, kHeavy, in, kWide), clippedOracle, chain ? "chain kernel" : "series kernel");
  }
}

// The trigger's state is the simulator's: it carries over from one block to the next and goes
// back to rest on restart().
TEST(SampledElement, TheTriggerStateCarriesAcrossBlocksAndRestarts) {
  const std::vector<double> e = testInput(600);
  const std::vector<double>& r = e;
  const SimulationResult whole = simulateClosedLoop(alone(everyOtherReset(), false), kHeavy, {e, {}, {}}, kWide);
  ClosedLoopSimulator sim(alone(everyOtherReset(), false), kHeavy, kWide);
  for (int pass = 0; pass < 2; ++pass) {
    std::vector<double> y(e.size());
    std::vector<std::uint8_t> flags(e.size());
    for (std::size_t start = 0; start < e.size(); start += 75) {
      const std::size_t n = std::min<std::size_t>(75, e.size() - start);
      ASSERT_EQ(sim.advance(n, std::span<const double>(r).subspan(start, n), {}, {},
                            std::span<double>(y).subspan(start, n), std::span<std::uint8_t>(flags).subspan(start, n)),
                n);
    }
    for (std::size_t k = 0; k < e.size(); ++k) {
      EXPECT_EQ(flags[k], whole.reset[k]) << "pass " << pass << " k " << k;
      EXPECT_EQ(y[k], whole.y[k]) << "pass " << pass << " k " << k;
    }
    sim.restart();
  }
}

// An exported controller whose R is `element`: the Reset PID's chain around it, no feedforward.
ControllerExport exportWith(std::shared_ptr<const SampledElement> element, const std::string& name) {
  ResetPidParameters p;
  p.kp = 9.24e5;
  p.integratorCorner = 94.2;
  p.derivativeCorner = 188.5;
  p.lowPassCorner = 6597.0;
  p.gamma = kGamma;
  ControllerExport e;
  e.name = e.cName = e.label = name;
  e.kind = "test";
  e.designName = "test";
  e.designSha256 = std::string(64, '0');
  e.controller = discreteController(makeResetPid(p), kFs);
  e.controller.element = std::move(element);
  return e;
}

// The exported C fed the errors of the closed loop on `plant` (a 400 nm sine with noise) returns
// its controller outputs and fires at the same samples.
void expectExportMatchesSimulation(const ControllerExport& e, const MassSpringDamper& plant) {
  const std::size_t n = 4000;
  SimulationInput in;
  for (std::size_t k = 0; k < n; ++k) {
    const double t = static_cast<double>(k) / kFs;
    in.reference.push_back(400e-9 * std::sin(2.0 * kPi * 50.0 * t));
    in.noise.push_back(20e-9 * std::sin(2.0 * kPi * 1730.0 * t + 1.0));
  }
  const SimulationResult run = simulateClosedLoop(e.controller, plant, in);
  ASSERT_FALSE(run.diverged);
  std::string log;
  const auto driver = export_test::compileExport(e, ExportPrecision::Double, &log);
  ASSERT_FALSE(driver.empty()) << log;
  const auto rows = export_test::runDriver(driver, export_test::measuredErrorInput(run, in.noise));
  ASSERT_EQ(rows.size(), run.u.size());
  // R alone on those errors (C_pre = 1) fires where the loop fired.
  std::vector<double> errors(run.u.size()), ur(run.u.size());
  std::vector<std::uint8_t> fired(run.u.size());
  for (std::size_t k = 0; k < errors.size(); ++k) errors[k] = run.r[k] - (run.y[k] + in.noise[k]);
  e.controller.element->respond(errors, errors, ur, fired);
  EXPECT_EQ(std::count(fired.begin(), fired.end(), 1), static_cast<std::ptrdiff_t>(run.resetCount));
  double peak = 0.0, worst = 0.0;
  std::size_t mismatches = 0;
  for (std::size_t k = 0; k < rows.size(); ++k) {
    peak = std::max(peak, std::abs(run.u[k]));
    worst = std::max(worst, std::abs(rows[k][0] - run.u[k]));
    mismatches += (rows[k][1] != 0.0) != (run.reset[k] != 0) ? 1 : 0;
  }
  EXPECT_LE(worst, 1e-12 * peak);
  EXPECT_EQ(mismatches, 0u);
  std::cout << "[ measured ] " << e.name << ": " << run.u.size() << " samples, " << run.resetCount
            << " resets, max relative error " << worst / peak << "\n";
}

TEST(SampledElement, TheExportRunsATriggerWithState) {
  const ControllerExport e = exportWith(everyOtherReset(), "every_other");
  const std::string source = exportCSource(e, ExportPrecision::Double);
  EXPECT_NE(source.find("s->parity ^= crossing;"), std::string::npos);
  EXPECT_NE(exportCHeader(e, ExportPrecision::Double).find("int parity;"), std::string::npos);
  expectExportMatchesSimulation(e, MassSpringDamper{});
}

// In place of Σ_r, an integrator ahead of the Reset PID's own would not hold the paper stage:
// the run is open loop on the heavy plant, clipped at 200 nm.
TEST(SampledElement, TheExportRunsAFlowWithoutJump) {
  const ControllerExport e = exportWith(clipped(200e-9), "clipped");
  EXPECT_EQ(exportCSource(e, ExportPrecision::Double).find("trigger"), std::string::npos);
  expectExportMatchesSimulation(e, kHeavy);
  std::vector<double> v(4000), ur(v.size());
  std::vector<std::uint8_t> fired(v.size());
  for (std::size_t k = 0; k < v.size(); ++k) v[k] = 400e-9 * std::sin(2.0 * kPi * 50.0 * static_cast<double>(k) / kFs);
  e.controller.element->respond(v, v, ur, fired);
  EXPECT_GT(std::count(ur.begin(), ur.end(), 200e-9), 500);  // the clip is active
}

// The JSON describes any element from its own description: its coefficients under their names,
// its parts, and the order of operations without a trigger line when it reads none.
TEST(SampledElement, TheJsonDescribesAnyElement) {
  const auto j = nlohmann::json::parse(exportJson(exportWith(clipped(), "clipped")));
  EXPECT_EQ(j["blocks"]["reset"]["discretisation"], "clipped_integrator");
  EXPECT_EQ(j["blocks"]["reset"]["g"].get<double>(), kGain);
  EXPECT_EQ(j["blocks"]["reset"]["L"].get<double>(), kLimit);
  EXPECT_EQ(j["trigger"], "none");
  EXPECT_EQ(j["element"]["jump"]["name"], "none");
  EXPECT_EQ(j["reset_rule"], "none");
  const std::vector<std::string> steps = j["order_of_operations"];
  EXPECT_EQ(std::count(steps.begin(), steps.end(), "u_r = x <- clip(x + g v, -L, L)"), 1);
  EXPECT_EQ(std::count(steps.begin(), steps.end(), "s = shaping(v), or v without a shaping filter"), 0);
}

}  // namespace
}  // namespace resetlab
