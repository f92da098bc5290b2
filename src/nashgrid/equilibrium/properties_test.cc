// Property tests (rapidcheck): every equilibrium returned verifies exactly; in a symmetric
// game (B = A^T) the set of extreme equilibria is closed under exchanging the players;
// permuting a player's actions permutes the equilibria; the double methods agree with the
// exact ones.
#include <gtest/gtest.h>
#include <rapidcheck.h>
#include <rapidcheck/gtest.h>

#include <algorithm>
#include <set>

#include "nashgrid/equilibrium/lemke_howson.h"
#include "nashgrid/equilibrium/pure.h"
#include "nashgrid/equilibrium/support_enumeration.h"
#include "nashgrid/equilibrium/verify.h"
#include "nashgrid/equilibrium/vertex_enumeration.h"

namespace nashgrid {
namespace {

using Profile = std::vector<std::vector<Rational>>;

rc::Gen<Bimatrix<Rational>> small_integer_game(int max_size, int values) {
  return rc::gen::exec([=] {
    const int m = *rc::gen::inRange(1, max_size + 1), n = *rc::gen::inRange(1, max_size + 1);
    Bimatrix<Rational> g(m, n);
    for (auto* v : {&g.a, &g.b})
      for (auto& q : *v) q = *rc::gen::inRange(-values, values + 1);
    return g;
  });
}

std::set<Profile> as_set(const std::vector<Equilibrium<Rational>>& eqs) {
  std::set<Profile> s;
  for (const auto& e : eqs) s.insert(e.strategies);
  return s;
}

RC_GTEST_PROP(Properties, EveryResultVerifies, ()) {
  const auto g = *small_integer_game(5, 3);
  const auto nf = to_normal_form(g);
  const auto eqs = extreme_equilibria(g);
  RC_ASSERT(!eqs.empty());  // Nash's theorem; the equilibrium set's extreme points exist
  for (const auto& e : eqs) {
    RC_ASSERT(is_nash(nf, e.strategies));
    RC_ASSERT(expected_payoffs(nf, e.strategies) == e.payoffs);
  }
  for (int k = 0; k < g.rows + g.cols; ++k) RC_ASSERT(is_nash(nf, lemke_howson(g, k).strategies));
  // pure equilibria are exactly the extreme equilibria with pure strategies
  std::size_t pure_in_set = 0;
  for (const auto& e : eqs) {
    bool pure = true;
    for (const auto& s : e.strategies) pure = pure && std::count(s.begin(), s.end(), Rational(1)) == 1;
    pure_in_set += pure;
  }
  RC_ASSERT(pure_equilibria(nf).size() == pure_in_set);
}

RC_GTEST_PROP(Properties, SymmetricGamesHaveSymmetricEquilibriumSets, ()) {
  const int n = *rc::gen::inRange(1, 6);
  Bimatrix<Rational> g(n, n);
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) g.A(i, j) = *rc::gen::inRange(-2, 3);
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) g.B(i, j) = g.A(j, i);
  const auto s = as_set(extreme_equilibria(g));
  bool has_symmetric = false;
  for (const auto& p : s) {
    RC_ASSERT(s.count(Profile{p[1], p[0]}) == 1u);
    has_symmetric = has_symmetric || p[0] == p[1];
  }
  RC_ASSERT(has_symmetric);  // every symmetric game has a symmetric equilibrium (Nash 1951)
}

RC_GTEST_PROP(Properties, PermutingActionsPermutesEquilibria, ()) {
  const auto g = *small_integer_game(5, 3);
  std::vector<int> pr(g.rows), pc(g.cols);
  for (int i = 0; i < g.rows; ++i) pr[i] = i;
  for (int j = 0; j < g.cols; ++j) pc[j] = j;
  std::vector<int> rows = pr, cols = pc;
  for (int i = g.rows - 1; i > 0; --i) std::swap(rows[i], rows[*rc::gen::inRange(0, i + 1)]);
  for (int j = g.cols - 1; j > 0; --j) std::swap(cols[j], cols[*rc::gen::inRange(0, j + 1)]);
  Bimatrix<Rational> h(g.rows, g.cols);  // h's action i is g's action rows[i]
  for (int i = 0; i < g.rows; ++i)
    for (int j = 0; j < g.cols; ++j) {
      h.A(i, j) = g.A(rows[i], cols[j]);
      h.B(i, j) = g.B(rows[i], cols[j]);
    }
  std::set<Profile> mapped;
  for (const auto& e : extreme_equilibria(g)) {
    Profile p{std::vector<Rational>(g.rows), std::vector<Rational>(g.cols)};
    for (int i = 0; i < g.rows; ++i) p[0][i] = e.strategies[0][rows[i]];
    for (int j = 0; j < g.cols; ++j) p[1][j] = e.strategies[1][cols[j]];
    mapped.insert(p);
  }
  RC_ASSERT(mapped == as_set(extreme_equilibria(h)));
}

RC_GTEST_PROP(Properties, DoublesAgreeWithExact, ()) {
  const auto g = *small_integer_game(6, 4);
  Bimatrix<double> d(g.rows, g.cols);
  for (std::size_t k = 0; k < g.a.size(); ++k) {
    d.a[k] = g.a[k].get_d() / 7.0;  // a scale that is not a power of two
    d.b[k] = g.b[k].get_d() * 3.0 + 1.0;
  }
  const auto exact = extreme_equilibria(g);
  const auto fp = extreme_equilibria(d);
  RC_ASSERT(exact.size() == fp.size());
  for (std::size_t k = 0; k < exact.size(); ++k)
    for (int p = 0; p < 2; ++p)
      for (std::size_t a = 0; a < exact[k].strategies[p].size(); ++a)
        RC_ASSERT(std::abs(exact[k].strategies[p][a].get_d() - fp[k].strategies[p][a]) < 1e-9);
}

}  // namespace
}  // namespace nashgrid

namespace nashgrid {
namespace {

// Fine rational payoffs (k / 10^6): nondegenerate with overwhelming probability, where
// support enumeration finds exactly the extreme equilibria.
RC_GTEST_PROP(Properties, SupportEnumerationEqualsVertexEnumerationWhenNondegenerate, ()) {
  const int m = *rc::gen::inRange(1, 6), n = *rc::gen::inRange(1, 6);
  Bimatrix<Rational> g(m, n);
  for (auto* v : {&g.a, &g.b})
    for (auto& q : *v) {
      q = Rational(*rc::gen::inRange(-1000000, 1000001), 1000000);
      q.canonicalize();
    }
  const auto se = support_enumeration(g);
  for (const auto& e : se) RC_ASSERT(is_nash(to_normal_form(g), e.strategies));
  RC_ASSERT(as_set(se) == as_set(extreme_equilibria(g)));
  Bimatrix<double> d(m, n);
  for (std::size_t k = 0; k < g.a.size(); ++k) d.a[k] = g.a[k].get_d(), d.b[k] = g.b[k].get_d();
  RC_ASSERT(support_enumeration(d).size() == se.size());
}

}  // namespace
}  // namespace nashgrid
