// SPDX-License-Identifier: GPL-3.0-or-later
/// @file higs_element.cpp
/// The HIGS's sampled form, its description and C, and with it the loop kernels instantiated for it.
#include "resetlab/simulation/higs_element.hpp"

#include <cmath>

#include "resetlab/base/errors.hpp"
#include "resetlab/simulation/element_model.hpp"
#include "simulation_loop.hpp"

namespace resetlab {

namespace {

ElementCoefficient number(const std::string& name, double value) {
  return {name, ElementCoefficient::Shape::Number, Eigen::MatrixXd::Constant(1, 1, value)};
}

}  // namespace

ElementPart HigsFlow::describe() const {
  return {"higs_projection",
          "u <- clip(u + h_omega_h v) to the interval between 0 and k_h v; gain mode where it clips at k_h v",
          feedThrough == 0.0 ? "u_r = u <- clip(u + h_omega_h v, between 0 and k_h v)"
                             : "u <- clip(u + h_omega_h v, between 0 and k_h v); u_r = u + d v (C_par = d folded in)",
          {number("h_omega_h", step), number("k_h", sector), number("d", feedThrough)}};
}

void HigsFlow::writeCStep(std::ostream& o, const CCode& c, const std::string& v, const std::string& out) const {
  const std::string z = c.zero(), r = c.real();
  o << "    {\n"
    << "        const " << r << " raw = s->higs[0] + " << c.literal(step) << " * " << v << ";\n"
    << "        const " << r << " edge = " << c.literal(sector) << " * " << v << ";\n"
    << "        const " << r << " lo = edge < " << z << " ? edge : " << z << ";\n"
    << "        const " << r << " hi = edge < " << z << " ? " << z << " : edge;\n"
    << "        int gain = 0;\n"
    << "        if (raw > hi) {\n"
    << "            s->higs[0] = hi;\n"
    << "            gain = edge > " << z << ";\n"
    << "        } else if (raw < lo) {\n"
    << "            s->higs[0] = lo;\n"
    << "            gain = edge < " << z << ";\n"
    << "        } else {\n"
    << "            s->higs[0] = raw;\n"
    << "        }\n"
    << "        s->reset_fired = gain & !s->higs_gain_mode;\n"
    << "        s->higs_gain_mode = gain;\n"
    << "    }\n"
    << "    const " << r << " " << out << " = " << c.sum({{1.0, "s->higs[0]"}, {feedThrough, v}}) << ";\n";
}

ElementDescription HigsElement::describe() const {
  ElementDescription d = describeElement(
      flow.describe(), {"higs_mode", "fires on each entry into gain mode (u_r = k_h v)", "", {}}, NoJump{}.describe(), false);
  d.rule = "no reset: gain mode u_r = k_h v where integrating would leave the sector [0, k_h]";
  return d;
}

void HigsElement::writeCState(std::ostream& o, const CCode& c, SampledElement::CFields fields) const {
  if (fields == SampledElement::CFields::States)
    o << "    " << c.real() << " higs[1];\n";
  else
    o << "    int higs_gain_mode;\n";
}

void HigsElement::writeCInit(std::ostream& o, const CCode& c, SampledElement::CFields fields) const {
  if (fields == SampledElement::CFields::States)
    o << "    s->higs[0] = " << c.zero() << ";\n";
  else
    o << "    s->higs_gain_mode = 0;\n";
}

void HigsElement::writeCStep(std::ostream& o, const CCode& c, const std::string& v, const std::string&,
                             const std::string& output) const {
  flow.writeCStep(o, c, v, output);
}

std::shared_ptr<const SampledElement> sampledHigs(const Higs& h, double samplingHz, double feedThrough) {
  detail::requireSampling(samplingHz);
  const Higs valid = higs(h.integratorGain, h.sectorGain);
  if (!std::isfinite(feedThrough)) throw InputError("HIGS: the feed-through d must be finite");
  return makeSampledElement(HigsElement{{valid.integratorGain / samplingHz, valid.sectorGain, feedThrough}});
}

}  // namespace resetlab
