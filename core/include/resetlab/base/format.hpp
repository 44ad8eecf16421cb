// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file format.hpp
/// The one number formatter of ResetLab's messages and tables. Plain ASCII ("-1.5", "nan",
/// "inf"); the window and the report add their typography (a true minus sign) on top.
#include <string>

namespace resetlab {

/// `value` with `significant` significant digits, as printf's %.*g (and as a default-formatted
/// ostream at 6): 0.00012, 1.5e+06, 2.137e+05.
std::string formatNumber(double value, int significant = 6);

/// `value` with `decimals` digits after the point, as printf's %.*f: 45.00, -0.3605.
std::string formatFixed(double value, int decimals);

/// `value` with `significant` significant digits and no exponent below 10⁷: whole numbers from
/// 10^significant up (10000 rather than 1e+04), formatNumber otherwise. For frequencies and
/// physical values in messages.
std::string formatPlain(double value, int significant = 4);

/// A length in metres as nanometres with `decimals` digits after the point, no unit: 2.1e-8 →
/// "21.00". The errors of the sampled runs are shown so everywhere.
std::string formatNanometres(double metres, int decimals = 2);

}  // namespace resetlab
