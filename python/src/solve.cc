// nashgrid.solve: the methods of `nashgrid solve` (cli/cmd_solve.cc) on a game given as
// payoff arrays or an .nfg file, with the same choices: two-player methods solve exactly and,
// unless exact results are asked for, round once to the nearest double.
#include <cmath>

#include "bindings.h"
#include "nashgrid/analysis/stationary_policy.h"
#include "nashgrid/core/error.h"
#include "nashgrid/equilibrium/nfg_io.h"
#include "nashgrid/equilibrium/pure.h"
#include "nashgrid/equilibrium/solve_methods.h"
#include "nashgrid/equilibrium/verify.h"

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

// What a method returns: {"kind": "nash" | "correlated", "exact": bool, "equilibria": [...],
// "value": minimax value (minimax only)}; correlated ones as (distribution, payoffs).
py::dict solve_game(const NormalFormGame<Rational>& g, const std::string& method, int label,
                    const std::string& objective, py::object exact_arg, std::size_t max_memory_mib) {
  SolveOptions o;
  // The command's default: lh for two players, simpdiv for more.
  o.method = method.empty() ? default_solve_method(g.num_players()) : solve_method_named(method);
  const bool n_support = o.method == SolveMethod::kSupport && g.num_players() != 2;
  // exact=None: exact wherever the method is (simpdiv computes in floating point; exact=True
  // gives its certified rational profile).
  o.exact = exact_arg.is_none() ? !(solve_method_info(o.method).floating_only || n_support ||
                                    o.method == SolveMethod::kSimplicial)
                                : exact_arg.cast<bool>();
  o.label = label;
  o.objective = ce_objective_named(objective);
  o.control.max_memory = max_memory_mib << 20;
  // Ctrl-C stops a long enumeration (KeyboardInterrupt).
  o.control.keep_going = [](std::uint64_t) {
    py::gil_scoped_acquire acquire;
    return PyErr_CheckSignals() == 0;
  };
  SolveResult r;
  {
    py::gil_scoped_release release;
    r = nashgrid::solve_game(g, o);
  }
  if (r.stopped == EnumerationStopped::kKeepGoing) throw py::error_already_set();
  py::dict out;
  out["kind"] = "nash";
  out["exact"] = o.exact;
  out["shape"] = g.num_actions();
  switch (o.method) {
    case SolveMethod::kLemkeHowson:
    case SolveMethod::kAllExtreme:
      out["equilibria"] = exact_or_rounded(r.exact, o.exact);
      break;
    case SolveMethod::kSupport:
      out["equilibria"] = n_support ? profiles(r.floating) : exact_or_rounded(r.exact, o.exact);
      break;
    case SolveMethod::kSimplicial: {
      out["equilibria"] = o.exact ? profiles(r.exact) : profiles(r.floating);
      const NplayerCertificate& c = *r.certificate;
      py::dict cert;
      cert["kind"] = c.exact ? "exact" : "epsilon";
      py::list prof;
      for (const auto& sp : c.profile) prof.append(fractions(sp));
      cert["profile"] = prof;
      cert["regret_bound"] = fractions(c.regret_bound);
      out["certificate"] = cert;
      out["restarts"] = r.restarts;
      out["pivots"] = r.pivots;
      break;
    }
    case SolveMethod::kPure: {
      std::vector<Equilibrium<Rational>> eqs;
      for (std::size_t k : r.pure_profiles) eqs.push_back(pure_profile_as_equilibrium(g, k));
      out["equilibria"] = exact_or_rounded(eqs, o.exact);
      break;
    }
    case SolveMethod::kMinimax:
      out["equilibria"] = profiles(r.floating);
      out["value"] = number(*r.value);
      break;
    case SolveMethod::kCorrelated:
    case SolveMethod::kCoarseCorrelated: {
      py::list dist;
      for (double v : r.distribution) dist.append(number(v));
      py::list pay;
      for (double v : r.distribution_payoffs) pay.append(number(v));
      out["kind"] = "correlated";
      py::list eqs;
      eqs.append(py::make_tuple(dist, pay));
      out["equilibria"] = eqs;
      break;
    }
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
