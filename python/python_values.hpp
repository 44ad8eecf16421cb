// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file python_values.hpp
/// The core's values as Python values: JSON text as dicts and lists (through Python's json module,
/// so a dict reaches the one design reader as the text a file would hold), a metric's reading, and
/// vectors as NumPy arrays.
#include <complex>
#include <cstdint>
#include <string>
#include <vector>

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include "resetlab/study/metric.hpp"

namespace resetlab::python {

namespace py = pybind11;

/// json.loads(text).
py::object fromJson(const std::string& text);
/// json.dumps(value); raises InputError naming `what` if it is not JSON (a set, an object).
std::string toJson(const py::handle& value, const std::string& what);

/// A metric as `analyze --json` writes it (metricScalar): a float, a verdict's text, a flag's
/// bool, or None.
py::object toPython(const MetricScalar& value);

py::array_t<double> toArray(const std::vector<double>& values);
py::array_t<std::complex<double>> toArray(const std::vector<std::complex<double>>& values);
py::array_t<bool> toBoolArray(const std::vector<std::uint8_t>& values);

}  // namespace resetlab::python
