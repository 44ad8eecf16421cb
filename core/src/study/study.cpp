// SPDX-License-Identifier: GPL-3.0-or-later
/// @file study.cpp
/// The result types of the study pipeline (study.hpp); the pipeline itself is run_study.cpp.
#include "resetlab/study/study.hpp"

#include <algorithm>
#include <limits>

namespace resetlab {

const ControllerResult* StudyResult::find(const std::string& name) const {
  for (const ControllerResult& c : controllers)
    if (c.spec.name == name) return &c;
  return nullptr;
}

bool ControllerResult::sameTuning(const ControllerResult& other) const {
  return ok() && other.ok() && spec.kind == other.spec.kind && tunedValues == other.tunedValues &&
         controller == other.controller;
}

MetricProbes probesOf(const Design& design, const PlantResponse& plant) {
  MetricProbes p;
  p.lowFrequency = hzToRadPerSec(design.probes.lowHz);
  p.highFrequency = hzToRadPerSec(design.probes.highHz);
  p.gridStart = std::max(p.gridStart, plant.lowestOmega());
  p.gridStop = std::min(p.gridStop, plant.highestOmega());
  return p;
}

std::pair<double, double> fitBandHz(const Design& design) {
  double lo = std::numeric_limits<double>::infinity(), hi = 0.0;
  for (const ControllerSpec& c : design.controllers) {
    lo = std::min(lo, 0.5 * c.crossoverHz);
    hi = std::max(hi, 2.0 * c.crossoverHz);
  }
  if (!(lo < hi)) return {50.0, 400.0};
  return {lo, hi};
}

}  // namespace resetlab
