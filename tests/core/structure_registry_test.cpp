// SPDX-License-Identifier: GPL-3.0-or-later
// The registered structures: what every front end relies on when it loops over them.
#include <gtest/gtest.h>

#include <fstream>
#include <iterator>
#include <set>

#include "resetlab/base/errors.hpp"
#include "resetlab/design/design_io.hpp"
#include "resetlab/structures/structure_registry.hpp"

namespace resetlab {
namespace {

std::string fileText(const std::string& path) {
  std::ifstream in(path);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

TEST(StructureRegistry, EveryStructureDescribesItselfOnce) {
  ASSERT_GE(structures().size(), 6u);
  std::set<std::string> kinds;
  for (const Structure* s : structures()) {
    const StructureInfo& info = s->info();
    SCOPED_TRACE(info.kind);
    EXPECT_TRUE(kinds.insert(info.kind).second) << "a second structure named " << info.kind;
    EXPECT_FALSE(info.name.empty());
    EXPECT_FALSE(info.summary.empty());
    EXPECT_FALSE(info.source.empty());
    EXPECT_EQ(&structureOf(info.kind), s);
    // Its parameters: unique keys, each described; the loop targets first.
    std::set<std::string> keys;
    for (const ParameterDescriptor& d : s->parameters()) {
      EXPECT_TRUE(keys.insert(d.key).second) << "a second parameter " << d.key;
      EXPECT_FALSE(d.symbol.empty()) << d.key;
      EXPECT_FALSE(d.description.empty()) << d.key;
      if (d.type == ParameterType::Number && d.defaultValue) {
        EXPECT_TRUE(d.range.contains(*d.defaultValue)) << d.key;
      }
      if (!d.tuningName.empty()) {
        EXPECT_TRUE(d.tuningBounds) << d.key;
      }
      if (!d.targetOf.empty()) {
        EXPECT_TRUE(s->parameter(d.targetOf)) << d.key;
      }
    }
    ASSERT_GE(s->parameters().size(), 2u);
    EXPECT_EQ(s->parameters()[0].key, "crossover_hz");
    EXPECT_EQ(s->parameters()[1].key, "phase_margin_deg");
    for (const std::string& v : info.defaultTuningVariables) EXPECT_TRUE(s->tuningVariable(v)) << v;
  }
  EXPECT_EQ(structureKinds().size(), structures().size());
  // In the order of StructureInfo::order.
  for (std::size_t i = 1; i < structures().size(); ++i)
    EXPECT_LE(structures()[i - 1]->info().order, structures()[i]->info().order);
}

TEST(StructureRegistry, EveryChoosableStructureWithItsDefaultsIsAValidDesignThatReadsAsWritten) {
  for (const Structure* s : structures()) {
    if (!s->info().choosable) continue;
    SCOPED_TRACE(s->info().kind);
    Design d = paperDesign();
    d.controllers.push_back(s->defaults("extra", s->info().name));
    EXPECT_NO_THROW(validate(d));
    const std::string text = serializeDesign(d);
    EXPECT_EQ(serializeDesign(parseDesign(text, "round trip")), text);
    EXPECT_TRUE(parseDesign(text, "round trip").controllers.back() == d.controllers.back());
  }
}

TEST(StructureRegistry, AnUnknownKindNamesTheKindsThereAre) {
  try {
    (void)structureOf("lqr");
    FAIL() << "no InputError";
  } catch (const InputError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("\"lqr\""), std::string::npos);
    for (const std::string& k : structureKinds()) EXPECT_NE(m.find("\"" + k + "\""), std::string::npos) << k;
  }
  EXPECT_EQ(findStructure("lqr"), nullptr);
}

TEST(StructureRegistry, TheReadmeAndTheManPageNameEveryStructure) {
  const std::string root = std::string(RESETLAB_RESOURCES_DIR) + "/..";
  const std::string readme = fileText(root + "/README.md");
  const std::string man = fileText(root + "/packaging/resetlab.1");
  ASSERT_FALSE(readme.empty());
  ASSERT_FALSE(man.empty());
  for (const std::string& kind : structureKinds()) {
    EXPECT_NE(readme.find("`" + kind + "`"), std::string::npos) << "README.md does not name the kind " << kind;
    EXPECT_NE(man.find(".B " + kind), std::string::npos) << "resetlab.1 does not name the kind " << kind;
  }
}

}  // namespace
}  // namespace resetlab
