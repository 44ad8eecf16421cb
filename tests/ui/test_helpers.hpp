// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// What the Qt tests' closed forms share: complex numbers and π.
#include <complex>

#include "resetlab/base/units.hpp"

namespace resetlab::ui::testing {

using cd = std::complex<double>;
inline constexpr double kTwoPi = 2.0 * kPi;

}  // namespace resetlab::ui::testing
