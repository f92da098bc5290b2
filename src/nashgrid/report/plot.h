// Figures through gnuplot (pngcairo and svg terminals): the caller describes series, this
// file writes data and a script into a private temporary folder, runs gnuplot as a
// subprocess and moves the images into place atomically. Without gnuplot nothing is drawn
// and the outcome says so; callers still have their CSV.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace nashgrid {

struct PlotSeries {
  enum class Style {
    kLines,
    kPoints,
    kLinesPoints,
    kErrorBars,  // points at y with vertical bars from low to high
    kBand,       // the area between low and high, translucent
    kBoxes,      // bars of height y (histograms)
    kSteps,      // a step function (histograms of integers)
  };
  std::string title;  // empty: not in the key
  Style style = Style::kLines;
  std::vector<double> x, y, low, high;  // low/high only for kErrorBars and kBand
  int color = -1;                       // gnuplot line type; -1 = next in order
};

struct PlotFigure {
  std::string title, xlabel, ylabel;
  std::vector<PlotSeries> series;
  bool log_x = false, log_y = false;
  // Category names for an x axis of 0, 1, 2, ... (bar charts over algorithms); empty = numeric.
  std::vector<std::string> x_categories;
  int width = 900, height = 540;
};

struct PlotOutcome {
  bool rendered = false;
  std::vector<std::filesystem::path> files;  // stem.png, stem.svg when rendered
  std::string message;                       // why not, when not
};

bool gnuplot_available();

// Writes stem.png and stem.svg (creating folders). Never throws for a missing or failing
// gnuplot: the outcome carries the message. Throws IoError when the outputs cannot be written.
PlotOutcome render_plot(const PlotFigure& figure, const std::filesystem::path& stem);

// Runs a gnuplot script that writes "figure.png" in its working directory (a private temporary
// folder) and moves that image to `png` atomically; the PNG strips of the viewer come this way.
PlotOutcome render_gnuplot_png(const std::string& script, const std::filesystem::path& png);

// The gnuplot script render_plot runs (data files named series0.dat, ... beside it), for
// tests and for users who want to restyle a figure.
std::string gnuplot_script(const PlotFigure& figure, const std::string& png_path,
                           const std::string& svg_path);

}  // namespace nashgrid
