// SPDX-License-Identifier: GPL-3.0-or-later
#include "figures/display_format.hpp"

#include <algorithm>
#include <cmath>

#include "resetlab/base/format.hpp"

namespace resetlab::ui {

namespace {

// "·10⁻³"
QString powerOfTen(int exponent) {
  static const char16_t* superscripts[] = {u"⁰", u"¹", u"²", u"³", u"⁴", u"⁵", u"⁶", u"⁷", u"⁸", u"⁹"};
  QString exp = QStringLiteral("·10");
  if (exponent < 0) exp += QChar(0x207B);
  for (QChar c : QString::number(std::abs(exponent))) exp += QString::fromUtf16(superscripts[c.digitValue()]);
  return exp;
}

}  // namespace

QString displayFixed(double value, int decimals) {
  if (!std::isfinite(value)) return QStringLiteral("n/a");
  if (std::abs(value) < 0.5 * std::pow(10.0, -decimals)) value = 0.0;  // no "−0.0"
  QString s = QString::fromStdString(formatFixed(value, decimals));
  if (s.startsWith(QLatin1Char('-'))) s.replace(0, 1, QChar(0x2212));
  return s;
}

QString displayNanometres(double metres, int decimals) { return displayFixed(metres * 1e9, decimals); }

QString displayScientific(double value, int significant) {
  if (!std::isfinite(value)) return QStringLiteral("n/a");
  if (value == 0.0) return QStringLiteral("0");
  const int exponent = static_cast<int>(std::floor(std::log10(std::abs(value))));
  const double mantissa = value / std::pow(10.0, exponent);
  if (exponent >= -2 && exponent <= 3) return displayFixed(value, std::max(0, significant - 1 - exponent));
  return displayFixed(mantissa, significant - 1) + powerOfTen(exponent);
}

QString displayCompact(double value, int significant) {
  if (!std::isfinite(value)) return QStringLiteral("n/a");
  QString s = QString::fromStdString(formatNumber(value, significant));
  const int e = s.indexOf(QLatin1Char('e'));
  if (e >= 0) s = s.left(e) + powerOfTen(s.mid(e + 1).toInt());
  if (s.startsWith(QLatin1Char('-'))) s.replace(0, 1, QChar(0x2212));
  return s;
}

QString displayPolynomial(const Polynomial& p, int significant) {
  static const char16_t* powers[] = {u"", u"", u"²", u"³", u"⁴", u"⁵", u"⁶", u"⁷", u"⁸", u"⁹"};
  QString out;
  const int degree = static_cast<int>(p.size()) - 1;
  for (int i = 0; i <= degree; ++i) {
    const double c = p[static_cast<std::size_t>(i)];
    if (c == 0.0) continue;
    const int power = degree - i;
    if (!out.isEmpty()) out += c < 0.0 ? QStringLiteral(" − ") : QStringLiteral(" + ");
    else if (c < 0.0) out += QChar(0x2212);
    const double a = std::abs(c);
    if (power == 0 || a != 1.0) out += displayCompact(a, significant);
    if (power > 0) {
      if (a != 1.0) out += QLatin1Char(' ');
      out += QLatin1Char('s');
      if (power < 10) out += QString::fromUtf16(powers[power]);
      else out += QStringLiteral("^%1").arg(power);
    }
  }
  return out.isEmpty() ? QStringLiteral("0") : out;
}

QString displayTransferFunction(const TransferFunction& g, int significant) {
  const auto terms = [](const Polynomial& p) { return std::count_if(p.begin(), p.end(), [](double c) { return c != 0.0; }); };
  const auto wrap = [&](const Polynomial& p) {
    const QString s = displayPolynomial(p, significant);
    return terms(p) > 1 ? QStringLiteral("(") + s + QStringLiteral(")") : s;
  };
  if (g.den.size() == 1 && g.den[0] == 1.0) return displayPolynomial(g.num, significant);
  return wrap(g.num) + QStringLiteral("/") + wrap(g.den);
}

}  // namespace resetlab::ui
