// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file circle_criterion.hpp
/// The circle criterion for a HIGS (DESIGN §3.19). The HIGS's output u lies in the sector
/// [0, k_h] of its input v. Seen from the HIGS, the rest of the loop of controller.hpp (r = 0) is
/// the linear map from u to −v,
///   G = L/(1 + L C_par),  L = C_pre P C_pos.
/// If the loop with the HIGS's output set to zero is stable (the characteristic polynomial
/// d_L d_par + n_L n_par Hurwitz, every block's mode counted) and Re(1 + k_h G(jω)) > 0 for all
/// ω ≥ 0 (and as ω → ∞), the loop is globally asymptotically stable. It is sufficient only: a
/// loop it does not certify may still be stable (the simulation is then the evidence).
/// Frequencies in rad/s inside, Hz in the report's fields that say so.
#include <limits>
#include <span>
#include <string>

#include "resetlab/base/units.hpp"
#include "resetlab/lti/transfer_function.hpp"

namespace resetlab {

struct Controller;     // controller.hpp
struct NyquistReport;  // frf_stability.hpp

enum class CircleVerdict { Certified, NotCertified, NotChecked };

const char* toString(CircleVerdict v);  ///< "certified" | "not certified" | "not checked"

struct CircleCriterionReport {
  CircleVerdict verdict = CircleVerdict::NotChecked;
  double sectorGain = 0.0;  ///< k_h
  /// min over ω of Re(1 + k_h G(jω)): > 0 certifies (with the zero-output loop stable). NaN if
  /// not evaluated.
  double margin = std::numeric_limits<double>::quiet_NaN();
  /// Where that minimum is, Hz (+∞ when it is the limit ω → ∞; NaN if not evaluated).
  double worstHz = std::numeric_limits<double>::quiet_NaN();
  /// The largest k_h the criterion certifies, k* = 1/max(0, −min Re G) (+∞ when Re G ≥ 0 on the
  /// grid); NaN if not evaluated.
  double largestSectorGain = std::numeric_limits<double>::quiet_NaN();
  std::string reason;  ///< one sentence: why certified / not / not checked (says "sufficient only")
};

/// G of the file comment for a controller whose R is a HIGS, on a parametric plant, without
/// cancellation (its denominator is the zero-output loop's characteristic polynomial).
TransferFunction higsLoopSeenFromElement(const Controller& controller, const TransferFunction& plant);

/// The criterion from the state space: the zero-output loop's poles, then Re(1 + k_h G(jω)) on a
/// log grid spanning the poles and zeros of G (refined at its minimum) and at ω → ∞. Throws
/// InputError if the controller's R is not a HIGS.
CircleCriterionReport circleCriterion(const Controller& controller, const TransferFunction& plant);

/// The criterion from frequency-response data: G(jω) at `omega` (rad/s, increasing) and the
/// Nyquist verdict of the zero-output loop (frf_stability.hpp; for C_par = 0 the zero-output loop
/// is open and stable iff L is). The minimum is taken over the data points only. Throws
/// InputError for arrays of different lengths or k_h not finite and > 0.
CircleCriterionReport circleCriterionFromFrf(std::span<const double> omega, std::span<const Complex> seenFromElement,
                                             double sectorGain, const NyquistReport& zeroOutputLoop);

}  // namespace resetlab
