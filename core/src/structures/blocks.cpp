// SPDX-License-Identifier: GPL-3.0-or-later
#include "blocks.hpp"

#include <algorithm>
#include <cmath>

#include "resetlab/base/errors.hpp"
#include "resetlab/base/format.hpp"

namespace resetlab::detail {

namespace {

using ordered = nlohmann::ordered_json;

// The number at `v`, or an error naming `key`.
double numberAt(const ObjectReader& r, const json& v, const std::string& key) {
  if (!v.is_number()) r.error(key, "a number", typeName(v));
  return v.get<double>();
}

Polynomial readPolynomial(const ObjectReader& r, const json& v, const std::string& key) {
  if (v.is_number()) return {v.get<double>()};
  if (!v.is_array() || v.empty()) r.error(key, "a list of coefficients, highest power first", v.is_array() ? "an empty list" : typeName(v));
  Polynomial p;
  for (std::size_t i = 0; i < v.size(); ++i) p.push_back(numberAt(r, v[i], key + "[" + std::to_string(i) + "]"));
  return p;
}

[[noreturn]] void fail(const std::string& key, const std::string& expected, const std::string& got) {
  throw InputError(key + " must be " + expected + ", got " + got);
}

std::string size(Eigen::Index rows, Eigen::Index cols) { return std::to_string(rows) + "×" + std::to_string(cols); }

}  // namespace

Eigen::MatrixXd readMatrix(const ObjectReader& r, const json& v, const std::string& key, Flat flat) {
  if (v.is_number()) return Eigen::MatrixXd::Constant(1, 1, v.get<double>());
  if (!v.is_array()) r.error(key, "a matrix (an array of rows, a list or a number)", typeName(v));
  if (v.empty()) return Eigen::MatrixXd::Zero(0, 0);
  if (!v[0].is_array()) {  // a plain list
    Eigen::MatrixXd m(flat == Flat::Row ? 1 : static_cast<Eigen::Index>(v.size()),
                      flat == Flat::Row ? static_cast<Eigen::Index>(v.size()) : 1);
    for (std::size_t i = 0; i < v.size(); ++i)
      m(static_cast<Eigen::Index>(i)) = numberAt(r, v[i], key + "[" + std::to_string(i) + "]");
    return m;
  }
  const std::size_t cols = v[0].size();
  Eigen::MatrixXd m(static_cast<Eigen::Index>(v.size()), static_cast<Eigen::Index>(cols));
  for (std::size_t i = 0; i < v.size(); ++i) {
    const std::string row = key + "[" + std::to_string(i) + "]";
    if (!v[i].is_array()) r.error(row, "a row (an array of numbers)", typeName(v[i]));
    if (v[i].size() != cols)
      r.error(row, "a row of " + std::to_string(cols) + " numbers like the first", std::to_string(v[i].size()) + " numbers");
    for (std::size_t j = 0; j < cols; ++j)
      m(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(j)) =
          numberAt(r, v[i][j], row + "[" + std::to_string(j) + "]");
  }
  return m;
}

TransferFunction readTransferFunction(ObjectReader& b) {
  if (!b.has("num") || !b.has("den")) b.error(b.key("num"), "given with den (a transfer function {\"num\", \"den\"})", "only one of them");
  TransferFunction g{readPolynomial(b, b.raw("num"), b.key("num")), readPolynomial(b, b.raw("den"), b.key("den"))};
  // Leading zeros dropped, as tf() stores them; a zero denominator is left for the checks.
  const auto trim = [](Polynomial& p) {
    while (p.size() > 1 && p.front() == 0.0) p.erase(p.begin());
  };
  trim(g.num);
  trim(g.den);
  return g;
}

LinearBlock readBlock(const json& v, const std::string& key, const std::string& source, const char* extra,
                      std::optional<Eigen::MatrixXd>* extraMatrix) {
  ObjectReader b(v, key, source);
  const bool isTf = b.has("num") || b.has("den");
  const bool isSs = b.has("A") || b.has("B") || b.has("C") || b.has("D");
  if (isTf == isSs)
    b.error(key, "a transfer function {\"num\", \"den\"} or a state-space system {\"A\", \"B\", \"C\", \"D\"}",
            isTf ? "keys of both" : "neither");
  if (extra && b.has(extra)) *extraMatrix = readMatrix(b, b.raw(extra), b.key(extra), Flat::Row);
  LinearBlock block;
  if (isTf) {
    block = readTransferFunction(b);
  } else {
    for (const char* k : {"A", "B", "C"})
      if (!b.has(k)) b.error(b.key(k), "present in a state-space block", "nothing");
    StateSpace s;
    s.A = readMatrix(b, b.raw("A"), b.key("A"), Flat::Row);
    s.B = readMatrix(b, b.raw("B"), b.key("B"), Flat::Column);
    s.C = readMatrix(b, b.raw("C"), b.key("C"), Flat::Row);
    s.D = b.has("D") ? readMatrix(b, b.raw("D"), b.key("D"), Flat::Row) : Eigen::MatrixXd::Zero(1, 1);
    if (s.A.size() == 0) {  // a static gain: no states, B 0×1 and C 1×0
      if (s.B.size() == 0) s.B.resize(0, 1);
      if (s.C.size() == 0) s.C.resize(1, 0);
    }
    block = s;
  }
  b.finish();
  return block;
}

nlohmann::ordered_json matrixJson(const Eigen::MatrixXd& m) {
  ordered rows = ordered::array();
  for (Eigen::Index i = 0; i < m.rows(); ++i) {
    ordered row = ordered::array();
    for (Eigen::Index j = 0; j < m.cols(); ++j) row.push_back(m(i, j));
    rows.push_back(row);
  }
  return rows;
}

nlohmann::ordered_json transferFunctionJson(const TransferFunction& g) { return {{"num", g.num}, {"den", g.den}}; }

nlohmann::ordered_json blockJson(const LinearBlock& block) {
  if (const TransferFunction* g = std::get_if<TransferFunction>(&block)) return transferFunctionJson(*g);
  const StateSpace& s = std::get<StateSpace>(block);
  return {{"A", matrixJson(s.A)}, {"B", matrixJson(s.B)}, {"C", matrixJson(s.C)}, {"D", matrixJson(s.D)}};
}

void checkMatrix(const std::string& key, const Eigen::MatrixXd& m, Eigen::Index rows, Eigen::Index cols) {
  if (m.rows() != rows || m.cols() != cols) fail(key, size(rows, cols), size(m.rows(), m.cols()));
  if (!m.allFinite()) fail(key, "a matrix of finite numbers", "a non-finite entry");
}

void checkBlock(const std::string& key, const LinearBlock& block, bool needsState) {
  Eigen::Index order = 0;
  if (const TransferFunction* g = std::get_if<TransferFunction>(&block)) {
    for (double v : g->num)
      if (!std::isfinite(v)) fail(key + ".num", "finite numbers", formatNumber(v));
    for (double v : g->den)
      if (!std::isfinite(v)) fail(key + ".den", "finite numbers", formatNumber(v));
    if (std::all_of(g->den.begin(), g->den.end(), [](double v) { return v == 0.0; }))
      fail(key + ".den", "a polynomial that is not zero", g->den.empty() ? "an empty list" : "zeros only");
    const TransferFunction n = tf(g->num, g->den);
    if (!n.isProper())
      fail(key, "a proper transfer function (degree of num <= degree of den)",
           "num of degree " + std::to_string(n.num.size() - 1) + " over den of degree " + std::to_string(n.den.size() - 1));
    order = n.order();
  } else {
    const StateSpace& m = std::get<StateSpace>(block);
    order = m.A.rows();
    checkMatrix(key + ".A", m.A, order, order);
    checkMatrix(key + ".B", m.B, order, 1);
    checkMatrix(key + ".C", m.C, 1, order);
    checkMatrix(key + ".D", m.D, 1, 1);
  }
  if (order > kMaxBlockOrder) fail(key, "of order <= " + std::to_string(kMaxBlockOrder), std::to_string(order));
  if (needsState && order < 1) fail(key, "a block with at least one state", "a static gain");
}

}  // namespace resetlab::detail
