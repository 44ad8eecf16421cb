// SPDX-License-Identifier: GPL-3.0-or-later
/// @file rational_model.cpp
/// The pole–residue model of rational_model.hpp: its response and its block-diagonal realisation.
#include "resetlab/plant/rational_model.hpp"

#include <algorithm>
#include <cmath>

namespace resetlab {

namespace {
bool isPair(Complex p) { return p.imag() != 0.0; }
}  // namespace

int PoleResidueModel::order() const {
  int n = 0;
  for (const Complex& p : poles) n += isPair(p) ? 2 : 1;
  return n;
}

std::vector<Complex> PoleResidueModel::allPoles() const {
  std::vector<Complex> out;
  for (const Complex& p : poles) {
    out.push_back(p);
    if (isPair(p)) out.push_back(std::conj(p));
  }
  return out;
}

bool PoleResidueModel::stable() const {
  for (const Complex& p : poles)
    if (!(p.real() < 0.0)) return false;
  return true;
}

Complex PoleResidueModel::at(double omega) const {
  const Complex s(0.0, omega);
  Complex g(direct, 0.0);
  for (std::size_t k = 0; k < poles.size(); ++k) {
    g += residues[k] / (s - poles[k]);
    if (isPair(poles[k])) g += std::conj(residues[k]) / (s - std::conj(poles[k]));
  }
  return g;
}

StateSpace PoleResidueModel::stateSpace() const {
  const int n = order();
  StateSpace sys;
  sys.A = Eigen::MatrixXd::Zero(n, n);
  sys.B = Eigen::MatrixXd::Zero(n, 1);
  sys.C = Eigen::MatrixXd::Zero(1, n);
  sys.D = Eigen::MatrixXd::Constant(1, 1, direct);
  int i = 0;
  for (std::size_t k = 0; k < poles.size(); ++k) {
    const Complex p = poles[k], r = residues[k];
    sys.C(0, i) = 1.0;
    if (!isPair(p)) {
      sys.A(i, i) = p.real();
      sys.B(i, 0) = r.real();
      ++i;
      continue;
    }
    // r/(s − p) + r̄/(s − p̄) = (2 Re r · s − 2 Re(r p̄)) / (s² − 2 Re p · s + |p|²).
    const double a1 = -2.0 * p.real(), a0 = std::norm(p);
    const double b1 = 2.0 * r.real(), b0 = -2.0 * (r * std::conj(p)).real();
    sys.A(i, i) = -a1;
    sys.A(i, i + 1) = 1.0;
    sys.A(i + 1, i) = -a0;
    sys.B(i, 0) = b1;
    sys.B(i + 1, 0) = b0;
    i += 2;
  }
  return sys;
}

std::optional<PoleResidueModel> poleResidueModel(const TransferFunction& g) {
  if (g.den.empty() || g.den.front() == 0.0 || g.num.size() >= g.den.size()) return std::nullopt;
  const std::vector<Complex> r = roots(g.den);
  if (r.size() + 1 != g.den.size()) return std::nullopt;
  for (std::size_t i = 0; i < r.size(); ++i)
    for (std::size_t j = i + 1; j < r.size(); ++j)
      if (std::abs(r[i] - r[j]) <= 1e-6 * std::max({std::abs(r[i]), std::abs(r[j]), 1e-300})) return std::nullopt;
  Polynomial derivative;
  const std::size_t n = g.den.size() - 1;
  for (std::size_t i = 0; i < n; ++i) derivative.push_back(g.den[i] * static_cast<double>(n - i));
  PoleResidueModel m;
  for (const Complex& p : r) {
    // A pair's lower pole is its conjugate: skip it (roots of a real polynomial come in pairs).
    const bool real = std::abs(p.imag()) <= 1e-12 * std::abs(p);
    if (!real && p.imag() < 0.0) continue;
    const Complex residue = polyval(g.num, p) / polyval(derivative, p);
    m.poles.push_back(real ? Complex(p.real(), 0.0) : p);
    m.residues.push_back(real ? Complex(residue.real(), 0.0) : residue);
  }
  if (m.order() != static_cast<int>(n)) return std::nullopt;
  return m;
}

}  // namespace resetlab
