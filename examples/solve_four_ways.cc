// Reads a two-player game in Gambit's .nfg format, solves it four ways and verifies every
// answer exactly. Usage: solve_four_ways [FILE.nfg]  (without a file: the Battle of the Sexes).
#include <nashgrid/equilibrium.h>

#include <iostream>
#include <string>

namespace ng = nashgrid;

namespace {

const char* kBattleOfTheSexes = R"(NFG 1 R "Battle of the Sexes" { "Row" "Column" } { 2 2 }
2 1  0 0  0 0  1 2
)";

// "1/3, 2/3 | 2/3, 1/3": each player's mixed strategy, exact.
std::string describe(const ng::StrategyProfile<ng::Rational>& s) {
  std::string out;
  for (std::size_t p = 0; p < s.size(); ++p) {
    if (p) out += " | ";
    for (std::size_t a = 0; a < s[p].size(); ++a) out += (a ? ", " : "") + ng::to_string(s[p][a]);
  }
  return out;
}

}  // namespace

int main(int argc, char** argv) try {
  const ng::NormalFormGame<ng::Rational> game =
      argc > 1 ? ng::read_nfg(argv[1]) : ng::parse_nfg(kBattleOfTheSexes, "battle-of-the-sexes.nfg");
  const ng::Bimatrix<ng::Rational> exact = ng::to_bimatrix(game);
  int failures = 0;
  auto report = [&](const std::string& method, const ng::StrategyProfile<ng::Rational>& s) {
    const bool ok = ng::is_nash(game, s);  // exact: no player gains by deviating
    failures += ok ? 0 : 1;
    std::cout << method << ": " << describe(s) << (ok ? "  [verified]" : "  [NOT an equilibrium]") << "\n";
  };

  // 1. Every pure equilibrium, by direct check of each profile.
  for (const auto& e : ng::pure_equilibria(game)) report("pure", e.strategies);
  // 2. One equilibrium by Lemke-Howson, dropping label 0, in exact integer pivoting.
  report("lemke-howson", ng::lemke_howson(exact, 0).strategies);
  // 3. Every extreme equilibrium by vertex enumeration (complete, degenerate games included).
  for (const auto& e : ng::extreme_equilibria(exact)) report("all extreme", e.strategies);
  // 4. Support enumeration (equal-size supports; complete on nondegenerate games).
  for (const auto& e : ng::support_enumeration(exact)) report("support", e.strategies);
  return failures == 0 ? 0 : 1;
} catch (const ng::Error& e) {
  std::cerr << "solve_four_ways: " << e.what() << "\n";
  return 2;
}
