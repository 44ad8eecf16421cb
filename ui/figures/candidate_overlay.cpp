// SPDX-License-Identifier: GPL-3.0-or-later
#include "figures/candidate_overlay.hpp"

#include "figures/figure_curves.hpp"
#include "figures/figure_helpers.hpp"
#include "figures/plot_curves.hpp"
#include "figures/plot_style.hpp"

namespace resetlab::ui {

namespace {

// A colour no controller of the paper design uses, so the candidate stands apart from the
// dashed |S_∞| of the reset controllers.
QPen candidatePen() { return curvePen(QColor(0, 150, 90), 2.0, Qt::DashLine); }

// The panel of the noise figure that shows `controller`: one per shown controller with a run.
int noisePanelOf(const FigureData& data, const std::string& controller) {
  int panel = 0;
  for (const ShownController& s : shownControllers(data)) {
    if (!s.result->ok() || !runOf(*s.result, SimulationCase::Noise)) continue;
    if (s.result->spec.name == controller) return panel;
    ++panel;
  }
  return -1;
}

}  // namespace

std::shared_ptr<const CandidateOverlay> makeCandidateOverlay(std::shared_ptr<const StudyResult> study,
                                                             const std::string& controller, const std::string& label) {
  if (!study) return nullptr;
  const ControllerResult* c = study->find(controller);
  if (!c || !c->ok()) return nullptr;
  auto out = std::make_shared<CandidateOverlay>();
  out->controller = controller;
  out->label = label;
  out->curves = computeCurves(*study, *c);
  out->study = std::move(study);
  return out;
}

void drawCandidateOverlay(FigureKind kind, QCustomPlot& plot, const FigureData& data) {
  if (!data.candidate || !data.candidate->curves) return;
  const ControllerCurves& c = *data.candidate->curves;
  const QList<QCPAxisRect*> rects = plot.axisRects();
  const QString name = QString::fromStdString(data.candidate->label);
  const auto add = [&](int panel, const CurvePoints& points, bool legend) {
    if (points && panel >= 0 && panel < rects.size()) addCurve(rects[panel], points, candidatePen(), name, legend);
  };
  switch (kind) {
    case FigureKind::OpenLoopBode:
      add(0, c.openLoopDb, true);
      add(1, c.openLoopDeg, false);
      return;
    case FigureKind::Sensitivity:
      add(0, c.sensitivityDb, true);
      add(1, c.complementaryDb, false);
      return;
    case FigureKind::Tracking: add(0, c.trackingErrorNm, true); return;
    case FigureKind::Noise: add(noisePanelOf(data, data.candidate->controller), c.noiseErrorNm, false); return;
    case FigureKind::ResetElementDf:
      add(0, c.leadDb, true);
      add(1, c.leadDeg, false);
      return;
    case FigureKind::Stage: return;
  }
}

}  // namespace resetlab::ui
