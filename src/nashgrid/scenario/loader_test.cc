// The loader: valid files load with the right content; each malformed input gives one
// InputError naming file, line, column and field.
#include "nashgrid/scenario/loader.h"

#include <gtest/gtest.h>

#include <filesystem>

#include "nashgrid/core/atomic_file.h"
#include "nashgrid/scenario/builtin.h"
#include "nashgrid/scenario/describe.h"

namespace nashgrid {
namespace {

// A small valid scenario; tests edit one line of it. Line numbers below count from 1.
const char* kBase = R"(name: tiny
parameters:
  p: 1/4
topology:
  type: square
  map: |
    a b c
    d # e
robots:
  - start: d
    goals: c
  - start: e
    goals: a
rewards: {goal: 10, collision: -2}
discount: 9/10
)";

struct Expect {
  int line;
  int column;
  std::string field;
  std::string words;
};

void expect_error(const std::string& yaml, const Expect& x, const ParamOverrides& o = {}) {
  try {
    load_scenario_text(yaml, "bad.yaml", o);
    FAIL() << "no error; expected: " << x.words;
  } catch (const InputError& e) {
    EXPECT_EQ(e.where().file, x.line ? "bad.yaml" : e.where().file);
    EXPECT_EQ(e.where().line, x.line) << e.what();
    EXPECT_EQ(e.where().column, x.column) << e.what();
    EXPECT_EQ(e.where().field, x.field) << e.what();
    EXPECT_NE(std::string(e.what()).find(x.words), std::string::npos) << e.what();
    EXPECT_EQ(std::string(e.what()).find('\n'), std::string::npos) << "one line: " << e.what();
  }
}

std::string with(const std::string& from, const std::string& to) {
  std::string s = kBase;
  auto at = s.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  return s.replace(at, from.size(), to);
}

TEST(Loader, LoadsTheBaseScenario) {
  Scenario s = load_scenario_text(kBase, "tiny.yaml");
  EXPECT_EQ(s.name, "tiny");
  EXPECT_EQ(s.topology.num_cells(), 6);
  // Cells from the bottom row up: d # e, then a b c.
  EXPECT_EQ(s.topology.cell(0).label, "d");
  EXPECT_TRUE(s.topology.cell(1).blocked);
  EXPECT_EQ(s.topology.cell(3).label, "a");
  EXPECT_EQ(s.robots[0].name, "robot 1");
  EXPECT_EQ(s.topology.cell(s.robots[1].start).label, "e");
  EXPECT_EQ(s.robots[0].rewards.goal, 10);
  EXPECT_EQ(s.robots[0].rewards.collision, -2);
  EXPECT_EQ(s.robots[0].rewards.other_goal, 0);  // default
  EXPECT_EQ(s.discount, Rational(9, 10));
  EXPECT_EQ(parameter_names(s), std::vector<std::string>{"p"});
  EXPECT_EQ(s.parameters[0].value, Rational(1, 4));
  EXPECT_EQ(s.rules.blocked_moves, BlockedMoveRule::kUnavailable);
  EXPECT_EQ(s.rules.swap, SwapRule::kPass);
  EXPECT_EQ(s.rules.end, EndRule::kFirstGoal);
  EXPECT_FALSE(s.rules.collide_in_goals);
}

TEST(Loader, OverridesReplaceParametersAndDiscount) {
  Scenario s = load_scenario_text(kBase, "tiny.yaml", {{"p", Rational(1, 5)}, {"discount", Rational(1, 2)}});
  EXPECT_EQ(s.parameters[0].value, Rational(1, 5));
  EXPECT_TRUE(s.parameters[0].overridden);
  EXPECT_EQ(s.discount, Rational(1, 2));
}

TEST(LoaderErrors, UnknownKeys) {
  expect_error(with("discount: 9/10", "discount: 9/10\ncolour: red"),
               {16, 1, "colour", "unknown key 'colour'"});
  expect_error(with("rewards: {goal: 10, collision: -2}", "rewards: {goal: 10, colision: -2}"),
               {14, 21, "rewards.colision", "unknown key 'colision'"});
  expect_error(with("  - start: e", "  - start: e\n    goal: a"),
               {13, 5, "robots[1].goal", "unknown key 'goal'"});
  expect_error(with("  type: square", "  type: square\n  diagonal: true"),
               {6, 3, "topology.diagonal", "unknown key 'diagonal'"});
}

TEST(LoaderErrors, StartOnAnObstacleOrOffTheMap) {
  expect_error(with("  - start: e", "  - start: '#1'"), {12, 12, "robots[1].start", "obstacle"});
  expect_error(with("  - start: e", "  - start: z"), {12, 12, "robots[1].start", "no cell labelled 'z'"});
  // An obstacle named in `obstacles:` cannot be a start either.
  expect_error(with("  type: square", "  type: square\n  obstacles: [e]"),
               {13, 12, "robots[1].start", "obstacle"});
}

TEST(LoaderErrors, ProbabilitiesThatDoNotSumToOne) {
  std::string y = std::string(kBase) +
                  "overrides:\n"
                  "  - positions: [d, e]\n"
                  "    actions: [Up, Up]\n"
                  "    outcomes:\n"
                  "      - {prob: p, next: [a, c]}\n"
                  "      - {prob: 1/2, next: [d, e]}\n";
  expect_error(y, {20, 7, "overrides[0].outcomes", "sum to 3/4, not 1"});
  // After --set p=1/2 they do sum to 1.
  EXPECT_NO_THROW(load_scenario_text(y, "ok.yaml", {{"p", Rational(1, 2)}}));
  // A probability outside [0, 1] is named where it is written.
  expect_error(y, {20, 16, "overrides[0].outcomes[0].prob", "outside [0, 1]"}, {{"p", Rational(-1, 2)}});
}

TEST(LoaderErrors, UnreachableGoal) {
  // Wall off c: a b | c with b-c cut by an obstacle column.
  std::string y = with("    a b c\n    d # e\n", "    a # c\n    d # e\n");
  expect_error(y, {11, 12, "robots[0].goals", "goal c cannot be reached from the start d"});
}

TEST(LoaderErrors, BadExpressions) {
  expect_error(with("  p: 1/4", "  p: 1/(2-2)"), {3, 8, "parameters.p", "division by zero"});
  expect_error(with("  p: 1/4", "  p: 1/4 +"), {3, 11, "parameters.p", "ends where a value was expected"});
  expect_error(with("discount: 9/10", "discount: 9/r"), {15, 13, "discount", "unknown parameter 'r'"});
  expect_error(with("rewards: {goal: 10, collision: -2}", "rewards: {goal: 10, collision: -2x}"),
               {14, 34, "rewards.collision", "unexpected 'x'"});
}

TEST(LoaderErrors, OtherMistakes) {
  expect_error(with("  - start: e", "  - start: d"), {12, 12, "robots[1].start", "same cell as robot 1"});
  expect_error(with("    goals: a", "    goals: e"), {12, 12, "robots[1].start", "starts on its own goal"});
  expect_error(with("discount: 9/10", "discount: 1"), {15, 11, "discount", "[0, 1)"});
  expect_error(with("  type: square", "  type: triangle"), {5, 9, "topology.type", "unknown topology type"});
  expect_error(with("    d # e", "    d # a"), {6, 8, "topology.map", "the label 'a' is used twice"});
  expect_error(with("robots:", "robot:"), {9, 1, "robot", "unknown key 'robot'"});
  expect_error(with("discount: 9/10", "discount: 9/10\ndiscount: 1/2"), {16, 1, "discount", "appears twice"});
  expect_error(with("  p: 1/4", "  discount: 1/4"), {3, 3, "parameters.discount", "reserved"});
  expect_error(with("  type: square", "  type: square\n  moves: [a]"),
               {6, 10, "topology.moves", "does not apply"});
  expect_error("name: [unclosed\n", {2, 1, "", "YAML syntax error"});
  expect_error("- just a list\n", {1, 1, "", "YAML mapping"});
  std::string barrier = std::string(kBase) + "barriers:\n  - {cell: d, move: Down, fail: 1/2}\n";
  expect_error(barrier, {17, 21, "barriers[0].move", "leaves the map"});
  barrier = std::string(kBase) + "barriers:\n  - {cell: d, move: Up, fail: 3/2}\n";
  expect_error(barrier, {17, 31, "barriers[0].fail", "[0, 1]"});
  barrier = std::string(kBase) + "barriers:\n  - {cell: d, move: Upp, fail: 1/2}\n";
  expect_error(barrier, {17, 21, "barriers[0].move", "unknown move 'Upp'"});
  std::string ov = std::string(kBase) +
                   "overrides:\n  - positions: [d, e]\n    actions: [Right, Up]\n    outcomes:\n"
                   "      - {prob: 1, next: [d, e]}\n";
  expect_error(ov, {18, 15, "overrides[0].actions", "action Right is not available in cell d"});
  ov = std::string(kBase) + "overrides:\n  - positions: [d]\n    actions: [Up, Up]\n    outcomes: []\n";
  expect_error(ov, {17, 16, "overrides[0].positions", "one per robot"});
}

// A cell label that is not UTF-8 passed validate and then broke the JSON writer (exit 70): it
// is refused at load time, at its line and column.
TEST(LoaderErrors, TextThatIsNotUtf8) {
  expect_error(with("    a b c", "    a \xff c"), {7, 7, "", "not valid UTF-8 (byte 0xff)"});
  expect_error(with("name: tiny", "name: t\xc3\xa9\xc3"), {1, 9, "", "not valid UTF-8 (byte 0xc3)"});
  expect_error(with("name: tiny", "name: \xed\xa0\x80"), {1, 7, "", "not valid UTF-8"});  // a surrogate
  expect_error(with("name: tiny", "name: \xc0\xaf"), {1, 7, "", "not valid UTF-8"});      // overlong '/'
  EXPECT_NO_THROW(
      load_scenario_text(with("name: tiny", "name: t\xc3\xa9 \xe2\x86\x92 \xf0\x9f\xa4\x96"), "ok.yaml"));
}

// goal: 1e400 passed validate and failed later without a file name; 1e308 made analyze and
// train write inf / null. Every number is checked at load time, naming its field.
TEST(LoaderErrors, NumbersThatWouldNotStayFinite) {
  const std::string big = "rewards: {goal: 10, collision: -2}";
  expect_error(with(big, "rewards: {goal: 1e400, collision: -2}"), {14, 17, "rewards.goal", "too large"});
  expect_error(with(big, "rewards: {goal: 1e308, collision: -2}"), {14, 17, "rewards.goal", "too large"});
  expect_error(with(big, "rewards: {goal: 10, collision: -1e101}"),
               {14, 32, "rewards.collision", "too large"});
  expect_error(with("  p: 1/4", "  p: 1e200"), {3, 6, "parameters.p", "too large"});
  EXPECT_NO_THROW(load_scenario_text(with(big, "rewards: {goal: 1e100, collision: -1e100}"), "ok.yaml"));
}

// Issue 10, item 14: a second YAML document was silently ignored.
TEST(LoaderErrors, SecondYamlDocument) {
  expect_error(std::string(kBase) + "---\nname: other\n", {17, 1, "", "a second YAML document"});
  EXPECT_NO_THROW(load_scenario_text(std::string("---\n") + kBase, "ok.yaml"));
}

// Found by fuzz/fuzz_scenario.cc: yaml-cpp 0.7's LoadAll looped for ever, allocating, on a
// document that starts with ',' (",}" took 3.8 GB in 20 s in `validate`). Such text is a syntax
// error or not a mapping now, at once; a second document after one is still found.
TEST(LoaderErrors, CommaDocumentEndsWithAnError) {
  for (const char* text : {",", ",}", ",]", " ,}", ",\n}", ", cou 3}\ng: \x1e\x1erkom.scen, cou 3}\n"}) {
    EXPECT_THROW(load_scenario_text(text, "comma.yaml"), InputError) << text;
  }
  expect_error(std::string(kBase) + "---\n,}\n", {17, 1, "", "a second YAML document"});
}

TEST(LoaderErrors, UnknownSetParameter) {
  try {
    load_scenario_text(kBase, "tiny.yaml", {{"pp", 1}});
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.where().file, "--set");
    EXPECT_EQ(e.where().field, "pp");
    EXPECT_NE(std::string(e.what()).find("its parameters: p"), std::string::npos) << e.what();
  }
  expect_error(kBase, {0, 0, "discount", "[0, 1)"}, {{"discount", 1}});
}

TEST(LoaderErrors, FilesNameThemselves) {
  auto dir = std::filesystem::temp_directory_path() / "nashgrid_loader_test";
  auto path = (dir / "broken.yaml").string();
  write_file_atomically(path, with("  - start: e", "  - start: z"));
  try {
    load_scenario(path);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.where().file, path);
    EXPECT_EQ(e.where().line, 12);
  }
  std::filesystem::remove_all(dir);
  EXPECT_THROW(load_scenario("no-such-scenario"), InputError);
}

TEST(Builtins, AreTheShippedFilesByteForByte) {
  std::filesystem::path dir = std::filesystem::path(NASHGRID_SOURCE_DIR) / "scenarios";
  std::vector<std::string> files;
  for (const auto& e : std::filesystem::directory_iterator(dir))
    if (e.path().extension() == ".yaml") files.push_back(e.path().stem().string());
  auto names = builtin_scenario_names();
  std::sort(files.begin(), files.end());
  auto sorted = names;
  std::sort(sorted.begin(), sorted.end());
  EXPECT_EQ(sorted, files);
  EXPECT_EQ(std::vector<std::string>(names.begin(), names.begin() + 4),
            (std::vector<std::string>{"paper-1", "paper-2", "hu-wellman-gg1", "hu-wellman-gg2"}));
  for (const auto& n : names) {
    EXPECT_EQ(std::string(builtin_scenario_yaml(n)), read_file(dir / (n + ".yaml"))) << n;
    Scenario s = load_scenario(n);
    EXPECT_EQ(s.name, n);
    EXPECT_EQ(s.source, "<builtin:" + n + ">");
  }
  EXPECT_TRUE(builtin_scenario_yaml("nope").empty());
}

TEST(Builtins, PaperTwoContestsAsWritten) {
  Scenario s = load_scenario("paper-2");
  ASSERT_EQ(s.overrides.size(), 6u);
  EXPECT_EQ(parameter_names(s), (std::vector<std::string>{"p", "q"}));
  // (5,6) with (NE, NW): p, p and 1 - 2p = 1/3 each at p = 1/3.
  const auto& o = s.overrides[0];
  EXPECT_EQ(s.topology.cell(o.positions[0]).label, "5");
  ASSERT_EQ(o.outcomes.size(), 3u);
  EXPECT_EQ(o.outcomes[2].prob, Rational(1, 3));
  Scenario t = load_scenario("paper-2", {{"p", Rational(1, 5)}, {"q", Rational(3, 4)}});
  EXPECT_EQ(t.overrides[0].outcomes[0].prob, Rational(1, 5));
  EXPECT_EQ(t.overrides[0].outcomes[2].prob, Rational(3, 5));
  EXPECT_EQ(t.overrides[2].outcomes[1].prob, Rational(1, 4));
}

TEST(Describe, DrawsLabelsStartsAndGoals) {
  std::string map = draw_map(load_scenario("paper-1"));
  EXPECT_NE(map.find("8(S1)"), std::string::npos) << map;
  EXPECT_NE(map.find("5(S2)"), std::string::npos) << map;
  EXPECT_NE(map.find("1(G1)"), std::string::npos) << map;
  EXPECT_NE(map.find("4(G2)"), std::string::npos) << map;
  // The top floor is drawn first, Forth at the top: "7 8" above "5 6".
  EXPECT_LT(map.find("7 "), map.find("5(S2)")) << map;
  EXPECT_LT(map.find("5(S2)"), map.find("3 ")) << map;
  std::string hw = draw_map(load_scenario("hu-wellman-gg1"));
  EXPECT_LT(hw.find("6(G2)"), hw.find("0(S1)")) << hw;
  std::string rules = describe_rules(load_scenario("hu-wellman-gg2"));
  EXPECT_NE(rules.find("Barrier: move Up from 0 fails"), std::string::npos) << rules;
  std::string tiny = draw_map(load_scenario_text(kBase, "tiny.yaml"));
  EXPECT_NE(tiny.find("#"), std::string::npos) << tiny;
}

// Issue 10, item 14: a missing discount silently meant 0.99; show now says it is the default.
TEST(Describe, StatesTheDefaultDiscount) {
  std::string no_discount = with("discount: 9/10\n", "");
  const Scenario s = load_scenario_text(no_discount, "d.yaml");
  EXPECT_TRUE(s.discount_is_default);
  EXPECT_EQ(s.discount, Rational(99, 100));
  EXPECT_NE(describe_rules(s).find("(the default: the file gives no 'discount')"), std::string::npos);
  EXPECT_FALSE(load_scenario_text(kBase, "d.yaml").discount_is_default);
  EXPECT_FALSE(load_scenario_text(no_discount, "d.yaml", {{"discount", Rational(1, 2)}}).discount_is_default);
  EXPECT_EQ(describe_rules(load_scenario_text(kBase, "d.yaml")).find("the default"), std::string::npos);
}

}  // namespace
}  // namespace nashgrid
