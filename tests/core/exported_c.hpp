// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// For the export tests: compile an exported controller with the system C compiler, together with
// export_driver.c, and run it on samples.
#include <array>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <unistd.h>

#include "resetlab/export/controller_export.hpp"
#include "resetlab/simulation/simulation.hpp"

namespace resetlab::export_test {

// A fresh empty folder under the temporary directory.
inline std::filesystem::path freshFolder(const std::string& tag) {
  const auto dir = std::filesystem::temp_directory_path() /
                   ("resetlab_export_" + tag + "_" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

// Writes the C export of `e` into a fresh folder and compiles it with the driver: the exported
// source with strict flags of its own (it must compile warning-free as C99), then the driver.
// Returns the program, or an empty path (with the compiler's output in `log`) on failure.
inline std::filesystem::path compileExport(const ControllerExport& e, ExportPrecision precision, std::string* log) {
  const std::string tag = e.cName + (precision == ExportPrecision::Float32 ? "_f" : "_d");
  const std::filesystem::path dir = freshFolder(tag);
  writeControllerExport(e, ExportFormat::C, precision, dir);
  const std::string cc = RESETLAB_C_COMPILER;
  const std::string name = "resetlab_" + e.cName;
  const std::string d = dir.string();
  const std::string strict = " -std=c99 -pedantic -Wall -Wextra -Werror -Wshadow -Wconversion -Wdouble-promotion "
                             "-Wstrict-prototypes -Wmissing-prototypes -O2 ";
  const std::string commands =
      cc + strict + "-c " + d + "/" + name + ".c -o " + d + "/controller.o > " + d + "/cc.log 2>&1 && " + cc +
      " -std=c99 -pedantic -Wall -Wextra -Werror -O2 -I" + d + " -DCONTROLLER=" + e.cName +
      " '-DCONTROLLER_HEADER=\"" + name + ".h\"' -DHAS_RESET=" + (e.controller.element ? "1" : "0") + " " +
      RESETLAB_EXPORT_DRIVER + " " + d + "/controller.o -o " + d + "/driver >> " + d + "/cc.log 2>&1";
  if (std::system(commands.c_str()) != 0) {
    std::ifstream in(dir / "cc.log");
    std::stringstream s;
    s << in.rdbuf();
    *log = s.str();
    return {};
  }
  return dir / "driver";
}

// Runs the driver on `input` (its whole standard input) and returns the rows it prints.
inline std::vector<std::array<double, 2>> runDriver(const std::filesystem::path& driver, const std::string& input) {
  const auto in = driver.parent_path() / "in.txt", out = driver.parent_path() / "out.txt";
  std::ofstream(in) << input;
  const std::string cmd = driver.string() + " < " + in.string() + " > " + out.string();
  std::vector<std::array<double, 2>> rows;
  if (std::system(cmd.c_str()) != 0) return rows;
  std::ifstream o(out);
  std::array<double, 2> row{};
  while (o >> row[0] >> row[1]) rows.push_back(row);
  return rows;
}

// A double as text that reads back as the same double.
inline std::string exact(double v) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}

// The driver's input that feeds the controller, open loop, the errors the sampled loop measured:
// e_k = r_k − (y_k + n_k) at every sample of `run` (`noise` its sensor noise).
inline std::string measuredErrorInput(const SimulationResult& run, const std::vector<double>& noise) {
  std::string input = "open " + std::to_string(run.u.size()) + "\n";
  for (std::size_t k = 0; k < run.u.size(); ++k) input += exact(run.r[k] - (run.y[k] + noise[k])) + " 0 0 0\n";
  return input;
}

}  // namespace resetlab::export_test
