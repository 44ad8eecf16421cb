// SPDX-License-Identifier: GPL-3.0-or-later
// The plant delay of the sampled loop (DESIGN §3.12): whole samples of transport delay plus a
// first-order fractional-delay interpolation, against hand-written difference equations.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "resetlab/reset/controller.hpp"
#include "resetlab/base/errors.hpp"
#include "resetlab/base/format.hpp"
#include "resetlab/simulation/simulation.hpp"
#include "resetlab/structures/tuning.hpp"
#include "test_helpers.hpp"

namespace resetlab {
namespace {

Controller gain(double k) {
  Controller c;
  c.linearPart = tf({k}, {1.0});
  return c;
}

// Double integrator 1/(m s²) with a pure gain K and the force delayed by τ = (D + f)h. ZOH:
//   y_k = 2y_{k−1} − y_{k−2} + β(w_{k−1} + w_{k−2}),  β = h²/(2m),
//   w_k = (1 − f)u_{k−D} + f u_{k−D−1} (u before sample 0 is 0),  u_k = K(r_k − y_k) + ff_k.
struct DelayCase {
  int wholeSamples;
  double fraction;
};

std::string caseName(const DelayCase& c) {
  return std::to_string(c.wholeSamples) + " samples and " + formatNumber(c.fraction);
}
void PrintTo(const DelayCase& c, std::ostream* os) { *os << caseName(c); }

class SimulationDelay : public ::testing::TestWithParam<DelayCase> {};

TEST_P(SimulationDelay, MatchesTheDelayedDifferenceEquation) {
  const DelayCase c = GetParam();
  const double fs = 1000.0, h = 1.0 / fs, m = 2.0;
  const double beta = h * h / (2.0 * m);
  const double K = 0.01 / beta;
  const std::size_t n = 300;
  SimulationInput in;
  for (std::size_t k = 0; k < n; ++k) {
    const double t = static_cast<double>(k) * h;
    in.reference.push_back(1.0e-3 * (1.0 + std::sin(9.0 * t)));
    in.feedforward.push_back(0.2 * std::cos(4.0 * t));
  }
  SimulationOptions o;
  o.divergenceBound = 1e6;
  o.plantDelay = (c.wholeSamples + c.fraction) * h;
  const SimulationResult r = simulateClosedLoop(gain(K), MassSpringDamper{m, 0.0, 0.0}, fs, in, o);
  ASSERT_FALSE(r.diverged);
  ASSERT_EQ(r.y.size(), n);

  std::vector<double> y(n, 0.0), u(n, 0.0), w(n, 0.0);
  const auto past = [&u](std::ptrdiff_t j) { return j >= 0 ? u[static_cast<std::size_t>(j)] : 0.0; };
  for (std::size_t k = 0; k < n; ++k) {
    if (k >= 1) y[k] += 2.0 * y[k - 1] + beta * w[k - 1];
    if (k >= 2) y[k] += -y[k - 2] + beta * w[k - 2];
    u[k] = K * (in.reference[k] - y[k]) + in.feedforward[k];
    const auto kd = static_cast<std::ptrdiff_t>(k) - c.wholeSamples;
    w[k] = (1.0 - c.fraction) * past(kd) + c.fraction * past(kd - 1);
  }
  double ys = 0.0;
  for (double v : y) ys = std::max(ys, std::abs(v));
  for (std::size_t k = 0; k < n; ++k) ASSERT_NEAR(r.y[k], y[k], 1e-11 * ys) << "k = " << k;
}

INSTANTIATE_TEST_SUITE_P(WholeAndFractional, SimulationDelay,
                         ::testing::Values(DelayCase{0, 0.0}, DelayCase{1, 0.0}, DelayCase{2, 0.0},
                                           DelayCase{0, 0.25}, DelayCase{2, 0.5}, DelayCase{7, 0.9}),
                         testing::CaseNames());

TEST(SimulationDelay, ADelayOfWholeSamplesShiftsTheOpenLoopResponse) {
  // With no feedback (K = 0) the stage sees the feedforward D samples later: y shifts by D.
  const double fs = 20000.0;
  const MassSpringDamper stage{1.759, 24.52, 2.137e5};
  SimulationInput in;
  for (int k = 0; k < 400; ++k) in.reference.push_back(0.0), in.feedforward.push_back(k >= 10 ? 1e-2 : 0.0);
  const SimulationResult plain = simulateClosedLoop(gain(0.0), stage, fs, in);
  SimulationOptions o;
  o.plantDelay = 1e-4;  // two samples at 20 kHz
  const SimulationResult delayed = simulateClosedLoop(gain(0.0), stage, fs, in, o);
  ASSERT_EQ(delayed.y.size(), plain.y.size());
  for (std::size_t k = 2; k < plain.y.size(); ++k) ASSERT_EQ(delayed.y[k], plain.y[k - 2]) << k;
}

TEST(SimulationDelay, ANegativeOrNonFiniteDelayIsAnInputError) {
  SimulationInput in;
  in.reference.assign(10, 0.0);
  for (double bad : {-1e-4, std::nan(""), std::numeric_limits<double>::infinity()}) {
    SimulationOptions o;
    o.plantDelay = bad;
    try {
      simulateClosedLoop(gain(1.0), MassSpringDamper{1.0, 0.0, 1.0}, 1000.0, in, o);
      FAIL() << bad;
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find("plant.delay_s"), std::string::npos) << e.what();
    }
  }
}

}  // namespace
}  // namespace resetlab
