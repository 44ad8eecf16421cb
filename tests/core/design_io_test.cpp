// SPDX-License-Identifier: GPL-3.0-or-later
#include "resetlab/design/design_io.hpp"

#include <gtest/gtest.h>

#include <csignal>
#include <filesystem>
#include <sys/resource.h>
#include <fstream>
#include <nlohmann/json.hpp>

#include "resetlab/base/errors.hpp"
#include "test_helpers.hpp"

namespace resetlab {
namespace {

using nlohmann::json;

json paperJson() { return json::parse(paperDesignJson()); }

std::string messageOf(const json& j) {
  try {
    parseDesign(j.dump(), "test.json");
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(DesignIo, BuiltInPaperDesignHasTheThreeControllers) {
  const Design d = paperDesign();
  ASSERT_EQ(d.controllers.size(), 3u);
  EXPECT_EQ(d.controllers[0].name, "pid");
  EXPECT_EQ(d.controllers[1].name, "reset_a");
  EXPECT_EQ(d.controllers[2].name, "reset_b");
  EXPECT_EQ(d.controllers[2].crossoverHz, 200.0);
  EXPECT_TRUE(d.controllers[1].parameters.isAuto("gamma"));  // "auto"
  EXPECT_DOUBLE_EQ(d.plant.model.mass, 1.759);
  EXPECT_DOUBLE_EQ(d.scenario.trajectory.amplitude, 400e-9);
  EXPECT_DOUBLE_EQ(d.samplingHz, 20000.0);
}

TEST(DesignIo, ResourceFileIsTheBuiltInDesign) {
  std::ifstream in(std::string(RESETLAB_EXAMPLES_DIR) + "/paper_design.json");
  std::stringstream text;
  text << in.rdbuf();
  EXPECT_EQ(text.str(), paperDesignJson());
}

TEST(DesignIo, SaveLoadRoundTrip) {
  Design d = paperDesign();
  d.controllers[1].parameters.set("gamma", -0.25);
  d.controllers[2].parameters.set("gain_rule", std::string("match_pid_hf"));
  d.controllers[2].parameters.set("reference", std::string("pid"));
  d.scenario.feedforward.kind = FeedforwardKind::Inverse;
  d.scenario.noise.seed = 42;
  d.plant.model.mass = 2.5;
  const auto path = std::filesystem::temp_directory_path() / "resetlab_roundtrip.resetlab.json";
  saveDesign(d, path);
  const Design back = loadDesign(path);
  EXPECT_EQ(serializeDesign(back), serializeDesign(d));
  EXPECT_EQ(back.controllers[1].parameters.number("gamma"), -0.25);
  EXPECT_EQ(back.controllers[2].parameters.text("gain_rule"), "match_pid_hf");
  EXPECT_EQ(back.scenario.feedforward.kind, FeedforwardKind::Inverse);
  EXPECT_EQ(back.scenario.noise.seed, 42u);
  EXPECT_EQ(back.plant.model.mass, 2.5);
  std::filesystem::remove(path);
}

TEST(DesignIo, FailedSaveLeavesThePreviousFile) {
  const auto dir = std::filesystem::temp_directory_path() / "resetlab_no_such_dir_for_test";
  std::filesystem::remove_all(dir);
  EXPECT_THROW(saveDesign(paperDesign(), dir / "x.json"), InputError);
  EXPECT_FALSE(std::filesystem::exists(dir));
}

TEST(DesignIo, WriteFailingHalfwayKeepsThePreviousFile) {
  // Make the write itself fail part-way: a file-size limit of 4 KiB (SIGXFSZ ignored, so write()
  // returns EFBIG) while the new design is ~100 KiB. The old file must stay intact and no
  // temporary file may be left behind.
  namespace fs = std::filesystem;
  const fs::path dir = fs::temp_directory_path() / "resetlab_failing_write";
  fs::remove_all(dir);
  fs::create_directories(dir);
  const fs::path path = dir / "design.resetlab.json";
  Design old = paperDesign();
  saveDesign(old, path);
  const std::string before = serializeDesign(old);
  Design big = paperDesign();
  big.name = std::string(100000, 'x');
  struct rlimit saved {};
  getrlimit(RLIMIT_FSIZE, &saved);
  const auto previousHandler = std::signal(SIGXFSZ, SIG_IGN);
  struct rlimit limit = saved;
  limit.rlim_cur = 4096;
  ASSERT_EQ(setrlimit(RLIMIT_FSIZE, &limit), 0);
  EXPECT_THROW(saveDesign(big, path), InputError);
  setrlimit(RLIMIT_FSIZE, &saved);
  std::signal(SIGXFSZ, previousHandler);
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  EXPECT_EQ(text.str(), before);
  EXPECT_EQ(std::distance(fs::directory_iterator(dir), fs::directory_iterator()), 1);  // no temp file left
  fs::remove_all(dir);
}

struct BadCase {
  const char* what;
  std::function<void(json&)> edit;
  const char* mustMention;
};

std::string caseName(const BadCase& c) { return c.what; }
void PrintTo(const BadCase& c, std::ostream* os) { *os << c.what; }

class DesignValidation : public ::testing::TestWithParam<BadCase> {};

TEST_P(DesignValidation, NamesTheKeyAndWhatWasExpected) {
  json j = paperJson();
  GetParam().edit(j);
  const std::string msg = messageOf(j);
  ASSERT_FALSE(msg.empty()) << GetParam().what << ": no error";
  EXPECT_NE(msg.find(GetParam().mustMention), std::string::npos) << msg;
  EXPECT_NE(msg.find("test.json"), std::string::npos) << msg;
}

INSTANTIATE_TEST_SUITE_P(
    EveryPath, DesignValidation,
    ::testing::Values(
        BadCase{"schema", [](json& j) { j["schema"] = "resetlab.design/9"; }, "schema must be \"resetlab.design/1\""},
        BadCase{"schema missing", [](json& j) { j.erase("schema"); }, "schema"},
        BadCase{"unknown top key", [](json& j) { j["colour"] = 1; }, "unknown key colour"},
        BadCase{"unknown nested key", [](json& j) { j["plant"]["mas_kg"] = 1; }, "unknown key plant.mas_kg"},
        BadCase{"mass <= 0", [](json& j) { j["plant"]["mass_kg"] = -1; }, "plant.mass_kg must be > 0, got -1"},
        BadCase{"mass type", [](json& j) { j["plant"]["mass_kg"] = "heavy"; }, "plant.mass_kg must be a number"},
        BadCase{"damping", [](json& j) { j["plant"]["damping_ns_per_m"] = -2; }, "plant.damping_ns_per_m must be >= 0"},
        BadCase{"stiffness", [](json& j) { j["plant"]["stiffness_n_per_m"] = -2; }, "plant.stiffness_n_per_m"},
        BadCase{"plant kind", [](json& j) { j["plant"]["kind"] = "beam"; }, "plant.kind must be one of"},
        BadCase{"sampling", [](json& j) { j["sampling_hz"] = 0; }, "sampling_hz must be > 0"},
        BadCase{"controllers type", [](json& j) { j["controllers"] = 3; }, "controllers must be an array"},
        BadCase{"controllers empty", [](json& j) { j["controllers"] = json::array(); }, "controllers must be a list"},
        BadCase{"controller not object", [](json& j) { j["controllers"][0] = 1; }, "controllers[0] must be an object"},
        BadCase{"name missing", [](json& j) { j["controllers"][0].erase("name"); }, "controllers[0].name must be present"},
        BadCase{"name bad", [](json& j) { j["controllers"][0]["name"] = "P I D"; }, "controllers[0].name must be"},
        BadCase{"name duplicate", [](json& j) { j["controllers"][1]["name"] = "pid"; }, "unique"},
        BadCase{"kind", [](json& j) { j["controllers"][0]["kind"] = "lqr"; }, "controllers[0].kind must be one of"},
        BadCase{"crossover", [](json& j) { j["controllers"][1]["crossover_hz"] = -5; }, "controllers[1].crossover_hz must be > 0"},
        BadCase{"pm", [](json& j) { j["controllers"][1]["phase_margin_deg"] = 200; }, "controllers[1].phase_margin_deg"},
        BadCase{"gamma range", [](json& j) { j["controllers"][1]["gamma"] = 1.5; }, "controllers[1].gamma must be a number in (-1, 1]"},
        BadCase{"gamma -1", [](json& j) { j["controllers"][1]["gamma"] = -1.0; }, "controllers[1].gamma"},
        BadCase{"gamma word", [](json& j) { j["controllers"][1]["gamma"] = "automatic"; }, "controllers[1].gamma must be"},
        BadCase{"alpha", [](json& j) { j["controllers"][1]["alpha"] = 0; }, "controllers[1].alpha must be > 0"},
        BadCase{"ratio", [](json& j) { j["controllers"][1]["derivative_ratio"] = 0; }, "controllers[1].derivative_ratio"},
        BadCase{"integrator ratio", [](json& j) { j["controllers"][0]["integrator_ratio"] = -1; }, "controllers[0].integrator_ratio"},
        BadCase{"lowpass ratio", [](json& j) { j["controllers"][0]["lowpass_ratio"] = 0; }, "controllers[0].lowpass_ratio"},
        BadCase{"pid has no gamma", [](json& j) { j["controllers"][0]["gamma"] = 0.5; }, "unknown key controllers[0].gamma"},
        BadCase{"gain rule", [](json& j) { j["controllers"][2]["gain_rule"] = "max"; }, "controllers[2].gain_rule must be one of"},
        BadCase{"reference", [](json& j) { j["controllers"][2]["gain_rule"] = "match_pid_hf"; j["controllers"][2]["reference"] = "reset_a"; },
                "controllers[2].reference must be the name of a pid controller"},
        BadCase{"amplitude", [](json& j) { j["scenario"]["trajectory"]["amplitude_nm"] = 0; }, "scenario.trajectory.amplitude_nm must be > 0"},
        BadCase{"moves", [](json& j) { j["scenario"]["trajectory"]["moves"] = 2.5; }, "scenario.trajectory.moves must be a whole number"},
        BadCase{"snap", [](json& j) { j["scenario"]["trajectory"]["max_snap"] = -1; }, "scenario.trajectory.max_snap must be > 0"},
        BadCase{"settle", [](json& j) { j["scenario"]["trajectory"]["settle_s"] = -0.1; }, "scenario.trajectory.settle_s must be >= 0, got -0.1"},
        BadCase{"settle long", [](json& j) { j["scenario"]["trajectory"]["settle_s"] = 60; }, "scenario.trajectory.settle_s must be <= 10"},
        BadCase{"ff kind", [](json& j) { j["scenario"]["feedforward"]["kind"] = "third"; }, "scenario.feedforward.kind must be one of"},
        BadCase{"mismatch", [](json& j) { j["scenario"]["feedforward"]["mismatch"] = -1; }, "scenario.feedforward.mismatch"},
        BadCase{"noise", [](json& j) { j["scenario"]["noise"]["amplitude_nm"] = -3; }, "scenario.noise.amplitude_nm must be >= 0"},
        BadCase{"seed", [](json& j) { j["scenario"]["noise"]["seed"] = -3; }, "scenario.noise.seed must be >= 0"},
        BadCase{"window", [](json& j) { j["scenario"]["noise"]["window_s"] = 5; }, "scenario.noise.window_s must be in (0, duration_s]"},
        BadCase{"id stop", [](json& j) { j["scenario"]["identification"]["stop_hz"] = 1; }, "scenario.identification.stop_hz must be > start_hz"},
        BadCase{"id nyquist", [](json& j) { j["scenario"]["identification"]["stop_hz"] = 15000; }, "Nyquist"},
        BadCase{"id points", [](json& j) { j["scenario"]["identification"]["points"] = 0; }, "scenario.identification.points"},
        BadCase{"settle band", [](json& j) { j["scenario"]["settle_band_nm"] = 0; }, "scenario.settle_band_nm must be > 0, got 0"},
        BadCase{"settle band type", [](json& j) { j["scenario"]["settle_band_nm"] = "tight"; },
                "scenario.settle_band_nm must be a number"},
        BadCase{"probe", [](json& j) { j["probes"]["high_hz"] = 0; }, "probes.high_hz must be > 0"},
        BadCase{"scenario type", [](json& j) { j["scenario"] = 7; }, "scenario must be an object"}),
    testing::CaseNames());

TEST(DesignIo, MalformedJsonIsAnInputError) {
  try {
    parseDesign("{\"schema\": \"resetlab.design/1\",", "broken.json");
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("broken.json: not valid JSON"), std::string::npos) << e.what();
  }
  EXPECT_THROW(loadDesign("/nonexistent/design.json"), InputError);
  // A number beyond the range of double (found by the fuzzer) is an input error, not a crash.
  EXPECT_THROW(parseDesign(R"({"schema": "resetlab.design/1", "sampling_hz": 11e3089})"), InputError);
}

TEST(DesignIo, MissingSectionsTakeTheDefaults) {
  const Design d = parseDesign(R"({"schema": "resetlab.design/1",
    "controllers": [{"name": "pid", "kind": "pid"}]})", "minimal.json");
  EXPECT_EQ(d.controllers[0].crossoverHz, 150.0);
  EXPECT_EQ(d.samplingHz, 20000.0);
  EXPECT_EQ(d.scenario.feedforward.kind, FeedforwardKind::Acceleration);
  EXPECT_EQ(d.scenario.trajectory.settle, 0.05);
}

// DESIGN §4: the band of the move-and-settle time, 10 nm by default, in nm in the file.
TEST(DesignIo, TheSettleBandIsInNanometres) {
  EXPECT_EQ(paperDesign().scenario.settleBand, 10e-9);
  json j = paperJson();
  j["scenario"]["settle_band_nm"] = 2.5;
  const Design d = parseDesign(j.dump(), "test.json");
  EXPECT_DOUBLE_EQ(d.scenario.settleBand, 2.5e-9);
  EXPECT_DOUBLE_EQ(json::parse(serializeDesign(d))["scenario"]["settle_band_nm"].get<double>(), 2.5);
  EXPECT_EQ(parseDesign(serializeDesign(d)).scenario, d.scenario);
}

// DESIGN §6.3: every key has a default, `controllers` too: the paper's three.
TEST(DesignIo, ADesignWithoutControllersGetsThePapersThree) {
  const Design d = parseDesign(R"({"schema": "resetlab.design/1",
    "plant": {"mass_kg": 2.0, "damping_ns_per_m": 10.0, "stiffness_n_per_m": 10000.0}})", "stage-only.json");
  EXPECT_EQ(d.controllers, paperDesign().controllers);
  EXPECT_EQ(d.plant.model.mass, 2.0);
}

TEST(DesignIo, ReadingAFileKeepsItsText) {
  namespace fs = std::filesystem;
  const fs::path dir = fs::temp_directory_path() / "resetlab_design_source";
  fs::create_directories(dir);
  const fs::path path = dir / "d.json";
  {
    std::ofstream out(path);
    out << paperDesignJson();
  }
  const DesignSource source = readDesignFile(path);
  EXPECT_EQ(source.text, paperDesignJson());
  EXPECT_EQ(source.origin, path.string());
  EXPECT_EQ(source.design.controllers, paperDesign().controllers);
  EXPECT_EQ(paperDesignSource().origin, "built-in paper design");
  fs::remove_all(dir);
}

json withTuning(const json& tuning) {
  json j = paperJson();
  j["tuning"] = tuning;
  return j;
}

TEST(DesignIo, TuningObjectRoundTrips) {
  const json t = {{"controller", "reset_b"},
                  {"objective", "tracking"},
                  {"precision", "max"},
                  {"weight", 0.25},
                  {"vary", {"crossover", "gamma"}},
                  {"bounds", {{"gamma", {-0.8, 0.2}}, {"crossover", {120.0, 330.0}}}},
                  {"constraints", {"pm>=42.5", " peak_s_db <= 6", "h_beta"}},
                  {"seed", 7},
                  {"budget", 500}};
  const Design d = parseDesign(withTuning(t).dump(), "test.json");
  ASSERT_TRUE(d.tuning);
  const TuningSettings& s = *d.tuning;
  EXPECT_EQ(s.controller, "reset_b");
  EXPECT_EQ(s.objective, TuningObjective::Tracking);
  EXPECT_EQ(s.precision, PrecisionMeasure::Max);
  EXPECT_EQ(s.trackingWeight, 0.25);
  EXPECT_EQ(s.vary, (std::vector<TuningVariable>{"crossover", "gamma"}));
  EXPECT_EQ(s.bounds.at("gamma"), (VariableBounds{-0.8, 0.2}));
  ASSERT_EQ(s.constraints.size(), 3u);
  EXPECT_EQ(toString(s.constraints[1]), "peak_s_db<=6");
  EXPECT_EQ(s.seed, 7u);
  EXPECT_EQ(s.budget, 500);
  const Design again = parseDesign(serializeDesign(d), "again.json");
  EXPECT_EQ(again.tuning, d.tuning);
  EXPECT_EQ(serializeDesign(again), serializeDesign(d));
  // A design without one writes none.
  EXPECT_EQ(json::parse(serializeDesign(paperDesign())).count("tuning"), 0u);
  EXPECT_FALSE(parseDesign(serializeDesign(paperDesign())).tuning);
}

TEST(DesignIo, TuningObjectErrorsNameTheKey) {
  EXPECT_NE(messageOf(withTuning({{"budget", 500}, {"speed", 1}})).find("unknown key tuning.speed"), std::string::npos);
  EXPECT_NE(messageOf(withTuning({{"vary", {"gamma", "beta"}}})).find("tuning.vary[1]: unknown tuning variable 'beta'"),
            std::string::npos);
  EXPECT_NE(messageOf(withTuning({{"vary", "gamma"}})).find("tuning.vary must be an array of variable names"),
            std::string::npos);
  EXPECT_NE(messageOf(withTuning({{"constraints", {"pm>40"}}})).find("tuning.constraints[0]: constraint 'pm>40'"),
            std::string::npos);
  EXPECT_NE(messageOf(withTuning({{"vary", {"gamma"}}, {"bounds", {{"gamma", {0.5}}}}}))
                .find("tuning.bounds.gamma must be [LOW, HIGH]"),
            std::string::npos);
  EXPECT_NE(messageOf(withTuning({{"controller", "reset_b"}, {"vary", {"gamma"}}, {"bounds", {{"gamma", {0.5, 0.1}}}}}))
                .find("test.json: tuning.bounds.gamma: the bounds 0.5:0.1 are empty"),
            std::string::npos);
  EXPECT_NE(messageOf(withTuning({{"controller", "nobody"}})).find("tuning.controller: the design has no controller named 'nobody'"),
            std::string::npos);
  EXPECT_NE(messageOf(withTuning({{"objective", "speed"}})).find("tuning.objective must be one of"), std::string::npos);
}

}  // namespace
}  // namespace resetlab
