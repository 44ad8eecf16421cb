// SPDX-License-Identifier: GPL-3.0-or-later
#include "resetlab/export/second_order_sections.hpp"

#include <algorithm>
#include <cmath>
#include <functional>

#include "resetlab/lti/state_space.hpp"

namespace resetlab {

namespace {

// A factor of a section in z⁻¹: (1 − r z⁻¹) for a root r, z⁻¹ for a delay.
using Factor = std::array<double, 3>;

// The roots grouped into sections: a complex pair, two real roots, or (last) one real root;
// `delays` delay factors fill the groups after the roots.
std::vector<Factor> sectionPolynomials(const std::vector<Complex>& roots, int delays, std::size_t sections) {
  std::vector<Factor> out;
  std::vector<double> reals;
  for (const Complex& r : roots) {
    if (r.imag() > 0.0) out.push_back({1.0, -2.0 * r.real(), std::norm(r)});
    else if (r.imag() == 0.0) reals.push_back(r.real());
  }
  std::sort(reals.begin(), reals.end(), std::greater<>());
  // The first-order factors, real roots then delays, multiplied two by two.
  std::vector<Factor> first;
  for (const double r : reals) first.push_back({1.0, -r, 0.0});
  for (int i = 0; i < delays; ++i) first.push_back({0.0, 1.0, 0.0});
  for (std::size_t i = 0; i < first.size(); i += 2) {
    if (i + 1 == first.size()) {
      out.push_back(first[i]);
      break;
    }
    const Factor& p = first[i];
    const Factor& q = first[i + 1];
    out.push_back({p[0] * q[0], p[0] * q[1] + p[1] * q[0], p[1] * q[1]});
  }
  while (out.size() < sections) out.push_back({1.0, 0.0, 0.0});
  return out;
}

std::vector<Complex> eigenvalues(const Eigen::MatrixXd& a) {
  const Eigen::VectorXcd v = sortedEigenvalues(a);
  return {v.data(), v.data() + v.size()};
}

}  // namespace

SecondOrderSections secondOrderSections(const DiscreteLinearBlock& block) {
  SecondOrderSections sos;
  const Eigen::Index n = block.order();
  if (n == 0) {
    sos.gain = block.d;
    return sos;
  }
  const std::vector<Complex> poles = eigenvalues(block.a);
  std::vector<Complex> zeros;
  if (block.d != 0.0) {
    sos.gain = block.d;
    zeros = eigenvalues(block.a - block.b * block.c.transpose() / block.d);
  } else {
    const StateSpace s{block.a, block.b, block.c.transpose(), Eigen::MatrixXd::Zero(1, 1)};
    Polynomial num = tf(s).num;
    const double scale = std::abs(*std::max_element(num.begin(), num.end(), [](double x, double y) {
      return std::abs(x) < std::abs(y);
    }));
    while (num.size() > 1 && std::abs(num.front()) <= 1e-12 * scale) num.erase(num.begin());
    sos.gain = num.front();
    if (sos.gain == 0.0) {
      sos.gain = 0.0;
      return sos;
    }
    zeros = roots(num);
  }
  const auto sections = static_cast<std::size_t>((n + 1) / 2);
  const int delays = static_cast<int>(n) - static_cast<int>(zeros.size());
  const std::vector<Factor> num = sectionPolynomials(zeros, delays, sections);
  const std::vector<Factor> den = sectionPolynomials(poles, 0, sections);
  for (std::size_t i = 0; i < sections; ++i) sos.sections.push_back({num[i], den[i]});
  return sos;
}

Complex evaluate(const SecondOrderSections& sos, Complex z) {
  const Complex zi = 1.0 / z;
  Complex h = sos.gain;
  for (const SecondOrderSection& s : sos.sections)
    h *= (s.b[0] + zi * (s.b[1] + zi * s.b[2])) / (s.a[0] + zi * (s.a[1] + zi * s.a[2]));
  return h;
}

Complex evaluate(const DiscreteLinearBlock& block, Complex z) {
  if (block.order() == 0) return block.d;
  const DiscreteStateSpace d{block.a, block.b, block.c.transpose(), Eigen::MatrixXd::Constant(1, 1, block.d), 0.0};
  return d(z);
}

}  // namespace resetlab
