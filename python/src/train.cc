// nashgrid.train: one learning run as `nashgrid train` makes it (cli/cmd_train.cc): the same
// option parsing (cli/learning_args), seed derivation and exact reference, so the same
// options give the same numbers; results as NumPy arrays and the command's result files.
#include <cmath>

#include "bindings.h"
#include "nashgrid/cli/learning_args.h"
#include "nashgrid/core/error.h"
#include "nashgrid/experiment/batch.h"
#include "nashgrid/experiment/result_files.h"
#include "nashgrid/experiment/training.h"

namespace nashgrid::python {
namespace {

struct Training {
  GamePtr game;
  std::string scenario;
  TrainingResult result;
};

std::shared_ptr<Training> train(GamePtr game, const std::string& scenario, const py::dict& options) {
  cli::LearningArgs a;
  double exploit_prob = 0.5;
  for (auto [key, value] : options) {
    const auto k = key.cast<std::string>();
    if (value.is_none()) continue;
    if (k == "algo")
      a.algo = value.cast<std::string>();
    else if (k == "steps")
      a.steps = number_text(value, "--steps");
    else if (k == "episodes")
      a.episodes = number_text(value, "--episodes");
    else if (k == "alpha")
      a.alpha = value.cast<std::string>();
    else if (k == "selection")
      a.selection = value.cast<std::string>();
    else if (k == "q_init")
      a.q_init = value.cast<double>();
    else if (k == "max_episode_steps")
      a.max_episode_steps = value.cast<std::int64_t>();
    else if (k == "metrics_every")
      a.metrics_every = number_text(value, "--metrics-every");
    else if (k == "wolf_delta_win")
      a.wolf_delta_win = value.cast<double>();
    else if (k == "wolf_delta_lose")
      a.wolf_delta_lose = value.cast<double>();
    else if (k == "seed")
      a.seed = value.cast<std::uint64_t>();
    else if (k == "eq_tol")
      a.eq_tol = value.cast<double>();
    else if (k == "exploit_prob")
      exploit_prob = value.cast<double>();
    else
      throw InputError({"", 0, 0, k}, "train() has no option '" + k + "'");
  }
  TrainingConfig config = cli::training_config(a, "100000");
  config.exploit_prob = exploit_prob;
  config.seed = run_seed(a.seed, 0);
  auto t = std::make_shared<Training>();
  t->game = std::move(game);
  t->scenario = scenario;
  const StochasticGame& g = *t->game;
  std::unique_ptr<ExactReference> exact;
  {
    py::gil_scoped_release release;
    try {
      exact = std::make_unique<ExactReference>(exact_reference(g, config.learner.selection, a.eq_tol));
    } catch (const SolverError& e) {
      py::gil_scoped_acquire acquire;
      PyErr_WarnEx(
          PyExc_RuntimeWarning,
          (std::string("no exact reference (") + e.what() + "); sup-norm and equilibrium match left out")
              .c_str(),
          1);
    }
  }
  TrainingRun run(g, config, exact.get());
  while (!run.done()) {
    {
      py::gil_scoped_release release;
      run.advance(1 << 14);
    }
    if (PyErr_CheckSignals() != 0) throw py::error_already_set();  // Ctrl-C
  }
  t->result = run.finish();
  return t;
}

template <class T>
py::array_t<T> column(const std::vector<CheckpointRecord>& cs, T (*get)(const CheckpointRecord&)) {
  std::vector<T> v;
  for (const auto& c : cs) v.push_back(get(c));
  return array(v, {static_cast<py::ssize_t>(v.size())});
}

py::array_t<double> per_player(const std::vector<CheckpointRecord>& cs, int n,
                               const std::vector<double>& (*get)(const CheckpointRecord&)) {
  std::vector<double> v;
  for (const auto& c : cs) {
    const auto& x = get(c);
    if (x.size() == static_cast<std::size_t>(n))
      v.insert(v.end(), x.begin(), x.end());
    else
      v.insert(v.end(), static_cast<std::size_t>(n), NAN);
  }
  return array(v, {static_cast<py::ssize_t>(cs.size()), n});
}

}  // namespace

void bind_train(py::module_& m) {
  m.def("train", &train, py::arg("game"), py::arg("scenario"), py::arg("options"));

  py::class_<Training, std::shared_ptr<Training>>(m, "TrainingResult",
                                                  "One learning run (nashgrid.train makes one).")
      .def_property_readonly("game", [](const Training& t) { return t.game; })
      .def_property_readonly("algorithm", [](const Training& t) { return t.result.algorithm; })
      .def_property_readonly("steps", [](const Training& t) { return t.result.steps; })
      .def_property_readonly("episode_lengths",
                             [](const Training& t) {
                               std::vector<std::int64_t> v;
                               for (const auto& e : t.result.episodes) v.push_back(e.length);
                               return array(v, {static_cast<py::ssize_t>(v.size())});
                             })
      .def_property_readonly("episode_truncated",
                             [](const Training& t) {
                               py::array_t<bool> a(static_cast<py::ssize_t>(t.result.episodes.size()));
                               for (std::size_t e = 0; e < t.result.episodes.size(); ++e)
                                 a.mutable_at(static_cast<py::ssize_t>(e)) = t.result.episodes[e].truncated;
                               return a;
                             })
      .def_property_readonly(
          "returns",
          [](const Training& t) {
            const int n = t.game->num_players();
            return array(t.result.episode_returns, {static_cast<py::ssize_t>(t.result.episodes.size()), n});
          },
          "returns[e, p]: player p's undiscounted return in episode e.")
      .def_property_readonly("discounted_returns",
                             [](const Training& t) {
                               const int n = t.game->num_players();
                               return array(t.result.episode_discounted_returns,
                                            {static_cast<py::ssize_t>(t.result.episodes.size()), n});
                             })
      .def_property_readonly(
          "checkpoints",
          [](const Training& t) {
            const auto& cs = t.result.checkpoints;
            const int n = t.game->num_players();
            py::dict d;
            d["step"] = column<std::int64_t>(cs, [](const CheckpointRecord& c) { return c.step; });
            d["episodes"] = column<std::int64_t>(cs, [](const CheckpointRecord& c) { return c.episodes; });
            d["avg_q_start"] = per_player(
                cs, n, [](const CheckpointRecord& c) -> const std::vector<double>& { return c.avg_q_start; });
            d["avg_q_visited"] = per_player(
                cs, n,
                [](const CheckpointRecord& c) -> const std::vector<double>& { return c.avg_q_visited; });
            d["visited_entries"] =
                column<std::uint64_t>(cs, [](const CheckpointRecord& c) { return c.visited_entries; });
            d["sup_norm"] = column<double>(cs, [](const CheckpointRecord& c) { return c.sup_norm; });
            d["equilibrium_match"] = column<std::int32_t>(
                cs, [](const CheckpointRecord& c) { return std::int32_t{c.equilibrium_match}; });
            d["sup_norm_nearest"] =
                column<double>(cs, [](const CheckpointRecord& c) { return c.sup_norm_nearest; });
            d["equilibrium_match_any"] = column<std::int32_t>(
                cs, [](const CheckpointRecord& c) { return std::int32_t{c.equilibrium_match_any}; });
            return d;
          },
          "The metrics every metrics_every steps, one array per column of checkpoints.csv.")
      .def_property_readonly(
          "start_q",
          [](const Training& t) {
            const int n = t.game->num_players();
            return array(t.result.start_q, {static_cast<py::ssize_t>(t.result.start_q.size()) / n, n});
          },
          "The learned Q at the start state: start_q[joint, p].")
      .def_property_readonly(
          "start_strategies", [](const Training& t) { return t.result.start_strategies; },
          "The learned stage policy at the start state: marginals, player after player.")
      .def_property_readonly("start_joint_policy",
                             [](const Training& t) { return t.result.start_joint_policy; })
      .def_property_readonly("nash_conv",
                             [](const Training& t) -> py::object {
                               if (!t.result.nash_conv) return py::none();
                               const NashConv& nc = *t.result.nash_conv;
                               py::dict d;
                               d["total"] = nc.total;
                               d["gain"] = nc.gain;
                               d["profile_value"] = nc.profile_value;
                               d["best_response_value"] = nc.best_response_value;
                               return d;
                             })
      .def_property_readonly(
          "q",
          [](const Training& t) {
            const int n = t.game->num_players();
            return array(t.result.q, {static_cast<py::ssize_t>(t.result.q.size()) / n, n});
          },
          "Every learned table: q[game.joint_offset(s) + joint, p] (own-action learners: "
          "Q^p(s, a_p) repeated over the others' actions).")
      .def_property_readonly("visits",
                             [](const Training& t) {
                               return array(t.result.visits,
                                            {static_cast<py::ssize_t>(t.result.visits.size())});
                             })
      .def(
          "summary_line", [](const Training& t) { return training_summary_line(*t.game, t.result); },
          "The line `nashgrid train` prints.")
      .def(
          "summary_json", [](const Training& t) { return summary_json(*t.game, t.result, t.scenario); },
          "summary.json as `nashgrid train --out` writes it.")
      .def("episodes_csv", [](const Training& t) { return episodes_csv(t.result); })
      .def("checkpoints_csv",
           [](const Training& t) { return checkpoints_csv(t.result, t.game->num_players()); })
      .def("q_json", [](const Training& t) { return q_json(*t.game, t.result); });
}

}  // namespace nashgrid::python
