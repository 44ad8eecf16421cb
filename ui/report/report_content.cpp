// SPDX-License-Identifier: GPL-3.0-or-later
// The report's figure sections and the reproduction of the paper; report_summary.cpp holds the
// first page.
#include "report/report_content.hpp"

#include <algorithm>
#include <cmath>

#include "figures/display_format.hpp"
#include "figures/figure_helpers.hpp"
#include "figures/figures.hpp"
#include "report/report_html.hpp"
#include "report/report_sections.hpp"
#include "resetlab/study/stage_description.hpp"

namespace resetlab::ui {

using html::esc;

namespace {

const QString kGood = QStringLiteral("#1b7a2f");
const QString kPartly = QStringLiteral("#a15c00");
const QString kBad = QStringLiteral("#b3261e");
const QString kNeutral = QStringLiteral("#6b6b6b");

QString verdictColor(ClaimVerdict v) {
  switch (v) {
    case ClaimVerdict::Reproduced: return kGood;
    case ClaimVerdict::Partly: return kPartly;
    case ClaimVerdict::NotReproduced: return kBad;
    case ClaimVerdict::NotAvailable: return kNeutral;
  }
  return kNeutral;
}


QString failures(const StudyResult& study) {
  QStringList parts;
  for (const ControllerResult& c : study.controllers) {
    if (!c.ok()) parts << QStringLiteral("%1 could not be computed (%2).").arg(esc(controllerLabel(c)), esc(*c.error));
    else if (c.timeDomainError) parts << esc(*c.timeDomainError) + QStringLiteral(".");
  }
  return parts.isEmpty() ? QString() : QStringLiteral(" ") + parts.join(QLatin1Char(' '));
}

// Where the time-domain results come from, when it is not the stage the frequency analysis uses.
QString simulatedOn(const StudyResult& study) {
  QString text;
  if (const QString note = simulatedStageNote(study); !note.isEmpty()) {
    text += QStringLiteral(" ") + esc(note.left(1).toUpper() + note.mid(1)) + QStringLiteral(".");
  }
  if (study.simulated && study.simulated->delay > 0.0)
    text += QStringLiteral(" The loop's delay is %1.")
                .arg(esc(describeDelayRealisation(study.simulated->delay, study.design.samplingHz)));
  return text;
}

QString figureCaption(FigureKind kind, const ReportData& data) {
  const StudyResult& study = *data.study;
  QStringList items;
  switch (kind) {
    case FigureKind::OpenLoopBode: {
      for (const ControllerResult& c : study.controllers) {
        if (!c.ok()) continue;
        const LoopMetrics& m = c.metrics;
        items << QStringLiteral("%1: f_c = %2 Hz, PM = %3°, GM = %4")
                     .arg(esc(controllerLabel(c)), m.crossover ? displayFixed(radPerSecToHz(*m.crossover), 1) : QStringLiteral("none"),
                          m.phaseMarginDeg ? displayFixed(*m.phaseMarginDeg, 2) : QStringLiteral("none"),
                          m.gainMarginDb ? displayFixed(*m.gainMarginDb, 2) + QStringLiteral(" dB") : QStringLiteral("none"));
      }
      return QStringLiteral("L_DF(jω) = C_DF(jω)·P(jω) of each controller on the stage, in continuous time as in the paper; "
                            "the reset element enters through its describing function H₁. Dots and dashed lines mark the gain "
                            "crossovers; PM = 180° + ∠L_DF at the crossover. %1.")
                 .arg(items.join(QStringLiteral("; "))) +
             failures(study);
    }
    case FigureKind::Sensitivity: {
      for (const ControllerResult& c : study.controllers) {
        if (!c.ok()) continue;
        const LoopMetrics& m = c.metrics;
        QString s = QStringLiteral("%1: peak |S| %2 dB at %3 Hz, bandwidth %4 Hz")
                        .arg(esc(controllerLabel(c)), displayFixed(m.peakSensitivityDb, 2),
                             displayFixed(radPerSecToHz(m.peakSensitivityFrequency), 1),
                             m.bandwidth ? displayFixed(radPerSecToHz(*m.bandwidth), 1) : QStringLiteral("none"));
        if (const std::size_t diverged = divergedIdentificationPoints(c); diverged > 0)
          s += QStringLiteral(" (%1 identification runs diverged)").arg(QString::number(diverged));
        items << s;
      }
      const IdentificationSpec& is = study.design.scenario.identification;
      return QStringLiteral("Lines: S_DF = 1/(1 + L_DF) and T_DF = L_DF/(1 + L_DF). Markers: closed-loop identification of the "
                            "sampled %1 kHz loop, as in the paper: a %2 nm sine injected at the sensor at %3 frequencies from "
                            "%4 Hz to %5 Hz, S from n to y + n and T from −n to y. %6.")
                 .arg(displayFixed(study.design.samplingHz / 1e3, 0), displayFixed(is.amplitude * 1e9, 0),
                      QString::number(is.points), displayFixed(is.startHz, 0), displayFixed(is.stopHz, 0),
                      items.join(QStringLiteral("; "))) +
             simulatedOn(study) + failures(study);
    }
    case FigureKind::Tracking: {
      for (const ControllerResult& c : study.controllers) {
        if (!c.ok() || !c.tracking) continue;
        items << QStringLiteral("%1: RMS %2 nm, max %3 nm")
                     .arg(esc(controllerLabel(c)), displayFixed(c.tracking->rms * 1e9, 2), displayFixed(c.tracking->max * 1e9, 2));
      }
      return QStringLiteral("Error r − y of the sampled loop on the paper's triangular reference (dashed grey, right axis), "
                            "built from fourth-order point-to-point moves, with %1 feedforward. RMS and max from the end of the "
                            "first move to the end of the last (dotted lines); the rest after it is in neither. %2.")
                 .arg(QString::fromLatin1(toString(study.design.scenario.feedforward.kind)), items.join(QStringLiteral("; "))) +
             simulatedOn(study) + failures(study);
    }
    case FigureKind::Noise: {
      for (const ControllerResult& c : study.controllers) {
        if (!c.ok() || !c.noise) continue;
        items << QStringLiteral("%1: max %2 nm, RMS %3 nm")
                     .arg(esc(controllerLabel(c)), displayFixed(c.noise->max * 1e9, 2), displayFixed(c.noise->rms * 1e9, 2));
      }
      const NoiseSpec& n = study.design.scenario.noise;
      return QStringLiteral("Error r − y with r = 0 and white measurement noise uniform in ±%1 nm (seed %2) for %3 s; metrics "
                            "over the last %4 s (shaded). %5.")
                 .arg(displayFixed(n.amplitude * 1e9, 0), QString::number(n.seed), displayFixed(n.duration, 2),
                      displayFixed(n.window, 2), items.join(QStringLiteral("; "))) +
             simulatedOn(study) + failures(study);
    }
    case FigureKind::ResetElementDf: {
      for (const ControllerResult& c : study.controllers) {
        if (!c.ok() || !c.lead.reset) continue;
        const Controller& lead = *c.lead.reset;
        const Controller linear = baseLinearTwin(lead);
        const double wc = c.crossover;
        items << QStringLiteral("%1: %2° at f_c with reset, %3° without")
                     .arg(esc(controllerLabel(c)), displayFixed(radToDeg(std::arg(controllerResponse(lead, wc))), 2),
                          displayFixed(radToDeg(std::arg(controllerResponse(linear, wc))), 2));
      }
      for (const ControllerResult& c : study.controllers) {
        if (!c.ok() || !c.lead.linear) continue;
        items << QStringLiteral("%1's lead: %2° at f_c")
                     .arg(esc(controllerLabel(c)), displayFixed(radToDeg(std::arg(c.lead.linear->at(c.crossover))), 2));
      }
      return QStringLiteral("The block that supplies each controller's phase lead — for a Reset PID Σ_r·(1 + s/ω_d) with "
                            "Σ_r = 1/(s/(αω_d) + 1) reset with γ — as its describing function (solid), its third "
                            "harmonic (dotted) and the same network without reset (dashed), against the linear leads "
                            "(the PID's). The reset supplies the phase the lag network alone would not. %1.")
                 .arg(items.join(QStringLiteral("; "))) +
             failures(study);
    }
    case FigureKind::Stage: return {};  // the stage section has its own caption
  }
  return {};
}

}  // namespace

namespace sections {

void figures(std::vector<ReportBlock>& out, const ReportData& data, int& figureNumber) {
  out.push_back(html::pageBreak());
  out.push_back(html::heading(QStringLiteral("Figures"), 1));
  const bool others = std::any_of(data.study->controllers.begin(), data.study->controllers.end(), [](const ControllerResult& c) {
    return c.spec.name != "pid" && c.spec.name != "reset_a" && c.spec.name != "reset_b";
  });
  out.push_back(html::paragraph(QStringLiteral("<p>The figures of the ResetLab window, drawn by the same code. Colours: PID dark "
                                               "grey, Reset PID A blue, Reset PID B red-orange%1.</p>")
                                    .arg(others ? QStringLiteral("; the other controllers as each figure's legend shows")
                                                : QString())));
  const FigureData* fd = &data.figures;
  for (FigureKind kind : kPlotGridFigures) {
    ReportBlock b;
    b.kind = ReportBlock::Kind::Figure;
    b.aspect = kind == FigureKind::Tracking ? 0.52 : (kind == FigureKind::Noise ? 0.55 : 0.6);
    b.build = [fd, kind](QCustomPlot& plot) { buildFigure(kind, plot, *fd); };
    b.fileStem = figureFileStem(kind);
    b.html = html::caption(QStringLiteral("Figure %1").arg(figureNumber++), figureTitle(kind), figureCaption(kind, data));
    out.push_back(std::move(b));
  }
}

void landscapes(std::vector<ReportBlock>& out, const ReportData& data, int& figureNumber) {
  if (!data.options.landscape) return;
  out.push_back(html::pageBreak());
  out.push_back(html::heading(QStringLiteral("Design landscape"), 1));
  if (data.landscapeImages.empty()) {
    out.push_back(html::paragraph(
        data.study->landscapeError
            ? QStringLiteral("<p>The landscape could not be computed: %1.</p>").arg(esc(*data.study->landscapeError))
            : QStringLiteral("<p>The design has no Reset PID, so there is no (γ, α) landscape to show.</p>")));
    return;
  }
  for (const LandscapeImage& img : data.landscapeImages) {
    ReportBlock b;
    if (img.image.isNull()) {
      b = html::paragraph(html::caption(QStringLiteral("Figure %1").arg(figureNumber++), img.title,
                                      esc(QStringLiteral("The image could not be rendered: ") + img.error) +
                                          QStringLiteral(" ") + img.caption));
    } else {
      b.kind = ReportBlock::Kind::Image;
      b.image = img.image;
      b.widthFraction = 0.78;
      b.fileStem = img.fileStem;
      b.html = html::caption(QStringLiteral("Figure %1").arg(figureNumber++), img.title, esc(img.caption));
    }
    out.push_back(std::move(b));
  }
}

void paper(std::vector<ReportBlock>& out, const ReportData& data, const std::vector<PaperFigure>& figures) {
  out.push_back(html::pageBreak());
  out.push_back(html::heading(QStringLiteral("Reproduction of the paper"), 1));
  QString intro = QStringLiteral("<p>%1</p>").arg(esc(paperFiguresNotRegenerated()));
  intro += QStringLiteral(
      "<p>Each caption states the paper's claim (<i>Paper</i>) and what ResetLab computes (<i>ResetLab</i>); every number in "
      "the ResetLab part is computed for this report. The verdicts are collected in the list of claims at the end. The "
      "experiments are simulated on %1, not measured. Known errata of the paper: Γ_D is used but not defined (ResetLab uses "
      "Γ_D = Δ_D⁻¹A_ρΔΛ⁻¹); the stability section labels A_cl as “C_0”; the text's 34 % RMS reduction for Controller A "
      "disagrees with Table 1 (44 %); “β” names both the cutoff ratio of Fig. 4 and the H_β multiplier (called cutoff ratio "
      "and β here).</p>")
               .arg(isDefaultStage(data.study->design.plant)
                        ? QStringLiteral("the fitted stand-in stage (the paper gives no plant numbers)")
                        : data.study->design.plant.kind == PlantKind::MeasuredFrf
                              ? QStringLiteral("the model fitted to the design's measured FRF (the frequency analysis uses "
                                               "the data)")
                              : QStringLiteral("the design's stage model"));
  out.push_back(html::paragraph(intro));
  for (const PaperFigure& f : figures) {
    ReportBlock b;
    b.kind = ReportBlock::Kind::Figure;
    b.aspect = f.aspect;
    b.widthFraction = 0.92;
    b.build = f.build;
    b.fileStem = f.fileStem;
    QStringList verdicts;
    for (ClaimVerdict v : {ClaimVerdict::Reproduced, ClaimVerdict::Partly, ClaimVerdict::NotReproduced, ClaimVerdict::NotAvailable}) {
      const auto k = std::count_if(f.claims.begin(), f.claims.end(), [v](const PaperClaim& c) { return c.verdict == v; });
      if (k > 0) verdicts << html::colored(QStringLiteral("%1 %2").arg(QString::number(k), esc(toString(v))), verdictColor(v));
    }
    QString body = esc(f.caption);
    if (!verdicts.isEmpty())
      body += QStringLiteral(" <i>Claims:</i> ") + verdicts.join(QStringLiteral(", ")) + QStringLiteral(" (listed at the end).");
    b.html = html::caption(QStringLiteral("Paper ") + f.id, f.title, body);
    out.push_back(std::move(b));
  }

  // Table 1, the paper's values next to ResetLab's.
  out.push_back(html::heading(QStringLiteral("Table 1 of the paper next to ResetLab"), 2));
  std::vector<QStringList> rows{{QStringLiteral("Quantity"), QStringLiteral("Controller"), QStringLiteral("Paper"),
                                 QStringLiteral("ResetLab"), QStringLiteral("ResetLab / paper")}};
  for (const PaperTableRow& r : paperTable1(data.figures)) {
    auto show = [&](double v) {
      if (!std::isfinite(v)) return QStringLiteral("—");
      return r.decimals < 0 ? displayScientific(v, -r.decimals) : displayFixed(v, r.decimals);
    };
    rows.push_back({esc(r.quantity), esc(r.controller), show(r.paper), show(r.resetlab),
                    std::isfinite(r.paper) && std::isfinite(r.resetlab) ? displayFixed(r.resetlab / r.paper, 3) : QStringLiteral("—")});
  }
  out.push_back(html::paragraph(
      html::table(rows, 34) +
      QStringLiteral("<p style=\"font-size:7.5pt; color:#555\">The paper's errors were measured on the stage with a 10 nm "
                     "interferometer; ResetLab's are simulated on the model without sensor quantisation. The Kp values come "
                     "out close by construction: the stand-in stage was fitted to them.</p>")));

  // Every claim with its verdict, in chunks so that the list can break across pages.
  std::vector<PaperClaim> claims;
  for (const PaperFigure& f : figures) claims.insert(claims.end(), f.claims.begin(), f.claims.end());
  const std::vector<PaperClaim> tableClaims = paperTableClaims(data.figures);
  claims.insert(claims.end(), tableClaims.begin(), tableClaims.end());
  int counts[4] = {0, 0, 0, 0};
  for (const PaperClaim& c : claims) ++counts[static_cast<int>(c.verdict)];
  out.push_back(html::heading(QStringLiteral("The paper's claims and what ResetLab computes"), 2));
  out.push_back(html::paragraph(QStringLiteral("<p>%1 claims: %2 reproduced, %3 partly reproduced, %4 not reproduced, %5 not "
                                               "available.</p>")
                                    .arg(QString::number(claims.size()), html::colored(QString::number(counts[0]), kGood),
                                         html::colored(QString::number(counts[1]), kPartly),
                                         html::colored(QString::number(counts[2]), kBad),
                                         html::colored(QString::number(counts[3]), kNeutral))));
  const std::size_t chunk = 5;
  for (std::size_t i = 0; i < claims.size(); i += chunk) {
    std::vector<QStringList> t{{QStringLiteral("Where"), QStringLiteral("The paper"), QStringLiteral("ResetLab computes"),
                                QStringLiteral("Verdict")}};
    for (std::size_t k = i; k < std::min(claims.size(), i + chunk); ++k) {
      const PaperClaim& c = claims[k];
      t.push_back({esc(c.figure), esc(c.claim), esc(c.computed), html::colored(esc(toString(c.verdict)), verdictColor(c.verdict))});
    }
    QString tableHtml = html::table(t, std::vector<int>{9, 34, 43, 14});
    tableHtml.replace(QStringLiteral("align=\"right\""), QStringLiteral("align=\"left\""));
    out.push_back(html::paragraph(QStringLiteral("<div style=\"font-size:7.5pt\">%1</div>").arg(tableHtml)));
  }
}

}  // namespace sections

std::vector<ReportBlock> reportBlocks(const ReportData& data, const std::vector<PaperFigure>* paper) {
  std::vector<ReportBlock> out;
  int figureNumber = 1;
  sections::summary(out, data);
  sections::structures(out, data, figureNumber);
  sections::stage(out, data, figureNumber);
  sections::figures(out, data, figureNumber);
  sections::harmonics(out, data, figureNumber);
  sections::shapedTrigger(out, data, figureNumber);
  sections::resetLaws(out, data, figureNumber);
  sections::landscapes(out, data, figureNumber);
  if (data.tuning) sections::tuning(out, data, figureNumber);
  if (paper) sections::paper(out, data, *paper);
  sections::exportedCoefficients(out, data);
  return out;
}

}  // namespace resetlab::ui
