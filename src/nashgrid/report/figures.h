// The figures of the learning experiments (the paper's Fig. 7 and Fig. 8, the convergence and
// comparison charts) as plot descriptions, shared by `nashgrid experiment` and the
// reproduction report so that both draw exactly the same thing.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "nashgrid/experiment/experiments.h"
#include "nashgrid/report/plot.h"

namespace nashgrid {

// A figure with the file stem (no extension) it is written under.
struct NamedFigure {
  std::string stem;
  PlotFigure figure;
};

// Fig. 7: mean path length per exploit probability with 95% intervals.
PlotFigure path_length_figure(const PathLengthResult& r, const std::string& scenario,
                              const std::string& algorithm);
// Fig. 7's companion: the path-length distribution and its geometric fit, per setting.
PlotFigure path_length_histogram_figure(const PathLengthResult& r, const std::string& scenario);
// Fig. 8: average Q of robot 1 against steps; measure 0 = over the start state's joint
// actions, 1 = over all visited entries. The exact Nash Q's average is drawn for measure 0.
PlotFigure q_average_figure(const QAverageResult& r, const std::string& scenario, int measure);
// Share of seeds at an equilibrium, NashConv (mean and distribution) and the distance to the
// exact Nash Q over steps, per algorithm; stems start with `prefix`.
std::vector<NamedFigure> comparison_figures(const ComparisonResult& r, const std::string& scenario,
                                            const std::string& prefix);

}  // namespace nashgrid
