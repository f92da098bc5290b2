// Issue 10 end to end: the built command on inputs that used to hang, crash or lose output.
// Each test names the case it holds (docs/reliability.md lists them).
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

#include "nashgrid/cli/test_command.h"
#include "nashgrid/core/random.h"

namespace {

using nashgrid::test::Streams;

// `nashgrid ARGS` under a time limit; without `merge`, ARGS redirect the streams themselves.
nashgrid::test::CommandRun run(const std::string& args, int seconds = 120, bool merge = true) {
  return nashgrid::test::run_nashgrid(args, merge ? Streams::kMerged : Streams::kAsGiven, seconds);
}

std::filesystem::path temp_dir() {
  auto d = std::filesystem::temp_directory_path() / ("nashgrid_reliability_" + std::to_string(::getpid()));
  std::filesystem::create_directories(d);
  return d;
}

std::string builtin_with(const std::string& name, const std::string& from, const std::string& to) {
  std::ifstream in(std::string(NASHGRID_SOURCE_DIR) + "/scenarios/" + name + ".yaml");
  std::string s((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const auto at = s.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  if (at != std::string::npos) s.replace(at, from.size(), to);
  return s;
}

std::string write_temp(const std::string& file, const std::string& text) {
  const auto path = temp_dir() / file;
  std::ofstream(path, std::ios::binary) << text;
  return path.string();
}

bool one_line(const std::string& s) { return !s.empty() && s.find('\n') == s.size() - 1; }

// Issue 10: `--selection` errors named the field 'selection' where other options said
// '--alpha': every option's error names the option as it is typed, on one line, exit 2.
TEST(ReliabilityCommand, OptionErrorsNameTheOptionAsTyped) {
  struct Case {
    std::string args, field;
  };
  const std::vector<Case> cases = {
      {"train paper-1 --steps 100 --selection bogus", "--selection"},
      {"train paper-1 --steps 100 --selection own:x", "--selection"},
      {"train paper-1 --steps 100 --alpha bogus", "--alpha"},
      {"train paper-1 --steps 100 --algo bogus", "--algo"},
      {"analyze paper-1 --selection bogus", "--selection"},
      {"sweep paper-2 --param p=0:1:1/2 --selection first:x", "--selection"},
      {"view paper-1 --equilibrium bogus --out /dev/null", "--equilibrium"},
      {"experiment path-length paper-1 --selection nope --out /dev/null", "--selection"},
  };
  for (const auto& c : cases) {
    const auto r = run(c.args + " 2>&1 >/dev/null", 60, false);
    EXPECT_EQ(r.code, 2) << c.args << ": " << r.out;
    EXPECT_EQ(r.out.rfind("nashgrid: error: field '" + c.field + "': ", 0), 0u) << c.args << ": " << r.out;
    EXPECT_TRUE(one_line(r.out)) << c.args << ": " << r.out;
  }
}

// Item 13: bytes of the input (an ESC sequence, a NUL) were echoed raw to the terminal in error
// messages; they are escaped, through the command.
TEST(ReliabilityCommand, InputBytesInErrorsAreEscaped) {
  const std::string esc = write_temp("esc.nfg", "NFG 1 R \"x\" { \"1\" \"2\" } { 2 2 }\n1 1 0 \x1b[31mx" +
                                                    std::string(1, '\0') + "y 0 0 1 1\n");
  const auto r = run("solve " + esc + " 2>&1 >/dev/null", 60, false);
  EXPECT_EQ(r.code, 2) << r.out;
  EXPECT_NE(r.out.find("found '\\x1b[31mx\\x00y'"), std::string::npos) << r.out;
  EXPECT_EQ(r.out.find('\x1b'), std::string::npos) << r.out;
  EXPECT_EQ(r.out.find('\0'), std::string::npos) << r.out;
  EXPECT_TRUE(one_line(r.out)) << r.out;
}

// Issue 10: support enumeration on a degenerate two-player game can miss equilibria; it now
// says so. The game, checked by hand: the column player is indifferent everywhere, the row
// player plays matching; (T, (1/2, 1/2)) and (B, (1/2, 1/2)) are extreme equilibria that support
// enumeration (supports of equal sizes) does not find. A nondegenerate game gets no such line.
TEST(ReliabilityCommand, SupportOnADegenerateGameSaysTheListMayBeIncomplete) {
  const std::string degenerate =
      write_temp("degenerate.nfg", "NFG 1 R \"d\" { \"1\" \"2\" } { 2 2 }\n1 2 0 1 0 2 1 1\n");
  const auto all = run("solve " + degenerate + " --method all --exact 2>/dev/null", 60, false);
  EXPECT_EQ(all.out, "NE,1,0,1,0\nNE,1,0,1/2,1/2\nNE,0,1,1/2,1/2\nNE,0,1,0,1\n");
  const auto r = run("solve " + degenerate + " --method support --exact", 60);
  EXPECT_EQ(r.code, 0) << r.out;
  EXPECT_NE(r.out.find("NE,1,0,1,0\n"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("NE,0,1,0,1\n"), std::string::npos) << r.out;
  EXPECT_EQ(r.out.find("1/2"), std::string::npos) << r.out;  // the two it misses
  EXPECT_NE(r.out.find("# may be incomplete: the game is degenerate"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("nashgrid: note: " + degenerate + ": the game is degenerate"), std::string::npos)
      << r.out;
  const auto j = run("solve " + degenerate + " --method support --format json 2>/dev/null", 60, false);
  const auto json = nlohmann::json::parse(j.out);
  EXPECT_EQ(json["degenerate"], true) << j.out;
  EXPECT_EQ(json["may_be_incomplete"], true) << j.out;
  EXPECT_EQ(json["equilibria"].size(), 2u) << j.out;
  // Battle of the sexes is nondegenerate: its three equilibria and nothing more, no note.
  const std::string bos = std::string(NASHGRID_SOURCE_DIR) + "/tests/data/nfg/battle_of_the_sexes.nfg";
  const auto clean = run("solve " + bos + " --method support --exact", 60);
  EXPECT_EQ(clean.code, 0) << clean.out;
  EXPECT_EQ(clean.out.find("incomplete"), std::string::npos) << clean.out;
  EXPECT_EQ(std::count(clean.out.begin(), clean.out.end(), '\n'), 3) << clean.out;
}

// Issue 10: `solve --method simpdiv` and the n-player support search had no bound; they take
// --time-limit (and simpdiv --max-pivots) and stop like `all`: exit 4, a line saying what stopped
// them, JSON "complete": false and "stopped_by"; a bound not reached changes nothing.
TEST(ReliabilityCommand, NplayerMethodsStopAtTheirBounds) {
  const std::string three = std::string(NASHGRID_SOURCE_DIR) + "/tests/data/nfg/three_player_irrational.nfg";
  const auto whole = run("solve " + three + " --method simpdiv --format json 2>/dev/null", 60, false);
  ASSERT_EQ(whole.code, 0) << whole.out;
  const long pivots = nlohmann::json::parse(whole.out)["pivots"].get<long>();
  ASSERT_GT(pivots, 10);
  const auto same = run("solve " + three + " --method simpdiv --time-limit 1000 2>/dev/null", 60, false);
  EXPECT_EQ(same.code, 0);
  EXPECT_EQ(same.out, run("solve " + three + " --method simpdiv 2>/dev/null", 60, false).out);
  const auto cut = run("solve " + three + " --method simpdiv --max-pivots 10", 60);
  EXPECT_EQ(cut.code, 4) << cut.out;
  EXPECT_NE(cut.out.find("# incomplete: stopped by --max-pivots 10 after 10 pivots (1 runs of the homotopy); "
                         "no equilibrium found (no run ended)"),
            std::string::npos)
      << cut.out;
  EXPECT_NE(cut.out.find("no equilibrium found"), std::string::npos) << cut.out;
  EXPECT_EQ(cut.out.find("NE,"), std::string::npos) << cut.out;
  const auto cutj =
      run("solve " + three + " --method simpdiv --max-pivots 10 --format json 2>/dev/null", 60, false);
  EXPECT_EQ(cutj.code, 4);
  const auto cj = nlohmann::json::parse(cutj.out);
  EXPECT_EQ(cj["complete"], false);
  EXPECT_EQ(cj["stopped_by"], "--max-pivots");
  EXPECT_EQ(cj["equilibria"].size(), 0u);

  // A 6x6x6 game whose mixed equilibrium simplicial subdivision does not reach within its
  // budget: --time-limit ends it in time.
  const std::string hard =
      std::string(NASHGRID_SOURCE_DIR) + "/tests/data/nfg/nplayer_6x6x6_mixed_failure.nfg";
  const auto start = std::chrono::steady_clock::now();
  const auto timed = run("solve " + hard + " --method simpdiv --time-limit 0.3", 60);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  if (timed.code == 4) {
    EXPECT_NE(timed.out.find("# incomplete: stopped by --time-limit 0.3 after "), std::string::npos)
        << timed.out;
  } else {
    EXPECT_EQ(timed.code, 0) << timed.out;  // solved within the time (a faster solver)
  }
  EXPECT_LT(seconds, 20);

  // The support search on three players, 5 actions each (31^3 support profiles).
  std::string nfg = "NFG 1 R \"r\" { \"1\" \"2\" \"3\" } { 5 5 5 }\n";
  nashgrid::Rng rng(7);
  for (int k = 0; k < 125 * 3; ++k) nfg += std::to_string(rng.uniform_int(100)) + " ";
  const std::string big = write_temp("five.nfg", nfg + "\n");
  const auto sup =
      run("solve " + big + " --method support --time-limit 0.05 --format json 2>/dev/null", 120, false);
  EXPECT_EQ(sup.code, 4) << sup.out;
  const auto sj = nlohmann::json::parse(sup.out);
  EXPECT_EQ(sj["complete"], false);
  EXPECT_EQ(sj["stopped_by"], "--time-limit");
  EXPECT_LT(sj["support_profiles_checked"].get<long>(), 29791);
  const auto supt = run("solve " + big + " --method support --time-limit 0.05", 120);
  EXPECT_NE(supt.out.find("# incomplete: stopped by --time-limit 0.05 after "), std::string::npos)
      << supt.out;
  EXPECT_NE(supt.out.find(" support profiles; the "), std::string::npos) << supt.out;
}

// Item 2: 30,000 nested parentheses ended in SIGSEGV.
TEST(ReliabilityCommand, DeepExpressionIsAnError) {
  const int deep = 30000;
  const auto r =
      run("validate paper-2 --set \"p=" + std::string(deep, '(') + "1/4" + std::string(deep, ')') + "\"");
  EXPECT_EQ(r.code, 2) << r.out;
  EXPECT_NE(r.out.find("nested deeper than"), std::string::npos) << r.out;
  EXPECT_TRUE(one_line(r.out)) << r.out;
  EXPECT_LT(r.out.size(), 300u);
}

// Item 3: a label that is not UTF-8 passed validate, then analyze --format json exited 70.
TEST(ReliabilityCommand, NonUtf8TextIsRefusedAtLoad) {
  const auto path = write_temp("latin1.yaml", builtin_with("hu-wellman-gg1", "6 7 8", "6 \xe9 8"));
  for (const char* cmd : {"validate", "analyze --format json"}) {
    const auto r = run(std::string(cmd) + " " + path);
    EXPECT_EQ(r.code, 2) << cmd << ": " << r.out;
    EXPECT_NE(r.out.find(path + ":9:7: the text is not valid UTF-8 (byte 0xe9)"), std::string::npos) << r.out;
  }
}

// Item 4: `solve /dev/zero` read forever; a folder or a device is refused at once.
TEST(ReliabilityCommand, DevicesAndFoldersAreNotRead) {
  for (const char* in : {"/dev/zero", "/dev/urandom", "/dev/stdin < /dev/zero"}) {
    const auto r = run(std::string("solve ") + in, 20);
    EXPECT_EQ(r.code, 2) << in << ": " << r.out;
    EXPECT_NE(r.out.find("not a regular file or a pipe"), std::string::npos) << r.out;
  }
  const auto r = run("validate /dev/zero", 20);
  EXPECT_EQ(r.code, 2) << r.out;
  // A pipe is read (up to the limit).
  const auto p = run("solve /dev/stdin < " + std::string(NASHGRID_SOURCE_DIR) +
                     "/tests/data/nfg/battle_of_the_sexes.nfg");
  EXPECT_EQ(p.code, 0) << p.out;
}

// Item 12: every error is one line on stderr, "nashgrid: error: file:line:column: field 'f': what"
// with the parts that are known; stdout then holds no result (solve used to add a second
// stderr line, "1 of 1 game file(s) could not be solved", and "# error: ..." or a JSON error
// object on stdout). Several games: a failed one's section or JSON entry says so, with its
// line and column, and the rest are still solved.
TEST(ReliabilityCommand, EveryErrorIsOneLineWithItsPosition) {
  const std::string bad = write_temp("bad.nfg", "NFG 1 R \"x\" { \"1\" \"2\" } { 2 2 }\n1 1 0 x 0 0 1 1\n");
  const std::string good = std::string(NASHGRID_SOURCE_DIR) + "/tests/data/nfg/battle_of_the_sexes.nfg";
  const std::string yaml = write_temp("div0.yaml", builtin_with("hu-wellman-gg1", "goal: 100", "goal: 1/0"));
  const std::string err_file = (temp_dir() / "stderr.txt").string();
  const auto split = [&](const std::string& args) {
    const auto r = run(args + " 2>" + err_file, 120, false);
    std::ifstream in(err_file);
    return std::pair{r, std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>())};
  };
  struct Case {
    std::string args, starts;
  };
  const std::string payoff = bad + ":2:7: expected payoff of player 2 at profile 2";
  const std::vector<Case> cases = {
      {"solve " + bad, payoff},
      {"solve " + bad + " --format json", payoff},
      {"solve " + bad + " --method all --exact", payoff},
      {"validate paper-2 --set p=1/0", "--set:1:5: field 'p': division by zero"},
      {"validate paper-2 --set discount=0.9 --set \"p=1/(1-1)\"", "--set:2:5: field 'p': division by zero"},
      {"validate paper-2 --set p", "--set:1:1: field 'p': expected NAME=VALUE"},
      {"validate " + yaml, yaml + ":25:11: field 'rewards.goal': division by zero"},
      {"analyze " + yaml + " --format json", yaml + ":25:11: field 'rewards.goal': division by zero"},
      {"solve " + good + " --jobs 0", "field '--jobs': "},
      {"analyze paper-1 --no-such-option", ""},
  };
  for (const auto& c : cases) {
    const auto [r, err] = split(c.args);
    EXPECT_EQ(r.code, 2) << c.args << ": " << err;
    EXPECT_TRUE(one_line(err)) << c.args << ": " << err;
    EXPECT_EQ(err.rfind("nashgrid: error: " + c.starts, 0), 0u) << c.args << ": " << err;
    EXPECT_EQ(r.out, "") << c.args;
  }
  // Several games: one line per bad file on stderr; stdout has the others' results.
  auto [t, terr] = split("solve " + bad + " " + good + " --method pure --exact");
  EXPECT_EQ(t.code, 2);
  EXPECT_EQ(terr, "nashgrid: error: " + payoff +
                      " (8 payoffs expected) as a finite number (integer, decimal or "
                      "p/q), found 'x'\n");
  EXPECT_EQ(t.out,
            "# " + bad + "\n# not solved (the error is on stderr)\n# " + good + "\nNE,1,0,1,0\nNE,0,1,0,1\n");
  auto [j, jerr] = split("solve " + bad + " " + good + " --method pure --format json");
  EXPECT_EQ(j.code, 2);
  EXPECT_TRUE(one_line(jerr)) << jerr;
  const auto json = nlohmann::json::parse(j.out);
  ASSERT_EQ(json.size(), 2u) << j.out;
  EXPECT_EQ(json[0]["file"], bad);
  EXPECT_EQ(json[0]["line"], 2);
  EXPECT_EQ(json[0]["column"], 7);
  EXPECT_EQ(std::string(json[0]["error"]).rfind(payoff, 0), 0u) << j.out;
  EXPECT_EQ(json[1]["equilibria"].size(), 2u) << j.out;
}

// Item 16: found by fuzz/fuzz_scenario.cc, a 77-byte scenario file starting with ',' made
// `validate` loop in yaml-cpp for ever (3.8 GB after 20 s).
TEST(ReliabilityCommand, YamlThatLoopedYamlCppIsAnError) {
  for (const char* text : {",}", ", cou 3}\ng_scen: \x1e\x1e\x1erkom.scen, cou 3}\n"}) {
    const auto path = write_temp("comma.yaml", text);
    const auto r = run("validate " + path, 20);
    EXPECT_EQ(r.code, 2) << text << ": " << r.out;
    EXPECT_TRUE(one_line(r.out)) << r.out;
  }
}

// Item 5: goal 1e400 failed later with no file name; 1e308 wrote inf / null and exited 0.
TEST(ReliabilityCommand, NumbersThatOverflowDoublesAreRefusedAtLoad) {
  for (const std::string& big : {std::string("1e400"), std::string("1e308")}) {
    const auto path = write_temp("big.yaml", builtin_with("hu-wellman-gg1", "goal: 100", "goal: " + big));
    for (const char* cmd : {"validate", "analyze", "train --steps 10"}) {
      const auto r = run(std::string(cmd) + " " + path);
      EXPECT_EQ(r.code, 2) << cmd << ": " << r.out;
      EXPECT_NE(r.out.find(path + ":25:9: field 'rewards.goal': the number " + big + " is too large"),
                std::string::npos)
          << r.out;
    }
  }
}

// Item 7: write errors on stdout were ignored (exit 0 into /dev/full).
TEST(ReliabilityCommand, StdoutWriteErrorIsAFailure) {
  if (!std::filesystem::exists("/dev/full")) GTEST_SKIP() << "no /dev/full";
  for (const std::string& cmd :
       {std::string("validate paper-1"), std::string("show paper-1"), std::string("analyze paper-1"),
        "solve " + std::string(NASHGRID_SOURCE_DIR) + "/tests/data/nfg/battle_of_the_sexes.nfg"}) {
    const auto r = run(cmd + " 2>&1 >/dev/full", 120, false);
    EXPECT_EQ(r.code, 2) << cmd << ": " << r.out;
    EXPECT_NE(r.out.find("cannot write to standard output"), std::string::npos) << cmd << ": " << r.out;
  }
}

// Item 8: --resume accepted a checkpoint after the scenario's content changed (goal reward,
// other_goal, step, swap, goals, collision); the checkpoint now carries the run's identity
// (options, sizes, hashes of the exact law and rewards) and a mismatch is refused, named.
TEST(ReliabilityCommand, ResumeRefusesAnotherScenarioOrOptionsAndSaysWhatDiffers) {
  const auto dir = temp_dir() / "identity";
  std::filesystem::remove_all(dir);
  const std::string same =
      write_temp("identity-same.yaml", builtin_with("paper-1", "goal: 100", "goal: 100"));
  const std::string train = std::string(NASHGRID_BINARY) + " train " + same + " --steps 200000000 --quiet";
  const std::string script = "(" + train + " --out " + dir.string() +
                             " & pid=$!; sleep 1; kill -TERM $pid; wait $pid) > /dev/null 2>&1";
  ASSERT_EQ(std::system(script.c_str()) >= 0, true);
  ASSERT_TRUE(std::filesystem::exists(dir / "checkpoint.ckpt"));
  const auto resume = [&](const std::string& scenario, const std::string& extra) {
    return run("train " + scenario + " --steps 200000000 --quiet --resume " + dir.string() + extra, 60);
  };
  struct Case {
    std::string scenario, extra, says;
  };
  const std::vector<Case> cases = {
      {write_temp("identity-goal.yaml", builtin_with("paper-1", "goal: 100", "goal: 50")), "",
       "the scenario's rewards differ"},
      {write_temp("identity-collision.yaml", builtin_with("paper-1", "collision: -1", "collision: -2")), "",
       "the scenario's rewards differ"},
      {write_temp("identity-step.yaml", builtin_with("paper-1", "step: 0", "step: -1")), "",
       "the scenario's rewards differ"},
      {same, " --set discount=0.9", "discount was 99/100, is 9/10"},
      {same, " --seed 5", "the seed differs (--seed)"},
      {same, " --exploit-prob 0.25", "exploit_prob was 0.5, is 0.25"},
  };
  for (const auto& c : cases) {
    const auto r = resume(c.scenario, c.extra);
    EXPECT_EQ(r.code, 2) << c.scenario << c.extra << ": " << r.out;
    EXPECT_NE(r.out.find("this checkpoint belongs to another run: " + c.says), std::string::npos) << r.out;
    EXPECT_TRUE(one_line(r.out)) << r.out;
  }
  // A checkpoint of the format before the identity is named as such, not as damage.
  const std::string text = "\n#nashgrid-training-checkpoint-v3 123\n#counters 1 2 3\n";
  std::ofstream(dir / "checkpoint.ckpt", std::ios::binary) << text;
  const auto old = resume(same, "");
  EXPECT_EQ(old.code, 2) << old.out;
  EXPECT_NE(old.out.find((dir / "checkpoint.ckpt").string() +
                         ": byte 0: this checkpoint is in the text format of an earlier version of nashgrid "
                         "(nashgrid-training-checkpoint-v3); this version reads its binary format 6 only"),
            std::string::npos)
      << old.out;
  EXPECT_TRUE(one_line(old.out)) << old.out;
  std::filesystem::remove_all(dir);
}

// Items 9 and 10: SIGINT / SIGTERM killed training without a word or a checkpoint; a kill
// during a checkpoint write left its temporary behind for good.
TEST(ReliabilityCommand, SignalsStopTrainingWithACheckpoint) {
  const auto dir = temp_dir() / "signals";
  std::filesystem::remove_all(dir);
  const std::string train = std::string(NASHGRID_BINARY) + " train paper-1 --steps 200000000 --quiet";
  const auto stop = [&](const std::string& extra, const char* sig) {
    const std::string script = "(" + train + " --out " + dir.string() + extra + " & pid=$!; sleep 2; kill -" +
                               sig + " $pid; wait $pid; echo \"rc=$?\") 2>&1";
    FILE* p = popen(script.c_str(), "r");
    std::string out;
    std::array<char, 4096> buf;
    while (std::size_t k = fread(buf.data(), 1, buf.size(), p)) out.append(buf.data(), k);
    pclose(p);
    return out;
  };
  std::string out = stop("", "TERM");
  EXPECT_NE(out.find("terminated (SIGTERM) after"), std::string::npos) << out;
  EXPECT_NE(out.find("--resume " + dir.string()), std::string::npos) << out;
  EXPECT_NE(out.find("rc=143"), std::string::npos) << out;
  EXPECT_TRUE(std::filesystem::exists(dir / "checkpoint.ckpt"));
  // A temporary of a dead writer (pid 1 is never a nashgrid run, so use an exited child's).
  const pid_t child = ::fork();
  if (child == 0) ::_exit(0);
  int status = 0;
  ::waitpid(child, &status, 0);
  const auto stale = dir / ("checkpoint.ckpt.tmp." + std::to_string(child) + ".0");
  std::ofstream(stale) << "left by a kill";
  out = stop(" --resume " + dir.string(), "INT");
  EXPECT_NE(out.find("interrupted (SIGINT) after"), std::string::npos) << out;
  EXPECT_NE(out.find("rc=130"), std::string::npos) << out;
  EXPECT_FALSE(std::filesystem::exists(stale));
  // Without --out there is nothing to save, and the message says so.
  const std::string script =
      "(" + train + " & pid=$!; sleep 2; kill -INT $pid; wait $pid; echo \"rc=$?\") 2>&1";
  FILE* p = popen(script.c_str(), "r");
  out.clear();
  std::array<char, 4096> buf;
  while (std::size_t k = fread(buf.data(), 1, buf.size(), p)) out.append(buf.data(), k);
  pclose(p);
  EXPECT_NE(out.find("nothing saved"), std::string::npos) << out;
  EXPECT_NE(out.find("rc=130"), std::string::npos) << out;
  std::filesystem::remove_all(dir);
}

// Item 6: a symlink given as -o is written through; -o onto a device writes in place.
TEST(ReliabilityCommand, OutputThroughSymlinksAndDevices) {
  const auto dir = temp_dir() / "links";
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  std::filesystem::create_symlink("real.txt", dir / "link.txt");
  auto r = run("analyze paper-1 -o " + (dir / "link.txt").string());
  EXPECT_EQ(r.code, 0) << r.out;
  EXPECT_TRUE(std::filesystem::is_symlink(dir / "link.txt"));
  EXPECT_GT(std::filesystem::file_size(dir / "real.txt"), 0u);
  if (std::filesystem::exists("/dev/full")) {
    r = run("analyze paper-1 -o /dev/full");
    EXPECT_EQ(r.code, 2) << r.out;
    EXPECT_EQ(std::filesystem::status("/dev/full").type(), std::filesystem::file_type::character);
  }
  r = run("analyze paper-1 -o /dev/stdout");
  EXPECT_EQ(r.code, 0) << r.out;
  EXPECT_NE(r.out.find("paper-1"), std::string::npos);
  EXPECT_EQ(std::filesystem::status("/dev/null").type(), std::filesystem::file_type::character);
  std::filesystem::remove_all(dir);
}

// Item 1: hu-wellman-gg1 with other_goal 3 and paper-2 with one override reward of 123456789
// ran "forever" in analyze and train. Their stage games solve in a few pivots; Nash value
// iteration oscillates under some rules (it had 1,000,000 sweeps). Both end now, analyze with
// exit 3 when a rule reaches no fixed point, train with its run.
TEST(ReliabilityCommand, HangingScenariosEnd) {
  const auto gg1 =
      write_temp("gg1-other-goal-3.yaml", builtin_with("hu-wellman-gg1", "other_goal: 0", "other_goal: 3"));
  const auto p2 = write_temp("paper-2-big.yaml",
                             builtin_with("paper-2", "rewards: [100, 50]}", "rewards: [123456789, 50]}"));
  for (const auto& path : {gg1, p2}) {
    auto r = run("analyze " + path, 60);
    EXPECT_TRUE(r.code == 0 || r.code == 3) << path << ": " << r.out;
    for (const char* algo : {"nashq", "iql"}) {
      r = run("train " + path + " --steps 2000 --quiet --algo " + algo, 60);
      EXPECT_EQ(r.code, 0) << path << " " << algo << ": " << r.out;
    }
  }
  for (const char* rule : {"first:0", "first:1", "welfare", "maxmin"}) {
    const auto r = run("analyze " + gg1 + " --selection " + rule, 60);
    EXPECT_TRUE(r.code == 0 || r.code == 3) << rule << ": " << r.out;
  }
}

}  // namespace
