// SPDX-License-Identifier: GPL-3.0-or-later
/// @file zero_crossing_reset.cpp
/// The reset element's sampled form, and with it the loop kernels instantiated for it: one state
/// on fixed sizes (the paper's Σ_r), any other number on dynamic ones.
#include "resetlab/simulation/zero_crossing_reset.hpp"

#include "resetlab/simulation/element_model.hpp"
#include "simulation_loop.hpp"

namespace resetlab {

std::shared_ptr<const SampledElement> zeroCrossingReset(const ResetElement& r, double samplingHz) {
  detail::requireSampling(samplingHz);
  (void)resetElement(r.A_R, r.B_R, r.C_R, r.D_R, r.aRho);  // throws on inconsistent or non-finite matrices
  if (r.order() == 1) return makeSampledElement(ZeroCrossingReset<1>{zohFlow<1>(r, samplingHz), {}, aRhoJump<1>(r)});
  return makeSampledElement(
      ZeroCrossingReset<Eigen::Dynamic>{zohFlow<Eigen::Dynamic>(r, samplingHz), {}, aRhoJump<Eigen::Dynamic>(r)});
}

}  // namespace resetlab
