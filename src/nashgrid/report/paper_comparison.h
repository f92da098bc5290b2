// The paper's published numbers (data/paper_published.json, embedded in the library) and
// their comparison with our exact results: each published value, Q-table cell, claim about
// the equilibria and threshold of Camuffo & Gorghetto beside ours, with the reason where they
// differ. The published numbers are the paper's claims, never expected results.
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "nashgrid/analysis/certificate.h"
#include "nashgrid/game/stochastic_game.h"
#include "nashgrid/scenario/loader.h"

namespace nashgrid {

struct PaperComparison {
  std::string what, state, ours, published, reason;
  bool differs = false;
};

// The embedded data file, parsed once.
const nlohmann::ordered_json& published_data();

// Every published number of `scenario` ("paper-1", "paper-2") beside ours: values, Q-table
// cells, pure-equilibrium counts, thresholds (which run parameter sweeps). `c` certifies the
// profile of `g` (the scenario compiled with `overrides`). Throws InputError when the
// scenario has no published numbers.
std::vector<PaperComparison> compare_with_paper(const std::string& scenario, const ParamOverrides& overrides,
                                                const StochasticGame& g, const Certificate& c);

// Why our exact value and a published decimal differ, where the difference has a recognisable
// cause (a discount step too many or too few); `unit` is the published precision.
std::string difference_reason(const Rational& ours, double published, double unit, double beta);

// Entries that share one verdict, said once ("11 entries: one discount step too many"): the
// page then reads as findings, not as a log. `entries` point into the rows grouped.
struct ComparisonFinding {
  std::string reason;
  bool differs = false;
  std::vector<const PaperComparison*> entries;
};
// Differences first, then agreements; within each, in the order each reason first appears.
std::vector<ComparisonFinding> group_by_reason(const std::vector<const PaperComparison*>& rows);
std::vector<ComparisonFinding> group_by_reason(const std::vector<PaperComparison>& rows);

// The findings as text, one reason a block with its entries listed under it (analyze
// --compare-paper).
std::string comparison_findings_text(const std::vector<PaperComparison>& rows);

// "5000/67 (74.6269)", or "99" for integers.
std::string exact_text(const Rational& q);

}  // namespace nashgrid
