// The method table and solve_game: every method reaches its solver, options are checked with
// the field they belong to, and a bound that stops an enumeration returns the partial list.
#include "nashgrid/equilibrium/solve_methods.h"

#include <gtest/gtest.h>

#include <set>

#include "nashgrid/core/error.h"
#include "nashgrid/core/random.h"
#include "nashgrid/equilibrium/bimatrix.h"
#include "nashgrid/equilibrium/lemke_howson.h"
#include "nashgrid/equilibrium/nfg_io.h"
#include "nashgrid/equilibrium/pure.h"
#include "nashgrid/equilibrium/verify.h"
#include "nashgrid/equilibrium/vertex_enumeration.h"

namespace nashgrid {
namespace {

// Battle of the sexes: two pure equilibria and one mixed one.
NormalFormGame<Rational> battle() {
  return parse_nfg("NFG 1 R \"bos\" { \"1\" \"2\" } { 2 2 }\n2 1 0 0 0 0 1 2\n");
}

NormalFormGame<Rational> random_game(std::vector<int> actions, std::uint64_t seed) {
  NormalFormGame<Rational> g(actions);
  Rng rng(seed);
  for (auto& v : g.payoffs()) v = Rational(static_cast<long>(rng.uniform_int(10)));
  return g;
}

std::string field_of_error(const NormalFormGame<Rational>& g, SolveOptions o) {
  try {
    solve_game(g, o);
  } catch (const InputError& e) {
    EXPECT_TRUE(e.where().file.empty());
    return e.where().field;
  }
  return "(none)";
}

TEST(SolveMethods, EveryNameInTheTableRoundTrips) {
  std::set<std::string> seen;
  for (const auto& m : solve_methods()) {
    EXPECT_TRUE(seen.insert(m.name).second) << m.name;
    EXPECT_EQ(solve_method_named(m.name), m.method);
    EXPECT_STREQ(solve_method_info(m.method).name, m.name);
  }
  EXPECT_EQ(solve_method_names().size(), solve_methods().size());
  EXPECT_THROW(solve_method_named("gnm"), InputError);
  EXPECT_EQ(default_solve_method(2), SolveMethod::kLemkeHowson);
  EXPECT_EQ(default_solve_method(3), SolveMethod::kSimplicial);
  EXPECT_THROW(ce_objective_named("fair"), InputError);
}

TEST(SolveMethods, OptionsAreCheckedWithTheirField) {
  const auto g2 = battle();
  const auto g3 = random_game({2, 2, 2}, 1);
  SolveOptions o;
  o.method = SolveMethod::kLemkeHowson;
  o.label = 4;  // 0..3 on a 2x2 game
  EXPECT_EQ(field_of_error(g2, o), "label");
  o.label = 3;
  EXPECT_EQ(field_of_error(g2, o), "(none)");
  EXPECT_EQ(field_of_error(g3, o), "method");
  o = {};
  o.method = SolveMethod::kMinimax;
  o.exact = true;
  EXPECT_EQ(field_of_error(g2, o), "exact");
  o.method = SolveMethod::kSupport;
  EXPECT_EQ(field_of_error(g3, o), "exact");
  o.exact = false;
  EXPECT_EQ(field_of_error(g3, o), "(none)");
}

// solve_game hands back what each solver gives on its own.
TEST(SolveMethods, EachMethodReturnsItsSolversResult) {
  for (std::uint64_t seed = 1; seed <= 20; ++seed) {
    const auto g = random_game({3, 4}, seed);
    const auto b = to_bimatrix(g);
    SolveOptions o;
    o.method = SolveMethod::kLemkeHowson;
    o.label = static_cast<int>(seed % 7);
    const auto lh = solve_game(g, o);
    ASSERT_EQ(lh.exact.size(), 1u);
    EXPECT_EQ(lh.exact[0].strategies, lemke_howson(b, o.label).strategies);
    o.method = SolveMethod::kAllExtreme;
    const auto all = solve_game(g, o);
    EXPECT_FALSE(all.bounded);
    EXPECT_FALSE(all.stopped);
    ASSERT_EQ(all.exact.size(), extreme_equilibria(b).size());
    o.method = SolveMethod::kPure;
    const auto pure = solve_game(g, o);
    EXPECT_EQ(pure.pure_profiles, pure_equilibrium_profiles(g));
    o.method = SolveMethod::kCorrelated;
    const auto ce = solve_game(g, o);
    double total = 0;
    for (double p : ce.distribution) total += p;
    EXPECT_NEAR(total, 1.0, 1e-9);
    EXPECT_EQ(ce.distribution_payoffs.size(), 2u);
  }
  SolveOptions o;
  o.method = SolveMethod::kSimplicial;
  const auto g3 = random_game({2, 3, 2}, 5);
  const auto s = solve_game(g3, o);
  ASSERT_TRUE(s.certificate.has_value());
  ASSERT_EQ(s.floating.size(), 1u);
  EXPECT_TRUE(is_nash(to_double(g3), s.floating[0].strategies, 1e-6));
}

TEST(SolveMethods, AVertexBoundReturnsThePartialList) {
  const auto g = random_game({6, 6}, 3);
  SolveOptions o;
  o.method = SolveMethod::kAllExtreme;
  o.control.max_vertices = 2;
  const auto r = solve_game(g, o);
  EXPECT_TRUE(r.bounded);
  ASSERT_TRUE(r.stopped.has_value());
  EXPECT_EQ(*r.stopped, EnumerationStopped::kMaxVertices);
  EXPECT_LE(r.exact.size(), extreme_equilibria(to_bimatrix(g)).size());
}

}  // namespace
}  // namespace nashgrid
