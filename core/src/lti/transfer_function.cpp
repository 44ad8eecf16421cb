// SPDX-License-Identifier: GPL-3.0-or-later
#include "resetlab/lti/transfer_function.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include <Eigen/Dense>

#include "resetlab/base/errors.hpp"

namespace resetlab {

namespace {

Polynomial trimLeadingZeros(Polynomial p) {
  auto first = std::find_if(p.begin(), p.end(), [](double c) { return c != 0.0; });
  if (first == p.end()) return {0.0};
  p.erase(p.begin(), first);
  return p;
}

bool isZeroPolynomial(const Polynomial& p) {
  return std::all_of(p.begin(), p.end(), [](double c) { return c == 0.0; });
}

void requireFinite(const Polynomial& p, const char* what) {
  for (double c : p) {
    if (!std::isfinite(c)) {
      throw InputError(std::string("transfer function ") + what + " has a non-finite coefficient");
    }
  }
}

}  // namespace

Complex polyval(const Polynomial& p, Complex s) {
  Complex value = 0.0;
  for (double c : p) value = value * s + c;
  return value;
}

Polynomial polymul(const Polynomial& a, const Polynomial& b) {
  if (a.empty() || b.empty()) return {0.0};
  Polynomial out(a.size() + b.size() - 1, 0.0);
  for (std::size_t i = 0; i < a.size(); ++i)
    for (std::size_t j = 0; j < b.size(); ++j) out[i + j] += a[i] * b[j];
  return out;
}

Polynomial polyadd(const Polynomial& a, const Polynomial& b) {
  const std::size_t n = std::max(a.size(), b.size());
  Polynomial out(n, 0.0);
  for (std::size_t i = 0; i < a.size(); ++i) out[n - a.size() + i] += a[i];
  for (std::size_t i = 0; i < b.size(); ++i) out[n - b.size() + i] += b[i];
  return out;
}

int TransferFunction::order() const { return static_cast<int>(trimLeadingZeros(den).size()) - 1; }

bool TransferFunction::isProper() const {
  return trimLeadingZeros(num).size() <= trimLeadingZeros(den).size() || isZeroPolynomial(num);
}

bool TransferFunction::isStrictlyProper() const {
  return trimLeadingZeros(num).size() < trimLeadingZeros(den).size() || isZeroPolynomial(num);
}

TransferFunction tf(Polynomial num, Polynomial den) {
  if (num.empty()) num = {0.0};
  if (den.empty() || isZeroPolynomial(den)) throw InputError("transfer function denominator must not be zero");
  requireFinite(num, "numerator");
  requireFinite(den, "denominator");
  return {trimLeadingZeros(std::move(num)), trimLeadingZeros(std::move(den))};
}

TransferFunction series(const TransferFunction& first, const TransferFunction& second) {
  return {polymul(first.num, second.num), polymul(first.den, second.den)};
}

TransferFunction operator*(const TransferFunction& a, const TransferFunction& b) { return series(a, b); }

TransferFunction operator*(double k, const TransferFunction& g) {
  Polynomial num = g.num;
  for (double& c : num) c *= k;
  return {num, g.den};
}

TransferFunction feedback(const TransferFunction& forward, const TransferFunction& back) {
  // G/(1 + GH) = (n_G d_H) / (d_G d_H + n_G n_H)
  return tf(polymul(forward.num, back.den),
            polyadd(polymul(forward.den, back.den), polymul(forward.num, back.num)));
}

TransferFunction operator+(const TransferFunction& a, const TransferFunction& b) {
  return tf(polyadd(polymul(a.num, b.den), polymul(b.num, a.den)), polymul(a.den, b.den));
}

bool isUnity(const TransferFunction& g) {
  return g.num.size() == 1 && g.den.size() == 1 && g.num[0] == g.den[0] && g.num[0] != 0.0;
}

bool isZero(const TransferFunction& g) { return isZeroPolynomial(g.num); }

TransferFunction onTimeScale(const TransferFunction& g, double w0) {
  TransferFunction out = g;
  for (Polynomial* p : {&out.num, &out.den}) {
    const int degree = static_cast<int>(p->size()) - 1;  // index i holds the power degree − i
    for (std::size_t i = 0; i < p->size(); ++i) (*p)[i] *= std::pow(w0, degree - static_cast<int>(i));
  }
  return out;
}

std::vector<Complex> roots(const Polynomial& p0) {
  const Polynomial p = trimLeadingZeros(p0);
  const std::size_t n = p.size() - 1;
  if (n == 0) return {};
  Eigen::MatrixXd companion = Eigen::MatrixXd::Zero(static_cast<Eigen::Index>(n), static_cast<Eigen::Index>(n));
  for (std::size_t j = 0; j < n; ++j) companion(0, static_cast<Eigen::Index>(j)) = -p[j + 1] / p[0];
  for (std::size_t i = 1; i < n; ++i) companion(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(i - 1)) = 1.0;
  const Eigen::VectorXcd ev = Eigen::EigenSolver<Eigen::MatrixXd>(companion, false).eigenvalues();
  return {ev.data(), ev.data() + ev.size()};
}

namespace {

// The monic polynomial with the given roots (conjugate pairs give real coefficients).
Polynomial fromRoots(const std::vector<Complex>& r) {
  std::vector<Complex> c{1.0};
  for (const Complex& z : r) {
    c.push_back(0.0);
    for (std::size_t i = c.size() - 1; i > 0; --i) c[i] -= z * c[i - 1];
  }
  Polynomial out(c.size());
  for (std::size_t i = 0; i < c.size(); ++i) out[i] = c[i].real();
  return out;
}

std::size_t trailingZeros(const Polynomial& p) {
  std::size_t k = 0;
  while (k + 1 < p.size() && p[p.size() - 1 - k] == 0.0) ++k;
  return k;
}

}  // namespace

TransferFunction minreal(const TransferFunction& g0, double tolerance) {
  TransferFunction g = tf(g0.num, g0.den);
  if (isZeroPolynomial(g.num)) return {{0.0}, {1.0}};
  // Roots at the origin: drop the common trailing zeros exactly.
  const std::size_t origin = std::min(trailingZeros(g.num), trailingZeros(g.den));
  g.num.resize(g.num.size() - origin);
  g.den.resize(g.den.size() - origin);
  std::vector<Complex> zeros = roots(g.num), poles = roots(g.den);
  std::vector<bool> poleUsed(poles.size(), false);
  std::vector<Complex> keptZeros;
  bool cancelled = false;
  for (const Complex& z : zeros) {
    bool matched = false;
    for (std::size_t j = 0; j < poles.size() && !matched; ++j) {
      if (poleUsed[j] || std::abs(z - poles[j]) > tolerance * std::max(1.0, std::abs(poles[j]))) continue;
      poleUsed[j] = matched = cancelled = true;
    }
    if (!matched) keptZeros.push_back(z);
  }
  if (!cancelled) return g;
  std::vector<Complex> keptPoles;
  for (std::size_t j = 0; j < poles.size(); ++j)
    if (!poleUsed[j]) keptPoles.push_back(poles[j]);
  Polynomial num = fromRoots(keptZeros), den = fromRoots(keptPoles);
  const double gain = g.num.front() / g.den.front();
  for (double& c : num) c *= gain;
  return tf(num, den);
}

std::vector<Complex> frequencyResponse(const TransferFunction& g, std::span<const double> omega) {
  std::vector<Complex> out(omega.size());
  std::transform(omega.begin(), omega.end(), out.begin(), [&g](double w) { return g.at(w); });
  return out;
}

TransferFunction integralAction(double integratorCorner) { return {{1.0, integratorCorner}, {1.0, 0.0}}; }

TransferFunction lead(double derivativeCorner, double tamingCorner) {
  if (tamingCorner <= 0.0) return zero(derivativeCorner);
  return {{1.0 / derivativeCorner, 1.0}, {1.0 / tamingCorner, 1.0}};
}

TransferFunction zero(double corner) { return {{1.0 / corner, 1.0}, {1.0}}; }

TransferFunction lowPass(double corner) { return {{1.0}, {1.0 / corner, 1.0}}; }

}  // namespace resetlab
