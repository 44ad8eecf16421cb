// SPDX-License-Identifier: GPL-3.0-or-later
// End-to-end: the resetlab binary as a script would use it. Expected values are the paper's
// (Kp = 9.24e5 for A, 1.74e6 for B, PM = 45°) and the tuning rule itself (|L(jω_c)| = 1).
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <utility>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <sys/wait.h>

#include "cli_run.hpp"

namespace {

TEST(Cli, AnalyzeJsonHasEveryContractKey) {
  const CommandRun r = resetlab("analyze --json");
  ASSERT_EQ(r.exitCode, 0) << r.out;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["schema"], "resetlab.analysis/1");
  for (const char* name : {"pid", "reset_a", "reset_b"}) {
    const auto& c = j["controllers"][name];
    for (const char* key : {"kp", "gamma", "crossover_hz", "phase_margin_deg", "gain_margin_db", "bandwidth_hz",
                            "peak_sensitivity_db", "lf_gain_db", "hf_gain_db", "stability", "tracking", "noise"})
      EXPECT_TRUE(c.contains(key)) << name << "." << key;
    EXPECT_TRUE(c["stability"].contains("base_linear"));
    EXPECT_TRUE(c["stability"].contains("h_beta"));
    EXPECT_TRUE(c["stability"].contains("beta_interval"));
    EXPECT_NEAR(c["phase_margin_deg"].get<double>(), 45.0, 0.1) << name;
    EXPECT_TRUE(c["tracking"]["rms_nm"].is_number()) << name;
    EXPECT_TRUE(c["noise"]["max_nm"].is_number()) << name;
  }
  EXPECT_TRUE(j["controllers"]["pid"]["gamma"].is_null());
  EXPECT_NEAR(j["controllers"]["reset_a"]["kp"].get<double>(), 9.24e5, 0.01 * 9.24e5);
  EXPECT_NEAR(j["controllers"]["reset_b"]["kp"].get<double>(), 1.74e6, 0.01 * 1.74e6);
  EXPECT_NEAR(j["controllers"]["reset_a"]["crossover_hz"].get<double>(), 150.0, 1e-6);
  EXPECT_NEAR(j["controllers"]["reset_b"]["crossover_hz"].get<double>(), 200.0, 1e-6);
  // DESIGN §3.7: the base linear loops of A and B on the default stage are unstable.
  EXPECT_FALSE(j["controllers"]["reset_a"]["stability"]["base_linear"].get<bool>());
  EXPECT_EQ(j["controllers"]["reset_a"]["stability"]["h_beta"], "not certified");
}

// DESIGN §6.2 and §3.11: the reset controllers' harmonics, and the bands below the crossover where
// the sampled loop resets more than twice per period, so the DF does not hold.
TEST(Cli, AnalyzeJsonHasTheHarmonicsOfTheResetControllers) {
  const CommandRun r = resetlab("analyze --json");
  ASSERT_EQ(r.exitCode, 0) << r.out;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_FALSE(j["controllers"]["pid"].contains("harmonics"));
  for (const char* name : {"reset_a", "reset_b"}) {
    const auto& h = j["controllers"][name]["harmonics"];
    ASSERT_TRUE(h.is_object()) << name;
    EXPECT_TRUE(h["pseudo_sensitivity_peak_db"].is_number()) << name;
    EXPECT_GT(h["max_resets_per_period"].get<int>(), 2) << name;
    ASSERT_TRUE(h["df_unreliable_bands_hz"].is_array()) << name;
    ASSERT_FALSE(h["df_unreliable_bands_hz"].empty()) << name;
    for (const auto& band : h["df_unreliable_bands_hz"]) {
      EXPECT_LE(band[0].get<double>(), band[1].get<double>()) << name;
      EXPECT_LT(band[1].get<double>(), j["controllers"][name]["crossover_hz"].get<double>()) << name;
    }
  }
}

TEST(Cli, FrfPseudoSensitivityPrintsTheHarmonicsPrediction) {
  const CommandRun r = resetlab("frf --controller reset_a --response pseudo_sensitivity --hz 20,300,1000");
  ASSERT_EQ(r.exitCode, 0) << r.out;
  std::string header;
  const auto rows = parseCsv(r.out, &header);
  EXPECT_EQ(header, "hz,mag_db,sigma2,resets_per_period");
  ASSERT_EQ(rows.size(), 3u);
  for (const auto& row : rows) {
    ASSERT_EQ(row.size(), 4u);
    EXPECT_TRUE(std::isfinite(row[1]));
    EXPECT_GE(row[2], 0.0);  // σ₂ ≥ 0: the harmonics only add to the error
  }
  // Far above the crossover the harmonics fade: two resets and |S_∞| near the DF's |S| ≈ 0 dB.
  EXPECT_EQ(rows[2][3], 2.0);
  EXPECT_NEAR(rows[2][1], 0.0, 0.5);
  EXPECT_LT(rows[2][2], 1e-3);
}

TEST(Cli, FrfIdentifiedAppendsThePeakAndTheResetsPerPeriod) {
  const CommandRun r = resetlab("frf --controller reset_a --response sensitivity --identified --hz 20,300");
  ASSERT_EQ(r.exitCode, 0) << r.out;
  std::string header;
  const auto rows = parseCsv(r.out, &header);
  EXPECT_EQ(header, "hz,re,im,mag_db,phase_deg,peak_db,resets_per_period");
  ASSERT_EQ(rows.size(), 2u);
  ASSERT_EQ(rows[0].size(), 7u);
  EXPECT_GT(rows[0][6], 2.0);   // 20 Hz: below the crossover the loop resets more often
  EXPECT_EQ(rows[1][6], 2.0);   // 300 Hz: twice per period, as the DF assumes
  EXPECT_GE(rows[1][5], rows[1][3] - 1e-9);  // the peak of the whole signal is at least its first harmonic
}

TEST(Cli, HarmonicsRejectBadInput) {
  const std::string err = std::filesystem::temp_directory_path() / "resetlab_cli_harmonics.txt";
  CommandRun r = resetlab("frf --controller reset_a --response pseudo_sensitivity --hz 100 --order 4", err);
  EXPECT_EQ(r.exitCode, 2);
  EXPECT_NE(readFile(err).find("odd"), std::string::npos) << readFile(err);
  r = resetlab("frf --controller pid --response pseudo_sensitivity --hz 100", err);
  EXPECT_EQ(r.exitCode, 2);
  EXPECT_NE(readFile(err).find("linear"), std::string::npos) << readFile(err);
  r = resetlab("frf --controller reset_a --response pseudo_sensitivity --hz 0,100", err);
  EXPECT_EQ(r.exitCode, 2);
  EXPECT_NE(readFile(err).find("> 0"), std::string::npos) << readFile(err);
}

TEST(Cli, AnalyzeTableIsReadable) {
  const CommandRun r = resetlab("analyze");
  ASSERT_EQ(r.exitCode, 0);
  for (const char* s : {"Reset PID A", "Phase margin", "9.24e+05", "H_β", "not certified"})
    EXPECT_NE(r.out.find(s), std::string::npos) << s;
}

TEST(Cli, FrfRangePrintsCsv) {
  const CommandRun r = resetlab("frf --controller reset_a --response loop --range 1:10000:200");
  ASSERT_EQ(r.exitCode, 0);
  std::string header;
  const auto rows = parseCsv(r.out, &header);
  EXPECT_EQ(header, "hz,re,im,mag_db,phase_deg");
  ASSERT_EQ(rows.size(), 200u);
  EXPECT_DOUBLE_EQ(rows.front()[0], 1.0);
  EXPECT_DOUBLE_EQ(rows.back()[0], 10000.0);
  for (const auto& row : rows) ASSERT_EQ(row.size(), 5u);
}

TEST(Cli, FrfAtTheCrossoverIsUnitGainAndPhaseMargin) {
  // The tuning rule: |L_DF(jω_c)| = 1 and ∠L_DF = −180° + 45°.
  const CommandRun r = resetlab("frf --controller reset_a --response loop --hz 150");
  ASSERT_EQ(r.exitCode, 0);
  std::string header;
  const auto rows = parseCsv(r.out, &header);
  ASSERT_EQ(rows.size(), 1u);
  EXPECT_NEAR(rows[0][3], 0.0, 1e-6);
  EXPECT_NEAR(rows[0][4], -135.0, 1e-4);
  // S + T = 1 at any frequency.
  const CommandRun s = resetlab("frf --controller pid --response sensitivity --hz 80,400");
  const CommandRun t = resetlab("frf --controller pid --response complementary --hz 80,400");
  const auto sr = parseCsv(s.out, &header), tr = parseCsv(t.out, &header);
  for (std::size_t i = 0; i < 2; ++i) {
    EXPECT_NEAR(sr[i][1] + tr[i][1], 1.0, 1e-9);
    EXPECT_NEAR(sr[i][2] + tr[i][2], 0.0, 1e-9);
  }
}

TEST(Cli, FrfEvenHarmonicsAreZero) {
  const CommandRun r = resetlab("frf --controller reset_a --response controller --hz 100 --order 2");
  ASSERT_EQ(r.exitCode, 0);
  EXPECT_NE(r.out.find("100,0,0,,"), std::string::npos) << r.out;
}

TEST(Cli, SimulatePrintsTheRun) {
  const CommandRun r = resetlab("simulate --controller reset_a --case tracking");
  ASSERT_EQ(r.exitCode, 0);
  EXPECT_EQ(r.out.substr(0, r.out.find('\n')), "t,r,y,e,u,reset");
  EXPECT_GT(std::count(r.out.begin(), r.out.end(), '\n'), 5000);
}

TEST(Cli, MalformedDesignExitsTwoNamingTheKey) {
  const std::string err = std::filesystem::temp_directory_path() / "resetlab_cli_err.txt";
  const std::string bad = tempFile("resetlab_bad.json", R"({"schema": "resetlab.design/1", "plant": {"mass_kg": -1}})");
  EXPECT_EQ(resetlab("analyze " + bad, err).exitCode, 2);
  EXPECT_NE(readFile(err).find("plant.mass_kg must be > 0"), std::string::npos) << readFile(err);
  const std::string unknown = tempFile("resetlab_unknown.json", R"({"schema": "resetlab.design/1", "colour": 1})");
  EXPECT_EQ(resetlab("analyze " + unknown, err).exitCode, 2);
  EXPECT_NE(readFile(err).find("unknown key colour"), std::string::npos) << readFile(err);
  const std::string notJson = tempFile("resetlab_notjson.json", "{ nope");
  EXPECT_EQ(resetlab("analyze " + notJson, err).exitCode, 2);
  EXPECT_EQ(resetlab("analyze /nonexistent/file.json", err).exitCode, 2);
  EXPECT_EQ(resetlab("frf --controller reset_a --response loop", err).exitCode, 2);  // no frequencies
  EXPECT_EQ(resetlab("frf --controller reset_a --response bogus --hz 1", err).exitCode, 2);
  EXPECT_EQ(resetlab("frf --controller reset_a --response sensitivity --hz 1 --order 3", err).exitCode, 2);
  EXPECT_EQ(resetlab("frobnicate", err).exitCode, 2);
  // A reset element whose state grows between resets has no describing function: refused where it
  // is read, not where e^{A_R π/ω} overflows.
  const std::string huge = tempFile("resetlab_huge.json", R"({"schema": "resetlab.design/1", "controllers": [
      {"name": "r", "kind": "reset", "reset": {"A": [[1e308]], "B": [[1]], "C": [[1]]}}]})");
  EXPECT_EQ(resetlab("analyze " + huge, err).exitCode, 2);
  EXPECT_NE(readFile(err).find("controllers[0].reset.A must be a stable or integrating reset element (poles with real "
                               "part <= 0), got a pole with real part 1e+308"),
            std::string::npos)
      << readFile(err);
}

TEST(Cli, UncomputableDesignExitsThree) {
  auto j = nlohmann::json::parse(readFile(std::string(RESETLAB_EXAMPLES_DIR) + "/paper_design.json"));
  j["controllers"][1]["phase_margin_deg"] = 89.0;  // beyond what γ ∈ (−1, 1) can give
  const std::string err = std::filesystem::temp_directory_path() / "resetlab_cli_err3.txt";
  const std::string path = tempFile("resetlab_unreachable.json", j.dump());
  const CommandRun r = resetlab("analyze --json " + path, err);
  EXPECT_EQ(r.exitCode, 3);
  const auto out = nlohmann::json::parse(r.out);  // the others are still reported
  EXPECT_TRUE(out["controllers"]["reset_a"]["kp"].is_null());
  EXPECT_NE(out["controllers"]["reset_a"]["error"].get<std::string>().find("unreachable"), std::string::npos);
  EXPECT_TRUE(out["controllers"]["pid"]["kp"].is_number());
  EXPECT_EQ(resetlab("frf " + path + " --controller reset_a --response loop --hz 1", err).exitCode, 3);
  j["controllers"][1]["phase_margin_deg"] = 45.0;
  j["controllers"][1]["crossover_hz"] = 3000.0;  // above f_s/10
  const std::string fast = tempFile("resetlab_fast.json", j.dump());
  const CommandRun f = resetlab("analyze --json " + fast, err);
  EXPECT_EQ(f.exitCode, 3);
  EXPECT_NE(nlohmann::json::parse(f.out)["controllers"]["reset_a"]["error"].get<std::string>().find("f_s/10"),
            std::string::npos);
}

// The structures of DESIGN §3.13 through the same commands (resources/examples/structures_design.json):
// every kind is tuned to the design's crossover and phase margin, as the rules say.
const std::string kStructures = std::string(RESETLAB_EXAMPLES_DIR) + "/structures_design.json";
const std::array<std::pair<const char*, const char*>, 8> kStructureKinds = {{{"pid", "pid"},
                                                                             {"reset_a", "reset_pid"},
                                                                             {"reset_after", "reset_pid"},
                                                                             {"reset_shaped", "reset_pid"},
                                                                             {"cglp", "cglp"},
                                                                             {"clegg", "clegg"},
                                                                             {"pci", "pci"},
                                                                             {"blocks", "reset"}}};

TEST(CliStructures, AnalyzeJsonKeepsItsKeysForEveryKind) {
  const CommandRun r = resetlab("analyze --json " + kStructures);
  ASSERT_EQ(r.exitCode, 0) << r.out;
  const auto j = nlohmann::json::parse(r.out);
  for (const auto& [name, kind] : kStructureKinds) {
    const auto& c = j["controllers"][name];
    EXPECT_EQ(c["kind"], kind) << name;
    for (const char* key : {"kp", "gamma", "crossover_hz", "phase_margin_deg", "gain_margin_db", "bandwidth_hz",
                            "peak_sensitivity_db", "lf_gain_db", "hf_gain_db", "stability", "tracking", "noise", "structure"})
      EXPECT_TRUE(c.contains(key)) << name << "." << key;
    EXPECT_NEAR(c["crossover_hz"].get<double>(), 150.0, 0.01) << name;
    EXPECT_NEAR(c["phase_margin_deg"].get<double>(), 45.0, 0.01) << name;
    EXPECT_TRUE(c["tracking"]["rms_nm"].is_number()) << name;
  }
  // γ where the structure has one.
  for (const char* name : {"pid", "pci"}) EXPECT_TRUE(j["controllers"][name]["gamma"].is_null()) << name;
  for (const char* name : {"reset_a", "cglp", "clegg", "blocks"}) EXPECT_TRUE(j["controllers"][name]["gamma"].is_number()) << name;
  EXPECT_TRUE(j["controllers"]["reset_shaped"]["structure"]["shaping_filter"].is_object());
  EXPECT_EQ(j["controllers"]["pci"]["structure"]["reset"]["reset_states"], 1);
  // Reset PID A written as blocks of the general kind is Reset PID A.
  EXPECT_NEAR(j["controllers"]["blocks"]["kp"].get<double>() / j["controllers"]["reset_a"]["kp"].get<double>(), 1.0, 1e-9);
  EXPECT_NEAR(j["controllers"]["blocks"]["tracking"]["rms_nm"].get<double>(),
              j["controllers"]["reset_a"]["tracking"]["rms_nm"].get<double>(), 1e-6);
}

TEST(CliStructures, FrfAndSimulateWorkForEveryKind) {
  for (const auto& [name, kind] : kStructureKinds) {
    const CommandRun f = resetlab("frf " + kStructures + " --controller " + name + " --response loop --hz 150");
    ASSERT_EQ(f.exitCode, 0) << name;
    std::string header;
    const auto rows = parseCsv(f.out, &header);
    ASSERT_EQ(rows.size(), 1u) << name;
    EXPECT_NEAR(rows[0][3], 0.0, 1e-6) << name;
    EXPECT_NEAR(rows[0][4], -135.0, 1e-4) << name;
    const CommandRun s = resetlab("simulate " + kStructures + " --controller " + name + " --case noise");
    ASSERT_EQ(s.exitCode, 0) << name;
    EXPECT_EQ(s.out.substr(0, s.out.find('\n')), "t,r,y,e,u,reset") << name;
    EXPECT_GT(std::count(s.out.begin(), s.out.end(), '\n'), 10000) << name;
  }
  const CommandRun h = resetlab("frf " + kStructures + " --controller cglp --response controller --hz 1000 --order 3");
  EXPECT_EQ(h.exitCode, 0);
  const CommandRun id = resetlab("frf " + kStructures + " --controller pci --response sensitivity --hz 300 --identified");
  EXPECT_EQ(id.exitCode, 0) << id.out;
}

// bench --json names every measurement with a positive, finite value. It measures on this
// machine; nothing here compares a time with a target.
TEST(Cli, BenchJsonNamesEveryMeasurement) {
  const CommandRun r = resetlab("bench --json --repeats 1");
  ASSERT_EQ(r.exitCode, 0) << r.out;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  std::vector<const char*> keys{"df_points_per_s", "sim_samples_per_s", "analyze_ms", "pseudo_sensitivity_ms", "analyze_frf_ms",
                                "tune_evals_per_s", "export_step_ns", "vector_fit_ms", "lmi_certificate_ms"};
  if (RESETLAB_CLI_HAS_UI) {  // the report and window measurements need Qt
    for (const char* key : {"report_paper_ms", "ui_update_p50_ms", "ui_update_p95_ms", "ui_sweep_ms",
                            "ui_landscape_ms", "cold_start_ms"})
      keys.push_back(key);
  }
  for (const char* key : keys) {
    ASSERT_TRUE(j.contains(key) && j[key].is_number()) << key << " in " << r.out;
    const double v = j[key].get<double>();
    EXPECT_TRUE(std::isfinite(v) && v > 0.0) << key << " = " << v;
  }
  if (RESETLAB_CLI_HAS_UI) {
    EXPECT_LE(j["ui_update_p50_ms"].get<double>(), j["ui_update_p95_ms"].get<double>());
  }
  EXPECT_EQ(j["repeats"], 1);
}

TEST(Cli, HelpOnEveryCommand) {
  for (const char* cmd : {"", "analyze ", "frf ", "simulate ", "report ", "tune ", "bench "}) {
    const CommandRun r = resetlab(std::string(cmd) + "--help");
    EXPECT_EQ(r.exitCode, 0) << cmd;
    EXPECT_NE(r.out.find("Usage"), std::string::npos) << cmd;
  }
}

// tune: the tuned design reads back in `analyze` with the very numbers the search found.
TEST(Cli, TunedDesignGivesTheSameNumbersInAnalyze) {
  const auto dir = std::filesystem::temp_directory_path() / "resetlab_cli_tune";
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  const std::string tuned = (dir / "tuned.json").string(), front = (dir / "front.csv").string();
  const CommandRun r =
      resetlab("tune --controller reset_b --objective weighted --budget 200 -o " + tuned + " --pareto " + front + " --json");
  ASSERT_EQ(r.exitCode, 0) << r.out;
  const nlohmann::json t = nlohmann::json::parse(r.out);
  EXPECT_EQ(t["schema"], "resetlab.tune/1");
  EXPECT_TRUE(t["found"].get<bool>());
  EXPECT_LE(t["search"]["evaluations"].get<int>(), 200);
  const nlohmann::json& best = t["best"];
  EXPECT_GE(best["phase_margin_deg"].get<double>(), 40.0);
  EXPECT_LE(best["peak_sensitivity_db"].get<double>(), 6.0);

  const CommandRun a = resetlab("analyze --json " + tuned);
  ASSERT_EQ(a.exitCode, 0) << a.out;
  const nlohmann::json analysis = nlohmann::json::parse(a.out);
  const nlohmann::json& c = analysis["controllers"]["reset_b"];
  for (const char* key : {"kp", "gamma", "phase_margin_deg", "peak_sensitivity_db", "gain_margin_db", "bandwidth_hz"})
    EXPECT_EQ(c[key], best[key]) << key;
  for (const char* run : {"tracking", "noise"})
    for (const char* key : {"rms_nm", "max_nm"}) EXPECT_EQ(c[run][key], best[run][key]) << run << "." << key;
  // γ was a variable: the file holds the number found.
  const nlohmann::json file = nlohmann::json::parse(readFile(tuned));
  EXPECT_TRUE(file["controllers"][2]["gamma"].is_number());
  EXPECT_EQ(file["controllers"][2]["gamma"], t["variables"][0]["tuned"]);

  std::string header;
  const auto rows = parseCsv(readFile(front), &header);
  EXPECT_EQ(header, "tracking_rms_nm,precision_rms_nm,tracking_max_nm,precision_max_nm,objective,gamma,alpha,crossover_hz");
  EXPECT_EQ(rows.size(), t["pareto"].size());
  std::filesystem::remove_all(dir);
}

TEST(Cli, TuneSummaryIsReadable) {
  const std::string tuned = (std::filesystem::temp_directory_path() / "resetlab_cli_tuned_summary.json").string();
  const CommandRun r = resetlab("tune --controller reset_b --budget 60 -o " + tuned);
  ASSERT_EQ(r.exitCode, 0) << r.out;
  for (const char* text : {"Objective (weighted)", "NLopt LN_SBPLX", "RMS tracking error (nm)", "pm>=40  holds",
                           "peak_s_db<=6  holds", "Pareto front", "Wrote the tuned design to"})
    EXPECT_NE(r.out.find(text), std::string::npos) << text << " in\n" << r.out;
  std::filesystem::remove(tuned);
}

TEST(Cli, TuneGivesTheSameResultOnAnyNumberOfThreads) {
  const std::string tuned = (std::filesystem::temp_directory_path() / "resetlab_cli_tuned_threads.json").string();
  const auto run = [&](const char* threads) {
    const CommandRun r = resetlab("tune --controller reset_b --budget 150 --seed 3 -o " + tuned + " --json", "/dev/null",
                                  std::string("RESETLAB_THREADS=") + threads);
    EXPECT_EQ(r.exitCode, 0) << r.out;
    nlohmann::json j = nlohmann::json::parse(r.out);
    j["search"].erase("seconds");
    return j;
  };
  EXPECT_EQ(run("1"), run("2"));
  std::filesystem::remove(tuned);
}

TEST(Cli, TuneBadInputExitsTwoAndWritesNothing) {
  const std::string err = (std::filesystem::temp_directory_path() / "resetlab_cli_tune_err.txt").string();
  const std::string out = (std::filesystem::temp_directory_path() / "resetlab_cli_never.json").string();
  std::filesystem::remove(out);
  const auto expectBad = [&](const std::string& args, const std::string& message) {
    EXPECT_EQ(resetlab("tune " + args + " -o " + out, err).exitCode, 2) << args;
    EXPECT_NE(readFile(err).find(message), std::string::npos) << args << ": " << readFile(err);
    EXPECT_FALSE(std::filesystem::exists(out)) << args;
  };
  expectBad("--controller reset_b --vary gamma,beta", "unknown tuning variable 'beta'");
  expectBad("--controller reset_b --vary gamma --bounds gamma=0.5:0.2", "--bounds gamma: the bounds 0.5:0.2 are empty");
  expectBad("--controller reset_b --bounds gamma=0.5", "expected NAME=LOW:HIGH");
  expectBad("--controller reset_b --bounds alpha=0.2:x", "'x' is not a number");
  expectBad("--controller reset_b --vary gamma --bounds alpha=0.5:1", "alpha is not varied");
  expectBad("--controller reset_b --constraint 'pm>40'", "constraint 'pm>40': expected '>=' or '<=' after 'pm'");
  expectBad("--controller reset_b --constraint 'overshoot<=5'", "unknown quantity 'overshoot'");
  expectBad("--controller pid --vary gamma", "is a PID and has no gamma");
  expectBad("--controller reset_c", "no controller named 'reset_c'");
  expectBad("--controller reset_b --objective tracking --weight 0.3", "--weight: the weight applies to --objective weighted");
  expectBad("--controller reset_b --budget 3", "--budget: must be a whole number of evaluations in [10, 1000000]");
  expectBad("", "--controller: name the controller to tune");
}

TEST(Cli, TuneWithAnInfeasibleConstraintSetExitsThree) {
  const std::string err = (std::filesystem::temp_directory_path() / "resetlab_cli_tune_err3.txt").string();
  const std::string out = (std::filesystem::temp_directory_path() / "resetlab_cli_never3.json").string();
  std::filesystem::remove(out);
  const CommandRun r = resetlab("tune --controller reset_b --budget 30 --constraint 'pm>=40' --constraint 'peak_s_db<=0' -o " + out, err);
  EXPECT_EQ(r.exitCode, 3);
  const std::string message = readFile(err);
  EXPECT_NE(message.find("no candidate satisfied every constraint in "), std::string::npos) << message;
  EXPECT_NE(message.find("peak_s_db<=0 ("), std::string::npos) << message;
  EXPECT_EQ(message.find("pm>=40 ("), std::string::npos) << message;  // that one holds
  EXPECT_NE(message.find("Nothing was written"), std::string::npos) << message;
  EXPECT_FALSE(std::filesystem::exists(out));
}

TEST(Cli, TuneTakesItsSettingsFromTheDesignFile) {
  auto j = nlohmann::json::parse(readFile(std::string(RESETLAB_EXAMPLES_DIR) + "/paper_design.json"));
  j["tuning"] = {{"controller", "reset_a"}, {"objective", "tracking"}, {"vary", {"alpha"}},
                 {"bounds", {{"alpha", {0.5, 1.0}}}}, {"budget", 40}};
  const std::string design = tempFile("resetlab_with_tuning.json", j.dump());
  const std::string out = (std::filesystem::temp_directory_path() / "resetlab_cli_tuned_a.json").string();
  const CommandRun r = resetlab("tune " + design + " -o " + out + " --json");
  ASSERT_EQ(r.exitCode, 0) << r.out;
  const nlohmann::json t = nlohmann::json::parse(r.out);
  EXPECT_EQ(t["controller"], "reset_a");
  EXPECT_EQ(t["objective"]["kind"], "tracking");
  EXPECT_EQ(t["search"]["budget"], 40);
  ASSERT_EQ(t["variables"].size(), 1u);
  EXPECT_EQ(t["variables"][0]["low"], 0.5);
  // The tuned file keeps the tuning object as it was.
  EXPECT_EQ(nlohmann::json::parse(readFile(out))["tuning"]["bounds"]["alpha"], nlohmann::json::array({0.5, 1.0}));
  std::filesystem::remove(out);
}

}  // namespace
