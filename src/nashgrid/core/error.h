// The error hierarchy of nashgrid. Every error a user can cause carries where it happened
// (file, line, column, field) so the command line can print one precise line and exit 2.
// Library code throws these and never calls exit().
#pragma once

#include <stdexcept>
#include <string>

namespace nashgrid {

// Where in an input a problem was found. Empty / zero members are simply not printed.
struct SourceLocation {
  std::string file;   // path or built-in name ("<builtin:paper-1>")
  int line = 0;       // 1-based; 0 = unknown
  int column = 0;     // 1-based; 0 = unknown
  std::string field;  // dotted path of the offending field, e.g. "robots[1].start"
};

class Error : public std::runtime_error {
 public:
  explicit Error(const std::string& message) : std::runtime_error(message) {}
};

// Bad user input: a scenario file, an .nfg file, a command-line value.
class InputError : public Error {
 public:
  InputError(SourceLocation where, const std::string& what);
  const SourceLocation& where() const { return where_; }
  const std::string& what_only() const { return what_only_; }

 private:
  SourceLocation where_;
  std::string what_only_;
};

// A model that is well formed but cannot be handled (too large, inconsistent law, ...).
class ModelError : public Error {
 public:
  using Error::Error;
};

// A solver that could not produce a result it can stand behind.
class SolverError : public Error {
 public:
  using Error::Error;
};

// Reading or writing files failed.
class IoError : public Error {
 public:
  using Error::Error;
};

// "file:line:column: field: what" with the empty parts left out.
std::string format_location(const SourceLocation& where);

}  // namespace nashgrid
