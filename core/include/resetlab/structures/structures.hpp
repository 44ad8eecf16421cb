// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file structures.hpp
/// The reset structures of the field (DESIGN §3.13) as presets of the one chain of controller.hpp,
///   e → C_pre → [R ∥ C_par] → C_pos → u,
/// with R a reset element ([G]_γ below: G reset with γ on its state) and an optional shaping filter
/// C_s on R's trigger (Controller::shapingFilter; none here). Corner frequencies are rad/s; the
/// paper's PID and Reset PID are in controller.hpp.
#include "resetlab/reset/controller.hpp"

namespace resetlab {

/// CgLp, "constant gain, lead phase" (Saikumar, Valério, HosseinNia 2019): a GFORE followed by a
/// linear lead,
///   C_L(s) = [1/(s/(αω_r) + 1)]_γ · (s/ω_r + 1)/(s/ω_t + 1).
/// Above ω_r its DF has an almost constant gain (about α√(1 + Θ∞²) for ω_r ≪ ω ≪ ω_t) and a
/// broadband phase lead that tends to atan(Θ∞) − atan(ω/ω_t), Θ∞ = 4(1 − γ)/(π(1 + γ)); γ = 1 is
/// the linear network 1/(s/(αω_r) + 1) · (s/ω_r + 1)/(s/ω_t + 1).
struct CglpParameters {
  double resetCorner = 1.0;   ///< ω_r: the lead's zero; the GFORE's corner is αω_r
  double alpha = 1.0;         ///< α, corner correction of the GFORE
  double tamingCorner = 0.0;  ///< ω_t; 0: no taming pole, the lead is s/ω_r + 1
  double gamma = 0.0;         ///< γ of the GFORE, in (−1, 1]

  bool operator==(const CglpParameters&) const = default;
};

/// The CgLp's reset element [1/(s/(αω_r) + 1)]_γ. Throws InputError for αω_r not finite and > 0.
ResetElement resetElementOf(const CglpParameters& p);
/// The CgLp's linear lead (s/ω_r + 1)/(s/ω_t + 1).
TransferFunction leadOf(const CglpParameters& p);

/// A CgLp added to a linear controller C(s) (C = 1 by default: the CgLp alone):
/// C_pre = 1, R = [1/(s/(αω_r) + 1)]_γ, C_par = 0, C_pos = (s/ω_r + 1)/(s/ω_t + 1)·C(s).
Controller makeCglp(const CglpParameters& p, const TransferFunction& linear = {});

/// The design file's kind `cglp`: the series PID of eq. pid1 with a CgLp added,
///   C(s) = Kp (1 + ω_i/s) (s/ω_d + 1)/(s/ω_t + 1) · 1/(s/ω_l + 1) · C_L(s),
/// so that the CgLp supplies part of the phase lead at ω_c and the PID's linear lead the rest.
struct CglpPidParameters {
  PidParameters pid;
  CglpParameters cglp;

  bool operator==(const CglpPidParameters&) const = default;
};
Controller makeCglpPid(const CglpPidParameters& p);

/// Clegg integrator (Clegg 1958) k[1/s]_γ: A_R = 0, B_R = 1, C_R = k, D_R = 0; γ = 0 is the
/// classical one. DF: H₁ = (k/jω)(1 + jΘ∞) with Θ∞ = 4(1 − γ)/(π(1 + γ)); odd n ≥ 3:
/// H_n = kΘ∞/(nω). Chain: C_pre = 1, R = k[1/s]_γ, C_par = 0, C_pos = 1.
struct CleggParameters {
  double gain = 1.0;   ///< k
  double gamma = 0.0;  ///< γ, in (−1, 1]
};
Controller makeClegg(const CleggParameters& p);

/// FORE, first-order reset element (Horowitz & Rosenbaum 1975), k[ω_r/(s + ω_r)]_γ: γ = 0 is the
/// full reset of the original, any γ the GFORE of DESIGN §3.1. Chain: C_pre = 1, R = GFORE,
/// C_par = 0, C_pos = k.
struct ForeParameters {
  double gain = 1.0;    ///< k
  double corner = 1.0;  ///< ω_r
  double gamma = 0.0;   ///< γ, in (−1, 1]
};
Controller makeFore(const ForeParameters& p);

/// PCI, partially reset Clegg integrator (Beker, Hollot, Chen, Chait 2001),
///   k(p[1/s]₀ + (1 − p)/s),  0 ≤ p ≤ 1:
/// C_pre = 1, R = pk/s reset to zero, C_par = (1 − p)k/s, C_pos = 1. DF: (k/jω)(1 + j4p/π);
/// p = 0 is the linear integrator k/s, p = 1 the Clegg integrator.
struct PciParameters {
  double gain = 1.0;  ///< k
  double p = 0.5;     ///< weight of the Clegg path
};
Controller makePci(const PciParameters& p);

/// The design file's kind `clegg`: the series PID of eq. pid1 whose integrator is a Clegg
/// integrator,
///   C(s) = Kp (1 + ω_i[1/s]_γ) (s/ω_d + 1)/(s/ω_t + 1) · 1/(s/ω_l + 1):
/// C_pre = 1, R = ω_i[1/s]_γ, C_par = 1, C_pos = Kp (s/ω_d + 1)/(s/ω_t + 1) · 1/(s/ω_l + 1).
struct CleggPidParameters {
  PidParameters pid;
  double gamma = 0.0;  ///< γ of the integrator, in (−1, 1]

  bool operator==(const CleggPidParameters&) const = default;
};
Controller makeCleggPid(const CleggPidParameters& p);

/// The design file's kind `pci`: the series PID of eq. pid1 whose integrator is a PCI,
///   C(s) = Kp (1 + ω_i(p[1/s]₀ + (1 − p)/s)) (s/ω_d + 1)/(s/ω_t + 1) · 1/(s/ω_l + 1):
/// C_pre = 1, R = pω_i/s reset to zero, C_par = 1 + (1 − p)ω_i/s, C_pos as for `clegg`.
struct PciPidParameters {
  PidParameters pid;
  double p = 0.5;  ///< weight of the Clegg path, in [0, 1]

  bool operator==(const PciPidParameters&) const = default;
};
Controller makePciPid(const PciPidParameters& p);

/// SORE, second-order reset element (Hazeleger, Heertjes, Nijmeijer 2016),
///   [ω_n²/(s² + 2ζω_n s + ω_n²)]_γ,  both states reset by γ:
/// x = [x₁; ẋ₁/ω_n] (both of the size of the input), A_R = [0, ω_n; −ω_n, −2ζω_n], B_R = [0; ω_n],
/// C_R = [1, 0], D_R = 0, A_ρ = γI₂. Its DF is the general HOSIDF of DESIGN §3.2/§3.13 (n-state
/// A_ρ). Throws InputError, naming `naturalKey` or `dampingKey`, for ω_n or ζ not finite and > 0.
ResetElement soreElement(double naturalFrequency, double damping, double gamma,
                         const std::string& naturalKey = "omega_n", const std::string& dampingKey = "zeta");

/// The phase of the DF of each kind's factors at ω (rad/s), Kp > 0 aside, continuous in ω: the sum
/// of the phases of its first-order linear factors (each in (−90°, 90°)) and of its reset block
/// (the CgLp's DF; the reset integrator's (1 + ω_i·I_R)), with the shaping filter `shaping` in the
/// reset trigger when given. Radians.
double controllerPhase(const CglpPidParameters& p, double omega, const std::optional<TransferFunction>& shaping = {});
double controllerPhase(const CleggPidParameters& p, double omega, const std::optional<TransferFunction>& shaping = {});
double controllerPhase(const PciPidParameters& p, double omega, const std::optional<TransferFunction>& shaping = {});

}  // namespace resetlab
