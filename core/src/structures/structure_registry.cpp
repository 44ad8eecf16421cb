// SPDX-License-Identifier: GPL-3.0-or-later
#include "resetlab/structures/structure_registry.hpp"

#include <algorithm>

#include "resetlab/base/errors.hpp"
#include "common_parameters.hpp"
#include "structure_catalog.hpp"

namespace resetlab {

const std::vector<const Structure*>& structures() {
  static const std::vector<const Structure*> all = [] {
    std::vector<const Structure*> list = detail::builtinStructures();
    std::stable_sort(list.begin(), list.end(),
                     [](const Structure* a, const Structure* b) { return a->info().order < b->info().order; });
    return list;
  }();
  return all;
}

const Structure* findStructure(const std::string& kind) {
  for (const Structure* s : structures())
    if (s->info().kind == kind) return s;
  return nullptr;
}

const Structure& structureOf(const std::string& kind) {
  if (const Structure* s = findStructure(kind)) return *s;
  std::string kinds;
  for (const std::string& k : structureKinds()) kinds += (kinds.empty() ? "\"" : ", \"") + k + "\"";
  throw InputError("unknown controller kind \"" + kind + "\"; expected one of " + kinds);
}

const Structure& structureOf(const ControllerSpec& spec) { return structureOf(spec.kind); }

std::vector<std::string> structureKinds() {
  std::vector<std::string> kinds;
  for (const Structure* s : structures()) kinds.push_back(s->info().kind);
  return kinds;
}

std::vector<std::string> tuningVariableNames() {
  std::vector<std::string> names;
  for (const Structure* s : structures())
    for (const ParameterDescriptor& d : s->parameters())
      if (!d.tuningName.empty() && std::find(names.begin(), names.end(), d.tuningName) == names.end())
        names.push_back(d.tuningName);
  for (const ParameterDescriptor& d : detail::resetLawParameters()) names.push_back(d.tuningName);
  return names;
}

}  // namespace resetlab
