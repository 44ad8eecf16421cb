// SPDX-License-Identifier: GPL-3.0-or-later
#include "resetlab/simulation/c_code.hpp"

#include <cstdio>

namespace resetlab {

const char* CCode::real() const { return precision == ExportPrecision::Double ? "double" : "float"; }

const char* CCode::zero() const { return precision == ExportPrecision::Double ? "0.0" : "0.0f"; }

std::string CCode::literal(double v) const {
  char buf[40];
  if (precision == ExportPrecision::Double)
    std::snprintf(buf, sizeof buf, "%.17g", v);
  else
    std::snprintf(buf, sizeof buf, "%.9g", static_cast<double>(static_cast<float>(v)));
  std::string s = buf;
  if (s.find_first_of(".e") == std::string::npos) s += ".0";
  if (precision == ExportPrecision::Float32) s += "f";
  return s;
}

std::string CCode::sum(const std::vector<std::pair<double, std::string>>& terms) const {
  std::string out;
  for (const auto& [c, x] : terms) {
    if (c == 0.0) continue;
    const bool negative = c < 0.0;
    const double m = negative ? -c : c;
    const std::string term = m == 1.0 ? x : literal(m) + " * " + x;
    if (out.empty())
      out = (negative ? "-" : "") + term;
    else
      out += (negative ? " - " : " + ") + term;
  }
  return out.empty() ? zero() : out;
}

void CCode::update(std::ostream& o, const std::string& field, const Eigen::MatrixXd& m, const Eigen::VectorXd* b,
                   const std::string& in, const std::string& indent) const {
  const Eigen::Index n = m.rows();
  o << indent << "{\n";
  for (Eigen::Index i = 0; i < n; ++i) {
    std::vector<std::pair<double, std::string>> row;
    for (Eigen::Index j = 0; j < n; ++j) row.emplace_back(m(i, j), state(field, j));
    if (b) row.emplace_back((*b)[i], in);
    o << indent << "    const " << real() << " x" << i << " = " << sum(row) << ";\n";
  }
  for (Eigen::Index i = 0; i < n; ++i) o << indent << "    " << state(field, i) << " = x" << i << ";\n";
  o << indent << "}\n";
}

std::string CCode::state(const std::string& field, long i) { return "s->" + field + "[" + std::to_string(i) + "]"; }

}  // namespace resetlab
