// SPDX-License-Identifier: GPL-3.0-or-later
// The resets the sampled loop counts per period of a sensor sine (the identification sweep's
// reset flags, reset_count.hpp) against its frequency: where a controller's count exceeds two,
// neither the describing function nor the HOSIDFs describe the loop (DESIGN §3.11).
#include <algorithm>
#include <vector>

#include "figures/figure_helpers.hpp"
#include "figures/plot_annotations.hpp"
#include "figures/plot_axes.hpp"
#include "figures/plot_curves.hpp"
#include "figures/plot_style.hpp"
#include "resetlab/study/controller_responses.hpp"

namespace resetlab::ui {

int drawResetCountPanel(QCPAxisRect* rect, const FigureData& data, bool legend, bool frequencyTitle) {
  const StudyResult& study = *data.study;
  setupFrequencyAxis(rect->axis(QCPAxis::atBottom), responseStartHz(), responseStopHz(study.design), frequencyTitle);
  setupLinearAxis(rect->axis(QCPAxis::atLeft), QStringLiteral("Resets per period"));
  int drawn = 0;
  int most = 2;
  for (const ShownController& s : shownControllers(data)) {
    if (!s.result->ok() || !hasElement(s.result->controller)) continue;
    const auto it = data.identified.find(s.result->spec.name);
    if (it == data.identified.end() || it->second.hz.empty()) continue;
    const IdentifiedPoints& id = it->second;
    std::vector<double> hz, count;
    for (std::size_t i = 0; i < id.hz.size() && i < id.resetsPerPeriod.size(); ++i) {
      if (id.resetsPerPeriod[i] < 0) continue;  // no measured period
      hz.push_back(id.hz[i]);
      count.push_back(id.resetsPerPeriod[i]);
      most = std::max(most, id.resetsPerPeriod[i]);
    }
    if (hz.empty()) continue;
    addCurve(rect, hz, count, curvePen(s.color, 1.2), s.label, legend);
    addPoints(rect, hz, count, s.color, QCPScatterStyle::ssCircle, s.label, false, 5.0);
    ++drawn;
  }
  QCPAxis* y = rect->axis(QCPAxis::atLeft);
  y->setRange(0.0, most + 1.0);
  addHorizontalLine(rect, 2.0, referenceLineColor(), Qt::DashLine);
  addNote(rect, 0.99, 0.02, QStringLiteral("dashed: two per period, the describing function's assumption"),
          Qt::AlignRight | Qt::AlignTop, referenceLineColor().darker(160));
  if (drawn == 0) addNote(rect, 0.5, 0.5, QStringLiteral("no identified reset controller"), Qt::AlignCenter);
  return drawn;
}

}  // namespace resetlab::ui
