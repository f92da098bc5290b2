// Several stationary equilibria of one game: Nash value iteration is run under different
// selection rules (Lemke-Howson from each first label, max welfare, max-min, each player's
// favourite), each result certified exactly, and the distinct ones kept. Hu & Wellman (2003,
// Sec. 5) show grid game 2 has three; which one a learner reaches depends on such rules.
#pragma once

#include <deque>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "nashgrid/analysis/certificate.h"
#include "nashgrid/analysis/nash_value_iteration.h"
#include "nashgrid/game/stochastic_game.h"

namespace nashgrid {

struct FoundEquilibrium {
  std::vector<std::string> rules;  // every selection rule that reached it
  StationaryPolicy policy;         // as Nash value iteration found it
  Certificate certificate;         // exact policy and values
  bool converged = false;
  int iterations = 0;
  // How Nash value iteration ended under this rule (NashValueIterationResult::describe). A rule
  // that did not converge is never merged with another: the entry reports that rule alone, and
  // one that oscillated is not certified (its certificate is kUnchecked, the reason this text).
  NashValueIterationResult::Outcome outcome = NashValueIterationResult::Outcome::kConverged;
  std::string outcome_text;
  FoundEquilibrium(const StochasticGame& g) : policy(g), certificate(g) {}
};

// first:0 .. first:K-1 (K = the fewest actions of both players together over the states),
// welfare, maxmin, own:0 .. own:n-1.
std::vector<SelectionRule> default_selection_rules(const StochasticGame& game);

// The rules to try, in order, when `failed` reached no fixed point: the default rules without
// it, those that pick by payoff first (welfare, maxmin, own:0 .. own:n-1), then first:K in
// order. The first:K rules all follow Lemke-Howson paths of the same stage games and tend to
// cycle together where one does; a rule that picks by payoff keeps to one equilibrium while
// the values move little. At most `limit` rules (0: all).
std::vector<SelectionRule> fallback_selection_rules(const StochasticGame& game, const SelectionRule& failed,
                                                    std::size_t limit = 0);

// The default search (every rule: a solve and a certificate each) runs only up to this many
// states (analyze, nashgrid.analyze); above it, when the default rule reaches no fixed point,
// at most kBigGameFallbackRules more rules are tried (analyze, and train's exact reference).
constexpr StateId kDefaultSearchStates = 20000;
constexpr std::size_t kBigGameFallbackRules = 2;

// Distinct results in order of first appearance. Two results are the same equilibrium when
// their exact strategies agree on every state reachable from the start (what is played).
// A rule already solved and certified (the command's own rule): reused, not solved again.
struct KnownRuleResult {
  std::string rule;  // SelectionRule::name()
  const NashValueIterationResult* vi = nullptr;
  const Certificate* certificate = nullptr;
};

// `before_rule` is called as each rule starts (for progress lines).
std::vector<FoundEquilibrium> find_equilibria(
    const StochasticGame& game, const std::vector<SelectionRule>& rules,
    const NashValueIterationOptions& base = {},
    const std::function<void(const SelectionRule&)>& before_rule = {},
    const KnownRuleResult* known = nullptr);
// Several rules already solved (a null certificate: certified here as an unknown one would be).
std::vector<FoundEquilibrium> find_equilibria(const StochasticGame& game,
                                              const std::vector<SelectionRule>& rules,
                                              const NashValueIterationOptions& base,
                                              const std::function<void(const SelectionRule&)>& before_rule,
                                              const std::vector<KnownRuleResult>& known);

// The analyzed rule of `nashgrid analyze` (and nashgrid.analyze): the requested rule, and, when
// it is the default and reaches no fixed point, the next rules (fallback_selection_rules) until
// one reaches a fixed point with an exact certificate (or, unless every rule is to be solved
// anyway for the search, one with an epsilon bound).
struct RuleRun {
  SelectionRule rule;
  NashValueIterationResult vi;
  std::optional<Certificate> certificate;  // rules that converged, and the analyzed one
};
struct AnalyzedRule {
  std::deque<RuleRun> runs;        // runs[0]: the requested rule; then the fallback runs kept
  std::size_t analyzed = 0;        // index into runs
  std::vector<std::string> tried;  // the fallback rules tried after runs[0], in order
  std::string note;                // how they were chosen and bounded (when any were tried)
  bool stopped = false;            // on_sweep asked to stop: nothing certified after that
  const RuleRun& chosen() const { return runs[analyzed]; }
  RuleRun& chosen() { return runs[analyzed]; }
  // Every run kept, for find_equilibria (not solved again).
  std::vector<KnownRuleResult> known() const;
};
struct AnalyzedRuleOptions {
  bool fallback = false;        // the rule is the default one (no --selection)
  bool search_follows = false;  // every rule will be solved anyway: keep the runs, prefer exact
  std::size_t limit = 0;        // at most this many fallback rules (0: all)
  std::string limit_reason;     // said in the note when limited ("on a game of more than N states")
  int threads = 1;              // of the certificates
  std::function<void(const SelectionRule&)> before_rule;
};
AnalyzedRule analyze_rule(const StochasticGame& game, const SelectionRule& rule,
                          const NashValueIterationOptions& base, const AnalyzedRuleOptions& options);

// States reachable from `from` when the exact profile is played (from included).
std::vector<StateId> reachable_states(const StochasticGame& game, const ExactPolicy& policy, StateId from);

}  // namespace nashgrid
