// SPDX-License-Identifier: GPL-3.0-or-later
#include "window/landscape_pane.hpp"

#include <QComboBox>
#include <QGuiApplication>
#include <QOpenGLContext>
#include <QHBoxLayout>
#include <QLabel>
#include <QProgressBar>
#include <QVBoxLayout>
#include <algorithm>
#include <cmath>
#include <limits>

#include "resetlab/study/design_landscape.hpp"
#include "figures/figure_helpers.hpp"
#include "landscape/landscape_widget.hpp"
#include "window/document.hpp"
#include "window/session.hpp"

namespace resetlab::ui {

namespace {
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
}

LandscapePane::LandscapePane(Session* session, QWidget* parent)
    : QWidget(parent),
      session_(session),
      controllerCombo_(new QComboBox(this)),
      meritCombo_(new QComboBox(this)),
      status_(new QLabel(this)),
      progress_(new QProgressBar(this)),
      placeholder_(new QLabel(tr("The design landscape appears here."), this)) {
  auto* layout = new QVBoxLayout(this);
  auto* bar = new QHBoxLayout;
  bar->addWidget(new QLabel(tr("Controller:"), this));
  bar->addWidget(controllerCombo_);
  bar->addSpacing(12);
  bar->addWidget(new QLabel(tr("Show:"), this));
  meritCombo_->addItem(tr("Phase margin [°]"));
  meritCombo_->addItem(tr("RMS tracking error [nm]"));
  bar->addWidget(meritCombo_);
  bar->addSpacing(12);
  bar->addWidget(status_, 1);
  progress_->setMaximumWidth(200);
  progress_->setVisible(false);
  bar->addWidget(progress_);
  layout->addLayout(bar);
  placeholder_->setAlignment(Qt::AlignCenter);
  placeholder_->setWordWrap(true);
  layout->addWidget(placeholder_, 1);
  controllerCombo_->setToolTip(tr("The Reset PID whose (γ, α) landscape is swept: every point is tuned at its "
                                  "crossover with its Kp rule."));
  meritCombo_->setToolTip(tr("Phase margin of the DF loop, or RMS tracking error of the sampled loop on the "
                             "triangular reference. Grey floor patches: no crossover, no tuning or a diverged "
                             "simulation there."));
  connect(meritCombo_, &QComboBox::currentIndexChanged, this, [this] { rebuild(); });
  connect(controllerCombo_, &QComboBox::currentIndexChanged, this, [this] {
    if (!updating_) session_->setLandscapeController(controller());
  });
  connect(session_, &Session::designChanged, this, [this] { setDesign(session_->document()->design()); });
  connect(session_, &Session::landscapeComputing, this, &LandscapePane::setComputing);
  connect(session_, &Session::landscapeShown, this,
          [this](const std::shared_ptr<const DesignLandscape>& landscape, const QString& error) {
            const LiveResult* result = session_->currentResult();
            const ControllerResult* current =
                result ? result->study->find(landscape ? landscape->controller : controller()) : nullptr;
            setLandscape(landscape, current, error);
          });
  setDesign(session_->document()->design());
}

void LandscapePane::setDesign(const Design& design) {
  QStringList names;
  for (const ControllerSpec& c : design.controllers)
    if (hasLandscape(c)) names << controllerLabel(c);
  updating_ = true;
  if (names != listed_ || names.isEmpty()) {  // relisted only when the Reset PIDs change (every edit calls this)
    listed_ = names;
    controllerCombo_->clear();
    for (const ControllerSpec& c : design.controllers)
      if (hasLandscape(c))
        controllerCombo_->addItem(controllerLabel(c), QString::fromStdString(c.name));
    if (controllerCombo_->count() == 0) status_->setText(tr("The design has no Reset PID."));
  }
  controllerCombo_->setCurrentIndex(
      std::max(0, controllerCombo_->findData(QString::fromStdString(session_->landscapeController()))));
  updating_ = false;
}

std::string LandscapePane::controller() const { return controllerCombo_->currentData().toString().toStdString(); }

void LandscapePane::setComputing(int finished, int total) {
  progress_->setVisible(true);
  progress_->setRange(0, total);
  progress_->setValue(finished);
  status_->setText(tr("Sweeping the (γ, α) grid…"));
}

void LandscapePane::setLandscape(const std::shared_ptr<const DesignLandscape>& landscape,
                                 const ControllerResult* current, const QString& error) {
  progress_->setVisible(false);
  landscape_ = error.isEmpty() ? landscape : nullptr;
  markerPm_ = current && current->metrics.phaseMarginDeg ? *current->metrics.phaseMarginDeg : kNaN;
  markerRms_ = current && current->tracking ? current->tracking->rms * 1e9 : kNaN;
  if (!error.isEmpty()) {
    status_->setText(error);
    showGrid(LandscapeGrid{});
    return;
  }
  rebuild();
}

void LandscapePane::showEvent(QShowEvent* event) {
  QWidget::showEvent(event);
  ensureSurface();
  session_->setLandscapeVisible(true);
}

void LandscapePane::hideEvent(QHideEvent* event) {
  QWidget::hideEvent(event);
  session_->setLandscapeVisible(false);
}

// A QOpenGLWidget turns its window into an OpenGL-composited one, which platforms without OpenGL
// (offscreen, minimal) cannot flush: the view is made only when it is first shown, and only there.
void LandscapePane::ensureSurface() {
  if (surface_) return;
  const QString platform = QGuiApplication::platformName();
  QOpenGLContext probe;
  if (platform == QStringLiteral("offscreen") || platform == QStringLiteral("minimal") || !probe.create()) {
    placeholder_->setText(tr("The 3-D design landscape needs OpenGL, which the \"%1\" platform does not "
                             "provide. The report renders it without a display: resetlab report -o out.pdf")
                              .arg(platform));
    return;
  }
  surface_ = new LandscapeWidget(this);
  surface_->setToolTip(tr("Drag to rotate, wheel to zoom, double-click to reset the view. The marker is the "
                          "current design."));
  layout()->replaceWidget(placeholder_, surface_);
  placeholder_->hide();
  if (hasPendingGrid_) surface_->setGrid(pendingGrid_);
}

void LandscapePane::showGrid(const LandscapeGrid& grid) {
  pendingGrid_ = grid;
  hasPendingGrid_ = true;
  if (surface_) surface_->setGrid(grid);
}

void LandscapePane::rebuild() {
  if (!landscape_) return;
  const bool pm = meritCombo_->currentIndex() == 0;
  LandscapeGrid grid;
  grid.xs = landscape_->gamma;
  grid.ys = landscape_->alpha;
  if (pm) {
    grid.z = landscape_->phaseMarginDeg;
  } else {
    grid.z = landscape_->trackingRms;
    for (double& v : grid.z) v *= 1e9;
  }
  grid.xLabel = "γ";
  grid.yLabel = "α";
  grid.zLabel = pm ? "phase margin [°]" : "RMS tracking [nm]";
  grid.hasMarker = true;
  grid.markerX = landscape_->designGamma;
  grid.markerY = landscape_->designAlpha;
  grid.markerZ = pm ? markerPm_ : markerRms_;
  showGrid(grid);
  int infeasible = 0;
  for (double v : grid.z)
    if (!std::isfinite(v)) ++infeasible;
  status_->setText(tr("%1 × %2 points at ω_c = 2π·%3 Hz%4")
                       .arg(grid.xs.size())
                       .arg(grid.ys.size())
                       .arg(landscape_->crossover / (2 * 3.141592653589793), 0, 'f', 1)
                       .arg(infeasible ? tr(", %1 infeasible (grey)").arg(infeasible) : QString()));
}

}  // namespace resetlab::ui
