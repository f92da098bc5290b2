#include "nashgrid/equilibrium/solve_methods.h"

#include <cstdio>

#include "nashgrid/core/error.h"
#include "nashgrid/equilibrium/bimatrix.h"
#include "nashgrid/equilibrium/lemke_howson.h"
#include "nashgrid/equilibrium/nfg_io.h"
#include "nashgrid/equilibrium/nplayer_support.h"
#include "nashgrid/equilibrium/support_enumeration.h"
#include "nashgrid/equilibrium/verify.h"
#include "nashgrid/equilibrium/vertex_enumeration.h"

namespace nashgrid {

const std::vector<SolveMethodInfo>& solve_methods() {
  static const std::vector<SolveMethodInfo> table{
      {"lh", SolveMethod::kLemkeHowson, true, false},
      {"all", SolveMethod::kAllExtreme, true, false},
      {"support", SolveMethod::kSupport, false, false},
      {"pure", SolveMethod::kPure, false, false},
      {"minimax", SolveMethod::kMinimax, true, true},
      {"ce", SolveMethod::kCorrelated, false, true},
      {"cce", SolveMethod::kCoarseCorrelated, false, true},
      {"simpdiv", SolveMethod::kSimplicial, false, false},
  };
  return table;
}

const SolveMethodInfo& solve_method_info(SolveMethod method) {
  for (const auto& m : solve_methods())
    if (m.method == method) return m;
  throw std::logic_error("solve_method_info: a method missing from the table");
}

std::vector<std::string> solve_method_names() {
  std::vector<std::string> names;
  for (const auto& m : solve_methods()) names.emplace_back(m.name);
  return names;
}

SolveMethod solve_method_named(const std::string& name) {
  std::string choices;
  for (const auto& m : solve_methods()) {
    if (name == m.name) return m.method;
    choices += (choices.empty() ? "" : ", ") + std::string(m.name);
  }
  throw InputError({"", 0, 0, "method"}, "'" + name + "' is not one of " + choices);
}

SolveMethod default_solve_method(int num_players) {
  return num_players == 2 ? SolveMethod::kLemkeHowson : SolveMethod::kSimplicial;
}

CeObjective ce_objective_named(const std::string& name) {
  if (name == "utilitarian") return CeObjective::kUtilitarian;
  if (name == "egalitarian") return CeObjective::kEgalitarian;
  if (name == "republican") return CeObjective::kRepublican;
  if (name == "libertarian") return CeObjective::kLibertarian;
  throw InputError({"", 0, 0, "objective"},
                   "'" + name + "' is not one of utilitarian, egalitarian, republican, libertarian");
}

namespace {

// The checks of solve_game, in the order the command has always made them.
void check_options(const NormalFormGame<Rational>& g, const SolveOptions& o) {
  const SolveMethodInfo& m = solve_method_info(o.method);
  const std::string name = m.name;
  if (o.exact && m.floating_only)
    throw InputError({"", 0, 0, "exact"},
                     "method '" + name + "' is solved in floating point only (an LP solver)");
  if (m.two_players_only && g.num_players() != 2)
    throw InputError({"", 0, 0, "method"}, "method '" + name + "' needs a two-player game; this one has " +
                                               std::to_string(g.num_players()) +
                                               " players (use simpdiv, pure or support)");
  int actions = 0;
  for (int p = 0; p < g.num_players(); ++p) actions += g.num_actions(p);
  if (o.method == SolveMethod::kLemkeHowson && (o.label < 0 || o.label >= actions))
    throw InputError({"", 0, 0, "label"},
                     "label " + std::to_string(o.label) + " is outside 0.." + std::to_string(actions - 1));
  if (o.exact && o.method == SolveMethod::kSupport && g.num_players() != 2)
    throw InputError({"", 0, 0, "exact"},
                     "support search for more than two players runs in floating point only");
}

bool has_deadline(const EnumerationControl& c) {
  return c.deadline != std::chrono::steady_clock::time_point{};
}

// Runs an exact enumeration; a bound that stops it leaves the partial list and the reason.
template <class Enumerate>
void enumerate_bounded(Enumerate&& enumerate, SolveResult& r) {
  try {
    r.exact = enumerate();
  } catch (EnumerationStopped& stop) {
    r.exact = std::move(stop.found);
    r.steps = stop.bases;
    r.stopped = stop.reason;
  }
}

void solve_simplicial(const NormalFormGame<Rational>& g, const NormalFormGame<double>& gd,
                      const SolveOptions& o, SolveResult& r) {
  NplayerSolver solver;
  NplayerOptions opt;
  opt.mixed_only = true;
  opt.deadline = o.control.deadline;
  if (o.max_pivots > 0) opt.max_total_pivots = o.max_pivots;
  const NplayerResult found = solver.solve(gd, opt);
  r.bounded = has_deadline(o.control) || o.max_pivots > 0;
  r.restarts = found.restarts;
  r.pivots = found.pivots;
  if (!found.found && (found.out_of_time || (o.max_pivots > 0 && found.pivots >= o.max_pivots))) {
    r.stopped = found.out_of_time ? EnumerationStopped::kTimeLimit : EnumerationStopped::kMaxPivots;
    r.steps = static_cast<std::uint64_t>(found.pivots);
    r.smallest_regret = found.max_regret;
    return;
  }
  if (!found.found) {
    char regret[32];
    std::snprintf(regret, sizeof regret, "%.3g", found.max_regret);
    throw SolverError(std::string("simplicial subdivision found no profile within the regret tolerance "
                                  "(smallest regret ") +
                      regret + " after " + std::to_string(found.restarts) + " restarts)");
  }
  r.certificate = certify(g, found.strategies);
  r.exact = {Equilibrium<Rational>{r.certificate->profile, expected_payoffs(g, r.certificate->profile)}};
  r.floating = {Equilibrium<double>{found.strategies, found.payoffs}};
}

}  // namespace

SolveResult solve_game(const NormalFormGame<Rational>& g, const SolveOptions& o, const std::string& file) {
  const NormalFormGame<double> gd = to_double(g, file);  // refuses payoffs beyond double range
  check_options(g, o);
  SolveResult r;
  switch (o.method) {
    case SolveMethod::kLemkeHowson:
      r.exact = {lemke_howson(to_bimatrix(g), o.label)};
      break;
    case SolveMethod::kAllExtreme:
      r.bounded = has_deadline(o.control) || o.control.max_vertices > 0;
      enumerate_bounded([&] { return extreme_equilibria(to_bimatrix(g), o.control); }, r);
      break;
    case SolveMethod::kSupport:
      if (g.num_players() == 2) {
        r.bounded = has_deadline(o.control);
        const auto b = to_bimatrix(g);
        enumerate_bounded([&] { return support_enumeration(b, o.control.deadline); }, r);
        // Complete only on nondegenerate games: say which this one is, within the same deadline.
        if (!r.stopped && b.rows + b.cols <= 64) {
          EnumerationControl check;
          check.deadline = o.control.deadline;
          try {
            r.degenerate = is_degenerate(b, check);
          } catch (const EnumerationStopped&) {
            // not checked within the time limit: left unset
          }
        }
      } else {
        SupportSearchOptions opt;
        opt.max_equilibria = 0;
        opt.deadline = o.control.deadline;
        r.bounded = has_deadline(o.control);
        SupportSearchResult found = support_search(gd, opt);
        r.floating = std::move(found.equilibria);
        if (found.stopped != SupportSearchResult::Stop::kNone) {
          r.stopped = found.stopped == SupportSearchResult::Stop::kTimeLimit
                          ? EnumerationStopped::kTimeLimit
                          : EnumerationStopped::kSupportProfileLimit;
          r.steps = found.support_profiles;
        }
        // The search solves each support's polynomial system numerically from a few starts:
        // it can miss equilibria (Gambit's 2x2x2.nfg has 9; it finds 8).
        r.may_be_incomplete = true;
      }
      break;
    case SolveMethod::kSimplicial:
      solve_simplicial(g, gd, o, r);
      break;
    case SolveMethod::kPure: {
      PureEquilibriumMarks marks;
      const auto found = marks.find(g);
      r.pure_profiles.assign(found.begin(), found.end());
      break;
    }
    case SolveMethod::kMinimax: {
      const auto z = solve_zero_sum(gd);
      r.floating = {
          Equilibrium<double>{{z.row, z.col}, expected_payoffs(gd, StrategyProfile<double>{z.row, z.col})}};
      r.value = z.value;
      break;
    }
    case SolveMethod::kCorrelated:
    case SolveMethod::kCoarseCorrelated:
      r.distribution = o.method == SolveMethod::kCorrelated
                           ? correlated_equilibrium(gd, o.objective, 0)
                           : coarse_correlated_equilibrium(gd, o.objective, 0);
      r.distribution_payoffs = expected_payoffs(gd, r.distribution);
      break;
  }
  return r;
}

}  // namespace nashgrid
