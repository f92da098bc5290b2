#include "nashgrid/topology/topology.h"

#include <algorithm>
#include <deque>
#include <map>

#include "nashgrid/core/error.h"

namespace nashgrid {

std::string to_string(TopologyKind kind) {
  switch (kind) {
    case TopologyKind::kSquare:
      return "square";
    case TopologyKind::kHex:
      return "hex";
    case TopologyKind::kVoxel:
      return "voxel";
    case TopologyKind::kGraph:
      return "graph";
  }
  return "?";
}

std::optional<int> Topology::find_cell(const std::string& label) const {
  for (int c = 0; c < num_cells(); ++c)
    if (cells_[c].label == label) return c;
  return std::nullopt;
}

std::optional<int> Topology::find_move(const std::string& name) const {
  for (int m = 0; m < num_moves(); ++m)
    if (move_names_[m] == name) return m;
  return std::nullopt;
}

std::vector<bool> Topology::reachable_from(int from) const {
  std::vector<bool> seen(cells_.size(), false);
  if (cells_[from].blocked) return seen;
  std::deque<int> queue{from};
  seen[from] = true;
  while (!queue.empty()) {
    int c = queue.front();
    queue.pop_front();
    for (int m = 0; m < num_moves(); ++m) {
      int t = neighbour(c, m);
      if (t != kNone && !seen[t]) {
        seen[t] = true;
        queue.push_back(t);
      }
    }
  }
  return seen;
}

Topology Topology::by_offsets(TopologyKind kind, std::vector<Cell> cells, std::vector<std::string> moves,
                              const std::vector<std::array<int, 3>>& offsets) {
  Topology t;
  t.kind_ = kind;
  t.move_names_ = std::move(moves);
  t.cells_ = std::move(cells);
  std::map<std::array<int, 3>, int> at;
  for (int c = 0; c < t.num_cells(); ++c) {
    if (!at.emplace(t.cells_[c].coord, c).second)
      throw ModelError("topology: two cells share the coordinates of cell '" + t.cells_[c].label + "'");
  }
  t.next_.assign(t.cells_.size() * t.move_names_.size(), kNone);
  for (int c = 0; c < t.num_cells(); ++c) {
    for (std::size_t m = 0; m < offsets.size(); ++m) {
      std::array<int, 3> p = t.cells_[c].coord;
      for (int k = 0; k < 3; ++k) p[k] += offsets[m][k];
      auto it = at.find(p);
      if (it != at.end()) t.next_[static_cast<std::size_t>(c) * offsets.size() + m] = it->second;
    }
  }
  return t;
}

Topology Topology::square(std::vector<Cell> cells, bool diagonals) {
  // Rows grow downwards in the drawing, so Up is row - 1.
  std::vector<std::string> moves{"Up", "Down", "Left", "Right"};
  std::vector<std::array<int, 3>> offsets{{0, -1, 0}, {0, 1, 0}, {-1, 0, 0}, {1, 0, 0}};
  if (diagonals) {
    moves.insert(moves.end(), {"UpLeft", "UpRight", "DownLeft", "DownRight"});
    offsets.insert(offsets.end(), {{-1, -1, 0}, {1, -1, 0}, {-1, 1, 0}, {1, 1, 0}});
  }
  return by_offsets(TopologyKind::kSquare, std::move(cells), moves, offsets);
}

Topology Topology::hex(std::vector<Cell> cells) {
  for (const auto& c : cells)
    if ((c.coord[0] + c.coord[1]) % 2 != 0)
      throw ModelError("topology: hex cell '" + c.label + "' has odd doubled coordinates");
  return by_offsets(TopologyKind::kHex, std::move(cells), {"N", "S", "NE", "NW", "SE", "SW"},
                    {{0, -2, 0}, {0, 2, 0}, {1, -1, 0}, {-1, -1, 0}, {1, 1, 0}, {-1, 1, 0}});
}

Topology Topology::voxel(std::vector<Cell> cells) {
  return by_offsets(TopologyKind::kVoxel, std::move(cells), {"Up", "Down", "Left", "Right", "Forth", "Back"},
                    {{0, 0, 1}, {0, 0, -1}, {-1, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, -1, 0}});
}

Topology Topology::graph(std::vector<Cell> cells, std::vector<std::string> moves,
                         const std::vector<std::vector<int>>& next) {
  Topology t;
  t.kind_ = TopologyKind::kGraph;
  t.move_names_ = std::move(moves);
  t.cells_ = std::move(cells);
  if (next.size() != t.cells_.size()) throw ModelError("topology: one move row per cell expected");
  t.next_.assign(t.cells_.size() * t.move_names_.size(), kNone);
  for (std::size_t c = 0; c < next.size(); ++c) {
    if (next[c].size() != t.move_names_.size()) throw ModelError("topology: one entry per move expected");
    for (std::size_t m = 0; m < next[c].size(); ++m) {
      int to = next[c][m];
      if (to != kNone && (to < 0 || to >= t.num_cells()))
        throw ModelError("topology: move target out of range");
      t.next_[c * t.move_names_.size() + m] = to;
    }
  }
  return t;
}

}  // namespace nashgrid
