// The data a viewer page carries (JSON inside the page, read by viewer.js): the map, the
// embedded states (all of them for small games, else the ones the page can reach: the start,
// the recorded episodes, the states asked for, and the equilibrium paths from them), the
// equilibrium play at each (the most probable joint action and its outcomes, with
// collisions, failed moves and contests marked), Nash Q tables with every stage equilibrium,
// the learned Q beside them, and the episodes. Keys: docs/viewer.md.
#pragma once

#include <cstdint>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "nashgrid/analysis/certificate.h"
#include "nashgrid/experiment/episode_log.h"
#include "nashgrid/game/stochastic_game.h"
#include "nashgrid/scenario/scenario.h"
#include "nashgrid/viewer/map_drawing.h"

namespace nashgrid {

struct ViewLimits {
  // Every state is embedded when the game has at most this many; otherwise those reachable
  // in the page, up to this many.
  std::int64_t max_states = 5000;
  // Nash Q tables (with all stage equilibria) for at most this many states.
  std::int64_t max_tables = 1000;
  int max_path = 64;  // equilibrium paths stop after this many steps (as analyze's)
};

struct ViewInput {
  const Scenario* scenario = nullptr;
  const StochasticGame* game = nullptr;
  const Certificate* certificate = nullptr;  // null: no equilibrium ("--equilibrium none")
  std::string rule;                          // the selection rule, for the page's text
  std::vector<RecordedEpisode> episodes;
  // Learned Q tables, q[(joint_offset(s) + joint) * n + p] (a train run's q.json, read by
  // read_learned_q), empty when there are none; `learned_name` says whose they are.
  std::vector<double> learned_q;
  std::vector<char> learned_known;  // per state: the file had a table for it
  std::string learned_name;
  std::vector<StateId> extra_states;  // states the user asked for (--state)
};

nlohmann::ordered_json view_data(const ViewInput& input, const ViewLimits& limits = {});

// Reads the q.json written by `train --out` (states by label, q[a_1][a_2]...[player]);
// throws InputError naming the file and field when it does not fit the game.
void read_learned_q(const StochasticGame& game, const std::string& file, std::vector<double>& q,
                    std::vector<char>& known, std::string& algorithm);

}  // namespace nashgrid
