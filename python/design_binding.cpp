// SPDX-License-Identifier: GPL-3.0-or-later
// Design: the design file's contents. Every way in (a file, a dict, an edit) goes through the one
// design reader, parseDesign, so that Python sees the messages the command line and the window do.
#include <filesystem>
#include <string>

#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include "bindings.hpp"
#include "python_values.hpp"
#include "resetlab/base/errors.hpp"
#include "resetlab/design/design.hpp"
#include "resetlab/design/design_io.hpp"

namespace resetlab::python {

namespace {

Design fromDict(const py::dict& d) { return parseDesign(toJson(d, "the design"), "the design"); }

py::dict toDict(const Design& d) { return fromJson(serializeDesign(d)); }

// The index of the controller named `name` in the design file's list; InputError naming the
// controllers there are otherwise.
std::size_t controllerIndex(const Design& d, const std::string& name) {
  std::string names;
  for (std::size_t i = 0; i < d.controllers.size(); ++i) {
    if (d.controllers[i].name == name) return i;
    names += (names.empty() ? "" : ", ") + d.controllers[i].name;
  }
  throw InputError("the design has no controller named '" + name + "' (it has " + names + ")");
}

// A copy of `d` whose controller `name` has the keys of `values` set, read back by the design
// reader: an unknown key or a value out of range raises its message.
Design withParameters(const Design& d, const std::string& name, const py::kwargs& values) {
  const std::size_t i = controllerIndex(d, name);
  py::dict file = toDict(d);
  py::object controller = file["controllers"][py::int_(i)];
  for (const auto& [key, value] : values) controller[key] = value;
  return fromDict(file);
}

}  // namespace

void bindDesign(py::module_& m) {
  py::class_<Design>(m, "Design",
                     "A design: the stage, the sampling rate, the controllers and the scenario, as a\n"
                     "resetlab.design/1 file holds them. Immutable: with_parameters returns a new one.")
      .def_static("from_dict", &fromDict, py::arg("d"),
                  "The design a resetlab.design/1 JSON object describes (the dict json.load gives).\n"
                  "Raises InputError naming the key that is wrong and what was expected.")
      .def("to_dict", &toDict, "The design as a resetlab.design/1 JSON object: from_dict(d.to_dict()) == d.")
      .def_property_readonly(
          "controllers",
          [](const Design& d) {
            std::vector<std::string> names;
            for (const ControllerSpec& c : d.controllers) names.push_back(c.name);
            return names;
          },
          "The controllers' names, in the design's order.")
      .def(
          "controller",
          [](const Design& d, const std::string& name) -> py::object {
            const py::dict file = toDict(d);
            const py::list controllers = file["controllers"];
            return controllers[controllerIndex(d, name)];
          },
          py::arg("name"), "The controller's entry of the design file: its kind and parameters by key.")
      .def("with_parameters", &withParameters, py::arg("controller"),
           "A copy with the controller's parameters set by the design file's keys, e.g.\n"
           "design.with_parameters('reset_b', gamma=-0.3, crossover_hz=180). Raises InputError\n"
           "naming the key for an unknown key or a value out of range.")
      .def("to_json", [](const Design& d) { return serializeDesign(d); }, "The design file's JSON text.")
      .def("save", [](const Design& d, const std::filesystem::path& path) { saveDesign(d, path); },
           py::arg("path"), "Writes the design file atomically: on failure the previous file is untouched.")
      .def("__eq__", [](const Design& a, const Design& b) { return serializeDesign(a) == serializeDesign(b); })
      .def("__repr__", [](const Design& d) {
        std::string names;
        for (const ControllerSpec& c : d.controllers) names += (names.empty() ? "" : ", ") + c.name;
        return "<resetlab.Design with controllers " + names + ">";
      });

  m.def("paper_design", &paperDesign,
        "The paper's design: PID, Reset PID A and Reset PID B on the default 20 kHz stage.");
  m.def("load_design", &loadDesign, py::arg("path"),
        "Reads a resetlab.design/1 file (a measured FRF file it names is read relative to it).\n"
        "Raises InputError naming the file, the key and what was expected.");
}

}  // namespace resetlab::python
