// SPDX-License-Identifier: GPL-3.0-or-later
#include "window/tuning_run.hpp"

#include <chrono>
#include <exception>
#include <utility>

namespace resetlab::ui {

namespace {

// One run, on the Tuning lane's thread. The progress callback is called by the tuner's threads
// one call at a time, so what it keeps needs no lock.
class TuningJob {
public:
  TuningJob(Design design, TuningSettings settings, std::string overlayLabel,
            std::function<void(const TuningProgress&)> progress, JobContext& context)
      : design_(std::move(design)),
        settings_(std::move(settings)),
        overlayLabel_(std::move(overlayLabel)),
        progress_(std::move(progress)),
        context_(context) {}

  std::shared_ptr<const TuningOutcome> run() {
    auto out = std::make_shared<TuningOutcome>();
    try {
      AutotuneOptions options;
      options.cancel = context_.cancelFlag();
      options.progress = [this](const AutotuneProgress& p) { report(p); };
      auto r = std::make_shared<AutotuneResult>(autotune(design_, settings_, options));
      if (r->found) reportResult(*r);
      out->result = std::move(r);
    } catch (const std::exception& e) {
      out->error = QString::fromStdString(e.what());
    }
    return out;
  }

private:
  void post(TuningProgress p) {
    context_.post([progress = progress_, p = std::move(p)] { progress(p); });
  }

  void report(const AutotuneProgress& p) {
    const auto now = std::chrono::steady_clock::now();
    const bool last = p.evaluations >= p.budget;
    if (!last && now - lastReport_ < std::chrono::milliseconds(kTuningProgressIntervalMs)) return;
    lastReport_ = now;
    TuningProgress out;
    out.evaluations = p.evaluations;
    out.budget = p.budget;
    if (p.best) out.best = *p.best;
    if (p.bestStudy && p.bestStudy != reportedStudy_ && !context_.isCancelled()) {
      reportedStudy_ = p.bestStudy;
      out.overlay = makeCandidateOverlay(p.bestStudy, settings_.controller, overlayLabel_);
    }
    post(std::move(out));
  }

  void reportResult(const AutotuneResult& r) {
    // The progress reports lag by up to kTuningProgressIntervalMs: the result's own curves come
    // last.
    StudyRequest request;
    request.timeDomain = true;
    request.only = {settings_.controller};
    request.cancel = context_.cancelFlag();
    TuningProgress out;
    out.evaluations = r.evaluations.size();
    out.budget = static_cast<std::size_t>(r.problem.settings.budget);
    out.best = r.bestEvaluation();
    out.overlay = makeCandidateOverlay(runStudy(r.tuned, request), settings_.controller, overlayLabel_);
    post(std::move(out));
  }

  Design design_;
  TuningSettings settings_;
  std::string overlayLabel_;
  std::function<void(const TuningProgress&)> progress_;
  JobContext& context_;
  std::chrono::steady_clock::time_point lastReport_{};
  std::shared_ptr<const StudyResult> reportedStudy_;
};

}  // namespace

JobHandle startTuningRun(JobRunner& runner, QObject* context, Design design, TuningSettings settings,
                         std::string overlayLabel, std::function<void(const TuningProgress&)> progress,
                         std::function<void(const TuningOutcome&)> finished) {
  return runner.start(
      JobLane::Tuning, context,
      [design = std::move(design), settings = std::move(settings), overlayLabel = std::move(overlayLabel),
       progress = std::move(progress)](JobContext& job) {
        return TuningJob(design, settings, overlayLabel, progress, job).run();
      },
      [finished = std::move(finished)](const std::shared_ptr<const TuningOutcome>& outcome) {
        finished(outcome ? *outcome : TuningOutcome{nullptr, QStringLiteral("the tuner stopped unexpectedly")});
      });
}

}  // namespace resetlab::ui
