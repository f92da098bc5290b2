// The files a training run writes (`nashgrid train --out DIR`): episodes.csv (one row per
// episode), checkpoints.csv (the metrics every K steps), summary.json (the start state's
// learned Q as analyze lays it out, q[r][c][player], the learned stage policy there and
// NashConv) and q.json (every learned table). Numbers are printed in the shortest form that
// reads back to the same double, so equal runs give byte-identical files.
#pragma once

#include <filesystem>
#include <string>

#include "nashgrid/core/atomic_file.h"
#include "nashgrid/experiment/training.h"

namespace nashgrid {

std::string episodes_csv(const TrainingResult& result);
// The same text in pieces of about 1 MiB, each handed to `write` (for a file).
void write_episodes_csv(const TrainingResult& result, const PieceWriter& write);
std::string checkpoints_csv(const TrainingResult& result, int num_players);
std::string summary_json(const StochasticGame& game, const TrainingResult& result,
                         const std::string& scenario);
std::string q_json(const StochasticGame& game, const TrainingResult& result);

// Writes the four files into dir, each atomically.
void write_training_outputs(const std::filesystem::path& dir, const StochasticGame& game,
                            const TrainingResult& result, const std::string& scenario);

// The one-line summary `train` prints.
std::string training_summary_line(const StochasticGame& game, const TrainingResult& result);

// Shortest round-trip text of a double ("nan" for NaN), as in every CSV here.
std::string number_text(double v);

}  // namespace nashgrid
