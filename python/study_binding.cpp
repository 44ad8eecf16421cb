// SPDX-License-Identifier: GPL-3.0-or-later
// study(design, parts, controllers) and its result: the pipeline of every front end (runStudy),
// the metrics from the one metric table, and the frequency responses and runs as NumPy arrays.
#include <algorithm>
#include <cmath>
#include <memory>
#include <set>
#include <string>
#include <vector>

#include <pybind11/complex.h>
#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include "bindings.hpp"
#include "cancellable.hpp"
#include "python_values.hpp"
#include "resetlab/base/errors.hpp"
#include "resetlab/base/format.hpp"
#include "resetlab/base/parallel.hpp"
#include "resetlab/base/units.hpp"
#include "resetlab/harmonics/closed_loop_harmonics.hpp"
#include "resetlab/reset/loop.hpp"
#include "resetlab/simulation/identification.hpp"
#include "resetlab/stability/stability.hpp"
#include "resetlab/study/analysis_json.hpp"
#include "resetlab/study/metric_table.hpp"
#include "resetlab/study/study.hpp"

namespace resetlab::python {

namespace {

using Study = std::shared_ptr<const StudyResult>;

// The parts a caller may ask for, as StudyRequest has them; tuning and the loop analysis
// ("frequency") always run.
const char* const kParts = "'frequency', 'harmonics', 'time', 'identification'";

StudyRequest requestOf(const std::vector<std::string>& parts, const std::vector<std::string>& controllers) {
  StudyRequest r;
  for (const std::string& p : parts) {
    if (p == "frequency") continue;
    if (p == "harmonics") r.harmonics = true;
    else if (p == "time") r.timeDomain = true;
    else if (p == "identification") r.identification = true;
    else throw InputError("parts: unknown part '" + p + "', expected some of " + kParts);
  }
  r.only = controllers;
  return r;
}

const ControllerResult& computed(const StudyResult& s, const std::string& name) {
  const ControllerResult* c = s.find(name);
  if (!c) {
    std::string names;
    for (const ControllerResult& r : s.controllers) names += (names.empty() ? "" : ", ") + r.spec.name;
    throw InputError("the study has no controller named '" + name + "' (it has " + names + ")");
  }
  if (!c->ok()) throw DesignError(*c->error);
  return *c;
}

// pybind11 holds the result as a shared_ptr to non-const; Python has no way to change it.
std::shared_ptr<StudyResult> runStudyFromPython(const Design& design, const std::vector<std::string>& parts,
                         const std::vector<std::string>& controllers, const py::object& progress) {
  StudyRequest request = requestOf(parts, controllers);
  Study result;
  runCancellable(
      [&](const CancelFlag* cancel, Progress& p) {
        request.cancel = cancel;
        p.total = 1 + (request.harmonics ? 1 : 0) + (request.timeDomain ? 1 : 0) + (request.identification ? 1 : 0);
        request.partDone = [&p](StudyPart part, const std::shared_ptr<const StudyResult>&) {
          if (part != StudyPart::Responses && part != StudyPart::Landscape) ++p.finished;
        };
        result = runStudy(design, request);
      },
      progress);
  return std::const_pointer_cast<StudyResult>(result);
}

py::dict metricsOf(const StudyResult& s, const ControllerResult& c) {
  py::dict out;
  for (const MetricDescriptor& m : metricTable()) {
    if (!c.ok()) {
      out[m.id] = py::none();
      continue;
    }
    if (const std::optional<MetricScalar> v = metricScalar(m, readMetric(m, c, s))) out[m.id] = toPython(*v);
  }
  return out;
}

py::dict stabilityOf(const ControllerResult& c) {
  py::dict out;
  if (!c.ok()) return out;
  const StabilityReport& r = c.stability;
  out["base_linear"] = baseLinearVerdict(r);
  out["h_beta"] = toString(r.hBeta);
  out["beta_interval"] = r.betaInterval ? py::object(py::make_tuple(r.betaInterval->first, r.betaInterval->second))
                                        : py::object(py::none());
  out["rightmost_poles"] = r.rightmostPoles;
  out["reason"] = r.reason;
  // The certificates as `analyze --json` gives them: the table's rows and the details.
  for (const auto& [key, value] : fromJson(certificatesJson(c)).cast<py::dict>()) out[key] = value;
  return out;
}

using Frequencies = py::array_t<double, py::array::c_style | py::array::forcecast>;

// The response of `kind` of a controller at `hz`, into `values` (hz.size() of them), without the GIL.
void responseAt(const StudyResult& s, const std::string& controller, const std::string& kind, const Frequencies& hz,
                int order, std::complex<double>* values) {
  const ControllerResult& c = computed(s, controller);
  const ResponseKind k = parseResponseKind(kind);
  const py::ssize_t n = hz.size();
  const double* in = hz.data();
  for (py::ssize_t i = 0; i < n; ++i)
    if (!(in[i] > 0.0) || !std::isfinite(in[i]))
      throw InputError("hz must hold finite frequencies > 0 Hz, got " + formatNumber(in[i]));
  py::gil_scoped_release unlocked;
  // In blocks, so that a point costs what the core's loop costs and not a task of its own.
  constexpr std::size_t kBlock = 2048;
  const auto count = static_cast<std::size_t>(n);
  parallelFor((count + kBlock - 1) / kBlock, [&](std::size_t b) {
    for (std::size_t i = b * kBlock; i < std::min(count, (b + 1) * kBlock); ++i)
      values[i] = response(k, c.controller, s.plant, hzToRadPerSec(in[i]), order);
  });
}

py::array_t<std::complex<double>> frf(const StudyResult& s, const std::string& controller, const std::string& kind,
                                      const Frequencies& hz, int order) {
  py::array_t<std::complex<double>> out(hz.size());
  responseAt(s, controller, kind, hz, order, out.mutable_data());
  return out;
}

// A frequency response with the data members of python-control's FrequencyResponseData: `omega`
// (rad/s, increasing) and `fresp` (outputs × inputs × frequencies), so that
// control.frd(r.fresp, r.omega) takes it as it is.
struct FrequencyResponse {
  std::string name;
  py::array_t<double> hz;
  py::array_t<std::complex<double>> values;
};

FrequencyResponse frd(const StudyResult& s, const std::string& controller, const std::string& kind,
                      const Frequencies& hz, int order) {
  const double* in = hz.data();
  for (py::ssize_t i = 1; i < hz.size(); ++i)
    if (!(in[i] > in[i - 1])) throw InputError("hz must increase for a frequency response, as python-control's omega");
  FrequencyResponse r{controller + ": " + kind, py::array_t<double>(hz.size()), frf(s, controller, kind, hz, order)};
  std::copy(in, in + hz.size(), r.hz.mutable_data());
  return r;
}

// A part of a controller's result, or why there is none: its computation failed (DesignError), or
// the study was not asked for it (InputError: "the study has no " + `missing`).
template <class Part>
const Part& partOf(const std::shared_ptr<const Part>& part, const std::optional<std::string>& error,
                   const std::string& missing) {
  if (part) return *part;
  if (error) throw DesignError(*error);
  throw InputError("the study has no " + missing);
}

py::dict run(const StudyResult& s, const std::string& controller, const std::string& which) {
  const ControllerResult& c = computed(s, controller);
  if (which != "tracking" && which != "noise")
    throw InputError("case must be 'tracking' or 'noise', got '" + which + "'");
  const SimulationResult& r = partOf(which == "tracking" ? c.trackingRun : c.noiseRun, c.timeDomainError,
                                     "runs of " + controller + ": ask for them with parts=[..., 'time']");
  py::dict out;
  out["t"] = toArray(r.t);
  out["r"] = toArray(r.r);
  out["y"] = toArray(r.y);
  out["e"] = toArray(r.e);
  out["u"] = toArray(r.u);
  out["reset"] = toBoolArray(r.reset);
  std::vector<double> resetTimes;
  for (std::size_t k = 0; k < r.reset.size(); ++k)
    if (r.reset[k]) resetTimes.push_back(r.t[k]);
  out["reset_times"] = toArray(resetTimes);
  out["diverged"] = r.diverged;
  return out;
}

// Frequencies in rad/s as an array in Hz.
py::array_t<double> hzOf(const std::vector<double>& omega) {
  std::vector<double> hz;
  hz.reserve(omega.size());
  for (double w : omega) hz.push_back(radPerSecToHz(w));
  return toArray(hz);
}

py::dict identified(const StudyResult& s, const std::string& controller) {
  const ControllerResult& c = computed(s, controller);
  const IdentificationResult& id =
      partOf(c.identification, c.identificationError,
             "identification of " + controller + ": ask for it with parts=[..., 'identification']");
  py::dict out;
  out["hz"] = hzOf(id.omega);
  out["sensitivity"] = toArray(id.sensitivity);
  out["complementary"] = toArray(id.complementary);
  out["sensitivity_df"] = toArray(id.sensitivityDf);
  out["complementary_df"] = toArray(id.complementaryDf);
  out["peak"] = toArray(id.peak);
  out["resets_per_period"] = id.resetsPerPeriod;
  return out;
}

py::dict harmonicsOf(const StudyResult& s, const std::string& controller) {
  const ControllerResult& c = computed(s, controller);
  if (!hasElement(c.controller)) throw InputError(controller + " is linear: it has no higher harmonics");
  const ClosedLoopHarmonics& h = partOf(c.harmonics, c.harmonicsError,
                                        "harmonics of " + controller + ": ask for them with parts=[..., 'harmonics']");
  py::dict out;
  out["hz"] = hzOf(h.omega);
  out["pseudo_sensitivity"] = toArray(h.pseudoSensitivity);
  out["sigma2"] = toArray(h.sigma2);
  out["resets_per_period"] = h.predictedResetsPerPeriod;
  return out;
}

}  // namespace

void bindStudy(py::module_& m) {
  py::class_<FrequencyResponse>(m, "FrequencyResponse",
                                "A SISO frequency response with python-control's FRD data members.")
      .def_readonly("name", &FrequencyResponse::name)
      .def_readonly("hz", &FrequencyResponse::hz, "Frequencies in Hz.")
      .def_property_readonly(
          "omega",
          [](const FrequencyResponse& r) {
            py::array_t<double> w(r.hz.size());
            for (py::ssize_t i = 0; i < r.hz.size(); ++i) w.mutable_data()[i] = hzToRadPerSec(r.hz.data()[i]);
            return w;
          },
          "Frequencies in rad/s (python-control's omega).")
      .def_property_readonly(
          "fresp",
          [](const FrequencyResponse& r) {
            py::array_t<std::complex<double>> view = r.values;  // the same data
            return view.reshape({py::ssize_t{1}, py::ssize_t{1}, r.values.size()});
          },
          "The response as a 1 × 1 × n complex array (python-control's fresp).")
      .def_readonly("response", &FrequencyResponse::values, "The response as a 1-D complex array.")
      .def("__array__", [](const FrequencyResponse& r, const py::args&, const py::kwargs&) { return r.values; })
      .def("__len__", [](const FrequencyResponse& r) { return r.values.size(); })
      .def("__repr__", [](const FrequencyResponse& r) {
        return "<resetlab.FrequencyResponse " + r.name + " at " + std::to_string(r.values.size()) + " frequencies>";
      });

  py::class_<StudyResult, std::shared_ptr<StudyResult>>(
      m, "Study",
      "What study() found: every controller tuned and analysed, and the parts asked for. Read-only.")
      .def_property_readonly("design", [](const StudyResult& s) { return s.design; }, "The design studied.")
      .def_property_readonly(
          "controllers",
          [](const StudyResult& s) {
            std::vector<std::string> names;
            for (const ControllerResult& c : s.controllers) names.push_back(c.spec.name);
            return names;
          },
          "The controllers' names, in the design's order.")
      .def_property_readonly(
          "metrics",
          [](const StudyResult& s) {
            py::dict out;
            for (const ControllerResult& c : s.controllers) out[c.spec.name.c_str()] = metricsOf(s, c);
            return out;
          },
          "{controller: {metric id: value}}: the ids and values of `resetlab analyze --json` (a nested\n"
          "key as its path, 'tracking.rms_nm'); None where there is none or it was not computed, every\n"
          "metric None for a controller that cannot be computed (see errors).")
      .def_property_readonly(
          "stability",
          [](const StudyResult& s) {
            py::dict out;
            for (const ControllerResult& c : s.controllers) out[c.spec.name.c_str()] = stabilityOf(c);
            return out;
          },
          "{controller: {'base_linear', 'h_beta', 'beta_interval', 'rightmost_poles', 'reason',\n"
          "'certificates', 'circle_criterion_detail', 'h_beta_lmi'}}: the verdicts ('stable' | 'unstable'\n"
          "| 'not checked'; 'certified' | 'not certified' | 'not checked') and why, and every certificate\n"
          "with its verdict, margin and reason as `resetlab analyze --json` gives them.")
      .def_property_readonly(
          "errors",
          [](const StudyResult& s) {
            py::dict out;
            for (const ControllerResult& c : s.controllers)
              out[c.spec.name.c_str()] = c.error ? py::object(py::str(*c.error)) : py::object(py::none());
            return out;
          },
          "{controller: why it cannot be computed, or None}.")
      .def("frf", &frf, py::arg("controller"), py::arg("response") = "loop", py::kw_only(), py::arg("hz"),
           py::arg("order") = 1,
           "The frequency response at the frequencies `hz` (Hz, an array) as a complex array:\n"
           "'controller' C, 'loop' L = CP, 'sensitivity' S or 'complementary' T, each its describing\n"
           "function (order 1) or, for C and L, the higher-order SIDF of odd order n. The stage is the\n"
           "design's, delay included. The same numbers as `resetlab frf`.")
      .def("frd", &frd, py::arg("controller"), py::arg("response") = "loop", py::kw_only(), py::arg("hz"),
           py::arg("order") = 1,
           "As frf, as a FrequencyResponse with python-control's data members omega and fresp:\n"
           "control.frd(r.fresp, r.omega) is the same response in python-control. `hz` must increase.")
      .def("simulate", &run, py::arg("controller"), py::arg("case") = "tracking",
           "The sampled loop's run ('tracking' or 'noise') as arrays t, r, y, e, u (SI units), reset\n"
           "(True where R reset) and reset_times (the instants, s), and whether it diverged. Needs\n"
           "parts=[..., 'time'].")
      .def("identified", &identified, py::arg("controller"),
           "The simulated identification sweep: hz, the identified and DF S and T, the peak |y + n|/a\n"
           "and the resets counted per period. Needs parts=[..., 'identification'].")
      .def("harmonics", &harmonicsOf, py::arg("controller"),
           "The closed-loop harmonics of a reset controller: hz, |S_∞| (the pseudo-sensitivity),\n"
           "σ₂ and the resets per period they predict. Needs parts=[..., 'harmonics'].")
      .def("__repr__", [](const StudyResult& s) {
        return "<resetlab.Study of " + std::to_string(s.controllers.size()) + " controllers>";
      });

  m.def("study", &runStudyFromPython, py::arg("design"),
        py::arg("parts") = std::vector<std::string>{"frequency", "harmonics", "time", "identification"},
        py::arg("controllers") = std::vector<std::string>{}, py::arg("progress") = py::none(),
        "Runs the pipeline every front end runs: tunes every controller of `design` and analyses its\n"
        "loop; with `parts` also its closed-loop harmonics, its sampled runs ('time') and its\n"
        "identification sweep (default: all, as `resetlab analyze`). `controllers` limits the parts\n"
        "to those named. `progress(finished, total)` is called as parts finish. Runs without the GIL;\n"
        "Ctrl-C stops it (KeyboardInterrupt).");
}

}  // namespace resetlab::python
