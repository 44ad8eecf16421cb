// SPDX-License-Identifier: GPL-3.0-or-later
#include "report/report_data.hpp"

#include <algorithm>
#include <cstdlib>

#include "figures/figure_curves.hpp"
#include "report/report_landscape.hpp"
#include "resetlab/base/sha256.hpp"

namespace resetlab::ui {

namespace {

QDateTime reportDate(const ReportOptions& options) {
  if (options.date) return *options.date;
  if (const char* epoch = std::getenv("SOURCE_DATE_EPOCH"); epoch && *epoch) {
    char* end = nullptr;
    const long long seconds = std::strtoll(epoch, &end, 10);
    if (end && *end == '\0') return QDateTime::fromSecsSinceEpoch(seconds, Qt::UTC);
  }
  return QDateTime::currentDateTime();
}

}  // namespace

LandscapeGridSpec reportLandscapeGrid() { return {}; }

std::size_t divergedIdentificationPoints(const ControllerResult& controller) {
  if (!controller.identification) return 0;
  const std::vector<std::uint8_t>& d = controller.identification->diverged;
  return static_cast<std::size_t>(std::count(d.begin(), d.end(), std::uint8_t{1}));
}

std::unique_ptr<ReportData> computeReportData(const DesignSource& source, const ReportOptions& options,
                                              const ReportInputs& inputs) {
  auto data = std::make_unique<ReportData>();
  data->source = source;
  data->options = options;
  data->date = reportDate(options);
  data->digest = sha256Hex(source.text);

  StudyRequest request;
  request.responses = true;
  request.harmonics = true;
  request.timeDomain = true;
  request.identification = true;
  if (options.landscape) request.landscape = LandscapeRequest{{}, reportLandscapeGrid(), true};
  request.previous = inputs.study.get();
  request.landscapeCache = inputs.landscapeCache;
  request.cancel = inputs.cancel;
  std::size_t identified = 0;
  std::size_t points = 0;  // of the controllers that could be tuned
  if (inputs.progress) {
    request.partDone = [&](StudyPart part, const std::shared_ptr<const StudyResult>& partial) {
      if (part == StudyPart::TimeDomain)
        for (const ControllerResult& c : partial->controllers)
          if (c.ok()) points += static_cast<std::size_t>(source.design.scenario.identification.points);
      inputs.progress({ReportProgress::Part::Study, static_cast<std::size_t>(part) + 1,
                       static_cast<std::size_t>(StudyPart::Landscape) + 1});
    };
    request.identificationPoint = [&](const std::string&, const IdentificationPoint&) {
      inputs.progress({ReportProgress::Part::Identification, ++identified, points});
    };
    request.landscapeProgress = [&](std::size_t done, std::size_t total) {
      inputs.progress({ReportProgress::Part::Landscape, done, total});
    };
  }
  data->study = runStudy(source.design, request);
  if (data->study->cancelled) {
    data->cancelled = true;
    return data;
  }

  const StudyResult& study = *data->study;
  data->figures.study = &study;
  data->figures.identified = identifiedPoints(study);
  std::vector<std::shared_ptr<const ControllerCurves>> curves(study.controllers.size());
  parallelFor(study.controllers.size(), [&](std::size_t i) {
    if (study.controllers[i].ok()) curves[i] = computeCurves(study, study.controllers[i]);
  });
  for (std::size_t i = 0; i < curves.size(); ++i)
    if (curves[i]) data->figures.curves[study.controllers[i].spec.name] = curves[i];
  if (options.landscape) data->landscapeImages = renderLandscapeImages(*data->study);
  data->tuning = computeReportTuning(source.design, options, inputs);
  data->cancelled = data->tuning && data->tuning->result && data->tuning->result->cancelled;
  return data;
}

}  // namespace resetlab::ui
