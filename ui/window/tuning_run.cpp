// SPDX-License-Identifier: GPL-3.0-or-later
#include "window/tuning_run.hpp"

#include <chrono>
#include <exception>
#include <utility>

namespace resetlab::ui {

TuningRun::TuningRun(Design design, TuningSettings settings, std::string overlayLabel, QObject* parent)
    : QObject(parent), design_(std::move(design)), settings_(std::move(settings)), overlayLabel_(std::move(overlayLabel)) {
  qRegisterMetaType<TuningProgress>();
  qRegisterMetaType<std::shared_ptr<const AutotuneResult>>();
}

TuningRun::~TuningRun() {
  cancel();
  if (thread_.joinable()) thread_.join();
}

void TuningRun::start() {
  if (thread_.joinable()) return;
  running_ = true;
  thread_ = std::thread([this] { run(); });
}

void TuningRun::cancel() { cancel_.store(true); }

void TuningRun::run() {
  std::shared_ptr<const AutotuneResult> result;
  QString error;
  try {
    AutotuneOptions options;
    options.cancel = &cancel_;
    options.progress = [this](const AutotuneProgress& p) { report(p); };
    auto r = std::make_shared<AutotuneResult>(autotune(design_, settings_, options));
    if (r->found) reportResult(*r);
    result = std::move(r);
  } catch (const std::exception& e) {
    error = QString::fromStdString(e.what());
  }
  running_ = false;
  Q_EMIT finished(result, error);
}

void TuningRun::reportResult(const AutotuneResult& r) {
  // The progress reports lag by up to kProgressIntervalMs: the result's own curves come last.
  StudyRequest request;
  request.timeDomain = true;
  request.only = {settings_.controller};
  request.cancel = &cancel_;
  TuningProgress out;
  out.evaluations = r.evaluations.size();
  out.budget = static_cast<std::size_t>(r.problem.settings.budget);
  out.best = r.bestEvaluation();
  out.overlay = makeCandidateOverlay(runStudy(r.tuned, request), settings_.controller, overlayLabel_);
  Q_EMIT progress(out);
}

void TuningRun::report(const AutotuneProgress& p) {
  const auto now = std::chrono::steady_clock::now();
  const bool last = p.evaluations >= p.budget;
  if (!last && now - lastReport_ < std::chrono::milliseconds(kProgressIntervalMs)) return;
  lastReport_ = now;
  TuningProgress out;
  out.evaluations = p.evaluations;
  out.budget = p.budget;
  if (p.best) out.best = *p.best;
  if (p.bestStudy && p.bestStudy != reportedStudy_ && !cancel_.load()) {
    reportedStudy_ = p.bestStudy;
    out.overlay = makeCandidateOverlay(p.bestStudy, settings_.controller, overlayLabel_);
  }
  Q_EMIT progress(out);
}

}  // namespace resetlab::ui
