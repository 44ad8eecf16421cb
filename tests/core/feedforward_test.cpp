// SPDX-License-Identifier: GPL-3.0-or-later
// Feedforward forces (DESIGN §3.9) against F = m̂a and F = m̂a + ĉv + k̂x computed by hand.
#include "resetlab/simulation/feedforward.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "resetlab/base/errors.hpp"

namespace resetlab {
namespace {

// x_k = k², v_k = 2k, a_k = 2 − k: arbitrary, distinct values so a swapped field shows up.
SampledTrajectory knownTrajectory() {
  SampledTrajectory t;
  t.sampleTime = 1e-3;
  for (int k = 0; k < 6; ++k) {
    t.position.push_back(k * k * 1e-9);
    t.velocity.push_back(2.0 * k * 1e-6);
    t.acceleration.push_back((2.0 - k) * 1e-3);
  }
  return t;
}

const MassSpringDamper kStage{2.0, 30.0, 1.0e5};

TEST(Feedforward, NoneIsZero) {
  const std::vector<double> f = feedforwardForce(knownTrajectory(), kStage, {FeedforwardKind::None, 1.0});
  EXPECT_EQ(f, std::vector<double>(6, 0.0));
}

TEST(Feedforward, AccelerationIsMassTimesAcceleration) {
  // m = 2 kg, a_k = (2 − k) mm/s²: F_k = 2(2 − k)e-3 N = 4e-3, 2e-3, 0, −2e-3, −4e-3, −6e-3.
  const std::vector<double> expected = {4e-3, 2e-3, 0.0, -2e-3, -4e-3, -6e-3};
  const std::vector<double> f = feedforwardForce(knownTrajectory(), kStage, {FeedforwardKind::Acceleration, 1.0});
  ASSERT_EQ(f.size(), expected.size());
  for (std::size_t k = 0; k < f.size(); ++k) EXPECT_NEAR(f[k], expected[k], 1e-18) << "k = " << k;
}

TEST(Feedforward, InverseIsTheWholeStageModel) {
  // k = 3: m a = 2·(−1e-3) = −2e-3, c v = 30·6e-6 = 1.8e-4, k x = 1e5·9e-9 = 9e-4 → −9.2e-4 N.
  const std::vector<double> f = feedforwardForce(knownTrajectory(), kStage, {FeedforwardKind::Inverse, 1.0});
  EXPECT_NEAR(f[3], -9.2e-4, 1e-18);
  // k = 0: only m a = 4e-3.
  EXPECT_NEAR(f[0], 4e-3, 1e-18);
}

TEST(Feedforward, MismatchScalesTheModel) {
  // μ = 0.9 at k = 3: 0.9·(−9.2e-4) = −8.28e-4 N; acceleration only: 0.9·(−2e-3) = −1.8e-3 N.
  const SampledTrajectory t = knownTrajectory();
  EXPECT_NEAR(feedforwardForce(t, kStage, {FeedforwardKind::Inverse, 0.9})[3], -8.28e-4, 1e-18);
  EXPECT_NEAR(feedforwardForce(t, kStage, {FeedforwardKind::Acceleration, 0.9})[3], -1.8e-3, 1e-18);
  EXPECT_EQ(feedforwardForce(t, kStage, {FeedforwardKind::Inverse, 0.0}), std::vector<double>(6, 0.0));
}

TEST(Feedforward, BadInputIsRejected) {
  const SampledTrajectory t = knownTrajectory();
  EXPECT_THROW(feedforwardForce(t, kStage, {FeedforwardKind::Acceleration, -0.1}), InputError);
  EXPECT_THROW(feedforwardForce(t, kStage, {FeedforwardKind::Acceleration, std::nan("")}), InputError);
  EXPECT_THROW(feedforwardForce(t, {0.0, 1.0, 1.0}, {FeedforwardKind::Acceleration, 1.0}), InputError);
  SampledTrajectory shortVelocity = t;
  shortVelocity.velocity.pop_back();
  EXPECT_THROW(feedforwardForce(shortVelocity, kStage, {FeedforwardKind::Inverse, 1.0}), InputError);
  EXPECT_NO_THROW(feedforwardForce(shortVelocity, kStage, {FeedforwardKind::Acceleration, 1.0}));
}

}  // namespace
}  // namespace resetlab
