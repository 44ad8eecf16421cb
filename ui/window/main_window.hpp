// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file main_window.hpp
/// The design window: the layout of the session's panels (session.hpp) — the parameter panel in
/// the left dock with the tour tabbed beside it, the figures with the metrics next to them, the
/// stage and the design landscape as centre tabs, the status line — and the menus. The panels
/// receive the session, not the window; what the window does itself is the menus and the file
/// handling (main_window_file.cpp: New, Open, Save, Save As, recent files, autosave recovery,
/// import of a measured FRF, export of the report, the close prompt).
#include <QMainWindow>
#include <QMessageBox>
#include <functional>

class QProgressBar;
class QTabWidget;

namespace resetlab::ui {

class Document;
class LandscapePane;
class MetricsPanel;
class ParameterPanel;
class PlotPane;
class RecentFiles;
class ReportExport;
class Session;
class StagePane;
class StatusText;
class TourPanel;

class MainWindow : public QMainWindow {
  Q_OBJECT

public:
  explicit MainWindow(QWidget* parent = nullptr);
  ~MainWindow() override;

  /// What the window works on: the document, the job runner, the result on screen.
  Session* session() const { return session_; }

  ParameterPanel* parameterPanel() const { return panel_; }
  PlotPane* plotPane() const { return plots_; }
  MetricsPanel* metricsPanel() const { return metrics_; }
  LandscapePane* landscapePane() const { return landscape_; }
  StagePane* stagePane() const { return stage_; }
  QTabWidget* tabs() const { return tabs_; }
  /// The guided tour's panel (Help → Tour of reset control), in a dock hidden until a tour starts.
  TourPanel* tourPanel() const { return tour_; }
  /// File → Export report, which runs off the UI thread.
  ReportExport* reportExport() const { return export_; }

  /// Starts the built-in tour (resources/tour/tour.json) or the tour file `path`; reports a tour
  /// file that cannot be read or is invalid and keeps the window as it is.
  bool startTour(const QString& path = {});
  /// The text of the status line.
  QString statusText() const;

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
  /// Starts writing the report of the current design (ui/report) to `path`, off the UI thread;
  /// returns false and reports why if it cannot be written there. The end is reportExport()'s
  /// `finished`; a failure then is reported too.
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

protected:
  void closeEvent(QCloseEvent* event) override;

private:
  Document* document() const;
  void buildMenus();
  void buildStatusBar();
  void updateTitle();
  bool maybeSave();
  void reportError(const QString& title, const QString& text);

  Session* session_;
  ParameterPanel* panel_;
  PlotPane* plots_;
  MetricsPanel* metrics_;
  LandscapePane* landscape_;
  StagePane* stage_;
  QTabWidget* tabs_;
  TourPanel* tour_;
  ReportExport* export_;
  StatusText* status_;
  QProgressBar* progress_;
  RecentFiles* recent_ = nullptr;
  ErrorReporter reportError_;
  SavePrompt savePrompt_;
};

}  // namespace resetlab::ui
