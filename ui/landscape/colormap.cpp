// SPDX-License-Identifier: GPL-3.0-or-later
#include "colormap.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>

namespace resetlab::ui {

namespace {

// Viridis sampled at t = k/18, k = 0…18, in 8-bit sRGB.
constexpr std::array<std::array<unsigned char, 3>, 19> kViridis{{
    {68, 1, 84},    {72, 22, 104},  {72, 40, 120},  {68, 57, 131},  {62, 74, 137},
    {55, 90, 140},  {49, 104, 142}, {43, 117, 142}, {38, 130, 142}, {33, 145, 140},
    {31, 158, 137}, {37, 171, 130}, {53, 183, 121}, {78, 195, 107}, {108, 205, 90},
    {142, 214, 69}, {181, 222, 43}, {218, 227, 25}, {253, 231, 37},
}};

}  // namespace

Rgb viridis(double t) {
  if (!(t > 0.0)) {
    t = 0.0;  // also catches NaN
  }
  t = std::min(t, 1.0);
  const double position = t * static_cast<double>(kViridis.size() - 1);
  const auto lower = std::min(static_cast<std::size_t>(std::floor(position)), kViridis.size() - 2);
  const double fraction = position - static_cast<double>(lower);
  Rgb out{};
  for (std::size_t c = 0; c < 3; ++c) {
    const double a = kViridis[lower][c];
    const double b = kViridis[lower + 1][c];
    out[c] = static_cast<float>((a + fraction * (b - a)) / 255.0);
  }
  return out;
}

}  // namespace resetlab::ui
