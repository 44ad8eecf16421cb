// SPDX-License-Identifier: GPL-3.0-or-later
/// @file design_controllers_io.cpp
/// The controller entries of a design file: the keys every entry has (name, label, kind, the
/// optional shaping_filter {"num", "den"} of a reset element's trigger and its optional reset_law
/// {"band", "dwell_s"}), then the keys of its structure, read and written by the structure itself
/// (structure.hpp).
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
  if (r.has("reset_law")) {  // validation refuses it for a structure without a reset element
    ObjectReader law(r.raw("reset_law"), r.key("reset_law"), r.source());
    c.resetLaw.band = law.number("band", 0.0);
    c.resetLaw.dwell = law.number("dwell_s", 0.0);
    law.finish();
  }
  structure.read(r, c);
  r.finish();
  return c;
}

nlohmann::ordered_json controllerJson(const ControllerSpec& c) {
  nlohmann::ordered_json o = {{"name", c.name}, {"label", c.label}, {"kind", c.kind}};
  structureOf(c).write(c, o);
  if (c.shapingFilter) o["shaping_filter"] = transferFunctionJson(*c.shapingFilter);
  if (!c.resetLaw.isZeroCrossing()) o["reset_law"] = {{"band", c.resetLaw.band}, {"dwell_s", c.resetLaw.dwell}};
  return o;
}

}  // namespace resetlab::detail
