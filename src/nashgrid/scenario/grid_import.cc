#include "nashgrid/scenario/grid_import.h"

#include <algorithm>

namespace nashgrid {

SourceLocation TextOrigin::at(int row, int col) const {
  if (!exact) return {file, line, column, field};
  return {file, line + row, column + col, field};
}

int ImportedGrid::cell_at(int x, int y) const {
  if (x < 0 || y < 0 || x >= width || y >= height) return Topology::kNone;
  return index[static_cast<std::size_t>(y) * width + x];
}

std::string grid_label(int x, int y) { return "x" + std::to_string(x) + "y" + std::to_string(y); }

ImportedGrid make_imported_grid(const std::vector<std::vector<GridSymbol>>& rows) {
  ImportedGrid g;
  g.height = static_cast<int>(rows.size());
  g.width = rows.empty() ? 0 : static_cast<int>(rows[0].size());
  g.index.assign(static_cast<std::size_t>(g.width) * g.height, Topology::kNone);
  // The loader numbers drawn cells from the bottom row up, left to right; imported maps too.
  for (int y = g.height - 1; y >= 0; --y) {
    for (int x = 0; x < g.width; ++x) {
      GridSymbol s = rows[y][x];
      if (s == GridSymbol::kNone) continue;
      Cell c;
      c.label = grid_label(x, y);
      c.coord = {x, y, 0};
      c.blocked = s == GridSymbol::kObstacle;
      g.index[static_cast<std::size_t>(y) * g.width + x] = static_cast<int>(g.cells.size());
      g.cells.push_back(std::move(c));
    }
  }
  return g;
}

std::vector<std::string_view> split_lines(std::string_view text) {
  std::vector<std::string_view> lines;
  std::size_t start = 0;
  while (start < text.size()) {
    std::size_t end = text.find('\n', start);
    if (end == std::string_view::npos) end = text.size();
    std::string_view line = text.substr(start, end - start);
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    lines.push_back(line);
    start = end + 1;
  }
  return lines;
}

}  // namespace nashgrid
