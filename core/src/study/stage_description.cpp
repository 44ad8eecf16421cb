// SPDX-License-Identifier: GPL-3.0-or-later
#include "resetlab/study/stage_description.hpp"

#include <cmath>

#include "resetlab/base/format.hpp"

namespace resetlab {

namespace {

std::string milliseconds(double seconds) { return formatNumber(seconds * 1e3, 4) + " ms"; }

}  // namespace

std::string describeModel(const MassSpringDamper& m) {
  std::string text = "mass-spring-damper m = " + formatNumber(m.mass, 4) + " kg, c = " + formatNumber(m.damping, 4) +
                     " N·s/m, k = " + formatNumber(m.stiffness, 4) + " N/m";
  if (m.stiffness > 0.0)
    text += " (resonance " + formatFixed(radPerSecToHz(m.naturalFrequency()), 1) + " Hz, ζ = " +
            formatFixed(m.dampingRatio(), 3) + ")";
  return text;
}

std::string describeDelayRealisation(double delay, double samplingHz) {
  if (!(delay > 0.0)) return {};
  const double samples = delay * samplingHz;
  const double whole = std::floor(samples + 1e-9);
  const double fraction = std::max(0.0, samples - whole);
  std::string text = "a delay of " + milliseconds(delay) + ", realised in the sampled loop as " + formatPlain(whole, 6) +
                     (whole == 1.0 ? " whole sample" : " whole samples");
  if (fraction > 1e-9)
    text += " plus a first-order fractional-delay interpolation of " + formatFixed(fraction, 3) + " sample";
  return text;
}

std::string describeTimeDomainModel(const StudyResult& study) {
  const PlantSpec& spec = study.design.plant;
  if (!study.simulated) return "Time domain: none, " + study.stageError.value_or("the stage has no model");
  if (!study.simulated->fullOrder)
    return "Time domain: on the mass-spring-damper " + describeModel(study.simulated->model) + ", delay " +
           milliseconds(study.simulated->delay);
  const int order = study.simulated->fullOrder->order();
  if (spec.timeDomainModel == TimeDomainModel::Given || !study.fullOrderFit)
    return "Time domain: on the design's own model (plant.model, order " + std::to_string(order) + "), delay " +
           milliseconds(study.simulated->delay);
  const FullOrderFit& f = *study.fullOrderFit;
  const auto errors = [](const FrfFitErrors& e) {
    return formatFixed(e.magnitudeDb, 2) + " dB at " + formatPlain(e.magnitudeHz) + " Hz, " + formatFixed(e.phaseDeg, 2) +
           "° at " + formatPlain(e.phaseHz) + " Hz";
  };
  return "Time domain: on the full-order model (vector fit, order " + std::to_string(order) +
         (f.orderChosen ? ", the lowest meeting " + formatPlain(f.targetDb, 3) + " dB / " +
                              formatPlain(phaseTargetDeg(f.targetDb), 3) + "° over the band"
                        : ", as the design sets it") +
         "), delay " + milliseconds(study.simulated->delay) + "; worst error over " + formatPlain(f.bandLowHz) + "–" +
         formatPlain(f.bandHighHz) + " Hz: " + errors(f.band) + "; over all the data: " + errors(f.all);
}

std::vector<std::string> describeStage(const StudyResult& study) {
  const PlantSpec& spec = study.design.plant;
  std::vector<std::string> lines;
  const std::string delay = spec.delay > 0.0 ? ", delay " + milliseconds(spec.delay) : std::string();
  if (spec.kind == PlantKind::MassSpringDamper) {
    lines.push_back("Plant: " + describeModel(spec.model) + delay);
  } else {
    const MeasuredFrf& data = *spec.frf;
    lines.push_back("Plant: measured FRF " + spec.frfFile + ", " + std::to_string(data.omega.size()) + " points, " +
                    formatPlain(radPerSecToHz(data.omega.front())) + "–" + formatPlain(radPerSecToHz(data.omega.back())) +
                    " Hz" + (spec.delay > 0.0 ? ", plus a delay of " + milliseconds(spec.delay) : std::string()) +
                    "; the frequency analysis uses the data, interpolated between points");
    if (study.fit && study.simulated && study.simulated->fullOrder) {
      lines.push_back(describeTimeDomainModel(study));
      lines.push_back("Feedforward and labels: the fitted " + describeModel(study.fit->model));
    } else if (study.fit && study.simulated) {
      const MassSpringDamperFit& f = *study.fit;
      lines.push_back("Time domain: on the fitted model " + describeModel(f.model) + ", delay " +
                      milliseconds(f.delay + spec.delay) + (f.delayFitted ? " (fitted)" : "") + "; worst error over " +
                      formatPlain(f.fitBandLowHz) + "–" + formatPlain(f.fitBandHighHz) + " Hz: " +
                      formatFixed(f.worstMagnitudeErrorDb, 2) + " dB at " + formatPlain(f.worstMagnitudeErrorHz) + " Hz, " +
                      formatFixed(f.worstPhaseErrorDeg, 2) + "° at " + formatPlain(f.worstPhaseErrorHz) + " Hz");
    } else if (study.stageError) {
      lines.push_back("Time domain: none, " + *study.stageError);
    }
  }
  if (study.simulated && study.simulated->delay > 0.0)
    lines.push_back("Sampled loop: " + describeDelayRealisation(study.simulated->delay, study.design.samplingHz));
  if (!study.design.scenario.rig.isIdeal())
    lines.push_back("Rig (DESIGN §3.17): " + describeRig(study.design.scenario.rig) +
                    "; the errors reported are the true r − y");
  return lines;
}

bool isDefaultStage(const PlantSpec& plant) {
  return plant.kind == PlantKind::MassSpringDamper && isDefaultStage(plant.model) && plant.delay == 0.0;
}

}  // namespace resetlab
