// SPDX-License-Identifier: GPL-3.0-or-later
#include "window/main_window.hpp"

#include <QDockWidget>
#include <QHeaderView>
#include <QLabel>
#include <QMenuBar>
#include <QProgressBar>
#include <QScreen>
#include <QScrollArea>
#include <QScrollBar>
#include <QStatusBar>
#include <QTabWidget>
#include <QTableView>
#include <QVBoxLayout>
#include <algorithm>
#include <cmath>

#include "figures/figure_helpers.hpp"
#include "window/autosave.hpp"
#include "window/controller_actions.hpp"
#include "window/document.hpp"
#include "window/landscape_pane.hpp"
#include "window/metrics_model.hpp"
#include "window/status_text.hpp"
#include "window/parameter_panel.hpp"
#include "window/plot_pane.hpp"
#include "window/plot_view.hpp"
#include "window/tour_panel.hpp"
#include "window/recompute_engine.hpp"

namespace resetlab::ui {

namespace {
// FigureData::shown treats an empty list as "all": this name matches no controller.
const std::string kNoController = "(none)";
// The widest the metrics table grows, as a share of the screen's width: 1800 px give 720, room
// for the paper's three controllers.
constexpr double kMetricsScreenShare = 0.4;
}  // namespace

MainWindow::MainWindow(QWidget* parent)
    : QMainWindow(parent),
      document_(new Document(this)),
      engine_(new RecomputeEngine(this)),
      panel_(new ParameterPanel),
      plots_(new PlotPane),
      landscape_(new LandscapePane),
      stageView_(new PlotView(FigureKind::Stage)),
      tabs_(new QTabWidget(this)),
      metrics_(new MetricsModel(this)),
      status_(new StatusText(this)),
      progress_(new QProgressBar(this)),
      autosave_(new Autosave(document_, this)) {
  setObjectName(QStringLiteral("ResetLabMainWindow"));
  reportError_ = [this](const QString& title, const QString& text) { QMessageBox::critical(this, title, text); };
  savePrompt_ = [this] {
    return QMessageBox::warning(this, tr("Unsaved changes"), tr("The design has unsaved changes. Save them?"),
                                QMessageBox::Save | QMessageBox::Discard | QMessageBox::Cancel, QMessageBox::Save);
  };

  tabs_->addTab(plots_, tr("Plots"));
  tabs_->addTab(stageView_, tr("Stage"));
  tabs_->setTabToolTip(1, tr("The stage the design is analysed on: the model, or the measured FRF's points with the "
                             "mass-spring-damper fitted to them for the time domain, and the band the fit weighs."));
  tabs_->addTab(landscape_, tr("Design landscape"));
  tabs_->setTabToolTip(2, tr("Phase margin or RMS tracking error of a Reset PID over (γ, α), as a 3-D surface."));
  setCentralWidget(tabs_);

  auto* scroll = new QScrollArea;
  scroll->setWidget(panel_);
  scroll->setWidgetResizable(true);
  scroll->setHorizontalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
  scroll->setMinimumWidth(panel_->sizeHint().width() + 24);
  auto* parameters = new QDockWidget(tr("Parameters"), this);
  parameters->setObjectName(QStringLiteral("parametersDock"));
  parameters->setWidget(scroll);
  addDockWidget(Qt::LeftDockWidgetArea, parameters);
  plots_->setSideWidget(buildMetricsPanel());

  tour_ = new TourPanel(this);
  auto* tourDock = new QDockWidget(tr("Tour of reset control"), this);
  tourDock->setObjectName(QStringLiteral("tourDock"));
  tourDock->setWidget(tour_);
  // Beside the parameters, as a tab of their dock: the window keeps its width, and a student
  // switches to Parameters to move a slider (or lets "Show me" make the edit).
  addDockWidget(Qt::LeftDockWidgetArea, tourDock);
  tabifyDockWidget(parameters, tourDock);
  tourDock->hide();
  connect(tour_, &TourPanel::stepShown, tourDock, [tourDock] {
    tourDock->show();
    tourDock->raise();
  });
  connect(tour_, &TourPanel::ended, tourDock, &QDockWidget::hide);
  tourDock->installEventFilter(tour_);  // closing the dock ends the tour

  progress_->setMaximumWidth(220);
  progress_->setFormat(tr("identification %v/%m"));
  progress_->setToolTip(tr("Closed-loop identification of S and T: a sine injected at the sensor of the sampled "
                           "loop, one frequency at a time; the points appear in the S/T plot as they finish."));
  progress_->setVisible(false);
  statusBar()->addWidget(status_, 1);
  statusBar()->addPermanentWidget(progress_);
  plots_->setErrorReporter([this](const QString& text) { reportError(tr("Export failed"), text); });

  buildMenus();
  auto* controllers = new ControllerActions(
      document_, panel_, [this](const QString& title, const QString& text) { reportError(title, text); }, this);
  controllers->addMenuTo(menuBar());

  connect(document_, &Document::changed, this, &MainWindow::onDocumentChanged);
  connect(document_, &Document::modifiedChanged, this, &QWidget::setWindowModified);
  connect(document_, &Document::filePathChanged, this, &MainWindow::updateTitle);
  connect(panel_, &ParameterPanel::edited, this,
          [this](const ParameterKey& key, const ParameterValue& value) { document_->edit(key, value); });
  connect(panel_, &ParameterPanel::editFinished, document_, &Document::endEditGroup);
  connect(panel_, &ParameterPanel::shownChanged, this, &MainWindow::onShownChanged);
  connect(engine_, &RecomputeEngine::fastReady, this, &MainWindow::onFastResult);
  connect(plots_, &PlotPane::allPainted, this, [this] {
    if (current_) engine_->markPainted(current_->generation);
  });
  connect(engine_, &RecomputeEngine::identificationPoint, this, &MainWindow::onIdentificationPoint);
  connect(engine_, &RecomputeEngine::identificationProgress, this, [this](quint64, int done, int total) {
    progress_->setRange(0, total);
    progress_->setValue(done);
    progress_->setVisible(done < total);
  });
  connect(engine_, &RecomputeEngine::identificationFailed, this,
          [this](quint64, const QString& message) { status_->setText(tr("Identification: %1").arg(message)); });
  connect(engine_, &RecomputeEngine::landscapeProgress, this,
          [this](quint64, int done, int total) { landscape_->setComputing(done, total); });
  connect(engine_, &RecomputeEngine::landscapeReady, this,
          [this](quint64 generation, const std::shared_ptr<const DesignLandscape>& l, const QString& error) {
            if (!current_ || current_->generation != generation) return;
            landscape_->setLandscape(l, current_->study->find(landscape_->controller()), error);
          });
  connect(engine_, &RecomputeEngine::finished, this, [this] {
    progress_->setVisible(false);
    for (const auto& [name, points] : figures_.identified)
      if (mostResetsShown_.count(name)) metrics_->setResetCounts(name, points.hz, points.resetsPerPeriod);
  });
  connect(landscape_, &LandscapePane::controllerChanged, this, [this] {
    landscapeRequestedFor_ = 0;
    requestLandscapeIfVisible();
  });
  connect(tabs_, &QTabWidget::currentChanged, this, [this] {
    requestLandscapeIfVisible();
    showStageIfVisible();
  });
  connect(panel_, &ParameterPanel::stageBasisChosen, this, [this](bool measured) {
    if (!useMeasuredStage(measured)) panel_->setDesign(document_->design());  // back to what the design says
  });
  connect(panel_, &ParameterPanel::importFrfRequested, this, &MainWindow::importFrf);
  stageView_->setErrorReporter([this](const QString& text) { reportError(tr("Export failed"), text); });

  const QRect screenArea = screen() ? screen()->availableGeometry() : QRect(0, 0, 1600, 1000);
  resize(std::min(1600, screenArea.width()), std::min(1000, screenArea.height()));
  onDocumentChanged();
  updateTitle();
}

MainWindow::~MainWindow() = default;

QWidget* MainWindow::buildMetricsPanel() {
  auto* box = new QWidget;
  auto* layout = new QVBoxLayout(box);
  layout->setContentsMargins(2, 2, 2, 2);
  layout->setSpacing(2);
  auto* title = new QLabel(tr("Metrics"), box);
  QFont bold = title->font();
  bold.setBold(true);
  title->setFont(bold);
  layout->addWidget(title);
  metricsView_ = new QTableView(box);
  metricsView_->setModel(metrics_);
  metricsView_->verticalHeader()->setVisible(false);
  metricsView_->verticalHeader()->setDefaultSectionSize(metricsView_->fontMetrics().height() + 6);
  metricsView_->setSelectionMode(QAbstractItemView::NoSelection);
  metricsView_->setAlternatingRowColors(true);
  // Column widths only ever grow, so new values do not resize the figures next to the table.
  metricsView_->horizontalHeader()->setSectionResizeMode(QHeaderView::Interactive);
  connect(metrics_, &QAbstractItemModel::modelReset, this, [this] { fitMetricsColumns(0, metrics_->columnCount() - 1); });
  connect(metrics_, &QAbstractItemModel::dataChanged, this,
          [this](const QModelIndex& from, const QModelIndex& to) { fitMetricsColumns(from.column(), to.column()); });
  layout->addWidget(metricsView_);
  // The notes scroll rather than grow, so their length never moves the figures.
  problems_ = new QLabel;
  problems_->setWordWrap(true);
  problems_->setAlignment(Qt::AlignLeft | Qt::AlignTop);
  problems_->setTextInteractionFlags(Qt::TextSelectableByMouse);
  problems_->setStyleSheet(QStringLiteral("color: #b03020;"));
  auto* notes = new QScrollArea(box);
  notes->setWidget(problems_);
  notes->setWidgetResizable(true);
  notes->setFrameShape(QFrame::NoFrame);
  notes->setHorizontalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
  notes->setMinimumHeight(0);
  layout->addWidget(notes, 1);
  return box;
}

void MainWindow::setIdentificationEnabled(bool enabled) {
  identificationEnabled_ = enabled;
  engine_->setStreaming(enabled, tabs_->currentWidget() == landscape_);
  onDocumentChanged();  // the design on screen, with or without its sweep
}

bool MainWindow::isUpToDate() const { return current_ && current_->generation == engine_->latestGeneration(); }

void MainWindow::fitMetricsColumns(int first, int last) {
  QHeaderView* header = metricsView_->horizontalHeader();
  const QFontMetrics fm = metricsView_->fontMetrics();
  const int deltaWidth = std::max(fm.horizontalAdvance(QStringLiteral("▼0.055")), fm.horizontalAdvance(QStringLiteral("▼1.3e-5"))) + 12;
  for (int c = first; c <= last; ++c) {
    const bool delta = c > 0 && c % 2 == 0;
    const int wanted = delta ? deltaWidth
                             : std::max(static_cast<QAbstractItemView*>(metricsView_)->sizeHintForColumn(c), header->sectionSizeHint(c)) + 8;
    if (static_cast<std::size_t>(c) >= columnWidths_.size()) columnWidths_.resize(static_cast<std::size_t>(c) + 1, 0);
    int& width = columnWidths_[static_cast<std::size_t>(c)];
    width = std::max(width, wanted);
    header->resizeSection(c, width);
  }
  // As wide as its columns, up to a share of the screen: a design with many controllers scrolls
  // the table instead of pushing the window past the screen's edge.
  const int frame = 2 * metricsView_->frameWidth();
  const int content = header->length() + frame;
  const int cap = static_cast<int>(kMetricsScreenShare * metricsView_->screen()->availableGeometry().width());
  const int width = std::min(content, cap);
  if (width > metricsView_->minimumWidth()) metricsView_->setMinimumWidth(width);
  const bool scrolls = content > metricsView_->minimumWidth();
  metricsView_->setHorizontalScrollBarPolicy(scrolls ? Qt::ScrollBarAlwaysOn : Qt::ScrollBarAlwaysOff);
  const int scrollBar = scrolls ? metricsView_->horizontalScrollBar()->sizeHint().height() : 0;
  const int headerHeight = std::max(header->height(), header->sizeHint().height());
  metricsView_->setFixedHeight(headerHeight + metricsView_->verticalHeader()->length() + frame + scrollBar);
}

QString MainWindow::statusText() const { return status_->text(); }

QString MainWindow::problemsText() const { return problems_->text(); }

void MainWindow::setErrorReporter(ErrorReporter reporter) { reportError_ = std::move(reporter); }

void MainWindow::reportError(const QString& title, const QString& text) {
  status_->setText(text);
  if (reportError_) reportError_(title, text);
}

void MainWindow::onDocumentChanged() {
  const Design& design = document_->design();
  panel_->setDesign(design);
  landscape_->setDesign(design);
  engine_->setLandscapeController(landscape_->controller());
  engine_->setStreaming(identificationEnabled_, tabs_->currentWidget() == landscape_);
  engine_->schedule(design, document_->editSerial());
  status_->setText(tr("Computing…"));
}

void MainWindow::onFastResult(const std::shared_ptr<const LiveResult>& result) {
  const bool newStep = result->editSerial != shownSerial_;
  shownSerial_ = result->editSerial;
  current_ = result;
  divergedPoints_ = 0;
  mostResetsShown_.clear();
  std::vector<std::string> shown = panel_->shownControllers();
  if (shown.empty()) shown.push_back(kNoController);
  std::shared_ptr<const CandidateOverlay> candidate = std::move(figures_.candidate);
  std::vector<TourHighlight> highlights = std::move(figures_.highlights);
  figures_ = FigureData{};
  figures_.candidate = std::move(candidate);
  figures_.highlights = std::move(highlights);
  figures_.study = result->study.get();
  figures_.curves = result->curves;
  figures_.shown = shown;
  figures_.compact = true;
  metrics_->setShown(shown);
  panel_->setStudy(result->study, result->error ? QString::fromStdString(*result->error) : QString());
  if (result->error) {
    const QString message = QString::fromStdString(*result->error);
    plots_->showMessage(tr("This design cannot be computed:\n%1").arg(message));
    metrics_->clear();
    landscape_->setLandscape(nullptr, nullptr, tr("This design cannot be computed."));
    stageView_->showMessage(tr("This design cannot be computed:\n%1").arg(message));
    stageShownFor_ = nullptr;
  } else {
    plots_->showData(&figures_);
    stageShownFor_ = nullptr;
    showStageIfVisible();
    panel_->setStageResult(*result->study);
    metrics_->setStudy(*result->study, newStep);
  }
  showProblems(shown);

  progress_->setVisible(false);
  status_->setText(tr("Tuned, analysed and simulated in %1 ms").arg(result->computeMs, 0, 'f', 1));
  landscapeRequestedFor_ = tabs_->currentWidget() == landscape_ ? result->generation : 0;
  Q_EMIT resultShown(result->generation);
}

void MainWindow::onIdentificationPoint(quint64 generation, const QString& controller, const IdentificationPoint& p) {
  if (!current_ || current_->generation != generation) return;
  if (p.diverged || !std::isfinite(p.sensitivity.real()) || !std::isfinite(p.complementary.real())) {
    ++divergedPoints_;
    status_->setText(tr("%n identification point(s) diverged and are not shown", nullptr, divergedPoints_));
    return;
  }
  const std::string name = controller.toStdString();
  IdentifiedPoints& points = figures_.identified[name];
  points.insert(p);
  // The metrics row follows the sweep when its number changes (a table repaint per point would
  // slow the plots streaming beside it); the sweep's end writes the bands into its tooltip.
  if (const ControllerResult* c = current_->study->find(name); c && c->controller.resetElement) {
    int& shown = mostResetsShown_[name];
    if (p.resetsPerPeriod > shown) {
      shown = p.resetsPerPeriod;
      metrics_->setResetCounts(name, points.hz, points.resetsPerPeriod);
    }
  }
  plots_->identifiedPointsAdded();
}

void MainWindow::onShownChanged() {
  if (!current_) return;
  std::vector<std::string> shown = panel_->shownControllers();
  if (shown.empty()) shown.push_back(kNoController);
  metrics_->setShown(shown);
  figures_.shown = shown;
  showProblems(shown);
  if (!current_->error) {
    plots_->showData(&figures_);
    stageShownFor_ = nullptr;
    showStageIfVisible();
  }
}

void MainWindow::showProblems(const std::vector<std::string>& shown) {
  QStringList problems;
  const auto isShown = [&](const ControllerResult& c) {
    return std::find(shown.begin(), shown.end(), c.spec.name) != shown.end();
  };
  if (current_->error) {
    problems << QString::fromStdString(*current_->error);
  } else {
    const StudyResult& study = *current_->study;
    if (study.stageError) problems << QString::fromStdString(*study.stageError);
    for (const ControllerResult& c : study.controllers) {
      if (!isShown(c)) continue;  // what the plots and the metrics do not show, the notes do not either
      if (c.error) problems << tr("%1 cannot be computed: %2").arg(controllerLabel(c), QString::fromStdString(*c.error));
      if (c.timeDomainError) problems << QString::fromStdString(*c.timeDomainError);
      if (c.ok() && !c.stability.baseLinearStable && c.controller.resetElement)
        problems << tr("%1: the base linear loop (γ = 1) is unstable, so H_β cannot certify it; the sampled "
                       "simulations are the evidence of stability.")
                        .arg(controllerLabel(c));
    }
  }
  problems_->setText(problems.join(QLatin1Char('\n')));
}

void MainWindow::showCandidate(std::shared_ptr<const CandidateOverlay> candidate) {
  figures_.candidate = std::move(candidate);
  if (current_ && !current_->error) plots_->showData(&figures_);
}

void MainWindow::setTourHighlights(std::vector<TourHighlight> highlights, const std::vector<std::string>& figures) {
  figures_.highlights = std::move(highlights);
  for (PlotView* v : plots_->views())
    v->setHighlighted(std::find(figures.begin(), figures.end(), figureFileStem(v->kind()).toStdString()) != figures.end());
  if (current_ && !current_->error) plots_->showData(&figures_);
}

void MainWindow::showStageIfVisible() {
  if (tabs_->currentWidget() != stageView_ || !current_ || current_->error) return;
  if (stageShownFor_ == current_->study.get()) return;
  stageShownFor_ = current_->study.get();
  stageView_->showData(figures_);
}

void MainWindow::requestLandscapeIfVisible() {
  const bool visible = tabs_->currentWidget() == landscape_;
  engine_->setStreaming(identificationEnabled_, visible);
  engine_->setLandscapeController(landscape_->controller());
  if (!visible || !current_ || current_->error || landscapeRequestedFor_ == current_->generation) return;
  landscapeRequestedFor_ = current_->generation;
  landscape_->setComputing(0, 1);
  engine_->scheduleLandscape(current_);
}

}  // namespace resetlab::ui
