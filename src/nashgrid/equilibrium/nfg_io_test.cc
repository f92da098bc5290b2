#include "nashgrid/equilibrium/nfg_io.h"

#include <gtest/gtest.h>

#include "nashgrid/core/error.h"
#include "nashgrid/equilibrium/bimatrix.h"
#include "nashgrid/equilibrium/lrsnash_io.h"

namespace nashgrid {
namespace {

std::string data(const std::string& name) {
  return std::string(NASHGRID_SOURCE_DIR) + "/tests/data/nfg/" + name;
}

std::string error_of(const std::string& text) {
  try {
    parse_nfg(text, "t.nfg");
  } catch (const InputError& e) {
    return e.what();
  }
  return "no error";
}

TEST(Nfg, ReadsPayoffVersionWithFirstPlayerFastest) {
  // Gambit lists (1,1) (2,1) (1,2) (2,2): "2 1 0 0 0 0 1 2" is A = [[2,0],[0,1]], B = [[1,0],[0,2]].
  const auto g = to_bimatrix(read_nfg(data("battle_of_the_sexes.nfg")));
  EXPECT_EQ(g.a, (std::vector<Rational>{2, 0, 0, 1}));
  EXPECT_EQ(g.b, (std::vector<Rational>{1, 0, 0, 2}));
  const auto v = read_nfg(data("von_stengel_3x2.nfg"));
  EXPECT_EQ(v.title, "von Stengel (2007) fig. 3.3");
  EXPECT_EQ(v.action_names[0], (std::vector<std::string>{"T", "M", "B"}));
  const auto vb = to_bimatrix(v);
  EXPECT_EQ(vb.a, (std::vector<Rational>{3, 3, 2, 5, 0, 6}));
  EXPECT_EQ(vb.b, (std::vector<Rational>{3, 2, 2, 6, 3, 1}));
}

TEST(Nfg, ReadsOutcomeVersion) {
  // Outcomes 1 = (1,-1) "match", 2 = (-1,1); profiles (H,H) (T,H) (H,T) (T,T) -> 1 2 2 1.
  const auto g = to_bimatrix(read_nfg(data("matching_pennies_outcomes.nfg")));
  EXPECT_EQ(g.a, (std::vector<Rational>{1, -1, -1, 1}));
  EXPECT_EQ(g.b, (std::vector<Rational>{-1, 1, 1, -1}));
}

TEST(Nfg, ThreePlayersAndRoundTrips) {
  const auto g = read_nfg(data("three_player_cycle.nfg"));
  ASSERT_EQ(g.num_players(), 3);
  // profile (a1, a2, a3) = (1, 0, 0) in our order is index 4: u = (0, 1, 1) (Gambit's t = 1).
  EXPECT_EQ(g.payoff(4, 0), 0);
  EXPECT_EQ(g.payoff(4, 1), 1);
  EXPECT_EQ(g.payoff(4, 2), 1);
  for (const auto& text : {to_nfg(g), to_nfg_outcomes(g)}) {
    const auto h = parse_nfg(text);
    EXPECT_EQ(std::vector<Rational>(h.payoffs().begin(), h.payoffs().end()),
              std::vector<Rational>(g.payoffs().begin(), g.payoffs().end()))
        << text;
    EXPECT_EQ(h.player_names, g.player_names);
  }
  NormalFormGame<Rational> q({2, 1});
  q.payoff(0, 0) = Rational(1, 3);
  q.payoff(1, 1) = Rational(-5, 7);
  EXPECT_EQ(parse_nfg(to_nfg(q)).payoff(0, 0), Rational(1, 3));
  EXPECT_EQ(parse_nfg(to_nfg(q)).payoff(1, 1), Rational(-5, 7));
}

TEST(Nfg, ErrorsNameFileLineAndWhat) {
  EXPECT_EQ(error_of("EFG 2 R \"x\" { \"1\" }"),
            "t.nfg:1:1: expected the header 'NFG 1 R' (or 'NFG 1 D'), found 'EFG'");
  EXPECT_NE(error_of("NFG 1 R \"x\" { \"1\" \"2\" } { 2 2 }\n\"\"\n1 1 0 0\n0 nan 1 1\n").find("t.nfg:4:"),
            std::string::npos);
  EXPECT_NE(error_of("NFG 1 R \"x\" { \"1\" \"2\" } { 2 2 }\n1 1 0 0 0 0").find("found end of file"),
            std::string::npos);
  EXPECT_NE(error_of("NFG 1 R \"x\" { \"1\" \"2\" } { 2 }\n").find("2 players but strategies for 1"),
            std::string::npos);
  EXPECT_NE(error_of("NFG 1 R \"x\" { \"1\" } { 2 }\n1 2 3").find("unexpected '3'"), std::string::npos);
  EXPECT_NE(error_of("NFG 1 R \"x\" { \"1\" } { 2 }\n1 inf").find("finite number"), std::string::npos);
  EXPECT_NE(error_of("NFG 1 R \"x { \"1\" } { 2 }\n").find("expected"), std::string::npos);
  EXPECT_NE(error_of("NFG 1 R \"x\" { \"1\" } { 2 }\n{ { \"\" 1 } }\n1 2").find("outcome number 2"),
            std::string::npos);
  EXPECT_THROW(read_nfg(data("bad_nan.nfg")), InputError);
  EXPECT_THROW(read_nfg(data("bad_truncated.nfg")), InputError);
}

// Issue 10, item 12: every error names its line and column (in characters), also for an
// unterminated string (at its opening quote), a string over several lines (its column used to
// be garbage) and an outcome number out of range (it had its line only).
TEST(Nfg, EveryErrorHasLineAndColumn) {
  EXPECT_EQ(error_of("NFG 1 R \"x\n\n"), "t.nfg:1:9: unterminated string");
  EXPECT_EQ(error_of("NFG 1 R \"x\" \"a\nb\" { 2 }"),
            "t.nfg:1:13: expected '{' opening the list of player names, found string \"a\\nb\"");  // escaped
  EXPECT_EQ(error_of("NFG 1 R \"x\"\n{ \"1\" } { 2 }\n{ { \"\" 1 } }\n1 2"),
            "t.nfg:4:3: outcome number 2 of profile 2 is not in 0..1");
  EXPECT_EQ(error_of("NFG 1 R \"\xc3\xa9\" { \"1\" } { x }"),
            "t.nfg:1:23: expected a positive number of strategies, found 'x'");
  EXPECT_EQ(error_of("NFG 1 R \"x\" { \"1\" \"2\" } { 2 2 }\n1 1 0 0 0 0"),
            "t.nfg:2:12: expected payoff of player 1 at profile 4 (8 payoffs expected), found end of file");
  EXPECT_EQ(error_of("NFG 1 R \"x\" { \"1\" } { 2 }\n1 2\n  3"),
            "t.nfg:3:3: unexpected '3' after the payoffs");
}

// Found while writing fuzz/fuzz_nfg.cc: a 50-byte header declaring 50 million profiles allocated the game
// (gigabytes, 20 s) before the missing payoffs were noticed; it is refused at once now.
TEST(Nfg, HeaderDeclaringMoreThanTheFileHoldsIsRefusedBeforeAllocating) {
  EXPECT_EQ(error_of("NFG 1 R \"x\" { \"1\" \"2\" } { 1000000 50 }\n1 2"),
            "t.nfg:2:1: the header declares 50000000 profiles, which need 100000000 numbers, but the file "
            "has 3 more bytes");
  EXPECT_EQ(
      error_of("NFG 1 R \"x\" { \"1\" \"2\" } { 1000 2000 }\n{ { \"\" 1 2 } }\n1 1"),
      "t.nfg:2:1: the header declares 2000000 profiles, which need 2000000 numbers, but the file has 18 "
      "more bytes");
  // Exactly enough room is accepted: 1001 x 1000 with 2,002,000 one-digit payoffs.
  std::string payoffs;
  for (int k = 0; k < 2002000; ++k) payoffs += k ? " 7" : "7";
  const std::string head = "NFG 1 R \"x\" { \"1\" \"2\" } { 1001 1000 }\n";
  EXPECT_EQ(parse_nfg(head + payoffs).payoff(1000999, 1), 7);
  EXPECT_EQ(error_of(head + payoffs.substr(2)),
            "t.nfg:2:1: the header declares 1001000 profiles, which need 2002000 numbers, but the file has "
            "4003997 more bytes");
}

// Issue 10, items 13 and 14: a UTF-8 byte order mark is accepted (YAML accepts it too);
// 1e309 and a million-digit number are refused at their line and column, the number cut.
TEST(Nfg, ByteOrderMarkAndNumbersBeyondDouble) {
  const auto g = parse_nfg("\xEF\xBB\xBFNFG 1 R \"x\" { \"1\" } { 2 }\n1 2");
  EXPECT_EQ(g.payoff(1, 0), 2);
  EXPECT_EQ(
      error_of("NFG 1 R \"x\" { \"1\" } { 2 }\n1 1e309"),
      "t.nfg:2:3: payoff of player 1 at profile 2 (2 payoffs expected): the number '1e309' is beyond the "
      "range of double (about 1.8e308)");
  const std::string digits(1000000, '7');
  const std::string e = error_of("NFG 1 R \"x\" { \"1\" } { 2 }\n\n  " + digits + " 1");
  EXPECT_EQ(e.rfind("t.nfg:3:3: ", 0), 0u) << e.substr(0, 100);
  EXPECT_NE(e.find("(1000000 characters)"), std::string::npos) << e.substr(0, 200);
  EXPECT_LT(e.size(), 300u);
  EXPECT_NE(error_of("NFG 1 R \"x\" { \"1\" } { 2 }\n1 1e5000").find("t.nfg:2:3:"), std::string::npos);
}

TEST(Lrsnash, InputFormat) {
  const Bimatrix<Rational> g(1, 2, {Rational(1, 2), 3}, {-1, 0});
  EXPECT_EQ(to_lrsnash_input(g), "1 2\n\n1/2 3\n\n-1 0\n\n");
  EXPECT_EQ(to_lrsnash_input(Bimatrix<double>(1, 1, {0.25}, {-3})), "1 1\n\n1/4\n\n-3\n\n");
}

}  // namespace
}  // namespace nashgrid
