// SPDX-License-Identifier: GPL-3.0-or-later
// The figure builders on the offscreen platform: every window figure and every paper figure
// builds, draws only finite data, uses log frequency axes and the controllers' colours, and the
// plotted values agree with hand-written closed forms of the paper's equations.
#include <QRegularExpression>
#include <QtTest>
#include <cmath>
#include <complex>
#include <limits>
#include <set>

#include "figures/dashed_graph.hpp"
#include "figures/display_format.hpp"
#include "figures/figure_helpers.hpp"
#include "figures/figures.hpp"
#include "figures/plot_style.hpp"
#include "figures/paper_figures.hpp"
#include "figures/plot_hover.hpp"
#include "figures/plot_layout.hpp"
#include "resetlab/study/paper_controllers.hpp"
#include "resetlab/design/design_io.hpp"
#include "resetlab/study/study.hpp"
#include "test_helpers.hpp"
#include "test_sources.hpp"

using namespace resetlab;
using namespace resetlab::ui;
using namespace resetlab::ui::testing;

namespace {

// Every point of every graph is finite.
bool allFinite(const QCustomPlot& plot) {
  for (int i = 0; i < plot.graphCount(); ++i)
    for (auto it = plot.graph(i)->data()->constBegin(); it != plot.graph(i)->data()->constEnd(); ++it)
      if (!std::isfinite(it->key) || !std::isfinite(it->value)) return false;
  return true;
}

int pointCount(const QCustomPlot& plot) {
  int n = 0;
  for (int i = 0; i < plot.graphCount(); ++i) n += plot.graph(i)->data()->size();
  return n;
}

const QCPGraph* graphNamed(const QCustomPlot& plot, const QString& prefix) {
  for (int i = 0; i < plot.graphCount(); ++i)
    if (plot.graph(i)->name().startsWith(prefix)) return plot.graph(i);
  return nullptr;
}

bool hasText(const QCustomPlot& plot, const QString& needle) {
  for (int i = 0; i < plot.itemCount(); ++i)
    if (auto* t = qobject_cast<QCPItemText*>(plot.item(i)); t && t->text().contains(needle)) return true;
  return false;
}

// The study the report's figures draw from (every part but the landscape), into `study`, and the
// figure data on it.
FigureData figureStudy(const Design& design, std::shared_ptr<const StudyResult>& study) {
  StudyRequest request;
  request.responses = true;
  request.harmonics = true;
  request.timeDomain = true;
  request.identification = true;
  study = runStudy(design, request);
  FigureData data;
  data.study = study.get();
  data.identified = identifiedPoints(*study);
  return data;
}

// Paper eq. pid1 and the mass-spring-damper written out by hand: L(jω) = C(jω)·P(jω).
cd pidLoop(const PidParameters& p, const MassSpringDamper& m, double w) {
  const cd s(0.0, w);
  const cd c = p.kp * (1.0 + p.integratorCorner / s) * (s / p.derivativeCorner + 1.0) / (s / p.tamingCorner + 1.0) /
               (s / p.lowPassCorner + 1.0);
  return c / (m.mass * s * s + m.damping * s + m.stiffness);
}

}  // namespace

class FiguresTest : public QObject {
  Q_OBJECT

private Q_SLOTS:
  void initTestCase();
  void everyWindowFigureBuildsWithFiniteData();
  void identifiedPointsAreMarkers();
  void sensitivityShowsTheHarmonicsOfTheResetControllers();
  void frequencyAxesAreLogarithmicInHz();
  void controllersKeepTheirColours();
  void openLoopMagnitudeMatchesTheHandWrittenLoop();
  void shownFilterDrawsOnlyTheChosenControllers();
  void failedControllerIsExplainedInThePlot();
  void manyControllersShareOneNoiseAxis();
  void noStudyGivesAMessage();
  void paperFiguresAreTheListedOnes();
  void paperFigureTwoFollowsTheClosedForm();
  void paperCaptionsNameThePaperAndResetLab();
  void hoverTextDescribesTheNearestPoint();
  void numberFormatting();
  void dashesFollowThePatternAlongThePolyline();
  void dashedCurvesAreDashedGraphs();
  void reusedLayoutBuildsWhatAFreshPlotBuilds();
  void compactLegendsNameTheCurvesAndFitThePlot();
  void crossoverMarkersLabelEachFrequencyOnce();
  void resetBandLabelsStayInsideThePlot();

private:
  std::shared_ptr<const StudyResult> study_;
  FigureData data_;
};

void FiguresTest::initTestCase() {
  data_ = figureStudy(paperDesign(), study_);
  for (const ControllerResult& c : study_->controllers) {
    QVERIFY(c.ok());
    QVERIFY(c.tracking && c.noise && c.identification);
  }
}

// DESIGN §3.11: the S panel draws, for each reset controller, |S_∞| (dashed, tagged for the hover
// read-out), the identified peaks and the bands where the loop resets more than twice per period;
// the PID, linear, has none of them.
void FiguresTest::sensitivityShowsTheHarmonicsOfTheResetControllers() {
  QCustomPlot plot;
  buildFigure(FigureKind::Sensitivity, plot, data_);
  for (const char* label : {"Reset PID A", "Reset PID B"}) {
    const QCPGraph* pseudo = graphNamed(plot, QString::fromLatin1(label) + QStringLiteral(" |S_∞|"));
    QVERIFY2(pseudo, label);
    QCOMPARE(pseudo->pen().style(), Qt::DashLine);
    QVERIFY(pseudo->property(kHarmonicsProperty).isValid());
    QVERIFY(pseudo->data()->size() > 100);
    const QCPGraph* peaks = graphNamed(plot, QString::fromLatin1(label) + QStringLiteral(" identified peak"));
    QVERIFY2(peaks && peaks->data()->size() > 30, label);
    QVERIFY2(hasText(plot, QString::fromLatin1(label) + QStringLiteral(": up to")), label);
  }
  QVERIFY(!graphNamed(plot, QStringLiteral("PID |S_∞|")));
  int bands = 0;
  for (int i = 0; i < plot.itemCount(); ++i) bands += qobject_cast<QCPItemRect*>(plot.item(i)) ? 1 : 0;
  QVERIFY(bands >= 2);
  QVERIFY(allFinite(plot));
  // The read-out of the harmonics at the crossover: |S¹| is the DF |S| there.
  const ControllerResult* a = study_->find("reset_a");
  const QString text = harmonicsReadout(*a->harmonics, 150.0);
  for (const char* part : {"|S¹|", "|S³|", "σ₂", "resets per period predicted"}) QVERIFY2(text.contains(QString::fromUtf8(part)), qPrintable(text));
}

void FiguresTest::everyWindowFigureBuildsWithFiniteData() {
  QCustomPlot plot;
  for (FigureKind kind : kPlotGridFigures) {
    buildFigure(kind, plot, data_);
    QVERIFY2(plot.graphCount() > 0, qPrintable(figureTitle(kind)));
    QVERIFY2(pointCount(plot) > 100, qPrintable(figureTitle(kind)));
    QVERIFY2(allFinite(plot), qPrintable(figureTitle(kind)));
    QVERIFY(!figureFileStem(kind).isEmpty());
    // Every figure says what its axes are.
    for (QCPAxisRect* r : plot.axisRects()) QVERIFY(!r->axis(QCPAxis::atLeft)->label().isEmpty());
    // Rebuilding into the same plot replaces, it does not accumulate.
    const int graphs = plot.graphCount();
    buildFigure(kind, plot, data_);
    QCOMPARE(plot.graphCount(), graphs);
  }
}

void FiguresTest::identifiedPointsAreMarkers() {
  QCustomPlot plot;
  buildSensitivity(plot, data_);
  int markerGraphs = 0;
  for (int i = 0; i < plot.graphCount(); ++i) {
    const QCPGraph* g = plot.graph(i);
    if (!g->name().endsWith(QStringLiteral(" identified"))) continue;
    QCOMPARE(g->lineStyle(), QCPGraph::lsNone);
    QCOMPARE(g->data()->size(), 40);  // the design's 40 points, none diverged
    ++markerGraphs;
  }
  QCOMPARE(markerGraphs, 6);  // S and T of three controllers
}

void FiguresTest::frequencyAxesAreLogarithmicInHz() {
  QCustomPlot plot;
  for (FigureKind kind : {FigureKind::OpenLoopBode, FigureKind::Sensitivity, FigureKind::ResetElementDf}) {
    buildFigure(kind, plot, data_);
    for (QCPAxisRect* r : plot.axisRects()) {
      QCPAxis* x = r->axis(QCPAxis::atBottom);
      QCOMPARE(x->scaleType(), QCPAxis::stLogarithmic);
      QVERIFY(std::abs(x->range().lower / 1.0 - 1.0) < 1e-6);
      QVERIFY(std::abs(x->range().upper / 1.0e4 - 1.0) < 1e-6);  // f_s/2 of the 20 kHz design
    }
    QCOMPARE(plot.axisRects().back()->axis(QCPAxis::atBottom)->label(), QStringLiteral("Frequency [Hz]"));
  }
}

void FiguresTest::controllersKeepTheirColours() {
  const QColor pid = controllerColor("pid", 5), a = controllerColor("reset_a", 0), b = controllerColor("reset_b", 0);
  QVERIFY(pid != a && a != b && pid != b);
  QVERIFY(a.blue() > a.red());    // Reset PID A is blue
  QVERIFY(b.red() > b.blue());    // Reset PID B is red-orange
  QVERIFY(pid.saturation() < 30);  // the PID is grey
  QCustomPlot plot;
  for (FigureKind kind : {FigureKind::OpenLoopBode, FigureKind::Sensitivity, FigureKind::Tracking}) {
    buildFigure(kind, plot, data_);
    QCOMPARE(graphNamed(plot, QStringLiteral("PID"))->pen().color(), pid);
    QCOMPARE(graphNamed(plot, QStringLiteral("Reset PID A"))->pen().color(), a);
    QCOMPARE(graphNamed(plot, QStringLiteral("Reset PID B"))->pen().color(), b);
  }
}

void FiguresTest::openLoopMagnitudeMatchesTheHandWrittenLoop() {
  QCustomPlot plot;
  buildOpenLoopBode(plot, data_);
  const ControllerResult* pid = study_->find("pid");
  const QCPGraph* g = graphNamed(plot, QStringLiteral("PID"));
  const std::optional<PidParameters> p = pid ? pidParametersOf(*pid) : std::nullopt;
  QVERIFY(g && p);
  int checked = 0;
  for (auto it = g->data()->constBegin(); it != g->data()->constEnd(); ++it) {
    const double expected = 20.0 * std::log10(std::abs(pidLoop(*p, study_->design.plant.model, kTwoPi * it->key)));
    QVERIFY2(std::abs(it->value - expected) < 1e-9, qPrintable(QString::number(it->key)));
    ++checked;
  }
  QVERIFY(checked > 100);
  // At the design crossover the loop gain is 0 dB (the tuning rule |L(jω_c)| = 1).
  QVERIFY(std::abs(20.0 * std::log10(std::abs(pidLoop(*p, study_->design.plant.model, kTwoPi * 150.0)))) < 1e-9);
}

void FiguresTest::shownFilterDrawsOnlyTheChosenControllers() {
  FigureData only = data_;
  only.shown = {"pid"};
  QCustomPlot plot;
  buildTracking(plot, only);
  QVERIFY(graphNamed(plot, QStringLiteral("PID")));
  QVERIFY(!graphNamed(plot, QStringLiteral("Reset PID A")));
  QVERIFY(!graphNamed(plot, QStringLiteral("Reset PID B")));
}

// Fig. 10 has one strip per controller; five strips would be too low to read, so five controllers
// share one axis, each named in the legend with its errors.
void FiguresTest::manyControllersShareOneNoiseAxis() {
  QCustomPlot three;
  buildNoise(three, data_);
  QCOMPARE(three.axisRectCount(), 3);
  QVERIFY(!three.legend->visible());

  Design d = paperDesign();
  for (const char* copy : {"reset_a", "reset_b"}) {
    ControllerSpec c = *d.find(copy);
    c.name += "_copy";
    c.label = c.labelOrName() + " (copy)";
    d.controllers.push_back(c);
  }
  StudyRequest request;
  request.timeDomain = true;
  const auto study = runStudy(d, request);
  FigureData five;
  five.study = study.get();
  QCustomPlot plot;
  buildNoise(plot, five);
  QCOMPARE(plot.axisRectCount(), 1);
  QVERIFY(plot.legend->visible());
  QCOMPARE(plot.graphCount(), 5);
  for (const ControllerResult& c : study->controllers) {
    QVERIFY(c.noise);
    const QCPGraph* g = graphNamed(plot, QString::fromStdString(c.spec.labelOrName()) + QStringLiteral(": max "));
    QVERIFY2(g, c.spec.name.c_str());
    QVERIFY(g->name().contains(QStringLiteral("RMS ") + displayFixed(c.noise->rms * 1e9, 2) + QStringLiteral(" nm")));
  }
  QVERIFY(allFinite(plot));
}

void FiguresTest::failedControllerIsExplainedInThePlot() {
  Design d = paperDesign();
  for (ControllerSpec& c : d.controllers)
    if (c.name == "reset_b") {
      c.phaseMarginDeg = 89.0;  // beyond what γ ∈ (−1, 1) can reach
      c.label = "Reset PID B, with a label as long as a structure's";
    }
  const auto s = runStudy(d);
  QVERIFY(!s->find("reset_b")->ok());
  FigureData fd;
  fd.study = s.get();
  QCustomPlot plot;
  for (FigureKind kind : kPlotGridFigures) {
    buildFigure(kind, plot, fd);
    QVERIFY2(hasText(plot, QStringLiteral("could not be computed")), qPrintable(figureTitle(kind)));
    QVERIFY(allFinite(plot));
  }
  // In a window's narrow plot the short note ("… not computed") is whole within its axis rect.
  fd.compact = true;
  for (FigureKind kind : kPlotGridFigures) {
    QCustomPlot narrow;
    narrow.resize(240, 220);
    buildFigure(kind, narrow, fd);
    narrow.show();
    QVERIFY(QTest::qWaitForWindowExposed(&narrow));
    narrow.replot();
    bool found = false;
    for (int i = 0; i < narrow.itemCount(); ++i) {
      auto* t = qobject_cast<QCPItemText*>(narrow.item(i));
      if (!t || !QString(t->text()).replace(QLatin1Char('\n'), QLatin1Char(' ')).contains(QStringLiteral("not computed"))) continue;
      found = true;
      const int width = QFontMetrics(t->font()).size(0, t->text()).width() + t->padding().left() + t->padding().right();
      QVERIFY2(width <= t->clipAxisRect()->width(),
               qPrintable(figureTitle(kind) + QStringLiteral(": %1 px in %2").arg(width).arg(t->clipAxisRect()->width())));
      QVERIFY2(t->text().remove(QLatin1Char('\n')).remove(QLatin1Char(' ')).contains(QStringLiteral("structure's:notcomputed")),
               qPrintable(t->text()));
    }
    QVERIFY2(found, qPrintable(figureTitle(kind)));
  }
}

void FiguresTest::noStudyGivesAMessage() {
  QCustomPlot plot;
  FigureData empty;
  for (FigureKind kind : kPlotGridFigures) {
    buildFigure(kind, plot, empty);
    QCOMPARE(plot.graphCount(), 0);
    QVERIFY(hasText(plot, QStringLiteral("No design")));
  }
}

void FiguresTest::paperFiguresAreTheListedOnes() {
  const std::vector<PaperFigure> figures = paperFigures(data_);
  const QStringList expected = {QStringLiteral("Fig. 2"),  QStringLiteral("Fig. 3"),   QStringLiteral("Fig. 4"),
                                QStringLiteral("Fig. 5a"), QStringLiteral("Fig. 5b"),  QStringLiteral("Fig. 6a"),
                                QStringLiteral("Fig. 6b"), QStringLiteral("Fig. 7a"),  QStringLiteral("Fig. 7b"),
                                QStringLiteral("Fig. 8b"), QStringLiteral("Fig. 9a"),  QStringLiteral("Fig. 9b"),
                                QStringLiteral("Fig. 10a"), QStringLiteral("Fig. 10b"), QStringLiteral("Fig. 12a"),
                                QStringLiteral("Fig. 12b"), QStringLiteral("Fig. 13a"), QStringLiteral("Fig. 13b")};
  QCOMPARE(static_cast<qsizetype>(figures.size()), expected.size());
  std::set<QString> stems;
  QCustomPlot plot;
  for (std::size_t i = 0; i < figures.size(); ++i) {
    QCOMPARE(figures[i].id, expected[static_cast<qsizetype>(i)]);
    QVERIFY(stems.insert(figures[i].fileStem).second);
    QVERIFY(figures[i].build);
    figures[i].build(plot);
    QVERIFY2(plot.graphCount() > 0, qPrintable(figures[i].id));
    QVERIFY2(allFinite(plot), qPrintable(figures[i].id));
    QVERIFY2(!figures[i].claims.empty(), qPrintable(figures[i].id));
  }
  // Without the identification, Figs. 12 and 13 still draw the DF and say what is missing.
  FigureData noId = data_;
  noId.identified.clear();
  for (const PaperFigure& f : paperFigures(noId)) {
    if (!f.id.startsWith(QStringLiteral("Fig. 12")) && !f.id.startsWith(QStringLiteral("Fig. 13"))) continue;
    f.build(plot);
    QVERIFY(plot.graphCount() > 0);
    QVERIFY(f.claims.front().verdict == ClaimVerdict::NotAvailable);
  }
}

void FiguresTest::paperFigureTwoFollowsTheClosedForm() {
  const std::vector<PaperFigure> figures = paperFigures(data_);
  QCustomPlot plot;
  figures.front().build(plot);
  const QCPGraph* line = graphNamed(plot, QStringLiteral("closed form"));
  const QCPGraph* df = graphNamed(plot, QStringLiteral("DF of the GFORE"));
  QVERIFY(line && df);
  auto closedForm = [](double g) { return -90.0 + std::atan(4.0 * (1.0 - g) / (kPi * (1.0 + g))) * 180.0 / kPi; };
  for (auto it = df->data()->constBegin(); it != df->data()->constEnd(); ++it)
    QVERIFY2(std::abs(it->value - closedForm(it->key)) < 1e-3, qPrintable(QString::number(it->key)));
  // DESIGN §3.4 table: γ = 0.5 → −67.00°, γ = −0.5 → −14.67°.
  for (auto it = df->data()->constBegin(); it != df->data()->constEnd(); ++it) {
    if (std::abs(it->key - 0.5) < 1e-12) QVERIFY(std::abs(it->value + 67.00) < 0.01);
    if (std::abs(it->key + 0.5) < 1e-12) QVERIFY(std::abs(it->value + 14.67) < 0.01);
  }
}

void FiguresTest::paperCaptionsNameThePaperAndResetLab() {
  for (const PaperFigure& f : paperFigures(data_)) {
    QVERIFY2(f.caption.contains(QStringLiteral("Paper:")) || f.caption.contains(QStringLiteral("cannot be regenerated")),
             qPrintable(f.id));
    QVERIFY2(f.caption.contains(QStringLiteral("ResetLab:")) || f.caption.contains(QStringLiteral("cannot be regenerated")),
             qPrintable(f.id));
    QVERIFY2(!f.caption.contains(QRegularExpression(QStringLiteral("\\b(nan|inf)\\b"), QRegularExpression::CaseInsensitiveOption)),
             qPrintable(f.caption));
  }
  // The cutoff ratio is not called β (DESIGN §5).
  for (const PaperFigure& f : paperFigures(data_))
    if (f.id == QStringLiteral("Fig. 4")) QVERIFY(f.caption.contains(QStringLiteral("cutoff ratio")));
  // The erratum of the text (34 %) against Table 1 (44 %) is stated where the paper makes the claim.
  bool erratum = false;
  for (const PaperClaim& c : paperTableClaims(data_)) erratum = erratum || c.computed.contains(QStringLiteral("44.3"));
  QVERIFY(erratum);
}

void FiguresTest::hoverTextDescribesTheNearestPoint() {
  QCustomPlot plot;
  plot.resize(800, 600);
  buildOpenLoopBode(plot, data_);
  plot.replot();
  const QCPGraph* g = graphNamed(plot, QStringLiteral("PID"));
  const auto it = g->data()->constBegin() + g->data()->size() / 2;
  const QPointF pixel(g->keyAxis()->coordToPixel(it->key), g->valueAxis()->coordToPixel(it->value));
  const QString text = nearestPointText(plot, pixel);
  QVERIFY2(text.contains(QStringLiteral("Hz")) && text.contains(QStringLiteral("dB")), qPrintable(text));
  QVERIFY(nearestPointText(plot, QPointF(-100, -100)).isEmpty());
}

void FiguresTest::numberFormatting() {
  QCOMPARE(displayFixed(-1.5, 1), QStringLiteral("−1.5"));
  QCOMPARE(displayFixed(-0.001, 1), QStringLiteral("0.0"));
  QCOMPARE(displayFixed(std::nan(""), 1), QStringLiteral("n/a"));
  QCOMPARE(displayScientific(9.24e5, 3), QStringLiteral("9.24·10⁵"));
  QCOMPARE(displayScientific(150.0, 3), QStringLiteral("150"));
}

namespace {

bool sameLines(const QVector<QLineF>& got, const QVector<QLineF>& want) {
  if (got.size() != want.size()) return false;
  for (qsizetype i = 0; i < got.size(); ++i) {
    const QLineF& a = got[i];
    const QLineF& b = want[i];
    if (QLineF(a.p1(), b.p1()).length() > 1e-12 || QLineF(a.p2(), b.p2()).length() > 1e-12) return false;
  }
  return true;
}

QLineF line(double x1, double y1, double x2, double y2) { return QLineF(QPointF(x1, y1), QPointF(x2, y2)); }

}  // namespace

// Pattern 4 on, 2 off (Qt's DashLine at width 1), worked out by hand.
void FiguresTest::dashesFollowThePatternAlongThePolyline() {
  const std::vector<double> dash{4.0, 2.0};
  // A straight 20 px line: on 0–4, 6–10, 12–16, 18–20.
  QVERIFY(sameLines(dashSegments({QPointF(0, 0), QPointF(20, 0)}, dash),
                    {line(0, 0, 4, 0), line(6, 0, 10, 0), line(12, 0, 16, 0), line(18, 0, 20, 0)}));
  // Round a corner: the first dash runs 3 px along x and 1 px along y; the gap is y 1–3.
  QVERIFY(sameLines(dashSegments({QPointF(0, 0), QPointF(3, 0), QPointF(3, 4)}, dash),
                    {line(0, 0, 3, 0), line(3, 0, 3, 1), line(3, 3, 3, 4)}));
  // A gap in the data: the pattern goes on after it (1 px of the gap is left, then a 4 px dash).
  const double nan = std::numeric_limits<double>::quiet_NaN();
  QVERIFY(sameLines(dashSegments({QPointF(0, 0), QPointF(5, 0), QPointF(nan, nan), QPointF(10, 0), QPointF(15, 0)}, dash),
                    {line(0, 0, 4, 0), line(11, 0, 15, 0)}));
  // Starting 5 px into the pattern: 1 px of gap first.
  QVERIFY(sameLines(dashSegments({QPointF(0, 0), QPointF(10, 0)}, dash, 5.0), {line(1, 0, 5, 0), line(7, 0, 10, 0)}));
  // Degenerate input draws nothing rather than looping.
  QVERIFY(dashSegments({QPointF(0, 0), QPointF(10, 0)}, {}).isEmpty());
  QVERIFY(dashSegments({QPointF(0, 0), QPointF(10, 0)}, {0.0, 0.0}).isEmpty());
  QVERIFY(dashSegments({QPointF(0, 0)}, dash).isEmpty());
}

void FiguresTest::dashedCurvesAreDashedGraphs() {
  QCustomPlot plot;
  buildResetElementDf(plot, data_);
  int dashed = 0;
  for (int i = 0; i < plot.graphCount(); ++i) {
    const QCPGraph* g = plot.graph(i);
    const bool isDashed = dynamic_cast<const DashedGraph*>(g) != nullptr;
    QCOMPARE(isDashed, g->pen().style() != Qt::SolidLine && g->pen().style() != Qt::NoPen && g->data()->size() > 1);
    dashed += isDashed ? 1 : 0;
  }
  QVERIFY(dashed >= 4);  // γ = 1 and the third harmonic of A and of B
  // It paints, on screen and exactly.
  QVERIFY(!plot.toPixmap(400, 300).isNull());
}

// A window plot rebuilt on every edit keeps its axis rects; what it shows must not depend on that.
void FiguresTest::reusedLayoutBuildsWhatAFreshPlotBuilds() {
  FigureData one = data_;
  one.shown = {"reset_a"};
  QCustomPlot reused;
  reuseLayoutBetweenBuilds(reused);
  // The tracking figure colours and shows its right axis; the one-controller noise figure that
  // follows in the same single rect must not inherit that.
  buildTracking(reused, data_);
  QCPAxisRect* rect = reused.axisRect();
  buildNoise(reused, one);
  QCOMPARE(reused.axisRect(), rect);  // reused, not rebuilt
  const auto figures = {std::pair{FigureKind::Noise, &one}, std::pair{FigureKind::OpenLoopBode, &data_},
                        std::pair{FigureKind::OpenLoopBode, &data_}, std::pair{FigureKind::Sensitivity, &data_},
                        std::pair{FigureKind::ResetElementDf, &data_}, std::pair{FigureKind::Tracking, &data_}};
  for (const auto& [kind, data] : figures) {
    buildFigure(kind, reused, *data);
    QCustomPlot fresh;
    buildFigure(kind, fresh, *data);
    const QString what = figureTitle(kind);
    QCOMPARE(reused.axisRectCount(), fresh.axisRectCount());
    QCOMPARE(reused.graphCount(), fresh.graphCount());
    QCOMPARE(reused.itemCount(), fresh.itemCount());
    QCOMPARE(reused.legend->itemCount(), fresh.legend->itemCount());
    QCOMPARE(reused.legend->visible(), fresh.legend->visible());
    for (int r = 0; r < fresh.axisRectCount(); ++r) {
      const QList<QCPAxis*> a = reused.axisRect(r)->axes();
      const QList<QCPAxis*> b = fresh.axisRect(r)->axes();
      QCOMPARE(a.size(), b.size());
      for (qsizetype i = 0; i < a.size(); ++i) {
        QVERIFY2(a[i]->visible() == b[i]->visible(), qPrintable(what));
        QVERIFY2(a[i]->scaleType() == b[i]->scaleType(), qPrintable(what));
        QVERIFY2(a[i]->range() == b[i]->range(), qPrintable(what));
        QVERIFY2(a[i]->label() == b[i]->label(), qPrintable(what));
        QVERIFY2(a[i]->labelColor() == b[i]->labelColor(), qPrintable(what));
        QVERIFY2(a[i]->tickLabelColor() == b[i]->tickLabelColor(), qPrintable(what));
        QVERIFY2(a[i]->grid()->visible() == b[i]->grid()->visible(), qPrintable(what));
        QVERIFY2(a[i]->grid()->subGridVisible() == b[i]->grid()->subGridVisible(), qPrintable(what));
      }
    }
    QVERIFY2(reused.toPixmap(500, 400).toImage() == fresh.toPixmap(500, 400).toImage(), qPrintable(what));
  }
}

// The window's figures are a third of a screen wide; their legends leave the numbers to the
// metrics table and must not run past the plot's edge.
void FiguresTest::compactLegendsNameTheCurvesAndFitThePlot() {
  FigureData compact = data_;
  compact.compact = true;
  for (FigureKind kind : kPlotGridFigures) {
    QCustomPlot full;
    buildFigure(kind, full, data_);
    QCustomPlot small;
    small.resize(250, 400);
    buildFigure(kind, small, compact);
    // The compact S/T figure moves the key of its marks into a note; the controllers stay.
    if (kind == FigureKind::Sensitivity) QVERIFY(small.legend->itemCount() >= 3 && small.legend->itemCount() <= full.legend->itemCount());
    else QCOMPARE(small.legend->itemCount(), full.legend->itemCount());
    small.setViewport(small.rect());  // a hidden widget gets its resize event only when shown
    small.replot();
    const QRect plotArea = small.rect();
    for (int i = 0; i < small.legend->itemCount(); ++i) {
      auto* item = qobject_cast<QCPPlottableLegendItem*>(small.legend->item(i));
      QVERIFY(item);
      const QString name = item->plottable()->name();
      QVERIFY2(!name.contains(QStringLiteral("PM ")) && !name.contains(QStringLiteral("RMS ")) &&
                   !name.contains(QStringLiteral("peak |S|")),
               qPrintable(name));
      QVERIFY2(plotArea.contains(item->outerRect()), qPrintable(figureTitle(kind) + QStringLiteral(": ") + name));
    }
  }
  // The report's figures keep the numbers.
  QCustomPlot full;
  buildOpenLoopBode(full, data_);
  QVERIFY(graphNamed(full, QStringLiteral("PID: f_c 150.0 Hz, PM 45.0°")));
}

QTEST_MAIN(FiguresTest)
// The paper's PID and A share f_c = 150 Hz and B has 200 Hz: the stage figure and the reset-lead
// figure each draw one line per controller (in both panels), above the grid, and one label per
// frequency, the two labels on different rows so they never overprint.
void FiguresTest::crossoverMarkersLabelEachFrequencyOnce() {
  for (FigureKind kind : {FigureKind::Stage, FigureKind::ResetElementDf}) {
    QCustomPlot plot;
    buildFigure(kind, plot, data_);
    std::vector<const QCPItemText*> labels;
    int lines = 0;
    for (int i = 0; i < plot.itemCount(); ++i) {
      if (auto* t = qobject_cast<QCPItemText*>(plot.item(i)); t && t->text().startsWith(QStringLiteral("f_c ")))
        labels.push_back(t);
      if (auto* l = qobject_cast<QCPItemStraightLine*>(plot.item(i)); l && l->pen().style() == Qt::DashLine &&
                                                                         l->point1->key() == l->point2->key()) {
        ++lines;
        // Drawn after the grid: a marker at a decade (100 Hz) must not vanish under its grid line.
        const QCPGrid* grid = l->clipAxisRect()->axis(QCPAxis::atBottom)->grid();
        const bool above = l->layer()->index() > grid->layer()->index() ||
                           (l->layer() == grid->layer() && l->layer()->children().indexOf(l) > l->layer()->children().indexOf(
                                                                                                   const_cast<QCPGrid*>(grid)));
        QVERIFY2(above, qPrintable(QStringLiteral("marker on layer %1, grid on %2").arg(l->layer()->name(), grid->layer()->name())));
      }
    }
    QCOMPARE(lines, 6);  // three controllers, two panels
    QCOMPARE(labels.size(), std::size_t{2});
    QStringList texts{labels[0]->text(), labels[1]->text()};
    texts.sort();
    QCOMPARE(texts, (QStringList{QStringLiteral("f_c 150 Hz"), QStringLiteral("f_c 200 Hz")}));
    QVERIFY(labels[0]->position->coords().y() != labels[1]->position->coords().y());
  }
}

// The labels of the bands where a loop resets (or a HIGS switches) more than twice per period lie
// whole inside the S plot, one below the other: in the window's narrow plot, where the HIGS
// design's longest label, read from its band, would run past the right edge, and in the report's
// wide and short one, where 7.5 % of the plot's height is less than a line.
void FiguresTest::resetBandLabelsStayInsideThePlot() {
  const Design design =
      readDesignFile((sourceDir() + QStringLiteral("/resources/examples/higs_design.json")).toStdString()).design;
  std::shared_ptr<const StudyResult> study;
  FigureData fd = figureStudy(design, study);
  for (const bool compact : {true, false}) {
    fd.compact = compact;
    QCustomPlot plot;
    plot.resize(compact ? 250 : 1000, compact ? 420 : 300);
    buildFigure(FigureKind::Sensitivity, plot, fd);
    plot.show();
    QVERIFY(QTest::qWaitForWindowExposed(&plot));
    plot.replot();
    std::vector<QRectF> placed;
    for (int i = 0; i < plot.itemCount(); ++i) {
      auto* t = qobject_cast<QCPItemText*>(plot.item(i));
      if (!t || !QString(t->text()).replace(QLatin1Char('\n'), QLatin1Char(' ')).contains(QStringLiteral("period")))
        continue;
      const QRect area = t->clipAxisRect()->rect();
      const QSize size = QFontMetrics(t->font()).size(0, t->text());
      const int width = size.width() + t->padding().left() + t->padding().right();
      const double x = t->position->pixelPosition().x();
      const double left = t->positionAlignment() & Qt::AlignRight ? x - width : x;
      const double top = t->positionAlignment() & Qt::AlignBottom ? t->position->pixelPosition().y() - size.height()
                                                                  : t->position->pixelPosition().y();
      const QRectF box(left, top, width, size.height());
      for (const QRectF& other : placed)
        QVERIFY2(!box.adjusted(0, 1, 0, -1).intersects(other), qPrintable(QStringLiteral("'%1' overlaps a label").arg(t->text())));
      placed.push_back(box);
      QVERIFY2(left >= area.left() - 1 && left + width <= area.right() + 1,
               qPrintable(QStringLiteral("'%1': %2 to %3 px in %4 to %5")
                              .arg(t->text())
                              .arg(left)
                              .arg(left + width)
                              .arg(area.left())
                              .arg(area.right())));
    }
    QVERIFY2(placed.size() >= 3, qPrintable(QString::number(placed.size())));  // A, B and the HIGS lead
  }
}

#include "figures_test.moc"
