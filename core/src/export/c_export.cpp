// SPDX-License-Identifier: GPL-3.0-or-later
/// @file c_export.cpp
/// The C99 form of an exported controller (DESIGN §6.4): every coefficient a literal in the step
/// function, which runs the chain of discrete_controller.hpp in the simulation's order of
/// operations. Terms with a zero coefficient are left out and a unit coefficient is not written,
/// which changes no result: x + 0·y = x and 1·y = y exactly for finite y.
#include <cctype>
#include <cstdio>
#include <sstream>

#include "resetlab/export/controller_export.hpp"
#include "resetlab/base/format.hpp"

namespace resetlab {

namespace {

// How the chosen precision spells a type and a literal.
struct CWriter {
  ExportPrecision precision;

  const char* real() const { return precision == ExportPrecision::Double ? "double" : "float"; }
  const char* zero() const { return precision == ExportPrecision::Double ? "0.0" : "0.0f"; }

  // A literal that reads back as the same double (17 significant digits), or as the nearest float.
  std::string literal(double v) const {
    char buf[40];
    if (precision == ExportPrecision::Double) std::snprintf(buf, sizeof buf, "%.17g", v);
    else std::snprintf(buf, sizeof buf, "%.9g", static_cast<double>(static_cast<float>(v)));
    std::string s = buf;
    if (s.find_first_of(".e") == std::string::npos) s += ".0";
    if (precision == ExportPrecision::Float32) s += "f";
    return s;
  }

  // c₀·x₀ + c₁·x₁ + … in that order, without the zero terms ("0.0" if all are zero).
  std::string sum(const std::vector<std::pair<double, std::string>>& terms) const {
    std::string out;
    for (const auto& [c, x] : terms) {
      if (c == 0.0) continue;
      const bool negative = c < 0.0;
      const double m = negative ? -c : c;
      const std::string term = m == 1.0 ? x : literal(m) + " * " + x;
      if (out.empty()) out = (negative ? "-" : "") + term;
      else out += (negative ? " - " : " + ") + term;
    }
    return out.empty() ? zero() : out;
  }
};

std::string upper(std::string s) {
  for (char& c : s) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  return s;
}

std::string stateRef(const std::string& block, Eigen::Index i) { return "s->" + block + "[" + std::to_string(i) + "]"; }

// The statements of a linear block: `out` = C x + D in, then x ← A x + B in.
void linearBlock(std::ostream& o, const CWriter& w, const DiscreteLinearBlock& b, const std::string& field,
                 const std::string& title, const std::string& in, const std::string& out) {
  o << "    /* " << title << " */\n";
  if (b.isUnity()) {
    o << "    const " << w.real() << " " << out << " = " << in << ";\n";
    return;
  }
  const Eigen::Index n = b.order();
  std::vector<std::pair<double, std::string>> terms;
  for (Eigen::Index i = 0; i < n; ++i) terms.emplace_back(b.c[i], stateRef(field, i));
  terms.emplace_back(b.d, in);
  o << "    const " << w.real() << " " << out << " = " << w.sum(terms) << ";\n";
  if (n == 0) return;
  o << "    {\n";
  for (Eigen::Index i = 0; i < n; ++i) {
    std::vector<std::pair<double, std::string>> row;
    for (Eigen::Index j = 0; j < n; ++j) row.emplace_back(b.a(i, j), stateRef(field, j));
    row.emplace_back(b.b[i], in);
    o << "        const " << w.real() << " x" << i << " = " << w.sum(row) << ";\n";
  }
  for (Eigen::Index i = 0; i < n; ++i) o << "        " << stateRef(field, i) << " = x" << i << ";\n";
  o << "    }\n";
}

// x ← M x for the reset element's state (A_R,d or A_ρ), with `in` times `b` added when given.
void resetUpdate(std::ostream& o, const CWriter& w, const Eigen::MatrixXd& m, const Eigen::VectorXd* b,
                 const std::string& in, const std::string& indent) {
  const Eigen::Index n = m.rows();
  o << indent << "{\n";
  for (Eigen::Index i = 0; i < n; ++i) {
    std::vector<std::pair<double, std::string>> row;
    for (Eigen::Index j = 0; j < n; ++j) row.emplace_back(m(i, j), stateRef("reset", j));
    if (b) row.emplace_back((*b)[i], in);
    o << indent << "    const " << w.real() << " x" << i << " = " << w.sum(row) << ";\n";
  }
  for (Eigen::Index i = 0; i < n; ++i) o << indent << "    " << stateRef("reset", i) << " = x" << i << ";\n";
  o << indent << "}\n";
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

void stateField(std::ostream& o, const CWriter& w, const DiscreteLinearBlock* b, Eigen::Index order,
                const std::string& field, const std::string& what) {
  if (b && b->order() == 0) return;
  if (order == 0) return;
  o << "    " << w.real() << " " << field << "[" << order << "]; /* " << what << " */\n";
}

}  // namespace

std::string exportCHeader(const ControllerExport& e, ExportPrecision precision) {
  const CWriter w{precision};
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
  o << "\n *\n"
    << " * The chain e -> C_pre -> v -> [R || C_par] -> C_pos -> u, exactly as ResetLab simulates it:\n"
    << " * C_pre, C_s, C_par and C_pos discretised by Tustin (no prewarp), R by the zero-order hold of\n"
    << " * its own state equation, so a reset x_r <- A_rho x_r acts on its physical state. Per sample:\n"
    << " *   v = C_pre(e); trigger s = " << (c.shaping ? "C_s(v), the shaping filter's output" : "v") << ";\n"
    << " *   reset if s*s_prev < 0, or s == 0 != s_prev (s_prev = 0 before the first sample);\n"
    << " *   u_r = C_R x_r + D_R v, then x_r advances with v held; w = u_r + C_par(v); u = C_pos(w).\n"
    << " * Each block gives its output from its state and its input of this sample, then advances.\n"
    << (c.reset ? "" : " * This controller is linear (no R): w = v.\n")
    << " *\n"
    << " * Use: " << p << "_init(&s) once, then u_k = " << p << "_step(&s, e_k) every sample, with\n"
    << " * e_k = r_k - y_k in m and u_k in N, and add " << p << "_feedforward(x_k, v_k, a_k)\n"
    << " * of the reference's position (m), velocity (m/s) and acceleration (m/s^2) to it.\n"
    << " * Feedforward: " << feedforwardFormula(e.feedforward) << ".\n"
    << " * No heap, no globals: any number of controllers can run side by side.\n"
    << " */\n"
    << "#ifndef " << m << "_H\n#define " << m << "_H\n\n"
    << "#ifdef __cplusplus\nextern \"C\" {\n#endif\n\n"
    << "#define " << m << "_SAMPLING_HZ " << CWriter{ExportPrecision::Double}.literal(c.samplingHz) << "\n"
    << "#define " << m << "_DESIGN_SHA256 \"" << e.designSha256 << "\"\n"
    << "#define " << m << "_RESETLAB_VERSION \"" << e.version << "\"\n"
    << "#define " << m << "_STATE_COUNT " << c.stateCount() << "\n\n"
    << "/* Every state, and the trigger (the error, or C_s v) of the previous sample. */\n"
    << "typedef struct {\n";
  stateField(o, w, &c.pre, c.pre.order(), "pre", "C_pre");
  if (c.shaping) stateField(o, w, &*c.shaping, c.shaping->order(), "shaping", "C_s, the shaping filter");
  if (c.reset) stateField(o, w, nullptr, c.reset->order(), "reset", "R, its physical state x_r");
  stateField(o, w, &c.parallel, c.parallel.order(), "parallel", "C_par");
  stateField(o, w, &c.post, c.post.order(), "post", "C_pos");
  if (c.reset) {
    o << "    " << w.real() << " trigger_prev; /* the trigger at the previous sample */\n"
      << "    int reset_fired; /* 1 if the last step reset R */\n";
  } else {
    o << "    " << w.real() << " e_prev; /* the error at the previous sample */\n";
  }
  o << "} " << p << "_state;\n\n"
    << "/* Zero states, previous trigger 0. */\n"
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
  const CWriter w{precision};
  const DiscreteController& c = e.controller;
  const std::string p = "resetlab_" + e.cName;
  std::ostringstream o;
  o << "/* " << p << ".c: controller \"" << e.label << "\" of the design \"" << e.designName
    << "\", exported by ResetLab " << e.version << ".\n * Design SHA-256: " << e.designSha256
    << "\n * See " << p << ".h for the order of operations. */\n"
    << "#include \"" << p << ".h\"\n\n"
    << "void " << p << "_init(" << p << "_state* s)\n{\n";
  auto zeroField = [&](const std::string& field, Eigen::Index n) {
    for (Eigen::Index i = 0; i < n; ++i) o << "    " << stateRef(field, i) << " = " << w.zero() << ";\n";
  };
  zeroField("pre", c.pre.order());
  if (c.shaping) zeroField("shaping", c.shaping->order());
  if (c.reset) zeroField("reset", c.reset->order());
  zeroField("parallel", c.parallel.order());
  zeroField("post", c.post.order());
  if (c.reset) o << "    s->trigger_prev = " << w.zero() << ";\n    s->reset_fired = 0;\n";
  else o << "    s->e_prev = " << w.zero() << ";\n";
  o << "}\n\n" << w.real() << " " << p << "_step(" << p << "_state* s, " << w.real() << " e)\n{\n";
  linearBlock(o, w, c.pre, "pre", "C_pre (Tustin): v = C x + D e, then x <- A x + B e", "e", "v");
  if (c.reset) {
    const DiscreteResetBlock& r = *c.reset;
    if (c.shaping) linearBlock(o, w, *c.shaping, "shaping", "C_s (Tustin): the trigger from v", "v", "trigger");
    else o << "    /* R resets on the sign changes of v */\n    const " << w.real() << " trigger = v;\n";
    const std::string z = w.zero();
    o << "    /* R: the reset, on a sign change or an arrival at zero of the trigger */\n"
      << "    const int fire = ((trigger > " << z << ") & (s->trigger_prev < " << z << ")) | ((trigger < " << z
      << ") & (s->trigger_prev > " << z << ")) |\n"
      << "                     ((trigger == " << z << ") & (s->trigger_prev != " << z << "));\n"
      << "    s->trigger_prev = trigger;\n"
      << "    s->reset_fired = fire;\n"
      << "    if (fire) /* x_r <- A_rho x_r */\n";
    resetUpdate(o, w, r.aRho, nullptr, "", "    ");
    std::vector<std::pair<double, std::string>> out;
    for (Eigen::Index i = 0; i < r.order(); ++i) out.emplace_back(r.c[i], stateRef("reset", i));
    out.emplace_back(r.d, "v");
    o << "    /* R: u_r = C_R x_r + D_R v, then x_r <- A_R,d x_r + B_R,d v (zero-order hold) */\n"
      << "    const " << w.real() << " ur = " << w.sum(out) << ";\n";
    resetUpdate(o, w, r.a, &r.b, "v", "    ");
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
