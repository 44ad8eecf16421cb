// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file landscape_pane.hpp
/// The "Design landscape" tab: the 3-D surface of a Reset PID's phase margin or RMS tracking
/// error over (γ, α) at its crossover, with the current design as a marker. The session computes
/// it while the pane is on screen (for the Reset PID chosen here) and streams it in after the fast
/// results; this pane only shows it.
#include <QStringList>
#include <QWidget>
#include <memory>
#include <string>

#include "landscape/landscape_data.hpp"
#include "resetlab/study/design_landscape.hpp"
#include "resetlab/study/study.hpp"

class QComboBox;
class QLabel;
class QProgressBar;

namespace resetlab::ui {

class LandscapeWidget;
class Session;

class LandscapePane : public QWidget {
  Q_OBJECT

public:
  enum class Merit { PhaseMargin, TrackingRms };

  explicit LandscapePane(Session* session, QWidget* parent = nullptr);

  /// Lists the design's Reset PIDs and selects the session's landscape controller.
  void setDesign(const Design& design);
  /// The Reset PID whose landscape is shown (empty if the design has none).
  std::string controller() const;

  /// The sweep for the current design started: shows progress, keeps nothing stale.
  void setComputing(int finished, int total);
  /// Shows a landscape; `current` (may be null) places the marker's height. `error` replaces it.
  void setLandscape(const std::shared_ptr<const DesignLandscape>& landscape, const ControllerResult* current,
                    const QString& error);

  /// The 3-D view, created when the tab is first shown (null before, or without OpenGL).
  LandscapeWidget* surface() const { return surface_; }

protected:
  void showEvent(QShowEvent* event) override;
  void hideEvent(QHideEvent* event) override;

private:
  void rebuild();
  void showGrid(const LandscapeGrid& grid);
  void ensureSurface();

  Session* session_;
  QComboBox* controllerCombo_;
  QComboBox* meritCombo_;
  QLabel* status_;
  QProgressBar* progress_;
  LandscapeWidget* surface_ = nullptr;
  QLabel* placeholder_;
  LandscapeGrid pendingGrid_;
  bool hasPendingGrid_ = false;
  std::shared_ptr<const DesignLandscape> landscape_;
  double markerPm_ = 0.0;
  double markerRms_ = 0.0;
  bool updating_ = false;
  QStringList listed_;
};

}  // namespace resetlab::ui
