// nashgrid.solve: the methods of `nashgrid solve` (cli/cmd_solve.cc) on a game given as
// payoff arrays or an .nfg file, with the same choices: two-player methods solve exactly and,
// unless exact results are asked for, round once to the nearest double.
#include <cmath>

#include "bindings.h"
#include "nashgrid/analysis/stationary_policy.h"
#include "nashgrid/core/error.h"
#include "nashgrid/equilibrium/bimatrix.h"
#include "nashgrid/equilibrium/lemke_howson.h"
#include "nashgrid/equilibrium/linear_programs.h"
#include "nashgrid/equilibrium/nfg_io.h"
#include "nashgrid/equilibrium/nplayer_solver.h"
#include "nashgrid/equilibrium/nplayer_support.h"
#include "nashgrid/equilibrium/pure.h"
#include "nashgrid/equilibrium/reverse_search.h"
#include "nashgrid/equilibrium/support_enumeration.h"
#include "nashgrid/equilibrium/verify.h"
#include "nashgrid/equilibrium/vertex_enumeration.h"

namespace nashgrid::python {
namespace {

py::object number(double v) { return py::float_(v == 0 ? 0.0 : v); }
py::object number(const Rational& v) { return fraction(v); }

template <class T>
py::list profiles(const std::vector<Equilibrium<T>>& eqs) {
  py::list out;
  for (const auto& e : eqs) {
    py::list strategies;
    for (const auto& s : e.strategies) {
      py::list xs;
      for (const auto& v : s) xs.append(number(v));
      strategies.append(xs);
    }
    py::list payoffs;
    for (const auto& v : e.payoffs) payoffs.append(number(v));
    out.append(py::make_tuple(strategies, payoffs));
  }
  return out;
}

py::list exact_or_rounded(const std::vector<Equilibrium<Rational>>& eqs, bool exact) {
  return exact ? profiles(eqs) : profiles(nearest_doubles(eqs));
}

Bimatrix<Rational> two_players(const NormalFormGame<Rational>& g, const std::string& method) {
  if (g.num_players() != 2)
    throw InputError(SourceLocation{"", 0, 0, "method"},
                     "method '" + method + "' needs a two-player game; this one has " +
                         std::to_string(g.num_players()) + " players (use simpdiv, pure or support)");
  return to_bimatrix(g);
}

CeObjective objective_of(const std::string& s) {
  if (s == "utilitarian") return CeObjective::kUtilitarian;
  if (s == "egalitarian") return CeObjective::kEgalitarian;
  if (s == "republican") return CeObjective::kRepublican;
  if (s == "libertarian") return CeObjective::kLibertarian;
  throw InputError({"", 0, 0, "objective"},
                   "'" + s + "' is not one of utilitarian, egalitarian, republican, libertarian");
}

// What a method returns: {"kind": "nash" | "correlated", "exact": bool, "equilibria": [...],
// "value": minimax value (minimax only)}; correlated ones as (distribution, payoffs).
py::dict solve_game(const NormalFormGame<Rational>& g, const std::string& method, int label,
                    const std::string& objective, py::object exact_arg, std::size_t max_memory_mib) {
  // The command's default: lh for two players, simpdiv for more.
  const std::string m = !method.empty() ? method : g.num_players() == 2 ? "lh" : "simpdiv";
  const bool lp = m == "minimax" || m == "ce" || m == "cce";
  const bool n_support = m == "support" && g.num_players() != 2;
  if (!(m == "lh" || m == "all" || m == "support" || m == "pure" || m == "simpdiv" || lp))
    throw InputError({"", 0, 0, "method"},
                     "'" + m + "' is not one of lh, all, support, pure, minimax, ce, cce, simpdiv");
  // exact=None: exact wherever the method is (simpdiv computes in floating point; exact=True
  // gives its certified rational profile).
  const bool exact = exact_arg.is_none() ? !(lp || n_support || m == "simpdiv") : exact_arg.cast<bool>();
  if (exact && lp)
    throw InputError(SourceLocation{"", 0, 0, "exact"},
                     "method '" + m + "' is solved in floating point only (an LP solver)");
  if (exact && n_support)
    throw InputError(SourceLocation{"", 0, 0, "exact"},
                     "support search for more than two players runs in floating point only");
  const CeObjective obj = objective_of(objective);
  const NormalFormGame<double> gd = to_double(g, "");
  py::dict out;
  out["kind"] = "nash";
  out["exact"] = exact;
  out["shape"] = g.num_actions();
  if (m == "lh" || m == "all") {
    const auto b = two_players(g, m);
    if (m == "lh" && (label < 0 || label >= b.rows + b.cols))
      throw InputError(
          SourceLocation{"", 0, 0, "label"},
          "label " + std::to_string(label) + " is outside 0.." + std::to_string(b.rows + b.cols - 1));
    std::vector<Equilibrium<Rational>> eqs;
    {
      py::gil_scoped_release release;
      EnumerationControl control;
      control.max_memory = max_memory_mib << 20;
      // Ctrl-C stops a long enumeration (KeyboardInterrupt).
      control.keep_going = [](std::uint64_t) {
        py::gil_scoped_acquire acquire;
        return PyErr_CheckSignals() == 0;
      };
      try {
        eqs = m == "lh" ? std::vector{lemke_howson(b, label)} : extreme_equilibria(b, control);
      } catch (const EnumerationStopped&) {
        py::gil_scoped_acquire acquire;
        throw py::error_already_set();
      }
    }
    out["equilibria"] = exact_or_rounded(eqs, exact);
  } else if (m == "support") {
    if (g.num_players() == 2) {
      const auto b = to_bimatrix(g);
      std::vector<Equilibrium<Rational>> eqs;
      {
        py::gil_scoped_release release;
        eqs = support_enumeration(b);
      }
      out["equilibria"] = exact_or_rounded(eqs, exact);
    } else {
      SupportSearchOptions opt;
      opt.max_equilibria = 0;
      std::vector<Equilibrium<double>> eqs;
      {
        py::gil_scoped_release release;
        eqs = support_search_equilibria(gd, opt);
      }
      out["equilibria"] = profiles(eqs);
    }
  } else if (m == "simpdiv") {
    NplayerResult r;
    {
      py::gil_scoped_release release;
      NplayerSolver solver;
      NplayerOptions opt;
      opt.mixed_only = true;
      r = solver.solve(gd, opt);
    }
    if (!r.found)
      throw SolverError(
          "simplicial subdivision found no profile within the regret tolerance (smallest regret " +
          py::str(py::float_(r.max_regret)).cast<std::string>() + " after " + std::to_string(r.restarts) +
          " restarts)");
    const NplayerCertificate c = certify(g, r.strategies);
    if (exact)
      out["equilibria"] =
          profiles(std::vector{Equilibrium<Rational>{c.profile, expected_payoffs(g, c.profile)}});
    else
      out["equilibria"] = profiles(std::vector{Equilibrium<double>{r.strategies, r.payoffs}});
    py::dict cert;
    cert["kind"] = c.exact ? "exact" : "epsilon";
    py::list prof;
    for (const auto& sp : c.profile) prof.append(fractions(sp));
    cert["profile"] = prof;
    cert["regret_bound"] = fractions(c.regret_bound);
    out["certificate"] = cert;
    out["restarts"] = r.restarts;
    out["pivots"] = r.pivots;
  } else if (m == "pure") {
    out["equilibria"] = exact_or_rounded(pure_equilibria(g), exact);
  } else if (m == "minimax") {
    two_players(g, m);
    const auto z = solve_zero_sum(gd);
    Equilibrium<double> e{{z.row, z.col}, expected_payoffs(gd, StrategyProfile<double>{z.row, z.col})};
    out["equilibria"] = profiles(std::vector{e});
    out["value"] = number(z.value);
  } else {  // ce, cce
    const auto d = m == "ce" ? correlated_equilibrium(gd, obj, 0) : coarse_correlated_equilibrium(gd, obj, 0);
    py::list dist;
    for (double v : d) dist.append(number(v));
    py::list pay;
    for (double v : expected_payoffs(gd, d)) pay.append(number(v));
    out["kind"] = "correlated";
    py::list eqs;
    eqs.append(py::make_tuple(dist, pay));
    out["equilibria"] = eqs;
  }
  return out;
}

NormalFormGame<Rational> game_from_arrays(const std::vector<int>& num_actions, py::sequence payoffs) {
  if (num_actions.empty()) throw InputError({"", 0, 0, "payoffs"}, "a game needs at least one player");
  for (int k : num_actions)
    if (k < 1) throw InputError({"", 0, 0, "payoffs"}, "every player needs at least one action");
  NormalFormGame<Rational> g(num_actions);
  if (static_cast<std::size_t>(py::len(payoffs)) != g.payoffs().size())
    throw InputError({"", 0, 0, "payoffs"}, "expected " + std::to_string(g.payoffs().size()) + " payoffs");
  std::size_t k = 0;
  for (py::handle x : payoffs) {
    const std::size_t profile = k / num_actions.size();
    const int player = static_cast<int>(k % num_actions.size());
    std::string where = "payoffs[player " + std::to_string(player + 1) + "][";
    auto actions = g.profile(profile);
    for (std::size_t p = 0; p < actions.size(); ++p) where += (p ? "," : "") + std::to_string(actions[p]);
    g.payoffs()[k++] = to_rational(x, where + "]");
  }
  return g;
}

}  // namespace

void bind_solve(py::module_& m) {
  m.def(
      "solve_arrays",
      [](const std::vector<int>& num_actions, py::sequence payoffs, const std::string& method, int label,
         const std::string& objective, py::object exact, std::size_t max_memory) {
        return solve_game(game_from_arrays(num_actions, payoffs), method, label, objective, exact,
                          max_memory);
      },
      py::arg("num_actions"), py::arg("payoffs"), py::arg("method"), py::arg("label"), py::arg("objective"),
      py::arg("exact"), py::arg("max_memory"),
      "Solves the game with num_actions[p] actions per player p and payoffs laid out "
      "[profile * n + player], profiles row-major (player 1 most significant).");
  m.def(
      "solve_nfg",
      [](const std::string& path, const std::string& method, int label, const std::string& objective,
         py::object exact, std::size_t max_memory) {
        const NormalFormGame<Rational> g = read_nfg(path);
        try {
          return solve_game(g, method, label, objective, exact, max_memory);
        } catch (const InputError& e) {
          // Name the file as the command does for errors about the game as a whole.
          if (!e.where().file.empty()) throw;
          SourceLocation w = e.where();
          w.file = path;
          throw InputError(w, e.what_only());
        } catch (const ResourceLimitError& e) {
          throw ResourceLimitError(path + ": " + e.what() + " (raise max_memory)");
        }
      },
      py::arg("path"), py::arg("method"), py::arg("label"), py::arg("objective"), py::arg("exact"),
      py::arg("max_memory"), "Solves the game of a Gambit .nfg file.");
  m.def(
      "nfg_text",
      [](const std::vector<int>& num_actions, py::sequence payoffs) {
        return to_nfg(game_from_arrays(num_actions, payoffs));
      },
      "The game as Gambit .nfg text (exact numbers).");
}

}  // namespace nashgrid::python
