// SPDX-License-Identifier: GPL-3.0-or-later
// resetlab report [DESIGN] -o OUT.pdf|OUT.png|DIR [--paper]: the headless report (no display needed).
#include <chrono>
#include <cstdlib>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <memory>
#include <sstream>

#include <QApplication>

#include "commands.hpp"
#include "report/report.hpp"
#include "resetlab/errors.hpp"

namespace resetlab::app {

namespace {

bool isSet(const char* name) {
  const char* v = std::getenv(name);
  return v && *v;
}

// Without a display server, Qt would fail to open its default platform: use the offscreen one
// unless the user chose a platform.
void chooseHeadlessPlatform() {
  if (!isSet("DISPLAY") && !isSet("WAYLAND_DISPLAY") && !isSet("QT_QPA_PLATFORM")) setenv("QT_QPA_PLATFORM", "offscreen", 1);
}

// Qt warns on every headless run that XDG_RUNTIME_DIR is unset (a report does not use it); keep
// the report's stderr for messages that matter.
QtMessageHandler previousHandler = nullptr;
void reportMessageHandler(QtMsgType type, const QMessageLogContext& context, const QString& message) {
  if (type == QtWarningMsg && message.startsWith(QLatin1String("QStandardPaths: XDG_RUNTIME_DIR not set"))) return;
  if (previousHandler) previousHandler(type, context, message);
}

std::string readText(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError("cannot read design file " + path);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

}  // namespace

void addReportCommand(CLI::App& app, Action& action, int argc, char** argv) {
  struct Options {
    std::string design;
    std::string output;
    bool paper = false;
    bool noLandscape = false;
  };
  auto o = std::make_shared<Options>();
  CLI::App* cmd = app.add_subcommand(
      "report", "Render the report headlessly: a multi-page PDF, a PNG of its summary page, or a folder with one PNG per "
                "figure and report.pdf (no display needed)");
  cmd->add_option("design", o->design, "Design file (default: the built-in paper design)");
  cmd->add_option("-o,--output", o->output, "OUT.pdf, OUT.png or a folder")->required();
  cmd->add_flag("--paper", o->paper, "Also regenerate every figure and Table 1 of the paper, with its claims checked");
  cmd->add_flag("--no-landscape", o->noLandscape, "Leave out the design landscape (γ, α sweep)");
  const std::string program = argc > 0 && argv && argv[0] ? argv[0] : "resetlab";
  cmd->callback([o, &action, program] {
    action = [o, program]() -> int {
      const auto start = std::chrono::steady_clock::now();
      ui::ReportSource source;
      source.design = designFromArgument(o->design);
      source.text = o->design.empty() ? std::string(paperDesignJson()) : readText(o->design);
      source.origin = o->design.empty() ? std::string("built-in paper design") : o->design;

      chooseHeadlessPlatform();
      previousHandler = qInstallMessageHandler(reportMessageHandler);
      std::unique_ptr<QApplication> owned;
      if (!QCoreApplication::instance()) {
        static int qtArgc = 1;
        static std::string name = program;
        static char* qtArgv[] = {name.data(), nullptr};
        owned = std::make_unique<QApplication>(qtArgc, qtArgv);
      }
      ui::ReportOptions options;
      options.paper = o->paper;
      options.landscape = !o->noLandscape;
      const ui::ReportResult result = ui::writeReport(source, o->output, options);
      const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();

      for (const std::string& w : result.warnings) std::cerr << "resetlab: warning: " << w << "\n";
      std::cout << "wrote " << o->output;
      if (result.pages > 0) std::cout << " (" << result.pages << " pages, " << result.figures << " figures)";
      if (result.files.size() > 1) std::cout << ", " << result.files.size() << " files";
      std::cout << " in " << std::fixed << std::setprecision(2) << seconds << " s\n";
      if (!result.allControllersComputed) {
        std::cerr << "resetlab: some controllers could not be computed; the report explains why\n";
        return kExitCannotCompute;
      }
      return kExitOk;
    };
  });
}

}  // namespace resetlab::app
