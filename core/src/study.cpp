// SPDX-License-Identifier: GPL-3.0-or-later
/// @file study.cpp
/// The result types of the study pipeline (study.hpp); the pipeline itself is run_study.cpp.
#include "resetlab/study.hpp"

namespace resetlab {

const ControllerResult* StudyResult::find(const std::string& name) const {
  for (const ControllerResult& c : controllers)
    if (c.spec.name == name) return &c;
  return nullptr;
}

bool ControllerResult::sameTuning(const ControllerResult& other) const {
  return ok() && other.ok() && spec.kind == other.spec.kind && pid == other.pid && resetPid == other.resetPid &&
         cglp == other.cglp && pciWeight == other.pciWeight && controller == other.controller;
}

MetricProbes probesOf(const Design& design) {
  MetricProbes p;
  p.lowFrequency = hzToRadPerSec(design.probes.lowHz);
  p.highFrequency = hzToRadPerSec(design.probes.highHz);
  return p;
}

}  // namespace resetlab
