// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file run_gui.hpp
/// Starts the design window: `resetlab [DESIGN.json]`.
#include <string>

namespace resetlab::ui {

/// Creates the QApplication, offers to restore an autosave left by a run that did not exit
/// cleanly, opens `designPath` (empty: the built-in paper design resetlab::paperDesign()) and runs
/// the event loop. A design file that cannot be read is reported in a message box and the window
/// starts with the paper design. Returns the application's exit code.
int runGui(int& argc, char** argv, const std::string& designPath);

}  // namespace resetlab::ui
