// nashgrid.analyze: what `nashgrid analyze` computes (cli/cmd_analyze.cc): Nash value
// iteration under a selection rule, the exact certificate, NashConv and the equilibria found
// under the other rules; values exact (Fraction) or as NumPy arrays, and the command's own
// text and JSON renderings.
#include <algorithm>

#include "bindings.h"
#include "nashgrid/analysis/best_response.h"
#include "nashgrid/analysis/certificate.h"
#include "nashgrid/analysis/equilibrium_search.h"
#include "nashgrid/analysis/nash_value_iteration.h"
#include "nashgrid/analysis/stage_table.h"
#include "nashgrid/core/error.h"
#include "nashgrid/report/analysis_output.h"
#include "nashgrid/report/analysis_run.h"

namespace nashgrid::python {
namespace {

// One analysis; everything the renderings need stays alive with it.
struct Analysis {
  GamePtr game;
  std::string scenario;
  SelectionRule rule;
  NashValueIterationResult vi;
  Certificate cert;
  NashConv nc;
  std::vector<FoundEquilibrium> found;
  std::vector<StateId> states;
  std::string search_note;
  SelectionFallback fallback;
  std::vector<std::string> failed;  // rules that reached no fixed point, as the command reports them

  Analysis(GamePtr g, std::string name, const std::string& selection)
      : game(std::move(g)),
        scenario(std::move(name)),
        rule(SelectionRule::parse(selection)),
        vi(*game),
        cert(*game) {}

  AnalysisReport report() {
    AnalysisReport a;
    a.scenario = scenario;
    a.game = game.get();
    a.vi = &vi;
    a.cert = &cert;
    a.selection = rule.name();
    a.nc = nc;
    a.states = states;
    a.found = found;
    a.search_note = search_note;
    a.fallback = fallback;
    return a;
  }

  StateId state_of(py::handle s) const {
    if (py::isinstance<py::str>(s)) {
      auto found_state = game->find_state_by_label(s.cast<std::string>());
      if (!found_state)
        throw InputError({"state", 0, 0, s.cast<std::string>()},
                         "no such state in " + scenario + " (write the robots' cell labels, robot 1 first)");
      return *found_state;
    }
    const auto k = s.cast<StateId>();
    if (k < 0 || k >= game->num_states())
      throw InputError({"", 0, 0, "state"}, "no state " + std::to_string(k));
    return k;
  }
};

std::shared_ptr<Analysis> analyze(GamePtr game, const std::string& scenario, const std::string& selection,
                                  bool selection_given, const std::vector<std::string>& state_labels,
                                  bool all_states, py::object search, int max_iterations) {
  auto a = std::make_shared<Analysis>(std::move(game), scenario, selection);
  const StochasticGame& g = *a->game;
  if (max_iterations < 0) throw InputError({"", 0, 0, "max_iterations"}, "must be >= 0");
  const std::string name = a->rule.name();
  bool interrupted = false;
  AnalysisRequest request;
  request.scenario = scenario;
  request.rule = a->rule;
  request.rule_given = selection_given;
  if (!search.is_none()) request.search = search.cast<bool>();
  request.state_labels = state_labels;
  request.all_states = all_states;
  request.options.max_iterations = max_iterations;
  request.options.on_sweep = [&interrupted](const NashValueIterationProgress&) {  // Ctrl-C stops the sweeps
    py::gil_scoped_acquire acquire;
    if (PyErr_CheckSignals() != 0) interrupted = true;
    return !interrupted;
  };
  request.stopped = [&interrupted] { return interrupted; };
  {
    py::gil_scoped_release release;
    AnalysisRun run = run_analysis(g, request);
    if (!interrupted) {
      a->states = run.report.states;
      a->search_note = run.report.search_note;
      a->found = std::move(run.report.found);
      a->fallback = run.report.fallback;
      a->nc = run.report.nc;
      a->rule = run.analyzed->chosen().rule;
      a->vi = std::move(run.vi());
      a->cert = std::move(*run.analyzed->chosen().certificate);
    }
  }
  if (interrupted) throw py::error_already_set();
  if (!a->vi.converged) a->failed.push_back("rule " + name + ": " + a->vi.describe(g));
  for (const auto& f : a->found)
    if (!f.converged && f.rules.front() != a->rule.name())
      a->failed.push_back("rule " + f.rules.front() + ": " + f.outcome_text);
  return a;
}

py::list exact_strategies(const std::vector<std::vector<Rational>>& st) {
  py::list out;
  for (const auto& s : st) out.append(fractions(s));
  return out;
}

std::vector<Rational> state_values(const StochasticGame& g, const Certificate& c, StateId s) {
  const int n = g.num_players();
  return {c.values.begin() + static_cast<std::ptrdiff_t>(s) * n,
          c.values.begin() + static_cast<std::ptrdiff_t>(s + 1) * n};
}

// Probabilities by action index (of action_names), 0 for illegal actions: [s, p, a].
template <class Table, class Get>
py::array_t<double> policy_array(const StochasticGame& g, const Table& t, Get get) {
  const auto A = static_cast<py::ssize_t>(g.action_names().size());
  py::array_t<double> out(
      {static_cast<py::ssize_t>(g.num_states()), static_cast<py::ssize_t>(g.num_players()), A});
  std::fill(out.mutable_data(), out.mutable_data() + out.size(), 0.0);
  auto r = out.mutable_unchecked<3>();
  for (StateId s = 0; s < g.num_states(); ++s)
    for (int p = 0; p < g.num_players(); ++p) {
      auto legal = g.legal_actions(s, p);
      auto x = t.strategy(s, p);
      for (std::size_t k = 0; k < legal.size(); ++k) r(s, p, legal[k]) = get(x[k]);
    }
  return out;
}

}  // namespace

void bind_analyze(py::module_& m) {
  m.def("analyze", &analyze, py::arg("game"), py::arg("scenario"), py::arg("selection"),
        py::arg("selection_given"), py::arg("states"), py::arg("all_states"), py::arg("search"),
        py::arg("max_iterations"));

  py::class_<Analysis, std::shared_ptr<Analysis>>(m, "Analysis",
                                                  "An exact analysis (nashgrid.analyze makes one).")
      .def_property_readonly("game", [](const Analysis& a) { return a.game; })
      .def_property_readonly("selection", [](const Analysis& a) { return a.rule.name(); })
      .def_property_readonly("converged", [](const Analysis& a) { return a.vi.converged; })
      .def_property_readonly("iterations", [](const Analysis& a) { return a.vi.iterations; })
      .def_property_readonly("residual", [](const Analysis& a) { return a.vi.residual; })
      .def_property_readonly(
          "search_note", [](const Analysis& a) { return a.search_note; },
          "Why the multi-rule search did not run (empty when it did).")
      .def_property_readonly(
          "failed_rules", [](const Analysis& a) { return a.failed; },
          "The selection rules that reached no fixed point, one line each (the command "
          "prints them and exits with code 3).")
      .def_property_readonly(
          "states", [](const Analysis& a) { return a.states; },
          "The states the renderings show (start state by default).")
      .def_property_readonly(
          "q",
          [](const Analysis& a) {
            return array(a.vi.q, {static_cast<py::ssize_t>(a.game->total_joint_actions()),
                                  static_cast<py::ssize_t>(a.game->num_players())});
          },
          "Value iteration's Nash Q table: q[game.joint_offset(s) + joint, p] (floats).")
      .def_property_readonly(
          "values",
          [](const Analysis& a) {
            return array(a.vi.values,
                         {a.game->num_states(), static_cast<py::ssize_t>(a.game->num_players())});
          },
          "Value iteration's values[s, p] (floats; 0 at terminal states).")
      .def(
          "exact_values",
          [](const Analysis& a, py::object state) {
            if (state.is_none()) {
              py::list out;
              for (StateId s = 0; s < a.game->num_states(); ++s)
                out.append(fractions(state_values(*a.game, a.cert, s)));
              return py::object(out);
            }
            return py::object(fractions(state_values(*a.game, a.cert, a.state_of(state))));
          },
          py::arg("state") = py::none(),
          "The certified profile's exact values (Fractions) at a state (index or label), or at every state.")
      .def_property_readonly(
          "start_values",
          [](const Analysis& a) { return fractions(state_values(*a.game, a.cert, a.game->start_state())); })
      .def(
          "policy",
          [](const Analysis& a) { return policy_array(*a.game, a.vi.policy, [](double x) { return x; }); },
          "Value iteration's stationary profile: policy()[s, p, a] = probability of action a "
          "(index into action_names) for player p in s.")
      .def(
          "exact_strategies",
          [](const Analysis& a, py::handle state) {
            const StateId s = a.state_of(state);
            py::list out;
            for (int p = 0; p < a.game->num_players(); ++p) {
              auto x = a.cert.policy.strategy(s, p);
              out.append(fractions(std::vector<Rational>(x.begin(), x.end())));
            }
            return out;
          },
          py::arg("state"),
          "The certified profile at a state: per player, over its legal actions (Fractions).")
      .def_property_readonly(
          "certificate",
          [](const Analysis& a) {
            py::dict d;
            d["status"] = Certificate::status_name(a.cert.status);
            d["certified"] = a.cert.certified();
            d["summary"] = a.cert.summary(*a.game);
            d["max_gain"] = fraction(a.cert.max_gain);
            d["epsilon"] = fraction(a.cert.epsilon);
            d["worst_state"] = a.cert.worst_state;
            d["worst_player"] = a.cert.worst_player;
            d["value_forms"] = a.cert.value_forms;
            return d;
          },
          "The exact certificate: status (exact, approximate, violated, unchecked), summary, "
          "max_gain and epsilon (Fractions).")
      .def_property_readonly(
          "nash_conv", [](const Analysis& a) { return nash_conv_dict(a.nc); },
          "NashConv of the certified profile at the start state: total, and per player "
          "gain, profile_value, best_response_value.")
      .def(
          "stage",
          [](const Analysis& a, py::handle state) {
            const StochasticGame& g = *a.game;
            const StateId s = a.state_of(state);
            StageTable t = stage_table(g, a.cert, s);
            py::dict d;
            d["state"] = g.state_label(s);
            d["actions"] = t.action_names;
            d["q"] = fractions(t.q);
            py::list eqs;
            for (const auto& e : t.equilibria)
              eqs.append(py::make_tuple(exact_strategies(e.strategies), fractions(e.payoffs),
                                        describe_strategies(g, s, e.strategies)));
            d["equilibria"] = eqs;
            d["chosen"] = t.chosen;
            d["values"] = fractions(t.values);
            d["certified"] = t.certified;
            py::list path;
            for (const auto& step : equilibrium_path(g, a.cert.policy, s)) {
              py::dict p;
              p["state"] = g.state_label(step.state);
              p["terminal"] = g.is_terminal(step.state);
              if (step.joint >= 0) {
                p["play"] = describe_strategies(g, step.state, step.strategies);
                p["probability"] = fraction(step.probability);
              }
              path.append(p);
            }
            d["path"] = path;
            return d;
          },
          py::arg("state"),
          "The exact stage game at a state (index or label): its Nash Q table q[joint * n + p], every "
          "stage equilibrium (strategies, payoffs, description), the chosen one, the values, and the "
          "equilibrium path from there.")
      .def_property_readonly(
          "equilibria_found",
          [](const Analysis& a) {
            const StochasticGame& g = *a.game;
            py::list out;
            for (const auto& f : a.found) {
              py::dict d;
              d["rules"] = f.rules;
              d["start_values"] = fractions(state_values(g, f.certificate, g.start_state()));
              d["certificate"] = Certificate::status_name(f.certificate.status);
              d["certified"] = f.certificate.certified();
              d["converged"] = f.converged;
              std::vector<std::vector<Rational>> st;
              for (int p = 0; p < g.num_players(); ++p) {
                auto x = f.certificate.policy.strategy(g.start_state(), p);
                st.emplace_back(x.begin(), x.end());
              }
              d["start_strategies"] = exact_strategies(st);
              d["start_play"] = describe_strategies(g, g.start_state(), st);
              out.append(d);
            }
            return out;
          },
          "The distinct certified equilibria that value iteration reaches under the default selection rules.")
      .def(
          "json", [](Analysis& a, bool exact) { return analysis_json(a.report(), exact); },
          py::arg("exact") = false, "What `nashgrid analyze --format json [--exact]` prints.")
      .def(
          "text", [](Analysis& a) { return analysis_text(a.report()); }, "What `nashgrid analyze` prints.");
}

}  // namespace nashgrid::python
