// SPDX-License-Identifier: GPL-3.0-or-later
// PYBIND11_MODULE(resetlab): the core's errors as Python exceptions, then each part's bindings.
#include "bindings.hpp"
#include "resetlab/base/errors.hpp"

PYBIND11_MODULE(resetlab, m) {
  namespace py = pybind11;
  m.doc() =
      "ResetLab: design and tune reset controllers (PID vs Reset PID on a precision stage).\n\n"
      "    import resetlab\n"
      "    s = resetlab.study(resetlab.paper_design())\n"
      "    s.metrics['reset_b']['phase_margin_deg']\n\n"
      "A bad design or argument raises resetlab.InputError (a ValueError) whose message names the key\n"
      "and what was expected; a design that cannot be computed raises resetlab.DesignError (also a\n"
      "ValueError).";
  m.attr("__version__") = RESETLAB_VERSION;
  py::register_exception<resetlab::InputError>(m, "InputError", PyExc_ValueError);
  py::register_exception<resetlab::DesignError>(m, "DesignError", PyExc_ValueError);
  resetlab::python::bindDesign(m);
  resetlab::python::bindStudy(m);
  resetlab::python::bindTuning(m);
}
