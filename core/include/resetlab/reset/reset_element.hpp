// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file reset_element.hpp
/// Reset elements in the general form of the paper (eq. rcs):
///   flow   ẋ_r = A_R x_r + B_R e        while e ≠ 0,
///   jump   x_r⁺ = A_ρ x_r               when e = 0,
///   output u_r = C_R x_r + D_R e,
/// with A_ρ = diag(γ I_{n_r}, I_{n_nr}). γ = 1 is the base linear system, γ = 0 full reset,
/// γ = −1 the extreme reset.
#include <span>
#include <vector>

#include <Eigen/Dense>

#include "resetlab/lti/state_space.hpp"

namespace resetlab {

struct ResetElement {
  Eigen::MatrixXd A_R;   ///< flow matrix (n×n)
  Eigen::MatrixXd B_R;   ///< input matrix (n×1)
  Eigen::MatrixXd C_R;   ///< output matrix (1×n)
  Eigen::MatrixXd D_R;   ///< feed-through (1×1)
  Eigen::MatrixXd aRho;  ///< reset (jump) matrix A_ρ (n×n)

  int order() const { return static_cast<int>(A_R.rows()); }
  /// The base linear system (no reset, γ = 1).
  StateSpace baseLinear() const { return {A_R, B_R, C_R, D_R}; }
  /// Number of states that are reset (A_ρ rows that differ from the identity).
  int resetStateCount() const;

  /// The same dimensions and entries.
  bool operator==(const ResetElement& other) const;
};

/// Generalised first-order reset element (GFORE) 1/(s/ω_r + 1) reset with γ:
/// A_R = −ω_r, B_R = ω_r, C_R = 1, D_R = 0, A_ρ = γ.
ResetElement gfore(double cornerRadPerSec, double gamma);
/// Clegg integrator 1/s reset with γ (γ = 0 is the classical Clegg integrator).
ResetElement cleggIntegrator(double gamma = 0.0);
/// A reset element in general form; throws InputError on inconsistent dimensions.
ResetElement resetElement(Eigen::MatrixXd aR, Eigen::MatrixXd bR, Eigen::MatrixXd cR,
                          Eigen::MatrixXd dR, Eigen::MatrixXd aRho);

/// First-order sinusoidal-input describing function H₁(ω) (Guo, Wang, Xie 2009), with the Γ_D
/// the paper omits:
///   H₁(ω) = C_R (jωI − A_R)⁻¹ (I + jΘ_D(ω)) B_R + D_R,
///   Λ = ω²I + A_R², Δ = I + e^{(π/ω)A_R}, Δ_D = I + A_ρ e^{(π/ω)A_R},
///   Γ_D = Δ_D⁻¹ A_ρ Δ Λ⁻¹,  Θ_D = −(2ω²/π) Δ (Γ_D − Λ⁻¹).
/// ω in rad/s, > 0. One reset state takes the closed-form fast path.
Complex describingFunction(const ResetElement& element, double omega);

/// Higher-order SIDF H_n (Saikumar, Heinen, HosseinNia 2021): n = 1 is the DF; odd n ≥ 3:
/// H_n(ω) = C_R (jnωI − A_R)⁻¹ jΘ_D(ω) B_R; even n: 0. Throws InputError for n < 1.
Complex sidf(const ResetElement& element, double omega, int order);

/// H_n at many frequencies into `out` (same length as `omega`); the batch form used by sweeps.
void sidf(const ResetElement& element, std::span<const double> omega, int order,
          std::span<Complex> out);
std::vector<Complex> sidf(const ResetElement& element, std::span<const double> omega,
                          int order = 1);

/// The shaping-filter phase φ(ω) = −∠C_s(jω) of DESIGN §3.13 (radians, principal value): the
/// resets of R's input sin ωt then fall at ωt = φ + kπ, where C_s of it crosses zero.
double shapingPhase(const TransferFunction& shapingFilter, double omega);

/// HOSIDF of an element that resets on the zero crossings of C_s e instead of e (Karbasizadeh &
/// HosseinNia), DESIGN §3.13, with φ = shapingPhase(C_s, ω), Λ and Δ as for sidf() and
/// Δ_ρ = I + A_ρ e^{(π/ω)A_R}:
///   ζ₀ = (ω cos φ I + A_R sin φ) Λ⁻¹ B_R,
///   Θ_{φ,n} = (−2jω e^{−jnφ}/π) Δ (I − Δ_ρ⁻¹ A_ρ Δ) ζ₀,
///   H₁ = C_R (A_R − jωI)⁻¹ Θ_{φ,1} − C_R (jωI + A_R) Λ⁻¹ B_R + D_R,
///   H_n = C_R (A_R − jnωI)⁻¹ Θ_{φ,n} for odd n ≥ 3, 0 for even n.
/// φ = 0 (C_s = 1) is sidf(). One state takes a closed form. Throws InputError for n < 1, ω not
/// finite and > 0, or φ not finite.
Complex shapedSidf(const ResetElement& element, double omega, int order, double shapingPhase);

/// Closed form of Θ(ω) for one reset state with scalar a = A_R, reset factor γ:
///   Θ(ω) = (2ω²/π)(1 − γ)(1 + e)/((1 + γe)(ω² + a²)),  e = e^{πa/ω}.
double theta1(double a, double gamma, double omega);

}  // namespace resetlab
