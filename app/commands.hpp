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

#include "resetlab/study/study.hpp"

namespace resetlab::app {

/// Exit codes of DESIGN §6.1.
inline constexpr int kExitOk = 0;
inline constexpr int kExitBadInput = 2;
inline constexpr int kExitCannotCompute = 3;

/// What main() runs after parsing: set by the chosen subcommand.
using Action = std::function<int()>;

/// The design named on the command line, or the built-in paper design when `path` is empty.
Design designFromArgument(const std::string& path);

/// What `resetlab analyze` asks of the study pipeline: tuning and analysis, the closed-loop
/// harmonics, the time-domain runs and the identification sweep (for the resets per period).
StudyRequest analyzeRequest();

/// The controller `name` of a study (runStudy checked the name); DesignError with its message if
/// it could not be computed.
const ControllerResult& computedController(const StudyResult& study, const std::string& name);

/// `resetlab report DESIGN -o OUTPUT` (the built-in design when `design` is empty): what the
/// report command runs, and what the window's start runs instead when there is no display.
int writeReportFromCommandLine(const std::string& design, const std::string& output, bool paper, bool landscape,
                               const char* program);

void addAnalyzeCommand(CLI::App& app, Action& action);
void addFrfCommand(CLI::App& app, Action& action);
void addSimulateCommand(CLI::App& app, Action& action);
void addReportCommand(CLI::App& app, Action& action, const char* program);
void addTuneCommand(CLI::App& app, Action& action);
void addExportCommand(CLI::App& app, Action& action);
void addBenchCommand(CLI::App& app, Action& action, int argc, char** argv);

}  // namespace resetlab::app
