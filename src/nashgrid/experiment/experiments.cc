#include "nashgrid/experiment/experiments.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <memory>

#include "nashgrid/core/error.h"
#include "nashgrid/core/random.h"
#include "nashgrid/experiment/result_files.h"

namespace nashgrid {

namespace {

std::vector<TrainingConfig> seeded_configs(const ExperimentSettings& s, const TrainingConfig& base) {
  if (s.seeds < 1) throw InputError({"", 0, 0, "--seeds"}, "need at least one seed");
  std::vector<TrainingConfig> out;
  for (int k = 0; k < s.seeds; ++k) {
    TrainingConfig c = base;
    c.seed = run_seed(s.seed, static_cast<std::uint64_t>(k));
    c.keep_tables = false;
    out.push_back(c);
  }
  return out;
}

// Every exploitation probability times every seed, in that order.
std::vector<TrainingConfig> configs_per_exploit_prob(const ExperimentSettings& s,
                                                     const std::vector<double>& probs) {
  std::vector<TrainingConfig> configs;
  for (double e : probs) {
    TrainingConfig base = s.base;
    base.exploit_prob = e;
    auto c = seeded_configs(s, base);
    configs.insert(configs.end(), c.begin(), c.end());
  }
  return configs;
}

std::vector<TrainingResult> run_all(const StochasticGame& game, const ExperimentSettings& s,
                                    const std::vector<TrainingConfig>& configs, const ExactReference* exact,
                                    const std::string& label) {
  std::int64_t total = 0;
  for (const auto& c : configs) total += planned_steps(c);
  ProgressBar bar(label, total, s.show_progress);
  auto results = run_batch(game, configs, exact, s.jobs, &bar);
  bar.finish();
  return results;
}

void check_probs(const std::vector<double>& probs) {
  if (probs.empty()) throw InputError({"", 0, 0, "--exploit-prob"}, "give at least one value");
  for (double e : probs)
    if (!(e >= 0 && e <= 1))
      throw InputError({"", 0, 0, "--exploit-prob"}, fmt::format("{} is not a probability in [0, 1]", e));
}

std::string t(double v) { return number_text(v); }

}  // namespace

PathLengthResult run_path_length_experiment(const StochasticGame& game, const PathLengthConfig& config) {
  check_probs(config.exploit_probs);
  auto results =
      run_all(game, config, configs_per_exploit_prob(config, config.exploit_probs), nullptr, "path-length");
  PathLengthResult out;
  out.runs_csv = "exploit_prob,seed_index,seed,episodes,completed,truncated,mean_length\n";
  out.summary_csv =
      "exploit_prob,runs,episodes,truncated,mean_length,ci95_low,ci95_high,sd_over_runs,pooled_mean,"
      "geometric_p\n";
  out.histogram_csv = "exploit_prob,length,count,share,geometric_share\n";
  for (std::size_t i = 0; i < config.exploit_probs.size(); ++i) {
    PathLengthSetting st;
    st.exploit_prob = config.exploit_probs[i];
    double pooled = 0;
    std::int64_t completed_all = 0;
    for (int k = 0; k < config.seeds; ++k) {
      const auto& r = results[i * config.seeds + k];
      double sum = 0;
      std::int64_t completed = 0;
      for (const auto& e : r.episodes) {
        if (e.truncated) continue;
        sum += static_cast<double>(e.length);
        ++completed;
        ++st.histogram[e.length];
      }
      const std::int64_t trunc = static_cast<std::int64_t>(r.episodes.size()) - completed;
      st.episodes += static_cast<std::int64_t>(r.episodes.size());
      st.truncated += trunc;
      pooled += sum;
      completed_all += completed;
      double m = completed ? sum / static_cast<double>(completed) : std::nan("");
      if (completed) st.run_means.push_back(m);
      out.runs_csv += fmt::format("{},{},{},{},{},{},{}\n", t(st.exploit_prob), k, r.config.seed,
                                  r.episodes.size(), completed, trunc, t(m));
    }
    st.mean = mean_interval95(st.run_means);
    st.pooled_mean = completed_all ? pooled / static_cast<double>(completed_all) : std::nan("");
    st.geometric_shift = st.histogram.empty() ? 1 : st.histogram.begin()->first;
    st.geometric_p = completed_all
                         ? geometric_mle(st.pooled_mean - static_cast<double>(st.geometric_shift - 1))
                         : std::nan("");
    out.summary_csv += fmt::format("{},{},{},{},{},{},{},{},{},{}\n", t(st.exploit_prob), config.seeds,
                                   st.episodes, st.truncated, t(st.mean.mean), t(st.mean.low),
                                   t(st.mean.high), t(st.mean.sd), t(st.pooled_mean), t(st.geometric_p));
    for (auto [len, count] : st.histogram)
      out.histogram_csv += fmt::format("{},{},{},{},{}\n", t(st.exploit_prob), len, count,
                                       t(static_cast<double>(count) / static_cast<double>(completed_all)),
                                       t(geometric_pmf(st.geometric_p, len - st.geometric_shift + 1)));
    out.settings.push_back(std::move(st));
  }
  return out;
}

QAverageResult run_q_average_experiment(const StochasticGame& game, const QAverageConfig& config) {
  check_probs(config.exploit_probs);
  if (config.base.steps <= 0)
    throw InputError({"", 0, 0, "--steps"},
                     "q-average needs --steps (all seeds must share the checkpoint steps)");
  std::unique_ptr<ExactReference> exact;
  QAverageResult out;
  const int n = game.num_players();
  try {
    exact = std::make_unique<ExactReference>(exact_reference(game, config.base.learner.selection));
    out.exact_avg_q_start.assign(n, 0.0);
    const std::size_t joints = exact->start_q.size() / n;
    for (std::size_t a = 0; a < joints; ++a)
      for (int p = 0; p < n; ++p)
        out.exact_avg_q_start[p] += exact->start_q[a * n + p] / static_cast<double>(joints);
  } catch (const SolverError&) {
    exact.reset();  // the curves do not need it; the figure then has no reference line
  }
  auto results =
      run_all(game, config, configs_per_exploit_prob(config, config.exploit_probs), nullptr, "q-average");
  out.runs_csv = "exploit_prob,seed_index,step,player,avg_q_start,avg_q_visited\n";
  out.summary_csv = "exploit_prob,step,player,measure,mean,ci95_low,ci95_high\n";
  for (std::size_t i = 0; i < config.exploit_probs.size(); ++i) {
    QAverageCurve curve;
    curve.exploit_prob = config.exploit_probs[i];
    const auto& first = results[i * config.seeds];
    for (const auto& c : first.checkpoints) curve.steps.push_back(c.step);
    const std::size_t m = curve.steps.size();
    curve.start.assign(n, std::vector<MeanInterval>(m));
    curve.visited.assign(n, std::vector<MeanInterval>(m));
    for (int k = 0; k < config.seeds; ++k) {
      const auto& r = results[i * config.seeds + k];
      for (const auto& c : r.checkpoints)
        for (int p = 0; p < n; ++p)
          out.runs_csv += fmt::format("{},{},{},{},{},{}\n", t(curve.exploit_prob), k, c.step, p + 1,
                                      t(c.avg_q_start[p]), t(c.avg_q_visited[p]));
    }
    for (std::size_t j = 0; j < m; ++j)
      for (int p = 0; p < n; ++p) {
        std::vector<double> xs, xv;
        for (int k = 0; k < config.seeds; ++k) {
          const auto& c = results[i * config.seeds + k].checkpoints[j];
          xs.push_back(c.avg_q_start[p]);
          xv.push_back(c.avg_q_visited[p]);
        }
        curve.start[p][j] = mean_interval95(xs);
        curve.visited[p][j] = mean_interval95(xv);
        for (auto [name, mi] :
             {std::pair{"start", curve.start[p][j]}, std::pair{"visited", curve.visited[p][j]}})
          out.summary_csv += fmt::format("{},{},{},{},{},{},{}\n", t(curve.exploit_prob), curve.steps[j],
                                         p + 1, name, t(mi.mean), t(mi.low), t(mi.high));
      }
    out.curves.push_back(std::move(curve));
  }
  return out;
}

namespace {

ComparisonResult compare_algorithms(const StochasticGame& game, const ExperimentSettings& settings,
                                    const std::vector<Algorithm>& algorithms, const std::string& label) {
  if (algorithms.empty()) throw InputError({"", 0, 0, "--algos"}, "give at least one algorithm");
  const ExactReference exact =
      exact_reference(game, settings.base.learner.selection, settings.relative_tolerance);
  std::vector<TrainingConfig> configs;
  for (auto a : algorithms) {
    TrainingConfig base = settings.base;
    base.learner.algorithm = a;
    auto c = seeded_configs(settings, base);
    configs.insert(configs.end(), c.begin(), c.end());
  }
  auto results = run_all(game, settings, configs, &exact, label);
  const int n = game.num_players();
  ComparisonResult out;
  out.runs_csv =
      "algorithm,exploit_prob,seed_index,seed,steps,episodes,equilibrium_match,sup_norm,nash_conv,mean_path_"
      "length";
  for (int p = 1; p <= n; ++p) out.runs_csv += fmt::format(",avg_q_start_{}", p);
  out.runs_csv += ",equilibrium_match_any,sup_norm_nearest,nash_conv_within_tolerance\n";
  out.summary_csv =
      "algorithm,runs,matched,share,share_ci95_low,share_ci95_high,nash_conv_mean,nash_conv_ci95_low,"
      "nash_conv_ci95_high,nash_conv_median,nash_conv_max,sup_norm_mean,sup_norm_ci95_low,sup_norm_ci95_high,"
      "path_length_mean,path_length_ci95_low,path_length_ci95_high,matched_any,nash_conv_tolerance,converged,"
      "converged_share,converged_ci95_low,converged_ci95_high\n";
  out.curves_csv = "algorithm,step,measure,mean,ci95_low,ci95_high\n";
  for (std::size_t i = 0; i < algorithms.size(); ++i) {
    AlgorithmSummary sum;
    sum.algorithm = algorithm_name(algorithms[i]);
    std::vector<double> nc, sn, pl;
    for (int k = 0; k < settings.seeds; ++k) {
      const auto& r = results[i * settings.seeds + k];
      RunOutcome o;
      o.algorithm = sum.algorithm;
      o.seed_index = k;
      o.seed = r.config.seed;
      o.equilibrium_match = r.final_metrics.equilibrium_match == 1;
      o.equilibrium_match_any = r.final_metrics.equilibrium_match_any == 1;
      o.sup_norm_nearest = r.final_metrics.sup_norm_nearest;
      o.sup_norm = r.final_metrics.sup_norm;
      o.nash_conv = r.nash_conv ? r.nash_conv->total : std::nan("");
      o.converged = o.nash_conv <= settings.nash_conv_tolerance;  // false for NaN
      const auto completed = completed_episodes(r);
      o.mean_path_length = completed.mean_length;
      o.avg_q_start = r.final_metrics.avg_q_start;
      o.steps = r.steps;
      o.episodes = static_cast<std::int64_t>(r.episodes.size());
      out.runs_csv += fmt::format("{},{},{},{},{},{},{},{},{},{}", o.algorithm, t(r.config.exploit_prob), k,
                                  o.seed, o.steps, o.episodes, o.equilibrium_match ? 1 : 0, t(o.sup_norm),
                                  t(o.nash_conv), t(o.mean_path_length));
      for (double v : o.avg_q_start) out.runs_csv += "," + t(v);
      out.runs_csv += fmt::format(",{},{},{}\n", o.equilibrium_match_any ? 1 : 0, t(o.sup_norm_nearest),
                                  o.converged ? 1 : 0);
      ++sum.runs;
      sum.matched += o.equilibrium_match ? 1 : 0;
      sum.matched_any += o.equilibrium_match_any ? 1 : 0;
      sum.converged += o.converged ? 1 : 0;
      nc.push_back(o.nash_conv);
      sn.push_back(o.sup_norm);
      if (completed.count) pl.push_back(o.mean_path_length);
      out.runs.push_back(std::move(o));
    }
    sum.share = wilson_interval95(sum.matched, sum.runs);
    sum.nash_conv_tolerance = settings.nash_conv_tolerance;
    sum.converged_share = wilson_interval95(sum.converged, sum.runs);
    // Resampled with a stream of the experiment's own seed: same seed, same interval.
    sum.nash_conv = bootstrap_mean_interval95(nc, Rng::derive_seed(settings.seed, 0xb0075 + i));
    sum.sup_norm = mean_interval95(sn);
    sum.path_length = mean_interval95(pl);
    std::vector<double> sorted = nc;
    std::sort(sorted.begin(), sorted.end());
    const std::size_t m = sorted.size();
    sum.nash_conv_median = m % 2 ? sorted[m / 2] : 0.5 * (sorted[m / 2 - 1] + sorted[m / 2]);
    sum.nash_conv_max = sorted.back();
    out.summary_csv += fmt::format(
        "{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{}\n", sum.algorithm, sum.runs,
        sum.matched, t(sum.share.share), t(sum.share.low), t(sum.share.high), t(sum.nash_conv.mean),
        t(sum.nash_conv.low), t(sum.nash_conv.high), t(sum.nash_conv_median), t(sum.nash_conv_max),
        t(sum.sup_norm.mean), t(sum.sup_norm.low), t(sum.sup_norm.high), t(sum.path_length.mean),
        t(sum.path_length.low), t(sum.path_length.high), sum.matched_any, t(sum.nash_conv_tolerance),
        sum.converged, t(sum.converged_share.share), t(sum.converged_share.low), t(sum.converged_share.high));
    // Curves: only over the checkpoints every seed has (all, for step-limited runs).
    std::size_t points = results[i * settings.seeds].checkpoints.size();
    for (int k = 1; k < settings.seeds; ++k)
      points = std::min(points, results[i * settings.seeds + k].checkpoints.size());
    for (std::size_t j = 0; j < points; ++j) {
      std::vector<double> xs;
      for (int k = 0; k < settings.seeds; ++k)
        xs.push_back(results[i * settings.seeds + k].checkpoints[j].sup_norm);
      sum.steps.push_back(results[i * settings.seeds].checkpoints[j].step);
      sum.sup_norm_curve.push_back(mean_interval95(xs));
      const auto& mi = sum.sup_norm_curve.back();
      out.curves_csv += fmt::format("{},{},sup_norm,{},{},{}\n", sum.algorithm, sum.steps.back(), t(mi.mean),
                                    t(mi.low), t(mi.high));
    }
    out.algorithms.push_back(std::move(sum));
  }
  return out;
}

}  // namespace

ComparisonResult run_convergence_experiment(const StochasticGame& game, const ConvergenceConfig& config) {
  return compare_algorithms(game, config, {config.base.learner.algorithm}, "convergence");
}

ComparisonResult run_compare_experiment(const StochasticGame& game, const CompareConfig& config) {
  return compare_algorithms(game, config, config.algorithms, "compare");
}

}  // namespace nashgrid
