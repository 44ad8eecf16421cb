// SPDX-License-Identifier: GPL-3.0-or-later
#include "figures/structure_names.hpp"

namespace resetlab::ui {

QString structureName(ControllerKind kind) {
  switch (kind) {
    case ControllerKind::Pid: return QStringLiteral("PID");
    case ControllerKind::ResetPid: return QStringLiteral("Reset PID");
    case ControllerKind::Cglp: return QStringLiteral("PID + CgLp");
    case ControllerKind::Clegg: return QStringLiteral("PID + Clegg integrator");
    case ControllerKind::Pci: return QStringLiteral("PID + PCI");
    case ControllerKind::Reset: return QStringLiteral("General reset chain");
  }
  return QStringLiteral("controller");
}

QString structureSummary(ControllerKind kind) {
  switch (kind) {
    case ControllerKind::Pid:
      return QStringLiteral("Series PID (eq. pid1): Kp (1 + ω_i/s)(s/ω_d + 1)/(s/ω_t + 1) · 1/(s/ω_l + 1), no reset.");
    case ControllerKind::ResetPid:
      return QStringLiteral("The paper's Reset PID (eq. rpid1): Σ_r = 1/(s/(αω_d) + 1) reset with γ, before (or after) "
                            "Σ_nr = Kp (1 + ω_i/s)(1 + s/ω_d)/(s/ω_l + 1).");
    case ControllerKind::Cglp:
      return QStringLiteral("The PID with a CgLp added: [1/(s/(αω_r) + 1)]_γ · (s/ω_r + 1)/(s/ω_t + 1), a broadband phase "
                            "lead at almost unit gain; γ is solved for the CgLp's phase at ω_c.");
    case ControllerKind::Clegg:
      return QStringLiteral("The PID whose integrator is a Clegg integrator: Kp (1 + ω_i[1/s]_γ) · lead · LPF; γ = 1 is "
                            "the linear PID.");
    case ControllerKind::Pci:
      return QStringLiteral("The PID whose integrator is a PCI: Kp (1 + ω_i(p[1/s]₀ + (1 − p)/s)) · lead · LPF; p = 0 is "
                            "the linear PID, p = 1 the Clegg integrator.");
    case ControllerKind::Reset:
      return QStringLiteral("A general chain C_pre → [R ∥ C_par] → C_pos with its blocks and A_ρ from the design file.");
  }
  return {};
}

}  // namespace resetlab::ui
