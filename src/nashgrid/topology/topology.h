// Cells and moves of a robot map: square grids (4 or 8 neighbours), flat-topped hexagonal
// grids (N S NE NW SE SW), voxel grids (Up Down Left Right Forth Back) and general graphs with
// labelled moves. Cells carry the user's labels and drawing coordinates; blocked cells
// (obstacles) are kept so maps can be drawn, but no move ever enters them.
#pragma once

#include <array>
#include <optional>
#include <string>
#include <vector>

namespace nashgrid {

enum class TopologyKind { kSquare, kHex, kVoxel, kGraph };

struct Cell {
  std::string label;           // the user's name of the cell ("8", "7", "a")
  std::array<int, 3> coord{};  // drawing coordinates; meaning depends on the kind (see below)
  bool blocked = false;        // an obstacle: part of the drawing, never occupied
};

// Coordinates by kind:
//  square: (column, row, 0), row 0 at the top of the drawing, column 0 at the left;
//  hex:    doubled coordinates (column, row, 0) with column + row even, row 0 at the top, so
//          N = (0, -2), S = (0, +2), NE = (+1, -1), SE = (+1, +1), NW = (-1, -1), SW = (-1, +1);
//  voxel:  (x, y, z) with x growing to the Right, y growing Forth, z growing Up;
//  graph:  whatever the user gave (default (index, 0, 0)).
class Topology {
 public:
  static constexpr int kNone = -1;

  TopologyKind kind() const { return kind_; }
  const std::vector<std::string>& move_names() const { return move_names_; }
  int num_moves() const { return static_cast<int>(move_names_.size()); }
  int num_cells() const { return static_cast<int>(cells_.size()); }
  const Cell& cell(int c) const { return cells_[c]; }
  const std::vector<Cell>& cells() const { return cells_; }

  // The cell reached from `c` by move `m`, or kNone when the move leaves the map or enters an
  // obstacle.
  int neighbour(int c, int m) const {
    int t = next_[static_cast<std::size_t>(c) * move_names_.size() + m];
    return t == kNone || cells_[t].blocked ? kNone : t;
  }
  std::optional<int> find_cell(const std::string& label) const;
  std::optional<int> find_move(const std::string& name) const;
  // Cells reachable from `from` through unblocked cells (ignoring other robots).
  std::vector<bool> reachable_from(int from) const;

  void set_blocked(int c, bool blocked) { cells_[c].blocked = blocked; }

  // Square cells at coordinates (column, row); moves Up, Down, Left, Right and, with
  // `diagonals`, UpLeft, UpRight, DownLeft, DownRight. Positions with no cell are off the map.
  static Topology square(std::vector<Cell> cells, bool diagonals);
  // Flat-topped hexagons in doubled coordinates; moves N, S, NE, NW, SE, SW.
  static Topology hex(std::vector<Cell> cells);
  // Voxels with coordinates (x, y, z); moves Up, Down, Left, Right, Forth, Back.
  static Topology voxel(std::vector<Cell> cells);
  // A general graph: next[c][m] is the cell reached from c by move m, or kNone.
  static Topology graph(std::vector<Cell> cells, std::vector<std::string> moves,
                        const std::vector<std::vector<int>>& next);

 private:
  static Topology by_offsets(TopologyKind kind, std::vector<Cell> cells, std::vector<std::string> moves,
                             const std::vector<std::array<int, 3>>& offsets);

  TopologyKind kind_ = TopologyKind::kGraph;
  std::vector<std::string> move_names_;
  std::vector<Cell> cells_;
  std::vector<int> next_;  // [cell * moves + move]
};

std::string to_string(TopologyKind kind);

}  // namespace nashgrid
