// SPDX-License-Identifier: GPL-3.0-or-later
#include "resetlab/lti/state_space.hpp"

#include <algorithm>
#include <unsupported/Eigen/MatrixFunctions>

#include "resetlab/base/errors.hpp"

namespace resetlab {

using Eigen::MatrixXd;

namespace {

Complex evaluateResolvent(const MatrixXd& a, const MatrixXd& b, const MatrixXd& c, const MatrixXd& d,
                          Complex s) {
  const Eigen::Index n = a.rows();
  if (n == 0) return d.size() ? Complex(d(0, 0)) : Complex(0.0);
  Eigen::MatrixXcd m = -a.cast<Complex>();
  m.diagonal().array() += s;
  const Eigen::VectorXcd x = m.partialPivLu().solve(b.col(0).cast<Complex>());
  return (c.row(0).cast<Complex>() * x)(0) + d(0, 0);
}

}  // namespace

Complex StateSpace::operator()(Complex s) const { return evaluateResolvent(A, B, C, D, s); }

Complex DiscreteStateSpace::operator()(Complex z) const { return evaluateResolvent(A, B, C, D, z); }

Complex DiscreteStateSpace::at(double omega) const { return (*this)(std::polar(1.0, omega * sampleTime)); }

namespace {

bool sameMatrix(const MatrixXd& a, const MatrixXd& b) { return a.rows() == b.rows() && a.cols() == b.cols() && a == b; }

// det(sI − A), monic, from the eigenvalues of A.
Polynomial characteristicPolynomial(const MatrixXd& a) {
  std::vector<Complex> c{1.0};
  if (a.rows() > 0) {
    const Eigen::VectorXcd ev = Eigen::EigenSolver<MatrixXd>(a, false).eigenvalues();
    for (Eigen::Index k = 0; k < ev.size(); ++k) {
      c.push_back(0.0);
      for (std::size_t i = c.size() - 1; i > 0; --i) c[i] -= ev(k) * c[i - 1];
    }
  }
  Polynomial out(c.size());
  for (std::size_t i = 0; i < c.size(); ++i) out[i] = c[i].real();
  return out;
}

}  // namespace

bool operator==(const StateSpace& a, const StateSpace& b) {
  return sameMatrix(a.A, b.A) && sameMatrix(a.B, b.B) && sameMatrix(a.C, b.C) && sameMatrix(a.D, b.D);
}

TransferFunction tf(const StateSpace& sys) {
  const Eigen::Index n = sys.A.rows();
  if (sys.A.cols() != n || sys.B.rows() != n || sys.B.cols() != 1 || sys.C.rows() != 1 || sys.C.cols() != n ||
      sys.D.rows() != 1 || sys.D.cols() != 1)
    throw InputError("tf: the state-space system must be SISO with A n×n, B n×1, C 1×n, D 1×1");
  const Polynomial den = characteristicPolynomial(sys.A);
  Polynomial num = polyadd(characteristicPolynomial(sys.A - sys.B * sys.C), Polynomial(den.size(), 0.0));
  for (std::size_t i = 0; i < den.size(); ++i) num[i] += (sys.D(0, 0) - 1.0) * den[i];
  return tf(num, den);
}

StateSpace ss(const TransferFunction& g0) {
  const TransferFunction g = tf(g0.num, g0.den);  // normalised (no leading zeros)
  if (!g.isProper()) throw InputError("cannot realise an improper transfer function in state space");
  const int n = g.order();
  if (n == 0) return {MatrixXd::Zero(0, 0), MatrixXd::Zero(0, 1), MatrixXd::Zero(1, 0),
                      MatrixXd::Constant(1, 1, g.num.back() / g.den.back())};
  // Realise Ĝ(σ) = G(w₀σ) in controllable canonical form, then A = w₀Â, B = w₀B̂: the frequency
  // scale w₀ (geometric mean of the root magnitudes) keeps the companion matrix well conditioned
  // when the corner frequencies span decades.
  std::size_t last = g.den.size() - 1;
  while (last > 0 && g.den[last] == 0.0) --last;
  const double w0 = last > 0 ? std::pow(std::abs(g.den[last] / g.den.front()), 1.0 / static_cast<double>(last)) : 1.0;
  const TransferFunction scaled = onTimeScale(g, w0);
  std::vector<double> a = scaled.den, b(static_cast<std::size_t>(n) + 1, 0.0);
  std::copy(scaled.num.begin(), scaled.num.end(), b.end() - static_cast<std::ptrdiff_t>(scaled.num.size()));
  const double lead = a.front();
  for (double& c : a) c /= lead;
  for (double& c : b) c /= lead;
  StateSpace sys{MatrixXd::Zero(n, n), MatrixXd::Zero(n, 1), MatrixXd::Zero(1, n), MatrixXd::Constant(1, 1, b[0])};
  for (int j = 0; j < n; ++j) sys.A(0, j) = -a[static_cast<std::size_t>(j) + 1];
  for (int i = 1; i < n; ++i) sys.A(i, i - 1) = 1.0;
  sys.B(0, 0) = 1.0;
  for (int j = 0; j < n; ++j) {
    const std::size_t k = static_cast<std::size_t>(j) + 1;
    sys.C(0, j) = b[k] - a[k] * b[0];
  }
  sys.A *= w0;
  sys.B *= w0;
  return sys;
}

StateSpace series(const StateSpace& first, const StateSpace& second) {
  const Eigen::Index n1 = first.A.rows(), n2 = second.A.rows();
  StateSpace out{MatrixXd::Zero(n1 + n2, n1 + n2), MatrixXd::Zero(n1 + n2, 1), MatrixXd::Zero(1, n1 + n2),
                 second.D * first.D};
  out.A.topLeftCorner(n1, n1) = first.A;
  out.A.bottomLeftCorner(n2, n1) = second.B * first.C;
  out.A.bottomRightCorner(n2, n2) = second.A;
  out.B.topRows(n1) = first.B;
  out.B.bottomRows(n2) = second.B * first.D;
  out.C.leftCols(n1) = second.D * first.C;
  out.C.rightCols(n2) = second.C;
  return out;
}

StateSpace feedback(const StateSpace& g) {
  const double d = g.D(0, 0);
  if (1.0 + d == 0.0) throw InputError("feedback: 1 + D = 0, the loop is algebraically ill-posed");
  const double k = 1.0 / (1.0 + d);
  // u = r − y, y = Cx + Du  ⇒  y = k(Cx + D r)
  return {g.A - k * g.B * g.C, k * g.B, k * g.C, MatrixXd::Constant(1, 1, k * d)};
}

Eigen::VectorXcd sortedEigenvalues(const MatrixXd& a) {
  if (a.rows() == 0) return {};
  Eigen::VectorXcd ev = Eigen::EigenSolver<MatrixXd>(a, false).eigenvalues();
  std::sort(ev.data(), ev.data() + ev.size(), [](const Complex& x, const Complex& y) {
    return x.real() != y.real() ? x.real() > y.real() : x.imag() > y.imag();
  });
  return ev;
}

Eigen::VectorXcd poles(const StateSpace& sys) { return sortedEigenvalues(sys.A); }

bool isHurwitz(const MatrixXd& a) {
  const Eigen::VectorXcd ev = sortedEigenvalues(a);
  return ev.size() == 0 || ev(0).real() < 0.0;
}

Eigen::MatrixXd expm(const Eigen::MatrixXd& a) { return a.exp(); }

DiscreteStateSpace c2dZoh(const StateSpace& sys, double h) {
  if (!(h > 0.0)) throw InputError("sample time must be > 0");
  const Eigen::Index n = sys.A.rows(), m = sys.B.cols();
  MatrixXd aug = MatrixXd::Zero(n + m, n + m);
  aug.topLeftCorner(n, n) = sys.A * h;
  aug.topRightCorner(n, m) = sys.B * h;
  const MatrixXd e = expm(aug);
  return {e.topLeftCorner(n, n), e.topRightCorner(n, m), sys.C, sys.D, h};
}

DiscreteStateSpace c2dTustin(const StateSpace& sys, double h) {
  if (!(h > 0.0)) throw InputError("sample time must be > 0");
  // Franklin–Powell form of s = (2/h)(z − 1)/(z + 1), with M = (I − Ah/2)⁻¹:
  // A_d = M(I + Ah/2), B_d = M B h, C_d = C M, D_d = D + C M B h/2.
  const Eigen::Index n = sys.A.rows();
  const MatrixXd id = MatrixXd::Identity(n, n);
  const MatrixXd m = (id - 0.5 * h * sys.A).inverse();
  const MatrixXd cd = sys.C * m;
  return {m * (id + 0.5 * h * sys.A), m * sys.B * h, cd, sys.D + 0.5 * h * cd * sys.B, h};
}

}  // namespace resetlab
