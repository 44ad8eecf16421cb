// SPDX-License-Identifier: GPL-3.0-or-later
#include "window/controller_edit.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "resetlab/base/errors.hpp"
#include "resetlab/base/format.hpp"
#include "resetlab/base/units.hpp"
#include "resetlab/design/controller_name.hpp"
#include "resetlab/structures/structure_registry.hpp"

namespace resetlab::ui {

std::vector<const Structure*> choosableStructures() {
  std::vector<const Structure*> out;
  for (const Structure* s : structures())
    if (s->info().choosable) out.push_back(s);
  return out;
}

bool isChoosable(const std::string& kind) {
  const Structure* s = findStructure(kind);
  return s && s->info().choosable;
}

ControllerSpec withStructure(const ControllerSpec& spec, const std::string& kind) {
  if (!isChoosable(spec.kind))
    throw InputError("'" + spec.name + "' is a " + structureOf(spec).info().name + " from its design file; edit its blocks there");
  if (!isChoosable(kind))
    throw InputError("the window does not build a controller of kind " + kind + "; write its blocks in the design file");
  return structureOf(kind).convert(spec);
}

ControllerSpec newController(const std::string& kind, const std::string& name, const std::string& label) {
  if (!isChoosable(kind))
    throw InputError("the window does not build a controller of kind " + kind + "; write its blocks in the design file");
  return structureOf(kind).defaults(name, label);
}

Design withController(const Design& design, const ControllerSpec& spec) {
  if (!isControllerName(spec.name))
    throw InputError("a controller's name must be 1–64 lower-case letters, digits, '_' or '-', got '" + spec.name + "'");
  if (design.find(spec.name)) throw InputError("the design already has a controller named '" + spec.name + "'");
  if (!isChoosable(spec.kind)) throw InputError("the window does not add a controller of kind " + spec.kind);
  Design out = design;
  out.controllers.push_back(spec);
  return out;
}

Design withoutController(const Design& design, const std::string& name) {
  const ControllerSpec* c = design.find(name);
  if (!c) throw InputError("the design has no controller named '" + name + "'");
  if (design.controllers.size() == 1) throw InputError("a design needs at least one controller; '" + name + "' is the last");
  for (const ControllerSpec& other : design.controllers)
    if (other.name != name && structureOf(other).reference(other) == name)
      throw InputError("the Kp of " + other.labelOrName() + " matches the high-frequency gain of " + c->labelOrName() +
                       "; set its Kp rule to |L(jω_c)| = 1 before removing " + c->labelOrName());
  Design out = design;
  out.controllers.erase(std::remove_if(out.controllers.begin(), out.controllers.end(),
                                       [&](const ControllerSpec& s) { return s.name == name; }),
                        out.controllers.end());
  return out;
}

std::string unusedName(const Design& design, const std::string& stem) {
  if (!design.find(stem)) return stem;
  for (int i = 2;; ++i) {
    const std::string name = stem + "_" + std::to_string(i);
    if (!design.find(name)) return name;
  }
}

TransferFunction shapingLead(double cornerHz) {
  if (!std::isfinite(cornerHz) || cornerHz <= 0.0)
    throw InputError("the shaping filter's corner must be > 0 Hz, got " + formatNumber(cornerHz));
  const double w = hzToRadPerSec(cornerHz);
  return lead(w, 10.0 * w);
}

double shapingCornerHz(const TransferFunction& shaping) {
  double lowest = std::numeric_limits<double>::infinity();
  for (const Complex& z : roots(shaping.num)) lowest = std::min(lowest, std::abs(z));
  return std::isfinite(lowest) ? radPerSecToHz(lowest) : std::numeric_limits<double>::quiet_NaN();
}

}  // namespace resetlab::ui
