// SPDX-License-Identifier: GPL-3.0-or-later
// The three front ends show the same numbers: `resetlab analyze --json` (the binary, as a user
// runs it), the report's metrics table (its cells as the report prints them) and the window's
// metrics, for the paper design and for a second stage. Each front end asks the study pipeline
// for itself; this test compares what they show, value by value.
#include <QElapsedTimer>
#include <QJsonDocument>
#include <QJsonObject>
#include <QProcess>
#include <QRegularExpression>
#include <QtTest>
#include <cmath>
#include <map>

#include "figures/display_format.hpp"
#include "report/report_content.hpp"
#include "report/report_data.hpp"
#include "window/autosave.hpp"
#include "window/main_window.hpp"
#include "window/session.hpp"
#include "window/metrics_panel.hpp"
#include "window/metrics_model.hpp"
#include "window/recompute_engine.hpp"

using namespace resetlab;
using namespace resetlab::ui;

namespace {

QString dataFile(const char* name) {
  const QByteArray root = qgetenv("RESETLAB_SOURCE_DIR");
  return QString::fromLocal8Bit(root) + QStringLiteral("/") + QString::fromLatin1(name);
}

// `resetlab analyze --json DESIGN`: the controllers object.
QJsonObject analyzeJson(const QString& design) {
  QProcess p;
  p.start(QStringLiteral(RESETLAB_BINARY), {QStringLiteral("analyze"), design, QStringLiteral("--json")});
  if (!p.waitForFinished(120000)) return {};
  return QJsonDocument::fromJson(p.readAllStandardOutput()).object().value(QStringLiteral("controllers")).toObject();
}

// The report's metrics table: cell text by row name, then by column (controller order).
std::map<QString, QStringList> reportMetricsTable(const ReportData& data) {
  std::map<QString, QStringList> rows;
  for (const ReportBlock& b : reportBlocks(data, nullptr)) {
    if (!b.html.contains(QStringLiteral("Gain crossover [Hz]"))) continue;
    const QString tableHtml = b.html.mid(b.html.indexOf(QStringLiteral("<table"), b.html.indexOf(QStringLiteral("Metric")) - 400));
    static const QRegularExpression row(QStringLiteral("<tr[^>]*>(.*?)</tr>"));
    static const QRegularExpression cell(QStringLiteral("<t[dh][^>]*>(.*?)</t[dh]>"));
    static const QRegularExpression tag(QStringLiteral("<[^>]*>"));
    for (auto r = row.globalMatch(tableHtml); r.hasNext();) {
      QStringList cells;
      for (auto c = cell.globalMatch(r.next().captured(1)); c.hasNext();)
        cells << c.next().captured(1).remove(tag).trimmed();
      if (cells.size() > 1) rows[cells.takeFirst()] = cells;
    }
    if (rows.count(QStringLiteral("Phase margin [°]"))) break;
  }
  return rows;
}

double number(const QJsonObject& o, const char* key) { return o.value(QLatin1String(key)).toDouble(); }
double nested(const QJsonObject& o, const char* object, const char* key) {
  return o.value(QLatin1String(object)).toObject().value(QLatin1String(key)).toDouble();
}

}  // namespace

class FrontEndsTest : public QObject {
  Q_OBJECT

private Q_SLOTS:
  void initTestCase() {
    QStandardPaths::setTestModeEnabled(true);
    QCoreApplication::setOrganizationName(QStringLiteral("ResetLabTest"));
    QCoreApplication::setApplicationName(QStringLiteral("front_ends_test"));
    Autosave::discard();
  }
  void sameNumbers_data() {
    QTest::addColumn<QString>("design");
    QTest::newRow("paper design") << dataFile("resources/examples/paper_design.json");
    QTest::newRow("second stage") << dataFile("tests/data/second_stage.json");
    QTest::newRow("measured stage") << dataFile("resources/examples/example_frf_design.json");
  }
  void sameNumbers();
};

void FrontEndsTest::sameNumbers() {
  QFETCH(QString, design);
  const QJsonObject cli = analyzeJson(design);
  QVERIFY2(cli.size() == 3, qPrintable(design));

  ReportOptions options;
  options.landscape = false;
  const std::unique_ptr<ReportData> report = computeReportData(readDesignFile(design.toStdString()), options);
  const std::map<QString, QStringList> table = reportMetricsTable(*report);
  QVERIFY(!table.empty());

  MainWindow window;
  window.session()->autosave()->setEnabled(false);
  window.session()->setIdentificationEnabled(false);
  window.show();
  QVERIFY(window.openFile(design));
  QElapsedTimer t;
  t.start();
  while (!window.session()->isUpToDate() && t.elapsed() < 120000) QTest::qWait(5);
  QVERIFY(window.session()->isUpToDate());
  const MetricsModel& m = *window.metricsPanel()->model();

  // Each metric: the JSON number, the model row, the report row and its decimals.
  struct Metric {
    const char* json;
    const char* object;  // the JSON object holding it, or null
    MetricsModel::Row row;
    const char* reportRow;
    int decimals;
    double scale;  // report and window units from the JSON's
  };
  const Metric metrics[] = {
      {"crossover_hz", nullptr, MetricsModel::Crossover, "Gain crossover [Hz]", 1, 1.0},
      {"phase_margin_deg", nullptr, MetricsModel::PhaseMargin, "Phase margin [°]", 2, 1.0},
      {"gain_margin_db", nullptr, MetricsModel::GainMargin, "Gain margin [dB]", 2, 1.0},
      {"bandwidth_hz", nullptr, MetricsModel::Bandwidth, "Bandwidth, |T| = −3 dB [Hz]", 1, 1.0},
      {"peak_sensitivity_db", nullptr, MetricsModel::PeakSensitivity, "Peak |S| [dB]", 2, 1.0},
      {"lf_gain_db", nullptr, MetricsModel::LowFrequencyGain, nullptr, 2, 1.0},
      {"hf_gain_db", nullptr, MetricsModel::HighFrequencyGain, nullptr, 2, 1.0},
      {"rms_nm", "tracking", MetricsModel::TrackingRms, "RMS tracking error [nm]", 2, 1.0},
      {"max_nm", "tracking", MetricsModel::TrackingMax, "Max tracking error [nm]", 2, 1.0},
      {"rms_nm", "noise", MetricsModel::NoiseRms, "RMS steady-state error, noise [nm]", 2, 1.0},
      {"max_nm", "noise", MetricsModel::NoiseMax, "Max. steady-state error, noise [nm]", 2, 1.0},
  };
  const StudyResult& study = *report->study;
  QCOMPARE(study.controllers.size(), std::size_t{3});
  for (std::size_t i = 0; i < study.controllers.size(); ++i) {
    const ControllerResult& c = study.controllers[i];
    const std::string& name = c.spec.name;
    const QJsonObject j = cli.value(QString::fromStdString(name)).toObject();
    QVERIFY2(!j.isEmpty() && c.ok(), name.c_str());
    // Kp and γ: the JSON (17 significant digits) against the window's values, exactly.
    QCOMPARE(*m.value(MetricsModel::Kp, name), number(j, "kp"));
    QCOMPARE(*m.value(MetricsModel::Kp, name), c.kp);
    if (c.gamma) QCOMPARE(*m.value(MetricsModel::Gamma, name), number(j, "gamma"));
    for (const Metric& metric : metrics) {
      const double cliValue = metric.object ? nested(j, metric.object, metric.json) : number(j, metric.json);
      const QString what = QStringLiteral("%1 %2 %3").arg(QString::fromStdString(name), QLatin1String(metric.object ? metric.object : ""),
                                                           QLatin1String(metric.json));
      const std::optional<double> windowValue = m.value(metric.row, name);
      QVERIFY2(windowValue, qPrintable(what));
      QVERIFY2(*windowValue == cliValue * metric.scale,
               qPrintable(what + QStringLiteral(": window %1, analyze %2").arg(*windowValue, 0, 'g', 17).arg(cliValue, 0, 'g', 17)));
      if (!metric.reportRow) continue;
      const auto row = std::find_if(table.begin(), table.end(), [&](const auto& r) { return r.first.startsWith(QString::fromUtf8(metric.reportRow)); });
      QVERIFY2(row != table.end(), metric.reportRow);
      QVERIFY(static_cast<std::size_t>(row->second.size()) == study.controllers.size());
      QCOMPARE(row->second[static_cast<qsizetype>(i)], displayFixed(cliValue * metric.scale, metric.decimals));
    }
    QCOMPARE(m.text(MetricsModel::HBeta, name), j.value(QStringLiteral("stability")).toObject().value(QStringLiteral("h_beta")).toString());
  }
}

QTEST_MAIN(FrontEndsTest)
#include "front_ends_test.moc"
