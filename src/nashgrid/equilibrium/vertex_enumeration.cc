#include "nashgrid/equilibrium/vertex_enumeration.h"

#include <algorithm>
#include <cmath>
#include <numeric>

#include "nashgrid/core/error.h"
#include "nashgrid/equilibrium/polytope_form.h"
#include "nashgrid/equilibrium/reverse_search.h"
#include "nashgrid/equilibrium/verify.h"
#include "nashgrid/equilibrium/vertex_search.h"

namespace nashgrid {

namespace detail {

template <class Num>
void VertexSearch<Num>::run(const LexDictionary<Num>& start, int coord_first, int dim,
                            PolytopeVertices<Num>& out) {
  out.dim = dim;
  out.masks.clear();
  out.coords.clear();
  bases_.clear();
  vertices_.clear();
  std::size_t head = 0, tail = 0;
  // Appends a copy of d (which may be an element of the queue itself: growing the queue
  // would invalidate it, so it is copied before the queue grows) with its explored mask.
  auto push = [&](const LexDictionary<Num>& d, std::uint64_t explored) {
    if (tail == queue_.size()) {
      LexDictionary<Num> copy = d;
      queue_.push_back(std::move(copy));
    } else {
      queue_[tail] = d;
    }
    if (explored_.size() <= tail) explored_.resize(tail + 1);
    explored_[tail] = explored;
    ++tail;
  };
  bases_.insert(start.basis_mask(), 0);
  push(start, 0);
  while (head < tail) {
    // Record the vertex of this basis: its tight labels are the nonbasic variables and the
    // basic ones at zero (degenerate).
    {
      const LexDictionary<Num>& d = queue_[head];
      std::uint64_t tight = 0;
      for (int c = 0; c < d.cols(); ++c) tight |= std::uint64_t{1} << d.nonbasic_var(c);
      for (int r = 0; r < d.rows(); ++r)
        if (LexDictionary<Num>::sign(d.rhs(r)) == 0) tight |= std::uint64_t{1} << d.basic_var(r);
      bool origin = true;
      for (int k = 0; k < dim; ++k)
        if (d.is_basic(coord_first + k) && LexDictionary<Num>::sign(d.value_num(coord_first + k)) != 0)
          origin = false;
      if (!origin && vertices_.insert(tight, 0) < 0) {
        out.masks.push_back(tight);
        for (int k = 0; k < dim; ++k) {
          const Num& v = d.value_num(coord_first + k);
          if constexpr (std::is_same_v<Num, double>)
            out.coords.push_back(v > 0 ? v : 0.0);
          else
            out.coords.push_back(v);
        }
      }
    }
    const int cols = queue_[head].cols();
    const std::uint64_t here = queue_[head].basis_mask();
    for (int c = 0; c < cols; ++c) {
      LexDictionary<Num>& d = queue_[head];
      const int entering = d.nonbasic_var(c);
      if ((explored_[head] >> entering) & 1) continue;
      const int r = d.lex_min_ratio(c);
      if (r < 0) continue;  // unbounded edge; the polytopes here are bounded
      const int leaving = d.basic_var(r);
      const std::uint64_t next = here ^ (std::uint64_t{1} << leaving) ^ (std::uint64_t{1} << entering);
      // Lexicographic pivots are reversible: from `next`, entering `leaving` comes back here,
      // so that edge needs no ratio test when `next` is processed.
      const int known = bases_.insert(next, static_cast<int>(tail));
      if (known >= 0) {
        if (static_cast<std::size_t>(known) > head) explored_[known] |= std::uint64_t{1} << leaving;
        continue;
      }
      push(queue_[head], std::uint64_t{1} << leaving);  // the edge back to this basis is known
      queue_[tail - 1].pivot(r, c);
    }
    ++head;
  }
}

static bool lex_greater(const std::vector<std::vector<Rational>>& s,
                        const std::vector<std::vector<Rational>>& t) {
  for (int p = 0; p < 2; ++p)
    for (std::size_t a = 0; a < s[p].size(); ++a)
      if (s[p][a] != t[p][a]) return s[p][a] > t[p][a];
  return false;
}

void sort_extreme_equilibria(std::vector<Equilibrium<Rational>>& eqs) {
  std::sort(eqs.begin(), eqs.end(),
            [](const auto& e, const auto& f) { return lex_greater(e.strategies, f.strategies); });
}

// u_0 = x^T A y via a best response row of the support; exact.
Rational exact_payoff(const Bimatrix<Rational>& g, const std::vector<Rational>& x,
                      const std::vector<Rational>& y, bool row_player) {
  Rational u = 0;
  if (row_player) {
    int i = 0;
    while (x[i] == 0) ++i;
    for (int j = 0; j < g.cols; ++j)
      if (y[j] != 0) u += g.A(i, j) * y[j];
  } else {
    int j = 0;
    while (y[j] == 0) ++j;
    for (int i = 0; i < g.rows; ++i)
      if (x[i] != 0) u += g.B(i, j) * x[i];
  }
  return u;
}

template class VertexSearch<double>;
template class VertexSearch<std::int64_t>;
template class VertexSearch<mpz_class>;

}  // namespace detail

namespace {

void check_size(int m, int n) {
  if (m <= 0 || n <= 0) throw Error("extreme_equilibria: the game has no actions");
  if (m + n > 64) throw Error("extreme_equilibria: more than 64 actions in all");
}

using detail::Int128;

mpz_class to_mpz(Int128 v) {
  const bool negative = v < 0;
  const auto u = negative ? -static_cast<detail::UInt128>(v) : static_cast<detail::UInt128>(v);
  mpz_class z = static_cast<unsigned long>(u >> 64);
  z <<= 64;
  z += static_cast<unsigned long>(static_cast<std::uint64_t>(u));
  if (negative) z = -z;
  return z;
}

Rational fraction(const mpz_class& num, const mpz_class& den) {
  Rational q(num, den);
  q.canonicalize();
  return q;
}

template <class Num>
std::vector<Rational> normalize_exact(const Num* c, int dim) {
  std::vector<Rational> out(dim);
  if constexpr (std::is_same_v<Num, std::int64_t>) {
    // the coordinates are nonnegative int64, so up to 64 of them sum within 128 bits
    Int128 sum = 0;
    for (int k = 0; k < dim; ++k) sum += c[k];
    const mpz_class total = to_mpz(sum);
    for (int k = 0; k < dim; ++k)
      if (c[k] != 0) out[k] = fraction(mpz_class(static_cast<long>(c[k])), total);
  } else {
    mpz_class sum = 0;
    for (int k = 0; k < dim; ++k) sum += mpz_class(c[k]);
    for (int k = 0; k < dim; ++k) out[k] = fraction(mpz_class(c[k]), sum);
  }
  return out;
}

// Per-thread reusable storage of the exact enumeration, so that repeated calls do not
// allocate dictionaries and queues again (results do not depend on it: pure function).
template <class Num>
struct ExactWork {
  std::vector<Num> a, b;
  // When the payoffs are integers copied as they are plus an offset (original = stored +
  // offset), payoffs of a vertex pair are computed in 128-bit integers instead of rationals.
  bool offset_form = false;
  std::int64_t offset_a = 0, offset_b = 0;
  detail::LexDictionary<Num> p, q;
  detail::VertexSearch<Num> search;
  detail::PolytopeVertices<Num> vp, vq;
  void run(int m, int n) {
    detail::init_polytopes(a.data(), b.data(), m, n, p, q);
    search.run(p, 0, m, vp);
    search.run(q, m, n, vq);
  }
};

// Integer payoffs that fit in a long go straight to int64 (the common case); anything else
// through GMP's integer form.
bool small_integers(const std::vector<Rational>& in, std::vector<std::int64_t>& out, std::int64_t& offset) {
  constexpr long kMax = 1L << 20;
  out.resize(in.size());
  long lo = 0;
  for (std::size_t k = 0; k < in.size(); ++k) {
    if (in[k].get_den() != 1 || !in[k].get_num().fits_slong_p()) return false;
    const long v = in[k].get_num().get_si();
    if (v > kMax || v < -kMax) return false;
    out[k] = v;
    lo = k == 0 ? v : std::min(lo, v);
  }
  for (auto& v : out) v = v - lo + 1;
  offset = lo - 1;
  return true;
}

template <class Num>
std::vector<Equilibrium<Rational>> equilibria_from(const ExactWork<Num>& w, const Bimatrix<Rational>& game);

std::vector<Equilibrium<Rational>> exact_equilibria(const Bimatrix<Rational>& game) {
  const int m = game.rows, n = game.cols;
  thread_local ExactWork<std::int64_t> w64;
  bool ints = small_integers(game.a, w64.a, w64.offset_a) && small_integers(game.b, w64.b, w64.offset_b);
  w64.offset_form = ints;
  std::vector<mpz_class> za, zb;
  if (!ints) {
    detail::integer_form(game.a, za);
    detail::integer_form(game.b, zb);
    ints = detail::to_int64(za, w64.a) && detail::to_int64(zb, w64.b);
  }
  if (ints) {
    try {
      w64.run(m, n);
      return equilibria_from(w64, game);
    } catch (const detail::IntegerOverflow&) {
      // retry in GMP integers
    }
  }
  if (za.empty()) {
    detail::integer_form(game.a, za);
    detail::integer_form(game.b, zb);
  }
  thread_local ExactWork<mpz_class> wz;
  wz.a = std::move(za);
  wz.b = std::move(zb);
  wz.run(m, n);
  return equilibria_from(wz, game);
}

int compare_tol(double a, double b) {
  if (std::abs(a - b) <= 1e-9) return 0;
  return a < b ? -1 : 1;
}

// Payoff of one player at the vertex pair in the offset form: sum_j A'(i, j) c_j / sum_j c_j
// + offset for any i in the support of the other strategy (all such rows are best responses).
Rational offset_payoff(const std::int64_t* own, std::size_t stride_i, std::size_t stride_j,
                       const std::int64_t* support, const std::int64_t* c, int dim, std::int64_t offset) {
  int i = 0;
  while (support[i] == 0) ++i;
  Int128 num = 0, den = 0;
  for (int j = 0; j < dim; ++j) {
    num += static_cast<Int128>(own[i * stride_i + j * stride_j]) * c[j];
    den += c[j];
  }
  return fraction(to_mpz(num), to_mpz(den)) + offset;
}

template <class Num>
std::vector<Equilibrium<Rational>> equilibria_from(const ExactWork<Num>& w, const Bimatrix<Rational>& game) {
  const int m = game.rows, n = game.cols;
  const std::uint64_t all = (m + n == 64) ? ~std::uint64_t{0} : ((std::uint64_t{1} << (m + n)) - 1);
  // Only the vertices in some completely labeled pair are converted to rationals (a vertex in
  // two pairs is converted twice, which costs what a copy would).
  std::vector<Equilibrium<Rational>> out;
  for (std::size_t u = 0; u < w.vp.size(); ++u)
    for (std::size_t v = 0; v < w.vq.size(); ++v) {
      if ((w.vp.masks[u] | w.vq.masks[v]) != all) continue;
      Equilibrium<Rational> e;
      const Num* cx = &w.vp.coords[u * m];
      const Num* cy = &w.vq.coords[v * n];
      e.strategies = {normalize_exact(cx, m), normalize_exact(cy, n)};
      if constexpr (std::is_same_v<Num, std::int64_t>) {
        if (w.offset_form) {
          const auto un = static_cast<std::size_t>(n);
          e.payoffs = {offset_payoff(w.a.data(), un, 1, cx, cy, n, w.offset_a),
                       offset_payoff(w.b.data(), 1, un, cy, cx, m, w.offset_b)};
          out.push_back(std::move(e));
          continue;
        }
      }
      e.payoffs = {detail::exact_payoff(game, e.strategies[0], e.strategies[1], true),
                   detail::exact_payoff(game, e.strategies[0], e.strategies[1], false)};
      out.push_back(std::move(e));
    }
  detail::sort_extreme_equilibria(out);
  return out;
}

}  // namespace

template <>
std::vector<Equilibrium<Rational>> extreme_equilibria(const Bimatrix<Rational>& game) {
  return extreme_equilibria(game, EnumerationControl{});
}

std::vector<Equilibrium<Rational>> extreme_equilibria(const Bimatrix<Rational>& game,
                                                      const EnumerationControl& control) {
  check_size(game.rows, game.cols);
  // A bound on bases or time is kept by the reverse search only (it stops with what it found).
  const bool bounded = control.max_vertices != 0 ||
                       control.deadline != std::chrono::steady_clock::time_point{} || control.keep_going;
  if (bounded || use_reverse_search(game.rows, game.cols))
    return extreme_equilibria_reverse_search(game, control);
  return exact_equilibria(game);
}

std::vector<Equilibrium<Rational>> extreme_equilibria_breadth_first(const Bimatrix<Rational>& game) {
  check_size(game.rows, game.cols);
  return exact_equilibria(game);
}

bool use_reverse_search(int rows, int cols) { return std::min(rows, cols) >= kReverseSearchFromActions; }

int ExtremeEquilibriaWorkspace::solve(std::span<const double> a, std::span<const double> b, int m, int n) {
  check_size(m, n);
  rows_ = m;
  cols_ = n;
  detail::scale_to_unit_range(a, sa_);
  detail::scale_to_unit_range(b, sb_);
  detail::init_polytopes(sa_.data(), sb_.data(), m, n, p_, q_);
  search_.run(p_, 0, m, vp_);
  search_.run(q_, m, n, vq_);
  const std::uint64_t all = (m + n == 64) ? ~std::uint64_t{0} : ((std::uint64_t{1} << (m + n)) - 1);
  x_.clear();
  y_.clear();
  u_.clear();
  order_.clear();
  int count = 0;
  for (std::size_t u = 0; u < vp_.size(); ++u)
    for (std::size_t v = 0; v < vq_.size(); ++v) {
      if ((vp_.masks[u] | vq_.masks[v]) != all) continue;
      const double* cx = &vp_.coords[u * m];
      const double* cy = &vq_.coords[v * n];
      double sx = 0, sy = 0;
      for (int i = 0; i < m; ++i) sx += cx[i];
      for (int j = 0; j < n; ++j) sy += cy[j];
      const std::size_t x0 = x_.size(), y0 = y_.size();
      for (int i = 0; i < m; ++i) x_.push_back(cx[i] / sx);
      for (int j = 0; j < n; ++j) y_.push_back(cy[j] / sy);
      double u0 = 0, u1 = 0;
      for (int i = 0; i < m; ++i) {
        const double xi = x_[x0 + i];
        if (xi == 0) continue;
        double ra = 0, rb = 0;
        for (int j = 0; j < n; ++j) {
          ra += a[static_cast<std::size_t>(i) * n + j] * y_[y0 + j];
          rb += b[static_cast<std::size_t>(i) * n + j] * y_[y0 + j];
        }
        u0 += xi * ra;
        u1 += xi * rb;
      }
      u_.push_back(u0);
      u_.push_back(u1);
      order_.push_back(count++);
    }
  auto before = [&](int e, int f) {
    for (int i = 0; i < m; ++i)
      if (int c = compare_tol(x_[e * m + i], x_[f * m + i]); c != 0) return c > 0;
    for (int j = 0; j < n; ++j)
      if (int c = compare_tol(y_[e * n + j], y_[f * n + j]); c != 0) return c > 0;
    return e < f;
  };
  // Insertion sort: a comparison with a tolerance is not guaranteed to be a strict weak
  // order, which std::sort may punish with out-of-range reads; stable_sort would allocate.
  // The lists are short (a handful of equilibria).
  for (std::size_t k = 1; k < order_.size(); ++k)
    for (std::size_t j = k; j > 0 && before(order_[j], order_[j - 1]); --j)
      std::swap(order_[j], order_[j - 1]);
  return count;
}

template <>
std::vector<Equilibrium<double>> extreme_equilibria(const Bimatrix<double>& game) {
  for (std::size_t k = 0; k < game.a.size(); ++k)
    if (!std::isfinite(game.a[k]) || !std::isfinite(game.b[k]))
      throw Error("extreme_equilibria: payoff is not finite");
  ExtremeEquilibriaWorkspace ws;
  const int count = ws.solve(game.a, game.b, game.rows, game.cols);
  std::vector<Equilibrium<double>> out(count);
  for (int k = 0; k < count; ++k) {
    auto x = ws.row_strategy(k), y = ws.col_strategy(k);
    out[k].strategies = {std::vector<double>(x.begin(), x.end()), std::vector<double>(y.begin(), y.end())};
    out[k].payoffs = {ws.payoff(k, 0), ws.payoff(k, 1)};
  }
  return out;
}

// Maximal Nash subsets: maximal bicliques of the bipartite "extreme equilibrium" graph,
// found by the clique enumeration of Bron & Kerbosch on the bipartite structure (as in
// Gambit's enummixed): for every set X of row vertices closed under common neighbours.
template <class T>
NashComponents<T> maximal_nash_subsets(const Bimatrix<T>& game) {
  NashComponents<T> out;
  const auto eqs = extreme_equilibria(game);
  auto index_of = [](std::vector<std::vector<T>>& list, const std::vector<T>& s) {
    for (std::size_t k = 0; k < list.size(); ++k)
      if (list[k] == s) return static_cast<int>(k);
    list.push_back(s);
    return static_cast<int>(list.size() - 1);
  };
  std::vector<std::pair<int, int>> edges;
  for (const auto& e : eqs)
    edges.emplace_back(index_of(out.row_strategies, e.strategies[0]),
                       index_of(out.col_strategies, e.strategies[1]));
  const int nr = static_cast<int>(out.row_strategies.size());
  // neighbours of each row vertex as a sorted column list
  std::vector<std::vector<int>> nb(nr);
  for (auto [u, v] : edges) nb[u].push_back(v);
  for (auto& l : nb) std::sort(l.begin(), l.end());
  // A maximal biclique is (X, Y) with Y = common neighbours of X and X = all rows adjacent to
  // all of Y. Closing each subset is exponential in general; here we close every row vertex's
  // neighbourhood and every intersection reachable by adding rows (breadth-first on Y sets).
  std::vector<std::vector<int>> ys, frontier;
  for (int u = 0; u < nr; ++u) frontier.push_back(nb[u]);
  while (!frontier.empty()) {
    std::vector<std::vector<int>> next;
    for (auto& y : frontier) {
      if (y.empty() || std::find(ys.begin(), ys.end(), y) != ys.end()) continue;
      ys.push_back(y);
      for (int u = 0; u < nr; ++u) {
        std::vector<int> z;
        std::set_intersection(y.begin(), y.end(), nb[u].begin(), nb[u].end(), std::back_inserter(z));
        if (!z.empty() && z != y) next.push_back(std::move(z));
      }
    }
    frontier.swap(next);
  }
  for (const auto& y : ys) {
    std::vector<int> x;
    for (int u = 0; u < nr; ++u)
      if (std::includes(nb[u].begin(), nb[u].end(), y.begin(), y.end())) x.push_back(u);
    // maximal: no column outside y is adjacent to all of x
    bool maximal = true;
    for (int v = 0; v < static_cast<int>(out.col_strategies.size()) && maximal; ++v) {
      if (std::binary_search(y.begin(), y.end(), v)) continue;
      bool all = true;
      for (int u : x) all = all && std::binary_search(nb[u].begin(), nb[u].end(), v);
      if (all) maximal = false;
    }
    if (maximal) out.subsets.emplace_back(std::move(x), y);
  }
  std::sort(out.subsets.begin(), out.subsets.end());
  out.subsets.erase(std::unique(out.subsets.begin(), out.subsets.end()), out.subsets.end());
  return out;
}

template NashComponents<double> maximal_nash_subsets(const Bimatrix<double>&);
template NashComponents<Rational> maximal_nash_subsets(const Bimatrix<Rational>&);

}  // namespace nashgrid
