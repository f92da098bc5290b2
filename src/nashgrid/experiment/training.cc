#include "nashgrid/experiment/training.h"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <optional>
#include <string_view>

#include "nashgrid/analysis/equilibrium_search.h"
#include "nashgrid/analysis/nash_value_iteration.h"
#include "nashgrid/core/error.h"
#include "nashgrid/equilibrium/verify.h"
#include "nashgrid/game/environment.h"

namespace nashgrid {

namespace {
std::string hex(double v) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%a", v);
  return buf;
}
// The first tag of a run's state (the format's version is in each block's header).
constexpr const char* kMagic = "nashgrid-training-state";

// FNV-1a, 64 bits: enough to tell two games apart (not a defence against forgery).
struct Fnv {
  std::uint64_t h = 1469598103934665603ULL;
  void bytes(const void* p, std::size_t n) {
    for (const auto* c = static_cast<const unsigned char*>(p); n-- > 0; ++c) {
      h ^= *c;
      h *= 1099511628211ULL;
    }
  }
  template <class T>
  void add(const T& v) {
    bytes(&v, sizeof v);
  }
  void text(const std::string& t) {
    add(t.size());
    bytes(t.data(), t.size());
  }
};
}  // namespace

double ExactReference::tolerance() const {
  if (start_q.empty()) return 0;
  auto [lo, hi] = std::minmax_element(start_q.begin(), start_q.end());
  return relative_tolerance * std::max(*hi - *lo, 1e-9);
}

namespace {
// The start-state Q of Nash value iteration under `rule`; empty if it does not converge.
std::vector<double> start_q_under(const StochasticGame& game, const SelectionRule& rule) {
  NashValueIterationOptions o;
  o.selection = rule;
  auto vi = nash_value_iteration(game, o);
  if (!vi.converged) return {};
  const StateId s0 = game.start_state();
  const std::size_t n = static_cast<std::size_t>(game.num_players());
  return {vi.q.begin() + static_cast<long>(game.joint_offset(s0) * n),
          vi.q.begin() + static_cast<long>((game.joint_offset(s0) + game.num_joint_actions(s0)) * n)};
}
}  // namespace

ExactReference exact_reference(const StochasticGame& game, const SelectionRule& selection,
                               double relative_tolerance, bool other_rules) {
  ExactReference ref;
  ref.rule = selection.name();
  ref.start_q = start_q_under(game, selection);
  if (ref.start_q.empty()) {
    const std::size_t limit = game.num_states() > kDefaultSearchStates ? kBigGameFallbackRules : 0;
    std::string tried;
    for (const auto& rule : fallback_selection_rules(game, selection, limit)) {
      tried += (tried.empty() ? "" : ", ") + rule.name();
      ref.start_q = start_q_under(game, rule);
      if (ref.start_q.empty()) continue;
      ref.rule = rule.name();
      ref.note = "Nash value iteration reaches no fixed point under " + selection.name() +
                 "; the exact reference is the fixed point under " + rule.name();
      break;
    }
    if (ref.start_q.empty())
      throw SolverError("Nash value iteration did not converge under " + selection.name() +
                        (tried.empty() ? "" : " nor under " + tried) +
                        ": no exact reference for the learning metrics");
  }
  ref.relative_tolerance = relative_tolerance;
  // Every other rule is a run of value iteration as long as the first: on big games (room-4:
  // 28,016 states, 2.56 M joint actions, ~20 s per rule) only the reference's rule is run.
  if (!other_rules || game.num_states() > 200000 || game.total_joint_actions() > 2000000) return ref;
  std::vector<SelectionRule> rules;
  const StateId s0 = game.start_state();
  int labels = 0;
  for (int p = 0; p < game.num_players(); ++p) labels += game.num_actions(s0, p);
  for (int k = 0; k < labels; ++k) rules.push_back(SelectionRule::parse("first:" + std::to_string(k)));
  rules.push_back(SelectionRule::parse("welfare"));
  rules.push_back(SelectionRule::parse("maxmin"));
  for (int p = 0; p < game.num_players(); ++p)
    rules.push_back(SelectionRule::parse("own:" + std::to_string(p)));
  auto same = [](const std::vector<double>& x, const std::vector<double>& y) {
    for (std::size_t i = 0; i < x.size(); ++i)
      if (std::abs(x[i] - y[i]) > 1e-9 * std::max(1.0, std::abs(x[i]))) return false;
    return true;
  };
  for (const auto& rule : rules) {
    std::vector<double> q;
    try {
      q = start_q_under(game, rule);
    } catch (const Error&) {
      continue;  // a rule that does not apply to some state (e.g. a label beyond its count)
    }
    if (q.empty() || same(q, ref.start_q)) continue;
    bool seen = false;
    for (const auto& o : ref.other_start_q) seen = seen || same(q, o);
    if (!seen) ref.other_start_q.push_back(std::move(q));
  }
  return ref;
}

std::string TrainingConfig::describe(bool bit_exact) const {
  // Hex floats for the checkpoint's fingerprint (bit-exact, never re-rounded); the shortest
  // decimal that reads back to the same double for people (summary.json).
  auto num = [bit_exact](double v) { return bit_exact ? hex(v) : fmt::format("{}", v); };
  std::string d = "algo=" + algorithm_name(learner.algorithm) + " alpha=" + learner.alpha.name() +
                  " q_init=" + num(learner.q_init) + " selection=" + learner.selection.name() +
                  " wolf=" + num(learner.wolf_delta_win) + "," + num(learner.wolf_delta_lose) +
                  " steps=" + std::to_string(steps) + " episodes=" + std::to_string(episodes) +
                  " exploit_prob=" + num(exploit_prob) + " seed=" + std::to_string(seed) +
                  " max_episode_steps=" + std::to_string(max_episode_steps) +
                  " metrics_every=" + std::to_string(metrics_every);
  return d;
}

TrainingRun::TrainingRun(const StochasticGame& game, TrainingConfig config, const ExactReference* exact)
    : game_(&game),
      config_(std::move(config)),
      exact_(exact),
      rng_(config_.seed),
      state_(game.start_state()) {
  if (config_.steps <= 0 && config_.episodes <= 0)
    throw InputError({"", 0, 0, "--steps"}, "give a positive number of steps or episodes");
  if (!(config_.exploit_prob >= 0 && config_.exploit_prob <= 1))
    throw InputError({"", 0, 0, "--exploit-prob"}, "the probability of exploiting must lie in [0, 1]");
  if (config_.metrics_every <= 0) throw InputError({"", 0, 0, "--metrics-every"}, "must be positive");
  if (config_.max_episode_steps < 0) throw InputError({"", 0, 0, "--max-episode-steps"}, "must be >= 0");
  if (game.is_terminal(game.start_state())) throw ModelError("the start state is terminal: nothing to learn");
  if (exact_ && exact_->start_q.size() !=
                    static_cast<std::size_t>(game.num_joint_actions(game.start_state()) * game.num_players()))
    throw ModelError("exact reference does not match the game's start state");
  learner_ = make_learner(game, config_.learner);
  returns_.assign(game.num_players(), 0.0);
  discounted_.assign(game.num_players(), 0.0);
}

TrainingRun::~TrainingRun() = default;
TrainingRun::TrainingRun(TrainingRun&&) noexcept = default;

bool TrainingRun::done() const {
  return config_.steps > 0 ? total_steps_ >= config_.steps : episodes_done_ >= config_.episodes;
}

void TrainingRun::play_step() {
  const StateId s = state_;
  // Exploit with probability exploit_prob; the draw is skipped at 0 and 1, where it
  // could not change anything.
  bool exploit =
      config_.exploit_prob >= 1 || (config_.exploit_prob > 0 && rng_.uniform01() < config_.exploit_prob);
  int joint =
      exploit ? learner_->exploit(s, rng_)
              : static_cast<int>(rng_.uniform_int(static_cast<std::uint64_t>(game_->num_joint_actions(s))));
  const Transition& t = sample_transition(*game_, s, joint, rng_);
  const auto& reward = game_->outcome_kind(t.kind).reward;
  learner_->update(s, joint, reward, t.next);
  for (std::size_t p = 0; p < returns_.size(); ++p) {
    returns_[p] += reward[p];
    discounted_[p] += discount_power_ * reward[p];
  }
  discount_power_ *= game_->discount();
  ++total_steps_;
  ++episode_steps_;
  state_ = t.next;
  const bool ended = game_->is_terminal(state_);
  const bool over = ended || (config_.max_episode_steps > 0 && episode_steps_ >= config_.max_episode_steps);
  if (observer_)
    observer_(s, joint, static_cast<int>(&t - game_->transitions(s, joint).data()), over, !ended);
  if (over) {
    episodes_.push_back({episodes_done_, episode_steps_, !ended});
    episode_returns_.insert(episode_returns_.end(), returns_.begin(), returns_.end());
    episode_discounted_.insert(episode_discounted_.end(), discounted_.begin(), discounted_.end());
    ++episodes_done_;
    episode_steps_ = 0;
    discount_power_ = 1;
    std::fill(returns_.begin(), returns_.end(), 0.0);
    std::fill(discounted_.begin(), discounted_.end(), 0.0);
    state_ = game_->start_state();
  }
  if (total_steps_ % config_.metrics_every == 0) checkpoints_.push_back(measure());
}

std::int64_t TrainingRun::advance(std::int64_t max_steps) {
  std::int64_t n = 0;
  while (n < max_steps && !done()) {
    play_step();
    ++n;
  }
  return n;
}

CheckpointRecord TrainingRun::measure() {
  const int n = game_->num_players();
  const StateId s0 = game_->start_state();
  const int joints0 = game_->num_joint_actions(s0);
  CheckpointRecord c;
  c.step = total_steps_;
  c.episodes = episodes_done_;
  c.avg_q_start.assign(n, 0.0);
  c.avg_q_visited.assign(n, 0.0);
  for (int a = 0; a < joints0; ++a)
    for (int p = 0; p < n; ++p) c.avg_q_start[p] += learner_->q(s0, a, p);
  for (int p = 0; p < n; ++p) c.avg_q_start[p] /= joints0;
  for (StateId s = 0; s < game_->num_states(); ++s) {
    if (game_->is_terminal(s)) continue;
    for (int a = 0, m = game_->num_joint_actions(s); a < m; ++a) {
      if (learner_->visits(s, a) == 0) continue;
      ++c.visited_entries;
      for (int p = 0; p < n; ++p) c.avg_q_visited[p] += learner_->q(s, a, p);
    }
  }
  if (c.visited_entries > 0)
    for (int p = 0; p < n; ++p) c.avg_q_visited[p] /= static_cast<double>(c.visited_entries);
  if (exact_) {
    c.sup_norm = 0;
    NormalFormGame<double> stage;
    {
      std::vector<int> na(n);
      for (int p = 0; p < n; ++p) na[p] = game_->num_actions(s0, p);
      stage = NormalFormGame<double>(na);
    }
    for (int a = 0; a < joints0; ++a)
      for (int p = 0; p < n; ++p) {
        double exact = exact_->start_q[static_cast<std::size_t>(a) * n + p];
        stage.payoff(a, p) = exact;
        c.sup_norm = std::max(c.sup_norm, std::abs(learner_->q(s0, a, p) - exact));
      }
    std::size_t total = 0;
    for (int p = 0; p < n; ++p) total += stage.num_actions(p);
    std::vector<double> flat(total);
    learner_->stage_strategies(s0, flat);
    StrategyProfile<double> sigma(n);
    std::size_t first = 0;
    for (int p = 0; p < n; ++p) {
      sigma[p].assign(flat.begin() + static_cast<long>(first),
                      flat.begin() + static_cast<long>(first) + stage.num_actions(p));
      first += stage.num_actions(p);
    }
    c.equilibrium_match = max_regret(stage, sigma) <= exact_->tolerance() ? 1 : 0;
    c.sup_norm_nearest = c.sup_norm;
    c.equilibrium_match_any = c.equilibrium_match;
    for (const auto& other : exact_->other_start_q) {
      double d = 0;
      for (int a = 0; a < joints0; ++a)
        for (int p = 0; p < n; ++p) {
          const double x = other[static_cast<std::size_t>(a) * n + p];
          stage.payoff(a, p) = x;
          d = std::max(d, std::abs(learner_->q(s0, a, p) - x));
        }
      c.sup_norm_nearest = std::min(c.sup_norm_nearest, d);
      auto [lo, hi] = std::minmax_element(other.begin(), other.end());
      if (max_regret(stage, sigma) <= exact_->relative_tolerance * std::max(*hi - *lo, 1e-9))
        c.equilibrium_match_any = 1;
    }
  } else {
    c.sup_norm = c.sup_norm_nearest = std::numeric_limits<double>::quiet_NaN();
  }
  return c;
}

TrainingResult TrainingRun::finish() {
  TrainingResult r;
  r.config = config_;
  r.algorithm = algorithm_name(config_.learner.algorithm);
  r.steps = total_steps_;
  r.final_metrics = measure();
  // The records move into the result (millions of episodes: a copy would double the run's
  // memory at the end); the run is over after finish().
  r.episodes = std::move(episodes_);
  r.episode_returns = std::move(episode_returns_);
  r.episode_discounted_returns = std::move(episode_discounted_);
  r.checkpoints = std::move(checkpoints_);
  if (r.checkpoints.empty() || r.checkpoints.back().step != total_steps_)
    r.checkpoints.push_back(r.final_metrics);
  const int n = game_->num_players();
  const StateId s0 = game_->start_state();
  const int joints0 = game_->num_joint_actions(s0);
  for (int a = 0; a < joints0; ++a)
    for (int p = 0; p < n; ++p) r.start_q.push_back(learner_->q(s0, a, p));
  StationaryPolicy policy(*game_);
  for (StateId s = 0; s < game_->num_states(); ++s)
    if (!game_->is_terminal(s)) learner_->stage_strategies(s, policy.state_strategies(s));
  auto ss = policy.state_strategies(s0);
  r.start_strategies.assign(ss.begin(), ss.end());
  r.start_joint_policy.assign(joints0, 0.0);
  learner_->stage_joint_policy(s0, r.start_joint_policy);
  r.nash_conv = nash_conv(*game_, policy);
  if (config_.keep_tables) {
    r.q.resize(game_->total_joint_actions() * n);
    r.visits.resize(game_->total_joint_actions());
    for (StateId s = 0; s < game_->num_states(); ++s)
      for (int a = 0, m = game_->num_joint_actions(s); a < m; ++a) {
        std::size_t g = game_->joint_offset(s) + a;
        r.visits[g] = learner_->visits(s, a);
        for (int p = 0; p < n; ++p) r.q[g * n + p] = learner_->q(s, a, p);
      }
  }
  return r;
}

std::vector<std::string> TrainingRun::identity() const {
  const StochasticGame& g = *game_;
  // Each outcome kind's probability and rewards, exact and double, digested once.
  std::vector<std::uint64_t> kind_law(g.num_outcome_kinds()), kind_reward(g.num_outcome_kinds());
  for (std::size_t k = 0; k < g.num_outcome_kinds(); ++k) {
    const OutcomeKind& o = g.outcome_kind(static_cast<std::uint32_t>(k));
    Fnv law, reward;
    law.text(to_string(o.prob_exact));
    law.add(o.prob);
    for (std::size_t p = 0; p < o.reward.size(); ++p) {
      reward.text(to_string(o.reward_exact[p]));
      reward.add(o.reward[p]);
    }
    kind_law[k] = law.h;
    kind_reward[k] = reward.h;
  }
  Fnv law, reward;
  for (StateId s = 0; s < g.num_states(); ++s) {
    law.add(g.is_terminal(s));
    for (int c : g.positions(s)) law.add(c);
    for (int p = 0; p < g.num_players(); ++p) {
      auto legal = g.legal_actions(s, p);
      law.add(legal.size());
      law.bytes(legal.data(), legal.size());
    }
    for (int a = 0, m = g.num_joint_actions(s); a < m; ++a) {
      auto ts = g.transitions(s, a);
      law.add(ts.size());
      reward.add(ts.size());
      for (const Transition& t : ts) {
        law.add(t.next);
        law.add(kind_law[t.kind]);
        reward.add(kind_reward[t.kind]);
      }
    }
  }
  std::vector<std::string> words;
  const std::string options = config_.describe();  // one line of words
  for (std::size_t i = 0; i < options.size();) {
    std::size_t j = options.find(' ', i);
    if (j == std::string::npos) j = options.size();
    if (j > i) words.push_back(options.substr(i, j - i));
    i = j + 1;
  }
  words.push_back("players=" + std::to_string(g.num_players()));
  words.push_back("states=" + std::to_string(g.num_states()));
  words.push_back("joint_actions=" + std::to_string(g.total_joint_actions()));
  words.push_back("transitions=" + std::to_string(g.num_transitions()));
  std::string start = g.state_label(g.start_state());
  std::replace(start.begin(), start.end(), ' ', '_');
  std::replace(start.begin(), start.end(), '\n', '_');
  words.push_back("start=" + start);
  words.push_back("discount=" + to_string(g.discount_exact()));
  words.push_back(fmt::format("transition_law={:016x}", law.h));
  words.push_back(fmt::format("rewards={:016x}", reward.h));
  return words;
}

namespace {
// "steps was 100000, is 200000; the rewards differ" for the words of two identities.
std::string identity_difference(const std::vector<std::string>& was, const std::vector<std::string>& is) {
  auto split = [](const std::string& w) {
    auto eq = w.find('=');
    return std::pair{w.substr(0, eq), eq == std::string::npos ? std::string() : w.substr(eq + 1)};
  };
  // The options' hex floats (bit-exact) as the shortest decimals that read back to them.
  auto readable = [](const std::string& v) {
    if (v.find("0x") == std::string::npos) return v;
    std::string out;
    for (std::size_t i = 0; i < v.size();) {
      std::size_t j = std::min(v.find(',', i), v.size());
      out += (out.empty() ? "" : ",") + fmt::format("{}", std::strtod(v.substr(i, j - i).c_str(), nullptr));
      i = j + 1;
    }
    return out;
  };
  std::vector<std::string> parts;
  for (const auto& w : is) {
    auto [key, now] = split(w);
    std::optional<std::string> then;
    for (const auto& o : was)
      if (split(o).first == key) then = split(o).second;
    if (then == now) continue;
    if (!then)
      parts.push_back(key + " is new");
    else if (key == "transition_law")
      parts.push_back("the scenario's transition law differs (map, moves, probabilities, goals or start)");
    else if (key == "seed")  // the run's seed, derived from --seed: its number says nothing to people
      parts.push_back("the seed differs (--seed)");
    else if (key == "rewards")
      parts.push_back("the scenario's rewards differ (goal, collision, step or other rewards)");
    else
      parts.push_back(key + " was " + readable(*then) + ", is " + readable(now));
  }
  return parts.empty() ? "the run's identity differs" : fmt::format("{}", fmt::join(parts, "; "));
}
}  // namespace

std::string TrainingRun::checkpoint_state() const {
  StateWriter w;
  w.tag(kMagic);
  w.tag("identity");
  const auto words = identity();
  w.u64(words.size());
  for (const auto& word : words) w.str(word);
  w.tag("counters");
  w.i64(total_steps_);
  w.i64(episode_steps_);
  w.i64(episodes_done_);
  w.i64(state_);
  w.f64(discount_power_);
  w.f64s(returns_);
  w.f64s(discounted_);
  w.tag("rng");
  for (auto x : rng_.state()) w.u64(x);
  w.tag("records");  // how many records of the history belong to this state
  w.u64(episodes_.size());
  w.u64(checkpoints_.size());
  w.tag("learner");
  learner_->save(w);
  w.tag("end");
  return w.bytes();
}

std::string TrainingRun::history_since(std::size_t episodes_from, std::size_t records_from) const {
  StateWriter w;
  const std::size_t n = returns_.size();
  episodes_from = std::min(episodes_from, episodes_.size());
  records_from = std::min(records_from, checkpoints_.size());
  w.tag("chunk");
  w.u64(episodes_from);
  w.u64(episodes_.size() - episodes_from);
  w.u64(records_from);
  w.u64(checkpoints_.size() - records_from);
  for (std::size_t i = episodes_from; i < episodes_.size(); ++i) {
    const auto& e = episodes_[i];
    w.i64(e.episode);
    w.i64(e.length);
    w.u64(e.truncated ? 1 : 0);
    for (std::size_t p = 0; p < n; ++p) w.f64(episode_returns_[i * n + p]);
    for (std::size_t p = 0; p < n; ++p) w.f64(episode_discounted_[i * n + p]);
  }
  for (std::size_t i = records_from; i < checkpoints_.size(); ++i) {
    const auto& c = checkpoints_[i];
    w.i64(c.step);
    w.i64(c.episodes);
    w.f64s(c.avg_q_start);
    w.f64s(c.avg_q_visited);
    w.u64(c.visited_entries);
    w.f64(c.sup_norm);
    w.i64(c.equilibrium_match);
    w.f64(c.sup_norm_nearest);
    w.i64(c.equilibrium_match_any);
  }
  return w.bytes();
}

std::string TrainingRun::checkpoint() const { return checkpoint_state() + history_since(0, 0); }

void TrainingRun::restore(const std::string& text, const std::string& source, std::size_t history_at,
                          const std::string& history_source) {
  // Another format (the text of formats 1 to 5 included) is named as such by the reader.
  StateReader r(text, source, history_at, history_source);
  r.tag(kMagic);
  r.tag("identity");
  const std::uint64_t n_words = r.u64();
  if (n_words > 1000) r.error("identity", "bad checkpoint: too many identity words");
  std::vector<std::string> was;
  for (std::uint64_t i = 0; i < n_words; ++i) was.push_back(r.str());
  if (const auto now = identity(); was != now)
    throw InputError({source, 0, 0, ""},
                     "this checkpoint belongs to another run: " + identity_difference(was, now) +
                         "; resume with exactly the scenario and options of the "
                         "interrupted run");
  r.tag("counters");
  total_steps_ = r.i64();
  episode_steps_ = r.i64();
  episodes_done_ = r.i64();
  auto s = r.i64();
  if (s < 0 || s >= game_->num_states() || game_->is_terminal(static_cast<StateId>(s)))
    r.error("counters", "bad state in checkpoint");
  state_ = static_cast<StateId>(s);
  discount_power_ = r.f64();
  if (!(discount_power_ >= 0 && discount_power_ <= 1))
    r.error("counters", "bad discount power in checkpoint");
  r.finite_f64s(returns_, "returns");
  r.finite_f64s(discounted_, "discounted_returns");
  r.tag("rng");
  std::array<std::uint64_t, 4> st;
  for (auto& x : st) x = r.u64();
  rng_.set_state(st);
  r.tag("records");
  const std::uint64_t want_episodes = r.u64(), want_records = r.u64();
  if (want_episodes > text.size() || want_records > text.size())
    r.error("records", "checkpoint is damaged: impossible record count");
  r.tag("learner");
  learner_->load(r);
  r.tag("end");
  // The history: chunks appended one after the other; records past the state's counts (a
  // chunk appended by a save that was killed before the state was replaced) are dropped.
  const std::size_t n = returns_.size();
  episodes_.clear();
  episode_returns_.clear();
  episode_discounted_.clear();
  checkpoints_.clear();
  while (!r.at_end() && (episodes_.size() < want_episodes || checkpoints_.size() < want_records)) {
    r.tag("chunk");
    const std::uint64_t e0 = r.u64(), ne = r.u64(), c0 = r.u64(), nc = r.u64();
    if (e0 != episodes_.size() || c0 != checkpoints_.size() || ne > text.size() || nc > text.size())
      r.error("chunk", "checkpoint history is damaged: records out of order");
    for (std::uint64_t i = 0; i < ne; ++i) {
      EpisodeRecord e;
      e.episode = r.i64();
      e.length = r.i64();
      e.truncated = r.u64() != 0;
      const bool keep = episodes_.size() < want_episodes;
      if (keep) episodes_.push_back(e);
      for (std::size_t p = 0; p < n; ++p) {
        const double x = r.f64();
        if (keep) episode_returns_.push_back(x);
      }
      for (std::size_t p = 0; p < n; ++p) {
        const double x = r.f64();
        if (keep) episode_discounted_.push_back(x);
      }
    }
    for (std::uint64_t i = 0; i < nc; ++i) {
      CheckpointRecord c;
      c.step = r.i64();
      c.episodes = r.i64();
      c.avg_q_start = r.f64s();
      c.avg_q_visited = r.f64s();
      c.visited_entries = r.u64();
      c.sup_norm = r.f64();
      c.equilibrium_match = static_cast<int>(r.i64());
      c.sup_norm_nearest = r.f64();
      c.equilibrium_match_any = static_cast<int>(r.i64());
      if (checkpoints_.size() < want_records) checkpoints_.push_back(std::move(c));
    }
  }
  if (episodes_.size() != want_episodes || checkpoints_.size() != want_records)
    r.error("records", "checkpoint history is incomplete: " + std::to_string(episodes_.size()) + " of " +
                           std::to_string(want_episodes) + " episodes, " +
                           std::to_string(checkpoints_.size()) + " of " + std::to_string(want_records) +
                           " metric records");
}

TrainingResult train(const StochasticGame& game, const TrainingConfig& config, const ExactReference* exact,
                     const std::function<void(std::int64_t)>& progress) {
  TrainingRun run(game, config, exact);
  constexpr std::int64_t kChunk = 1 << 14;
  while (!run.done()) {
    std::int64_t n = run.advance(kChunk);
    if (progress) progress(n);
  }
  return run.finish();
}

CompletedEpisodes completed_episodes(const TrainingResult& r) {
  double total = 0;
  CompletedEpisodes out;
  for (const auto& e : r.episodes)
    if (!e.truncated) {
      total += static_cast<double>(e.length);
      ++out.count;
    }
  out.mean_length = out.count ? total / static_cast<double>(out.count) : std::nan("");
  return out;
}

}  // namespace nashgrid
