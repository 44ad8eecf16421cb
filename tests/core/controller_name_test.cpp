// SPDX-License-Identifier: GPL-3.0-or-later
// The names a controller may have, at both ends of each rule.
#include "resetlab/design/controller_name.hpp"

#include <gtest/gtest.h>

#include <initializer_list>
#include <string>

namespace resetlab {
namespace {

TEST(ControllerName, AcceptsLowerCaseLettersDigitsUnderscoresAndHyphens) {
  for (const std::string& name :
       std::initializer_list<std::string>{"pid", "reset_a", "reset-a", "b2", "0", "_", "-", std::string(64, 'x')})
    EXPECT_TRUE(isControllerName(name)) << name;
}

TEST(ControllerName, RefusesEverythingElse) {
  for (const std::string& name :
       std::initializer_list<std::string>{"", std::string(65, 'x'), "Reset_A", "reset a", "reset.a", "reset/a", "é", "a\n"})
    EXPECT_FALSE(isControllerName(name)) << name;
}

}  // namespace
}  // namespace resetlab
