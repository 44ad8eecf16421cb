// SPDX-License-Identifier: GPL-3.0-or-later
#include "window/stage_pane.hpp"

#include "window/session.hpp"

namespace resetlab::ui {

StagePane::StagePane(Session* session, QWidget* parent) : PlotView(FigureKind::Stage, parent), session_(session) {
  connect(session_, &Session::resultShown, this, [this] {
    shownFor_ = nullptr;
    const LiveResult& result = *session_->currentResult();
    if (result.error)
      showMessage(tr("This design cannot be computed:\n%1").arg(QString::fromStdString(*result.error)));
    else
      showIfVisible();
  });
  connect(session_, &Session::shownChanged, this, [this] {
    shownFor_ = nullptr;
    showIfVisible();
  });
}

void StagePane::showEvent(QShowEvent* event) {
  PlotView::showEvent(event);
  showIfVisible();
}

void StagePane::showIfVisible() {
  const LiveResult* result = session_->currentResult();
  if (!isVisible() || !result || result->error || shownFor_ == result->study.get()) return;
  shownFor_ = result->study.get();
  showData(session_->figureData());
}

}  // namespace resetlab::ui
