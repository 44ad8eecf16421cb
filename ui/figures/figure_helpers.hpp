// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file figure_helpers.hpp
/// What the figure builders share beyond the look: the controllers to draw with their colours
/// and labels, Bode data of a frequency function, and the note that lists controllers that could
/// not be computed.
#include <functional>
#include <vector>

#include <QColor>
#include <QString>

#include "figures/figure_data.hpp"
#include "figures/plot_curves.hpp"
#include "figures/plot_layout.hpp"

namespace resetlab::ui {

/// A controller of the study that the figure draws.
struct ShownController {
  const ControllerResult* result = nullptr;
  QColor color;
  QString label;  ///< spec.label, or the name when the label is empty
};

/// The study's controllers that data.isShown() accepts, in design order (failed ones included).
std::vector<ShownController> shownControllers(const FigureData& data);
/// The label of a controller for legends, captions and the window's controls (labelOrName).
QString controllerLabel(const ControllerSpec& c);
QString controllerLabel(const ControllerResult& c);

/// Magnitude (dB) and continuous phase (degrees) of a response on a grid in Hz.
struct BodeData {
  std::vector<double> hz;
  std::vector<double> magnitudeDb;
  std::vector<double> phaseDeg;
};
BodeData bodeData(const std::function<Complex(double omega)>& response, const std::vector<double>& hz);
/// The same from the response's values at `hz` (values.size() == hz.size()).
BodeData bodeData(const std::vector<double>& hz, const std::vector<Complex>& values);


/// A note in the bottom-left corner of `rect` naming every shown controller that could not be
/// computed (with its message, or a pointer to the notes when `compact`); nothing if all are fine.
void noteFailures(QCPAxisRect* rect, const std::vector<ShownController>& shown, bool compact = false);

/// Draws the two Bode panels (magnitude, phase) of several responses into a plot laid out with
/// resetPlot(plot, 2).
struct BodeCurve {
  BodeData data;
  QPen pen;
  QString name;
  bool legend = true;
};
void drawBode(const std::vector<QCPAxisRect*>& rects, const std::vector<BodeCurve>& curves, double fromHz,
              double toHz, double phaseStepDeg = 45.0);
/// The same with the points made before (ControllerCurves).
struct BodePoints {
  CurvePoints magnitude, phase;
  QPen pen;
  QString name;
  bool legend = true;
};
void drawBode(const std::vector<QCPAxisRect*>& rects, const std::vector<BodePoints>& curves, double fromHz,
              double toHz, double phaseStepDeg = 45.0);

}  // namespace resetlab::ui

namespace resetlab::ui {

enum class ClosedLoopPanel { Sensitivity, Complementary };

/// What a closed-loop panel drew besides the DF lines, for its legend key.
struct ClosedLoopDrawn {
  int controllers = 0;      ///< controllers drawn
  bool identified = false;  ///< identified first harmonics (circles)
  bool harmonics = false;   ///< |S_∞| of the closed-loop harmonics (dashed)
  bool peaks = false;       ///< identified peaks |y + n|/a (triangles)
  bool bands = false;       ///< bands with more than two resets per period (shaded)
};

/// Draws |S| or |T| (dB) of every shown controller into `rect`: the DF as lines, the
/// identification (data.identified) as circles, the peak |S| or the −3 dB bandwidth as a dot.
/// The S panel also draws, for each reset controller, its pseudo-sensitivity |S_∞| (dashed,
/// DESIGN §3.11), the identified peak |y + n|/a (triangles) and, shaded and labelled with the
/// count, the bands where the sampled loop reset more than twice per period (there neither the
/// DF nor the harmonics hold). Sets up both axes. `legend` adds one legend entry per controller
/// (with its peak |S| and bandwidth).
ClosedLoopDrawn drawClosedLoopPanel(QCPAxisRect* rect, const FigureData& data, ClosedLoopPanel which, bool legend,
                                    bool frequencyTitle = true);

/// The highlights among `highlights` that name the figure `fileStem`: each a tinted band over its
/// horizontal range in every axis rect of `plot`, labelled in the top one. Returns how many.
int drawHighlights(QCustomPlot& plot, const std::vector<TourHighlight>& highlights, const QString& fileStem);
/// Draws, for every shown reset controller with identified points, the most resets counted in one
/// period of the identification sweep against its frequency (markers joined by lines), and the
/// describing function's two per period (dashed). Sets up both axes; `legend` adds one entry per
/// controller. Returns how many controllers it drew.
int drawResetCountPanel(QCPAxisRect* rect, const FigureData& data, bool legend, bool frequencyTitle = true);
/// The graph property that names the controller whose |S_∞| a graph draws (for the hover read-out
/// of its harmonics).
inline constexpr char kHarmonicsProperty[] = "resetlab.harmonics";

/// "at 150 Hz: |S¹| 2.21 dB, |S³| −31.0 dB, … σ₂ 0.004, 2 resets per period predicted": the
/// harmonics of `h` at its frequency nearest `hz`.
QString harmonicsReadout(const ClosedLoopHarmonics& h, double hz);

/// The width a legend below the plot may take: the plot's own for compact figures, else a report
/// plot's.
double legendWidth(const QCustomPlot& plot, const FigureData& data);

/// The legend entries that explain lines and markers of the closed-loop panels (shorter when
/// `compact`).
void addClosedLoopLegendKey(QCustomPlot& plot, const ClosedLoopDrawn& drawn, bool compact = false);
/// The same key as plain lines of text, for a note where a figure has no room for the legend.
QString closedLoopKeyText(const ClosedLoopDrawn& drawn);

}  // namespace resetlab::ui
