// Exact binary serialisation of learner and run state for checkpoints (issue 10, item 11): a
// checkpoint is a sequence of blocks, each
//   magic   8 bytes  "\x89NGCKPT\n" (a binary file: the high byte and the newline catch a
//                    text-mode transfer)
//   version 4 bytes  little-endian, kStateFormatVersion
//   length  8 bytes  little-endian, bytes of the payload
//   payload          the items below
//   check   8 bytes  little-endian, state_checksum() of everything from the magic to the payload's end
// Items are untyped and read in the order written: a tag ('#', its length, its name: the
// reader checks it), integers as LEB128 varints (signed ones zigzag-coded), doubles as the
// 8 bytes of their IEEE-754 bits, little-endian (they round-trip bit for bit, so a resumed
// run continues with exactly the numbers it stopped with), tables as their length and then
// their elements (8 bytes each, little-endian), strings as their length and bytes.
// A StateWriter's bytes() is one block; a run's history appends a block per save.
#pragma once

#include <cstdint>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "nashgrid/core/error.h"

namespace nashgrid {

// 6: the first binary format; 1 to 5 were text (hex floats), which this version refuses
// with a message saying so.
inline constexpr std::uint32_t kStateFormatVersion = 6;

// A 64-bit checksum against damage (not forgery): every 8-byte little-endian word is mixed
// in by a bijection of the running value, so a change confined to one word is always
// detected; other changes are missed with a chance of about 2^-64.
std::uint64_t state_checksum(std::string_view bytes);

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
  void str(std::string_view s);
  // The items written so far as one block (header, payload, checksum).
  std::string bytes() const;

 private:
  std::string out_;  // the payload
};

class StateReader {
 public:
  // `bytes` is one block or several one after the other; `source` names the file in error
  // messages. Bytes made of two files (a checkpoint's state and its history) name the second,
  // `second_source`, from byte `second_at` on. A block is checked (header, length, checksum)
  // when the first item in it is read.
  StateReader(std::string bytes, std::string source, std::size_t second_at = std::string::npos,
              std::string second_source = "");
  // The file of the last item read, with `field`, for errors of callers ("byte N" is in
  // what error() says).
  SourceLocation where(const std::string& field = "") const;
  // Throws InputError at the last item read: "FILE: field 'F': byte N: what".
  [[noreturn]] void error(const std::string& field, const std::string& what) const;
  void tag(std::string_view name);
  std::uint64_t u64();
  std::int64_t i64();
  double f64();
  // Reads a vector written by f64s / u64s and checks its length.
  void f64s(std::span<double> v);
  void u64s(std::span<std::uint64_t> v);
  std::vector<double> f64s();
  // The same, refusing a table with a number that is not finite (NaN, infinity) or, with
  // `probabilities`, outside [0, 1] (by more than 1e-9): learned tables never hold one, so the file is
  // damaged.
  void finite_f64s(std::span<double> v, const std::string& field, bool probabilities = false);
  std::string str();
  // No item left (the last block read to its end, no block after it).
  bool at_end() const;

 private:
  void need(std::size_t n);
  void open_block();
  std::uint64_t varint();
  std::uint64_t length(std::size_t item_bytes);
  [[noreturn]] void fail(const std::string& what) const;
  std::string bytes_;
  std::string source_, second_source_;
  std::size_t second_at_;
  std::size_t pos_ = 0, end_ = 0, next_ = 0;  // read position, end of the block's payload, next block
  std::size_t last_ = 0;                      // start of the last item
};

}  // namespace nashgrid
