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
#include "figures/structure_names.hpp"
#include "report/report_html.hpp"
#include "report/report_pages.hpp"
#include "report/report_sections.hpp"

namespace resetlab::ui::sections {

using html::esc;

namespace {

constexpr double kDiagramScale = 4.0;  // image pixels per drawing unit: sharp at print resolution

QString hz(double omega) { return displayScientific(radPerSecToHz(omega), 4) + QStringLiteral(" Hz"); }

QString gammaText(const ControllerResult& c) {
  if (!c.gamma) return QStringLiteral("—");
  return displayFixed(*c.gamma, 4) + (c.spec.gamma ? QStringLiteral(" (fixed)") : QStringLiteral(" (solved)"));
}

// The structure's own parameters, as asked and as tuned.
std::vector<QStringList> parameterRows(const ControllerResult& c) {
  const ControllerSpec& s = c.spec;
  std::vector<QStringList> rows{{QStringLiteral("Parameter"), QStringLiteral("Value")}};
  rows.push_back({QStringLiteral("Targets"), QStringLiteral("f_c = %1 Hz, PM = %2°")
                                                 .arg(displayFixed(s.crossoverHz, 1), displayFixed(s.phaseMarginDeg, 1))});
  QString rule = QStringLiteral(" (|L_DF(jω_c)| = 1)");
  if (s.kind == ControllerKind::Reset && s.kp) rule = QStringLiteral(" (fixed)");
  if (s.kind == ControllerKind::ResetPid && s.gainRule == GainRule::MatchHighFrequencyGain)
    rule = QStringLiteral(" (the high-frequency gain of %1)").arg(esc(s.reference));
  rows.push_back({s.kind == ControllerKind::Reset ? QStringLiteral("Factor on C_pos") : QStringLiteral("Kp"),
                  displayScientific(c.kp, 4) + rule});
  if (c.pid)
    rows.push_back({QStringLiteral("PID corners f_i, f_d, f_t, f_l"),
                    QStringLiteral("%1, %2, %3, %4")
                        .arg(hz(c.pid->integratorCorner), hz(c.pid->derivativeCorner), hz(c.pid->tamingCorner),
                             hz(c.pid->lowPassCorner))});
  switch (s.kind) {
    case ControllerKind::Pid: break;
    case ControllerKind::ResetPid:
      rows.push_back({QStringLiteral("Placement of Σ_r"), s.placement == ResetPlacement::AfterLinearPart
                                                              ? QStringLiteral("after Σ_nr")
                                                              : QStringLiteral("before Σ_nr (eq. rpid1)")});
      rows.push_back({QStringLiteral("γ, α"), gammaText(c) + QStringLiteral(", ") + displayFixed(s.alpha, 3)});
      if (c.resetPid)
        rows.push_back({QStringLiteral("Corners f_i, f_d, αf_d, f_l"),
                        QStringLiteral("%1, %2, %3, %4")
                            .arg(hz(c.resetPid->integratorCorner), hz(c.resetPid->derivativeCorner),
                                 hz(c.resetPid->alpha * c.resetPid->derivativeCorner), hz(c.resetPid->lowPassCorner))});
      break;
    case ControllerKind::Cglp:
      rows.push_back({QStringLiteral("CgLp phase at ω_c"), s.gamma ? QStringLiteral("follows from the fixed γ")
                                                                   : displayFixed(s.cglpPhaseDeg, 1) + QStringLiteral("° (γ solved for it)")});
      rows.push_back({QStringLiteral("γ, α"), gammaText(c) + QStringLiteral(", ") + displayFixed(s.alpha, 3)});
      rows.push_back({QStringLiteral("ω_c/ω_r, ω_t/ω_c"), displayFixed(s.resetRatio, 2) + QStringLiteral(", ") + displayFixed(s.tamingRatio, 2)});
      if (c.cglp)
        rows.push_back({QStringLiteral("CgLp corners f_r, αf_r, f_t"),
                        QStringLiteral("%1, %2, %3")
                            .arg(hz(c.cglp->resetCorner), hz(c.cglp->alpha * c.cglp->resetCorner), hz(c.cglp->tamingCorner))});
      break;
    case ControllerKind::Clegg: rows.push_back({QStringLiteral("γ of the Clegg integrator"), gammaText(c)}); break;
    case ControllerKind::Pci:
      rows.push_back({QStringLiteral("PCI weight p"), displayFixed(c.pciWeight.value_or(s.pciWeight), 3)});
      break;
    case ControllerKind::Reset:
      rows.push_back({QStringLiteral("Reset"), s.structure && s.structure->aRho ? QStringLiteral("A_ρ from the file")
                                                                               : QStringLiteral("A_ρ = γI, γ = ") + gammaText(c)});
      break;
  }
  if (s.shapingFilter) {
    const double phi = radToDeg(shapingPhase(*s.shapingFilter, c.crossover));
    rows.push_back({QStringLiteral("Shaping filter C_s"), QStringLiteral("order %1; φ = −∠C_s(jω_c) = %2° at f_c")
                                                              .arg(QString::number(s.shapingFilter->order()), displayFixed(phi, 2))});
  } else if (s.kind != ControllerKind::Pid) {
    rows.push_back({QStringLiteral("Shaping filter C_s"), QStringLiteral("none: R resets on the zero crossings of v")});
  }
  return rows;
}

QString equations(const ControllerResult& c) {
  QString items;
  for (const QString& line : chainEquations(c.controller)) items += QStringLiteral("<li>%1</li>").arg(esc(line));
  if (c.controller.resetElement)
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
    out.push_back(html::heading(QStringLiteral("%1 — %2").arg(label, esc(structureName(c.spec.kind))), 2));
    if (!c.ok()) {
      out.push_back(html::paragraph(QStringLiteral("<p>%1 could not be tuned: %2.</p>").arg(label, esc(*c.error))));
      continue;
    }
    ReportBlock b;
    b.kind = ReportBlock::Kind::Image;
    b.image = chainDiagramImage(c.controller, controllerColor(c.spec.name, static_cast<int>(i)), kDiagramScale);
    b.widthFraction = std::min(0.85, 1.3 * chainDiagramSize(c.controller).width() / PageGeometry().contentWidth());
    b.fileStem = QStringLiteral("structure_") + QString::fromStdString(c.spec.name);
    b.html = html::caption(QStringLiteral("Figure %1").arg(figureNumber++), QStringLiteral("The chain of ") + label,
                           esc(structureSummary(c.spec.kind)));
    out.push_back(std::move(b));
    QString table = html::table(parameterRows(c), 34);
    table.replace(QStringLiteral("align=\"right\""), QStringLiteral("align=\"left\""));
    out.push_back(html::paragraph(table + equations(c)));
  }
}

}  // namespace resetlab::ui::sections
