// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file session.hpp
/// What the window works on, without a widget: the document (the design, its file and its undo
/// history, autosaved), the window's one job runner, the live recompute on it, the result on
/// screen with what has streamed in since, and what the figures show of it (the shown
/// controllers, the tuner's candidate, a tour step's highlights, the landscape's controller).
/// The panels receive the session: they edit the document, read what is shown and follow the
/// session's signals. None of them knows the window, which lays them out and holds the menus.
///
/// Every change of the document schedules a recompute; its fast result replaces what is shown
/// (resultShown) only if it answers the latest request, and the identification sweep and the
/// landscape stream in after it.
#include <QObject>
#include <QString>
#include <memory>
#include <string>
#include <vector>

#include "figures/figure_data.hpp"
#include "resetlab/simulation/identification.hpp"
#include "resetlab/study/design_landscape.hpp"
#include "window/live_result.hpp"

namespace resetlab::ui {

class Autosave;
class Document;
class JobRunner;
class RecomputeEngine;

class Session : public QObject {
  Q_OBJECT

public:
  /// Starts on the paper's design; its first recompute is scheduled at once.
  explicit Session(QObject* parent = nullptr);
  ~Session() override;

  Document* document() const { return document_.get(); }
  JobRunner* jobs() const { return jobs_.get(); }
  RecomputeEngine* engine() const { return engine_.get(); }
  Autosave* autosave() const { return autosave_.get(); }

  /// The result on screen (null before the first one arrives).
  const LiveResult* currentResult() const { return current_.get(); }
  const std::shared_ptr<const LiveResult>& sharedResult() const { return current_; }
  /// The study of the result on screen with every part its recompute made, the identification
  /// included, once that recompute finished; before, the fast result's study. Null before the
  /// first result.
  std::shared_ptr<const StudyResult> shownStudy() const;
  /// True when the result on screen answers the latest edit.
  bool isUpToDate() const;
  /// What the plots draw: the result on screen, the identified points streamed since, the shown
  /// controllers and the overlays (candidate, highlights).
  const FigureData& figureData() const { return figures_; }

  /// The controllers whose curves, metrics and notes are shown (all of a design whose
  /// controllers changed).
  const std::vector<std::string>& shownControllers() const { return shown_; }
  /// Shows exactly the named controllers; one shownChanged.
  void setShownControllers(const std::vector<std::string>& names);

  /// Whether every recompute is followed by the identification sweep of S and T (on by default).
  void setIdentificationEnabled(bool enabled);
  bool identificationEnabled() const { return identification_; }

  /// Draws `candidate` dashed over the plots (the tuner's best so far); null removes it.
  void showCandidate(std::shared_ptr<const CandidateOverlay> candidate);
  /// A tour step's highlights over the plots, and the plots it frames (file stems); empty lists
  /// remove them.
  void setTourHighlights(std::vector<TourHighlight> highlights, std::vector<std::string> figures = {});
  const std::vector<std::string>& highlightedFigures() const { return highlightedFigures_; }

  /// The Reset PID whose design landscape is computed (empty if the design has none): the first
  /// one until another is chosen.
  const std::string& landscapeController() const { return landscapeController_; }
  void setLandscapeController(const std::string& name);
  /// Whether the landscape is on screen: only then is it computed.
  void setLandscapeVisible(bool visible);

Q_SIGNALS:
  /// The document's design changed (any reason); a recompute is scheduled.
  void designChanged();
  /// A new fast result is on screen (currentResult, figureData).
  void resultShown(quint64 generation);
  void shownChanged();
  /// The candidate or the highlights changed.
  void overlaysChanged();
  /// An identified point of `controller` was added to figureData().identified.
  void identifiedPointAdded(const QString& controller);
  void identificationProgress(int finished, int total);
  /// Every streamed part of the result on screen has arrived (or failed).
  void streamingFinished(quint64 generation);
  void landscapeComputing(int finished, int total);
  /// The landscape of the result on screen (null with `error` when it cannot be drawn).
  void landscapeShown(const std::shared_ptr<const resetlab::DesignLandscape>& landscape, const QString& error);
  /// A line for the status bar.
  void statusMessage(const QString& text);

private:
  void onDocumentChanged();
  void onFastResult(const std::shared_ptr<const LiveResult>& result);
  void onIdentificationPoint(quint64 generation, const QString& controller, const IdentificationPoint& point);
  void requestLandscape();
  void updateShownInFigures();

  std::unique_ptr<JobRunner> jobs_;  // first made, last destroyed: the engine's jobs run on it
  std::unique_ptr<Document> document_;
  std::unique_ptr<RecomputeEngine> engine_;
  std::unique_ptr<Autosave> autosave_;
  std::shared_ptr<const LiveResult> current_;
  std::shared_ptr<const StudyResult> complete_;  // current_'s study with its streamed parts
  FigureData figures_;                           // current_'s study and curves, with the points streamed since
  std::vector<std::string> names_;               // the design's controllers, to notice when they change
  std::vector<std::string> shown_;
  std::vector<std::string> highlightedFigures_;
  std::string landscapeController_;
  bool landscapeVisible_ = false;
  quint64 landscapeRequestedFor_ = 0;
  int divergedPoints_ = 0;
  bool identification_ = true;
};

}  // namespace resetlab::ui
