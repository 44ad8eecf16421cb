// SPDX-License-Identifier: GPL-3.0-or-later
// The tuning result as JSON and its Pareto front as CSV.
#include "resetlab/tuning/autotune_export.hpp"

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <sstream>

#include "resetlab/design/design_io.hpp"

namespace resetlab {
namespace {

const AutotuneResult& run() {
  static const AutotuneResult r = [] {
    TuningSettings s;
    s.controller = "reset_b";
    s.budget = 60;
    return autotune(paperDesign(), s);
  }();
  return r;
}

TEST(AutotuneExport, JsonNamesTheResultAndTheSearch) {
  const AutotuneResult& r = run();
  const nlohmann::json j = nlohmann::json::parse(autotuneJson(r));
  EXPECT_EQ(j["schema"], kTuneSchema);
  EXPECT_EQ(j["controller"], "reset_b");
  EXPECT_EQ(j["found"], r.found);
  EXPECT_EQ(j["objective"]["kind"], "weighted");
  ASSERT_EQ(j["variables"].size(), 3u);
  EXPECT_EQ(j["variables"][0]["name"], "gamma");
  EXPECT_EQ(j["variables"][2]["unit"], "Hz");
  EXPECT_EQ(j["variables"][2]["scale"], "log");
  EXPECT_EQ(j["constraints"], nlohmann::json::array({"pm>=40", "peak_s_db<=6"}));
  EXPECT_EQ(j["search"]["evaluations"], r.evaluations.size());
  EXPECT_EQ(j["search"]["seed"], 1);
  EXPECT_EQ(j["best"]["evaluation"], r.best);
  EXPECT_EQ(j["best"]["tracking"]["rms_nm"].get<double>(), r.bestEvaluation().metrics.tracking.rms * 1e9);
  EXPECT_EQ(j["start"]["phase_margin_deg"].get<double>(), *r.start().metrics.phaseMarginDeg);
  EXPECT_EQ(j["pareto"].size(), r.pareto.size());
  EXPECT_TRUE(j["best"]["constraints"][0]["holds"].is_boolean());
}

TEST(AutotuneExport, CsvHasOneRowPerDesignOfTheFront) {
  const AutotuneResult& r = run();
  std::istringstream csv(paretoCsv(r));
  std::string header;
  std::getline(csv, header);
  EXPECT_EQ(header, "tracking_rms_nm,precision_rms_nm,tracking_max_nm,precision_max_nm,objective,gamma,alpha,crossover_hz");
  std::size_t rows = 0;
  for (std::string line; std::getline(csv, line);) ++rows;
  EXPECT_EQ(rows, r.pareto.size());
}

}  // namespace
}  // namespace resetlab
