#include "nashgrid/learning/state_io.h"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstring>

#include "nashgrid/core/error.h"
#include "nashgrid/core/text.h"

namespace nashgrid {

namespace {

constexpr std::string_view kBlockMagic("\x89NGCKPT\n", 8);
constexpr std::size_t kHeaderBytes = 8 + 4 + 8, kCheckBytes = 8;

void put_le(std::string& out, std::uint64_t v, int bytes) {
  char b[8];
  for (int i = 0; i < bytes; ++i) b[i] = static_cast<char>((v >> (8 * i)) & 0xff);
  out.append(b, static_cast<std::size_t>(bytes));
}

std::uint64_t get_le(const char* p, int bytes) {
  std::uint64_t v = 0;
  for (int i = 0; i < bytes; ++i) v |= std::uint64_t{static_cast<unsigned char>(p[i])} << (8 * i);
  return v;
}

void put_varint(std::string& out, std::uint64_t v) {
  char b[10];
  int n = 0;
  while (v >= 0x80) {
    b[n++] = static_cast<char>((v & 0x7f) | 0x80);
    v >>= 7;
  }
  b[n++] = static_cast<char>(v);
  out.append(b, static_cast<std::size_t>(n));
}

// Eight bytes per element, little-endian: a copy on little-endian machines.
template <class T>
void put_words(std::string& out, std::span<const T> v) {
  static_assert(sizeof(T) == 8);
  if constexpr (std::endian::native == std::endian::little) {
    out.append(reinterpret_cast<const char*>(v.data()), v.size() * 8);
  } else {
    for (T x : v) put_le(out, std::bit_cast<std::uint64_t>(x), 8);
  }
}

template <class T>
void get_words(const char* p, std::span<T> v) {
  static_assert(sizeof(T) == 8);
  if constexpr (std::endian::native == std::endian::little) {
    if (!v.empty()) std::memcpy(v.data(), p, v.size() * 8);
  } else {
    for (std::size_t i = 0; i < v.size(); ++i) v[i] = std::bit_cast<T>(get_le(p + 8 * i, 8));
  }
}

}  // namespace

std::uint64_t state_checksum(std::string_view bytes) {
  constexpr std::uint64_t kOdd = 0x9e3779b97f4a7c15ULL;
  std::uint64_t h = 0x6a09e667f3bcc908ULL ^ bytes.size();
  std::size_t i = 0;
  for (; i + 8 <= bytes.size(); i += 8) h = std::rotl((h ^ get_le(bytes.data() + i, 8)) * kOdd, 29);
  if (i < bytes.size())
    h = std::rotl((h ^ get_le(bytes.data() + i, static_cast<int>(bytes.size() - i))) * kOdd, 29);
  h ^= h >> 32;
  h *= kOdd;
  return h ^ (h >> 29);
}

void StateWriter::tag(std::string_view name) {
  out_ += '#';
  put_varint(out_, name.size());
  out_ += name;
}

void StateWriter::u64(std::uint64_t v) { put_varint(out_, v); }

void StateWriter::i64(std::int64_t v) {
  const auto u = static_cast<std::uint64_t>(v);
  put_varint(out_, (u << 1) ^ (v < 0 ? ~std::uint64_t{0} : 0));
}

void StateWriter::f64(double v) { put_le(out_, std::bit_cast<std::uint64_t>(v), 8); }

void StateWriter::f64s(std::span<const double> v) {
  put_varint(out_, v.size());
  put_words(out_, v);
}

void StateWriter::u64s(std::span<const std::uint64_t> v) {
  put_varint(out_, v.size());
  put_words(out_, v);
}

void StateWriter::str(std::string_view s) {
  put_varint(out_, s.size());
  out_ += s;
}

std::string StateWriter::bytes() const {
  std::string block;
  block.reserve(kHeaderBytes + out_.size() + kCheckBytes);
  block += kBlockMagic;
  put_le(block, kStateFormatVersion, 4);
  put_le(block, out_.size(), 8);
  block += out_;
  put_le(block, state_checksum(block), 8);
  return block;
}

StateReader::StateReader(std::string bytes, std::string source, std::size_t second_at,
                         std::string second_source)
    : bytes_(std::move(bytes)),
      source_(std::move(source)),
      second_source_(std::move(second_source)),
      second_at_(second_at) {}

SourceLocation StateReader::where(const std::string& field) const {
  const bool second = second_at_ <= last_ && second_at_ <= bytes_.size();
  return {second ? second_source_ : source_, 0, 0, field};
}

void StateReader::error(const std::string& field, const std::string& what) const {
  const bool second = second_at_ <= last_ && second_at_ <= bytes_.size();
  throw InputError(where(field), "byte " + std::to_string(last_ - (second ? second_at_ : 0)) + ": " + what);
}

void StateReader::fail(const std::string& what) const {
  error("", "checkpoint is damaged or from another run: " + what);
}

void StateReader::open_block() {
  last_ = next_;
  const std::string_view rest = std::string_view(bytes_).substr(std::min(next_, bytes_.size()));
  if (rest.empty()) fail("unexpected end of file");
  if (!rest.starts_with(kBlockMagic)) {
    // Formats 1 to 5 were text: say so instead of "damaged".
    const std::size_t b = std::min(rest.find_first_not_of(" \n"), rest.size());
    if (b < rest.size() && rest[b] == '#') {
      const std::string_view head =
          rest.substr(b + 1, std::min(rest.find_first_of(" \n", b), rest.size()) - b - 1);
      error("", "this checkpoint is in the text format of an earlier version of nashgrid (" +
                    escape_control(head.substr(0, 48)) + "); this version reads its binary format " +
                    std::to_string(kStateFormatVersion) +
                    " only: run the training again without --resume, or finish it with the version that "
                    "started it");
    }
    fail("not a nashgrid checkpoint block (wrong magic number)");
  }
  if (rest.size() < kHeaderBytes) fail("the file ends inside a block header (a save cut short?)");
  const auto version = static_cast<std::uint32_t>(get_le(rest.data() + 8, 4));
  if (version != kStateFormatVersion)
    error("", "checkpoint format " + std::to_string(version) + ", this version of nashgrid reads format " +
                  std::to_string(kStateFormatVersion) + ": run the training again without --resume");
  const std::uint64_t length = get_le(rest.data() + 12, 8);
  if (length > rest.size() - kHeaderBytes || rest.size() - kHeaderBytes - length < kCheckBytes)
    fail("the file ends inside a block (a save cut short?)");
  const std::string_view block = rest.substr(0, kHeaderBytes + length);
  if (get_le(rest.data() + block.size(), 8) != state_checksum(block)) {
#ifndef FUZZING_BUILD_MODE_UNSAFE_FOR_PRODUCTION  // fuzzers get past it to the items
    fail("checksum mismatch (the file was changed or damaged)");
#endif
  }
  pos_ = next_ + kHeaderBytes;
  end_ = pos_ + length;
  next_ = end_ + kCheckBytes;
}

void StateReader::need(std::size_t n) {
  while (pos_ == end_) open_block();
  last_ = pos_;
  if (end_ - pos_ < n) fail("an item runs past the end of its block");
}

std::uint64_t StateReader::varint() {
  need(1);
  std::uint64_t v = 0;
  for (int shift = 0;; shift += 7) {
    if (pos_ == end_ || shift > 63) fail("bad integer");
    const auto b = static_cast<unsigned char>(bytes_[pos_++]);
    if (shift == 63 && b > 1) fail("bad integer");
    v |= std::uint64_t{b & 0x7fu} << shift;
    if (b < 0x80) return v;
  }
}

void StateReader::tag(std::string_view name) {
  need(2);
  const std::size_t at = pos_;
  bool ok = bytes_[pos_++] == '#';
  const std::uint64_t n = ok ? varint() : 0;
  ok = ok && n == name.size() && end_ - pos_ >= n && std::string_view(bytes_).substr(pos_, n) == name;
  last_ = at;
  if (!ok) fail("expected section '" + std::string(name) + "'");
  pos_ += n;
}

std::uint64_t StateReader::u64() { return varint(); }

std::int64_t StateReader::i64() {
  const std::uint64_t u = varint();
  return static_cast<std::int64_t>((u >> 1) ^ (~(u & 1) + 1));
}

double StateReader::f64() {
  need(8);
  const double v = std::bit_cast<double>(get_le(bytes_.data() + pos_, 8));
  pos_ += 8;
  return v;
}

std::uint64_t StateReader::length(std::size_t item_bytes) {
  const std::uint64_t n = varint();
  if (n > (end_ - pos_) / item_bytes) fail("a table runs past the end of its block");
  return n;
}

void StateReader::f64s(std::span<double> v) {
  const auto n = length(8);
  if (n != v.size()) fail("table of " + std::to_string(n) + " numbers, expected " + std::to_string(v.size()));
  get_words(bytes_.data() + pos_, v);
  pos_ += 8 * n;
}

void StateReader::u64s(std::span<std::uint64_t> v) {
  const auto n = length(8);
  if (n != v.size()) fail("table of " + std::to_string(n) + " counts, expected " + std::to_string(v.size()));
  get_words(bytes_.data() + pos_, v);
  pos_ += 8 * n;
}

void StateReader::finite_f64s(std::span<double> v, const std::string& field, bool probabilities) {
  f64s(v);
  for (std::size_t i = 0; i < v.size(); ++i) {
    if (!std::isfinite(v[i]))
      error(field, "entry " + std::to_string(i) + " is not a finite number (the checkpoint is damaged)");
    if (probabilities && !(v[i] >= -1e-9 && v[i] <= 1 + 1e-9))  // rounding of a learned policy aside
      error(field, "entry " + std::to_string(i) + " is not a probability (the checkpoint is damaged)");
  }
}

std::vector<double> StateReader::f64s() {
  std::vector<double> v(length(8));
  get_words(bytes_.data() + pos_, std::span<double>(v));
  pos_ += 8 * v.size();
  return v;
}

std::string StateReader::str() {
  const auto n = length(1);
  std::string s = bytes_.substr(pos_, n);
  pos_ += n;
  return s;
}

bool StateReader::at_end() const { return pos_ == end_ && next_ >= bytes_.size(); }

}  // namespace nashgrid
