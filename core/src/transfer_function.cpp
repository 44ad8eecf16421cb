// SPDX-License-Identifier: GPL-3.0-or-later
#include "resetlab/transfer_function.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "resetlab/errors.hpp"

namespace resetlab {

namespace {

Polynomial trimLeadingZeros(Polynomial p) {
  auto first = std::find_if(p.begin(), p.end(), [](double c) { return c != 0.0; });
  if (first == p.end()) return {0.0};
  p.erase(p.begin(), first);
  return p;
}

bool isZero(const Polynomial& p) {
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
  return trimLeadingZeros(num).size() <= trimLeadingZeros(den).size() || isZero(num);
}

bool TransferFunction::isStrictlyProper() const {
  return trimLeadingZeros(num).size() < trimLeadingZeros(den).size() || isZero(num);
}

TransferFunction tf(Polynomial num, Polynomial den) {
  if (num.empty()) num = {0.0};
  if (den.empty() || isZero(den)) throw InputError("transfer function denominator must not be zero");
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
