// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file commands.hpp
/// The `resetlab` subcommands. Each add*Command registers its options on the parser and sets the
/// action to run when it is chosen; actions throw resetlab::InputError (exit 2) or
/// resetlab::DesignError (exit 3) and return the exit code otherwise.
#include <functional>
#include <optional>
#include <string>

#include <CLI/CLI.hpp>

#include "resetlab/design.hpp"

namespace resetlab::app {

/// Exit codes of DESIGN §6.1.
inline constexpr int kExitOk = 0;
inline constexpr int kExitBadInput = 2;
inline constexpr int kExitCannotCompute = 3;

/// What main() runs after parsing: set by the chosen subcommand.
using Action = std::function<int()>;

/// The design named on the command line, or the built-in paper design when `path` is empty.
Design designFromArgument(const std::string& path);

void addAnalyzeCommand(CLI::App& app, Action& action);
void addFrfCommand(CLI::App& app, Action& action);
void addSimulateCommand(CLI::App& app, Action& action);
void addReportCommand(CLI::App& app, Action& action, int argc, char** argv);
void addBenchCommand(CLI::App& app, Action& action, int argc, char** argv);

}  // namespace resetlab::app
