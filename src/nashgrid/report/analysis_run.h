// One exact analysis as `nashgrid analyze` and `nashgrid.analyze` run it, from a compiled game
// to the AnalysisReport the renderings take: the states to show, the analyzed rule (the one
// asked for or, without one, the default rule and, when that reaches no fixed point, the next
// certified rule: analyze_rule), NashConv, and the multi-rule search when it is on (by
// default only while the game is small and no rule was given; the report says which).
#pragma once

#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "nashgrid/analysis/equilibrium_search.h"
#include "nashgrid/analysis/nash_value_iteration.h"
#include "nashgrid/equilibrium/selection.h"
#include "nashgrid/report/analysis_output.h"

namespace nashgrid {

struct AnalysisRequest {
  std::string scenario;  // the name the report and its errors use
  SelectionRule rule;
  bool rule_given = false;                // --selection: that rule alone, no fallback
  std::optional<bool> search;             // --search (true) / --no-search (false); empty: the default
  std::vector<std::string> state_labels;  // states to show, as cell labels (errors: field "--state")
  bool all_states = false;                // every non-terminal state
  // Value iteration's options; its selection is set from `rule` (and each fallback rule).
  NashValueIterationOptions options;
  int threads = 0;                                        // the certificates' (0: all cores)
  std::function<void(const SelectionRule&)> before_rule;  // called as each rule starts
  // Checked after the analyzed rule: true skips the search (an interrupted run).
  std::function<bool()> stopped;
};

struct AnalysisRun {
  std::unique_ptr<AnalyzedRule> analyzed;  // owns what `report` points to
  AnalysisReport report;                   // comparisons not filled (compare_with_paper)
  SelectionRule rule_asked;                // the rule asked for (the default one without --selection)
  NashValueIterationResult& vi() { return analyzed->chosen().vi; }
};

// Throws InputError for a state label that is no state of the game, before solving anything.
AnalysisRun run_analysis(const StochasticGame& game, const AnalysisRequest& request);

}  // namespace nashgrid
