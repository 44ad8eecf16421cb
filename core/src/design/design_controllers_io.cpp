// SPDX-License-Identifier: GPL-3.0-or-later
/// @file design_controllers_io.cpp
/// The controller entries of a design file: the keys every entry has (name, label, kind and the
/// optional shaping_filter {"num", "den"} of a reset element's trigger), then the keys of its
/// structure, read and written by the structure itself (structure.hpp).
#include "design_controllers_io.hpp"

#include <string>
#include <vector>

#include "resetlab/structures/structure_registry.hpp"
#include "structures/blocks.hpp"

namespace resetlab::detail {

ControllerSpec readController(ObjectReader& r) {
  ControllerSpec c;
  c.name = r.requiredString("name");
  c.label = r.string("label", c.name);
  c.kind = r.choice("kind", "", structureKinds());
  const Structure& structure = structureOf(c.kind);
  if (r.has("shaping_filter")) {  // validation refuses it for a structure without a reset element
    ObjectReader f(r.raw("shaping_filter"), r.key("shaping_filter"), r.source());
    c.shapingFilter = readTransferFunction(f);
    f.finish();
  }
  structure.read(r, c);
  r.finish();
  return c;
}

nlohmann::ordered_json controllerJson(const ControllerSpec& c) {
  nlohmann::ordered_json o = {{"name", c.name}, {"label", c.label}, {"kind", c.kind}};
  structureOf(c).write(c, o);
  if (c.shapingFilter) o["shaping_filter"] = transferFunctionJson(*c.shapingFilter);
  return o;
}

}  // namespace resetlab::detail
