// SPDX-License-Identifier: GPL-3.0-or-later
// Stand-ins for the commands that need Qt, in a build configured with RESETLAB_BUILD_UI=OFF.
#include "bench_ui.hpp"
#include "commands.hpp"
#include "resetlab/base/errors.hpp"

namespace resetlab::app {

int writeReportFromCommandLine(const std::string&, const std::string&, bool, bool, const char*) {
  throw InputError("this resetlab was built without Qt (RESETLAB_BUILD_UI=OFF); rebuild with the UI to render reports");
}

void addReportCommand(CLI::App& app, Action& action, const char*) {
  CLI::App* cmd = app.add_subcommand("report", "Render the report (not available: this build has no Qt)");
  cmd->allow_extras();
  cmd->callback([&action] {
    action = [] { return writeReportFromCommandLine({}, {}, false, false, nullptr); };
  });
}

std::vector<std::pair<std::string, double>> measureUiBenchmarks(int, char**, int) { return {}; }

}  // namespace resetlab::app
