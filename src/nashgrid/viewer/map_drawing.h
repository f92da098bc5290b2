// Where a map's cells go on a page: square cells, flat-topped hexagons (doubled
// coordinates), voxel floors side by side (lowest at the left, Forth up the page), graphs
// with their links; the scenes of the map (obstacles, goals, legend), of robots at a
// placement and of one step (the joint action as arrows, collisions and contests marked).
// The page, the animated SVG and the PNG strip are all drawn from these.
#pragma once

#include <span>
#include <string>
#include <vector>

#include "nashgrid/game/stochastic_game.h"
#include "nashgrid/scenario/scenario.h"
#include "nashgrid/viewer/scene.h"

namespace nashgrid {

struct MapLayout {
  double width = 0, height = 0;  // of the map, legend included
  double unit = 0;               // size of a cell (robots are drawn at 0.3 unit)
  std::vector<Point> centre;     // per cell
  std::vector<std::vector<Point>> outline;
  std::vector<std::pair<Point, std::string>> captions;  // "floor z = 0"
  std::vector<std::pair<int, int>> links;               // graphs: the moves, drawn as lines
  double legend_top = 0;
};

MapLayout map_layout(const Scenario& scenario);

// Distinct colours for up to 8 robots (Okabe and Ito's palette), then repeating.
std::string robot_colour(int robot);

// The map: cells with their labels, obstacles, each robot's goals (a ring in its colour) and
// a legend with the robots' names.
Scene map_scene(const Scenario& scenario, const MapLayout& layout);
// Where robot `robot` is drawn when the robots stand on `cells` (robots sharing a cell are
// set side by side).
Point robot_point(const MapLayout& layout, std::span<const int> cells, int robot);
Scene robots_scene(const Scenario& scenario, const MapLayout& layout, std::span<const int> cells);

// What happened in one step, for drawing and for the page: where each robot aimed, who
// bounced back (a collision), whose move failed at a barrier, and whether an outcome
// override (a contest, the paper's Scenario II) decided it.
struct StepMarks {
  std::vector<int> actions;  // per robot, index into scenario.action_names()
  std::vector<int> target;   // per robot, the cell it aimed at
  std::vector<int> next;     // per robot, where it ended
  std::vector<bool> bounced, failed;
  bool contest = false;
  int outcomes = 1;  // how many outcomes the joint action has (1: the step was not random)
};
StepMarks step_marks(const Scenario& scenario, const StochasticGame& game, StateId s, int joint, int outcome);
// Arrows from each robot to its target (dashed when it did not get there), a red ring on
// a robot that bounced, an orange diamond on a contested cell.
Scene step_scene(const MapLayout& layout, const StochasticGame& game, StateId s, const StepMarks& marks);

}  // namespace nashgrid
