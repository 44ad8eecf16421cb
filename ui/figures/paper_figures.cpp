// SPDX-License-Identifier: GPL-3.0-or-later
#include "figures/display_format.hpp"
#include "figures/figure_helpers.hpp"
#include "figures/paper_figures.hpp"
#include "figures/paper_figures_internal.hpp"
#include "figures/plot_annotations.hpp"
#include "figures/plot_layout.hpp"

#include <cmath>


namespace resetlab::ui {

namespace paper {

const ControllerResult* computed(const FigureData& data, const char* name) {
  if (!data.study) return nullptr;
  const ControllerResult* c = data.study->find(name);
  return c && c->ok() ? c : nullptr;
}

QColor familyColor(int index, int count) {
  // Samples of viridis without its light yellow end (readable on white).
  static const QColor stops[] = {QColor(68, 1, 84), QColor(59, 82, 139), QColor(33, 144, 141), QColor(53, 183, 121),
                                 QColor(144, 200, 60)};
  if (count <= 1) return stops[2];
  const double t = static_cast<double>(index) / (count - 1) * 4.0;
  const int i = std::min(3, static_cast<int>(std::floor(t)));
  const double u = t - i;
  auto mix = [u](int a, int b) { return static_cast<int>(std::lround(a + u * (b - a))); };
  return QColor(mix(stops[i].red(), stops[i + 1].red()), mix(stops[i].green(), stops[i + 1].green()),
                mix(stops[i].blue(), stops[i + 1].blue()));
}

PaperClaim claim(const QString& figure, const QString& text, const QString& computedText, ClaimVerdict verdict) {
  return {figure, text, computedText, verdict};
}

QString caption(const QString& paperSays, const QString& resetlabComputes) {
  return QStringLiteral("Paper: %1 ResetLab: %2").arg(paperSays, resetlabComputes);
}

PaperFigure notAvailable(PaperFigure f, const QString& why) {
  f.caption = QStringLiteral("%1 cannot be regenerated: %2.").arg(f.id, why);
  f.claims.push_back(claim(f.id, f.title, why, ClaimVerdict::NotAvailable));
  f.build = [why](QCustomPlot& plot) {
    resetPlot(plot, 1);
    showPlotMessage(plot, why);
  };
  return f;
}

}  // namespace paper

std::vector<PaperFigure> paperFigures(const FigureData& data) {
  std::vector<PaperFigure> all;
  if (!data.study) return all;
  const PaperClaims claims = paperClaims(*data.study);
  const auto append = [&all](std::vector<PaperFigure> group) {
    for (PaperFigure& f : group) all.push_back(std::move(f));
  };
  append(paper::theoryFigures(data, claims));
  append(paper::controllerFigures(data, claims));
  append(paper::experimentFigures(data));
  return all;
}

std::vector<PaperTableRow> paperTable1(const FigureData& data) {
  using namespace paper;
  std::vector<PaperTableRow> rows;
  struct Entry {
    const char* name;
    const char* label;
    double max, rms, kp;
  };
  const Entry entries[] = {{"pid", "PID", kPaperMaxPid, kPaperRmsPid, kNaN},
                           {"reset_a", "Controller A", kPaperMaxA, kPaperRmsA, kPaperKpA},
                           {"reset_b", "Controller B", kPaperMaxB, kPaperRmsB, kPaperKpB}};
  for (const Entry& e : entries) {
    const ControllerResult* c = computed(data, e.name);
    rows.push_back({QStringLiteral("Max. steady-state error [nm]"), QString::fromLatin1(e.label), e.max,
                    c && c->noise ? c->noise->max * 1e9 : kNaN, 2});
  }
  for (const Entry& e : entries) {
    const ControllerResult* c = computed(data, e.name);
    rows.push_back({QStringLiteral("RMS tracking error [nm]"), QString::fromLatin1(e.label), e.rms,
                    c && c->tracking ? c->tracking->rms * 1e9 : kNaN, 2});
  }
  for (const Entry& e : entries) {
    const ControllerResult* c = computed(data, e.name);
    rows.push_back({QStringLiteral("Kp (paper §V.A)"), QString::fromLatin1(e.label), e.kp, c ? c->kp : kNaN, -3});
  }
  return rows;
}

std::vector<PaperClaim> paperTableClaims(const FigureData& data) {
  using namespace paper;
  std::vector<PaperClaim> claims;
  const QString id = QStringLiteral("Table 1");
  const double textA = 34.0;
  const double tableA = -100.0 * (kPaperRmsA / kPaperRmsPid - 1.0);
  claims.push_back(claim(id, QStringLiteral("The text's 34 % reduction of Controller A's RMS tracking error agrees with Table 1."),
                         QStringLiteral("Table 1's own values (%1 → %2 nm) are a %3 % reduction, not %4 %: an erratum of the paper "
                                        "(ResetLab's simulated value is under Fig. 9a).")
                             .arg(displayFixed(kPaperRmsPid, 2), displayFixed(kPaperRmsA, 2), displayFixed(tableA, 1),
                                  displayFixed(textA, 0)),
                         ClaimVerdict::NotReproduced));
  for (const auto& [name, kp] : {std::pair{"reset_a", kPaperKpA}, std::pair{"reset_b", kPaperKpB}}) {
    const ControllerResult* c = computed(data, name);
    if (!c) continue;
    const double rel = c->kp / kp - 1.0;
    claims.push_back(claim(id, QStringLiteral("Kp = %1 for %2.").arg(displayScientific(kp, 3), controllerLabel(*c)),
                           QStringLiteral("the tuning rule gives Kp = %1 (%2 %), γ = %3. The stand-in stage was fitted so that "
                                          "these gains come out: a consistency check, not independent evidence.")
                               .arg(displayScientific(c->kp, 4), displayFixed(100.0 * rel, 3), displayFixed(c->gamma.value_or(kNaN), 4)),
                           std::abs(rel) < 0.01 ? ClaimVerdict::Reproduced : ClaimVerdict::NotReproduced));
  }
  return claims;
}

QString paperFiguresNotRegenerated() {
  return QStringLiteral("Figs. 1 and 11 of the paper are block diagrams (the reset control loop, and where the sine is "
                        "injected for the identification) and Fig. 8a is a photograph of the stage; they hold no data and are "
                        "not regenerated. The paper's figure images are missing from its source; every data figure below is "
                        "recomputed by ResetLab.");
}

}  // namespace resetlab::ui
