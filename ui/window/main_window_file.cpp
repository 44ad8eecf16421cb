// SPDX-License-Identifier: GPL-3.0-or-later
// MainWindow: menus and file handling (New, Open, Save, Save As, recent files, autosave recovery,
// import of a measured FRF, export of the report, the unsaved-changes prompt on close).
#include <QAction>
#include <QCloseEvent>
#include <QDockWidget>
#include <QFileDialog>
#include <QFileInfo>
#include <QKeySequence>
#include <QLabel>
#include <QMenuBar>
#include <QSettings>
#include <QUndoStack>
#include <exception>

#include "builtin_resources.hpp"
#include "resetlab/design/design_io.hpp"
#include "resetlab/plant/measured_frf.hpp"
#include "resetlab/tour/tour.hpp"
#include "window/autosave.hpp"
#include "window/document.hpp"
#include "window/example_menu.hpp"
#include "window/export_dialog.hpp"
#include "window/main_window.hpp"
#include "window/optimise_dialog.hpp"
#include "window/plot_pane.hpp"
#include "window/recent_files.hpp"
#include "window/report_export.hpp"
#include "window/session.hpp"
#include "window/stage_pane.hpp"
#include "window/status_text.hpp"
#include "window/tour_panel.hpp"

namespace resetlab::ui {

namespace {
const QString kFileFilter = QStringLiteral("ResetLab designs (*.json);;All files (*)");
}

void MainWindow::buildMenus() {
  QMenu* file = menuBar()->addMenu(tr("&File"));
  file->addAction(tr("&New"), QKeySequence::New, this, &MainWindow::newDesign)
      ->setStatusTip(tr("Start from the paper's design (PID, Reset PID A and B on the fitted stage)."));
  file->addAction(tr("&Open…"), QKeySequence::Open, this, &MainWindow::open);
  addExampleActions(*file->addMenu(tr("Open E&xample")), [this](const QString& example) {
    if (maybeSave()) openExample(example);
  });
  QMenu* recentMenu = file->addMenu(tr("Open &Recent"));
  recent_ = new RecentFiles(recentMenu, this);
  connect(recent_, &RecentFiles::openRequested, this, [this](const QString& path) {
    if (maybeSave()) openFile(path);
  });
  file->addAction(tr("&Save"), QKeySequence::Save, this, &MainWindow::save);
  file->addAction(tr("Save &As…"), QKeySequence::SaveAs, this, &MainWindow::saveAs);
  file->addSeparator();
  file->addAction(tr("&Import measured FRF…"), this, &MainWindow::importFrf)
      ->setStatusTip(tr("Analyse the design on a measured stage FRF (CSV hz,re,im or hz,mag_db,phase_deg); the time "
                        "domain simulates a mass-spring-damper fitted to it."));
  file->addSeparator();
  file->addAction(tr("Export &report…"), this, &MainWindow::exportReport)
      ->setStatusTip(tr("Write the report of the current design (every figure, the metrics, stability and the "
                        "design landscape) as a PDF, or its summary page as a PNG."));
  file->addAction(tr("Export &controller…"), this,
                  [this] { exportControllerWithDialog(this, session_->document()->design(), session_->document()->filePath()); })
      ->setStatusTip(tr("Write a controller as C99 or JSON for the rig, exactly as the simulation runs it."));
  file->addSeparator();
  file->addAction(tr("&Quit"), QKeySequence::Quit, this, &QWidget::close);

  QMenu* edit = menuBar()->addMenu(tr("&Edit"));
  QUndoStack* history = session_->document()->undoStack();
  QAction* undo = history->createUndoAction(this, tr("&Undo"));
  undo->setShortcut(QKeySequence::Undo);
  QAction* redo = history->createRedoAction(this, tr("&Redo"));
  redo->setShortcuts({QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_Z), QKeySequence(QKeySequence::Redo)});
  edit->addAction(undo);
  edit->addAction(redo);

  QMenu* design = menuBar()->addMenu(tr("&Design"));
  design->addAction(tr("&Optimise…"), this, [this] { openOptimiseDialog(*session_, this); })
      ->setStatusTip(tr("Search a controller's parameters for the lowest tracking or precision error on the sampled loop"));

  QMenu* view = menuBar()->addMenu(tr("&View"));
  view->addAction(tr("Reset all plot views"), plots_, &PlotPane::resetViews);
  QAction* identify = view->addAction(tr("Identify S and T after each edit"));
  identify->setCheckable(true);
  identify->setChecked(session_->identificationEnabled());
  identify->setStatusTip(tr("Simulate the closed-loop identification (sine injected at the sensor) after each "
                            "edit and show its points in the S/T plot."));
  connect(identify, &QAction::toggled, session_, &Session::setIdentificationEnabled);
  view->addSeparator();
  for (QDockWidget* dock : findChildren<QDockWidget*>())
    if (dock->objectName() != QLatin1String("tourDock")) view->addAction(dock->toggleViewAction());

  QMenu* help = menuBar()->addMenu(tr("&Help"));
  help->addAction(tr("&Tour of reset control"), this, [this] { startTour(); })
      ->setStatusTip(tr("Nine steps through the paper's argument on the live model; your design comes back at the end."));
  help->addAction(tr("Tour from &file…"), this, [this] {
        const QString path = QFileDialog::getOpenFileName(this, tr("Open tour"), QString(), tr("ResetLab tours (*.json);;All files (*)"));
        if (!path.isEmpty()) startTour(path);
      })
      ->setStatusTip(tr("Run a tour written in the resetlab.tour/1 format (resources/tour/README.md)."));
}

bool MainWindow::startTour(const QString& path) {
  try {
    tour_->start(path.isEmpty() ? builtinTour() : loadTour(path.toStdString()));
  } catch (const std::exception& e) {
    reportError(tr("Cannot start the tour"), tr("The tour was not started; the design is unchanged.\n\n%1").arg(QString::fromStdString(e.what())));
    return false;
  }
  return true;
}

void MainWindow::updateTitle() {
  const QString path = document()->filePath();
  const QString name = path.isEmpty() ? tr("Untitled") : QFileInfo(path).fileName();
  setWindowTitle(tr("%1[*] — ResetLab").arg(name));
  setWindowModified(document()->isModified());
}

void MainWindow::newDesign() {
  if (!maybeSave()) return;
  document()->reset(paperDesign(), QString());
  updateTitle();
}

void MainWindow::open() {
  if (!maybeSave()) return;
  const QString start = document()->filePath().isEmpty() ? QString() : QFileInfo(document()->filePath()).absolutePath();
  const QString path = QFileDialog::getOpenFileName(this, tr("Open design"), start, kFileFilter);
  if (!path.isEmpty()) openFile(path);
}

bool MainWindow::openFile(const QString& path) {
  QString error;
  if (!document()->open(path, &error)) {
    reportError(tr("Cannot open design"), tr("%1 was not opened; the current design is unchanged.\n\n%2")
                                              .arg(QFileInfo(path).fileName(), error));
    return false;
  }
  recent_->add(path);
  updateTitle();
  return true;
}

bool MainWindow::openExample(const QString& name) {
  try {
    document()->reset(loadBuiltinExample(name), QString());
  } catch (const std::exception& e) {
    reportError(tr("Cannot open example"), tr("The current design is unchanged.\n\n%1").arg(QString::fromStdString(e.what())));
    return false;
  }
  updateTitle();
  return true;
}

void MainWindow::importFrf() {
  const QString start = document()->filePath().isEmpty() ? QString() : QFileInfo(document()->filePath()).absolutePath();
  const QString path = QFileDialog::getOpenFileName(this, tr("Import measured FRF"), start,
                                                    tr("Frequency responses (*.csv *.txt);;All files (*)"));
  if (!path.isEmpty()) importFrfFile(path);
}

bool MainWindow::importFrfFile(const QString& path) {
  std::shared_ptr<const MeasuredFrf> frf;
  const std::string file = QFileInfo(path).absoluteFilePath().toStdString();
  try {
    frf = std::make_shared<const MeasuredFrf>(loadFrfCsv(file));
  } catch (const std::exception& e) {
    reportError(tr("Cannot import FRF"), tr("%1 was not imported; the design is unchanged.\n\n%2")
                                             .arg(QFileInfo(path).fileName(), QString::fromStdString(e.what())));
    return false;
  }
  document()->replace(withMeasuredStage(document()->design(), std::move(frf), file),
                     tr("Import measured FRF %1").arg(QFileInfo(path).fileName()));
  tabs_->setCurrentWidget(stage_);
  return true;
}

bool MainWindow::useMeasuredStage(bool measured) {
  const Design& design = document()->design();
  if ((design.plant.kind == PlantKind::MeasuredFrf) == measured) return true;
  const LiveResult* shown = session_->currentResult();
  const MassSpringDamperFit* fit =
      shown && shown->study && shown->study->design.plant.frf == design.plant.frf && shown->study->fit
          ? &*shown->study->fit
          : nullptr;
  try {
    const Design after = withStageOn(design, measured, fit);
    document()->replace(after, measured ? tr("Analyse on the measured FRF") : tr("Analyse on the fitted model"));
  } catch (const std::exception& e) {
    reportError(tr("Cannot switch the stage"), QString::fromStdString(e.what()));
    return false;
  }
  return true;
}

bool MainWindow::save() {
  if (document()->filePath().isEmpty()) return saveAs();
  return saveFile(document()->filePath());
}

bool MainWindow::saveAs() {
  QString path = QFileDialog::getSaveFileName(this, tr("Save design"),
                                              document()->filePath().isEmpty() ? tr("design.json") : document()->filePath(),
                                              kFileFilter);
  if (path.isEmpty()) return false;
  if (QFileInfo(path).suffix().isEmpty()) path += QStringLiteral(".json");
  return saveFile(path);
}

bool MainWindow::saveFile(const QString& path) {
  QString error;
  if (!document()->save(path, &error)) {
    reportError(tr("Cannot save design"), tr("The design was not saved; the previous file is untouched.\n\n%1").arg(error));
    return false;
  }
  recent_->add(path);
  session_->autosave()->saveNow();  // nothing unsaved: removes the autosave
  updateTitle();
  return true;
}

void MainWindow::exportReport() {
  const QString base = document()->filePath().isEmpty() ? tr("resetlab-report")
                                                       : QFileInfo(document()->filePath()).completeBaseName() + tr("-report");
  QString path = QFileDialog::getSaveFileName(this, tr("Export report"), base + QStringLiteral(".pdf"),
                                              tr("PDF report (*.pdf);;PNG summary page (*.png)"));
  if (path.isEmpty()) return;
  if (QFileInfo(path).suffix().isEmpty()) path += QStringLiteral(".pdf");
  exportReportTo(path);
}

bool MainWindow::exportReportTo(const QString& path) {
  QString error;
  if (!export_->start(path, &error)) {
    reportError(tr("Report not written"), tr("The report could not be written to %1:\n\n%2").arg(path, error));
    return false;
  }
  status_->setText(tr("Writing the report…"));
  return true;
}

bool MainWindow::restoreAutosave(const QString& autosavePath, const QString& sourcePath) {
  try {
    document()->reset(loadDesign(autosavePath.toStdString()), sourcePath, true);
  } catch (const std::exception& e) {
    reportError(tr("Cannot restore the autosave"), QString::fromStdString(e.what()));
    return false;
  }
  updateTitle();
  return true;
}

void MainWindow::restoreLayout() {
  const QSettings settings;
  restoreGeometry(settings.value(QStringLiteral("window/geometry")).toByteArray());
  restoreState(settings.value(QStringLiteral("window/state")).toByteArray());
  if (QDockWidget* tour = findChild<QDockWidget*>(QStringLiteral("tourDock")); tour && !tour_->isRunning()) tour->hide();
}

bool MainWindow::maybeSave() {
  if (!document()->isModified()) return true;
  switch (savePrompt_ ? savePrompt_() : QMessageBox::Discard) {
    case QMessageBox::Save: return save();
    case QMessageBox::Discard: return true;
    default: return false;
  }
}

void MainWindow::closeEvent(QCloseEvent* event) {
  tour_->end();  // the user's design, not a tour step's, is the one to save
  if (!maybeSave()) {
    event->ignore();
    return;
  }
  session_->autosave()->markCleanExit();
  QSettings settings;
  settings.setValue(QStringLiteral("window/geometry"), saveGeometry());
  settings.setValue(QStringLiteral("window/state"), saveState());
  event->accept();
}

}  // namespace resetlab::ui
