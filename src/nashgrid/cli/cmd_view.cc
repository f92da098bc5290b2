// `nashgrid view NAME|FILE`: one self-contained HTML page that draws the map and plays the
// equilibrium path (from the start or from any placement the user drags the robots to) and
// recorded episodes, with each state's Nash Q table beside the map; optionally an animated
// SVG and a PNG strip of one path or episode. The page is viewer/page.h's.
#include <fmt/format.h>

#include <iostream>
#include <memory>

#include "nashgrid/analysis/nash_value_iteration.h"
#include "nashgrid/analysis/stage_table.h"
#include "nashgrid/cli/command.h"
#include "nashgrid/cli/scenario_args.h"
#include "nashgrid/core/atomic_file.h"
#include "nashgrid/core/error.h"
#include "nashgrid/game/compile.h"
#include "nashgrid/report/plot.h"
#include "nashgrid/viewer/animation.h"
#include "nashgrid/viewer/page.h"
#include "nashgrid/viewer/view_data.h"

namespace nashgrid::cli {
namespace {

struct ViewArgs {
  ScenarioArgs scenario;
  std::string equilibrium = "first:0";
  std::string episodes, learned, out = "view.html", svg, png, play = "start";
  std::vector<std::string> states;
  std::int64_t max_states = ViewLimits{}.max_states, max_tables = ViewLimits{}.max_tables;
  int frames = 12;
  double seconds = 0.8;
};

// The steps --svg and --png show: "start" (the equilibrium path from the start), a state's
// label (the path from there) or "episode:K" (the K-th episode of --episodes, from 0).
RecordedEpisode chosen_play(const ViewArgs& a, const StochasticGame& g, const Certificate* cert,
                            const std::vector<RecordedEpisode>& episodes) {
  if (a.play.rfind("episode:", 0) == 0) {
    std::size_t k = 0;
    try {
      k = std::stoul(a.play.substr(8));
    } catch (const std::exception&) {
      throw InputError({"", 0, 0, "--play"}, "write episode:K with K a number");
    }
    if (k >= episodes.size())
      throw InputError({"", 0, 0, "--play"},
                       fmt::format("there are {} episodes in --episodes", episodes.size()));
    return episodes[k];
  }
  if (!cert)
    throw InputError({"", 0, 0, "--play"}, "an equilibrium path needs --equilibrium other than none");
  StateId s = g.start_state();
  if (a.play != "start") {
    auto found = g.find_state_by_label(a.play);
    if (!found) throw InputError({"", 0, 0, "--play"}, "no such state: " + a.play);
    s = *found;
  }
  RecordedEpisode e;
  e.source = "equilibrium path";
  e.start = s;
  for (const auto& step : equilibrium_path(g, cert->policy, s)) {
    if (step.joint < 0) break;
    auto ts = g.transitions(step.state, step.joint);
    int best = 0;
    for (std::size_t k = 1; k < ts.size(); ++k)
      if (g.outcome_kind(ts[k].kind).prob_exact > g.outcome_kind(ts[best].kind).prob_exact)
        best = static_cast<int>(k);
    e.steps.push_back({step.state, step.joint, best});
  }
  return e;
}

void run_view(const ViewArgs& a) {
  Scenario sc = load_from_args(a.scenario);
  StochasticGame g = compile(sc);
  ViewInput in;
  in.scenario = &sc;
  in.game = &g;
  std::unique_ptr<Certificate> cert;
  if (a.equilibrium != "none") {
    SelectionRule rule = parse_option("--equilibrium", [&] { return SelectionRule::parse(a.equilibrium); });
    NashValueIterationOptions vo;
    vo.selection = rule;
    NashValueIterationResult vi = nash_value_iteration(g, vo);
    if (!vi.converged)
      std::cerr << "nashgrid: warning: Nash value iteration did not converge (residual " << vi.residual
                << "); the page shows its last profile\n";
    cert = std::make_unique<Certificate>(certify(g, vi.policy));
    in.certificate = cert.get();
    in.rule = rule.name();
  }
  if (!a.episodes.empty()) in.episodes = read_episodes(g, a.episodes);
  if (!a.learned.empty()) {
    if (!cert) throw InputError({"", 0, 0, "--learned"}, "comparing with the exact Q needs an equilibrium");
    read_learned_q(g, a.learned, in.learned_q, in.learned_known, in.learned_name);
  }
  for (const auto& label : a.states) {
    auto s = g.find_state_by_label(label);
    if (!s)
      throw InputError({"", 0, 0, "--state"},
                       "no such state: " + label + " (the robots' cell labels, robot 1 first)");
    in.extra_states.push_back(*s);
  }
  ViewLimits limits;
  limits.max_states = a.max_states;
  limits.max_tables = a.max_tables;
  auto data = view_data(in, limits);
  write_file_atomically(a.out, view_page(sc, g, data));
  std::cerr << "nashgrid: wrote " << a.out << " (" << data["embedded"]["note"].get<std::string>() << ")\n";
  if (!a.svg.empty() || !a.png.empty()) {
    RecordedEpisode e = chosen_play(a, g, cert.get(), in.episodes);
    if (!a.svg.empty()) {
      write_file_atomically(a.svg, animated_svg(sc, g, e, a.seconds));
      std::cerr << "nashgrid: wrote " << a.svg << " (" << e.steps.size() << " steps, animated)\n";
    }
    if (!a.png.empty()) {
      Scene strip = frame_strip(sc, g, e, a.frames);
      PlotOutcome out = render_gnuplot_png(gnuplot_scene_script(strip, "figure.png"), a.png);
      if (!out.rendered) throw IoError(out.message);
      std::cerr << "nashgrid: wrote " << a.png << "\n";
    }
  }
}

const bool registered = register_command(45, "view", [](CLI::App& app) {
  auto* cmd = app.add_subcommand("view",
                                 "Write an HTML page that plays equilibrium paths and recorded episodes on "
                                 "the map (offline, no network)");
  auto a = std::make_shared<ViewArgs>();
  add_scenario_args(cmd, a->scenario);
  cmd->add_option(
         "--equilibrium", a->equilibrium,
         "stage-equilibrium selection rule (first[:K], welfare, maxmin, own:P, random:SEED), or none")
      ->capture_default_str();
  cmd->add_option("--episodes", a->episodes, "JSON Lines of episodes (train/simulate --record-episodes)");
  cmd->add_option("--learned", a->learned, "q.json of a train run: its Q tables beside the exact ones");
  cmd->add_option("--state", a->states, "also carry this state and its equilibrium path (8,5); repeatable")
      ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll);
  cmd->add_option("--out", a->out, "the page to write (atomically)")->capture_default_str();
  cmd->add_option("--svg", a->svg, "also write an animated SVG (no script) of --play");
  cmd->add_option("--png", a->png, "also write a PNG strip of --play's frames (gnuplot)");
  cmd->add_option("--play", a->play, "what --svg and --png show: start, a state (8,5), or episode:K")
      ->capture_default_str();
  cmd->add_option("--frames", a->frames, "at most this many frames in the PNG strip")
      ->check(CLI::Range(1, 200))
      ->capture_default_str();
  cmd->add_option("--seconds-per-step", a->seconds, "pace of the animated SVG")
      ->check(CLI::Range(0.05, 60.0))
      ->capture_default_str();
  cmd->add_option("--max-states", a->max_states, "carry every state up to this many, else the reachable ones")
      ->check(CLI::Range(1, 100000000))
      ->capture_default_str();
  cmd->add_option("--max-tables", a->max_tables, "Nash Q tables for at most this many states")
      ->check(CLI::Range(0, 100000000))
      ->capture_default_str();
  cmd->callback([a] { run_view(*a); });
});

}  // namespace
}  // namespace nashgrid::cli
