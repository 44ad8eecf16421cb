// SPDX-License-Identifier: GPL-3.0-or-later
/// @file trajectory.cpp
/// Fourth-order point-to-point profiles (Lambrechts, Boerlage, Steinbuch 2005) and the paper's
/// triangular reference (DESIGN §3.9).
#include "resetlab/simulation/trajectory.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <limits>
#include <string>

#include "resetlab/base/errors.hpp"
#include "resetlab/base/format.hpp"

namespace resetlab {
namespace {

constexpr std::size_t kMaxSamples = 50'000'000;

void requirePositive(double value, const char* key) {
  if (!std::isfinite(value)) {
    throw InputError(std::string(key) + " must be finite and > 0, got " + formatNumber(value));
  }
  if (value <= 0.0) {
    throw InputError(std::string(key) + " must be > 0, got " + formatNumber(value));
  }
}

void validate(const MotionBounds& b) {
  requirePositive(b.velocity, "trajectory.max_velocity");
  requirePositive(b.acceleration, "trajectory.max_acceleration");
  requirePositive(b.jerk, "trajectory.max_jerk");
  requirePositive(b.snap, "trajectory.max_snap");
}

// Root w ∈ [0, wHi] of g(w) = (1 + w)(2 + w)² − R, with g(0) ≤ 0 ≤ g(wHi). This is the t2 equation
// 2d t1(t1 + t2)(2t1 + t2)² = x in the dimensionless w = t2/t1, R = x/(2d t1⁴). g is increasing and
// convex on w ≥ 0, so Newton's method started at the upper end decreases monotonically onto the
// root; a bisection guard keeps every iterate inside the bracket even under rounding.
double solveJerkPhase(double R, double wHi) {
  const auto g = [R](double w) { return (1.0 + w) * (2.0 + w) * (2.0 + w) - R; };
  const auto dg = [](double w) { return (2.0 + w) * (2.0 + w) + 2.0 * (1.0 + w) * (2.0 + w); };
  double lo = 0.0;
  double hi = wHi;
  double w = wHi;
  for (int iteration = 0; iteration < 200; ++iteration) {
    const double gw = g(w);
    if (gw == 0.0) return w;
    (gw > 0.0 ? hi : lo) = w;
    double next = w - gw / dg(w);
    if (!(next > lo && next < hi)) next = 0.5 * (lo + hi);
    if (std::abs(next - w) <= 4.0 * std::numeric_limits<double>::epsilon() * std::max(w, 1.0) ||
        hi - lo <= 4.0 * std::numeric_limits<double>::epsilon() * std::max(hi, 1.0)) {
      return next;
    }
    w = next;
  }
  return w;
}

// A cap that is zero in exact arithmetic (t1 already at the v or a bound) comes out as ±1e-19 s of
// rounding noise; such a cap is 0. Shortening a phase only lowers the peaks, and the later phases
// cover the distance, so every bound still holds.
double noiseToZero(double cap, double t1) { return cap > 1e-12 * t1 ? cap : 0.0; }

// Durations of the 15 segments (index into {t1, t2, t3, t4}) and the sign of their snap, for a
// positive move. See FourthOrderProfile.
constexpr std::array<int, 15> kSegmentPhase = {0, 1, 0, 2, 0, 1, 0, 3, 0, 1, 0, 2, 0, 1, 0};
constexpr std::array<int, 15> kSegmentSnap = {+1, 0, -1, 0, -1, 0, +1, 0, -1, 0, +1, 0, +1, 0, -1};

// State after `tau` seconds of constant snap `s` from (x, v, a, j).
Kinematics advance(const Kinematics& k, double s, double tau) {
  Kinematics out;
  out.snap = s;
  out.jerk = k.jerk + s * tau;
  out.acceleration = k.acceleration + tau * (k.jerk + tau * s / 2.0);
  out.velocity = k.velocity + tau * (k.acceleration + tau * (k.jerk / 2.0 + tau * s / 6.0));
  out.position = k.position +
                 tau * (k.velocity + tau * (k.acceleration / 2.0 + tau * (k.jerk / 6.0 + tau * s / 24.0)));
  return out;
}

}  // namespace

Kinematics FourthOrderProfile::at(double t) const {
  const double sign = distance < 0.0 ? -1.0 : 1.0;
  if (t < 0.0) return {};
  if (t >= duration()) return Kinematics{distance, 0.0, 0.0, 0.0, 0.0};

  const std::array<double, 4> phase = {t1, t2, t3, t4};
  Kinematics k;  // magnitude profile, at rest at 0
  double start = 0.0;
  for (std::size_t i = 0; i < kSegmentPhase.size(); ++i) {
    const double length = phase[static_cast<std::size_t>(kSegmentPhase[i])];
    const double s = kSegmentSnap[i] * snap;
    // The last segment takes whatever is left, so rounding in the sum of the durations cannot
    // leave a t < duration() without a segment.
    if (t < start + length || i + 1 == kSegmentPhase.size()) {
      k = advance(k, s, t - start);
      break;
    }
    k = advance(k, s, length);
    start += length;
    // Exact zeros of the profile: no jerk once a jerk pulse is over (constant acceleration, cruise,
    // constant deceleration) and no acceleration in the cruise. Setting them keeps rounding residues
    // (~1e-16 relative) from being integrated over long t3 or t4 phases.
    if (i == 2 || i == 6 || i == 10) k.jerk = 0.0;
    if (i == 6) k.acceleration = 0.0;
  }
  return Kinematics{sign * k.position, sign * k.velocity, sign * k.acceleration, sign * k.jerk,
                    sign * k.snap};
}

FourthOrderProfile planMove(double distance, const MotionBounds& bounds) {
  validate(bounds);
  if (!std::isfinite(distance)) {
    throw InputError("move distance must be finite, got " + formatNumber(distance));
  }
  FourthOrderProfile p;
  p.distance = distance;
  p.snap = bounds.snap;
  const double x = std::abs(distance);
  if (x == 0.0) return p;

  const double d = bounds.snap;
  const double vMax = bounds.velocity;
  const double aMax = bounds.acceleration;
  const double jMax = bounds.jerk;

  // t1: 8d t1⁴ = x with t2 = t3 = t4 = 0, capped by v = 2d t1³, a = d t1², j = d t1.
  const double t1x = std::sqrt(std::sqrt(x / (8.0 * d)));
  const double t1Cap = std::min({std::cbrt(vMax / (2.0 * d)), std::sqrt(aMax / d), jMax / d});
  if (t1x <= t1Cap) {
    p.t1 = t1x;
    return p;
  }
  const double t1 = t1Cap;
  p.t1 = t1;

  // t2, capped by a = d t1(t1 + t2) ≤ aMax and v = d t1(t1 + t2)(2t1 + t2) ≤ vMax; the latter is
  // t2² + 3t1 t2 + 2t1² − c = 0 with c = vMax/(d t1), solved in the cancellation-free form.
  const double c = vMax / (d * t1);
  const double t2v = 2.0 * (c - 2.0 * t1 * t1) / (3.0 * t1 + std::sqrt(t1 * t1 + 4.0 * c));
  const double t2a = aMax / (d * t1) - t1;
  const double t2Cap = noiseToZero(std::min(t2v, t2a), t1);
  const double R = x / (2.0 * d * t1 * t1 * t1 * t1);  // x/(2d t1⁴) ≥ 4
  const double wCap = t2Cap / t1;
  if ((1.0 + wCap) * (2.0 + wCap) * (2.0 + wCap) >= R) {
    p.t2 = t1 * solveJerkPhase(R, wCap);
    return p;
  }
  const double t2 = t2Cap;
  p.t2 = t2;

  // t3: A t3² + B t3 + C = x/d, capped by v = a(2t1 + t2 + t3) ≤ vMax.
  const double a = d * t1 * (t1 + t2);
  const double t3Cap = noiseToZero(vMax / a - (2.0 * t1 + t2), t1);
  const double A = t1 * t1 + t1 * t2;
  const double B = 6.0 * t1 * t1 * t1 + 9.0 * t1 * t1 * t2 + 3.0 * t1 * t2 * t2;
  const double C = 8.0 * t1 * t1 * t1 * t1 + 16.0 * t1 * t1 * t1 * t2 + 10.0 * t1 * t1 * t2 * t2 +
                   2.0 * t1 * t2 * t2 * t2;
  const double rest = std::max(0.0, x / d - C);
  const double t3x = 2.0 * rest / (B + std::sqrt(B * B + 4.0 * A * rest));
  if (t3x <= t3Cap) {
    p.t3 = t3x;
    return p;
  }
  const double t3 = t3Cap;
  p.t3 = t3;

  // t4: cruise at v for the remaining distance.
  const double v = a * (2.0 * t1 + t2 + t3);
  p.t4 = std::max(0.0, (x - v * (4.0 * t1 + 2.0 * t2 + t3)) / v);
  if (!std::isfinite(p.duration())) {
    throw DesignError("a move of " + formatNumber(distance) + " m cannot be planned within the bounds: its " +
                      "duration overflows");
  }
  return p;
}

MotionBounds boundsOf(const TrajectorySpec& spec) {
  MotionBounds b;
  b.velocity = spec.maxVelocity;
  b.acceleration = spec.maxAcceleration;
  b.jerk = spec.maxJerk;
  b.snap = spec.maxSnap;
  return b;
}

SampledTrajectory triangleWave(const TrajectorySpec& spec, double samplingHz) {
  if (!std::isfinite(spec.amplitude) || spec.amplitude <= 0.0) {
    throw InputError("trajectory.amplitude_nm must be > 0, got " + formatNumber(spec.amplitude * 1e9));
  }
  if (spec.moves < 0) {
    throw InputError("trajectory.moves must be >= 0, got " + std::to_string(spec.moves));
  }
  const MotionBounds bounds = boundsOf(spec);
  validate(bounds);
  requirePositive(samplingHz, "sampling_hz");
  const double settle = spec.settle;
  if (!std::isfinite(settle) || settle < 0.0) {
    throw InputError("trajectory.settle_s must be >= 0, got " + formatNumber(settle));
  }

  const double A = spec.amplitude;
  const FourthOrderProfile first = planMove(A, bounds);
  const FourthOrderProfile down = planMove(-2.0 * A, bounds);  // +A → −A
  const FourthOrderProfile up = planMove(2.0 * A, bounds);     // −A → +A
  const double tFirst = first.duration();
  const double tMove = up.duration();
  const double tMoves = tFirst + spec.moves * tMove;
  const double total = tMoves + settle;

  // ceil(T f_s), where a product within 1e-9 of an integer counts as that integer.
  const auto ceilSamples = [samplingHz](double time) {
    return std::ceil(time * samplingHz - 1e-9);
  };
  const double intervals = std::max(0.0, ceilSamples(total));
  if (!(intervals + 1.0 <= static_cast<double>(kMaxSamples))) {
    throw InputError("the triangle wave would need " + formatNumber(intervals + 1.0) + " samples (" +
                     formatNumber(total) + " s at " + formatNumber(samplingHz) + " Hz); at most " +
                     std::to_string(kMaxSamples) +
                     " are supported: reduce trajectory.amplitude_nm, trajectory.moves or the "
                     "sampling rate");
  }
  const auto n = static_cast<std::size_t>(intervals) + 1;

  SampledTrajectory out;
  out.sampleTime = 1.0 / samplingHz;
  out.position.resize(n);
  out.velocity.resize(n);
  out.acceleration.resize(n);
  const auto sampleAt = [&](double time) {
    return std::min(n - 1, static_cast<std::size_t>(std::max(0.0, ceilSamples(time))));
  };
  out.firstMoveEnd = sampleAt(tFirst);
  out.lastMoveEnd = sampleAt(tMoves);
  for (int i = 0; i <= spec.moves; ++i) {
    out.moveStarts.push_back(i == 0 ? 0 : out.moveEnds.back());
    out.moveEnds.push_back(sampleAt(tFirst + i * tMove));
  }

  const double finalPosition = spec.moves % 2 == 0 ? A : -A;
  for (std::size_t k = 0; k < n; ++k) {
    const double t = static_cast<double>(k) / samplingHz;
    Kinematics q;
    if (t < tFirst) {
      q = first.at(t);
    } else if (t < tMoves) {
      // Move i (1-based) starts at tFirst + (i − 1)·tMove; odd moves go down from +A.
      const double since = t - tFirst;
      const auto i = std::min(static_cast<int>(since / tMove), spec.moves - 1);
      const bool goingDown = i % 2 == 0;
      q = (goingDown ? down : up).at(since - i * tMove);
      q.position += goingDown ? A : -A;
    } else {
      q.position = finalPosition;
    }
    out.position[k] = q.position;
    out.velocity[k] = q.velocity;
    out.acceleration[k] = q.acceleration;
  }
  return out;
}

}  // namespace resetlab
