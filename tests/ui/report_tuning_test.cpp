// SPDX-License-Identifier: GPL-3.0-or-later
// The report's tuning section: a design that keeps a `tuning` object gets the section, with the
// search's settings, the tuned design beside the paper's and a Pareto figure whose points no
// feasible candidate dominates (checked here pair by pair); a design without one does not run the
// tuner.
#include <QApplication>
#include <QElapsedTimer>
#include <QFileInfo>
#include <QTemporaryDir>
#include <QtTest>
#include <algorithm>
#include <set>
#include <utility>
#include <vector>

#include "figures/pareto_figure.hpp"
#include "figures/qcustomplot_include.hpp"
#include "report/report.hpp"
#include "report/report_content.hpp"
#include "report/report_data.hpp"
#include "resetlab/design/design_io.hpp"

using namespace resetlab;
using namespace resetlab::ui;

namespace {

DesignSource withTuning(int budget) {
  Design d = paperDesign();
  TuningSettings s;
  s.controller = "reset_b";
  s.objective = TuningObjective::Weighted;
  s.seed = 3;
  s.budget = budget;
  d.tuning = s;
  return {d, serializeDesign(d), "paper design with a tuning object"};
}

ReportOptions quick() {
  ReportOptions o;
  o.landscape = false;
  o.date = QDateTime(QDate(2024, 1, 2), QTime(3, 4, 5), Qt::UTC);
  return o;
}

const ReportBlock* findFigure(const std::vector<ReportBlock>& blocks, const QString& stem) {
  for (const ReportBlock& b : blocks)
    if (b.kind == ReportBlock::Kind::Figure && b.fileStem == stem) return &b;
  return nullptr;
}

bool hasHeading(const std::vector<ReportBlock>& blocks, const QString& text) {
  return std::any_of(blocks.begin(), blocks.end(), [&](const ReportBlock& b) { return b.html.contains(text); });
}

}  // namespace

class ReportTuningTest : public QObject {
  Q_OBJECT

private Q_SLOTS:
  void designWithTuningObjectHasTheSection();
  void paretoFigureHoldsOnlyNonDominatedPoints();
  void designWithoutTuningObjectDoesNotTune();
  void folderReportHasTheParetoFigure();
  void theTunerReportsItsProgressAndStopsWhenCancelled();
};

void ReportTuningTest::designWithTuningObjectHasTheSection() {
  const std::unique_ptr<ReportData> data = computeReportData(withTuning(60), quick());
  QVERIFY(data->tuning && data->tuning->result);
  QVERIFY(data->tuning->result->found);
  const std::vector<ReportBlock> blocks = reportBlocks(*data, nullptr);
  QVERIFY(hasHeading(blocks, QStringLiteral("Automatic tuning of Reset PID B")));
  QVERIFY(hasHeading(blocks, QStringLiteral("The tuned design against the paper's")));
  QVERIFY(hasHeading(blocks, QStringLiteral("The paper's Reset PID B")));  // the metrics table's column
  QVERIFY(hasHeading(blocks, QStringLiteral("Seed 3, budget 60 evaluations")));
  QVERIFY(findFigure(blocks, QStringLiteral("tuning_pareto_front")));
}

void ReportTuningTest::paretoFigureHoldsOnlyNonDominatedPoints() {
  const std::unique_ptr<ReportData> data = computeReportData(withTuning(80), quick());
  QVERIFY(data->tuning && data->tuning->result);
  const AutotuneResult& r = *data->tuning->result;
  const std::vector<ReportBlock> blocks = reportBlocks(*data, nullptr);
  const ReportBlock* figure = findFigure(blocks, QStringLiteral("tuning_pareto_front"));
  QVERIFY(figure);
  QCustomPlot plot;
  plot.resize(600, 380);
  figure->build(plot);
  const QCPGraph* front = nullptr;
  for (int i = 0; i < plot.graphCount(); ++i)
    if (plot.graph(i)->name() == QLatin1String(kParetoFrontName)) front = plot.graph(i);
  QVERIFY(front);
  std::vector<std::pair<double, double>> points;  // nm
  for (auto it = front->data()->constBegin(); it != front->data()->constEnd(); ++it) points.emplace_back(it->key, it->value);
  QVERIFY(!points.empty());
  std::vector<std::pair<double, double>> feasible;
  for (const TuningEvaluation& e : r.evaluations)
    if (e.feasible) feasible.emplace_back(e.metrics.tracking.rms * 1e9, e.metrics.precision.rms * 1e9);
  QVERIFY(feasible.size() >= points.size());
  for (const auto& point : points) {
    const double x = point.first, y = point.second;  // named, not bound: clang 14's lambdas cannot capture bindings
    // Each point of the front is a feasible candidate…
    QVERIFY(std::any_of(feasible.begin(), feasible.end(), [&](const auto& q) { return q.first == x && q.second == y; }));
    // …that no feasible candidate beats in both errors.
    for (const auto& [qx, qy] : feasible)
      QVERIFY2(!(qx <= x && qy <= y && (qx < x || qy < y)),
               qPrintable(QStringLiteral("(%1, %2) dominates (%3, %4)").arg(qx).arg(qy).arg(x).arg(y)));
  }
  // And every feasible candidate that nothing dominates is on it.
  std::size_t nonDominated = 0;
  std::set<std::pair<double, double>> distinct(feasible.begin(), feasible.end());
  for (const auto& point : distinct) {
    const double x = point.first, y = point.second;
    if (std::none_of(distinct.begin(), distinct.end(),
                     [&](const auto& q) { return q.first <= x && q.second <= y && (q.first < x || q.second < y); }))
      ++nonDominated;
  }
  QCOMPARE(points.size(), nonDominated);
}

void ReportTuningTest::designWithoutTuningObjectDoesNotTune() {
  QElapsedTimer t;
  t.start();
  QVERIFY(!computeReportTuning(paperDesign(), quick()));
  QVERIFY(t.elapsed() < 50);
  const std::unique_ptr<ReportData> data = computeReportData(paperDesignSource(), quick());
  QVERIFY(!data->tuning);
  QVERIFY(!hasHeading(reportBlocks(*data, nullptr), QStringLiteral("Automatic tuning")));
  // Asked for, the report tunes a design without a tuning object too.
  ReportOptions asked = quick();
  asked.tuning = withTuning(30).design.tuning;
  const std::optional<ReportTuning> tuned = computeReportTuning(paperDesign(), asked);
  QVERIFY(tuned && tuned->result);
}

void ReportTuningTest::folderReportHasTheParetoFigure() {
  QTemporaryDir dir;
  QVERIFY(dir.isValid());
  const ReportResult r = writeReport(withTuning(40), std::filesystem::path(dir.path().toStdString()), quick());
  QVERIFY(QFileInfo::exists(dir.filePath(QStringLiteral("tuning_pareto_front.png"))));
  QVERIFY(r.pages > 0);
}

// The window's export runs the tuner as a job: it reports the evaluations as they finish, and the
// cancel flag stops the search well before its budget; the data come back cancelled.
void ReportTuningTest::theTunerReportsItsProgressAndStopsWhenCancelled() {
  CancelFlag cancel{false};
  std::size_t lastDone = 0;
  std::size_t budget = 0;
  bool increasing = true;
  ReportInputs inputs;
  inputs.cancel = &cancel;
  inputs.progress = [&](const ReportProgress& p) {
    if (p.part != ReportProgress::Part::Tuning) return;
    increasing = increasing && p.done >= lastDone;
    lastDone = p.done;
    budget = p.total;
    if (p.done >= 50) cancel.store(true);
  };
  const std::unique_ptr<ReportData> data = computeReportData(withTuning(100000), quick(), inputs);
  QVERIFY(data->cancelled);
  QVERIFY(data->tuning && data->tuning->result && data->tuning->result->cancelled);
  QCOMPARE(budget, std::size_t{100000});
  QVERIFY(increasing);
  QVERIFY(lastDone >= 50);
  QVERIFY2(data->tuning->result->evaluations.size() < 1000, qPrintable(QString::number(data->tuning->result->evaluations.size())));
}

QTEST_MAIN(ReportTuningTest)
#include "report_tuning_test.moc"
