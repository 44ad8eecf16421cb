// SPDX-License-Identifier: GPL-3.0-or-later
/// @file c_export.cpp
/// The C99 form of an exported controller (DESIGN §6.4): every coefficient a literal (c_code.hpp)
/// in the step function, which runs the chain of discrete_controller.hpp in the simulation's order
/// of operations: the linear blocks written here, R's state, rest and step by R itself
/// (sampled_element.hpp).
#include <cctype>
#include <sstream>

#include "resetlab/export/controller_export.hpp"
#include "resetlab/base/format.hpp"
#include "resetlab/simulation/c_code.hpp"

namespace resetlab {

namespace {

std::string upper(std::string s) {
  for (char& c : s) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  return s;
}

// The statements of a linear block: `out` = C x + D in, then x ← A x + B in.
void linearBlock(std::ostream& o, const CCode& w, const DiscreteLinearBlock& b, const std::string& field,
                 const std::string& title, const std::string& in, const std::string& out) {
  o << "    /* " << title << " */\n";
  if (b.isUnity()) {
    o << "    const " << w.real() << " " << out << " = " << in << ";\n";
    return;
  }
  const Eigen::Index n = b.order();
  std::vector<std::pair<double, std::string>> terms;
  for (Eigen::Index i = 0; i < n; ++i) terms.emplace_back(b.c[i], CCode::state(field, i));
  terms.emplace_back(b.d, in);
  o << "    const " << w.real() << " " << out << " = " << w.sum(terms) << ";\n";
  if (n > 0) w.update(o, field, b.a, &b.b, in, "    ");
}

std::string feedforwardFormula(const ExportedFeedforward& f) {
  switch (f.kind) {
    case FeedforwardKind::None: return "none: F = 0";
    case FeedforwardKind::Acceleration:
      return "acceleration: F = m a, m = " + formatNumber(f.mass) + " kg";
    case FeedforwardKind::Inverse:
      return "inverse of the stage model: F = m a + c v + k x, m = " + formatNumber(f.mass) + " kg, c = " +
             formatNumber(f.damping) + " N s/m, k = " + formatNumber(f.stiffness) + " N/m";
  }
  return {};
}

void stateField(std::ostream& o, const CCode& w, const DiscreteLinearBlock* b, Eigen::Index order,
                const std::string& field, const std::string& what) {
  if (b && b->order() == 0) return;
  if (order == 0) return;
  o << "    " << w.real() << " " << field << "[" << order << "]; /* " << what << " */\n";
}

}  // namespace

std::string exportCHeader(const ControllerExport& e, ExportPrecision precision) {
  const CCode w{precision};
  const DiscreteController& c = e.controller;
  const std::string p = "resetlab_" + e.cName, m = "RESETLAB_" + upper(e.cName);
  std::ostringstream o;
  o << "/* " << p << ".h: controller \"" << e.label << "\" (" << e.name << ", kind " << e.kind << ")\n"
    << " * of the design \"" << e.designName << "\", exported by ResetLab " << e.version << ".\n"
    << " *\n"
    << " * Design SHA-256: " << e.designSha256 << "\n"
    << " * Sampling: f_s = " << formatNumber(c.samplingHz) << " Hz, h = 1/f_s. Arithmetic: " << w.real() << ".\n"
    << " * Gains:";
  for (const ExportParameter& q : e.parameters) o << "\n *   " << q.name << " = " << formatNumber(q.value, 10);
  if (!e.stability.empty()) {
    o << "\n * Stability (the closed loop on the design's stage):";
    for (const std::string& line : e.stability) o << "\n *   " << line;
  }
  o << "\n *\n"
    << " * The chain e -> C_pre -> v -> [R || C_par] -> C_pos -> u, exactly as ResetLab simulates it:\n"
    << " * C_pre, C_s, C_par and C_pos discretised by Tustin (no prewarp). Per sample:\n";
  if (c.element) {
    const ElementDescription d = c.element->describe();
    o << " *   v = C_pre(e)";
    if (c.element->readsTrigger()) o << "; trigger s = " << (c.shaping ? "C_s(v), the shaping filter's output" : "v");
    o << ";\n"
      << " *   R, in this order: trigger (" << d.trigger.name << ") " << d.trigger.law << ";\n"
      << " *      jump (" << d.jump.name << ") " << d.jump.law << ";\n"
      << " *      flow (" << d.flow.name << ") " << d.flow.law << ";\n"
      << " *   w = u_r + C_par(v); u = C_pos(w).\n";
  } else {
    o << " *   v = C_pre(e); u = C_pos(v). This controller is linear (no R).\n";
  }
  o << " * Each block gives its output from its state and its input of this sample, then advances.\n"
    << " *\n"
    << " * Use: " << p << "_init(&s) once, then u_k = " << p << "_step(&s, e_k) every sample, with\n"
    << " * e_k = r_k - y_k in m and u_k in N, and add " << p << "_feedforward(x_k, v_k, a_k)\n"
    << " * of the reference's position (m), velocity (m/s) and acceleration (m/s^2) to it.\n"
    << " * Feedforward: " << feedforwardFormula(e.feedforward) << ".\n"
    << " * No heap, no globals: any number of controllers can run side by side.\n"
    << " */\n"
    << "#ifndef " << m << "_H\n#define " << m << "_H\n\n"
    << "#ifdef __cplusplus\nextern \"C\" {\n#endif\n\n"
    << "#define " << m << "_SAMPLING_HZ " << CCode{ExportPrecision::Double}.literal(c.samplingHz) << "\n"
    << "#define " << m << "_DESIGN_SHA256 \"" << e.designSha256 << "\"\n"
    << "#define " << m << "_RESETLAB_VERSION \"" << e.version << "\"\n"
    << "#define " << m << "_STATE_COUNT " << c.stateCount() << "\n\n"
    << "/* Every state, then what R's trigger keeps of the previous sample. */\n"
    << "typedef struct {\n";
  stateField(o, w, &c.pre, c.pre.order(), "pre", "C_pre");
  if (c.shaping) stateField(o, w, &*c.shaping, c.shaping->order(), "shaping", "C_s, the shaping filter");
  if (c.element) c.element->writeCState(o, w, SampledElement::CFields::States);
  stateField(o, w, &c.parallel, c.parallel.order(), "parallel", "C_par");
  stateField(o, w, &c.post, c.post.order(), "post", "C_pos");
  if (c.element) {
    c.element->writeCState(o, w, SampledElement::CFields::Trigger);
    o << "    int reset_fired; /* 1 if the last step reset R */\n";
  } else {
    o << "    " << w.real() << " e_prev; /* the error at the previous sample */\n";
  }
  o << "} " << p << "_state;\n\n"
    << "/* Every state at rest: zero, and R's trigger as if the previous one were 0. */\n"
    << "void " << p << "_init(" << p << "_state* s);\n"
    << "/* One sample: u_k without feedforward from e_k. */\n"
    << w.real() << " " << p << "_step(" << p << "_state* s, " << w.real() << " e);\n"
    << "/* The feedforward force of the design. */\n"
    << w.real() << " " << p << "_feedforward(" << w.real() << " position, " << w.real() << " velocity, " << w.real()
    << " acceleration);\n\n"
    << "#ifdef __cplusplus\n}\n#endif\n\n#endif\n";
  return o.str();
}

std::string exportCSource(const ControllerExport& e, ExportPrecision precision) {
  const CCode w{precision};
  const DiscreteController& c = e.controller;
  const std::string p = "resetlab_" + e.cName;
  std::ostringstream o;
  o << "/* " << p << ".c: controller \"" << e.label << "\" of the design \"" << e.designName
    << "\", exported by ResetLab " << e.version << ".\n * Design SHA-256: " << e.designSha256
    << "\n * See " << p << ".h for the order of operations. */\n"
    << "#include \"" << p << ".h\"\n\n"
    << "void " << p << "_init(" << p << "_state* s)\n{\n";
  auto zeroField = [&](const std::string& field, Eigen::Index n) {
    for (Eigen::Index i = 0; i < n; ++i) o << "    " << CCode::state(field, i) << " = " << w.zero() << ";\n";
  };
  zeroField("pre", c.pre.order());
  if (c.shaping) zeroField("shaping", c.shaping->order());
  if (c.element) c.element->writeCInit(o, w, SampledElement::CFields::States);
  zeroField("parallel", c.parallel.order());
  zeroField("post", c.post.order());
  if (c.element) {
    c.element->writeCInit(o, w, SampledElement::CFields::Trigger);
    o << "    s->reset_fired = 0;\n";
  }
  else o << "    s->e_prev = " << w.zero() << ";\n";
  o << "}\n\n" << w.real() << " " << p << "_step(" << p << "_state* s, " << w.real() << " e)\n{\n";
  linearBlock(o, w, c.pre, "pre", "C_pre (Tustin): v = C x + D e, then x <- A x + B e", "e", "v");
  if (c.element) {
    std::string trigger = "v";
    if (c.element->readsTrigger()) {
      trigger = "trigger";
      if (c.shaping) linearBlock(o, w, *c.shaping, "shaping", "C_s (Tustin): the trigger from v", "v", trigger);
      else o << "    /* R's trigger is v itself */\n    const " << w.real() << " " << trigger << " = v;\n";
    }
    c.element->writeCStep(o, w, "v", trigger, "ur");
    if (c.parallel.isZero()) {
      o << "    const " << w.real() << " w = ur;\n";
    } else {
      linearBlock(o, w, c.parallel, "parallel", "C_par (Tustin)", "v", "par");
      o << "    const " << w.real() << " w = ur + par;\n";
    }
  } else {
    o << "    /* no reset element: C_pos takes v */\n    s->e_prev = e;\n"
      << "    const " << w.real() << " w = v;\n";
  }
  linearBlock(o, w, c.post, "post", "C_pos (Tustin): u = C x + D w, then x <- A x + B w", "w", "u");
  o << "    return u;\n}\n\n";
  const ExportedFeedforward& f = e.feedforward;
  o << w.real() << " " << p << "_feedforward(" << w.real() << " position, " << w.real() << " velocity, " << w.real()
    << " acceleration)\n{\n"
    << "    /* " << feedforwardFormula(f) << " */\n";
  switch (f.kind) {
    case FeedforwardKind::None:
      o << "    (void)position;\n    (void)velocity;\n    (void)acceleration;\n    return " << w.zero() << ";\n";
      break;
    case FeedforwardKind::Acceleration:
      o << "    (void)position;\n    (void)velocity;\n    return " << w.literal(f.mass) << " * acceleration;\n";
      break;
    case FeedforwardKind::Inverse:
      o << "    return " << w.literal(f.mass) << " * acceleration + " << w.literal(f.damping) << " * velocity + "
        << w.literal(f.stiffness) << " * position;\n";
      break;
  }
  o << "}\n";
  return o.str();
}

}  // namespace resetlab
