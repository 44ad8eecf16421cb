// SPDX-License-Identifier: GPL-3.0-or-later
// The report's appendix: the discrete coefficients of each controller, exactly those that
// `resetlab export` writes (discrete_controller.hpp), so an engineer can check a rig
// implementation against the printed page.
#include <cstdio>

#include "figures/figure_helpers.hpp"
#include "report/report_html.hpp"
#include "report/report_sections.hpp"
#include "resetlab/simulation/discrete_controller.hpp"
#include "resetlab/export/second_order_sections.hpp"

namespace resetlab::ui::sections {

namespace {

using html::esc;

// Full double precision: these are the numbers to type into a rig.
QString number(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return QString::fromLatin1(buf);
}

QString vectorText(const Eigen::VectorXd& v) {
  QStringList parts;
  for (Eigen::Index i = 0; i < v.size(); ++i) parts << number(v[i]);
  return QStringLiteral("[") + parts.join(QStringLiteral(", ")) + QStringLiteral("]");
}

QString matrixText(const Eigen::MatrixXd& m) {
  QStringList rows;
  for (Eigen::Index i = 0; i < m.rows(); ++i) rows << vectorText(m.row(i).transpose());
  return rows.join(QStringLiteral("<br>"));
}

QString sosText(const SecondOrderSections& s) {
  QStringList parts{QStringLiteral("gain ") + number(s.gain)};
  for (const SecondOrderSection& q : s.sections)
    parts << QStringLiteral("b = [%1, %2, %3], a = [%4, %5, %6]")
                 .arg(number(q.b[0]), number(q.b[1]), number(q.b[2]), number(q.a[0]), number(q.a[1]), number(q.a[2]));
  return parts.join(QStringLiteral("<br>"));
}

QStringList linearRow(const QString& name, const DiscreteLinearBlock& b) {
  if (b.order() == 0) return {name, QStringLiteral("0"), QStringLiteral("D = ") + number(b.d), QStringLiteral("—")};
  return {name, QString::number(b.order()),
          QStringLiteral("A = %1<br>B = %2<br>C = %3<br>D = %4")
              .arg(matrixText(b.a), vectorText(b.b), vectorText(b.c), number(b.d)),
          sosText(secondOrderSections(b))};
}

QString coefficientTable(const DiscreteController& c) {
  std::vector<QStringList> rows{{QStringLiteral("Block"), QStringLiteral("Order"), QStringLiteral("State space"),
                                 QStringLiteral("Second-order sections")}};
  rows.push_back(linearRow(QStringLiteral("C_pre (Tustin)"), c.pre));
  if (c.shaping) rows.push_back(linearRow(QStringLiteral("C_s (Tustin)"), *c.shaping));
  if (c.element) {
    const ElementDescription r = c.element->describe();
    QStringList coefficients;
    for (const ElementCoefficient& k : r.coefficients()) {
      const QString value = k.shape == ElementCoefficient::Shape::Number   ? number(k.value(0, 0))
                            : k.shape == ElementCoefficient::Shape::Vector ? vectorText(k.value.col(0))
                                                                           : matrixText(k.value);
      coefficients << QString::fromStdString(k.name).replace(QStringLiteral("_rho"), QStringLiteral("_ρ")) +
                          QStringLiteral(" = ") + value;
    }
    rows.push_back({QStringLiteral("R (%1)").arg(QString::fromStdString(r.flow.name).toUpper()),
                    QString::number(c.element->order()), coefficients.join(QStringLiteral("<br>")),
                    c.element->readsTrigger() ? QStringLiteral("— (its state is reset)") : QStringLiteral("—")});
  }
  rows.push_back(linearRow(QStringLiteral("C_par (Tustin)"), c.parallel));
  rows.push_back(linearRow(QStringLiteral("C_pos (Tustin)"), c.post));
  return html::table(rows, std::vector<int>{14, 6, 45, 35});
}

}  // namespace

void exportedCoefficients(std::vector<ReportBlock>& out, const ReportData& data) {
  const StudyResult& study = *data.study;
  out.push_back(html::heading(QStringLiteral("Appendix: the discrete controllers"), 1));
  out.push_back(html::paragraph(
      QStringLiteral("The coefficients each controller runs with at f_s = %1 Hz, as the simulation runs them and as "
                     "<code>resetlab export</code> writes them: x⁺ = A x + B v, w = C x + D v for every block of the "
                     "chain e → C_pre → v → [R ∥ C_par] → C_pos → u; R resets x ← A_ρ x when its trigger (C_s v, or "
                     "v) changes sign, before its output. Second-order sections: H(z) = gain · Π (b0 + b1 z⁻¹ + "
                     "b2 z⁻²)/(a0 + a1 z⁻¹ + a2 z⁻²).")
          .arg(number(study.design.samplingHz))));
  for (const ControllerResult& c : study.controllers) {
    if (!c.ok()) continue;
    out.push_back(html::heading(esc(controllerLabel(c)) + QStringLiteral(" (") + esc(c.spec.name) +
                                    QStringLiteral(")"),
                                2));
    const DiscreteController d = discreteController(c.controller, study.design.samplingHz);
    out.push_back(html::paragraph(QStringLiteral("<div style=\"font-size:6.5pt\">%1</div>").arg(coefficientTable(d))));
  }
}

}  // namespace resetlab::ui::sections
