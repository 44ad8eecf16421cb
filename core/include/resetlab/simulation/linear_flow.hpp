// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file linear_flow.hpp
/// The linear parts of an element (hybrid_element.hpp): the flow of a linear state equation in
/// discrete time and the jump by a matrix. For the reset element of DESIGN §3.1 the flow is the
/// ZOH of (A_R, B_R) with C_R, D_R and the jump is A_ρ, both on the physical state x_r:
///   flow  u_r = C x_r + D v_k, then x_r ← A x_r + B v_k   (A = e^{A_R h}, B = ∫₀ʰ e^{A_R τ} dτ B_R);
///   jump  x_r ← A_ρ x_r.
/// N is the number of states when it is fixed (Eigen::Dynamic otherwise); the arithmetic is the
/// same either way, in the order written above. In the exported C the state is s->reset[i].
#include <ostream>
#include <string>

#include <Eigen/Dense>

#include "resetlab/simulation/c_code.hpp"
#include "resetlab/simulation/loop_kernel.hpp"
#include "resetlab/simulation/sampled_element.hpp"

namespace resetlab {

namespace detail {
/// The description of the flow and of the jump (their coefficients and their lines).
ElementPart linearFlowPart(const Eigen::MatrixXd& a, const Eigen::VectorXd& b, const Eigen::VectorXd& c, double d);
ElementPart matrixJumpPart(const Eigen::MatrixXd& aRho);
/// The C of the flow: the state field, its rest, and u_r then the advance.
void writeCLinearFlowState(std::ostream& o, const CCode& c, Eigen::Index n);
void writeCZeros(std::ostream& o, const CCode& c, const std::string& field, Eigen::Index n);
void writeCLinearFlowStep(std::ostream& o, const CCode& c, const Eigen::MatrixXd& a, const Eigen::VectorXd& b,
                          const Eigen::VectorXd& cr, double d, const std::string& v, const std::string& out);
}  // namespace detail

/// The flow x⁺ = A x + B v, u = C x + D v of an element in discrete time.
template <int N>
struct LinearFlow {
  static constexpr int kOrder = N;
  struct State {
    detail::Vec<N> x;
    detail::Vec<N> t;  ///< scratch for the update, so that nothing is allocated per sample
  };

  detail::Mat<N> a;
  detail::Vec<N> b, c;
  double d = 0.0;

  State rest() const {
    const detail::Vec<N> z = detail::zeros<N>(a.rows());
    return {z, z};
  }
  bool within(const State& s, double bound) const { return detail::within<N>(s.x, bound); }
  double step(State& s, double v) const {
    const double u = c.dot(s.x) + d * v;
    s.t.noalias() = a * s.x;
    s.t.noalias() += b * v;
    if constexpr (N == Eigen::Dynamic)
      s.x.swap(s.t);
    else
      s.x = s.t;
    return u;
  }

  Eigen::Index order() const { return a.rows(); }
  ElementPart describe() const { return detail::linearFlowPart(a, b, c, d); }
  std::string cField() const { return "reset"; }
  void writeCState(std::ostream& o, const CCode& code) const { detail::writeCLinearFlowState(o, code, order()); }
  void writeCInit(std::ostream& o, const CCode& code) const { detail::writeCZeros(o, code, cField(), order()); }
  void writeCStep(std::ostream& o, const CCode& code, const std::string& v, const std::string& out) const {
    detail::writeCLinearFlowStep(o, code, a, b, c, d, v, out);
  }
};

/// The jump x ← A_ρ x of a flow whose state has x and a scratch t (LinearFlow's).
template <int N>
struct MatrixJump {
  detail::Mat<N> aRho;

  template <class S>
  void apply(S& s) const {
    if constexpr (N == 1) {
      s.x[0] *= aRho(0, 0);
    } else {
      s.t.noalias() = aRho * s.x;
      if constexpr (N == Eigen::Dynamic)
        s.x.swap(s.t);
      else
        s.x = s.t;
    }
  }

  ElementPart describe() const { return detail::matrixJumpPart(aRho); }
  void writeC(std::ostream& o, const CCode& code, const std::string& field, const std::string& fire) const {
    o << "    if (" << fire << ") /* x_r <- A_rho x_r */\n";
    code.update(o, field, aRho, nullptr, "", "    ");
  }
};

}  // namespace resetlab
