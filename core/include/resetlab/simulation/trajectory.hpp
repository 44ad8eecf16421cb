// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file trajectory.hpp
/// Fourth-order (snap-limited) point-to-point motion profiles (Lambrechts, Boerlage, Steinbuch
/// 2005) and the paper's triangular reference built from them (DESIGN §3.9). SI units: m, s,
/// m/s, m/s², m/s³, m/s⁴.
#include <vector>

#include "resetlab/design/design.hpp"

namespace resetlab {

/// The bounds a move must respect, in absolute value. Each must be finite and > 0; the design-file
/// keys are trajectory.max_velocity, max_acceleration, max_jerk and max_snap.
struct MotionBounds {
  double velocity = 10e-6;     ///< m/s
  double acceleration = 1e-3;  ///< m/s²
  double jerk = 0.25;          ///< m/s³
  double snap = 500.0;         ///< m/s⁴
};

/// Position and its derivatives at one instant.
struct Kinematics {
  double position = 0.0;
  double velocity = 0.0;
  double acceleration = 0.0;
  double jerk = 0.0;
  double snap = 0.0;
};

/// A symmetric 15-segment profile of constant snap ±d or 0 with durations t1 (snap), t2 (jerk),
/// t3 (acceleration), t4 (velocity), moving `distance` (signed) from 0. For distance > 0 the
/// segments are, in order (snap, duration):
///   (+d,t1) (0,t2) (−d,t1) (0,t3) (−d,t1) (0,t2) (+d,t1) (0,t4)
///   (−d,t1) (0,t2) (+d,t1) (0,t3) (+d,t1) (0,t2) (−d,t1),
/// with peaks j = d t1, a = j(t1 + t2), v = a(2t1 + t2 + t3) and distance x = v(4t1 + 2t2 + t3 + t4);
/// a negative distance mirrors every quantity. The profile is point-symmetric about its middle:
/// v(t) = v(T − t), a(t) = −a(T − t).
struct FourthOrderProfile {
  double distance = 0.0;
  double snap = 0.0;  ///< d > 0
  double t1 = 0.0, t2 = 0.0, t3 = 0.0, t4 = 0.0;

  double duration() const { return 8 * t1 + 4 * t2 + 2 * t3 + t4; }
  /// Kinematics at time t from the start: the exact piecewise polynomial, integrated segment by
  /// segment (O(15)). Before the start it is at rest at 0 and from t = duration on at rest at
  /// `distance` exactly (velocity, acceleration, jerk and snap 0); snap is right-continuous.
  Kinematics at(double t) const;
};

/// Plans a move of `distance` (m, either sign) within the bounds (DESIGN §3.9), x = |distance|:
///  t1 = min((x/8d)^{1/4}, (v/2d)^{1/3}, √(a/d), j/d);
///  t2 from 2d t1(t1 + t2)(2t1 + t2)² = x, capped by the v and a bounds;
///  t3 from (t1² + t1t2)t3² + (6t1³ + 9t1²t2 + 3t1t2²)t3 + (8t1⁴ + 16t1³t2 + 10t1²t2² + 2t1t2³) = x/d,
///  capped by the v bound; t4 = remaining distance / v.
/// A step that consumes the whole distance leaves the later durations 0. A zero distance gives an
/// empty profile (duration 0). Throws InputError if `distance` is not finite or a bound is not
/// finite and > 0; DesignError if the duration overflows.
FourthOrderProfile planMove(double distance, const MotionBounds& bounds);

/// A reference sampled at f_s: sample k is at t = k/f_s.
struct SampledTrajectory {
  double sampleTime = 0.0;
  std::vector<double> position;
  std::vector<double> velocity;
  std::vector<double> acceleration;
  std::size_t firstMoveEnd = 0;  ///< sample index where the first (0 → +amplitude) move ends
  std::size_t lastMoveEnd = 0;   ///< sample index where the last move ends (the settle follows)
  /// Every move's first and last sample, in order: the first sample at or after its start and its
  /// end. Back to back, each move starts at the sample where the one before it ends;
  /// moveEnds.front() is firstMoveEnd and moveEnds.back() lastMoveEnd.
  std::vector<std::size_t> moveStarts;
  std::vector<std::size_t> moveEnds;

  std::size_t size() const { return position.size(); }
};

/// The paper's triangular wave: from rest at 0 to +A, then `moves` alternating 2A moves between
/// +A and −A (the first one down), back to back, followed by `spec.settle` seconds at rest.
/// Sampled at `samplingHz` (Hz): sample k at t = k/f_s, ceil(T f_s) + 1 samples for a total
/// duration T (a product within 1e-9 of an integer counts as that integer, so the last sample is
/// the end). Throws InputError for amplitude ≤ 0, moves < 0, bad bounds, samplingHz ≤ 0,
/// settle < 0 (or any of them not finite), or a wave too long to sample (more than 50 million
/// samples).
SampledTrajectory triangleWave(const TrajectorySpec& spec, double samplingHz);

/// The motion bounds of a trajectory spec (copied, not validated: planMove validates them).
MotionBounds boundsOf(const TrajectorySpec& spec);

}  // namespace resetlab
