// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file bindings.hpp
/// The parts of the `resetlab` Python module, each binding one concept of the core.
#include <pybind11/pybind11.h>

namespace resetlab::python {

namespace py = pybind11;

/// Design, paper_design, load_design (design_binding.cpp).
void bindDesign(py::module_& m);
/// study, Study: metrics, stability, frequency responses, runs (study_binding.cpp).
void bindStudy(py::module_& m);
/// tune, TuneResult, export (tune_binding.cpp).
void bindTuning(py::module_& m);

}  // namespace resetlab::python
