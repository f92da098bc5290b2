// Exceptions and number conversions of the Python module.
#include <cmath>

#include "bindings.h"
#include "nashgrid/core/error.h"
#include "nashgrid/equilibrium/reverse_search.h"

namespace nashgrid::python {
namespace {

// The exception classes, created once with the module (they live as long as the interpreter).
struct Exceptions {
  PyObject* error = nullptr;
  PyObject* input = nullptr;
  PyObject* model = nullptr;
  PyObject* solver = nullptr;
  PyObject* resource = nullptr;
  PyObject* io = nullptr;
};
Exceptions exceptions;

PyObject* new_exception(py::module_& m, const char* name, const char* doc, PyObject* bases) {
  std::string qualified = std::string("nashgrid.") + name;
  PyObject* cls = PyErr_NewExceptionWithDoc(qualified.c_str(), doc, bases, nullptr);
  if (cls == nullptr) throw py::error_already_set();
  m.attr(name) = py::reinterpret_borrow<py::object>(cls);
  return cls;
}

void raise_input_error(const InputError& e) {
  py::object cls = py::reinterpret_borrow<py::object>(exceptions.input);
  py::object err = cls(e.what());
  const SourceLocation& w = e.where();
  err.attr("file") = w.file;
  err.attr("line") = w.line;
  err.attr("column") = w.column;
  err.attr("field") = w.field;
  err.attr("reason") = e.what_only();
  PyErr_SetObject(exceptions.input, err.ptr());
}

py::object fraction_class() {
  static py::object cls = py::module_::import("fractions").attr("Fraction");
  return cls;
}

}  // namespace

void bind_errors(py::module_& m) {
  exceptions.error = new_exception(m, "Error", "Any error of nashgrid's library.", PyExc_Exception);
  py::tuple input_bases = py::make_tuple(py::handle(exceptions.error), py::handle(PyExc_ValueError));
  exceptions.input = new_exception(m, "InputError",
                                   "Bad input (a scenario file, an .nfg file, an argument). The message is "
                                   "the command's 'file:line:column: field: reason'; the parts are the "
                                   "attributes file, line, column (0 when unknown), field and reason.",
                                   input_bases.ptr());
  exceptions.model =
      new_exception(m, "ModelError", "A well-formed model that cannot be handled (too large, inconsistent).",
                    exceptions.error);
  exceptions.solver = new_exception(
      m, "SolverError", "A solver that could not produce a result it can stand behind.", exceptions.error);
  exceptions.resource =
      new_exception(m, "ResourceLimitError",
                    "A computation that would need more memory than allowed (max_memory).", exceptions.error);
  py::tuple io_bases = py::make_tuple(py::handle(exceptions.error), py::handle(PyExc_OSError));
  exceptions.io = new_exception(m, "IoError", "Reading or writing a file failed.", io_bases.ptr());
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const InputError& e) {
      raise_input_error(e);
    } catch (const ResourceLimitError& e) {
      PyErr_SetString(exceptions.resource, e.what());
    } catch (const ModelError& e) {
      PyErr_SetString(exceptions.model, e.what());
    } catch (const SolverError& e) {
      PyErr_SetString(exceptions.solver, e.what());
    } catch (const IoError& e) {
      PyErr_SetString(exceptions.io, e.what());
    } catch (const Error& e) {
      PyErr_SetString(exceptions.error, e.what());
    }
  });
}

py::object fraction(const Rational& q) {
  py::int_ num =
      py::reinterpret_steal<py::int_>(PyLong_FromString(q.get_num().get_str().c_str(), nullptr, 10));
  py::int_ den =
      py::reinterpret_steal<py::int_>(PyLong_FromString(q.get_den().get_str().c_str(), nullptr, 10));
  return fraction_class()(num, den);
}

py::list fractions(const std::vector<Rational>& v) {
  py::list out;
  for (const auto& q : v) out.append(fraction(q));
  return out;
}

std::string number_text(py::handle h, const std::string& field) {
  const py::object x = py::reinterpret_borrow<py::object>(h);
  if (py::isinstance<py::str>(x)) return x.cast<std::string>();
  if (PyBool_Check(x.ptr()) == 0 && PyIndex_Check(x.ptr()) != 0)
    return py::str(py::int_(x)).cast<std::string>();
  if (py::hasattr(x, "numerator") && py::hasattr(x, "denominator") && !PyFloat_Check(x.ptr()))
    return py::str(x.attr("numerator")).cast<std::string>() + "/" +
           py::str(x.attr("denominator")).cast<std::string>();
  if (PyFloat_Check(x.ptr()) != 0 || py::hasattr(x, "__float__")) {
    const double d = py::float_(x).cast<double>();
    if (!std::isfinite(d))
      throw InputError({"", 0, 0, field}, "the number " + std::to_string(d) + " is not finite");
    return py::repr(py::float_(d)).cast<std::string>();
  }
  throw InputError({"", 0, 0, field}, "expected a number (int, Fraction, float or text like 1/3), not " +
                                          py::repr(x).cast<std::string>());
}

Rational to_rational(py::handle x, const std::string& field) {
  const std::string text = number_text(x, field);
  auto q = parse_rational(text);
  if (!q) throw InputError({"", 0, 0, field}, "'" + text + "' is not a number");
  return *q;
}

}  // namespace nashgrid::python
