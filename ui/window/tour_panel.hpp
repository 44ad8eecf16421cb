// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file tour_panel.hpp
/// The window's guided tour (Help → Tour of reset control): a dock that walks through the steps
/// of a tour file (resetlab/tour.hpp). Each step sets its design as one undoable edit, shows its
/// controllers, highlights the regions of the session's figures it talks about (the other figures
/// it names are drawn in the panel), explains with its one equation and asks its question. Check
/// reads the answer from the live design through the study pipeline, as a job of the session's
/// runner (the TourQuestion lane: a newer question study supersedes the one in progress); "Show
/// me" makes the question's edit. Ending the tour undoes every step and restores the user's
/// design, shown controllers and identification setting.
#include <QWidget>
#include <memory>
#include <optional>
#include <vector>

#include "figures/qcustomplot_include.hpp"
#include "resetlab/tour/tour.hpp"
#include "window/job_runner.hpp"

class QButtonGroup;
class QLabel;
class QPushButton;
class QTextBrowser;
class QVBoxLayout;

namespace resetlab::ui {

class Session;

class TourPanel : public QWidget {
  Q_OBJECT

public:
  explicit TourPanel(Session* session, QWidget* parent = nullptr);
  ~TourPanel() override;

  /// Starts `tour` at its first step, remembering the user's state.
  void start(Tour tour);
  /// Undoes the tour's edits and restores the user's state (nothing if no tour runs).
  void end();
  bool isRunning() const { return running_; }

  /// Goes to step `index` (0-based), as one undoable edit.
  void showStep(std::size_t index);
  void next();
  void back();
  std::size_t stepIndex() const { return index_; }
  std::size_t stepCount() const { return tour_.steps.size(); }
  const Tour& tour() const { return tour_; }

  /// Makes the question's edit (its `try`), as one undoable edit.
  void showMe();
  /// Selects a choice (as a click on it does) and checks it against the live design.
  void choose(std::size_t choice);
  void check();
  /// The last verdict (none before the first check of the step, or while checking).
  const std::optional<TourAnswer>& answer() const { return answer_; }
  bool isChecking() const { return question_.isRunning(); }
  /// The figures the panel draws (those of the step that are not in the window's plot grid).
  const std::vector<QCustomPlot*>& plots() const { return plots_; }

Q_SIGNALS:
  /// A check finished (answer() holds its verdict).
  void checked();
  void stepShown(std::size_t index);
  void ended();

protected:
  /// Ends the tour when the dock it is in is closed (installed on that dock).
  bool eventFilter(QObject* watched, QEvent* event) override;

private:
  void redrawFigures();
  /// Runs the question's study of `design` off the UI thread (superseding the one in progress).
  void runQuestionStudy(const Design& design, bool isStart);
  void onQuestionStudy(const std::shared_ptr<const StudyResult>& study, const QString& error, bool isStart);

  Session* session_;
  Tour tour_;
  std::size_t index_ = 0;
  bool running_ = false;

  // What the tour restores at its end.
  int undoIndex_ = 0;
  std::vector<std::string> userShown_;
  bool userIdentification_ = true;

  // The step's studies: when it began and at the last check.
  std::shared_ptr<const StudyResult> start_;
  std::optional<std::size_t> chosen_;
  std::optional<TourAnswer> answer_;
  bool checkWhenStarted_ = false;  // a check asked for before the start study arrived
  JobHandle question_;              // the question study in progress

  QLabel* progress_;
  QLabel* title_;
  QTextBrowser* text_;
  QVBoxLayout* plotLayout_;
  std::vector<QCustomPlot*> plots_;
  QLabel* prompt_;
  QVBoxLayout* choiceLayout_;
  QButtonGroup* choices_;
  QPushButton* showMe_;
  QPushButton* check_;
  QLabel* feedback_;
  QPushButton* back_;
  QPushButton* next_;
};

}  // namespace resetlab::ui
