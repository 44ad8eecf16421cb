// SPDX-License-Identifier: GPL-3.0-or-later
// Fourth-order profiles and the triangular reference (DESIGN §3.9) against hand-derived durations.
//
// Default bounds (DESIGN §4): v = 1e-5 m/s, a = 1e-3 m/s², j = 0.25 m/s³, d = 500 m/s⁴. Then
//   (v/2d)^{1/3} = (1e-8)^{1/3} = 2.154e-3 s, √(a/d) = √(2e-6) = 1.414e-3 s, j/d = 5e-4 s,
// so t1 = 5e-4 s (jerk-limited) whenever (x/8d)^{1/4} > 5e-4, i.e. x > 8·500·(5e-4)⁴ = 2.5e-10 m.
// With t1 = 5e-4 the a bound gives t2 ≤ a/(d t1) − t1 = 4e-3 − 5e-4 = 3.5e-3 s; the v bound allows
// more (t2 ≤ √(t1²/4 + v/(d t1)) − 3t1/2 = 5.58e-3 s). With t1, t2 at these values the peak
// acceleration is a, and the v bound gives t3 ≤ v/a − 2t1 − t2 = 1e-2 − 4.5e-3 = 5.5e-3 s.
// The move is velocity-limited once x ≥ v(4t1 + 2t2 + t3) = 1e-5·14.5e-3 = 1.45e-7 m; then
// t4 = x/v − 14.5e-3 s.
#include "resetlab/simulation/trajectory.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <limits>
#include <string>
#include <vector>

#include "resetlab/base/errors.hpp"

namespace resetlab {
namespace {

constexpr double kV = 10e-6;
constexpr double kA = 1e-3;
constexpr double kJ = 0.25;
constexpr double kD = 500.0;

MotionBounds defaults() { return MotionBounds{kV, kA, kJ, kD}; }

struct Peaks {
  double velocity = 0.0, acceleration = 0.0, jerk = 0.0, snap = 0.0;
};

// Segment boundaries of the documented layout (t1 t2 t1 t3 t1 t2 t1 t4 t1 t2 t1 t3 t1 t2 t1) and
// the sign of the snap in each segment.
constexpr std::array<int, 15> kPhase = {0, 1, 0, 2, 0, 1, 0, 3, 0, 1, 0, 2, 0, 1, 0};
constexpr std::array<int, 15> kSnapSign = {1, 0, -1, 0, -1, 0, 1, 0, -1, 0, 1, 0, 1, 0, -1};

// Samples every segment at `perSegment` interior points and records the largest |v|, |a|, |j|,
// |snap|; also checks the snap of each segment and that position never moves backwards.
Peaks sampleDensely(const FourthOrderProfile& p, int perSegment = 200) {
  const std::array<double, 4> phase = {p.t1, p.t2, p.t3, p.t4};
  const double sign = p.distance < 0 ? -1.0 : 1.0;
  Peaks peaks;
  double start = 0.0;
  double previous = 0.0;
  for (std::size_t i = 0; i < kPhase.size(); ++i) {
    const double length = phase[static_cast<std::size_t>(kPhase[i])];
    for (int k = 1; k < perSegment && length > 0; ++k) {
      const double t = start + length * k / perSegment;
      const Kinematics q = p.at(t);
      peaks.velocity = std::max(peaks.velocity, std::abs(q.velocity));
      peaks.acceleration = std::max(peaks.acceleration, std::abs(q.acceleration));
      peaks.jerk = std::max(peaks.jerk, std::abs(q.jerk));
      peaks.snap = std::max(peaks.snap, std::abs(q.snap));
      if (length > 1e-9 * p.duration()) {  // a sample time inside the segment, not on a joint
        EXPECT_EQ(q.snap, sign * kSnapSign[i] * p.snap) << "segment " << i + 1 << " at t = " << t;
      }
      EXPECT_GE(sign * q.position, sign * previous - 1e-15 * std::abs(p.distance)) << "t = " << t;
      EXPECT_GE(sign * q.velocity, 0.0) << "t = " << t;
      previous = q.position;
    }
    start += length;
  }
  return peaks;
}

void expectWithinBounds(const FourthOrderProfile& p, const MotionBounds& b) {
  const Peaks peaks = sampleDensely(p);
  const double slack = 1.0 + 1e-9;
  EXPECT_LE(peaks.velocity, b.velocity * slack) << "distance " << p.distance;
  EXPECT_LE(peaks.acceleration, b.acceleration * slack) << "distance " << p.distance;
  EXPECT_LE(peaks.jerk, b.jerk * slack) << "distance " << p.distance;
  EXPECT_LE(peaks.snap, b.snap * slack) << "distance " << p.distance;
}

// The end: at rest at the target exactly, and the integrated polynomial arrives there. In the
// middle of the last segment (snap −d for a positive move, ending at rest at D) δ = t1/2 before
// the end, the exact profile is x = D − dδ⁴/24, v = dδ³/6, a = −dδ²/2, j = dδ (all mirrored for
// a negative move). The time T − δ itself is rounded by up to a few ulp of T.
void expectEndsAtTarget(const FourthOrderProfile& p) {
  const double T = p.duration();
  const Kinematics end = p.at(T);
  EXPECT_EQ(end.position, p.distance);
  EXPECT_EQ(end.velocity, 0.0);
  EXPECT_EQ(end.acceleration, 0.0);
  EXPECT_EQ(end.jerk, 0.0);
  EXPECT_EQ(end.snap, 0.0);
  const double s = p.distance < 0 ? -1.0 : 1.0;
  const double d = p.snap;
  const double delta = p.t1 / 2;
  const Kinematics q = p.at(T - delta);
  const double D = std::abs(p.distance);
  const double aPeak = d * p.t1 * (p.t1 + p.t2);
  const double vPeak = aPeak * (2 * p.t1 + p.t2 + p.t3);
  const double dt = 8 * 2.2e-16 * T;
  EXPECT_NEAR(q.position, s * (D - d * std::pow(delta, 4) / 24), 1e-12 * D);
  EXPECT_NEAR(q.velocity, s * d * std::pow(delta, 3) / 6, 1e-12 * vPeak + aPeak * dt);
  EXPECT_NEAR(q.acceleration, -s * d * delta * delta / 2, 1e-12 * aPeak + d * p.t1 * dt);
  EXPECT_NEAR(q.jerk, s * d * delta, 1e-12 * d * p.t1 + d * dt);
  EXPECT_EQ(q.snap, -s * d);
}

TEST(PlanMove, DefaultBounds800nmIsVelocityLimited) {
  // From the header comment: t1 = 5e-4, t2 = 3.5e-3, t3 = 5.5e-3, t4 = 8e-7/1e-5 − 14.5e-3 =
  // 0.0655 s; T = 8t1 + 4t2 + 2t3 + t4 = 4e-3 + 14e-3 + 11e-3 + 65.5e-3 = 0.0945 s.
  const FourthOrderProfile p = planMove(800e-9, defaults());
  EXPECT_NEAR(p.t1, 5e-4, 1e-15);
  EXPECT_NEAR(p.t2, 3.5e-3, 1e-15);
  EXPECT_NEAR(p.t3, 5.5e-3, 1e-15);
  EXPECT_NEAR(p.t4, 0.0655, 1e-14);
  EXPECT_NEAR(p.duration(), 0.0945, 1e-14);
  EXPECT_EQ(p.snap, kD);
  EXPECT_EQ(p.distance, 800e-9);
  // Every bound is reached: jerk at t1, acceleration at 2t1 + t2 = 4.5e-3 s, velocity at T/2.
  EXPECT_NEAR(p.at(5e-4).jerk, kJ, 1e-12 * kJ);
  EXPECT_NEAR(p.at(4.5e-3).acceleration, kA, 1e-12 * kA);
  EXPECT_NEAR(p.at(p.duration() / 2).velocity, kV, 1e-12 * kV);
  EXPECT_NEAR(p.at(p.duration() / 2).position, 400e-9, 1e-12 * 800e-9);
  expectWithinBounds(p, defaults());
  expectEndsAtTarget(p);
}

TEST(PlanMove, DefaultBounds400nmIsVelocityLimited) {
  // t1, t2, t3 as for 800 nm (400 nm ≥ 145 nm), t4 = 4e-7/1e-5 − 14.5e-3 = 0.0255 s, T = 0.0545 s.
  const FourthOrderProfile p = planMove(400e-9, defaults());
  EXPECT_NEAR(p.t1, 5e-4, 1e-15);
  EXPECT_NEAR(p.t2, 3.5e-3, 1e-15);
  EXPECT_NEAR(p.t3, 5.5e-3, 1e-15);
  EXPECT_NEAR(p.t4, 0.0255, 1e-14);
  EXPECT_NEAR(p.duration(), 0.0545, 1e-14);
  EXPECT_NEAR(p.at(p.duration() / 2).velocity, kV, 1e-12 * kV);
  expectWithinBounds(p, defaults());
  expectEndsAtTarget(p);
}

TEST(PlanMove, LongMoveCruisesAtMaxVelocity) {
  // 1 mm: t4 = 1e-3/1e-5 − 14.5e-3 = 99.9855 s, T = 100 + 14.5e-3 = 100.0145 s.
  const FourthOrderProfile p = planMove(1e-3, defaults());
  EXPECT_NEAR(p.t1, 5e-4, 1e-15);
  EXPECT_NEAR(p.t2, 3.5e-3, 1e-15);
  EXPECT_NEAR(p.t3, 5.5e-3, 1e-15);
  EXPECT_NEAR(p.t4, 99.9855, 1e-11);
  EXPECT_GT(p.t4, 0.0);
  EXPECT_NEAR(p.duration(), 100.0145, 1e-11);
  // Cruise: constant v = vmax, a = j = 0, throughout t4 (it starts at 4t1 + 2t2 + t3 = 14.5e-3 s).
  for (const double t : {0.02, 1.0, 50.0, 99.99}) {
    EXPECT_NEAR(p.at(t).velocity, kV, 1e-12 * kV) << t;
    EXPECT_NEAR(p.at(t).position, 1e-5 * 7.25e-3 + kV * (t - 14.5e-3), 1e-12 * 1e-3) << t;
  }
  expectWithinBounds(p, defaults());
  expectEndsAtTarget(p);
}

TEST(PlanMove, ShortMoveDoesNotReachVelocityBound) {
  // 100 nm < 145 nm: t4 = 0 and t3 solves a(2t1 + t2 + t3)(4t1 + 2t2 + t3) = x with a = 1e-3,
  // i.e. (4.5e-3 + t3)(9e-3 + t3) = 1e-4: t3² + 13.5e-3 t3 − 59.5e-6 = 0,
  // t3 = (−13.5e-3 + √(182.25e-6 + 238e-6))/2 = (−13.5e-3 + 20.5e-3)/2 = 3.5e-3 s.
  // Peak v = 1e-3·(4.5e-3 + 3.5e-3) = 8e-6 m/s < 1e-5; T = 4e-3 + 14e-3 + 7e-3 = 0.025 s.
  const FourthOrderProfile p = planMove(100e-9, defaults());
  EXPECT_NEAR(p.t1, 5e-4, 1e-15);
  EXPECT_NEAR(p.t2, 3.5e-3, 1e-15);
  EXPECT_NEAR(p.t3, 3.5e-3, 1e-15);
  EXPECT_EQ(p.t4, 0.0);
  EXPECT_NEAR(p.duration(), 0.025, 1e-14);
  EXPECT_NEAR(p.at(p.duration() / 2).velocity, 8e-6, 1e-12 * kV);
  EXPECT_LT(p.at(p.duration() / 2).velocity, kV);
  expectWithinBounds(p, defaults());
  expectEndsAtTarget(p);
}

TEST(PlanMove, JerkPhaseFromTheCubic) {
  // x = 6.25 nm: t1 = 5e-4 ((x/8d)^{1/4} = (1.5625e-12)^{1/4} = 1.118e-3 > 5e-4); t2 solves
  // 2d t1(t1 + t2)(2t1 + t2)² = x, i.e. 0.5·(5e-4 + t2)(1e-3 + t2)² = 6.25e-9, whose root is
  // t2 = 1.5e-3 (0.5·2e-3·(2.5e-3)² = 6.25e-9) < 3.5e-3, so t3 = t4 = 0 and T = 4e-3 + 6e-3 = 0.01 s.
  // Peaks: a = d t1(t1 + t2) = 0.25·2e-3 = 5e-4, v = a(2t1 + t2) = 5e-4·2.5e-3 = 1.25e-6.
  const FourthOrderProfile p = planMove(6.25e-9, defaults());
  EXPECT_NEAR(p.t1, 5e-4, 1e-15);
  EXPECT_NEAR(p.t2, 1.5e-3, 1e-15);
  EXPECT_EQ(p.t3, 0.0);
  EXPECT_EQ(p.t4, 0.0);
  EXPECT_NEAR(p.duration(), 0.01, 1e-14);
  EXPECT_NEAR(p.at(2 * 5e-4 + 1.5e-3).acceleration, 5e-4, 1e-12 * kA);
  EXPECT_NEAR(p.at(0.005).velocity, 1.25e-6, 1e-12 * kV);
  expectWithinBounds(p, defaults());
  expectEndsAtTarget(p);
}

TEST(PlanMove, TinyMoveIsSnapLimited) {
  // x = 6.4e-12 m: (x/8d)^{1/4} = (1.6e-15)^{1/4} = 2e-4 s < 5e-4, so t1 = 2e-4 and the whole
  // distance is covered by the four snap pulses: t2 = t3 = t4 = 0, T = 8 t1 = 1.6e-3 s.
  // Peaks: j = d t1 = 0.1, a = d t1² = 2e-5, v = 2d t1³ = 8e-9.
  const double x = 6.4e-12;
  const FourthOrderProfile p = planMove(x, defaults());
  EXPECT_DOUBLE_EQ(p.t1, std::pow(x / (8 * kD), 0.25));
  EXPECT_NEAR(p.t1, 2e-4, 1e-17);
  EXPECT_EQ(p.t2, 0.0);
  EXPECT_EQ(p.t3, 0.0);
  EXPECT_EQ(p.t4, 0.0);
  EXPECT_DOUBLE_EQ(p.duration(), 8 * std::pow(x / (8 * kD), 0.25));
  EXPECT_NEAR(p.at(2e-4).jerk, 0.1, 1e-12);
  EXPECT_NEAR(p.at(4e-4).acceleration, 2e-5, 1e-12 * 2e-5);
  EXPECT_NEAR(p.at(8e-4).velocity, 8e-9, 1e-12 * 8e-9);
  expectWithinBounds(p, defaults());
  expectEndsAtTarget(p);
}

TEST(PlanMove, AccelerationLimitedSnapPhase) {
  // j = 10 m/s³ lifts the jerk cap (j/d = 0.02 s), so for 800 nm t1 = √(a/d) = √2e-6 s, the
  // acceleration bound is reached without a jerk phase (t2 = 0), t3 = v/a − 2t1 and
  // t4 = x/v − (4t1 + t3) = x/v − 2√(a/d) − v/a = 0.08 − 2.828427e-3 − 0.01 s.
  const MotionBounds b{kV, kA, 10.0, kD};
  const FourthOrderProfile p = planMove(800e-9, b);
  const double t1 = std::sqrt(kA / kD);
  EXPECT_NEAR(p.t1, t1, 1e-15);
  EXPECT_EQ(p.t2, 0.0);
  EXPECT_NEAR(p.t3, kV / kA - 2 * t1, 1e-15);
  EXPECT_NEAR(p.t4, 0.08 - 2 * t1 - 0.01, 1e-14);
  EXPECT_NEAR(p.at(2 * t1).acceleration, kA, 1e-12 * kA);
  expectWithinBounds(p, b);
  expectEndsAtTarget(p);
}

TEST(PlanMove, VelocityLimitedSnapPhase) {
  // a = 1 m/s², j = 100 m/s³: caps (v/2d)^{1/3} = 2.1544e-3, √(a/d) = 0.0447, j/d = 0.2, and
  // (x/8d)^{1/4} = 3.76e-3 for 800 nm, so t1 = (v/2d)^{1/3}, t2 = t3 = 0, v = 2d t1³ = vmax and
  // t4 = x/v − 4t1.
  const MotionBounds b{kV, 1.0, 100.0, kD};
  const FourthOrderProfile p = planMove(800e-9, b);
  const double t1 = std::cbrt(kV / (2 * kD));
  EXPECT_NEAR(p.t1, t1, 1e-15);
  EXPECT_EQ(p.t2, 0.0);
  EXPECT_EQ(p.t3, 0.0);
  EXPECT_NEAR(p.t4, 0.08 - 4 * t1, 1e-13);
  EXPECT_NEAR(p.at(p.duration() / 2).velocity, kV, 1e-12 * kV);
  expectWithinBounds(p, b);
  expectEndsAtTarget(p);
}

TEST(PlanMove, PeakIdentitiesHold) {
  // Consistency with j = d t1, a = j(t1 + t2), v = a(2t1 + t2 + t3), x = v(4t1 + 2t2 + t3 + t4),
  // each peak read from the profile at the instant it is reached.
  for (const double x : {6.25e-9, 30e-9, 100e-9, 400e-9, 800e-9}) {
    const FourthOrderProfile p = planMove(x, defaults());
    const double j = kD * p.t1;
    const double a = j * (p.t1 + p.t2);
    const double v = a * (2 * p.t1 + p.t2 + p.t3);
    EXPECT_NEAR(p.at(p.t1).jerk, j, 1e-12 * kJ) << x;
    EXPECT_NEAR(p.at(2 * p.t1 + p.t2).acceleration, a, 1e-12 * kA) << x;
    EXPECT_NEAR(p.at(p.duration() / 2).velocity, v, 1e-12 * kV) << x;
    EXPECT_NEAR(v * (4 * p.t1 + 2 * p.t2 + p.t3 + p.t4), x, 1e-12 * x) << x;
  }
}

TEST(PlanMove, RespectsBoundsAndEndsAtTargetAcrossScales) {
  const std::vector<MotionBounds> boundSets = {
      defaults(),
      {kV, kA, 10.0, kD},
      {kV, 1.0, 100.0, kD},
      {1.0, 10.0, 1e3, 1e5},
      {0.3, 2.0, 40.0, 3e3},
  };
  for (const MotionBounds& b : boundSets) {
    for (int e = -13; e <= -2; ++e) {
      for (const double m : {1.0, 2.7, 6.1}) {
        const double x = m * std::pow(10.0, e);
        SCOPED_TRACE("x = " + std::to_string(x) + ", v = " + std::to_string(b.velocity));
        const FourthOrderProfile p = planMove(x, b);
        EXPECT_GE(p.t1, 0.0);
        EXPECT_GE(p.t2, 0.0);
        EXPECT_GE(p.t3, 0.0);
        EXPECT_GE(p.t4, 0.0);
        expectWithinBounds(p, b);
        expectEndsAtTarget(p);
      }
    }
  }
}

TEST(PlanMove, ProfileIsPointSymmetric) {
  // x(T − t) = D − x(t), v(T − t) = v(t), a(T − t) = −a(t), j(T − t) = j(t).
  for (const double x : {6.4e-12, 6.25e-9, 100e-9, 800e-9}) {
    const FourthOrderProfile p = planMove(x, defaults());
    const double T = p.duration();
    const double vPeak = p.at(T / 2).velocity;
    for (int k = 0; k <= 997; ++k) {
      const double t = T * k / 997.0;
      const Kinematics q = p.at(t);
      const Kinematics r = p.at(T - t);
      EXPECT_NEAR(q.position + r.position, x, 1e-12 * x) << t;
      EXPECT_NEAR(q.velocity, r.velocity, 1e-9 * vPeak) << t;
      EXPECT_NEAR(q.acceleration, -r.acceleration, 1e-9 * kA) << t;
      EXPECT_NEAR(q.jerk, r.jerk, 1e-9 * kJ) << t;
    }
  }
}

TEST(PlanMove, StartsAtRestAndIsContinuousAtSegmentJoints) {
  const FourthOrderProfile p = planMove(100e-9, defaults());
  const Kinematics start = p.at(0.0);
  EXPECT_EQ(start.position, 0.0);
  EXPECT_EQ(start.velocity, 0.0);
  EXPECT_EQ(start.acceleration, 0.0);
  EXPECT_EQ(start.jerk, 0.0);
  EXPECT_EQ(start.snap, kD);
  const Kinematics before = p.at(-1.0);
  EXPECT_EQ(before.position, 0.0);
  EXPECT_EQ(before.snap, 0.0);
  const Kinematics after = p.at(p.duration() + 1.0);
  EXPECT_EQ(after.position, 100e-9);
  EXPECT_EQ(after.snap, 0.0);
  // Joints of t1 t2 t1 t3 t1 t2 t1 (t4 = 0) t1 t2 t1 t3 t1 t2 t1 with t1 = 5e-4, t2 = t3 = 3.5e-3:
  // |x(t ± ε) − x(t)| ≤ v ε etc. for ε = 1e-12 s.
  const double eps = 1e-12;
  double t = 0.0;
  for (const double length : {5e-4, 3.5e-3, 5e-4, 3.5e-3, 5e-4, 3.5e-3, 5e-4, 5e-4, 3.5e-3, 5e-4,
                              3.5e-3, 5e-4, 3.5e-3}) {
    t += length;
    const Kinematics l = p.at(t - eps);
    const Kinematics r = p.at(t + eps);
    EXPECT_NEAR(l.position, r.position, 2 * eps * kV + 1e-20) << t;
    EXPECT_NEAR(l.velocity, r.velocity, 2 * eps * kA + 1e-20) << t;
    EXPECT_NEAR(l.acceleration, r.acceleration, 2 * eps * kJ + 1e-18) << t;
    EXPECT_NEAR(l.jerk, r.jerk, 2 * eps * kD + 1e-15) << t;
  }
}

TEST(PlanMove, NegativeDistanceMirrorsPositive) {
  const FourthOrderProfile up = planMove(400e-9, defaults());
  const FourthOrderProfile down = planMove(-400e-9, defaults());
  EXPECT_EQ(down.distance, -400e-9);
  EXPECT_GT(down.snap, 0.0);
  EXPECT_EQ(down.duration(), up.duration());
  for (int k = 0; k <= 100; ++k) {
    const double t = up.duration() * k / 100.0;
    EXPECT_EQ(down.at(t).position, -up.at(t).position) << t;
    EXPECT_EQ(down.at(t).velocity, -up.at(t).velocity) << t;
    EXPECT_EQ(down.at(t).acceleration, -up.at(t).acceleration) << t;
    EXPECT_EQ(down.at(t).jerk, -up.at(t).jerk) << t;
    EXPECT_EQ(down.at(t).snap, -up.at(t).snap) << t;
  }
  expectWithinBounds(down, defaults());
  expectEndsAtTarget(down);
}

TEST(PlanMove, ZeroDistanceIsEmpty) {
  const FourthOrderProfile p = planMove(0.0, defaults());
  EXPECT_EQ(p.duration(), 0.0);
  for (const double t : {-1.0, 0.0, 1.0}) {
    const Kinematics q = p.at(t);
    EXPECT_EQ(q.position, 0.0);
    EXPECT_EQ(q.velocity, 0.0);
    EXPECT_EQ(q.acceleration, 0.0);
    EXPECT_EQ(q.jerk, 0.0);
    EXPECT_EQ(q.snap, 0.0);
  }
}

template <typename F>
void expectInputError(F&& f, const std::string& needle) {
  try {
    f();
    ADD_FAILURE() << "no InputError; expected one naming " << needle;
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
  }
}

TEST(PlanMove, RejectsBadBounds) {
  const double bad[] = {0.0, -1.0, std::numeric_limits<double>::quiet_NaN(),
                        std::numeric_limits<double>::infinity()};
  for (const double value : bad) {
    MotionBounds b = defaults();
    b.velocity = value;
    expectInputError([&] { planMove(1e-7, b); }, "trajectory.max_velocity");
    b = defaults();
    b.acceleration = value;
    expectInputError([&] { planMove(1e-7, b); }, "trajectory.max_acceleration");
    b = defaults();
    b.jerk = value;
    expectInputError([&] { planMove(1e-7, b); }, "trajectory.max_jerk");
    b = defaults();
    b.snap = value;
    expectInputError([&] { planMove(0.0, b); }, "trajectory.max_snap");
  }
  MotionBounds b = defaults();
  b.snap = -1.0;
  expectInputError([&] { planMove(1e-7, b); }, "trajectory.max_snap must be > 0, got -1");
  expectInputError([&] { planMove(std::nan(""), defaults()); }, "distance");
}

TEST(BoundsOf, CopiesTheSpecBounds) {
  TrajectorySpec spec;
  spec.maxVelocity = 1.0;
  spec.maxAcceleration = 2.0;
  spec.maxJerk = 3.0;
  spec.maxSnap = 4.0;
  const MotionBounds b = boundsOf(spec);
  EXPECT_EQ(b.velocity, 1.0);
  EXPECT_EQ(b.acceleration, 2.0);
  EXPECT_EQ(b.jerk, 3.0);
  EXPECT_EQ(b.snap, 4.0);
}

// Default spec: A = 400 nm, 4 moves of 800 nm. From the header comment the first move lasts
// T_A = 0.0545 s and each 2A move T_2A = 0.0945 s; at f_s = 20 kHz these are 1090 and 1890 sample
// periods, so the moves end at samples 1090, 2980, 4870, 6760 and 8650, the total is
// 0.0545 + 4·0.0945 = 0.4325 s = 8650 periods and the wave has 8651 samples.
constexpr double kAmp = 400e-9;
constexpr double kFs = 20000.0;

// The default wave without the rest after the last move.
TrajectorySpec withoutSettle() {
  TrajectorySpec spec;
  spec.settle = 0.0;
  return spec;
}

TEST(TriangleWave, DefaultWaveShape) {
  const SampledTrajectory w = triangleWave(withoutSettle(), kFs);
  ASSERT_EQ(w.size(), 8651u);
  ASSERT_EQ(w.velocity.size(), 8651u);
  ASSERT_EQ(w.acceleration.size(), 8651u);
  EXPECT_DOUBLE_EQ(w.sampleTime, 5e-5);
  EXPECT_EQ(w.firstMoveEnd, 1090u);
  EXPECT_EQ(w.lastMoveEnd, 8650u);
  EXPECT_EQ(w.position[0], 0.0);
  EXPECT_EQ(w.velocity[0], 0.0);
  EXPECT_EQ(w.acceleration[0], 0.0);
  const std::size_t ends[] = {1090, 2980, 4870, 6760, 8650};
  EXPECT_EQ(w.moveEnds, std::vector<std::size_t>(std::begin(ends), std::end(ends)));
  // Back to back: each move starts where the one before it ends.
  EXPECT_EQ(w.moveStarts, (std::vector<std::size_t>{0, 1090, 2980, 4870, 6760}));
  for (std::size_t i = 0; i < 5; ++i) {
    const double target = i % 2 == 0 ? kAmp : -kAmp;
    EXPECT_NEAR(w.position[ends[i]], target, 1e-12 * kAmp) << "move " << i;
    EXPECT_NEAR(w.velocity[ends[i]], 0.0, 1e-18) << "move " << i;
  }
  // Middle of the first 2A move (1090 + 945 samples): halfway, at 0, going down at −vmax.
  EXPECT_NEAR(w.position[2035], 0.0, 1e-12 * kAmp);
  EXPECT_NEAR(w.velocity[2035], -kV, 1e-12 * kV);
  // Extremes of the wave: ±A, never beyond.
  const auto [lo, hi] = std::minmax_element(w.position.begin(), w.position.end());
  EXPECT_NEAR(*hi, kAmp, 1e-12 * kAmp);
  EXPECT_NEAR(*lo, -kAmp, 1e-12 * kAmp);
  const auto [vlo, vhi] = std::minmax_element(w.velocity.begin(), w.velocity.end());
  EXPECT_LE(*vhi, kV * (1 + 1e-9));
  EXPECT_GE(*vlo, -kV * (1 + 1e-9));
  // The first move rises monotonically.
  for (std::size_t k = 1; k <= 1090; ++k) EXPECT_GE(w.position[k], w.position[k - 1]) << k;
}

TEST(TriangleWave, VelocityAndAccelerationMatchFiniteDifferences) {
  // Central differences: |(x(t+h) − x(t−h))/2h − v(t)| ≤ h² max|x'''|/6 = jmax h²/6 and likewise
  // |(v(t+h) − v(t−h))/2h − a(t)| ≤ dmax h²/6, h = 5e-5 s (≈1.04e-10 m/s and 2.08e-7 m/s²).
  const SampledTrajectory w = triangleWave(withoutSettle(), kFs);
  const double h = 1.0 / kFs;
  const double vTol = kJ * h * h / 6 * (1 + 1e-6) + 1e-16;
  const double aTol = kD * h * h / 6 * (1 + 1e-6) + 1e-12;
  for (std::size_t k = 1; k + 1 < w.size(); ++k) {
    EXPECT_NEAR((w.position[k + 1] - w.position[k - 1]) / (2 * h), w.velocity[k], vTol) << k;
    EXPECT_NEAR((w.velocity[k + 1] - w.velocity[k - 1]) / (2 * h), w.acceleration[k], aTol) << k;
  }
}

TEST(TriangleWave, SampleCountWhenMovesEndBetweenSamples) {
  // f_s = 7 kHz: T_A·f_s = 0.0545·7000 = 381.5, so the first sample at or after the end of the
  // first move is 382; T·f_s = 0.4325·7000 = 3027.5, so ceil gives 3028 and 3029 samples.
  // Sample 382 lies τ = 382/7000 − 0.0545 = 71.43 µs (< t1) into the first 2A move, which starts
  // at rest at +A with snap −d: x = A − dτ⁴/24, v = −dτ³/6. Sample 381 is τ' = 0.0545 − 381/7000
  // = 71.43 µs before the end of the first move (snap −d there too): x = A − dτ'⁴/24, v = dτ'³/6.
  const SampledTrajectory w = triangleWave(withoutSettle(), 7000.0);
  EXPECT_EQ(w.size(), 3029u);
  EXPECT_EQ(w.firstMoveEnd, 382u);
  ASSERT_EQ(w.moveStarts.size(), 5u);
  EXPECT_EQ(w.moveStarts[1], 382u);  // the first 2A move starts between samples 381 and 382
  EXPECT_EQ(w.moveEnds.back(), 3028u);
  const double tau = 382.0 / 7000.0 - 0.0545;
  EXPECT_NEAR(w.position[382], kAmp - kD * std::pow(tau, 4) / 24, 1e-12 * kAmp);
  EXPECT_NEAR(w.velocity[382], -kD * std::pow(tau, 3) / 6, 1e-12 * kV);
  const double tauBefore = 0.0545 - 381.0 / 7000.0;
  EXPECT_NEAR(w.position[381], kAmp - kD * std::pow(tauBefore, 4) / 24, 1e-12 * kAmp);
  EXPECT_NEAR(w.velocity[381], kD * std::pow(tauBefore, 3) / 6, 1e-12 * kV);
  // The wave ends 0.5 sample periods after the last move: at rest at +A.
  EXPECT_EQ(w.position.back(), kAmp);
  EXPECT_EQ(w.velocity.back(), 0.0);
}

TEST(TriangleWave, SettleAndMoveCount) {
  TrajectorySpec spec = withoutSettle();
  // 10 ms settle adds 200 samples at rest at +A (4 moves: even, back at +A): 8851 samples, and the
  // last move still ends at sample 8650.
  spec.settle = 0.01;
  const SampledTrajectory settled = triangleWave(spec, kFs);
  ASSERT_EQ(settled.size(), 8851u);
  EXPECT_EQ(settled.lastMoveEnd, 8650u);
  spec.settle = 0.0;
  for (std::size_t k = 8651; k < 8851; ++k) {
    EXPECT_EQ(settled.position[k], kAmp) << k;
    EXPECT_EQ(settled.velocity[k], 0.0) << k;
    EXPECT_EQ(settled.acceleration[k], 0.0) << k;
  }
  // No 2A moves: just 0 → A, 1090 periods, 1091 samples.
  spec.moves = 0;
  const SampledTrajectory single = triangleWave(spec, kFs);
  EXPECT_EQ(single.size(), 1091u);
  EXPECT_EQ(single.firstMoveEnd, 1090u);
  EXPECT_EQ(single.lastMoveEnd, 1090u);
  EXPECT_EQ(single.moveStarts, std::vector<std::size_t>{0});
  EXPECT_EQ(single.moveEnds, std::vector<std::size_t>{1090});
  EXPECT_EQ(single.position.back(), kAmp);
  // One 2A move ends at −A: (0.0545 + 0.0945)·20000 = 2980 periods, 2981 samples.
  spec.moves = 1;
  const SampledTrajectory one = triangleWave(spec, kFs);
  EXPECT_EQ(one.size(), 2981u);
  EXPECT_EQ(one.position.back(), -kAmp);
}

TEST(TriangleWave, RejectsBadInput) {
  TrajectorySpec spec;
  spec.amplitude = 0.0;
  expectInputError([&] { triangleWave(spec, kFs); }, "trajectory.amplitude_nm");
  spec = TrajectorySpec{};
  spec.amplitude = std::nan("");
  expectInputError([&] { triangleWave(spec, kFs); }, "trajectory.amplitude_nm");
  spec = TrajectorySpec{};
  spec.moves = -1;
  expectInputError([&] { triangleWave(spec, kFs); }, "trajectory.moves");
  spec = TrajectorySpec{};
  spec.maxJerk = -1.0;
  expectInputError([&] { triangleWave(spec, kFs); }, "trajectory.max_jerk");
  spec = TrajectorySpec{};
  spec.maxSnap = 0.0;
  expectInputError([&] { triangleWave(spec, kFs); }, "trajectory.max_snap");
  spec = TrajectorySpec{};
  expectInputError([&] { triangleWave(spec, 0.0); }, "sampling");
  expectInputError([&] { triangleWave(spec, std::nan("")); }, "sampling");
  spec.settle = -1.0;
  expectInputError([&] { triangleWave(spec, kFs); }, "trajectory.settle_s");
  spec.settle = 0.05;
  // 1 m amplitude at 1 µm/s would take hours: far too many samples at 20 kHz.
  spec.amplitude = 1.0;
  spec.maxVelocity = 1e-6;
  expectInputError([&] { triangleWave(spec, kFs); }, "samples");
}

}  // namespace
}  // namespace resetlab
