// SPDX-License-Identifier: GPL-3.0-or-later
// resetlab export [DESIGN] --controller NAME --format c|json [--float32] [--c-name IDENT] -o DIR
// writes DIR/resetlab_NAME.h and .c (C99, DESIGN §6.4) or DIR/resetlab_NAME.json: the sampled
// controller exactly as `simulate` runs it (controller_export.hpp).
#include <iostream>
#include <memory>

#include "commands.hpp"
#include "resetlab/export/controller_export.hpp"
#include "resetlab/design/design_io.hpp"
#include "resetlab/base/errors.hpp"

namespace resetlab::app {

void addExportCommand(CLI::App& app, Action& action) {
  struct Options {
    std::string design, controller, format = "c", cName, output;
    bool float32 = false;
  };
  auto o = std::make_shared<Options>();
  CLI::App* cmd = app.add_subcommand(
      "export", "Write a controller as the code that runs on the rig: C99 (resetlab_NAME.h and .c, no heap, no "
                "globals) or JSON (every block's discrete matrices and second-order sections), exactly the "
                "sampled controller `simulate` runs");
  cmd->add_option("design", o->design, "Design file (default: the built-in paper design)");
  cmd->add_option("--controller", o->controller, "Controller name, e.g. pid, reset_a, reset_b")->required();
  cmd->add_option("--format", o->format, "c: a header and a source file; json: resetlab.controller/1")
      ->check(CLI::IsMember({"c", "json"}))
      ->capture_default_str();
  cmd->add_flag("--float32", o->float32, "C arithmetic in float instead of double");
  cmd->add_option("--c-name", o->cName,
                  "The NAME of resetlab_NAME_step when the controller's name is not a C identifier");
  cmd->add_option("-o,--output", o->output, "Folder to write the files into (created if its parent folder exists)")->required();
  cmd->callback([o, &action] {
    action = [o] {
      const DesignSource source = o->design.empty() ? paperDesignSource() : readDesignFile(o->design);
      const ControllerExport e = controllerExport(source, o->controller, o->cName);
      const auto written = writeControllerExport(e, parseExportFormat(o->format),
                                                 o->float32 ? ExportPrecision::Float32 : ExportPrecision::Double,
                                                 o->output);
      for (const auto& path : written) std::cout << "wrote " << path.string() << "\n";
      return kExitOk;
    };
  });
}

}  // namespace resetlab::app
