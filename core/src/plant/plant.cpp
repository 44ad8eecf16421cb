// SPDX-License-Identifier: GPL-3.0-or-later
#include "resetlab/plant/plant.hpp"

#include <cmath>

#include "resetlab/base/errors.hpp"
#include "resetlab/base/format.hpp"

namespace resetlab {

double MassSpringDamper::naturalFrequency() const { return std::sqrt(stiffness / mass); }

double MassSpringDamper::dampingRatio() const { return damping / (2.0 * std::sqrt(stiffness * mass)); }

MassSpringDamper defaultStage() { return {1.759, 24.52, 2.137e5}; }

bool isDefaultStage(const MassSpringDamper& plant) { return plant == defaultStage(); }

const char* toString(PlantKind kind) {
  switch (kind) {
    case PlantKind::MassSpringDamper: return "mass_spring_damper";
    case PlantKind::MeasuredFrf: return "frf";
  }
  return "?";
}

bool PlantSpec::operator==(const PlantSpec& o) const {
  const bool sameData = frf == o.frf || (frf && o.frf && frf->omega == o.frf->omega && frf->response == o.frf->response);
  return kind == o.kind && model == o.model && frfFile == o.frfFile && sameData && delay == o.delay &&
         fitDelay == o.fitDelay;
}

void validate(const PlantSpec& plant) {
  validate(plant.model);
  if (!std::isfinite(plant.delay) || plant.delay < 0.0 || plant.delay > 1.0)
    throw InputError("plant.delay_s must be in [0, 1] s, got " + formatNumber(plant.delay));
  if (plant.kind == PlantKind::MeasuredFrf && (!plant.frf || plant.frf->omega.empty()))
    throw InputError("plant.file must name the measured FRF of a plant of kind \"frf\"");
}

void validate(const MassSpringDamper& plant) {
  auto fail = [](const char* key, const char* expected, double got) {
    throw InputError(std::string("plant.") + key + " must be " + expected + ", got " + formatNumber(got));
  };
  if (!std::isfinite(plant.mass) || plant.mass <= 0.0) fail("mass_kg", "> 0", plant.mass);
  if (!std::isfinite(plant.damping) || plant.damping < 0.0) fail("damping_ns_per_m", ">= 0", plant.damping);
  if (!std::isfinite(plant.stiffness) || plant.stiffness < 0.0) fail("stiffness_n_per_m", ">= 0", plant.stiffness);
}

}  // namespace resetlab
