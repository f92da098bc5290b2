// Sections 5-7 of the reproduction report: Nash-Q on Scenario I (Fig. 7, Fig. 8, convergence
// to Table 1's equilibria) and the future work the paper lists (Scenario II learned, the other
// algorithms compared on both scenarios and on Hu & Wellman's grid games).
#include <fmt/format.h>

#include "nashgrid/core/error.h"
#include "nashgrid/experiment/experiments.h"
#include "nashgrid/experiment/result_files.h"
#include "nashgrid/game/compile.h"
#include "nashgrid/learning/learning_rate.h"
#include "nashgrid/report/figures.h"
#include "nashgrid/report/reproduction_context.h"
#include "nashgrid/scenario/loader.h"

namespace nashgrid {

namespace {

using json = nlohmann::ordered_json;

// How much learning each part does; `quick` is what the tests run.
struct Budget {
  std::int64_t path_episodes;  // Fig. 7: episodes per run
  std::int64_t q_steps;        // Fig. 8 and convergence: steps per run
  std::int64_t compare_steps;  // comparison: steps per run
  int compare_seeds;
  std::int64_t nashq_steps;  // Nash-Q's convergence budget on every two-robot built-in
  int nashq_seeds;
};

Budget budget(const ReproductionContext& ctx) {
  if (ctx.options.quick) return {100, 20000, 5000, std::min(ctx.seeds, 2), 20000, std::min(ctx.seeds, 2)};
  return {500, 200000, 50000, std::min(ctx.seeds, 10), 200000, std::min(ctx.seeds, 10)};
}

// The learning rate at which Nash-Q converges on every two-robot built-in within the budget
// above (measured: docs/learning.md, "A budget that converges"): Even-Dar & Mansour's
// polynomial rate 1 / n^0.7, which forgets early, all-ties Q values faster than 1 / n.
const char* kConvergingRate = "poly:1,0.7";

void settings(ExperimentSettings& s, const ReproductionContext& ctx, std::uint64_t salt) {
  s.seeds = ctx.seeds;
  s.seed = Rng::derive_seed(ctx.options.seed, salt);
  s.jobs = ctx.options.jobs;
  s.show_progress = ctx.options.progress;
  s.base.max_episode_steps = 10000;
}

std::string share_text(int k, int n, const ShareInterval& w) {
  return fmt::format("{} of {} ({:.0f}% [{:.0f}%, {:.0f}%])", k, n, 100 * w.share, 100 * w.low, 100 * w.high);
}

void comparison_rows(HtmlTable& t, const ComparisonResult& r, const std::string& scenario) {
  for (const auto& a : r.algorithms)
    t.rows.push_back(
        {HtmlCell::row_header(scenario),
         {a.algorithm},
         {share_text(a.converged, a.runs, a.converged_share)},
         {fmt::format("{:.4g} [{:.4g}, {:.4g}]", a.nash_conv.mean, a.nash_conv.low, a.nash_conv.high)},
         {share_text(a.matched, a.runs, a.share)},
         {fmt::format("{} of {}", a.matched_any, a.runs)},
         {fmt::format("{:.4g}", a.sup_norm.mean)},
         {fmt::format("{:.3g}", a.path_length.mean)}});
}

json comparison_json(const ComparisonResult& r) {
  json j = json::array();
  for (const auto& a : r.algorithms)
    j.push_back({{"algorithm", a.algorithm},
                 {"runs", a.runs},
                 {"nash_conv_tolerance", a.nash_conv_tolerance},
                 {"converged", a.converged},
                 {"converged_share", a.converged_share.share},
                 {"converged_share_ci95", {a.converged_share.low, a.converged_share.high}},
                 {"matched", a.matched},
                 {"share", a.share.share},
                 {"matched_any", a.matched_any},
                 {"nash_conv_mean", a.nash_conv.mean},
                 {"nash_conv_ci95_bootstrap", {a.nash_conv.low, a.nash_conv.high}},
                 {"sup_norm_mean", a.sup_norm.mean},
                 {"path_length_mean", a.path_length.mean}});
  return j;
}

HtmlTable comparison_table(const std::string& id, const std::string& caption, double tolerance) {
  HtmlTable t;
  t.id = id;
  t.caption = caption;
  t.header = {"scenario",
              "algorithm",
              fmt::format("seeds at NashConv <= {} (95% Wilson)", tolerance),
              "NashConv (mean, 95% bootstrap)",
              "seeds at the selected start-state equilibrium (95% Wilson)",
              "at any equilibrium found",
              "max |Q - Q*| at the start",
              "mean path length"};
  return t;
}

void figures_7_8(ReproductionContext& ctx, const StochasticGame& g1, const Budget& b) {
  ctx.html.begin_section("figures-7-8", "Nash-Q on Scenario I: path length (Fig. 7) and average Q (Fig. 8)");
  ctx.html.paragraph(
      "Nash-Q (Hu & Wellman 2003) with Lemke-Howson from label 0 for every stage game, learning rate "
      "1/n(s,a), "
      "Q initialised to 0, and the paper's multi-player epsilon-greedy rule, where epsilon is the "
      "probability "
      "of exploiting (0 = explore only, 1 = exploit only). The robots learn from scratch, as in the paper: "
      "they "
      "do not know where their goals are.");
  PathLengthConfig pc;
  settings(pc, ctx, 7);
  pc.base.episodes = b.path_episodes;
  ctx.log << "reproduce: Fig. 7 (" << pc.seeds << " seeds x " << pc.exploit_probs.size() << " settings)\n";
  auto pl = run_path_length_experiment(g1, pc);
  ctx.data_file("fig7_path_length_runs.csv", pl.runs_csv);
  ctx.data_file("fig7_path_length_summary.csv", pl.summary_csv);
  ctx.data_file("fig7_path_length_histogram.csv", pl.histogram_csv);
  HtmlTable t;
  t.id = "fig7-table";
  t.caption =
      fmt::format("Mean path length per setting ({} seeds, {} episodes each)", pc.seeds, b.path_episodes);
  t.header = {"exploit probability", "mean path length", "95% interval", "episodes",
              "cut at the cap",      "geometric fit p"};
  json j7 = json::array();
  for (const auto& st : pl.settings) {
    t.rows.push_back({{number_text(st.exploit_prob)},
                      {fmt::format("{:.3f}", st.mean.mean)},
                      {fmt::format("[{:.3f}, {:.3f}]", st.mean.low, st.mean.high)},
                      {std::to_string(st.episodes)},
                      {std::to_string(st.truncated)},
                      {fmt::format("{:.4f}", st.geometric_p)}});
    j7.push_back({{"exploit_prob", st.exploit_prob},
                  {"mean", st.mean.mean},
                  {"low", st.mean.low},
                  {"high", st.mean.high},
                  {"geometric_p", st.geometric_p}});
  }
  ctx.html.table(t);
  for (const auto& st : pl.settings)
    if (st.episodes == 0)
      ctx.html.paragraph(fmt::format(
          "With exploit probability {} no episode ended within the cap of {} steps: every Q starts at 0, so "
          "every stage game is all ties, Lemke-Howson from label 0 picks the same pure profile each time, "
          "and "
          "exploitation alone never tries another move. The paper reports the shortest paths for pure "
          "exploitation; from a zero-initialised Q table that cannot happen without some exploration or a "
          "random tie-break.",
          number_text(st.exploit_prob), pc.base.max_episode_steps));
  ctx.figure(path_length_figure(pl, "paper-1", "nashq"), "fig7_path_length",
             "Fig. 7 recomputed: mean path length against the probability of exploiting");
  ctx.figure(path_length_histogram_figure(pl, "paper-1"), "fig7_histogram",
             "Path lengths and the geometric distribution fitted to them (the paper says they follow one)");
  ctx.numbers["figure_7"] = j7;

  QAverageConfig qc;
  settings(qc, ctx, 8);
  qc.base.steps = b.q_steps;
  qc.base.metrics_every = std::max<std::int64_t>(1, b.q_steps / 50);
  ctx.log << "reproduce: Fig. 8 (" << qc.seeds << " seeds x " << qc.exploit_probs.size() << " settings)\n";
  auto qa = run_q_average_experiment(g1, qc);
  ctx.data_file("fig8_q_average_runs.csv", qa.runs_csv);
  ctx.data_file("fig8_q_average_summary.csv", qa.summary_csv);
  ctx.figure(
      q_average_figure(qa, "paper-1", 0), "fig8_q_average_start",
      "Fig. 8 recomputed: robot 1's average Q over the start state's joint actions, against steps, with "
      "the exact Nash Q's average");
  ctx.figure(q_average_figure(qa, "paper-1", 1), "fig8_q_average_visited",
             "The same average over every visited entry");
  json j8 = json::array();
  for (const auto& c : qa.curves)
    if (!c.steps.empty())
      j8.push_back({{"exploit_prob", c.exploit_prob},
                    {"steps", c.steps.back()},
                    {"avg_q_start_robot1", c.start[0].back().mean}});
  ctx.numbers["figure_8"] = {{"curves", j8}, {"exact_avg_q_start", qa.exact_avg_q_start}};
}

void convergence(ReproductionContext& ctx, const StochasticGame& g1, const Budget& b) {
  ctx.html.begin_section("convergence", "Convergence to the equilibria of Table 1");
  ConvergenceConfig cc;
  settings(cc, ctx, 9);
  cc.base.steps = b.q_steps;
  cc.base.metrics_every = std::max<std::int64_t>(1, b.q_steps / 50);
  cc.base.exploit_prob = 0.5;
  ctx.log << "reproduce: convergence on paper-1 (" << cc.seeds << " seeds)\n";
  auto r = run_convergence_experiment(g1, cc);
  ctx.data_file("convergence_paper-1_runs.csv", r.runs_csv);
  ctx.data_file("convergence_paper-1_summary.csv", r.summary_csv);
  ctx.html.paragraph(fmt::format(
      "{} Nash-Q runs of {} steps each (exploit probability 0.5). A run counts as converged when its learned "
      "start-state stage policy is an equilibrium of the exact Nash Q table at the start (largest regret at "
      "most "
      "1% of that table's payoff range): the paper reports that, when it converges, it always gives one of "
      "Table 1's seven equilibria.",
      cc.seeds, b.q_steps));
  HtmlTable t = comparison_table("convergence-table", "Convergence on Scenario I", cc.nash_conv_tolerance);
  comparison_rows(t, r, "paper-1");
  ctx.html.table(t);
  for (const auto& nf : comparison_figures(r, "paper-1", "convergence_paper-1"))
    if (nf.stem.find("sup_norm") != std::string::npos)
      ctx.figure(nf.figure, nf.stem, "Distance of the learned start-state Q to the exact Nash Q of Table 1");
  ctx.numbers["convergence"] = comparison_json(r);
}

// Nash-Q with a budget and a learning rate at which it converges (NashConv within the stated
// tolerance in at least 90% of seeds) on every two-robot built-in, beside the paper's 1/n rate
// with the same budget.
void nashq_budget(ReproductionContext& ctx, const Budget& b) {
  ctx.html.begin_section("nashq-budget", "Nash-Q until it converges: a budget and a learning rate");
  const double tol = ExperimentSettings{}.nash_conv_tolerance;
  const LearningRate chosen = LearningRate::parse(kConvergingRate), paper{};
  ctx.html.paragraph(fmt::format(
      "Headline: the share of seeds whose learned stationary profile has NashConv at most {} (the sum over "
      "robots of what a best response gains; 0 exactly at an equilibrium), whichever equilibrium a run "
      "reaches. Beside it, the share whose start-state policy is the equilibrium the exact analysis selects "
      "(rule first:0), and the share at any equilibrium the analysis finds. Each run: {} steps, exploit "
      "probability 0.5, Lemke-Howson from label 0; learning rate {} (chosen by measurement: "
      "docs/learning.md, \"A budget that converges\") beside the paper's 1/n(s,a) ({}). Intervals: Wilson "
      "for shares, percentile bootstrap for the NashConv mean.",
      tol, b.nashq_steps, kConvergingRate, paper.name()));
  HtmlTable t = comparison_table(
      "nashq-budget-table",
      fmt::format("Nash-Q on every two-robot built-in ({} seeds x {} steps)", b.nashq_seeds, b.nashq_steps),
      tol);
  t.header.insert(t.header.begin() + 2, "learning rate");
  json j = json::object();
  std::vector<std::string> short_of;
  int salt = 0;
  for (const std::string name : {"paper-1", "paper-2", "hu-wellman-gg1", "hu-wellman-gg2"}) {
    StochasticGame g = compile(load_scenario(name));
    for (int which = 0; which < 2; ++which) {
      const LearningRate& rate = which == 0 ? chosen : paper;
      // The chosen rate as written (LearningRate::name() prints 0.7 as its nearest double).
      const std::string rate_name = which == 0 ? kConvergingRate : paper.name();
      ConvergenceConfig cc;
      settings(cc, ctx, 40 + salt++);
      cc.seeds = b.nashq_seeds;
      cc.base.steps = b.nashq_steps;
      cc.base.metrics_every = std::max<std::int64_t>(1, b.nashq_steps / 20);
      cc.base.exploit_prob = 0.5;
      cc.base.learner.alpha = rate;
      ctx.log << "reproduce: Nash-Q budget on " << name << " with alpha " << rate_name << "\n";
      auto r = run_convergence_experiment(g, cc);
      ctx.data_file("nashq_budget_" + name + "_" + rate_name + "_runs.csv", r.runs_csv);
      const std::size_t first = t.rows.size();
      comparison_rows(t, r, name);
      for (std::size_t k = first; k < t.rows.size(); ++k)
        t.rows[k].insert(t.rows[k].begin() + 2, {rate_name});
      j[name][rate_name] = comparison_json(r);
      if (which == 0)
        for (const auto& a : r.algorithms)
          if (10 * a.converged < 9 * a.runs) short_of.push_back(name);
    }
  }
  ctx.html.table(t);
  ctx.html.paragraph(
      short_of.empty()
          ? fmt::format("With {} and {} steps, Nash-Q reaches NashConv <= {} in at least 90% of the "
                        "seeds on every two-robot built-in.",
                        kConvergingRate, b.nashq_steps, tol)
          : fmt::format("With {} and {} steps, fewer than 90% of the seeds reach NashConv <= {} on: "
                        "{}{}.",
                        kConvergingRate, b.nashq_steps, tol, fmt::join(short_of, ", "),
                        ctx.options.quick ? " (a quick run: the budget is cut)" : ""));
  j["rate"] = kConvergingRate;
  j["steps"] = b.nashq_steps;
  j["seeds"] = b.nashq_seeds;
  j["tolerance"] = tol;
  j["short_of_90_percent"] = short_of;
  ctx.numbers["nashq_budget"] = j;
}

void future_work(ReproductionContext& ctx, const Budget& b) {
  ctx.html.begin_section("future-work",
                         "Future work, done: Scenario II learned, and the algorithms compared");
  ctx.html.paragraph(
      "The paper's conclusion asks for Scenario II to be simulated and for other MARL algorithms to be "
      "compared. "
      "Below, every algorithm learns each built-in scenario from scratch with the same budget; NashConv is "
      "the "
      "sum over robots of what a best response to the learned stationary profile gains (0 for an "
      "equilibrium).");
  HtmlTable t = comparison_table("compare-table",
                                 fmt::format("All algorithms ({} seeds x {} steps each, exploit "
                                             "probability 0.5)",
                                             b.compare_seeds, b.compare_steps),
                                 ExperimentSettings{}.nash_conv_tolerance);
  json j = json::object();
  std::vector<std::string> failures;
  for (const std::string name : {"paper-1", "paper-2", "hu-wellman-gg1", "hu-wellman-gg2"}) {
    StochasticGame g = compile(load_scenario(name));
    // One algorithm at a time, so that one that cannot run is reported, not fatal.
    ComparisonResult all;
    for (Algorithm algo : CompareConfig{}.algorithms) {
      CompareConfig cc;
      settings(cc, ctx, 10 + j.size());
      cc.algorithms = {algo};
      cc.seeds = b.compare_seeds;
      cc.base.steps = b.compare_steps;
      cc.base.metrics_every = std::max<std::int64_t>(1, b.compare_steps / 20);
      cc.base.exploit_prob = 0.5;
      ctx.log << "reproduce: " << algorithm_name(algo) << " on " << name << "\n";
      try {
        auto r = run_compare_experiment(g, cc);
        ctx.data_file("compare_" + name + "_" + algorithm_name(algo) + "_runs.csv", r.runs_csv);
        ctx.data_file("compare_" + name + "_" + algorithm_name(algo) + "_summary.csv", r.summary_csv);
        all.runs.insert(all.runs.end(), r.runs.begin(), r.runs.end());
        all.algorithms.insert(all.algorithms.end(), r.algorithms.begin(), r.algorithms.end());
      } catch (const Error& e) {
        failures.push_back(algorithm_name(algo) + " on " + name + ": " + e.what());
        ctx.log << "reproduce: warning: " << failures.back() << "\n";
      }
    }
    comparison_rows(t, all, name);
    j[name] = comparison_json(all);
    for (const auto& nf : comparison_figures(all, name, "compare_" + name))
      if (nf.stem.find("equilibrium_share") != std::string::npos)
        ctx.figure(nf.figure, nf.stem, "Share of seeds at an exact start-state equilibrium, " + name);
  }
  for (const auto& f : failures) ctx.html.paragraph("Could not run: " + f);
  ctx.html.table(t);
  ctx.numbers["compare"] = j;
}

}  // namespace

void write_learning_sections(ReproductionContext& ctx) {
  const Budget b = budget(ctx);
  StochasticGame g1 = compile(load_scenario("paper-1"));
  figures_7_8(ctx, g1, b);
  convergence(ctx, g1, b);
  nashq_budget(ctx, b);
  future_work(ctx, b);
  ctx.numbers["learning_budget"] = {{"path_episodes", b.path_episodes}, {"q_steps", b.q_steps},
                                    {"compare_steps", b.compare_steps}, {"compare_seeds", b.compare_seeds},
                                    {"nashq_steps", b.nashq_steps},     {"nashq_seeds", b.nashq_seeds},
                                    {"nashq_rate", kConvergingRate}};
}

}  // namespace nashgrid
