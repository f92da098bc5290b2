// Runs the built `nashgrid` (NASHGRID_BINARY) for scenarios, show, validate and simulate:
// outputs, determinism of seeded runs, and bad input ending in one line and exit code 2.
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace {

struct CommandResult {
  int code;
  std::string out;
  std::string err;
};

std::string slurp(const std::filesystem::path& p) {
  std::ifstream in(p);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

CommandResult run(const std::string& args) {
  static int counter = 0;
  auto dir = std::filesystem::temp_directory_path() /
             ("nashgrid_cli_test_" + std::to_string(::getpid()) + "_" + std::to_string(counter++));
  std::filesystem::create_directories(dir);
  std::string cmd = std::string("cd '") + NASHGRID_SOURCE_DIR + "' && '" + NASHGRID_BINARY + "' " + args +
                    " >'" + (dir / "out").string() + "' 2>'" + (dir / "err").string() + "'";
  int status = std::system(cmd.c_str());
  CommandResult r{WIFEXITED(status) ? WEXITSTATUS(status) : -1, slurp(dir / "out"), slurp(dir / "err")};
  std::filesystem::remove_all(dir);
  return r;
}

bool contains(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

TEST(ScenarioCommands, ScenariosListsTheBuiltins) {
  CommandResult r = run("scenarios --names");
  EXPECT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(r.out, "paper-1\npaper-2\nhu-wellman-gg1\nhu-wellman-gg2\n");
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
  };
  for (const auto& [file, message] : bad) {
    r = run(std::string("validate tests/data/scenarios/") + file);
    EXPECT_EQ(r.code, 2) << file;
    EXPECT_TRUE(contains(r.err, std::string("tests/data/scenarios/") + file + message)) << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << "one line: " << r.err;
    EXPECT_TRUE(r.out.empty()) << r.out;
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

TEST(ScenarioCommands, EverySubcommandHasHelp) {
  for (const char* sub : {"scenarios", "show", "validate", "simulate"}) {
    CommandResult r = run(std::string(sub) + " --help");
    EXPECT_EQ(r.code, 0) << sub << ": " << r.err;
    EXPECT_TRUE(contains(r.out, "Usage")) << r.out;
  }
}

}  // namespace
