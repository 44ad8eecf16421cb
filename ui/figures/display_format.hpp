// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file display_format.hpp
/// Numbers as the window and the report show them: core's formatter (resetlab/format.hpp) with a
/// typographic minus sign (−), no "−0", "n/a" for a value that does not exist, and powers of ten
/// as superscripts.
#include <QString>

#include "resetlab/lti/transfer_function.hpp"

namespace resetlab::ui {

/// `value` with `decimals` digits after the point: "−3.21".
QString displayFixed(double value, int decimals);
/// A length in metres as nanometres, as core's formatNanometres: "21.00", "−3.50".
QString displayNanometres(double metres, int decimals = 2);
/// `value` with `significant` significant digits: 9.24·10⁵, 0.0123, 150.
QString displayScientific(double value, int significant = 3);
/// `value` with at most `significant` significant digits and no trailing zeros, as core's
/// formatNumber: 0.02, 1, 2.5·10⁶.
QString displayCompact(double value, int significant = 4);
/// A polynomial in s, highest power first as stored: "1.2·10⁻³ s² + 0.5 s + 1" (zero terms left
/// out; "0" if all are zero).
QString displayPolynomial(const Polynomial& p, int significant = 4);
/// num(s)/den(s) as stored: "(0.01 s + 1)/(0.001 s + 1)"; the numerator alone over a
/// denominator of 1, parentheses only around sums.
QString displayTransferFunction(const TransferFunction& g, int significant = 4);

}  // namespace resetlab::ui
