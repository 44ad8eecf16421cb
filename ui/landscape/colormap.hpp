// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file colormap.hpp
/// Perceptually uniform colour map for scalar fields (viridis, van der Walt & Smith 2015, CC0).
#include <array>

namespace resetlab::ui {

/// sRGB triple, each channel in [0, 1].
using Rgb = std::array<float, 3>;

/// Viridis colour at t ∈ [0, 1] (dark purple at 0, yellow at 1), interpolated linearly between
/// 19 equally spaced samples of the published table. t outside [0, 1] is clamped; NaN gives t = 0.
Rgb viridis(double t);

}  // namespace resetlab::ui
