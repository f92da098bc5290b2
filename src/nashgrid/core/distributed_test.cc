// The communicator of core/distributed.h: blocks that cover a range once, and the collectives
// of K ranks as threads (ThreadGroup) against what they must deliver.
#include "nashgrid/core/distributed.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numeric>
#include <thread>

#include "nashgrid/core/byte_pack.h"
#include "nashgrid/core/error.h"

namespace nashgrid {
namespace {

TEST(Distributed, BlocksCoverTheRangeOnceInRankOrderAndDifferByAtMostOne) {
  for (std::size_t count : {0u, 1u, 2u, 5u, 17u, 1000u})
    for (int size : {1, 2, 3, 7}) {
      std::size_t next = 0, smallest = count, largest = 0;
      for (int r = 0; r < size; ++r) {
        auto [lo, hi] = block_of(count, r, size);
        EXPECT_EQ(lo, next) << count << " " << size;
        EXPECT_LE(lo, hi);
        next = hi;
        smallest = std::min(smallest, hi - lo);
        largest = std::max(largest, hi - lo);
        EXPECT_EQ(block_counts(count, size)[r], hi - lo);
      }
      EXPECT_EQ(next, count);
      EXPECT_LE(largest - smallest, 1u);
    }
}

TEST(Distributed, OneProcessIsRankZeroOfOneAndCopies) {
  SingleProcess p;
  EXPECT_EQ(p.rank(), 0);
  EXPECT_EQ(p.size(), 1);
  std::vector<double> mine{1.5, -2};
  EXPECT_EQ(p.allgather(std::span<const double>(mine)), mine);
  EXPECT_EQ(p.allgather_strings("abc"), std::vector<std::string>{"abc"});
  EXPECT_EQ(p.bytes_received(), 0u);
  EXPECT_EQ(&current_communicator(), &world());  // nothing set: one process
}

TEST(Distributed, ThreadGroupGathersEveryRanksRangeInRankOrder) {
  for (int K : {1, 2, 3, 5}) {
    ThreadGroup group(K);
    std::vector<std::vector<int>> got(K);
    std::vector<std::vector<std::string>> strings(K);
    std::vector<std::string> cast(K);
    std::vector<std::thread> ts;
    for (int r = 0; r < K; ++r)
      ts.emplace_back([&, r] {
        ScopedCommunicator use(group.rank(r));
        Communicator& c = current_communicator();
        EXPECT_EQ(c.rank(), r);
        EXPECT_EQ(c.size(), K);
        // rank r gives r values r*10, r*10+1, ...: unequal counts, one rank gives none.
        std::vector<int> mine(static_cast<std::size_t>(r));
        std::iota(mine.begin(), mine.end(), r * 10);
        got[r] = c.allgather(std::span<const int>(mine));
        strings[r] =
            c.allgather_strings(std::string(static_cast<std::size_t>(r), 'a' + static_cast<char>(r)));
        cast[r] = r == K - 1 ? "from the last" : "";
        c.broadcast(cast[r], K - 1);
        c.barrier();
      });
    for (auto& t : ts) t.join();
    std::vector<int> expected;
    for (int r = 0; r < K; ++r)
      for (int i = 0; i < r; ++i) expected.push_back(r * 10 + i);
    for (int r = 0; r < K; ++r) {
      EXPECT_EQ(got[r], expected) << K << " " << r;
      ASSERT_EQ(strings[r].size(), static_cast<std::size_t>(K));
      for (int q = 0; q < K; ++q)
        EXPECT_EQ(strings[r][q], std::string(static_cast<std::size_t>(q), 'a' + static_cast<char>(q)));
      EXPECT_EQ(cast[r], "from the last");
      if (K > 1) {
        EXPECT_GT(group.rank(r).bytes_received(), 0u);
      }
    }
  }
}

TEST(Distributed, BytesPackedAreReadBackAsTheyWere) {
  BytePacker p;
  const std::vector<double> xs{0.1, -0.0, 1e300, std::nan("")};
  const std::vector<std::vector<std::string>> nested{{"a", ""}, {}, {"bc"}};
  p.put(std::int64_t{-7});
  p.put(xs);
  p.put(nested);
  p.put(std::optional<int>());
  p.put(std::optional<int>(3));
  const std::string bytes = p.take();
  ByteReader r(bytes);
  EXPECT_EQ(r.get<std::int64_t>(), -7);
  const auto ys = r.get<std::vector<double>>();
  ASSERT_EQ(ys.size(), xs.size());
  EXPECT_EQ(std::memcmp(ys.data(), xs.data(), xs.size() * sizeof(double)), 0);  // bit for bit, NaN too
  EXPECT_EQ(r.get<std::vector<std::vector<std::string>>>(), nested);
  EXPECT_FALSE(r.get<std::optional<int>>().has_value());
  EXPECT_EQ(r.get<std::optional<int>>(), std::optional<int>(3));
  EXPECT_TRUE(r.done());
  ByteReader short_one(std::string_view(bytes).substr(0, 12));
  short_one.get<std::int64_t>();
  EXPECT_THROW(short_one.get<std::vector<double>>(), Error);
}

// Items i = 0..count-1 shared over K ranks (threads); item `bad` throws an InputError.
std::vector<std::string> items_on_ranks(int K, std::size_t count, std::size_t bad) {
  ThreadGroup group(K);
  std::vector<std::string> got(K);
  std::vector<std::thread> ts;
  for (int r = 0; r < K; ++r)
    ts.emplace_back([&, r] {
      try {
        auto all = share_items(group.rank(r), count, [&](std::size_t i) {
          // items run alone: a collective in one of them must not reach the group
          EXPECT_EQ(current_communicator().size(), 1);
          if (i == bad) throw InputError({"f.yaml", 4, 2, "x"}, "item " + std::to_string(i));
          return std::string(i, static_cast<char>('a' + i));
        });
        for (const auto& a : all) got[r] += a + "|";
      } catch (const InputError& e) {
        got[r] = std::string("InputError ") + e.what();
      }
    });
  for (auto& t : ts) t.join();
  return got;
}

TEST(Distributed, ItemsSharedOutReachEveryRankInOrderAndAnErrorEveryRankAlike) {
  std::string all;
  for (std::size_t i = 0; i < 7; ++i) all += std::string(i, static_cast<char>('a' + i)) + "|";
  const std::string error = std::string("InputError ") + InputError({"f.yaml", 4, 2, "x"}, "item 5").what();
  for (int K : {1, 2, 3, 8}) {
    for (const auto& g : items_on_ranks(K, 7, 99)) EXPECT_EQ(g, all) << K;
    for (const auto& g : items_on_ranks(K, 7, 5)) EXPECT_EQ(g, error) << K;
  }
}

}  // namespace
}  // namespace nashgrid
