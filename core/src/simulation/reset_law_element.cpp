// SPDX-License-Identifier: GPL-3.0-or-later
/// @file reset_law_element.cpp
/// The reset element with a law other than the zero crossing, and with it the loop kernels
/// instantiated for it (one state on fixed sizes, any other number on dynamic ones).
#include "resetlab/simulation/reset_law_element.hpp"

#include "resetlab/simulation/element_model.hpp"
#include "resetlab/simulation/zero_crossing_reset.hpp"
#include "simulation_loop.hpp"

namespace resetlab {

std::shared_ptr<const SampledElement> sampledResetElement(const ResetElement& r, const ResetLaw& law,
                                                          double samplingHz) {
  if (law.isZeroCrossing()) return zeroCrossingReset(r, samplingHz);
  detail::requireSampling(samplingHz);
  validateResetLaw(law, "reset_law");
  (void)resetElement(r.A_R, r.B_R, r.C_R, r.D_R, r.aRho);  // throws on inconsistent or non-finite matrices
  const ResetLawTrigger trigger = ResetLawTrigger::of(law, samplingHz);
  if (r.order() == 1) return makeSampledElement(ResetLawReset<1>{zohFlow<1>(r, samplingHz), trigger, aRhoJump<1>(r)});
  return makeSampledElement(
      ResetLawReset<Eigen::Dynamic>{zohFlow<Eigen::Dynamic>(r, samplingHz), trigger, aRhoJump<Eigen::Dynamic>(r)});
}

}  // namespace resetlab
