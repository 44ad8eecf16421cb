// SPDX-License-Identifier: GPL-3.0-or-later
// resetlab bench [--json] [--repeats N]: the performance measurements of DESIGN §7, each the
// median over repeated runs.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <vector>

#include "bench_ui.hpp"
#include "commands.hpp"
#include "export_bench.hpp"
#include "resetlab/bench/benchmarks.hpp"
#include "resetlab/design/design_io.hpp"

namespace resetlab::app {

namespace {

/// analyze_ms: the study of the built-in design that `resetlab analyze` runs (analyzeRequest).
double measureAnalyzeMs(int repeats) {
  const Design design = paperDesign();
  std::vector<double> ms;
  for (int i = 0; i < repeats; ++i) {
    const auto t0 = std::chrono::steady_clock::now();
    const std::shared_ptr<const StudyResult> study = runStudy(design, analyzeRequest());
    ms.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count());
  }
  return median(ms);
}

struct Target {
  const char* key;
  const char* unit;
  double target;
  bool atLeast;  ///< true: the value must be ≥ target; false: ≤ target
};

constexpr Target kTargets[] = {
    {"df_points_per_s", "points/s", 2e7, true},    {"sim_samples_per_s", "samples/s", 1e7, true},
    {"sim_rig_samples_per_s", "samples/s", 9e6, true},
    {"analyze_ms", "ms", 150.0, false},            {"pseudo_sensitivity_ms", "ms", 2.0, false},
    {"analyze_frf_ms", "ms", 50.0, false},         {"tune_evals_per_s", "evals/s", 2000.0, true},
    {"export_step_ns", "ns", 50.0, false},         {"vector_fit_ms", "ms", 50.0, false},
    {"higs_pid_sim_ratio", "of reset", 0.8, true}, {"higs_lead_sim_ratio", "of reset", 0.8, true},
    {"lmi_certificate_ms", "ms", 20.0, false},
    {"report_paper_ms", "ms", 2000.0, false},
    {"ui_update_p50_ms", "ms", 16.0, false},       {"ui_update_p95_ms", "ms", 16.0, false},
    {"ui_sweep_ms", "ms", 500.0, false},           {"ui_landscape_ms", "ms", 500.0, false},
    {"cold_start_ms", "ms", 1000.0, false},
};

}  // namespace

void addBenchCommand(CLI::App& app, Action& action, int argc, char** argv) {
  struct Options {
    bool json = false;
    int repeats = 9;
    bool skipUi = false;
  };
  auto o = std::make_shared<Options>();
  CLI::App* cmd = app.add_subcommand("bench", "Measure the performance targets (medians over repeated runs, one core "
                                              "for the DF and simulation rates, all cores for the tuner's)");
  cmd->add_flag("--json", o->json, "Print a JSON object instead of a table");
  cmd->add_option("--repeats", o->repeats, "Runs per measurement (median reported)")->check(CLI::Range(1, 100))->capture_default_str();
  cmd->add_flag("--no-ui", o->skipUi, "Skip the measurements that need Qt (report and window)");
  cmd->callback([o, &action, argc, argv] {
    action = [o, argc, argv] {
      nlohmann::ordered_json j;
      j["df_points_per_s"] = measureDescribingFunctionPointsPerSecond(o->repeats);
      j["sim_samples_per_s"] = measureSimulationSamplesPerSecond(o->repeats);
      for (const char* kind : {"higs_pid", "higs_lead"}) {
        const double rate = measureHigsSimulationSamplesPerSecond(kind, o->repeats);
        j[std::string(kind) + "_sim_samples_per_s"] = rate;
        j[std::string(kind) + "_sim_ratio"] = rate / j["sim_samples_per_s"].get<double>();
      }
      j["sim_rig_samples_per_s"] = measureRigSimulationSamplesPerSecond(o->repeats);
      j["sim_rig_ratio"] = j["sim_rig_samples_per_s"].get<double>() / j["sim_samples_per_s"].get<double>();
      j["analyze_ms"] = measureAnalyzeMs(o->repeats);
      j["pseudo_sensitivity_ms"] = measurePseudoSensitivityMs(o->repeats);
      j["analyze_frf_ms"] = measureAnalyzeFrfMs(o->repeats);
      j["tune_evals_per_s"] = measureTuneEvaluationsPerSecond(o->repeats);
      j["vector_fit_ms"] = measureVectorFitMs(o->repeats);
      j["lmi_certificate_ms"] = measureLmiCertificateMs(o->repeats);
      const std::optional<double> step = measureExportStepNs(o->repeats);
      j["export_step_ns"] = step ? nlohmann::ordered_json(*step) : nlohmann::ordered_json(nullptr);
      if (!o->skipUi) {
        for (const auto& [key, value] : measureUiBenchmarks(argc, argv, o->repeats)) j[key] = value;
      }
      j["repeats"] = o->repeats;
      if (o->json) {
        std::cout << j.dump(2) << "\n";
        return kExitOk;
      }
      for (const Target& t : kTargets) {
        if (!j.contains(t.key) || !j[t.key].is_number()) continue;
        const double v = j[t.key].get<double>();
        const bool met = t.atLeast ? v >= t.target : v <= t.target;
        std::printf("%-20s %14.4g %-10s target %s %-8.4g %s\n", t.key, v, t.unit, t.atLeast ? "≥" : "≤", t.target,
                    met ? "met" : "MISSED");
      }
      return kExitOk;
    };
  });
}

}  // namespace resetlab::app
