// nashgrid._nashgrid: the C++ side of the Python package (python/nashgrid/__init__.py is the
// public API; docs/python.md).
#include "bindings.h"

PYBIND11_MODULE(_nashgrid, m) {
  m.doc() = "nashgrid's C++ library (use the nashgrid package, not this module directly)";
  nashgrid::python::bind_errors(m);
  nashgrid::python::bind_solve(m);
  nashgrid::python::bind_scenario(m);
  nashgrid::python::bind_analyze(m);
  nashgrid::python::bind_train(m);
  nashgrid::python::bind_reproduce(m);
}
