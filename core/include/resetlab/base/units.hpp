// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file units.hpp
/// Conventions used throughout ResetLab's core:
///  - SI units and angular frequency in rad/s inside the core; Hz only at the edges
///    (design files, command line, window);
///  - polynomial coefficients are stored highest power first (as in MATLAB / python-control);
///  - angles are radians inside the core; degrees only in reported metrics (suffix `Deg`);
///  - magnitudes in dB are 20·log10(|G|).
#include <cmath>
#include <complex>
#include <numbers>

namespace resetlab {

using Complex = std::complex<double>;

constexpr double kPi = std::numbers::pi;

constexpr double hzToRadPerSec(double hz) { return 2.0 * kPi * hz; }
constexpr double radPerSecToHz(double omega) { return omega / (2.0 * kPi); }
constexpr double degToRad(double deg) { return deg * kPi / 180.0; }
constexpr double radToDeg(double rad) { return rad * 180.0 / kPi; }

inline double toDb(double magnitude) { return 20.0 * std::log10(magnitude); }
inline double fromDb(double db) { return std::pow(10.0, db / 20.0); }

}  // namespace resetlab
