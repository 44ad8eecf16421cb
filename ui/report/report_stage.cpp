// SPDX-License-Identifier: GPL-3.0-or-later
// The report's section on the stage (DESIGN §3.12): what the frequency analysis designs on (the
// model, or the measured FRF interpolated between its points), the model the time domain
// simulates (for data: the mass-spring-damper fitted to them, with its worst error), the delay
// and how the sampled loop realises it, and the stage figure.
#include <filesystem>

#include "figures/display_format.hpp"
#include "figures/figure_helpers.hpp"
#include "figures/figures.hpp"
#include "report/report_html.hpp"
#include "report/report_sections.hpp"
#include "resetlab/study/stage_description.hpp"

namespace resetlab::ui::sections {

using html::esc;

namespace {

QString modelRows(const MassSpringDamper& m) {
  return QStringLiteral("m = %1 kg, c = %2 N·s/m, k = %3 N/m (resonance %4 Hz, ζ = %5)")
      .arg(displayFixed(m.mass, 4), displayFixed(m.damping, 3), displayScientific(m.stiffness, 4),
           displayFixed(radPerSecToHz(m.naturalFrequency()), 1), displayFixed(m.dampingRatio(), 4));
}

}  // namespace

void stage(std::vector<ReportBlock>& out, const ReportData& data, int& figureNumber) {
  const StudyResult& study = *data.study;
  const PlantSpec& spec = study.design.plant;
  out.push_back(html::pageBreak());
  out.push_back(html::heading(QStringLiteral("The stage"), 1));
  std::vector<QStringList> rows{{QStringLiteral("Item"), QStringLiteral("Value")}};
  const bool measured = spec.kind == PlantKind::MeasuredFrf;
  if (measured) {
    rows.push_back({QStringLiteral("Frequency analysis on"),
                    QStringLiteral("the measured FRF %1: %2 points, %3–%4 Hz, interpolated between points (log|P| and the "
                                   "unwrapped phase linear in log f), never extrapolated")
                        .arg(esc(std::filesystem::path(spec.frfFile).filename().string()), QString::number(spec.frf->omega.size()),
                             displayFixed(radPerSecToHz(spec.frf->omega.front()), 2),
                             displayFixed(radPerSecToHz(spec.frf->omega.back()), 0))});
    rows.push_back({QStringLiteral("Added delay"), spec.delay > 0.0 ? displayFixed(spec.delay * 1e3, 4) + QStringLiteral(" ms")
                                                                    : QStringLiteral("none (the data hold their own)")});
    if (study.fit && study.simulated && study.simulated->fullOrder) {
      const int order = study.simulated->fullOrder->order();
      rows.push_back({QStringLiteral("Time domain on"),
                      study.fullOrderFit
                          ? QStringLiteral("the full-order model fitted to the data by vector fitting (Gustavsen–Semlyen, "
                                           "relaxed), order %1%2, delay %3 ms kept outside its rational part")
                                .arg(QString::number(order),
                                     study.fullOrderFit->orderChosen
                                         ? QStringLiteral(" (the lowest meeting %1 dB and %2° over the band)")
                                               .arg(displayFixed(study.fullOrderFit->targetDb, 2),
                                                    displayFixed(phaseTargetDeg(study.fullOrderFit->targetDb), 1))
                                         : QStringLiteral(" (set by the design)"),
                                     displayFixed(study.simulated->delay * 1e3, 4))
                          : QStringLiteral("the design's own model (plant.model), order %1, delay %2 ms")
                                .arg(QString::number(order), displayFixed(study.simulated->delay * 1e3, 4))});
      if (study.fullOrderFit) {
        const FullOrderFit& f = *study.fullOrderFit;
        const auto errors = [](const FrfFitErrors& e) {
          return QStringLiteral("%1 dB at %2 Hz; %3° at %4 Hz")
              .arg(displayFixed(e.magnitudeDb, 2), displayFixed(e.magnitudeHz, 1), displayFixed(e.phaseDeg, 2),
                   displayFixed(e.phaseHz, 1));
        };
        rows.push_back({QStringLiteral("Worst model error in the band %1–%2 Hz")
                            .arg(displayFixed(f.bandLowHz, 0), displayFixed(f.bandHighHz, 0)),
                        errors(f.band)});
        rows.push_back({QStringLiteral("Worst model error over all the data"), errors(f.all)});
      }
      rows.push_back({QStringLiteral("Feedforward and labels from"),
                      QStringLiteral("the fitted mass-spring-damper ") + modelRows(study.fit->model)});
    } else if (study.fit && study.simulated) {
      const MassSpringDamperFit& f = *study.fit;
      rows.push_back({QStringLiteral("Time domain on"), QStringLiteral("the fitted model ") + modelRows(f.model) +
                                                            QStringLiteral(", delay %1 ms%2")
                                                                .arg(displayFixed(f.delay * 1e3, 4),
                                                                     f.delayFitted ? QStringLiteral(" (fitted)") : QString())});
      rows.push_back({QStringLiteral("Fit"),
                      QStringLiteral("weighted least squares on the complex log error, weight 1 over the band %1–%2 Hz "
                                     "(%3 points; half the lowest to twice the highest crossover), falling off outside")
                          .arg(displayFixed(f.fitBandLowHz, 0), displayFixed(f.fitBandHighHz, 0), QString::number(f.bandPoints))});
      rows.push_back({QStringLiteral("Worst fit error in the band"),
                      QStringLiteral("%1 dB at %2 Hz; %3° at %4 Hz")
                          .arg(displayFixed(f.worstMagnitudeErrorDb, 2), displayFixed(f.worstMagnitudeErrorHz, 1),
                               displayFixed(f.worstPhaseErrorDeg, 2), displayFixed(f.worstPhaseErrorHz, 1))});
    } else {
      rows.push_back({QStringLiteral("Time domain"), esc(study.stageError.value_or("no model"))});
    }
  } else {
    rows.push_back({QStringLiteral("Frequency analysis and time domain on"),
                    QStringLiteral("the mass-spring-damper e^(−sτ)/(m s² + c s + k): ") + modelRows(spec.model)});
    rows.push_back({QStringLiteral("Delay τ"), spec.delay > 0.0 ? displayFixed(spec.delay * 1e3, 4) + QStringLiteral(" ms")
                                                                : QStringLiteral("none")});
    if (spec.frf && study.fit)
      rows.push_back({QStringLiteral("Measured FRF kept"),
                      QStringLiteral("%1 (not used by the analysis; the model was taken from its fit)")
                          .arg(esc(std::filesystem::path(spec.frfFile).filename().string()))});
  }
  if (study.simulated && study.simulated->delay > 0.0)
    rows.push_back({QStringLiteral("Delay in the sampled loop"),
                    esc(describeDelayRealisation(study.simulated->delay, study.design.samplingHz))});
  QString text = html::table(rows, 30);
  if (measured)
    text += QStringLiteral("<p>Tuning, the loop metrics, the stability verdicts (Nyquist for the base linear loop, the FRF "
                           "form of H_β) and the harmonics use the measured points. Every time-domain result of this "
                           "report (tracking, noise, the identified points) comes from %1, not from the data.</p>")
                .arg(study.simulated && study.simulated->fullOrder
                         ? QStringLiteral("the order-%1 model above").arg(study.simulated->fullOrder->order())
                         : QStringLiteral("the fitted model"));
  out.push_back(html::paragraph(text));
  ReportBlock b;
  b.kind = ReportBlock::Kind::Figure;
  b.aspect = 0.62;
  const FigureData* fd = &data.figures;
  b.build = [fd](QCustomPlot& plot) { buildFigure(FigureKind::Stage, plot, *fd); };
  b.fileStem = figureFileStem(FigureKind::Stage);
  b.html = html::caption(QStringLiteral("Figure %1").arg(figureNumber++), figureTitle(FigureKind::Stage),
                         measured && study.simulated && study.simulated->fullOrder
                             ? QStringLiteral("Points: the measured FRF%1. Solid: the full-order model the time domain "
                                              "simulates; dashed: the mass-spring-damper fit the feedforward uses; "
                                              "orange dots (right axes): the model's error at each point. Shaded: the "
                                              "band the fit weighs most; dashed verticals: each controller's crossover.")
                                   .arg(spec.delay > 0.0 ? QStringLiteral(" with the added delay") : QString())
                         : measured ? QStringLiteral("Points: the measured FRF%1. Dashed: the fitted mass-spring-damper the "
                                                   "time domain simulates. Shaded: the band the fit weighs most; dashed "
                                                   "verticals: each controller's crossover.")
                                        .arg(spec.delay > 0.0 ? QStringLiteral(" with the added delay") : QString())
                                  : QStringLiteral("The stage model the design is analysed and simulated on; dashed "
                                                   "verticals: each controller's crossover."));
  out.push_back(std::move(b));
}

}  // namespace resetlab::ui::sections
