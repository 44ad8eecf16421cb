// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file controller_edit.hpp
/// Edits of a design's controllers as a whole: switching a controller's structure (DESIGN §3.13),
/// adding and removing controllers, and the shaping filter the window offers. Plain functions on
/// resetlab::Design, so the undo commands and the tests share them. Frequencies in Hz.
#include <string>
#include <vector>

#include "resetlab/design/design.hpp"
#include "resetlab/structures/structure.hpp"

namespace resetlab::ui {

/// The structures the window lets the user choose (StructureInfo::choosable; a general `reset`
/// chain is read from a file and shown as it is), in order.
std::vector<const Structure*> choosableStructures();
/// True for the kinds of choosableStructures().
bool isChoosable(const std::string& kind);

/// The controller with its structure switched to `kind`, keeping every parameter both have (f_c,
/// PM, ratios, α, γ where the new one accepts it; Structure::convert): γ "auto" becomes the Clegg
/// integrator's 0 (it needs a number); a linear structure has no shaping filter. Throws InputError
/// for a kind the window does not choose, or for a general reset chain (edited in its file).
ControllerSpec withStructure(const ControllerSpec& spec, const std::string& kind);

/// A new controller of `kind` with its structure's defaults (f_c 150 Hz, PM 45°, the paper's
/// ratios; γ solved where it can be, 0 for the Clegg integrator).
ControllerSpec newController(const std::string& kind, const std::string& name, const std::string& label);

/// The design with `spec` appended. Throws InputError naming the problem: a name that is not an
/// identifier (lower-case letters, digits, '_' or '-'), one already in the design, or a kind the
/// window does not add.
Design withController(const Design& design, const ControllerSpec& spec);
/// The design without the controller `name`. Throws InputError if it does not exist, is the last
/// one, or another controller's rule refers to it (the PID whose high-frequency gain a Reset PID's
/// Kp matches).
Design withoutController(const Design& design, const std::string& name);

/// A name not yet used in the design: `stem`, or `stem_2`, `stem_3`, …
std::string unusedName(const Design& design, const std::string& stem);

/// The window's shaping filter: the first-order lead C_s = (s/ω_s + 1)/(s/(10ω_s) + 1) with
/// ω_s = 2π·cornerHz; its phase lead advances the reset instant. Throws InputError for a corner
/// not finite and > 0.
TransferFunction shapingLead(double cornerHz);
/// The corner of a shaping filter as the window shows it: the lowest zero |z|/2π in Hz (the ω_s of
/// shapingLead); NaN for a filter without a zero.
double shapingCornerHz(const TransferFunction& shaping);

}  // namespace resetlab::ui
