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
    if (study.fit) {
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
