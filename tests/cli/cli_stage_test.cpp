// SPDX-License-Identifier: GPL-3.0-or-later
// End-to-end: a measured stage (DESIGN §3.12, §6.3). The default stage exported with
// `frf --response plant` and read back as data must design like the model it came from; the
// printed FRF is the closed form 1/(ms² + cs + k)·e^{−sτ}; bad data give exit 2 and a message
// naming the file, the line and what was expected.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <complex>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <numbers>
#include <string>

#include "cli_run.hpp"

namespace {

namespace fs = std::filesystem;

// A scratch folder per test, removed at the end.
class StageFolder : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("resetlab_stage_" + std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string path(const std::string& name) const { return (dir_ / name).string(); }
  std::string write(const std::string& name, const std::string& text) const {
    std::ofstream(dir_ / name) << text;
    return path(name);
  }
  // A design whose plant is the FRF in `file` (relative to the design), the paper's controllers.
  std::string frfDesign(const std::string& file, bool fitDelay = false) const {
    return write("design.json", R"({"schema": "resetlab.design/1", "plant": {"kind": "frf", "file": ")" + file +
                                    R"(", "fit_delay": )" + (fitDelay ? "true" : "false") + "}}");
  }

  fs::path dir_;
};

TEST_F(StageFolder, ThePrintedPlantIsTheMassSpringDamperWithItsDelay) {
  const double m = 1.759, c = 24.52, k = 2.137e5, tau = 1e-4;
  const std::string design = write("delayed.json", R"({"schema": "resetlab.design/1", "plant": {"delay_s": 1e-4}})");
  const CommandRun r = resetlab("frf " + design + " --response plant --hz 10,55,150,1000");
  ASSERT_EQ(r.exitCode, 0) << r.out;
  std::string header;
  const auto rows = parseCsv(r.out, &header);
  EXPECT_EQ(header, "hz,re,im,mag_db,phase_deg");
  ASSERT_EQ(rows.size(), 4u);
  for (const auto& row : rows) {
    const double w = 2.0 * std::numbers::pi * row[0];
    const std::complex<double> s(0.0, w);
    const std::complex<double> p = std::exp(-s * tau) / (m * s * s + c * s + k);
    EXPECT_NEAR(row[1], p.real(), 1e-9 * std::abs(p)) << row[0];
    EXPECT_NEAR(row[2], p.imag(), 1e-9 * std::abs(p)) << row[0];
    EXPECT_NEAR(row[3], 20.0 * std::log10(std::abs(p)), 1e-6) << row[0];
  }
}

TEST_F(StageFolder, TheDefaultStageReadBackAsDataDesignsLikeTheModel) {
  const CommandRun exported = resetlab("frf --response plant --range 1:10000:2000");
  ASSERT_EQ(exported.exitCode, 0);
  write("stage.csv", exported.out);
  const CommandRun model = resetlab("analyze --json");
  const CommandRun data = resetlab("analyze " + frfDesign("stage.csv") + " --json");
  ASSERT_EQ(model.exitCode, 0) << model.out;
  ASSERT_EQ(data.exitCode, 0) << data.out;
  const auto jm = nlohmann::json::parse(model.out), jd = nlohmann::json::parse(data.out);
  EXPECT_EQ(jd["plant"]["kind"], "frf");
  EXPECT_EQ(jd["plant"]["points"], 2000);
  // The fit of noise-free data recovers the model (0.1 %).
  const auto& fitted = jd["plant"]["simulated_model"];
  EXPECT_NEAR(fitted["mass_kg"].get<double>(), 1.759, 1e-3 * 1.759);
  EXPECT_NEAR(fitted["damping_ns_per_m"].get<double>(), 24.52, 1e-3 * 24.52);
  EXPECT_NEAR(fitted["stiffness_n_per_m"].get<double>(), 2.137e5, 1e-3 * 2.137e5);
  for (const char* name : {"pid", "reset_a", "reset_b"}) {
    const auto& a = jm["controllers"][name];
    const auto& b = jd["controllers"][name];
    for (const char* key : {"kp", "crossover_hz", "lf_gain_db", "hf_gain_db"})
      EXPECT_NEAR(b[key].get<double>(), a[key].get<double>(), 1e-3 * std::abs(a[key].get<double>())) << name << "." << key;
    EXPECT_NEAR(b["phase_margin_deg"].get<double>(), a["phase_margin_deg"].get<double>(), 0.05) << name;
    EXPECT_NEAR(b["peak_sensitivity_db"].get<double>(), a["peak_sensitivity_db"].get<double>(),
                std::max(0.05, 1e-3 * std::abs(a["peak_sensitivity_db"].get<double>()))) << name;
    if (a["gamma"].is_number()) {
      EXPECT_NEAR(b["gamma"].get<double>(), a["gamma"].get<double>(), 1e-3 * std::abs(a["gamma"].get<double>())) << name;
    }
    // The same stability verdicts from the data (Nyquist, FRF H_β) as from the state space.
    EXPECT_EQ(b["stability"]["base_linear"], a["stability"]["base_linear"]) << name;
    EXPECT_EQ(b["stability"]["h_beta"], a["stability"]["h_beta"]) << name;
  }
}

// The two-mass stage of tests/core/synthetic_frf.hpp, closed form: a flexible mode near 800 Hz.
std::complex<double> twoMass(double hz, double tau) {
  const double m1 = 1.759, c1 = 24.52, k1 = 2.137e5, m2 = 0.2, c2 = 20.0, k2 = 4.5e6;
  const std::complex<double> s(0.0, 2.0 * std::numbers::pi * hz);
  const std::complex<double> second = m2 * s * s + c2 * s + k2, coupling = c2 * s + k2;
  return std::exp(-s * tau) * second / ((m1 * s * s + (c1 + c2) * s + k1 + k2) * second - coupling * coupling);
}

// Written with `digits` significant digits: 17 read back exactly, 6 round each value by ~10⁻⁶.
std::string twoMassCsv(int digits = 17) {
  std::string csv = "hz,re,im\n";
  char line[128];
  for (int i = 0; i < 2000; ++i) {
    const double hz = std::pow(10.0, 4.0 * i / 1999.0);
    const std::complex<double> p = twoMass(hz, 1e-4);
    std::snprintf(line, sizeof line, "%.17g,%.*g,%.*g\n", hz, digits, p.real(), digits, p.imag());
    csv += line;
  }
  return csv;
}

TEST_F(StageFolder, AMeasuredStageRunsItsFullOrderModelAndPrintsIt) {
  write("two_mass.csv", twoMassCsv());
  const std::string design = frfDesign("two_mass.csv", true);
  const CommandRun json = resetlab("analyze " + design + " --json");
  ASSERT_EQ(json.exitCode, 0) << json.out;
  const auto model = nlohmann::json::parse(json.out)["plant"]["time_domain_model"];
  EXPECT_EQ(model["kind"], "full_order");
  EXPECT_EQ(model["order"], 4);
  EXPECT_EQ(model["order_chosen"], true);
  EXPECT_LT(model["band"]["worst_magnitude_error_db"].get<double>(), 0.01);
  EXPECT_LT(model["all"]["worst_phase_error_deg"].get<double>(), 0.1);
  EXPECT_NEAR(model["delay_s"].get<double>(), 1e-4, 1e-6);
  const CommandRun text = resetlab("analyze " + design);
  ASSERT_EQ(text.exitCode, 0);
  EXPECT_NE(text.out.find("Time domain: on the full-order model (vector fit, order 4"), std::string::npos) << text.out;
  // The printed model is the closed form to the fit's accuracy, its delay included.
  const CommandRun r = resetlab("frf " + design + " --response plant_model --hz 10,55,150,790,800,3000");
  ASSERT_EQ(r.exitCode, 0) << r.out;
  std::string header;
  const auto rows = parseCsv(r.out, &header);
  EXPECT_EQ(header, "hz,re,im,mag_db,phase_deg");
  ASSERT_EQ(rows.size(), 6u);
  for (const auto& row : rows) {
    const std::complex<double> p = twoMass(row[0], 1e-4);
    EXPECT_LT(std::abs(std::complex<double>(row[1], row[2]) - p), 1e-3 * std::abs(p)) << row[0];
  }
}

TEST_F(StageFolder, TheModelKeysAreCheckedAndAnUnfittableTargetSaysWhy) {
  write("two_mass.csv", twoMassCsv());
  const std::string err = path("err.txt");
  const std::string zero =
      write("zero.json", R"({"schema": "resetlab.design/1", "plant": {"kind": "frf", "file": "two_mass.csv", "model_order": 0}})");
  CommandRun r = resetlab("analyze " + zero, err);
  EXPECT_EQ(r.exitCode, 2);
  EXPECT_NE(readFile(err).find("plant.model_order"), std::string::npos) << readFile(err);
  const std::string negative = write(
      "negative.json", R"({"schema": "resetlab.design/1", "plant": {"kind": "frf", "file": "two_mass.csv", "model_error_db": -1}})");
  r = resetlab("analyze " + negative, err);
  EXPECT_EQ(r.exitCode, 2);
  EXPECT_NE(readFile(err).find("plant.model_error_db"), std::string::npos) << readFile(err);
  write("rounded.csv", twoMassCsv(6));  // no model is within 10⁻⁹ dB of the rounded values
  const std::string tight = write(
      "tight.json", R"({"schema": "resetlab.design/1", "plant": {"kind": "frf", "file": "rounded.csv", "model_error_db": 1e-9}})");
  r = resetlab("frf " + tight + " --response plant_model --hz 100", err);
  EXPECT_EQ(r.exitCode, 3);
  EXPECT_NE(readFile(err).find("no model order up to 20 fits the measured FRF"), std::string::npos) << readFile(err);
  // The mass-spring-damper, as before, on request.
  const std::string msd = write("msd.json", R"({"schema": "resetlab.design/1", "plant": {"kind": "frf", "file": )"
                                            R"("two_mass.csv", "model_order": "mass_spring_damper"}})");
  r = resetlab("analyze " + msd + " --json");
  ASSERT_EQ(r.exitCode, 0) << r.out;
  EXPECT_EQ(nlohmann::json::parse(r.out)["plant"]["time_domain_model"]["kind"], "mass_spring_damper");
}

struct BadData {
  const char* name;
  std::string csv;  // empty: no file at all
  const char* expected;
};

std::string rows(int count, int from = 1) {
  std::string s;
  for (int i = 0; i < count; ++i) s += std::to_string(from + i) + ",1e-6,-1e-8\n";
  return s;
}

TEST_F(StageFolder, BadDataExitTwoNamingTheFileTheLineAndTheExpectation) {
  const BadData cases[] = {
      {"non_increasing", "hz,re,im\n" + rows(5) + "3,1e-6,-1e-8\n" + rows(6, 20), "stage.csv:7"},
      {"nan_field", "hz,re,im\n" + rows(5) + "6,nan,-1e-8\n" + rows(6, 20), "stage.csv:7"},
      {"empty_field", "hz,re,im\n" + rows(5) + "6,,-1e-8\n" + rows(6, 20), "stage.csv:7"},
      {"few_points", "hz,re,im\n" + rows(9), "at least 10"},
      {"unknown_header", "freq,gain,angle\n" + rows(12), "stage.csv:1: expected the header"},
      {"missing", "", "stage.csv"},
  };
  for (const BadData& c : cases) {
    fs::remove(path("stage.csv"));
    if (!c.csv.empty()) write("stage.csv", c.csv);
    const std::string design = frfDesign("stage.csv");
    const std::string err = path("err.txt");
    const CommandRun r = resetlab("analyze " + design, err);
    EXPECT_EQ(r.exitCode, 2) << c.name;
    const std::string message = readFile(err);
    EXPECT_NE(message.find("plant.file"), std::string::npos) << c.name << ": " << message;
    EXPECT_NE(message.find(path("stage.csv")), std::string::npos) << c.name << ": " << message;
    EXPECT_NE(message.find(c.expected), std::string::npos) << c.name << ": " << message;
    EXPECT_TRUE(r.out.empty()) << c.name << ": " << r.out;
  }
}

TEST_F(StageFolder, ADeviceIsNotReadForEver) {
  const std::string err = path("err.txt");
  const CommandRun r = resetlab("analyze " + frfDesign("/dev/zero"), err);
  EXPECT_EQ(r.exitCode, 2);
  EXPECT_NE(readFile(err).find("/dev/zero: is not a regular file"), std::string::npos) << readFile(err);
}

TEST_F(StageFolder, AProbeOutsideTheDataNamesTheFrequency) {
  write("stage.csv", "hz,re,im\n" + rows(20, 10));  // 10–29 Hz only: no crossover, no probes
  const std::string err = path("err.txt");
  const CommandRun r = resetlab("analyze " + frfDesign("stage.csv"), err);
  EXPECT_EQ(r.exitCode, 3);
  // Each controller's note names the crossover outside the data; the fit names the empty band.
  EXPECT_NE(r.out.find("covers 10–29 Hz; 150 Hz is outside it"), std::string::npos) << r.out;
  EXPECT_NE((r.out + readFile(err)).find("the crossover band 75–400 Hz holds 0 points"), std::string::npos) << r.out;
}

}  // namespace
