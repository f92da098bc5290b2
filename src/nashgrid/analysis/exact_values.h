// Exact values of a stationary profile, stored as an index per entry into a table of the
// distinct rationals. A discounted grid game has few distinct values (63 for the two players of
// a 1,047,554-state open room, whose denominators reach 400 bits), so the table is tiny and a
// state costs 4 bytes per player instead of an mpq_t and its limbs (~250 bytes). Reading an
// entry gives the canonical Rational itself; the ids let evaluation and certificates memoize
// r + beta v per (outcome kind, player, successor value) instead of redoing the arithmetic.
#pragma once

#include <cstddef>
#include <cstdint>
#include <iterator>
#include <vector>

#include "nashgrid/core/rational.h"

namespace nashgrid {

class ExactValues {
 public:
  using Id = std::uint32_t;

  ExactValues();                           // no entries; the table holds 0 (id 0)
  explicit ExactValues(std::size_t size);  // `size` entries, every one 0
  explicit ExactValues(const std::vector<Rational>& values);

  std::size_t size() const { return index_.size(); }
  bool empty() const { return index_.empty(); }
  const Rational& operator[](std::size_t i) const { return table_[index_[i]]; }

  Id id(std::size_t i) const { return index_[i]; }
  const Rational& value(Id id) const { return table_[id]; }
  std::size_t num_distinct() const { return table_.size(); }
  // The id of x, added to the table (in canonical form) if new.
  Id intern(const Rational& x);
  void set(std::size_t i, Id id) { index_[i] = id; }
  void set(std::size_t i, const Rational& x) { index_[i] = intern(x); }

  std::vector<Rational> to_vector() const;
  // Bytes held (index, table and the table's limbs).
  std::size_t memory_bytes() const;

  // Entry by entry equality of the values (not of the ids).
  bool operator==(const ExactValues& o) const;

  class const_iterator {
   public:
    using iterator_category = std::random_access_iterator_tag;
    using value_type = Rational;
    using difference_type = std::ptrdiff_t;
    using pointer = const Rational*;
    using reference = const Rational&;
    const_iterator() = default;
    const_iterator(const ExactValues* v, std::size_t i) : v_(v), i_(i) {}
    reference operator*() const { return (*v_)[i_]; }
    pointer operator->() const { return &(*v_)[i_]; }
    reference operator[](difference_type k) const { return (*v_)[i_ + k]; }
    const_iterator& operator++() { return ++i_, *this; }
    const_iterator operator++(int) { return {v_, i_++}; }
    const_iterator& operator--() { return --i_, *this; }
    const_iterator operator--(int) { return {v_, i_--}; }
    const_iterator& operator+=(difference_type k) { return i_ += k, *this; }
    const_iterator& operator-=(difference_type k) { return i_ -= k, *this; }
    friend const_iterator operator+(const_iterator a, difference_type k) { return a += k; }
    friend const_iterator operator+(difference_type k, const_iterator a) { return a += k; }
    friend const_iterator operator-(const_iterator a, difference_type k) { return a -= k; }
    friend difference_type operator-(const const_iterator& a, const const_iterator& b) {
      return static_cast<difference_type>(a.i_) - static_cast<difference_type>(b.i_);
    }
    friend bool operator==(const const_iterator& a, const const_iterator& b) { return a.i_ == b.i_; }
    friend auto operator<=>(const const_iterator& a, const const_iterator& b) { return a.i_ <=> b.i_; }

   private:
    const ExactValues* v_ = nullptr;
    std::size_t i_ = 0;
  };
  const_iterator begin() const { return {this, 0}; }
  const_iterator end() const { return {this, index_.size()}; }

 private:
  void grow_slots();
  std::vector<Id> index_;
  std::vector<Rational> table_;
  std::vector<std::uint64_t> hash_;  // per id
  std::vector<Id> slots_;            // open addressing over hash_, kEmpty when free
  Rational scratch_;
};

// A hash of a canonical rational's limbs (equal rationals, equal hashes).
std::uint64_t rational_hash(const Rational& x);

}  // namespace nashgrid
