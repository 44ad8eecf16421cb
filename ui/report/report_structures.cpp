// SPDX-License-Identifier: GPL-3.0-or-later
// The report's section on the controllers' structures (DESIGN §3.13): for each controller the
// block diagram of its tuned chain (drawn by the window's function), the structure's parameters
// and the equations of its blocks.
#include <QStringList>
#include <algorithm>
#include <cmath>

#include "figures/block_diagram.hpp"
#include "figures/display_format.hpp"
#include "figures/figure_helpers.hpp"
#include "figures/plot_style.hpp"
#include "report/report_html.hpp"
#include "report/report_pages.hpp"
#include "report/report_sections.hpp"
#include "resetlab/structures/structure_registry.hpp"

namespace resetlab::ui::sections {

using html::esc;

namespace {

constexpr double kDiagramScale = 4.0;  // image pixels per drawing unit: sharp at print resolution

QString text(const std::string& s) { return QString::fromStdString(s); }

// A parameter's value as the spec gives it, with what the rule solved for "auto".
QString specValue(const ParameterDescriptor& d, const ControllerResult& c) {
  const ParameterValue v = d.valueIn(c.spec);
  const QString unit = d.unit.empty() ? QString() : (d.unit == "°" ? text(d.unit) : QStringLiteral(" ") + text(d.unit));
  if (const double* x = std::get_if<double>(&v)) return displayCompact(*x, 4) + unit + QStringLiteral(" (fixed)");
  if (std::holds_alternative<Auto>(v)) {
    const auto solved = c.solved.find(d.key);
    return solved == c.solved.end() ? QStringLiteral("auto")
                                    : displayCompact(solved->second, 4) + unit + QStringLiteral(" (solved)");
  }
  if (const std::string* choice = std::get_if<std::string>(&v)) return esc(text(d.choiceLabel(*choice)));
  if (const LinearBlock* b = std::get_if<LinearBlock>(&v)) return QStringLiteral("order %1, from the file").arg(orderOf(*b));
  const Eigen::MatrixXd& m = std::get<Eigen::MatrixXd>(v);
  return QStringLiteral("%1×%2, from the file").arg(m.rows()).arg(m.cols());
}

// The structure's own parameters, as asked and as tuned.
std::vector<QStringList> parameterRows(const ControllerResult& c) {
  const ControllerSpec& s = c.spec;
  const Structure& structure = structureOf(s);
  std::vector<QStringList> rows{{QStringLiteral("Parameter"), QStringLiteral("Value")}};
  rows.push_back({QStringLiteral("Targets"), QStringLiteral("f_c = %1 Hz, PM = %2°")
                                                 .arg(displayFixed(s.crossoverHz, 1), displayFixed(s.phaseMarginDeg, 1))});
  rows.push_back({text(structure.info().gainName), displayScientific(c.kp, 4) + QStringLiteral(" (") + esc(text(c.gainRule)) + QStringLiteral(")")});
  for (const ParameterDescriptor& d : structure.parameters()) {
    if (d.key == "crossover_hz" || d.key == "phase_margin_deg" || d.type == ParameterType::Name) continue;
    if ((d.type == ParameterType::Block || d.type == ParameterType::Matrix) && !s.parameters.has(d.key)) continue;
    rows.push_back({esc(text(d.symbol)), specValue(d, c)});
  }
  for (const TunedValue& v : c.tunedValues) {
    if (!v.text.empty()) continue;  // a choice, listed above
    rows.push_back({esc(text(v.label)), v.unit == "Hz" ? displayScientific(v.value, 4) + QStringLiteral(" Hz")
                                                         : displayCompact(v.value, 4) + (v.unit.empty() ? QString() : QStringLiteral(" ") + esc(text(v.unit)))});
  }
  if (s.shapingFilter) {
    const double phi = radToDeg(shapingPhase(*s.shapingFilter, c.crossover));
    rows.push_back({QStringLiteral("Shaping filter C_s"), QStringLiteral("order %1; φ = −∠C_s(jω_c) = %2° at f_c")
                                                              .arg(QString::number(s.shapingFilter->order()), displayFixed(phi, 2))});
  } else if (structure.info().triggered()) {
    rows.push_back({QStringLiteral("Shaping filter C_s"), QStringLiteral("none: R resets on the zero crossings of v")});
  }
  return rows;
}

QString equations(const ControllerResult& c) {
  QString items;
  for (const QString& line : chainEquations(c.controller)) items += QStringLiteral("<li>%1</li>").arg(esc(line));
  if (hasElement(c.controller))
    items += QStringLiteral("<li>Base linear controller (A_ρ = I): C_bl(s) = %1</li>")
                 .arg(esc(displayTransferFunction(baseLinearTransferFunction(c.controller))));
  return QStringLiteral("<ul style=\"font-size:8pt\">%1</ul>").arg(items);
}

}  // namespace

void structures(std::vector<ReportBlock>& out, const ReportData& data, int& figureNumber) {
  const StudyResult& study = *data.study;
  out.push_back(html::pageBreak());
  out.push_back(html::heading(QStringLiteral("Controller structures"), 1));
  out.push_back(html::paragraph(QStringLiteral(
      "<p>Every controller is the Lur'e chain e → C_pre → v → [R ∥ C_par] → C_pos → u, u = C_pos (R(v) + C_par v). R is a "
      "reset element: ẋ_r = A_R x_r + B_R v, u_r = C_R x_r + D_R v, and x_r⁺ = A_ρ x_r when its trigger crosses zero — v "
      "itself, or C_s v when a shaping filter C_s is set (R still integrates v). A linear controller has no R. In the "
      "diagrams, blocks equal to 1 (C_pre, C_pos) or 0 (C_par) are wires; the reset element and its trigger are in the "
      "controller's colour. The values are those tuned for this report. Polynomials in s, highest power first, s in rad/s.</p>")));
  for (std::size_t i = 0; i < study.controllers.size(); ++i) {
    const ControllerResult& c = study.controllers[i];
    const QString label = esc(controllerLabel(c));
    const StructureInfo& info = structureOf(c.spec).info();
    out.push_back(html::heading(QStringLiteral("%1 — %2").arg(label, esc(text(info.name))), 2));
    if (!c.ok()) {
      out.push_back(html::paragraph(QStringLiteral("<p>%1 could not be tuned: %2.</p>").arg(label, esc(*c.error))));
      continue;
    }
    ReportBlock b;
    b.kind = ReportBlock::Kind::Image;
    b.image = chainDiagramImage(c.controller, controllerColor(c.spec.name, static_cast<int>(i)), kDiagramScale, c.chainLabels);
    b.widthFraction = std::min(0.85, 1.3 * chainDiagramSize(c.controller).width() / PageGeometry().contentWidth());
    b.fileStem = QStringLiteral("structure_") + QString::fromStdString(c.spec.name);
    b.html = html::caption(QStringLiteral("Figure %1").arg(figureNumber++), QStringLiteral("The chain of ") + label,
                           esc(text(info.summary)) + QStringLiteral(" (") + esc(text(info.source)) + QStringLiteral(")"));
    out.push_back(std::move(b));
    QString table = html::table(parameterRows(c), 34);
    table.replace(QStringLiteral("align=\"right\""), QStringLiteral("align=\"left\""));
    out.push_back(html::paragraph(table + equations(c)));
  }
}

}  // namespace resetlab::ui::sections
