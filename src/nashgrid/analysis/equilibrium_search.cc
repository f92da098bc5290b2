#include "nashgrid/analysis/equilibrium_search.h"

#include <algorithm>
#include <map>
#include <optional>

namespace nashgrid {

std::vector<SelectionRule> default_selection_rules(const StochasticGame& game) {
  int k = 1 << 20;
  for (StateId s = 0; s < game.num_states(); ++s) {
    if (game.is_terminal(s)) continue;
    int total = 0;
    for (int p = 0; p < game.num_players(); ++p) total += game.num_actions(s, p);
    k = std::min(k, total);
  }
  if (k == (1 << 20)) k = 1;
  std::vector<SelectionRule> rules;
  for (int label = 0; label < k; ++label) {
    SelectionRule r;
    r.kind = SelectionRule::Kind::kFirstFromLabel;
    r.label = label;
    rules.push_back(r);
  }
  SelectionRule w;
  w.kind = SelectionRule::Kind::kMaxWelfare;
  rules.push_back(w);
  SelectionRule mm;
  mm.kind = SelectionRule::Kind::kMaxMin;
  rules.push_back(mm);
  for (int p = 0; p < game.num_players(); ++p) {
    SelectionRule o;
    o.kind = SelectionRule::Kind::kMaxOwn;
    o.player = p;
    rules.push_back(o);
  }
  return rules;
}

std::vector<SelectionRule> fallback_selection_rules(const StochasticGame& game, const SelectionRule& failed,
                                                    std::size_t limit) {
  std::vector<SelectionRule> by_payoff, first;
  for (const SelectionRule& r : default_selection_rules(game)) {
    if (r.name() == failed.name()) continue;
    (r.kind == SelectionRule::Kind::kFirstFromLabel ? first : by_payoff).push_back(r);
  }
  by_payoff.insert(by_payoff.end(), first.begin(), first.end());
  if (limit > 0 && by_payoff.size() > limit) by_payoff.resize(limit);
  return by_payoff;
}

std::vector<KnownRuleResult> AnalyzedRule::known() const {
  std::vector<KnownRuleResult> out;
  for (const RuleRun& r : runs)
    out.push_back({r.rule.name(), &r.vi, r.certificate ? &*r.certificate : nullptr});
  return out;
}

AnalyzedRule analyze_rule(const StochasticGame& game, const SelectionRule& rule,
                          const NashValueIterationOptions& base, const AnalyzedRuleOptions& options) {
  using Outcome = NashValueIterationResult::Outcome;
  AnalyzedRule out;
  auto solve = [&](const SelectionRule& r) -> RuleRun& {
    if (options.before_rule) options.before_rule(r);
    NashValueIterationOptions opt = base;
    opt.selection = r;
    out.runs.push_back({r, nash_value_iteration(game, opt), std::nullopt});
    RuleRun& run = out.runs.back();
    if (run.vi.outcome == Outcome::kStopped) out.stopped = true;
    if (run.vi.converged) run.certificate.emplace(certify(game, run.vi.policy, 1e-9, options.threads));
    return run;
  };
  solve(rule);
  if (!out.runs[0].vi.converged && options.fallback && !out.stopped) {
    std::optional<std::size_t> approximate;
    for (const SelectionRule& r : fallback_selection_rules(game, rule, options.limit)) {
      RuleRun& run = solve(r);
      out.tried.push_back(r.name());
      if (out.stopped) break;
      if (run.vi.converged && run.certificate->status == Certificate::Status::kExact) {
        out.analyzed = out.runs.size() - 1;
        break;
      }
      if (run.vi.converged && run.certificate->certified()) {
        if (!approximate) approximate = out.runs.size() - 1;
        if (!options.search_follows) break;  // an epsilon bound will do: no more rules solved
        continue;
      }
      if (!options.search_follows) out.runs.pop_back();  // only its name is kept
    }
    if (out.analyzed == 0 && approximate) out.analyzed = *approximate;
    const std::string which =
        options.search_follows ? "the first with an exact certificate, else the first with an epsilon bound"
                               : "the first with a certificate";
    out.note = options.limit > 0
                   ? options.limit_reason + " at most " + std::to_string(options.limit) +
                         " more rules are tried, " + which + " is analyzed; --selection RULE picks one"
                   : "the other rules are tried in turn, " + which + " is analyzed";
  }
  RuleRun& chosen = out.chosen();
  if (!chosen.certificate && !out.stopped)
    chosen.certificate.emplace(certify(game, chosen.vi.policy, 1e-9, options.threads));
  return out;
}

std::vector<StateId> reachable_states(const StochasticGame& game, const ExactPolicy& policy, StateId from) {
  std::vector<char> seen(game.num_states(), 0);
  std::vector<StateId> order{from}, stack{from};
  seen[from] = 1;
  while (!stack.empty()) {
    StateId s = stack.back();
    stack.pop_back();
    if (game.is_terminal(s)) continue;
    for (int j = 0; j < game.num_joint_actions(s); ++j) {
      if (sgn(policy.joint_probability(game, s, j)) == 0) continue;
      for (const Transition& t : game.transitions(s, j))
        if (!seen[t.next]) {
          seen[t.next] = 1;
          order.push_back(t.next);
          stack.push_back(t.next);
        }
    }
  }
  std::sort(order.begin(), order.end());
  return order;
}

namespace {

std::string on_path_key(const StochasticGame& game, const ExactPolicy& policy) {
  std::string key;
  for (StateId s : reachable_states(game, policy, game.start_state())) {
    key += std::to_string(s) + ":";
    for (const auto& x : policy.state_strategies(s)) key += to_string(x) + ",";
    key += ";";
  }
  return key;
}

}  // namespace

std::vector<FoundEquilibrium> find_equilibria(const StochasticGame& game,
                                              const std::vector<SelectionRule>& rules,
                                              const NashValueIterationOptions& base,
                                              const std::function<void(const SelectionRule&)>& before_rule,
                                              const KnownRuleResult* known) {
  std::vector<KnownRuleResult> list;
  if (known) list.push_back(*known);
  return find_equilibria(game, rules, base, before_rule, list);
}

std::vector<FoundEquilibrium> find_equilibria(const StochasticGame& game,
                                              const std::vector<SelectionRule>& rules,
                                              const NashValueIterationOptions& base,
                                              const std::function<void(const SelectionRule&)>& before_rule,
                                              const std::vector<KnownRuleResult>& known) {
  using Outcome = NashValueIterationResult::Outcome;
  std::vector<FoundEquilibrium> out;
  std::map<std::string, std::size_t> index;
  for (const SelectionRule& rule : rules) {
    if (before_rule) before_rule(rule);
    std::optional<NashValueIterationResult> solved;
    const NashValueIterationResult* r = nullptr;
    std::optional<Certificate> certified;
    const Certificate* c = nullptr;
    const auto k = std::find_if(known.begin(), known.end(),
                                [&](const KnownRuleResult& x) { return x.vi && x.rule == rule.name(); });
    if (k != known.end()) {
      r = k->vi;
      c = k->certificate;  // may be null: certified below
    } else {
      NashValueIterationOptions opt = base;
      opt.selection = rule;
      solved.emplace(nash_value_iteration(game, opt));
      r = &*solved;
    }
    const std::string outcome_text = r->describe(game);
    if (!c) {
      if (r->outcome == Outcome::kOscillating || r->outcome == Outcome::kStalled ||
          r->outcome == Outcome::kStopped) {
        // No fixed point to certify: whatever the last sweep held is not a candidate.
        certified.emplace(game);
        certified->policy = rationalize(game, r->policy);
        certified->status = Certificate::Status::kUnchecked;
        certified->unchecked_reason = "Nash value iteration under " + rule.name() + ": " + outcome_text;
        certified->values = ExactValues(static_cast<std::size_t>(game.num_states()) * game.num_players());
        certified->state_ok.assign(game.num_states(), 0);
      } else {
        certified.emplace(certify(game, r->policy, 1e-9, base.threads));
      }
      c = &*certified;
    }
    if (r->converged) {
      std::string key = on_path_key(game, c->policy);
      auto it = index.find(key);
      if (it != index.end()) {
        out[it->second].rules.push_back(rule.name());
        continue;
      }
      index.emplace(key, out.size());
    }
    FoundEquilibrium f(game);
    f.rules.push_back(rule.name());
    f.policy = r->policy;
    f.certificate = *c;
    f.converged = r->converged;
    f.iterations = r->iterations;
    f.outcome = r->outcome;
    f.outcome_text = outcome_text;
    out.push_back(std::move(f));
  }
  return out;
}

}  // namespace nashgrid
