// The communicator of core/distributed.h: blocks that cover a range once, and the collectives
// of K ranks as threads (ThreadGroup) against what they must deliver.
#include "nashgrid/core/distributed.h"

#include <gtest/gtest.h>

#include <numeric>
#include <thread>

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

}  // namespace
}  // namespace nashgrid
