// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file transfer_function.hpp
/// SISO continuous-time transfer functions num(s)/den(s), coefficients highest power first.
#include <span>
#include <vector>

#include "resetlab/base/units.hpp"

namespace resetlab {

using Polynomial = std::vector<double>;  ///< highest power first

/// Evaluates a polynomial at a complex point (Horner).
Complex polyval(const Polynomial& p, Complex s);
/// Product of two polynomials.
Polynomial polymul(const Polynomial& a, const Polynomial& b);
/// Sum of two polynomials (aligned on the constant term).
Polynomial polyadd(const Polynomial& a, const Polynomial& b);

struct TransferFunction {
  Polynomial num{1.0};
  Polynomial den{1.0};

  /// G(s) at a complex point.
  Complex operator()(Complex s) const { return polyval(num, s) / polyval(den, s); }
  /// G(jω), ω in rad/s.
  Complex at(double omega) const { return (*this)(Complex(0.0, omega)); }
  /// Degree of the denominator (number of states of a minimal realisation when proper).
  int order() const;
  bool isProper() const;
  bool isStrictlyProper() const;

  bool operator==(const TransferFunction&) const = default;  ///< the same coefficients
};

/// num/den with leading zeros removed; throws InputError for an empty or zero denominator.
TransferFunction tf(Polynomial num, Polynomial den);

/// The series connection first·second.
TransferFunction series(const TransferFunction& first, const TransferFunction& second);
TransferFunction operator*(const TransferFunction& a, const TransferFunction& b);
TransferFunction operator*(double k, const TransferFunction& g);
/// Negative feedback: forward/(1 + forward·back).
TransferFunction feedback(const TransferFunction& forward, const TransferFunction& back = {});

/// G(ω₀s′): the same system on the time scale t′ = ω₀t, the coefficient of s^k times ω₀^k. Its
/// polynomials keep one size where G's corners span decades (ss() realises on it).
TransferFunction onTimeScale(const TransferFunction& g, double w0);

/// The parallel connection a + b.
TransferFunction operator+(const TransferFunction& a, const TransferFunction& b);
/// True for G = 1 exactly (num = den = [c], c ≠ 0) and for G = 0 (num all zero), as stored.
bool isUnity(const TransferFunction& g);
bool isZero(const TransferFunction& g);

/// The roots of a polynomial (eigenvalues of its companion matrix); leading zeros are ignored.
std::vector<Complex> roots(const Polynomial& p);
/// G with its common poles and zeros cancelled, as python-control's minreal: roots at s = 0 are
/// cancelled exactly (common trailing zero coefficients), others when they coincide within
/// `tolerance`·max(1, |root|). Without any cancellation G is returned as it is.
TransferFunction minreal(const TransferFunction& g, double tolerance = 1e-8);

/// G(jω) for every ω (rad/s).
std::vector<Complex> frequencyResponse(const TransferFunction& g, std::span<const double> omega);

// Building blocks of the paper's controllers (all corner frequencies in rad/s).
/// (1 + ω_i/s): integral action stopped at ω_i.
TransferFunction integralAction(double integratorCorner);
/// (s/ω_d + 1)/(s/ω_t + 1): tamed differentiator (lead), ω_t = 0 gives the pure zero s/ω_d + 1.
TransferFunction lead(double derivativeCorner, double tamingCorner);
/// (s/ω_z + 1): a real zero.
TransferFunction zero(double corner);
/// 1/(s/ω_l + 1): first-order low-pass filter.
TransferFunction lowPass(double corner);

}  // namespace resetlab
