// SPDX-License-Identifier: GPL-3.0-or-later
#include "resetlab/reset/reset_element.hpp"

#include <cmath>
#include <string>

#include "resetlab/base/errors.hpp"
#include "resetlab/lti/state_space.hpp"

namespace resetlab {

using Eigen::MatrixXcd;
using Eigen::MatrixXd;

int ResetElement::resetStateCount() const {
  int count = 0;
  for (Eigen::Index i = 0; i < aRho.rows(); ++i) {
    Eigen::RowVectorXd identityRow = Eigen::RowVectorXd::Zero(aRho.cols());
    identityRow(i) = 1.0;
    if (aRho.row(i) != identityRow) ++count;
  }
  return count;
}

bool ResetElement::operator==(const ResetElement& o) const {
  const auto same = [](const MatrixXd& a, const MatrixXd& b) {
    return a.rows() == b.rows() && a.cols() == b.cols() && a == b;
  };
  return same(A_R, o.A_R) && same(B_R, o.B_R) && same(C_R, o.C_R) && same(D_R, o.D_R) && same(aRho, o.aRho);
}

ResetElement gfore(double cornerRadPerSec, double gamma) {
  if (!(cornerRadPerSec > 0.0) || !std::isfinite(cornerRadPerSec))
    throw InputError("reset element corner frequency must be > 0, got " + std::to_string(cornerRadPerSec));
  return resetElement(MatrixXd::Constant(1, 1, -cornerRadPerSec), MatrixXd::Constant(1, 1, cornerRadPerSec),
                      MatrixXd::Constant(1, 1, 1.0), MatrixXd::Zero(1, 1), MatrixXd::Constant(1, 1, gamma));
}

ResetElement cleggIntegrator(double gamma) {
  return resetElement(MatrixXd::Zero(1, 1), MatrixXd::Constant(1, 1, 1.0), MatrixXd::Constant(1, 1, 1.0),
                      MatrixXd::Zero(1, 1), MatrixXd::Constant(1, 1, gamma));
}

ResetElement resetElement(MatrixXd aR, MatrixXd bR, MatrixXd cR, MatrixXd dR, MatrixXd aRho) {
  const Eigen::Index n = aR.rows();
  if (n < 1 || aR.cols() != n) throw InputError("reset element: A_R must be square with at least one state");
  if (bR.rows() != n || bR.cols() != 1) throw InputError("reset element: B_R must be n×1");
  if (cR.rows() != 1 || cR.cols() != n) throw InputError("reset element: C_R must be 1×n");
  if (dR.rows() != 1 || dR.cols() != 1) throw InputError("reset element: D_R must be 1×1");
  if (aRho.rows() != n || aRho.cols() != n) throw InputError("reset element: A_rho must be n×n");
  if (!aR.allFinite() || !bR.allFinite() || !cR.allFinite() || !dR.allFinite() || !aRho.allFinite())
    throw InputError("reset element: every matrix entry must be finite");
  return {std::move(aR), std::move(bR), std::move(cR), std::move(dR), std::move(aRho)};
}

double theta1(double a, double gamma, double omega) {
  const double e = std::exp(kPi * a / omega);
  return (2.0 * omega * omega / kPi) * (1.0 - gamma) * (1.0 + e) / ((1.0 + gamma * e) * (omega * omega + a * a));
}

namespace {

void requireFrequencyAndOrder(double omega, int order) {
  if (order < 1) throw InputError("SIDF order must be >= 1, got " + std::to_string(order));
  if (!(omega > 0.0) || !std::isfinite(omega))
    throw InputError("describing function needs a frequency > 0, got " + std::to_string(omega));
}

// What the two closed forms (Θ_D here, Θ_{φ,n} of the shaped trigger) share, for the general
// n-state element over half a period π/ω: Λ = ω²I + A_R², Δ = I + e^{A_R π/ω} and
// Δ_ρ = I + A_ρ e^{A_R π/ω}.
struct HalfPeriod {
  MatrixXd lambda, delta, deltaRho;
};

HalfPeriod halfPeriod(const ResetElement& r, double omega) {
  const Eigen::Index n = r.order();
  const MatrixXd id = MatrixXd::Identity(n, n);
  const MatrixXd expA = expm(r.A_R * (kPi / omega));
  return {omega * omega * id + r.A_R * r.A_R, id + expA, id + r.aRho * expA};
}

// Θ_D(ω) for the general n-state element.
MatrixXd thetaD(const ResetElement& r, double omega) {
  const auto [lambda, delta, deltaD] = halfPeriod(r, omega);
  const MatrixXd lambdaInv = lambda.inverse();
  const MatrixXd gammaD = deltaD.partialPivLu().solve(r.aRho * delta * lambdaInv);
  return -(2.0 * omega * omega / kPi) * delta * (gammaD - lambdaInv);
}

Complex sidfGeneral(const ResetElement& r, double omega, int order) {
  if (order % 2 == 0) return 0.0;
  const Eigen::Index n = r.order();
  const MatrixXcd theta = thetaD(r, omega).cast<Complex>();
  MatrixXcd resolvent = -r.A_R.cast<Complex>();
  resolvent.diagonal().array() += Complex(0.0, order * omega);
  const MatrixXcd j = Complex(0.0, 1.0) * theta;
  const MatrixXcd factor = order == 1 ? MatrixXcd(MatrixXcd::Identity(n, n) + j) : j;
  const Eigen::VectorXcd x = resolvent.partialPivLu().solve(factor * r.B_R.cast<Complex>());
  Complex h = (r.C_R.cast<Complex>() * x)(0);
  if (order == 1) h += r.D_R(0, 0);
  return h;
}

// One reset state: closed forms, no matrices.
struct Scalar {
  double a, b, c, d, gamma;
};

inline Complex sidfScalar(const Scalar& s, double omega, int order) {
  if (order % 2 == 0) return 0.0;
  const double th = theta1(s.a, s.gamma, omega);
  const double nw = order * omega;
  // cb/(j nω − a) = cb(−a − j nω)/(a² + n²ω²)
  const double k = s.c * s.b / (s.a * s.a + nw * nw);
  const Complex g(-s.a * k, -nw * k);
  if (order == 1) return g * Complex(1.0, th) + s.d;
  return g * Complex(0.0, th);
}

}  // namespace

Complex describingFunction(const ResetElement& element, double omega) { return sidf(element, omega, 1); }

Complex sidf(const ResetElement& r, double omega, int order) {
  requireFrequencyAndOrder(omega, order);
  if (r.order() == 1) return sidfScalar({r.A_R(0, 0), r.B_R(0, 0), r.C_R(0, 0), r.D_R(0, 0), r.aRho(0, 0)}, omega, order);
  return sidfGeneral(r, omega, order);
}

void sidf(const ResetElement& r, std::span<const double> omega, int order, std::span<Complex> out) {
  if (out.size() != omega.size()) throw InputError("sidf: output and frequency spans differ in length");
  if (order < 1) throw InputError("SIDF order must be >= 1, got " + std::to_string(order));
  for (double w : omega) requireFrequencyAndOrder(w, order);
  if (r.order() == 1) {
    const Scalar s{r.A_R(0, 0), r.B_R(0, 0), r.C_R(0, 0), r.D_R(0, 0), r.aRho(0, 0)};
    for (std::size_t i = 0; i < omega.size(); ++i) out[i] = sidfScalar(s, omega[i], order);
    return;
  }
  for (std::size_t i = 0; i < omega.size(); ++i) out[i] = sidfGeneral(r, omega[i], order);
}

namespace {

// Θ_{φ,n} of DESIGN §3.13 for the general n-state element:
//   ζ₀ = (ω cos φ I + A_R sin φ) Λ⁻¹ B_R,
//   Θ_{φ,n} = (−2jω e^{−jnφ}/π) Δ (I − Δ_ρ⁻¹ A_ρ Δ) ζ₀.
Eigen::VectorXcd thetaShaped(const ResetElement& r, double omega, int order, double phi) {
  const auto [lambda, delta, deltaRho] = halfPeriod(r, omega);
  const MatrixXd id = MatrixXd::Identity(r.order(), r.order());
  const Eigen::VectorXd zeta = (omega * std::cos(phi) * id + std::sin(phi) * r.A_R) * lambda.partialPivLu().solve(r.B_R);
  const Eigen::VectorXd jump = delta * (zeta - deltaRho.partialPivLu().solve(r.aRho * delta * zeta));
  return (Complex(0.0, -2.0 * omega / kPi) * std::polar(1.0, -order * phi)) * jump.cast<Complex>();
}

Complex shapedGeneral(const ResetElement& r, double omega, int order, double phi) {
  if (order % 2 == 0) return 0.0;
  const MatrixXcd c = r.C_R.cast<Complex>();
  // C_R (A_R − jnωI)⁻¹ Θ_{φ,n}
  MatrixXcd m = r.A_R.cast<Complex>();
  m.diagonal().array() -= Complex(0.0, order * omega);
  Complex h = (c * m.partialPivLu().solve(thetaShaped(r, omega, order, phi)))(0);
  if (order == 1) {
    // − C_R (jωI + A_R) Λ⁻¹ B_R + D_R: the linear part, C_R (jωI − A_R)⁻¹ B_R + D_R.
    MatrixXcd resolvent = -r.A_R.cast<Complex>();
    resolvent.diagonal().array() += Complex(0.0, omega);
    h += (c * resolvent.partialPivLu().solve(r.B_R.cast<Complex>()))(0) + r.D_R(0, 0);
  }
  return h;
}

// One state, a = A_R: Θ_{φ,n} = −j e^{−jnφ} θ(ω) (cos φ + (a/ω) sin φ) b with θ the closed form of
// theta1, so H_n = cb/(jnω − a) · jθ e^{−jnφ}(cos φ + (a/ω) sin φ) (+ the linear part for n = 1).
Complex shapedScalar(const Scalar& s, double omega, int order, double phi) {
  if (order % 2 == 0) return 0.0;
  const double th = theta1(s.a, s.gamma, omega) * (std::cos(phi) + (s.a / omega) * std::sin(phi));
  const double nw = order * omega;
  const double k = s.c * s.b / (s.a * s.a + nw * nw);
  const Complex g(-s.a * k, -nw * k);  // cb/(jnω − a)
  const Complex jump = g * Complex(0.0, th) * std::polar(1.0, -order * phi);
  return order == 1 ? g + jump + s.d : jump;
}

}  // namespace

double shapingPhase(const TransferFunction& shapingFilter, double omega) { return -std::arg(shapingFilter.at(omega)); }

Complex shapedSidf(const ResetElement& r, double omega, int order, double phi) {
  requireFrequencyAndOrder(omega, order);
  if (!std::isfinite(phi)) throw InputError("shaping-filter phase must be finite");
  if (r.order() == 1) return shapedScalar({r.A_R(0, 0), r.B_R(0, 0), r.C_R(0, 0), r.D_R(0, 0), r.aRho(0, 0)}, omega, order, phi);
  return shapedGeneral(r, omega, order, phi);
}

std::vector<Complex> sidf(const ResetElement& r, std::span<const double> omega, int order) {
  std::vector<Complex> out(omega.size());
  sidf(r, omega, order, out);
  return out;
}

}  // namespace resetlab
