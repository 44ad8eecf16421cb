// SPDX-License-Identifier: GPL-3.0-or-later
// resetlab: the window (no subcommand) and the command-line subcommands of DESIGN §6.1.
#include <cstdlib>
#include <iostream>
#include <string>
#include <vector>

#include "allocator_tuning.hpp"
#include "commands.hpp"
#include "resetlab/base/errors.hpp"

#ifdef RESETLAB_WITH_UI
#include "headless.hpp"
#include "window/run_gui.hpp"
#endif

namespace {

// The window on `designPath`; with no display, the report to `headlessReport` if one was asked
// for, else a pointer to it.
int openWindow(int argc, char** argv, const std::string& designPath, const std::string& headlessReport) {
  using namespace resetlab::app;
#ifdef RESETLAB_WITH_UI
  if (!resetlab::ui::hasDisplay()) {
    if (!headlessReport.empty()) {
      std::cerr << "resetlab: no display; writing the report to " << headlessReport << " instead of opening the window\n";
      return writeReportFromCommandLine(designPath, headlessReport, false, true, argv[0]);
    }
    std::cerr << "resetlab: no display (DISPLAY and WAYLAND_DISPLAY are unset), so the window cannot open.\n"
                 "Render the same figures headlessly instead:\n"
                 "  resetlab report " << (designPath.empty() ? "" : designPath + " ")
              << "-o resetlab-report.pdf\n"
                 "or run the window on a virtual display: xvfb-run -a resetlab\n";
    return kExitBadInput;
  }
  if (!designPath.empty()) (void)designFromArgument(designPath);  // fail early, exit 2
  return resetlab::ui::runGui(argc, argv, designPath);
#else
  (void)argc;
  if (!headlessReport.empty()) return writeReportFromCommandLine(designPath, headlessReport, false, true, argv[0]);
  std::cerr << "resetlab: this build has no window (built with RESETLAB_BUILD_UI=OFF)\n";
  return kExitBadInput;
#endif
}

}  // namespace

namespace {

int run(int argc, char** argv) {
  using namespace resetlab::app;
  CLI::App app{"ResetLab " RESETLAB_VERSION
               " — design and tune reset controllers: PID vs Reset PID on a precision stage.\n"
               "Without a subcommand, opens the window on DESIGN (default: the built-in paper design)."};
  app.set_version_flag("--version", "resetlab " RESETLAB_VERSION);
  app.require_subcommand(0, 1);
  app.footer(
      "Exit codes: 0 success, 2 bad usage or bad input, 3 a design that cannot be computed.\n"
      "Run 'resetlab COMMAND --help' for the options of a command.");
  std::string designPath, headlessReport;
  app.add_option("design", designPath, "Design file (resetlab.design/1 JSON) to open in the window");
  app.add_option("--headless-report", headlessReport,
                 "When no display is available, write the report to this file (PDF or PNG) instead of "
                 "opening the window");
  Action action;
  addAnalyzeCommand(app, action);
  addFrfCommand(app, action);
  addSimulateCommand(app, action);
  addReportCommand(app, action, argc > 0 ? argv[0] : nullptr);
  addTuneCommand(app, action);
  addExportCommand(app, action);
  addBenchCommand(app, action, argc, argv);
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    app.exit(e);
    return kExitBadInput;
  }
  try {
    if (!action) return openWindow(argc, argv, designPath, headlessReport);
    return action();
  } catch (const resetlab::InputError& e) {
    std::cerr << "resetlab: " << e.what() << "\n";
    return kExitBadInput;
  } catch (const resetlab::DesignError& e) {
    std::cerr << "resetlab: cannot compute the design: " << e.what() << "\n";
    return kExitCannotCompute;
  } catch (const std::exception& e) {
    std::cerr << "resetlab: internal error: " << e.what() << "\n";
    return 1;
  }
}

}  // namespace

int main(int argc, char** argv) {
  resetlab::app::keepFreedMemoryInProcess();
  return run(argc, argv);
}
