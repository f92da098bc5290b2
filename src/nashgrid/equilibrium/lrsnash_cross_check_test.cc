// Randomized cross-check against lrsnash (lrslib), an independent implementation of the same
// mathematics: on random games up to 8x8 the set of extreme equilibria (pairs of vertices)
// equals lrsnash's, and every Lemke-Howson result from every label lies in it. Games with
// small integer payoffs are deliberately degenerate; lrsnash then lists an equilibrium
// component as several strategies of one player against one of the other, which we expand
// into pairs before comparing (see lrsnash_io.h).
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <set>

#include "nashgrid/core/random.h"
#include "nashgrid/equilibrium/lemke_howson.h"
#include "nashgrid/equilibrium/lrsnash_io.h"
#include "nashgrid/equilibrium/verify.h"
#include "nashgrid/equilibrium/vertex_enumeration.h"

namespace nashgrid {
namespace {

constexpr const char* kLrsnash = "/usr/bin/lrsnash";

// Runs lrsnash on every game file of `dir` (two at a time, one shell for all), leaving
// its output beside each as <file>.out.
void run_lrsnash_on_folder(const std::filesystem::path& dir) {
  const std::string cmd = "cd '" + dir.string() +
                          "' && ls | grep '[.]lrs$' | xargs -P 2 -n 50 sh -c 'for f; do " + kLrsnash +
                          " \"$f\" > \"$f.out\" 2>/dev/null; done' sh";
  ASSERT_EQ(std::system(cmd.c_str()), 0) << cmd;
}

std::string slurp(const std::filesystem::path& p) {
  std::ifstream in(p);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

using Key = std::pair<std::vector<Rational>, std::vector<Rational>>;
struct KeyLess {
  bool operator()(const Key& a, const Key& b) const {
    if (a.first != b.first)
      return std::lexicographical_compare(a.first.begin(), a.first.end(), b.first.begin(), b.first.end());
    return std::lexicographical_compare(a.second.begin(), a.second.end(), b.second.begin(), b.second.end());
  }
};

Bimatrix<Rational> random_game(Rng& rng, int m, int n, int kind) {
  Bimatrix<Rational> g(m, n);
  for (auto* v : {&g.a, &g.b})
    for (auto& q : *v) {
      if (kind == 0)
        q = Rational(static_cast<long>(rng.uniform_int(3)));  // degenerate
      else if (kind == 1)
        q = Rational(static_cast<long>(rng.uniform_int(10)) - 5);  // ties
      else if (kind == 2)
        q = Rational(static_cast<long>(rng.uniform_int(2000001)) - 1000000, 1000000);
      else
        q = rational_from_double(rng.uniform01() * 2 - 1);  // full doubles: GMP path
      q.canonicalize();
    }
  return g;
}

TEST(LrsnashCrossCheck, ExtremeEquilibriaEqualLrsnashAndContainLemkeHowson) {
  if (!std::filesystem::exists(kLrsnash)) GTEST_SKIP() << "lrsnash not installed (Debian package lrslib)";
  const bool sanitized = std::getenv("NASHGRID_SANITIZED") != nullptr;
  const int games = sanitized ? 150 : 1000;
  const auto dir = std::filesystem::temp_directory_path() / ("nashgrid_lrs_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  Rng rng(20240601);
  std::vector<Bimatrix<Rational>> gs;
  std::vector<int> kinds;
  for (int t = 0; t < games; ++t) {
    const int m = 1 + static_cast<int>(rng.uniform_int(8)), n = 1 + static_cast<int>(rng.uniform_int(8));
    const int kind = t % 10 < 4 ? 0 : (t % 10 < 7 ? 1 : (t % 10 < 9 ? 2 : 3));
    gs.push_back(random_game(rng, m, n, kind));
    kinds.push_back(kind);
    std::ofstream(dir / (std::to_string(t) + ".lrs")) << to_lrsnash_input(gs.back());
  }
  run_lrsnash_on_folder(dir);
  int degenerate_seen = 0;
  for (int t = 0; t < games; ++t) {
    const auto& g = gs[t];
    const int m = g.rows, n = g.cols;
    const auto ours = extreme_equilibria(g);
    const auto theirs = parse_lrsnash_output(slurp(dir / (std::to_string(t) + ".lrs.out")), m, n);
    std::set<Key, KeyLess> a, b;
    for (const auto& e : ours) {
      EXPECT_TRUE(is_nash(to_normal_form(g), e.strategies));
      EXPECT_TRUE(a.insert({e.strategies[0], e.strategies[1]}).second) << "duplicate";
    }
    for (const auto& e : theirs) b.insert({e.strategies[0], e.strategies[1]});
    if (ours.size() > 1) ++degenerate_seen;
    ASSERT_EQ(a, b) << "game " << t << " (" << m << "x" << n << ", kind " << kinds[t] << "):\n"
                    << to_lrsnash_input(g);
    for (int k = 0; k < m + n; ++k) {
      const auto s = lemke_howson_exact_strategies(g, k);
      EXPECT_TRUE(a.count({s[0], s[1]})) << "game " << t << " label " << k;
    }
  }
  EXPECT_GT(degenerate_seen, games / 10);
  std::filesystem::remove_all(dir);
}

// The same comparison above the size where extreme_equilibria() switches to reverse search.
TEST(LrsnashCrossCheck, ReverseSearchEqualsLrsnashOnLargerGames) {
  if (!std::filesystem::exists(kLrsnash)) GTEST_SKIP() << "lrsnash not installed (Debian package lrslib)";
  const int games = std::getenv("NASHGRID_SANITIZED") ? 2 : 6;
  const auto dir = std::filesystem::temp_directory_path() / ("nashgrid_lrs_rs_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  Rng rng(20261216);
  std::vector<Bimatrix<Rational>> gs;
  for (int t = 0; t < games; ++t) {
    const int m = kReverseSearchFromActions, n = kReverseSearchFromActions + t % 2;
    gs.push_back(random_game(rng, m, n, t % 3 == 0 ? 1 : 2));
    std::ofstream(dir / (std::to_string(t) + ".lrs")) << to_lrsnash_input(gs.back());
  }
  run_lrsnash_on_folder(dir);
  for (int t = 0; t < games; ++t) {
    const auto& g = gs[t];
    ASSERT_TRUE(use_reverse_search(g.rows, g.cols));
    std::set<Key, KeyLess> a, b;
    for (const auto& e : extreme_equilibria(g))
      EXPECT_TRUE(a.insert({e.strategies[0], e.strategies[1]}).second);
    for (const auto& e : parse_lrsnash_output(slurp(dir / (std::to_string(t) + ".lrs.out")), g.rows, g.cols))
      b.insert({e.strategies[0], e.strategies[1]});
    EXPECT_FALSE(a.empty());
    EXPECT_EQ(a, b) << "game " << t << ":\n" << to_lrsnash_input(g);
  }
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace nashgrid
