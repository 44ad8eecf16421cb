// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file controller.hpp
/// Every controller is the Lur'e chain of DESIGN §3.11 and §3.13,
///   e → C_pre → v → [R ∥ C_par] → C_pos → u,   v = C_pre e,  u = C_pos (R(v) + C_par v),
/// with R a reset element (reset_element.hpp) that resets when the output of the shaping filter
/// C_s, driven by v, crosses zero (v itself when there is no C_s); R integrates v, not C_s v.
/// Without R the chain is linear, u = C_pos C_pre e. The paper's controllers are presets of it:
/// the series PID (eq. pid1; no R, C_pos = the PID) and the Reset PID (eq. rpid1; C_pre = 1,
/// R = Σ_r, C_par = 0, C_pos = Σ_nr). The structures of the field are in structures.hpp, and
/// every structure a design file names is registered in structure_registry.hpp.
/// All corner frequencies are rad/s.
#include <optional>
#include <string>
#include <vector>

#include "resetlab/reset/higs.hpp"
#include "resetlab/reset/reset_element.hpp"
#include "resetlab/reset/reset_law.hpp"
#include "resetlab/lti/transfer_function.hpp"

namespace resetlab {

/// Series PID, eq. pid1: Kp (1 + ω_i/s)(s/ω_d + 1)/(s/ω_t + 1) · 1/(s/ω_l + 1).
struct PidParameters {
  double kp = 1.0;
  double integratorCorner = 0.0;  ///< ω_i
  double derivativeCorner = 0.0;  ///< ω_d
  double tamingCorner = 0.0;      ///< ω_t
  double lowPassCorner = 0.0;     ///< ω_l

  bool operator==(const PidParameters&) const = default;
};

/// Where the Reset PID's reset element Σ_r sits relative to its linear part Σ_nr.
enum class ResetPlacement {
  BeforeLinearPart,  ///< Σ_r then Σ_nr, eq. rpid1: C_pre = 1, R = Σ_r, C_par = 0, C_pos = Σ_nr
  AfterLinearPart,   ///< Σ_nr then Σ_r: C_pre = Σ_nr/Kp, R = Σ_r, C_par = 0, C_pos = Kp. The same
                     ///< DF; other harmonics and another reset instant (the zero crossings of Σ_nr e)
};

/// Reset PID, eq. rpid1: Σ_r = 1/(s/(αω_d) + 1) reset with γ, followed (or preceded, see
/// `placement`) by Σ_nr = Kp (1 + ω_i/s)(1 + s/ω_d)/(s/ω_l + 1).
struct ResetPidParameters {
  double kp = 1.0;
  double integratorCorner = 0.0;  ///< ω_i
  double derivativeCorner = 0.0;  ///< ω_d
  double lowPassCorner = 0.0;     ///< ω_l
  double alpha = 0.7;             ///< α, corner correction of the reset element
  double gamma = 0.0;             ///< γ, reset factor, in (−1, 1]
  ResetPlacement placement = ResetPlacement::BeforeLinearPart;

  bool operator==(const ResetPidParameters&) const = default;
};

/// A controller as the simulation and the frequency analysis see it: the chain of the file
/// comment. The blocks are SISO and proper (validate).
struct Controller {
  std::optional<ResetElement> resetElement;  ///< R; empty for a linear controller
  /// R as a HIGS (higs.hpp, DESIGN §3.19) instead of a reset element: at most one of the two is
  /// set. It has no trigger, so no shaping filter.
  std::optional<Higs> higs;
  TransferFunction linearPart;               ///< C_pos (Σ_nr of the Reset PID; the whole PID)
  TransferFunction pre;                      ///< C_pre (1 unless set)
  TransferFunction parallel{{0.0}, {1.0}};   ///< C_par (0 unless set; must be 0 without R)
  std::optional<TransferFunction> shapingFilter;  ///< C_s; empty: R resets on v itself
  ResetLaw resetLaw{};  ///< when R's trigger fires (reset_law.hpp); the zero crossing unless set

  bool operator==(const Controller&) const = default;
  /// True for the paper's series form: C_pre = 1, C_par = 0 and no shaping filter (R, if any,
  /// directly on e and followed by C_pos alone).
  bool isSeries() const;
};

/// True when the chain has an element R at all: a reset element or a HIGS. What every reader that
/// asks "is this controller nonlinear" (harmonics, resets or mode switches per period, the DF
/// label) reads; the readers of R's matrices ask for `resetElement` itself.
bool hasElement(const Controller& c);
/// What the texts that count R's events per period call them, as a plural noun that is also the
/// verb ("2 resets per period", "it resets twice per period"): "resets" for a reset element,
/// "switches to gain mode" for a HIGS (the event its sampled law counts); `brief`, for a plot's
/// label: "resets" or "switches". Precondition: hasElement(c).
const char* elementEvents(const Controller& c, bool brief = false);
/// H_n of R at ω (rad/s): the reset element's SIDF (its shaping-filter form when C_s is set) or
/// the HIGS's (higsSidf). Precondition: hasElement(c).
Complex elementHarmonic(const Controller& c, double omega, int order);
/// R without its nonlinearity: the reset element with A_ρ = I, or the HIGS in integrator mode
/// (ω_h/s). Precondition: hasElement(c).
ResetElement elementBaseLinear(const Controller& c);
/// The chain with R replaced by elementBaseLinear (a reset element that never resets): the
/// "A_ρ = I twin" the figures draw next to the DF. A linear controller is returned as it is.
Controller baseLinearTwin(const Controller& c);

/// Checks the chain: blocks proper with finite coefficients, R consistent, C_par = 0 and no
/// shaping filter without R. Throws InputError naming the block.
void validate(const Controller& c);

/// The linear factors of a paper controller apart from Kp, each of first order: the PID's
/// (1 + ω_i/s), (s/ω_d + 1)/(s/ω_t + 1), 1/(s/ω_l + 1); the Reset PID's Σ_nr/Kp = (1 + ω_i/s),
/// (1 + s/ω_d), 1/(s/ω_l + 1). makePid and makeResetPid multiply them.
std::vector<TransferFunction> linearFactors(const PidParameters& p);
std::vector<TransferFunction> linearFactors(const ResetPidParameters& p);

/// The Reset PID's reset element Σ_r = 1/(s/(αω_d) + 1), reset with γ.
ResetElement resetElementOf(const ResetPidParameters& p);

Controller makePid(const PidParameters& p);
/// The Reset PID in the chain of its `placement`.
Controller makeResetPid(const ResetPidParameters& p);
/// The same with the shaping filter C_s in its trigger (none if empty).
Controller makeResetPid(const ResetPidParameters& p, const std::optional<TransferFunction>& shaping);

/// The phase of a paper controller's DF at ω (rad/s), Kp > 0 aside, continuous in ω: the sum of
/// its first-order factors' phases (each in (−90°, 90°)) and, for the Reset PID, the phase of the
/// DF of Σ_r (in (−90°, 0°]; with the shaping filter `shaping` in its trigger when given). Radians.
double controllerPhase(const PidParameters& p, double omega);
double controllerPhase(const ResetPidParameters& p, double omega);
double controllerPhase(const ResetPidParameters& p, double omega, const std::optional<TransferFunction>& shaping);

/// Controller response at ω (rad/s), with H_n the SIDF of R (reset_element.hpp; its shaping-filter
/// form with φ = −∠C_s(jω) when C_s is set; higsSidf for a HIGS):
///   order 1:      C_pos(jω) (H₁(ω) + C_par(jω)) C_pre(jω)  (the DF);
///   odd n ≥ 3:    C_pos(jnω) H_n(ω) |C_pre(jω)| e^{jn∠C_pre(jω)}  (R's input is the sinusoid
///                 C_pre e, so its nth harmonic turns by n times C_pre's phase);
///   even n:       0.
/// For a linear controller, order 1 is C_pos(jω)C_pre(jω) and higher orders are 0.
/// Throws InputError for an order < 1.
Complex controllerResponse(const Controller& c, double omega, int order = 1);
/// The base linear controller (A_ρ = I): C_pos (R_bl + C_par) C_pre, with R_bl = C_R(sI − A_R)⁻¹B_R
/// + D_R (ω_h/s for a HIGS). The paper's series form with one state in R is the product R_bl·C_pos as it stands; any
/// other chain has its common poles and zeros cancelled (minreal), e.g. the s/s of a PCI's two
/// integrators.
TransferFunction baseLinearTransferFunction(const Controller& c);

}  // namespace resetlab
