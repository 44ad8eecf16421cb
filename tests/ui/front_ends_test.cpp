// SPDX-License-Identifier: GPL-3.0-or-later
// The front ends show the same metrics with the same numbers: `resetlab analyze --json` and its
// table (the binary, as a user runs it), the report's metrics table (its cells as the report
// prints them) and the window's metrics, for the paper design, a second stage and a measured one.
// Each front end asks the study pipeline for itself; this test compares the rows they show with
// the metric table (resetlab/study/metric_table.hpp), then what they show, value by value.
#include <QElapsedTimer>
#include <QJsonDocument>
#include <QJsonObject>
#include <QProcess>
#include <QRegularExpression>
#include <QtTest>
#include <cmath>
#include <map>
#include <set>

#include "figures/display_format.hpp"
#include "report/report_content.hpp"
#include "report/report_data.hpp"
#include "resetlab/base/format.hpp"
#include "resetlab/study/metric_table.hpp"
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

QString runAnalyze(const QStringList& arguments) {
  QProcess p;
  p.start(QStringLiteral(RESETLAB_BINARY), arguments);
  if (!p.waitForFinished(120000)) return {};
  return QString::fromUtf8(p.readAllStandardOutput());
}

// `resetlab analyze --json DESIGN`: the controllers object.
QJsonObject analyzeJson(const QString& design) {
  return QJsonDocument::fromJson(runAnalyze({QStringLiteral("analyze"), design, QStringLiteral("--json")}).toUtf8())
      .object()
      .value(QStringLiteral("controllers"))
      .toObject();
}

// A table as a front end shows it: the cells of each row (one per controller) by its heading.
using Rows = std::map<QString, QStringList>;

// `resetlab analyze DESIGN`'s table: the rows between the rule under the header and the blank
// line after them; the heading, then the cells right-aligned two spaces apart.
Rows analyzeTable(const QString& design) {
  Rows rows;
  bool inTable = false;
  static const QRegularExpression gap(QStringLiteral("\\s{2,}"));
  for (const QString& line : runAnalyze({QStringLiteral("analyze"), design}).split(QLatin1Char('\n'))) {
    if (line.startsWith(QStringLiteral("──"))) {
      inTable = true;
      continue;
    }
    if (!inTable) continue;
    if (line.trimmed().isEmpty()) break;
    QStringList cells = line.split(gap);
    rows[cells.takeFirst()] = cells;
  }
  return rows;
}

// The report's metrics table: cell text by row heading, then by column (controller order).
Rows reportMetricsTable(const ReportData& data) {
  Rows rows;
  for (const ReportBlock& b : reportBlocks(data, nullptr)) {
    const qsizetype header = b.html.indexOf(QStringLiteral(">Metric</th>"));
    if (header < 0) continue;
    const qsizetype start = b.html.lastIndexOf(QStringLiteral("<table"), header);
    const QString tableHtml = b.html.mid(start, b.html.indexOf(QStringLiteral("</table>"), header) - start);
    static const QRegularExpression row(QStringLiteral("<tr[^>]*>(.*?)</tr>"));
    static const QRegularExpression cell(QStringLiteral("<t[dh][^>]*>(.*?)</t[dh]>"));
    static const QRegularExpression tag(QStringLiteral("<[^>]*>"));
    for (auto r = row.globalMatch(tableHtml); r.hasNext();) {
      QStringList cells;
      for (auto c = cell.globalMatch(r.next().captured(1)); c.hasNext();)
        cells << c.next().captured(1).remove(tag).trimmed();
      if (cells.size() > 1 && cells.front() != QStringLiteral("Metric")) rows[cells.takeFirst()] = cells;
    }
    break;
  }
  return rows;
}

// The window's metrics: cell text by row heading (column 0), the value columns in order.
Rows windowTable(const MetricsModel& m) {
  Rows rows;
  for (int r = 0; r < m.rowCount(); ++r) {
    QStringList cells;
    for (int c = 1; c < m.columnCount(); c += 2) cells << m.data(m.index(r, c), Qt::DisplayRole).toString();
    rows[m.data(m.index(r, 0), Qt::DisplayRole).toString()] = cells;
  }
  return rows;
}

// The ids of the metrics whose headings a front end shows; a row that is no metric of the table
// comes back as "?" and its heading.
std::set<std::string> idsOf(const Rows& rows, const Design& design) {
  std::set<std::string> ids;
  for (const auto& [heading, cells] : rows) {
    std::string id = "?" + heading.toStdString();
    for (const MetricDescriptor& m : metricTable())
      if (QString::fromStdString(metricHeading(m, design)) == heading) id = m.id;
    ids.insert(id);
  }
  return ids;
}

// The JSON value at a metric's id ("tracking.rms_nm"); undefined where a key is missing.
QJsonValue atId(const QJsonObject& o, const std::string& id) {
  QJsonValue v = o;
  for (const QString& key : QString::fromStdString(id).split(QLatin1Char('.'))) {
    if (!v.isObject() || !v.toObject().contains(key)) return QJsonValue(QJsonValue::Undefined);
    v = v.toObject().value(key);
  }
  return v;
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
  const Rows cliTable = analyzeTable(design);

  ReportOptions options;
  options.landscape = false;
  const std::unique_ptr<ReportData> report = computeReportData(readDesignFile(design.toStdString()), options);
  const Rows reportTable = reportMetricsTable(*report);
  QVERIFY(!reportTable.empty());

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
  const Rows windowRows = windowTable(m);

  // The same metrics everywhere: the table's, every one of them.
  const StudyResult& study = *report->study;
  std::set<std::string> table;
  for (const MetricDescriptor& d : metricTable()) table.insert(d.id);
  const auto shown = [](const std::set<std::string>& ids) {
    QStringList list;
    for (const std::string& id : ids) list << QString::fromStdString(id);
    return list.join(QStringLiteral(", "));
  };
  QCOMPARE(shown(idsOf(cliTable, study.design)), shown(table));
  QCOMPARE(shown(idsOf(windowRows, study.design)), shown(table));
  QCOMPARE(shown(idsOf(reportTable, study.design)), shown(table));

  QCOMPARE(study.controllers.size(), std::size_t{3});
  for (std::size_t i = 0; i < study.controllers.size(); ++i) {
    const ControllerResult& c = study.controllers[i];
    const std::string& name = c.spec.name;
    const QJsonObject j = cli.value(QString::fromStdString(name)).toObject();
    QVERIFY2(!j.isEmpty() && c.ok(), name.c_str());
    const auto column = static_cast<qsizetype>(i);
    std::set<std::string> inJson;
    for (const MetricDescriptor& d : metricTable()) {
      const QString heading = QString::fromStdString(metricHeading(d, study.design));
      const QString what = QStringLiteral("%1 %2").arg(QString::fromStdString(name), QLatin1String(d.id));
      const QString cliCell = cliTable.at(heading).value(column);
      const QString reportCell = reportTable.at(heading).value(column);
      const QString windowCell = windowRows.at(heading).value(column);
      // The window does not run the identification sweep here.
      const bool inWindow = d.part != StudyPart::Identification;
      const QJsonValue v = atId(j, d.id);
      if (!v.isUndefined()) inJson.insert(d.id);
      if (v.isDouble()) {
        // The JSON (17 significant digits) against the window's value, exactly; the table and the
        // report show it with the metric's decimals.
        const double x = v.toDouble();
        if (inWindow) {
          const std::optional<double> windowValue = m.value(d.id, name);
          QVERIFY2(windowValue, qPrintable(what));
          QVERIFY2(
              *windowValue == x,
              qPrintable(what +
                         QStringLiteral(": window %1, analyze %2").arg(*windowValue, 0, 'g', 17).arg(x, 0, 'g', 17)));
        }
        const QString cliText =
            QString::fromStdString(d.significant ? formatNumber(x, d.digits) : formatFixed(x, d.digits));
        QVERIFY2(cliCell == cliText, qPrintable(what + QStringLiteral(": table %1, JSON %2").arg(cliCell, cliText)));
        const QString reportText = d.significant ? displayCompact(x, d.digits) : displayFixed(x, d.digits);
        QVERIFY2(reportCell == reportText,
                 qPrintable(what + QStringLiteral(": report %1, JSON %2").arg(reportCell, reportText)));
      } else {
        // A verdict (its text, or a flag that holds or not) or none: the same words everywhere.
        if (v.isString()) QCOMPARE(cliCell, v.toString());
        if (v.isBool())
          QVERIFY2(cliCell == QString::fromStdString(metricText(d, readMetric(d, c, study))), qPrintable(what));
        QVERIFY2(reportCell == cliCell,
                 qPrintable(what + QStringLiteral(": report %1, table %2").arg(reportCell, cliCell)));
        if (inWindow)
          QVERIFY2(windowCell == cliCell,
                   qPrintable(what + QStringLiteral(": window %1, table %2").arg(windowCell, cliCell)));
      }
    }
    // analyze --json has every metric, but the harmonics of the linear PID.
    std::set<std::string> expected = table;
    if (!c.controller.resetElement)
      for (const MetricDescriptor& d : metricTable())
        if (d.part == StudyPart::Harmonics || d.part == StudyPart::Identification) expected.erase(d.id);
    QCOMPARE(shown(inJson), shown(expected));
  }
}

QTEST_MAIN(FrontEndsTest)
#include "front_ends_test.moc"
