// The reverse search against the breadth-first enumeration (an independent search of the same
// polytopes that stores every basis): the same equilibria, in the same order, on hand-checked,
// random and deliberately degenerate games; every result verified as an equilibrium.
#include "nashgrid/equilibrium/reverse_search.h"

#include <gtest/gtest.h>

#include "nashgrid/core/random.h"
#include "nashgrid/equilibrium/support_enumeration.h"
#include "nashgrid/equilibrium/verify.h"
#include "nashgrid/equilibrium/vertex_enumeration.h"

namespace nashgrid {
namespace {

Bimatrix<Rational> game(int m, int n, std::vector<int> a, std::vector<int> b) {
  Bimatrix<Rational> g(m, n);
  for (std::size_t k = 0; k < a.size(); ++k) {
    g.a[k] = a[k];
    g.b[k] = b[k];
  }
  return g;
}

std::string str(const std::vector<Equilibrium<Rational>>& eqs) {
  std::string s;
  for (const auto& e : eqs) {
    for (const auto& v : e.strategies) {
      s += "(";
      for (const auto& q : v) s += to_string(q) + " ";
      s += ")";
    }
    s += " u=" + to_string(e.payoffs[0]) + "," + to_string(e.payoffs[1]) + "\n";
  }
  return s;
}

std::vector<Equilibrium<Rational>> reference(const Bimatrix<Rational>& g) {
  return extreme_equilibria_breadth_first(g);
}

void expect_same(const Bimatrix<Rational>& g, const std::string& what) {
  const auto ours = extreme_equilibria_reverse_search(g);
  const auto ref = reference(g);
  ASSERT_EQ(str(ours), str(ref)) << what;
  for (const auto& e : ours) {
    EXPECT_TRUE(is_nash(to_normal_form(g), e.strategies)) << what;
    EXPECT_EQ(expected_payoffs(g, e.strategies), e.payoffs) << what;
  }
}

TEST(ReverseSearch, BattleOfTheSexes) {
  // A = [[2,0],[0,1]], B = [[1,0],[0,2]]: the two pure profiles and the mixed one where the
  // row player mixes (2/3, 1/3) (column indifferent: x0 = 2 x1) and the column player
  // (1/3, 2/3) (row indifferent: 2 y0 = y1); payoffs 2/3 each.
  const auto g = game(2, 2, {2, 0, 0, 1}, {1, 0, 0, 2});
  EXPECT_EQ(str(extreme_equilibria_reverse_search(g)),
            "(1 0 )(1 0 ) u=2,1\n(2/3 1/3 )(1/3 2/3 ) u=2/3,2/3\n(0 1 )(0 1 ) u=1,2\n");
  expect_same(g, "battle of the sexes");
}

TEST(ReverseSearch, HandGamesAgree) {
  expect_same(game(2, 2, {1, -1, -1, 1}, {-1, 1, 1, -1}), "matching pennies");
  expect_same(game(3, 2, {3, 3, 2, 5, 0, 6}, {3, 2, 2, 6, 3, 1}), "von Stengel 3x2");
  expect_same(game(2, 3, {3, 2, 0, 3, 5, 6}, {3, 2, 3, 2, 6, 1}), "its transpose");
  expect_same(game(2, 3, {0, 0, 0, 0, 0, 0}, {0, 0, 0, 0, 0, 0}), "all zero");
  expect_same(game(3, 3, {1, 1, 1, 1, 1, 1, 0, 0, 0}, {1, 0, 1, 0, 1, 0, 1, 1, 1}), "ties");
  expect_same(game(1, 1, {5}, {-2}), "one action each");
  expect_same(game(1, 4, {1, 2, 2, 0}, {3, 3, 1, 3}), "one row");
}

Bimatrix<Rational> random_game(Rng& rng, int m, int n, int kind) {
  Bimatrix<Rational> g(m, n);
  for (auto* v : {&g.a, &g.b})
    for (auto& q : *v) {
      if (kind == 0)
        q = Rational(static_cast<long>(rng.uniform_int(3)));  // very degenerate
      else if (kind == 1)
        q = Rational(static_cast<long>(rng.uniform_int(10)) - 5);  // ties
      else if (kind == 2)
        q = Rational(static_cast<long>(rng.uniform_int(100)));
      else
        q = rational_from_double(rng.uniform01() * 2 - 1);  // GMP from the start
      q.canonicalize();
    }
  return g;
}

TEST(ReverseSearch, RandomAndDegenerateGamesAgree) {
  Rng rng(20261216);
  const int games = std::getenv("NASHGRID_SANITIZED") ? 150 : 800;
  int several = 0;
  for (int t = 0; t < games; ++t) {
    const int m = 1 + static_cast<int>(rng.uniform_int(7)), n = 1 + static_cast<int>(rng.uniform_int(7));
    const int kind = t % 4;
    const auto g = random_game(rng, m, n, kind);
    expect_same(g, "game " + std::to_string(t) + " kind " + std::to_string(kind));
    if (extreme_equilibria_reverse_search(g).size() > 1) ++several;
    if (testing::Test::HasFatalFailure()) return;
  }
  EXPECT_GT(several, games / 10);
}

TEST(ReverseSearch, DegenerateVerticesCountedOnce) {
  // Integer payoffs 0..2 on 6x6 make many vertices with more tight labels than dimensions;
  // their partners come from face searches, and each vertex must still count once.
  Rng rng(7);
  std::uint64_t faces = 0;
  for (int t = 0; t < 40; ++t) {
    const auto g = random_game(rng, 6, 6, 0);
    expect_same(g, "degenerate game " + std::to_string(t));
    faces += last_reverse_search_stats().face_searches;
  }
  EXPECT_GT(faces, 0u);
}

// Issue 10: is_degenerate against the definition checked directly on 2 x n games (and, by
// symmetry, on their transposes). Player 1's mixed strategies are (1 - p, p); column j pays
// her opponent B(0, j) + p (B(1, j) - B(0, j)). That side is degenerate when at p = 0 or p = 1
// two columns tie at the top, or at some p in (0, 1) three do (such a p is where two of the
// lines cross). Player 2's side: a column where both rows pay the same (a pure strategy with
// two best responses; with two rows no mixed one can have more than two).
bool degenerate_by_definition_2xn(const Bimatrix<Rational>& g) {
  const int n = g.cols;
  for (int j = 0; j < n; ++j)
    if (g.A(0, j) == g.A(1, j)) return true;
  const auto ties_at = [&](const Rational& p) {
    Rational best;
    int count = 0;
    for (int j = 0; j < n; ++j) {
      const Rational v = g.B(0, j) + p * (g.B(1, j) - g.B(0, j));
      if (count == 0 || v > best) {
        best = v;
        count = 1;
      } else if (v == best) {
        ++count;
      }
    }
    return count;
  };
  if (ties_at(Rational(0)) > 1 || ties_at(Rational(1)) > 1) return true;
  for (int j = 0; j < n; ++j)
    for (int k = j + 1; k < n; ++k) {
      const Rational sj = g.B(1, j) - g.B(0, j), sk = g.B(1, k) - g.B(0, k);
      if (sj == sk) continue;
      const Rational p = (g.B(0, k) - g.B(0, j)) / (sj - sk);
      if (p > 0 && p < 1 && ties_at(p) > 2) return true;
    }
  return false;
}

TEST(Degeneracy, MatchesTheDefinitionOn2xnGames) {
  Rng rng(20261222);
  int degenerate = 0, nondegenerate = 0;
  for (int t = 0; t < 900; ++t) {
    const int n = 2 + t % 4;
    const auto g = random_game(rng, 2, n, t % 3 == 2 ? 2 : t % 3);  // payoffs 0..2, -5..4, 0..99
    const bool want = degenerate_by_definition_2xn(g);
    EXPECT_EQ(is_degenerate(g), want) << "game " << t;
    EXPECT_EQ(is_degenerate(g.transposed()), want) << "transposed game " << t;
    (want ? degenerate : nondegenerate) += 1;
  }
  EXPECT_GT(degenerate, 100);
  EXPECT_GT(nondegenerate, 100);
  // Hand cases: a 3x3 game with a tie only in a mixed strategy's best responses: the row
  // mixing rows 0 and 1 equally makes all three columns pay 1 (support 2, three best responses).
  EXPECT_TRUE(is_degenerate(game(3, 3, {1, 0, 0, 0, 1, 0, 0, 0, 1}, {2, 1, 0, 0, 1, 2, 0, 0, 3})));
  EXPECT_FALSE(is_degenerate(game(2, 2, {1, -1, -1, 1}, {-1, 1, 1, -1})));  // matching pennies
  EXPECT_TRUE(is_degenerate(game(2, 3, {0, 0, 0, 0, 0, 0}, {0, 0, 0, 0, 0, 0})));
  // Support enumeration misses equilibria of a degenerate game, checked by hand: the column
  // player is indifferent everywhere (B's rows are constant), the row player plays matching.
  // Against y = (1/2, 1/2) both rows pay 1/2, so (T, y) and (B, y) are extreme equilibria too;
  // support enumeration (equal support sizes) finds only (T, L) and (B, R).
  const auto missing = game(2, 2, {1, 0, 0, 1}, {2, 2, 1, 1});
  EXPECT_TRUE(is_degenerate(missing));
  EXPECT_EQ(str(support_enumeration(missing)), "(1 0 )(1 0 ) u=1,2\n(0 1 )(0 1 ) u=1,1\n");
  EXPECT_EQ(str(extreme_equilibria_reverse_search(missing)),
            "(1 0 )(1 0 ) u=1,2\n(1 0 )(1/2 1/2 ) u=1/2,2\n(0 1 )(1/2 1/2 ) u=1/2,1\n(0 1 )(0 1 ) u=1,1\n");
  // Generic payoffs: nondegenerate (with probability one); the control bounds the walk.
  const auto generic = random_game(rng, 8, 8, 3);
  EXPECT_FALSE(is_degenerate(generic));
  EnumerationControl control;
  control.max_vertices = 5;
  EXPECT_THROW(is_degenerate(generic, control), EnumerationStopped);
}

TEST(ReverseSearch, StopsWhenTold) {
  Rng rng(3);
  const auto g = random_game(rng, 9, 9, 2);
  EnumerationControl control;
  std::uint64_t seen = 0;
  control.keep_going = [&](std::uint64_t bases) {
    seen = bases;
    return bases < 512;
  };
  EXPECT_THROW(extreme_equilibria_reverse_search(g, control), EnumerationStopped);
  EXPECT_EQ(seen, 512u);
}

// Issue 10, item 15c: a bound on the bases or the time stops the search with the equilibria
// found so far: exactly max_vertices bases visited, every one found a true extreme equilibrium
// of the complete list, in its order; a bound the search does not reach changes nothing. The
// bounded enumeration of a small game (breadth-first without bounds) runs by reverse search.
TEST(ReverseSearch, BoundsStopWithWhatWasFound) {
  Rng rng(21);
  for (int t = 0; t < 6; ++t) {
    const int m = 3 + static_cast<int>(rng.uniform_int(10)), n = 3 + static_cast<int>(rng.uniform_int(10));
    const auto g = random_game(rng, m, n, t % 3 == 0 ? 1 : 2);
    const auto full = extreme_equilibria(g);
    ASSERT_EQ(str(extreme_equilibria_reverse_search(g)), str(full));
    const std::uint64_t total = last_reverse_search_stats().bases;
    ASSERT_GT(total, 3u) << t;
    const std::string all = str(full);
    for (const std::uint64_t k : {std::uint64_t{1}, total / 2, total - 1, total}) {
      EnumerationControl control;
      control.max_vertices = k;
      try {
        const auto same = extreme_equilibria(g, control);
        EXPECT_EQ(k, total) << t;  // only a bound the search does not pass lets it finish
        EXPECT_EQ(str(same), all) << t;
      } catch (const EnumerationStopped& stop) {
        EXPECT_LT(k, total) << t;
        EXPECT_EQ(stop.reason, EnumerationStopped::kMaxVertices);
        EXPECT_EQ(stop.bases, k) << t;
        EXPECT_LE(stop.found.size(), full.size());
        // A subsequence of the complete list: each one in it, in its order.
        std::size_t at = 0;
        for (const auto& e : stop.found) {
          const std::string one = str({e});
          while (at < full.size() && str({full[at]}) != one) ++at;
          EXPECT_LT(at, full.size()) << t << ": " << one << " is not in\n" << all;
        }
      }
    }
  }
  // A deadline already passed stops the search at its first check (256 bases).
  const auto big = random_game(rng, 12, 12, 2);
  EnumerationControl control;
  control.deadline = std::chrono::steady_clock::now();
  try {
    extreme_equilibria(big, control);
    ADD_FAILURE() << "no stop";
  } catch (const EnumerationStopped& stop) {
    EXPECT_EQ(stop.reason, EnumerationStopped::kTimeLimit);
    EXPECT_EQ(stop.bases, 256u);
  }
}

// The same for the support enumeration of two players (issue 10, item 15c): a deadline stops
// it (checked every 64 pairs of supports) with the equilibria of the pairs it went through, a
// prefix of the complete list; a deadline far away changes nothing.
TEST(SupportEnumeration, DeadlineStopsWithAPrefixOfTheList) {
  Rng rng(22);
  const auto g = random_game(rng, 9, 9, 1);
  const auto full = support_enumeration(g);
  ASSERT_GT(full.size(), 1u);
  EXPECT_EQ(str(support_enumeration(g, std::chrono::steady_clock::now() + std::chrono::hours(1))), str(full));
  try {
    support_enumeration(g, std::chrono::steady_clock::now());
    ADD_FAILURE() << "no stop";
  } catch (const EnumerationStopped& stop) {
    EXPECT_EQ(stop.reason, EnumerationStopped::kTimeLimit);
    EXPECT_EQ(stop.bases, 64u);
    ASSERT_LE(stop.found.size(), full.size());
    EXPECT_EQ(str(stop.found), str({full.begin(), full.begin() + static_cast<long>(stop.found.size())}));
  }
}

TEST(ReverseSearch, MemoryLimitIsAClearError) {
  Rng rng(4);
  const auto g = random_game(rng, 9, 9, 3);
  EnumerationControl control;
  control.max_memory = 1000;  // not even two dictionaries
  try {
    extreme_equilibria_reverse_search(g, control);
    FAIL() << "no error";
  } catch (const ResourceLimitError& e) {
    EXPECT_NE(std::string(e.what()).find("memory limit"), std::string::npos) << e.what();
  }
}

TEST(ReverseSearch, LargerGamesAgree) {
  // Above the size where extreme_equilibria() switches to the reverse search.
  Rng rng(6);
  for (int t = 0; t < 6; ++t) {
    const int m = kReverseSearchFromActions + t % 2, n = kReverseSearchFromActions;
    expect_same(random_game(rng, m, n, t % 4), "large game " + std::to_string(t));
  }
}

TEST(ReverseSearch, MemoryStaysSmallOnLargerGames) {
  // 12x12 random games have thousands of vertices; the search holds one path of dictionaries.
  Rng rng(5);
  const auto g = random_game(rng, 12, 12, 2);
  const auto eqs = extreme_equilibria_reverse_search(g);
  EXPECT_FALSE(eqs.empty());
  for (const auto& e : eqs) EXPECT_TRUE(is_nash(to_normal_form(g), e.strategies));
  const auto s = last_reverse_search_stats();
  EXPECT_GT(s.bases, 1000u);
  EXPECT_LT(s.peak_bytes, std::size_t{4} << 20);
}

}  // namespace
}  // namespace nashgrid
