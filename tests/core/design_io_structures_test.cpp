// SPDX-License-Identifier: GPL-3.0-or-later
// The design file's structures (DESIGN §6.3): the kinds cglp, clegg, pci and reset with their
// blocks, the reset_pid placement and shaping filters — round trips and messages naming the key.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <nlohmann/json.hpp>

#include "resetlab/design/design_io.hpp"
#include "resetlab/study/study.hpp"
#include "resetlab/base/errors.hpp"
#include "test_helpers.hpp"

namespace resetlab {
namespace {

using nlohmann::json;

json withControllers(json controllers) {
  return {{"schema", "resetlab.design/1"}, {"controllers", std::move(controllers)}};
}

// Every new kind once, and the blocks in both forms.
json everyStructure() {
  return withControllers(json::array({
      {{"name", "pid"}, {"kind", "pid"}},
      {{"name", "after"}, {"kind", "reset_pid"}, {"placement", "after"}, {"gamma", -0.2}},
      {{"name", "shaped"}, {"kind", "reset_pid"}, {"shaping_filter", {{"num", {1}}, {"den", {1e-4, 0.01, 1}}}}},
      {{"name", "cglp"}, {"kind", "cglp"}, {"cglp_phase_deg", 25}, {"reset_ratio", 4}, {"taming_ratio", 8}, {"alpha", 0.8}},
      {{"name", "clegg"}, {"kind", "clegg"}, {"gamma", -0.1}},
      {{"name", "pci"}, {"kind", "pci"}, {"pci_weight", 0.3}, {"shaping_filter", {{"num", {0.01, 1}}, {"den", {0.001, 1}}}}},
      {{"name", "general"},
       {"kind", "reset"},
       {"kp", "auto"},
       {"gamma", 0.1},
       {"pre", {{"num", {1}}, {"den", {1}}}},
       {"reset", {{"A", {{-10.0, 0.0}, {1.0, -30.0}}}, {"B", {10.0, 0.0}}, {"C", {{0.0, 30.0}}}}},
       {"parallel", {{"num", {0.1}}, {"den", {1}}}},
       {"post", {{"num", {1, 100}}, {"den", {0.001, 1, 0}}}}},
      {{"name", "partial"},
       {"kind", "reset"},
       {"kp", 3.5e5},
       {"reset", {{"num", {1}}, {"den", {0.01, 0.3, 1}}, {"A_rho", {{0.0, 0.0}, {0.0, 1.0}}}}},
       {"post", {{"A", 0}, {"B", 1}, {"C", 1}, {"D", 2}}}},
  }));
}

std::string messageOf(const json& j) {
  try {
    parseDesign(j.dump(), "test.json");
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(DesignStructures, EveryKindReadsAsWritten) {
  const Design d = parseDesign(everyStructure().dump(), "structures.json");
  ASSERT_EQ(d.controllers.size(), 8u);
  EXPECT_EQ(d.controllers[1].parameters.text("placement"), "after");
  ASSERT_TRUE(d.controllers[2].shapingFilter);
  EXPECT_EQ(d.controllers[2].shapingFilter->den, (Polynomial{1e-4, 0.01, 1.0}));
  EXPECT_EQ(d.controllers[3].kind, "cglp");
  EXPECT_TRUE(d.controllers[3].parameters.isAuto("gamma"));  // "auto" by default
  EXPECT_EQ(d.controllers[3].parameters.number("cglp_phase_deg"), 25.0);
  EXPECT_EQ(d.controllers[3].parameters.number("reset_ratio"), 4.0);
  EXPECT_EQ(d.controllers[4].parameters.number("gamma"), -0.1);
  EXPECT_EQ(d.controllers[5].parameters.number("pci_weight"), 0.3);
  const ControllerSpec& general = d.controllers[6];
  ASSERT_TRUE(general.parameters.block("reset"));
  const StateSpace& r = std::get<StateSpace>(*general.parameters.block("reset"));
  EXPECT_EQ(r.B.rows(), 2);  // a plain list is a column for B
  EXPECT_EQ(r.C.cols(), 2);
  EXPECT_EQ(r.D(0, 0), 0.0);  // D defaults to 0
  EXPECT_TRUE(general.parameters.isAuto("kp"));
  EXPECT_EQ(general.parameters.number("gamma"), 0.1);
  const ControllerSpec& partial = d.controllers[7];
  EXPECT_EQ(partial.parameters.number("kp"), 3.5e5);
  ASSERT_TRUE(partial.parameters.matrix("A_rho"));
  EXPECT_EQ(partial.parameters.matrix("A_rho")->rows(), 2);
  EXPECT_EQ(std::get<StateSpace>(*partial.parameters.block("post")).D(0, 0), 2.0);
  // The chain the structure builds: R's states from the state-space form (or ss() of its
  // transfer function), A_ρ as given or γI.
  const auto study = runStudy(d);
  const ControllerResult& tunedGeneral = study->controllers[6];
  const ControllerResult& tunedPartial = study->controllers[7];
  ASSERT_TRUE(tunedGeneral.ok()) << *tunedGeneral.error;
  ASSERT_TRUE(tunedPartial.ok()) << *tunedPartial.error;
  EXPECT_EQ(tunedGeneral.controller.resetElement->aRho, 0.1 * Eigen::MatrixXd::Identity(2, 2));
  EXPECT_EQ(tunedPartial.controller.resetElement->resetStateCount(), 1);
}

TEST(DesignStructures, SaveAndLoadRoundTripExactly) {
  const Design d = parseDesign(everyStructure().dump(), "structures.json");
  const std::string text = serializeDesign(d);
  const Design back = parseDesign(text, "again.json");
  EXPECT_EQ(back.controllers, d.controllers);
  EXPECT_EQ(serializeDesign(back), text);
  const auto path = std::filesystem::temp_directory_path() / "resetlab_structures.resetlab.json";
  saveDesign(d, path);
  EXPECT_EQ(loadDesign(path).controllers, d.controllers);
  std::filesystem::remove(path);
}

TEST(DesignStructures, ThePapersKindsAreWrittenAsBefore) {
  // No new keys for a reset_pid with its defaults: the paper's design reads back to its own text.
  const json paper = json::parse(serializeDesign(paperDesign()));
  for (const json& c : paper["controllers"]) {
    EXPECT_FALSE(c.contains("placement"));
    EXPECT_FALSE(c.contains("shaping_filter"));
  }
}

TEST(DesignStructures, TheFuzzCorpusParsesOrIsRejectedAndRoundTrips) {
  // The fuzzer's invariant (tests/fuzz/fuzz_design_file.cpp) on its seed corpus, without libFuzzer.
  const std::filesystem::path corpus = std::filesystem::path(RESETLAB_TEST_DATA_DIR) / ".." / "fuzz" / "corpus" / "design";
  int parsed = 0;
  for (const auto& entry : std::filesystem::directory_iterator(corpus)) {
    std::ifstream in(entry.path(), std::ios::binary);
    const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    try {
      const Design d = parseDesign(text, entry.path().filename().string());
      const std::string again = serializeDesign(d);
      EXPECT_EQ(serializeDesign(parseDesign(again, "again.json")), again) << entry.path();
      ++parsed;
    } catch (const InputError&) {
    }
  }
  EXPECT_GE(parsed, 6);
}

struct BadStructure {
  const char* what;
  json controller;
  const char* mustMention;
};

std::string caseName(const BadStructure& c) { return c.what; }
void PrintTo(const BadStructure& c, std::ostream* os) { *os << c.what; }

class DesignStructureValidation : public ::testing::TestWithParam<BadStructure> {};

TEST_P(DesignStructureValidation, NamesTheKeyAndWhatWasExpected) {
  const std::string msg = messageOf(withControllers(json::array({{{"name", "p"}, {"kind", "pid"}}, GetParam().controller})));
  ASSERT_FALSE(msg.empty()) << GetParam().what << ": no error";
  EXPECT_NE(msg.find(GetParam().mustMention), std::string::npos) << msg;
  EXPECT_NE(msg.find("test.json"), std::string::npos) << msg;
}

json resetKind(json reset) { return {{"name", "r"}, {"kind", "reset"}, {"reset", std::move(reset)}}; }

const json kTwoStates = {{"A", {{-1.0, 0.0}, {0.0, -2.0}}}, {"B", {1.0, 1.0}}, {"C", {{1.0, 1.0}}}};

json with(json j, const char* key, json value) {
  j[key] = std::move(value);
  return j;
}

INSTANTIATE_TEST_SUITE_P(
    EveryKind, DesignStructureValidation,
    ::testing::Values(
        BadStructure{"kind", {{"name", "x"}, {"kind", "lead"}}, "controllers[1].kind must be one of"},
        BadStructure{"A_rho size", resetKind(with(kTwoStates, "A_rho", {{0, 0, 0}, {0, 1, 0}, {0, 0, 1}})),
                     "controllers[1].reset.A_rho must be 2×2, got 3×3"},
        BadStructure{"B size", resetKind(with(kTwoStates, "B", {1.0, 1.0, 1.0})), "controllers[1].reset.B must be 2×1, got 3×1"},
        BadStructure{"C size", resetKind(with(kTwoStates, "C", {{1.0}})), "controllers[1].reset.C must be 1×2, got 1×1"},
        BadStructure{"A not square", resetKind(with(kTwoStates, "A", {{1.0, 2.0}})), "controllers[1].reset.A must be 1×1, got 1×2"},
        BadStructure{"ragged", resetKind(with(kTwoStates, "A", {{1.0, 2.0}, {1.0}})), "controllers[1].reset.A[1] must be a row of 2"},
        BadStructure{"entry type", resetKind(with(kTwoStates, "A", {{1.0, "x"}, {1.0, 2.0}})), "controllers[1].reset.A[0][1] must be a number"},
        BadStructure{"no reset", {{"name", "r"}, {"kind", "reset"}}, "controllers[1].reset must be present"},
        BadStructure{"static R", resetKind({{"num", {2}}, {"den", {1}}}), "controllers[1].reset must be a block with at least one state"},
        BadStructure{"both forms", resetKind(with(kTwoStates, "num", {1})), "controllers[1].reset must be a transfer function"},
        BadStructure{"tf half", resetKind({{"num", {1}}}), "controllers[1].reset.num must be given with den"},
        BadStructure{"unknown block key", resetKind(with(kTwoStates, "E", 1)), "unknown key controllers[1].reset.E"},
        BadStructure{"improper pre", with(resetKind(kTwoStates), "pre", {{"num", {1, 0, 0}}, {"den", {1, 1}}}),
                     "controllers[1].pre must be a proper transfer function"},
        BadStructure{"zero den", with(resetKind(kTwoStates), "post", {{"num", {1}}, {"den", {0, 0}}}),
                     "controllers[1].post.den must be a polynomial that is not zero"},
        BadStructure{"A_rho and gamma", with(resetKind(with(kTwoStates, "A_rho", {{0, 0}, {0, 1}})), "gamma", 0.2),
                     "controllers[1].gamma must be absent when reset.A_rho is given"},
        BadStructure{"auto gamma fixed kp", with(resetKind(kTwoStates), "kp", 2.0), "controllers[1].kp must be \"auto\" when gamma"},
        BadStructure{"kp", with(with(resetKind(kTwoStates), "kp", -2.0), "gamma", 0.0), "controllers[1].kp must be > 0"},
        BadStructure{"kp word", with(resetKind(kTwoStates), "kp", "big"), "controllers[1].kp must be a number > 0 or \"auto\""},
        BadStructure{"reset has no ratios", with(resetKind(kTwoStates), "integrator_ratio", 10),
                     "unknown key controllers[1].integrator_ratio"},
        BadStructure{"pid shaping", {{"name", "x"}, {"kind", "pid"}, {"shaping_filter", {{"num", {1}}, {"den", {1}}}}},
                     "controllers[1].shaping_filter must be absent for a pid"},
        BadStructure{"shaping improper", {{"name", "x"}, {"kind", "clegg"}, {"shaping_filter", {{"num", {1, 0}}, {"den", {1}}}}},
                     "controllers[1].shaping_filter must be a proper transfer function"},
        BadStructure{"shaping is a tf", {{"name", "x"}, {"kind", "clegg"}, {"shaping_filter", {{"A", 1}}}},
                     "controllers[1].shaping_filter.num must be given with den"},
        BadStructure{"placement", {{"name", "x"}, {"kind", "reset_pid"}, {"placement", "middle"}},
                     "controllers[1].placement must be one of \"before\", \"after\""},
        BadStructure{"clegg auto", {{"name", "x"}, {"kind", "clegg"}, {"gamma", "auto"}}, "controllers[1].gamma must be a number in (-1, 1]"},
        BadStructure{"clegg range", {{"name", "x"}, {"kind", "clegg"}, {"gamma", 1.5}}, "controllers[1].gamma must be a number in (-1, 1]"},
        BadStructure{"pci weight", {{"name", "x"}, {"kind", "pci"}, {"pci_weight", 1.5}}, "controllers[1].pci_weight must be in [0, 1]"},
        BadStructure{"pci gamma", {{"name", "x"}, {"kind", "pci"}, {"gamma", 0.5}}, "unknown key controllers[1].gamma"},
        BadStructure{"cglp phase", {{"name", "x"}, {"kind", "cglp"}, {"cglp_phase_deg", 95}}, "controllers[1].cglp_phase_deg must be in (0, 90)"},
        BadStructure{"cglp ratio", {{"name", "x"}, {"kind", "cglp"}, {"reset_ratio", 0}}, "controllers[1].reset_ratio must be > 0"},
        BadStructure{"cglp taming", {{"name", "x"}, {"kind", "cglp"}, {"taming_ratio", -1}}, "controllers[1].taming_ratio must be > 0"},
        BadStructure{"cglp gain rule", {{"name", "x"}, {"kind", "cglp"}, {"gain_rule", "crossover"}}, "unknown key controllers[1].gain_rule"},
        BadStructure{"growing R", resetKind({{"A", {{1e308}}}, {"B", {{1.0}}}, {"C", {{1.0}}}}),
                     "controllers[1].reset.A must be a stable or integrating reset element (poles with real part <= 0), got "
                     "a pole with real part 1e+308"},
        BadStructure{"growing R in a pair", resetKind(with(kTwoStates, "A", {{0.0, 4.0}, {-1.0, 0.5}})),
                     "controllers[1].reset.A must be a stable or integrating reset element (poles with real part <= 0), got "
                     "a pole with real part 0.25"},
        BadStructure{"growing R as a tf", resetKind({{"num", {1}}, {"den", {1, -3}}}),
                     "controllers[1].reset.den must be a stable or integrating reset element (poles with real part <= 0), got "
                     "a pole with real part 3"},
        BadStructure{"huge block", resetKind({{"num", {1}}, {"den", json(std::vector<double>(30, 1.0))}}),
                     "controllers[1].reset must be of order <= 20"}),
    testing::CaseNames());

}  // namespace
}  // namespace resetlab
