#include "nashgrid/scenario/loader.h"

#include <yaml-cpp/eventhandler.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <optional>
#include <set>
#include <sstream>

#include "nashgrid/core/atomic_file.h"
#include "nashgrid/core/text.h"
#include "nashgrid/scenario/builtin.h"
#include "nashgrid/scenario/expression.h"
#include "nashgrid/scenario/letter_grid.h"
#include "nashgrid/scenario/movingai.h"

namespace nashgrid {

namespace {

// Hard limits that keep a typo from asking for an absurd model; compile() checks memory.
constexpr int kMaxRobots = 16;
constexpr int kMaxCells = 100000;
// Every number of a scenario (reward, probability, parameter, discount) at most this in
// magnitude: with the discount below 1 in double too, every value the double computations
// form stays below 1e100 / (1 - discount) < 1e117, far from overflow.
const Rational kMaxMagnitude = Rational(mpz_class("1" + std::string(100, '0')));

// Where the second YAML document of `text` starts, if it has one. Not YAML::LoadAll: yaml-cpp
// 0.7's loops for ever, allocating without bound, on a document that starts with ',' (",}"
// took 3.8 GB in 20 s; yaml-cpp issue 1040, found by fuzz/fuzz_scenario.cc): the events of at
// most two documents are read here, and the first is loaded with YAML::Load.
class DocumentCounter : public YAML::EventHandler {
 public:
  int documents = 0;
  std::optional<YAML::Mark> second;
  void OnDocumentStart(const YAML::Mark&) override { ++documents; }
  void OnDocumentEnd() override {}
  void OnNull(const YAML::Mark& m, YAML::anchor_t) override { node(m); }
  void OnAlias(const YAML::Mark& m, YAML::anchor_t) override { node(m); }
  void OnScalar(const YAML::Mark& m, const std::string&, YAML::anchor_t, const std::string&) override {
    node(m);
  }
  void OnSequenceStart(const YAML::Mark& m, const std::string&, YAML::anchor_t,
                       YAML::EmitterStyle::value) override {
    node(m);
  }
  void OnSequenceEnd() override {}
  void OnMapStart(const YAML::Mark& m, const std::string&, YAML::anchor_t,
                  YAML::EmitterStyle::value) override {
    node(m);
  }
  void OnMapEnd() override {}

 private:
  void node(const YAML::Mark& m) {
    if (documents == 2 && !second) second = m;
  }
};

std::optional<YAML::Mark> second_document(std::string_view text) {
  std::istringstream in{std::string(text)};
  YAML::Parser parser(in);
  DocumentCounter counter;
  if (!parser.HandleNextDocument(counter) || !parser.HandleNextDocument(counter)) return std::nullopt;
  return counter.second ? counter.second : YAML::Mark{};
}

class Loader {
 public:
  Loader(std::string source, const ParamOverrides& overrides)
      : source_(std::move(source)), overrides_(overrides) {}

  Scenario load(std::string_view text);

 private:
  SourceLocation at(const YAML::Node& n, const std::string& field) const {
    YAML::Mark m = n.Mark();
    SourceLocation w{source_, 0, 0, field};
    if (m.line >= 0) {
      w.line = m.line + 1;
      w.column = m.column + 1;
    }
    return w;
  }
  [[noreturn]] void fail(const YAML::Node& n, const std::string& field, const std::string& what) const {
    throw InputError(at(n, field), what);
  }

  void require_map(const YAML::Node& n, const std::string& field) const {
    if (!n.IsMap()) fail(n, field, "expected a mapping (key: value lines)");
  }
  void check_keys(const YAML::Node& n, const std::string& field,
                  std::initializer_list<const char*> allowed) const;
  std::string scalar(const YAML::Node& n, const std::string& field) const {
    if (!n.IsScalar()) fail(n, field, "expected a single value");
    return n.Scalar();
  }
  Rational number(const YAML::Node& n, const std::string& field) const;
  bool boolean(const YAML::Node& n, const std::string& field) const;
  int cell_ref(const YAML::Node& n, const std::string& field, bool allow_blocked = false) const;
  std::vector<YAML::Node> list_or_one(const YAML::Node& n, const std::string& field) const;

  void read_parameters(const YAML::Node& n);
  void read_topology(const YAML::Node& n);
  // The cells of a drawn map so far: labels are unique, each '#' an obstacle of its own.
  struct DrawnCells {
    std::vector<Cell> cells;
    std::set<std::string> labels;
    int obstacles = 0;
  };
  void add_cell(DrawnCells& drawn, const std::string& tok, std::array<int, 3> coord, const YAML::Node& where,
                const std::string& field) const;
  Topology imported_topology(const YAML::Node& n, const std::string& key);
  Topology drawn_topology(const YAML::Node& n, const std::string& type) const;
  Topology voxel_topology(const YAML::Node& n) const;
  Topology graph_topology(const YAML::Node& n) const;
  ImportedGrid import_grid(const YAML::Node& n, const std::string& key) const;
  std::string foreign_text(const YAML::Node& n, const std::string& field, TextOrigin& origin) const;
  void read_scen_robots(const YAML::Node& n);
  std::vector<std::vector<std::string>> read_grid(const YAML::Node& n, const std::string& field) const;
  void read_rules(const YAML::Node& n);
  Rewards read_rewards(const YAML::Node& n, const std::string& field, Rewards base) const;
  void read_robots(const YAML::Node& n);
  void read_barriers(const YAML::Node& n);
  void read_overrides(const YAML::Node& n);
  void read_contests(const YAML::Node& n);
  void validate(const YAML::Node& root);

  std::string source_;
  std::string_view text_;  // the YAML, for where inline foreign maps start
  const ParamOverrides& overrides_;
  // Imported maps: the grid's size, and robots placed by letters in the map.
  int grid_width_ = 0, grid_height_ = 0;
  std::vector<ImportedGrid::Placement> placed_robots_;
  // Where each robot's start and goals were given (YAML, a .scen line or a map letter).
  std::vector<SourceLocation> start_at_;
  std::vector<std::vector<SourceLocation>> goals_at_;
  std::map<std::string, Rational> names_;
  Rewards base_rewards_;
  Scenario sc_;
};

void Loader::check_keys(const YAML::Node& n, const std::string& field,
                        std::initializer_list<const char*> allowed) const {
  require_map(n, field);
  std::set<std::string> seen;
  for (auto it = n.begin(); it != n.end(); ++it) {
    std::string key = it->first.IsScalar() ? it->first.Scalar() : "?";
    if (!seen.insert(key).second)
      fail(it->first, field.empty() ? key : field + "." + key, "key '" + key + "' appears twice");
    bool ok = std::any_of(allowed.begin(), allowed.end(), [&](const char* a) { return key == a; });
    if (!ok) {
      std::string list;
      for (const char* a : allowed) list += (list.empty() ? "" : ", ") + std::string(a);
      fail(it->first, field.empty() ? key : field + "." + key,
           "unknown key '" + key + "' (expected one of: " + list + ")");
    }
  }
}

Rational Loader::number(const YAML::Node& n, const std::string& field) const {
  std::string text = scalar(n, field);
  SourceLocation w = at(n, field);
  // Quoted scalars start one column after their mark.
  if (n.Tag() == "!" && w.column > 0) w.column += 1;
  Rational v = evaluate_expression(text, names_, w);
  if (abs(v) > kMaxMagnitude)
    throw InputError(at(n, field), "the number " +
                                       std::string(text.size() > 40 ? text.substr(0, 40) + "..." : text) +
                                       " is too large (at most 1e100 in magnitude, so that the double "
                                       "computations stay finite)");
  return v;
}

bool Loader::boolean(const YAML::Node& n, const std::string& field) const {
  std::string t = scalar(n, field);
  if (t == "true" || t == "yes" || t == "on") return true;
  if (t == "false" || t == "no" || t == "off") return false;
  fail(n, field, "expected true or false, not '" + t + "'");
}

int Loader::cell_ref(const YAML::Node& n, const std::string& field, bool allow_blocked) const {
  std::string label = scalar(n, field);
  auto c = sc_.topology.find_cell(label);
  if (!c) fail(n, field, "no cell labelled '" + label + "' in the map");
  if (!allow_blocked && sc_.topology.cell(*c).blocked) fail(n, field, "cell '" + label + "' is an obstacle");
  return *c;
}

std::vector<YAML::Node> Loader::list_or_one(const YAML::Node& n, const std::string& field) const {
  std::vector<YAML::Node> out;
  if (n.IsSequence()) {
    for (const auto& e : n) out.push_back(e);
  } else if (n.IsScalar()) {
    out.push_back(n);
  } else {
    fail(n, field, "expected a value or a list of values");
  }
  return out;
}

void Loader::read_parameters(const YAML::Node& n) {
  require_map(n, "parameters");
  for (auto it = n.begin(); it != n.end(); ++it) {
    std::string name = scalar(it->first, "parameters");
    std::string field = "parameters." + name;
    bool ident = !name.empty() && (std::isalpha(static_cast<unsigned char>(name[0])) || name[0] == '_') &&
                 std::all_of(name.begin(), name.end(),
                             [](char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_'; });
    if (!ident) fail(it->first, field, "a parameter name is a letter followed by letters, digits or '_'");
    if (name == "discount") fail(it->first, field, "'discount' is reserved (it names the discount in --set)");
    if (names_.count(name)) fail(it->first, field, "parameter '" + name + "' is declared twice");
    Parameter p;
    p.name = name;
    p.expression = scalar(it->second, field);
    p.value = number(it->second, field);
    if (auto o = overrides_.find(name); o != overrides_.end()) {
      p.value = o->second;
      p.overridden = true;
    }
    names_[name] = p.value;
    sc_.parameters.push_back(p);
  }
}

// A drawn map: lines of whitespace-separated tokens. Returns tokens[row][column].
std::vector<std::vector<std::string>> Loader::read_grid(const YAML::Node& n, const std::string& field) const {
  std::string text = scalar(n, field);
  std::vector<std::vector<std::string>> rows;
  std::istringstream in(text);
  std::string line;
  while (std::getline(in, line)) {
    std::istringstream words(line);
    std::vector<std::string> row;
    std::string w;
    while (words >> w) row.push_back(w);
    if (!row.empty()) rows.push_back(row);
  }
  if (rows.empty()) fail(n, field, "the map is empty");
  return rows;
}

void Loader::read_topology(const YAML::Node& n) {
  check_keys(n, "topology",
             {"type", "map", "movingai", "openspiel", "pogema", "floors", "diagonals", "obstacles", "moves",
              "cells"});
  if (!n["type"]) fail(n, "topology.type", "missing key 'type' (square, hex, voxel or graph)");
  std::string type = scalar(n["type"], "topology.type");
  if (type != "square" && type != "hex" && type != "voxel" && type != "graph")
    fail(n["type"], "topology.type", "unknown topology type '" + type + "' (square, hex, voxel or graph)");
  auto only_for = [&](const char* key, std::initializer_list<const char*> types) {
    if (!n[key]) return;
    if (std::none_of(types.begin(), types.end(), [&](const char* t) { return type == t; }))
      fail(n[key], std::string("topology.") + key,
           "key '" + std::string(key) + "' does not apply to a " + type + " topology");
  };
  only_for("map", {"square", "hex"});
  for (const char* key : {"movingai", "openspiel", "pogema"}) only_for(key, {"square"});
  only_for("floors", {"voxel"});
  only_for("diagonals", {"square"});
  only_for("moves", {"graph"});
  only_for("cells", {"graph"});

  std::string imported;  // the key of a map in another tool's format
  for (const char* key : {"map", "movingai", "openspiel", "pogema"}) {
    if (!n[key]) continue;
    if (!imported.empty())
      fail(n[key], std::string("topology.") + key,
           "give one of map, movingai, openspiel and pogema, not both '" + imported + "' and '" + key + "'");
    imported = key;
  }
  if (type == "square" && !imported.empty() && imported != "map")
    sc_.topology = imported_topology(n, imported);
  else if (type == "square" || type == "hex")
    sc_.topology = drawn_topology(n, type);
  else if (type == "voxel")
    sc_.topology = voxel_topology(n);
  else  // graph
    sc_.topology = graph_topology(n);
  if (const auto& ob = n["obstacles"]) {
    for (const auto& o : list_or_one(ob, "topology.obstacles"))
      sc_.topology.set_blocked(cell_ref(o, "topology.obstacles", true), true);
  }
}

// A token of a drawn map becomes a cell: '.' is no cell, '#' an unlabelled obstacle.
void Loader::add_cell(DrawnCells& drawn, const std::string& tok, std::array<int, 3> coord,
                      const YAML::Node& where, const std::string& field) const {
  if (tok == ".") return;
  Cell c;
  c.coord = coord;
  if (tok == "#") {
    c.label = "#" + std::to_string(++drawn.obstacles);
    c.blocked = true;
  } else {
    if (tok[0] == '#') fail(where, field, "a label may not start with '#' (a lone '#' is an obstacle)");
    c.label = tok;
  }
  if (!drawn.labels.insert(c.label).second) fail(where, field, "the label '" + tok + "' is used twice");
  drawn.cells.push_back(c);
}

// A square map in another tool's format (movingai, openspiel, pogema).
Topology Loader::imported_topology(const YAML::Node& n, const std::string& key) {
  ImportedGrid g = import_grid(n[key], key);
  grid_width_ = g.width;
  grid_height_ = g.height;
  placed_robots_ = g.robots;
  int free = 0;
  for (const auto& c : g.cells) free += c.blocked ? 0 : 1;
  if (free == 0) fail(n[key], "topology." + key, "the map has no free cell");
  if (static_cast<int>(g.cells.size()) > kMaxCells)
    fail(n[key], "topology." + key,
         "the map has " + std::to_string(g.cells.size()) + " cells, more than the " +
             std::to_string(kMaxCells) + " a scenario may have");
  bool diagonals = n["diagonals"] ? boolean(n["diagonals"], "topology.diagonals") : false;
  Topology t = Topology::square(std::move(g.cells), diagonals);
  // Benchmark maps have free cells walled in on every side: no move leads in or out, so no
  // robot can ever be there; they become obstacles rather than states without an action.
  for (int c = 0; c < t.num_cells(); ++c) {
    bool isolated = !t.cell(c).blocked;
    for (int m = 0; m < t.num_moves() && isolated; ++m) isolated = t.neighbour(c, m) == Topology::kNone;
    if (isolated) t.set_blocked(c, true);
  }
  return t;
}

// A square or hexagonal map drawn as rows of cell labels (`map`).
Topology Loader::drawn_topology(const YAML::Node& n, const std::string& type) const {
  if (!n["map"]) fail(n, "topology.map", "missing key 'map' (the map drawn as rows of cell labels)");
  auto rows = read_grid(n["map"], "topology.map");
  DrawnCells drawn;
  int parity = -1;  // hex: the parity of row + column that every hexagon of this map shares
  for (std::size_t r = 0; r < rows.size(); ++r) {
    for (std::size_t col = 0; col < rows[r].size(); ++col) {
      const std::string& tok = rows[r][col];
      int shift = 0;
      if (type == "hex" && tok != ".") {
        int p = static_cast<int>((r + col) % 2);
        if (parity < 0) parity = p;
        if (p != parity)
          fail(n["map"], "topology.map",
               "hex map: cell '" + tok + "' (row " + std::to_string(r + 1) + ", column " +
                   std::to_string(col + 1) +
                   ") is not on a hexagon position; hexagons alternate with '.' along every row and column");
        shift = parity;  // doubled coordinates need row + column even
      }
      add_cell(drawn, tok, {static_cast<int>(col) + shift, static_cast<int>(r), 0}, n["map"], "topology.map");
    }
  }
  // Cells are numbered from the bottom row up, left to right, so that maps labelled the way
  // the papers do (bottom-left first) list their cells in label order.
  std::vector<Cell>& cells = drawn.cells;
  std::stable_sort(cells.begin(), cells.end(), [](const Cell& a, const Cell& b) {
    return a.coord[1] != b.coord[1] ? a.coord[1] > b.coord[1] : a.coord[0] < b.coord[0];
  });
  bool diagonals = n["diagonals"] ? boolean(n["diagonals"], "topology.diagonals") : false;
  if (cells.empty()) fail(n["map"], "topology.map", "the map has no cells");
  if (static_cast<int>(cells.size()) > kMaxCells) fail(n["map"], "topology.map", "too many cells");
  return type == "square" ? Topology::square(cells, diagonals) : Topology::hex(cells);
}

// A 3-D map drawn floor by floor (`floors`, lowest first).
Topology Loader::voxel_topology(const YAML::Node& n) const {
  if (!n["floors"] || !n["floors"].IsSequence() || n["floors"].size() == 0)
    fail(n["floors"] ? n["floors"] : n, "topology.floors",
         "expected 'floors': a list of drawn floors, lowest first");
  DrawnCells drawn;
  int z = 0;
  for (const auto& floor : n["floors"]) {
    std::string field = "topology.floors[" + std::to_string(z) + "]";
    auto rows = read_grid(floor, field);
    int h = static_cast<int>(rows.size());
    for (int r = 0; r < h; ++r)
      for (std::size_t col = 0; col < rows[r].size(); ++col)
        add_cell(drawn, rows[r][col], {static_cast<int>(col), h - 1 - r, z}, floor,
                 field);  // top row = Forth
    ++z;
  }
  std::vector<Cell>& cells = drawn.cells;
  if (cells.empty()) fail(n["floors"], "topology.floors", "the map has no cells");
  // Lowest floor first, then from the Back row Forth, then from Left to Right.
  std::stable_sort(cells.begin(), cells.end(), [](const Cell& a, const Cell& b) {
    return std::array{a.coord[2], a.coord[1], a.coord[0]} < std::array{b.coord[2], b.coord[1], b.coord[0]};
  });
  return Topology::voxel(cells);
}

// A general graph: named moves and, for each cell, where each move leads (`moves`, `cells`).
Topology Loader::graph_topology(const YAML::Node& n) const {
  if (!n["moves"] || !n["moves"].IsSequence() || n["moves"].size() == 0)
    fail(n["moves"] ? n["moves"] : n, "topology.moves", "expected 'moves': the list of move names");
  std::vector<std::string> moves;
  for (const auto& m : n["moves"]) {
    std::string name = scalar(m, "topology.moves");
    if (name == "Stay")
      fail(m, "topology.moves", "'Stay' is the stay action (rules.stay_action), not a move");
    if (std::find(moves.begin(), moves.end(), name) != moves.end())
      fail(m, "topology.moves", "move '" + name + "' is listed twice");
    moves.push_back(name);
  }
  if (moves.size() > 200) fail(n["moves"], "topology.moves", "too many moves");
  const YAML::Node& cn = n["cells"];
  if (!cn || !cn.IsMap() || cn.size() == 0)
    fail(cn ? cn : n, "topology.cells",
         "expected 'cells': a mapping from each cell label to {move: next cell}");
  DrawnCells drawn;
  int i = 0;
  for (auto it = cn.begin(); it != cn.end(); ++it, ++i) {
    std::string label = scalar(it->first, "topology.cells");
    add_cell(drawn, label, {i, 0, 0}, it->first, "topology.cells." + label);
  }
  const std::vector<Cell>& cells = drawn.cells;
  std::vector<std::vector<int>> next(cells.size(), std::vector<int>(moves.size(), Topology::kNone));
  i = 0;
  for (auto it = cn.begin(); it != cn.end(); ++it, ++i) {
    std::string field = "topology.cells." + cells[i].label;
    if (it->second.IsNull()) continue;  // a dead end
    require_map(it->second, field);
    for (auto mv = it->second.begin(); mv != it->second.end(); ++mv) {
      std::string mname = scalar(mv->first, field);
      auto m = std::find(moves.begin(), moves.end(), mname);
      if (m == moves.end())
        fail(mv->first, field + "." + mname, "unknown move '" + mname + "' (not in topology.moves)");
      std::string to = scalar(mv->second, field + "." + mname);
      auto t = std::find_if(cells.begin(), cells.end(), [&](const Cell& c) { return c.label == to; });
      if (t == cells.end()) fail(mv->second, field + "." + mname, "no cell labelled '" + to + "'");
      next[i][m - moves.begin()] = static_cast<int>(t - cells.begin());
    }
  }
  return Topology::graph(cells, moves, next);
}

// A map in another tool's format: inline (a value of several lines, e.g. a YAML block `|`)
// or the path of a file, relative to the scenario file's folder.
std::string Loader::foreign_text(const YAML::Node& n, const std::string& field, TextOrigin& origin) const {
  std::string value = scalar(n, field);
  if (value.find('\n') != std::string::npos) {
    SourceLocation w = at(n, field);
    origin = {source_, w.line, w.column, field, false};
    // A literal block keeps its lines: they start on the next line, each indented alike.
    std::size_t line_start = 0;
    for (int l = 1; l < w.line && line_start != std::string_view::npos; ++l) {
      line_start = text_.find('\n', line_start);
      if (line_start != std::string_view::npos) ++line_start;
    }
    if (line_start != std::string_view::npos && w.column > 0 && line_start + w.column - 1 < text_.size() &&
        text_[line_start + w.column - 1] == '|') {
      std::size_t next = text_.find('\n', line_start);
      if (next != std::string_view::npos) {
        std::size_t indent = text_.find_first_not_of(' ', next + 1);
        if (indent != std::string_view::npos)
          origin = {source_, w.line + 1, static_cast<int>(indent - next), field, true};
      }
    }
    return value;
  }
  if (value.empty()) fail(n, field, "expected a map file's path or the map itself (several lines)");
  if (source_.rfind("<builtin:", 0) == 0)
    fail(n, field, "a built-in scenario cannot refer to files; give the map inline");
  std::filesystem::path path(value);
  if (path.is_relative()) path = std::filesystem::path(source_).parent_path() / path;
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) fail(n, field, "no such map file: " + path.string());
  origin = {path.string(), 1, 1, field, true};
  try {
    return read_file(path);
  } catch (const Error& e) {
    fail(n, field, e.what());
  }
}

ImportedGrid Loader::import_grid(const YAML::Node& n, const std::string& key) const {
  const std::string field = "topology." + key;
  TextOrigin origin;
  std::string text = foreign_text(n, field, origin);
  if (key == "movingai") return read_movingai_map(text, origin);
  return read_letter_grid(text, key == "pogema" ? LetterGridFormat::kPogema : LetterGridFormat::kOpenSpiel,
                          origin);
}

// robots: {movingai_scen: FILE, count: K}: one robot per problem, the first K of the file.
void Loader::read_scen_robots(const YAML::Node& n) {
  check_keys(n, "robots", {"movingai_scen", "count"});
  if (!n["movingai_scen"])
    fail(n, "robots.movingai_scen", "missing key 'movingai_scen' (a Moving AI .scen file)");
  if (!n["count"]) fail(n, "robots.count", "missing key 'count' (how many of the file's problems to take)");
  Rational k = number(n["count"], "robots.count");
  if (k.get_den() != 1 || k < 1 || k > kMaxRobots)
    fail(n["count"], "robots.count",
         "expected a whole number of robots from 1 to " + std::to_string(kMaxRobots));
  if (sc_.topology.kind() != TopologyKind::kSquare)
    fail(n["movingai_scen"], "robots.movingai_scen", "a .scen file places robots on a square map");
  int width = grid_width_, height = grid_height_;
  if (width == 0)  // a drawn map: its columns and rows
    for (const auto& c : sc_.topology.cells()) {
      width = std::max(width, c.coord[0] + 1);
      height = std::max(height, c.coord[1] + 1);
    }
  TextOrigin origin;
  std::string text = foreign_text(n["movingai_scen"], "robots.movingai_scen", origin);
  auto problems = read_movingai_scen(text, origin, static_cast<int>(k.get_num().get_si()));
  for (std::size_t i = 0; i < problems.size(); ++i) {
    auto [start, goal] = place_scen_problem(problems[i], sc_.topology, width, height);
    Robot r;
    r.name = "robot " + std::to_string(i + 1);
    r.start = start;
    r.goals = {goal};
    r.rewards = base_rewards_;
    r.where = problems[i].start_where;
    sc_.robots.push_back(r);
    start_at_.push_back(problems[i].start_where);
    goals_at_.push_back({problems[i].goal_where});
  }
}

void Loader::read_rules(const YAML::Node& n) {
  check_keys(n, "rules", {"blocked_moves", "stay_action", "collide_in_goals", "swap", "end"});
  Rules& r = sc_.rules;
  if (const auto& v = n["blocked_moves"]) {
    std::string t = scalar(v, "rules.blocked_moves");
    if (t == "unavailable")
      r.blocked_moves = BlockedMoveRule::kUnavailable;
    else if (t == "stay")
      r.blocked_moves = BlockedMoveRule::kStay;
    else
      fail(v, "rules.blocked_moves", "expected 'unavailable' or 'stay', not '" + t + "'");
  }
  if (const auto& v = n["stay_action"]) r.stay_action = boolean(v, "rules.stay_action");
  if (const auto& v = n["collide_in_goals"]) r.collide_in_goals = boolean(v, "rules.collide_in_goals");
  if (const auto& v = n["swap"]) {
    std::string t = scalar(v, "rules.swap");
    if (t == "pass")
      r.swap = SwapRule::kPass;
    else if (t == "collide")
      r.swap = SwapRule::kCollide;
    else
      fail(v, "rules.swap", "expected 'pass' or 'collide', not '" + t + "'");
  }
  if (const auto& v = n["end"]) {
    std::string t = scalar(v, "rules.end");
    if (t == "first")
      r.end = EndRule::kFirstGoal;
    else if (t == "all")
      r.end = EndRule::kAllGoals;
    else
      fail(v, "rules.end", "expected 'first' or 'all', not '" + t + "'");
  }
}

Rewards Loader::read_rewards(const YAML::Node& n, const std::string& field, Rewards r) const {
  check_keys(n, field, {"goal", "other_goal", "collision", "step"});
  if (const auto& v = n["goal"]) r.goal = number(v, field + ".goal");
  if (const auto& v = n["other_goal"]) r.other_goal = number(v, field + ".other_goal");
  if (const auto& v = n["collision"]) r.collision = number(v, field + ".collision");
  if (const auto& v = n["step"]) r.step = number(v, field + ".step");
  return r;
}

void Loader::read_robots(const YAML::Node& n) {
  if (!placed_robots_.empty())
    fail(n, "robots", "the map places the robots (its letters); leave out 'robots', or the letters");
  if (n.IsMap()) return read_scen_robots(n);
  if (!n.IsSequence() || n.size() == 0) fail(n, "robots", "expected a list of robots (at least one)");
  if (static_cast<int>(n.size()) > kMaxRobots)
    fail(n, "robots", "at most " + std::to_string(kMaxRobots) + " robots are supported");
  int i = 0;
  for (const auto& rn : n) {
    std::string field = "robots[" + std::to_string(i) + "]";
    check_keys(rn, field, {"name", "start", "goals", "rewards"});
    Robot r;
    r.where = at(rn, field);
    r.name = rn["name"] ? scalar(rn["name"], field + ".name") : "robot " + std::to_string(i + 1);
    if (!rn["start"]) fail(rn, field + ".start", "missing key 'start'");
    r.start = cell_ref(rn["start"], field + ".start");
    if (sc_.topology.cell(r.start).blocked)
      fail(rn["start"], field + ".start", "the robot starts on an obstacle");
    if (!rn["goals"]) fail(rn, field + ".goals", "missing key 'goals'");
    start_at_.push_back(at(rn["start"], field + ".start"));
    goals_at_.emplace_back();
    for (const auto& g : list_or_one(rn["goals"], field + ".goals")) {
      goals_at_.back().push_back(at(g, field + ".goals"));
      int c = cell_ref(g, field + ".goals");
      if (std::find(r.goals.begin(), r.goals.end(), c) != r.goals.end())
        fail(g, field + ".goals", "goal listed twice");
      r.goals.push_back(c);
    }
    if (r.goals.empty()) fail(rn["goals"], field + ".goals", "a robot needs at least one goal");
    r.rewards =
        rn["rewards"] ? read_rewards(rn["rewards"], field + ".rewards", base_rewards_) : base_rewards_;
    sc_.robots.push_back(r);
    ++i;
  }
}

void Loader::read_barriers(const YAML::Node& n) {
  if (!n.IsSequence()) fail(n, "barriers", "expected a list of barriers");
  int i = 0;
  for (const auto& bn : n) {
    std::string field = "barriers[" + std::to_string(i++) + "]";
    check_keys(bn, field, {"cell", "move", "fail", "robot"});
    for (const char* k : {"cell", "move", "fail"})
      if (!bn[k]) fail(bn, field + "." + k, std::string("missing key '") + k + "'");
    Barrier b;
    b.where = at(bn, field);
    b.cell = cell_ref(bn["cell"], field + ".cell");
    std::string move = scalar(bn["move"], field + ".move");
    auto m = sc_.topology.find_move(move);
    if (!m) fail(bn["move"], field + ".move", "unknown move '" + move + "'");
    b.move = *m;
    if (sc_.topology.neighbour(b.cell, b.move) == Topology::kNone)
      fail(bn["move"], field + ".move",
           "move " + move + " from cell " + sc_.topology.cell(b.cell).label +
               " leaves the map: nothing to fail");
    b.fail = number(bn["fail"], field + ".fail");
    if (b.fail < 0 || b.fail > 1)
      fail(bn["fail"], field + ".fail", "a failure probability must lie in [0, 1], not " + to_string(b.fail));
    if (bn["robot"]) {
      Rational r = number(bn["robot"], field + ".robot");
      if (r.get_den() != 1 || r < 1 || r > sc_.num_robots())
        fail(bn["robot"], field + ".robot",
             "expected a robot number from 1 to " + std::to_string(sc_.num_robots()));
      b.robot = static_cast<int>(r.get_num().get_si()) - 1;
    }
    for (const auto& o : sc_.barriers)
      if (o.cell == b.cell && o.move == b.move && (o.robot == b.robot || o.robot < 0 || b.robot < 0))
        fail(bn, field, "a barrier on this move from this cell is already declared");
    sc_.barriers.push_back(b);
  }
}

void Loader::read_overrides(const YAML::Node& n) {
  if (!n.IsSequence()) fail(n, "overrides", "expected a list of outcome overrides");
  const int robots = sc_.num_robots();
  const auto actions = sc_.action_names();
  auto cells_of = [&](const YAML::Node& v, const std::string& field) {
    if (!v.IsSequence() || static_cast<int>(v.size()) != robots)
      fail(v, field, "expected a list of " + std::to_string(robots) + " cells, one per robot");
    std::vector<int> cells;
    for (const auto& c : v) cells.push_back(cell_ref(c, field));
    for (int a = 0; a < robots; ++a)
      for (int b = a + 1; b < robots; ++b)
        if (cells[a] == cells[b] && !sc_.shared_cell(cells[a]))
          fail(v, field,
               "two robots in cell " + sc_.topology.cell(cells[a]).label + ", which is not a shared goal");
    return cells;
  };
  int i = 0;
  for (const auto& on : n) {
    std::string field = "overrides[" + std::to_string(i++) + "]";
    check_keys(on, field, {"positions", "actions", "outcomes"});
    for (const char* k : {"positions", "actions", "outcomes"})
      if (!on[k]) fail(on, field + "." + k, std::string("missing key '") + k + "'");
    OutcomeOverride o;
    o.where = at(on, field);
    o.positions = cells_of(on["positions"], field + ".positions");
    int home = 0;
    for (int r = 0; r < robots; ++r) home += sc_.is_goal_of(r, o.positions[r]) ? 1 : 0;
    if (sc_.rules.end == EndRule::kFirstGoal ? home > 0 : home == robots)
      fail(on["positions"], field + ".positions", "the game is over in that position: nothing to override");
    const auto& an = on["actions"];
    if (!an.IsSequence() || static_cast<int>(an.size()) != robots)
      fail(an, field + ".actions",
           "expected a list of " + std::to_string(robots) + " actions, one per robot");
    for (int r = 0; r < robots; ++r) {
      std::string name = scalar(an[r], field + ".actions");
      auto it = std::find(actions.begin(), actions.end(), name);
      if (it == actions.end()) fail(an[r], field + ".actions", "unknown action '" + name + "'");
      int a = static_cast<int>(it - actions.begin());
      // A robot that has arrived (end: all) can only wait.
      bool waiting = sc_.rules.end == EndRule::kAllGoals && sc_.is_goal_of(r, o.positions[r]);
      if (waiting && a != sc_.stay_action_index())
        fail(an[r], field + ".actions", sc_.robots[r].name + " is on its goal there and can only Stay");
      if (!waiting && sc_.action_target(o.positions[r], a) == Topology::kNone)
        fail(an[r], field + ".actions",
             "action " + name + " is not available in cell " + sc_.topology.cell(o.positions[r]).label);
      o.actions.push_back(a);
    }
    for (const auto& prev : sc_.overrides)
      if (prev.positions == o.positions && prev.actions == o.actions)
        fail(on, field, "these positions and actions are already overridden");
    const auto& outs = on["outcomes"];
    if (!outs.IsSequence() || outs.size() == 0)
      fail(outs, field + ".outcomes", "expected a list of outcomes");
    Rational total = 0;
    int k = 0;
    for (const auto& out : outs) {
      std::string of = field + ".outcomes[" + std::to_string(k++) + "]";
      check_keys(out, of, {"prob", "next", "rewards"});
      if (!out["prob"]) fail(out, of + ".prob", "missing key 'prob'");
      if (!out["next"]) fail(out, of + ".next", "missing key 'next'");
      OutcomeOverride::Outcome oc;
      oc.prob = number(out["prob"], of + ".prob");
      if (oc.prob < 0 || oc.prob > 1)
        fail(out["prob"], of + ".prob", "probability " + to_string(oc.prob) + " is outside [0, 1]");
      total += oc.prob;
      oc.next = cells_of(out["next"], of + ".next");
      if (const auto& rw = out["rewards"]) {
        if (!rw.IsSequence() || static_cast<int>(rw.size()) != robots)
          fail(rw, of + ".rewards",
               "expected a list of " + std::to_string(robots) + " rewards, one per robot");
        for (int r = 0; r < robots; ++r) oc.rewards.push_back(number(rw[r], of + ".rewards"));
      }
      o.outcomes.push_back(oc);
    }
    if (total != 1)
      fail(outs, field + ".outcomes", "the outcome probabilities sum to " + to_string(total) + ", not 1");
    sc_.overrides.push_back(o);
  }
}

void Loader::read_contests(const YAML::Node& n) {
  if (!n.IsSequence()) fail(n, "contests", "expected a list of contests");
  int i = 0;
  for (const auto& cn : n) {
    std::string field = "contests[" + std::to_string(i++) + "]";
    check_keys(cn, field, {"cell", "from", "win", "none"});
    for (const char* k : {"cell", "from", "win"})
      if (!cn[k]) fail(cn, field + "." + k, std::string("missing key '") + k + "'");
    Contest c;
    c.where = at(cn, field);
    c.cell = cell_ref(cn["cell"], field + ".cell");
    if (sc_.shared_cell(c.cell))
      fail(cn["cell"], field + ".cell",
           "cell " + sc_.topology.cell(c.cell).label +
               " is a goal that holds any number of robots (collide_in_goals: false): nothing to contest");
    const auto& fn = cn["from"];
    if (!fn.IsSequence() || fn.size() < 2)
      fail(fn, field + ".from", "expected a list of two or more cells the contestants come from");
    for (const auto& f : fn) {
      int from = cell_ref(f, field + ".from");
      if (std::find(c.from.begin(), c.from.end(), from) != c.from.end())
        fail(f, field + ".from", "cell " + sc_.topology.cell(from).label + " listed twice");
      bool adjacent = false;
      for (int a : sc_.legal_actions(from)) adjacent = adjacent || sc_.action_target(from, a) == c.cell;
      if (!adjacent)
        fail(f, field + ".from",
             "no move leads from " + sc_.topology.cell(from).label + " into " +
                 sc_.topology.cell(c.cell).label);
      c.from.push_back(from);
    }
    for (const auto& prev : sc_.contests) {
      auto a = prev.from, b = c.from;
      std::sort(a.begin(), a.end());
      std::sort(b.begin(), b.end());
      if (prev.cell == c.cell && a == b)
        fail(cn, field, "a contest for this cell from these cells is already declared");
    }
    const auto& wn = cn["win"];
    if (!wn.IsSequence() || wn.size() != fn.size())
      fail(wn, field + ".win",
           "expected a list of " + std::to_string(fn.size()) + " probabilities, one per cell in 'from'");
    Rational total = 0;
    auto probability = [&](const YAML::Node& v, const std::string& f) {
      Rational p = number(v, f);
      if (p < 0 || p > 1) fail(v, f, "probability " + to_string(p) + " is outside [0, 1]");
      total += p;
      return p;
    };
    for (const auto& w : wn) c.win.push_back(probability(w, field + ".win"));
    if (cn["none"]) c.none = probability(cn["none"], field + ".none");
    if (total != 1)
      fail(cn["none"] ? cn["none"] : wn, field + (cn["none"] ? ".none" : ".win"),
           "the winning probabilities and 'none' sum to " + to_string(total) + ", not 1");
    sc_.contests.push_back(c);
  }
}

void Loader::validate(const YAML::Node& root) {
  const auto& topo = sc_.topology;
  const int robots = sc_.num_robots();
  for (int i = 0; i < robots; ++i) {
    const Robot& r = sc_.robots[i];
    for (int j = 0; j < i; ++j)
      if (sc_.robots[j].start == r.start && !sc_.shared_cell(r.start))
        throw InputError(start_at_[i], r.name + " starts in the same cell as " + sc_.robots[j].name);
    if (sc_.is_goal_of(i, r.start)) throw InputError(start_at_[i], r.name + " starts on its own goal");
    auto reach = topo.reachable_from(r.start);
    for (std::size_t g = 0; g < r.goals.size(); ++g)
      if (!reach[r.goals[g]])
        throw InputError(goals_at_[i][g], "goal " + topo.cell(r.goals[g]).label +
                                              " cannot be reached from the start " +
                                              topo.cell(r.start).label);
  }
  for (int c = 0; c < topo.num_cells(); ++c)
    if (!topo.cell(c).blocked && sc_.legal_actions(c).empty())
      fail(root["topology"], "topology",
           "cell " + topo.cell(c).label +
               " has no available move (connect it, or set rules.stay_action: true)");
}

Scenario Loader::load(std::string_view text) {
  text_ = text;
  if (auto bad = first_invalid_utf8(text)) {
    const LineColumn lc = line_column(text, *bad);
    char byte[8];
    std::snprintf(byte, sizeof byte, "0x%02x", static_cast<unsigned char>(text[*bad]));
    throw InputError({source_, lc.line, lc.column, ""},
                     std::string("the text is not valid UTF-8 (byte ") + byte + "): save the file as UTF-8");
  }
  YAML::Node root;
  try {
    root = YAML::Load(std::string(text));
    if (const auto second = root.IsMap() ? second_document(text) : std::nullopt) {
      // A second document ("---" then more) would be silently ignored: refuse it.
      SourceLocation w{source_, 0, 0, ""};
      if (second->line >= 0) {
        w.line = second->line + 1;
        w.column = second->column + 1;
      }
      throw InputError(w, "a second YAML document: a scenario file holds one (remove the '---' line)");
    }
  } catch (const YAML::Exception& e) {
    SourceLocation w{source_, 0, 0, ""};
    if (e.mark.line >= 0) {
      w.line = e.mark.line + 1;
      w.column = e.mark.column + 1;
    }
    throw InputError(w, "YAML syntax error: " + e.msg);
  }
  if (!root.IsMap())
    throw InputError({source_, 1, 1, ""}, "a scenario file is a YAML mapping (key: value lines)");
  check_keys(root, "",
             {"name", "description", "parameters", "topology", "robots", "rules", "rewards", "discount",
              "barriers", "overrides", "contests"});
  sc_.source = source_;
  if (root["name"]) sc_.name = scalar(root["name"], "name");
  if (root["description"]) sc_.description = scalar(root["description"], "description");
  for (const auto& [name, value] : overrides_) {
    if (name == "discount") continue;
    const YAML::Node& pn = root["parameters"];
    if (!pn || !pn.IsMap() || !pn[name]) {
      std::string known;
      if (pn && pn.IsMap())
        for (auto it = pn.begin(); it != pn.end(); ++it)
          known += (known.empty() ? "" : ", ") + it->first.Scalar();
      throw InputError({"--set", 0, 0, name},
                       "the scenario " + (sc_.name.empty() ? source_ : sc_.name) + " has no parameter '" +
                           name + "' (" + (known.empty() ? "it declares none" : "its parameters: " + known) +
                           "; 'discount' sets the discount)");
    }
  }
  if (root["parameters"]) read_parameters(root["parameters"]);
  if (!root["topology"]) fail(root, "topology", "missing key 'topology'");
  read_topology(root["topology"]);
  if (root["rules"]) read_rules(root["rules"]);
  if (root["rewards"]) base_rewards_ = read_rewards(root["rewards"], "rewards", Rewards{});
  if (root["robots"]) {
    read_robots(root["robots"]);
  } else if (!placed_robots_.empty()) {
    if (static_cast<int>(placed_robots_.size()) > kMaxRobots)
      throw InputError(placed_robots_[kMaxRobots].start_where,
                       "at most " + std::to_string(kMaxRobots) + " robots are supported");
    for (const auto& p : placed_robots_) {
      Robot r;
      r.name = "robot " + std::to_string(sc_.robots.size() + 1);
      r.start = p.start;
      r.goals = {p.goal};
      r.rewards = base_rewards_;
      r.where = p.start_where;
      sc_.robots.push_back(r);
      start_at_.push_back(p.start_where);
      goals_at_.push_back({p.goal_where});
    }
  } else {
    fail(root, "robots", "missing key 'robots'");
  }
  if (root["discount"]) sc_.discount = number(root["discount"], "discount");
  sc_.discount_is_default = !root["discount"] && !overrides_.count("discount");
  if (auto o = overrides_.find("discount"); o != overrides_.end()) sc_.discount = o->second;
  if (sc_.discount < 0 || sc_.discount >= 1)
    throw InputError(root["discount"] && !overrides_.count("discount")
                         ? at(root["discount"], "discount")
                         : SourceLocation{"--set", 0, 0, "discount"},
                     "the discount must lie in [0, 1), not " + to_string(sc_.discount));
  if (!(sc_.discount.get_d() < 1))
    throw InputError(root["discount"] && !overrides_.count("discount")
                         ? at(root["discount"], "discount")
                         : SourceLocation{"--set", 0, 0, "discount"},
                     "the discount " + to_string(sc_.discount) +
                         " rounds to 1 in double precision: the values would not stay finite");
  if (root["barriers"]) read_barriers(root["barriers"]);
  if (root["overrides"]) read_overrides(root["overrides"]);
  if (root["contests"]) read_contests(root["contests"]);
  validate(root);
  return std::move(sc_);
}

}  // namespace

Scenario load_scenario_text(std::string_view yaml, const std::string& source_name,
                            const ParamOverrides& overrides) {
  Loader loader(source_name, overrides);
  Scenario s = loader.load(yaml);
  if (s.name.empty()) s.name = std::filesystem::path(source_name).stem().string();
  return s;
}

Scenario load_scenario(const std::string& name_or_path, const ParamOverrides& overrides) {
  std::error_code ec;
  // A built-in name wins over a file of the same name unless the argument looks like a path.
  bool looks_like_path = name_or_path.find('/') != std::string::npos ||
                         std::filesystem::path(name_or_path).extension() == ".yaml" ||
                         std::filesystem::path(name_or_path).extension() == ".yml";
  std::string_view builtin = builtin_scenario_yaml(name_or_path);
  if (!builtin.empty() && !(looks_like_path && std::filesystem::is_regular_file(name_or_path, ec)))
    return load_scenario_text(builtin, "<builtin:" + name_or_path + ">", overrides);
  if (!std::filesystem::exists(name_or_path, ec)) {  // a pipe or a device: read_file says which
    std::string names;
    for (const auto& n : builtin_scenario_names()) names += (names.empty() ? "" : ", ") + n;
    throw InputError({name_or_path, 0, 0, ""},
                     "no such scenario file, and no built-in of that name (built-ins: " + names + ")");
  }
  std::string text;
  try {
    text = read_file(name_or_path);
  } catch (const Error& e) {
    throw InputError({name_or_path, 0, 0, ""}, e.what());
  }
  return load_scenario_text(text, name_or_path, overrides);
}

std::vector<std::string> parameter_names(const Scenario& scenario) {
  std::vector<std::string> out;
  for (const auto& p : scenario.parameters) out.push_back(p.name);
  return out;
}

}  // namespace nashgrid
