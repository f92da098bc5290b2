#include "nashgrid/equilibrium/reverse_search.h"

#include <algorithm>
#include <bit>
#include <limits>
#include <optional>

#include "nashgrid/equilibrium/lex_dictionary.h"
#include "nashgrid/equilibrium/mask_map.h"
#include "nashgrid/equilibrium/polytope_form.h"
#include "nashgrid/equilibrium/vertex_enumeration.h"

namespace nashgrid {

namespace {

using detail::Int128;
using detail::IntegerOverflow;
using detail::LexDictionary;

thread_local ReverseSearchStats stats;

template <class Num>
std::size_t dictionary_bytes(const LexDictionary<Num>& d) {
  const std::size_t entries = static_cast<std::size_t>(d.rows()) * (d.cols() + 1);
  std::size_t per_entry = sizeof(Num);
  if constexpr (std::is_same_v<Num, mpz_class>) per_entry += 32;  // a few limbs each
  return entries * per_entry + 3 * sizeof(int) * (d.rows() + d.cols()) + sizeof(d);
}

// Integer helpers: int64 entries with 128-bit products (overflow of a reduced cost throws
// IntegerOverflow, and the whole search restarts in GMP), or GMP throughout.
template <class Num>
struct Ops;

template <>
struct Ops<std::int64_t> {
  static int sign(std::int64_t v) { return (v > 0) - (v < 0); }
  // sign of a*b - c*d
  static int cross(std::int64_t a, std::int64_t b, std::int64_t c, std::int64_t d) {
    const Int128 l = static_cast<Int128>(a) * b, r = static_cast<Int128>(c) * d;
    return (l > r) - (l < r);
  }
  static std::int64_t checked(Int128 v) {
    if (v > std::numeric_limits<std::int64_t>::max() || v < -std::numeric_limits<std::int64_t>::max())
      throw IntegerOverflow{};
    return static_cast<std::int64_t>(v);
  }
};

template <>
struct Ops<mpz_class> {
  static int sign(const mpz_class& v) { return sgn(v); }
  static int cross(const mpz_class& a, const mpz_class& b, const mpz_class& c, const mpz_class& d) {
    thread_local mpz_class l, r;
    mpz_mul(l.get_mpz_t(), a.get_mpz_t(), b.get_mpz_t());
    mpz_mul(r.get_mpz_t(), c.get_mpz_t(), d.get_mpz_t());
    const int s = mpz_cmp(l.get_mpz_t(), r.get_mpz_t());
    return (s > 0) - (s < 0);
  }
};

// Depth-first reverse search over the lex-feasible bases reachable from a root basis. The
// objective is the sum of the root's nonbasic variables (zero at the root, lexicographically
// positive at every other basis, so the root is the only optimum of the perturbed program);
// the parent of a basis is the one the simplex method reaches by one pivot with the
// least-index improving entering variable and the lexicographic ratio test. A neighbour is a
// child when its parent is the current basis, which is decided from the current dictionary
// (no pivot) as lrs does. Lexicographic pivots are reversible and every lex-feasible basis
// has a simplex path to the root, so every basis is visited exactly once.
template <class Num>
class ReverseSearch {
 public:
  // visit(LexDictionary<Num>&) is called on every basis (root first); the dictionary may be
  // read but must be left as it is. `limit` counts visited bases against the control.
  template <class Visit>
  void run(const LexDictionary<Num>& root, const EnumerationControl& control, bool count, Visit&& visit) {
    root_nonbasic_ = 0;
    for (int c = 0; c < root.cols(); ++c) root_nonbasic_ |= std::uint64_t{1} << root.nonbasic_var(c);
    if (stack_.empty()) grow();
    stack_[0] = root;
    reduced_costs(0);
    next_[0] = 0;
    std::size_t depth = 0;
    const std::size_t level_bytes = dictionary_bytes(root) + sizeof(Num) * (root.cols() + 1);
    note(control, count);
    visit(stack_[0]);
    while (true) {
      bool descended = false;
      while (next_[depth] < stack_[depth].cols()) {
        const int c = next_[depth]++;
        LexDictionary<Num>& d = stack_[depth];
        if (Ops<Num>::sign(rc_[depth][c]) <= 0) continue;  // a child's edge raises the objective
        const int r = d.lex_min_ratio(c);
        if (r < 0 || !is_child(depth, r, c)) continue;
        if (depth + 1 == stack_.size()) {
          if (control.max_memory != 0 && (depth + 2) * level_bytes > control.max_memory)
            throw ResourceLimitError("the reverse search needs more than the memory limit of " +
                                     std::to_string(control.max_memory >> 20) + " MiB (" +
                                     std::to_string(depth + 2) + " dictionaries along one path)");
          grow();
        }
        stack_[depth + 1] = stack_[depth];
        stack_[depth + 1].pivot(r, c);
        ++depth;
        stats.peak_bytes = std::max(stats.peak_bytes, (depth + 1) * level_bytes);
        reduced_costs(depth);
        next_[depth] = 0;
        note(control, count);
        visit(stack_[depth]);
        descended = true;
        break;
      }
      if (descended) continue;
      if (depth == 0) return;
      --depth;
    }
  }

 private:
  void grow() {
    stack_.emplace_back();
    rc_.emplace_back();
    next_.push_back(0);
  }

  void note(const EnumerationControl& control, bool count) {
    if (!count) return;
    ++stats.bases;
    const std::string after = " after " + std::to_string(stats.bases) + " bases";
    if (control.max_vertices != 0 && stats.bases > control.max_vertices)
      throw EnumerationStopped(
          "the enumeration reached its bound of " + std::to_string(control.max_vertices) + " bases",
          EnumerationStopped::kMaxVertices, stats.bases - 1);
    if ((stats.bases & 255) != 0) return;
    if (control.deadline != std::chrono::steady_clock::time_point{} &&
        std::chrono::steady_clock::now() >= control.deadline)
      throw EnumerationStopped("the enumeration reached its time limit" + after,
                               EnumerationStopped::kTimeLimit, stats.bases);
    if (control.keep_going && !control.keep_going(stats.bases))
      throw EnumerationStopped("the enumeration was stopped" + after, EnumerationStopped::kKeepGoing,
                               stats.bases);
  }

  bool in_objective(int var) const { return (root_nonbasic_ >> var) & 1; }

  // Reduced cost of each nonbasic column times det(): negative where raising the variable
  // lowers the objective.
  void reduced_costs(std::size_t level) {
    LexDictionary<Num>& d = stack_[level];
    std::vector<Num>& rc = rc_[level];
    rc.resize(d.cols());
    if constexpr (std::is_same_v<Num, std::int64_t>) {
      for (int c = 0; c < d.cols(); ++c) {
        Int128 v = in_objective(d.nonbasic_var(c)) ? d.det() : 0;
        for (int i = 0; i < d.rows(); ++i)
          if (in_objective(d.basic_var(i))) v -= d.coef(i, c);
        rc[c] = Ops<Num>::checked(v);
      }
    } else {
      for (int c = 0; c < d.cols(); ++c) {
        if (in_objective(d.nonbasic_var(c)))
          rc[c] = d.det();
        else
          rc[c] = 0;
        for (int i = 0; i < d.rows(); ++i)
          if (in_objective(d.basic_var(i))) rc[c] -= d.coef(i, c);
      }
    }
  }

  // After the pivot (r, c) the leaving variable l is nonbasic with reduced cost
  // -rc_c / D_rc < 0, and each other column k has rc_k - rc_c D_rk / D_rc; the neighbour's
  // parent is this basis when no column of a smaller variable than l is improving there.
  bool is_child(std::size_t level, int r, int c) {
    LexDictionary<Num>& d = stack_[level];
    const std::vector<Num>& rc = rc_[level];
    const int leaving = d.basic_var(r);
    const Num& drc = d.coef(r, c);
    for (int k = 0; k < d.cols(); ++k) {
      if (k == c || d.nonbasic_var(k) > leaving) continue;
      const Num& drk = d.coef(r, k);
      const int sk = Ops<Num>::sign(rc[k]);
      if (sk >= 0 && Ops<Num>::sign(drk) <= 0) continue;  // stays >= 0
      if (Ops<Num>::cross(rc[k], drc, rc[c], drk) < 0) return false;
    }
    return true;
  }

  std::uint64_t root_nonbasic_ = 0;
  std::vector<LexDictionary<Num>> stack_;
  std::vector<std::vector<Num>> rc_;
  std::vector<int> next_;
};

// The real vertex of a basis: its tight labels (nonbasic variables and basic ones at zero).
template <class Num>
std::uint64_t tight_mask(const LexDictionary<Num>& d, bool& degenerate) {
  std::uint64_t tight = 0;
  degenerate = false;
  for (int c = 0; c < d.cols(); ++c) tight |= std::uint64_t{1} << d.nonbasic_var(c);
  for (int r = 0; r < d.rows(); ++r)
    if (LexDictionary<Num>::sign(d.rhs(r)) == 0) {
      tight |= std::uint64_t{1} << d.basic_var(r);
      degenerate = true;
    }
  return tight;
}

// A degenerate real vertex has several lex-feasible bases, connected by the lexicographic
// pivots that do not move (leaving row at zero): the graph of the bounded edges of the
// perturbed vertex cone. Exactly one of them, the smallest basis mask, stands for the vertex.
template <class Num>
class CanonicalBasis {
 public:
  bool is_canonical(const LexDictionary<Num>& d) {
    const std::uint64_t own = d.basis_mask();
    seen_.clear();
    seen_.insert(own, 0);
    std::size_t head = 0, tail = 0;
    auto push = [&](const LexDictionary<Num>& x) {
      if (tail == queue_.size())
        queue_.push_back(x);
      else
        queue_[tail] = x;
      ++tail;
    };
    push(d);
    while (head < tail) {
      for (int c = 0; c < queue_[head].cols(); ++c) {
        LexDictionary<Num>& x = queue_[head];
        const int r = x.lex_min_ratio(c);
        if (r < 0 || LexDictionary<Num>::sign(x.rhs(r)) != 0) continue;
        const std::uint64_t next =
            x.basis_mask() ^ (std::uint64_t{1} << x.basic_var(r)) ^ (std::uint64_t{1} << x.nonbasic_var(c));
        if (next < own) return false;
        if (seen_.insert(next, 0) >= 0) continue;
        push(queue_[head]);
        queue_[tail - 1].pivot(r, c);
      }
      ++head;
    }
    return true;
  }

 private:
  std::vector<LexDictionary<Num>> queue_;
  detail::MaskMap seen_;
};

// Fraction-free Gauss-Jordan elimination (Bareiss) of a k x (k+1) augmented system in GMP
// integers: on success column k holds det * solution and `det` the determinant.
bool solve_square(std::vector<mpz_class>& m, int k, mpz_class& det) {
  const int w = k + 1;
  mpz_class prev = 1, t;
  for (int p = 0; p < k; ++p) {
    int piv = p;
    while (piv < k && sgn(m[piv * w + p]) == 0) ++piv;
    if (piv == k) return false;
    if (piv != p)
      for (int j = 0; j < w; ++j) std::swap(m[piv * w + j], m[p * w + j]);
    for (int i = 0; i < k; ++i) {
      if (i == p) continue;
      for (int j = 0; j < w; ++j) {
        if (j == p) continue;
        mpz_mul(t.get_mpz_t(), m[i * w + j].get_mpz_t(), m[p * w + p].get_mpz_t());
        mpz_submul(t.get_mpz_t(), m[i * w + p].get_mpz_t(), m[p * w + j].get_mpz_t());
        mpz_divexact(m[i * w + j].get_mpz_t(), t.get_mpz_t(), prev.get_mpz_t());
      }
      m[i * w + p] = 0;
    }
    prev = m[p * w + p];
  }
  det = prev;
  return true;
}

// The other player's side: vertices y of Q = {y >= 0, A y <= 1} in the face where the
// labels missing at x are tight.
struct Partners {
  int m = 0, n = 0;
  std::vector<mpz_class> a;  // the row player's integer payoffs (Q's matrix), row-major
  std::vector<mpz_class> system;
  std::vector<int> rows_s, cols_j;
  mpz_class det, t;
  // face search storage
  LexDictionary<mpz_class> face;
  ReverseSearch<mpz_class> search;
  CanonicalBasis<mpz_class> canonical;

  // Nondegenerate x: y solves A_{S,J} y_J = 1. Returns true and fills `y` (numerators over
  // a common positive denominator) when the solution exists and lies in Q.
  bool solve(const std::vector<int>& s, const std::vector<int>& j, std::vector<mpz_class>& y,
             bool& singular) {
    const int k = static_cast<int>(s.size());
    const int w = k + 1;
    system.assign(static_cast<std::size_t>(k) * w, 0);
    for (int r = 0; r < k; ++r) {
      for (int c = 0; c < k; ++c) system[r * w + c] = a[static_cast<std::size_t>(s[r]) * n + j[c]];
      system[r * w + k] = 1;
    }
    singular = !solve_square(system, k, det);
    if (singular) return false;
    // Gauss-Jordan form: row r reads d_r y_r = b_r with d_r the pivot of row r times the
    // factor Bareiss leaves; solution y_r = b_r / d_r, all d_r equal to det.
    const int ds = sgn(det);
    y.assign(n + 1, 0);
    for (int r = 0; r < k; ++r) {
      const mpz_class& num = system[r * w + k];
      if (sgn(num) * ds < 0) return false;  // y_j < 0
      y[j[r]] = ds > 0 ? num : mpz_class(-num);
    }
    y[n] = ds > 0 ? det : mpz_class(-det);  // common denominator
    // every other row: (A y)_i <= 1
    std::size_t si = 0;
    for (int i = 0; i < m; ++i) {
      if (si < s.size() && s[si] == i) {
        ++si;
        continue;
      }
      t = 0;
      for (int c = 0; c < k; ++c)
        mpz_addmul(t.get_mpz_t(), a[static_cast<std::size_t>(i) * n + j[c]].get_mpz_t(), y[j[c]].get_mpz_t());
      if (t > y[n]) return false;
    }
    return true;
  }
};

// One run of the search over P = {x >= 0, B^T x <= 1} in the number type Num.
template <class Num>
class EquilibriumSearch {
 public:
  EquilibriumSearch(const Bimatrix<Rational>& game, const std::vector<Num>& ia, const std::vector<Num>& ib,
                    const std::vector<mpz_class>& za, const EnumerationControl& control)
      : game_(game), control_(control) {
    m_ = game.rows;
    n_ = game.cols;
    partners_.m = m_;
    partners_.n = n_;
    partners_.a = za;
    detail::init_polytopes(ia.data(), ib.data(), m_, n_, p_, q_);
  }

  std::vector<Equilibrium<Rational>> run() {
    try {
      search_.run(p_, control_, true, [&](LexDictionary<Num>& d) { visit(d); });
    } catch (EnumerationStopped& stop) {
      stop.found = std::move(found_);  // what was found is still exact: the partial result
      throw;
    }
    return std::move(found_);
  }

 private:
  void visit(LexDictionary<Num>& d) {
    bool degenerate = false;
    const std::uint64_t tight = tight_mask(d, degenerate);
    if ((tight & ((std::uint64_t{1} << m_) - 1)) == (std::uint64_t{1} << m_) - 1) return;  // x = 0
    if (degenerate && !canonical_.is_canonical(d)) return;
    s_.clear();
    j_.clear();
    for (int i = 0; i < m_; ++i)
      if (!((tight >> i) & 1)) s_.push_back(i);
    for (int j = 0; j < n_; ++j)
      if ((tight >> (m_ + j)) & 1) j_.push_back(j);
    x_.resize(m_);
    for (int i = 0; i < m_; ++i) x_[i] = mpz_class(d.value_num(i));
    if (!degenerate) {
      bool singular = false;
      if (partners_.solve(s_, j_, y_, singular)) add(y_);
      if (!singular) return;
    }
    ++stats.face_searches;
    face_search();
  }

  // The vertices of the face of Q where the rows S are tight and the columns outside J are
  // zero: the vertices of {y_J >= 0, A_{., J} y_J <= 1} whose rows S are tight.
  void face_search() {
    const int k = static_cast<int>(j_.size());
    if (k == 0) return;
    LexDictionary<mpz_class>& f = partners_.face;
    f.init(m_, k, 0, m_);
    for (int i = 0; i < m_; ++i)
      for (int c = 0; c < k; ++c) f.coef(i, c) = partners_.a[static_cast<std::size_t>(i) * n_ + j_[c]];
    std::uint64_t need = 0;
    for (int i : s_) need |= std::uint64_t{1} << i;
    const std::uint64_t decision = ((std::uint64_t{1} << k) - 1) << m_;
    const std::vector<int> cols = j_;
    partners_.search.run(f, control_, true, [&](LexDictionary<mpz_class>& g) {
      bool degenerate = false;
      const std::uint64_t tight = tight_mask(g, degenerate);
      if ((tight & need) != need || (tight & decision) == decision) return;
      if (degenerate && !partners_.canonical.is_canonical(g)) return;
      face_y_.assign(n_ + 1, 0);
      for (int c = 0; c < k; ++c) {
        face_y_[cols[c]] = g.value_num(m_ + c);
        face_y_[n_] += face_y_[cols[c]];
      }
      add(face_y_);
    });
  }

  // Records (x, y); y holds n numerators (and a denominator, unused: normalized here).
  void add(const std::vector<mpz_class>& y) {
    Equilibrium<Rational> e;
    e.strategies = {normalized(x_, m_), normalized(y, n_)};
    e.payoffs = {detail::exact_payoff(game_, e.strategies[0], e.strategies[1], true),
                 detail::exact_payoff(game_, e.strategies[0], e.strategies[1], false)};
    found_.push_back(std::move(e));
    bytes_ += (m_ + n_ + 2) * (sizeof(Rational) + 32) + sizeof(Equilibrium<Rational>);
    if (control_.max_memory != 0 && bytes_ > control_.max_memory)
      throw ResourceLimitError("the equilibria found need more than the memory limit of " +
                               std::to_string(control_.max_memory >> 20) + " MiB");
  }

  static std::vector<Rational> normalized(const std::vector<mpz_class>& v, int dim) {
    mpz_class sum = 0;
    for (int k = 0; k < dim; ++k) sum += v[k];
    std::vector<Rational> out(dim);
    for (int k = 0; k < dim; ++k)
      if (sgn(v[k]) != 0) {
        out[k] = Rational(v[k], sum);
        out[k].canonicalize();
      }
    return out;
  }

  const Bimatrix<Rational>& game_;
  const EnumerationControl& control_;
  int m_ = 0, n_ = 0;
  LexDictionary<Num> p_, q_;
  ReverseSearch<Num> search_;
  CanonicalBasis<Num> canonical_;
  Partners partners_;
  std::vector<int> s_, j_;
  std::vector<mpz_class> x_, y_, face_y_;
  std::vector<Equilibrium<Rational>> found_;
  std::size_t bytes_ = 0;
};

// Runs search(a, b, za) on integer payoffs with the same equilibria and vertices as the game's:
// int64 when they fit (restarted in GMP if a pivot overflows), GMP otherwise; za is player
// 1's in GMP, for the exact equilibria.
template <class Search>
auto on_integer_payoffs(const Bimatrix<Rational>& game, Search&& search) {
  std::vector<mpz_class> za, zb;
  detail::integer_form(game.a, za);
  detail::integer_form(game.b, zb);
  std::vector<std::int64_t> a64, b64;
  if (detail::to_int64(za, a64) && detail::to_int64(zb, b64)) {
    try {
      stats = {};
      return search(a64, b64, za);
    } catch (const IntegerOverflow&) {
      // restart in GMP integers
    }
  }
  stats = {};
  return search(za, zb, za);
}

std::vector<Equilibrium<Rational>> search_exact(const Bimatrix<Rational>& game,
                                                const EnumerationControl& control) {
  return on_integer_payoffs(game, [&](const auto& a, const auto& b, const std::vector<mpz_class>& za) {
    using Num = typename std::decay_t<decltype(a)>::value_type;
    return EquilibriumSearch<Num>(game, a, b, za, control).run();
  });
}

// A vertex of P or Q with more tight inequalities than its dimension: a basic variable at
// zero in some lex-feasible basis (every real vertex has one, and such a basis is at a real
// vertex with one tight label more than the nonbasic ones).
struct DegenerateVertexFound {};

template <class Num>
bool has_degenerate_vertex(const Num* a, const Num* b, int m, int n, const EnumerationControl& control) {
  LexDictionary<Num> p, q;
  detail::init_polytopes(a, b, m, n, p, q);
  for (const LexDictionary<Num>* root : {&p, &q}) {
    ReverseSearch<Num> search;
    try {
      search.run(*root, control, true, [](LexDictionary<Num>& d) {
        for (int r = 0; r < d.rows(); ++r)
          if (LexDictionary<Num>::sign(d.rhs(r)) == 0) throw DegenerateVertexFound{};
      });
    } catch (const DegenerateVertexFound&) {
      return true;
    }
  }
  return false;
}

}  // namespace

std::vector<Equilibrium<Rational>> extreme_equilibria_reverse_search(const Bimatrix<Rational>& game,
                                                                     const EnumerationControl& control) {
  if (game.rows <= 0 || game.cols <= 0) throw Error("extreme_equilibria: the game has no actions");
  if (game.rows + game.cols > 64) throw Error("extreme_equilibria: more than 64 actions in all");
  // Search the polytope of the lower dimension: it has fewer vertices.
  const bool transposed = game.rows > game.cols;
  const auto in_order = [&](std::vector<Equilibrium<Rational>>& out) {
    if (transposed)
      for (auto& e : out) {
        std::swap(e.strategies[0], e.strategies[1]);
        std::swap(e.payoffs[0], e.payoffs[1]);
      }
    detail::sort_extreme_equilibria(out);
  };
  std::vector<Equilibrium<Rational>> out;
  try {
    out = search_exact(transposed ? game.transposed() : game, control);
  } catch (EnumerationStopped& stop) {
    in_order(stop.found);
    throw;
  }
  in_order(out);
  return out;
}

bool is_degenerate(const Bimatrix<Rational>& game, const EnumerationControl& control) {
  if (game.rows <= 0 || game.cols <= 0) throw Error("is_degenerate: the game has no actions");
  if (game.rows + game.cols > 64) throw Error("is_degenerate: more than 64 actions in all");
  return on_integer_payoffs(game, [&](const auto& a, const auto& b, const std::vector<mpz_class>&) {
    return has_degenerate_vertex(a.data(), b.data(), game.rows, game.cols, control);
  });
}

ReverseSearchStats last_reverse_search_stats() { return stats; }

}  // namespace nashgrid
