// SPDX-License-Identifier: GPL-3.0-or-later
#include "resetlab/design/design.hpp"


namespace resetlab {

const char* toString(FeedforwardKind k) {
  switch (k) {
    case FeedforwardKind::None: return "none";
    case FeedforwardKind::Acceleration: return "acceleration";
    case FeedforwardKind::Inverse: return "inverse";
  }
  return "?";
}

TransferFunction transferFunctionOf(const LinearBlock& block) {
  if (const TransferFunction* g = std::get_if<TransferFunction>(&block)) return *g;
  return tf(std::get<StateSpace>(block));
}

bool ResetStructureSpec::operator==(const ResetStructureSpec& o) const {
  const bool sameRho = aRho.has_value() == o.aRho.has_value() &&
                       (!aRho || (aRho->rows() == o.aRho->rows() && aRho->cols() == o.aRho->cols() && *aRho == *o.aRho));
  return pre == o.pre && reset == o.reset && sameRho && parallel == o.parallel && post == o.post;
}

ResetElement resetElementOf(const ResetStructureSpec& s, double gamma) {
  const StateSpace r = std::holds_alternative<StateSpace>(s.reset) ? std::get<StateSpace>(s.reset)
                                                                   : ss(std::get<TransferFunction>(s.reset));
  const Eigen::Index n = r.A.rows();
  return resetElement(r.A, r.B, r.C, r.D, s.aRho ? *s.aRho : Eigen::MatrixXd(gamma * Eigen::MatrixXd::Identity(n, n)));
}

Controller controllerOf(const ResetStructureSpec& s, double gamma) {
  Controller c;
  c.kind = ControllerKind::Reset;
  c.resetElement = resetElementOf(s, gamma);
  if (s.pre) c.pre = transferFunctionOf(*s.pre);
  if (s.parallel) c.parallel = transferFunctionOf(*s.parallel);
  if (s.post) c.linearPart = transferFunctionOf(*s.post);
  return c;
}

const ControllerSpec* Design::find(const std::string& controllerName) const {
  for (const ControllerSpec& c : controllers)
    if (c.name == controllerName) return &c;
  return nullptr;
}

}  // namespace resetlab
