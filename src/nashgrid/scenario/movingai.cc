#include "nashgrid/scenario/movingai.h"

#include <charconv>
#include <filesystem>
#include <optional>

#include "nashgrid/core/atomic_file.h"
#include "nashgrid/scenario/loader.h"

namespace nashgrid {

namespace {

// Header values and .scen fields are small non-negative integers.
std::optional<int> whole_number(std::string_view t) {
  int v = 0;
  auto [end, ec] = std::from_chars(t.data(), t.data() + t.size(), v);
  if (ec != std::errc() || end != t.data() + t.size() || v < 0) return std::nullopt;
  return v;
}

bool blank(std::string_view line) { return line.find_first_not_of(" \t") == std::string_view::npos; }

// Far above any published benchmark map (the largest are a few thousand cells a side); keeps a
// typo in the header from asking for an absurd grid.
constexpr int kMaxSide = 1 << 14;

}  // namespace

ImportedGrid read_movingai_map(std::string_view text, const TextOrigin& origin) {
  auto lines = split_lines(text);
  auto fail = [&](int row, int col, const std::string& what) -> void {
    throw InputError(origin.at(row, col), what);
  };
  int height = -1, width = -1;
  bool typed = false;
  int row = 0;
  for (;; ++row) {
    if (row >= static_cast<int>(lines.size()))
      fail(row > 0 ? row - 1 : 0, 0, "Moving AI map: the header ends without the line 'map'");
    std::string_view line = lines[row];
    if (line == "map") break;
    auto space = line.find(' ');
    std::string_view key = line.substr(0, space);
    std::string_view value = space == std::string_view::npos ? std::string_view() : line.substr(space + 1);
    int vcol = static_cast<int>(space == std::string_view::npos ? line.size() : space + 1);
    if (key == "type") {
      if (typed) fail(row, 0, "Moving AI map: 'type' is given twice");
      if (value != "octile")
        fail(row, vcol,
             "Moving AI map: unknown map type '" + std::string(value) + "' (expected 'type octile')");
      typed = true;
    } else if (key == "height" || key == "width") {
      int& v = key == "height" ? height : width;
      if (v >= 0) fail(row, 0, "Moving AI map: '" + std::string(key) + "' is given twice");
      auto n = whole_number(value);
      if (!n || *n < 1 || *n > kMaxSide)
        fail(row, vcol,
             "Moving AI map: " + std::string(key) + " must be a whole number from 1 to " +
                 std::to_string(kMaxSide) + ", not '" + std::string(value) + "'");
      v = *n;
    } else {
      fail(row, 0,
           "Moving AI map: expected the header lines 'type octile', 'height H', 'width W' and 'map', not '" +
               std::string(line.substr(0, 40)) + "'");
    }
  }
  if (!typed) fail(row, 0, "Moving AI map: the header has no line 'type octile'");
  if (height < 0) fail(row, 0, "Moving AI map: the header has no line 'height H'");
  if (width < 0) fail(row, 0, "Moving AI map: the header has no line 'width W'");
  const int first = row + 1;
  std::vector<std::vector<GridSymbol>> rows;
  rows.reserve(static_cast<std::size_t>(height));
  for (int y = 0; y < height; ++y) {
    int r = first + y;
    if (r >= static_cast<int>(lines.size()))
      fail(static_cast<int>(lines.size()) - 1, 0,
           "Moving AI map: the header says height " + std::to_string(height) + " but only " +
               std::to_string(y) + " rows follow");
    std::string_view line = lines[r];
    if (static_cast<int>(line.size()) != width)
      fail(r, std::min(static_cast<int>(line.size()), width),
           "Moving AI map: row " + std::to_string(y) + " has " + std::to_string(line.size()) +
               " characters, the header says width " + std::to_string(width));
    std::vector<GridSymbol> out(static_cast<std::size_t>(width));
    for (int x = 0; x < width; ++x) {
      switch (line[x]) {
        case '.':
        case 'G':
        case 'S':
          out[x] = GridSymbol::kFree;
          break;
        case 'T':
        case 'W':
          out[x] = GridSymbol::kObstacle;
          break;
        case '@':
        case 'O':
          out[x] = GridSymbol::kNone;
          break;
        default:
          fail(r, x,
               "Moving AI map: unknown character '" + std::string(1, line[x]) +
                   "' (expected . G S for free cells, T W for obstacles, @ O for out of bounds)");
      }
    }
    rows.push_back(std::move(out));
  }
  for (int r = first + height; r < static_cast<int>(lines.size()); ++r)
    if (!blank(lines[r]))
      fail(r, 0, "Moving AI map: more rows than the header's height " + std::to_string(height));
  return make_imported_grid(rows);
}

std::vector<ScenProblem> read_movingai_scen(std::string_view text, const TextOrigin& origin, int count) {
  auto lines = split_lines(text);
  auto fail = [&](int row, int col, const std::string& what) -> void {
    throw InputError(origin.at(row, col), what);
  };
  if (lines.empty() || (lines[0] != "version 1" && lines[0] != "version 1.0"))
    fail(0, 0, "Moving AI scenario: the first line must be 'version 1'");
  std::vector<ScenProblem> out;
  for (int r = 1; r < static_cast<int>(lines.size()) && (count < 0 || static_cast<int>(out.size()) < count);
       ++r) {
    std::string_view line = lines[r];
    if (blank(line)) continue;
    // Tab-separated; the map's name may hold spaces.
    std::vector<std::string_view> fields;
    std::vector<int> cols;
    std::size_t start = 0;
    while (true) {
      std::size_t tab = line.find('\t', start);
      fields.push_back(
          line.substr(start, tab == std::string_view::npos ? std::string_view::npos : tab - start));
      cols.push_back(static_cast<int>(start));
      if (tab == std::string_view::npos) break;
      start = tab + 1;
    }
    if (fields.size() != 9)
      fail(r, 0,
           "Moving AI scenario: expected 9 tab-separated fields (bucket, map, width, height, start x, start "
           "y, "
           "goal x, goal y, optimal length), found " +
               std::to_string(fields.size()));
    static const char* kNames[] = {"bucket",  "map",     "width",  "height",
                                   "start x", "start y", "goal x", "goal y"};
    int v[8] = {};
    for (int f : {0, 2, 3, 4, 5, 6, 7}) {
      auto n = whole_number(fields[f]);
      if (!n)
        fail(r, cols[f],
             "Moving AI scenario: " + std::string(kNames[f]) + " must be a whole number, not '" +
                 std::string(fields[f]) + "'");
      v[f] = *n;
    }
    ScenProblem p;
    p.bucket = v[0];
    p.map = std::string(fields[1]);
    p.width = v[2];
    p.height = v[3];
    p.start_x = v[4];
    p.start_y = v[5];
    p.goal_x = v[6];
    p.goal_y = v[7];
    p.optimal_length = std::string(fields[8]);
    p.size_where = origin.at(r, cols[2]);
    p.start_where = origin.at(r, cols[4]);
    p.goal_where = origin.at(r, cols[6]);
    out.push_back(std::move(p));
  }
  if (count >= 0 && static_cast<int>(out.size()) < count)
    fail(static_cast<int>(lines.size()) - 1, 0,
         "Moving AI scenario: " + std::to_string(count) + " problems asked for, the file has " +
             std::to_string(out.size()));
  return out;
}

std::pair<int, int> place_scen_problem(const ScenProblem& p, const Topology& topology, int width,
                                       int height) {
  if (p.width != width || p.height != height)
    throw InputError(p.size_where, "Moving AI scenario: the problem is for a " + std::to_string(p.width) +
                                       "x" + std::to_string(p.height) + " map, the map is " +
                                       std::to_string(width) + "x" + std::to_string(height));
  auto find = [&](int x, int y, const SourceLocation& where, const char* what) {
    for (int c = 0; c < topology.num_cells(); ++c) {
      const Cell& cell = topology.cell(c);
      if (cell.coord[0] == x && cell.coord[1] == y) {
        if (cell.blocked)
          throw InputError(where, std::string("Moving AI scenario: the ") + what + " x " + std::to_string(x) +
                                      ", y " + std::to_string(y) + " is an obstacle");
        return c;
      }
    }
    throw InputError(where, std::string("Moving AI scenario: the ") + what + " x " + std::to_string(x) +
                                ", y " + std::to_string(y) + " is not a cell of the map (out of bounds)");
  };
  return {find(p.start_x, p.start_y, p.start_where, "start"), find(p.goal_x, p.goal_y, p.goal_where, "goal")};
}

std::string import_movingai_scen(const std::string& scen_path, int count, const std::string& map_path,
                                 const std::string& out_dir, bool diagonals) {
  namespace fs = std::filesystem;
  auto quoted = [](const std::string& s) {
    std::string q = "\"";
    for (char c : s) {
      if (c == '"' || c == '\\') q += '\\';
      q += c;
    }
    return q + "\"";
  };
  std::error_code ec;
  if (!fs::is_regular_file(scen_path, ec)) throw InputError({scen_path, 0, 0, ""}, "no such .scen file");
  std::string scen_text = read_file(scen_path);
  auto problems = read_movingai_scen(scen_text, {scen_path, 1, 1, "", true}, count);
  fs::path map = map_path;
  if (map.empty()) map = fs::path(scen_path).parent_path() / problems.front().map;
  if (!fs::is_regular_file(map, ec))
    throw InputError(map_path.empty() ? problems.front().size_where : SourceLocation{map_path, 0, 0, "--map"},
                     "no such map file: " + map.string() + (map_path.empty() ? " (give it with --map)" : ""));
  const std::string rules = "rules: {stay_action: true, end: all}\n";
  const std::string topology = std::string("topology: {type: square, movingai: ") +
                               quoted(fs::absolute(map).string()) +
                               ", diagonals: " + (diagonals ? "true" : "false") + "}\n";
  // Load it once through the .scen itself, so every mistake is reported in the .scen or .map.
  load_scenario_text(topology + rules +
                         "robots: {movingai_scen: " + quoted(fs::absolute(scen_path).string()) +
                         ", count: " + std::to_string(count) + "}\n",
                     "<import-scen>");
  const fs::path base = out_dir.empty() ? fs::current_path() : fs::absolute(out_dir);
  const std::string map_ref = fs::absolute(map).lexically_proximate(base).generic_string();
  const std::string source = fs::path(scen_path).filename().string();
  std::string name = fs::path(scen_path).stem().string() + "-" + std::to_string(count);
  std::string y = "# The first " + std::to_string(problems.size()) + " problems of " + source +
                  " (nashgrid import-scen).\n"
                  "# Cells are labelled x<column>y<row>, row 0 at the top, as in the .scen file.\n";
  y += "name: " + quoted(name) + "\n";
  y += "description: " + quoted(std::to_string(problems.size()) + " robots from " + source) + "\n";
  y += "topology: {type: square, movingai: " + quoted(map_ref) +
       ", diagonals: " + (diagonals ? "true" : "false") + "}\n";
  y += "# MAPF conventions: robots may wait, and the game ends when every robot is on its goal.\n" + rules;
  y += "robots:\n";
  for (const auto& p : problems)
    y += "  - {start: " + grid_label(p.start_x, p.start_y) + ", goals: " + grid_label(p.goal_x, p.goal_y) +
         "}  # bucket " + std::to_string(p.bucket) + ", optimal length " + p.optimal_length + "\n";
  return y;
}

}  // namespace nashgrid
