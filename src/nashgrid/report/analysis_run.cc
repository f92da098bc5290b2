#include "nashgrid/report/analysis_run.h"

#include <algorithm>

#include "nashgrid/analysis/best_response.h"
#include "nashgrid/analysis/stationary_policy.h"
#include "nashgrid/core/error.h"

namespace nashgrid {
namespace {

std::vector<StateId> states_to_show(const StochasticGame& g, const AnalysisRequest& r) {
  std::vector<StateId> states;
  if (r.all_states)
    for (StateId s = 0; s < g.num_states(); ++s)
      if (!g.is_terminal(s)) states.push_back(s);
  for (const auto& label : r.state_labels) {
    auto s = g.find_state_by_label(label);
    if (!s)
      throw InputError({"--state", 0, 0, label},
                       "no such state in " + r.scenario + " (write the robots' cell labels, robot 1 first)");
    if (std::find(states.begin(), states.end(), *s) == states.end()) states.push_back(*s);
  }
  if (states.empty()) states.push_back(g.start_state());
  return states;
}

// Whether the multi-rule search runs; when it does not, the line that says why.
bool search_runs(const StochasticGame& g, const AnalysisRequest& r, std::size_t rules, std::string& note) {
  const std::string all = "; --search runs all " + std::to_string(rules) + " rules)";
  if (r.search) {
    if (!*r.search) note = "Selection-rule search: off (--no-search" + all;
    return *r.search;
  }
  if (r.rule_given) {
    note = "Selection-rule search: off (--selection " + r.rule.name() + " alone" + all;
    return false;
  }
  if (g.num_states() > kDefaultSearchStates) {
    note = "Selection-rule search: off (the game has " + std::to_string(g.num_states()) +
           " states, more than " + std::to_string(kDefaultSearchStates) + all;
    return false;
  }
  return true;
}

NashConv nash_conv_of(const StochasticGame& g, const Certificate& cert) {
  if (g.num_states() <= kDefaultSearchStates || cert.status != Certificate::Status::kExact)
    return nash_conv(g, to_double(g, cert.policy));
  // Proven exactly: no deviation gains anything (one-shot deviation principle), so the
  // NashConv is 0 without the three evaluations in doubles a big game would cost.
  NashConv nc;
  for (int p = 0; p < g.num_players(); ++p) {
    const double v =
        nearest_double(cert.values[static_cast<std::size_t>(g.start_state()) * g.num_players() + p]);
    nc.profile_value.push_back(v);
    nc.best_response_value.push_back(v);
    nc.gain.push_back(0);
  }
  return nc;
}

}  // namespace

AnalysisRun run_analysis(const StochasticGame& g, const AnalysisRequest& r) {
  AnalysisRun run;
  run.rule_asked = r.rule;
  AnalysisReport& a = run.report;
  a.scenario = r.scenario;
  a.game = &g;
  a.states = states_to_show(g, r);
  const auto rules = default_selection_rules(g);
  const bool search = search_runs(g, r, rules.size(), a.search_note);
  const bool big = g.num_states() > kDefaultSearchStates;
  NashValueIterationOptions vo = r.options;
  vo.selection = r.rule;
  AnalyzedRuleOptions ao;
  ao.fallback = !r.rule_given;
  ao.search_follows = search;
  ao.limit = big && !search ? kBigGameFallbackRules : 0;
  ao.limit_reason = "on a game of more than " + std::to_string(kDefaultSearchStates) + " states";
  ao.threads = r.threads;
  ao.before_rule = r.before_rule;
  run.analyzed = std::make_unique<AnalyzedRule>(analyze_rule(g, r.rule, vo, ao));
  RuleRun& chosen = run.analyzed->chosen();
  a.vi = &chosen.vi;
  a.cert = &*chosen.certificate;
  a.selection = chosen.rule.name();
  a.fallback = selection_fallback(g, *run.analyzed);
  if (r.stopped && r.stopped()) return run;
  a.nc = nash_conv_of(g, *a.cert);
  if (search) a.found = find_equilibria(g, rules, vo, ao.before_rule, run.analyzed->known());
  return run;
}

}  // namespace nashgrid
