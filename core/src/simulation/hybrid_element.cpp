// SPDX-License-Identifier: GPL-3.0-or-later
/// @file hybrid_element.cpp
/// The cold half of hybrid_element.hpp: the parts that do nothing, and an element's description
/// from its parts'.
#include "resetlab/simulation/hybrid_element.hpp"

namespace resetlab {

ElementPart NoTrigger::describe() const { return {"none", "never fires", "", {}}; }

void NoTrigger::writeCFire(std::ostream& o, const CCode&, const std::string&, const std::string& fire) const {
  o << "    const int " << fire << " = 0;\n";
}

ElementPart NoJump::describe() const { return {"none", "the state does not jump", "", {}}; }

ElementDescription describeElement(ElementPart flow, ElementPart trigger, ElementPart jump, bool fires) {
  std::string rule = fires ? trigger.law + ": " + jump.law + " before R's output" : std::string("none");
  return {std::move(flow), std::move(trigger), std::move(jump), std::move(rule)};
}

}  // namespace resetlab
