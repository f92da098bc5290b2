// `nashgrid solve` end to end: the built binary on the hand-written files of tests/data/nfg.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <nlohmann/json.hpp>
#include <string>
#include <tuple>

#include "nashgrid/cli/test_command.h"
#include "nashgrid/core/random.h"
#include "nashgrid/equilibrium/vertex_enumeration.h"

namespace {

nashgrid::test::CommandRun run(const std::string& args) {
  return nashgrid::test::run_nashgrid("solve " + args);
}

std::string data(const std::string& name) {
  return std::string(NASHGRID_SOURCE_DIR) + "/tests/data/nfg/" + name;
}

TEST(SolveCommand, GambitLinesExactAndRounded) {
  // von Stengel's 3x2 game: its three extreme equilibria (derived in vertex_enumeration_test.cc).
  auto r = run(data("von_stengel_3x2.nfg") + " --method all --exact");
  EXPECT_EQ(r.code, 0);
  EXPECT_EQ(r.out, "NE,1,0,0,1,0\nNE,4/5,1/5,0,2/3,1/3\nNE,0,1/3,2/3,1/3,2/3\n");
  r = run(data("von_stengel_3x2.nfg") + " --method all");
  EXPECT_EQ(r.out,
            "NE,1,0,0,1,0\nNE,0.8,0.2,0,0.6666666666666666,0.3333333333333333\n"
            "NE,0,0.3333333333333333,0.6666666666666666,0.3333333333333333,0.6666666666666666\n");
  r = run(data("battle_of_the_sexes.nfg") + " --method support --exact");
  EXPECT_EQ(r.out, "NE,1,0,1,0\nNE,0,1,0,1\nNE,2/3,1/3,1/3,2/3\n");
  r = run(data("three_player_cycle.nfg") + " --method support");
  // The n-player support search says its list may be incomplete (issue 10, item 15), on stderr.
  const std::string note = "nashgrid: note: " + data("three_player_cycle.nfg") +
                           ": the support search for more than two players may miss equilibria; the list may "
                           "be incomplete\n";
  EXPECT_TRUE(r.out == note + "NE,0.5,0.5,0.5,0.5,0.5,0.5\n" ||
              r.out == "NE,0.5,0.5,0.5,0.5,0.5,0.5\n" + note)
      << r.out;
  r = run(data("three_player_cycle.nfg") + " --method pure");
  EXPECT_EQ(r.code, 0);
  EXPECT_EQ(r.out, "");
}

TEST(SolveCommand, ThreePlayersBySimplicialSubdivisionWithACertificate) {
  // Without --method, three players go to simpdiv. The cycle's only equilibrium is all 1/2
  // (see nplayer_solver_test.cc): the certificate is exact.
  auto r = run(data("three_player_cycle.nfg"));
  EXPECT_EQ(r.code, 0) << r.out;
  EXPECT_NE(r.out.find("# certificate: exact equilibrium NE,1/2,1/2,1/2,1/2,1/2,1/2"), std::string::npos)
      << r.out;
  r = run(data("three_player_cycle.nfg") + " --method simpdiv --exact");
  EXPECT_EQ(r.out.substr(0, r.out.find('\n')), "NE,1/2,1/2,1/2,1/2,1/2,1/2");
  // The JSON says which certificate it is.
  r = run(data("three_player_cycle.nfg") + " --method simpdiv --format json");
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["certificate"]["kind"], "exact");
  EXPECT_EQ(j["equilibria"].size(), 1u);
  EXPECT_GE(j["restarts"].get<int>(), 1);
}

TEST(SolveCommand, ThreePlayersIrrationalEquilibriumIsAnEpsilonCertificate) {
  // A random 2x2x2 game with integer payoffs 0..9 and no pure equilibrium: its fully mixed
  // equilibria solve quadratics: here the only one in the cube has player 1 play its first
  // action with probability (445 - 2 sqrt(3397)) / 759 (the indifference conditions solved by
  // hand with a computer algebra system), so the solver's doubles are certified by exact
  // bounds on the regrets, each far below 1e-9 of the payoff range.
  const auto r = run(data("three_player_irrational.nfg") + " --method simpdiv --format json");
  EXPECT_EQ(r.code, 0) << r.out;
  const auto j = nlohmann::json::parse(r.out);
  ASSERT_EQ(j["certificate"]["kind"], "epsilon") << r.out;
  EXPECT_NEAR(j["equilibria"][0]["strategies"][0][0].get<double>(), (445 - 2 * std::sqrt(3397.0)) / 759,
              1e-12);
  for (const auto& b : j["certificate"]["regret_bound_double"]) EXPECT_LE(b.get<double>(), 1e-9);
  const auto t = run(data("three_player_irrational.nfg"));
  EXPECT_NE(t.out.find("# certificate: epsilon-equilibrium, regret of each player at most"),
            std::string::npos)
      << t.out;
}

TEST(SolveCommand, LargeGamesByReverseSearchUnderAMemoryLimit) {
  // 12x12 is enumerated by reverse search; the same lines as the breadth-first reference.
  using namespace nashgrid;
  ASSERT_TRUE(use_reverse_search(12, 12));
  Rng rng(12);
  Bimatrix<Rational> g(12, 12);
  std::string nfg = "NFG 1 R \"12x12\" { \"1\" \"2\" } { 12 12 }\n";
  for (auto* v : {&g.a, &g.b})
    for (auto& q : *v) q = static_cast<long>(rng.uniform_int(100));
  for (int j = 0; j < 12; ++j)
    for (int i = 0; i < 12; ++i) nfg += to_string(g.A(i, j)) + " " + to_string(g.B(i, j)) + " ";
  const std::string file = testing::TempDir() + "/nashgrid_12x12.nfg";
  FILE* f = std::fopen(file.c_str(), "w");
  std::fputs(nfg.c_str(), f);
  std::fclose(f);
  std::string expected;
  for (const auto& e : extreme_equilibria_breadth_first(g)) {
    expected += "NE";
    for (const auto& s : e.strategies)
      for (const auto& v : s) expected += "," + to_string(v);
    expected += "\n";
  }
  const auto r = run(file + " --method all --exact --max-memory 16");
  EXPECT_EQ(r.code, 0) << r.out;
  EXPECT_EQ(r.out, expected);
  std::remove(file.c_str());
}

// Issue 10, item 15c: `all` on 20x20 ran for minutes with no way to bound it. --max-vertices and
// --time-limit stop it with the equilibria found so far, marked incomplete in text (a comment
// line), in JSON ("complete": false, which bound, the bases visited) and by a note on stderr,
// with exit code 4; a bound that is not reached changes nothing but JSON's "complete": true.
TEST(SolveCommand, AllStopsAtItsBoundsWithAPartialResult) {
  using namespace nashgrid;
  Rng rng(20);
  std::string nfg = "NFG 1 R \"20x20\" { \"1\" \"2\" } { 20 20 }\n";
  for (int k = 0; k < 800; ++k) nfg += std::to_string(rng.uniform_int(1000)) + " ";
  const std::string file = testing::TempDir() + "/nashgrid_20x20.nfg";
  FILE* f = std::fopen(file.c_str(), "w");
  std::fputs(nfg.c_str(), f);
  std::fclose(f);
  const std::string err = testing::TempDir() + "/nashgrid_20x20.err";
  const auto run_split = [&](const std::string& args) {
    const std::string cmd = "timeout 120 " + std::string(NASHGRID_BINARY) + " solve " + args + " 2>" + err;
    FILE* p = popen(cmd.c_str(), "r");
    std::string out;
    std::array<char, 4096> buf;
    while (std::size_t k = fread(buf.data(), 1, buf.size(), p)) out.append(buf.data(), k);
    const int status = pclose(p);
    std::string e;
    FILE* ef = std::fopen(err.c_str(), "r");
    while (std::size_t k = fread(buf.data(), 1, buf.size(), ef)) e.append(buf.data(), k);
    std::fclose(ef);
    return std::tuple{WEXITSTATUS(status), out, e};
  };
  auto [code, out, note] = run_split(file + " --method all --exact --max-vertices 3000");
  EXPECT_EQ(code, 4) << out << note;
  const std::string tail = "# incomplete: stopped by --max-vertices 3000 after 3000 bases; the ";
  const auto at = out.find(tail);
  ASSERT_NE(at, std::string::npos) << out;
  EXPECT_EQ(out.find('\n', at), out.size() - 1);  // the last line
  for (std::size_t line = 0; line < at; line = out.find('\n', line) + 1)
    EXPECT_EQ(out.substr(line, 3), "NE,");
  EXPECT_EQ(note.rfind("nashgrid: note: " + file + ": incomplete: stopped by --max-vertices 3000", 0), 0u)
      << note;
  EXPECT_EQ(note.find('\n'), note.size() - 1) << note;
  auto [jcode, jout, jnote] = run_split(file + " --method all --max-vertices 3000 --format json");
  EXPECT_EQ(jcode, 4);
  const auto j = nlohmann::json::parse(jout);
  EXPECT_EQ(j["complete"], false);
  EXPECT_EQ(j["stopped_by"], "--max-vertices");
  EXPECT_EQ(j["bases_visited"], 3000);
  auto [tcode, tout, tnote] = run_split(file + " --method all --exact --time-limit 0.5");
  EXPECT_EQ(tcode, 4) << tout << tnote;
  EXPECT_NE(tout.find("# incomplete: stopped by --time-limit 0.5 after "), std::string::npos) << tout;
  // The support enumeration of two players (every pair of supports: C(40, 20) of them here).
  auto [scode, sout, snote] = run_split(file + " --method support --exact --time-limit 0.3 --format json");
  EXPECT_EQ(scode, 4) << snote;
  const auto sj = nlohmann::json::parse(sout);
  EXPECT_EQ(sj["complete"], false);
  EXPECT_EQ(sj["stopped_by"], "--time-limit");
  EXPECT_GT(sj["support_pairs_checked"].get<long>(), 0);
  EXPECT_NE(snote.find("pairs of supports; the "), std::string::npos) << snote;
  // Bounds that are not reached: the same lines as without them.
  const std::string small = data("von_stengel_3x2.nfg") + " --method all --exact";
  auto [c0, plain, n0] = run_split(small);
  auto [c1, bounded, n1] = run_split(small + " --max-vertices 100000 --time-limit 60");
  EXPECT_EQ(c0, 0);
  EXPECT_EQ(c1, 0) << n1;
  EXPECT_EQ(bounded, plain);
  auto [c2, jb, n2] = run_split(small + " --max-vertices 100000 --format json");
  EXPECT_EQ(nlohmann::json::parse(jb)["complete"], true);
  const std::string support = data("von_stengel_3x2.nfg") + " --method support --exact";
  auto [c3, splain, n3] = run_split(support);
  auto [c4, sbounded, n4] = run_split(support + " --time-limit 60");
  EXPECT_EQ(c4, 0) << n4;
  EXPECT_EQ(sbounded, splain);
  std::remove(file.c_str());
  std::remove(err.c_str());
}

TEST(SolveCommand, Json) {
  auto r = run(data("matching_pennies_outcomes.nfg") + " --format json --exact");
  ASSERT_EQ(r.code, 0) << r.out;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["equilibria"][0]["strategies"][0][0], "1/2");
  EXPECT_EQ(j["equilibria"][0]["payoffs"][1], "0");
  r = run(data("matching_pennies_outcomes.nfg") + " --format json --method minimax");
  const auto z = nlohmann::json::parse(r.out);
  EXPECT_EQ(z["equilibria"][0]["strategies"][1][0], 0.5);
  EXPECT_EQ(z["value"], 0.0);
}

TEST(SolveCommand, FolderWithBadFilesSolvesTheRestAndExitsTwo) {
  const std::string dir = std::string(NASHGRID_SOURCE_DIR) + "/tests/data/nfg";
  for (const char* jobs : {"1", "2"}) {
    const auto r = run(dir + " --method pure --exact --jobs " + jobs);
    EXPECT_EQ(r.code, 2);
    EXPECT_NE(r.out.find("bad_nan.nfg:5:3: expected payoff of player 2 at profile 3"), std::string::npos)
        << r.out;
    EXPECT_NE(r.out.find("bad_header.nfg:1:"), std::string::npos);
    // battle of the sexes' pure equilibria are still printed, under its name
    EXPECT_NE(r.out.find("# " + dir + "/battle_of_the_sexes.nfg\nNE,1,0,1,0\nNE,0,1,0,1\n"),
              std::string::npos)
        << r.out;
  }
  const auto j = run(dir + " --method pure --format json");
  EXPECT_EQ(j.code, 2);
  EXPECT_NE(j.out.find("\"error\""), std::string::npos);
}

TEST(SolveCommand, BadArguments) {
  EXPECT_EQ(run(data("battle_of_the_sexes.nfg") + " --method lh --label 4").code, 2);
  EXPECT_EQ(run(data("battle_of_the_sexes.nfg") + " --method nope").code, 2);
  EXPECT_EQ(run(data("three_player_cycle.nfg") + " --method lh").code, 2);
  EXPECT_EQ(run(data("battle_of_the_sexes.nfg") + " --method ce --exact").code, 2);
  EXPECT_EQ(run("/nonexistent.nfg").code, 2);
}

}  // namespace
