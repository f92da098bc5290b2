#include "nashgrid/learning/state_io.h"

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstdlib>

#include "nashgrid/core/error.h"
#include "nashgrid/core/text.h"

namespace nashgrid {

void StateWriter::tag(std::string_view name) {
  out_ += '\n';
  out_ += '#';
  out_ += name;
}

void StateWriter::u64(std::uint64_t v) {
  out_ += ' ';
  out_ += std::to_string(v);
}

void StateWriter::i64(std::int64_t v) {
  out_ += ' ';
  out_ += std::to_string(v);
}

void StateWriter::f64(double v) {
  char buf[40];
  std::snprintf(buf, sizeof buf, " %a", v);
  out_ += buf;
}

void StateWriter::f64s(std::span<const double> v) {
  u64(v.size());
  for (double x : v) f64(x);
}

void StateWriter::u64s(std::span<const std::uint64_t> v) {
  u64(v.size());
  for (auto x : v) u64(x);
}

void StateWriter::str(std::string_view s) {
  out_ += ' ';
  out_ += s;
}

StateReader::StateReader(std::string text, std::string source, std::size_t second_at,
                         std::string second_source)
    : text_(std::move(text)),
      source_(std::move(source)),
      second_source_(std::move(second_source)),
      second_at_(second_at) {}

SourceLocation StateReader::where(const std::string& field) const {
  const std::size_t at = std::min(last_, text_.size());
  const std::string_view all(text_);
  if (second_at_ <= at && second_at_ <= text_.size()) {
    const LineColumn lc = line_column(all.substr(second_at_), at - second_at_);
    return {second_source_, lc.line, lc.column, field};
  }
  const LineColumn lc = line_column(all, at);
  return {source_, lc.line, lc.column, field};
}

void StateReader::fail(const std::string& what) const {
  throw InputError(where(), "checkpoint is damaged or from another run: " + what);
}

std::string_view StateReader::token() {
  while (pos_ < text_.size() && (text_[pos_] == ' ' || text_[pos_] == '\n')) ++pos_;
  std::size_t start = last_ = pos_;
  while (pos_ < text_.size() && text_[pos_] != ' ' && text_[pos_] != '\n') ++pos_;
  if (start == pos_) fail("unexpected end of file");
  return std::string_view(text_).substr(start, pos_ - start);
}

void StateReader::tag(std::string_view name) {
  auto t = token();
  if (t.size() != name.size() + 1 || t[0] != '#' || t.substr(1) != name)
    fail("expected section '" + std::string(name) + "', found '" + std::string(t) + "'");
}

std::uint64_t StateReader::u64() {
  std::string t(token());
  char* end = nullptr;
  errno = 0;
  unsigned long long v = std::strtoull(t.c_str(), &end, 10);
  if (t.empty() || t[0] == '-' || end != t.c_str() + t.size() || errno != 0) fail("bad integer '" + t + "'");
  return v;
}

std::int64_t StateReader::i64() {
  std::string t(token());
  char* end = nullptr;
  errno = 0;
  long long v = std::strtoll(t.c_str(), &end, 10);
  if (t.empty() || end != t.c_str() + t.size() || errno != 0) fail("bad integer '" + t + "'");
  return v;
}

double StateReader::f64() {
  std::string t(token());
  char* end = nullptr;
  double v = std::strtod(t.c_str(), &end);
  if (t.empty() || end != t.c_str() + t.size()) fail("bad number '" + t + "'");
  return v;
}

void StateReader::f64s(std::span<double> v) {
  auto n = u64();
  if (n != v.size()) fail("table of " + std::to_string(n) + " numbers, expected " + std::to_string(v.size()));
  for (double& x : v) x = f64();
}

void StateReader::u64s(std::span<std::uint64_t> v) {
  auto n = u64();
  if (n != v.size()) fail("table of " + std::to_string(n) + " counts, expected " + std::to_string(v.size()));
  for (auto& x : v) x = u64();
}

std::vector<double> StateReader::f64s() {
  auto n = u64();
  if (n > text_.size()) fail("impossible table length");
  std::vector<double> v(n);
  for (double& x : v) x = f64();
  return v;
}

std::string StateReader::str() { return std::string(token()); }

bool StateReader::at_end() {
  while (pos_ < text_.size() && (text_[pos_] == ' ' || text_[pos_] == '\n')) ++pos_;
  return pos_ >= text_.size();
}

}  // namespace nashgrid
