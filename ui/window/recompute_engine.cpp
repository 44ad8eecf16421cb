// SPDX-License-Identifier: GPL-3.0-or-later
#include "window/recompute_engine.hpp"

#include <QThread>
#include <chrono>
#include <exception>
#include <utility>

#include "resetlab/time_domain.hpp"

namespace resetlab::ui {

struct RecomputeEngine::Request {
  quint64 id = 0;          // every request, full or landscape only
  quint64 generation = 0;  // the design snapshot it answers
  quint64 editSerial = 0;
  Design design;
  bool fast = true;
  bool identification = true;
  bool landscape = true;
  std::string landscapeController;
  std::shared_ptr<const LiveResult> base;  // landscape only: the result it belongs to
  std::shared_ptr<std::atomic<bool>> cancel;
  std::shared_ptr<std::atomic<bool>> landscapeCancel;
};

RecomputeEngine::RecomputeEngine(QObject* parent)
    : QObject(parent),
      thread_(new QThread(this)),
      worker_(new QObject),
      cancel_(std::make_shared<std::atomic<bool>>(false)),
      landscapeCancel_(std::make_shared<std::atomic<bool>>(false)) {
  timer_.setSingleShot(true);
  timer_.setInterval(0);
  connect(&timer_, &QTimer::timeout, this, &RecomputeEngine::start);
  thread_->setObjectName(QStringLiteral("resetlab-recompute"));
  worker_->moveToThread(thread_);
  thread_->start();
}

RecomputeEngine::~RecomputeEngine() {
  cancel_->store(true);
  landscapeCancel_->store(true);
  wake();
  thread_->quit();
  thread_->wait();
  delete worker_;
}

void RecomputeEngine::setStreaming(bool identification, bool landscape) {
  identification_ = identification;
  landscape_ = landscape;
}

template <typename F>
void RecomputeEngine::post(F&& f) {
  QMetaObject::invokeMethod(this, std::forward<F>(f), Qt::QueuedConnection);
}

std::shared_ptr<RecomputeEngine::Request> RecomputeEngine::makeRequest() {
  landscapeCancel_->store(true);
  landscapeCancel_ = std::make_shared<std::atomic<bool>>(false);
  auto request = std::make_shared<Request>();
  request->generation = generation_;
  request->landscapeController = landscapeController_;
  request->cancel = cancel_;
  request->landscapeCancel = landscapeCancel_;
  return request;
}

void RecomputeEngine::wake() {
  { std::lock_guard<std::mutex> lock(wakeMutex_); }  // a waiting worker has checked or is waiting
  wake_.notify_all();
}

void RecomputeEngine::markPainted(quint64 generation) {
  painted_.store(generation);
  wake();
}

quint64 RecomputeEngine::schedule(const Design& design, quint64 editSerial) {
  cancel_->store(true);
  wake();
  cancel_ = std::make_shared<std::atomic<bool>>(false);
  ++generation_;
  std::shared_ptr<Request> request = makeRequest();
  request->editSerial = editSerial;
  request->design = design;
  request->identification = identification_;
  request->landscape = landscape_;
  pending_ = std::move(request);
  // Coalesce from the first edit of a burst: a continuous drag still gets a result per interval.
  if (!timer_.isActive()) timer_.start();
  return generation_;
}

void RecomputeEngine::scheduleLandscape(const std::shared_ptr<const LiveResult>& base) {
  if (!base || base->generation != generation_) return;
  std::shared_ptr<Request> request = makeRequest();
  request->fast = false;
  request->identification = false;
  request->landscape = true;
  request->base = base;
  request->id = ++requestId_;
  landscapeBusy_ = true;
  QMetaObject::invokeMethod(worker_, [this, request] { runOnWorker(request); }, Qt::QueuedConnection);
}

void RecomputeEngine::flush() {
  if (!pending_) return;
  timer_.stop();
  start();
}

void RecomputeEngine::start() {
  if (!pending_) return;
  std::shared_ptr<Request> request = std::move(pending_);
  pending_.reset();
  request->id = ++requestId_;
  landscapeBusy_ = request->landscape && !request->landscapeController.empty();
  QMetaObject::invokeMethod(worker_, [this, request] { runOnWorker(request); }, Qt::QueuedConnection);
}

// Runs on the worker thread: touches only the request and posts results back.
void RecomputeEngine::runOnWorker(const std::shared_ptr<Request>& request) {
  const auto stale = [&request] { return request->cancel->load(); };
  if (stale()) return;
  std::shared_ptr<const LiveResult> base = request->base;
  if (request->fast) {
    std::shared_ptr<LiveResult> result = computeFast(request->design, request->cancel.get(), lastComputed_.get());
    if (!result) return;
    lastComputed_ = result;  // worker thread only
    result->generation = request->generation;
    result->editSerial = request->editSerial;
    post([this, result] {
      if (result->generation == generation_) Q_EMIT fastReady(result);
    });
    base = result;
    if (!result->error && (request->identification || request->landscape)) {
      // The UI thread builds and paints the fast result first; the sweeps would take both cores
      // from it. Then a short quiet time: during a drag the next edit comes and cancels them.
      // Waits that a newer edit ends at once (wake()), so the worker is free for it.
      std::unique_lock<std::mutex> lock(wakeMutex_);
      wake_.wait_for(lock, std::chrono::milliseconds(kPaintWaitMs),
                     [&] { return stale() || painted_.load() >= request->generation; });
      wake_.wait_for(lock, std::chrono::milliseconds(kStreamQuietMs), stale);
      lock.unlock();
      if (stale()) return;
    }
    if (!result->error && request->identification && !runIdentification(request, *result)) return;
  }
  if (request->landscape && !request->landscapeController.empty() && base && !base->error &&
      !request->landscapeCancel->load())
    runLandscape(request, base);
  if (stale()) return;
  const quint64 id = request->id;
  const quint64 g = request->generation;
  post([this, id, g] {
    if (id != requestId_) return;
    finishedGeneration_ = g;
    landscapeBusy_ = false;
    Q_EMIT finished(g);
  });
}

// The sweep of every controller, streamed point by point; false if it was cancelled.
bool RecomputeEngine::runIdentification(const std::shared_ptr<Request>& request, const LiveResult& result) {
  const int points = result.study.design.scenario.identification.points;
  std::size_t total = 0;
  for (const ControllerResult& c : result.study.controllers)
    if (c.ok()) total += static_cast<std::size_t>(points);
  std::size_t done = 0;
  const quint64 g = request->generation;
  for (const ControllerResult& c : result.study.controllers) {
    if (!c.ok()) continue;
    if (request->cancel->load()) return false;
    IdentificationOptions options;
    options.cancel = request->cancel.get();
    const QString name = QString::fromStdString(c.spec.name);
    const std::size_t offset = done;
    options.progress = [this, g, name, offset, total](const IdentificationPoint& p) {
      post([this, g, name, offset, total, p] {
        if (g != generation_) return;
        Q_EMIT identificationPoint(g, name, p);
        Q_EMIT identificationProgress(g, static_cast<int>(offset + p.finished), static_cast<int>(total));
      });
    };
    try {
      if (identify(result.study, c, options).cancelled) return false;
    } catch (const std::exception& e) {
      const QString message = QString::fromStdString(e.what());
      post([this, g, message] {
        if (g == generation_) Q_EMIT identificationFailed(g, message);
      });
    }
    done += static_cast<std::size_t>(points);
  }
  return true;
}

void RecomputeEngine::runLandscape(const std::shared_ptr<Request>& request,
                                   const std::shared_ptr<const LiveResult>& base) {
  const ControllerSpec* spec = base->study.design.find(request->landscapeController);
  if (!spec || spec->kind != ControllerKind::ResetPid) return;
  const quint64 g = request->generation;
  const quint64 id = request->id;
  LandscapeOptions options;
  options.cancel = request->landscapeCancel.get();
  options.progress = [this, g, id](std::size_t done, std::size_t total) {
    post([this, g, id, done, total] {
      if (id == requestId_) Q_EMIT landscapeProgress(g, static_cast<int>(done), static_cast<int>(total));
    });
  };
  std::shared_ptr<const DesignLandscape> landscape;
  QString error;
  try {
    landscape = cachedDesignLandscape(base->study, request->landscapeController, LandscapeGridSpec{}, options);
    if (landscape->cancelled) return;
  } catch (const std::exception& e) {
    error = QString::fromStdString(e.what());
  }
  post([this, g, id, landscape, error] {
    if (id == requestId_) Q_EMIT landscapeReady(g, landscape, error);
  });
}

}  // namespace resetlab::ui
