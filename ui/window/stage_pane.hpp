// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file stage_pane.hpp
/// The Stage tab: the stage the session's design is analysed on (the model, or a measured FRF's
/// points with the mass-spring-damper fitted to them and the band the fit weighs). It is drawn
/// when it is on screen, not on every edit.
#include "window/plot_view.hpp"

namespace resetlab::ui {

class Session;

class StagePane : public PlotView {
  Q_OBJECT

public:
  explicit StagePane(Session* session, QWidget* parent = nullptr);

protected:
  void showEvent(QShowEvent* event) override;

private:
  /// Draws the result on screen if the pane is visible and has not drawn it yet.
  void showIfVisible();

  Session* session_;
  const StudyResult* shownFor_ = nullptr;  // the study last drawn
};

}  // namespace resetlab::ui
