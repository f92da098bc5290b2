#include "nashgrid/equilibrium/lemke_howson.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <string>
#include <type_traits>

#include "nashgrid/core/error.h"
#include "nashgrid/core/random.h"
#include "nashgrid/equilibrium/lemke_howson_workspace.h"
#include "nashgrid/equilibrium/polytope_form.h"
#include "nashgrid/equilibrium/verify.h"

namespace nashgrid {

namespace {

// Why the path is finite. In exact arithmetic the lexicographic rule makes every pivot well
// defined and the path visits each almost-complementary basis pair at most once (von Stengel
// 2007, thm. 3.4 with the perturbation of sec. 3.6), so it ends; kExactPivotGuard only turns a
// bug into an error instead of a hang. In doubles the tie tolerance can misjudge an entry and
// the path can revisit a basis pair and then cycle forever (tests/data/nfg/lh_double_cycle.nfg
// did, until the old limit of 200,000 pivots). Two guards end it: Brent's cycle detection on
// the pair of bases (a cycle of length L starting after mu pivots is found within mu + 2L
// pivots), and a pivot limit proportional to the size of the game. Either makes the double
// path return false, and every caller then solves exactly.
constexpr long kExactPivotGuard = 50000000;

long double_pivot_limit(int m, int n) {
  const long k = m + n;
  return std::max(1000L, 50 * k * k);
}

// 64-bit key of one variable in one of the two bases (Zobrist hashing: the key of a basis
// pair is the xor of its members' keys, updated in O(1) per pivot).
std::uint64_t zobrist(int var, bool in_p) {
  return mix64(static_cast<std::uint64_t>(var) * 2 + (in_p ? 1 : 0) + 0x9e3779b97f4a7c15ULL);
}

template <class Num>
std::uint64_t basis_key(const detail::LexDictionary<Num>& d, bool in_p) {
  std::uint64_t h = 0;
  for (int r = 0; r < d.rows(); ++r) h ^= zobrist(d.basic_var(r), in_p);
  return h;
}

void check_label(int label, int m, int n) {
  if (m <= 0 || n <= 0) throw Error("lemke_howson: the game has no actions");
  if (label < 0 || label >= m + n)
    throw Error("lemke_howson: label " + std::to_string(label) + " outside 0.." + std::to_string(m + n - 1));
}

// Complementary pivoting from the artificial equilibrium (both dictionaries at their slack
// bases). Returns kDone at an equilibrium, kCycle when a basis pair repeats (Brent), kLimit at
// the pivot limit, kUnbounded when the entering column has no positive entry (impossible in
// exact arithmetic, where the polytopes are bounded; in doubles it happens when the tie
// tolerance misjudges entries of a near-degenerate game). `pivots` counts the pivots made.
// A hash collision can only report a false cycle (never miss a true one), which sends a double
// path to the exact method: slower, still right.
template <class Num>
LemkeHowsonWorkspace::Status complementary_pivoting(detail::LexDictionary<Num>& p,
                                                    detail::LexDictionary<Num>& q, int m, int label,
                                                    long limit, long& pivots) {
  using Status = LemkeHowsonWorkspace::Status;
  int entering = label;
  bool in_p = label < m;  // x_k is nonbasic in P; y_{k-m} is nonbasic in Q
  std::uint64_t key = basis_key(p, true) ^ basis_key(q, false);
  // Brent: `saved` is the key at the last power of two; a repeat within the current window of
  // `power` pivots is a cycle. The state is the basis pair plus which side enters next.
  std::uint64_t saved = key ^ (in_p ? 1 : 0);
  long power = 1, lam = 0;
  for (pivots = 0; pivots < limit;) {
    detail::LexDictionary<Num>& d = in_p ? p : q;
    const int c = d.col_of(entering);
    const int r = d.lex_min_ratio(c);
    if (r < 0) return Status::kUnbounded;
    const int leaving = d.basic_var(r);
    d.pivot(r, c);
    ++pivots;
    if (leaving == label) return Status::kDone;
    key ^= zobrist(leaving, in_p) ^ zobrist(entering, in_p);
    entering = leaving;
    in_p = !in_p;
    const std::uint64_t state = key ^ (in_p ? 1 : 0);
    if (state == saved) return Status::kCycle;
    if (++lam == power) {
      saved = state;
      power *= 2;
      lam = 0;
    }
  }
  return Status::kLimit;
}

template <class Num>
std::vector<std::vector<Rational>> exact_path(const std::vector<Num>& a, const std::vector<Num>& b, int m,
                                              int n, int label) {
  detail::LexDictionary<Num> p, q;
  detail::init_polytopes(a.data(), b.data(), m, n, p, q);
  long pivots = 0;
  const auto status = complementary_pivoting(p, q, m, label, kExactPivotGuard, pivots);
  if (status != LemkeHowsonWorkspace::Status::kDone)
    throw SolverError(std::string("lemke_howson: exact path ended without an equilibrium (") +
                      LemkeHowsonWorkspace::status_name(status) + " after " + std::to_string(pivots) +
                      " pivots; internal error)");
  std::vector<std::vector<Rational>> s(2);
  auto normalized = [](const detail::LexDictionary<Num>& d, int first, int count) {
    mpz_class sum = 0;
    std::vector<mpz_class> num(count);
    for (int k = 0; k < count; ++k) {
      num[k] = mpz_class(d.value_num(first + k));
      sum += num[k];
    }
    std::vector<Rational> out(count);
    for (int k = 0; k < count; ++k) {
      out[k] = Rational(num[k], sum);
      out[k].canonicalize();
    }
    return out;
  };
  s[0] = normalized(p, 0, m);
  s[1] = normalized(q, m, n);
  return s;
}

// Each player's regret within 1e-9 of that player's own payoff range, plus the rounding of
// the regret sums (a few ulps of the payoffs' magnitude). A single tolerance from the largest
// range over both players would accept any strategy of a player whose payoffs are ~1e-18
// while the other's are ~50 (Nash value iteration produces such stage games).
bool verifies_per_player(const Bimatrix<double>& g, const StrategyProfile<double>& s) {
  const std::vector<double>* v[2] = {&g.a, &g.b};
  double tol[2];
  for (int p = 0; p < 2; ++p) {
    const auto [lo, hi] = std::minmax_element(v[p]->begin(), v[p]->end());
    const double range = *hi - *lo, mag = std::max(std::abs(*lo), std::abs(*hi));
    tol[p] = 1e-9 * (range > 0 ? range : 1.0) + 64 * 0x1p-52 * mag;
  }
  if (!is_nash(g, s, std::max(tol[0], tol[1]))) return false;
  const auto r = regrets(g, s);
  return r[0] <= tol[0] && r[1] <= tol[1];
}

Bimatrix<Rational> to_rational(const Bimatrix<double>& g) {
  Bimatrix<Rational> q(g.rows, g.cols);
  for (std::size_t k = 0; k < g.a.size(); ++k) {
    if (!std::isfinite(g.a[k]) || !std::isfinite(g.b[k])) throw Error("lemke_howson: payoff is not finite");
    q.a[k] = rational_from_double(g.a[k]);
    q.b[k] = rational_from_double(g.b[k]);
  }
  return q;
}

}  // namespace

std::vector<std::vector<Rational>> lemke_howson_exact_strategies(const Bimatrix<Rational>& game, int label) {
  const int m = game.rows, n = game.cols;
  check_label(label, m, n);
  std::vector<mpz_class> za, zb;
  detail::integer_form(game.a, za);
  detail::integer_form(game.b, zb);
  std::vector<std::int64_t> ia, ib;
  if (detail::to_int64(za, ia) && detail::to_int64(zb, ib)) {
    try {
      return exact_path(ia, ib, m, n, label);
    } catch (const detail::IntegerOverflow&) {
      // fall through to GMP integers
    }
  }
  return exact_path(za, zb, m, n, label);
}

const char* LemkeHowsonWorkspace::status_name(Status s) {
  switch (s) {
    case Status::kDone:
      return "equilibrium";
    case Status::kCycle:
      return "cycle";
    case Status::kLimit:
      return "pivot limit";
    case Status::kUnbounded:
      return "unbounded ray";
  }
  return "?";
}

bool LemkeHowsonWorkspace::solve(std::span<const double> a, std::span<const double> b, int m, int n,
                                 int label, std::span<double> x, std::span<double> y) {
  check_label(label, m, n);
  detail::scale_to_unit_range(a, sa_);
  detail::scale_to_unit_range(b, sb_);
  detail::init_polytopes(sa_.data(), sb_.data(), m, n, p_, q_);
  status_ = complementary_pivoting(p_, q_, m, label, double_pivot_limit(m, n), pivots_);
  if (status_ != Status::kDone) return false;
  double sx = 0, sy = 0;
  for (int i = 0; i < m; ++i) sx += x[i] = std::max(0.0, p_.value_num(i));
  for (int j = 0; j < n; ++j) sy += y[j] = std::max(0.0, q_.value_num(m + j));
  if (!(sx > 0) || !(sy > 0)) return false;
  for (int i = 0; i < m; ++i) x[i] /= sx;
  for (int j = 0; j < n; ++j) y[j] /= sy;
  return true;
}

template <>
Equilibrium<Rational> lemke_howson(const Bimatrix<Rational>& game, int label) {
  Equilibrium<Rational> e;
  e.strategies = lemke_howson_exact_strategies(game, label);
  e.payoffs = expected_payoffs(game, e.strategies);
  return e;
}

template <>
Equilibrium<double> lemke_howson(const Bimatrix<double>& game, int label) {
  const int m = game.rows, n = game.cols;
  check_label(label, m, n);
  Equilibrium<double> e;
  e.strategies = {std::vector<double>(m), std::vector<double>(n)};
  LemkeHowsonWorkspace ws;
  for (std::size_t k = 0; k < game.a.size(); ++k)
    if (!std::isfinite(game.a[k]) || !std::isfinite(game.b[k]))
      throw Error("lemke_howson: payoff is not finite");
  if (!ws.solve(game.a, game.b, m, n, label, e.strategies[0], e.strategies[1]) ||
      !verifies_per_player(game, e.strategies)) {
    const auto exact = lemke_howson_exact_strategies(to_rational(game), label);
    for (int p = 0; p < 2; ++p)
      for (std::size_t a = 0; a < exact[p].size(); ++a) e.strategies[p][a] = exact[p][a].get_d();
  }
  e.payoffs = expected_payoffs(game, e.strategies);
  return e;
}

template <class T>
std::vector<Equilibrium<T>> lemke_howson_all_labels(const Bimatrix<T>& game) {
  std::vector<Equilibrium<T>> out;
  for (int k = 0; k < game.rows + game.cols; ++k) {
    Equilibrium<T> e = lemke_howson(game, k);
    bool seen = false;
    for (const auto& f : out) {
      bool same = true;
      for (int p = 0; p < 2 && same; ++p)
        for (std::size_t a = 0; a < e.strategies[p].size() && same; ++a) {
          if constexpr (std::is_same_v<T, double>)
            same = std::abs(e.strategies[p][a] - f.strategies[p][a]) <= 1e-9;
          else
            same = e.strategies[p][a] == f.strategies[p][a];
        }
      if (same) {
        seen = true;
        break;
      }
    }
    if (!seen) out.push_back(std::move(e));
  }
  return out;
}

template std::vector<Equilibrium<double>> lemke_howson_all_labels(const Bimatrix<double>&);
template std::vector<Equilibrium<Rational>> lemke_howson_all_labels(const Bimatrix<Rational>&);

}  // namespace nashgrid
