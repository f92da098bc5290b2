// nashgrid train: one learning run on a scenario, with the paper's metrics, result files and
// exact checkpoint / resume.
#include <csignal>
#include <filesystem>
#include <iostream>

#include "nashgrid/cli/command.h"
#include "nashgrid/cli/learning_args.h"
#include "nashgrid/cli/scenario_args.h"
#include "nashgrid/core/atomic_file.h"
#include "nashgrid/core/error.h"
#include "nashgrid/core/interrupt.h"
#include "nashgrid/experiment/batch.h"
#include "nashgrid/experiment/checkpoint_files.h"
#include "nashgrid/experiment/episode_log.h"
#include "nashgrid/experiment/progress.h"
#include "nashgrid/experiment/result_files.h"

namespace nashgrid::cli {
namespace {

struct TrainArgs {
  ScenarioArgs scenario;
  LearningArgs learning;
  double exploit_prob = 0.5;
  std::string out, resume, checkpoint_every;
  std::int64_t record = 0;
  std::string record_file;
};

void run_train(const TrainArgs& a) {
  const StochasticGame game = compile_from_args(a.scenario);
  TrainingConfig config = training_config(a.learning, "100000");
  config.exploit_prob = a.exploit_prob;
  config.seed = run_seed(a.learning.seed, 0);
  std::int64_t every = a.checkpoint_every.empty() ? 0 : parse_count(a.checkpoint_every, "--checkpoint-every");
  std::filesystem::path out = a.out.empty() ? a.resume : a.out;
  if (every > 0 && out.empty())
    throw InputError({"", 0, 0, "--checkpoint-every"}, "needs --out DIR (the checkpoint is kept there)");

  std::unique_ptr<ExactReference> exact;
  try {
    exact =
        std::make_unique<ExactReference>(exact_reference(game, config.learner.selection, a.learning.eq_tol));
    if (!exact->note.empty()) std::cerr << "nashgrid: note: " << exact->note << "\n";
  } catch (const SolverError& e) {
    std::cerr << "nashgrid: warning: no exact reference (" << e.what()
              << "); sup-norm and equilibrium match left out\n";
  }
  TrainingRun run(game, config, exact.get());
  // Episodes of a resumed run are recorded from the resume on (they are not in checkpoints).
  EpisodeLog log(game, a.record, EpisodeLog::Keep::kLast,
                 "train " + a.learning.algo + " seed " + std::to_string(a.learning.seed));
  if (a.record > 0)
    run.observe_steps([&log](StateId s, int joint, int outcome, bool over, bool truncated) {
      log.step(s, joint, outcome);
      if (over) log.end_episode(truncated);
    });
  // Temporaries that a killed run left beside its files (a checkpoint is megabytes).
  if (!out.empty() && std::filesystem::is_directory(out)) remove_stale_temporaries(out);
  // From here on a signal stops the run cleanly (the loop below looks at it before the first
  // step). Installed before the restore: reading a checkpoint of a long run takes seconds, and
  // a SIGINT sent meanwhile to a background run (where the shell ignores it) was lost.
  install_interrupt_handlers();
  CheckpointFiles checkpoint(out);
  if (!a.resume.empty()) checkpoint.restore(run);
  const std::int64_t total = config.steps > 0 ? config.steps : config.episodes;
  ProgressBar bar("train " + a.learning.algo, total, !a.learning.quiet && ProgressBar::stderr_is_terminal());
  if (config.steps > 0) bar.add(run.steps_done());
  const std::int64_t chunk = every > 0 ? every : (1 << 14);
  while (!run.done()) {
    if (const int sig = interrupt_signal()) {
      bar.finish();
      std::string msg = std::string(sig == SIGINT ? "interrupted (SIGINT)" : "terminated (SIGTERM)") +
                        " after " + std::to_string(run.steps_done()) + " steps";
      if (!out.empty()) {
        checkpoint.save(run);
        msg += "; checkpoint written to " + checkpoint.state_path().string() +
               "; continue with the same command and --resume " + out.string();
      } else {
        msg += "; nothing saved (give --out DIR to keep a checkpoint on interruption)";
      }
      throw Interrupted(sig, msg);
    }
    // Checkpoints fall on multiples of `every` steps, so an interrupted and a resumed run
    // write the same ones.
    std::int64_t step = every > 0 ? every - run.steps_done() % every : chunk;
    std::int64_t n = run.advance(std::min<std::int64_t>(step, 1 << 14));
    if (config.steps > 0) bar.add(n);
    // Written and flushed on a thread of its own while the run goes on (its bytes are taken
    // now); a failure is reported at the next save or below.
    if (every > 0 && run.steps_done() % every == 0 && !run.done()) checkpoint.save_in_background(run);
  }
  checkpoint.wait();
  bar.finish();
  TrainingResult result = run.finish();
  if (!out.empty()) {
    write_training_outputs(out, game, result, a.scenario.scenario);
    checkpoint.remove();  // the run is complete
  }
  if (a.record > 0) {
    std::filesystem::path file =
        !a.record_file.empty()
            ? std::filesystem::path(a.record_file)
            : (out.empty() ? std::filesystem::path("episodes.jsonl") : out / "episodes.jsonl");
    write_file_atomically(file, log.jsonl(a.scenario.scenario));
    std::cerr << "nashgrid: " << log.recorded() << " episodes recorded in " << file.string() << "\n";
  }
  std::cout << training_summary_line(game, result);
}

const bool registered = register_command(60, "train", [](CLI::App& app) {
  auto* cmd = app.add_subcommand("train", "learn a scenario with Nash-Q or a baseline algorithm (self-play)");
  auto args = std::make_shared<TrainArgs>();
  add_scenario_args(cmd, args->scenario);
  add_learning_args(cmd, args->learning, "100000");
  cmd->add_option("--exploit-prob", args->exploit_prob, kExploitProbHelp)->capture_default_str();
  cmd->add_option("--out", args->out,
                  "write episodes.csv, checkpoints.csv, summary.json and q.json into DIR (atomically)");
  cmd->add_option("--checkpoint-every", args->checkpoint_every,
                  "save the full run state to DIR/checkpoint.ckpt every N steps (needs --out)");
  cmd->add_option("--resume", args->resume,
                  "continue the interrupted run whose checkpoint is in DIR (give the same options)");
  cmd->add_option("--record-episodes", args->record,
                  "write the last N finished episodes, step by step, as JSON Lines (for nashgrid view)")
      ->check(CLI::Range(0, 100000000));
  cmd->add_option(
      "--record-file", args->record_file,
      "where --record-episodes writes (default DIR/episodes.jsonl with --out, else episodes.jsonl)");
  cmd->callback([args] { run_train(*args); });
});

}  // namespace
}  // namespace nashgrid::cli
