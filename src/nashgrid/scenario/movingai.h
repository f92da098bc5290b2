// The Moving AI benchmark formats (N. Sturtevant, "Benchmarks for Grid-Based Pathfinding",
// IEEE TCIAIG 4(2), 2012; the MAPF benchmarks of Stern et al., SoCS 2019, use the same files):
// .map grids and .scen lists of start/goal problems on them. What each map character becomes
// is in docs/scenarios.md ("Maps from other tools").
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "nashgrid/scenario/grid_import.h"

namespace nashgrid {

// Reads a .map: the header lines "type octile", "height H", "width W", "map", then H rows of
// W characters. '.', 'G' and 'S' are free cells; 'T' and 'W' obstacles; '@' and 'O' no cell.
// Throws InputError naming the line and column of the first problem.
ImportedGrid read_movingai_map(std::string_view text, const TextOrigin& origin);

// One problem (line) of a .scen file. Coordinates are x = column, y = row from the top, from 0.
struct ScenProblem {
  int bucket = 0;
  std::string map;  // the map's file name as the .scen gives it
  int width = 0;
  int height = 0;
  int start_x = 0, start_y = 0, goal_x = 0, goal_y = 0;
  std::string optimal_length;  // as written
  SourceLocation size_where, start_where, goal_where;
};

// Reads "version 1" and then the first `count` problems (all of them when count < 0). Fields
// are tab-separated: bucket, map, width, height, start x, start y, goal x, goal y, optimal
// length. Throws InputError at the offending field, or when fewer than `count` problems follow.
std::vector<ScenProblem> read_movingai_scen(std::string_view text, const TextOrigin& origin, int count);

// Checks a problem against the map it is used on (size, starts and goals on free cells);
// returns {start cell, goal cell}. Throws InputError at the problem's fields.
std::pair<int, int> place_scen_problem(const ScenProblem& p, const Topology& topology, int width, int height);

// `nashgrid import-scen`: a scenario file (YAML text) for the first `count` problems of the
// .scen file at `scen_path` on the map at `map_path` (empty: the map the .scen names, in the
// .scen's folder). The file names the map relative to `out_dir` (where it will be written),
// gives one robot per problem (labels as grid_label()), the MAPF conventions (a Stay action;
// the game ends when every robot is on its goal) and `diagonals` as given. Everything is
// checked first, with errors at the line and field of the .scen or .map file.
std::string import_movingai_scen(const std::string& scen_path, int count, const std::string& map_path,
                                 const std::string& out_dir, bool diagonals);

}  // namespace nashgrid
