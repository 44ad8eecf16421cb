// SPDX-License-Identifier: GPL-3.0-or-later
// tune(design, controller, …) and export(design, controller, …): the automatic tuner and the
// export to the rig, as `resetlab tune` and `resetlab export` run them.
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include "bindings.hpp"
#include "cancellable.hpp"
#include "python_values.hpp"
#include "resetlab/base/errors.hpp"
#include "resetlab/design/design_io.hpp"
#include "resetlab/export/controller_export.hpp"
#include "resetlab/tuning/autotune.hpp"
#include "resetlab/tuning/autotune_export.hpp"

namespace resetlab::python {

namespace {

// The design with its `tuning` object updated by the keys given (those of the design file's
// `tuning`: objective, constraints, vary, bounds, seed, budget, weight, precision), read back by
// the design reader so that a bad setting raises its message.
Design withTuning(const Design& design, const std::string& controller, const py::kwargs& settings) {
  py::dict file = fromJson(serializeDesign(design));
  py::dict tuning = file.contains("tuning") ? py::dict(file["tuning"]) : py::dict();
  for (const auto& [key, value] : settings)
    if (!value.is_none()) tuning[key] = value;
  tuning["controller"] = controller;
  file["tuning"] = tuning;
  return parseDesign(toJson(file, "the tuning settings"), "the tuning settings");
}

struct TuneResult {
  AutotuneResult result;
  py::dict report;  // autotuneJson: what `resetlab tune --json` prints
};

TuneResult tune(const Design& design, const std::string& controller, const py::object& progress,
                const py::kwargs& settings) {
  const Design d = withTuning(design, controller, settings);
  AutotuneResult result;
  runCancellable(
      [&](const CancelFlag* cancel, Progress& p) {
        AutotuneOptions options;
        options.cancel = cancel;
        options.progress = [&p](const AutotuneProgress& a) {
          p.total = static_cast<int>(a.budget);
          p.finished = static_cast<int>(a.evaluations);
        };
        result = autotune(d, *d.tuning, options);
      },
      progress);
  // The keywords are settings of this call, as the command line's options are: the tuned design
  // keeps the `tuning` object it came with.
  result.tuned.tuning = design.tuning;
  TuneResult out{std::move(result), {}};
  out.report = fromJson(autotuneJson(out.result));
  return out;
}

std::vector<std::filesystem::path> exportController(const Design& design, const std::string& controller,
                                                    const std::string& format, const std::filesystem::path& path,
                                                    bool float32, const std::string& cName) {
  const ExportFormat f = parseExportFormat(format);
  const DesignSource source{design, serializeDesign(design), "the design"};
  const ControllerExport e = controllerExport(source, controller, cName);
  return writeControllerExport(e, f, float32 ? ExportPrecision::Float32 : ExportPrecision::Double, path);
}

}  // namespace

void bindTuning(py::module_& m) {
  py::class_<TuneResult>(m, "TuneResult", "What tune() found: the tuned design and the search's record.")
      .def_property_readonly("design", [](const TuneResult& t) { return t.result.tuned; },
                             "The design with the best candidate (the input design when none was feasible).")
      .def_property_readonly("found", [](const TuneResult& t) { return t.result.found; },
                             "True when the best candidate meets every constraint and the search finished.")
      .def_property_readonly("best", [](const TuneResult& t) { return t.report["best"]; },
                             "The best candidate: its values, metrics and constraints.")
      .def_property_readonly("start", [](const TuneResult& t) { return t.report["start"]; },
                             "The starting design as the tuner scored it.")
      .def_property_readonly("pareto", [](const TuneResult& t) { return t.report["pareto"]; },
                             "The Pareto front of tracking against precision: the feasible candidates no\n"
                             "other beats in both, by increasing tracking error.")
      .def_property_readonly("report", [](const TuneResult& t) { return t.report; },
                             "Everything `resetlab tune --json` prints.")
      .def_property_readonly(
          "why_not_found",
          [](const TuneResult& t) { return describeFailedConstraints(t.result.bestEvaluation()); },
          "What keeps the best candidate from being feasible; empty when it is.")
      .def("__repr__", [](const TuneResult& t) {
        return std::string("<resetlab.TuneResult ") + (t.result.found ? "found" : "not found") + " after " +
               std::to_string(t.result.evaluations.size()) + " evaluations>";
      });

  m.def("tune", &tune, py::arg("design"), py::arg("controller"), py::kw_only(), py::arg("progress") = py::none(),
        "Tunes one controller on the sampled loop, as `resetlab tune` does. The keyword arguments are\n"
        "those of the design file's `tuning` object, e.g. objective='tracking', constraints=['pm>=40',\n"
        "'h_beta'], vary=['gamma', 'alpha'], bounds={'gamma': [-0.8, 0.2]}, seed=1, budget=200; what\n"
        "is not given comes from the design's own `tuning`, then the defaults. `progress(evaluations,\n"
        "budget)` is called as candidates finish. Runs without the GIL; Ctrl-C stops it.");
  m.def("export", &exportController, py::arg("design"), py::arg("controller"), py::kw_only(), py::arg("format") = "c",
        py::arg("path"), py::arg("float32") = false, py::arg("c_name") = "",
        "Writes the controller as the code that runs on the rig, as `resetlab export` does: C99\n"
        "(resetlab_NAME.h and .c) or JSON (format='json'), into the folder `path` (made when its\n"
        "parent exists), all files or none. Returns their paths. The files name the design by the\n"
        "SHA-256 of design.to_json().");
}

}  // namespace resetlab::python
