// SPDX-License-Identifier: GPL-3.0-or-later
// End-to-end: the examples a newcomer opens first (resources/examples, listed in examples.json).
// Each analyses unmodified; the README and the man page name every one; the design tuned under
// the H_β constraint is certified for the controller it tuned.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <set>
#include <string>

#include "cli_run.hpp"

namespace {

const std::string kExamples = RESETLAB_EXAMPLES_DIR;

nlohmann::json exampleIndex() { return nlohmann::json::parse(readFile(kExamples + "/examples.json")); }

TEST(Examples, TheIndexListsEveryDesignOfTheFolderOnce) {
  const nlohmann::json index = exampleIndex();
  EXPECT_EQ(index["schema"], "resetlab.examples/1");
  ASSERT_TRUE(index["examples"].is_array());
  ASSERT_FALSE(index["examples"].empty());
  std::set<std::string> listed, data;
  for (const auto& e : index["examples"]) {
    const std::string file = e["file"];
    EXPECT_TRUE(listed.insert(file).second) << file << " is listed twice";
    EXPECT_TRUE(std::filesystem::is_regular_file(kExamples + "/" + file)) << file;
    for (const char* key : {"title", "description"})
      EXPECT_TRUE(e[key].is_string() && !e[key].get<std::string>().empty()) << file << ": " << key;
    for (const auto& d : e.value("data", nlohmann::json::array())) {
      EXPECT_TRUE(std::filesystem::is_regular_file(kExamples + "/" + d.get<std::string>())) << d;
      data.insert(d.get<std::string>());
    }
  }
  // Every file of the folder is an example, a data file of one, or the index itself; the folder
  // python/ holds the Python examples (tests/python runs them).
  for (const auto& entry : std::filesystem::directory_iterator(kExamples)) {
    const std::string name = entry.path().filename().string();
    if (name == "python" && entry.is_directory()) continue;
    EXPECT_TRUE(listed.count(name) || data.count(name) || name == "examples.json") << name << " is in no example";
  }
}

TEST(Examples, EachAnalysesUnmodified) {
  const nlohmann::json index = exampleIndex();
  ASSERT_FALSE(index["examples"].empty());
  for (const auto& e : index["examples"]) {
    const std::string file = e["file"];
    const std::string err = std::filesystem::temp_directory_path() / "resetlab_example_err.txt";
    const CommandRun r = resetlab("analyze --json '" + kExamples + "/" + file + "'", err);
    ASSERT_EQ(r.exitCode, 0) << file << ": " << readFile(err);
    const auto j = nlohmann::json::parse(r.out);
    ASSERT_TRUE(j["controllers"].is_object()) << file;
    for (const auto& [name, c] : j["controllers"].items()) {
      EXPECT_FALSE(c.contains("error") && !c["error"].is_null()) << file << ": " << name << ": " << c["error"];
      EXPECT_TRUE(c["tracking"]["rms_nm"].is_number()) << file << ": " << name << " has no tracking run";
      EXPECT_TRUE(c["noise"]["rms_nm"].is_number()) << file << ": " << name << " has no noise run";
    }
  }
}

TEST(Examples, TheReadmeAndTheManPageNameEveryExample) {
  const std::string readme = readFile(std::string(RESETLAB_SOURCE_DIR) + "/README.md");
  const std::string man = readFile(std::string(RESETLAB_SOURCE_DIR) + "/packaging/resetlab.1");
  ASSERT_FALSE(readme.empty());
  ASSERT_FALSE(man.empty());
  const nlohmann::json index = exampleIndex();
  ASSERT_FALSE(index["examples"].empty());
  for (const auto& e : index["examples"]) {
    const std::string file = e["file"], title = e["title"];
    EXPECT_NE(readme.find(file), std::string::npos) << "README.md does not name " << file;
    EXPECT_NE(readme.find(title), std::string::npos) << "README.md does not give the title of " << file << ": " << title;
    EXPECT_NE(man.find(file), std::string::npos) << "resetlab.1 does not name " << file;
  }
}

TEST(Examples, TheDesignTunedUnderHBetaIsCertified) {
  const CommandRun r = resetlab("analyze --json '" + kExamples + "/h_beta_tuned_design.json'");
  ASSERT_EQ(r.exitCode, 0);
  const auto j = nlohmann::json::parse(r.out);
  const auto& b = j["controllers"]["reset_b"];
  EXPECT_EQ(b["stability"]["h_beta"], "certified");
  ASSERT_TRUE(b["stability"]["beta_interval"].is_array());
  EXPECT_LT(b["stability"]["beta_interval"][0].get<double>(), b["stability"]["beta_interval"][1].get<double>());
  EXPECT_EQ(b["stability"]["base_linear"], true);
  // The paper's own B, in the same file, is not: its base linear loop is unstable (DESIGN §3.7).
  EXPECT_EQ(j["controllers"]["reset_b_paper"]["stability"]["h_beta"], "not certified");
}

}  // namespace
