#include "nashgrid/experiment/episode_log.h"

#include <algorithm>
#include <nlohmann/json.hpp>
#include <sstream>

#include "nashgrid/core/atomic_file.h"
#include "nashgrid/core/error.h"

namespace nashgrid {
namespace {

using json = nlohmann::ordered_json;

json cells_of(const StochasticGame& game, StateId s) {
  json a = json::array();
  for (int c : game.positions(s)) a.push_back(game.cell_labels()[c]);
  return a;
}

}  // namespace

StateId RecordedEpisode::final_state(const StochasticGame& game) const {
  if (steps.empty()) return start;
  const EpisodeStep& last = steps.back();
  return game.transitions(last.state, last.joint)[last.outcome].next;
}

EpisodeLog::EpisodeLog(const StochasticGame& game, std::int64_t max_episodes, Keep keep, std::string source)
    : game_(&game), max_(max_episodes), keep_(keep), source_(std::move(source)) {}

void EpisodeLog::step(StateId s, int joint, int outcome) {
  if (current_.steps.empty()) {
    current_.start = s;
    current_.returns.assign(game_->num_players(), 0.0);
  }
  current_.steps.push_back({s, joint, outcome});
  const Transition& t = game_->transitions(s, joint)[outcome];
  const auto& r = game_->outcome_kind(t.kind).reward;
  for (std::size_t p = 0; p < r.size(); ++p) current_.returns[p] += r[p];
}

void EpisodeLog::end_episode(bool truncated) {
  const std::int64_t number = episode_++;
  const bool wanted = keep_ == Keep::kLast || static_cast<std::int64_t>(kept_.size()) < max_;
  if (wanted && max_ > 0 && !current_.steps.empty()) {
    current_.source = source_;
    current_.episode = number;
    current_.truncated = truncated;
    kept_.push_back(std::move(current_));
    if (static_cast<std::int64_t>(kept_.size()) > max_) kept_.pop_front();
  }
  current_ = RecordedEpisode{};
}

std::string EpisodeLog::jsonl(const std::string& scenario) const {
  std::string out;
  for (const auto& e : kept_) {
    json line;
    line["format"] = "nashgrid-episode/1";
    line["scenario"] = scenario;
    line["source"] = e.source;
    line["episode"] = e.episode;
    line["truncated"] = e.truncated;
    line["start"] = cells_of(*game_, e.start);
    json steps = json::array();
    for (const auto& st : e.steps) {
      const Transition& t = game_->transitions(st.state, st.joint)[st.outcome];
      json names = json::array();
      auto local = game_->local_actions(st.state, st.joint);
      for (int p = 0; p < game_->num_players(); ++p)
        names.push_back(game_->action_names()[game_->legal_actions(st.state, p)[local[p]]]);
      steps.push_back({{"actions", names},
                       {"outcome", st.outcome},
                       {"next", cells_of(*game_, t.next)},
                       {"rewards", game_->outcome_kind(t.kind).reward}});
    }
    line["steps"] = steps;
    line["returns"] = e.returns;
    out += line.dump() + "\n";
  }
  return out;
}

std::vector<RecordedEpisode> read_episodes(const StochasticGame& game, const std::filesystem::path& file) {
  const std::string text = read_file(file);
  std::istringstream in(text);
  std::string line;
  std::vector<RecordedEpisode> out;
  const int n = game.num_players();
  int number = 0;
  auto fail = [&](const std::string& field, const std::string& what) {
    throw InputError({file.string(), number, 0, field}, what);
  };
  auto state_of = [&](const json& cells, const std::string& field) {
    if (!cells.is_array() || static_cast<int>(cells.size()) != n)
      fail(field, "expected " + std::to_string(n) + " cell labels, one per robot");
    std::vector<int> pos;
    for (const auto& c : cells) {
      if (!c.is_string()) fail(field, "cell labels are strings");
      const auto& labels = game.cell_labels();
      auto it = std::find(labels.begin(), labels.end(), c.get<std::string>());
      if (it == labels.end()) fail(field, "no cell '" + c.get<std::string>() + "' on this map");
      pos.push_back(static_cast<int>(it - labels.begin()));
    }
    auto s = game.find_state(pos);
    if (!s) fail(field, "no such state in this scenario");
    return *s;
  };
  while (std::getline(in, line)) {
    ++number;
    if (line.find_first_not_of(" \t\r") == std::string::npos) continue;
    json j;
    try {
      j = json::parse(line);
    } catch (const json::parse_error& e) {
      throw InputError({file.string(), number, static_cast<int>(e.byte), ""},
                       "not JSON: " + std::string(e.what()));
    }
    try {
      RecordedEpisode e;
      e.source = j.value("source", "");
      e.episode = j.value("episode", static_cast<std::int64_t>(out.size()));
      e.truncated = j.value("truncated", false);
      e.start = state_of(j.at("start"), "start");
      StateId s = e.start;
      const json& steps = j.at("steps");
      if (!steps.is_array()) fail("steps", "expected an array");
      for (std::size_t k = 0; k < steps.size(); ++k) {
        const std::string field = "steps[" + std::to_string(k) + "]";
        const json& st = steps[k];
        if (game.is_terminal(s)) fail(field, "the game is already over in state " + game.state_label(s));
        const json& names = st.at("actions");
        if (!names.is_array() || static_cast<int>(names.size()) != n)
          fail(field + ".actions", "expected " + std::to_string(n) + " action names");
        std::vector<int> local(n);
        for (int p = 0; p < n; ++p) {
          local[p] = -1;
          auto legal = game.legal_actions(s, p);
          for (std::size_t i = 0; i < legal.size(); ++i)
            if (names[p].is_string() && game.action_names()[legal[i]] == names[p].get<std::string>())
              local[p] = static_cast<int>(i);
          if (local[p] < 0)
            fail(field + ".actions", names[p].dump() + " is not legal for robot " + std::to_string(p + 1) +
                                         " in state " + game.state_label(s));
        }
        const int joint = game.joint_index(s, local);
        const int outcome = st.value("outcome", 0);
        auto ts = game.transitions(s, joint);
        if (outcome < 0 || outcome >= static_cast<int>(ts.size()))
          fail(field + ".outcome", "this joint action has " + std::to_string(ts.size()) + " outcomes");
        if (st.contains("next") && state_of(st["next"], field + ".next") != ts[outcome].next)
          fail(field + ".next", "outcome " + std::to_string(outcome) + " leads to " +
                                    game.state_label(ts[outcome].next) + ", not there");
        e.steps.push_back({s, joint, outcome});
        s = ts[outcome].next;
      }
      e.returns.assign(n, 0.0);
      for (const auto& st : e.steps) {
        const auto& r = game.outcome_kind(game.transitions(st.state, st.joint)[st.outcome].kind).reward;
        for (int p = 0; p < n; ++p) e.returns[p] += r[p];
      }
      out.push_back(std::move(e));
    } catch (const json::exception& e) {
      throw InputError({file.string(), number, 0, ""}, std::string("malformed episode: ") + e.what());
    }
  }
  return out;
}

}  // namespace nashgrid
