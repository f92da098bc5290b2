// Results in a flat byte form, to hand them from one rank of a run to the others
// (core/distributed.h): the same program on the same machine architecture, so numbers travel
// as their raw bytes (doubles bit for bit), strings and vectors with their lengths.
#pragma once

#include <cstdint>
#include <cstring>
#include <optional>
#include <string>
#include <string_view>
#include <type_traits>
#include <vector>

#include "nashgrid/core/error.h"

namespace nashgrid {

class BytePacker {
 public:
  template <class T>
  requires std::is_trivially_copyable_v<T>
  void put(const T& x) { bytes_.append(reinterpret_cast<const char*>(&x), sizeof x); }
  void put(const std::string& s) {
    put<std::uint64_t>(s.size());
    bytes_ += s;
  }
  template <class T>
  void put(const std::vector<T>& v) {
    put<std::uint64_t>(v.size());
    if constexpr (std::is_trivially_copyable_v<T> && !std::is_same_v<T, bool>) {
      if (!v.empty()) bytes_.append(reinterpret_cast<const char*>(v.data()), v.size() * sizeof(T));
    } else {
      for (const auto& x : v) put(x);
    }
  }
  template <class T>
  void put(const std::optional<T>& o) {
    put<char>(o.has_value() ? 1 : 0);
    if (o) put(*o);
  }
  std::string take() { return std::move(bytes_); }

 private:
  std::string bytes_;
};

class ByteReader {
 public:
  explicit ByteReader(std::string_view bytes) : bytes_(bytes) {}
  template <class T>
  requires std::is_trivially_copyable_v<T>
  void get(T& x) {
    need(sizeof x);
    std::memcpy(&x, bytes_.data() + at_, sizeof x);
    at_ += sizeof x;
  }
  void get(std::string& s) {
    const std::size_t n = size();
    need(n);
    s.assign(bytes_.data() + at_, n);
    at_ += n;
  }
  template <class T>
  void get(std::vector<T>& v) {
    const std::size_t n = size();
    if constexpr (std::is_trivially_copyable_v<T> && !std::is_same_v<T, bool>) {
      need(n * sizeof(T));
      v.resize(n);
      if (n > 0) std::memcpy(v.data(), bytes_.data() + at_, n * sizeof(T));
      at_ += n * sizeof(T);
    } else {
      v.resize(n);
      for (auto& x : v) get(x);
    }
  }
  template <class T>
  void get(std::optional<T>& o) {
    char has = 0;
    get(has);
    o.reset();
    if (has) get(o.emplace());
  }
  template <class T>
  T get() {
    T x{};
    get(x);
    return x;
  }
  bool done() const { return at_ == bytes_.size(); }

 private:
  std::size_t size() {
    std::uint64_t n = 0;
    get(n);
    return static_cast<std::size_t>(n);
  }
  void need(std::size_t n) const {
    if (n > bytes_.size() - at_)
      throw Error("a rank's packed result ends early (the ranks run different programs?)");
  }
  std::string_view bytes_;
  std::size_t at_ = 0;
};

}  // namespace nashgrid
