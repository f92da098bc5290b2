// The "More robots" section of the reproduction report (the paper's future work, issue 11):
// the built-ins with three and four robots, solved exactly where that ends in time, set
// beside their two-robot originals (paper-1 -> drones-3, paper-2 -> passage-3), and learned.
// Everything said about what changes with the third robot is computed here: the start
// values, the equilibrium play at the start, the equilibrium path, who gets the goal, and the
// robots stopped on the way (by a collision or a lost contest).
#include <fmt/format.h>

#include <chrono>
#include <cmath>
#include <memory>

#include "nashgrid/analysis/best_response.h"
#include "nashgrid/analysis/certificate.h"
#include "nashgrid/analysis/equilibrium_search.h"
#include "nashgrid/analysis/nash_value_iteration.h"
#include "nashgrid/analysis/stage_table.h"
#include "nashgrid/core/error.h"
#include "nashgrid/experiment/experiments.h"
#include "nashgrid/experiment/training.h"
#include "nashgrid/game/compile.h"
#include "nashgrid/report/paper_comparison.h"
#include "nashgrid/report/reproduction_context.h"
#include "nashgrid/scenario/loader.h"

namespace nashgrid {

namespace {

using json = nlohmann::ordered_json;

struct Solved {
  Scenario scenario;
  StochasticGame game;
  NashValueIterationResult vi;
  Certificate certificate;
  std::string rule;      // the selection rule analyzed
  std::string fallback;  // when first:0 reached no fixed point: what was tried instead
  double seconds = 0;
  explicit Solved(Scenario s)
      : scenario(std::move(s)), game(compile(scenario)), vi(game), certificate(game) {}
};

// As `nashgrid analyze` without --selection: first:0, and when it reaches no fixed point
// (room-4: its selected stage equilibria cycle) the next rules, a few on big games, until one
// ends with a certificate.
std::unique_ptr<Solved> solve(const std::string& name, std::ostream& log) {
  log << "reproduce: solving " << name << " exactly\n";
  auto t0 = std::chrono::steady_clock::now();
  auto s = std::make_unique<Solved>(load_scenario(name));
  AnalyzedRuleOptions ao;
  ao.fallback = true;
  const bool big = s->game.num_states() > kDefaultSearchStates;
  ao.limit = big ? kBigGameFallbackRules : 0;
  ao.limit_reason = "on a game of more than " + std::to_string(kDefaultSearchStates) + " states";
  ao.before_rule = [&](const SelectionRule& r) {
    log << "reproduce: " << name << " under " << r.name() << "\n";
  };
  AnalyzedRule ar = analyze_rule(s->game, SelectionRule{}, NashValueIterationOptions{}, ao);
  RuleRun& run = ar.chosen();
  if (!run.vi.converged) throw SolverError(name + ": " + run.vi.describe(s->game));
  s->rule = run.rule.name();
  if (ar.analyzed > 0)
    s->fallback = ar.runs[0].rule.name() + " reached no fixed point; " + s->rule + " is analyzed";
  s->vi = std::move(run.vi);
  s->certificate = std::move(*run.certificate);
  s->seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return s;
}

Rational start_value(const Solved& s, int p) {
  return s.certificate.values[static_cast<std::size_t>(s.game.start_state()) * s.game.num_players() + p];
}

// One step of the equilibrium path, read against the rules: which robots moved where they
// aimed, and which were stopped (bounced by a collision, or lost a contest).
struct PathFacts {
  std::string text;              // "8,5,6 -(Left, Right, Back)-> ... (end)"
  int steps = 0;                 // joint actions until the end (or the repeat)
  bool ends = false;             // reaches a terminal state
  std::vector<int> stopped;      // per robot: steps in which it aimed elsewhere and stayed
  std::vector<std::string> won;  // robots on one of their goals at the end
};

PathFacts path_facts(const Solved& s) {
  const StochasticGame& g = s.game;
  const int n = g.num_players();
  PathFacts f;
  f.stopped.assign(n, 0);
  auto path = equilibrium_path(g, s.certificate.policy, g.start_state());
  for (std::size_t k = 0; k < path.size(); ++k) {
    f.text += g.state_label(path[k].state);
    if (path[k].joint < 0) continue;
    f.text += " -" + describe_strategies(g, path[k].state, path[k].strategies) + "-> ";
    ++f.steps;
    if (k + 1 >= path.size()) continue;
    auto local = g.local_actions(path[k].state, path[k].joint);
    auto from = g.positions(path[k].state), to = g.positions(path[k + 1].state);
    for (int p = 0; p < n; ++p) {
      int aim = s.scenario.action_target(from[p], g.legal_actions(path[k].state, p)[local[p]]);
      if (aim != from[p] && to[p] == from[p]) ++f.stopped[p];
    }
  }
  f.ends = g.is_terminal(path.back().state);
  f.text += f.ends ? " (end)" : " (repeats)";
  auto last = g.positions(path.back().state);
  for (int p = 0; p < n; ++p)
    if (s.scenario.is_goal_of(p, last[p])) f.won.push_back(g.player_names()[p]);
  return f;
}

std::string start_play(const Solved& s) {
  const StochasticGame& g = s.game;
  std::vector<std::vector<Rational>> st;
  for (int p = 0; p < g.num_players(); ++p) {
    auto x = s.certificate.policy.strategy(g.start_state(), p);
    st.emplace_back(x.begin(), x.end());
  }
  return describe_strategies(g, g.start_state(), st);
}

std::string list_text(const std::vector<std::string>& v) {
  if (v.empty()) return "nobody";
  std::string out;
  for (std::size_t k = 0; k < v.size(); ++k) out += (k ? (k + 1 == v.size() ? " and " : ", ") : "") + v[k];
  return out;
}

std::string change_text(const Rational& before, const Rational& after) {
  if (after == before) return "stays at " + exact_text(after);
  return std::string(after > before ? "rises" : "falls") + " from " + exact_text(before) + " to " +
         exact_text(after) + " (" + (after > before ? "+" : "") + exact_text(after - before) + ")";
}

std::string stopped_text(const Solved& s, const PathFacts& f) {
  std::vector<std::string> who;
  for (int p = 0; p < s.game.num_players(); ++p)
    if (f.stopped[p] > 0)
      who.push_back(
          fmt::format("{} ({} step{})", s.game.player_names()[p], f.stopped[p], f.stopped[p] > 1 ? "s" : ""));
  return who.empty() ? "no robot is stopped on the way" : "stopped on the way: " + list_text(who);
}

json solved_json(const Solved& s, const PathFacts& f) {
  json j;
  json v = json::array();
  for (int p = 0; p < s.game.num_players(); ++p) v.push_back(to_string(start_value(s, p)));
  j["states"] = s.game.num_states();
  j["start_values"] = v;
  j["certificate"] = s.certificate.summary(s.game);
  j["certified"] = s.certificate.certified();
  j["sweeps"] = s.vi.iterations;
  j["start_play"] = start_play(s);
  j["path"] = f.text;
  j["path_steps"] = f.steps;
  j["winners"] = f.won;
  j["stopped"] = f.stopped;
  return j;
}

// Learning: every algorithm on a three-robot built-in, NashConv of the learned profile.
void learn(ReproductionContext& ctx, const StochasticGame& g, const std::string& name, HtmlTable& t,
           json& out) {
  const bool quick = ctx.options.quick;
  CompareConfig cc;
  cc.seeds = quick ? 1 : std::min(ctx.seeds, 2);
  cc.seed = Rng::derive_seed(ctx.options.seed, 311 + t.rows.size());
  cc.jobs = ctx.options.jobs;
  cc.show_progress = ctx.options.progress;
  // The quick run learns with Nash-Q alone, long enough to reach NashConv ~0 on both
  // three-robot built-ins (5000 steps left NashConv at 98 and 38 there; 50000 take ~0.5 s).
  cc.base.steps = quick ? 50000 : 100000;
  cc.base.metrics_every = cc.base.steps / 10;
  cc.base.exploit_prob = 0.5;
  cc.base.max_episode_steps = 10000;
  if (quick) cc.algorithms = {Algorithm::kNashQ};
  json j = json::array();
  for (Algorithm algo : cc.algorithms) {
    CompareConfig one = cc;
    one.algorithms = {algo};
    // CE-Q solves a linear program per stage game: a fifth of the steps keeps the run bounded.
    const bool lp = algo == Algorithm::kCeqUtilitarian || algo == Algorithm::kCeqEgalitarian ||
                    algo == Algorithm::kCeqRepublican || algo == Algorithm::kCeqLibertarian;
    if (lp && !quick) one.base.steps /= 5;
    one.base.metrics_every = one.base.steps / 10;
    ctx.log << "reproduce: " << algorithm_name(algo) << " on " << name << "\n";
    try {
      auto r = run_compare_experiment(g, one);
      ctx.data_file("more_robots_" + name + "_" + algorithm_name(algo) + "_runs.csv", r.runs_csv);
      for (const auto& a : r.algorithms) {
        t.rows.push_back({HtmlCell::row_header(name),
                          {a.algorithm},
                          {std::to_string(one.base.steps)},
                          {fmt::format("{} of {}", a.matched, a.runs)},
                          {fmt::format("{:.4g}", a.nash_conv.mean)},
                          {fmt::format("{:.4g}", a.nash_conv_max)}});
        j.push_back({{"algorithm", a.algorithm},
                     {"steps", one.base.steps},
                     {"runs", a.runs},
                     {"matched", a.matched},
                     {"nash_conv_mean", a.nash_conv.mean},
                     {"nash_conv_max", a.nash_conv_max}});
      }
    } catch (const Error& e) {
      t.rows.push_back({HtmlCell::row_header(name),
                        {algorithm_name(algo)},
                        {std::to_string(one.base.steps)},
                        {"could not run"},
                        {e.what()},
                        {""}});
    }
  }
  out["learning"] = j;
  out["learning_seeds"] = cc.seeds;
}

}  // namespace

void write_more_robots_section(ReproductionContext& ctx) {
  ctx.html.begin_section("more-robots", "More robots: three and four");
  ctx.html.paragraph(
      "The paper's future work asks for more robots. The built-ins drones-3 (paper-1's cube with a third "
      "drone, 6 to 3) and passage-3 (paper-2's flower with a third robot from the bottom cell 1; the "
      "paper's contests for any two robots, and a three-way contest in which the centre robot wins with "
      "q and otherwise the lateral ones contest with p) are solved exactly below and set beside their "
      "two-robot originals; every sentence about what the third robot changes is computed from the two "
      "analyses. room-4 (four robots crossing a 4x4 room with two pillars until all arrive) is solved "
      "exactly and learned in the full report.");
  json numbers = json::object();
  HtmlTable exact;
  exact.id = "more-robots-exact";
  exact.caption =
      "Exact analysis (Nash value iteration, selection first:0, certified in rational arithmetic)";
  exact.header = {"scenario",
                  "robots",
                  "states",
                  "start values",
                  "equilibrium play at the start",
                  "equilibrium path from the start",
                  "certificate"};
  HtmlTable learned;
  learned.id = "more-robots-learning";
  learned.header = {"scenario",        "algorithm",
                    "steps per run",   "seeds at an exact start-state equilibrium",
                    "NashConv (mean)", "NashConv (max)"};
  std::vector<std::string> findings;
  for (const auto& [original, more] : {std::pair<std::string, std::string>{"paper-1", "drones-3"},
                                       std::pair<std::string, std::string>{"paper-2", "passage-3"}}) {
    json entry;
    try {
      auto a = solve(original, ctx.log);
      auto b = solve(more, ctx.log);
      PathFacts fa = path_facts(*a), fb = path_facts(*b);
      for (const Solved* s : {a.get(), b.get()}) {
        const PathFacts& f = s == a.get() ? fa : fb;
        std::string values;
        for (int p = 0; p < s->game.num_players(); ++p)
          values += (p ? ", " : "") + exact_text(start_value(*s, p));
        exact.rows.push_back({HtmlCell::row_header(s->scenario.name),
                              {std::to_string(s->game.num_players())},
                              {std::to_string(s->game.num_states())},
                              {values},
                              {start_play(*s)},
                              {f.text},
                              {s->certificate.summary(s->game), s->certificate.certified()}});
      }
      entry[original] = solved_json(*a, fa);
      entry[more] = solved_json(*b, fb);
      std::string w = more + " against " + original + ": ";
      for (int p = 0; p < 2; ++p)
        w += (p ? "; " : "") + a->game.player_names()[p] + "'s value at the start " +
             change_text(start_value(*a, p), start_value(*b, p));
      w += "; " + b->game.player_names()[2] + "'s is " + exact_text(start_value(*b, 2)) + ". ";
      w += "At the start robots 1 and 2 play " + start_play(*a) + " alone and " + start_play(*b) +
           " (robot 3 last) with the third. ";
      w += fb.steps == fa.steps
               ? fmt::format("The equilibrium path takes {} steps, as with two robots, ", fb.steps)
               : fmt::format("The equilibrium path takes {} steps instead of {}, ", fb.steps, fa.steps);
      w += fmt::format("and ends with {} on a goal (with two robots: {}); with two robots {}, with three {}.",
                       list_text(fb.won), list_text(fa.won), stopped_text(*a, fa), stopped_text(*b, fb));
      findings.push_back(w);
      learn(ctx, b->game, more, learned, entry[more]);
    } catch (const Error& e) {
      findings.push_back(more + ": not analyzed in this run (" + std::string(e.what()) + ")");
      entry["error"] = e.what();
    }
    numbers[more] = entry;
  }

  // room-4: its exact analysis (28,016 states, up to 625 joint actions each; first:0 cycles and
  // welfare is certified) and its learning run (2 M steps of Independent-Q, then NashConv over
  // the whole game) in the full report only; the quick run states its size. The whole section
  // in full took 36 s CPU (58 s wall at load 5) on 2026-12-22.
  {
    StochasticGame g = compile(load_scenario("room-4"));
    json entry;
    entry["states"] = g.num_states();
    entry["joint_actions"] = g.total_joint_actions();
    std::string text =
        fmt::format("room-4 has {} states and {} joint actions. ", g.num_states(), g.total_joint_actions());
    if (ctx.options.quick) {
      text += "Its exact analysis and its learning run in the full report (without --quick).";
    } else {
      try {
        auto r4 = solve("room-4", ctx.log);
        PathFacts f = path_facts(*r4);
        std::string values;
        for (int p = 0; p < r4->game.num_players(); ++p)
          values += (p ? ", " : "") + exact_text(start_value(*r4, p));
        exact.rows.push_back({HtmlCell::row_header("room-4"),
                              {std::to_string(r4->game.num_players())},
                              {std::to_string(r4->game.num_states())},
                              {values},
                              {start_play(*r4)},
                              {f.text},
                              {r4->certificate.summary(r4->game), r4->certificate.certified()}});
        entry["exact"] = solved_json(*r4, f);
        entry["exact"]["rule"] = r4->rule;
        if (!r4->fallback.empty()) entry["exact"]["fallback"] = r4->fallback;
        text += "It is solved exactly above" +
                (r4->fallback.empty() ? std::string() : " (" + r4->fallback + ")") + ". ";
      } catch (const Error& e) {
        text += "Its exact analysis did not end here (" + std::string(e.what()) + "). ";
        entry["exact_error"] = e.what();
      }
      TrainingConfig c;
      c.learner.algorithm = Algorithm::kIndependentQ;
      // 400,000 steps left NashConv near 40; 2,000,000 (about 20 s of steps, 84 k episodes)
      // reach 0 under `train room-4 --algo iql --exploit-prob 0.5` with the default seed.
      c.steps = 2000000;
      c.metrics_every = c.steps;
      c.exploit_prob = 0.5;
      c.seed = Rng::derive_seed(ctx.options.seed, 397);
      c.keep_tables = false;
      ctx.log << "reproduce: iql on room-4\n";
      TrainingRun run(g, c, nullptr);
      while (!run.done()) run.advance(c.steps);
      TrainingResult r = run.finish();
      const double nc = r.nash_conv ? r.nash_conv->total : std::nan("");
      learned.rows.push_back({HtmlCell::row_header("room-4"),
                              {"iql"},
                              {std::to_string(c.steps)},
                              {"(not analyzed)"},
                              {fmt::format("{:.4g}", nc)},
                              {fmt::format("{:.4g}", nc)}});
      entry["iql_steps"] = c.steps;
      entry["iql_nash_conv"] = nc;
      text += fmt::format(
          "Independent Q-learning ran {} steps there (exploit probability 0.5); its learned profile's "
          "NashConv, computed by best responses over the whole game, is {:.4g}.",
          c.steps, nc);
    }
    numbers["room-4"] = entry;
    ctx.html.table(exact);
    for (const auto& f : findings) ctx.html.paragraph(f);
    ctx.html.paragraph(text);
  }
  learned.caption = ctx.options.quick ? "Learning with three robots (quick run: Nash-Q, 1 seed)"
                                      : "Learning with three and four robots (2 seeds each; room-4: one run)";
  ctx.html.table(learned);
  ctx.numbers["more_robots"] = numbers;
}

}  // namespace nashgrid
