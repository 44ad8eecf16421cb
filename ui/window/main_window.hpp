// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file main_window.hpp
/// The design window: parameter panel (left dock), figures with the metrics table next to them,
/// the stage and the design landscape (centre tabs). Edits go through the Document's undo stack; every change schedules a recompute
/// on the RecomputeEngine, whose results replace what is shown only if they answer the latest
/// request. File handling (New, Open, Save, Save As, recent files, autosave, close prompt) is in
/// main_window_file.cpp.
#include <QMainWindow>
#include <QMessageBox>
#include <functional>
#include <map>
#include <memory>
#include <vector>

#include "resetlab/simulation/identification.hpp"
#include "figures/figure_data.hpp"
#include "window/live_result.hpp"

class QLabel;
class QProgressBar;
class QTabWidget;
class QTableView;

namespace resetlab::ui {

class Autosave;
class Document;
class LandscapePane;
class MetricsModel;
class ParameterPanel;
class PlotPane;
class PlotView;
class StatusText;
class RecentFiles;
class TourPanel;
class RecomputeEngine;

class MainWindow : public QMainWindow {
  Q_OBJECT

public:
  explicit MainWindow(QWidget* parent = nullptr);
  ~MainWindow() override;

  Document* document() const { return document_; }
  ParameterPanel* parameterPanel() const { return panel_; }
  PlotPane* plotPane() const { return plots_; }
  LandscapePane* landscapePane() const { return landscape_; }
  /// The Stage tab's figure (model, or measured points with the fitted model).
  PlotView* stageView() const { return stageView_; }
  QTabWidget* tabs() const { return tabs_; }
  MetricsModel* metricsModel() const { return metrics_; }
  RecomputeEngine* engine() const { return engine_; }
  Autosave* autosave() const { return autosave_; }

  /// The result on screen (null before the first one arrives).
  const LiveResult* currentResult() const { return current_.get(); }
  /// What the plots draw: the result on screen, the identified points streamed since, and the
  /// controllers shown.
  const FigureData& figureData() const { return figures_; }
  /// Draws `candidate` dashed over the plots (the tuner's best so far); null removes it.
  void showCandidate(std::shared_ptr<const CandidateOverlay> candidate);
  /// Draws a tour step's highlights over the plots and frames the plots among `figures` (file
  /// stems); empty lists remove them.
  void setTourHighlights(std::vector<TourHighlight> highlights, const std::vector<std::string>& figures = {});
  /// The guided tour's panel (Help → Tour of reset control), in a dock hidden until a tour starts.
  TourPanel* tourPanel() const { return tour_; }
  /// Starts the built-in tour (resources/tour/tour.json) or the tour file `path`; reports a tour
  /// file that cannot be read or is invalid and keeps the window as it is.
  bool startTour(const QString& path = {});
  /// True when the result on screen answers the latest edit.
  bool isUpToDate() const;
  /// The text of the status line and of the message under the metrics table.
  QString statusText() const;
  QString problemsText() const;

  /// Whether every recompute is followed by the identification sweep of S and T (on by default).
  void setIdentificationEnabled(bool enabled);
  bool identificationEnabled() const { return identificationEnabled_; }

  /// How errors reach the user (a message box by default); replaceable for tests.
  using ErrorReporter = std::function<void(const QString& title, const QString& text)>;
  void setErrorReporter(ErrorReporter reporter);
  /// Asked on close with unsaved changes; returns Save, Discard or Cancel.
  using SavePrompt = std::function<QMessageBox::StandardButton()>;
  void setSavePrompt(SavePrompt prompt) { savePrompt_ = std::move(prompt); }

  /// Opens a design file; on failure reports the loader's message and keeps the current design.
  bool openFile(const QString& path);
  /// Opens a built-in example (File → Open Example): `name` is a file of the examples' index
  /// (example_menu.hpp). The window holds it untitled and unmodified, as New does
  /// with the paper's design.
  bool openExample(const QString& name);
  /// Saves to `path`; reports a failure.
  bool saveFile(const QString& path);
  /// Writes the report of the current design (ui/report) to `path`; reports a failure.
  bool exportReportTo(const QString& path);
  /// Reads a measured FRF (CSV) and makes it the design's stage, as one undo step; on failure
  /// reports the reader's message (file, line, what was expected) and keeps the design.
  bool importFrfFile(const QString& path);
  /// Analyses the design on its measured FRF (true) or on its model (false, taking the fit), as
  /// one undo step; reports why not when the design has no data or no fit.
  bool useMeasuredStage(bool measured);
  /// Restores the window geometry and dock layout saved by the last clean exit.
  void restoreLayout();
  /// Restores an autosaved design (marked unsaved, belonging to `sourcePath`).
  bool restoreAutosave(const QString& autosavePath, const QString& sourcePath);

public Q_SLOTS:
  void newDesign();
  void open();
  bool save();
  bool saveAs();
  void exportReport();
  void importFrf();

Q_SIGNALS:
  /// A fast result was put on screen.
  void resultShown(quint64 generation);

protected:
  void closeEvent(QCloseEvent* event) override;

private:
  void buildMenus();
  QWidget* buildMetricsPanel();
  /// Widens the metrics columns first..last to their contents (never narrows them: new values do
  /// not move the figures beside the table) and fits the table's height to its rows.
  void fitMetricsColumns(int first, int last);
  void onDocumentChanged();
  void onFastResult(const std::shared_ptr<const LiveResult>& result);
  void onIdentificationPoint(quint64 generation, const QString& controller, const IdentificationPoint& point);
  void onShownChanged();
  /// The notes under the metrics: why the design or a shown controller cannot be computed, and
  /// the shown reset controllers whose base linear loop is unstable.
  void showProblems(const std::vector<std::string>& shown);
  void requestLandscapeIfVisible();
  /// Redraws the Stage tab if it is visible (it is drawn when shown, not on every edit).
  void showStageIfVisible();
  void updateTitle();
  bool maybeSave();
  void reportError(const QString& title, const QString& text);

  Document* document_;
  RecomputeEngine* engine_;
  ParameterPanel* panel_;
  PlotPane* plots_;
  LandscapePane* landscape_;
  PlotView* stageView_;
  QTabWidget* tabs_;
  const StudyResult* stageShownFor_ = nullptr;  // the study the Stage tab last drew
  MetricsModel* metrics_;
  QTableView* metricsView_ = nullptr;
  QLabel* problems_ = nullptr;
  std::vector<int> columnWidths_;
  StatusText* status_;
  QProgressBar* progress_;
  Autosave* autosave_;
  RecentFiles* recent_ = nullptr;
  TourPanel* tour_ = nullptr;
  std::shared_ptr<const LiveResult> current_;
  FigureData figures_;  // current_'s study and curves, with the points streamed since
  quint64 shownSerial_ = ~quint64{0};
  quint64 landscapeRequestedFor_ = 0;
  int divergedPoints_ = 0;
  std::map<std::string, int> mostResetsShown_;  // by reset controller: the count its metrics row shows
  bool identificationEnabled_ = true;
  ErrorReporter reportError_;
  SavePrompt savePrompt_;
};

}  // namespace resetlab::ui
