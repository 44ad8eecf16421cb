// SPDX-License-Identifier: GPL-3.0-or-later
// What an export writes and refuses: C names, the header's contract (DESIGN §6.4), the JSON
// schema, the design's digest, and writing all files or none.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <nlohmann/json.hpp>

#include "exported_c.hpp"
#include "resetlab/export/controller_export.hpp"
#include "resetlab/design/design_io.hpp"
#include "resetlab/base/errors.hpp"
#include "resetlab/base/sha256.hpp"

namespace resetlab {
namespace {

namespace fs = std::filesystem;

const ControllerExport& paperResetB() {
  static const ControllerExport e = controllerExport(paperDesignSource(), "reset_b");
  return e;
}

std::string messageOf(const std::function<void()>& f) {
  try {
    f();
  } catch (const std::exception& e) {
    return e.what();
  }
  return {};
}

TEST(ControllerExport, CIdentifiers) {
  for (const char* good : {"pid", "reset_b", "_x", "R2", "a_1_b"}) EXPECT_TRUE(isCIdentifier(good)) << good;
  for (const char* bad : {"", "2dof", "reset-b", "reset b", "pid.1", "ré"}) EXPECT_FALSE(isCIdentifier(bad)) << bad;
  EXPECT_EQ(cIdentifierFor("reset-b"), "reset_b");
  EXPECT_EQ(cIdentifierFor("2dof"), "_2dof");
  EXPECT_EQ(cIdentifierFor("a b.c"), "a_b_c");
  EXPECT_EQ(cIdentifierFor(""), "_");
  EXPECT_TRUE(isCIdentifier(cIdentifierFor("ré")));
}

TEST(ControllerExport, UnknownControllerIsNamed) {
  const std::string m = messageOf([] { (void)controllerExport(paperDesignSource(), "reset_c"); });
  EXPECT_NE(m.find("'reset_c'"), std::string::npos) << m;
  EXPECT_THROW((void)controllerExport(paperDesignSource(), "reset_c"), InputError);
}

TEST(ControllerExport, ANameThatIsNotACIdentifierSaysHowItMaps) {
  DesignSource source = paperDesignSource();
  source.design.controllers[1].name = "reset-a";
  EXPECT_THROW((void)controllerExport(source, "reset-a"), InputError);
  const std::string m = messageOf([&] { (void)controllerExport(source, "reset-a"); });
  EXPECT_NE(m.find("'reset-a' is not a C identifier"), std::string::npos) << m;
  EXPECT_NE(m.find("--c-name reset_a"), std::string::npos) << m;
  const ControllerExport e = controllerExport(source, "reset-a", "reset_a");
  EXPECT_EQ(e.cName, "reset_a");
  EXPECT_EQ(e.name, "reset-a");
  EXPECT_THROW((void)controllerExport(source, "reset-a", "bad name"), InputError);
}

TEST(ControllerExport, HeaderCarriesTheContract) {
  const ControllerExport& e = paperResetB();
  const std::string h = exportCHeader(e, ExportPrecision::Double);
  for (const std::string& piece :
       {std::string("#define RESETLAB_RESET_B_SAMPLING_HZ 20000.0"),
        "#define RESETLAB_RESET_B_DESIGN_SHA256 \"" + sha256Hex(paperDesignJson()) + "\"",
        std::string("} resetlab_reset_b_state;"), std::string("void resetlab_reset_b_init(resetlab_reset_b_state* s);"),
        std::string("double resetlab_reset_b_step(resetlab_reset_b_state* s, double e);"),
        std::string("double resetlab_reset_b_feedforward(double position, double velocity, double acceleration);"),
        std::string("ResetLab ") + RESETLAB_VERSION, std::string("Kp = "), e.designName})
    EXPECT_NE(h.find(piece), std::string::npos) << piece;
  const std::string c = exportCSource(e, ExportPrecision::Double);
  EXPECT_EQ(c.find("malloc"), std::string::npos);
  EXPECT_EQ(c.find("static"), std::string::npos);  // no globals, no hidden state
  EXPECT_EQ(c.find("#include <"), std::string::npos);
  const std::string f = exportCHeader(e, ExportPrecision::Float32);
  EXPECT_NE(f.find("float resetlab_reset_b_step(resetlab_reset_b_state* s, float e);"), std::string::npos);
}

TEST(ControllerExport, JsonHoldsEveryBlock) {
  const ControllerExport& e = paperResetB();
  const auto j = nlohmann::json::parse(exportJson(e));
  EXPECT_EQ(j["schema"], "resetlab.controller/1");
  EXPECT_EQ(j["sampling_hz"], 20000.0);
  EXPECT_EQ(j["design"]["sha256"], sha256Hex(paperDesignJson()));
  EXPECT_EQ(j["trigger"], "pre");
  EXPECT_TRUE(j["blocks"]["shaping"].is_null());
  const auto& r = j["blocks"]["reset"];
  EXPECT_EQ(r["discretisation"], "zoh");
  const ElementDescription element = e.controller.element->describe();
  EXPECT_EQ(r["A"][0][0].get<double>(), element.coefficient("A")->value(0, 0));
  EXPECT_EQ(r["A_rho"][0][0].get<double>(), element.coefficient("A_rho")->value(0, 0));
  const auto& post = j["blocks"]["post"];
  EXPECT_EQ(post["order"], e.controller.post.order());
  EXPECT_EQ(post["D"].get<double>(), e.controller.post.d);
  EXPECT_EQ(post["sos"]["sections"].size(), static_cast<std::size_t>((e.controller.post.order() + 1) / 2));
  EXPECT_EQ(j["feedforward"]["kind"], "acceleration");
  EXPECT_EQ(j["feedforward"]["mass_kg"].get<double>(), e.feedforward.mass);
}

// The JSON's matrices, run as its order_of_operations says, return the C export's outputs: the
// two formats describe the same controller.
TEST(ControllerExport, JsonRunsAsTheCExport) {
  const DesignSource source = readDesignFile(std::string(RESETLAB_TEST_DATA_DIR) + "/export_design.json");
  const ControllerExport e = controllerExport(source, "partial");
  const auto j = nlohmann::json::parse(exportJson(e));
  struct Block {
    Eigen::MatrixXd a;
    Eigen::VectorXd b, c, x;
    double d = 0.0;
    explicit Block(const nlohmann::json& o) {
      const auto n = o["order"].get<Eigen::Index>();
      a.resize(n, n);
      b.resize(n);
      c.resize(n);
      for (Eigen::Index i = 0; i < n; ++i) {
        b[i] = o["B"][i];
        c[i] = o["C"][i];
        for (Eigen::Index k = 0; k < n; ++k) a(i, k) = o["A"][i][k];
      }
      d = o["D"];
      x = Eigen::VectorXd::Zero(n);
    }
    double step(double v) {
      const double w = c.dot(x) + d * v;
      x = (a * x + b * v).eval();
      return w;
    }
  };
  const auto& blocks = j["blocks"];
  Block pre(blocks["pre"]), shaping(blocks["shaping"]), reset(blocks["reset"]), par(blocks["parallel"]),
      post(blocks["post"]);
  Eigen::MatrixXd rho(2, 2);
  for (int i = 0; i < 2; ++i)
    for (int k = 0; k < 2; ++k) rho(i, k) = blocks["reset"]["A_rho"][i][k];
  std::string log;
  const auto driver = export_test::compileExport(e, ExportPrecision::Double, &log);
  ASSERT_FALSE(driver.empty()) << log;
  std::string input = "open 400\n";
  std::vector<double> expected;
  double previous = 0.0;
  for (int k = 0; k < 400; ++k) {
    const double err = std::sin(0.05 * k) + 0.3 * std::sin(0.31 * k);
    input += export_test::exact(err) + " 0 0 0\n";
    const double v = pre.step(err);
    const double s = shaping.step(v);
    if ((s > 0 && previous < 0) || (s < 0 && previous > 0) || (s == 0 && previous != 0)) reset.x = rho * reset.x;
    previous = s;
    const double ur = reset.step(v);
    expected.push_back(post.step(ur + par.step(v)));
  }
  const auto rows = export_test::runDriver(driver, input);
  ASSERT_EQ(rows.size(), expected.size());
  double peak = 0.0, worst = 0.0;
  for (std::size_t k = 0; k < rows.size(); ++k) {
    peak = std::max(peak, std::abs(expected[k]));
    worst = std::max(worst, std::abs(rows[k][0] - expected[k]));
  }
  EXPECT_LE(worst, 1e-12 * peak);
}

TEST(ControllerExport, WritesBothFilesOrNone) {
  const ControllerExport& e = paperResetB();
  const fs::path dir = export_test::freshFolder("files");
  const auto written = writeControllerExport(e, ExportFormat::C, ExportPrecision::Double, dir);
  ASSERT_EQ(written.size(), 2u);
  EXPECT_EQ(written[0], dir / "resetlab_reset_b.h");
  EXPECT_EQ(written[1], dir / "resetlab_reset_b.c");
  const auto json = writeControllerExport(e, ExportFormat::Json, ExportPrecision::Double, dir);
  ASSERT_EQ(json.size(), 1u);
  EXPECT_TRUE(fs::exists(dir / "resetlab_reset_b.json"));
  std::size_t files = 0;
  for (const auto& entry : fs::directory_iterator(dir)) files += entry.is_regular_file() ? 1u : 0u;
  EXPECT_EQ(files, 3u);  // no temporary left behind
}

TEST(ControllerExport, AFolderThatCannotTakeTheFilesIsNamed) {
  const ControllerExport& e = paperResetB();
  const fs::path missing = export_test::freshFolder("missing") / "nowhere" / "deeper";
  const std::string m = messageOf([&] { (void)writeControllerExport(e, ExportFormat::C, ExportPrecision::Double, missing); });
  EXPECT_NE(m.find(missing.string() + ": no such folder to export into, nor its parent"), std::string::npos) << m;
  EXPECT_FALSE(fs::exists(missing.parent_path()));
  // A folder that cannot be created is named, and nothing is left.
  const std::string p = messageOf([&] { (void)writeControllerExport(e, ExportFormat::C, ExportPrecision::Double, "/proc/resetlab_rig"); });
  EXPECT_NE(p.find("/proc/resetlab_rig: cannot create the folder"), std::string::npos) << p;
  EXPECT_FALSE(fs::exists("/proc/resetlab_rig"));
  // /proc takes no new files, not even from root.
  EXPECT_THROW((void)writeControllerExport(e, ExportFormat::C, ExportPrecision::Double, "/proc"), InputError);
  EXPECT_FALSE(fs::exists("/proc/resetlab_reset_b.h"));
  const fs::path file = export_test::freshFolder("notafolder") / "file";
  std::ofstream(file) << "x";
  EXPECT_THROW((void)writeControllerExport(e, ExportFormat::C, ExportPrecision::Double, file), InputError);
}

TEST(ControllerExport, AMissingFolderInsideAnExistingOneIsCreated) {
  const ControllerExport& e = paperResetB();
  const fs::path parent = export_test::freshFolder("new");
  for (const fs::path& dir : {parent / "rig", parent / "rig2/"}) {
    const auto written = writeControllerExport(e, ExportFormat::C, ExportPrecision::Double, dir);
    ASSERT_EQ(written.size(), 2u);
    EXPECT_TRUE(fs::is_regular_file(written[0])) << written[0];
    EXPECT_TRUE(fs::is_regular_file(written[1])) << written[1];
    EXPECT_TRUE(fs::equivalent(written[0].parent_path(), dir)) << written[0];
  }
  fs::remove_all(parent);
}

TEST(ControllerExport, FeedforwardFollowsTheDesign) {
  const DesignSource source = readDesignFile(std::string(RESETLAB_TEST_DATA_DIR) + "/export_design.json");
  const ControllerExport e = controllerExport(source, "partial_gamma");
  EXPECT_EQ(e.feedforward.kind, FeedforwardKind::Inverse);
  const MassSpringDamper stage{};
  EXPECT_DOUBLE_EQ(e.feedforward.mass, 0.9 * stage.mass);
  EXPECT_DOUBLE_EQ(e.feedforward.damping, 0.9 * stage.damping);
  EXPECT_DOUBLE_EQ(e.feedforward.stiffness, 0.9 * stage.stiffness);
  EXPECT_EQ(e.designSha256, sha256Hex(source.text));
}

TEST(ControllerExport, ParsesTheFormat) {
  EXPECT_EQ(parseExportFormat("c"), ExportFormat::C);
  EXPECT_EQ(parseExportFormat("json"), ExportFormat::Json);
  EXPECT_THROW((void)parseExportFormat("cpp"), InputError);
}

}  // namespace
}  // namespace resetlab
