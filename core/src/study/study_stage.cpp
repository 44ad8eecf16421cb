// SPDX-License-Identifier: GPL-3.0-or-later
/// @file study_stage.cpp
/// The pipeline's first step: the stage (DESIGN §3.12). The frequency analysis designs on P(jω)
/// of the model or of the measured data, the delay included; the time domain needs a model, so a
/// measured stage gets a mass-spring-damper fitted to it, weighted towards the crossover band, and
/// (by default) the full-order model of DESIGN §3.17 that its time domain then runs on. A
/// model that keeps the data it came from gets the fit too (to show beside it, and to switch back).
#include "resetlab/base/errors.hpp"
#include "study_steps.hpp"

namespace resetlab::steps {

void prepareStage(StudyResult& study, const StudyRequest& request) {
  const PlantSpec& spec = study.design.plant;
  const StudyResult* previous = request.previous;
  const bool measured = spec.kind == PlantKind::MeasuredFrf;
  const bool sameData = previous && previous->design.plant.frf == spec.frf && previous->design.plant.fitDelay == spec.fitDelay;
  if (measured) {
    study.plant = sameData && previous->plant.isMeasured() && previous->plant.delay() == spec.delay
                      ? previous->plant
                      : PlantResponse(std::make_shared<const FrfInterpolant>(*spec.frf), spec.delay);
  } else {
    study.plant = PlantResponse(spec.model.transferFunction(), spec.delay);
    study.simulated = SimulatedStage{spec.model, spec.delay, nullptr};
  }
  if (!spec.frf) return;
  const auto [lo, hi] = fitBandHz(study.design);
  // The fit depends on the data, the delay setting and the band (from the crossovers) only.
  if (sameData && fitBandHz(previous->design) == std::pair{lo, hi} && (previous->fit || previous->stageError)) {
    study.fit = previous->fit;
    if (measured) study.stageError = previous->stageError;
  } else {
    MassSpringDamperFitOptions options;
    if (!spec.fitDelay) options.fixedDelay = 0.0;
    try {
      study.fit = fitMassSpringDamper(*spec.frf, lo, hi, options);
    } catch (const std::exception& e) {
      if (measured)
        study.stageError = std::string("the measured FRF could not be fitted with a mass-spring-damper for the time "
                                       "domain: ") + e.what();
    }
  }
  if (!measured || !study.fit) return;
  // The time domain's model (DESIGN §3.17): the full-order fit by default, the mass-spring-damper
  // fit, or the design's own model; the mass-spring-damper fit gives the feedforward's m̂, ĉ, k̂.
  SimulatedStage simulated{study.fit->model, study.fit->delay + spec.delay, nullptr};
  if (spec.timeDomainModel == TimeDomainModel::Given) {
    simulated.delay = spec.givenModelDelay + spec.delay;
    simulated.fullOrder = std::make_shared<const StateSpace>(stageStateSpace(*spec.givenModel));
  } else if (spec.timeDomainModel == TimeDomainModel::FullOrder) {
    const PlantSpec* before = previous ? &previous->design.plant : nullptr;
    const bool sameModel = sameData && previous->fit && previous->fit->delay == study.fit->delay &&
                           fitBandHz(previous->design) == std::pair{lo, hi} && before->modelOrder == spec.modelOrder &&
                           before->modelErrorDb == spec.modelErrorDb && before->timeDomainModel == spec.timeDomainModel &&
                           (previous->fullOrderFit || previous->stageError);
    if (sameModel) {
      study.fullOrderFit = previous->fullOrderFit;
      study.stageError = previous->stageError;
    } else {
      FullOrderFitOptions options;
      options.order = spec.modelOrder;
      options.targetDb = spec.modelErrorDb;
      options.refineDelay = spec.fitDelay;
      try {
        study.fullOrderFit = fitFullOrderModel(*spec.frf, study.fit->delay, lo, hi, options);
      } catch (const std::exception& e) {
        study.stageError = std::string("the measured FRF could not be modelled for the time domain: ") + e.what();
      }
    }
    if (!study.fullOrderFit) return;
    simulated.fullOrder = std::make_shared<const StateSpace>(study.fullOrderFit->model.stateSpace());
    simulated.delay = study.fullOrderFit->delay + spec.delay;  // τ as the full-order fit refined it
  }
  study.simulated = std::move(simulated);
}

}  // namespace resetlab::steps
