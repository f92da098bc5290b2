// What the sections of the reproduction report share while it is written: the page, the
// output folder, the machine-readable copy of every number, and how figures are drawn.
#pragma once

#include <filesystem>
#include <nlohmann/json.hpp>
#include <ostream>
#include <string>

#include "nashgrid/report/html.h"
#include "nashgrid/report/plot.h"
#include "nashgrid/report/reproduction.h"

namespace nashgrid {

struct ReproductionContext {
  const ReproductionOptions& options;
  std::ostream& log;
  HtmlReport& html;
  nlohmann::ordered_json& numbers;  // becomes numbers.json
  int seeds = 3;
  int compared = 0, differences = 0;

  // Renders the figure to figures/<stem>.png and .svg and puts the SVG inline with the
  // caption; without gnuplot, says so in the page instead.
  void figure(const PlotFigure& figure, const std::string& stem, const std::string& caption);
  // Writes data/<name> atomically.
  void data_file(const std::string& name, const std::string& content);
};

// Sections 1-4: the analysis (Tables 1-4, the lower floor, the thresholds).
void write_analysis_sections(ReproductionContext& ctx);
// The built-ins' equilibrium paths played on their maps (viewer/page.h).
void write_viewer_section(ReproductionContext& ctx);
// The learning experiments and the future work.
void write_learning_sections(ReproductionContext& ctx);
// Three and four robots: the new built-ins solved, compared with two robots, and learned.
void write_more_robots_section(ReproductionContext& ctx);

}  // namespace nashgrid
