// SPDX-License-Identifier: GPL-3.0-or-later
#include "window/session.hpp"

#include <algorithm>
#include <cmath>

#include "resetlab/study/design_landscape.hpp"
#include "window/autosave.hpp"
#include "window/document.hpp"
#include "window/job_runner.hpp"
#include "window/recompute_engine.hpp"

namespace resetlab::ui {

namespace {

// FigureData::shown treats an empty list as "all": this name matches no controller.
const std::string kNoController = "(none)";

std::vector<std::string> namesOf(const Design& design) {
  std::vector<std::string> names;
  for (const ControllerSpec& c : design.controllers) names.push_back(c.name);
  return names;
}

bool hasLandscapeNamed(const Design& design, const std::string& name) {
  const ControllerSpec* c = design.find(name);
  return c && hasLandscape(*c);
}

}  // namespace

Session::Session(QObject* parent)
    : QObject(parent),
      jobs_(std::make_unique<JobRunner>()),
      document_(std::make_unique<Document>()),
      engine_(std::make_unique<RecomputeEngine>(jobs_.get())),
      autosave_(std::make_unique<Autosave>(document_.get())) {
  connect(document_.get(), &Document::changed, this, &Session::onDocumentChanged);
  connect(engine_.get(), &RecomputeEngine::fastReady, this, &Session::onFastResult);
  connect(engine_.get(), &RecomputeEngine::identificationPoint, this, &Session::onIdentificationPoint);
  connect(engine_.get(), &RecomputeEngine::identificationProgress, this,
          [this](quint64, int done, int total) { Q_EMIT identificationProgress(done, total); });
  connect(engine_.get(), &RecomputeEngine::identificationFailed, this,
          [this](quint64, const QString& message) { Q_EMIT statusMessage(tr("Identification: %1").arg(message)); });
  connect(engine_.get(), &RecomputeEngine::studyComplete, this,
          [this](quint64 generation, const std::shared_ptr<const StudyResult>& study) {
            if (current_ && current_->generation == generation) complete_ = study;
          });
  connect(engine_.get(), &RecomputeEngine::finished, this,
          [this](quint64 generation) { Q_EMIT streamingFinished(generation); });
  connect(engine_.get(), &RecomputeEngine::landscapeProgress, this,
          [this](quint64, int done, int total) { Q_EMIT landscapeComputing(done, total); });
  connect(engine_.get(), &RecomputeEngine::landscapeReady, this,
          [this](quint64 generation, const std::shared_ptr<const DesignLandscape>& l, const QString& error) {
            if (current_ && current_->generation == generation) Q_EMIT landscapeShown(l, error);
          });
  onDocumentChanged();
}

Session::~Session() = default;

std::shared_ptr<const StudyResult> Session::shownStudy() const {
  if (!current_) return nullptr;
  return complete_ ? complete_ : current_->study;
}

bool Session::isUpToDate() const { return current_ && current_->generation == engine_->latestGeneration(); }

void Session::onDocumentChanged() {
  const Design& design = document_->design();
  if (std::vector<std::string> names = namesOf(design); names != names_) {
    names_ = std::move(names);
    shown_ = names_;  // a design with other controllers shows them all
    updateShownInFigures();
  }
  if (!hasLandscapeNamed(design, landscapeController_)) {
    landscapeController_.clear();
    for (const ControllerSpec& c : design.controllers)
      if (hasLandscape(c)) {
        landscapeController_ = c.name;
        break;
      }
  }
  Q_EMIT designChanged();
  engine_->setLandscapeController(landscapeController_);
  engine_->setStreaming(identification_, landscapeVisible_);
  engine_->schedule(design, document_->editSerial());
  Q_EMIT statusMessage(tr("Computing…"));
}

void Session::onFastResult(const std::shared_ptr<const LiveResult>& result) {
  current_ = result;
  complete_.reset();
  divergedPoints_ = 0;
  std::shared_ptr<const CandidateOverlay> candidate = std::move(figures_.candidate);
  std::vector<TourHighlight> highlights = std::move(figures_.highlights);
  figures_ = FigureData{};
  figures_.candidate = std::move(candidate);
  figures_.highlights = std::move(highlights);
  figures_.study = result->study.get();
  figures_.curves = result->curves;
  figures_.compact = true;
  updateShownInFigures();
  // The full recompute asked for the landscape when it was on screen at the edit.
  landscapeRequestedFor_ = landscapeVisible_ ? result->generation : 0;
  Q_EMIT resultShown(result->generation);
  if (result->error) Q_EMIT landscapeShown(nullptr, tr("This design cannot be computed."));
  Q_EMIT statusMessage(tr("Tuned, analysed and simulated in %1 ms").arg(result->computeMs, 0, 'f', 1));
}

void Session::onIdentificationPoint(quint64 generation, const QString& controller, const IdentificationPoint& p) {
  if (!current_ || current_->generation != generation) return;
  if (p.diverged || !std::isfinite(p.sensitivity.real()) || !std::isfinite(p.complementary.real())) {
    ++divergedPoints_;
    Q_EMIT statusMessage(tr("%n identification point(s) diverged and are not shown", nullptr, divergedPoints_));
    return;
  }
  figures_.identified[controller.toStdString()].insert(p);
  Q_EMIT identifiedPointAdded(controller);
}

void Session::updateShownInFigures() {
  figures_.shown = shown_;
  if (figures_.shown.empty()) figures_.shown.push_back(kNoController);
}

void Session::setShownControllers(const std::vector<std::string>& names) {
  shown_.clear();
  for (const std::string& n : names_)  // in the design's order
    if (std::find(names.begin(), names.end(), n) != names.end()) shown_.push_back(n);
  updateShownInFigures();
  Q_EMIT shownChanged();
}

void Session::setIdentificationEnabled(bool enabled) {
  identification_ = enabled;
  engine_->setStreaming(identification_, landscapeVisible_);
  onDocumentChanged();  // the design on screen, with or without its sweep
}

void Session::showCandidate(std::shared_ptr<const CandidateOverlay> candidate) {
  figures_.candidate = std::move(candidate);
  Q_EMIT overlaysChanged();
}

void Session::setTourHighlights(std::vector<TourHighlight> highlights, std::vector<std::string> figures) {
  figures_.highlights = std::move(highlights);
  highlightedFigures_ = std::move(figures);
  Q_EMIT overlaysChanged();
}

void Session::setLandscapeController(const std::string& name) {
  if (name == landscapeController_ || !hasLandscapeNamed(document_->design(), name)) return;
  landscapeController_ = name;
  landscapeRequestedFor_ = 0;
  requestLandscape();
}

void Session::setLandscapeVisible(bool visible) {
  landscapeVisible_ = visible;
  requestLandscape();
}

void Session::requestLandscape() {
  engine_->setStreaming(identification_, landscapeVisible_);
  engine_->setLandscapeController(landscapeController_);
  if (!landscapeVisible_ || !current_ || current_->error || landscapeRequestedFor_ == current_->generation) return;
  landscapeRequestedFor_ = current_->generation;
  Q_EMIT landscapeComputing(0, 1);
  engine_->scheduleLandscape(current_);
}

}  // namespace resetlab::ui
