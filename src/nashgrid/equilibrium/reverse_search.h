// Every extreme equilibrium of a bimatrix game in memory that does not grow with the number of
// vertices: reverse search (Avis & Fukuda 1992, "A pivoting algorithm for convex hulls and
// vertex enumeration of arrangements and polyhedra"; Avis 2000, lrs) over the lexicographically
// feasible bases of one best-response polytope, as lrsnash does (Avis, Rosenberg, Savani & von
// Stengel 2010, sec. 3). The bases form a tree under the simplex method with the least-index
// entering rule minimizing the sum of the coordinates; it is walked depth-first from the origin,
// so only the dictionaries along the current path are kept. At each vertex x the matching
// vertices y of the other polytope are computed: one linear system when x is nondegenerate,
// a reverse search of a face of the other polytope otherwise. Exact: integer pivoting in int64,
// restarted in GMP on overflow.
#pragma once

#include <chrono>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <vector>

#include "nashgrid/core/error.h"
#include "nashgrid/core/rational.h"
#include "nashgrid/equilibrium/bimatrix.h"
#include "nashgrid/equilibrium/normal_form.h"

namespace nashgrid {

// Bounds on an enumeration.
struct EnumerationControl {
  // Called with the number of bases visited so far, every 256 bases; false stops the search
  // (EnumerationStopped is thrown). Empty: never stops.
  std::function<bool(std::uint64_t bases)> keep_going;
  // Bytes the enumeration may hold (dictionaries and the equilibria found); 0: no bound.
  // Exceeding it throws ResourceLimitError naming the need.
  std::size_t max_memory = 0;
  // Bases the search may visit (face searches included); 0: no bound. The search stops right
  // after the max_vertices-th (EnumerationStopped, kMaxVertices).
  std::uint64_t max_vertices = 0;
  // A steady-clock time after which the search stops (checked every 256 bases;
  // EnumerationStopped, kTimeLimit); the epoch (the default): no bound.
  std::chrono::steady_clock::time_point deadline{};
};

// Thrown when a bound of EnumerationControl stopped the search. It carries the partial result:
// the extreme equilibria found until then (each one exact and verified, in the promised order,
// but not all of them).
struct EnumerationStopped : Error {
  // kMaxPivots and kSupportProfileLimit: the bounds of simpdiv and of the n-player support search
  // (solve_methods.h), which end the same way.
  enum Reason { kKeepGoing, kMaxVertices, kTimeLimit, kMaxPivots, kSupportProfileLimit };
  EnumerationStopped(const std::string& what, Reason why, std::uint64_t bases_visited)
      : Error(what), reason(why), bases(bases_visited) {}
  Reason reason;
  std::uint64_t bases;
  std::vector<Equilibrium<Rational>> found;
};

// Thrown when an enumeration would need more memory than EnumerationControl::max_memory.
struct ResourceLimitError : Error {
  using Error::Error;
};

// The same set and order as extreme_equilibria(Bimatrix<Rational>) (decreasing lexicographic
// order of (x, y)). Throws Error when rows + cols > 64.
std::vector<Equilibrium<Rational>> extreme_equilibria_reverse_search(const Bimatrix<Rational>& game,
                                                                     const EnumerationControl& control = {});

// Whether the game is degenerate (von Stengel 2007, "Equilibrium computation for two-player
// games in strategic and extensive form", Def. 3.2): some mixed strategy with a support of k
// actions has more than k pure best responses. Then support enumeration can miss equilibria
// (unequal supports, components). Exact: a mixed strategy x != 0 of P = {x >= 0, B^T x <= 1}
// (and y of Q) has as tight inequalities its zeros and its best responses, and a face of points
// with more than m labels has a vertex with them, so the game is degenerate exactly when a
// vertex of P or Q has more than m (n) tight inequalities; both polytopes are walked by reverse
// search, which stops at the first such vertex. The control bounds the walk (bases counted
// over both; EnumerationStopped). Throws Error when rows + cols > 64.
bool is_degenerate(const Bimatrix<Rational>& game, const EnumerationControl& control = {});

// Counts of the last reverse search on this thread (for benchmarks and tests).
struct ReverseSearchStats {
  std::uint64_t bases = 0;          // lex-feasible bases visited in the searched polytope
  std::uint64_t face_searches = 0;  // degenerate vertices whose partners needed a face search
  std::size_t peak_bytes = 0;       // largest memory held by the dictionaries
};
ReverseSearchStats last_reverse_search_stats();

}  // namespace nashgrid
