// SPDX-License-Identifier: GPL-3.0-or-later
/// @file linear_flow.cpp
/// The cold half of linear_flow.hpp: what the flow and the jump say about themselves, and their C.
#include "resetlab/simulation/linear_flow.hpp"

#include <vector>

namespace resetlab::detail {

ElementPart linearFlowPart(const Eigen::MatrixXd& a, const Eigen::VectorXd& b, const Eigen::VectorXd& c, double d) {
  using Shape = ElementCoefficient::Shape;
  return {"zoh",
          "u_r = C x_r + D v, then x_r <- A x_r + B v: the zero-order hold of R's own state equation, v held",
          "u_r = C x_r + D v; x_r <- A x_r + B v",
          {{"A", Shape::Matrix, a},
           {"B", Shape::Vector, b},
           {"C", Shape::Vector, c},
           {"D", Shape::Number, Eigen::MatrixXd::Constant(1, 1, d)}}};
}

ElementPart matrixJumpPart(const Eigen::MatrixXd& aRho) {
  return {"matrix",
          "x_r <- A_rho x_r",
          "if the reset rule holds: x_r <- A_rho x_r",
          {{"A_rho", ElementCoefficient::Shape::Matrix, aRho}}};
}

void writeCLinearFlowState(std::ostream& o, const CCode& c, Eigen::Index n) {
  o << "    " << c.real() << " reset[" << n << "]; /* R, its physical state x_r */\n";
}

void writeCZeros(std::ostream& o, const CCode& c, const std::string& field, Eigen::Index n) {
  for (Eigen::Index i = 0; i < n; ++i) o << "    " << CCode::state(field, i) << " = " << c.zero() << ";\n";
}

void writeCLinearFlowStep(std::ostream& o, const CCode& c, const Eigen::MatrixXd& a, const Eigen::VectorXd& b,
                          const Eigen::VectorXd& cr, double d, const std::string& v, const std::string& out) {
  std::vector<std::pair<double, std::string>> terms;
  for (Eigen::Index i = 0; i < a.rows(); ++i) terms.emplace_back(cr[i], CCode::state("reset", i));
  terms.emplace_back(d, v);
  o << "    /* R: u_r = C_R x_r + D_R v, then x_r <- A_R,d x_r + B_R,d v (zero-order hold) */\n"
    << "    const " << c.real() << " " << out << " = " << c.sum(terms) << ";\n";
  c.update(o, "reset", a, &b, v, "    ");
}

}  // namespace resetlab::detail
