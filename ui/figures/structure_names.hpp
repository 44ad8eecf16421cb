// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file structure_names.hpp
/// The names of the controller structures as the window and the report show them.
#include <QString>

#include "resetlab/reset/controller.hpp"

namespace resetlab::ui {

/// "PID", "Reset PID", "PID + CgLp", "PID + Clegg integrator", "PID + PCI", "General reset chain".
QString structureName(ControllerKind kind);
/// One sentence on what the structure is, with the paper's or the field's equation.
QString structureSummary(ControllerKind kind);

}  // namespace resetlab::ui
