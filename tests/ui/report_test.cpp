// SPDX-License-Identifier: GPL-3.0-or-later
// The headless report on the offscreen platform: PDF, PNG and folder outputs, atomic writes, the
// paper reproduction and the golden metrics of the paper design.
#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QImage>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QProcess>
#include <QRegularExpression>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QtTest>
#include <cmath>
#include <set>

#include "figures/paper_figures.hpp"
#include "report/report.hpp"
#include "report/report_content.hpp"
#include "report/report_data.hpp"
#include "resetlab/design/design_io.hpp"
#include "resetlab/base/errors.hpp"
#include "resetlab/base/sha256.hpp"
#include "resetlab/study/study.hpp"
#include "test_helpers.hpp"
#include "test_sources.hpp"

using namespace resetlab;
using namespace resetlab::ui;
using namespace resetlab::ui::testing;

namespace {

QString goldenDir() {
  return sourceDir() + QStringLiteral("/tests/data/golden");
}

std::filesystem::path fsPath(const QString& s) { return std::filesystem::path(s.toStdString()); }

QString tool(const char* name) { return QStandardPaths::findExecutable(QString::fromLatin1(name)); }

// Text of a PDF (pdftotext), or a null string if the tool is missing.
QString pdfText(const QString& pdf) {
  const QString exe = tool("pdftotext");
  if (exe.isEmpty()) return {};
  QProcess p;
  p.start(exe, {QStringLiteral("-enc"), QStringLiteral("UTF-8"), pdf, QStringLiteral("-")});
  if (!p.waitForFinished(60000)) return {};
  return QString::fromUtf8(p.readAllStandardOutput()).simplified();  // line breaks fall anywhere
}

// Page count from pdfinfo, or −1 if the tool is missing.
int pdfPages(const QString& pdf) {
  const QString exe = tool("pdfinfo");
  if (exe.isEmpty()) return -1;
  QProcess p;
  p.start(exe, {pdf});
  if (!p.waitForFinished(60000)) return -1;
  for (const QString& line : QString::fromUtf8(p.readAllStandardOutput()).split(QLatin1Char('\n')))
    if (line.startsWith(QStringLiteral("Pages:"))) return line.mid(6).trimmed().toInt();
  return -1;
}

bool isPdf(const QString& path) {
  QFile f(path);
  if (!f.open(QIODevice::ReadOnly)) return false;
  const QByteArray all = f.readAll();
  return all.startsWith("%PDF-") && all.trimmed().endsWith("%%EOF");
}

// Share of pixels that are not (near) white.
double inkFraction(const QImage& image) {
  if (image.isNull()) return 0.0;
  const QImage img = image.convertToFormat(QImage::Format_RGB32);
  qint64 ink = 0;
  for (int y = 0; y < img.height(); y += 2)
    for (int x = 0; x < img.width(); x += 2) {
      const QRgb c = img.pixel(x, y);
      if (qRed(c) < 235 || qGreen(c) < 235 || qBlue(c) < 235) ++ink;
    }
  return static_cast<double>(ink) / (static_cast<double>(img.width() / 2) * (img.height() / 2));
}

}  // namespace

class ReportTest : public QObject {
  Q_OBJECT

private Q_SLOTS:
  void initTestCase();
  void goldenMetricsOfThePaperDesign();
  void pdfReport();
  void paperReportHasEveryFigure();
  void pngReportIsTheSummaryPage();
  void folderReportHasOnePngPerFigure();
  void writesAtomically();
  void badOutputIsAnInputError();
  void controllerThatCannotBeComputedIsReported();
  void measuredStageHasItsStagePageAndTheFittedModelOnTheTimeDomain();
  void aStudyComputedBeforeIsTakenAsItIs();
  void aCancelledComputationIsMarkedAndDrawsNothing();

private:
  QTemporaryDir dir_;
  DesignSource source_;
  int plainPages_ = 0;
};

void ReportTest::initTestCase() {
  QVERIFY(dir_.isValid());
  source_ = readDesignFile(fsPath(goldenDir() + QStringLiteral("/paper_design.json")));
  ReportOptions o;
  o.date = QDateTime(QDate(2024, 1, 2), QTime(3, 4, 5), Qt::UTC);
  const ReportResult r = writeReport(source_, fsPath(dir_.filePath(QStringLiteral("plain.pdf"))), o);
  plainPages_ = r.pages;
}


void ReportTest::goldenMetricsOfThePaperDesign() {
  QFile f(goldenDir() + QStringLiteral("/paper_design.expected.json"));
  QVERIFY(f.open(QIODevice::ReadOnly));
  const QJsonObject golden = QJsonDocument::fromJson(f.readAll()).object();
  const QJsonObject tol = golden[QStringLiteral("tolerances")].toObject();
  const StudyResult study = *runStudy(source_.design);

  const QJsonObject plant = golden[QStringLiteral("plant")].toObject();
  const double fn = radPerSecToHz(study.design.plant.model.naturalFrequency());
  QVERIFY(std::abs(fn / plant[QStringLiteral("resonance_hz")].toDouble() - 1.0) <
          plant[QStringLiteral("resonance_rel_tol")].toDouble());
  QVERIFY(std::abs(study.design.plant.model.dampingRatio() - plant[QStringLiteral("damping_ratio")].toDouble()) <
          plant[QStringLiteral("damping_ratio_abs_tol")].toDouble());

  const QJsonObject controllers = golden[QStringLiteral("controllers")].toObject();
  QCOMPARE(static_cast<std::size_t>(controllers.size()), study.controllers.size());
  for (auto it = controllers.begin(); it != controllers.end(); ++it) {
    const QJsonObject e = it.value().toObject();
    const ControllerResult* c = study.find(it.key().toStdString());
    QVERIFY2(c && c->ok(), qPrintable(it.key()));
    QVERIFY(c->metrics.crossover && c->metrics.phaseMarginDeg);
    const double fc = radPerSecToHz(*c->metrics.crossover);
    QVERIFY2(std::abs(fc / e[QStringLiteral("crossover_hz")].toDouble() - 1.0) < tol[QStringLiteral("crossover_rel")].toDouble(),
             qPrintable(it.key()));
    QVERIFY2(std::abs(*c->metrics.phaseMarginDeg - e[QStringLiteral("phase_margin_deg")].toDouble()) <
                 tol[QStringLiteral("phase_margin_deg")].toDouble(),
             qPrintable(it.key()));
    if (e.contains(QStringLiteral("kp")))
      QVERIFY2(std::abs(c->kp / e[QStringLiteral("kp")].toDouble() - 1.0) < tol[QStringLiteral("kp_rel")].toDouble(),
               qPrintable(QStringLiteral("%1: Kp %2").arg(it.key()).arg(c->kp)));
    QCOMPARE(c->stability.baseLinearStable, e[QStringLiteral("base_linear_stable")].toBool());
    QCOMPARE(QString::fromLatin1(toString(c->stability.hBeta)), e[QStringLiteral("h_beta")].toString());
    if (e.contains(QStringLiteral("rightmost_pole"))) {
      const QJsonArray p = e[QStringLiteral("rightmost_pole")].toArray();
      const cd expected(p[0].toDouble(), p[1].toDouble());
      QVERIFY(!c->stability.rightmostPoles.empty());
      const cd got(c->stability.rightmostPoles.front().real(), std::abs(c->stability.rightmostPoles.front().imag()));
      QVERIFY2(std::abs(got - expected) / std::abs(expected) < tol[QStringLiteral("pole_rel")].toDouble(),
               qPrintable(QStringLiteral("%1 %2j").arg(got.real()).arg(got.imag())));
    }
  }
}

void ReportTest::pdfReport() {
  const QString path = dir_.filePath(QStringLiteral("plain.pdf"));
  QVERIFY(isPdf(path));
  QVERIFY(plainPages_ >= 4);  // summary, five figures, the landscape
  const int pages = pdfPages(path);
  if (pages < 0) QSKIP("pdfinfo is not installed");
  QCOMPARE(pages, plainPages_);
  const QString text = pdfText(path);
  QVERIFY(text.contains(QStringLiteral("fitted stand-in")));
  QVERIFY(text.contains(QStringLiteral("cannot certify")));
  QVERIFY(text.contains(QStringLiteral("ResetLab " RESETLAB_VERSION)));
  QVERIFY(text.contains(QString::fromStdString(sha256Hex(source_.text))));
  QVERIFY(text.contains(QStringLiteral("2024-01-02T03:04:05")));
  QVERIFY(text.contains(QStringLiteral("page 1 of %1").arg(pages)));
  QVERIFY(text.contains(QStringLiteral("page %1 of %1").arg(pages)));
  for (int i = 1; i <= 9; ++i) QVERIFY2(text.contains(QStringLiteral("Figure %1.").arg(i)), qPrintable(QString::number(i)));
  // The closed-loop harmonics section: the bands where the loop resets more than twice per period.
  QVERIFY(text.contains(QStringLiteral("Closed-loop harmonics: where the describing function holds")));
  QVERIFY(text.contains(QStringLiteral("Resets per period, counted (max)")));
  QVERIFY(text.contains(QStringLiteral("What this means for the paper's conclusions")));
  QVERIFY(!text.contains(QStringLiteral("Paper Fig.")));
}

void ReportTest::paperReportHasEveryFigure() {
  const QString path = dir_.filePath(QStringLiteral("paper.pdf"));
  ReportOptions o;
  o.paper = true;
  const ReportResult r = writeReport(source_, fsPath(path), o);
  QVERIFY(isPdf(path));
  // 18 more figures, at most two to a page.
  QVERIFY2(r.pages >= plainPages_ + 9, qPrintable(QStringLiteral("%1 vs %2").arg(r.pages).arg(plainPages_)));
  const int pages = pdfPages(path);
  if (pages < 0) QSKIP("pdfinfo is not installed");
  QCOMPARE(pages, r.pages);
  const QString text = pdfText(path);
  for (const char* id : {"2", "3", "4", "5a", "5b", "6a", "6b", "7a", "7b", "8b", "9a", "9b", "10a", "10b", "12a", "12b",
                         "13a", "13b"})
    QVERIFY2(text.contains(QStringLiteral("Paper Fig. %1.").arg(QLatin1String(id))), id);
  QVERIFY(text.contains(QStringLiteral("Table 1 of the paper")));
  QVERIFY(text.contains(QStringLiteral("41.48")));  // the paper's PID RMS error next to ResetLab's
  QVERIFY(text.contains(QStringLiteral("not available")));  // the measured FRF of Fig. 8b
}

void ReportTest::pngReportIsTheSummaryPage() {
  const QString path = dir_.filePath(QStringLiteral("summary.png"));
  const ReportResult r = writeReport(source_, fsPath(path), {});
  QCOMPARE(r.files.size(), std::size_t{1});
  QImage img(path);
  QVERIFY(!img.isNull());
  // A4 (210 × 297 mm) at 96 dpi, twice.
  QCOMPARE(img.width(), static_cast<int>(std::lround(210.0 / 25.4 * 96.0 * 2.0)));
  QCOMPARE(img.height(), static_cast<int>(std::lround(297.0 / 25.4 * 96.0 * 2.0)));
  QVERIFY(inkFraction(img) > 0.02);
}

void ReportTest::folderReportHasOnePngPerFigure() {
  const QString folder = dir_.filePath(QStringLiteral("out/nested"));
  const ReportResult r = writeReport(source_, fsPath(folder), {});
  const std::set<QString> expected = {QStringLiteral("open_loop_bode.png"),
                                      QStringLiteral("sensitivity.png"),
                                      QStringLiteral("stage.png"),
                                      QStringLiteral("tracking.png"),
                                      QStringLiteral("noise.png"),
                                      QStringLiteral("reset_element_df.png"),
                                      QStringLiteral("structure_pid.png"),
                                      QStringLiteral("structure_reset_a.png"),
                                      QStringLiteral("structure_reset_b.png"),
                                      QStringLiteral("harmonics_reset_a.png"),
                                      QStringLiteral("harmonics_reset_b.png"),
                                      QStringLiteral("landscape_reset_a_phase_margin.png"),
                                      QStringLiteral("landscape_reset_a_tracking_rms.png"),
                                      QStringLiteral("report.pdf")};
  const QStringList entries = QDir(folder).entryList(QDir::Files | QDir::Hidden);
  QCOMPARE(std::set<QString>(entries.begin(), entries.end()), expected);  // no temporary files left
  QCOMPARE(r.files.size(), expected.size());
  for (const QString& name : entries) {
    if (!name.endsWith(QStringLiteral(".png"))) continue;
    const QImage img(QDir(folder).filePath(name));
    QVERIFY2(!img.isNull() && img.width() > 600, qPrintable(name));
    QVERIFY2(inkFraction(img) > 0.02, qPrintable(name));
  }
  QVERIFY(isPdf(QDir(folder).filePath(QStringLiteral("report.pdf"))));
}

void ReportTest::writesAtomically() {
  const QString path = dir_.filePath(QStringLiteral("atomic/report.pdf"));
  QVERIFY(QDir().mkpath(QFileInfo(path).path()));
  {
    QFile old(path);
    QVERIFY(old.open(QIODevice::WriteOnly));
    old.write("previous report");
  }
  ReportOptions o;
  o.landscape = false;
  writeReport(source_, fsPath(path), o);
  QVERIFY(isPdf(path));
  QCOMPARE(QDir(QFileInfo(path).path()).entryList(QDir::Files | QDir::Hidden), QStringList{QStringLiteral("report.pdf")});
}

void ReportTest::badOutputIsAnInputError() {
  const QString missing = dir_.filePath(QStringLiteral("no/such/folder/r.pdf"));
  QVERIFY_THROWS_EXCEPTION(InputError, writeReport(source_, fsPath(missing), {}));
  QVERIFY(!QFileInfo::exists(dir_.filePath(QStringLiteral("no"))));
  const QString file = dir_.filePath(QStringLiteral("a_file"));
  {
    QFile f(file);
    QVERIFY(f.open(QIODevice::WriteOnly));
  }
  QVERIFY_THROWS_EXCEPTION(InputError, writeReport(source_, fsPath(file), {}));  // a file is not a folder
  QVERIFY_THROWS_EXCEPTION(InputError, readDesignFile(fsPath(dir_.filePath(QStringLiteral("missing.json")))));
}

void ReportTest::controllerThatCannotBeComputedIsReported() {
  const DesignSource bad = readDesignFile(fsPath(goldenDir() + QStringLiteral("/unreachable_design.json")));
  const QString path = dir_.filePath(QStringLiteral("bad.pdf"));
  ReportOptions o;
  o.paper = true;
  const ReportResult r = writeReport(bad, fsPath(path), o);
  QVERIFY(!r.allControllersComputed);
  QVERIFY(isPdf(path));
  const QString text = pdfText(path);
  if (text.isNull()) QSKIP("pdftotext is not installed");
  QVERIFY(text.contains(QStringLiteral("could not be computed")));
  QVERIFY(text.contains(QStringLiteral("unreachable")));
  QVERIFY(!text.contains(QRegularExpression(QStringLiteral("\\b(nan|inf)\\b"), QRegularExpression::CaseInsensitiveOption)));
}

void ReportTest::measuredStageHasItsStagePageAndTheFittedModelOnTheTimeDomain() {
  const std::filesystem::path design = fsPath(goldenDir()) / "../../../resources/examples/example_frf_design.json";
  ReportOptions options;
  options.landscape = false;
  options.paper = true;
  const std::unique_ptr<ReportData> data = computeReportData(readDesignFile(design.string()), options);
  QVERIFY(data && data->study);
  const StudyResult& study = *data->study;
  QVERIFY(study.fit.has_value());
  const std::vector<PaperFigure> paper = paperFigures(data->figures);
  bool stageFigure = false, stageText = false, trackingOnFit = false;
  for (const ReportBlock& b : reportBlocks(*data, &paper)) {
    if (b.kind == ReportBlock::Kind::Figure && b.fileStem == QStringLiteral("stage")) stageFigure = true;
    if (b.html.contains(QStringLiteral("example_stage_frf.csv")) && b.html.contains(QStringLiteral("fit"))) stageText = true;
    if (b.kind == ReportBlock::Kind::Figure && b.fileStem == QStringLiteral("tracking") &&
        b.html.contains(QStringLiteral("fitted to the measured FRF")))
      trackingOnFit = true;
  }
  QVERIFY(stageFigure);
  QVERIFY(stageText);
  QVERIFY(trackingOnFit);
}

// The window hands the report the study on screen: every part of it is taken as it is (the same
// objects, nothing computed again), and the report says what a report computed from scratch says.
void ReportTest::aStudyComputedBeforeIsTakenAsItIs() {
  StudyRequest request;
  request.responses = true;
  request.harmonics = true;
  request.timeDomain = true;
  request.identification = true;
  const std::shared_ptr<const StudyResult> before = runStudy(source_.design, request);
  ReportOptions options;
  options.landscape = false;
  ReportInputs inputs;
  inputs.study = before;
  const std::unique_ptr<ReportData> taken = computeReportData(source_, options, inputs);
  const std::unique_ptr<ReportData> fresh = computeReportData(source_, options);
  QVERIFY(!taken->cancelled);
  QCOMPARE(taken->study->controllers.size(), before->controllers.size());
  for (const ControllerResult& c : before->controllers) {
    const ControllerResult* t = taken->study->find(c.spec.name);
    QVERIFY(t && c.ok() && t->ok());
    QVERIFY(t->responses == c.responses);
    QVERIFY(t->harmonics == c.harmonics);
    QVERIFY(t->trackingRun == c.trackingRun);
    QVERIFY(t->noiseRun == c.noiseRun);
    QVERIFY(t->identification == c.identification);
    const ControllerResult* f = fresh->study->find(c.spec.name);
    QVERIFY(f->trackingRun != c.trackingRun);  // computed again
    QCOMPARE(t->kp, f->kp);
    QCOMPARE(t->tracking->rms, f->tracking->rms);
    QCOMPARE(t->identification->resetsPerPeriod, f->identification->resetsPerPeriod);
  }
  QCOMPARE(reportBlocks(*taken, nullptr).size(), reportBlocks(*fresh, nullptr).size());
}

// Cancelled in the middle of the identification sweep, the computation comes back marked, and
// the renderer refuses it: nothing is written.
void ReportTest::aCancelledComputationIsMarkedAndDrawsNothing() {
  CancelFlag cancel{false};
  ReportInputs inputs;
  inputs.cancel = &cancel;
  std::size_t identified = 0;
  inputs.progress = [&](const ReportProgress& p) {
    if (p.part == ReportProgress::Part::Identification && ++identified == 5) cancel.store(true);
  };
  const std::unique_ptr<ReportData> data = computeReportData(source_, ReportOptions{}, inputs);
  QVERIFY(data->cancelled);
  QVERIFY(data->study->cancelled);
  QVERIFY(identified >= 5);
  QVERIFY(data->landscapeImages.empty() && data->figures.curves.empty());  // nothing after the part it stopped in
  const QString path = dir_.filePath(QStringLiteral("cancelled.pdf"));
  QVERIFY_THROWS_EXCEPTION(std::logic_error, renderReport(*data, fsPath(path)));
  QVERIFY(!QFile::exists(path));
}

QTEST_MAIN(ReportTest)
#include "report_test.moc"
