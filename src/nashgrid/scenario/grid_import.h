// Square maps brought in from other tools' text formats (Moving AI benchmarks, OpenSpiel's
// pathfinding grids, POGEMA maps; see movingai.h and letter_grid.h): the shared result type,
// cell labels and where in the foreign text a character sits, for file:line:column errors.
// The formats and what each character becomes are documented in docs/scenarios.md.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "nashgrid/core/error.h"
#include "nashgrid/topology/topology.h"

namespace nashgrid {

// Where a foreign text starts: a file (line 1, column 1) or a block inside a YAML file (its
// first line, and one more than the indentation YAML stripped from every line). With `exact` false only the
// start is known (a quoted YAML string) and every error points there.
struct TextOrigin {
  std::string file;
  int line = 1;
  int column = 1;
  std::string field;
  bool exact = true;

  // The location of the character at 0-based (row, col) of the text.
  SourceLocation at(int row, int col) const;
};

// What one position of an imported grid is.
enum class GridSymbol {
  kNone,      // no cell (off the map)
  kFree,      // a cell robots may enter
  kObstacle,  // a cell drawn as an obstacle, never entered
};

// A square map read from a foreign format. Cells are in the loader's order (bottom row up,
// left to right) and labelled grid_label(x, y), x the column and y the row from the top, both
// from 0 (Moving AI's convention); Cell::coord is (x, y, 0).
struct ImportedGrid {
  struct Placement {
    int start = 0;                           // cell index
    int goal = 0;                            // cell index
    SourceLocation start_where, goal_where;  // of the letters
  };
  int width = 0;
  int height = 0;
  std::vector<Cell> cells;
  std::vector<Placement> robots;  // formats that place robots (letters), in robot order

  std::vector<int> index;  // [y * width + x] -> cell index or Topology::kNone

  // The cell at column x, row y, or Topology::kNone (no cell there, or outside the grid).
  int cell_at(int x, int y) const;
};

// "x3y7": the label of the cell at column 3, row 7 from the top.
std::string grid_label(int x, int y);

// Builds the cells of a grid from one symbol per position (rows top first, all of one width).
ImportedGrid make_imported_grid(const std::vector<std::vector<GridSymbol>>& rows);

// Lines of a text with "\r\n" or "\n" endings, the endings removed.
std::vector<std::string_view> split_lines(std::string_view text);

}  // namespace nashgrid
