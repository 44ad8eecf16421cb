// SPDX-License-Identifier: GPL-3.0-or-later
#include "resetlab/plant/plant.hpp"

#include <cmath>

#include "resetlab/base/errors.hpp"
#include "resetlab/base/format.hpp"
#include "resetlab/plant/rational_model.hpp"
#include "resetlab/plant/vector_fit.hpp"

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
         fitDelay == o.fitDelay && timeDomainModel == o.timeDomainModel && modelOrder == o.modelOrder &&
         modelErrorDb == o.modelErrorDb &&
         (givenModel == o.givenModel || (givenModel && o.givenModel && *givenModel == *o.givenModel)) &&
         givenModelDelay == o.givenModelDelay;
}

TransferFunction StageDynamics::transferFunction() const {
  return stateSpace ? tf(*stateSpace) : massSpringDamper.transferFunction();
}

StateSpace stageStateSpace(const LinearBlock& model) {
  if (const TransferFunction* g = std::get_if<TransferFunction>(&model)) {
    if (g->den.empty() || g->num.empty() || g->den.front() == 0.0)
      throw InputError("plant.model must have a denominator with a non-zero leading coefficient");
    for (double c : g->num)
      if (!std::isfinite(c)) throw InputError("plant.model must have finite coefficients");
    for (double c : g->den)
      if (!std::isfinite(c)) throw InputError("plant.model must have finite coefficients");
    if (g->num.size() >= g->den.size())
      throw InputError("plant.model must be strictly proper (a numerator of lower degree than the denominator): the "
                       "sampled loop has no algebraic loop");
    if (const std::optional<PoleResidueModel> modes = poleResidueModel(*g)) return modes->stateSpace();
    return ss(*g);
  }
  const StateSpace& s = std::get<StateSpace>(model);
  const Eigen::Index n = s.A.rows();
  if (n < 1 || s.A.cols() != n || s.B.rows() != n || s.B.cols() != 1 || s.C.rows() != 1 || s.C.cols() != n ||
      s.D.rows() != 1 || s.D.cols() != 1)
    throw InputError("plant.model must be SISO with at least one state: A n×n, B n×1, C 1×n, D 1×1");
  if (!s.A.allFinite() || !s.B.allFinite() || !s.C.allFinite() || !s.D.allFinite())
    throw InputError("plant.model must have finite coefficients");
  if (s.D(0, 0) != 0.0)
    throw InputError("plant.model must be strictly proper (D = 0): the sampled loop has no algebraic loop");
  return s;
}

Complex SimulatedStage::at(double omega) const {
  const Complex g = fullOrder ? fullOrder->at(omega) : model.transferFunction().at(omega);
  return g * delayFactor(omega, delay);
}

bool SimulatedStage::operator==(const SimulatedStage& o) const {
  const bool sameDynamics = fullOrder == o.fullOrder || (fullOrder && o.fullOrder && *fullOrder == *o.fullOrder);
  return model == o.model && delay == o.delay && sameDynamics;
}

void validate(const PlantSpec& plant) {
  validate(plant.model);
  if (!std::isfinite(plant.delay) || plant.delay < 0.0 || plant.delay > 1.0)
    throw InputError("plant.delay_s must be in [0, 1] s, got " + formatNumber(plant.delay));
  if (plant.modelOrder && (*plant.modelOrder < 1 || *plant.modelOrder > kMaxModelOrder))
    throw InputError("plant.model_order must be \"auto\", \"mass_spring_damper\" or an integer from 1 to " +
                     std::to_string(kMaxModelOrder) + ", got " + std::to_string(*plant.modelOrder));
  if (!std::isfinite(plant.modelErrorDb) || plant.modelErrorDb <= 0.0)
    throw InputError("plant.model_error_db must be a finite number > 0, got " + formatNumber(plant.modelErrorDb));
  if (plant.timeDomainModel == TimeDomainModel::Given) {
    if (!plant.givenModel) throw InputError("plant.model must give the stage's transfer function or state space");
    (void)stageStateSpace(*plant.givenModel);
    if (!std::isfinite(plant.givenModelDelay) || plant.givenModelDelay < 0.0 || plant.givenModelDelay > 1.0)
      throw InputError("plant.model.delay_s must be in [0, 1] s, got " + formatNumber(plant.givenModelDelay));
  }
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
