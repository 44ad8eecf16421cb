// SPDX-License-Identifier: GPL-3.0-or-later
// The shaping-filter remedy in the report and the window: a design holding Reset PID A with and
// without a filter in its reset trigger gets a before-and-after section whose counts are the
// sweep's (fewer resets per period with the filter), a design without such a pair gets none, and
// the window opens the example and shows the most resets per period of each controller.
#include <QElapsedTimer>
#include <QRegularExpression>
#include <QStandardPaths>
#include <QtTest>
#include <algorithm>

#include "builtin_resources.hpp"
#include "report/report_content.hpp"
#include "report/report_data.hpp"
#include "resetlab/design/design_io.hpp"
#include "window/document.hpp"
#include "window/main_window.hpp"
#include "window/session.hpp"
#include "window/metrics_panel.hpp"
#include "window/metrics_model.hpp"
#include "window/recompute_engine.hpp"
#include "test_sources.hpp"

using namespace resetlab;
using namespace resetlab::ui;
using namespace resetlab::ui::testing;

namespace {

constexpr int kTimeoutMs = 120000;
const QString kSection = QStringLiteral("A shaping filter in the reset trigger: before and after");

int mostResets(const ControllerResult& c) {
  const std::vector<int>& counts = c.identification->resetsPerPeriod;
  return *std::max_element(counts.begin(), counts.end());
}

}  // namespace

class RemedyTest : public QObject {
  Q_OBJECT

private Q_SLOTS:
  void initTestCase() {
    QStandardPaths::setTestModeEnabled(true);
    initBuiltinResources();
  }
  void theReportComparesTheShapedTriggerWithTheUnshapedOne();
  void aDesignWithoutAPairHasNoSuchSection();
  void theWindowOpensTheExampleAndShowsTheResetsPerPeriod();
};

void RemedyTest::theReportComparesTheShapedTriggerWithTheUnshapedOne() {
  ReportOptions o;
  o.landscape = false;
  const DesignSource source = readDesignFile((sourceDir() + QStringLiteral("/resources/examples/remedy_design.json")).toStdString());
  const std::unique_ptr<ReportData> data = computeReportData(source, o);
  const std::vector<ReportBlock> blocks = reportBlocks(*data, nullptr);
  const QString text = allText(blocks);
  QVERIFY(text.contains(kSection));
  QVERIFY(text.contains(QStringLiteral("Reset PID A, shaped trigger against Reset PID A")));
  QVERIFY(text.contains(QStringLiteral("What it costs.")));
  // Its counts are the sweep's, and the filter lowers the most resets in one period.
  const ControllerResult& a = *data->study->find("reset_a");
  const ControllerResult& shaped = *data->study->find("reset_a_shaped");
  const int before = mostResets(a), after = mostResets(shaped);
  QVERIFY2(after < before, qPrintable(QStringLiteral("%1 → %2").arg(before).arg(after)));
  QVERIFY(text.contains(QStringLiteral("fall from %1 (Reset PID A").arg(before)));
  QVERIFY(text.contains(QStringLiteral(") to %1 (at").arg(after)));
  // A's base linear loop is unstable (DESIGN §3.7), which the section names as the limit.
  QVERIFY(!a.stability.baseLinearStable);
  QVERIFY(text.contains(QStringLiteral("it does not change that flow")));
  // One figure: the counts and the identified |S|, drawn from the study.
  const auto figure = std::find_if(blocks.begin(), blocks.end(), [](const ReportBlock& b) {
    return b.fileStem == QStringLiteral("shaped_trigger_reset_a_shaped");
  });
  QVERIFY(figure != blocks.end());
  QVERIFY(figure->build);
}

void RemedyTest::aDesignWithoutAPairHasNoSuchSection() {
  ReportOptions o;
  o.landscape = false;
  const std::unique_ptr<ReportData> data = computeReportData(paperDesignSource(), o);
  QVERIFY(!allText(reportBlocks(*data, nullptr)).contains(kSection));
}

void RemedyTest::theWindowOpensTheExampleAndShowsTheResetsPerPeriod() {
  MainWindow w;
  w.setSavePrompt([] { return QMessageBox::Discard; });
  QStringList errors;
  w.setErrorReporter([&errors](const QString& title, const QString& text) { errors << title + QStringLiteral(": ") + text; });
  w.show();
  QVERIFY(w.openExample(QStringLiteral("remedy_design.json")));
  QCOMPARE(QString::fromStdString(serializeDesign(w.session()->document()->design())),
           QString::fromStdString(serializeDesign(parseDesign(builtinResource(QStringLiteral("examples/remedy_design.json")).toStdString()))));
  QVERIFY(!w.session()->document()->isModified());
  QVERIFY(w.session()->document()->filePath().isEmpty());
  // After the sweep, the row shows each reset controller's most resets; the PID has none.
  QElapsedTimer t;
  t.start();
  const auto value = [&w](const char* name) {
    return w.metricsPanel()->model()->value("harmonics.max_resets_per_period", name);
  };
  while ((!value("reset_a") || !value("reset_a_shaped")) && t.elapsed() < kTimeoutMs) QTest::qWait(20);
  QVERIFY(value("reset_a").has_value());
  QVERIFY(*value("reset_a") > 2.0);
  QVERIFY(*value("reset_a_shaped") < *value("reset_a"));
  QVERIFY(!value("pid").has_value());
  QCOMPARE(w.metricsPanel()->model()->text("harmonics.max_resets_per_period", "pid"), QStringLiteral("—"));
  QVERIFY(errors.isEmpty());
  QVERIFY(!w.openExample(QStringLiteral("no_such_example.json")));
  QCOMPARE(errors.size(), 1);
  QVERIFY(errors.front().contains(QStringLiteral("no_such_example.json")));
}

QTEST_MAIN(RemedyTest)
#include "remedy_test.moc"
