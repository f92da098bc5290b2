// Text and JSON renderings of an exact analysis, as `nashgrid analyze` prints them: for each
// listed state the Nash Q table (rows robot 1's legal actions, columns robot 2's), all its
// stage equilibria, the chosen one and the equilibrium path; the certificate, NashConv, every
// distinct certified equilibrium found under the selection rules, and the comparison with the
// paper's published numbers. JSON keys: "start_values", "states" (each with "state", "values",
// "row_actions", "col_actions", "q" as q[r][c][player], "equilibria", "certified"), and more.
#pragma once

#include <string>
#include <vector>

#include "nashgrid/analysis/best_response.h"
#include "nashgrid/analysis/certificate.h"
#include "nashgrid/analysis/equilibrium_search.h"
#include "nashgrid/analysis/nash_value_iteration.h"
#include "nashgrid/game/stochastic_game.h"
#include "nashgrid/report/paper_comparison.h"

namespace nashgrid {

// When the default selection rule reached no fixed point and `analyze` went on to other rules.
struct SelectionFallback {
  std::string rule;                // the default rule (empty: no fallback happened)
  std::string outcome;             // how it ended (NashValueIterationResult::describe)
  std::vector<std::string> tried;  // the rules tried after it, in order
  std::string note;                // which rules are tried (the bound on big games)
  bool found = false;              // one of `tried` reached a certified fixed point: analyzed
};

// What analyze_rule did, for the report (rule empty when no fallback rule was tried).
SelectionFallback selection_fallback(const StochasticGame& game, const AnalyzedRule& ar);

// What one analysis computed; the pointers must outlive the rendering.
struct AnalysisReport {
  std::string scenario;
  const StochasticGame* game = nullptr;
  NashValueIterationResult* vi = nullptr;
  const Certificate* cert = nullptr;
  NashConv nc;
  std::vector<StateId> states;
  std::vector<FoundEquilibrium> found;
  std::vector<PaperComparison> comparisons;
  std::string selection;
  std::string search_note;  // when the multi-rule search did not run: why (one line)
  SelectionFallback fallback;
};

std::string analysis_text(const AnalysisReport& a);
// With `exact`, every number is an "n/d" string with a decimal copy under key + "_decimal".
std::string analysis_json(const AnalysisReport& a, bool exact);

}  // namespace nashgrid
