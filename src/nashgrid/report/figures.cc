#include "nashgrid/report/figures.h"

#include <fmt/format.h>

#include <algorithm>

#include "nashgrid/experiment/result_files.h"
#include "nashgrid/experiment/statistics.h"

namespace nashgrid {

namespace {
std::string exploit_label(double e) { return "exploit-prob " + number_text(e); }

// A mean curve with its 95% band, as two series of one colour.
void add_band_curve(PlotFigure& fig, const std::string& title, const std::vector<std::int64_t>& steps,
                    const std::vector<MeanInterval>& values, int color) {
  PlotSeries band, line;
  band.style = PlotSeries::Style::kBand;
  line.style = PlotSeries::Style::kLines;
  line.title = title;
  for (std::size_t j = 0; j < steps.size() && j < values.size(); ++j) {
    double x = static_cast<double>(steps[j]);
    band.x.push_back(x);
    band.y.push_back(values[j].mean);
    band.low.push_back(values[j].low);
    band.high.push_back(values[j].high);
    line.x.push_back(x);
    line.y.push_back(values[j].mean);
  }
  band.color = line.color = color;
  fig.series.push_back(std::move(band));
  fig.series.push_back(std::move(line));
}
}  // namespace

PlotFigure path_length_figure(const PathLengthResult& r, const std::string& scenario,
                              const std::string& algorithm) {
  PlotFigure fig;
  fig.title = "Path length by exploration (" + scenario + ", mean and 95% interval over seeds)";
  fig.xlabel = "probability of exploiting (the paper's epsilon)";
  fig.ylabel = "mean path length (steps)";
  PlotSeries s;
  s.title = algorithm;
  s.style = PlotSeries::Style::kErrorBars;
  for (const auto& st : r.settings) {
    s.x.push_back(st.exploit_prob);
    s.y.push_back(st.mean.mean);
    s.low.push_back(st.mean.low);
    s.high.push_back(st.mean.high);
  }
  fig.series.push_back(std::move(s));
  return fig;
}

PlotFigure path_length_histogram_figure(const PathLengthResult& r, const std::string& scenario) {
  PlotFigure hist;
  hist.title = "Path lengths and their geometric fit (" + scenario + ")";
  hist.xlabel = "path length (steps)";
  hist.ylabel = "share of episodes";
  hist.log_y = true;
  int color = 1;
  for (const auto& st : r.settings) {
    PlotSeries h, g;
    h.title = exploit_label(st.exploit_prob);
    h.style = PlotSeries::Style::kPoints;
    g.title = fmt::format("geometric from {}, p = {:.4f}", st.geometric_shift, st.geometric_p);
    g.style = PlotSeries::Style::kLines;
    std::int64_t total = 0;
    for (auto [len, count] : st.histogram) total += count;
    for (auto [len, count] : st.histogram) {
      h.x.push_back(static_cast<double>(len));
      h.y.push_back(static_cast<double>(count) / static_cast<double>(total));
    }
    // The fitted law over the observed range, down to a tenth of one episode's share.
    const std::int64_t last = st.histogram.empty() ? 0 : st.histogram.rbegin()->first;
    for (std::int64_t len = st.geometric_shift; len <= last; ++len) {
      double pr = geometric_pmf(st.geometric_p, len - st.geometric_shift + 1);
      if (pr < 0.1 / static_cast<double>(total)) break;
      g.x.push_back(static_cast<double>(len));
      g.y.push_back(pr);
    }
    h.color = g.color = color++;
    hist.series.push_back(std::move(h));
    hist.series.push_back(std::move(g));
  }
  return hist;
}

PlotFigure q_average_figure(const QAverageResult& r, const std::string& scenario, int measure) {
  PlotFigure fig;
  fig.title = std::string(measure == 0 ? "Average Q over the start state's joint actions"
                                       : "Average Q over all visited entries") +
              ", robot 1 (" + scenario + ", mean and 95% band over seeds)";
  fig.xlabel = "steps";
  fig.ylabel = "average Q";
  int color = 1;
  for (const auto& curve : r.curves)
    add_band_curve(fig, exploit_label(curve.exploit_prob), curve.steps,
                   measure == 0 ? curve.start[0] : curve.visited[0], color++);
  if (measure == 0 && !r.exact_avg_q_start.empty() && !r.curves.empty() && !r.curves[0].steps.empty()) {
    PlotSeries exact;
    exact.title = "exact Nash Q (analysis)";
    exact.style = PlotSeries::Style::kLines;
    exact.color = 0;
    exact.x = {static_cast<double>(r.curves[0].steps.front()), static_cast<double>(r.curves[0].steps.back())};
    exact.y = {r.exact_avg_q_start[0], r.exact_avg_q_start[0]};
    fig.series.push_back(std::move(exact));
  }
  return fig;
}

std::vector<NamedFigure> comparison_figures(const ComparisonResult& r, const std::string& scenario,
                                            const std::string& prefix) {
  PlotFigure share, conv;
  const double tol = r.algorithms.empty() ? 0 : r.algorithms.front().nash_conv_tolerance;
  share.title = fmt::format("Share of seeds with NashConv <= {} ({})", tol, scenario);
  share.ylabel = "share (95% Wilson interval)";
  conv.title = "NashConv of the learned profile (" + scenario + ", mean and 95% bootstrap interval)";
  conv.ylabel = "NashConv";
  PlotSeries ss, cs;
  ss.style = cs.style = PlotSeries::Style::kErrorBars;
  for (std::size_t i = 0; i < r.algorithms.size(); ++i) {
    const auto& s = r.algorithms[i];
    share.x_categories.push_back(s.algorithm);
    conv.x_categories.push_back(s.algorithm);
    ss.x.push_back(static_cast<double>(i));
    ss.y.push_back(s.converged_share.share);
    ss.low.push_back(s.converged_share.low);
    ss.high.push_back(s.converged_share.high);
    cs.x.push_back(static_cast<double>(i));
    cs.y.push_back(s.nash_conv.mean);
    cs.low.push_back(s.nash_conv.low);
    cs.high.push_back(s.nash_conv.high);
  }
  share.series.push_back(std::move(ss));
  conv.series.push_back(std::move(cs));

  PlotFigure dist;  // NashConv per seed, sorted: the distribution
  dist.title = "NashConv by seed, sorted (" + scenario + ")";
  dist.xlabel = "seeds, sorted by NashConv";
  dist.ylabel = "NashConv";
  for (const auto& s : r.algorithms) {
    PlotSeries p;
    p.title = s.algorithm;
    p.style = PlotSeries::Style::kLinesPoints;
    std::vector<double> v;
    for (const auto& run : r.runs)
      if (run.algorithm == s.algorithm) v.push_back(run.nash_conv);
    std::sort(v.begin(), v.end());
    for (std::size_t k = 0; k < v.size(); ++k) {
      p.x.push_back(static_cast<double>(k + 1));
      p.y.push_back(v[k]);
    }
    dist.series.push_back(std::move(p));
  }

  PlotFigure curves;
  curves.title = "Distance of the learned start-state Q to the exact Nash Q (" + scenario + ")";
  curves.xlabel = "steps";
  curves.ylabel = "max |Q - Q*| at the start state";
  int color = 1;
  for (const auto& s : r.algorithms) add_band_curve(curves, s.algorithm, s.steps, s.sup_norm_curve, color++);

  return {{prefix + "_equilibrium_share", std::move(share)},
          {prefix + "_nash_conv", std::move(conv)},
          {prefix + "_nash_conv_distribution", std::move(dist)},
          {prefix + "_sup_norm", std::move(curves)}};
}

}  // namespace nashgrid
