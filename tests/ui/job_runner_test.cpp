// SPDX-License-Identifier: GPL-3.0-or-later
// The window's job runner: a job runs off the UI thread and its result arrives on the UI thread as
// the very object the job made, immutable; cancel stops a job and its result still arrives; a job
// superseded by a newer one of its lane posts nothing more; progress reaches the UI thread, the
// latest report winning; a lane runs its jobs in order while another lane runs beside it; a
// destroyed context gets nothing; the runner stops its jobs when it is destroyed.
#include <QElapsedTimer>
#include <QPointer>
#include <QThread>
#include <QtTest>
#include <atomic>
#include <chrono>
#include <memory>
#include <thread>
#include <type_traits>
#include <vector>

#include "window/job_runner.hpp"

using namespace resetlab;
using namespace resetlab::ui;

namespace {

constexpr int kTimeoutMs = 10000;

struct Value {
  int number = 0;
  const QThread* madeOn = nullptr;
};

// Processes events until `done` holds or the timeout passes.
template <typename F>
bool waitFor(F done, int timeoutMs = kTimeoutMs) {
  QElapsedTimer t;
  t.start();
  while (!done() && t.elapsed() < timeoutMs) QCoreApplication::processEvents(QEventLoop::AllEvents, 5);
  return done();
}

void sleepMs(int ms) { std::this_thread::sleep_for(std::chrono::milliseconds(ms)); }

}  // namespace

static_assert(detail::IsConstSharedPtr<std::shared_ptr<const Value>>::value);
static_assert(!detail::IsConstSharedPtr<std::shared_ptr<Value>>::value, "a job cannot hand over a mutable result");

class JobRunnerTest : public QObject {
  Q_OBJECT

private Q_SLOTS:
  void theResultArrivesOnTheUiThreadAsTheObjectTheJobMade();
  void cancelStopsAJobWhoseResultStillArrives();
  void aSupersededJobPostsNothingMore();
  void progressReachesTheUiThreadTheLatestWinning();
  void aLaneRunsItsJobsInOrderBesideTheOtherLanes();
  void waitUntilReturnsWhenWokenOrCancelled();
  void aDestroyedContextGetsNothing();
  void theRunnerStopsItsJobsWhenDestroyed();
};

void JobRunnerTest::theResultArrivesOnTheUiThreadAsTheObjectTheJobMade() {
  JobRunner runner;
  std::atomic<const void*> made{nullptr};
  std::shared_ptr<const Value> received;
  const QThread* deliveredOn = nullptr;
  const JobHandle job = runner.start(
      JobLane::Study, this,
      [&made](JobContext&) {
        auto v = std::make_shared<const Value>(Value{42, QThread::currentThread()});
        made = v.get();
        return v;
      },
      [&](const std::shared_ptr<const Value>& v) {
        static_assert(std::is_const_v<std::remove_reference_t<decltype(*v)>>);
        received = v;
        deliveredOn = QThread::currentThread();
      });
  QVERIFY(job.isRunning());
  QVERIFY(waitFor([&] { return received != nullptr; }));
  QVERIFY(!job.isRunning());
  QCOMPARE(received->number, 42);
  QVERIFY(received->madeOn != QCoreApplication::instance()->thread());  // computed off the UI thread
  QCOMPARE(deliveredOn, QCoreApplication::instance()->thread());
  QCOMPARE(static_cast<const void*>(received.get()), made.load());  // handed over, not copied
  QCOMPARE(received.use_count(), 1L);                               // and the job kept no hold on it
}

void JobRunnerTest::cancelStopsAJobWhoseResultStillArrives() {
  JobRunner runner;
  std::shared_ptr<const bool> stopped;
  std::atomic<bool> started{false};
  const JobHandle job = runner.start(
      JobLane::Tuning, this,
      [&started](JobContext& context) {
        started = true;
        const auto t0 = std::chrono::steady_clock::now();
        while (!context.isCancelled() && std::chrono::steady_clock::now() - t0 < std::chrono::seconds(20)) sleepMs(1);
        return std::make_shared<const bool>(isCancelled(context.cancelFlag()));
      },
      [&](const std::shared_ptr<const bool>& r) { stopped = r; });
  QVERIFY(waitFor([&] { return started.load(); }));
  QTest::qWait(50);
  QVERIFY(job.isRunning() && !job.isCancelled());
  QElapsedTimer t;
  t.start();
  job.cancel();
  QVERIFY(job.isCancelled());
  QVERIFY(waitFor([&] { return stopped != nullptr; }));
  QVERIFY2(t.elapsed() < 1000, qPrintable(QString::number(t.elapsed())));
  QVERIFY(*stopped);  // the job saw its token
  QVERIFY(!job.isRunning());
}

// Job A is superseded while it runs: its token is set, and neither what it posts afterwards nor
// its result arrives; job B's does, with a larger generation.
void JobRunnerTest::aSupersededJobPostsNothingMore() {
  JobRunner runner;
  std::atomic<bool> aStarted{false};
  std::atomic<bool> aSawCancel{false};
  std::atomic<bool> aEnded{false};
  int aPosts = 0;
  int aResults = 0;
  int bResults = 0;
  const JobHandle a = runner.start(
      JobLane::Study, this,
      [&](JobContext& job) {
        aStarted = true;
        job.waitUntil([] { return false; }, std::chrono::milliseconds(20000));  // until superseded
        aSawCancel = job.isCancelled();
        job.post([&aPosts] { ++aPosts; });  // after its supersession: dropped
        aEnded = true;
        return std::make_shared<const int>(1);
      },
      [&](const std::shared_ptr<const int>&) { ++aResults; });
  QVERIFY(waitFor([&] { return aStarted.load(); }));
  const JobHandle b = runner.start(
      JobLane::Study, this, [](JobContext&) { return std::make_shared<const int>(2); },
      [&](const std::shared_ptr<const int>& r) { bResults += *r; });
  QVERIFY(b.generation() > a.generation());
  QCOMPARE(runner.latestGeneration(JobLane::Study), b.generation());
  QVERIFY(!a.isRunning());  // discarded
  QVERIFY(waitFor([&] { return bResults == 2; }));
  QVERIFY(aEnded.load() && aSawCancel.load());
  QTest::qWait(50);  // anything A posted would have arrived before B's result
  QCOMPARE(aPosts, 0);
  QCOMPARE(aResults, 0);
}

void JobRunnerTest::progressReachesTheUiThreadTheLatestWinning() {
  JobRunner runner;
  std::vector<int> seen;
  bool allOnUiThread = true;
  bool done = false;
  bool progressBeforeDone = false;
  constexpr int kSteps = 2000;
  runner.start(
      JobLane::Report, this,
      [](JobContext& job) {
        for (int i = 1; i <= kSteps; ++i) job.progress(i, kSteps, QStringLiteral("step"));
        return std::make_shared<const int>(0);
      },
      [&](const std::shared_ptr<const int>&) {
        done = true;
        progressBeforeDone = !seen.empty() && seen.back() == kSteps;
      },
      [&](const JobProgress& p) {
        allOnUiThread = allOnUiThread && QThread::currentThread() == QCoreApplication::instance()->thread();
        QCOMPARE(p.total, kSteps);
        QCOMPARE(p.text, QStringLiteral("step"));
        seen.push_back(p.done);
      });
  QVERIFY(waitFor([&] { return done; }));
  QVERIFY(allOnUiThread);
  QVERIFY(progressBeforeDone);  // the last report arrives, and before the result
  QVERIFY(std::is_sorted(seen.begin(), seen.end()));
  QVERIFY2(seen.size() < static_cast<std::size_t>(kSteps), "reports are coalesced, not queued one by one");
}

void JobRunnerTest::aLaneRunsItsJobsInOrderBesideTheOtherLanes() {
  JobRunner runner;
  std::atomic<bool> release{false};
  std::vector<int> order;  // touched by the Study lane's thread only, read after both ended
  int finished = 0;
  const auto count = [&finished](const std::shared_ptr<const int>&) { ++finished; };
  runner.start(
      JobLane::Study, this,
      [&](JobContext&) {
        // Waits for a job of another lane: lanes run side by side.
        const auto t0 = std::chrono::steady_clock::now();
        while (!release.load() && std::chrono::steady_clock::now() - t0 < std::chrono::seconds(10)) sleepMs(1);
        order.push_back(1);
        return std::make_shared<const int>(1);
      },
      count);
  runner.start(
      JobLane::Study, this,
      [&](JobContext&) {
        order.push_back(2);
        return std::make_shared<const int>(2);
      },
      count, {}, JobRunner::Start::Queue);
  runner.start(
      JobLane::TourQuestion, this,
      [&](JobContext&) {
        release = true;
        return std::make_shared<const int>(3);
      },
      count);
  QVERIFY(waitFor([&] { return finished == 3; }));
  QVERIFY(release.load());
  QCOMPARE(order, (std::vector<int>{1, 2}));
}

void JobRunnerTest::waitUntilReturnsWhenWokenOrCancelled() {
  JobRunner runner;
  std::atomic<bool> ready{false};
  std::shared_ptr<const qint64> waitedMs;
  runner.start(
      JobLane::Study, this,
      [&ready](JobContext& job) {
        QElapsedTimer t;
        t.start();
        job.waitUntil([&ready] { return ready.load(); }, std::chrono::milliseconds(20000));
        return std::make_shared<const qint64>(t.elapsed());
      },
      [&](const std::shared_ptr<const qint64>& ms) { waitedMs = ms; });
  QTest::qWait(100);
  ready = true;
  runner.wake();
  QVERIFY(waitFor([&] { return waitedMs != nullptr; }));
  QVERIFY2(*waitedMs < 5000, qPrintable(QString::number(*waitedMs)));

  std::shared_ptr<const bool> result;
  const JobHandle job = runner.start(
      JobLane::Study, this,
      [](JobContext& context) {
        return std::make_shared<const bool>(context.waitUntil([] { return false; }, std::chrono::seconds(20)));
      },
      [&](const std::shared_ptr<const bool>& r) { result = r; });
  QTest::qWait(50);
  job.cancel();
  QVERIFY(waitFor([&] { return result != nullptr; }));
  QVERIFY(!*result);  // false: cancelled, not ready
}

void JobRunnerTest::aDestroyedContextGetsNothing() {
  JobRunner runner;
  auto* context = new QObject;
  std::atomic<bool> release{false};
  std::atomic<bool> ended{false};
  int delivered = 0;
  runner.start(
      JobLane::Study, context,
      [&](JobContext& job) {
        while (!release.load()) sleepMs(1);
        job.post([&delivered] { ++delivered; });
        ended = true;
        return std::make_shared<const int>(0);
      },
      [&](const std::shared_ptr<const int>&) { ++delivered; });
  delete context;
  release = true;
  QVERIFY(waitFor([&] { return ended.load(); }));
  QTest::qWait(50);
  QCOMPARE(delivered, 0);
}

void JobRunnerTest::theRunnerStopsItsJobsWhenDestroyed() {
  std::atomic<bool> started{false};
  std::atomic<bool> sawCancel{false};
  QElapsedTimer t;
  {
    JobRunner runner;
    runner.start(
        JobLane::Tuning, this,
        [&](JobContext& job) {
          started = true;
          while (!job.isCancelled()) sleepMs(1);
          sawCancel = true;
          return std::make_shared<const int>(0);
        },
        [](const std::shared_ptr<const int>&) {});
    QVERIFY(waitFor([&] { return started.load(); }));
    t.start();
  }
  QVERIFY(sawCancel.load());
  QVERIFY2(t.elapsed() < 1000, qPrintable(QString::number(t.elapsed())));
}

QTEST_MAIN(JobRunnerTest)
#include "job_runner_test.moc"
