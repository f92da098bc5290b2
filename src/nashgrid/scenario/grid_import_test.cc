// Maps from other tools: Moving AI .map/.scen, OpenSpiel pathfinding grids and POGEMA maps
// read right (cells, labels, obstacles, robots), and every malformed file gives one InputError
// at its line and column; the loader hooks them into scenarios with paths relative to the file.
#include <gtest/gtest.h>

#include <filesystem>

#include "nashgrid/core/atomic_file.h"
#include "nashgrid/scenario/describe.h"
#include "nashgrid/scenario/letter_grid.h"
#include "nashgrid/scenario/loader.h"
#include "nashgrid/scenario/movingai.h"

namespace nashgrid {
namespace {

namespace fs = std::filesystem;

const TextOrigin kFile{"in.txt", 1, 1, "f", true};

// The error a call throws: where and what (one line).
template <typename F>
InputError error_of(F&& f) {
  try {
    f();
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()).find('\n'), std::string::npos) << e.what();
    return e;
  }
  ADD_FAILURE() << "no InputError";
  return InputError({}, "none");
}

void expect_at(const InputError& e, const std::string& file, int line, int column, const std::string& words) {
  EXPECT_EQ(e.where().file, file) << e.what();
  EXPECT_EQ(e.where().line, line) << e.what();
  EXPECT_EQ(e.where().column, column) << e.what();
  EXPECT_NE(std::string(e.what()).find(words), std::string::npos) << e.what();
}

// A folder of its own per test, removed afterwards.
class TempDir {
 public:
  TempDir() {
    path_ =
        fs::temp_directory_path() /
        ("nashgrid-import-" + std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
    fs::remove_all(path_);
    fs::create_directories(path_);
  }
  ~TempDir() { fs::remove_all(path_); }
  std::string write(const std::string& name, const std::string& text) const {
    write_file_atomically(path_ / name, text);
    return (path_ / name).string();
  }
  const fs::path& path() const { return path_; }

 private:
  fs::path path_;
};

const char* kRoomMap = "type octile\nheight 3\nwidth 4\nmap\n.T.@\nG..S\n@OW.\n";

TEST(MovingAiMap, ReadsEveryCharacterAsDocumented) {
  ImportedGrid g = read_movingai_map(kRoomMap, kFile);
  EXPECT_EQ(g.width, 4);
  EXPECT_EQ(g.height, 3);
  // '@' and 'O' are no cell; T and W obstacles; . G S free.
  EXPECT_EQ(g.cells.size(), 12u - 3u);
  auto at = [&](int x, int y) -> const Cell& {
    int c = g.cell_at(x, y);
    EXPECT_NE(c, Topology::kNone) << x << "," << y;
    return g.cells[c];
  };
  EXPECT_EQ(g.cell_at(3, 0), Topology::kNone);
  EXPECT_EQ(g.cell_at(0, 2), Topology::kNone);
  EXPECT_EQ(g.cell_at(1, 2), Topology::kNone);
  EXPECT_EQ(g.cell_at(4, 0), Topology::kNone);
  EXPECT_TRUE(at(1, 0).blocked);
  EXPECT_TRUE(at(2, 2).blocked);
  for (auto [x, y] : {std::pair{0, 0}, {2, 0}, {0, 1}, {1, 1}, {2, 1}, {3, 1}, {3, 2}}) {
    EXPECT_FALSE(at(x, y).blocked) << x << "," << y;
    EXPECT_EQ(at(x, y).label, grid_label(x, y));
    EXPECT_EQ(at(x, y).coord, (std::array<int, 3>{x, y, 0}));
  }
  // The loader's order: bottom row first, left to right.
  EXPECT_EQ(g.cells.front().label, "x2y2");
  EXPECT_EQ(g.cells.back().label, "x2y0");
}

TEST(MovingAiMap, WindowsLineEndingsAndTrailingBlankLines) {
  std::string crlf;
  for (char c : std::string(kRoomMap)) crlf += c == '\n' ? std::string("\r\n") : std::string(1, c);
  ImportedGrid g = read_movingai_map(crlf + "\r\n\r\n", kFile);
  EXPECT_EQ(g.cells.size(), 9u);
}

TEST(MovingAiMap, MalformedFilesNameLineAndColumn) {
  auto bad = [](const std::string& text) { return error_of([&] { read_movingai_map(text, kFile); }); };
  expect_at(bad("type grid\nheight 1\nwidth 1\nmap\n.\n"), "in.txt", 1, 6, "unknown map type 'grid'");
  expect_at(bad("type octile\nheight x\nwidth 1\nmap\n.\n"), "in.txt", 2, 8, "height must be a whole number");
  expect_at(bad("type octile\nheight 0\nwidth 1\nmap\n.\n"), "in.txt", 2, 8, "height must be a whole number");
  expect_at(bad("type octile\nwidth 1\nmap\n.\n"), "in.txt", 3, 1, "no line 'height H'");
  expect_at(bad("type octile\nheight 1\nwidth 1\nmap\n"), "in.txt", 4, 1, "only 0 rows follow");
  expect_at(bad("type octile\nheight 1\nwidth 1\n"), "in.txt", 3, 1, "without the line 'map'");
  expect_at(bad("type octile\nheight 1\nwidth 1\nsize 3\nmap\n.\n"), "in.txt", 4, 1,
            "expected the header lines");
  expect_at(bad("type octile\nheight 2\nwidth 3\nmap\n...\n..\n"), "in.txt", 6, 3, "row 1 has 2 characters");
  expect_at(bad("type octile\nheight 2\nwidth 3\nmap\n...\n.x.\n"), "in.txt", 6, 2, "unknown character 'x'");
  expect_at(bad("type octile\nheight 1\nwidth 3\nmap\n...\n...\n"), "in.txt", 6, 1, "more rows than");
  expect_at(bad("type octile\ntype octile\nheight 1\nwidth 1\nmap\n.\n"), "in.txt", 2, 1, "given twice");
}

const char* kScen =
    "version 1\n"
    "0\troom.map\t4\t3\t0\t0\t3\t2\t5.0\n"
    "1\troom.map\t4\t3\t3\t1\t0\t1\t4\n"
    "2\troom.map\t4\t3\t3\t2\t2\t0\t4\n";

TEST(MovingAiScen, ReadsTheFirstProblems) {
  auto all = read_movingai_scen(kScen, kFile, -1);
  ASSERT_EQ(all.size(), 3u);
  auto two = read_movingai_scen(kScen, kFile, 2);
  ASSERT_EQ(two.size(), 2u);
  EXPECT_EQ(two[1].bucket, 1);
  EXPECT_EQ(two[1].map, "room.map");
  EXPECT_EQ(two[1].start_x, 3);
  EXPECT_EQ(two[1].start_y, 1);
  EXPECT_EQ(two[1].goal_x, 0);
  EXPECT_EQ(two[1].goal_y, 1);
  EXPECT_EQ(two[0].optimal_length, "5.0");
  EXPECT_EQ(two[1].start_where.line, 3);
  EXPECT_EQ(two[1].start_where.column, 16);  // "1\troom.map\t4\t3\t" is 15 characters
}

TEST(MovingAiScen, MalformedFilesNameLineAndColumn) {
  auto bad = [](const std::string& text, int count) {
    return error_of([&] { read_movingai_scen(text, kFile, count); });
  };
  expect_at(bad("version 2\n", 1), "in.txt", 1, 1, "'version 1'");
  expect_at(bad("version 1\n0\tm.map\t4\t3\t0\t0\t3\n", 1), "in.txt", 2, 1, "found 7");
  expect_at(bad("version 1\n0\tm.map\t4\t3\tx\t0\t3\t2\t1\n", 1), "in.txt", 2, 13,
            "start x must be a whole number");
  expect_at(bad("version 1\n0\tm.map\t4\t3\t-1\t0\t3\t2\t1\n", 1), "in.txt", 2, 13, "start x");
  expect_at(bad(kScen, 4), "in.txt", 4, 1, "4 problems asked for, the file has 3");
}

TEST(MovingAiScen, ProblemsAreCheckedAgainstTheMap) {
  ImportedGrid g = read_movingai_map(kRoomMap, kFile);
  Topology t = Topology::square(g.cells, false);
  auto problems = read_movingai_scen(kScen, kFile, 3);
  auto [s, goal] = place_scen_problem(problems[0], t, 4, 3);
  EXPECT_EQ(t.cell(s).label, "x0y0");
  EXPECT_EQ(t.cell(goal).label, "x3y2");
  expect_at(error_of([&] { place_scen_problem(problems[0], t, 5, 3); }), "in.txt", 2, 12,
            "for a 4x3 map, the map is 5x3");
  // Problem 3 starts on a free cell; move its start onto T, then onto '@'.
  ScenProblem p = problems[2];
  p.start_x = 1;
  p.start_y = 0;
  expect_at(error_of([&] { place_scen_problem(p, t, 4, 3); }), "in.txt", 4, 16, "is an obstacle");
  p.start_x = 3;
  expect_at(error_of([&] { place_scen_problem(p, t, 4, 3); }), "in.txt", 4, 16, "not a cell of the map");
}

TEST(LetterGrid, OpenSpielGridPlacesPlayersByLetter) {
  ImportedGrid g =
      read_letter_grid("A.*..**\n..*....\n....*a.\nB.....b\n", LetterGridFormat::kOpenSpiel, kFile);
  EXPECT_EQ(g.width, 7);
  EXPECT_EQ(g.height, 4);
  EXPECT_EQ(g.cells.size(), 28u);
  EXPECT_TRUE(g.cells[g.cell_at(2, 0)].blocked);
  EXPECT_TRUE(g.cells[g.cell_at(4, 2)].blocked);
  ASSERT_EQ(g.robots.size(), 2u);
  EXPECT_EQ(g.cells[g.robots[0].start].label, "x5y2");
  EXPECT_EQ(g.cells[g.robots[0].goal].label, "x0y0");
  EXPECT_EQ(g.cells[g.robots[1].start].label, "x6y3");
  EXPECT_EQ(g.cells[g.robots[1].goal].label, "x0y3");
  EXPECT_EQ(g.robots[1].start_where.line, 4);
  EXPECT_EQ(g.robots[1].start_where.column, 7);
}

TEST(LetterGrid, PogemaMapSplitsAtWhitespaceAndSortsLetters) {
  // Rows may share a line; letters need not be consecutive (c is the second robot).
  ImportedGrid g = read_letter_grid("  .a#C  ..A.\n\n c..#\n", LetterGridFormat::kPogema, kFile);
  EXPECT_EQ(g.width, 4);
  EXPECT_EQ(g.height, 3);
  ASSERT_EQ(g.robots.size(), 2u);
  EXPECT_EQ(g.cells[g.robots[0].start].label, "x1y0");
  EXPECT_EQ(g.cells[g.robots[0].goal].label, "x2y1");
  EXPECT_EQ(g.cells[g.robots[1].start].label, "x0y2");
  EXPECT_EQ(g.cells[g.robots[1].goal].label, "x3y0");
  EXPECT_TRUE(g.cells[g.cell_at(2, 0)].blocked);
  EXPECT_EQ(g.robots[1].start_where.line, 3);
  EXPECT_EQ(g.robots[1].start_where.column, 2);
  // A map without letters places no robot.
  EXPECT_TRUE(read_letter_grid("..\n.#\n", LetterGridFormat::kPogema, kFile).robots.empty());
}

TEST(LetterGrid, MalformedGridsNameLineAndColumn) {
  auto os = [](const std::string& text) {
    return error_of([&] { read_letter_grid(text, LetterGridFormat::kOpenSpiel, kFile); });
  };
  auto pg = [](const std::string& text) {
    return error_of([&] { read_letter_grid(text, LetterGridFormat::kPogema, kFile); });
  };
  expect_at(os("a.#\n..A\n"), "in.txt", 1, 3, "unknown character '#'");
  expect_at(os("a. \n..A\n"), "in.txt", 1, 3, "unknown character ' '");
  expect_at(os("a..\n.A\n"), "in.txt", 2, 3, "row 2 has 2 cells");
  expect_at(os("a..\n\n..A\n"), "in.txt", 2, 1, "an empty row");
  expect_at(os("a..\n..B\n"), "in.txt", 1, 1, "the start 'a' has no goal 'A'");
  expect_at(os("a.A\n..B\n"), "in.txt", 2, 3, "the goal 'B' has no start 'b'");
  expect_at(os("b.B\n...\n"), "in.txt", 1, 1, "player 'b' without the players before it");
  expect_at(os("a.A\na..\n"), "in.txt", 2, 1, "the start 'a' appears twice");
  expect_at(os(""), "in.txt", 1, 1, "the grid is empty");
  expect_at(pg("a.*\n..A\n"), "in.txt", 1, 3, "unknown character '*'");
  expect_at(pg("a..\n  .A\n"), "in.txt", 2, 5, "row 2 has 2 cells");
  expect_at(pg("a.A A..\n"), "in.txt", 1, 5, "the goal 'A' appears twice");
}

TEST(ImportedScenario, MovingAiMapAndScenRelativeToTheScenarioFile) {
  TempDir dir;
  dir.write("maps/room.map", kRoomMap);
  dir.write("maps/room.scen", kScen);
  std::string yaml = dir.write("room.yaml",
                               "topology: {type: square, movingai: maps/room.map}\n"
                               "robots: {movingai_scen: maps/room.scen, count: 2}\n");
  Scenario s = load_scenario(yaml);
  EXPECT_EQ(s.name, "room");
  EXPECT_EQ(s.topology.num_cells(), 9);
  ASSERT_EQ(s.num_robots(), 2);
  EXPECT_EQ(s.topology.cell(s.robots[0].start).label, "x0y0");
  EXPECT_EQ(s.topology.cell(s.robots[0].goals[0]).label, "x3y2");
  EXPECT_EQ(s.topology.cell(s.robots[1].start).label, "x3y1");
  EXPECT_EQ(s.robots[1].name, "robot 2");
  EXPECT_EQ(s.topology.num_moves(), 4);
  // With diagonals the same map has 8 moves.
  std::string yaml8 = dir.write("room8.yaml",
                                "topology: {type: square, movingai: maps/room.map, diagonals: true}\n"
                                "robots: [{start: x0y0, goals: x3y2}]\n");
  EXPECT_EQ(load_scenario(yaml8).topology.num_moves(), 8);
}

TEST(ImportedScenario, ScenOnADrawnMapUsesItsColumnsAndRows) {
  TempDir dir;
  dir.write("p.scen", "version 1\n0\tany.map\t3\t2\t0\t0\t2\t1\t3\n");
  std::string yaml = dir.write("drawn.yaml",
                               "topology:\n  type: square\n  map: |\n    a b c\n    d e f\n"
                               "robots: {movingai_scen: p.scen, count: 1}\n");
  Scenario s = load_scenario(yaml);
  EXPECT_EQ(s.topology.cell(s.robots[0].start).label, "a");
  EXPECT_EQ(s.topology.cell(s.robots[0].goals[0]).label, "f");
}

TEST(ImportedScenario, LettersPlaceTheRobotsAndErrorsPointIntoTheYaml) {
  const std::string yaml =
      "name: inline\n"
      "topology:\n"
      "  type: square\n"
      "  pogema: |\n"
      "    a..#B\n"
      "    b...A\n"
      "rewards: {goal: 7}\n";
  Scenario s = load_scenario_text(yaml, "inline.yaml");
  ASSERT_EQ(s.num_robots(), 2);
  EXPECT_EQ(s.topology.cell(s.robots[0].start).label, "x0y0");
  EXPECT_EQ(s.topology.cell(s.robots[0].goals[0]).label, "x4y1");
  EXPECT_EQ(s.robots[1].rewards.goal, 7);
  EXPECT_EQ(s.rules.stay_action, false);
  // A bad character inside the block: the YAML file's own line and column.
  std::string bad = yaml;
  bad.replace(bad.find("b...A"), 5, "b..?A");
  expect_at(error_of([&] { load_scenario_text(bad, "inline.yaml"); }), "inline.yaml", 6, 8,
            "POGEMA map: unknown character '?'");
  // An unreachable goal is reported at its letter.
  std::string walled = yaml;
  walled.replace(walled.find("b...A"), 5, "b..#A");
  expect_at(error_of([&] { load_scenario_text(walled, "inline.yaml"); }), "inline.yaml", 6, 9,
            "goal x4y1 cannot be reached");
  // Letters and a robots list together are refused.
  expect_at(
      error_of([&] { load_scenario_text(yaml + "robots: [{start: x1y0, goals: x2y0}]\n", "inline.yaml"); }),
      "inline.yaml", 8, 9, "the map places the robots");
}

TEST(ImportedScenario, OpenSpielInlineGrid) {
  Scenario s = load_scenario_text(
      "topology:\n  type: square\n  openspiel: |\n    a.*B\n    ....\n    b.*A\nrules: {stay_action: true}\n",
      "os.yaml");
  ASSERT_EQ(s.num_robots(), 2);
  EXPECT_EQ(s.topology.cell(s.robots[1].goals[0]).label, "x3y0");
}

TEST(ImportedScenario, BadReferencesAreYamlErrors) {
  TempDir dir;
  dir.write("room.map", kRoomMap);
  auto bad = [&](const std::string& name, const std::string& yaml) {
    std::string path = dir.write(name, yaml);
    return std::pair{path, error_of([&] { load_scenario(path); })};
  };
  {
    auto [path, e] = bad("missing.yaml", "topology: {type: square, movingai: nope.map}\nrobots: []\n");
    expect_at(e, path, 1, 36, "no such map file");
    EXPECT_EQ(e.where().field, "topology.movingai");
  }
  {
    auto [path, e] = bad("both.yaml", "topology: {type: square, map: a, pogema: room.map}\nrobots: []\n");
    expect_at(e, path, 1, 42, "not both 'map' and 'pogema'");
  }
  {
    auto [path, e] = bad("hex.yaml", "topology: {type: hex, movingai: room.map}\nrobots: []\n");
    expect_at(e, path, 1, 33, "does not apply to a hex topology");
  }
  {
    auto [path, e] = bad("count.yaml",
                         "topology: {type: square, movingai: room.map}\n"
                         "robots: {movingai_scen: room.scen}\n");
    expect_at(e, path, 2, 9, "missing key 'count'");
  }
  {
    // The map's own error, in the map file.
    dir.write("broken.map", "type octile\nheight 1\nwidth 2\nmap\n.?\n");
    auto [path, e] = bad("broken.yaml", "topology: {type: square, movingai: broken.map}\nrobots: []\n");
    expect_at(e, (dir.path() / "broken.map").string(), 5, 2, "unknown character '?'");
  }
  {
    // A scen problem that starts on an obstacle, reported in the .scen.
    dir.write("wall.scen", "version 1\n0\troom.map\t4\t3\t1\t0\t0\t0\t1\n");
    auto [path, e] = bad("wall.yaml",
                         "topology: {type: square, movingai: room.map}\n"
                         "robots: {movingai_scen: wall.scen, count: 1}\n");
    expect_at(e, (dir.path() / "wall.scen").string(), 2, 16, "is an obstacle");
  }
  // A built-in (or any text without a folder) may not name files... only built-ins are refused.
  expect_at(error_of([&] {
              load_scenario_text("topology: {type: square, movingai: x.map}\nrobots: []\n", "<builtin:x>");
            }),
            "<builtin:x>", 1, 36, "cannot refer to files");
}

TEST(ImportedScenario, ShippedExampleMapsLoad) {
  const fs::path maps = fs::path(NASHGRID_SOURCE_DIR) / "scenarios" / "maps";
  int n = 0;
  for (const auto& e : fs::directory_iterator(maps)) {
    if (e.path().extension() != ".yaml") continue;
    Scenario s = load_scenario(e.path().string());
    EXPECT_GE(s.num_robots(), 2) << e.path();
    EXPECT_FALSE(draw_map(s).empty());
    ++n;
  }
  EXPECT_GE(n, 3);
}

TEST(ImportedScenario, BigMapsLoadAndDrawOneCharacterACell) {
  // A 256 x 256 map, the size of the MAPF benchmark's city maps, with a wall of trees.
  std::string map = "type octile\nheight 256\nwidth 256\nmap\n";
  for (int y = 0; y < 256; ++y) {
    std::string row(256, '.');
    if (y % 16 == 8)
      for (int x = 0; x < 250; ++x) row[x] = 'T';
    map += row + "\n";
  }
  TempDir dir;
  dir.write("big.map", map);
  std::string yaml =
      dir.write("big.yaml",
                "topology: {type: square, movingai: big.map}\n"
                "robots:\n  - {start: x0y0, goals: x255y255}\n  - {start: x255y0, goals: x0y255}\n");
  Scenario s = load_scenario(yaml);
  EXPECT_EQ(s.topology.num_cells(), 256 * 256);
  std::string drawing = draw_map(s);
  EXPECT_EQ(std::count(drawing.begin(), drawing.end(), '\n'), 256);
  EXPECT_NE(drawing.find("  a...."), std::string::npos);
  EXPECT_EQ(drawing.find("TTTT"), std::string::npos);  // trees are drawn as obstacles, '#'
  EXPECT_NE(drawing.find("######"), std::string::npos);
  EXPECT_NE(map_legend(s).find("one character a cell"), std::string::npos);
}

}  // namespace
}  // namespace nashgrid
