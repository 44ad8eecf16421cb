// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file measurement_noise.hpp
/// Seeded uniform white measurement noise (DESIGN §3.10: uniform in [−50, 50] nm, seed 1). The
/// generator is written out here (SplitMix64 seeding xoshiro256**, Blackman & Vigna 2018) rather
/// than taken from <random>'s distributions, whose output differs between standard libraries: the
/// same seed gives the same sequence on every platform and compiler.
#include <array>
#include <cstdint>
#include <vector>

namespace resetlab {

/// SplitMix64 (Steele, Lea, Flood 2014): advances `state` by 0x9E3779B97F4A7C15 and returns the
/// mixed value. Used to expand a 64-bit seed into the xoshiro256** state.
std::uint64_t splitmix64(std::uint64_t& state);

/// xoshiro256** 1.0: a 256-bit-state generator with period 2²⁵⁶ − 1.
class Xoshiro256StarStar {
 public:
  /// The state is four successive SplitMix64 outputs started from `seed` (never all zero).
  explicit Xoshiro256StarStar(std::uint64_t seed);
  /// A raw state; throws InputError if it is all zero (the one state the generator cannot leave).
  explicit Xoshiro256StarStar(const std::array<std::uint64_t, 4>& state);

  /// The next 64-bit output: rotl(s₁·5, 7)·9, then the state advances.
  std::uint64_t next();
  /// A double uniform in [0, 1): the top 53 bits of next() times 2⁻⁵³.
  double nextDouble();

  const std::array<std::uint64_t, 4>& state() const { return s_; }

 private:
  std::array<std::uint64_t, 4> s_;
};

/// `count` samples of white noise uniform in [−amplitude, amplitude) (m): n_k = a(2u_k − 1) with
/// u_k = Xoshiro256StarStar(seed).nextDouble(). Throws InputError if the amplitude is not finite
/// and ≥ 0.
std::vector<double> uniformWhiteNoise(std::size_t count, double amplitude, std::uint64_t seed);

}  // namespace resetlab
