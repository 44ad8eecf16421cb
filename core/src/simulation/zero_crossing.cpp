// SPDX-License-Identifier: GPL-3.0-or-later
/// @file zero_crossing.cpp
/// The cold half of zero_crossing.hpp: what the trigger says about itself, and its C.
#include "resetlab/simulation/zero_crossing.hpp"

namespace resetlab {

ElementPart ZeroCrossingTrigger::describe() const {
  return {
      "zero_crossing", "reset when s_k*s_{k-1} < 0, or s_k == 0 != s_{k-1}, with s the trigger and s_{-1} = 0", "", {}};
}

void ZeroCrossingTrigger::writeCState(std::ostream& o, const CCode& c) const {
  o << "    " << c.real() << " trigger_prev; /* the trigger at the previous sample */\n";
}

void ZeroCrossingTrigger::writeCInit(std::ostream& o, const CCode& c) const {
  o << "    s->trigger_prev = " << c.zero() << ";\n";
}

void ZeroCrossingTrigger::writeCFire(std::ostream& o, const CCode& c, const std::string& s,
                                     const std::string& fire) const {
  const std::string z = c.zero();
  o << "    /* R: the reset, on a sign change or an arrival at zero of the trigger */\n"
    << "    const int " << fire << " = ((" << s << " > " << z << ") & (s->trigger_prev < " << z << ")) | ((" << s
    << " < " << z << ") & (s->trigger_prev > " << z << ")) |\n"
    << "                     ((" << s << " == " << z << ") & (s->trigger_prev != " << z << "));\n"
    << "    s->trigger_prev = " << s << ";\n";
}

}  // namespace resetlab
