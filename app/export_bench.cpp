// SPDX-License-Identifier: GPL-3.0-or-later
#include "export_bench.hpp"

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <random>
#include <string>
#include <vector>

#include "resetlab/bench/benchmarks.hpp"
#include "resetlab/export/controller_export.hpp"
#include "resetlab/design/design_io.hpp"

namespace resetlab::app {

namespace {

// Times resetlab_reset_b_step over n samples of a sine error with a few sign changes per
// thousand samples, and prints the nanoseconds per step; the sum of the outputs keeps the
// compiler from dropping the work.
constexpr const char* kHarness = R"(#define _POSIX_C_SOURCE 199309L
#include <math.h>
#include <stdio.h>
#include <time.h>
#include "resetlab_reset_b.h"
int main(void)
{
    enum { kTable = 4096 };
    static double e[kTable];
    const long n = 10000000;
    long k;
    double sum = 0.0;
    struct timespec t0, t1;
    resetlab_reset_b_state s;
    for (k = 0; k < kTable; ++k) e[k] = 1e-7 * sin(2.0 * 3.14159265358979 * 3.0 * (double)k / kTable);
    resetlab_reset_b_init(&s);
    clock_gettime(CLOCK_MONOTONIC, &t0);
    for (k = 0; k < n; ++k) sum += resetlab_reset_b_step(&s, e[k & (kTable - 1)]);
    clock_gettime(CLOCK_MONOTONIC, &t1);
    printf("%.6f %g\n", ((double)(t1.tv_sec - t0.tv_sec) * 1e9 + (double)(t1.tv_nsec - t0.tv_nsec)) / (double)n, sum);
    return 0;
}
)";

}  // namespace

std::optional<double> measureExportStepNs(int repeats) {
  namespace fs = std::filesystem;
  std::random_device rd;
  const fs::path dir = fs::temp_directory_path() / ("resetlab-export-bench-" + std::to_string(rd()));
  std::error_code ec;
  if (!fs::create_directories(dir, ec)) return std::nullopt;
  std::optional<double> result;
  try {
    const ControllerExport e = controllerExport(paperDesignSource(), "reset_b");
    writeControllerExport(e, ExportFormat::C, ExportPrecision::Double, dir);
    std::ofstream(dir / "bench.c") << kHarness;
    const char* cc = std::getenv("CC");
    const std::string d = dir.string();
    const std::string build = std::string(cc && *cc ? cc : "cc") + " -std=c99 -O2 -I" + d + " " + d + "/bench.c " + d +
                              "/resetlab_reset_b.c -lm -o " + d + "/bench > " + d + "/cc.log 2>&1";
    if (std::system(build.c_str()) == 0) {
      std::vector<double> ns;
      for (int i = 0; i < repeats; ++i) {
        const std::string run = d + "/bench > " + d + "/out.txt";
        double v = 0.0;
        if (std::system(run.c_str()) != 0 || !(std::ifstream(dir / "out.txt") >> v)) break;
        ns.push_back(v);
      }
      if (static_cast<int>(ns.size()) == repeats) result = median(ns);
    }
  } catch (const std::exception&) {
    result.reset();
  }
  fs::remove_all(dir, ec);
  return result;
}

}  // namespace resetlab::app
