// SPDX-License-Identifier: GPL-3.0-or-later
/// @file reset_law_trigger.cpp
/// The cold half of reset_law_trigger.hpp: what the trigger says about itself, and its C.
#include "resetlab/simulation/reset_law_trigger.hpp"

#include "resetlab/base/format.hpp"

namespace resetlab {

ElementPart ResetLawTrigger::describe() const {
  using Shape = ElementCoefficient::Shape;
  return {"reset_law",
          "reset when |s_k| <= band < |s_{k-1}|, or s jumps across [-band, band] between two samples (band = 0: "
          "the zero crossing), and only if at least dwell_samples samples have passed since the last reset "
          "(a reset asked sooner is dropped); s_{-1} = 0",
          "",
          {{"band", Shape::Number, Eigen::MatrixXd::Constant(1, 1, band)},
           {"dwell_samples", Shape::Number, Eigen::MatrixXd::Constant(1, 1, static_cast<double>(dwellSamples))}}};
}

void ResetLawTrigger::writeCState(std::ostream& o, const CCode& c) const {
  o << "    " << c.real() << " trigger_prev; /* the trigger at the previous sample */\n"
    << "    long trigger_since; /* samples since the last reset, at most the dwell */\n";
}

void ResetLawTrigger::writeCInit(std::ostream& o, const CCode& c) const {
  o << "    s->trigger_prev = " << c.zero() << ";\n"
    << "    s->trigger_since = " << dwellSamples << "L;\n";
}

void ResetLawTrigger::writeCFire(std::ostream& o, const CCode& c, const std::string& s,
                                 const std::string& fire) const {
  const std::string z = c.zero();
  const std::string d = c.literal(band);
  const std::string p = "s->trigger_prev";
  const std::string n = std::to_string(dwellSamples) + "L";
  o << "    /* R: the reset law, a band of " << formatNumber(band) << " and a dwell of " << dwellSamples
    << " samples */\n"
    << "    const " << c.real() << " trigger_abs = " << s << " < " << z << " ? -" << s << " : " << s << ";\n"
    << "    const " << c.real() << " trigger_prev_abs = " << p << " < " << z << " ? -" << p << " : " << p << ";\n"
    << "    const int " << fire << " = (trigger_prev_abs > " << d << ") & ((trigger_abs <= " << d << ") |\n"
    << "                     ((trigger_abs > " << d << ") & ((" << s << " < " << z << ") != (" << p << " < " << z
    << ")))) &\n"
    << "                    (s->trigger_since >= " << n << ");\n"
    << "    " << p << " = " << s << ";\n"
    << "    s->trigger_since = " << fire << " ? 1L : (s->trigger_since + 1L < " << n << " ? s->trigger_since + 1L : "
    << n << ");\n";
}

}  // namespace resetlab
