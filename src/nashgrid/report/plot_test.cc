#include "nashgrid/report/plot.h"

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>

#include "nashgrid/core/atomic_file.h"

namespace nashgrid {
namespace {

namespace fs = std::filesystem;

PlotFigure sample_figure() {
  PlotFigure f;
  f.title = "It's a test";  // a quote that must be escaped for gnuplot
  f.xlabel = "x";
  f.ylabel = "y";
  PlotSeries band, line;
  band.style = PlotSeries::Style::kBand;
  line.style = PlotSeries::Style::kErrorBars;
  line.title = "mean";
  for (int i = 0; i < 5; ++i) {
    band.x.push_back(i);
    band.y.push_back(i * i);
    band.low.push_back(i * i - 1);
    band.high.push_back(i * i + 1);
  }
  line.x = band.x;
  line.y = band.y;
  line.low = band.low;
  line.high = band.high;
  f.series = {band, line};
  return f;
}

TEST(Plot, ScriptDrawsBothFormatsAndEscapesQuotes) {
  auto s = gnuplot_script(sample_figure(), "a.png", "a.svg");
  EXPECT_NE(s.find("set terminal pngcairo"), std::string::npos);
  EXPECT_NE(s.find("set terminal svg"), std::string::npos);
  EXPECT_NE(s.find("'It''s a test'"), std::string::npos);
  EXPECT_NE(s.find("with filledcurves"), std::string::npos);
  EXPECT_NE(s.find("with yerrorbars"), std::string::npos);
}

TEST(Plot, RendersPngAndSvg) {
  if (!gnuplot_available()) GTEST_SKIP() << "gnuplot not installed";
  fs::path dir = fs::temp_directory_path() / ("nashgrid-plot-test-" + std::to_string(::getpid()));
  fs::remove_all(dir);
  auto out = render_plot(sample_figure(), dir / "sub" / "fig");
  ASSERT_TRUE(out.rendered) << out.message;
  std::string png = read_file(dir / "sub" / "fig.png");
  ASSERT_GT(png.size(), 8u);
  EXPECT_EQ(png.substr(1, 3), "PNG");
  EXPECT_NE(read_file(dir / "sub" / "fig.svg").find("<svg"), std::string::npos);
  fs::remove_all(dir);
}

TEST(Plot, MissingGnuplotIsReportedNotFatal) {
  const char* old = std::getenv("PATH");
  std::string saved = old ? old : "";
  setenv("PATH", "/nonexistent", 1);
  fs::path dir = fs::temp_directory_path() / ("nashgrid-plot-none-" + std::to_string(::getpid()));
  auto out = render_plot(sample_figure(), dir / "fig");
  setenv("PATH", saved.c_str(), 1);
  EXPECT_FALSE(out.rendered);
  EXPECT_NE(out.message.find("gnuplot not found"), std::string::npos);
  EXPECT_FALSE(fs::exists(dir / "fig.png"));
}

}  // namespace
}  // namespace nashgrid
