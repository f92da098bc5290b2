#include "nashgrid/scenario/letter_grid.h"

#include <array>
#include <optional>

namespace nashgrid {

ImportedGrid read_letter_grid(std::string_view text, LetterGridFormat format, const TextOrigin& origin) {
  const bool pogema = format == LetterGridFormat::kPogema;
  const std::string what = pogema ? "POGEMA map" : "OpenSpiel pathfinding grid";
  const char wall = pogema ? '#' : '*';
  auto fail = [&](int row, int col, const std::string& why) -> void {
    throw InputError(origin.at(row, col), what + ": " + why);
  };
  struct Token {
    int line, col;  // 0-based, in the text
    std::string_view chars;
  };
  // One row a line. POGEMA splits the text at any whitespace (so several rows may share a line,
  // and blank lines are nothing); OpenSpiel at newlines only, where a blank line would be a row.
  std::vector<Token> rows;
  auto lines = split_lines(text);
  for (int l = 0; l < static_cast<int>(lines.size()); ++l) {
    std::string_view line = lines[l];
    if (!pogema) {
      if (line.empty()) {
        bool trailing = true;
        for (int k = l + 1; k < static_cast<int>(lines.size()); ++k) trailing = trailing && lines[k].empty();
        if (!trailing) fail(l, 0, "an empty row (rows are separated by single newlines)");
        break;
      }
      rows.push_back({l, 0, line});
      continue;
    }
    std::size_t at = 0;
    while (at < line.size()) {
      at = line.find_first_not_of(" \t\f\v", at);
      if (at == std::string_view::npos) break;
      std::size_t end = line.find_first_of(" \t\f\v", at);
      if (end == std::string_view::npos) end = line.size();
      rows.push_back({l, static_cast<int>(at), line.substr(at, end - at)});
      at = end;
    }
  }
  if (rows.empty()) fail(0, 0, "the grid is empty");
  const std::size_t width = rows[0].chars.size();
  std::vector<std::vector<GridSymbol>> symbols;
  std::array<std::optional<std::pair<int, int>>, 26> starts, goals;  // (x, y) per letter
  std::array<SourceLocation, 26> start_where, goal_where;
  for (int y = 0; y < static_cast<int>(rows.size()); ++y) {
    const Token& t = rows[y];
    if (t.chars.size() != width)
      fail(t.line, t.col + static_cast<int>(std::min(width, t.chars.size())),
           "row " + std::to_string(y + 1) + " has " + std::to_string(t.chars.size()) + " cells, row 1 has " +
               std::to_string(width) + " (every row must be as long as the first)");
    std::vector<GridSymbol> row(width, GridSymbol::kFree);
    for (int x = 0; x < static_cast<int>(width); ++x) {
      char c = t.chars[x];
      if (c == wall) {
        row[x] = GridSymbol::kObstacle;
      } else if (c >= 'a' && c <= 'z') {
        auto& s = starts[c - 'a'];
        if (s) fail(t.line, t.col + x, std::string("the start '") + c + "' appears twice");
        s = std::pair{x, y};
        start_where[c - 'a'] = origin.at(t.line, t.col + x);
      } else if (c >= 'A' && c <= 'Z') {
        auto& g = goals[c - 'A'];
        if (g) fail(t.line, t.col + x, std::string("the goal '") + c + "' appears twice");
        g = std::pair{x, y};
        goal_where[c - 'A'] = origin.at(t.line, t.col + x);
      } else if (c != '.') {
        fail(t.line, t.col + x,
             std::string("unknown character '") + c + "' (expected '.' free, '" + wall +
                 "' wall, a-z starts, A-Z goals)");
      }
    }
    symbols.push_back(std::move(row));
  }
  ImportedGrid g = make_imported_grid(symbols);
  bool gap = false;
  for (int k = 0; k < 26; ++k) {
    const char lower = static_cast<char>('a' + k), upper = static_cast<char>('A' + k);
    if (starts[k].has_value() != goals[k].has_value()) {
      const auto& [x, y] = starts[k] ? *starts[k] : *goals[k];
      fail(rows[y].line, rows[y].col + x,
           starts[k] ? std::string("the start '") + lower + "' has no goal '" + upper + "'"
                     : std::string("the goal '") + upper + "' has no start '" + lower + "'");
    }
    if (!starts[k]) {
      gap = true;
      continue;
    }
    // OpenSpiel numbers its players by letter (a = 0), so they must not skip one.
    if (gap && !pogema) {
      const auto& [x, y] = *starts[k];
      fail(rows[y].line, rows[y].col + x,
           std::string("player '") + lower +
               "' without the players before it (letters start at 'a' and skip none)");
    }
    ImportedGrid::Placement p;
    p.start = g.cell_at(starts[k]->first, starts[k]->second);
    p.goal = g.cell_at(goals[k]->first, goals[k]->second);
    p.start_where = start_where[k];
    p.goal_where = goal_where[k];
    g.robots.push_back(p);
  }
  return g;
}

}  // namespace nashgrid
