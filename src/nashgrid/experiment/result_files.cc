#include "nashgrid/experiment/result_files.h"

#include <fmt/compile.h>
#include <fmt/format.h>

#include <cmath>
#include <cstring>
#include <nlohmann/json.hpp>

#include "nashgrid/core/atomic_file.h"
#include "nashgrid/core/error.h"

namespace nashgrid {

using nlohmann::json;

std::string number_text(double v) {
  if (std::isnan(v)) return "nan";
  return fmt::format("{}", v);
}

namespace {
// A result file never holds an infinity or a NaN (which JSON would print as null, silently):
// such a value means the computation broke, so the run stops with an error naming the field.
void require_finite(const json& j, const std::string& file, const std::string& field) {
  if (j.is_number_float()) {
    const double v = j.get<double>();
    if (!std::isfinite(v))
      throw SolverError(file + ": the value of '" + (field.empty() ? "(top)" : field) + "' is not finite (" +
                        number_text(v) + "); nothing was written");
  } else if (j.is_object()) {
    for (auto it = j.begin(); it != j.end(); ++it)
      require_finite(*it, file, field.empty() ? it.key() : field + "." + it.key());
  } else if (j.is_array()) {
    for (std::size_t k = 0; k < j.size(); ++k)
      require_finite(j[k], file, field + "[" + std::to_string(k) + "]");
  }
}

// JSON has no NaN: a missing number is null.
json jnum(double v) { return std::isnan(v) ? json(nullptr) : json(v); }

std::vector<std::string> legal_names(const StochasticGame& game, StateId s, int p) {
  std::vector<std::string> names;
  for (auto a : game.legal_actions(s, p)) names.push_back(game.action_names()[a]);
  return names;
}

// Nests a flat [joint * n + p] block as q[a_1][a_2]...[a_n][p].
json nest_q(const StochasticGame& game, StateId s, const std::vector<double>& flat, std::size_t base) {
  const int n = game.num_players();
  std::function<json(int, std::size_t)> rec = [&](int p, std::size_t joint) -> json {
    json arr = json::array();
    if (p == n) {
      for (int j = 0; j < n; ++j) arr.push_back(jnum(flat[base + joint * n + j]));
      return arr;
    }
    for (int a = 0; a < game.num_actions(s, p); ++a)
      arr.push_back(rec(p + 1, joint * game.num_actions(s, p) + a));
    return arr;
  };
  return rec(0, 0);
}
}  // namespace

namespace {
// Appends v as fmt's "{}" (the shortest text that reads back to v) would, as number_text does.
// Integral values below 2^53 in magnitude (the undiscounted returns, mostly) are printed as
// the integers they are, which is what "{}" gives for them (fixed notation up to 1e16) but
// without the shortest-digits search; -0 keeps its sign through fmt.
char* put_number(char* p, double v) {
  if (std::isnan(v)) {
    std::memcpy(p, "nan", 3);
    return p + 3;
  }
  if (v == std::trunc(v) && std::abs(v) < 0x1p53 && !(v == 0 && std::signbit(v)))
    return fmt::format_to(p, FMT_COMPILE("{}"), static_cast<std::int64_t>(v));
  return fmt::format_to(p, FMT_COMPILE("{}"), v);
}
}  // namespace

void write_episodes_csv(const TrainingResult& r, const PieceWriter& write) {
  std::string out = "episode,length,truncated";
  const std::size_t n = r.episodes.empty() ? 0 : r.episode_returns.size() / r.episodes.size();
  for (std::size_t p = 1; p <= n; ++p) out += fmt::format(",return_{}", p);
  for (std::size_t p = 1; p <= n; ++p) out += fmt::format(",discounted_return_{}", p);
  out += '\n';
  // Millions of rows: each formatted in place with compiled formats into a buffer of about
  // 1 MiB, which is handed on when full (building the text with a temporary string per field
  // took longer than the training itself; holding it whole cost a page fault per 4 KiB).
  const std::size_t line_max = 64 + 2 * n * 32;  // an int64 is <= 20 characters, a double <= 24
  const std::size_t chunk = std::max<std::size_t>(std::size_t{1} << 20, 4 * line_max);
  std::vector<char> buf(chunk + line_max);
  std::memcpy(buf.data(), out.data(), std::min(out.size(), buf.size()));
  char* p = buf.data();
  if (out.size() > buf.size()) {  // only with thousands of players
    write(out);
  } else {
    p += out.size();
  }
  for (std::size_t i = 0; i < r.episodes.size(); ++i) {
    const auto& e = r.episodes[i];
    p = fmt::format_to(p, FMT_COMPILE("{},{},{}"), e.episode, e.length, e.truncated ? 1 : 0);
    for (double v : r.returns(i, n)) *p++ = ',', p = put_number(p, v);
    for (double v : r.discounted_returns(i, n)) *p++ = ',', p = put_number(p, v);
    *p++ = '\n';
    if (static_cast<std::size_t>(p - buf.data()) >= chunk) {
      write({buf.data(), static_cast<std::size_t>(p - buf.data())});
      p = buf.data();
    }
  }
  if (p != buf.data()) write({buf.data(), static_cast<std::size_t>(p - buf.data())});
}

std::string episodes_csv(const TrainingResult& r) {
  std::string out;
  write_episodes_csv(r, [&out](std::string_view piece) { out += piece; });
  return out;
}

std::string checkpoints_csv(const TrainingResult& r, int n) {
  std::string out = "step,episodes";
  for (int p = 1; p <= n; ++p) out += fmt::format(",avg_q_start_{}", p);
  for (int p = 1; p <= n; ++p) out += fmt::format(",avg_q_visited_{}", p);
  out += ",visited_entries,sup_norm,equilibrium_match,sup_norm_nearest,equilibrium_match_any\n";
  for (const auto& c : r.checkpoints) {
    out += fmt::format("{},{}", c.step, c.episodes);
    for (double v : c.avg_q_start) out += "," + number_text(v);
    for (double v : c.avg_q_visited) out += "," + number_text(v);
    out += fmt::format(",{},{},{},{},{}\n", c.visited_entries, number_text(c.sup_norm), c.equilibrium_match,
                       number_text(c.sup_norm_nearest), c.equilibrium_match_any);
  }
  return out;
}

std::string summary_json(const StochasticGame& game, const TrainingResult& r, const std::string& scenario) {
  const StateId s0 = game.start_state();
  const int n = game.num_players();
  json j;
  j["scenario"] = scenario;
  j["algorithm"] = r.algorithm;
  j["seed"] = r.config.seed;
  j["exploit_prob"] = r.config.exploit_prob;
  j["steps"] = r.steps;
  j["episodes"] = r.episodes.size();
  j["start_state"] = game.state_label(s0);
  json actions = json::array();
  for (int p = 0; p < n; ++p) actions.push_back(legal_names(game, s0, p));
  j["actions"] = actions;
  j["row_actions"] = actions[0];
  if (n > 1) j["col_actions"] = actions[1];
  j["q"] = nest_q(game, s0, r.start_q, 0);
  json greedy = json::array();
  std::size_t first = 0;
  for (int p = 0; p < n; ++p) {
    json strat = json::array();
    for (int a = 0; a < game.num_actions(s0, p); ++a) strat.push_back(r.start_strategies[first + a]);
    first += game.num_actions(s0, p);
    greedy.push_back(strat);
  }
  j["greedy"] = greedy;
  json joint = json::array();
  for (double v : r.start_joint_policy) joint.push_back(v);
  j["greedy_joint"] = joint;
  if (r.nash_conv) {
    j["nash_conv"] = {{"total", r.nash_conv->total},
                      {"gain", r.nash_conv->gain},
                      {"profile_value", r.nash_conv->profile_value},
                      {"best_response_value", r.nash_conv->best_response_value}};
  } else {
    j["nash_conv"] = nullptr;
  }
  j["sup_norm_to_nash_q"] = jnum(r.final_metrics.sup_norm);
  j["equilibrium_match"] =
      r.final_metrics.equilibrium_match < 0 ? json(nullptr) : json(r.final_metrics.equilibrium_match == 1);
  j["sup_norm_to_nearest_nash_q"] = jnum(r.final_metrics.sup_norm_nearest);
  j["equilibrium_match_any"] = r.final_metrics.equilibrium_match_any < 0
                                   ? json(nullptr)
                                   : json(r.final_metrics.equilibrium_match_any == 1);
  j["avg_q_start"] = r.final_metrics.avg_q_start;
  j["avg_q_visited"] = r.final_metrics.avg_q_visited;
  const auto completed = completed_episodes(r);
  j["mean_path_length"] = completed.count ? json(completed.mean_length) : json(nullptr);
  j["truncated_episodes"] = static_cast<std::int64_t>(r.episodes.size()) - completed.count;
  j["config"] = r.config.describe(/*bit_exact=*/false);
  require_finite(j, "summary.json", "");
  return j.dump(2) + "\n";
}

std::string q_json(const StochasticGame& game, const TrainingResult& r) {
  const int n = game.num_players();
  json j;
  j["algorithm"] = r.algorithm;
  j["layout"] = "q[a_1][a_2]...[player] over the state's legal actions";
  json states = json::array();
  for (StateId s = 0; s < game.num_states(); ++s) {
    if (game.is_terminal(s)) continue;
    json st;
    st["state"] = game.state_label(s);
    json actions = json::array();
    for (int p = 0; p < n; ++p) actions.push_back(legal_names(game, s, p));
    st["actions"] = actions;
    if (!r.q.empty()) {
      st["q"] = nest_q(game, s, r.q, game.joint_offset(s) * n);
      json visits = json::array();
      for (int a = 0; a < game.num_joint_actions(s); ++a)
        visits.push_back(r.visits[game.joint_offset(s) + a]);
      st["visits"] = visits;
    }
    states.push_back(st);
  }
  j["states"] = states;
  require_finite(j, "q.json", "");
  return j.dump(1) + "\n";
}

void write_training_outputs(const std::filesystem::path& dir, const StochasticGame& game,
                            const TrainingResult& r, const std::string& scenario) {
  write_file_atomically_in_pieces(dir / "episodes.csv",
                                  [&r](const PieceWriter& write) { write_episodes_csv(r, write); });
  write_file_atomically(dir / "checkpoints.csv", checkpoints_csv(r, game.num_players()));
  write_file_atomically(dir / "summary.json", summary_json(game, r, scenario));
  write_file_atomically(dir / "q.json", q_json(game, r));
}

std::string training_summary_line(const StochasticGame& game, const TrainingResult& r) {
  std::string line = fmt::format("{}: {} steps, {} episodes", r.algorithm, r.steps, r.episodes.size());
  line += ", avg Q(start) =";
  for (double v : r.final_metrics.avg_q_start) line += " " + fmt::format("{:.4f}", v);
  if (!std::isnan(r.final_metrics.sup_norm))
    line += fmt::format(", |Q - Q*|_inf at {} = {:.4g}, equilibrium {}", game.state_label(game.start_state()),
                        r.final_metrics.sup_norm,
                        r.final_metrics.equilibrium_match == 1 ? "matches" : "does not match");
  if (r.nash_conv) line += fmt::format(", NashConv = {:.4g}", r.nash_conv->total);
  return line + "\n";
}

}  // namespace nashgrid
