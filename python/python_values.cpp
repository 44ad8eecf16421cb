// SPDX-License-Identifier: GPL-3.0-or-later
#include "python_values.hpp"

#include <algorithm>
#include <type_traits>
#include <variant>

#include "resetlab/base/errors.hpp"

namespace resetlab::python {

py::object fromJson(const std::string& text) { return py::module_::import("json").attr("loads")(text); }

std::string toJson(const py::handle& value, const std::string& what) {
  try {
    return py::module_::import("json").attr("dumps")(value, py::arg("allow_nan") = false).cast<std::string>();
  } catch (const py::error_already_set& e) {
    throw InputError(what + " must be JSON (dicts, lists, strings, finite numbers, booleans, None): " +
                     std::string(py::str(e.value())));
  }
}

py::object toPython(const MetricScalar& value) {
  return std::visit(
      [](const auto& x) -> py::object {
        if constexpr (std::is_same_v<std::decay_t<decltype(x)>, std::monostate>)
          return py::none();
        else
          return py::cast(x);
      },
      value);
}

py::array_t<double> toArray(const std::vector<double>& values) {
  py::array_t<double> out(static_cast<py::ssize_t>(values.size()));
  std::copy(values.begin(), values.end(), out.mutable_data());
  return out;
}

py::array_t<std::complex<double>> toArray(const std::vector<std::complex<double>>& values) {
  py::array_t<std::complex<double>> out(static_cast<py::ssize_t>(values.size()));
  std::copy(values.begin(), values.end(), out.mutable_data());
  return out;
}

py::array_t<bool> toBoolArray(const std::vector<std::uint8_t>& values) {
  py::array_t<bool> out(static_cast<py::ssize_t>(values.size()));
  bool* data = out.mutable_data();
  for (std::size_t i = 0; i < values.size(); ++i) data[i] = values[i] != 0;
  return out;
}

}  // namespace resetlab::python
