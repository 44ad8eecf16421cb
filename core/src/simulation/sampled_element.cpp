// SPDX-License-Identifier: GPL-3.0-or-later
#include "resetlab/simulation/sampled_element.hpp"

namespace resetlab {

bool ElementCoefficient::operator==(const ElementCoefficient& o) const {
  return name == o.name && shape == o.shape && value.rows() == o.value.rows() && value.cols() == o.value.cols() &&
         value == o.value;
}

const ElementCoefficient* ElementDescription::coefficient(std::string_view name) const {
  for (const ElementPart* p : {&flow, &jump, &trigger})
    for (const ElementCoefficient& k : p->coefficients)
      if (k.name == name) return &k;
  return nullptr;
}

std::vector<ElementCoefficient> ElementDescription::coefficients() const {
  std::vector<ElementCoefficient> all;
  for (const ElementPart* p : {&flow, &jump, &trigger})
    all.insert(all.end(), p->coefficients.begin(), p->coefficients.end());
  return all;
}

std::vector<std::string> ElementDescription::steps() const {
  std::vector<std::string> lines;
  for (const ElementPart* p : {&jump, &flow})
    if (!p->step.empty()) lines.push_back(p->step);
  return lines;
}

}  // namespace resetlab
