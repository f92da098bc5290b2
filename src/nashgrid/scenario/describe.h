// Scenarios in words and pictures for the terminal (`nashgrid show`) and the report: the map
// drawn with the user's cell labels and the robots' starts and goals, and the rules in plain
// sentences.
#pragma once

#include <string>

#include "nashgrid/scenario/scenario.h"

namespace nashgrid {

// The map as text: square and hex maps as in their YAML drawing, voxel maps floor by floor
// (top floor first, each seen from above with Forth at the top), graphs as adjacency lists.
// Each cell shows its label; "S1" marks robot 1's start, "G1" its goals; '#' an obstacle.
// Square maps too wide for that (imported benchmark maps) are drawn one character a cell, as
// map_legend() says.
std::string draw_map(const Scenario& scenario);
// What the characters of draw_map() mean, for a heading.
std::string map_legend(const Scenario& scenario);

// Robots, rules, rewards, discount, parameters, barriers and overrides, one item a line.
std::string describe_rules(const Scenario& scenario);

}  // namespace nashgrid
