// agrimot's exceptions in Python. Every agrimot::Error raised by the C++ core reaches Python as an
// instance of agrimot.Error, so `except agrimot.Error` catches them all; each subclass also
// derives from the built-in exception that a numpy or scipy user would catch for the same fault:
//
//   agrimot.Error(Exception)
//   ├── agrimot.InvalidArgument(Error, ValueError)   bad shapes, sizes, values, options
//   ├── agrimot.ParseError(Error, ValueError)        a malformed file or string
//   └── agrimot.NumericalError(Error, ArithmeticError)  a computation that lost its meaning
#include <Python.h>
#include <pybind11/pybind11.h>
#include <exception>
#include "agrimot/core/error.hpp"
#include "bindings.hpp"

namespace py = pybind11;

namespace agrimot_python {
namespace {

// The classes, for the translator (a plain function: pybind11 takes no capturing lambda). Set once
// when the module is imported and never freed: exception classes live as long as the process.
PyObject* error_class = nullptr;
PyObject* invalid_argument_class = nullptr;
PyObject* parse_error_class = nullptr;
PyObject* numerical_error_class = nullptr;

void translate(std::exception_ptr thrown) {
  try {
    if (thrown) std::rethrow_exception(thrown);
  } catch (const agrimot::InvalidArgument& e) {
    PyErr_SetString(invalid_argument_class, e.what());
  } catch (const agrimot::ParseError& e) {
    PyErr_SetString(parse_error_class, e.what());
  } catch (const agrimot::NumericalError& e) {
    PyErr_SetString(numerical_error_class, e.what());
  } catch (const agrimot::Error& e) {
    PyErr_SetString(error_class, e.what());
  }
}

/// A new exception class `agrimot.<name>` with the given bases (a class or a tuple of classes),
/// added to `m`. The module holds one reference; the one returned is kept for the translator.
PyObject* new_exception(py::module_& m, const char* name, const char* doc, PyObject* bases) {
  const std::string qualified = std::string("agrimot.") + name;
  PyObject* type = PyErr_NewExceptionWithDoc(qualified.c_str(), doc, bases, nullptr);
  if (type == nullptr) throw py::error_already_set();
  m.attr(name) = py::handle(type);
  return type;
}

}  // namespace

void bind_errors(py::module_& m) {
  error_class =
      new_exception(m, "Error", "Base class of every error agrimot raises.", PyExc_Exception);
  const py::handle error(error_class);
  invalid_argument_class =
      new_exception(m, "InvalidArgument", "An argument of the wrong shape, size, dtype or value.",
                    py::make_tuple(error, py::handle(PyExc_ValueError)).ptr());
  parse_error_class =
      new_exception(m, "ParseError", "A file or string that is not in the expected format.",
                    py::make_tuple(error, py::handle(PyExc_ValueError)).ptr());
  numerical_error_class = new_exception(
      m, "NumericalError",
      "A computation whose result would be meaningless (say, a covariance that is no longer "
      "positive definite).",
      py::make_tuple(error, py::handle(PyExc_ArithmeticError)).ptr());
  py::register_exception_translator(&translate);
}

}  // namespace agrimot_python
