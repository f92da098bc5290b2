// Exact text serialisation of learner and run state for checkpoints: integers in decimal,
// doubles as C99 hex floats ("%a"), which round-trip bit for bit, so a resumed run continues
// with exactly the numbers it stopped with.
#pragma once

#include <cstdint>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "nashgrid/core/error.h"

namespace nashgrid {

class StateWriter {
 public:
  // A tag names the next item; the reader checks it, so a damaged or foreign file fails
  // with a message instead of loading garbage.
  void tag(std::string_view name);
  void u64(std::uint64_t v);
  void i64(std::int64_t v);
  void f64(double v);
  void f64s(std::span<const double> v);
  void u64s(std::span<const std::uint64_t> v);
  void str(std::string_view s);  // no whitespace inside
  const std::string& text() const { return out_; }

 private:
  std::string out_;
};

class StateReader {
 public:
  // `source` names the file in error messages. A text made of two files (a checkpoint's state
  // and its history) names the second, `second_source`, from byte `second_at` on.
  StateReader(std::string text, std::string source, std::size_t second_at = std::string::npos,
              std::string second_source = "");
  // Where the last item read starts (file, line, column), with `field`: for errors of callers.
  SourceLocation where(const std::string& field = "") const;
  void tag(std::string_view name);
  std::uint64_t u64();
  std::int64_t i64();
  double f64();
  // Reads a vector written by f64s / u64s and checks its length.
  void f64s(std::span<double> v);
  void u64s(std::span<std::uint64_t> v);
  std::vector<double> f64s();
  std::string str();
  bool at_end();

 private:
  std::string_view token();
  [[noreturn]] void fail(const std::string& what) const;
  std::string text_;
  std::string source_, second_source_;
  std::size_t second_at_;
  std::size_t pos_ = 0, last_ = 0;  // last_: start of the last token
};

}  // namespace nashgrid
