// The pieces of the Python module nashgrid._nashgrid (python/CMakeLists.txt): each bind_*
// adds one area's functions and classes; convert.cc holds the conversions they share. The
// Python package (python/nashgrid/) wraps these in its public API; see docs/python.md.
#pragma once

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <memory>
#include <string>
#include <vector>

#include "nashgrid/core/rational.h"
#include "nashgrid/game/stochastic_game.h"

namespace nashgrid {
struct NashConv;  // analysis/best_response.h
}  // namespace nashgrid

namespace nashgrid::python {

namespace py = pybind11;

void bind_errors(py::module_& m);
void bind_solve(py::module_& m);
void bind_scenario(py::module_& m);
void bind_analyze(py::module_& m);
void bind_train(py::module_& m);
void bind_reproduce(py::module_& m);

// NashConv as a dict: total, and per player gain, profile_value, best_response_value.
py::dict nash_conv_dict(const NashConv& nc);

// An exact number as a Python fractions.Fraction.
py::object fraction(const Rational& q);
py::list fractions(const std::vector<Rational>& v);
// A Python number (int, Fraction, float, numpy number) or its text ("1/3", "0.25") as an
// exact rational; floats by their shortest decimal repr (0.1 -> 1/10). `field` names the
// argument in the InputError thrown otherwise.
Rational to_rational(py::handle x, const std::string& field);
// The text --set and the scenario files accept for a Python number.
std::string number_text(py::handle x, const std::string& field);

template <class T>
py::array_t<T> array(const std::vector<T>& v, std::vector<py::ssize_t> shape) {
  py::array_t<T> a(shape);
  std::copy(v.begin(), v.end(), a.mutable_data());
  return a;
}

// The compiled game, shared by the Python objects made from it.
using GamePtr = std::shared_ptr<StochasticGame>;

}  // namespace nashgrid::python
