// Scenarios, the compiled game and its simulation, for Python: nashgrid.scenario(),
// Scenario.compile(), Game's sizes and transition law as NumPy arrays, and the seeded
// Environment behind nashgrid.parallel_env.
#include "bindings.h"
#include "nashgrid/cli/scenario_args.h"
#include "nashgrid/game/compile.h"
#include "nashgrid/game/environment.h"
#include "nashgrid/report/scenario_summary.h"
#include "nashgrid/scenario/builtin.h"
#include "nashgrid/scenario/describe.h"
#include "nashgrid/scenario/loader.h"

namespace nashgrid::python {
namespace {

using ScenarioPtr = std::shared_ptr<Scenario>;

std::vector<std::string> labels(const Scenario& s, const std::vector<int>& cells) {
  std::vector<std::string> out;
  for (int c : cells) out.push_back(s.topology.cell(c).label);
  return out;
}

// The environment with the game it plays (kept alive by it).
struct Simulation {
  GamePtr game;
  Environment env;
  Simulation(GamePtr g, std::int64_t max_steps) : game(std::move(g)), env(*game, max_steps) {}
};

py::tuple step_tuple(const StepResult& r) {
  std::vector<double> rewards(r.rewards.begin(), r.rewards.end());
  return py::make_tuple(r.next, array(rewards, {static_cast<py::ssize_t>(rewards.size())}), r.terminated,
                        r.truncated, r.outcome);
}

}  // namespace

void bind_scenario(py::module_& m) {
  m.def("builtin_scenario_names", &builtin_scenario_names,
        "The built-in scenarios' names, in the command's order.");
  m.def(
      "load_scenario",
      [](const std::string& name_or_path, const std::vector<std::string>& sets) {
        return std::make_shared<Scenario>(load_scenario(name_or_path, cli::parse_overrides(sets)));
      },
      py::arg("name_or_path"), py::arg("sets") = std::vector<std::string>{},
      "A built-in scenario or a YAML file, with --set NAME=VALUE overrides.");

  py::class_<Scenario, ScenarioPtr>(m, "Scenario", "A validated scenario (nashgrid.scenario() makes one).",
                                    py::dynamic_attr())
      .def_readonly("name", &Scenario::name)
      .def_readonly("description", &Scenario::description)
      .def_readonly("source", &Scenario::source)
      .def_property_readonly("num_robots", &Scenario::num_robots)
      .def_property_readonly("robot_names",
                             [](const Scenario& s) {
                               std::vector<std::string> out;
                               for (const auto& r : s.robots) out.push_back(r.name);
                               return out;
                             })
      .def_property_readonly(
          "starts",
          [](const Scenario& s) {
            std::vector<int> cells;
            for (const auto& r : s.robots) cells.push_back(r.start);
            return labels(s, cells);
          },
          "Each robot's start cell (its label).")
      .def_property_readonly(
          "goals",
          [](const Scenario& s) {
            std::vector<std::vector<std::string>> out;
            for (const auto& r : s.robots) out.push_back(labels(s, r.goals));
            return out;
          },
          "Each robot's goal cells (labels).")
      .def_property_readonly("action_names", &Scenario::action_names)
      .def_property_readonly("topology", [](const Scenario& s) { return to_string(s.topology.kind()); })
      .def_property_readonly("num_cells", [](const Scenario& s) { return s.topology.num_cells(); })
      .def_property_readonly("cell_labels",
                             [](const Scenario& s) {
                               std::vector<std::string> out;
                               for (const auto& c : s.topology.cells()) out.push_back(c.label);
                               return out;
                             })
      .def_property_readonly(
          "blocked",
          [](const Scenario& s) {
            std::vector<bool> out;
            for (const auto& c : s.topology.cells()) out.push_back(c.blocked);
            return out;
          },
          "Per cell: an obstacle.")
      .def_property_readonly("discount", [](const Scenario& s) { return fraction(s.discount); })
      .def_property_readonly(
          "parameters",
          [](const Scenario& s) {
            py::dict out;
            for (const auto& p : s.parameters) out[py::str(p.name)] = fraction(p.value);
            return out;
          },
          "The scenario's parameters after the overrides: name -> Fraction.")
      .def("show", &scenario_summary, "What `nashgrid show` prints.")
      .def("draw_map", &draw_map, "The map as `nashgrid show` draws it.")
      .def("map_legend", &map_legend)
      .def("describe_rules", &describe_rules)
      .def(
          "draw_positions",
          [](const Scenario& s, const std::vector<int>& cells) {
            if (static_cast<int>(cells.size()) != s.num_robots())
              throw InputError({"", 0, 0, "cells"}, "one cell per robot");
            Scenario now = s;
            for (int i = 0; i < s.num_robots(); ++i) now.robots[i].start = cells[i];
            return draw_map(now);
          },
          "The map with robot k's mark (S<k>) on cells[k] instead of its start.")
      .def(
          "game_size",
          [](const Scenario& s) {
            GameSize z = game_size(s);
            py::dict out;
            out["states"] = z.states;
            out["terminal_states"] = z.terminal_states;
            out["joint_actions"] = z.joint_actions;
            out["estimated_bytes"] = z.estimated_bytes;
            return out;
          },
          "Sizes of the compiled game, computed without building it.")
      .def(
          "compile",
          [](const Scenario& s) {
            GamePtr g;
            {
              py::gil_scoped_release release;
              g = std::make_shared<StochasticGame>(compile(s));
            }
            return g;
          },
          "The compiled stochastic game.");

  py::class_<StochasticGame, GamePtr>(m, "Game", "A compiled tabular stochastic game.", py::dynamic_attr())
      .def_property_readonly("num_players", &StochasticGame::num_players)
      .def_property_readonly("num_states", &StochasticGame::num_states)
      .def_property_readonly("num_terminal_states", &StochasticGame::num_terminal_states)
      .def_property_readonly("start_state", &StochasticGame::start_state)
      .def_property_readonly("discount", [](const StochasticGame& g) { return fraction(g.discount_exact()); })
      .def_property_readonly("action_names", &StochasticGame::action_names)
      .def_property_readonly("cell_labels", &StochasticGame::cell_labels)
      .def_property_readonly("player_names", &StochasticGame::player_names)
      .def_property_readonly("total_joint_actions", &StochasticGame::total_joint_actions)
      .def_property_readonly("num_transitions", &StochasticGame::num_transitions)
      .def_property_readonly("memory_bytes", &StochasticGame::memory_bytes)
      .def("is_terminal", &StochasticGame::is_terminal, py::arg("state"))
      .def("state_label", &StochasticGame::state_label, py::arg("state"))
      .def("find_state", &StochasticGame::find_state_by_label, py::arg("label"),
           "The state whose robots stand on these cells ('8,5', robot 1 first), or None.")
      .def(
          "legal_actions",
          [](const StochasticGame& g, StateId s, int p) {
            auto a = g.legal_actions(s, p);
            return std::vector<int>(a.begin(), a.end());
          },
          py::arg("state"), py::arg("player"), "Indices into action_names; empty at terminal states.")
      .def("num_joint_actions", &StochasticGame::num_joint_actions, py::arg("state"))
      .def("joint_offset", &StochasticGame::joint_offset, py::arg("state"))
      .def("local_actions", &StochasticGame::local_actions, py::arg("state"), py::arg("joint"),
           "Each player's position in its legal_actions list in this joint action.")
      .def(
          "joint_index",
          [](const StochasticGame& g, StateId s, const std::vector<int>& local) {
            return g.joint_index(s, local);
          },
          py::arg("state"), py::arg("local_actions"))
      .def(
          "positions",
          [](const StochasticGame& g) {
            std::vector<std::int32_t> out;
            out.reserve(static_cast<std::size_t>(g.num_states()) * g.num_players());
            for (StateId s = 0; s < g.num_states(); ++s)
              for (int c : g.positions(s)) out.push_back(c);
            return array(out, {g.num_states(), g.num_players()});
          },
          "positions()[s, p]: the cell index of robot p in state s.")
      .def(
          "terminal",
          [](const StochasticGame& g) {
            std::vector<bool> t;
            for (StateId s = 0; s < g.num_states(); ++s) t.push_back(g.is_terminal(s));
            py::array_t<bool> a(g.num_states());
            for (StateId s = 0; s < g.num_states(); ++s) a.mutable_at(s) = t[s];
            return a;
          },
          "terminal()[s]: the game is over in s.")
      .def(
          "action_mask",
          [](const StochasticGame& g) {
            const auto A = static_cast<py::ssize_t>(g.action_names().size());
            py::array_t<std::int8_t> a(
                {static_cast<py::ssize_t>(g.num_states()), static_cast<py::ssize_t>(g.num_players()), A});
            std::fill(a.mutable_data(), a.mutable_data() + a.size(), 0);
            auto r = a.mutable_unchecked<3>();
            for (StateId s = 0; s < g.num_states(); ++s)
              for (int p = 0; p < g.num_players(); ++p)
                for (auto act : g.legal_actions(s, p)) r(s, p, act) = 1;
            return a;
          },
          "action_mask()[s, p, a] = 1 when action a (of action_names) is legal for player p in s.")
      .def(
          "law",
          [](const StochasticGame& g) {
            const int n = g.num_players();
            std::vector<std::int64_t> joint_first{0}, transition_first{0};
            std::vector<std::int32_t> next;
            std::vector<double> prob, reward;
            for (StateId s = 0; s < g.num_states(); ++s) {
              for (int j = 0; j < g.num_joint_actions(s); ++j) {
                for (const Transition& t : g.transitions(s, j)) {
                  const OutcomeKind& k = g.outcome_kind(t.kind);
                  next.push_back(t.next);
                  prob.push_back(k.prob);
                  reward.insert(reward.end(), k.reward.begin(), k.reward.end());
                }
                transition_first.push_back(static_cast<std::int64_t>(next.size()));
              }
              joint_first.push_back(static_cast<std::int64_t>(transition_first.size() - 1));
            }
            const auto T = static_cast<py::ssize_t>(next.size());
            py::dict out;
            out["joint_offset"] = array(joint_first, {static_cast<py::ssize_t>(joint_first.size())});
            out["transition_offset"] =
                array(transition_first, {static_cast<py::ssize_t>(transition_first.size())});
            out["next"] = array(next, {T});
            out["probability"] = array(prob, {T});
            out["reward"] = array(reward, {T, static_cast<py::ssize_t>(n)});
            return out;
          },
          "The transition law in compressed rows: the joint actions of state s are "
          "joint_offset[s]..joint_offset[s+1]-1 (global numbering), the outcomes of global joint "
          "action g are transition_offset[g]..transition_offset[g+1]-1, each with its next state, "
          "probability and rewards (one column per player).")
      .def(
          "transitions",
          [](const StochasticGame& g, StateId s, int joint) {
            if (s < 0 || s >= g.num_states() || joint < 0 || joint >= g.num_joint_actions(s))
              throw InputError({"", 0, 0, "joint"}, "no such state or joint action");
            py::list out;
            for (const Transition& t : g.transitions(s, joint)) {
              const OutcomeKind& k = g.outcome_kind(t.kind);
              out.append(py::make_tuple(t.next, fraction(k.prob_exact), fractions(k.reward_exact)));
            }
            return out;
          },
          py::arg("state"), py::arg("joint"),
          "The exact outcomes (next state, probability, rewards) of a joint action.");

  py::class_<Simulation>(m, "Simulation", "The seeded simulation of a game (game/environment.h).")
      .def(py::init<GamePtr, std::int64_t>(), py::arg("game"), py::arg("max_steps") = 0)
      .def(
          "reset", [](Simulation& sim, std::uint64_t seed) { return sim.env.reset(seed); }, py::arg("seed"))
      .def("restart", [](Simulation& sim) { return sim.env.restart(); })
      .def(
          "step",
          [](Simulation& sim, int joint) {
            const StateId s = sim.env.state();
            if (sim.game->is_terminal(s))
              throw InputError({"", 0, 0, "actions"}, "the episode is over: reset()");
            if (joint < 0 || joint >= sim.game->num_joint_actions(s))
              throw InputError({"", 0, 0, "actions"}, "joint action " + std::to_string(joint) +
                                                          " is outside 0.." +
                                                          std::to_string(sim.game->num_joint_actions(s) - 1));
            return step_tuple(sim.env.step(joint));
          },
          py::arg("joint"), "(next state, rewards, terminated, truncated, outcome index)")
      .def_property_readonly("state", [](const Simulation& sim) { return sim.env.state(); })
      .def_property_readonly("steps", [](const Simulation& sim) { return sim.env.steps(); })
      .def(
          "uniform_legal",
          [](Simulation& sim, int player) {
            const auto legal = sim.game->legal_actions(sim.env.state(), player);
            return static_cast<int>(legal[sim.env.rng().uniform_int(legal.size())]);
          },
          py::arg("player"),
          "One of the player's legal actions, uniformly, from the simulation's generator.");
}

}  // namespace nashgrid::python
