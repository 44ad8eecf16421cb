// SPDX-License-Identifier: GPL-3.0-or-later
#include "window/main_window.hpp"

#include <QDockWidget>
#include <QMenuBar>
#include <QProgressBar>
#include <QScreen>
#include <QScrollArea>
#include <QStatusBar>
#include <QTabWidget>
#include <algorithm>

#include "window/controller_actions.hpp"
#include "window/document.hpp"
#include "window/landscape_pane.hpp"
#include "window/metrics_panel.hpp"
#include "window/optimise_dialog.hpp"
#include "window/parameter_panel.hpp"
#include "window/plot_pane.hpp"
#include "window/report_export.hpp"
#include "window/session.hpp"
#include "window/stage_pane.hpp"
#include "window/status_text.hpp"
#include "window/tour_panel.hpp"

namespace resetlab::ui {

MainWindow::MainWindow(QWidget* parent)
    : QMainWindow(parent),
      session_(new Session(this)),
      panel_(new ParameterPanel(session_)),
      plots_(new PlotPane(session_)),
      metrics_(new MetricsPanel(session_)),
      landscape_(new LandscapePane(session_)),
      stage_(new StagePane(session_)),
      tabs_(new QTabWidget(this)),
      tour_(new TourPanel(session_)),
      export_(new ReportExport(session_, this)),
      status_(new StatusText(this)),
      progress_(new QProgressBar(this)) {
  setObjectName(QStringLiteral("ResetLabMainWindow"));
  reportError_ = [this](const QString& title, const QString& text) { QMessageBox::critical(this, title, text); };
  savePrompt_ = [this] {
    return QMessageBox::warning(this, tr("Unsaved changes"), tr("The design has unsaved changes. Save them?"),
                                QMessageBox::Save | QMessageBox::Discard | QMessageBox::Cancel, QMessageBox::Save);
  };

  tabs_->addTab(plots_, tr("Plots"));
  tabs_->addTab(stage_, tr("Stage"));
  tabs_->setTabToolTip(1, tr("The stage the design is analysed on: the model, or the measured FRF's points with the "
                             "mass-spring-damper fitted to them for the time domain, and the band the fit weighs."));
  tabs_->addTab(landscape_, tr("Design landscape"));
  tabs_->setTabToolTip(2, tr("Phase margin or RMS tracking error of a Reset PID over (γ, α), as a 3-D surface."));
  setCentralWidget(tabs_);
  plots_->setSideWidget(metrics_);
  connect(metrics_, &MetricsPanel::tuneUnderCertificate, this, [this](const QString& controller, const QString& constraint) {
    openCertificateTuning(*session_, this, controller.toStdString(), constraint.toStdString());
  });

  auto* scroll = new QScrollArea;
  scroll->setWidget(panel_);
  scroll->setWidgetResizable(true);
  scroll->setHorizontalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
  scroll->setMinimumWidth(panel_->sizeHint().width() + 24);
  auto* parameters = new QDockWidget(tr("Parameters"), this);
  parameters->setObjectName(QStringLiteral("parametersDock"));
  parameters->setWidget(scroll);
  addDockWidget(Qt::LeftDockWidgetArea, parameters);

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

  buildStatusBar();
  const auto exportFailed = [this](const QString& text) { reportError(tr("Export failed"), text); };
  plots_->setErrorReporter(exportFailed);
  stage_->setErrorReporter(exportFailed);

  buildMenus();
  auto* controllers = new ControllerActions(
      document(), panel_, [this](const QString& title, const QString& text) { reportError(title, text); }, this);
  controllers->addMenuTo(menuBar());

  connect(document(), &Document::modifiedChanged, this, &QWidget::setWindowModified);
  connect(document(), &Document::filePathChanged, this, &MainWindow::updateTitle);
  connect(panel_, &ParameterPanel::stageBasisChosen, this, [this](bool measured) {
    if (!useMeasuredStage(measured)) panel_->setDesign(document()->design());  // back to what the design says
  });
  connect(panel_, &ParameterPanel::importFrfRequested, this, &MainWindow::importFrf);
  connect(export_, &ReportExport::finished, this, [this](ReportExport::Outcome outcome, const QString& message) {
    if (outcome == ReportExport::Outcome::Failed)
      reportError(tr("Report not written"), tr("The report was not written:\n\n%1").arg(message));
    else
      status_->setText(message);
  });

  const QRect screenArea = screen() ? screen()->availableGeometry() : QRect(0, 0, 1600, 1000);
  resize(std::min(1600, screenArea.width()), std::min(1000, screenArea.height()));
  updateTitle();
}

MainWindow::~MainWindow() = default;

void MainWindow::buildStatusBar() {
  progress_->setMaximumWidth(220);
  progress_->setFormat(tr("identification %v/%m"));
  progress_->setToolTip(tr("Closed-loop identification of S and T: a sine injected at the sensor of the sampled "
                           "loop, one frequency at a time; the points appear in the S/T plot as they finish."));
  progress_->setVisible(false);
  statusBar()->addWidget(status_, 1);
  statusBar()->addPermanentWidget(progress_);
  status_->setText(tr("Computing…"));
  connect(session_, &Session::statusMessage, status_, &StatusText::setText);
  connect(session_, &Session::resultShown, progress_, [this] { progress_->setVisible(false); });
  connect(session_, &Session::identificationProgress, progress_, [this](int done, int total) {
    progress_->setRange(0, total);
    progress_->setValue(done);
    progress_->setVisible(done < total);
  });
  connect(session_, &Session::streamingFinished, progress_, [this] { progress_->setVisible(false); });
}

Document* MainWindow::document() const { return session_->document(); }

QString MainWindow::statusText() const { return status_->text(); }

void MainWindow::setErrorReporter(ErrorReporter reporter) { reportError_ = std::move(reporter); }

void MainWindow::reportError(const QString& title, const QString& text) {
  status_->setText(text);
  if (reportError_) reportError_(title, text);
}

}  // namespace resetlab::ui
