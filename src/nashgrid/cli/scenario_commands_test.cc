// Runs the built `nashgrid` (NASHGRID_BINARY) for scenarios, show, validate and simulate:
// outputs, determinism of seeded runs, and bad input ending in one line and exit code 2.
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "nashgrid/cli/test_command.h"

namespace {

using CommandResult = nashgrid::test::CommandRun;
using nashgrid::test::read_whole;

// `nashgrid ARGS` from the source tree (scenario paths relative to it), stdout and stderr apart.
CommandResult run(const std::string& args) {
  return nashgrid::test::run_nashgrid(args, nashgrid::test::Streams::kSeparate, 600, NASHGRID_SOURCE_DIR);
}

bool contains(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

TEST(ScenarioCommands, ScenariosListsTheBuiltins) {
  CommandResult r = run("scenarios --names");
  EXPECT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(r.out, "paper-1\npaper-2\nhu-wellman-gg1\nhu-wellman-gg2\ndrones-3\npassage-3\nroom-4\n");
  r = run("scenarios");
  EXPECT_EQ(r.code, 0) << r.err;
  EXPECT_TRUE(contains(r.out, "paper-2")) << r.out;
  EXPECT_TRUE(contains(r.out, "hex")) << r.out;
}

TEST(ScenarioCommands, ShowDrawsTheMapAndCountsTheGame) {
  CommandResult r = run("show paper-1");
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_TRUE(contains(r.out, "8(S1)")) << r.out;
  EXPECT_TRUE(contains(r.out, "4(G2)")) << r.out;
  EXPECT_TRUE(contains(r.out, "58 states")) << r.out;
  EXPECT_TRUE(contains(r.out, "start state (8,5)")) << r.out;
  r = run("show hu-wellman-gg2 --set b=1/4");
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_TRUE(contains(r.out, "b = 1/4")) << r.out;
  EXPECT_TRUE(contains(r.out, "fails (the robot stays) w.p. 1/4")) << r.out;
  r = run("show tests/data/scenarios/warehouse.yaml");
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_TRUE(contains(r.out, "#")) << r.out;
}

TEST(ScenarioCommands, ValidateAcceptsGoodFilesAndNamesBadOnes) {
  CommandResult r = run("validate tests/data/scenarios/warehouse.yaml");
  EXPECT_EQ(r.code, 0) << r.err;
  EXPECT_TRUE(contains(r.out, "ok")) << r.out;
  const std::pair<const char*, const char*> bad[] = {
      {"unknown-key.yaml", ":8:5: field 'robots[0].speed': unknown key 'speed'"},
      {"start-on-obstacle.yaml", ":7:12: field 'robots[0].start': cell 'b' is an obstacle"},
      {"bad-sum.yaml", ":15:7: field 'overrides[0].outcomes': the outcome probabilities sum to 2/3, not 1"},
      {"unreachable-goal.yaml", ":8:12: field 'robots[0].goals': goal f cannot be reached"},
      {"bad-expression.yaml", ":11:40: field 'barriers[0].fail': expression ends"},
      // Three robots (issue 11): an override naming two cells, probabilities not summing to 1.
      {"three-robots-two-positions.yaml",
       ":12:16: field 'overrides[0].positions': expected a list of 3 cells, one per robot"},
      {"three-robots-bad-sum.yaml",
       ":15:7: field 'overrides[0].outcomes': the outcome probabilities sum to 5/6, not 1"},
      {"three-robots-bad-contest.yaml",
       ":14:60: field 'contests[0].none': the winning probabilities and 'none' sum to 4/3, not 1"},
  };
  for (const auto& [file, message] : bad) {
    for (const char* command : {"validate", "analyze"}) {
      r = run(std::string(command) + " tests/data/scenarios/" + file);
      EXPECT_EQ(r.code, 2) << command << " " << file;
      EXPECT_TRUE(contains(r.err, std::string("tests/data/scenarios/") + file + message)) << r.err;
      EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << "one line: " << r.err;
      EXPECT_TRUE(r.out.empty()) << r.out;
    }
  }
  r = run("validate paper-2 --set p=2/3");
  EXPECT_EQ(r.code, 2);
  EXPECT_TRUE(contains(r.err, "outside [0, 1]")) << r.err;
  r = run("validate paper-2 --set nope=1");
  EXPECT_EQ(r.code, 2);
  EXPECT_TRUE(contains(r.err, "no parameter 'nope'")) << r.err;
  r = run("validate paper-2 --set p");
  EXPECT_EQ(r.code, 2);
  EXPECT_TRUE(contains(r.err, "NAME=VALUE")) << r.err;
  r = run("show no-such-thing");
  EXPECT_EQ(r.code, 2);
  EXPECT_TRUE(contains(r.err, "built-ins: paper-1")) << r.err;
}

TEST(ScenarioCommands, SimulateIsSeeded) {
  CommandResult a = run("simulate paper-2 --episodes 300 --seed 5");
  CommandResult b = run("simulate paper-2 --episodes 300 --seed 5");
  CommandResult c = run("simulate paper-2 --episodes 300 --seed 6");
  ASSERT_EQ(a.code, 0) << a.err;
  EXPECT_EQ(a.out, b.out);
  EXPECT_NE(a.out, c.out);
  EXPECT_TRUE(contains(a.out, "episode length: mean")) << a.out;
  EXPECT_TRUE(contains(a.out, "length distribution")) << a.out;
  // Two --set options in one call.
  CommandResult d = run("simulate paper-2 --episodes 20 --set p=1/4 --set q=1/3");
  EXPECT_EQ(d.code, 0) << d.err;
  CommandResult e = run("simulate paper-1 --episodes 0");
  EXPECT_EQ(e.code, 2);
}

TEST(ScenarioCommands, ImportedMapsShowAndValidate) {
  for (const char* f : {"room-movingai", "passage-pogema", "passage-openspiel"}) {
    CommandResult r = run(std::string("validate scenarios/maps/") + f + ".yaml");
    EXPECT_EQ(r.code, 0) << f << ": " << r.err;
    EXPECT_TRUE(contains(r.out, "ok: scenario '" + std::string(f) + "', 2 robots")) << r.out;
  }
  CommandResult r = run("show scenarios/maps/room-movingai.yaml");
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_TRUE(contains(r.out, "x0y0(S1)")) << r.out;
  EXPECT_TRUE(contains(r.out, "x4y0(G1)")) << r.out;
  // A bad character in a map file: the map file's line and column, exit 2.
  auto dir = std::filesystem::temp_directory_path() / ("nashgrid_import_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  std::ofstream(dir / "bad.map") << "type octile\nheight 2\nwidth 2\nmap\n..\n.x\n";
  std::ofstream(dir / "bad.yaml") << "topology: {type: square, movingai: bad.map}\nrobots: []\n";
  r = run("validate " + (dir / "bad.yaml").string());
  EXPECT_EQ(r.code, 2);
  EXPECT_EQ(r.err,
            "nashgrid: error: " + (dir / "bad.map").string() +
                ":6:2: field 'topology.movingai': Moving AI map: unknown character 'x' (expected . G S for "
                "free cells, T W for obstacles, @ O for out of bounds)\n");
  std::filesystem::remove_all(dir);
}

TEST(ScenarioCommands, ImportScenWritesAScenarioThatLoads) {
  auto dir = std::filesystem::temp_directory_path() / ("nashgrid_import_scen_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir / "sub");
  const std::string out = (dir / "sub" / "room3.yaml").string();
  CommandResult r = run("import-scen scenarios/maps/room.scen --robots 3 -o " + out);
  ASSERT_EQ(r.code, 0) << r.err;
  const std::string yaml = read_whole(out);
  EXPECT_TRUE(contains(yaml, "robots:\n  - {start: x0y0, goals: x4y0}")) << yaml;
  EXPECT_TRUE(contains(yaml, "stay_action: true, end: all")) << yaml;
  // The map is named relative to the written file, so the file loads from anywhere.
  r = run("validate " + out);
  EXPECT_EQ(r.code, 0) << r.err;
  EXPECT_TRUE(contains(r.out, "3 robots")) << r.out;
  // Stdout, and the map given explicitly.
  r = run("import-scen scenarios/maps/room.scen -k 2 --map scenarios/maps/room.map");
  EXPECT_EQ(r.code, 0) << r.err;
  EXPECT_TRUE(contains(r.out, "movingai: \"scenarios/maps/room.map\"")) << r.out;
  // More robots than problems: the .scen's last line, exit 2.
  r = run("import-scen scenarios/maps/room.scen --robots 5");
  EXPECT_EQ(r.code, 2);
  EXPECT_TRUE(contains(r.err, "room.scen:5:1: Moving AI scenario: 5 problems asked for, the file has 4"))
      << r.err;
  r = run("import-scen scenarios/maps/room.scen --robots 2 --map nope.map");
  EXPECT_EQ(r.code, 2);
  EXPECT_TRUE(contains(r.err, "nope.map: field '--map': no such map file")) << r.err;
  std::filesystem::remove_all(dir);
}

TEST(ScenarioCommands, BigBenchmarkMapsAreQuickToShowAndRefusedHonestly) {
  // 256 x 256 like the MAPF benchmark's city maps: show draws it one character a cell and says
  // why there is no game; validate and analyze refuse in one line (2 robots on ~60000 cells).
  auto dir = std::filesystem::temp_directory_path() / ("nashgrid_big_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  {
    std::ofstream m(dir / "big.map");
    m << "type octile\nheight 256\nwidth 256\nmap\n";
    for (int y = 0; y < 256; ++y) {
      std::string row(256, '.');
      for (int x = (y * 7) % 13; x < 256; x += 13) row[x] = y % 2 ? 'T' : '@';
      if (y < 2) row = std::string(256, '.');
      m << row << "\n";
    }
  }
  std::ofstream(dir / "big.yaml") << "topology: {type: square, movingai: big.map}\n"
                                     "robots: [{start: x0y0, goals: x255y1}, {start: x255y0, goals: x0y1}]\n";
  const std::string file = (dir / "big.yaml").string();
  CommandResult r = run("show " + file);
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_TRUE(contains(r.out, "one character a cell")) << r.out.substr(0, 400);
  EXPECT_TRUE(contains(r.out, "  a" + std::string(254, '.') + "b\n")) << r.out.substr(0, 400);
  EXPECT_TRUE(contains(r.out, "Game: not compiled:")) << r.out.substr(r.out.size() - 400);
  for (const char* cmd : {"validate ", "analyze "}) {
    r = run(cmd + file);
    EXPECT_EQ(r.code, 2) << cmd;
    EXPECT_TRUE(contains(r.err, "joint positions, more than fit")) << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  }
  std::filesystem::remove_all(dir);
}

TEST(ScenarioCommands, EverySubcommandHasHelp) {
  for (const char* sub : {"scenarios", "show", "validate", "simulate", "import-scen"}) {
    CommandResult r = run(std::string(sub) + " --help");
    EXPECT_EQ(r.code, 0) << sub << ": " << r.err;
    EXPECT_TRUE(contains(r.out, "Usage")) << r.out;
  }
}

}  // namespace
