#include "nashgrid/game/compile.h"

#include <algorithm>
#include <cstdio>
#include <string>
#include <unordered_map>

#include "nashgrid/core/error.h"
#include "nashgrid/core/odometer.h"

namespace nashgrid {

namespace {

// All placements of the robots on free cells, in lexicographic order (robot 1 most
// significant), skipping two robots in a cell that is not shared.
class Placements {
 public:
  explicit Placements(const Scenario& s) : s_(s) {
    for (int c = 0; c < s.topology.num_cells(); ++c)
      if (!s.topology.cell(c).blocked) free_.push_back(c);
  }
  template <typename F>
  void for_each(F&& f) const {
    const int n = s_.num_robots();
    if (free_.empty()) return;
    std::vector<int> idx(n, 0), pos(n, free_[0]);
    for (;;) {
      bool ok = true;
      for (int a = 0; a < n && ok; ++a)
        for (int b = a + 1; b < n && ok; ++b)
          if (pos[a] == pos[b] && !s_.shared_cell(pos[a])) ok = false;
      if (ok) f(pos);
      const int k = next_combination(std::span<int>(idx), [&](int) { return free_.size(); });
      if (k < 0) return;
      for (int r = k; r < n; ++r) pos[r] = free_[idx[r]];
    }
  }
  std::size_t num_free() const { return free_.size(); }

 private:
  const Scenario& s_;
  std::vector<int> free_;
};

bool finished(const Scenario& s, int robot, int cell) {
  return s.rules.end == EndRule::kAllGoals && s.is_goal_of(robot, cell);
}

bool terminal(const Scenario& s, const std::vector<int>& pos) {
  int on_goal = 0;
  for (int i = 0; i < s.num_robots(); ++i) on_goal += s.is_goal_of(i, pos[i]) ? 1 : 0;
  return s.rules.end == EndRule::kFirstGoal ? on_goal > 0 : on_goal == s.num_robots();
}

std::vector<std::vector<std::uint8_t>> legal_sets(const Scenario& s, const std::vector<int>& pos) {
  std::vector<std::vector<std::uint8_t>> out(s.num_robots());
  for (int i = 0; i < s.num_robots(); ++i) {
    if (finished(s, i, pos[i])) {
      out[i] = {static_cast<std::uint8_t>(s.stay_action_index())};
    } else {
      for (int a : s.legal_actions(pos[i])) out[i].push_back(static_cast<std::uint8_t>(a));
    }
  }
  return out;
}

const Barrier* find_barrier(const Scenario& s, int robot, int cell, int action) {
  for (const auto& b : s.barriers)
    if (b.cell == cell && b.move == action && (b.robot < 0 || b.robot == robot)) return &b;
  return nullptr;
}

// Rewards of one transition from `from` to `next` (robots in `collided` were bounced).
std::vector<Rational> rewards_of(const Scenario& s, const std::vector<int>& from,
                                 const std::vector<int>& next, const std::vector<bool>& collided) {
  const int n = s.num_robots();
  std::vector<bool> reached(n);
  int reached_count = 0;
  for (int i = 0; i < n; ++i) {
    reached[i] = !finished(s, i, from[i]) && next[i] != from[i] && s.is_goal_of(i, next[i]);
    reached_count += reached[i] ? 1 : 0;
  }
  std::vector<Rational> r(n);
  for (int i = 0; i < n; ++i) {
    const Rewards& w = s.robots[i].rewards;
    r[i] = w.other_goal * (reached_count - (reached[i] ? 1 : 0));
    if (finished(s, i, from[i])) continue;
    r[i] += w.step;
    if (collided[i]) r[i] += w.collision;
    if (reached[i]) r[i] += w.goal;
  }
  return r;
}

// The contests (Scenario::contests) that decide a step in which robot i aims at target[i]:
// for each, the contestants in robot order and their winning probabilities.
struct ActiveContest {
  const Contest* contest;
  std::vector<int> robots;
  std::vector<Rational> win;
};

std::vector<ActiveContest> active_contests(const Scenario& s, const std::vector<int>& from,
                                           const std::vector<int>& target) {
  std::vector<ActiveContest> out;
  const int n = s.num_robots();
  for (const auto& c : s.contests) {
    ActiveContest a{&c, {}, {}};
    bool applies = true;
    for (int i = 0; i < n && applies; ++i) {
      if (target[i] != c.cell) continue;
      if (from[i] == c.cell) {
        applies = false;  // a robot stays in the cell: the rules decide
        continue;
      }
      auto k = std::find(c.from.begin(), c.from.end(), from[i]);
      if (k == c.from.end()) {
        applies = false;
        continue;
      }
      a.robots.push_back(i);
      a.win.push_back(c.win[static_cast<std::size_t>(k - c.from.begin())]);
    }
    if (applies && a.robots.size() == c.from.size()) out.push_back(std::move(a));
  }
  return out;
}

std::string fmt_bytes(double b) {
  const char* unit[] = {"bytes", "KiB", "MiB", "GiB", "TiB"};
  int u = 0;
  while (b >= 1024 && u < 4) {
    b /= 1024;
    ++u;
  }
  char buf[48];
  std::snprintf(buf, sizeof buf, u ? "%.1f %s" : "%.0f %s", b, unit[u]);
  return buf;
}

std::string fmt_count(double x) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3g", x);
  return buf;
}

}  // namespace

MoveResolution resolve_moves(const Scenario& s, const std::vector<int>& from,
                             const std::vector<int>& target) {
  MoveResolution res;
  resolve_moves(s, from, target, res);
  return res;
}

void resolve_moves(const Scenario& s, const std::vector<int>& from, const std::vector<int>& target,
                   MoveResolution& res) {
  const int n = s.num_robots();
  res.next.assign(target.begin(), target.end());
  res.collided.assign(n, false);
  std::vector<int>& pos = res.next;
  auto moving = [&](int i) { return !res.collided[i] && target[i] != from[i]; };
  auto bounce = [&](int i) {
    res.collided[i] = true;
    pos[i] = from[i];
  };
  if (s.rules.swap == SwapRule::kCollide) {
    for (int i = 0; i < n; ++i)
      for (int j = i + 1; j < n; ++j)
        if (moving(i) && moving(j) && target[i] == from[j] && target[j] == from[i]) {
          bounce(i);
          bounce(j);
        }
  }
  // Bouncing only ever grows the set of robots back in their cells, so this reaches a fixed
  // point after at most n rounds: a robot entering a cell that another robot holds (it stays,
  // or was bounced back into it) or enters too is bounced, unless the cell is shared.
  for (bool changed = true; changed;) {
    changed = false;
    for (int i = 0; i < n; ++i) {
      if (!moving(i) || s.shared_cell(pos[i])) continue;
      const int c = pos[i];
      bool conflict = false;
      for (int j = 0; j < n; ++j) conflict = conflict || (j != i && pos[j] == c);
      if (!conflict) continue;
      for (int j = 0; j < n; ++j)
        if (pos[j] == c && moving(j)) bounce(j);
      changed = true;
    }
  }
}

GameSize game_size(const Scenario& s) {
  GameSize g;
  const int n = s.num_robots();
  Placements places(s);
  double placements = 1;
  for (int i = 0; i < n; ++i) placements *= static_cast<double>(places.num_free());
  if (placements > 2e9)
    throw ModelError("scenario " + s.name + ": " + std::to_string(n) + " robots on " +
                     std::to_string(places.num_free()) + " free cells give about " + fmt_count(placements) +
                     " joint positions, more than a tabular game can hold");
  double bytes = 0;
  places.for_each([&](const std::vector<int>& pos) {
    ++g.states;
    bytes += 1 + 8.0 * n + 8 + 16 + 80 + 4.0 * n;  // the game's tables, then compile's own lookups
    if (terminal(s, pos)) {
      ++g.terminal_states;
      return;
    }
    auto legal = legal_sets(s, pos);
    double joints = 1, branches = 1;
    for (int i = 0; i < n; ++i) {
      joints *= static_cast<double>(legal[i].size());
      double b = 0;
      for (auto a : legal[i]) b += find_barrier(s, i, pos[i], a) ? 2 : 1;
      branches *= b;
      bytes += static_cast<double>(legal[i].size());
    }
    g.joint_actions += static_cast<std::int64_t>(joints);
    bytes += 4 * joints + 8 * branches;
  });
  double cells = 1;
  for (int i = 0; i < n; ++i) cells *= s.topology.num_cells();
  if (cells <= 64.0 * 1024 * 1024) bytes += 8 * cells;  // the game's dense position index
  g.estimated_bytes = static_cast<std::size_t>(std::min(bytes, 1e18));
  return g;
}

StochasticGame compile(const Scenario& s) { return compile(s, CompileLimits{}); }

StochasticGame compile(const Scenario& s, const CompileLimits& limits) {
  const int n = s.num_robots();
  // Every placement costs at least ~64 bytes of tables: refuse hopeless sizes before counting.
  int free = 0;
  for (const auto& c : s.topology.cells()) free += c.blocked ? 0 : 1;
  double placements = 1;
  for (int i = 0; i < n; ++i) placements *= free;
  if (placements * 64 > static_cast<double>(limits.max_bytes))
    throw ModelError("scenario " + s.name + ": " + std::to_string(n) + " robots on " + std::to_string(free) +
                     " free cells give up to " + fmt_count(placements) +
                     " joint positions, more than fit in the limit of " +
                     fmt_bytes(static_cast<double>(limits.max_bytes)));
  GameSize size = game_size(s);
  if (size.estimated_bytes > limits.max_bytes)
    throw ModelError("scenario " + s.name + ": the game has " + std::to_string(size.states) + " states and " +
                     std::to_string(size.joint_actions) + " joint actions, about " +
                     fmt_bytes(static_cast<double>(size.estimated_bytes)) + ", more than the limit of " +
                     fmt_bytes(static_cast<double>(limits.max_bytes)));

  std::vector<std::string> labels;
  for (const auto& c : s.topology.cells()) labels.push_back(c.label);
  StochasticGameBuilder b(n, s.action_names(), labels, s.discount);
  std::vector<std::string> names;
  for (const auto& r : s.robots) names.push_back(r.name);
  b.set_player_names(names);

  const auto ncells = static_cast<std::int64_t>(s.topology.num_cells());
  auto key_of = [&](const std::vector<int>& pos) {
    std::int64_t k = 0;
    for (int c : pos) k = k * ncells + c;
    return k;
  };
  // States by their positions: a dense table over every placement of the robots on the
  // cells when that is small (4 bytes an entry), else a hash map.
  double keys = 1;
  for (int i = 0; i < n; ++i) keys *= static_cast<double>(ncells);
  const bool dense = keys <= 64.0 * 1024 * 1024;
  std::vector<StateId> dense_state(dense ? static_cast<std::size_t>(keys) : 0, -1);
  std::unordered_map<std::int64_t, StateId> state_of;
  if (!dense) state_of.reserve(static_cast<std::size_t>(size.states));
  std::vector<int> positions;  // [state * n + robot]
  positions.reserve(static_cast<std::size_t>(size.states) * n);
  Placements(s).for_each([&](const std::vector<int>& pos) {
    bool term = terminal(s, pos);
    StateId id = b.add_state(pos, term, term ? std::vector<std::vector<std::uint8_t>>{} : legal_sets(s, pos));
    if (dense)
      dense_state[static_cast<std::size_t>(key_of(pos))] = id;
    else
      state_of.emplace(key_of(pos), id);
    positions.insert(positions.end(), pos.begin(), pos.end());
  });
  auto lookup = [&](const std::vector<int>& pos) {
    if (dense) {
      const StateId id = dense_state[static_cast<std::size_t>(key_of(pos))];
      if (id < 0) throw ModelError("compile: a move leads outside the state space");
      return id;
    }
    auto it = state_of.find(key_of(pos));
    if (it == state_of.end()) throw ModelError("compile: a move leads outside the state space");
    return it->second;
  };
  const auto num_states = static_cast<StateId>(positions.size() / static_cast<std::size_t>(n));
  std::vector<int> start;
  for (const auto& r : s.robots) start.push_back(r.start);
  b.set_start(lookup(start));

  // Rewards depend only on who was finished, who collided and who arrived: cache them by
  // those three bit masks, which saves most of the rational arithmetic on large games.
  std::unordered_map<std::uint64_t, std::vector<Rational>> reward_cache;
  auto cached_rewards = [&](const std::vector<int>& from, const std::vector<int>& next,
                            const std::vector<bool>& collided) -> const std::vector<Rational>& {
    std::uint64_t key = 0;
    for (int i = 0; i < n; ++i) {
      bool done = finished(s, i, from[i]);
      bool arrived = !done && next[i] != from[i] && s.is_goal_of(i, next[i]);
      key |= (std::uint64_t{done} << i) | (std::uint64_t{collided[i]} << (i + 20)) |
             (std::uint64_t{arrived} << (i + 40));
    }
    auto it = reward_cache.find(key);
    if (it == reward_cache.end()) it = reward_cache.emplace(key, rewards_of(s, from, next, collided)).first;
    return it->second;
  };
  const Rational one = 1;
  std::vector<int> target(n), combo(n);
  struct Branch {
    Rational prob;
    int cell;
  };
  std::vector<std::vector<Branch>> branches(n);
  std::vector<int> from(n), local(n), act(n);
  Rational prob;  // set before every use below
  MoveResolution res;
  for (StateId st = 0; st < num_states; ++st) {
    std::copy_n(positions.begin() + static_cast<std::ptrdiff_t>(st) * n, n, from.begin());
    if (terminal(s, from)) continue;
    auto legal = legal_sets(s, from);
    int joints = 1;
    for (const auto& l : legal) joints *= static_cast<int>(l.size());
    std::fill(local.begin(), local.end(), 0);
    for (int j = 0; j < joints; ++j) {
      for (int i = 0; i < n; ++i) act[i] = legal[i][local[i]];
      const OutcomeOverride* ov = nullptr;
      for (const auto& o : s.overrides)
        if (o.positions == from && o.actions == act) ov = &o;
      if (ov) {
        for (const auto& out : ov->outcomes) {
          auto rewards =
              out.rewards.empty() ? rewards_of(s, from, out.next, std::vector<bool>(n, false)) : out.rewards;
          b.add_outcome(st, j, lookup(out.next), out.prob, rewards);
        }
      } else {
        for (int i = 0; i < n; ++i) {
          branches[i].clear();
          int to = finished(s, i, from[i]) ? from[i] : s.action_target(from[i], act[i]);
          const Barrier* bar = to != from[i] ? find_barrier(s, i, from[i], act[i]) : nullptr;
          if (!bar) {
            branches[i].push_back({1, to});
          } else {
            if (bar->fail != 1) branches[i].push_back({1 - bar->fail, to});
            if (bar->fail != 0) branches[i].push_back({bar->fail, from[i]});
          }
        }
        std::fill(combo.begin(), combo.end(), 0);
        for (;;) {
          bool certain = true;
          for (int i = 0; i < n; ++i) {
            certain = certain && branches[i].size() == 1;
            target[i] = branches[i][combo[i]].cell;
          }
          if (!certain) {
            prob = 1;
            for (int i = 0; i < n; ++i) prob *= branches[i][combo[i]].prob;
          }
          auto contests = active_contests(s, from, target);
          if (contests.empty()) {
            resolve_moves(s, from, target, res);
            b.add_outcome(st, j, lookup(res.next), certain ? one : prob,
                          cached_rewards(from, res.next, res.collided));
          } else {
            // Each contest's outcome (a winner in robot order, then nobody): the losers stay.
            if (certain) prob = 1;
            std::vector<std::size_t> pick(contests.size(), 0);
            for (;;) {
              std::vector<int> t = target;
              Rational p = prob;
              for (std::size_t c = 0; c < contests.size(); ++c) {
                const auto& ac = contests[c];
                p *= pick[c] < ac.robots.size() ? ac.win[pick[c]] : ac.contest->none;
                for (std::size_t k = 0; k < ac.robots.size(); ++k)
                  if (k != pick[c]) t[ac.robots[k]] = from[ac.robots[k]];
              }
              if (p != 0) {
                resolve_moves(s, from, t, res);
                b.add_outcome(st, j, lookup(res.next), p, cached_rewards(from, res.next, res.collided));
              }
              // pick[c] == robots.size(): contest c has no winner
              if (next_combination(std::span<std::size_t>(pick),
                                   [&](int c) { return contests[c].robots.size() + 1; }) < 0)
                break;
            }
          }
          if (next_combination(std::span<int>(combo), [&](int i) { return branches[i].size(); }) < 0) break;
        }
      }
      // next joint action, row-major, robot 1 most significant
      next_combination(std::span<int>(local), [&](int i) { return legal[i].size(); });
    }
  }
  return b.build();
}

}  // namespace nashgrid
