// SPDX-License-Identifier: GPL-3.0-or-later
#include "resetlab/simulation/measurement_noise.hpp"

#include <cmath>

#include "resetlab/base/errors.hpp"
#include "resetlab/base/format.hpp"

namespace resetlab {

namespace {

constexpr std::uint64_t rotl(std::uint64_t x, int k) { return (x << k) | (x >> (64 - k)); }

}  // namespace

std::uint64_t splitmix64(std::uint64_t& state) {
  std::uint64_t z = (state += 0x9E3779B97F4A7C15ULL);
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
  return z ^ (z >> 31);
}

Xoshiro256StarStar::Xoshiro256StarStar(std::uint64_t seed) {
  std::uint64_t sm = seed;
  for (std::uint64_t& word : s_) word = splitmix64(sm);
  // Four successive SplitMix64 outputs are never all zero (it is a bijection of a counter).
}

Xoshiro256StarStar::Xoshiro256StarStar(const std::array<std::uint64_t, 4>& state) : s_(state) {
  if (s_[0] == 0 && s_[1] == 0 && s_[2] == 0 && s_[3] == 0) throw InputError("xoshiro256** state must not be all zero");
}

std::uint64_t Xoshiro256StarStar::next() {
  const std::uint64_t result = rotl(s_[1] * 5, 7) * 9;
  const std::uint64_t t = s_[1] << 17;
  s_[2] ^= s_[0];
  s_[3] ^= s_[1];
  s_[1] ^= s_[2];
  s_[0] ^= s_[3];
  s_[2] ^= t;
  s_[3] = rotl(s_[3], 45);
  return result;
}

double Xoshiro256StarStar::nextDouble() { return static_cast<double>(next() >> 11) * 0x1.0p-53; }

std::vector<double> uniformWhiteNoise(std::size_t count, double amplitude, std::uint64_t seed) {
  if (!std::isfinite(amplitude) || amplitude < 0.0) {
    throw InputError("scenario.noise.amplitude_nm must be a finite number >= 0, got " + formatNumber(amplitude * 1e9));
  }
  Xoshiro256StarStar rng(seed);
  std::vector<double> out(count);
  for (double& v : out) v = amplitude * (2.0 * rng.nextDouble() - 1.0);
  return out;
}

}  // namespace resetlab
