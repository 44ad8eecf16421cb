// SPDX-License-Identifier: GPL-3.0-or-later
// resetlab report [DESIGN] -o OUT.pdf|OUT.png|DIR [--paper]: the headless report (no display needed);
// resetlab report --tour [--tour-file FILE] -o OUT.pdf: the tour handout.
#include <QApplication>
#include <chrono>
#include <cstdio>
#include <iostream>
#include <memory>

#include "commands.hpp"
#include "headless.hpp"
#include "builtin_resources.hpp"
#include "report/report.hpp"
#include "report/tour_handout.hpp"
#include "resetlab/design/design_io.hpp"
#include "resetlab/base/format.hpp"
#include "resetlab/tour/tour.hpp"

namespace resetlab::app {

namespace {

// Qt warns on every headless run that XDG_RUNTIME_DIR is unset (a report does not use it); the
// report's stderr keeps the messages that matter.
void reportMessageHandler(QtMsgType type, const QMessageLogContext& context, const QString& message) {
  if (type == QtWarningMsg && message.startsWith(QLatin1String("QStandardPaths: XDG_RUNTIME_DIR not set"))) return;
  std::fputs(qPrintable(qFormatLogMessage(type, context, message) + QLatin1Char('\n')), stderr);
}

// Installs the report's message handler for its lifetime.
class ReportMessages {
public:
  ReportMessages() : previous_(qInstallMessageHandler(reportMessageHandler)) {}
  ~ReportMessages() { qInstallMessageHandler(previous_); }
  ReportMessages(const ReportMessages&) = delete;
  ReportMessages& operator=(const ReportMessages&) = delete;

private:
  QtMessageHandler previous_;
};

// The QApplication a headless report needs (QCustomPlot is a widget), on the offscreen platform
// when there is no display, unless one runs already; with the report's message handler.
class HeadlessApplication {
public:
  explicit HeadlessApplication(const char* program) : name_(program && *program ? program : "resetlab") {
    ui::useOffscreenPlatformWithoutDisplay();
    argv_[0] = name_.data();
    if (!QCoreApplication::instance()) owned_ = std::make_unique<QApplication>(argc_, argv_);
  }

private:
  ReportMessages messages_;
  std::string name_;
  int argc_ = 1;
  char* argv_[2] = {nullptr, nullptr};
  std::unique_ptr<QApplication> owned_;
};

}  // namespace

int writeReportFromCommandLine(const std::string& design, const std::string& output, bool paper, bool landscape,
                               const char* program) {
  const auto start = std::chrono::steady_clock::now();
  const DesignSource source = design.empty() ? paperDesignSource() : readDesignFile(design);

  const HeadlessApplication app(program);

  ui::ReportOptions options;
  options.paper = paper;
  options.landscape = landscape;
  const ui::ReportResult result = ui::writeReport(source, output, options);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();

  for (const std::string& w : result.warnings) std::cerr << "resetlab: warning: " << w << "\n";
  std::cout << "wrote " << output;
  if (result.pages > 0) std::cout << " (" << result.pages << " pages, " << result.figures << " figures)";
  if (result.files.size() > 1) std::cout << ", " << result.files.size() << " files";
  std::cout << " in " << formatFixed(seconds, 2) << " s\n";
  if (!result.allControllersComputed) {
    std::cerr << "resetlab: some controllers could not be computed; the report explains why\n";
    return kExitCannotCompute;
  }
  return kExitOk;
}

int writeTourFromCommandLine(const std::string& tourFile, const std::string& output, const char* program) {
  const auto start = std::chrono::steady_clock::now();
  const HeadlessApplication app(program);

  const Tour tour = tourFile.empty() ? ui::builtinTour() : loadTour(tourFile);
  const ui::ReportResult result = ui::writeTourHandout(tour, output);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  for (const std::string& w : result.warnings) std::cerr << "resetlab: warning: " << w << "\n";
  std::cout << "wrote " << output << " (" << tour.steps.size() << " steps, " << result.pages << " pages, " << result.figures
            << " figures) in " << formatFixed(seconds, 2) << " s\n";
  return result.allControllersComputed ? kExitOk : kExitCannotCompute;
}

void addReportCommand(CLI::App& app, Action& action, const char* program) {
  struct Options {
    std::string design;
    std::string output;
    bool paper = false;
    bool noLandscape = false;
    bool tour = false;
    std::string tourFile;
  };
  auto o = std::make_shared<Options>();
  CLI::App* cmd = app.add_subcommand(
      "report", "Render the report headlessly: a multi-page PDF, a PNG of its summary page, or a folder with one PNG per "
                "figure and report.pdf (no display needed)");
  cmd->add_option("design", o->design, "Design file (default: the built-in paper design)");
  cmd->add_option("-o,--output", o->output, "OUT.pdf, OUT.png or a folder")->required();
  cmd->add_flag("--paper", o->paper, "Also regenerate every figure and Table 1 of the paper, with its claims checked");
  cmd->add_flag("--no-landscape", o->noLandscape, "Leave out the design landscape (γ, α sweep)");
  CLI::Option* tour = cmd->add_flag("--tour", o->tour,
                                    "Write the guided tour of reset control as a PDF handout instead (OUT.pdf; no design)");
  cmd->add_option("--tour-file", o->tourFile, "With --tour: a tour file (resetlab.tour/1) instead of the built-in tour")
      ->check(CLI::ExistingFile)
      ->needs(tour);
  cmd->callback([o, &action, program] {
    if (o->tour) {
      if (!o->design.empty()) throw CLI::ValidationError("--tour", "the tour sets its own designs: give no design file");
      if (o->paper) throw CLI::ValidationError("--tour", "--paper and --tour are separate documents: give one");
      action = [o, program] { return writeTourFromCommandLine(o->tourFile, o->output, program); };
      return;
    }
    action = [o, program] { return writeReportFromCommandLine(o->design, o->output, o->paper, !o->noLandscape, program); };
  });
}

}  // namespace resetlab::app
